# Mean, sample standard deviation and 95% confidence interval (Student t,
# n-1 degrees of freedom) of one column of numbers.
#   awk -v column=3 -f stats.awk file   ->   n mean sd ci_low ci_high
BEGIN {
  if (column == "") column = 1
  split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228 2.201 2.179 2.160 2.145 2.131 2.120 2.110 2.101 2.093 2.086", t, " ")
}
$column != "" { n++; x[n] = $column + 0; s += $column }
END {
  if (n == 0) { print "0\tNA\tNA\tNA\tNA"; exit }
  m = s / n; v = 0
  for (i = 1; i <= n; i++) v += (x[i] - m) ^ 2
  sd = n > 1 ? sqrt(v / (n - 1)) : 0
  q = n > 1 ? (n - 1 <= 20 ? t[n - 1] : 1.96) : 0
  h = q * sd / sqrt(n)
  printf "%d\t%.6g\t%.6g\t%.6g\t%.6g\n", n, m, sd, m - h, m + h
}
