# Reference levels for Table 5 from SNNS pattern files of the gait (16 inputs:
# 12 angles then 4 bumpers; 12 outputs: the next angles).
#   awk -f baselines.awk learn.pat gen.pat
# prints a header (file copy_inputs_mse mean_outputs_mse), then per file the MSE (SSE over the 12 outputs / patterns, as batchman)
# of copying the 12 input angles to the outputs, and of predicting each
# output's mean over the first file.
FNR == 1 { file++; part = ""; names[file] = FILENAME }
/^# Input pattern/  { part = "in"; n = 0; pattern[file]++; next }
/^# Output pattern/ { part = "out"; n = 0; next }
/^#/ { part = ""; next }
part != "" {
  for (i = 1; i <= NF; i++) {
    n++
    p = pattern[file]
    if (part == "in" && n <= 12) input[file, p, n] = $i
    if (part == "out") {
      output[file, p, n] = $i
      if (file == 1) { sum[n] += $i }
    }
  }
}
END {
  for (k = 1; k <= 12; k++) mean[k] = sum[k] / pattern[1]
  printf "file\tcopy_inputs_mse\tmean_outputs_mse\n"
  for (f = 1; f <= file; f++) {
    copy = 0; avg = 0
    for (p = 1; p <= pattern[f]; p++)
      for (k = 1; k <= 12; k++) {
        d = output[f, p, k] - input[f, p, k]; copy += d * d
        e = output[f, p, k] - mean[k]; avg += e * e
      }
    printf "%s\t%.6g\t%.6g\n", names[f], copy / pattern[f], avg / pattern[f]
  }
}
