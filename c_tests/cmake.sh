#!/usr/bin/env bash
# Checks the CMake build and install of the C library, and every documented way to use it:
#
#   1. cmake configure/build/install of the root CMakeLists.txt into a temporary prefix P;
#      the installed tree (header, libspharm.a, libspharm.so with its SONAME and symlinks,
#      spharm.pc, the CMake package files), and CMAKE_BUILD_TYPE=Debug -> cargo's dev profile
#   2. examples/cmake (find_package(spharm CONFIG)), static and shared, run and checked
#      against its closed form; a version the package must refuse; the package still
#      found after the prefix is moved (it is relocatable)
#   3. pkg-config: cc main.c $(pkg-config --cflags --libs spharm) (shared) and
#      cc -static main.c $(pkg-config --static --cflags --libs spharm) (static)
#   4. examples/cmake with -DSPHARM_SOURCE_DIR (add_subdirectory of this tree)
#   5. the thumbv7em-none-eabihf toolchain file: configure, build, install (libspharm.a
#      only, no system libraries) and a link of examples/cmake/main.c with
#      arm-none-eabi-gcc; skipped, with a message, without arm-none-eabi-gcc or the Rust
#      target. (Running firmware on QEMU is embedded/run.sh's job.)
#
# Usage: bash c_tests/cmake.sh                (needs cmake, pkg-config, a C compiler)
#
# spharm's CMake build directories are kept in target/cmake/ (cargo's incremental state
# makes a rerun cheap); prefixes and consumer builds go to a temporary directory, removed
# on exit. The add_subdirectory consumer reuses target/cmake/host/cargo, and the firmware
# build uses the repository's target/ (the command is the one embedded/run.sh runs, so
# their artifacts are shared). Each check prints ok/FAIL/SKIP; the last line is
# `N passed, M failed`, and the exit status is nonzero if any check failed.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
WORK="$ROOT/target/cmake"
TMP="$(mktemp -d "${TMPDIR:-/tmp}/spharm-cmake.XXXXXX")"
trap 'rm -rf "$TMP"' EXIT
LOGS="$WORK/logs"
mkdir -p "$LOGS"
rm -f "$LOGS"/*.log
# A libspharm.so on LD_LIBRARY_PATH (cargo test exports one) would win over RUNPATH.
unset LD_LIBRARY_PATH

PASSED=0
FAILED=0
N=0

# step NAME COMMAND...: runs COMMAND with its output in a log; prints the log's tail on
# failure. Returns COMMAND's status.
step() {
    local name="$1" log rc=0
    shift
    N=$((N + 1))
    log="${name//[^A-Za-z0-9_.-]/_}"
    log="$LOGS/$(printf '%02d' "$N")-${log:0:40}.log"
    "$@" >"$log" 2>&1 || rc=$?
    if ((rc == 0)); then
        PASSED=$((PASSED + 1))
        printf 'ok    %s\n' "$name"
    else
        FAILED=$((FAILED + 1))
        printf 'FAIL  %s (exit status %d; %s)\n' "$name" "$rc" "$log"
        tail -n 30 "$log" | sed 's/^/      | /'
    fi
    return $rc
}
skip() { printf 'SKIP  %s\n' "$*"; }
# expect_eq WHAT GOT WANT: for use inside step (prints both on mismatch)
expect_eq() {
    if [[ "$2" != "$3" ]]; then
        printf '%s: got [%s], want [%s]\n' "$1" "$2" "$3"
        return 1
    fi
}

for tool in cmake pkg-config cc readelf; do
    if ! command -v "$tool" >/dev/null; then
        echo "error: $tool not found (apt-get install cmake pkg-config gcc binutils)" >&2
        echo "0 passed, 1 failed"
        exit 1
    fi
done
JOBS=(-j 2)

# The version and SONAME the install must have, read here from capi/Cargo.toml: 0.y.z is
# ABI 0.y (Cargo's semver rule), x.y.z with x >= 1 is ABI x.
VERSION="$(awk '/^\[/ { sec = $0 } sec == "[package]" && /^version *=/ {
    gsub(/[^0-9.]/, ""); print; exit }' capi/Cargo.toml)"
IFS=. read -r V_MAJOR V_MINOR _ <<<"$VERSION"
if ((V_MAJOR == 0)); then SOVER="0.$V_MINOR"; else SOVER="$V_MAJOR"; fi
SONAME="libspharm.so.$SOVER"
echo "== spharm $VERSION (SONAME $SONAME), cmake $(cmake --version | sed -n '1s/.* //p')"

# fresh_configure DIR ARGS...: a clean CMake configure that keeps DIR/cargo (cargo's
# incremental state) and nothing else.
fresh_configure() {
    local dir="$1"
    shift
    rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
    cmake -S "$ROOT" -B "$dir" "$@"
}

# run_consumer BIN: runs one build of examples/cmake/main.c (it checks its own output
# against the closed form and exits 1 on a mismatch).
# `producer | grep -q` would end the pipe at the first match, killing the producer with
# SIGPIPE, which pipefail reports as a failure (exit 141): the greps read all their input.
run_consumer() { "$1" && "$1" | grep -c ' ok$' | grep -x 3 >/dev/null; }
needs_so() { readelf -d "$1" | grep "NEEDED.*\[$SONAME\]" >/dev/null; }
no_so() { ! readelf -d "$1" | grep 'NEEDED.*libspharm' >/dev/null; }

# --- 1. host build and install ------------------------------------------------------------
P="$TMP/prefix"
host_install() {
    echo "== host: configure, build, install (build dir target/cmake/host, prefix $P)"
    step "configure" fresh_configure "$WORK/host" || return 1
    step "build (cargo through cmake --build)" cmake --build "$WORK/host" "${JOBS[@]}" ||
        return 1
    step "install --prefix" cmake --install "$WORK/host" --prefix "$P" || return 1

    check_tree() {
        local f
        for f in include/spharm.h lib/libspharm.a "lib/libspharm.so.$VERSION" \
            lib/pkgconfig/spharm.pc lib/cmake/spharm/spharmConfig.cmake \
            lib/cmake/spharm/spharmConfigVersion.cmake; do
            [[ -f "$P/$f" && ! -L "$P/$f" ]] || { echo "missing file: $f"; return 1; }
        done
        expect_eq "lib/$SONAME" "$(readlink "$P/lib/$SONAME")" "libspharm.so.$VERSION" &&
            expect_eq lib/libspharm.so "$(readlink "$P/lib/libspharm.so")" "$SONAME" &&
            cmp include/spharm.h "$P/include/spharm.h" || return 1
        if [[ -f include/spharm.hpp ]]; then
            cmp include/spharm.hpp "$P/include/spharm.hpp" || return 1
        else
            [[ ! -e "$P/include/spharm.hpp" ]] || return 1
        fi
        find "$P" | sort
    }
    step "installed tree" check_tree

    check_soname() {
        readelf -d "$P/lib/libspharm.so.$VERSION" | tee /dev/stderr | grep \
            "SONAME.*\[$SONAME\]" >/dev/null
    }
    step "SONAME $SONAME (readelf -d)" check_soname

    check_pc() {
        export PKG_CONFIG_PATH="$P/lib/pkgconfig"
        cat "$P/lib/pkgconfig/spharm.pc"
        expect_eq modversion "$(pkg-config --modversion spharm)" "$VERSION" &&
            expect_eq cflags "$(pkg-config --cflags spharm | xargs)" "-I$P/include" &&
            expect_eq libs "$(pkg-config --libs spharm | xargs)" "-L$P/lib -lspharm" &&
            expect_eq "libs --static" "$(pkg-config --static --libs spharm | xargs)" \
                "-L$P/lib -lspharm -lm -lpthread -ldl"
    }
    step "spharm.pc (pkg-config --modversion, --cflags, --libs, --static)" check_pc

    check_debug() {
        cmake -S "$ROOT" -B "$TMP/debug" -DCMAKE_BUILD_TYPE=Debug &&
            grep -qx 'SPHARM_CARGO_PROFILE:STRING=dev' "$TMP/debug/CMakeCache.txt"
    }
    step "CMAKE_BUILD_TYPE=Debug selects cargo's dev profile" check_debug
}

# --- 2. find_package consumer ------------------------------------------------------------
find_package_consumer() {
    echo "== examples/cmake with find_package(spharm CONFIG) from $P"
    local b="$TMP/app-find"
    build_find() {
        cmake -S examples/cmake -B "$b" -DCMAKE_PREFIX_PATH="$P" &&
            cmake --build "$b" "${JOBS[@]}"
    }
    step "consumer: configure + build" build_find || return 1
    run_static() { run_consumer "$b/irradiance" && no_so "$b/irradiance"; }
    step "consumer: spharm::spharm (static) runs, matches the closed form" run_static
    run_shared() { run_consumer "$b/irradiance_shared" && needs_so "$b/irradiance_shared"; }
    step "consumer: spharm::spharm_shared runs, loads $SONAME" run_shared

    refuses_next() {
        local v="$V_MAJOR.$((V_MINOR + 1))" d="$TMP/version-check"
        ((V_MAJOR == 0)) || v="$((V_MAJOR + 1)).0"
        mkdir -p "$d"
        printf 'cmake_minimum_required(VERSION 3.16)\nproject(v LANGUAGES C)\n%s\n' \
            "find_package(spharm $v CONFIG REQUIRED)" >"$d/CMakeLists.txt"
        if cmake -S "$d" -B "$d/build" -DCMAKE_PREFIX_PATH="$P"; then
            echo "find_package(spharm $v) accepted $VERSION"
            return 1
        fi
    }
    step "find_package refuses an incompatible version" refuses_next
}

relocated_consumer() {
    echo "== the installed package after moving the prefix"
    local moved="$TMP/moved" b="$TMP/app-moved"
    build_moved() {
        cmake -S examples/cmake -B "$b" -DCMAKE_PREFIX_PATH="$moved" &&
            cmake --build "$b" "${JOBS[@]}" && run_consumer "$b/irradiance" &&
            run_consumer "$b/irradiance_shared" &&
            ! grep -rqF "$P/" "$b/CMakeCache.txt" "$b/CMakeFiles"
    }
    mv "$P" "$moved"
    step "moved prefix: configure + build + run (no path to the old prefix)" build_moved
    mv "$moved" "$P"
}

# --- 3. pkg-config ---------------------------------------------------------------------------
pkg_config_consumer() {
    echo "== cc + pkg-config (PKG_CONFIG_PATH=$P/lib/pkgconfig)"
    export PKG_CONFIG_PATH="$P/lib/pkgconfig"
    local m=examples/cmake/main.c o="$TMP/pc"
    local cflags=(-std=c99 -Wall -Wextra -Wpedantic -Werror)
    mkdir -p "$o"
    pc_shared() {
        # shellcheck disable=SC2046 # (pkg-config's output is meant to be split)
        cc "${cflags[@]}" "$m" $(pkg-config --cflags --libs spharm) \
            -Wl,-rpath,"$(pkg-config --variable=libdir spharm)" -o "$o/shared" &&
            run_consumer "$o/shared" && needs_so "$o/shared"
    }
    step "pkg-config, shared: cc main.c \$(pkg-config --cflags --libs spharm)" pc_shared
    pc_static() {
        # shellcheck disable=SC2046
        cc -static "${cflags[@]}" "$m" $(pkg-config --static --cflags --libs spharm) \
            -o "$o/static" && run_consumer "$o/static" &&
            readelf -d "$o/static" | grep 'no dynamic section' >/dev/null
    }
    step "pkg-config, static: cc -static main.c \$(pkg-config --static --cflags --libs spharm)" \
        pc_static
}

# --- 4. add_subdirectory ------------------------------------------------------------------
subdirectory_consumer() {
    echo "== examples/cmake with add_subdirectory(spharm source tree)"
    local b="$TMP/app-subdir"
    build_subdir() {
        cmake -S examples/cmake -B "$b" -DSPHARM_SOURCE_DIR="$ROOT" \
            -DSPHARM_CARGO_TARGET_DIR="$WORK/host/cargo" && cmake --build "$b" "${JOBS[@]}"
    }
    step "add_subdirectory: configure + build" build_subdir || return 1
    run_subdir() {
        run_consumer "$b/irradiance" && no_so "$b/irradiance" &&
            run_consumer "$b/irradiance_shared" && needs_so "$b/irradiance_shared"
    }
    step "add_subdirectory: static and shared run, match the closed form" run_subdir
}

# --- 5. firmware toolchain file ----------------------------------------------------------
firmware() {
    local t=thumbv7em-none-eabihf
    echo "== $t: cmake/$t.cmake"
    if ! command -v arm-none-eabi-gcc >/dev/null; then
        skip "$t: arm-none-eabi-gcc not found (apt-get install gcc-arm-none-eabi" \
            "libnewlib-arm-none-eabi)"
        return 0
    fi
    if [[ ! -d "$(rustc --print sysroot)/lib/rustlib/$t" ]]; then
        skip "$t: the Rust target is not installed (rustup target add $t)"
        return 0
    fi
    local fp="$TMP/prefix-$t" b="$TMP/app-$t" tc="$ROOT/cmake/$t.cmake"
    step "$t: configure" fresh_configure "$WORK/$t" -DCMAKE_TOOLCHAIN_FILE="$tc" \
        -DSPHARM_CARGO_TARGET_DIR="$ROOT/target" || return 1
    step "$t: build" cmake --build "$WORK/$t" "${JOBS[@]}" || return 1
    step "$t: install" cmake --install "$WORK/$t" --prefix "$fp" || return 1

    check_fw_tree() {
        find "$fp" | sort
        [[ -f "$fp/lib/libspharm.a" && -f "$fp/include/spharm.h" ]] || return 1
        ! compgen -G "$fp/lib/libspharm.so*" >/dev/null || { echo "has a .so"; return 1; }
        local cfg="$fp/lib/cmake/spharm/spharmConfig.cmake"
        expect_eq "machines in libspharm.a" \
            "$(readelf -h "$fp/lib/libspharm.a" | sed -n 's/^ *Machine: *//p' | sort -u)" ARM &&
            grep -q '^Libs.private: *$' "$fp/lib/pkgconfig/spharm.pc" &&
            grep -q '^set(spharm_BARE_METAL ON)$' "$cfg" &&
            grep -q 'INTERFACE_LINK_LIBRARIES ""' "$cfg"
    }
    step "$t: installed tree (ARM libspharm.a, no .so, no system libraries)" check_fw_tree

    build_fw_app() {
        cmake -S examples/cmake -B "$b" -DCMAKE_TOOLCHAIN_FILE="$tc" \
            -DCMAKE_FIND_ROOT_PATH="$fp" -DCMAKE_EXE_LINKER_FLAGS="--specs=nosys.specs \
-Wl,--no-warn-rwx-segments -Wl,--no-warn-execstack" &&
            cmake --build "$b" "${JOBS[@]}" &&
            readelf -h "$b/irradiance" | grep 'Machine:.*ARM' >/dev/null &&
            arm-none-eabi-nm "$b/irradiance" | grep ' T spharm_irradiance_f64$' >/dev/null &&
            [[ ! -e "$b/irradiance_shared" ]]
    }
    step "$t: find_package consumer links with arm-none-eabi-gcc (not run)" build_fw_app
}

if host_install; then
    find_package_consumer
    pkg_config_consumer
    relocated_consumer
    subdirectory_consumer
else
    echo "== the host build or install failed: the consumer checks did not run"
fi
firmware

echo "logs: $LOGS"
echo "$PASSED passed, $FAILED failed"
((FAILED == 0))
