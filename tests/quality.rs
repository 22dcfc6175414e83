//! Properties of the certified Ferrari–Canny interval (the measure of
//! Ferrari & Canny, "Planning optimal grasps", ICRA 1992, over the exact
//! wrench disks `D_i = {(f, (p_i − c) × f / L) : f = n̂_i + t, t ⊥ n̂_i,
//! |t| <= mu_i}`): a hand-derived grasp, the upper bound's witness checked
//! by an independent evaluation of the support function, invariances,
//! monotonicity in friction, agreement with the complete test on the
//! reference set, refusals. The qhull brackets are checked by
//! `tests/oracle/quality_oracle.py` (scripts/quality-oracle.sh).
use graspspan_testkit::mesh;

use graspspan_testkit::{data::parse_grasp, motion};

use graspspan::{
    force_closure, quality, quality_in, verify_wrench_certificate, Contact, Error, Grasp, Quality,
    QualityConfig, QualityError, QualityExit, QualityWorkspace, Vec3,
};
use rand::Rng;

fn q(g: &Grasp) -> Quality {
    quality(g, &QualityConfig::for_grasp(g)).expect("valid grasp")
}

use graspspan_testkit::shapes::tetrahedron;

/// `h_W(u)/|u|` in f64, written out independently of the library: for each
/// contact `g = a + b × (p − c)/L`, `h = g·n̂ + mu|g − (g·n̂)n̂|`.
fn support(g: &Grasp, c: &QualityConfig, u: &[f64; 6]) -> f64 {
    let v = |v: Vec3| [v.x as f64, v.y as f64, v.z as f64];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let (a, b) = ([u[0], u[1], u[2]], [u[3], u[4], u[5]]);
    let centre = v(c.center);
    let mut h = f64::NEG_INFINITY;
    for k in &g.contacts {
        let p = v(k.position);
        let r = [0, 1, 2].map(|i| (p[i] - centre[i]) / c.torque_scale as f64);
        let n = v(k.normal);
        let len = dot(n, n).sqrt();
        let n = n.map(|x| x / len);
        let bxr = cross(b, r);
        let g = [0, 1, 2].map(|i| a[i] + bxr[i]);
        let along = dot(g, n);
        let t = [0, 1, 2].map(|i| g[i] - along * n[i]);
        h = h.max(along + k.mu as f64 * dot(t, t).sqrt());
    }
    h / u.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The regular tetrahedron grasp, fingers at `p_i = (±1, ±1, ±1)` (even
/// sign count) pressing toward the centre, friction `mu`; reference point
/// the centroid 0, torque scale `L = √3`, so `r_i = p_i/L = −n̂_i` and, for
/// `u = (a, b)`, `g_i = a + b × r_i = a + n̂_i × b`:
/// `h_i(u) = a·n̂_i + mu·|P_i a + n̂_i × b|` (`P_i` the projection off `n̂_i`).
///
/// Upper bound, exact: take `a = α n̂_1`, `b = β n̂_1`, `α² + β² = 1`. Then
/// `h_1 = α`. For `j ≠ 1`, `n̂_j·n̂_1 = −1/3`, so `a·n̂_j = −α/3`,
/// `|P_j a|² = (8/9)α²`, `|n̂_j × b|² = (8/9)β²`, and the two are
/// orthogonal (`(n̂_1 + n̂_j/3)·(n̂_j × n̂_1) = 0`): `h_j = −α/3 + mu·2√2/3`.
/// They are equal at `α = mu/√2`, where both are `mu/√2`: ε <= mu/√2.
///
/// Lower bound: `Σ n̂_i = 0` and `Σ n̂_i n̂_iᵀ = (4/3)I`, so with
/// `x_i = P_i a + n̂_i × b`, `Σ|x_i|² = (4 − 4/3)(|a|² + |b|²) + 2a·(Σn̂_i × b)
/// = 8/3`, while `|x_i| <= √2` (`M_i M_iᵀ = 2P_i` for `M_i u = x_i`). Hence
/// `max_i h_i >= (1/4)Σ h_i = (mu/4)Σ|x_i| >= (mu/4)(8/3)/√2 = (√2/3)·mu`.
///
/// The measured interval sits on the upper bound (qhull's 64-sided bracket
/// agrees): the test also asks `mu/√2` to lie in it, which would fail if
/// `ε < mu/√2` — the equality is measured, not proved.
#[test]
fn tetrahedron_grasp_matches_the_derivation() {
    for mu in [0.1f32, 0.3, 0.5, 0.8] {
        let g = tetrahedron(mu);
        let config = QualityConfig::for_grasp(&g);
        assert_eq!(config.center, Vec3::ZERO);
        assert!((config.torque_scale - 3f32.sqrt()).abs() < 1e-6);
        let r = q(&g);
        let mu = mu as f64;
        let (above, below) = (mu / 2f64.sqrt(), 2f64.sqrt() / 3.0 * mu);
        let (lower, upper) = (r.lower as f64, r.upper as f64);
        assert!(r.force_closure && r.exit == QualityExit::Converged, "{r:?}");
        assert!(
            lower <= above * (1.0 + 1e-6),
            "mu {mu}: lower {lower} above the witness {above}"
        );
        assert!(
            upper >= below,
            "mu {mu}: upper {upper} below the paper bound {below}"
        );
        assert!(
            upper >= above * (1.0 - 1e-6),
            "mu {mu}: upper {upper} below mu/√2"
        );
        assert!(upper - lower <= 1e-3 * upper);
        // The paper's witness, evaluated independently, gives mu/√2.
        let n1 = [-1.0, -1.0, -1.0].map(|x: f64| x / 3f64.sqrt());
        let (alpha, beta) = (above, (1.0 - above * above).sqrt());
        let u = [
            alpha * n1[0],
            alpha * n1[1],
            alpha * n1[2],
            beta * n1[0],
            beta * n1[1],
            beta * n1[2],
        ];
        assert!((support(&g, &config, &u) - above).abs() < 1e-6);
    }
}

/// Force-closure mesh grasps of the Table I experiment (10° cones).
fn mesh_grasps(per_model: usize, seed: u64) -> Vec<Grasp> {
    let mu = mesh::mu_of_half_angle_deg(10.0);
    let mut out = Vec::new();
    for (m, name) in mesh::MODELS.iter().enumerate() {
        let model = mesh::Mesh::load_model(name).expect("model");
        let mut rng = mesh::seeded_rng(seed + m as u64);
        let mut found = 0;
        while found < per_model {
            let g = mesh::random_grasp(&model, mu, &mut rng);
            if force_closure(&g).expect("valid").is_force_closure() {
                out.push(g);
                found += 1;
            }
        }
    }
    out
}

/// Both intervals certified for the same ε (up to `slack` for inputs that
/// differ by f32 rounding): they must overlap.
fn overlap(a: &Quality, b: &Quality, slack: f32) -> bool {
    a.lower <= b.upper + slack && b.lower <= a.upper + slack
}

#[test]
fn mesh_grasps_converge_and_the_witness_bounds_the_support_function() {
    let mut ws = Box::new(QualityWorkspace::new());
    for g in mesh_grasps(50, 11) {
        let config = QualityConfig::for_grasp(&g);
        let r = quality_in(&mut ws, &g, &config).expect("valid");
        assert!(r.force_closure);
        assert_eq!(r.exit, QualityExit::Converged, "{g:?}");
        assert!(r.lower > 0.0 && r.lower <= r.upper && r.converged(config.tolerance));
        let u = r.direction.map(f64::from);
        let h = support(&g, &config, &u);
        assert!(
            h <= r.upper as f64 * (1.0 + 1e-9),
            "h_W(direction) {h} above upper {}",
            r.upper
        );
        // The workspace keeps nothing of earlier calls.
        assert_eq!(quality(&g, &config).expect("valid"), r);
    }
}

#[test]
fn rigid_motions_with_the_reference_point_keep_the_measure() {
    let mut rng = mesh::seeded_rng(5);
    for g in mesh_grasps(10, 21) {
        let config = QualityConfig::for_grasp(&g);
        let base = quality(&g, &config).expect("valid");
        for _ in 0..3 {
            let m = motion::random_rotation(&mut rng);
            let t = [0, 1, 2].map(|_| rng.gen_range(-2.0..2.0));
            let moved = Grasp::new(g.contacts.map(|c| {
                Contact::new(
                    motion::apply(&m, c.position, t, 1.0),
                    motion::apply(&m, c.normal, [0.0; 3], 1.0),
                    c.mu,
                )
            }));
            let moved_config = QualityConfig {
                center: motion::apply(&m, config.center, t, 1.0),
                ..config
            };
            let r = quality(&moved, &moved_config).expect("valid");
            // f32 rounding of the moved inputs (an ulp of a coordinate
            // near 3, over L >= 0.1) moves the disks, hence ε, by a few 1e-6.
            assert!(overlap(&base, &r, 1e-5), "{base:?} vs {r:?}");
            assert_eq!(r.exit, QualityExit::Converged);
        }
    }
}

#[test]
fn contact_order_and_common_scale_keep_the_measure() {
    for g in mesh_grasps(10, 31) {
        let base = q(&g);
        for perm in [[1, 0, 2, 3], [3, 2, 1, 0], [2, 3, 0, 1], [1, 2, 3, 0]] {
            let permuted = Grasp::new(perm.map(|k| g.contacts[k]));
            let r = q(&permuted);
            assert!(overlap(&base, &r, 0.0), "{base:?} vs {r:?}");
        }
        // Positions, reference point and torque scale times a power of two:
        // exactly the same disks.
        for s in [0.125f32, 8.0, 1024.0] {
            let scaled = Grasp::new(
                g.contacts
                    .map(|c| Contact::new(c.position * s, c.normal, c.mu)),
            );
            let config = QualityConfig::for_grasp(&g);
            let scaled_config = QualityConfig {
                center: config.center * s,
                torque_scale: config.torque_scale * s,
                ..config
            };
            assert_eq!(QualityConfig::for_grasp(&scaled), scaled_config);
            let r = quality(&scaled, &scaled_config).expect("valid");
            assert!(overlap(&base, &r, 0.0), "{base:?} vs {r:?}");
        }
    }
}

#[test]
fn more_friction_never_lowers_the_measure() {
    // Every disk D_i(mu) lies in D_i(k·mu) for k > 1, so W grows and ε with
    // it: the larger friction's upper bound must reach the smaller's lower.
    for g in mesh_grasps(10, 41) {
        let mut previous: Option<Quality> = None;
        for k in [1.0f32, 1.1, 1.5, 2.5, 4.0] {
            let more = Grasp::new(g.contacts.map(|c| Contact { mu: c.mu * k, ..c }));
            let config = QualityConfig::for_grasp(&more);
            let r = quality(&more, &config).expect("valid");
            if let Some(p) = previous {
                assert!(r.upper >= p.lower, "k {k}: {r:?} below {p:?}");
            }
            previous = Some(r);
        }
    }
}

/// The reference set: the measure's force-closure flag is the complete
/// test's, agrees with every 0/1 closure label, a "no" is exactly `[0, 0]`
/// with a certificate that verifies, and every force-closure grasp outside
/// the degenerate families converges at the default configuration.
#[test]
fn reference_set_agrees_and_converges() {
    let grasps = include_str!("data/grasps.txt");
    let labels = include_str!("data/labels.txt");
    let mut ws = Box::new(QualityWorkspace::new());
    let mut unconverged = std::collections::BTreeMap::<String, usize>::new();
    for (line, label) in grasps.lines().zip(labels.lines()) {
        let g = parse_grasp(line);
        let fields: Vec<&str> = label.split_whitespace().collect();
        let (family, closure) = (fields[0], fields[6]);
        let r = quality_in(&mut ws, &g, &QualityConfig::for_grasp(&g)).expect("valid");
        assert_eq!(
            r.force_closure,
            force_closure(&g).expect("valid").is_force_closure()
        );
        match closure {
            "1" => assert!(r.force_closure, "{family}: {line}"),
            "0" => assert!(!r.force_closure, "{family}: {line}"),
            _ => {}
        }
        if r.force_closure {
            assert!(r.lower <= r.upper && r.certificate.is_none());
            if r.exit != QualityExit::Converged {
                *unconverged.entry(family.to_string()).or_default() += 1;
            }
        } else {
            assert_eq!(
                (r.lower, r.upper, r.exit),
                (0.0, 0.0, QualityExit::Converged)
            );
            let c = r.certificate.expect("a certificate");
            assert_eq!(verify_wrench_certificate(&g, &c), Ok(true));
        }
    }
    assert!(
        unconverged.is_empty(),
        "not converged, by family: {unconverged:?}"
    );
}

#[test]
fn bad_parameters_and_grasps_are_refused() {
    let g = tetrahedron(0.5);
    let base = QualityConfig::for_grasp(&g);
    for scale in [0.0f32, -1.0, f32::NAN, f32::INFINITY] {
        let c = QualityConfig {
            torque_scale: scale,
            ..base
        };
        assert_eq!(quality(&g, &c), Err(QualityError::InvalidTorqueScale));
    }
    for tolerance in [0.0f32, -1e-3, f32::NAN, f32::INFINITY] {
        let c = QualityConfig { tolerance, ..base };
        assert_eq!(quality(&g, &c), Err(QualityError::InvalidTolerance));
    }
    let c = QualityConfig {
        center: Vec3::new(f32::NAN, 0.0, 0.0),
        ..base
    };
    assert_eq!(quality(&g, &c), Err(QualityError::NonFiniteCenter));
    for line in include_str!("data/bad.txt").lines() {
        let bad = parse_grasp(line);
        assert!(
            matches!(quality(&bad, &base), Err(QualityError::Grasp(_))),
            "{line}"
        );
    }
    let zero = Grasp::new([Contact::new(Vec3::ZERO, Vec3::ZERO, 0.5); 4]);
    assert_eq!(
        quality(&zero, &base),
        Err(QualityError::Grasp(Error::ZeroNormal { contact: 0 }))
    );
}

#[test]
fn iteration_cap_returns_the_interval_reached() {
    let g = tetrahedron(0.5);
    let full = q(&g);
    for cap in [0u32, 1, 3] {
        let c = QualityConfig {
            max_iterations: cap,
            ..QualityConfig::for_grasp(&g)
        };
        let r = quality(&g, &c).expect("valid");
        assert_eq!((r.exit, r.iterations), (QualityExit::IterationCap, cap));
        // Still certified: it must contain the converged interval's ε.
        assert!(
            r.lower <= full.upper && full.lower <= r.upper,
            "{r:?} vs {full:?}"
        );
    }
}
