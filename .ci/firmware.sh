#!/usr/bin/env bash
# The no_std proof: builds examples/firmware (a `#![no_std]` crate without an
# allocator, using `playful!` on examples/scripts/listing2.pf) on the host,
# then for a Cortex-M4F (thumbv7em-none-eabihf) when that target can be
# installed. Without it (no network for rustup), the cross build is skipped
# and the script still succeeds.
set -euo pipefail
cd "$(dirname "$0")/.."

target=thumbv7em-none-eabihf

echo "firmware: host build"
cargo build -p firmware

installed() {
  command -v rustup >/dev/null 2>&1 && rustup target list --installed 2>/dev/null | grep -qx "$target"
}

if ! installed && command -v rustup >/dev/null 2>&1; then
  echo "firmware: trying rustup target add $target"
  timeout 120 rustup target add "$target" >/dev/null 2>&1 || true
fi

if installed; then
  cargo build -p firmware --release --target "$target"
  echo "firmware: built for $target"
else
  echo "firmware: target $target is not available here; cross build skipped"
fi
