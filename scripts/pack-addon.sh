#!/usr/bin/env bash
# Packs the Godot addon for a project that does not clone this repository (docs/GODOT_ADDON.md):
#   scripts/pack-addon.sh [OUT]      (OUT defaults to artifacts/godot-addon; CONFIGURATION=Debug reuses a Debug build)
# writes OUT/xprimeray-godot-VERSION.zip, which holds
#   addons/xprimeray/          the node scripts and plugin.cfg: the game compiles them (Godot registers script classes
#                              from the game assembly only)
#   xprimeray-packages/        NuGet packages XPrimeRay.RendererCore, XPrimeRay.SceneHost and XPrimeRay.GodotAdapter:
#                              a local feed the game's nuget.config names; .gdignore keeps Godot from scanning it
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(mkdir -p "${1:-$root/artifacts/godot-addon}" && cd "${1:-$root/artifacts/godot-addon}" && pwd)"
configuration="${CONFIGURATION:-Release}"
addon="$root/godot/addons/xprimeray"

version="$(dotnet msbuild "$root/src/GodotAdapter/GodotAdapter.csproj" -getProperty:Version -nologo)"
plugin_version="$(sed -n 's/^version="\(.*\)"$/\1/p' "$addon/plugin.cfg")"
if [ "$version" != "$plugin_version" ]; then
  echo "pack-addon: plugin.cfg says version \"$plugin_version\" but the packages are $version (Directory.Build.props);" \
       "set plugin.cfg's version to $version" >&2
  exit 1
fi

stage="$out/xprimeray-godot-$version"
rm -rf "$stage"
mkdir -p "$stage/addons" "$stage/xprimeray-packages"
for project in RendererCore SceneHost GodotAdapter; do
  dotnet pack "$root/src/$project/$project.csproj" -c "$configuration" -o "$stage/xprimeray-packages" --nologo -v quiet
done
touch "$stage/xprimeray-packages/.gdignore"
# The addon as it is in git: its sources and plugin.cfg, nothing a local Godot or build left beside them.
(cd "$root/godot/addons" && find xprimeray -type f \( -name '*.cs' -o -name '*.cfg' -o -name '*.uid' -o -name '*.svg' \) \
  -exec install -D -m 644 {} "$stage/addons/{}" \;)

zip="$out/xprimeray-godot-$version.zip"
/usr/bin/python3 - "$stage" "$zip" <<'PY'
import os, sys, zipfile
stage, target = sys.argv[1], sys.argv[2]
names = sorted(os.path.relpath(os.path.join(d, f), stage) for d, _, fs in os.walk(stage) for f in fs)
with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
    for n in names:  # a fixed order and time stamp: the archive does not depend on the file system or the clock
        info = zipfile.ZipInfo(n, date_time=(2000, 1, 1, 0, 0, 0))
        info.external_attr = 0o644 << 16
        with open(os.path.join(stage, n), "rb") as f:
            z.writestr(info, f.read(), zipfile.ZIP_DEFLATED)
PY
echo "$zip"
