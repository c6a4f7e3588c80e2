#!/usr/bin/env bash
# The BehaviorTree.CPP interop check: every tree `codegen btcpp` exports,
# loaded and ticked by the real BehaviorTree.CPP (the source folder given as
# $1, built once into a cache by btcpp-build.sh), commands tick by tick
# what the reference interpreter commands (`codegen trace`) over a sweep of
# a feature: Listings 1-3, every example script, and the differential
# test's first $BTCPP_RANDOM (default 250) random scripts.
#
# usage: .ci/btcpp-interop.sh PATH/TO/BehaviorTree.CPP-4.10.0
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:?usage: btcpp-interop.sh BTCPP_SOURCE_DIR}
random=${BTCPP_RANDOM:-250}

prefix=$(bash .ci/btcpp-build.sh "$src")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "btcpp: harness against $prefix"
nice -n 19 g++ -std=c++17 -O1 -I"$prefix/include" .ci/btcpp/harness.cpp -o "$work/harness" \
  "$prefix/lib/libbehaviortree_cpp.a" "$prefix"/lib/libtinyxml2.a "$prefix"/lib/libminitrace.a \
  -lpthread -ldl

nice -n 19 cargo build -q -p codegen
codegen=target/debug/codegen
nice -n 19 cargo run -q --example random_scripts -- "$random" "$work/random"

pass=0
fail=0
ticks=0
# check NAME SCRIPT FEATURE=FROM:TO:STEP [--library FILE]
check() {
  local name=$1 script=$2 sweep=$3
  shift 3
  local feature=${sweep%%=*}
  local out="$work/$name"
  "$codegen" btcpp "$script" -o "$out.xml" "$@" >/dev/null
  "$codegen" trace "$script" --sweep "$sweep" -o "$out.want.csv" "$@"
  awk -F, 'NR > 1 && !seen[$1]++ { print $2 }' "$out.want.csv" >"$out.values"
  if "$work/harness" "$out.xml" "$feature" <"$out.values" >"$out.got.csv" &&
    cmp -s "$out.want.csv" "$out.got.csv"; then
    pass=$((pass + 1))
    ticks=$((ticks + $(wc -l <"$out.values")))
  else
    fail=$((fail + 1))
    echo "btcpp: DIFFERENT: $name ($script)"
    diff "$out.want.csv" "$out.got.csv" | head -10 || true
  fi
}

check listing1 examples/scripts/listing1.pf "ball_distance=1:0:0.05" --library examples/libraries/grasping.pfl
for f in examples/scripts/*.pf examples/scripts/learned/*.pf; do
  [ "$f" = examples/scripts/listing1.pf ] && continue
  if ! "$codegen" check "$f" >/dev/null 2>&1; then
    echo "btcpp: skipped $f (does not check: the listing's intended error)"
    continue
  fi
  check "$(basename "$f" .pf)" "$f" "d=6:0:0.01"
done
for f in "$work"/random/r*.pf; do
  lib=$(cat "${f%.pf}.lib")
  if [ "$lib" = custom ]; then
    check "$(basename "$f" .pf)" "$f" "d=5.5:-1.5:0.01" --library "$work/random/custom.pfl"
  else
    check "$(basename "$f" .pf)" "$f" "d=5.5:-1.5:0.01"
  fi
done
echo "btcpp: $pass trees equal the interpreter in BehaviorTree.CPP ($ticks ticks), $fail differ"
[ "$fail" -eq 0 ]
