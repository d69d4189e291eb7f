#!/usr/bin/env bash
# Follows docs/GODOT_ADDON.md in a new Godot 4.4 .NET project outside the repository and builds it (no engine runs):
#   scripts/test-addon-install.sh        (.ci/run runs it; KEEP=1 keeps the temporary folder and prints it)
# The project's nuget.config and MyGame.csproj are cut from the page itself, so the page and this test cannot differ.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
page="$root/docs/GODOT_ADDON.md"
work="$(mktemp -d "${TMPDIR:-/tmp}/xprimeray-addon-install.XXXXXX")"
[ "${KEEP:-0}" = 1 ] && echo "test-addon-install: working in $work" >&2 || trap 'rm -rf "$work"' EXIT
fail() { echo "test-addon-install: $*" >&2; exit 1; }

# The fenced block after the page's "<!-- file: NAME -->" line.
from_page() {
  awk -v marker="<!-- file: $1 -->" '$0 == marker { found = 1; next }
    found && /^```/ { if (inside) exit; inside = 1; next }
    found && inside { print }' "$page"
}

# Step 1: the archive. Debug reuses the build .ci/run has just made; the packages are the same code either way.
zip="$(CONFIGURATION="${CONFIGURATION:-Debug}" "$root/scripts/pack-addon.sh" "$work/dist" | tail -n 1)"
[ -f "$zip" ] || fail "scripts/pack-addon.sh made no archive"

# A project as Godot 4.4 creates it: project.godot, then the .csproj of Project → Tools → C# → Create C# solution.
game="$work/MyGame"
mkdir -p "$game"
cat > "$game/project.godot" <<'GODOT'
config_version=5

[application]

config/name="MyGame"
config/features=PackedStringArray("4.4", "C#", "Forward Plus")

[dotnet]

project/assembly_name="MyGame"

[editor_plugins]

enabled=PackedStringArray("res://addons/xprimeray/plugin.cfg")
GODOT
for file in nuget.config MyGame.csproj; do
  from_page "$file" > "$game/$file"
  [ -s "$game/$file" ] || fail "docs/GODOT_ADDON.md has no block marked <!-- file: $file -->"
done

version="$(basename "$zip" .zip)"; version="${version#xprimeray-godot-}"
grep -qF "<PackageReference Include=\"XPrimeRay.GodotAdapter\" Version=\"$version\" />" "$game/MyGame.csproj" \
  || fail "docs/GODOT_ADDON.md's MyGame.csproj does not reference XPrimeRay.GodotAdapter $version, the version packed"

# Step 2: unzip into the project folder.
/usr/bin/python3 -m zipfile -e "$zip" "$game"
[ -f "$game/addons/xprimeray/plugin.cfg" ] || fail "the archive did not give res://addons/xprimeray/plugin.cfg"

# Step 5: build. A package cache of its own, so this build restores the xPRIMEray packages from the archive rather
# than from an earlier run's cache; everything else (GodotSharp, the Godot SDK, reference packs) from the usual cache.
cache="$(dotnet nuget locals global-packages --list | sed -n 's/^global-packages: //p')"
export NUGET_FALLBACK_PACKAGES="${cache%/}"
export NUGET_PACKAGES="$work/nuget-packages"
(cd "$game" && dotnet build MyGame.csproj --nologo -v quiet) > "$work/build.log" 2>&1 \
  || { cat "$work/build.log" >&2; fail "the project built from the page's steps does not build"; }
# The scripts compile in the user's project under its settings (Godot's template sets no Nullable, C# 12): warning-free.
if grep -q ': warning CS' "$work/build.log"; then
  grep ': warning CS' "$work/build.log" | sort -u >&2
  fail "the addon's scripts compile with warnings in a project of Godot's template"
fi

for id in xprimeray.renderercore xprimeray.scenehost xprimeray.godotadapter; do
  [ -d "$NUGET_PACKAGES/$id" ] || fail "$id was not restored from the archive's folder (is it in $NUGET_FALLBACK_PACKAGES?)"
done
bin="$game/.godot/mono/temp/bin/Debug"
[ -f "$bin/MyGame.dll" ] || fail "no game assembly at $bin/MyGame.dll"
for lib in XPrimeRay.RendererCore XPrimeRay.SceneHost XPrimeRay.GodotAdapter; do
  [ -f "$bin/$lib.dll" ] || fail "$lib.dll is not beside the game assembly in $bin"
done
# Godot finds a script's class through the [ScriptPath("res://…")] the source generators put on it in the game assembly.
count=0
for script in "$game"/addons/xprimeray/*.cs; do
  path="res://addons/xprimeray/$(basename "$script")"
  grep -qaF "$path" "$bin/MyGame.dll" || fail "the game assembly has no script class for $path"
  count=$((count + 1))
done
echo "test-addon-install: MyGame built from docs/GODOT_ADDON.md; $count addon scripts registered in MyGame.dll"
