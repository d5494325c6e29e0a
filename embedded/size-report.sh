#!/usr/bin/env bash
# Size and cost report of spharm on the Cortex-M4F (thumbv7em-none-eabihf), one command:
#
#   bash embedded/size-report.sh            # markdown on stdout, also target/embedded/size-report.md
#
# 1. Flash bytes (.text + .rodata) that a firmware links out of libspharm.a, with section
#    GC, for (a) the l <= 2 evaluation, (b) that plus RGB irradiance, (c) the runtime-lmax
#    evaluation, (d) every export; libspharm.a built at opt-level "s" and 3. A probe is
#    size-probes/entry.s linked with `-u` for the exports it calls; its 2 bytes are
#    subtracted. The functions that (b) links are listed, to show what section GC keeps.
#    Then the Rust API: embedded/size-probes/rust, a staticlib of probe_* functions
#    (docs/firmware.md's code; a run-time band limit kept with slices and with ShVec), each
#    linked alone the same way, built with spharm's default features off and with its
#    `heapless` feature on, and their worst-case stack; and the Rust firmware test's
#    flash and RAM with and without its ShVec checks (the `heapless` feature).
# 2. Worst-case stack of every export: the library built on nightly with
#    -Z emit-stack-sizes, every export linked, size-probes/stack.py over frame sizes and
#    the call graph of the disassembly.
# 3. Instructions executed per call on the Cortex-M4F: size-probes/icount.c on QEMU's
#    mps2-an386 with -icount shift=10 (CMSDK timer0 ticks / 25.6).
# 4. The goals, met or not, the stack goals export by export.
# Needs what embedded/run.sh installs, and a nightly toolchain for step 2 (installed with
# rustup here when missing). Takes about two minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
T=thumbv7em-none-eabihf
out_dir="$root/target/embedded"
report="$out_dir/size-report.md"
mkdir -p "$out_dir"
log() { printf '[size-report] %s\n' "$*" >&2; }

CFLAGS=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
exports=$(sed -n 's/^[a-z0-9_ *]*\b\(spharm_[a-z0-9_]*\)(.*/\1/p' include/spharm.h | sort -u)

rustup target add "$T" >/dev/null
if ! rustup run nightly rustc --version >/dev/null 2>&1; then
    rustup toolchain install nightly --profile minimal >/dev/null
fi
rustup target add --toolchain nightly "$T" >/dev/null

# libspharm.a at both opt-levels (stable), and with stack sizes (nightly).
build() { # log-name: runs the rest as the cargo command, quiet unless it fails
    local name=$1
    shift
    if ! "$@" >"$out_dir/$name.log" 2>&1; then
        cat "$out_dir/$name.log" >&2
        exit 1
    fi
}
for opt in s 3; do
    log "building libspharm.a at opt-level $opt"
    CARGO_TARGET_DIR="$out_dir/opt-$opt" CARGO_PROFILE_RELEASE_OPT_LEVEL=$opt \
        build "build-$opt" cargo build -p spharm-capi --release --target "$T"
    log "building libspharm.a at opt-level $opt on nightly with -Z emit-stack-sizes"
    CARGO_TARGET_DIR="$out_dir/stack-$opt" CARGO_PROFILE_RELEASE_OPT_LEVEL=$opt \
        RUSTFLAGS="-Z emit-stack-sizes" \
        build "build-stack-$opt" cargo +nightly build -p spharm-capi --release --target "$T"
done
lib() { echo "$out_dir/opt-$1/$T/release/libspharm.a"; }

# link_probe LIB OUT SYMBOL...: the probe ELF; prints .text + .rodata - 2.
link_probe() {
    local lib=$1 elf=$2
    shift 2
    local u=()
    for s in "$@"; do u+=("-Wl,-u,$s"); done
    arm-none-eabi-gcc "${CFLAGS[@]}" -nostdlib -nostartfiles -Wl,--gc-sections \
        -Wl,-e,probe_entry -Wl,--no-warn-execstack ${u[@]+"${u[@]}"} \
        embedded/size-probes/entry.s "$lib" -o "$elf"
    arm-none-eabi-size -A "$elf" |
        awk '$1 == ".text" || $1 == ".rodata" { s += $2 } END { print s - 2 }'
}

declare -A flash
probes=(a b c d)
declare -A syms=(
    [a]="spharm_eval_l2_f32"
    [b]="spharm_eval_l2_f32 spharm_irradiance_l2_rgb_f32"
    [c]="spharm_eval_f32"
    [d]="$exports"
)
declare -A what=(
    [a]="(a) l <= 2 eval: \`spharm_eval_l2_f32\`"
    [b]="(b) l <= 2 eval + RGB irradiance: (a) + \`spharm_irradiance_l2_rgb_f32\`"
    [c]="(c) runtime-lmax eval: \`spharm_eval_f32\`"
    [d]="(d) everything: all $(echo "$exports" | wc -w) exports"
)
for opt in s 3; do
    for p in "${probes[@]}"; do
        # shellcheck disable=SC2086
        flash[$p$opt]=$(link_probe "$(lib $opt)" "$out_dir/probe-$p-$opt.elf" ${syms[$p]})
    done
done
# The Rust probes: without features (spharm's heapless off), with spharm's heapless on and
# nothing calling it, and with the ShVec probes too; their stack on nightly (the last).
probe_dir=embedded/size-probes/rust
rust_probes=(probe_page_lighting probe_page_shade probe_slices probe_shvec probe_slices_all
    probe_shvec_all)
declare -A rflash rstack
for opt in s 3; do
    for feat in off heapless shvec; do
        log "building the Rust size probes at opt-level $opt, features: $feat"
        features=()
        [[ $feat == off ]] || features=(--features "$feat")
        CARGO_TARGET_DIR="$out_dir/rust-probes-$opt-$feat" CARGO_PROFILE_RELEASE_OPT_LEVEL=$opt \
            build "build-rust-probes-$opt-$feat" cargo build --release --target "$T" \
            --manifest-path "$probe_dir/Cargo.toml" ${features[@]+"${features[@]}"}
        rlib="$out_dir/rust-probes-$opt-$feat/$T/release/libspharm_size_probe.a"
        for p in "${rust_probes[@]}"; do
            if [[ $feat != shvec && $p == probe_shvec* ]]; then
                rflash[$p$opt$feat]="-"
                continue
            fi
            rflash[$p$opt$feat]=$(link_probe "$rlib" "$out_dir/rust-$p-$opt-$feat.elf" "$p")
        done
    done
    log "building the Rust size probes at opt-level $opt on nightly with -Z emit-stack-sizes"
    CARGO_TARGET_DIR="$out_dir/rust-probes-stack-$opt" CARGO_PROFILE_RELEASE_OPT_LEVEL=$opt \
        RUSTFLAGS="-Z emit-stack-sizes" build "build-rust-probes-stack-$opt" \
        cargo +nightly build --release --target "$T" --manifest-path "$probe_dir/Cargo.toml" \
        --features shvec
    u=()
    for p in "${rust_probes[@]}"; do u+=("-Wl,-u,$p"); done
    arm-none-eabi-gcc "${CFLAGS[@]}" -nostdlib -nostartfiles -Wl,--gc-sections \
        -Wl,-e,probe_entry -T embedded/common/mps2-an386.ld -Wl,--no-warn-rwx-segments \
        -Wl,--no-warn-execstack "${u[@]}" embedded/size-probes/entry.s \
        "$out_dir/rust-probes-stack-$opt/$T/release/libspharm_size_probe.a" \
        -o "$out_dir/rust-probes-stack-$opt.elf"
    python3 embedded/size-probes/stack.py "$out_dir/rust-probes-stack-$opt.elf" include/spharm.h \
        --prefix=probe_ >"$out_dir/rust-probes-stack-$opt.tsv" 2>/dev/null
    while IFS=$'\t' read -r name bytes _flag _chain; do
        rstack[$name$opt]="$bytes"
    done <"$out_dir/rust-probes-stack-$opt.tsv"
done

# The Rust firmware test (its own .cargo/config.toml picks the target and link.x): without
# features, with spharm's heapless on and nothing calling it, and with its ShVec checks.
# Flash .vector_table + .text + .rodata + .data, RAM .data + .bss.
declare -A fw_flash fw_ram
for feat in off heapless shvec; do
    log "building the Rust firmware test, features: $feat"
    case $feat in
    off) features=(--no-default-features) ;;
    heapless) features=(--no-default-features --features spharm/heapless) ;;
    shvec) features=() ;;
    esac
    (cd embedded/firmware-rust && CARGO_TARGET_DIR="$out_dir/firmware-rust-$feat" \
        build "build-firmware-rust-$feat" cargo build --release --locked \
        ${features[@]+"${features[@]}"})
    elf="$out_dir/firmware-rust-$feat/$T/release/spharm-firmware-test"
    fw_flash[$feat]=$(arm-none-eabi-size -A "$elf" | awk '$1 == ".vector_table" ||
        $1 == ".text" || $1 == ".rodata" || $1 == ".data" { s += $2 } END { print s }')
    fw_ram[$feat]=$(arm-none-eabi-size -A "$elf" |
        awk '$1 == ".data" || $1 == ".bss" { s += $2 } END { print s }')
    # The functions linked, by name without the hash.
    arm-none-eabi-nm -C --defined-only "$elf" | awk '$2 ~ /^[Tt]$/ { $1 = ""; $2 = ""; print }' |
        sed -E 's/::h[0-9a-f]{16}$//' | sort -u >"$out_dir/firmware-rust-$feat.functions"
done
if cmp -s "$out_dir/firmware-rust-off.functions" "$out_dir/firmware-rust-heapless.functions"; then
    fw_same="the same $(wc -l <"$out_dir/firmware-rust-off.functions") functions as without"
else
    fw_same="other functions than without (target/embedded/firmware-rust-*.functions)"
fi

data_d=$(arm-none-eabi-size -A "$out_dir/probe-d-3.elf" |
    awk '$1 == ".data" || $1 == ".bss" { s += $2 } END { print s + 0 }')

# Stack: every export linked with the stack-size sections kept.
declare -A stack
for opt in s 3; do
    u=()
    for s in $exports; do u+=("-Wl,-u,$s"); done
    arm-none-eabi-gcc "${CFLAGS[@]}" -nostdlib -nostartfiles -Wl,--gc-sections \
        -Wl,-e,probe_entry -T embedded/common/mps2-an386.ld -Wl,--no-warn-rwx-segments \
        -Wl,--no-warn-execstack "${u[@]}" embedded/size-probes/entry.s \
        "$out_dir/stack-$opt/$T/release/libspharm.a" -o "$out_dir/stack-$opt.elf"
    python3 embedded/size-probes/stack.py "$out_dir/stack-$opt.elf" include/spharm.h \
        >"$out_dir/stack-$opt.tsv" 2>"$out_dir/stack-$opt.note"
    while IFS=$'\t' read -r name bytes flag _chain; do
        stack[$name$opt]="$bytes"
        [[ $flag == - ]] || stack[$name$opt]="$bytes $flag"
    done <"$out_dir/stack-$opt.tsv"
    python3 embedded/size-probes/stack.py "$out_dir/stack-$opt.elf" include/spharm.h \
        --frames >"$out_dir/stack-$opt-frames.tsv" 2>/dev/null
done

# Instructions per call.
declare -A icount
for opt in s 3; do
    log "instruction counts at opt-level $opt (QEMU -icount shift=10)"
    arm-none-eabi-gcc "${CFLAGS[@]}" -std=c99 -O2 -Wall -Wextra -Werror -Iinclude \
        -Iembedded/common -ffunction-sections -nostartfiles --specs=nosys.specs \
        -T embedded/common/mps2-an386.ld -Wl,--gc-sections -Wl,--no-warn-rwx-segments \
        -Wl,--no-warn-execstack embedded/size-probes/icount.c embedded/common/startup.c \
        "$(lib $opt)" -o "$out_dir/icount-$opt.elf"
    timeout 120 qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic \
        -semihosting-config enable=on,target=native -icount shift=10 \
        -kernel "$out_dir/icount-$opt.elf" </dev/null >"$out_dir/icount-$opt.log" 2>&1
    grep -q '^icount done$' "$out_dir/icount-$opt.log" || {
        cat "$out_dir/icount-$opt.log" >&2
        exit 1
    }
    while read -r _ name n; do
        icount[$name$opt]=$n
    done < <(grep -E '^icount spharm_' "$out_dir/icount-$opt.log")
done

# The stack goals: the l <= 2 paths and the everyday per-direction calls within 512 bytes,
# the image projections within 2 KiB, everything else within 1 KiB.
stack_group() { # export -> small / image / rest
    case $1 in
    *_l2_* | *_l2 | spharm_eval_f32 | spharm_eval_f64 | spharm_irradiance_f32 | \
        spharm_irradiance_f64 | spharm_rotate_f32 | spharm_rotate_f64 | \
        spharm_project_directional_* | spharm_convolve_*) echo small ;;
    spharm_project_equirect_* | spharm_project_cubemap_*) echo image ;;
    *) echo rest ;;
    esac
}
stack_limit() { case $1 in small) echo 512 ;; image) echo 2048 ;; *) echo 1024 ;; esac; }
stack_goal() {
    case $1 in
    small) echo "<= 512 B: the l <= 2 paths, eval, irradiance, rotate, project_directional, convolve" ;;
    image) echo "<= 2 KiB: the image projections" ;;
    *) echo "<= 1 KiB: every other export" ;;
    esac
}

verdict() { # value limit -> "met" / "not met"
    awk -v v="$1" -v l="$2" 'BEGIN { print (v + 0 < l + 0) ? "met" : "not met" }'
}
max_stack() { # opt [f32 only] -> "bytes name"
    for s in $exports; do echo "${stack[$s$1]%% *} $s"; done | sort -n | tail -n1
}
over_512() { # opt [suffix] -> count of exports (ending in suffix) above 512 bytes
    for s in $exports; do
        [[ $s == *${2:-} ]] && echo "${stack[$s$1]%% *}"
    done | awk '$1 > 512 { n++ } END { print n + 0 }'
}

{
    rustc_v=$(rustc --version | cut -d' ' -f2)
    nightly_v=$(rustc +nightly --version | cut -d' ' -f2-3)
    qemu_v=$(qemu-system-arm --version | sed -n 1p | awk '{print $4}')
    echo "Measured by \`bash embedded/size-report.sh\` (rustc $rustc_v, profile release: fat"
    echo "LTO, one codegen unit; arm-none-eabi-gcc section GC; QEMU $qemu_v mps2-an386)."
    echo
    echo "**Flash**, bytes of .text + .rodata a firmware links out of the thumbv7em libspharm.a"
    echo "(section GC; .data and .bss stay $data_d bytes even with every export):"
    echo
    echo '| what the firmware calls | opt-level "s" | opt-level 3 |'
    echo '| --- | ---: | ---: |'
    for p in "${probes[@]}"; do
        echo "| ${what[$p]} | ${flash[${p}s]} | ${flash[${p}3]} |"
    done
    echo
    echo "What (b) links at opt-level s, all of it (\`nm --size-sort\`):"
    echo
    arm-none-eabi-nm -S -C --size-sort "$out_dir/probe-b-s.elf" |
        sed -E 's/::h[0-9a-f]{16}$//; s/\[[0-9a-f]{16}\]//g' |
        while read -r _addr size type name; do
            [[ $type == [TtWwRr] && $name != probe_entry ]] || continue
            printf '`%s` %d, ' "$name" "$((16#$size))"
        done | sed 's/, $//'
    echo
    echo
    echo "**Rust API, and the \`heapless\` feature.** The same measure for a Rust firmware:"
    echo "\`size-probes/rust\` is a static library of \`probe_*\` functions that call spharm's"
    echo "Rust API (fat LTO), each linked alone, built three ways: *off*, spharm without default"
    echo "features (\`libm\` its only dependency); *on*, spharm's \`heapless\` feature on and"
    echo "nothing calling it; *all*, with the \`ShVec\` probes (h) and (j) in the library too."
    echo "Flash in bytes; stack the worst case of the probe and all it calls (*all*):"
    echo
    echo '| what the probe calls | "s" off | "s" on | "s" all | 3 off | 3 on | 3 all | stack "s" | stack 3 |'
    echo '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |'
    declare -A rwhat=(
        [probe_page_lighting]="(e) docs/firmware.md \`lighting\`: a sun and a sky, l <= 2 RGB"
        [probe_page_shade]="(f) docs/firmware.md \`shade\`: \`irradiance_l2_rgb\`"
        [probe_slices]="(g) \`bands_for_tolerance\` of a band-16 light, those bands copied into a \`[f32; 81]\`, \`irradiance\`"
        [probe_shvec]="(h) (g) with \`ShVec::<f32, 81>::from_slice\` and \`.irradiance\`"
        [probe_slices_all]="(i) (g), then \`eval\`, \`rotate::by_matrix\`, \`convolve\`, \`window::apply\` and \`irradiance\` at lmax 2 and 8 on the buffer"
        [probe_shvec_all]="(j) (i) with the \`ShVec\` methods (\`eval\`, \`rotate\`, \`convolve\`, \`window\`, \`extend_to\`, \`truncate_to\`)"
    )
    for p in "${rust_probes[@]}"; do
        row="| ${rwhat[$p]}"
        for opt in s 3; do
            for feat in off heapless shvec; do row+=" | ${rflash[$p$opt$feat]}"; done
        done
        echo "$row | ${rstack[${p}s]:-?} | ${rstack[${p}3]:-?} |"
    done
    same=yes
    for p in probe_page_lighting probe_page_shade probe_slices probe_slices_all; do
        for opt in s 3; do
            [[ ${rflash[${p}${opt}off]} == "${rflash[${p}${opt}heapless]}" ]] || same=no
        done
    done
    if [[ $same == yes ]]; then
        echo
        echo "*off* and *on* are equal byte for byte: the feature costs nothing that is not"
        echo "called. Compare (h) with (g) and (j) with (i) in *all*, the same library (with more"
        echo "callers, LTO inlines the shared functions differently, which moves (g) and (i) by a"
        echo "few hundred bytes against *on*)."
    else
        echo
        echo "*off* and *on* differ for some probe above; compare (h) with (g) and (j) with (i)"
        echo "in *all*, the same library."
    fi
    echo
    echo "The Rust firmware test (\`firmware-rust\`, opt-level 3): flash (.vector_table + .text +"
    echo ".rodata + .data) ${fw_flash[off]} bytes without features, ${fw_flash[heapless]} with spharm's"
    echo "\`heapless\` on and nothing calling it ($fw_same; a feature changes the crate's"
    echo "hash, and code generation may move a function's size by a few bytes),"
    echo "${fw_flash[shvec]} with its ShVec checks (which"
    echo "bring \`bands_for_tolerance\`, band-16 projection and rotation, convolution, and"
    echo "their checks); static RAM (.data + .bss) ${fw_ram[off]}, ${fw_ram[heapless]} and"
    echo "${fw_ram[shvec]} bytes. A \`ShVec<f32, CAP>\` is \`4 CAP + 4\` bytes where it is declared"
    echo "(the firmware checks \`size_of\`), and \`eval\` takes \`4 CAP\` more of stack for the"
    echo "basis."
    echo
    echo "**Instructions executed per call** on the Cortex-M4F (QEMU \`-icount shift=10\`,"
    echo "CMSDK timer0 ticks / 25.6; from the function's first instruction to its return):"
    echo
    echo '| call | opt-level "s" | opt-level 3 |'
    echo '| --- | ---: | ---: |'
    for n in spharm_eval_l2_f32 spharm_irradiance_l2_rgb_f32 "spharm_eval_f32(lmax=2)" \
        "spharm_eval_f32(lmax=8)" "spharm_eval_f32(lmax=16)" "spharm_irradiance_f32(lmax=2)" \
        "spharm_project_directional_f32(lmax=2)" "spharm_rotate_f32(lmax=2)" \
        "spharm_rotate_f32(lmax=8)"; do
        echo "| \`$n\` | ${icount[${n}s]%.0} | ${icount[${n}3]%.0} |"
    done
    echo
    echo "**Worst-case stack**, bytes, of each export and everything it calls (nightly"
    echo "\`-Z emit-stack-sizes\` for the frames, the disassembly for the call graph;"
    echo "\`size-probes/stack.py\`). No export has a frame that depends on \`lmax\` or on a buffer"
    echo "length, so these hold for every band limit. \"+ callback\": plus the stack of the C"
    echo "callback."
    echo
    echo '| export | f32 "s" | f32 3 | f64 "s" | f64 3 |'
    echo '| --- | ---: | ---: | ---: | ---: |'
    for stem in $(echo "$exports" | sed 's/_f32$//; s/_f64$//' | sort -u); do
        if [[ -n "${stack[${stem}_f32s]:-}" ]]; then
            echo "| \`${stem}_f32/_f64\` | ${stack[${stem}_f32s]} | ${stack[${stem}_f323]} |" \
                "${stack[${stem}_f64s]} | ${stack[${stem}_f643]} |"
        else
            # One export without an _f32/_f64 pair (spharm_status_str, spharm_accumulator_len,
            # spharm_accumulate_merge_f64): its own row.
            for name in "$stem" "${stem}_f64" "${stem}_f32"; do
                if [[ -n "${stack[${name}s]:-}" ]]; then
                    echo "| \`$name\` | ${stack[${name}s]} | ${stack[${name}3]} | | |"
                    break
                fi
            done
        fi
    done
    echo
    if arm-none-eabi-nm "$out_dir/stack-s.elf" | grep -q rem_pio2_large; then
        echo "libm's large-argument reduction (\`rem_pio2_large\`, a 768-byte frame) is linked."
    else
        echo "libm's large-argument reduction (\`rem_pio2_large\`) is not linked, even with every"
        echo "export: angles are reduced by \`src/trig.rs\` within \`ANGLE_MAX\`."
    fi
    echo
    echo "Above 512 bytes at opt-level 3:"
    awk -F'\t' '$2 > 512 { printf "%s`%s` %d", sep, $1, $2; sep = ", " } END { print "." }' \
        "$out_dir/stack-3.tsv"
    echo
    echo "($(sed 's/^# //' "$out_dir/stack-3.note"), at opt-level 3.) The deepest chains at"
    echo "opt-level 3, each function's own frame after its name (all of them:"
    echo "\`target/embedded/stack-3-frames.tsv\`):"
    echo
    sort -t$'\t' -k2,2nr "$out_dir/stack-3-frames.tsv" | awk 'NR <= 6' |
        awk -F'\t' '{ printf "- `%s` %s: %s\n", $1, $2, $4 }'
    echo
    echo "**Stack against the goals** (opt-level s, worst over both precisions; these frames do"
    echo "not depend on \`lmax\`, so the l <= 8 goal is the goal at every band limit):"
    echo
    echo "| goal | exports | largest | over the goal | |"
    echo "| --- | ---: | --- | --- | --- |"
    for group in small image rest; do
        n_in=0 worst=0 worst_name="" over=""
        for s in $exports; do
            [[ $(stack_group "$s") == "$group" ]] || continue
            b=${stack[${s}s]%% *}
            n_in=$((n_in + 1))
            if ((b > worst)); then worst=$b worst_name=$s; fi
            ((b > $(stack_limit "$group"))) && over+="\`$s\` $b, "
        done
        verdict=met
        [[ -n $over ]] && verdict="not met"
        echo "| $(stack_goal "$group") | $n_in | $worst (\`$worst_name\`) | ${over%, } | $verdict |"
    done
    echo
    b_s=${flash[bs]}
    read -r ms_bytes ms_name < <(max_stack s)
    read -r m3_bytes m3_name < <(max_stack 3)
    e2s=${icount[spharm_eval_l2_f32s]}
    e23=${icount[spharm_eval_l2_f323]}
    evs=${icount[spharm_eval_f32(lmax=2)s]}
    ev3=${icount[spharm_eval_f32(lmax=2)3]}
    echo "**Goals:**"
    echo
    echo "| goal | measured | |"
    echo "| --- | --- | --- |"
    echo "| (b) under 1 KiB of flash at opt-level s | $b_s bytes | $(verdict "$b_s" 1024) |"
    echo "| no function above 512 bytes of stack for l <= 8 | largest $ms_bytes (\`$ms_name\`) at s," \
        "$m3_bytes (\`$m3_name\`) at 3; above 512: $(over_512 s) exports at s ($(over_512 s _f32)" \
        "of them _f32), $(over_512 3) at 3 ($(over_512 3 _f32) _f32) |" \
        "$(verdict "$ms_bytes" 513) |"
    echo "| \`spharm_eval_l2_f32\` under 60 instructions | ${e2s%.0} at s, ${e23%.0} at 3 |" \
        "$(verdict "$(printf '%s\n%s\n' "$e2s" "$e23" | sort -n | tail -n1)" 60) |"
    echo "| \`spharm_eval_f32\` at lmax 2 under 110 instructions | ${evs%.0} at s, ${ev3%.0} at 3 |" \
        "$(verdict "$(printf '%s\n%s\n' "$evs" "$ev3" | sort -n | tail -n1)" 110) |"
} | tee "$report"
log "written to $report"
