//! Build script: compiles the reference table into the firmware and picks the
//! linker memory map for the target.
//!
//! The table is every `STRIDE`-th grasp of `tests/data/grasps.txt` with its
//! labels from `tests/data/labels.txt` (the independent ground truth: an LP
//! on bracketing polyhedral cones, see `tests/data/README.md`) and the
//! answers the kernel gives on the host, so the firmware can check that
//! every target answers like the host.

use std::env;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

/// Every STRIDE-th reference grasp goes into the table (2,800 / 7 = 400).
const STRIDE: usize = 7;

fn main() {
    let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("manifest dir"));
    let out = PathBuf::from(env::var("OUT_DIR").expect("out dir"));
    let data = manifest.join("../../tests/data");
    write_table(&data, &out);
    select_memory_map(&manifest, &out);
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=memory");
}

/// One reference line: 28 f32 values and the 6 labels.
struct Reference {
    line: usize,
    values: [f32; 28],
    labels: [u8; 6],
}

/// Every `STRIDE`-th reference grasp, read by the test kit's loaders (the
/// same reading every host test makes of the set).
fn read_references(data: &Path) -> Vec<Reference> {
    for file in ["grasps.txt", "labels.txt"] {
        println!("cargo:rerun-if-changed={}", data.join(file).display());
    }
    graspspan_testkit::load_reference()
        .iter()
        .step_by(STRIDE)
        .map(|r| Reference {
            line: r.line - 1,
            values: values_of(&r.grasp),
            labels: [
                r.force,
                r.torques[0],
                r.torques[1],
                r.torques[2],
                r.torques[3],
                r.closure,
            ],
        })
        .collect()
}

/// The 28 numbers of a grasp: each contact's seven fields in turn.
fn values_of(grasp: &graspspan::Grasp) -> [f32; 28] {
    let fields = grasp.contacts.map(|c| graspspan_testkit::fields(&c));
    core::array::from_fn(|i| fields[i / 7][i % 7])
}

/// The host's verdicts as bits: 0 forces, 1..=4 torques about contact
/// 0..=3, 5 force closure.
fn host_answers(values: &[f32; 28]) -> u8 {
    let grasp = graspspan_testkit::grasp_of(values);
    let report = graspspan::filter_report(&grasp).expect("reference grasps are valid");
    let closure = graspspan::force_closure(&grasp).expect("reference grasps are valid");
    let mut bits = u8::from(report.forces.spans());
    for (k, t) in report.torques.iter().enumerate() {
        bits |= u8::from(t.spans()) << (k + 1);
    }
    bits | u8::from(closure.is_force_closure()) << 5
}

fn write_table(data: &Path, out: &Path) {
    let mut references = read_references(data);
    flip_label_for_self_test(&mut references);
    let mut src = String::new();
    writeln!(src, "/// Reference cases compiled in by build.rs.").unwrap();
    writeln!(src, "pub static CASES: [Case; {}] = [", references.len()).unwrap();
    for r in &references {
        let bits: Vec<String> = r
            .values
            .iter()
            .map(|x| format!("{:#010x}", x.to_bits()))
            .collect();
        writeln!(
            src,
            "    Case {{ line: {}, values: [{}], labels: {:?}, host: {:#04x} }},",
            r.line,
            bits.join(", "),
            r.labels,
            host_answers(&r.values)
        )
        .unwrap();
    }
    writeln!(src, "];").unwrap();
    write_bad(data, &mut src);
    fs::write(out.join("table.rs"), src).expect("write table.rs");
}

/// `GRASPSPAN_FW_FLIP_LABEL=i` inverts the force label of table case `i`
/// (when it is 0 or 1): `qemu-test` builds such an image once to show that a
/// wrong answer is caught and turns into a failing exit status.
fn flip_label_for_self_test(references: &mut [Reference]) {
    println!("cargo:rerun-if-env-changed=GRASPSPAN_FW_FLIP_LABEL");
    let Ok(index) = env::var("GRASPSPAN_FW_FLIP_LABEL") else {
        return;
    };
    let index: usize = index
        .parse()
        .expect("GRASPSPAN_FW_FLIP_LABEL: a table index");
    let label = &mut references[index].labels[0];
    assert!(
        *label < 2,
        "GRASPSPAN_FW_FLIP_LABEL: case {index} has a band label"
    );
    *label = 1 - *label;
}

/// `bad.txt`: grasps every entry point must refuse (NaN/infinity in each
/// field, zero normals, negative friction).
fn write_bad(data: &Path, src: &mut String) {
    println!("cargo:rerun-if-changed={}", data.join("bad.txt").display());
    let rows: Vec<Vec<String>> = graspspan_testkit::load_bad()
        .iter()
        .map(|g| {
            values_of(g)
                .iter()
                .map(|x| format!("{:#010x}", x.to_bits()))
                .collect()
        })
        .collect();
    writeln!(
        src,
        "/// Grasps every entry point must refuse (from bad.txt)."
    )
    .unwrap();
    writeln!(src, "pub static BAD: [[u32; 28]; {}] = [", rows.len()).unwrap();
    for row in &rows {
        assert_eq!(row.len(), 28, "bad.txt: 28 numbers a line");
        writeln!(src, "    [{}],", row.join(", ")).unwrap();
    }
    writeln!(src, "];").unwrap();
}

fn select_memory_map(manifest: &Path, out: &Path) {
    let target = env::var("TARGET").unwrap_or_default();
    let map = if target.starts_with("thumbv6m") {
        "small-m.x"
    } else if target.starts_with("thumb") {
        "mps2.x"
    } else if target.starts_with("riscv32") {
        "riscv-virt.x"
    } else {
        return;
    };
    fs::copy(manifest.join("memory").join(map), out.join("memory.x")).expect("copy memory.x");
    println!("cargo:rustc-link-search={}", out.display());
    if target.starts_with("riscv") {
        println!("cargo:rustc-link-arg=-Tmemory.x");
    } else {
        println!("cargo:rustc-link-arg=--nmagic");
    }
    println!("cargo:rustc-link-arg=-Tlink.x");
}
