#!/usr/bin/env bash
# Runs every cargo-fuzz target for FUZZ_SECONDS (default 30) each, from the kept corpus.
# A finding fails the run; keep its input under tests/data/fuzz/ as a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz
seconds="${FUZZ_SECONDS:-30}"
targets="${FUZZ_TARGETS:-parse_gltf parse_off parse_obj parse_stl parse_ply seeds_json model_json template_set pipeline}"
for target in $targets; do
  mkdir -p "fuzz/corpus/$target"
  echo "== fuzz $target (${seconds} s)"
  cargo +nightly fuzz run -O "$target" "fuzz/corpus/$target" -- -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=4096 2>&1 | tail -n 3
done
