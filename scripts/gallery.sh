#!/usr/bin/env bash
# Regenerates the README's gallery in docs/images from the bundled scenes.
#   scripts/gallery.sh            full size (several minutes on a few cores)
#   GALLERY_SCALE=4 scripts/gallery.sh   every image 4× smaller, for a quick look (writes to $GALLERY_OUT if set)
# Each line: output name, scene, width, height, extra render flags. Sizes are the full-size ones.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scale="${GALLERY_SCALE:-1}"
out="${GALLERY_OUT:-$root/docs/images}"
mkdir -p "$out"

render() {
  local name="$1" scene="$2" width="$3" height="$4"; shift 4
  echo "gallery: $name" >&2
  "$root/xprimeray" render "$root/scenes/$scene.json" -o "$out/$name.png" -q \
    --width $(( width / scale )) --height $(( height / scale )) "$@"
}

# The README's opening image: the default scene (a Luneburg lens and a Maxwell fish-eye) at its own settings.
render default        default             640  360 --spp 4
# Gargantua (James et al. 2015) from a FIDO, an orbiting camera, and with its disk.
render gargantua-zamo gargantua-zamo      400  225 --spp 4
render gargantua-orbit gargantua-orbit    400  225 --spp 4
render gargantua-disk gargantua-disk      400  225 --spp 4
# Kerr hole with a thin disk at 1024²: the photon ring (the disk's higher-order images hugging the shadow) is a pixel
# or two wide at this size, so it needs the resolution.
render kerr-disk      kerr-disk          1024 1024 --spp 4
# 360° from the FIDO at 6 M of the near-extremal Gargantua hole: the whole sky, the shadow and its Einstein ring.
render gargantua-360  gargantua-zamo     1024  512 --camera equirectangular --spp 2
# The Ellis wormhole: the far universe's sky seen through the throat.
render wormhole       wormhole            640  360 --spp 4
# Three universes joined by two compact-flare wormholes (scenes/wormhole-atlas.json): the second mouth seen through the first.
render wormhole-atlas wormhole-atlas      640  360 --spp 4
# Each lens: GRIN media in a checkered room.
render luneburg       luneburg            640  360 --quality final
render maxwell-fisheye fisheye            640  360 --quality final
render eaton          eaton               640  360 --spp 4
render sphere-polynomial sphere-polynomial 640 360 --spp 4
render sphere-power   sphere-power        640  360 --spp 4
# A triangle-mesh object seen through a lens.
render mesh-lens      mesh-lens           640  360 --spp 4
echo "gallery: wrote $out" >&2
