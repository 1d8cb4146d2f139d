#!/usr/bin/env bash
# Table 5 as Markdown from OUT/table5.tsv and OUT/baselines.tsv (paper.sh).
set -euo pipefail
out=$1
here=$(cd "$(dirname "$0")" && pwd)

table() {  # $1 = kind (paper | noise), $2 = title
  local kind=$1
  echo "### $2"
  echo
  echo "| run (seed) | best epoch | MSE learning | MSE generalisation | best-epoch net walks? | distance | checkpoint picked by walking | its distance |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  awk -F'\t' -v kind="$kind" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["kind"] == kind {
    walks = $c["best_walks"] == 1 ? "yes" : ($c["best_walks"] == 0 ? "no" : "—")
    printf "| %s | %s | %.6f | %.6f | %s | %s m | %s | %s m |\n", $c["seed"], $c["best_epoch"], $c["mse_learn"],
      $c["mse_gen"], walks, $c["best_distance_m"], $c["selected"], $c["selected_distance_m"] }' "$out/table5.tsv"
  for name in mse_learn mse_gen; do
    awk -F'\t' -v kind="$kind" -v name=$name 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
      $c["kind"] == kind { print $c[name] }' "$out/table5.tsv" |
      awk -f "$here/stats.awk" > "$out/.stats_$name"
  done
  paste "$out/.stats_mse_learn" "$out/.stats_mse_gen" | awk -F'\t' '{
    printf "| mean ± SD (%d runs) | | %.6f ± %.6f | %.6f ± %.6f | | | | |\n", $1, $2, $3, $7, $8
    printf "| 95%% CI (t, %d d.f.) | | [%.6f, %.6f] | [%.6f, %.6f] | | | | |\n", $1 - 1, $4, $5, $9, $10 }'
  rm -f "$out/.stats_mse_learn" "$out/.stats_mse_gen"
  echo "| **paper (5 runs)** | | **0.0106 ± 0.0016** | **0.0182 ± 0.0014** | | | | |"
  echo
}

table paper "Paper settings (JE_Rprop 0.001 0.01 5 0, JE_Weights ±0.0001, contexts 0.2)"
table noise "Beyond the paper: learning inputs with 2° Gaussian noise (targets and generalisation set clean)"
awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
    printf "Reference levels (MSE as batchman: SSE over the 12 outputs / patterns):\n\n"; next }
  { name = $c["file"]; sub(/.*\//, "", name)
    printf "- %s: copying the 12 input angles to the outputs %.6f; predicting each output'\''s learning-set mean %.6f\n",
      name, $c["copy_inputs_mse"], $c["mean_outputs_mse"] }' \
  "$out/baselines.tsv"
