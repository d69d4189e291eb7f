#!/usr/bin/env bash
# Side-by-side BLAS benchmark against Embree 3 (rtcIntersect1, one thread) on the same 401k-triangle mesh and
# 512×512 camera. Installs nothing: where Embree's header or library is missing it says so and exits 0 (skip).
# Usage: bench/embree/run.sh [workdir]      (Debian: apt-get install libembree-dev to enable)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work="${1:-${TMPDIR:-/tmp}/xprimeray-blas-compare}"
mkdir -p "$work"

cc_bin="${CC:-cc}"
embree_exe=""
if ! command -v "$cc_bin" >/dev/null 2>&1; then
  echo "SKIP embree: no C compiler ($cc_bin)"
elif ! echo '#include <embree3/rtcore.h>' | "$cc_bin" -E -x c - >/dev/null 2>&1; then
  echo "SKIP embree: header embree3/rtcore.h not found (Debian: libembree-dev)"
elif ! "$cc_bin" -O2 -o "$work/embree_bench" "$here/embree_bench.c" -lembree3 2>"$work/cc.log"; then
  echo "SKIP embree: could not build or link against libembree3 (see $work/cc.log)"
else
  embree_exe="$work/embree_bench"
fi

echo "machine: $(uname -m), $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2- | xargs), $(nproc) cores; $(date -u +%Y-%m-%dT%H:%MZ)"
dotnet run -c Release --project "$here/BlasCompare.csproj" -- "$work" $embree_exe
