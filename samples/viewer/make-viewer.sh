#!/usr/bin/env bash
# Builds a self-contained HTML walk viewer from an ode-runner trajectory.
#
# usage: samples/viewer/make-viewer.sh [--floor FLOOR.tsv] TRAJECTORY.tsv OUTPUT.html [BUILD_DIR]
#
#   BUILD_DIR       the build folder whose tools/tsv-select reads the table
#                   (default: build/ beside samples/)
#   TRAJECTORY.tsv  written by `ode-runner --record FILE` (columns documented in
#                   lib/control/trajectory.h); its kick columns, when it has
#                   them, mark each kick
#   --floor FILE    the same walk's `ode-runner --record-floor FILE` (columns in
#                   lib/control/floor_tsv.h): the stairs, ramp and rough-floor
#                   boxes are drawn under the robot; without it, a flat floor
#   OUTPUT.html     one page, no network access needed: side and top view of the
#                   robot's boxes and the floor's, play/pause, speed, time slider,
#                   a timeline with each kick, and bumper and joint-angle traces
#                   of a window around the current time. Open it in any browser.
#
# The page reads its URL fragment, e.g.
# page.html#t=5.0&paused&leg=RL&speed=2&window=8 (window: the traces' half
# width in s, or all), and keeps a hidden machine-readable line in
# <pre id="probe"> (time label, body position, pixels drawn in the body's
# region and by the floor, the traces' window, the kick shown) for tests.
#
# Bad input (missing file, no header, missing column, short row, text where a
# number belongs, time not increasing) gives one line on stderr,
# `file:line: what is wrong (near "text")`, exit status 1 and no output file.
set -euo pipefail

die() { echo "$*" >&2; exit 1; }

usage="usage: make-viewer.sh [--floor FLOOR.tsv] TRAJECTORY.tsv OUTPUT.html [BUILD_DIR]"
floor=
args=()
while [ $# -gt 0 ]; do
  case $1 in
    --floor) [ $# -ge 2 ] || die "$usage"; floor=$2; shift 2 ;;
    --floor=*) floor=${1#--floor=}; shift ;;
    -*) die "$usage" ;;
    *) args+=("$1"); shift ;;
  esac
done
set -- "${args[@]+"${args[@]}"}"
[ $# -eq 2 ] || [ $# -eq 3 ] || die "$usage"
input=$1
output=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${3:-$here/../../build}
tsv_select=$build/tools/tsv-select
[ -x "$tsv_select" ] || die "$tsv_select: not found (build the project, or give its build folder)"
template=$here/viewer.html

[ -e "$input" ] || die "$input: cannot open (no such file)"
[ -f "$input" ] && [ -r "$input" ] || die "$input: cannot open (not a readable file)"
if [ -n "$floor" ]; then
  [ -e "$floor" ] || die "$floor: cannot open (no such file)"
  [ -f "$floor" ] && [ -r "$floor" ] || die "$floor: cannot open (not a readable file)"
fi
[ -r "$template" ] || die "$template: cannot open the page template"

[ ! -d "$output" ] || die "$output: cannot write (it is a folder)"
out_dir=$(dirname "$output")
[ -d "$out_dir" ] || die "$output: cannot write (no folder $out_dir)"
tmp=$(mktemp "$out_dir/.$(basename "$output").XXXXXX") || die "$output: cannot write in $out_dir"
data=$(mktemp) || die "cannot create a temporary file"
trap 'rm -f "$tmp" "$data" "$data.err" "$data.floor"' EXIT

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
# Trajectories recorded before the kick columns existed are still read, without kicks.
header=$'\t'$(head -n 1 "$input")$'\t'
case $header in *$'\t'kick$'\t'*) columns+=,kick,kick_dv_x_mps,kick_dv_z_mps ;; esac
"$tsv_select" --columns "$columns" --numbers --increasing t_s "$input" > "$data" 2> "$data.err" ||
  die "$(sed 's/^tsv-select: //' "$data.err")"
[ "$(wc -l < "$data")" -gt 1 ] || die "$input:1: no trajectory rows after the header"
# The floor's boxes likewise, numbers only; a header alone is a flat floor.
: > "$data.floor"
if [ -n "$floor" ]; then
  "$tsv_select" --columns x_m,y_m,z_m,size_x_m,size_y_m,size_z_m,angle_deg --numbers "$floor" > "$data.floor" 2> "$data.err" ||
    die "$(sed 's/^tsv-select: //' "$data.err")"
fi

# The file name goes into the page title, HTML-escaped.
title=$(basename "$input" | sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' -e 's/"/\&quot;/g')
awk -v data="$data" -v floor="$data.floor" -v title="$title" '
  /@TRAJECTORY@/ { while ((getline row < data) > 0) print row; next }
  /@FLOOR@/ { while ((getline row < floor) > 0) print row; next }
  {
    # index/substr rather than gsub: "&" in the title is literal here.
    rest = $0; out = ""
    while ((i = index(rest, "@SOURCE@")) > 0) { out = out substr(rest, 1, i - 1) title; rest = substr(rest, i + 8) }
    print out rest
  }
' "$template" > "$tmp" || die "$output: cannot write"
chmod 644 "$tmp"
mv -f "$tmp" "$output"
