#!/usr/bin/env bash
# Side-by-side Tier-2 benchmark against GYOTO (Debian's gyoto-bin); the method is described in run.py.
# Usage: bench/gyoto/run.sh      (env: CPU=core to pin to, default 0; ROUNDS=interleaved rounds, default 5)
# Skips cleanly (exit 0) when gyoto is not installed: apt-get install -y gyoto-bin.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
for tool in gyoto taskset python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then echo "SKIP: $tool not found (apt-get install -y gyoto-bin util-linux python3)"; exit 0; fi
done
dotnet build "$root/src/Cli" -c Release -v q -nologo >/dev/null
exec python3 "$here/run.py" "$root/src/Cli/bin/Release/net10.0/xprimeray"
