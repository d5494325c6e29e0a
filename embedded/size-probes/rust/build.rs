//! Copies the Rust code of docs/firmware.md to `$OUT_DIR/firmware_page.rs`.
use std::{env, path::PathBuf};

include!("../../common/doc_blocks.rs");

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").unwrap());
    write_page_code(
        &manifest.join("../../.."),
        "firmware.md",
        &out.join("firmware_page.rs"),
    );
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=../../common/doc_blocks.rs");
}
