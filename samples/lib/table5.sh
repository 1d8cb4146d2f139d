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
  awk -F'\t' -v kind="$kind" 'NR > 1 && $1 == kind {
    walks = $6 == 1 ? "yes" : ($6 == 0 ? "no" : "—")
    printf "| %s | %s | %.6f | %.6f | %s | %s m | %s | %s m |\n", $2, $3, $4, $5, walks, $7, $8, $10 }' "$out/table5.tsv"
  for c in 4 5; do
    awk -F'\t' -v kind="$kind" -v c=$c 'NR > 1 && $1 == kind { print $c }' "$out/table5.tsv" |
      awk -f "$here/stats.awk" > "$out/.stats$c"
  done
  paste "$out/.stats4" "$out/.stats5" | awk -F'\t' '{
    printf "| mean ± SD (%d runs) | | %.6f ± %.6f | %.6f ± %.6f | | | | |\n", $1, $2, $3, $7, $8
    printf "| 95%% CI (t, %d d.f.) | | [%.6f, %.6f] | [%.6f, %.6f] | | | | |\n", $1 - 1, $4, $5, $9, $10 }'
  rm -f "$out/.stats4" "$out/.stats5"
  echo "| **paper (5 runs)** | | **0.0106 ± 0.0016** | **0.0182 ± 0.0014** | | | | |"
  echo
}

table paper "Paper settings (JE_Rprop 0.001 0.01 5 0, JE_Weights ±0.0001, contexts 0.2)"
table noise "Beyond the paper: learning inputs with 2° Gaussian noise (targets and generalisation set clean)"
awk -F'\t' 'NR == 1 { printf "Reference levels (MSE as batchman: SSE over the 12 outputs / patterns):\n\n" }
  { name = $1; sub(/.*\//, "", name); printf "- %s: copying the 12 input angles to the outputs %.6f; predicting each output'\''s learning-set mean %.6f\n", name, $2, $3 }' \
  "$out/baselines.tsv"
