#!/usr/bin/env bash
# Side-by-side Tier-2 benchmark against GYOTO (Debian's gyoto-bin); the method is described in run.py.
# Usage: bench/gyoto/run.sh      (env: CPU=core to pin to, default 0; ROUNDS=interleaved rounds, default 5)
# Installs GYOTO (Debian gyoto-bin) when run as root with apt-get; otherwise skips cleanly (exit 0) without it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
if ! command -v gyoto >/dev/null 2>&1 && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  echo "installing gyoto-bin (apt-get)…" >&2
  apt-get install -y -qq gyoto-bin >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq gyoto-bin >/dev/null 2>&1; } || true
fi
for tool in gyoto taskset python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then echo "SKIP: $tool not found (apt-get install -y gyoto-bin util-linux python3)"; exit 0; fi
done
dotnet build "$root/src/Cli" -c Release -v q -nologo >/dev/null
# The Native AOT CLI is timed too when it has been built (XPRIMERAY_NATIVE=1 ./xprimeray --version builds it).
native="$root/src/Cli/bin/native/xprimeray"
exec python3 "$here/run.py" "$root/src/Cli/bin/Release/net10.0/xprimeray" $( [ -x "$native" ] && echo "$native" )
