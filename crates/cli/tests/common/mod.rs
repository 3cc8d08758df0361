//! Helpers the end-to-end CLI tests share: running the binary and naming paths.

use std::path::Path;
use std::process::Command;

/// Runs `factored-neus --quiet ARGS`; returns whether it succeeded and its stdout followed by its stderr.
pub fn run(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .arg("--quiet")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ),
    )
}

/// The path as a command-line argument.
pub fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}
