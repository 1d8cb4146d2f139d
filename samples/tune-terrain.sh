#!/usr/bin/env bash
# How the terrain teacher was tuned (docs/terrain.md): one controller's walks
# of 60 s on tuning seeds 1..N (N <= 100: terrain.sh keeps 1-100 for tuning,
# apart from every seed it walks), under named conditions, one line each:
# survived, crossed (the trials TSV's column) and mean distance.
#
#   samples/tune-terrain.sh BUILD_DIR N "CONDITION,CONDITION,..." CONTROLLER [ode-runner options...]
#   e.g. samples/tune-terrain.sh build 16 "none,stairs 4 cm,ramp 10 deg" terrain --terrain-roll-gain 0.2
set -euo pipefail
if [ $# -lt 4 ]; then
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
build=$1 n=$2 conditions=$3 controller=$4
shift 4
if ! [ "$n" -ge 1 ] 2> /dev/null || [ "$n" -gt 100 ]; then
  echo "tune-terrain.sh: N must be 1..100 (the tuning seeds), not $n" >&2
  exit 2
fi
flags=()
IFS=, read -ra names <<< "$conditions"
for c in "${names[@]}"; do flags+=(--condition "$c"); done
# The walks first, so that a refused option stops here with ode-runner's line.
walks=$("$build/tools/ode-runner" --controller "$controller" "$@" "${flags[@]}" --trials "$n" --seed 1 --duration 60 \
  --summary - 2> /dev/null) || { "$build/tools/ode-runner" --controller "$controller" "$@" --duration 0.1 > /dev/null; exit 1; }
printf '%s\n' "$walks" |
  awk -F'\t' -v n="$n" -v conditions="$conditions" '
    BEGIN { split(conditions, name, ",") }
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    {
      k = int((NR - 2) / n) + 1
      trials[k]++; distance[k] += $col["distance_m"]
      if ($col["fell"] == 0) survived[k]++
      if ($col["crossed"] == 1) crossed[k]++
    }
    END {
      for (k = 1; k <= length(name); k++)
        printf "%-18s survived %3d/%d  crossed %3s  mean distance %.2f m\n", name[k], survived[k], trials[k],
          (name[k] ~ /stairs|ramp/ ? crossed[k] + 0 : "-"), distance[k] / trials[k]
    }'
