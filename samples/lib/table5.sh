#!/usr/bin/env bash
# Table 5 as Markdown from OUT/table5.tsv and OUT/baselines.tsv (paper.sh;
# tsv-select on the PATH).
set -euo pipefail
out=$1

table() {  # $1 = kind (paper | noise), $2 = title
  local kind=$1 seed epoch learn gen walks distance selected selected_distance
  echo "### $2"
  echo
  echo "| run (seed) | best epoch | MSE learning | MSE generalisation | best-epoch net walks? | distance | checkpoint picked by walking | its distance |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  tsv-select "$out/table5.tsv" --where kind="$kind" \
    --columns seed,best_epoch,mse_learn,mse_gen,best_walks,best_distance_m,selected,selected_distance_m \
    --format '%s\t%s\t%.6f\t%.6f\t%s\t%s\t%s\t%s' |
    while IFS=$'\t' read -r seed epoch learn gen walks distance selected selected_distance; do
      case $walks in 1) walks=yes ;; 0) walks=no ;; *) walks=— ;; esac
      printf '| %s | %s | %s | %s | %s | %s m | %s | %s m |\n' "$seed" "$epoch" "$learn" "$gen" "$walks" "$distance" \
        "$selected" "$selected_distance"
    done
  tsv-select "$out/table5.tsv" --where kind="$kind" --stats mse_learn,mse_gen \
    --columns n,mse_learn_mean,mse_learn_sd,mse_gen_mean,mse_gen_sd \
    --format '| mean ± SD (%d runs) | | %.6f ± %.6f | %.6f ± %.6f | | | | |'
  tsv-select "$out/table5.tsv" --where kind="$kind" --stats mse_learn,mse_gen \
    --columns df,mse_learn_ci_lo,mse_learn_ci_hi,mse_gen_ci_lo,mse_gen_ci_hi \
    --format '| 95%% CI (t, %d d.f.) | | [%.6f, %.6f] | [%.6f, %.6f] | | | | |'
  echo "| **paper (5 runs)** | | **0.0106 ± 0.0016** | **0.0182 ± 0.0014** | | | | |"
  echo
}

table paper "Paper settings (JE_Rprop 0.001 0.01 5 0, JE_Weights ±0.0001, contexts 0.2)"
table noise "Beyond the paper: learning inputs with 2° Gaussian noise (targets and generalisation set clean)"
printf 'Reference levels (MSE as batchman: SSE over the 12 outputs / patterns):\n\n'
tsv-select "$out/baselines.tsv" --format '%s\t%.6f\t%.6f' | while IFS=$'\t' read -r file copy mean; do
  printf -- "- %s: copying the 12 input angles to the outputs %s; predicting each output's learning-set mean %s\n" \
    "${file##*/}" "$copy" "$mean"
done
