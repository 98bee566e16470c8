#!/usr/bin/env bash
# Every test: native cargo tests, the same integration tests in wasm under Node, and the page in
# Chromium. Both test builds use `fast-test` (no LTO): linking, not running, is what a re-run
# waits for. The wasm tests (one Node thread) run beside the page tests (one browser).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
wasm_tests=(cargo test --profile fast-test --target wasm32-unknown-unknown --test integration)
echo "== native tests"
cargo test --profile fast-test
echo "== building the wasm tests"
"${wasm_tests[@]}" --no-run
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"${wasm_tests[@]}" >"$log" 2>&1 &
wasm_pid=$!
echo "== page tests (headless Chromium)"
page=0
node --test tests/e2e/ || page=$?
wasm=0
wait "$wasm_pid" || wasm=$?
echo "== wasm tests (Node)"
cat "$log"
if [ "$page" -ne 0 ] || [ "$wasm" -ne 0 ]; then
  echo "failed: $([ "$page" -ne 0 ] && echo 'page tests ')$([ "$wasm" -ne 0 ] && echo 'wasm tests')" >&2
  exit 1
fi
