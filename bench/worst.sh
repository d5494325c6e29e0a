#!/usr/bin/env bash
# The worst-case time of every export at its everyday sizes (and at its own documented
# maximum where that can be run), timed in C through include/spharm.h against the default
# release libspharm.a: prints a markdown table (see bench/c/worst.c for sizes and method).
#
#   bash bench/worst.sh [--only TEXT]
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p spharm-capi >&2
mkdir -p target/bench
cc -std=c99 -O2 -Wall -Wextra -Werror -Iinclude bench/c/worst.c target/release/libspharm.a \
    -lm -lpthread -ldl -o target/bench/worst
exec target/bench/worst "$@"
