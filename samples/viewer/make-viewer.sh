#!/usr/bin/env bash
# Builds a self-contained HTML walk viewer from an ode-runner trajectory.
#
# usage: samples/viewer/make-viewer.sh TRAJECTORY.tsv OUTPUT.html [BUILD_DIR]
#
#   BUILD_DIR       the build folder whose tools/tsv-select reads the table
#                   (default: build/ beside samples/)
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

[ $# -eq 2 ] || [ $# -eq 3 ] || die "usage: make-viewer.sh TRAJECTORY.tsv OUTPUT.html [BUILD_DIR]"
input=$1
output=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${3:-$here/../../build}
tsv_select=$build/tools/tsv-select
[ -x "$tsv_select" ] || die "$tsv_select: not found (build the project, or give its build folder)"
template=$here/viewer.html

[ -e "$input" ] || die "$input: cannot open (no such file)"
[ -f "$input" ] && [ -r "$input" ] || die "$input: cannot open (not a readable file)"
[ -r "$template" ] || die "$template: cannot open the page template"

[ ! -d "$output" ] || die "$output: cannot write (it is a folder)"
out_dir=$(dirname "$output")
[ -d "$out_dir" ] || die "$output: cannot write (no folder $out_dir)"
tmp=$(mktemp "$out_dir/.$(basename "$output").XXXXXX") || die "$output: cannot write in $out_dir"
data=$(mktemp) || die "cannot create a temporary file"
trap 'rm -f "$tmp" "$data" "$data.err"' EXIT

# Keeps only the columns the page uses, in a fixed order, so the embedded text
# is numbers and known names only (nothing that could end the <script> block);
# tsv-select refuses a missing column, a short row, a cell that is not a
# number and a time that does not increase.
columns=t_s
for link in body FL_thigh FL_shin FL_paw FR_thigh FR_shin FR_paw RL_thigh RL_shin RL_paw RR_thigh RR_shin RR_paw; do
  for part in x y z qw qx qy qz; do columns+=,${link}_$part; done
done
for kind in measured target; do
  for leg in FL FR RL RR; do
    for joint in hip knee ankle; do columns+=,${kind}_${leg}_${joint}_deg; done
  done
done
for leg in FL FR RL RR; do columns+=,bumper_$leg; done
"$tsv_select" --columns "$columns" --numbers --increasing t_s "$input" > "$data" 2> "$data.err" ||
  die "$(sed 's/^tsv-select: //' "$data.err")"
[ "$(wc -l < "$data")" -gt 1 ] || die "$input:1: no trajectory rows after the header"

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
