#!/usr/bin/env bash
# snns-batch against SNNS 4.3's batchman: the training programs of
# golden/train-ff/timing/ (run in a temporary folder holding the corpus files
# they load), the golden batchman `paper` program, and the start-up time of a
# program that only prints. Each run's output must be SNNS's (the timing
# programs' last line as TIMINGS.md gives it; paper's whole -q stdout); the
# table has the median wall time of RUNS runs against SNNS's figure from
# golden/train-ff/TIMINGS.md and golden/batchman/TIMINGS.md. Run on demand,
# not by ctest:
#
#   bench/snns_batch_timing.sh BUILD [RUNS]     e.g. bench/snns_batch_timing.sh build 5
set -euo pipefail

build=${1:?usage: snns_batch_timing.sh BUILD [RUNS]}
runs=${2:-5}
tool=$build/tools/snns-batch
[ -x "$tool" ] || { echo "snns_batch_timing.sh: $tool not found (build the snns-batch target)" >&2; exit 1; }
tool=$(cd "$(dirname "$tool")" && pwd)/snns-batch
here=$(cd "$(dirname "$0")" && pwd)
shared=$here/../../shared
corpus=$shared/snns-corpus
timing=$shared/golden/train-ff/timing
ff_timings=$shared/golden/train-ff/TIMINGS.md
paper=$shared/golden/batchman/paper
[ -d "$corpus" ] && [ -d "$timing" ] && [ -d "$paper" ] || { echo "snns_batch_timing.sh: $shared incomplete" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# Wall time of `snns-batch -q -f PROGRAM` in FOLDER, RUNS times; the output
# of the last run in $work/out.txt. Prints the median.
time_program() {  # FOLDER PROGRAM
  local walls=() t
  for ((r = 0; r < runs; r++)); do
    t=$( { TIMEFORMAT='%R'; time (cd "$1" && "$tool" -q -f "$2" > "$work/out.txt"); } 2>&1 )
    walls+=("$t")
  done
  median "${walls[@]}"
}

status=0
printf '%-16s %10s %10s %8s  %s\n' program "SNNS s" "ours s" ratio output
row() {  # NAME SNNS_SECONDS OURS_SECONDS VERDICT
  awk -v n="$1" -v s="$2" -v w="$3" -v v="$4" 'BEGIN { printf "%-16s %10.4f %10.4f %7.1fx  %s\n", n, s, w, s / w, v }'
}

# The training programs: the corpus files they name, and SNNS's last line.
for bat in "$timing"/*.bat; do
  name=$(basename "$bat")
  dir=$work/$name.d
  mkdir -p "$dir"
  for f in $(grep -o '"[^"]*\.\(net\|pat\)"' "$bat" | tr -d '"'); do cp "$corpus/$f" "$dir/"; done
  wall=$(time_program "$dir" "$bat")
  snns_s=$(grep "timing/$name" "$ff_timings" | awk -F'|' '{ gsub(/[ s]/, "", $6); print $6 }')
  want=$(grep "timing/$name" "$ff_timings" | awk -F'|' '{ gsub(/ /, "", $7); print $7 }')
  got=$(tail -n 1 "$work/out.txt" | awk '{ print $2 }')
  verdict="SSE $got"
  if [ "$got" != "$want" ]; then verdict="SSE $got, SNNS's $want: DIFFERENT"; status=1; fi
  row "$name" "$snns_s" "$wall" "$verdict"
done

# The golden paper program: its whole -q output must be batchman's.
dir=$work/paper.d
cp -r "$paper" "$dir"
chmod -R u+w "$dir"
wall=$(time_program "$dir" "$dir/run.bat")
if cmp -s "$work/out.txt" "$paper/expected/stdout-q.txt"; then verdict="stdout as SNNS's"; else verdict="stdout DIFFERENT"; status=1; fi
row paper 0.208 "$wall" "$verdict"

# Start-up: a program that only prints (batchman: about 1.2 ms). One run is
# shorter than a subshell's fork, so 200 runs are timed in one loop.
printf 'print("hello")\n' > "$work/hello.bat"
loops=()
for ((r = 0; r < runs; r++)); do
  t=$( { TIMEFORMAT='%R'; time (cd "$work" && for ((k = 0; k < 200; k++)); do "$tool" -q -f hello.bat; done > "$work/out.txt"); } 2>&1 )
  loops+=("$(awk -v t="$t" 'BEGIN { print t / 200 }')")
done
wall=$(median "${loops[@]}")
if [ "$(sort -u "$work/out.txt")" = hello ]; then verdict="prints hello"; else verdict="output DIFFERENT"; status=1; fi
row start-up 0.0012 "$wall" "$verdict"
exit $status
