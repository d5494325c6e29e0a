//! Compiles the timed C loops (`c/loops.c`, `cc -O2`) and links the two native libraries
//! they call through their C ABIs.
//!
//! - the loops: `c/loops.c` includes `../include/spharm.h` and, when sphericart is found,
//!   its wheel's `sphericart.h` (`-DHAVE_SPHERICART`); archived as `libbench_loops.a`.
//! - spharm: the static library `libspharm.a` built by `cargo build --release -p spharm-capi`
//!   (looked for in `$SPHARM_LIB_DIR`, else `../target/release`). It is copied into OUT_DIR
//!   as `libspharm_capi.a` so that its name cannot be confused with the `spharm` rlib that
//!   the Rust API rows depend on. Missing: the build fails (the harness cannot run without it).
//! - sphericart: `libsphericart.so` from the sphericart 2.0.4 wheel (`bench/fetch-peers.sh`
//!   extracts it). Looked for in `$SPHERICART_LIB_DIR`, `bench/vendor/sphericart/lib`, then
//!   `../target/peers/sphericart-2.0.4/sphericart/lib`. Found: linked with an rpath and the
//!   cfg `have_sphericart` is set. Missing: the bench builds without it and prints n/a.
//! - DirectXMath: `XMSHEvalDirection` of a DirectXMath source tree (no package registry has
//!   it; `bench/fetch-peers.sh` says where to put one), looked for in `$DIRECTXMATH_DIR`
//!   (relative: to the repository root), then `../target/peers/DirectXMath`. Found:
//!   `SHMath/DirectXSH.cpp` and the loop `c/dxm.cpp` are compiled with `$CXX` (default
//!   `c++`) `-O2 -std=c++17 -DNDEBUG`, with `c/sal` (empty SAL annotations) on the include
//!   path, archived as `libbench_dxm.a`, linked with libstdc++, and the cfg
//!   `have_directxmath` is set. Missing: the bench builds without it and prints n/a.
//!   Nothing of DirectXMath is in this repository.

use std::env;
use std::path::{Path, PathBuf};

fn main() {
    println!("cargo::rustc-check-cfg=cfg(have_sphericart)");
    println!("cargo::rustc-check-cfg=cfg(have_directxmath)");
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-env-changed=SPHARM_LIB_DIR");
    println!("cargo::rerun-if-env-changed=SPHERICART_LIB_DIR");
    println!("cargo::rerun-if-env-changed=CC");
    println!("cargo::rerun-if-env-changed=CXX");
    println!("cargo::rerun-if-env-changed=DIRECTXMATH_DIR");
    println!("cargo::rerun-if-changed=c/dxm.cpp");
    println!("cargo::rerun-if-changed=c/sal/sal.h");
    println!("cargo::rerun-if-changed=c/loops.c");
    println!("cargo::rerun-if-changed=../include/spharm.h");

    let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").unwrap());
    let root = manifest.parent().unwrap().to_path_buf();
    let out = PathBuf::from(env::var("OUT_DIR").unwrap());

    // ---- sphericart: where ----
    let mut candidates: Vec<PathBuf> = Vec::new();
    if let Some(d) = env::var_os("SPHERICART_LIB_DIR") {
        candidates.push(PathBuf::from(d));
    }
    candidates.push(manifest.join("vendor/sphericart/lib"));
    candidates.push(root.join("target/peers/sphericart-2.0.4/sphericart/lib"));
    let sc_dir = candidates
        .into_iter()
        .find(|d| d.join("libsphericart.so").is_file());
    match &sc_dir {
        Some(dir) => println!(
            "cargo::rerun-if-changed={}",
            dir.join("libsphericart.so").display()
        ),
        None => {
            // Rerun once the peers are fetched (a missing path makes cargo rerun every time).
            let peers = root.join("target/peers");
            println!("cargo::rerun-if-changed={}", peers.display());
            println!(
                "cargo::warning=libsphericart.so not found (run bench/fetch-peers.sh); \
                 building without the sphericart peer"
            );
        }
    }

    // ---- the C loops, static (linked before the libraries they call) ----
    let cc = env::var("CC").unwrap_or_else(|_| "cc".into());
    let obj = out.join("loops.o");
    let mut cmd = std::process::Command::new(&cc);
    cmd.args([
        "-O2",
        "-std=c11",
        "-Wall",
        "-Wextra",
        "-Werror",
        "-fno-strict-aliasing",
        "-c",
    ])
    .arg(manifest.join("c/loops.c"))
    .arg("-I")
    .arg(root.join("include"))
    .arg("-o")
    .arg(&obj);
    if let Some(dir) = &sc_dir {
        cmd.arg("-DHAVE_SPHERICART")
            .arg("-I")
            .arg(dir.join("../include"));
    }
    let st = cmd.status().expect("run the C compiler (set CC)");
    assert!(st.success(), "compiling c/loops.c failed");
    let ar = env::var("AR").unwrap_or_else(|_| "ar".into());
    let lib_loops = out.join("libbench_loops.a");
    let _ = std::fs::remove_file(&lib_loops);
    let st = std::process::Command::new(ar)
        .arg("crs")
        .arg(&lib_loops)
        .arg(&obj)
        .status()
        .expect("run ar");
    assert!(st.success(), "ar failed");
    println!("cargo::rustc-link-search=native={}", out.display());
    println!("cargo::rustc-link-lib=static=bench_loops");

    // ---- spharm, static ----
    let spharm_dir = env::var_os("SPHARM_LIB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target/release"));
    let lib = spharm_dir.join("libspharm.a");
    println!("cargo::rerun-if-changed={}", lib.display());
    if !lib.is_file() {
        panic!(
            "{} not found: build it first with `cargo build --release -p spharm-capi` at the \
             repository root (bench/run.sh does), or set SPHARM_LIB_DIR",
            lib.display()
        );
    }
    let copy = out.join("libspharm_capi.a");
    std::fs::copy(&lib, &copy).expect("copy libspharm.a");
    // libspharm.a carries its own copy of Rust's std (a C program has no other). Linked into
    // this Rust program, its std symbols would clash with ours (rust_eh_personality, ...):
    // keep only the C ABI (spharm_*) global in the copy, as it is for a C program, where
    // those symbols are the only ones anything refers to. DW.ref.* stay global too: they are
    // the COMDAT pointers to the unwinder's personality routine, which the linker merges
    // with ours (same toolchain); localized, the discarded copy would leave dangling
    // .eh_frame references. The spharm code itself is untouched.
    let st = std::process::Command::new(env::var("OBJCOPY").unwrap_or_else(|_| "objcopy".into()))
        .args([
            "--wildcard",
            "--keep-global-symbol=spharm_*",
            "--keep-global-symbol=DW.ref.*",
        ])
        .arg(&copy)
        .status()
        .expect("run objcopy (binutils) on the copy of libspharm.a; set OBJCOPY to another one");
    assert!(st.success(), "objcopy failed on {}", copy.display());
    println!("cargo::rerun-if-env-changed=OBJCOPY");
    println!("cargo::rustc-link-search=native={}", out.display());
    println!("cargo::rustc-link-lib=static=spharm_capi");

    // ---- sphericart, shared ----
    if let Some(dir) = &sc_dir {
        link_sphericart(dir);
    }

    // ---- DirectXMath, compiled from its source tree when there is one ----
    let mut dxm: Vec<PathBuf> = Vec::new();
    if let Some(d) = env::var_os("DIRECTXMATH_DIR") {
        // Relative: to the repository root, where bench/run.sh runs.
        dxm.push(root.join(d));
    }
    dxm.push(root.join("target/peers/DirectXMath"));
    match dxm
        .into_iter()
        .find(|d| d.join("SHMath/DirectXSH.cpp").is_file() && d.join("Inc/DirectXMath.h").is_file())
    {
        Some(dir) => build_directxmath(&manifest, &out, &dir),
        None => {
            let peers = root.join("target/peers");
            println!("cargo::rerun-if-changed={}", peers.display());
            println!(
                "cargo::warning=DirectXMath not found (see bench/fetch-peers.sh: set \
                 DIRECTXMATH_DIR or put its tree in target/peers/DirectXMath); building \
                 without the DirectXMath peer"
            );
        }
    }
}

/// Compiles DirectXMath's SHMath/DirectXSH.cpp and c/dxm.cpp into libbench_dxm.a.
fn build_directxmath(manifest: &Path, out: &Path, dir: &Path) {
    let dir = dir.canonicalize().unwrap();
    for f in [
        "SHMath/DirectXSH.cpp",
        "SHMath/DirectXSH.h",
        "Inc/DirectXMath.h",
    ] {
        println!("cargo::rerun-if-changed={}", dir.join(f).display());
    }
    let cxx = env::var("CXX").unwrap_or_else(|_| "c++".into());
    let compile = |src: &Path, obj: &Path| {
        let st = std::process::Command::new(&cxx)
            .args(["-O2", "-std=c++17", "-DNDEBUG", "-c"])
            .arg(src)
            .arg("-I")
            .arg(manifest.join("c/sal"))
            .arg("-I")
            .arg(dir.join("Inc"))
            .arg("-I")
            .arg(dir.join("SHMath"))
            .arg("-o")
            .arg(obj)
            .status()
            .expect("run the C++ compiler for DirectXMath (set CXX)");
        assert!(st.success(), "compiling {} failed", src.display());
    };
    let objs = [out.join("DirectXSH.o"), out.join("dxm.o")];
    compile(&dir.join("SHMath/DirectXSH.cpp"), &objs[0]);
    compile(&manifest.join("c/dxm.cpp"), &objs[1]);
    let lib = out.join("libbench_dxm.a");
    let _ = std::fs::remove_file(&lib);
    let st = std::process::Command::new(env::var("AR").unwrap_or_else(|_| "ar".into()))
        .arg("crs")
        .arg(&lib)
        .args(&objs)
        .status()
        .expect("run ar");
    assert!(st.success(), "ar failed");
    println!("cargo::rustc-link-lib=static=bench_dxm");
    // DirectXSH.cpp is C++ (its noexcept functions refer to the C++ personality routine).
    println!("cargo::rustc-link-lib=dylib=stdc++");
    println!("cargo::rustc-cfg=have_directxmath");
    println!("cargo::rustc-env=DIRECTXMATH_DIR_USED={}", dir.display());
}

fn link_sphericart(dir: &Path) {
    let dir = dir.canonicalize().unwrap();
    println!("cargo::rustc-link-search=native={}", dir.display());
    println!("cargo::rustc-link-lib=dylib=sphericart");
    println!("cargo::rustc-link-arg=-Wl,-rpath,{}", dir.display());
    // The wheel's libsphericart.so needs its bundled libgomp, found through its own
    // $ORIGIN/../../sphericart.libs rpath at run time; tell the linker too.
    let libs = dir.join("../../sphericart.libs");
    if libs.is_dir() {
        let libs = libs.canonicalize().unwrap();
        println!("cargo::rustc-link-arg=-Wl,-rpath-link,{}", libs.display());
    }
    println!("cargo::rustc-cfg=have_sphericart");
    println!("cargo::rustc-env=SPHERICART_LIB_DIR_USED={}", dir.display());
}
