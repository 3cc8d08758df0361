#!/usr/bin/env bash
# Loads a run's exported asset in headless Chromium with three.js and compares three of its test views with the
# tool's own renders of the same cameras (viewer/browser_check.mjs says how): the unlit base colour against
# `_base_color.png` (or `_albedo.png`, target ≥ 30 dB) and the lit view under the learned light against
# `_rerender.png` (target ≥ 24 dB). The script fails when a mean falls below its target.
#
#     bash bench/browser_check.sh RUN [DOWNSCALE]      # the dataset must have transforms_test.json (synth's layout)
#
# Needs Debian's chromium (apt-get install -y chromium) and node; the viewer's npm packages (puppeteer-core among
# them) are installed into viewer/node_modules from viewer/package-lock.json on first use. The asset is exported
# (1024² maps) and the test views rendered into a temporary folder; the run folder is only read.
set -euo pipefail
cd "$(dirname "$0")/.."
run=${1:?usage: bash bench/browser_check.sh RUN [DOWNSCALE]}
downscale=${2:-1}
[ -d viewer/node_modules/puppeteer-core ] || (cd viewer && npm ci --no-audit --no-fund >/dev/null)
command -v chromium >/dev/null || { echo "chromium is not installed (apt-get install -y chromium)" >&2; exit 1; }
cargo build --release --quiet --bin factored-neus
bin=target/release/factored-neus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" --quiet export "$run" --texture-size 1024 --out "$work/asset" >/dev/null
"$bin" --quiet render "$run" --split test --downscale "$downscale" --out "$work/renders" >/dev/null
data=$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1])).dataset.data)' "$run/run.json")
node viewer/browser_check.mjs --asset "$work/asset" --renders "$work/renders" --data "$data" --views 3 \
  --shots "${SHOTS:-$work/shots}" | tee "$work/result.json"
node -e '
  const r = JSON.parse(require("fs").readFileSync(process.argv[1]));
  if (r.mean_base_colour_psnr < 30 || r.mean_lit_psnr < 24) { console.error("below target"); process.exit(1); }
' "$work/result.json"
