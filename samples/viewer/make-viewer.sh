#!/usr/bin/env bash
# Builds a self-contained HTML walk viewer from an ode-runner trajectory.
#
# usage: samples/viewer/make-viewer.sh TRAJECTORY.tsv OUTPUT.html
#
#   TRAJECTORY.tsv  written by `ode-runner --record FILE` (columns documented in
#                   lib/control/trajectory.h)
#   OUTPUT.html     one page, no network access needed: side and top view of the
#                   robot's boxes, play/pause, speed, time slider, bumper and
#                   joint-angle traces. Open it in any browser.
#
# The page reads its URL fragment, e.g. page.html#t=5.0&paused&leg=RL&speed=2,
# and keeps a hidden machine-readable line in <pre id="probe"> (time label,
# body position, pixels drawn in the body's region) for tests.
#
# Bad input (missing file, no header, missing column, short row, text where a
# number belongs, time not increasing) gives one line on stderr,
# `file:line: what is wrong (near "text")`, exit status 1 and no output file.
set -euo pipefail

die() { echo "$*" >&2; exit 1; }

[ $# -eq 2 ] || die "usage: make-viewer.sh TRAJECTORY.tsv OUTPUT.html"
input=$1
output=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
template=$here/viewer.html

[ -e "$input" ] || die "$input: cannot open (no such file)"
[ -f "$input" ] && [ -r "$input" ] || die "$input: cannot open (not a readable file)"
[ -r "$template" ] || die "$template: cannot open the page template"

[ ! -d "$output" ] || die "$output: cannot write (it is a folder)"
out_dir=$(dirname "$output")
[ -d "$out_dir" ] || die "$output: cannot write (no folder $out_dir)"
tmp=$(mktemp "$out_dir/.$(basename "$output").XXXXXX") || die "$output: cannot write in $out_dir"
data=$(mktemp) || die "cannot create a temporary file"
trap 'rm -f "$tmp" "$data"' EXIT

# Keeps only the columns the page uses, in a fixed order, so the embedded text
# is numbers and known names only (nothing that could end the <script> block).
awk -v file="$input" '
function near(text) {
  if (length(text) > 40) text = substr(text, 1, 40) "..."
  gsub(/\t/, " ", text)
  return text
}
function fail(line, what, text) {
  printf "%s:%d: %s (near \"%s\")\n", file, line, what, near(text) > "/dev/stderr"
  failed = 1
  exit 1
}
BEGIN {
  FS = "\t"
  n = 0
  want[++n] = "t_s"
  split("body FL_thigh FL_shin FL_paw FR_thigh FR_shin FR_paw RL_thigh RL_shin RL_paw RR_thigh RR_shin RR_paw", links, " ")
  split("x y z qw qx qy qz", parts, " ")
  split("FL FR RL RR", legs, " ")
  split("hip knee ankle", joints, " ")
  for (l = 1; l <= 13; ++l) for (p = 1; p <= 7; ++p) want[++n] = links[l] "_" parts[p]
  for (kind = 1; kind <= 2; ++kind)
    for (g = 1; g <= 4; ++g) for (j = 1; j <= 3; ++j)
      want[++n] = (kind == 1 ? "measured_" : "target_") legs[g] "_" joints[j] "_deg"
  for (g = 1; g <= 4; ++g) want[++n] = "bumper_" legs[g]
  number = "^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$"
}
{ sub(/\r$/, "") }
NR == 1 {
  if ($0 == "") fail(1, "no header line (the first line is empty)", $0)
  for (i = 1; i <= NF; ++i) column[$i] = i
  if (!("t_s" in column)) fail(1, "no header line with t_s (not an ode-runner --record file?)", $0)
  for (k = 1; k <= n; ++k) if (!(want[k] in column)) fail(1, "missing column \"" want[k] "\"", $0)
  fields = NF
  line = want[1]
  for (k = 2; k <= n; ++k) line = line "\t" want[k]
  print line
  next
}
{
  if (NF != fields) fail(NR, NF " fields where the header has " fields, $0)
  line = ""
  for (k = 1; k <= n; ++k) {
    v = $(column[want[k]])
    if (v !~ number) fail(NR, want[k] " is not a number", v)
    line = line (k > 1 ? "\t" : "") v
  }
  t = $(column["t_s"]) + 0
  if (NR > 2 && t <= last_t) fail(NR, "t_s does not increase", $0)
  last_t = t
  print line
}
END {
  if (failed) exit 1
  if (NR == 0) { printf "%s:1: no header line (the file is empty)\n", file > "/dev/stderr"; exit 1 }
  if (NR == 1) { printf "%s:1: no trajectory rows after the header\n", file > "/dev/stderr"; exit 1 }
}
' "$input" > "$data" || exit 1

# The file name goes into the page title, HTML-escaped.
title=$(basename "$input" | sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' -e 's/"/\&quot;/g')
awk -v data="$data" -v title="$title" '
  /@TRAJECTORY@/ { while ((getline row < data) > 0) print row; next }
  {
    # index/substr rather than gsub: "&" in the title is literal here.
    rest = $0; out = ""
    while ((i = index(rest, "@SOURCE@")) > 0) { out = out substr(rest, 1, i - 1) title; rest = substr(rest, i + 8) }
    print out rest
  }
' "$template" > "$tmp" || die "$output: cannot write"
chmod 644 "$tmp"
mv -f "$tmp" "$output"
