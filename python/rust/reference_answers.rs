//! The kernel's answers on a grasp file in the reference format
//! (`tests/data/README.md`: 28 numbers a line, `px py pz nx ny nz mu` for
//! each of the four contacts), computed by calling the Rust library
//! directly — the independent path the Python tests compare the bindings
//! against, bit for bit.
//!
//! One output line per grasp, space separated; floats are the hex bits of
//! their `f32` (`0x3f800000`), verdicts `0`/`1`:
//!
//! ```text
//! input <28 floats>
//! filter <v>
//! report <forces> <t0..t3> <force certificate: 3 floats> <torque certificates: 12 floats>
//! closure <v> <force: 3 floats> <torque: 3 floats> <origin: 3 floats>
//! gjk32 <v>
//! ```
//!
//! all on one line, certificates zero where a test spans; a refused grasp
//! prints `input <28 floats> error <kind> <contact>` instead, once every
//! entry point was seen to refuse it with the same error.
//!
//! `cargo run --release --no-default-features --example reference_answers -- FILE`

use std::fmt::Write as _;

use graspspan::{
    filter, filter_report, force_closure, force_closure_gjk, Contact, Error, Grasp, Vec3,
};

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: reference_answers GRASP_FILE");
        std::process::exit(2);
    };
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("cannot read {path}: {e}");
            std::process::exit(2);
        }
    };
    let mut out = String::new();
    for (line_no, line) in text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let values: Result<Vec<f32>, _> = line.split_whitespace().map(str::parse::<f32>).collect();
        let values = match values {
            Ok(v) if v.len() == 28 => v,
            _ => {
                eprintln!("{path}:{}: expected 28 numbers", line_no + 1);
                std::process::exit(2);
            }
        };
        answer_line(&values, &mut out);
        out.push('\n');
    }
    print!("{out}");
}

fn hex(out: &mut String, x: f32) {
    let _ = write!(out, " 0x{:08x}", x.to_bits());
}

fn vec(out: &mut String, v: Vec3) {
    for x in [v.x, v.y, v.z] {
        hex(out, x);
    }
}

fn bit(out: &mut String, b: bool) {
    out.push_str(if b { " 1" } else { " 0" });
}

fn grasp_of(v: &[f32]) -> Grasp {
    let contact = |c: usize| {
        let at = |k: usize| v.get(7 * c + k).copied().unwrap_or(f32::NAN);
        Contact::new(
            Vec3::new(at(0), at(1), at(2)),
            Vec3::new(at(3), at(4), at(5)),
            at(6),
        )
    };
    Grasp::new([contact(0), contact(1), contact(2), contact(3)])
}

fn answer_line(values: &[f32], out: &mut String) {
    out.push_str("input");
    for &x in values {
        hex(out, x);
    }
    let g = grasp_of(values);
    match answers(&g, out) {
        Ok(()) => {}
        Err(e) => {
            let (kind, contact) = match e {
                Error::NonFinite { contact } => ("non-finite", contact),
                Error::ZeroNormal { contact } => ("zero-normal", contact),
                Error::NegativeFriction { contact } => ("negative-friction", contact),
                other => {
                    eprintln!("unexpected error {other:?}");
                    std::process::exit(1);
                }
            };
            let _ = write!(out, " error {kind} {contact}");
        }
    }
}

/// Appends every answer, or returns the error all four entry points agree on.
fn answers(g: &Grasp, out: &mut String) -> Result<(), Error> {
    let results = (
        filter(g),
        filter_report(g),
        force_closure(g),
        force_closure_gjk(g, 32),
    );
    let (f, r, c, b) = match results {
        (Ok(f), Ok(r), Ok(c), Ok(b)) => (f, r, c, b),
        (Err(e), Err(e2), Err(e3), Err(e4)) if e == e2 && e == e3 && e == e4 => return Err(e),
        other => {
            eprintln!("entry points disagree on refusing a grasp: {other:?}");
            std::process::exit(1);
        }
    };
    out.push_str(" filter");
    bit(out, f);
    out.push_str(" report");
    bit(out, r.forces.spans());
    for t in &r.torques {
        bit(out, t.spans());
    }
    vec(out, r.forces.certificate().unwrap_or(Vec3::ZERO));
    for t in &r.torques {
        vec(out, t.certificate().unwrap_or(Vec3::ZERO));
    }
    out.push_str(" closure");
    bit(out, c.is_force_closure());
    let w = c.certificate();
    vec(out, w.map_or(Vec3::ZERO, |w| w.force));
    vec(out, w.map_or(Vec3::ZERO, |w| w.torque));
    vec(out, w.map_or(Vec3::ZERO, |w| w.origin));
    out.push_str(" gjk32");
    bit(out, b.is_force_closure());
    Ok(())
}
