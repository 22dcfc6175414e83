//! The C ABI (`src/capi.rs`) called directly from Rust: layouts, every NULL
//! argument, counts, misaligned pointers, bad input, outputs untouched on
//! error, and the reference set of `tests/data/` (labels computed by LP, see
//! its README) through the C entry points.
//!
//! Everything except the reference-set test is small and does no I/O, so
//! the file runs under Miri (`cargo +nightly miri test --features capi
//! --test capi`); the reference set is embedded with `include_str!` and its
//! test is skipped under Miri for time.
#![cfg(feature = "capi")]

use graspspan_testkit::capi::{assert_statuses, v, Soa, TETRA};

use core::ffi::CStr;
use core::mem::{align_of, offset_of, size_of};
use core::ptr;

use graspspan::capi::*;

use graspspan_status::*;

const ORIGIN: graspspan_vec3 = v(0.0, 0.0, 0.0);

fn contact(p: graspspan_vec3, n: graspspan_vec3, mu: f32) -> graspspan_contact {
    graspspan_contact {
        position: p,
        normal: n,
        mu,
    }
}

/// Fingers on a regular tetrahedron pushing toward its centre with mu = 0.5:
/// force closure (the normals alone positively span R^3 and every torque
/// test spans by symmetry), so all five tests span.
fn closure_grasp() -> graspspan_grasp {
    graspspan_grasp {
        contacts: TETRA.map(|p| contact(p, v(-p.x, -p.y, -p.z), 0.5)),
    }
}

/// The same fingers all pushing along +z: every force has f_z > 0, so the
/// force test fails (certificate along +z); not force closure.
fn same_direction_grasp() -> graspspan_grasp {
    graspspan_grasp {
        contacts: TETRA.map(|p| contact(p, v(0.0, 0.0, 1.0), 0.5)),
    }
}

use graspspan_testkit::check::{force_violation, torque_violation, wrench_violation};
use graspspan_testkit::oracle::norm3 as norm;

/// A C vector in f64 (exact).
fn f64s(a: graspspan_vec3) -> [f64; 3] {
    [a.x as f64, a.y as f64, a.z as f64]
}

/// A C vector as a kernel vector.
fn vec3(a: graspspan_vec3) -> graspspan::Vec3 {
    graspspan::Vec3::new(a.x, a.y, a.z)
}

/// C contacts as kernel contacts.
fn kernel_contacts(contacts: &[graspspan_contact]) -> Vec<graspspan::Contact> {
    contacts
        .iter()
        .map(|c| graspspan::Contact::new(vec3(c.position), vec3(c.normal), c.mu))
        .collect()
}

/// The published force certificate check (`graspspan_testkit::check`).
fn force_certificate_ok(contacts: &[graspspan_contact], cert: graspspan_vec3) -> bool {
    graspspan_testkit::force_certificate_ok(&kernel_contacts(contacts), vec3(cert))
}

/// The published torque certificate check about `o` (`graspspan_testkit::check`).
fn torque_certificate_ok(
    contacts: &[graspspan_contact],
    o: graspspan_vec3,
    cert: graspspan_vec3,
) -> bool {
    graspspan_testkit::torque_certificate_ok(&kernel_contacts(contacts), vec3(o), vec3(cert))
}

fn filter(g: &graspspan_grasp) -> (graspspan_status, bool) {
    let mut passes = false;
    // SAFETY: valid pointers.
    let s = unsafe { graspspan_filter(g, &mut passes) };
    (s, passes)
}

fn report(g: &graspspan_grasp) -> (graspspan_status, graspspan_report) {
    let mut r = graspspan_report::default();
    // SAFETY: valid pointers.
    let s = unsafe { graspspan_filter_report(g, &mut r) };
    (s, r)
}

fn forces(c: &[graspspan_contact]) -> (graspspan_status, bool) {
    let mut spans = false;
    // SAFETY: valid pointers, `c.len()` contacts.
    let s = unsafe { graspspan_forces_span(c.as_ptr(), c.len(), &mut spans) };
    (s, spans)
}

fn torques(c: &[graspspan_contact], o: graspspan_vec3) -> (graspspan_status, bool) {
    let mut spans = false;
    // SAFETY: valid pointers, `c.len()` contacts.
    let s = unsafe { graspspan_torques_span(c.as_ptr(), c.len(), o, &mut spans) };
    (s, spans)
}

fn closure(g: &graspspan_grasp) -> (graspspan_status, graspspan_closure) {
    let mut r = graspspan_closure::default();
    // SAFETY: valid pointers.
    let s = unsafe { graspspan_force_closure(g, &mut r) };
    (s, r)
}

fn closure_gjk(g: &graspspan_grasp, facets: u32) -> (graspspan_status, graspspan_closure) {
    let mut r = graspspan_closure::default();
    // SAFETY: valid pointers.
    let s = unsafe { graspspan_force_closure_gjk(g, facets, &mut r) };
    (s, r)
}

/// The published wrench certificate check (`graspspan_testkit::check`) on the
/// certificate fields of a C answer.
fn wrench_certificate_ok(g: &graspspan_grasp, c: &graspspan_closure) -> bool {
    graspspan_testkit::wrench_certificate_ok(
        &kernel_contacts(&g.contacts),
        vec3(c.certificate_origin),
        vec3(c.certificate_force),
        vec3(c.certificate_torque),
    )
}

fn status_text(code: u32) -> &'static str {
    let p = graspspan_status_str(code);
    assert!(!p.is_null());
    // SAFETY: the library returns static NUL-terminated strings.
    unsafe { CStr::from_ptr(p) }.to_str().unwrap()
}

#[test]
fn layouts_match_the_header_contract() {
    // Sizes with alignment 4, then field offsets, as the header states them.
    macro_rules! assert_sizes {
        ($($t:ty: $size:expr),+ $(,)?) => {
            $(assert_eq!((size_of::<$t>(), align_of::<$t>()), ($size, 4), stringify!($t));)+
        };
    }
    macro_rules! assert_offsets {
        ($t:ty { $($field:ident: $offset:expr),+ $(,)? }) => {
            $(assert_eq!(offset_of!($t, $field), $offset, stringify!($t.$field));)+
        };
    }
    assert_sizes! {
        graspspan_vec3: 12, graspspan_contact: 28, graspspan_grasp: 112, graspspan_report: 68,
        graspspan_closure: 260, graspspan_status: 4, graspspan_verdict: 4,
    }
    assert_offsets!(graspspan_contact { normal: 12, mu: 24 });
    assert_offsets! {
        graspspan_report { torques_span: 1, passes: 5, force_certificate: 8, torque_certificates: 20 }
    }
    assert_offsets! {
        graspspan_closure {
            verdict: 4, certificate_force: 8, witness_contacts: 44, witness_forces: 72,
            witness_extra_count: 156, witness_extra_contacts: 160, witness_extra_forces: 180,
            witness_extra_weights: 240,
        }
    }
}

#[test]
fn verdict_codes_are_the_kernels() {
    use graspspan::Verdict;
    for (v, code, value) in [
        (
            Verdict::NotForceClosure,
            graspspan_verdict::GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE,
            0,
        ),
        (
            Verdict::ForceClosure,
            graspspan_verdict::GRASPSPAN_VERDICT_FORCE_CLOSURE,
            1,
        ),
        (
            Verdict::Undecided,
            graspspan_verdict::GRASPSPAN_VERDICT_UNDECIDED,
            2,
        ),
    ] {
        assert_eq!(verdict_code(v), code);
        assert_eq!((code as u32, v as u32), (value, value));
    }
}

/// The kernel grasp of a C grasp.
fn kernel_grasp(g: &graspspan_grasp) -> graspspan::Grasp {
    graspspan::Grasp::new(
        g.contacts
            .map(|c| graspspan::Contact::new(vec3(c.position), vec3(c.normal), c.mu)),
    )
}

/// The witness fields of a C answer pass the independent exact check and
/// the C verifier.
fn witness_ok(g: &graspspan_grasp, c: &graspspan_closure) -> bool {
    let witness = graspspan::ClosureWitness {
        contacts: c.witness_contacts.map(|i| i as usize),
        forces: c
            .witness_forces
            .map(|f| graspspan::Vec3::new(f.x, f.y, f.z)),
        extras: c.witness_extra_count as usize,
        extra_contacts: c.witness_extra_contacts.map(|i| i as usize),
        extra_forces: c
            .witness_extra_forces
            .map(|f| graspspan::Vec3::new(f.x, f.y, f.z)),
        extra_weights: c.witness_extra_weights,
    };
    let (mut holds, mut proof) = (c.witness_extra_count > 0, false);
    // SAFETY: seven contacts, seven forces, one closure, two bools.
    let (s, p) = unsafe {
        (
            // The seven-force check, for witnesses without extras.
            if c.witness_extra_count == 0 {
                graspspan_verify_closure_witness(
                    g,
                    c.witness_contacts.as_ptr(),
                    c.witness_forces.as_ptr(),
                    &mut holds,
                )
            } else {
                GRASPSPAN_STATUS_OK
            },
            graspspan_verify_closure_proof(g, c, &mut proof),
        )
    };
    s == GRASPSPAN_STATUS_OK
        && p == GRASPSPAN_STATUS_OK
        && holds
        && proof
        && graspspan_testkit::exact::witness_proves_closure(&kernel_grasp(g), &witness)
}

#[test]
fn closure_witness_check_refuses_bad_pointers_indices_and_mutations() {
    let g = closure_grasp();
    let (s, c) = closure(&g);
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    assert!(witness_ok(&g, &c));
    let (contacts, forces) = (c.witness_contacts, c.witness_forces);
    let mut holds = true;
    // SAFETY: every non-NULL pointer is valid for its array.
    unsafe {
        for (s, what) in [
            (
                graspspan_verify_closure_witness(
                    ptr::null(),
                    contacts.as_ptr(),
                    forces.as_ptr(),
                    &mut holds,
                ),
                "grasp",
            ),
            (
                graspspan_verify_closure_witness(&g, ptr::null(), forces.as_ptr(), &mut holds),
                "contacts",
            ),
            (
                graspspan_verify_closure_witness(&g, contacts.as_ptr(), ptr::null(), &mut holds),
                "forces",
            ),
            (
                graspspan_verify_closure_witness(
                    &g,
                    contacts.as_ptr(),
                    forces.as_ptr(),
                    ptr::null_mut(),
                ),
                "holds",
            ),
        ] {
            assert_eq!(s, GRASPSPAN_STATUS_NULL_POINTER, "{what}");
        }
        assert!(holds, "written on error");
        let mut bad = contacts;
        bad[3] = 4;
        assert_eq!(
            graspspan_verify_closure_witness(&g, bad.as_ptr(), forces.as_ptr(), &mut holds),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        assert!(holds, "written on error");
        // A force reversed (out of its cone), or moved to another contact
        // whose cone does not hold it: refused.
        let mut reversed = forces;
        reversed[0] = graspspan_vec3 {
            x: -forces[0].x,
            y: -forces[0].y,
            z: -forces[0].z,
        };
        assert_eq!(
            graspspan_verify_closure_witness(&g, contacts.as_ptr(), reversed.as_ptr(), &mut holds),
            GRASPSPAN_STATUS_OK
        );
        assert!(!holds);
        let mut moved = contacts;
        moved[0] = (contacts[0] + 1) % 4;
        assert_eq!(
            graspspan_verify_closure_witness(&g, moved.as_ptr(), forces.as_ptr(), &mut holds),
            GRASPSPAN_STATUS_OK
        );
        assert!(!holds);
    }
}

#[test]
fn version_matches_cargo_toml() {
    // SAFETY: static NUL-terminated string.
    let s = unsafe { CStr::from_ptr(graspspan_version()) };
    assert_eq!(s.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
    // The header's version macros come from cbindgen.toml.
    let header = include_str!("../include/graspspan.h");
    for (name, value) in [
        ("MAJOR", env!("CARGO_PKG_VERSION_MAJOR")),
        ("MINOR", env!("CARGO_PKG_VERSION_MINOR")),
        ("PATCH", env!("CARGO_PKG_VERSION_PATCH")),
        ("STRING", concat!("\"", env!("CARGO_PKG_VERSION"), "\"")),
    ] {
        let line = format!("#define GRASPSPAN_VERSION_{name} {value}\n");
        assert!(header.contains(&line), "include/graspspan.h lacks {line}");
    }
}

#[test]
fn status_strings_are_distinct_and_never_null() {
    let known: Vec<&str> = (0..=5).map(status_text).collect();
    for (i, a) in known.iter().enumerate() {
        assert!(!a.is_empty());
        assert!(known.iter().skip(i + 1).all(|b| a != b), "{a}");
    }
    let unknown = status_text(6);
    assert!(!known.contains(&unknown));
    for code in [7, 100, 0x8000_0000, u32::MAX] {
        assert_eq!(status_text(code), unknown);
    }
    assert_eq!(GRASPSPAN_STATUS_INVALID_ARGUMENT as u32, 5);
}

#[test]
fn hand_derived_grasps() {
    let g = closure_grasp();
    assert_eq!(filter(&g), (GRASPSPAN_STATUS_OK, true));
    let (s, r) = report(&g);
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    assert!(r.passes && r.forces_span && r.torques_span.iter().all(|&t| t));
    assert_eq!(r.force_certificate, ORIGIN);
    assert_eq!(forces(&g.contacts), (GRASPSPAN_STATUS_OK, true));

    let g = same_direction_grasp();
    assert_eq!(filter(&g), (GRASPSPAN_STATUS_OK, false));
    let (s, r) = report(&g);
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    assert!(!r.passes && !r.forces_span);
    assert!(force_certificate_ok(&g.contacts, r.force_certificate));
    assert_eq!(forces(&g.contacts), (GRASPSPAN_STATUS_OK, false));

    let (s, c) = closure(&closure_grasp());
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    assert!(c.force_closure);
    assert_eq!(
        c.verdict,
        graspspan_verdict::GRASPSPAN_VERDICT_FORCE_CLOSURE as u32
    );
    assert_eq!(
        (
            c.certificate_force,
            c.certificate_torque,
            c.certificate_origin
        ),
        (ORIGIN, ORIGIN, ORIGIN)
    );
    assert!(witness_ok(&closure_grasp(), &c));
    assert!(closure_gjk(&closure_grasp(), 32).1.force_closure);
    // Frictionless fingers (four wrenches cannot positively span R^6).
    let mut slippery = closure_grasp();
    for c in &mut slippery.contacts {
        c.mu = 0.0;
    }
    for (s, c) in [closure(&slippery), closure(&g)] {
        assert_eq!(s, GRASPSPAN_STATUS_OK);
        assert!(!c.force_closure);
        assert!(wrench_certificate_ok(&slippery, &c) || wrench_certificate_ok(&g, &c));
    }
    assert!(wrench_certificate_ok(&slippery, &closure(&slippery).1));
    assert!(wrench_certificate_ok(&g, &closure(&g).1));
    assert!(!closure_gjk(&slippery, 3).1.force_closure);

    // Contacts on the x axis: every torque about the origin is orthogonal
    // to x, so the torque sets cannot span.
    let on_line = [
        contact(v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), 0.5),
        contact(v(2.0, 0.0, 0.0), v(0.0, 0.0, 1.0), 0.5),
        contact(v(-1.0, 0.0, 0.0), v(0.0, -1.0, 1.0), 0.5),
    ];
    assert_eq!(torques(&on_line, ORIGIN), (GRASPSPAN_STATUS_OK, false));
    // A single cone never spans R^3; 1 contact is a valid count.
    assert_eq!(forces(&on_line[..1]), (GRASPSPAN_STATUS_OK, false));
}

#[test]
fn null_pointers_are_refused_and_nothing_is_written() {
    let g = closure_grasp();
    let mut passes = true;
    let mut r = graspspan_report {
        passes: true,
        ..Default::default()
    };
    let c = g.contacts.as_ptr();
    let mut cl = graspspan_closure::default();
    // SAFETY: NULL pointers are part of the contract; others are valid.
    let statuses = unsafe {
        [
            graspspan_filter(ptr::null(), &mut passes),
            graspspan_filter(&g, ptr::null_mut()),
            graspspan_filter_report(ptr::null(), &mut r),
            graspspan_filter_report(&g, ptr::null_mut()),
            graspspan_filter_batch(ptr::null(), 1, &mut passes),
            graspspan_filter_batch(&g, 1, ptr::null_mut()),
            graspspan_forces_span(ptr::null(), 4, &mut passes),
            graspspan_forces_span(c, 4, ptr::null_mut()),
            graspspan_torques_span(ptr::null(), 4, ORIGIN, &mut passes),
            graspspan_torques_span(c, 4, ORIGIN, ptr::null_mut()),
            graspspan_force_closure(ptr::null(), &mut cl),
            graspspan_force_closure(&g, ptr::null_mut()),
            graspspan_force_closure_gjk(ptr::null(), 32, &mut cl),
            graspspan_force_closure_gjk(&g, 32, ptr::null_mut()),
        ]
    };
    assert_statuses("NULL argument", &statuses, GRASPSPAN_STATUS_NULL_POINTER);
    assert_eq!(cl, graspspan_closure::default());
    assert!(passes && r.passes && !r.forces_span);
}

#[test]
fn counts() {
    let g = closure_grasp();
    let mut spans = true;
    // SAFETY: NULL only with count 0; otherwise `g` holds 4 contacts, and
    // counts above 4 must be refused before anything is read.
    unsafe {
        // Batch: count 0 is a valid empty batch, with or without arrays.
        assert_eq!(
            graspspan_filter_batch(ptr::null(), 0, ptr::null_mut()),
            GRASPSPAN_STATUS_OK
        );
        assert_eq!(
            graspspan_filter_batch(&g, 0, &mut spans),
            GRASPSPAN_STATUS_OK
        );
        // Byte size overflowing isize: refused without reading.
        assert_eq!(
            graspspan_filter_batch(&g, usize::MAX, &mut spans),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        for count in [0, 5, 6, usize::MAX] {
            let c = if count == 0 {
                ptr::null()
            } else {
                g.contacts.as_ptr()
            };
            assert_eq!(
                graspspan_forces_span(c, count, &mut spans),
                GRASPSPAN_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(
                graspspan_torques_span(c, count, ORIGIN, &mut spans),
                GRASPSPAN_STATUS_INVALID_ARGUMENT
            );
        }
    }
    assert!(spans);
    // Facet counts outside 3..=64 are refused.
    for facets in [0, 1, 2, 65, 1000, u32::MAX] {
        assert_eq!(closure_gjk(&g, facets).0, GRASPSPAN_STATUS_INVALID_ARGUMENT);
    }
    for facets in [3, 64] {
        assert_eq!(closure_gjk(&g, facets).0, GRASPSPAN_STATUS_OK);
    }
}

#[test]
fn misaligned_pointers_are_refused() {
    #[repr(C, align(8))]
    struct Buffer([u8; 256]);
    let mut buf = Buffer([0; 256]);
    let base = buf.0.as_mut_ptr();
    let mut passes = true;
    let ok = closure_grasp();
    let mut cl = graspspan_closure::default();
    // SAFETY: the misaligned pointers stay inside `buf` and must be refused
    // before they are dereferenced.
    let statuses = unsafe {
        let g = base.add(1) as *const graspspan_grasp;
        let r = base.add(2) as *mut graspspan_report;
        let cr = base.add(1) as *mut graspspan_closure;
        let c = base.add(3) as *const graspspan_contact;
        [
            graspspan_filter(g, &mut passes),
            graspspan_filter_batch(g, 1, &mut passes),
            graspspan_filter_report(&ok, r),
            graspspan_force_closure(g, &mut cl),
            graspspan_force_closure_gjk(g, 32, &mut cl),
            graspspan_force_closure(&ok, cr),
            graspspan_force_closure_gjk(&ok, 32, cr),
            graspspan_forces_span(c, 2, &mut passes),
            graspspan_torques_span(c, 2, ORIGIN, &mut passes),
        ]
    };
    assert_statuses("misaligned", &statuses, GRASPSPAN_STATUS_INVALID_ARGUMENT);
    assert!(passes);
    assert!(buf.0.iter().all(|&b| b == 0));
}

/// One bad field per case, with the status it must produce.
fn bad_cases() -> Vec<(graspspan_grasp, graspspan_status)> {
    let mut cases = Vec::new();
    let fields = 7 * 4;
    for field in 0..fields {
        for (value, status) in [
            (f32::NAN, GRASPSPAN_STATUS_NON_FINITE),
            (f32::INFINITY, GRASPSPAN_STATUS_NON_FINITE),
            (f32::NEG_INFINITY, GRASPSPAN_STATUS_NON_FINITE),
        ] {
            let mut g = closure_grasp();
            *field_mut(&mut g, field) = value;
            cases.push((g, status));
        }
    }
    for k in 0..4 {
        let mut g = closure_grasp();
        g.contacts[k].normal = ORIGIN;
        cases.push((g, GRASPSPAN_STATUS_ZERO_NORMAL));
        let mut g = closure_grasp();
        g.contacts[k].mu = -0.1;
        cases.push((g, GRASPSPAN_STATUS_NEGATIVE_FRICTION));
    }
    cases
}

fn field_mut(g: &mut graspspan_grasp, field: usize) -> &mut f32 {
    let c = &mut g.contacts[field / 7];
    match field % 7 {
        0 => &mut c.position.x,
        1 => &mut c.position.y,
        2 => &mut c.position.z,
        3 => &mut c.normal.x,
        4 => &mut c.normal.y,
        5 => &mut c.normal.z,
        _ => &mut c.mu,
    }
}

#[test]
fn bad_input_gets_its_status_from_every_entry_point() {
    for (g, expected) in bad_cases() {
        let mut passes = true;
        let mut r = graspspan_report {
            passes: true,
            ..Default::default()
        };
        // SAFETY: valid pointers.
        unsafe {
            assert_eq!(graspspan_filter(&g, &mut passes), expected);
            assert_eq!(graspspan_filter_report(&g, &mut r), expected);
            assert_eq!(
                graspspan_forces_span(g.contacts.as_ptr(), 4, &mut passes),
                expected
            );
            assert_eq!(
                graspspan_torques_span(g.contacts.as_ptr(), 4, ORIGIN, &mut passes),
                expected
            );
        }
        let untouched = graspspan_closure {
            force_closure: true,
            ..Default::default()
        };
        let mut cl = untouched;
        // SAFETY: valid pointers.
        unsafe {
            assert_eq!(graspspan_force_closure(&g, &mut cl), expected);
            assert_eq!(graspspan_force_closure_gjk(&g, 32, &mut cl), expected);
        }
        assert_eq!(cl, untouched);
        assert!(passes && r.passes, "outputs must be untouched on error");
        let mut batch = [true];
        // SAFETY: one grasp, one bool.
        assert_eq!(
            unsafe { graspspan_filter_batch(&g, 1, batch.as_mut_ptr()) },
            expected
        );
        assert_eq!(batch, [false]);
    }
}

#[test]
fn non_finite_origin() {
    let g = closure_grasp();
    for o in [
        v(f32::NAN, 0.0, 0.0),
        v(0.0, f32::INFINITY, 0.0),
        v(0.0, 0.0, f32::NEG_INFINITY),
    ] {
        assert_eq!(torques(&g.contacts, o).0, GRASPSPAN_STATUS_NON_FINITE);
    }
}

#[test]
fn batch_processes_every_grasp_and_returns_the_first_error() {
    let mut zero_normal = closure_grasp();
    zero_normal.contacts[2].normal = ORIGIN;
    let mut nan = closure_grasp();
    nan.contacts[0].mu = f32::NAN;
    let grasps = [
        closure_grasp(),
        zero_normal,
        same_direction_grasp(),
        nan,
        closure_grasp(),
    ];
    let mut passes = [false, true, true, true, false];
    // SAFETY: five grasps, five bools.
    let s = unsafe { graspspan_filter_batch(grasps.as_ptr(), 5, passes.as_mut_ptr()) };
    assert_eq!(s, GRASPSPAN_STATUS_ZERO_NORMAL);
    assert_eq!(passes, [true, false, false, false, true]);
}

fn parse_grasp(line: &str) -> graspspan_grasp {
    let x: Vec<f32> = line
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(x.len(), 28, "{line}");
    let mut g = graspspan_grasp::default();
    for (k, c) in g.contacts.iter_mut().enumerate() {
        let f = &x[7 * k..7 * k + 7];
        *c = contact(v(f[0], f[1], f[2]), v(f[3], f[4], f[5]), f[6]);
    }
    g
}

/// `expected` is a 0/1/2 label; 2 (the tolerance band) accepts anything.
fn agrees(label: u8, answer: bool) -> bool {
    label == 2 || (label == 1) == answer
}

#[test]
fn bad_reference_grasps_are_refused_by_every_entry_point() {
    let grasps: Vec<graspspan_grasp> = include_str!("data/bad.txt")
        .lines()
        .map(parse_grasp)
        .collect();
    assert_eq!(grasps.len(), 92);
    for g in &grasps {
        assert_ne!(filter(g).0, GRASPSPAN_STATUS_OK);
        assert_ne!(report(g).0, GRASPSPAN_STATUS_OK);
        assert_ne!(forces(&g.contacts).0, GRASPSPAN_STATUS_OK);
        assert_ne!(torques(&g.contacts, ORIGIN).0, GRASPSPAN_STATUS_OK);
        assert_ne!(closure(g).0, GRASPSPAN_STATUS_OK);
        assert_ne!(closure_gjk(g, 32).0, GRASPSPAN_STATUS_OK);
    }
    let mut passes = vec![true; grasps.len()];
    // SAFETY: equal lengths.
    let s = unsafe { graspspan_filter_batch(grasps.as_ptr(), grasps.len(), passes.as_mut_ptr()) };
    assert_ne!(s, GRASPSPAN_STATUS_OK);
    assert!(passes.iter().all(|&p| !p));
}

/// The complete test through C: its label, its certificate, and the
/// implications between the tests (exact yes ⇒ filter passes; 32-facet baseline
/// yes ⇒ exact yes). Returns what is wrong.
fn closure_agrees(g: &graspspan_grasp, label: u8, filter_passes: bool) -> Result<(), String> {
    let (s, c) = closure(g);
    let (sb, b) = closure_gjk(g, 32);
    let checks = [
        (
            s == GRASPSPAN_STATUS_OK && sb == GRASPSPAN_STATUS_OK,
            "status",
        ),
        (agrees(label, c.force_closure), "closure label"),
        (
            c.force_closure
                == (c.verdict == graspspan_verdict::GRASPSPAN_VERDICT_FORCE_CLOSURE as u32),
            "verdict",
        ),
        (
            label == 2 || c.verdict != graspspan_verdict::GRASPSPAN_VERDICT_UNDECIDED as u32,
            "undecided outside the band",
        ),
        (
            c.verdict != graspspan_verdict::GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE as u32
                || wrench_certificate_ok(g, &c),
            "certificate",
        ),
        (
            !c.force_closure
                || (witness_ok(g, &c)
                    && c.certificate_force == ORIGIN
                    && c.certificate_torque == ORIGIN),
            "witness",
        ),
        (
            !c.force_closure || filter_passes,
            "exact yes but filter rejects",
        ),
        (
            !b.force_closure || c.force_closure,
            "baseline yes but exact no",
        ),
        (!b.force_closure || label != 0, "baseline yes but label 0"),
    ];
    match checks.iter().find(|(ok, _)| !ok) {
        None => Ok(()),
        Some((_, what)) => Err(format!("{what}: exact {c:?}, baseline {b:?}")),
    }
}

#[test]
#[cfg_attr(miri, ignore = "2,800 grasps: too slow under Miri")]
fn reference_labels_through_the_c_entry_points() {
    let grasps: Vec<graspspan_grasp> = include_str!("data/grasps.txt")
        .lines()
        .map(parse_grasp)
        .collect();
    let labels: Vec<Vec<u8>> = include_str!("data/labels.txt")
        .lines()
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|t| t.parse().unwrap())
                .collect()
        })
        .collect();
    assert_eq!((grasps.len(), labels.len()), (2800, 2800));
    let mut batch = vec![false; grasps.len()];
    // SAFETY: equal lengths.
    let s = unsafe { graspspan_filter_batch(grasps.as_ptr(), grasps.len(), batch.as_mut_ptr()) };
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    let mut disagreements = 0;
    for (i, ((g, l), &from_batch)) in grasps.iter().zip(&labels).zip(&batch).enumerate() {
        let (s, r) = report(g);
        assert_eq!(s, GRASPSPAN_STATUS_OK);
        let ok = agrees(l[0], r.forces_span)
            && (0..4).all(|k| agrees(l[1 + k], r.torques_span[k]))
            && r.passes == (r.forces_span && r.torques_span.iter().all(|&t| t))
            && filter(g) == (GRASPSPAN_STATUS_OK, r.passes)
            && from_batch == r.passes
            && forces(&g.contacts) == (GRASPSPAN_STATUS_OK, r.forces_span);
        if !ok {
            disagreements += 1;
            eprintln!("grasp {}: labels {l:?}, report {r:?}", i + 1);
        }
        if let Err(e) = closure_agrees(g, l[5], r.passes) {
            disagreements += 1;
            eprintln!("grasp {}: labels {l:?}, {e}", i + 1);
        }
        // Certificates of every rejection, checked independently.
        if !r.forces_span {
            assert!(
                force_certificate_ok(&g.contacts, r.force_certificate),
                "grasp {}",
                i + 1
            );
        } else {
            assert_eq!(r.force_certificate, ORIGIN);
        }
        for k in 0..4 {
            let origin = g.contacts[k].position;
            let others: Vec<graspspan_contact> =
                (0..4).filter(|&j| j != k).map(|j| g.contacts[j]).collect();
            // The label is about the other three; contact k itself adds {0}.
            assert_eq!(
                torques(&others, origin),
                (GRASPSPAN_STATUS_OK, r.torques_span[k])
            );
            assert_eq!(
                torques(&g.contacts, origin),
                (GRASPSPAN_STATUS_OK, r.torques_span[k])
            );
            let cert = r.torque_certificates[k];
            if !r.torques_span[k] {
                assert!(
                    torque_certificate_ok(&g.contacts, origin, cert),
                    "grasp {}",
                    i + 1
                );
            } else {
                assert_eq!(cert, ORIGIN);
            }
        }
    }
    assert_eq!(disagreements, 0);
}

// ---------------------------------------------------------------------------
// Certificate checks, batches with the first error's index, strided input,
// parallel batches.
// ---------------------------------------------------------------------------

fn verify_force(c: &[graspspan_contact], cert: graspspan_vec3) -> (graspspan_status, bool) {
    let mut holds = false;
    // SAFETY: `c.len()` contacts, one bool.
    let s = unsafe { graspspan_verify_force_certificate(c.as_ptr(), c.len(), cert, &mut holds) };
    (s, holds)
}

fn verify_torque(
    c: &[graspspan_contact],
    o: graspspan_vec3,
    cert: graspspan_vec3,
) -> (graspspan_status, bool) {
    let mut holds = false;
    // SAFETY: `c.len()` contacts, one bool.
    let s =
        unsafe { graspspan_verify_torque_certificate(c.as_ptr(), c.len(), o, cert, &mut holds) };
    (s, holds)
}

fn verify_wrench(g: &graspspan_grasp, c: &graspspan_closure) -> (graspspan_status, bool) {
    let mut holds = false;
    // SAFETY: one grasp, one bool.
    let s = unsafe {
        graspspan_verify_wrench_certificate(
            g,
            c.certificate_force,
            c.certificate_torque,
            c.certificate_origin,
            &mut holds,
        )
    };
    (s, holds)
}

fn neg(a: graspspan_vec3) -> graspspan_vec3 {
    v(-a.x, -a.y, -a.z)
}

#[test]
fn verifiers_on_hand_derived_certificates() {
    let g = same_direction_grasp();
    // All normals +z with mu = 0.5: a direction separates the cones when it
    // is within 90° - atan(0.5) = 63.43° of +z: +z at any length and a 45°
    // tilt do; -z, +x and a 65.77° tilt (1, 0, 0.45) do not.
    for ok in [
        v(0.0, 0.0, 1.0),
        v(0.0, 0.0, 1e-30),
        v(0.0, 0.0, 3e30),
        v(1.0, 0.0, 1.0),
    ] {
        assert_eq!(verify_force(&g.contacts, ok), (GRASPSPAN_STATUS_OK, true));
    }
    for bad in [v(0.0, 0.0, -1.0), v(1.0, 0.0, 0.0), v(1.0, 0.0, 0.45)] {
        assert_eq!(verify_force(&g.contacts, bad), (GRASPSPAN_STATUS_OK, false));
    }
    // Zero and non-finite directions are no certificate.
    for none in [ORIGIN, v(f32::NAN, 0.0, 1.0), v(0.0, 0.0, f32::INFINITY)] {
        assert_eq!(
            verify_force(&g.contacts, none),
            (GRASPSPAN_STATUS_OK, false)
        );
        assert_eq!(
            verify_torque(&g.contacts, ORIGIN, none),
            (GRASPSPAN_STATUS_OK, false)
        );
    }
    // One contact at (1, 0, 0) pushing along +z about the origin: torques
    // r × f = (0, -f_z, f_y) · ... have a negative y part for every f, so
    // -y separates and +y does not.
    let one = [contact(v(1.0, 0.0, 0.0), v(0.0, 0.0, 1.0), 0.5)];
    assert_eq!(
        verify_torque(&one, ORIGIN, v(0.0, -1.0, 0.0)),
        (GRASPSPAN_STATUS_OK, true)
    );
    assert_eq!(
        verify_torque(&one, ORIGIN, v(0.0, 1.0, 0.0)),
        (GRASPSPAN_STATUS_OK, false)
    );
    // The tetrahedron grasp is force closure: no wrench certificate holds;
    // the same-direction grasp is refuted by the pure force (0, 0, 1).
    let pure_force = graspspan_closure {
        force_closure: false,
        certificate_force: v(0.0, 0.0, 1.0),
        ..Default::default()
    };
    assert_eq!(verify_wrench(&g, &pure_force), (GRASPSPAN_STATUS_OK, true));
    assert_eq!(
        verify_wrench(&closure_grasp(), &pure_force),
        (GRASPSPAN_STATUS_OK, false)
    );
    assert_eq!(
        verify_wrench(&g, &graspspan_closure::default()),
        (GRASPSPAN_STATUS_OK, false)
    );
}

#[test]
fn verifiers_refuse_bad_input_and_write_nothing() {
    let g = closure_grasp();
    let cert = v(0.0, 0.0, 1.0);
    for (bad, expected) in bad_cases() {
        assert_eq!(verify_force(&bad.contacts, cert), (expected, false));
        assert_eq!(
            verify_torque(&bad.contacts, ORIGIN, cert),
            (expected, false)
        );
        let c = graspspan_closure {
            certificate_force: cert,
            ..Default::default()
        };
        let mut holds = true;
        // SAFETY: one grasp, one bool.
        let s = unsafe {
            graspspan_verify_wrench_certificate(
                &bad,
                c.certificate_force,
                ORIGIN,
                ORIGIN,
                &mut holds,
            )
        };
        assert_eq!((s, holds), (expected, true));
    }
    for o in [v(f32::NAN, 0.0, 0.0), v(0.0, f32::INFINITY, 0.0)] {
        assert_eq!(
            verify_torque(&g.contacts, o, cert),
            (GRASPSPAN_STATUS_NON_FINITE, false)
        );
    }
    let mut holds = true;
    // SAFETY: NULL pointers and counts the contract refuses; nothing read.
    unsafe {
        let c = g.contacts.as_ptr();
        for (s, what) in [
            (
                graspspan_verify_force_certificate(ptr::null(), 4, cert, &mut holds),
                "contacts",
            ),
            (
                graspspan_verify_force_certificate(c, 4, cert, ptr::null_mut()),
                "holds",
            ),
            (
                graspspan_verify_torque_certificate(ptr::null(), 4, ORIGIN, cert, &mut holds),
                "contacts",
            ),
            (
                graspspan_verify_torque_certificate(c, 4, ORIGIN, cert, ptr::null_mut()),
                "holds",
            ),
            (
                graspspan_verify_wrench_certificate(ptr::null(), cert, ORIGIN, ORIGIN, &mut holds),
                "grasp",
            ),
            (
                graspspan_verify_wrench_certificate(&g, cert, ORIGIN, ORIGIN, ptr::null_mut()),
                "holds",
            ),
        ] {
            assert_eq!(s, GRASPSPAN_STATUS_NULL_POINTER, "{what}");
        }
        for count in [0, 5, usize::MAX] {
            let statuses = [
                graspspan_verify_force_certificate(c, count, cert, &mut holds),
                graspspan_verify_torque_certificate(c, count, ORIGIN, cert, &mut holds),
            ];
            assert_statuses("count", &statuses, GRASPSPAN_STATUS_INVALID_ARGUMENT);
        }
        let misaligned = (c as *const u8).add(1) as *const graspspan_contact;
        let statuses = [graspspan_verify_force_certificate(
            misaligned, 1, cert, &mut holds,
        )];
        assert_statuses("misaligned", &statuses, GRASPSPAN_STATUS_INVALID_ARGUMENT);
    }
    assert!(holds, "outputs must be untouched on error");
}

/// How far a direction is inside (> 0) or outside (< 0) the set of force,
/// torque or wrench certificates, in f64 and relative to its scale: the
/// smallest `(w·n̂ − |w| sin θ) / scale` over the contacts, the negated
/// relative violation of the kit's exact check (`violation`; 0 where it
/// has none, a zero direction).
fn margin(violation: Option<f64>) -> f64 {
    violation.map_or(0.0, |x| -x)
}

/// A tiny deterministic generator (the tests need no statistics, only
/// directions spread over the sphere).
fn directions(seed: u64, n: usize) -> Vec<graspspan_vec3> {
    let mut s = seed;
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    };
    (0..n).map(|_| v(next(), next(), next())).collect()
}

#[test]
#[cfg_attr(miri, ignore = "thousands of checks: too slow under Miri")]
fn verifiers_agree_with_f64_margins_away_from_the_boundary() {
    let grasps: Vec<graspspan_grasp> = include_str!("data/grasps.txt")
        .lines()
        .take(400)
        .map(parse_grasp)
        .collect();
    let (mut decided, mut checked) = (0, 0);
    for (i, g) in grasps.iter().enumerate() {
        let (_, r) = report(g);
        let (_, c) = closure(g);
        let contacts = kernel_contacts(&g.contacts);
        // A verifier's answer, decided by the f64 margin `m` where that is
        // clear of the slack and the certificate is not zero.
        let mut judge = |what: String, (s, holds): (graspspan_status, bool), m: f64, nonzero| {
            assert_eq!(s, GRASPSPAN_STATUS_OK);
            if m.abs() > 1e-4 && nonzero {
                decided += 1;
                assert_eq!(holds, m > 0.0, "grasp {i}, {what}, margin {m}");
            }
        };
        let mut candidates = directions(i as u64, 12);
        // The library's own certificates and their opposites are the
        // directions nearest the boundary that matter.
        candidates.push(r.force_certificate);
        candidates.push(neg(r.force_certificate));
        for d in &candidates {
            let d64 = f64s(*d);
            let m = margin(force_violation(&contacts, d64));
            let answer = verify_force(&g.contacts, *d);
            checked += 1;
            judge(format!("force direction {d:?}"), answer, m, norm(d64) > 0.0);
            let o = g.contacts[i % 4].position;
            let o64 = f64s(o);
            // The contact at the origin has no lever: its condition is
            // 0 >= 0 whatever the direction, so the margin of the others
            // decides, and the origin's own margin 0 bounds it above.
            let m = margin(torque_violation(&contacts, o64, d64)).min(0.0);
            let answer = verify_torque(&g.contacts, o, *d);
            judge(
                format!("torque direction {d:?}"),
                answer,
                m,
                norm(d64) > 0.0,
            );
        }
        let mut wrenches = vec![c];
        wrenches.push(graspspan_closure {
            certificate_force: neg(c.certificate_force),
            certificate_torque: neg(c.certificate_torque),
            ..c
        });
        for (j, d) in directions(1000 + i as u64, 8).chunks(2).enumerate() {
            wrenches.push(graspspan_closure {
                force_closure: false,
                certificate_force: d[0],
                certificate_torque: d[1],
                certificate_origin: g.contacts[j % 4].position,
                ..Default::default()
            });
        }
        for w in &wrenches {
            let (f, t, o) = (
                f64s(w.certificate_force),
                f64s(w.certificate_torque),
                f64s(w.certificate_origin),
            );
            let m = margin(wrench_violation(&contacts, o, f, t));
            let answer = verify_wrench(g, w);
            checked += 1;
            judge(
                format!("wrench {w:?}"),
                answer,
                m,
                norm(f) > 0.0 || norm(t) > 0.0,
            );
        }
    }
    // The comparison must decide most directions, or it proves little.
    assert!(decided * 10 > checked * 8, "{decided} of {checked} decided");
}

/// Five grasps: valid, zero normal (index 1), rejected, NaN mu, valid.
fn mixed_batch() -> [graspspan_grasp; 5] {
    let mut zero_normal = closure_grasp();
    zero_normal.contacts[2].normal = ORIGIN;
    let mut nan = closure_grasp();
    nan.contacts[0].mu = f32::NAN;
    [
        closure_grasp(),
        zero_normal,
        same_direction_grasp(),
        nan,
        closure_grasp(),
    ]
}

#[test]
fn indexed_batches_report_the_first_bad_grasp() {
    let grasps = mixed_batch();
    let mut passes = [false, true, true, true, false];
    let mut first = usize::MAX;
    // SAFETY: five grasps, five bools, one size_t.
    let s = unsafe {
        graspspan_filter_batch_indexed(grasps.as_ptr(), 5, passes.as_mut_ptr(), &mut first)
    };
    assert_eq!((s, first), (GRASPSPAN_STATUS_ZERO_NORMAL, 1));
    assert_eq!(passes, [true, false, false, false, true]);

    let mut results = [graspspan_closure {
        force_closure: true,
        certificate_force: v(9.0, 9.0, 9.0),
        ..Default::default()
    }; 5];
    // SAFETY: five grasps, five results, one size_t.
    let s = unsafe {
        graspspan_force_closure_batch(grasps.as_ptr(), 5, results.as_mut_ptr(), &mut first)
    };
    assert_eq!((s, first), (GRASPSPAN_STATUS_ZERO_NORMAL, 1));
    for (i, (g, r)) in grasps.iter().zip(&results).enumerate() {
        let (single, c) = closure(g);
        if single == GRASPSPAN_STATUS_OK {
            assert_eq!(*r, c, "grasp {i}");
        } else {
            let refused = graspspan_closure {
                verdict: graspspan_verdict::GRASPSPAN_VERDICT_UNDECIDED as u32,
                ..Default::default()
            };
            assert_eq!(*r, refused, "grasp {i}");
            assert!(!verify_wrench(g, r).1);
        }
    }
    assert!(results[0].force_closure && !results[2].force_closure);
    assert!(wrench_certificate_ok(&grasps[2], &results[2]));

    // Only the later bad grasp: its index; none: the count.
    // SAFETY: as above.
    unsafe {
        let s = graspspan_filter_batch_indexed(
            grasps[2..].as_ptr(),
            3,
            passes.as_mut_ptr(),
            &mut first,
        );
        assert_eq!((s, first), (GRASPSPAN_STATUS_NON_FINITE, 1));
        let good = [closure_grasp(), same_direction_grasp()];
        let s = graspspan_filter_batch_indexed(good.as_ptr(), 2, passes.as_mut_ptr(), &mut first);
        assert_eq!(
            (s, first, &passes[..2]),
            (GRASPSPAN_STATUS_OK, 2, &[true, false][..])
        );
        let s = graspspan_force_closure_batch(good.as_ptr(), 2, results.as_mut_ptr(), &mut first);
        assert_eq!((s, first), (GRASPSPAN_STATUS_OK, 2));
        // An empty batch: OK, index 0, NULL arrays allowed.
        let s = graspspan_filter_batch_indexed(ptr::null(), 0, ptr::null_mut(), &mut first);
        assert_eq!((s, first), (GRASPSPAN_STATUS_OK, 0));
        let s = graspspan_force_closure_batch(ptr::null(), 0, ptr::null_mut(), &mut first);
        assert_eq!((s, first), (GRASPSPAN_STATUS_OK, 0));
    }
}

/// One grasp, one output of each kind and a first-error index of 77, for
/// calls that must write nothing.
fn one_grasp_and_outputs() -> (
    [graspspan_grasp; 1],
    [bool; 1],
    [graspspan_closure; 1],
    usize,
) {
    (
        [closure_grasp()],
        [false],
        [graspspan_closure::default()],
        77,
    )
}

#[test]
fn batches_refuse_null_and_oversized_arguments_and_write_nothing() {
    let (g, mut passes, mut results, mut first) = one_grasp_and_outputs();
    let layout = aos_layout(&g);
    let gp = g.as_ptr();
    let pp = passes.as_mut_ptr();
    let rp = results.as_mut_ptr();
    let nul: *mut usize = ptr::null_mut();
    let no_bools: *mut bool = ptr::null_mut();
    // SAFETY: one grasp, one output of each kind; the NULL arguments and the
    // oversized counts are refused before anything is read or written.
    unsafe {
        let cases = [
            graspspan_filter_batch_indexed(ptr::null(), 1, pp, &mut first),
            graspspan_filter_batch_indexed(gp, 1, no_bools, &mut first),
            graspspan_filter_batch_indexed(gp, 1, pp, nul),
            graspspan_filter_batch_indexed(gp, 0, pp, nul),
            graspspan_force_closure_batch(ptr::null(), 1, rp, &mut first),
            graspspan_force_closure_batch(gp, 1, ptr::null_mut(), &mut first),
            graspspan_force_closure_batch(gp, 1, rp, nul),
            graspspan_filter_batch_strided(ptr::null(), 1, pp, &mut first),
            graspspan_filter_batch_strided(&layout, 1, no_bools, &mut first),
            graspspan_filter_batch_strided(&layout, 1, pp, nul),
            graspspan_force_closure_batch_strided(ptr::null(), 1, rp, &mut first),
            graspspan_force_closure_batch_strided(&layout, 1, ptr::null_mut(), &mut first),
            graspspan_force_closure_batch_strided(&layout, 1, rp, nul),
        ];
        assert_statuses("NULL argument", &cases, GRASPSPAN_STATUS_NULL_POINTER);
        for count in [usize::MAX, usize::MAX / 8] {
            let statuses = [
                graspspan_filter_batch_indexed(gp, count, pp, &mut first),
                graspspan_force_closure_batch(gp, count, rp, &mut first),
            ];
            assert_statuses(
                "oversized count",
                &statuses,
                GRASPSPAN_STATUS_INVALID_ARGUMENT,
            );
        }
    }
    assert_eq!(
        (first, passes, results),
        (77, [false], [graspspan_closure::default()])
    );
}

/// The strided view of an array of `graspspan_grasp`.
fn aos_layout(g: &[graspspan_grasp]) -> graspspan_strided_grasps {
    let base = g.as_ptr() as *const u8;
    let at = |offset: usize| base.wrapping_add(offset) as *const f32;
    let gs = size_of::<graspspan_grasp>();
    let cs = size_of::<graspspan_contact>();
    graspspan_strided_grasps {
        positions: graspspan_strided_vec3 {
            base: at(offset_of!(graspspan_contact, position)),
            grasp_stride: gs,
            contact_stride: cs,
            component_stride: 4,
        },
        normals: graspspan_strided_vec3 {
            base: at(offset_of!(graspspan_contact, normal)),
            grasp_stride: gs,
            contact_stride: cs,
            component_stride: 4,
        },
        mu: graspspan_strided_float {
            base: at(offset_of!(graspspan_contact, mu)),
            grasp_stride: gs,
            contact_stride: cs,
        },
    }
}

/// A batch call's status, its `n` outputs (each first `T::default()`) and
/// the first error index it wrote (`usize::MAX` where it wrote none).
fn batch<T: Clone + Default>(
    n: usize,
    call: impl FnOnce(*mut T, *mut usize) -> graspspan_status,
) -> (graspspan_status, Vec<T>, usize) {
    let mut out = vec![T::default(); n];
    let mut first = usize::MAX;
    let s = call(out.as_mut_ptr(), &mut first);
    (s, out, first)
}

/// A batch entry point over an array of grasps.
type ArrayBatch<T> =
    unsafe extern "C" fn(*const graspspan_grasp, usize, *mut T, *mut usize) -> graspspan_status;

/// A batch entry point over a strided layout.
type StridedBatch<T> = unsafe extern "C" fn(
    *const graspspan_strided_grasps,
    usize,
    *mut T,
    *mut usize,
) -> graspspan_status;

/// `f` on the grasps of `g`.
fn array_batch<T: Clone + Default>(
    f: ArrayBatch<T>,
    g: &[graspspan_grasp],
) -> (graspspan_status, Vec<T>, usize) {
    // SAFETY: `g.len()` grasps in, as many outputs and one index out.
    batch(g.len(), |out, first| unsafe {
        f(g.as_ptr(), g.len(), out, first)
    })
}

/// `f` on the `n` grasps `l` describes.
fn strided_batch<T: Clone + Default>(
    f: StridedBatch<T>,
    l: &graspspan_strided_grasps,
    n: usize,
) -> (graspspan_status, Vec<T>, usize) {
    // SAFETY: the layout describes `n` grasps; `n` outputs, one index.
    batch(n, |out, first| unsafe { f(l, n, out, first) })
}

#[test]
fn strided_layouts_read_the_same_grasps() {
    let grasps = mixed_batch();
    let expected = (
        array_batch(graspspan_filter_batch_indexed, &grasps),
        array_batch(graspspan_force_closure_batch, &grasps),
    );
    assert_eq!(expected.0 .2, 1);
    let soa = Soa::of(&grasps);
    for layout in [aos_layout(&grasps), soa.layout()] {
        assert_eq!(
            strided_batch(graspspan_filter_batch_strided, &layout, 5),
            expected.0
        );
        assert_eq!(
            strided_batch(graspspan_force_closure_batch_strided, &layout, 5),
            expected.1
        );
    }
    // Stride 0 repeats one value: the same mu (0.5) for every contact, and
    // one grasp read four times.
    let half = 0.5f32;
    let mut shared_mu = soa.layout();
    shared_mu.mu = graspspan_strided_float {
        base: &half,
        grasp_stride: 0,
        contact_stride: 0,
    };
    let mut fixed = grasps;
    for g in fixed.iter_mut() {
        for c in g.contacts.iter_mut() {
            c.mu = 0.5;
        }
    }
    assert_eq!(
        strided_batch(graspspan_filter_batch_strided, &shared_mu, 5),
        array_batch(graspspan_filter_batch_indexed, &fixed)
    );
    let one = [same_direction_grasp()];
    let mut repeated = aos_layout(&one);
    repeated.positions.grasp_stride = 0;
    repeated.normals.grasp_stride = 0;
    repeated.mu.grasp_stride = 0;
    assert_eq!(
        strided_batch(graspspan_force_closure_batch_strided, &repeated, 4),
        array_batch(graspspan_force_closure_batch, &[one[0]; 4])
    );
    // count = 0: nothing read, NULL bases allowed.
    let mut empty = soa.layout();
    empty.positions.base = ptr::null();
    empty.normals.base = ptr::null();
    empty.mu.base = ptr::null();
    assert_eq!(
        strided_batch(graspspan_filter_batch_strided, &empty, 0),
        (GRASPSPAN_STATUS_OK, vec![], 0)
    );
    assert_eq!(
        strided_batch(graspspan_force_closure_batch_strided, &empty, 0),
        (GRASPSPAN_STATUS_OK, vec![], 0)
    );
}

#[test]
fn strided_layouts_are_checked_before_anything_is_read() {
    let grasps = mixed_batch();
    let good = aos_layout(&grasps);
    type Edit = fn(&mut graspspan_strided_grasps);
    let null: [Edit; 3] = [
        |l| l.positions.base = ptr::null(),
        |l| l.normals.base = ptr::null(),
        |l| l.mu.base = ptr::null(),
    ];
    let invalid: [Edit; 9] = [
        |l| l.positions.base = (l.positions.base as *const u8).wrapping_add(1) as *const f32,
        |l| l.normals.base = (l.normals.base as *const u8).wrapping_add(2) as *const f32,
        |l| l.mu.base = (l.mu.base as *const u8).wrapping_add(3) as *const f32,
        |l| l.positions.grasp_stride += 1,
        |l| l.normals.contact_stride += 2,
        |l| l.positions.component_stride = 6,
        |l| l.mu.contact_stride = 5,
        // Offsets beyond isize::MAX or the address space.
        |l| l.normals.grasp_stride = usize::MAX / 4 * 4,
        |l| l.mu.contact_stride = isize::MAX as usize / 4 * 4,
    ];
    let mut passes = vec![true; 5];
    let mut results = vec![graspspan_closure::default(); 5];
    let mut first = 77usize;
    for (edits, expected) in [
        (&null[..], GRASPSPAN_STATUS_NULL_POINTER),
        (&invalid[..], GRASPSPAN_STATUS_INVALID_ARGUMENT),
    ] {
        for (i, edit) in edits.iter().enumerate() {
            let mut l = good;
            edit(&mut l);
            // SAFETY: the layout is refused before anything is read.
            unsafe {
                assert_eq!(
                    graspspan_filter_batch_strided(&l, 5, passes.as_mut_ptr(), &mut first),
                    expected,
                    "edit {i}"
                );
                assert_eq!(
                    graspspan_force_closure_batch_strided(&l, 5, results.as_mut_ptr(), &mut first),
                    expected,
                    "edit {i}"
                );
            }
        }
    }
    // A misaligned layout struct itself.
    let buf = [0u64; 16];
    let misaligned = (buf.as_ptr() as *const u8).wrapping_add(4) as *const graspspan_strided_grasps;
    // SAFETY: refused before the read.
    let s =
        unsafe { graspspan_filter_batch_strided(misaligned, 5, passes.as_mut_ptr(), &mut first) };
    assert_eq!(s, GRASPSPAN_STATUS_INVALID_ARGUMENT);
    assert_eq!(first, 77);
    assert!(passes.iter().all(|&p| p));
    assert!(results.iter().all(|r| *r == graspspan_closure::default()));
}

#[test]
#[cfg_attr(miri, ignore = "2,800 grasps: too slow under Miri")]
fn batches_and_strided_batches_on_the_reference_set() {
    let grasps: Vec<graspspan_grasp> = include_str!("data/grasps.txt")
        .lines()
        .map(parse_grasp)
        .collect();
    let labels: Vec<u8> = include_str!("data/labels.txt")
        .lines()
        .map(|l| l.split_whitespace().last().unwrap().parse().unwrap())
        .collect();
    let (s, passes, first) = array_batch(graspspan_filter_batch_indexed, &grasps);
    assert_eq!((s, first), (GRASPSPAN_STATUS_OK, grasps.len()));
    let (s, results, first) = array_batch(graspspan_force_closure_batch, &grasps);
    assert_eq!((s, first), (GRASPSPAN_STATUS_OK, grasps.len()));
    for (i, (g, r)) in grasps.iter().zip(&results).enumerate() {
        assert!(agrees(labels[i], r.force_closure), "grasp {}", i + 1);
        assert!(
            r.force_closure || wrench_certificate_ok(g, r),
            "grasp {}",
            i + 1
        );
        assert!(!r.force_closure || passes[i], "grasp {}", i + 1);
        assert_eq!(filter(g), (GRASPSPAN_STATUS_OK, passes[i]));
    }
    let soa = Soa::of(&grasps);
    let l = soa.layout();
    assert_eq!(
        strided_batch(graspspan_filter_batch_strided, &l, grasps.len()),
        (GRASPSPAN_STATUS_OK, passes, grasps.len())
    );
    assert_eq!(
        strided_batch(graspspan_force_closure_batch_strided, &l, grasps.len()),
        (GRASPSPAN_STATUS_OK, results, grasps.len())
    );
}

#[cfg(feature = "std")]
mod parallel {
    use super::*;

    /// A parallel batch entry point.
    type ParallelBatch<T> = unsafe extern "C" fn(
        *const graspspan_grasp,
        usize,
        *mut T,
        usize,
        *mut usize,
    ) -> graspspan_status;

    /// `f` on the grasps of `g` with `threads` threads.
    fn par_batch<T: Clone + Default>(
        f: ParallelBatch<T>,
        g: &[graspspan_grasp],
        threads: usize,
    ) -> (graspspan_status, Vec<T>, usize) {
        // SAFETY: `g.len()` grasps in, as many outputs and one index out.
        batch(g.len(), |out, first| unsafe {
            f(g.as_ptr(), g.len(), out, threads, first)
        })
    }

    /// `n` grasps: the same-direction grasp (rejected) where `rejected(i)`,
    /// the closure grasp elsewhere.
    fn alternating(n: usize, rejected: impl Fn(usize) -> bool) -> Vec<graspspan_grasp> {
        (0..n)
            .map(|i| {
                if rejected(i) {
                    same_direction_grasp()
                } else {
                    closure_grasp()
                }
            })
            .collect()
    }

    /// 40 grasps cycling through the mixed batch, with extra bad grasps
    /// only in the later chunks: the first error is the earliest, whatever
    /// thread finds it first.
    fn long_batch(first_bad: Option<usize>) -> Vec<graspspan_grasp> {
        let mut g = alternating(40, |i| i % 2 == 1);
        if let Some(i) = first_bad {
            g[i].contacts[1].normal = ORIGIN;
            g[39].contacts[0].mu = -1.0;
            g[i + (40 - i) / 2].contacts[3].position.y = f32::NAN;
        }
        g
    }

    /// Small enough for Miri: the threads, the chunks and their locks, the
    /// earliest error across chunks.
    #[test]
    fn parallel_filter_on_a_dozen_grasps() {
        let mut g = alternating(12, |i| i % 3 == 0);
        assert_eq!(
            par_batch(graspspan_filter_batch_parallel, &g, 3),
            array_batch(graspspan_filter_batch_indexed, &g)
        );
        g[9].contacts[0].mu = -1.0;
        g[5].contacts[1].normal = ORIGIN;
        let single = array_batch(graspspan_filter_batch_indexed, &g);
        assert_eq!(single.2, 5);
        for threads in [2, 3, 6] {
            assert_eq!(
                par_batch(graspspan_filter_batch_parallel, &g, threads),
                single,
                "{threads} threads"
            );
        }
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "hundreds of complete tests on threads: too slow under Miri"
    )]
    fn parallel_batches_answer_as_the_single_threaded_ones() {
        for first_bad in [None, Some(0), Some(3), Some(17), Some(38)] {
            let g = long_batch(first_bad);
            let f = array_batch(graspspan_filter_batch_indexed, &g);
            let c = array_batch(graspspan_force_closure_batch, &g);
            assert_eq!(f.2, first_bad.unwrap_or(40));
            for threads in [0, 1, 2, 3, 7, 20, 21, 1000, usize::MAX] {
                assert_eq!(
                    par_batch(graspspan_filter_batch_parallel, &g, threads),
                    f,
                    "{first_bad:?}, {threads} threads"
                );
                assert_eq!(
                    par_batch(graspspan_force_closure_batch_parallel, &g, threads),
                    c,
                    "{first_bad:?}, {threads} threads"
                );
            }
        }
    }

    #[test]
    fn parallel_batches_refuse_null_and_empty_is_fine() {
        let (g, mut passes, mut results, mut first) = one_grasp_and_outputs();
        // SAFETY: NULL arguments are refused before anything is touched.
        unsafe {
            let cases = [
                graspspan_filter_batch_parallel(ptr::null(), 1, passes.as_mut_ptr(), 2, &mut first),
                graspspan_filter_batch_parallel(g.as_ptr(), 1, ptr::null_mut(), 2, &mut first),
                graspspan_filter_batch_parallel(
                    g.as_ptr(),
                    1,
                    passes.as_mut_ptr(),
                    2,
                    ptr::null_mut(),
                ),
                graspspan_force_closure_batch_parallel(
                    ptr::null(),
                    1,
                    results.as_mut_ptr(),
                    2,
                    &mut first,
                ),
                graspspan_force_closure_batch_parallel(
                    g.as_ptr(),
                    1,
                    ptr::null_mut(),
                    2,
                    &mut first,
                ),
                graspspan_force_closure_batch_parallel(
                    g.as_ptr(),
                    1,
                    results.as_mut_ptr(),
                    2,
                    ptr::null_mut(),
                ),
            ];
            assert!(cases.iter().all(|&s| s == GRASPSPAN_STATUS_NULL_POINTER));
            assert_eq!(first, 77);
            let s = graspspan_filter_batch_parallel(ptr::null(), 0, ptr::null_mut(), 4, &mut first);
            assert_eq!((s, first), (GRASPSPAN_STATUS_OK, 0));
        }
    }

    #[test]
    #[cfg_attr(miri, ignore = "2,800 grasps: too slow under Miri")]
    fn parallel_batches_on_the_reference_set() {
        let grasps: Vec<graspspan_grasp> = include_str!("data/grasps.txt")
            .lines()
            .map(parse_grasp)
            .collect();
        let f = array_batch(graspspan_filter_batch_indexed, &grasps);
        let c = array_batch(graspspan_force_closure_batch, &grasps);
        for threads in [2, 3] {
            assert_eq!(
                par_batch(graspspan_filter_batch_parallel, &grasps, threads),
                f
            );
            assert_eq!(
                par_batch(graspspan_force_closure_batch_parallel, &grasps, threads),
                c
            );
        }
    }
}
