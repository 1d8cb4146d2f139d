#!/usr/bin/env bash
# Robustness table: survival (no fall) and walking (no fall, >= 90% of the
# undisturbed teacher's distance) under disturbances, for the half-ellipse
# teacher, the paper's nets and (optionally) nets trained on noisy inputs,
# side by side. Every walk is an ode-runner trial with its own seed.
#
#   samples/robustness.sh TOOLS_DIR OUT_DIR --nets "A.net B.net ..." \
#       [--noise-nets "C.net ..."] [--trials N] [--duration S] [--quick]
#
# Each column gets at least N trials: the ellipse N seeds, each net
# ceil(N / number of nets) seeds. Writes OUT_DIR/robustness.md (the table)
# and OUT_DIR/robustness.tsv (one row per walk, ode-runner's summary columns
# plus condition and column). --quick runs a shorter list of conditions.
set -euo pipefail

tools=$1 out=$2
shift 2
nets="" noise_nets="" trials=20 duration=120 quick=0
while [ $# -gt 0 ]; do
  case $1 in
    --nets) nets=$2; shift 2 ;;
    --noise-nets) noise_nets=$2; shift 2 ;;
    --trials) trials=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --quick) quick=1; shift ;;
    *) echo "robustness.sh: unknown option $1" >&2; exit 1 ;;
  esac
done
[ -n "$nets" ] || { echo "robustness.sh: --nets is required" >&2; exit 1; }
mkdir -p "$out/robustness"

conditions=(
  "none|"
  "push 3 N s|--push 3" "push 5 N s|--push 5" "push 7 N s|--push 7"
  "rough floor 2.5 mm|--floor-roughness 0.0025" "rough floor 5 mm|--floor-roughness 0.005"
  "rough floor 1 cm|--floor-roughness 0.01"
  "friction 0.4|--friction 0.4" "friction 0.2|--friction 0.2"
  "payload 3 kg|--payload 3" "payload 6 kg|--payload 6"
  "sensor noise 0.5 deg|--sensor-noise 0.5" "sensor noise 1 deg|--sensor-noise 1"
  "sensor noise 2 deg|--sensor-noise 2"
  "motors 50%|--motor-scale 0.5"
)
if [ "$quick" = 1 ]; then
  conditions=("none|" "push 5 N s|--push 5" "rough floor 5 mm|--floor-roughness 0.005"
              "friction 0.4|--friction 0.4" "payload 6 kg|--payload 6" "sensor noise 1 deg|--sensor-noise 1")
fi

per_net() {  # trials per net so that the column has at least $trials
  local count=$#
  echo $(( (trials + count - 1) / count ))
}

tsv=$out/robustness.tsv
# An interrupt leaves no temporary table behind and ends the script by the
# signal (the finished tables and per-column summaries stay).
interrupted() {
  rm -f "$tsv.tmp" "$out/robustness.md.tmp"
  echo "robustness.sh: interrupted; $tsv not written" >&2
  trap - "$1"
  kill -s "$1" $$
}
trap 'interrupted INT' INT
trap 'interrupted TERM' TERM
: > "$tsv.tmp"
index=0
for entry in "${conditions[@]}"; do
  label=${entry%%|*} flags=${entry#*|}
  index=$((index + 1))
  for column in ellipse paper noise; do
    case $column in
      ellipse) args="--controller ellipse --trials $trials" ;;
      paper) args="$nets --trials $(per_net $nets) --context-init 0.2" ;;
      noise) [ -n "$noise_nets" ] || continue
             args="$noise_nets --trials $(per_net $noise_nets) --context-init 0.2" ;;
    esac
    summary=$out/robustness/$index-$column.tsv
    # shellcheck disable=SC2086
    "$tools/ode-runner" $args --duration "$duration" $flags --summary "$summary" 2> "$summary.log"
    header=1
    [ -s "$tsv.tmp" ] && header=0
    awk -v c="$label" -v k="$column" -v header=$header 'BEGIN { FS = OFS = "\t" }
      NR == 1 { if (header) print $0, "condition", "column"; next }
      { print $0, c, k }' "$summary" >> "$tsv.tmp"
  done
done
mv "$tsv.tmp" "$tsv"

awk -F'\t' -v trials="$trials" -v duration="$duration" -v with_noise="$([ -n "$noise_nets" ] && echo 1 || echo 0)" '
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
  c = $col["condition"]; k = $col["column"]
  if (!(c in seen)) { seen[c] = 1; order[++n] = c }
  runs[c, k]++
  if ($col["fell"] == 0) alive[c, k]++
  if ($col["walks"] == 1) walking[c, k]++
  dist[c, k] += $col["distance_m"]
}
function cell(c, k) {
  if (!runs[c, k]) return "—"
  return sprintf("%d/%d (%d/%d), %.1f m", alive[c, k] + 0, runs[c, k], walking[c, k] + 0, runs[c, k], dist[c, k] / runs[c, k])
}
END {
  printf "Survival (no fall) and, in brackets, walking (no fall and at least 90%% of the undisturbed teacher\x27s\n"
  printf "distance), then the mean distance; %g s walks, at least %d trials per column.\n\n", duration, trials
  head = "| disturbance | half-ellipse teacher | paper nets |"; rule = "| --- | --- | --- |"
  if (with_noise) { head = head " nets trained with input noise |"; rule = rule " --- |" }
  print head; print rule
  for (i = 1; i <= n; i++) {
    c = order[i]
    line = "| " c " | " cell(c, "ellipse") " | " cell(c, "paper") " |"
    if (with_noise) line = line " " cell(c, "noise") " |"
    print line
  }
  print ""
  print "The teacher is open loop: sensor noise does not reach it."
}' "$tsv" > "$out/robustness.md.tmp"
mv "$out/robustness.md.tmp" "$out/robustness.md"
echo "robustness table: $out/robustness.md" >&2
