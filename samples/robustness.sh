#!/usr/bin/env bash
# Robustness table: survival (no fall) and walking (no fall, >= 90% of the
# undisturbed teacher's distance) under disturbances, for the half-ellipse
# teacher, the paper's nets and (optionally) nets trained on noisy inputs,
# side by side. Every walk is an ode-runner trial with its own seed.
#
#   samples/robustness.sh TOOLS_DIR OUT_DIR --nets "A.net B.net ..." \
#       [--noise-nets "C.net ..."] [--trials N] [--duration S] [--quick] \
#       [--only "LABEL,LABEL..."] [--walk-flags "FLAGS"] [--seed N] [--jobs N] [--jobs-only | --merge-only]
#   samples/robustness.sh TOOLS_DIR OUT_DIR --column NAME=WHAT [--column ...] ...
#
# Each column gets at least N trials: the ellipse N seeds, each net
# ceil(N / number of nets) seeds, from --seed (default 1) on. The default columns are ellipse (the
# teacher), paper (--nets) and noise (--noise-nets); --column NAME=WHAT
# (repeatable, in order) gives the columns instead: WHAT is a teacher
# (ellipse, reflex or terrain) or the nets' files, separated by spaces. Writes OUT_DIR/robustness.md (the table)
# and OUT_DIR/robustness.tsv (one row per walk: ode-runner's summary columns
# but wall_seconds, then condition and column). The conditions are
# ode-runner's robustness list (ode-runner --list-conditions robustness);
# --quick runs its short list,
# --only the conditions of those labels ("none,push 5 N s"). --walk-flags
# adds ode-runner options to every walk (say, another physics; not what the
# sweep sets: controller, nets, trials, seed, duration, condition).
#
# The walks are a sweep: OUT_DIR/robustness/sweep.tsv holds one part per
# (condition, column) (lib/control/sweep.h), jobs.txt one ode-runner --sweep
# command per part, each writing its own trial rows, and the parts are merged
# in table order (see sweep-merge --help). By default GNU
# parallel runs the jobs on this machine's cores (--jobs N: N at a time),
# showing its progress bar and the time left when stderr is a terminal.
# --jobs-only writes the job list and a Slurm array script (jobs.sbatch) and
# stops, for running the jobs elsewhere (README, "On a cluster");
# --merge-only then builds the tables from the parts.
set -euo pipefail

tools=$1 out=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
nets="" noise_nets="" trials=20 duration=120 quick=0 only="" jobs="" mode=all walk_flags="" seed=1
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
    --walk-flags) walk_flags=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --jobs-only) mode=jobs; shift ;;
    --merge-only) mode=merge; shift ;;
    *) echo "robustness.sh: unknown option $1" >&2; exit 1 ;;
  esac
done
case $seed in ''|*[!0-9]*) echo "robustness.sh: --seed: a whole number, not \"$seed\"" >&2; exit 1 ;; esac
if [ ${#columns[@]} -eq 0 ]; then
  [ "$mode" = merge ] || [ -n "$nets" ] || { echo "robustness.sh: --nets is required" >&2; exit 1; }
  columns=("ellipse=ellipse" "paper=$nets")
  [ -z "$noise_nets" ] || columns+=("noise=$noise_nets")
fi
mkdir -p "$out/robustness"
out=$(cd "$out" && pwd)
sweep=$out/robustness

mapfile -t conditions < <("$tools/ode-runner" --list-conditions "$([ "$quick" = 1 ] && echo quick || echo robustness)")
# (ode-runner refuses an unknown label when it reads the sweep.)
[ -z "$only" ] || IFS=, read -r -a conditions <<< "$only"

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

# The sweep (lib/control/sweep.h: one part per (condition, column), its
# walks on one core; the engine that runs the list decides how many at once),
# the job list (one ode-runner per part) and the manifest that labels each
# part for the merge. Each job starts in this folder, so that the nets keep
# the names they were given here (the table's controller column).
write_jobs() {
  local start runner label spec column what nets part job=0
  start="cd$(absolute "$PWD") &&"
  runner=$(absolute "$tools/ode-runner")
  rm -rf "$sweep/parts"
  mkdir -p "$sweep/parts"
  printf 'part\tcondition\tcontroller\tnets\ttrials\tseed\tduration\tcontext_init\n' > "$sweep/sweep.tsv.tmp"
  printf 'part\tcondition\tcolumn\n' > "$sweep/parts.tsv.tmp"
  for label in "${conditions[@]}"; do
    for spec in "${columns[@]}"; do
      column=${spec%%=*} what=${spec#*=}
      job=$((job + 1))
      part=$(printf %04d "$job")
      case $what in
        ellipse|reflex|terrain) printf '%s\t%s\t%s\t\t%s\t%s\t%s\tfile\n' "$part" "$label" "$what" "$trials" "$seed" "$duration" ;;
        # Each net ceil(trials / nets) seeds, so that the column has at least $trials.
        *) read -r -d '' -a nets <<< "$what" || true
           printf '%s\t%s\tnet\t%s\t%s\t%s\t%s\t0.2\n' "$part" "$label" "${nets[*]}" \
             "$(( (trials + ${#nets[@]} - 1) / ${#nets[@]} ))" "$seed" "$duration" ;;
      esac >> "$sweep/sweep.tsv.tmp"
      printf 'parts/%s.tsv\t%s\t%s\n' "$part" "$label" "$column" >> "$sweep/parts.tsv.tmp"
    done
  done
  mv "$sweep/sweep.tsv.tmp" "$sweep/sweep.tsv"
  "$tools/ode-runner" --sweep "$sweep/sweep.tsv" --list-parts > "$sweep/names.tmp"
  while read -r part; do
    echo "$start${runner} --sweep$(absolute "$sweep/sweep.tsv") --part$(quoted "$part")${walk_flags:+ $walk_flags} --threads 1" \
         "--summary$(absolute "$sweep/parts/$part.tsv") 2>$(absolute "$sweep/parts/$part.log")"
  done < "$sweep/names.tmp" > "$sweep/jobs.txt.tmp"
  rm "$sweep/names.tmp"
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
{ read -r _; IFS=$'\t' read -r trials duration; } < "$sweep/settings.tsv"
"$tools/sweep-merge" "$sweep" "$tsv"

# The table's names of the columns it has, and the open-loop teacher's note.
labels=() note=()
for spec in "${columns[@]}"; do
  case ${spec%%=*} in
    ellipse) labels+=(--label "ellipse=half-ellipse teacher")
             note=(--note "The teacher is open loop: sensor noise does not reach it.") ;;
    paper) labels+=(--label "paper=paper nets") ;;
    noise) labels+=(--label "noise=nets trained with input noise") ;;
    reflex) labels+=(--label "reflex=reflex teacher") ;;
  esac
done
"$tools/survival-table" "$tsv" --counts-md "$out/robustness.md" --duration "$duration" --trials "$trials" \
  "${labels[@]}" "${note[@]}"
echo "robustness table: $out/robustness.md" >&2
