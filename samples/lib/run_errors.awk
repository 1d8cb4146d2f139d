# From an elman-train --log (cycle SSE MSE SSEPU test_SSE test_MSE test_SSEPU):
# the best epoch (lowest test SSE among tested cycles, the earliest on ties),
# the learning MSE of its weights and its generalisation MSE.
#   awk -f run_errors.awk log.tsv   ->   best_epoch <TAB> mse_learn <TAB> mse_gen
# The learning MSE of epoch k's weights is the trainNet error of cycle k+1
# (computed before that cycle's update); for the last cycle, where there is no
# next one, it is that cycle's own error (weights one update earlier).
BEGIN { FS = "\t" }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{
  cycle = $c["cycle"]; mse[cycle] = $c["MSE"]; sse = $c["test_SSE"]
  if (sse != "" && (best == "" || sse + 0 < best_sse)) { best = cycle; best_sse = sse + 0; best_gen = $c["test_MSE"] }
}
END {
  learn = (best + 1 in mse) ? mse[best + 1] : mse[best]
  printf "%d\t%s\t%s\n", best, learn, best_gen
}
