// Included by the build scripts of embedded/firmware-rust and embedded/size-probes/rust:
// the code of a documentation page that they compile for the firmware targets.

/// The ```` ```rust ```` blocks of a markdown page (fences with other info strings, such as
/// `rust,ignore`, are skipped), concatenated in page order.
fn rust_blocks(markdown: &str) -> String {
    let mut out = String::new();
    let mut inside = false;
    for line in markdown.lines() {
        let fence = line.trim_start();
        if inside {
            if fence.starts_with("```") {
                inside = false;
            } else {
                out.push_str(line);
                out.push('\n');
            }
        } else if fence == "```rust" {
            inside = true;
        }
    }
    out
}

/// Writes the Rust code of `docs/<page>` (relative to the repository root `root`) to
/// `out`, and tells cargo to rebuild when the page changes.
fn write_page_code(root: &std::path::Path, page: &str, out: &std::path::Path) {
    let path = root.join("docs").join(page);
    let markdown = std::fs::read_to_string(&path).unwrap();
    let code = rust_blocks(&markdown);
    assert!(!code.is_empty(), "{} has no ```rust block", path.display());
    std::fs::write(out, code).unwrap();
    println!("cargo:rerun-if-changed={}", path.display());
}
