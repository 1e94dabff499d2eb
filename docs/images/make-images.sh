#!/usr/bin/env bash
# Renders the README's pictures with the ps1x command into docs/images/ (or OUT_DIR):
#   phong_sphere.png / phong_sphere.alpha.png   the chapter's per-pixel Blinn-Phong sphere at
#                                               256 x 256 (fixed8): colour and the per-pixel
#                                               exponent the shader writes to alpha
#   check-reference.png, check-gpu.png,         `ps1x check` of testdata/article/phong_sphere.json
#   check-diff.png                              in fixed8: reference, GPU (lavapipe), heat map
#   gallery-*.png                               the chapter's effects (reference, fixed8)
#
#   bash docs/images/make-images.sh [PS1X [OUT_DIR]]
#
# PS1X defaults to build/runtime/cli/ps1x. Needs a Vulkan device for the check (lavapipe).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ps1x="${1:-$root/build/runtime/cli/ps1x}"
out="${2:-$root/docs/images}"
export VK_DRIVER_FILES="${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}"
export MESA_SHADER_CACHE_DISABLE=true
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The picture: colour and alpha (the exponent) as separate images.
"$ps1x" run "$root/docs/images/scenes/phong_sphere_256.json" -o "$out/phong_sphere.png" >/dev/null

# The cross-check triple of the chapter's sphere scene.
"$ps1x" check "$root/testdata/article/phong_sphere.json" --precision fixed8 \
  --report "$work/report" >/dev/null
cp "$work/report/0-phong_sphere-fixed8-reference.png" "$out/check-reference.png"
cp "$work/report/0-phong_sphere-fixed8-gpu.png" "$out/check-gpu.png"
cp "$work/report/0-phong_sphere-fixed8-diff.png" "$out/check-diff.png"

# The gallery: x^16 as (A x + B)^4, the smooth conditional, lighting bounded by a volume.
for scene in pow_const smooth_symmetric volume_light_sphere; do
  "$ps1x" run "$root/testdata/article/$scene.json" --precision fixed8 \
    -o "$out/gallery-$scene.png" >/dev/null
  rm -f "$out/gallery-$scene.alpha.png"
done
echo "images written to $out"
