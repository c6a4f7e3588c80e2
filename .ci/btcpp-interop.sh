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
# run NAME SCRIPT SWEEP TRUE_EVALS EXTRA_TRACE_ARGS -- [--library FILE]
run() {
  local name=$1 script=$2 sweep=$3 truths=$4 extra=$5
  shift 5
  local feature=${sweep%%=*}
  local out="$work/$name"
  local trace_args=()
  [ -n "$extra" ] && trace_args+=($extra)
  [ -n "$truths" ] && trace_args+=(--true "$truths")
  "$codegen" trace "$script" --sweep "$sweep" -o "$out.want.csv" "${trace_args[@]}" "$@"
  # An empty value cell is a NaN (unknown) feature.
  awk -F, 'NR > 1 && !seen[$1]++ { print ($2 == "" ? "NaN" : $2) }' "$out.want.csv" >"$out.values"
  if "$work/harness" "$out.xml" "$feature" ${truths:+"$truths"} <"$out.values" >"$out.got.csv" &&
    cmp -s "$out.want.csv" "$out.got.csv"; then
    ticks=$((ticks + $(wc -l <"$out.values")))
    return 0
  fi
  echo "btcpp: DIFFERENT: $name ($script) ${trace_args[*]}"
  diff "$out.want.csv" "$out.got.csv" | head -10 || true
  return 1
}

# check NAME SCRIPT FEATURE=FROM:TO:STEP EVALUATIONS [--library FILE]: the
# sweep with every evaluation false, then with every 7th tick NaN and every
# evaluation of the library true.
check() {
  local name=$1 script=$2 sweep=$3 evals=$4
  shift 4
  "$codegen" btcpp "$script" -o "$work/$name.xml" "$@" >/dev/null
  if run "$name" "$script" "$sweep" "" "" "$@" &&
    run "$name" "$script" "$sweep" "$evals" "--nan-every 7" "$@"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
  fi
}

evaluations() { awk '$1 == "evaluation" { printf "%s%s", sep, $2; sep = "," }' "$1"; }

check listing1 examples/scripts/listing1.pf "ball_distance=1:0:0.05" \
  "$(evaluations examples/libraries/grasping.pfl)" --library examples/libraries/grasping.pfl
for f in examples/scripts/*.pf examples/scripts/learned/*.pf; do
  [ "$f" = examples/scripts/listing1.pf ] && continue
  if ! "$codegen" check "$f" >/dev/null 2>&1; then
    echo "btcpp: skipped $f (does not check: the listing's intended error)"
    continue
  fi
  check "$(basename "$f" .pf)" "$f" "d=6:0:0.01" ""
done
custom_evals=$(evaluations "$work/random/custom.pfl")
for f in "$work"/random/r*.pf; do
  if [ "$(cat "${f%.pf}.lib")" = custom ]; then
    check "$(basename "$f" .pf)" "$f" "d=5.5:-1.5:0.01" "$custom_evals" --library "$work/random/custom.pfl"
  else
    check "$(basename "$f" .pf)" "$f" "d=5.5:-1.5:0.01" ""
  fi
done
echo "btcpp: $pass trees equal the interpreter in BehaviorTree.CPP ($ticks ticks compared, two sweeps each), $fail differ"
[ "$fail" -eq 0 ]
