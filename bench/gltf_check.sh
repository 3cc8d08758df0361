#!/usr/bin/env bash
# Exports a tiny trained run as a textured asset and validates its model.glb with the Khronos glTF validator:
# the script fails unless the validator reports 0 errors. The validator (npm package gltf-validator) is installed
# into bench/node_modules on first use (git-ignored); the tiny run is made with the release binary in a temporary
# folder that is removed at the end.
#
#     bash bench/gltf_check.sh            # or: bash bench/gltf_check.sh path/to/model.glb ... to validate files
set -euo pipefail
# Files given relative to the caller's folder, resolved before the cd below.
files=()
for f in "$@"; do files+=("$(realpath "$f")"); done
cd "$(dirname "$0")/.."
bench=bench
if [ ! -d "$bench/node_modules/gltf-validator" ]; then
  npm install --no-save --no-audit --no-fund --prefix "$bench" gltf-validator >/dev/null
fi
if [ "${#files[@]}" -gt 0 ]; then
  exec node "$bench/gltf_validate.mjs" "${files[@]}"
fi
cargo build --release --quiet -p cli
bin=target/release/factored-neus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" --quiet synth --preset glossy-sphere-blob --views 4 --test-views 1 --resolution 24 --spp 2 --out "$work/data"
cat > "$work/small.toml" <<'TOML'
[stage1]
batch_rays = 64
validate_every = 0
eikonal_random_points = 16
[stage1.sdf]
hash_levels = 4
hash_log2_table = 12
hash_finest_resolution = 64
[stage1.sampler]
coarse_samples = 16
occupancy_resolution = 16
[stage2]
pool_rays = 1024
batch_points = 32
[stage2.visibility]
hash_log2_table = 10
hidden_width = 16
[stage2.indirect]
hash_log2_table = 10
hidden_width = 16
[stage3]
batch_pixels = 64
light_lobes = 16
cone_samples = 2
warmup_iterations = 1
[stage3.material]
hash_levels = 4
hash_log2_table = 10
hash_finest_resolution = 64
brdf_hidden_width = 16
specular_hidden_width = 16
TOML
"$bin" --quiet train --data "$work/data" --out "$work/run" --config "$work/small.toml" --mesh-resolution 32 --iters 4 >/dev/null
"$bin" --quiet export "$work/run" --texture-size 256
node "$bench/gltf_validate.mjs" "$work/run/asset/model.glb"
