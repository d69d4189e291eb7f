#!/usr/bin/env bash
# Wormhole-atlas cost (issue 12, docs/PERFORMANCE.md "Wormhole atlas"): process CPU time (user + sys, start-up and JIT
# included) and the render's own "trace" stage of the scene pair in this folder, interleaved round by round so a
# shared machine's load hits every variant alike:
#   one       one-universe.json — 26 objects, no mouths
#   behind    mouth-behind.json — the same objects and a mouth no camera ray approaches
#   two       two-universe.json — 26 objects split over two universes, a mouth in view, per-ray continuation, at the
#             defaults (the passage is chosen from the geometry: tabled here, as no object reaches into the mouth's ball)
#   two-int   two-universe.json with --set atlas.passage=integrated (every ball visit integrated: the exact reference)
#   two-film  two-universe.json with --set atlas.compositing=film (far-mouth film and tabled ball passages)
#   in        two-in-mouth.json — two-universe.json with one sphere moved inside mouth A's ball, at the defaults (tabled:
#             the halves of a ball passage whose bound touches the sphere are re-integrated by curved-hit refinement)
#   in-int    two-in-mouth.json with --set atlas.passage=integrated (the reference, and what the defaults ran before)
# Run it at two sizes to separate the per-ray cost from start-up: (CPU at 1280x720 − CPU at 640x360) / 691200 rays.
# Usage: bench/atlas/run.sh [--rounds N] [--threads T] [--size WxH] [--spp S]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"; root="$here/../.."
rounds=3; threads=1; size=640x360; spp=1
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --size) size="$2"; shift 2 ;;
    --spp) spp="$2"; shift 2 ;;
    *) echo "usage: bench/atlas/run.sh [--rounds N] [--threads T] [--size WxH] [--spp S]" >&2; exit 2 ;;
  esac
done
w="${size%x*}"; h="${size#*x}"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
"$root/xprimeray" --version >/dev/null   # build once, outside the timings
echo "machine: $(nproc) cores; $(date -u +%FT%H:%MZ); load before $(cut -d' ' -f1-3 /proc/loadavg); $size, $spp spp, --threads $threads"
for ((i = 0; i < rounds; i++)); do
  for variant in one behind two two-int two-film in in-int; do
    case "$variant" in
      one) scene=one-universe.json; extra=() ;;
      behind) scene=mouth-behind.json; extra=() ;;
      two) scene=two-universe.json; extra=() ;;
      two-int) scene=two-universe.json; extra=(--set atlas.passage=integrated) ;;
      two-film) scene=two-universe.json; extra=(--set atlas.compositing=film) ;;
      in) scene=two-in-mouth.json; extra=() ;;
      in-int) scene=two-in-mouth.json; extra=(--set atlas.passage=integrated) ;;
    esac
    /usr/bin/time -f "%U %S" -o "$work/time" "$root/xprimeray" render "$here/$scene" "${extra[@]}" -o "$work/out.png" -q \
      --threads "$threads" --width "$w" --height "$h" --spp "$spp" --stats "$work/stats.json"
    python3 -c "import json; d=json.load(open('$work/stats.json')); u,s=open('$work/time').read().split()[-2:]; print('$variant', round(float(u)+float(s),2), round(d['stage_ms'].get('trace',0)), d['counters']['steps'] + d.get('refinement', {}).get('retrace_steps', 0))"
  done
done | tee "$work/runs.txt"
echo "load after $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$work/runs.txt" <<'PY'
import collections, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    variant, cpu, trace, steps = line.split()
    runs[variant].append((float(cpu), float(trace), int(steps)))
base = runs.get("one")
for variant in ("one", "behind", "two", "two-int", "two-film", "in", "in-int"):
    v = runs.get(variant)
    if not v: continue
    cpus, traces = sorted(x[0] for x in v), sorted(x[1] for x in v)
    ratio = "" if not base else f"; CPU / one {cpus[0] / min(x[0] for x in base):.2f}–{cpus[-1] / min(x[0] for x in base):.2f}"
    print(f"{variant}: process CPU {cpus[0]:.2f}–{cpus[-1]:.2f} s, trace stage {traces[0]:.0f}–{traces[-1]:.0f} ms, steps (with refinement's) {sorted(set(x[2] for x in v))}{ratio}")
PY
