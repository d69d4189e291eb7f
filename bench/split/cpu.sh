#!/usr/bin/env bash
# CPU time (user + sys, from /usr/bin/time) of one render against the same render as N parts plus their merge, each
# process on one thread, run one after another and interleaved over several rounds so that load changes hit both sides.
# Usage: bash bench/split/cpu.sh [--rounds R] [--tasks N] [--split tiles|samples] SCENE.json [render options…]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
rounds=3 tasks=4 split=tiles
while [[ $# -gt 0 && $1 == --* ]]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --tasks) tasks=$2; shift 2 ;;
    --split) split=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
scene=$1; shift
"$root/xprimeray" --version >/dev/null   # builds Release once, outside the timings
# The parts are named after the single render (-o one.png): a part records the one-machine command line, output name
# included, so the merged PNG can equal the single render byte for byte.
# Timed runs start the built program directly: the launcher's source scan (and any rebuild) is not the renderer's cost.
x=(dotnet "$root/src/Cli/bin/Release/net10.0/xprimeray.dll")
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cpu() { /usr/bin/time -f "%U %S" -o "$work/t" "$@" >/dev/null 2>&1; awk '{ printf "%.3f", $1 + $2 }' "$work/t"; }
start=$(cpu "${x[@]}" render "$scene" -o "$work/tiny.png" --threads 1 -q --width 8 --height 8 --spp 1)
echo "# start-up: an 8x8 render of the same scene takes $start s CPU"
echo "round single_cpu_s parts_cpu_s merge_cpu_s ratio load1"
for ((r = 1; r <= rounds; r++)); do
  one=$(cpu "${x[@]}" render "$scene" -o "$work/one.png" --threads 1 -q "$@")
  rm -f "$work"/one.part*; parts=0
  for ((i = 0; i < tasks; i++)); do
    t=$(cpu "${x[@]}" render "$scene" -o "$work/one.png" --split "$split" --task-index "$i" --task-count "$tasks" --threads 1 -q "$@")
    parts=$(awk -v a="$parts" -v b="$t" 'BEGIN { printf "%.3f", a + b }')
  done
  merge=$(cpu "${x[@]}" merge "$work"/one.part*.json -o "$work/merged.png" -q)
  cmp -s "$work/one.png" "$work/merged.png" || { echo "merged PNG differs from the single render" >&2; exit 1; }
  ratio=$(awk -v p="$parts" -v m="$merge" -v o="$one" 'BEGIN { printf "%.3f", (p + m) / o }')
  echo "$r $one $parts $merge $ratio $(cut -d' ' -f1 /proc/loadavg)"
done
