#!/usr/bin/env bash
# Robustness table: survival (no fall) and walking (no fall, >= 90% of the
# undisturbed teacher's distance) under disturbances, for the half-ellipse
# teacher, the paper's nets and (optionally) nets trained on noisy inputs,
# side by side. Every walk is an ode-runner trial with its own seed.
#
#   samples/robustness.sh TOOLS_DIR OUT_DIR --nets "A.net B.net ..." \
#       [--noise-nets "C.net ..."] [--trials N] [--duration S] [--quick] \
#       [--only "LABEL,LABEL..."] [--jobs N] [--jobs-only | --merge-only]
#   samples/robustness.sh TOOLS_DIR OUT_DIR --column NAME=WHAT [--column ...] ...
#
# Each column gets at least N trials: the ellipse N seeds, each net
# ceil(N / number of nets) seeds. The default columns are ellipse (the
# teacher), paper (--nets) and noise (--noise-nets); --column NAME=WHAT
# (repeatable, in order) gives the columns instead: WHAT is a teacher
# (ellipse or reflex) or the nets' files, separated by spaces. Writes OUT_DIR/robustness.md (the table)
# and OUT_DIR/robustness.tsv (one row per walk: ode-runner's summary columns
# but wall_seconds, then condition and column). --quick runs a shorter list
# of conditions, --only the conditions of those labels ("none,push 5 N s").
#
# The walks are a sweep (see samples/sweep-merge.sh): OUT_DIR/robustness/
# jobs.txt holds one ode-runner command per (condition, column), each writing
# its own part, and the parts are merged in table order. By default GNU
# parallel runs the jobs on this machine's cores (--jobs N: N at a time),
# showing its progress bar and the time left when stderr is a terminal.
# --jobs-only writes the job list and a Slurm array script (jobs.sbatch) and
# stops, for running the jobs elsewhere (README, "On a cluster");
# --merge-only then builds the tables from the parts.
set -euo pipefail

tools=$1 out=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
nets="" noise_nets="" trials=20 duration=120 quick=0 only="" jobs="" mode=all
columns=()
while [ $# -gt 0 ]; do
  case $1 in
    --nets) nets=$2; shift 2 ;;
    --noise-nets) noise_nets=$2; shift 2 ;;
    --column) columns+=("$2"); shift 2 ;;
    --trials) trials=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --quick) quick=1; shift ;;
    --only) only=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --jobs-only) mode=jobs; shift ;;
    --merge-only) mode=merge; shift ;;
    *) echo "robustness.sh: unknown option $1" >&2; exit 1 ;;
  esac
done
if [ ${#columns[@]} -eq 0 ]; then
  [ "$mode" = merge ] || [ -n "$nets" ] || { echo "robustness.sh: --nets is required" >&2; exit 1; }
  columns=("ellipse=ellipse" "paper=$nets")
  [ -z "$noise_nets" ] || columns+=("noise=$noise_nets")
fi
mkdir -p "$out/robustness"
out=$(cd "$out" && pwd)
sweep=$out/robustness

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
if [ -n "$only" ]; then
  chosen=()
  IFS=, read -r -a wanted <<< "$only"
  for label in "${wanted[@]}"; do
    found=""
    for entry in "${conditions[@]}"; do [ "${entry%%|*}" = "$label" ] && found=$entry; done
    [ -n "$found" ] || { echo "robustness.sh: --only: no condition \"$label\"" >&2; exit 1; }
    chosen+=("$found")
  done
  conditions=("${chosen[@]}")
fi

per_net() {  # trials per net so that the column has at least $trials
  local count=$#
  echo $(( (trials + count - 1) / count ))
}

# Words quoted for the shell, paths made absolute: a job line runs as it is
# on any host that sees the same folders at the same paths.
quoted() { printf ' %q' "$@"; }
absolute() {
  local path
  for path in "$@"; do
    case $path in /*) ;; *) path=$PWD/$path ;; esac
    quoted "$path"
  done
}

# The job list, one ode-runner per (condition, column) on one core (the
# engine that runs the list decides how many at once), and the manifest that
# labels each part for the merge. Each job starts in this folder, so that the
# nets keep the names they were given here (the table's controller column).
write_jobs() {
  local start runner entry label flags spec column what args part job=0
  start="cd$(absolute "$PWD") &&"
  runner=$(absolute "$tools/ode-runner")
  rm -rf "$sweep/parts"
  mkdir -p "$sweep/parts"
  : > "$sweep/jobs.txt.tmp"
  printf 'part\tcondition\tcolumn\n' > "$sweep/parts.tsv.tmp"
  for entry in "${conditions[@]}"; do
    label=${entry%%|*} flags=${entry#*|}
    for spec in "${columns[@]}"; do
      column=${spec%%=*} what=${spec#*=}
      case $what in
        ellipse|reflex) args="--controller $what --trials $trials" ;;
        # shellcheck disable=SC2086
        *) args="$(quoted $what) --trials $(per_net $what) --context-init 0.2" ;;
      esac
      job=$((job + 1))
      part=parts/$(printf %04d "$job")
      echo "$start${runner} ${args# } --duration $duration${flags:+ $flags} --threads 1" \
           "--summary$(absolute "$sweep/$part.tsv") 2>$(absolute "$sweep/$part.log")" >> "$sweep/jobs.txt.tmp"
      printf '%s\t%s\t%s\n' "$part.tsv" "$label" "$column" >> "$sweep/parts.tsv.tmp"
    done
  done
  printf 'trials\tduration\n%s\t%s\n' "$trials" "$duration" > "$sweep/settings.tsv"
  mv "$sweep/parts.tsv.tmp" "$sweep/parts.tsv"
  mv "$sweep/jobs.txt.tmp" "$sweep/jobs.txt"
  "$here/sweep-sbatch.sh" "$sweep"
}

# The jobs on this machine's cores through GNU parallel, the engine of the
# ssh recipe too. On a terminal its bar shows "percent done:left=time left"
# and is blanked at the end; elsewhere nothing. It runs in the background and
# is waited for, so that a signal to this script reaches its trap at once
# (bash would run it only after a foreground parallel, and all its jobs,
# ended); the trap passes it on as SIGINT, on which parallel stops its jobs
# at once (a background job starts with SIGINT ignored: env restores it).
runner_pid=""
run_jobs() {
  local progress=() status=0
  [ -t 2 ] && progress=(--bar)
  env --default-signal=INT parallel ${jobs:+-j "$jobs"} --halt soon,fail=1 --joblog "$sweep/joblog.tsv" "${progress[@]}" \
    < "$sweep/jobs.txt" &
  runner_pid=$!
  wait "$runner_pid" || status=$?
  runner_pid=""
  [ -t 2 ] && printf '\r%*s\r' "$(tput cols 2> /dev/null || echo 80)" '' >&2
  if [ "$status" != 0 ]; then
    awk -F'\t' 'NR > 1 && $7 != 0 { print "robustness.sh: job " $1 " failed (exit " $7 "): " $9 }' \
      "$sweep/joblog.tsv" >&2
    exit 1
  fi
}

tsv=$out/robustness.tsv
# An interrupt leaves no temporary file behind and ends the script by the
# signal (the finished parts stay).
interrupted() {
  if [ -n "$runner_pid" ]; then
    kill -INT "$runner_pid" 2> /dev/null || true
    wait "$runner_pid" || true
  fi
  rm -f "$tsv.tmp" "$out/robustness.md.tmp" "$sweep"/*.tmp
  echo "robustness.sh: interrupted; $tsv not written" >&2
  trap - "$1"
  kill -s "$1" $$
}
trap 'interrupted INT' INT
trap 'interrupted TERM' TERM

if [ "$mode" != merge ]; then
  write_jobs
  if [ "$mode" = jobs ]; then
    cat >&2 <<NEXT
robustness.sh: $(wc -l < "$sweep/jobs.txt") jobs in $sweep/jobs.txt; run them with one of
  parallel < $sweep/jobs.txt
  parallel --sshloginfile HOSTS < $sweep/jobs.txt
  sbatch --wait $sweep/jobs.sbatch
then build the tables: $0 $tools $out --merge-only
NEXT
    exit 0
  fi
  command -v parallel > /dev/null || { echo "robustness.sh: GNU parallel is missing (Debian package parallel)" >&2; exit 1; }
  run_jobs
fi
[ -f "$sweep/settings.tsv" ] || { echo "robustness.sh: $sweep/settings.tsv: no such file (write the jobs first)" >&2; exit 1; }
trials=$(awk -F'\t' 'NR == 2 { print $1 }' "$sweep/settings.tsv")
duration=$(awk -F'\t' 'NR == 2 { print $2 }' "$sweep/settings.tsv")
"$here/sweep-merge.sh" "$sweep" "$tsv"

awk -F'\t' -v trials="$trials" -v duration="$duration" '
BEGIN { title["ellipse"] = "half-ellipse teacher"; title["paper"] = "paper nets"
        title["noise"] = "nets trained with input noise"; title["reflex"] = "reflex teacher" }
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
  c = $col["condition"]; k = $col["column"]
  if (k == "ellipse") with_ellipse = 1
  if (!(c in seen)) { seen[c] = 1; order[++n] = c }
  if (!(k in known)) { known[k] = 1; kinds[++m] = k }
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
  head = "| disturbance |"; rule = "| --- |"
  for (j = 1; j <= m; j++) { head = head " " ((kinds[j] in title) ? title[kinds[j]] : kinds[j]) " |"; rule = rule " --- |" }
  print head; print rule
  for (i = 1; i <= n; i++) {
    c = order[i]
    line = "| " c " |"
    for (j = 1; j <= m; j++) line = line " " cell(c, kinds[j]) " |"
    print line
  }
  if (with_ellipse) { print ""; print "The teacher is open loop: sensor noise does not reach it." }
}' "$tsv" > "$out/robustness.md.tmp"
mv "$out/robustness.md.tmp" "$out/robustness.md"
echo "robustness table: $out/robustness.md" >&2
