#!/usr/bin/env bash
# The benchmarks: the spectrum (native, wasm in Node, scipy's ARPACK), the pipeline, the page,
# a catalogue of frames labelled in one call, and a library of twelve templates (natively, in
# wasm and in the page).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
cargo build --release --bin lunette
mkdir -p bench/out
if [ ! -x bench/.venv/bin/python ] || ! bench/.venv/bin/python -c 'import scipy' 2>/dev/null; then
  if python3 -m venv bench/.venv && bench/.venv/bin/pip install -q scipy numpy; then
    echo "bench: scipy installed in bench/.venv"
  else
    echo "bench: pip or venv unavailable: the scipy column is skipped"
  fi
fi
node bench/spectrum.mjs "$@"
node bench/segment.mjs
node bench/clicks.mjs
node bench/page.mjs
node bench/catalogue.mjs
node bench/library.mjs
node bench/page-library.mjs
