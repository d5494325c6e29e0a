#!/usr/bin/env bash
# Builds and runs the C and C++ tests of the C ABI against include/spharm.h (and the C++
# layer include/spharm.hpp) only, each linked once against libspharm.a and once against
# libspharm.so; and the C code of docs/c-renderer.md, extracted from the page (see
# DOC_PAGES below).
#
# Usage: c_tests/run.sh [plain|sanitize|valgrind|all]      (default: plain; any directory)
#
#   plain     gcc -std=c99 -Wall -Wextra -Wpedantic -Werror -O1 (C),
#             g++ -std=c++11 -Wall -Wextra -Werror -pthread -O1 (C++, spharm.h), and the C++
#             layer's test (spharm.hpp) twice, -std=c++17 and -std=c++20, with -Wpedantic
#             -fno-exceptions -fno-rtti
#   sanitize  the same plus -fsanitize=address,undefined -fno-omit-frame-pointer, run with
#             ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
#   valgrind  the plain static builds under valgrind --error-exitcode=99 --leak-check=full
#             -q (skipped, with a message, when valgrind is not installed)
#   all       the three in turn
#
# Every mode first checks include/spharm.hpp without running anything: it names every
# function spharm.h declares, and its fixed-size forms reject arrays that are too short
# (c_tests/hpp_fixed_sizes.cpp: each case compiles at the right size and fails to compile one
# element short, under C++17 and C++20); each check counts as one test.
#
# The libraries are built with CARGO_TARGET_DIR=<repo>/target/c_tests (this script also
# runs from inside `cargo test`, which holds the default target dir); binaries go to
# target/c_tests/bin/<mode>/, each program's stdout and stderr to target/c_tests/logs/.
# Every program prints `N passed, M failed` last; the script sums them into one final
# line of the same form and exits nonzero if any program failed, crashed or reported a
# sanitizer or valgrind error.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

MODE="${1:-plain}"
case "$MODE" in
plain | sanitize | valgrind | all) ;;
-h | --help)
    sed -n '2,28p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
*)
    echo "usage: c_tests/run.sh [plain|sanitize|valgrind|all]" >&2
    exit 2
    ;;
esac

TARGET="$ROOT/target/c_tests"
LIBDIR="$TARGET/release"
BINROOT="$TARGET/bin"
LOGDIR="$TARGET/logs"
DATA="$ROOT/tests/data"
CC="${CC:-gcc}"
CXX="${CXX:-g++}"
CARGO_BIN="${CARGO:-cargo}"

C_TESTS=(test_basis test_legendre test_lighting test_projection test_coeffs test_rotate test_convert test_errors test_formats test_accumulate test_truncation test_gradient test_reconstruct test_product)
# C++ tests: program name -> source (c_tests/<source>.cpp) and standard.
CXX_TESTS=(test_cpp test_hpp17 test_hpp20)
declare -A CXX_SRC=([test_cpp]=test_cpp [test_hpp17]=test_hpp [test_hpp20]=test_hpp)
declare -A CXX_STD=([test_cpp]=c++11 [test_hpp17]=c++17 [test_hpp20]=c++20)
# The C code of the docs/ pages: docs/<page>.md's ```c blocks, in order, are one translation
# unit (#line directives point messages at the page), linked with c_tests/test_docs_<page>.c
# (dashes as underscores), which calls it and checks the results. A page that includes
# <GL/...> also links libOpenGL (Debian: libgl-dev libopengl-dev); without them the page is
# skipped with a message, except under CI=true, where that is an error.
DOC_PAGES=(c-renderer)
DOC_TESTS=()
# The C++ layer: no exceptions, no RTTI, pedantic.
HPP_FLAGS=(-Wpedantic -fno-exceptions -fno-rtti)

CFLAGS=(-std=c99 -Wall -Wextra -Wpedantic -Werror -O1 -I "$ROOT/include")
CXXFLAGS=(-Wall -Wextra -Werror -pthread -O1 -I "$ROOT/include")
SANFLAGS=(-fsanitize=address,undefined -fno-omit-frame-pointer)
STATIC_LIBS=("$LIBDIR/libspharm.a" -lm -lpthread -ldl)
SHARED_LIBS=(-L "$LIBDIR" -l:libspharm.so "-Wl,-rpath,$LIBDIR" -lm)

# `cargo test` exports LD_LIBRARY_PATH with target/debug first, and RUNPATH yields to it: a
# stale libspharm.so there (one without the newest exports) would be loaded instead of ours.
unset LD_LIBRARY_PATH

echo "== building libspharm (CARGO_TARGET_DIR=target/c_tests)"
CARGO_TARGET_DIR="$TARGET" "$CARGO_BIN" build --release -p spharm-capi
for f in libspharm.a libspharm.so; do
    if [[ ! -f "$LIBDIR/$f" ]]; then
        echo "error: $LIBDIR/$f was not built" >&2
        exit 1
    fi
done
mkdir -p "$BINROOT" "$LOGDIR"

# Extracts the pages' C code to target/c_tests/docs/<page>.c and fills DOC_TESTS.
declare -A DOC_LIBS=() DOC_PAGE=()
extract_docs() {
    local page name src
    mkdir -p "$TARGET/docs"
    for page in "${DOC_PAGES[@]}"; do
        name="test_docs_${page//-/_}"
        src="$TARGET/docs/$page.c"
        awk -v file="docs/$page.md" '
            inside && /^```/ { inside = 0; next }
            inside { print; next }
            /^```c[[:space:]]*$/ { inside = 1; n++; printf "#line %d \"%s\"\n", NR + 1, file }
            END { if (n == 0) { print "no ```c block in " file > "/dev/stderr"; exit 1 } }
        ' "docs/$page.md" >"$src"
        DOC_LIBS[$name]=""
        if grep -q '^#include <GL/' "$src"; then
            if ! printf '#include <GL/glcorearb.h>\nint main(void) { return 0; }\n' |
                "$CC" -x c - -lOpenGL -o "$TARGET/docs/gl-probe" 2>/dev/null; then
                if [[ "${CI:-}" == true ]]; then
                    echo "error: docs/$page.md needs GL/glcorearb.h and libOpenGL" \
                        "(apt-get install libgl-dev libopengl-dev)" >&2
                    exit 1
                fi
                echo "== SKIPPING docs/$page.md: no GL/glcorearb.h or libOpenGL" \
                    "(apt-get install libgl-dev libopengl-dev)"
                continue
            fi
            DOC_LIBS[$name]="-lOpenGL"
        fi
        DOC_TESTS+=("$name")
        DOC_PAGE[$name]="$page"
    done
}
extract_docs

TOTAL_PASSED=0
TOTAL_FAILED=0
BAD_RUNS=()

# build <variant> <extra flags...>: compiles every test once and links it twice, to
# bin/<variant>/<name>-static and bin/<variant>/<name>-shared.
build() {
    local variant="$1"
    shift
    local dir="$BINROOT/$variant" name
    mkdir -p "$dir"
    echo "== compiling ($variant)"
    for name in "${C_TESTS[@]}"; do
        "$CC" "${CFLAGS[@]}" "$@" -c "c_tests/$name.c" -o "$dir/$name.o"
        "$CC" "$@" "$dir/$name.o" "${STATIC_LIBS[@]}" -o "$dir/$name-static"
        "$CC" "$@" "$dir/$name.o" "${SHARED_LIBS[@]}" -o "$dir/$name-shared"
    done
    local libs
    for name in ${DOC_TESTS[@]+"${DOC_TESTS[@]}"}; do
        # shellcheck disable=SC2206 # DOC_LIBS holds a word list
        libs=(${DOC_LIBS[$name]})
        "$CC" "${CFLAGS[@]}" "$@" -c "$TARGET/docs/${DOC_PAGE[$name]}.c" -o "$dir/$name-page.o"
        "$CC" "${CFLAGS[@]}" "$@" -c "c_tests/$name.c" -o "$dir/$name.o"
        "$CC" "$@" "$dir/$name.o" "$dir/$name-page.o" "${STATIC_LIBS[@]}" ${libs[@]+"${libs[@]}"} \
            -o "$dir/$name-static"
        "$CC" "$@" "$dir/$name.o" "$dir/$name-page.o" "${SHARED_LIBS[@]}" ${libs[@]+"${libs[@]}"} \
            -o "$dir/$name-shared"
    done
    for name in "${CXX_TESTS[@]}"; do
        local extra=()
        if [[ "${CXX_SRC[$name]}" == test_hpp ]]; then
            extra=("${HPP_FLAGS[@]}")
        fi
        "$CXX" "-std=${CXX_STD[$name]}" "${CXXFLAGS[@]}" "${extra[@]}" "$@" \
            -c "c_tests/${CXX_SRC[$name]}.cpp" -o "$dir/$name.o"
        "$CXX" -pthread "$@" "$dir/$name.o" "${STATIC_LIBS[@]}" -o "$dir/$name-static"
        "$CXX" -pthread "$@" "$dir/$name.o" "${SHARED_LIBS[@]}" -o "$dir/$name-shared"
    done
    # The shared builds must load libspharm.so, the static ones must not.
    if command -v readelf >/dev/null 2>&1; then
        for name in "${C_TESTS[@]}" "${CXX_TESTS[@]}" ${DOC_TESTS[@]+"${DOC_TESTS[@]}"}; do
            if ! readelf -d "$dir/$name-shared" | grep 'NEEDED.*\[libspharm\.so\]' >/dev/null; then
                echo "error: $dir/$name-shared does not load libspharm.so" >&2
                exit 1
            fi
            if readelf -d "$dir/$name-static" | grep 'NEEDED.*libspharm' >/dev/null; then
                echo "error: $dir/$name-static loads libspharm dynamically" >&2
                exit 1
            fi
        done
    fi
}

# run <label> <command...>: runs one test program, parses its last stdout line and adds
# it to the totals. A crash, a missing summary line or a nonzero exit with 0 failures (a
# sanitizer or valgrind report) counts as one more failure.
run() {
    local label="$1"
    shift
    local log="$LOGDIR/${label//[^A-Za-z0-9_.-]/_}"
    local rc=0 last passed failed
    "$@" >"$log.out" 2>"$log.err" || rc=$?
    last="$(tail -n 1 "$log.out" 2>/dev/null || true)"
    if [[ "$last" =~ ^([0-9]+)\ passed,\ ([0-9]+)\ failed$ ]]; then
        passed="${BASH_REMATCH[1]}"
        failed="${BASH_REMATCH[2]}"
    else
        passed=0
        failed=0
        last="(no summary line)"
    fi
    TOTAL_PASSED=$((TOTAL_PASSED + passed))
    TOTAL_FAILED=$((TOTAL_FAILED + failed))
    if [[ $rc -ne 0 || $failed -ne 0 || "$last" == "(no summary line)" ]]; then
        if [[ $failed -eq 0 ]]; then
            TOTAL_FAILED=$((TOTAL_FAILED + 1))
        fi
        BAD_RUNS+=("$label")
        printf '%-34s %s   FAILED (exit status %d)\n' "$label" "$last" "$rc"
        echo "---- last lines of $log.out"
        tail -n 40 "$log.out" || true
        echo "---- last lines of $log.err"
        tail -n 40 "$log.err" || true
        echo "----"
    else
        printf '%-34s %s\n' "$label" "$last"
        if [[ -s "$log.err" ]]; then
            echo "  (stderr: $log.err)"
            head -n 5 "$log.err"
        fi
    fi
}

# count_check <label> <ok>: one check of the header, counted like a test.
count_check() {
    if [[ "$2" == 1 ]]; then
        TOTAL_PASSED=$((TOTAL_PASSED + 1))
    else
        TOTAL_FAILED=$((TOTAL_FAILED + 1))
        BAD_RUNS+=("$1")
        echo "FAILED: $1"
    fi
}

# Static checks of include/spharm.hpp (see the top of this file).
header_checks() {
    echo "== checking include/spharm.hpp"
    local name missing=() ok
    # Declarations in spharm.h are the lines outside comments that name spharm_<op>(.
    for name in $(grep -E '^[^ /*#].*spharm_[a-z0-9_]+\(' include/spharm.h |
        grep -oE 'spharm_[a-z0-9_]+\(' | tr -d '('); do
        grep -qE "::$name\(" include/spharm.hpp || missing+=("$name")
    done
    if [[ ${#missing[@]} -gt 0 ]]; then
        echo "spharm.hpp does not call: ${missing[*]}"
        count_check "spharm.hpp wraps every spharm.h function" 0
    else
        count_check "spharm.hpp wraps every spharm.h function" 1
    fi

    local std n log="$LOGDIR/hpp_fixed_sizes.err"
    local src="c_tests/hpp_fixed_sizes.cpp"
    local cases
    cases="$(grep -cE '^#if WANT\([0-9]+\)' "$src")"
    for std in c++17 c++20; do
        # Every case at the right size compiles, warnings as errors.
        ok=1
        "$CXX" "-std=$std" "${CXXFLAGS[@]}" "${HPP_FLAGS[@]}" -fsyntax-only -DSPHARM_SHORT=0 \
            -DCASE=0 "$src" 2>"$log" || ok=0
        [[ $ok == 1 ]] || cat "$log"
        count_check "$std: fixed-size forms compile at the right sizes" "$ok"
        for n in $(seq 1 "$cases"); do
            ok=1
            "$CXX" "-std=$std" "${CXXFLAGS[@]}" "${HPP_FLAGS[@]}" -fsyntax-only \
                -DSPHARM_SHORT=0 "-DCASE=$n" "$src" 2>"$log" || ok=0
            if "$CXX" "-std=$std" "${CXXFLAGS[@]}" "${HPP_FLAGS[@]}" -fsyntax-only \
                -DSPHARM_SHORT=1 "-DCASE=$n" "$src" 2>"$log"; then
                echo "case $n compiled with an array one element short"
                ok=0
            elif ! grep -qE 'static.assert|deleted function|no matching function' "$log"; then
                echo "case $n failed for another reason:"
                head -n 20 "$log"
                ok=0
            fi
            count_check "$std: fixed-size case $n rejects a short array" "$ok"
        done
    done
    echo "spharm.hpp checks: $TOTAL_PASSED passed, $TOTAL_FAILED failed"
}

run_all() {
    local variant="$1" link name
    shift
    for link in static shared; do
        for name in "${C_TESTS[@]}" "${CXX_TESTS[@]}" ${DOC_TESTS[@]+"${DOC_TESTS[@]}"}; do
            run "[$variant $link] $name" "$@" "$BINROOT/$variant/$name-$link" "$DATA"
        done
    done
}

do_plain() {
    build plain
    echo "== running (plain)"
    run_all plain
}

do_sanitize() {
    build sanitize "${SANFLAGS[@]}"
    echo "== running (sanitize)"
    run_all sanitize env ASAN_OPTIONS=detect_leaks=1 \
        UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
}

do_valgrind() {
    if ! command -v valgrind >/dev/null 2>&1; then
        echo "== valgrind is not installed: SKIPPING the valgrind runs" \
            "(apt-get install valgrind)"
        return 0
    fi
    if [[ ! -x "$BINROOT/plain/test_basis-static" || "$MODE" == valgrind ]]; then
        build plain
    fi
    echo "== running (valgrind, static builds)"
    local name
    for name in "${C_TESTS[@]}" "${CXX_TESTS[@]}" ${DOC_TESTS[@]+"${DOC_TESTS[@]}"}; do
        run "[valgrind static] $name" valgrind --error-exitcode=99 --leak-check=full -q \
            "$BINROOT/plain/$name-static" "$DATA"
    done
}

# The README's C quick start: README.md's ```c block must be the marked region of
# examples/c/quickstart.c, and that file must compile with the strict flags, link and run.
readme_checks() {
    echo "== checking README.md's C quick start against examples/c/quickstart.c"
    local src="examples/c/quickstart.c" ok=1 block region
    block="$(awk '/^```c$/ { f = 1; next } f && /^```$/ { exit } f' README.md)"
    region="$(sed -n '\|^/\* README.md quick start: begin \*/$|,\|^/\* README.md quick start: end \*/$|p' "$src" |
        sed '1d;$d')"
    if [[ -z "$block" || -z "$region" ]]; then
        echo "no \`\`\`c block in README.md, or no marked region in $src"
        ok=0
    elif [[ "$block" != "$region" ]]; then
        echo "README.md's \`\`\`c block differs from the marked region of $src:"
        diff <(printf '%s\n' "$block") <(printf '%s\n' "$region") || true
        ok=0
    fi
    count_check "README.md's C block is $src's region" "$ok"
    ok=1
    local bin="$BINROOT/quickstart"
    "$CC" "${CFLAGS[@]}" "$src" "${STATIC_LIBS[@]}" -o "$bin" || ok=0
    if [[ $ok == 1 ]] && ! "$bin" >"$LOGDIR/quickstart.out" 2>&1; then
        cat "$LOGDIR/quickstart.out"
        ok=0
    fi
    count_check "$src compiles (strict flags), links and runs" "$ok"
}

header_checks
readme_checks

case "$MODE" in
plain) do_plain ;;
sanitize) do_sanitize ;;
valgrind) do_valgrind ;;
all)
    do_plain
    do_sanitize
    do_valgrind
    ;;
esac

if [[ ${#BAD_RUNS[@]} -gt 0 ]]; then
    echo "== failed runs: ${BAD_RUNS[*]}"
fi
echo "$TOTAL_PASSED passed, $TOTAL_FAILED failed"
if [[ $TOTAL_FAILED -ne 0 || ${#BAD_RUNS[@]} -gt 0 ]]; then
    exit 1
fi
