#!/usr/bin/env bash
# CPU (Core backend, all threads) and GPU backend side by side: ms per frame, Mrays/s and ns per photon-step
# (frame time over all integration steps of the frame) for the Kerr disk scene and the mesh scene, 1 spp.
# Without a CUDA device the "gpu" rows run on ILGPU's CPU accelerator and the header says so: those are not GPU numbers.
# The mesh scene (mesh-lens) runs Pass-1 as a kernel and Pass-2 on the host's CPU; pass a larger mesh scene (e.g. a 400k-triangle OBJ) to time that.
# Usage: bench/gpu/run.sh [--width W] [--height H] [--repeats K] [--threads N] [SCENE.json…]   (default 1920x1080, best of 3)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
width=1920 height=1080 repeats=3 threads="$(nproc)"
scenes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --width) width="$2"; shift 2 ;;
    --height) height="$2"; shift 2 ;;
    --repeats) repeats="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
[ ${#scenes[@]} -gt 0 ] || scenes=("$root/scenes/kerr-disk.json" "$root/scenes/mesh-lens.json")
echo "# $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
command -v nvidia-smi >/dev/null 2>&1 && nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | sed 's/^/# card: /'
exec "$root/xprimeray" bench --backend gpu --width "$width" --height "$height" --repeats "$repeats" --threads "$threads" "${scenes[@]}"
