#!/usr/bin/env bash
# Builds the wasm module in release mode, bound twice: for the page (ES module, www/pkg) and
# for Node (the CLI and the benchmarks, www/pkg-node).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
cargo build --release --lib --target wasm32-unknown-unknown
wasm=target/wasm32-unknown-unknown/release/lunette.wasm
wasm-bindgen --target web --no-typescript --out-dir www/pkg "$wasm"
wasm-bindgen --target nodejs --no-typescript --out-dir www/pkg-node "$wasm"
echo '{"type": "commonjs"}' > www/pkg-node/package.json
