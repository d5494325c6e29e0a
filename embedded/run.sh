#!/usr/bin/env bash
# Embedded CI for spharm, called by .ci/run as `bash embedded/run.sh` (also runs alone).
#
# 1. Cross builds of the library and of the C library for thumbv7em-none-eabihf
#    (Cortex-M4F), thumbv6m-none-eabi (Cortex-M0, no FPU) and riscv32imac-unknown-none-elf,
#    and a link of every export out of each libspharm.a (no undefined symbol on any target).
# 2. The Rust firmware test (embedded/firmware-rust: cortex-m-rt + semihosting, depends on
#    the spharm crate as a plain no_std rlib) on QEMU's mps2-an386 (Cortex-M4F), and the
#    same firmware built for thumbv6m on QEMU's microbit (Cortex-M0, soft float); then
#    without default features (spharm without heapless) on mps2-an386; the Rust size
#    probes are checked to build.
# 3. The C firmware test (embedded/firmware-c: arm-none-eabi-gcc, include/spharm.h and the
#    thumbv7em libspharm.a) on the same QEMU machine.
# Each firmware prints `N passed, M failed` and exits non-zero on any mismatch, which
# fails this script. The size and cost report is embedded/size-report.sh (not run here).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS=0
step() { printf '\n=== embedded: %s ===\n' "$*"; }

TARGETS=(thumbv7em-none-eabihf thumbv6m-none-eabi riscv32imac-unknown-none-elf)
QEMU=(qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic
      -semihosting-config enable=on,target=native -kernel)
QEMU_M0=(qemu-system-arm -machine microbit -cpu cortex-m0 -nographic
         -semihosting-config enable=on,target=native -kernel)

step "toolchain and packages"
rustup target add "${TARGETS[@]}" >/dev/null
missing=()
for pkg in qemu-system-arm gcc-arm-none-eabi libnewlib-arm-none-eabi; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if ((${#missing[@]})); then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        "${missing[@]}" >/dev/null
fi
qemu-system-arm --version | sed -n 1p
arm-none-eabi-gcc --version | sed -n 1p

step "cross builds: the spharm crate and libspharm.a for ${TARGETS[*]}"
for t in "${TARGETS[@]}"; do
    cargo build -p spharm --release --target "$t"
    # (cargo warns that it drops the cdylib crate type, which bare metal does not have)
    cargo build -p spharm-capi --release --target "$t"
    test -f "target/$t/release/libspharm.a"
done

step "every export links out of each libspharm.a (rust-lld, section GC, no undefined symbol)"
lld="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/rust-lld"
exports=$(sed -n 's/^[a-z0-9_ *]*\b\(spharm_[a-z0-9_]*\)(.*/\1/p' include/spharm.h | sort -u)
mkdir -p target/embedded
for t in "${TARGETS[@]}"; do
    undef=()
    for s in $exports; do undef+=(-u "$s"); done
    "$lld" -flavor gnu --gc-sections -e spharm_status_str "${undef[@]}" \
        "target/$t/release/libspharm.a" -o "target/embedded/all-exports-$t.elf"
    n=$(arm-none-eabi-nm "target/embedded/all-exports-$t.elf" 2>/dev/null | grep -c ' T spharm_' || true)
    want=$(echo "$exports" | wc -w)
    echo "$t: $want exports in include/spharm.h, linked $n"
    ((n == want)) || { echo "embedded: $t: libspharm.a lacks some exports" >&2; exit 1; }
done

run_qemu() { # name qemu-command... elf
    local log="target/embedded/$1.log" rc=0
    shift
    timeout 300 "$@" </dev/null >"$log" 2>&1 || rc=$?
    cat "$log"
    if ((rc != 0)); then
        echo "embedded: $1 FAILED (QEMU exit status $rc; 124 is the timeout)" >&2
        return 1
    fi
    grep -Eq '^[0-9]+ passed, 0 failed$' "$log" || {
        echo "embedded: $1 printed no '0 failed' summary" >&2
        return 1
    }
}

step "Rust firmware test on QEMU mps2-an386 (Cortex-M4F)"
# Its own workspace, so the root's fmt and clippy steps do not see it.
(cd embedded/firmware-rust && cargo fmt --check &&
    cargo clippy --release --locked -- -D warnings && cargo build --release --locked)
run_qemu firmware-rust-m4f "${QEMU[@]}" \
    embedded/firmware-rust/target/thumbv7em-none-eabihf/release/spharm-firmware-test

step "the same Rust firmware test on QEMU microbit (Cortex-M0, no FPU: soft float)"
(cd embedded/firmware-rust && cargo build --release --locked --target thumbv6m-none-eabi)
run_qemu firmware-rust-m0 "${QEMU_M0[@]}" \
    embedded/firmware-rust/target/thumbv6m-none-eabi/release/spharm-firmware-test

step "the Rust firmware test without default features (spharm without heapless) on mps2-an386"
(cd embedded/firmware-rust && cargo clippy --release --locked --no-default-features \
    --target-dir target/no-default-features -- -D warnings &&
    cargo build --release --locked --no-default-features --target-dir target/no-default-features)
nd=embedded/firmware-rust/target/no-default-features/thumbv7em-none-eabihf/release
run_qemu firmware-rust-m4f-no-default-features "${QEMU[@]}" "$nd/spharm-firmware-test"

step "the Rust size probes build (embedded/size-probes/rust, run by size-report.sh)"
(cd embedded/size-probes/rust && cargo fmt --check &&
    cargo clippy --release --target thumbv7em-none-eabihf --features shvec -- -D warnings &&
    cargo clippy --release --target thumbv7em-none-eabihf -- -D warnings)

step "C firmware test on QEMU mps2-an386 (arm-none-eabi-gcc + thumbv7em libspharm.a)"
bash embedded/firmware-c/build.sh "target/thumbv7em-none-eabihf/release/libspharm.a" \
    "target/embedded/firmware-c.elf"
run_qemu firmware-c "${QEMU[@]}" target/embedded/firmware-c.elf

echo
echo "embedded checks finished in ${SECONDS}s"
