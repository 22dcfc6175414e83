//! Reproduces the paper's Table I (Section VI) on the shipped meshes.
//!
//! For each model, N random four-contact grasps (four area-weighted surface
//! samples, inward normals, cones of a given half-angle) are tested by
//! 1. the baseline `force_closure_gjk` (GJK on `facets`-sided pyramids) on
//!    every grasp — the paper's "GJK" column;
//! 2. the filter, then the baseline on the grasps that pass — the paper's
//!    "NEW" column;
//! 3. the exact `force_closure` on every grasp;
//!
//! and also the floor an ideal filter would reach (the baseline's time on the
//! force-closure grasps alone). Every method is timed on the same grasps, in
//! chunks, each on its own loop. The answers are cross-checked: a grasp the
//! filter rejects must be rejected by both complete tests.
//!
//! ```text
//! cargo run --release --example table1 -- [--grasps N] [--half-angle DEG]
//!     [--facets M] [--threads T] [--seed S] [--models a,b] [--svg PATH|none]
//! ```
#[path = "shared/clock.rs"]
mod clock;
use clock::thread_cpu_time;
use graspspan_testkit::mesh;

use std::hint::black_box;
use std::time::{Duration, Instant};

use graspspan::{
    filter, filter_batch, filter_report, force_closure, force_closure_gjk,
    verify_force_certificate, verify_torque_certificate, verify_wrench_certificate, Grasp,
};
use indicatif::{ProgressBar, ProgressStyle};

/// The paper's Table I: GJK time (s), NEW time (s), positives, false positives
/// (10^8 grasps per model, 10° half-angle, 32-sided pyramids; the text prints
/// the two time columns swapped, so these are already corrected).
const PAPER_ROWS: [(&str, f64, f64, u64, u64); 4] = [
    ("(a)", 347.98, 161.57, 273_142, 47_996),
    ("(b)", 421.42, 235.34, 301_762, 61_751),
    ("(c)", 187.75, 52.80, 48_461, 26_355),
    ("(d)", 461.59, 216.20, 217_819, 14_702),
];

/// Grasps generated and timed at a time (bounded memory for 10^8 grasps).
const CHUNK: usize = 1 << 15;

/// Grasps whose single-call times are sampled for the medians.
const MEDIAN_SAMPLES: usize = 20_000;

struct Options {
    grasps: u64,
    half_angle_deg: f64,
    facets: u32,
    threads: usize,
    seed: u64,
    models: Vec<String>,
    svg: Option<String>,
    wall_clock: bool,
}

fn parse_options() -> Result<Options, String> {
    let mut o = Options {
        grasps: 1_000_000,
        half_angle_deg: 10.0,
        facets: 32,
        threads: 1,
        seed: 2024,
        models: mesh::MODELS.iter().map(|s| s.to_string()).collect(),
        svg: Some("docs/table1.svg".into()),
        wall_clock: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--grasps" => o.grasps = parse_count(&value()?)?,
            "--half-angle" => o.half_angle_deg = value()?.parse().map_err(|e| format!("{e}"))?,
            "--facets" => o.facets = value()?.parse().map_err(|e| format!("{e}"))?,
            "--threads" => o.threads = value()?.parse().map_err(|e| format!("{e}"))?,
            "--seed" => o.seed = value()?.parse().map_err(|e| format!("{e}"))?,
            "--models" => o.models = value()?.split(',').map(str::to_string).collect(),
            "--clock" => o.wall_clock = value()? == "wall",
            "--svg" => o.svg = Some(value()?).filter(|s| s != "none"),
            "-h" | "--help" => {
                println!("see the doc comment of examples/table1.rs");
                std::process::exit(0);
            }
            _ => return Err(format!("unknown option {flag}")),
        }
    }
    if o.grasps == 0 || o.grasps > 100_000_000 {
        return Err("--grasps must be in 1..=10^8".into());
    }
    if o.threads == 0 || !(0.0..90.0).contains(&o.half_angle_deg) {
        return Err("--threads must be >= 1 and --half-angle in [0, 90)".into());
    }
    Ok(o)
}

/// `1000000`, `1e6` or `10^6`.
fn parse_count(s: &str) -> Result<u64, String> {
    let bad = || format!("bad count {s:?}");
    if let Some((m, e)) = s
        .split_once('e')
        .or_else(|| s.split_once("10^").map(|(_, e)| ("1", e)))
    {
        let m: u64 = m.parse().map_err(|_| bad())?;
        let e: u32 = e.parse().map_err(|_| bad())?;
        return 10u64
            .checked_pow(e)
            .and_then(|p| p.checked_mul(m))
            .ok_or_else(bad);
    }
    s.parse().map_err(|_| bad())
}

/// The tests of `filter_report` that reject, one bit each: bit 0 = forces,
/// bits 1..=4 = torques about contact 0..=3; bit 5 = the grasp is invalid.
fn rejecting_tests(g: &Grasp) -> u8 {
    match filter_report(g) {
        Ok(r) => [
            r.forces,
            r.torques[0],
            r.torques[1],
            r.torques[2],
            r.torques[3],
        ]
        .iter()
        .enumerate()
        .fold(0, |mask, (k, s)| mask | (u8::from(!s.spans()) << k)),
        Err(_) => 1 << 5,
    }
}

/// Do all the filter's certificates of a rejected grasp pass the public
/// checks (`verify_force_certificate`, `verify_torque_certificate`)?
fn certificates_verify(g: &Grasp) -> bool {
    let Ok(r) = filter_report(g) else {
        return false;
    };
    let forces = r
        .forces
        .certificate()
        .map(|v| verify_force_certificate(&g.contacts, v));
    let torques = r.torques.iter().zip(&g.contacts).map(|(t, c)| {
        t.certificate()
            .map(|v| verify_torque_certificate(&g.contacts, c.position, v))
    });
    let all: Vec<_> = std::iter::once(forces).chain(torques).flatten().collect();
    !all.is_empty() && all.iter().all(|v| matches!(v, Ok(true)))
}

/// Accumulated counts and times of one model.
#[derive(Default)]
struct Tally {
    grasps: u64,
    invalid: u64,
    time_filter: Timing,
    time_report: Timing,
    time_baseline: Timing,
    time_pipeline: Timing,
    time_exact: Timing,
    time_floor: Timing,
    time_batch: Timing,
    /// `filter_batch` answer differs from `filter`'s (must stay 0).
    batch_mismatch: u64,
    positives: u64,
    baseline_closure: u64,
    exact_closure: u64,
    false_vs_baseline: u64,
    false_vs_exact: u64,
    /// Filter rejected, exact test said force closure (must stay 0).
    filter_rejects_exact_fc: u64,
    /// Filter rejected with certificates that verify, yet the baseline
    /// answered force closure: wrong answers of the baseline.
    baseline_fc_against_certificate: u64,
    /// Filter rejected without verifying certificates, baseline said force
    /// closure (must stay 0).
    filter_rejects_baseline_fc_unverified: u64,
    /// Baseline said force closure, exact said not.
    baseline_not_exact: u64,
    /// ... and the filter passed, and the exact test's wrench certificate
    /// passes `verify_wrench_certificate`: wrong answers of the baseline.
    baseline_fc_against_wrench_certificate: u64,
    /// Pipeline answer differs from the baseline's (must stay 0).
    pipeline_mismatch: u64,
    first_fail: [u64; 6],
    /// Each test alone: how many grasps it rejects.
    each_rejects: [u64; 5],
    exact_on_passing_ns: Vec<f64>,
    baseline_on_passing_ns: Vec<f64>,
}

impl Tally {
    /// ns per grasp of a phase, on the clock chosen by `CLOCK_WALL`.
    fn ns(&self, d: Timing) -> f64 {
        secs(d) * 1e9 / self.grasps as f64
    }
}

/// Which clock the tables use: set once from `--clock`.
static CLOCK_WALL: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Seconds of a phase on the chosen clock.
fn secs(t: Timing) -> f64 {
    if CLOCK_WALL.load(std::sync::atomic::Ordering::Relaxed) {
        t.wall.as_secs_f64()
    } else {
        t.cpu.as_secs_f64()
    }
}

/// Wall and CPU time of one timed phase.
#[derive(Clone, Copy, Default)]
struct Timing {
    wall: Duration,
    /// CPU time summed over the threads that did the work.
    cpu: Duration,
}

impl std::ops::AddAssign for Timing {
    fn add_assign(&mut self, o: Timing) {
        self.wall += o.wall;
        self.cpu += o.cpu;
    }
}

/// Runs `f` on every grasp into `out`, on `threads` threads.
fn timed_fill<T: Send>(
    grasps: &[Grasp],
    out: &mut [T],
    threads: usize,
    f: impl Fn(&Grasp) -> T + Sync,
) -> Timing {
    timed_split(grasps, out, threads, |gs, os| {
        for (o, g) in os.iter_mut().zip(gs) {
            *o = f(black_box(g));
        }
    })
}

/// `filter_batch` over the grasps into `out`, on `threads` threads.
fn timed_batch(grasps: &[Grasp], out: &mut [bool], threads: usize) -> Timing {
    timed_split(grasps, out, threads, |gs, os| {
        let _ = filter_batch(black_box(gs), os);
    })
}

/// Runs `work` on `threads` contiguous slices of the grasps and `out` (on
/// the calling thread when one), timing wall clock and the CPU time of the
/// working threads.
fn timed_split<T: Send>(
    grasps: &[Grasp],
    out: &mut [T],
    threads: usize,
    work: impl Fn(&[Grasp], &mut [T]) + Sync,
) -> Timing {
    let timed = |gs: &[Grasp], os: &mut [T]| {
        let cpu = thread_cpu_time();
        work(gs, os);
        thread_cpu_time().saturating_sub(cpu)
    };
    let start = Instant::now();
    let cpu = if threads <= 1 || grasps.len() < 2 * threads {
        timed(grasps, out)
    } else {
        let per = grasps.len().div_ceil(threads);
        std::thread::scope(|s| {
            let handles: Vec<_> = grasps
                .chunks(per)
                .zip(out.chunks_mut(per))
                .map(|(gs, os)| s.spawn(|| timed(gs, os)))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).sum()
        })
    };
    Timing {
        wall: start.elapsed(),
        cpu,
    }
}

fn run_model(mesh: &mesh::Mesh, o: &Options, seed: u64, bar: &ProgressBar) -> Tally {
    let mu = mesh::mu_of_half_angle_deg(o.half_angle_deg);
    let facets = o.facets;
    let mut rng = mesh::seeded_rng(seed);
    let mut t = Tally::default();
    let mut grasps: Vec<Grasp> = Vec::with_capacity(CHUNK);
    let mut pass = vec![false; CHUNK];
    let mut base = vec![false; CHUNK];
    let mut pipe = vec![false; CHUNK];
    let mut exact = vec![false; CHUNK];
    let mut masks = vec![0u8; CHUNK];
    let mut batch = vec![false; CHUNK];
    let mut remaining = o.grasps;
    while remaining > 0 {
        let n = remaining.min(CHUNK as u64) as usize;
        remaining -= n as u64;
        grasps.clear();
        grasps.extend((0..n).map(|_| mesh::random_grasp(mesh, mu, &mut rng)));
        let th = o.threads;
        t.time_filter += timed_fill(&grasps, &mut pass[..n], th, |g| {
            matches!(filter(g), Ok(true))
        });
        t.time_batch += timed_batch(&grasps, &mut batch[..n], th);
        t.batch_mismatch += batch[..n]
            .iter()
            .zip(&pass[..n])
            .filter(|(a, b)| a != b)
            .count() as u64;
        t.time_report += timed_fill(&grasps, &mut masks[..n], th, rejecting_tests);
        t.time_baseline += timed_fill(
            &grasps,
            &mut base[..n],
            th,
            |g| matches!(force_closure_gjk(g, facets), Ok(c) if c.is_force_closure()),
        );
        t.time_pipeline += timed_fill(&grasps, &mut pipe[..n], th, |g| {
            matches!(filter(g), Ok(true))
                && matches!(force_closure_gjk(g, facets), Ok(c) if c.is_force_closure())
        });
        t.time_exact += timed_fill(
            &grasps,
            &mut exact[..n],
            th,
            |g| matches!(force_closure(g), Ok(c) if c.is_force_closure()),
        );
        let closure: Vec<Grasp> = (0..n).filter(|&i| exact[i]).map(|i| grasps[i]).collect();
        let mut sink = vec![false; closure.len()];
        t.time_floor += timed_fill(
            &closure,
            &mut sink,
            th,
            |g| matches!(force_closure_gjk(g, facets), Ok(c) if c.is_force_closure()),
        );
        tally_chunk(&mut t, &grasps, &pass, &base, &pipe, &exact, &masks);
        sample_medians(&mut t, &grasps, &pass, facets);
        bar.inc(n as u64);
    }
    t
}

fn tally_chunk(
    t: &mut Tally,
    grasps: &[Grasp],
    pass: &[bool],
    base: &[bool],
    pipe: &[bool],
    exact: &[bool],
    masks: &[u8],
) {
    for (i, g) in grasps.iter().enumerate() {
        t.grasps += 1;
        let (p, b, e) = (pass[i], base[i], exact[i]);
        t.positives += u64::from(p);
        t.baseline_closure += u64::from(b);
        t.exact_closure += u64::from(e);
        t.false_vs_baseline += u64::from(p && !b);
        t.false_vs_exact += u64::from(p && !e);
        t.filter_rejects_exact_fc += u64::from(!p && e);
        if !p && b {
            if certificates_verify(g) {
                t.baseline_fc_against_certificate += 1;
            } else {
                t.filter_rejects_baseline_fc_unverified += 1;
            }
        }
        t.baseline_not_exact += u64::from(b && !e);
        if p && b && !e {
            let verified = force_closure(g)
                .ok()
                .and_then(|c| c.certificate())
                .map(|c| verify_wrench_certificate(g, &c) == Ok(true));
            t.baseline_fc_against_wrench_certificate += u64::from(verified == Some(true));
        }
        t.pipeline_mismatch += u64::from(pipe[i] != (p && b));
        let mask = masks[i];
        t.invalid += u64::from(mask >> 5 != 0);
        t.first_fail[(mask & 31).trailing_zeros().min(5) as usize] += 1;
        for (k, count) in t.each_rejects.iter_mut().enumerate() {
            *count += u64::from(mask >> k & 1);
        }
    }
}

/// Single-call times of both complete tests on grasps that pass the filter.
fn sample_medians(t: &mut Tally, grasps: &[Grasp], pass: &[bool], facets: u32) {
    for (g, _) in grasps.iter().zip(pass).filter(|(_, &p)| p) {
        if t.exact_on_passing_ns.len() >= MEDIAN_SAMPLES {
            return;
        }
        let start = Instant::now();
        black_box(force_closure(black_box(g)).ok());
        t.exact_on_passing_ns
            .push(start.elapsed().as_secs_f64() * 1e9);
        let start = Instant::now();
        black_box(force_closure_gjk(black_box(g), facets).ok());
        t.baseline_on_passing_ns
            .push(start.elapsed().as_secs_f64() * 1e9);
    }
}

fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn pct(a: f64, b: f64) -> String {
    format!("{:.2}%", 100.0 * a / b)
}

fn print_tables(names: &[String], tallies: &[Tally], o: &Options) {
    println!(
        "\n### Table I on this machine: {} grasps per model, half-angle {}°, {}-sided pyramids, {} thread(s), {} time\n",
        o.grasps,
        o.half_angle_deg,
        o.facets,
        o.threads,
        if o.wall_clock { "wall-clock" } else { "CPU (summed over threads)" }
    );
    println!("| model | GJK (s) | NEW (s) | Ratio | Floor | Positive | False | Ratio | FC (exact) | False (exact) | paper row | paper GJK (s) | paper NEW (s) | paper Ratio | paper Positive | paper False | paper Ratio |");
    println!("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|--:|--:|--:|--:|--:|--:|");
    for (i, (name, t)) in names.iter().zip(tallies).enumerate() {
        let base = secs(t.time_baseline);
        let paper = PAPER_ROWS[i % 4];
        println!(
            "| {name} | {:.3} | {:.3} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {:.2} | {} | {} | {} | {} |",
            base,
            secs(t.time_pipeline),
            pct(secs(t.time_pipeline), base),
            pct(secs(t.time_floor), base),
            t.positives,
            t.false_vs_baseline,
            pct(t.false_vs_baseline as f64, t.positives as f64),
            t.exact_closure,
            t.false_vs_exact,
            paper.0,
            paper.1,
            paper.2,
            pct(paper.2, paper.1),
            paper.3,
            paper.4,
            pct(paper.4 as f64, paper.3 as f64),
        );
    }
    println!("\nGJK = baseline on every grasp; NEW = filter, then baseline on the grasps that pass; Ratio = NEW/GJK; Floor = baseline time on the force-closure grasps alone / GJK (an ideal filter); Positive = grasps passing the filter; False = of those, the ones the baseline rejects (the paper's count); FC (exact) / False (exact) = the same against the exact `force_closure`. The paper's rows (a)–(d) are its Fig. 8 models, which the text does not name: they are placed beside ours in order, not matched.\n");
    println!("| model | filter | filter_batch | filter_report | baseline (GJK) | filter + baseline | floor | exact force_closure | filter / baseline | filter_batch / baseline | NEW / floor | median exact on passing | median baseline on passing |");
    println!("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|");
    for (name, t) in names.iter().zip(tallies) {
        println!(
            "| {name} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {} | {} | {:.2}× | {:.0} | {:.0} |",
            t.ns(t.time_filter),
            t.ns(t.time_batch),
            t.ns(t.time_report),
            t.ns(t.time_baseline),
            t.ns(t.time_pipeline),
            t.ns(t.time_floor),
            t.ns(t.time_exact),
            pct(secs(t.time_filter), secs(t.time_baseline)),
            pct(secs(t.time_batch), secs(t.time_baseline)),
            secs(t.time_pipeline) / secs(t.time_floor),
            median(&t.exact_on_passing_ns),
            median(&t.baseline_on_passing_ns),
        );
    }
    println!("\nns per grasp over all grasps (time on the clock named above / grasps); floor = baseline time on the force-closure grasps / all grasps; medians (ns) are single-call times on up to {MEDIAN_SAMPLES} grasps that pass the filter.\n");
    println!("| model | rejected by forces (IV) | first fails torques about p0 | p1 | p2 | p3 | passes | each test alone: forces | p0 | p1 | p2 | p3 |");
    println!("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|");
    for (name, t) in names.iter().zip(tallies) {
        let n = t.grasps as f64;
        let f: Vec<String> = t.first_fail[..6]
            .iter()
            .map(|&c| pct(c as f64, n))
            .collect();
        let e: Vec<String> = t.each_rejects.iter().map(|&c| pct(c as f64, n)).collect();
        println!("| {name} | {} | {} |", f.join(" | "), e.join(" | "));
    }
    println!("\nFirst columns: the test that rejects first in `filter`'s order (forces, then torques about p0..p3); last columns: the share each test rejects on its own (from `filter_report`).\n");
    let mut all_ok = true;
    for (name, t) in names.iter().zip(tallies) {
        let hard = t.invalid
            + t.filter_rejects_exact_fc
            + t.filter_rejects_baseline_fc_unverified
            + t.baseline_not_exact.saturating_sub(
                t.baseline_fc_against_certificate + t.baseline_fc_against_wrench_certificate,
            )
            + t.pipeline_mismatch
            + t.batch_mismatch;
        all_ok &= hard == 0;
        println!(
            "Checks on {name}: filter_batch != filter {}; invalid grasps {}; filter rejected, exact FC {}; filter rejected without verified certificate, baseline FC {}; pipeline != filter && baseline {}; baseline FC but exact not {} (filter's certificates verify: {}; filter passed, exact test's wrench certificate verifies: {}; both are wrong 'force closure' answers of the baseline)",
            t.batch_mismatch,
            t.invalid,
            t.filter_rejects_exact_fc,
            t.filter_rejects_baseline_fc_unverified,
            t.pipeline_mismatch,
            t.baseline_not_exact,
            t.baseline_fc_against_certificate,
            t.baseline_fc_against_wrench_certificate,
        );
    }
    println!(
        "Cross-checks (the filter never rejects a grasp without verified certificates, nor one the exact test finds force closure; every disagreement of the baseline with the exact test is backed by a verified certificate): {}\n",
        if all_ok { "all passed" } else { "FAILED (see above)" }
    );
}

/// One bar series of the figure: label, colour, ns per grasp.
type Series = (&'static str, &'static str, fn(&Tally) -> f64);

/// A grouped bar chart (log scale) of ns per grasp by method and model.
fn write_svg(path: &str, names: &[String], tallies: &[Tally], o: &Options) -> std::io::Result<()> {
    let methods: [Series; 5] = [
        ("filter", "#1b9e77", |t| t.ns(t.time_filter)),
        ("baseline (GJK)", "#d95f02", |t| t.ns(t.time_baseline)),
        ("filter + baseline", "#7570b3", |t| t.ns(t.time_pipeline)),
        ("floor (ideal filter)", "#999999", |t| t.ns(t.time_floor)),
        ("exact force_closure", "#e7298a", |t| t.ns(t.time_exact)),
    ];
    let (w, h, left, top, bottom) = (860.0, 420.0, 70.0, 50.0, 80.0);
    let plot_h = h - top - bottom;
    let values: Vec<f64> = tallies
        .iter()
        .flat_map(|t| methods.iter().map(move |m| m.2(t)))
        .collect();
    let lo = values
        .iter()
        .cloned()
        .fold(f64::INFINITY, f64::min)
        .max(1e-3)
        .log10()
        .floor();
    let hi = values
        .iter()
        .cloned()
        .fold(0.0, f64::max)
        .max(1.0)
        .log10()
        .ceil();
    let y = |v: f64| top + plot_h * (1.0 - (v.max(10f64.powf(lo)).log10() - lo) / (hi - lo));
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{left}\" y=\"20\" font-size=\"14\">ns per grasp (log scale): {} random grasps per model, {}° half-angle, {}-sided pyramids, {} thread(s), {} time</text>\n",
        o.grasps, o.half_angle_deg, o.facets, o.threads, if o.wall_clock { "wall-clock" } else { "CPU" }
    );
    for e in (lo as i32)..=(hi as i32) {
        let yy = y(10f64.powi(e));
        s += &format!("<line x1=\"{left}\" x2=\"{}\" y1=\"{yy:.1}\" y2=\"{yy:.1}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">1e{e}</text>\n", w - 10.0, left - 6.0, yy + 4.0);
    }
    let group_w = (w - left - 20.0) / names.len().max(1) as f64;
    let bar_w = group_w * 0.8 / methods.len() as f64;
    for (gi, (name, t)) in names.iter().zip(tallies).enumerate() {
        let gx = left + group_w * gi as f64 + group_w * 0.1;
        for (mi, (_, color, f)) in methods.iter().enumerate() {
            let v = f(t);
            let (x, yy) = (gx + bar_w * mi as f64, y(v));
            s += &format!("<rect x=\"{x:.1}\" y=\"{yy:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{color}\"><title>{v:.1} ns</title></rect>\n", bar_w * 0.9, top + plot_h - yy);
            s += &format!(
                "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"9\" text-anchor=\"middle\">{}</text>\n",
                x + bar_w * 0.45,
                yy - 3.0,
                format_ns(v)
            );
        }
        s += &format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{name}</text>\n",
            gx + group_w * 0.4,
            top + plot_h + 18.0
        );
    }
    for (mi, (label, color, _)) in methods.iter().enumerate() {
        let x = left + 160.0 * mi as f64;
        s += &format!("<rect x=\"{x}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{color}\"/><text x=\"{}\" y=\"{}\">{label}</text>\n", h - 30.0, x + 16.0, h - 20.0);
    }
    s += "</svg>\n";
    if let Some(dir) = std::path::Path::new(path).parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(path, s)
}

fn format_ns(v: f64) -> String {
    if v >= 1000.0 {
        format!("{:.1}µs", v / 1000.0)
    } else {
        format!("{v:.0}")
    }
}

fn main() {
    let o = match parse_options() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("table1: {e}");
            std::process::exit(2);
        }
    };
    CLOCK_WALL.store(o.wall_clock, std::sync::atomic::Ordering::Relaxed);
    let meshes: Vec<mesh::Mesh> = o
        .models
        .iter()
        .map(|m| mesh::Mesh::load_model(m).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    let bar = ProgressBar::new(o.grasps * meshes.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg:>14} [{bar:40}] {pos}/{len} grasps, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let start = Instant::now();
    let tallies: Vec<Tally> = o
        .models
        .iter()
        .zip(&meshes)
        .enumerate()
        .map(|(i, (name, m))| {
            bar.set_message(name.clone());
            run_model(m, &o, o.seed.wrapping_add(i as u64), &bar)
        })
        .collect();
    bar.finish_and_clear();
    print_tables(&o.models, &tallies, &o);
    println!(
        "Total wall time {:.1} s (including grasp generation and cross-checks).",
        start.elapsed().as_secs_f64()
    );
    if let Some(path) = &o.svg {
        match write_svg(path, &o.models, &tallies, &o) {
            Ok(()) => println!("Figure written to {path}"),
            Err(e) => eprintln!("table1: cannot write {path}: {e}"),
        }
    }
}
