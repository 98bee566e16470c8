#!/usr/bin/env bash
# Every test: native cargo tests, the same tests in wasm under Node, then the page in Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
echo "== native tests"
cargo test --profile fast-test
echo "== wasm tests (Node)"
cargo test --release --target wasm32-unknown-unknown --lib --tests
echo "== page tests (headless Chromium)"
node --test tests/e2e/
