//! Puts the board's memory map where cortex-m-rt's link.x finds it as memory.x: QEMU's
//! mps2-an386 for the Cortex-M4F (thumbv7em), QEMU's microbit for the Cortex-M0 (thumbv6m).
//! Copies the Rust code of docs/firmware.md to `$OUT_DIR/firmware_page.rs`, which the
//! firmware compiles and checks.
use std::{env, fs, path::PathBuf};

include!("../common/doc_blocks.rs");

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    let m0 = env::var("TARGET").unwrap().starts_with("thumbv6m");
    let map: &[u8] = if m0 {
        include_bytes!("memory-microbit.x")
    } else {
        include_bytes!("memory-mps2-an386.x")
    };
    fs::write(out.join("memory.x"), map).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").unwrap());
    write_page_code(
        &manifest.join("../.."),
        "firmware.md",
        &out.join("firmware_page.rs"),
    );
    println!("cargo:rerun-if-changed=memory-mps2-an386.x");
    println!("cargo:rerun-if-changed=memory-microbit.x");
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=../common/doc_blocks.rs");
}
