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

fn read_references(data: &Path) -> Vec<Reference> {
    let grasps = fs::read_to_string(data.join("grasps.txt")).expect("tests/data/grasps.txt");
    let labels = fs::read_to_string(data.join("labels.txt")).expect("tests/data/labels.txt");
    println!(
        "cargo:rerun-if-changed={}",
        data.join("grasps.txt").display()
    );
    println!(
        "cargo:rerun-if-changed={}",
        data.join("labels.txt").display()
    );
    let grasp_lines: Vec<&str> = grasps.lines().collect();
    let label_lines: Vec<&str> = labels.lines().collect();
    assert_eq!(
        grasp_lines.len(),
        label_lines.len(),
        "grasps/labels line count"
    );
    (0..grasp_lines.len())
        .step_by(STRIDE)
        .map(|i| parse_reference(i, grasp_lines[i], label_lines[i]))
        .collect()
}

fn parse_reference(line: usize, grasp: &str, label: &str) -> Reference {
    let numbers: Vec<f32> = grasp
        .split_whitespace()
        .map(|s| s.parse().expect("f32 in grasps.txt"))
        .collect();
    let fields: Vec<&str> = label.split_whitespace().collect();
    assert_eq!(numbers.len(), 28, "line {line}: 28 numbers");
    assert_eq!(fields.len(), 7, "line {line}: family + 6 labels");
    let mut values = [0.0f32; 28];
    values.copy_from_slice(&numbers);
    let mut labels = [0u8; 6];
    for (l, f) in labels.iter_mut().zip(&fields[1..]) {
        *l = f.parse().expect("label 0/1/2");
        assert!(*l <= 2, "line {line}: label {l}");
    }
    Reference {
        line,
        values,
        labels,
    }
}

fn grasp_of(values: &[f32; 28]) -> graspspan::Grasp {
    let v = |i: usize, k: usize| values[7 * i + k];
    graspspan::Grasp::new(core::array::from_fn(|i| {
        graspspan::Contact::new(
            graspspan::Vec3::new(v(i, 0), v(i, 1), v(i, 2)),
            graspspan::Vec3::new(v(i, 3), v(i, 4), v(i, 5)),
            v(i, 6),
        )
    }))
}

/// The host's verdicts as bits: 0 forces, 1..=4 torques about contact
/// 0..=3, 5 force closure.
fn host_answers(values: &[f32; 28]) -> u8 {
    let grasp = grasp_of(values);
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
    let bad = fs::read_to_string(data.join("bad.txt")).expect("tests/data/bad.txt");
    println!("cargo:rerun-if-changed={}", data.join("bad.txt").display());
    let rows: Vec<Vec<String>> = bad
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|s| {
                    format!(
                        "{:#010x}",
                        s.parse::<f32>().expect("f32 in bad.txt").to_bits()
                    )
                })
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
