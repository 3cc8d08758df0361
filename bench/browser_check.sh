#!/usr/bin/env bash
# Loads a run's exported asset in headless Chromium with three.js and compares three of its test views with the
# tool's own renders of the same cameras (viewer/browser_check.mjs says how): the unlit base colour against
# `_base_color.png` (or `_albedo.png`, target ≥ 30 dB) and the lit view under the learned light against
# `_rerender.png` (target ≥ 24 dB). The script fails when a mean falls below its target.
#
#     bash bench/browser_check.sh RUN [DOWNSCALE]      # the dataset must have transforms_test.json (synth's layout)
#
# RUN may be relative to the caller's folder; run.json's dataset path, when relative, is taken relative to the run
# folder first and then to the caller's folder (the tool itself records absolute paths).
#
# Needs Debian's chromium (apt-get install -y chromium) and node; the viewer's npm packages (puppeteer-core among
# them) are installed into viewer/node_modules from viewer/package-lock.json on first use. The asset is exported
# (1024² maps) and the test views rendered into a temporary folder; the run folder is only read.
set -euo pipefail
run=${1:?usage: bash bench/browser_check.sh RUN [DOWNSCALE]}
downscale=${2:-1}
caller=$PWD
# Resolved before the cd below, which would otherwise read a relative RUN from the repository root.
run=$(realpath "$run")
[ -f "$run/run.json" ] || { echo "$run/run.json is missing: not a run folder" >&2; exit 1; }
cd "$(dirname "$0")/.."
# Checked before the export and the renders (minutes), which a dataset without test cameras would waste.
data=$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1])).dataset.data)' "$run/run.json")
if [[ "$data" != /* ]]; then
  if [ -d "$run/$data" ]; then data="$run/$data"; else data="$caller/$data"; fi
fi
[ -f "$data/transforms_test.json" ] || {
  echo "$data/transforms_test.json is missing: the check takes its cameras from synth's (NeRF) layout" >&2
  exit 1
}
[ -d viewer/node_modules/puppeteer-core ] || (cd viewer && npm ci --no-audit --no-fund >/dev/null)
command -v chromium >/dev/null || { echo "chromium is not installed (apt-get install -y chromium)" >&2; exit 1; }
cargo build --release --quiet --bin factored-neus
bin=target/release/factored-neus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" --quiet export "$run" --texture-size 1024 --out "$work/asset" >/dev/null
"$bin" --quiet render "$run" --split test --downscale "$downscale" --out "$work/renders" >/dev/null
node viewer/browser_check.mjs --asset "$work/asset" --renders "$work/renders" --data "$data" --views 3 \
  --shots "${SHOTS:-$work/shots}" | tee "$work/result.json"
node -e '
  const r = JSON.parse(require("fs").readFileSync(process.argv[1]));
  if (r.mean_base_colour_psnr < 30 || r.mean_lit_psnr < 24) { console.error("below target"); process.exit(1); }
' "$work/result.json"
