#!/usr/bin/env bash
# Does a faster physics configuration give the same answers? Walks the
# teacher column of the robustness table (every condition of ode-runner
# --list-conditions, N trials of S seconds each) once with the default physics
# and once with FLAGS, and prints per condition the survivals of both and the
# two-sided Fisher exact test on them (survival-table --agreement). A walk
# whose simulation diverges ends there and counts as a fall (ode-runner says
# so on stderr).
#
#   bench/physics_agreement.sh TOOLS_DIR [--trials N] [--duration S] -- FLAGS...
# e.g. bench/physics_agreement.sh build/tools -- --paw-contact corners --motor-rows boxed --physics-step 0.005 --no-step-split
# (the default against the physics before it)
set -euo pipefail

tools=$(cd "$1" && pwd)
shift
trials=20 duration=60
while [ $# -gt 0 ]; do
  case $1 in
    --trials) trials=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "physics_agreement.sh: unknown option $1" >&2; exit 1 ;;
  esac
done
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
flags=()
[ $# -eq 0 ] || flags=(--walk-flags "$(printf '%q ' "$@")")
trap 'rm -rf "$work"' EXIT

"$here/../samples/robustness.sh" "$tools" "$work/default" --column default=ellipse --trials "$trials" \
  --duration "$duration" 2> "$work/default.log" || { cat "$work/default.log" >&2; exit 1; }
"$here/../samples/robustness.sh" "$tools" "$work/candidate" --column candidate=ellipse --trials "$trials" \
  --duration "$duration" "${flags[@]}" 2> "$work/candidate.log" ||
  { cat "$work/candidate.log" >&2; exit 1; }
"$tools/survival-table" "$work/default/robustness.tsv" "$work/candidate/robustness.tsv" \
  --agreement default,candidate --tsv -
