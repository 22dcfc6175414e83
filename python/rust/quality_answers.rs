//! The kernel's quality intervals on the first grasps of a file in the
//! reference format (`tests/data/README.md`), computed by calling the Rust
//! library directly with the default configuration
//! (`QualityConfig::for_grasp`) — the independent path the Python tests
//! compare `graspspan.quality` against, bit for bit.
//!
//! One line per accepted grasp: its 0-based line index, then `lower upper`
//! as the hex bits of their `f32`, `force_closure` (`0`/`1`), `exit` and
//! `iterations` (decimal) and the six `direction` floats (hex bits). Refused
//! grasps print no line.
//!
//! `cargo run --release --no-default-features --example quality_answers -- FILE [COUNT]`

use std::fmt::Write as _;

use graspspan::{quality_in, Contact, Grasp, QualityConfig, QualityWorkspace, Vec3};

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(path) = args.next() else {
        eprintln!("usage: quality_answers GRASP_FILE [COUNT]");
        std::process::exit(2);
    };
    let count = match args.next().map(|c| c.parse::<usize>()) {
        None => usize::MAX,
        Some(Ok(c)) => c,
        Some(Err(_)) => {
            eprintln!("COUNT must be a non-negative integer");
            std::process::exit(2);
        }
    };
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("cannot read {path}: {e}");
            std::process::exit(2);
        }
    };
    // On the heap: the workspace is about 0.7 MB.
    let mut workspace = Box::new(QualityWorkspace::new());
    let mut out = String::new();
    let lines = text.lines().filter(|l| !l.trim().is_empty()).take(count);
    for (i, line) in lines.enumerate() {
        let values: Result<Vec<f32>, _> = line.split_whitespace().map(str::parse::<f32>).collect();
        let values = match values {
            Ok(v) if v.len() == 28 => v,
            _ => {
                eprintln!("{path}: grasp {i}: expected 28 numbers");
                std::process::exit(2);
            }
        };
        let g = grasp_of(&values);
        let Ok(q) = quality_in(&mut workspace, &g, &QualityConfig::for_grasp(&g)) else {
            continue;
        };
        let _ = write!(out, "{i}");
        hex(&mut out, q.lower);
        hex(&mut out, q.upper);
        let _ = write!(
            out,
            " {} {} {}",
            u8::from(q.force_closure),
            q.exit as u32,
            q.iterations
        );
        for x in q.direction {
            hex(&mut out, x);
        }
        out.push('\n');
    }
    print!("{out}");
}

fn hex(out: &mut String, x: f32) {
    let _ = write!(out, " 0x{:08x}", x.to_bits());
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
