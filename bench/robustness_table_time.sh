#!/usr/bin/env bash
# Wall time of the README's full robustness table: 15 conditions x 3 columns
# (teacher, paper nets, noise-trained nets) x 20 walks of 60 s, on this
# machine's cores, with the nets of a samples/paper.sh run.
#
#   bench/robustness_table_time.sh TOOLS_DIR PAPER_OUT_DIR [-- ODE_RUNNER_FLAGS...]
# e.g. bench/robustness_table_time.sh build/tools out
# ODE_RUNNER_FLAGS (say, the physics before) are added to every walk.
set -euo pipefail

tools=$(cd "$1" && pwd) paper=$2
shift 2
[ "${1:-}" = -- ] && shift
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
flags=()
[ $# -eq 0 ] || flags=(--walk-flags "$(printf '%q ' "$@")")
trap 'rm -rf "$work"' EXIT
nets=$(ls "$paper"/runs/paper-*/selected.net | tr '\n' ' ')
noise_nets=$(ls "$paper"/runs/noise-*/selected.net | tr '\n' ' ')
start=$(date +%s%N)
"$here/../samples/robustness.sh" "$tools" "$work/table" --trials 20 --duration 60 --nets "$nets" \
  --noise-nets "$noise_nets" "${flags[@]}" > /dev/null 2> "$work/log" ||
  { cat "$work/log" >&2; exit 1; }
tenths=$((($(date +%s%N) - start) / 100000000))
echo "full robustness table: $((tenths / 10)).$((tenths % 10)) s wall"
grep '^|' "$work/table/robustness.md"
