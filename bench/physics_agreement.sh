#!/usr/bin/env bash
# Does a faster physics configuration give the same answers? Walks the
# teacher column of the README's robustness table (15 conditions, N trials of
# S seconds each) once with the default physics and once with FLAGS, and
# prints per condition the survivals of both and the two-sided Fisher exact
# test on them. A run that stops with an error (a diverged simulation) is
# reported as such: it is not a fall, it is physics that broke.
#
#   bench/physics_agreement.sh TOOLS_DIR [--trials N] [--duration S] -- FLAGS...
# e.g. bench/physics_agreement.sh build/tools -- --paw-contact corners --motor-rows boxed --physics-step 0.005 --no-step-split
# (the default against the physics before it)
set -euo pipefail

tools=$1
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
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

conditions=(
  "none|" "push 3 N s|--push 3" "push 5 N s|--push 5" "push 7 N s|--push 7"
  "rough floor 2.5 mm|--floor-roughness 0.0025" "rough floor 5 mm|--floor-roughness 0.005"
  "rough floor 1 cm|--floor-roughness 0.01" "friction 0.4|--friction 0.4" "friction 0.2|--friction 0.2"
  "payload 3 kg|--payload 3" "payload 6 kg|--payload 6" "sensor noise 0.5 deg|--sensor-noise 0.5"
  "sensor noise 1 deg|--sensor-noise 1" "sensor noise 2 deg|--sensor-noise 2" "motors 50%|--motor-scale 0.5"
)

# One cell: "survived/trials mean_distance" or "diverged".
cell() {  # CONDITION_FLAGS EXTRA_FLAGS...
  local flags=$1
  shift
  # shellcheck disable=SC2086
  if ! "$tools/ode-runner" --controller ellipse --trials "$trials" --duration "$duration" $flags "$@" \
      --summary "$work/s.tsv" 2> "$work/err"; then
    echo "diverged"
    return
  fi
  awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { n++; if ($c["fell"] == 0) a++; d += $c["distance_m"] }
    END { printf "%d/%d %.2f\n", a, n, d / n }' "$work/s.tsv"
}

printf 'condition\tdefault\tdefault_m\tcandidate\tcandidate_m\tfisher_p\n'
for entry in "${conditions[@]}"; do
  label=${entry%%|*} flags=${entry#*|}
  read -r base base_m <<< "$(cell "$flags")"
  read -r new new_m <<< "$(cell "$flags" "$@")"
  printf '%s\t%s\t%s\t%s\t%s\t' "$label" "$base" "${base_m:-}" "$new" "${new_m:-}"
  # Two-sided Fisher exact test: the sum of the probabilities of all tables
  # with the same margins that are no more likely than the one observed.
  awk -v a="$base" -v b="$new" 'function lf(n,  s, i) { s = 0; for (i = 2; i <= n; i++) s += log(i); return s }
    function p(x) { return exp(lf(n1) - lf(x) - lf(n1 - x) + lf(n2) - lf(k - x) - lf(n2 - k + x) - lf(n1 + n2) + lf(k) + lf(n1 + n2 - k)) }
    BEGIN {
      if (a !~ /\// || b !~ /\//) { print "NA"; exit }
      split(a, x, "/"); split(b, y, "/"); n1 = x[2]; n2 = y[2]; k = x[1] + y[1]
      p0 = p(x[1]); s = 0
      for (i = (k > n2 ? k - n2 : 0); i <= (k < n1 ? k : n1); i++) if (p(i) <= p0 * (1 + 1e-9)) s += p(i)
      printf "%.3f\n", (s > 1 ? 1 : s)
    }'
done
