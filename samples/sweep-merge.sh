#!/usr/bin/env bash
# Builds one table from the parts of a sweep, whichever machine or engine ran
# its jobs and in whatever order they finished.
#
#   samples/sweep-merge.sh SWEEP_DIR OUT.tsv
#
# A sweep is a folder with jobs.txt (one shell command per line, each writing
# one TSV file with a header) and parts.tsv, the manifest: a header whose first
# column is "part", then one row per job naming its result file (relative to
# SWEEP_DIR) and the labels its rows get (the manifest's other columns). OUT
# gets the parts' header once, plus the label columns, then every part's rows
# in the manifest's order. The column wall_seconds (how long a walk took on
# its machine) is left out, so that the same jobs give the same table, byte for
# byte, on any machine. A missing part or one with another header is an error
# (file:line: what is wrong) and OUT is not written.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: sweep-merge.sh SWEEP_DIR OUT.tsv" >&2; exit 1; }
sweep=$1 out=$2
manifest=$sweep/parts.tsv
[ -f "$manifest" ] || { echo "sweep-merge.sh: $manifest: no such file" >&2; exit 1; }
trap 'rm -f "$out.tmp"' EXIT
awk -F'\t' -v OFS='\t' -v sweep="$sweep" -v manifest="$manifest" '
function fail(message) { print message > "/dev/stderr"; failed = 1; exit 1 }
NR == 1 {
  if ($1 != "part") fail(manifest ":1: the first column must be \"part\" (near \"" $1 "\")")
  labels = NF - 1
  for (i = 2; i <= NF; i++) label_names = label_names OFS $i
  next
}
{
  if (NF != labels + 1) fail(manifest ":" NR ": " NF " columns where the header has " labels + 1 " (near \"" $0 "\")")
  tail = ""
  for (i = 2; i <= NF; i++) tail = tail OFS $i
  part = sweep "/" $1
  line = 0
  while ((status = (getline row < part)) > 0) {
    if (++line == 1) {
      if (header == "") {
        header = row; first = $1
        count = split(row, name, "\t")
        for (i = 1; i <= count; i++) keep[i] = name[i] != "wall_seconds"
        print joined(row) label_names
      } else if (row != header) {
        fail(part ":1: another header than " first "\x27s (near \"" substr(row, 1, 40) "\")")
      }
      continue
    }
    print joined(row) tail
  }
  if (status < 0) fail(manifest ":" NR ": " $1 " is missing (its job failed or has not run; its log is beside it)")
  if (line < 2) fail(part ":1: no rows")
  close(part)
}
function joined(row,   cells, n, i, text, sep) {
  n = split(row, cells, "\t")
  text = ""; sep = ""
  for (i = 1; i <= n; i++) if (keep[i]) { text = text sep cells[i]; sep = OFS }
  return text
}
END { if (!failed && NR < 2) fail(manifest ":1: no parts") }
' "$manifest" > "$out.tmp"
mv "$out.tmp" "$out"
