#!/usr/bin/env bash
# snns-train against SNNS 4.3's batchman on the three feed-forward programs
# of golden/train-ff/TIMINGS.md (the programs are in its timing/ folder):
# each run must end with SNNS's last SSE (%g of the log's last row), then
# the median of RUNS wall times (and CPU times: user + sys) is compared with
# SNNS's wall time, with connection updates per second (connections ×
# patterns × cycles / time) for both. Run on demand, not by ctest:
#
#   bench/snns_train_timing.sh BUILD [RUNS]     e.g. bench/snns_train_timing.sh build 5
set -euo pipefail

build=${1:?usage: snns_train_timing.sh BUILD [RUNS]}
runs=${2:-5}
tool=$build/tools/snns-train
[ -x "$tool" ] || { echo "snns_train_timing.sh: $tool not found (build the snns-train target)" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
corpus=$here/../../shared/snns-corpus
timings=$here/../../shared/golden/train-ff/TIMINGS.md
[ -d "$corpus" ] && [ -f "$timings" ] || { echo "snns_train_timing.sh: $corpus or $timings missing" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name|net|patterns|learning function|parameters|cycles|shuffle seed (empty: none)|SNNS's seconds|connections|patterns
programs=(
  "font.bat|font_untrained.net|font.pat|BackpropMomentum|0.1 0.9 0.1 0.0|1000|8|2.31|4752|150"
  "nettalk.bat|nettalk.net|nettalk.pat|Std_Backpropagation|0.1 0.1|100|4|1.47|27480|200"
  "letters.bat|letters_untrained.net|letters.pat|Rprop|0.1 50 4|20000||0.85|610|26"
)

# SNNS's last SSE for a program, from TIMINGS.md's table.
snns_sse() { grep "timing/$1" "$timings" | awk -F'|' '{gsub(/ /, "", $7); print $7}'; }

printf '%-12s %11s %8s %6s %9s %9s %9s %7s %7s %11s %11s\n' program connections patterns cycles "SNNS s" "ours s" "ours CPU" ratio "CPU x" "SNNS CUPS" "our CUPS"
status=0
for entry in "${programs[@]}"; do
  IFS='|' read -r name net pat func params cycles seed snns_s conns npat <<<"$entry"
  args=(--net "$corpus/$net" --patterns "$corpus/$pat" --learn-func "$func" --cycles "$cycles" --quiet
        --log "$work/log.tsv" -o "$work/out.net")
  read -r -a p <<<"$params"
  args+=(--learn-params "${p[@]}")
  [ -n "$seed" ] && args+=(--shuffle --seed "$seed")
  walls=() cpus=()
  for ((r = 0; r < runs; r++)); do
    rm -f "$work/log.tsv"
    # bash's time: wall, user, sys in seconds.
    t=$( { TIMEFORMAT='%R %U %S'; time "$tool" "${args[@]}" >/dev/null; } 2>&1 )
    read -r wall user sys <<<"$t"
    walls+=("$wall")
    cpus+=("$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')")
    last=$(tail -n 1 "$work/log.tsv" | awk '{ printf "%g", $2 }')
    want=$(snns_sse "$name")
    if [ "$last" != "$want" ]; then
      echo "$name: last SSE $last, SNNS's $want" >&2
      status=1
    fi
  done
  median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
  wall=$(median "${walls[@]}")
  cpu=$(median "${cpus[@]}")
  awk -v n="$name" -v c="$conns" -v p="$npat" -v k="$cycles" -v s="$snns_s" -v w="$wall" -v u="$cpu" 'BEGIN {
    work = c * p * k
    printf "%-12s %11d %8d %6d %9.2f %9.3f %9.3f %6.1fx %6.1fx %11.3g %11.3g\n", n, c, p, k, s, w, u, s / w, s / u, work / s, work / w
  }'
done
exit $status
