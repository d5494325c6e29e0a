#!/usr/bin/env bash
# Robustness CI for spharm: Miri over the C ABI's unit tests, and fuzzing of the C ABI.
# Run from anywhere as `bash .ci/robustness.sh` (on a fresh machine too: it installs what
# it needs). The stress suite (tests/stress.rs) and the property tests
# (tests/properties.rs) are ordinary test targets, run by the README's `cargo test`.
#
#   FUZZ_SECONDS=60   seconds of fuzzing per target (0: replay the corpora only)
#   SKIP_MIRI=1       leave out the Miri runs
#
# Steps:
# 1. nightly with miri and rust-src (rustup), a C++ compiler for libFuzzer (apt);
# 2. every spharm_* function of include/spharm.h is exercised by the fuzz targets and by
#    the FFI unit tests (capi/src/ffi/tests/);
# 3. Miri: `cargo +nightly miri test -p spharm-capi --lib` (all of capi/src/ffi/tests/,
#    band limits <= 3) for s390x-unknown-linux-gnu (64-bit, big-endian) and
#    armv7-unknown-linux-gnueabihf (32-bit, like the firmware target), side by side. Not
#    for the x86_64 host: there libm's sqrt is inline assembly, which Miri cannot
#    interpret; on these targets libm is plain Rust. Miri builds their sysroots from rust-src itself.
# 4. the fuzz targets (fuzz/, cargo-fuzz layout) built with the flags cargo-fuzz passes
#    (SanitizerCoverage, AddressSanitizer, debug assertions, overflow checks) by plain
#    cargo, so cargo-fuzz need not be installed;
# 5. every committed input (fuzz/corpus/<target>, fuzz/regressions/<target>) replayed once;
# 6. each target fuzzed for FUZZ_SECONDS, two at a time (the machine has two cores), new
#    inputs into a scratch corpus; a crash fails the script and names its input file.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"

step() { printf '\n=== robustness: %s ===\n' "$*"; }
SECONDS=0
FUZZ_SECONDS="${FUZZ_SECONDS:-60}"
TARGETS=(basis lighting projection coeffs reconstruct formats)
MIRI_TARGETS=(s390x-unknown-linux-gnu armv7-unknown-linux-gnueabihf)
PASSED=0

step "toolchain"
if ! rustup toolchain list | grep '^nightly' >/dev/null; then
    rustup toolchain install nightly --profile minimal
fi
rustup component add miri rust-src --toolchain nightly
if ! command -v c++ >/dev/null 2>&1; then
    apt-get update -qq
    apt-get install -y -qq g++ >/dev/null
fi
cargo +nightly --version
cargo +nightly miri --version

step "every export of include/spharm.h is fuzzed and unit-tested"
# The typed exports are called through the methods of shared tables (`c_eval` for
# spharm_eval_f64 and spharm_eval_f32), so a typed export counts as covered in a tree where
# its method is called; every other export must be named there.
TABLES=capi/src/ffi/tests/table
declare -A method=()
while read -r m f64 f32; do
    method[$f64]=$m
    method[$f32]=$m
done < <(cat "$TABLES"/*.rs | tr '\n' ' ' | sed 's/;/;\n/g' |
    sed -n 's/.*[[:space:]]\(c_[a-z0-9_]*\)(.*=>[[:space:]]*\(spharm_[a-z0-9_]*\),[[:space:]]*\(spharm_[a-z0-9_]*\);.*/\1 \2 \3/p')
[[ ${#method[@]} -gt 0 ]] || { echo "error: no exports read from $TABLES" >&2; exit 1; }
missing=0
for name in $(grep -o 'spharm_[a-z0-9_]*(' include/spharm.h | tr -d '(' | sort -u); do
    for f in fuzz/fuzz_targets capi/src/ffi/tests; do
        if [[ -n "${method[$name]:-}" ]]; then
            found=$(grep -rlE "::${method[$name]}\b" "$f" | grep -v "^$TABLES/" || true)
        else
            found=$(grep -rlw "$name" "$f" | grep -v "^$TABLES/" || true)
        fi
        if [[ -z "$found" ]]; then
            echo "error: $name is not used in $f" >&2
            missing=1
        fi
    done
done
[[ $missing -eq 0 ]]
echo "all $(grep -o 'spharm_[a-z0-9_]*(' include/spharm.h | sort -u | wc -l) exports covered"
PASSED=$((PASSED + 1))

if [[ "${SKIP_MIRI:-0}" != 1 ]]; then
    # Miri interprets on one thread, so the targets run side by side (the machine has two
    # cores); each log is printed whole once its run ends, and any failure fails the step.
    step "Miri: the C ABI's unit tests on ${MIRI_TARGETS[*]}"
    for target in "${MIRI_TARGETS[@]}"; do
        cargo +nightly miri setup --target "$target"
    done
    mkdir -p target/miri-logs
    pids=()
    for target in "${MIRI_TARGETS[@]}"; do
        (
            start=$SECONDS
            # One target directory each: cargo holds its lock while the tests run.
            if CARGO_TARGET_DIR="target/miri-$target" \
                cargo +nightly miri test -p spharm-capi --lib --target "$target" \
                >"target/miri-logs/$target.log" 2>&1; then rc=0; else rc=$?; fi
            echo "Miri on $target: $((SECONDS - start)) s, exit $rc" >>"target/miri-logs/$target.log"
            exit $rc
        ) &
        pids+=($!)
    done
    failed=0
    for i in "${!pids[@]}"; do
        if wait "${pids[$i]}"; then rc=0; else rc=$?; fi
        step "Miri log: ${MIRI_TARGETS[$i]}"
        cat "target/miri-logs/${MIRI_TARGETS[$i]}.log"
        if [[ $rc -ne 0 ]]; then
            failed=1
        else
            PASSED=$((PASSED + 1))
        fi
    done
    [[ $failed -eq 0 ]]
fi

step "fuzz targets: build (SanitizerCoverage + AddressSanitizer, as cargo-fuzz does)"
HOST="$(rustc +nightly -vV | sed -n 's/^host: //p')"
FUZZ_RUSTFLAGS=(
    -Cpasses=sancov-module
    -Cllvm-args=-sanitizer-coverage-level=4
    -Cllvm-args=-sanitizer-coverage-inline-8bit-counters
    -Cllvm-args=-sanitizer-coverage-pc-table
    -Cllvm-args=-sanitizer-coverage-trace-compares
    -Cllvm-args=-sanitizer-coverage-stack-depth
    --cfg fuzzing
    -Zsanitizer=address
    -Cdebug-assertions
    -Coverflow-checks
)
# --target keeps these flags off build scripts and proc macros.
(cd fuzz && RUSTFLAGS="${FUZZ_RUSTFLAGS[*]}" cargo +nightly build --release \
    --target "$HOST" --bins)
BIN="$ROOT/fuzz/target/$HOST/release"
WORK="$ROOT/fuzz/target/fuzz-run"
ART="$ROOT/fuzz/artifacts"
rm -rf "$WORK"
mkdir -p "$WORK" "$ART"
for t in "${TARGETS[@]}"; do
    mkdir -p "fuzz/corpus/$t" "fuzz/regressions/$t" "$WORK/$t"
done
PASSED=$((PASSED + 1))

step "fuzz targets: replay every committed input once"
for t in "${TARGETS[@]}"; do
    n=$(find "fuzz/corpus/$t" "fuzz/regressions/$t" -type f | wc -l)
    "$BIN/$t" -runs=0 -artifact_prefix="$ART/$t-" "fuzz/corpus/$t" "fuzz/regressions/$t" \
        >"$WORK/$t-replay.log" 2>&1 || {
        tail -n 60 "$WORK/$t-replay.log"
        echo "error: $t fails on a committed input (artifact in fuzz/artifacts/)" >&2
        exit 1
    }
    echo "$t: $n inputs replayed"
done
PASSED=$((PASSED + 1))

if [[ "$FUZZ_SECONDS" -gt 0 ]]; then
    step "fuzz targets: ${FUZZ_SECONDS} s each, two at a time"
    # fuzz <target>: new inputs go to the scratch corpus (first directory); the committed
    # ones seed it.
    fuzz() {
        "$BIN/$1" "$WORK/$1" "fuzz/corpus/$1" "fuzz/regressions/$1" \
            -max_total_time="$FUZZ_SECONDS" -max_len=512 -timeout=10 -rss_limit_mb=2048 \
            -print_final_stats=1 -artifact_prefix="$ART/$1-" >"$WORK/$1.log" 2>&1
    }
    failed=()
    for ((i = 0; i < ${#TARGETS[@]}; i += 2)); do
        pids=()
        for t in "${TARGETS[@]:i:2}"; do
            fuzz "$t" &
            pids+=("$!:$t")
        done
        for p in "${pids[@]}"; do
            wait "${p%%:*}" || failed+=("${p#*:}")
        done
    done
    for t in "${TARGETS[@]}"; do
        runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$WORK/$t.log" | tail -n 1)
        cov=$(grep -o 'cov: [0-9]*' "$WORK/$t.log" | tail -n 1)
        echo "$t: ${runs:-?} executions, ${cov:-cov: ?}, corpus $(find "$WORK/$t" -type f | wc -l) new inputs"
    done
    if [[ ${#failed[@]} -gt 0 ]]; then
        for t in "${failed[@]}"; do
            echo "---- $t"
            grep -E -A 12 'panicked|ERROR: AddressSanitizer|ERROR: libFuzzer' "$WORK/$t.log" | head -n 40
        done
        echo "error: fuzzing found a failure in: ${failed[*]}. The input is in fuzz/artifacts/;" \
            "reproduce with fuzz/target/$HOST/release/<target> <file>, and keep it in" \
            "fuzz/regressions/<target>/ once understood." >&2
        exit 1
    fi
    PASSED=$((PASSED + 1))
fi

echo
echo "robustness checks finished in ${SECONDS}s"
echo "robustness: $PASSED passed, 0 failed"
