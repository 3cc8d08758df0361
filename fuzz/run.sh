#!/usr/bin/env bash
# Every parser fuzz target for FUZZ_SECONDS (default 15) each, from the committed seeds; a crash fails the script.
# FUZZ_RUNS=N runs N inputs a target from a fixed seed instead: the same inputs every time, so a failure is the
# change's, not the draw's (what a CI step needs).
# .ci/run runs it with FUZZ_RUNS=10000 (about 1 minute of runs after a 5–7 minute cold build).
set -euo pipefail
cd "$(dirname "$0")/.."
# Nightly and cargo-fuzz (libFuzzer with sanitizers). The corpus grows in fuzz/corpus (ignored by git), the seeds in
# fuzz/seeds stay as committed, and a crashing input is kept in fuzz/artifacts/TARGET/.
rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal >/dev/null
cargo +nightly fuzz --version >/dev/null 2>&1 || cargo install cargo-fuzz --locked --quiet
(
  cd fuzz
  cargo +nightly fuzz build
  log=$(mktemp)
  scratch=$(mktemp -d)
  trap 'rm -rf "$log" "$scratch"' EXIT
  if [ -n "${FUZZ_RUNS:-}" ]; then
    bound=(-runs="$FUZZ_RUNS" -seed=1)
  else
    bound=(-max_total_time="${FUZZ_SECONDS:-15}")
  fi
  for target in $(cargo +nightly fuzz list); do
    mkdir -p "corpus/$target"
    # With FUZZ_RUNS the corpus starts from the seeds alone, so the inputs do not depend on earlier runs.
    corpus="corpus/$target"
    if [ -n "${FUZZ_RUNS:-}" ]; then corpus="$scratch/$target" && mkdir -p "$corpus"; fi
    if ! cargo +nightly fuzz run "$target" "$corpus" "seeds/$target" -- \
      "${bound[@]}" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 >"$log" 2>&1; then
      tail -n 80 "$log"
      echo "fuzz target $target failed: the input is in fuzz/artifacts/$target/"
      exit 1
    fi
    echo "-- $target: $(grep -E '^stat::(number_of_executed_units|peak_rss_mb)' "$log" | tr -s ' ' | tr '\n' ' ')"
  done
)
