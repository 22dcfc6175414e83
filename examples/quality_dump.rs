//! Writes grasps with their certified Ferrari–Canny interval (the measure of
//! Ferrari & Canny, "Planning optimal grasps", ICRA 1992, over the exact
//! wrench disks `D_i = {(f, (p_i − c) × f / L) : f = n̂_i + t, t ⊥ n̂_i,
//! |t| <= mu_i}`) as text, for the qhull oracle `tests/oracle/quality_oracle.py`,
//! and optionally times `quality` on the force-closure grasps.
//!
//! ```text
//! cargo run --release --example quality_dump -- [--mesh N] [--reference FILE]
//!     [--half-angle DEG] [--tolerance T] [--seed S] [--time REPS] [--out FILE]
//! ```
//! - `--mesh N`: N force-closure grasps per shipped model (random grasps of
//!   the Table I experiment, cones of `--half-angle` degrees, default 10),
//!   plus every non-force-closure grasp drawn on the way up to N of them;
//! - `--reference FILE [--labels FILE]`: every grasp of a reference file (28
//!   numbers a line), named by the family in the labels file's first column;
//! - `--time REPS`: times `quality` at tolerance 1e-2 and 1e-3 on the
//!   force-closure mesh grasps (each grasp REPS times, mean CPU time per
//!   grasp) and
//!   prints the medians on stderr.
//!
//! Output, one grasp a line:
//! `source index fc exit iterations lower upper cx cy cz L` then the 28
//! numbers of the grasp (`px py pz nx ny nz mu` per contact). `fc` is the
//! complete test's answer (1/0), `exit` the `QualityExit` code.
#[path = "shared/clock.rs"]
mod clock;
use clock::thread_cpu_time;
use graspspan_testkit::mesh;

use std::fmt::Write as _;
use std::io::Write as _;

use graspspan::{quality, quality_in, Grasp, Quality, QualityConfig, QualityWorkspace};

struct Options {
    mesh: usize,
    reference: Vec<String>,
    labels: Vec<String>,
    half_angle: f64,
    tolerance: f32,
    seed: u64,
    time: u32,
    out: Option<String>,
}

fn parse() -> Result<Options, String> {
    let mut o = Options {
        mesh: 0,
        reference: Vec::new(),
        labels: Vec::new(),
        half_angle: 10.0,
        tolerance: QualityConfig::DEFAULT_TOLERANCE,
        seed: 1,
        time: 0,
        out: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--mesh" => o.mesh = value()?.parse().map_err(|e| format!("--mesh: {e}"))?,
            "--reference" => o.reference.push(value()?),
            "--labels" => o.labels.push(value()?),
            "--half-angle" => {
                o.half_angle = value()?.parse().map_err(|e| format!("--half-angle: {e}"))?
            }
            "--tolerance" => {
                o.tolerance = value()?.parse().map_err(|e| format!("--tolerance: {e}"))?
            }
            "--seed" => o.seed = value()?.parse().map_err(|e| format!("--seed: {e}"))?,
            "--time" => o.time = value()?.parse().map_err(|e| format!("--time: {e}"))?,
            "--out" => o.out = Some(value()?),
            _ => return Err(format!("unknown option {a}")),
        }
    }
    Ok(o)
}

fn parse_grasp(line: &str) -> Option<Grasp> {
    let v: Vec<f32> = line
        .split_whitespace()
        .map(|t| t.parse().ok())
        .collect::<Option<_>>()?;
    let v: [f32; 28] = v.try_into().ok()?;
    Some(graspspan_testkit::grasp_of(&v))
}

fn line(source: &str, index: usize, g: &Grasp, c: &QualityConfig, q: &Quality) -> String {
    let mut s = format!(
        "{source} {index} {} {} {} {:e} {:e} {:e} {:e} {:e} {:e}",
        u8::from(q.force_closure),
        q.exit as u32,
        q.iterations,
        q.lower,
        q.upper,
        c.center.x,
        c.center.y,
        c.center.z,
        c.torque_scale
    );
    for v in g.contacts.iter().flat_map(graspspan_testkit::fields) {
        let _ = write!(s, " {v:e}");
    }
    s
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Mean CPU seconds per call of `quality_in` (a reused workspace) on `g`.
fn time_one(ws: &mut QualityWorkspace, g: &Grasp, config: &QualityConfig, reps: u32) -> f64 {
    let start = thread_cpu_time();
    for _ in 0..reps {
        std::hint::black_box(quality_in(ws, std::hint::black_box(g), config).ok());
    }
    thread_cpu_time().saturating_sub(start).as_secs_f64() / f64::from(reps)
}

fn main() {
    let o = match parse() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("quality_dump: {e}");
            std::process::exit(2);
        }
    };
    let mut lines = Vec::new();
    let mut timed: Vec<Grasp> = Vec::new();
    let mu = mesh::mu_of_half_angle_deg(o.half_angle);
    for (m, name) in mesh::MODELS.iter().enumerate() {
        if o.mesh == 0 {
            break;
        }
        let model = mesh::Mesh::load_model(name).unwrap_or_else(|e| {
            eprintln!("quality_dump: {e}");
            std::process::exit(1)
        });
        let mut rng = mesh::seeded_rng(o.seed.wrapping_mul(31).wrapping_add(m as u64));
        let (mut closure, mut other, mut index) = (0usize, 0usize, 0usize);
        while closure < o.mesh {
            let g = mesh::random_grasp(&model, mu, &mut rng);
            let mut config = QualityConfig::for_grasp(&g);
            config.tolerance = o.tolerance;
            let Ok(q) = quality(&g, &config) else {
                continue;
            };
            if q.force_closure {
                closure += 1;
                timed.push(g);
            } else if other < o.mesh {
                other += 1;
            } else {
                index += 1;
                continue;
            }
            lines.push(line(name, index, &g, &config, &q));
            index += 1;
        }
    }
    for (k, file) in o.reference.iter().enumerate() {
        let read = |file: &str| {
            std::fs::read_to_string(file).unwrap_or_else(|e| {
                eprintln!("quality_dump: {file}: {e}");
                std::process::exit(1)
            })
        };
        let text = read(file);
        // The family of each grasp (first word of the labels file), if given.
        let families: Vec<String> = o.labels.get(k).map_or_else(Vec::new, |l| {
            read(l)
                .lines()
                .map(|l| {
                    l.split_whitespace()
                        .next()
                        .unwrap_or("reference")
                        .to_string()
                })
                .collect()
        });
        for (index, l) in text.lines().enumerate() {
            let family = families.get(index).map_or("reference", String::as_str);
            let Some(g) = parse_grasp(l) else { continue };
            let mut config = QualityConfig::for_grasp(&g);
            config.tolerance = o.tolerance;
            if let Ok(q) = quality(&g, &config) {
                lines.push(line(family, index, &g, &config, &q));
            }
        }
    }
    let text = lines.join("\n") + "\n";
    match &o.out {
        Some(path) => std::fs::write(path, text).unwrap_or_else(|e| {
            eprintln!("quality_dump: {path}: {e}");
            std::process::exit(1)
        }),
        None => {
            let _ = std::io::stdout().write_all(text.as_bytes());
        }
    }
    if o.time > 0 && !timed.is_empty() {
        let mut ws = Box::new(QualityWorkspace::new());
        for tolerance in [0.5f32, 1e-2, 1e-3] {
            let mut times: Vec<f64> = timed
                .iter()
                .map(|g| {
                    let mut c = QualityConfig::for_grasp(g);
                    c.tolerance = tolerance;
                    time_one(&mut ws, g, &c, o.time)
                })
                .collect();
            eprintln!(
                "quality tolerance {tolerance:e}: median {:.1} us per force-closure grasp ({} grasps, {} reps{})",
                median(&mut times) * 1e6,
                timed.len(),
                o.time,
                if tolerance >= 0.5 {
                    "; floor: complete test, starting simplex, first steps"
                } else {
                    ""
                }
            );
        }
    }
}
