//! The C entry points of the grasp quality: layouts of the header contract,
//! answers equal to the Rust API's bit for bit (whose intervals are checked
//! against qhull brackets in `tests/oracle/`), every bad input with its
//! status, NULL for each pointer, and outputs untouched on every refusal.
#![cfg(feature = "capi")]

use core::mem::{offset_of, size_of};
use core::ptr;

use graspspan::capi::*;

use graspspan::{quality, Contact, Grasp, QualityConfig, Vec3};
use graspspan_testkit::capi::{assert_statuses, tetrahedron, v};

use graspspan_status::*;

fn rust_grasp(g: &graspspan_grasp) -> Grasp {
    let c = |c: &graspspan_contact| {
        Contact::new(
            Vec3::new(c.position.x, c.position.y, c.position.z),
            Vec3::new(c.normal.x, c.normal.y, c.normal.z),
            c.mu,
        )
    };
    Grasp::new(g.contacts.each_ref().map(c))
}

fn default_config(g: &graspspan_grasp) -> (graspspan_status, graspspan_quality_config) {
    let mut c = graspspan_quality_config::default();
    let s = unsafe { graspspan_quality_config_default(g, &mut c) };
    (s, c)
}

fn grasp_quality(
    g: &graspspan_grasp,
    c: &graspspan_quality_config,
) -> (graspspan_status, graspspan_quality) {
    let mut q = graspspan_quality::default();
    let s = unsafe { graspspan_grasp_quality(g, c, &mut q) };
    (s, q)
}

#[test]
fn layouts_match_the_header_contract() {
    assert_eq!(size_of::<graspspan_quality_config>(), 24);
    assert_eq!(offset_of!(graspspan_quality_config, torque_scale), 12);
    assert_eq!(offset_of!(graspspan_quality_config, max_iterations), 20);
    assert_eq!(size_of::<graspspan_quality>(), 44);
    assert_eq!(offset_of!(graspspan_quality, force_closure), 8);
    assert_eq!(offset_of!(graspspan_quality, exit), 12);
    assert_eq!(offset_of!(graspspan_quality, direction), 20);
}

#[test]
fn answers_equal_the_rust_api_bit_for_bit() {
    let mut checked = 0;
    for mu in [0.2f32, 0.5, 1.0] {
        for squash in [1.0f32, 0.7, 0.3] {
            let mut g = tetrahedron(mu);
            for c in &mut g.contacts {
                c.position.z *= squash;
            }
            let (s, c) = default_config(&g);
            assert_eq!(s, GRASPSPAN_STATUS_OK);
            let rg = rust_grasp(&g);
            let rc = QualityConfig::for_grasp(&rg);
            assert_eq!(
                (c.center.x, c.center.y, c.center.z),
                (rc.center.x, rc.center.y, rc.center.z)
            );
            assert_eq!(
                (c.torque_scale, c.tolerance, c.max_iterations),
                (rc.torque_scale, rc.tolerance, rc.max_iterations)
            );
            let (s, q) = grasp_quality(&g, &c);
            assert_eq!(s, GRASPSPAN_STATUS_OK);
            let r = quality(&rg, &rc).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(q.lower.to_bits(), r.lower.to_bits());
            assert_eq!(q.upper.to_bits(), r.upper.to_bits());
            assert_eq!(
                (q.force_closure, q.exit, q.iterations),
                (r.force_closure, r.exit as u32, r.iterations)
            );
            assert_eq!(q.direction.map(f32::to_bits), r.direction.map(f32::to_bits));
            assert!(q.force_closure && q.lower > 0.0 && q.lower <= q.upper);
            checked += 1;
        }
    }
    // A grasp that is not force closure: all fingers push along +z.
    let mut g = tetrahedron(0.5);
    for c in &mut g.contacts {
        c.normal = v(0.0, 0.0, 1.0);
    }
    let (_, c) = default_config(&g);
    let (s, q) = grasp_quality(&g, &c);
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    assert!(!q.force_closure && q.lower == 0.0 && q.upper == 0.0);
    assert_eq!(checked, 9);
}

#[test]
fn bad_parameters_get_their_status_and_nothing_is_written() {
    let g = tetrahedron(0.5);
    let (_, good) = default_config(&g);
    let sentinel = graspspan_quality {
        lower: 7.0,
        ..Default::default()
    };
    let mut cases = Vec::new();
    for bad in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        cases.push((
            graspspan_quality_config {
                torque_scale: bad,
                ..good
            },
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        ));
        cases.push((
            graspspan_quality_config {
                tolerance: bad,
                ..good
            },
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        ));
    }
    for bad in [f32::NAN, f32::INFINITY] {
        cases.push((
            graspspan_quality_config {
                center: v(0.0, bad, 0.0),
                ..good
            },
            GRASPSPAN_STATUS_NON_FINITE,
        ));
    }
    for (config, status) in cases {
        let mut q = sentinel;
        assert_eq!(
            unsafe { graspspan_grasp_quality(&g, &config, &mut q) },
            status,
            "{config:?}"
        );
        assert_eq!(q, sentinel, "written on refusal: {config:?}");
    }
}

#[test]
fn bad_grasps_and_null_pointers() {
    let g = tetrahedron(0.5);
    let (_, good) = default_config(&g);
    let mut bad = g;
    bad.contacts[2].normal = v(0.0, 0.0, 0.0);
    let mut nan = g;
    nan.contacts[1].mu = f32::NAN;
    let mut negative = g;
    negative.contacts[3].mu = -0.5;
    for (grasp, status) in [
        (bad, GRASPSPAN_STATUS_ZERO_NORMAL),
        (nan, GRASPSPAN_STATUS_NON_FINITE),
        (negative, GRASPSPAN_STATUS_NEGATIVE_FRICTION),
    ] {
        let mut c = graspspan_quality_config {
            tolerance: 9.0,
            ..good
        };
        let before = c;
        assert_eq!(
            unsafe { graspspan_quality_config_default(&grasp, &mut c) },
            status
        );
        assert_eq!(c, before);
        let mut q = graspspan_quality::default();
        assert_eq!(
            unsafe { graspspan_grasp_quality(&grasp, &good, &mut q) },
            status
        );
        assert_eq!(q, graspspan_quality::default());
    }
    let mut c = good;
    let mut q = graspspan_quality::default();
    let statuses = unsafe {
        [
            graspspan_quality_config_default(ptr::null(), &mut c),
            graspspan_quality_config_default(&g, ptr::null_mut()),
            graspspan_grasp_quality(ptr::null(), &good, &mut q),
            graspspan_grasp_quality(&g, ptr::null(), &mut q),
            graspspan_grasp_quality(&g, &good, ptr::null_mut()),
        ]
    };
    assert_statuses("NULL argument", &statuses, GRASPSPAN_STATUS_NULL_POINTER);
    assert_eq!(c, good);
    assert_eq!(q, graspspan_quality::default());
}
