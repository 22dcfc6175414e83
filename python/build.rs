//! Reads the kernel's version from its manifest (`../Cargo.toml`, section
//! `[package]`) and exports it as `GRASPSPAN_KERNEL_VERSION`, which becomes
//! `graspspan.__version__`. The build stops when this crate's own version
//! (the wheel's) differs from it, so the two cannot drift apart.

use std::path::Path;

fn main() {
    let manifest_dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let kernel_manifest = Path::new(&manifest_dir).join("..").join("Cargo.toml");
    println!("cargo:rerun-if-changed={}", kernel_manifest.display());
    println!("cargo:rerun-if-changed=build.rs");
    let text = std::fs::read_to_string(&kernel_manifest).unwrap_or_else(|e| {
        panic!(
            "cannot read the kernel manifest {}: {e}",
            kernel_manifest.display()
        )
    });
    let kernel = package_version(&text)
        .unwrap_or_else(|| panic!("no [package] version in {}", kernel_manifest.display()));
    let own = std::env::var("CARGO_PKG_VERSION").unwrap_or_default();
    if kernel != own {
        panic!(
            "python/Cargo.toml has version {own} but the kernel is {kernel}: keep them equal \
             (the wheel's version is python/Cargo.toml's)"
        );
    }
    println!("cargo:rustc-env=GRASPSPAN_KERNEL_VERSION={kernel}");
}

/// The `version = "..."` value of the `[package]` table (the only TOML this
/// needs: one key of one table, as cargo writes it).
fn package_version(text: &str) -> Option<String> {
    let mut in_package = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_package = line == "[package]";
            continue;
        }
        if !in_package {
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        if key.trim() == "version" {
            return Some(value.trim().trim_matches('"').to_string());
        }
    }
    None
}
