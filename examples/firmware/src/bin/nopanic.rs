//! The no-panic proof: an image that calls every public entry point of the
//! kernel (and, with the `capi` feature, every `extern "C"` function) on
//! inputs the optimizer cannot see, with a panic handler that references a
//! symbol that does not exist. A release build links only if no panic is
//! reachable from any of these calls. It is never run.
//!
//! `GRASPSPAN_NOPANIC_ONLY=<entry>` at build time keeps only that entry
//! point (the names in `main`), which is how `qemu-test` names the entry
//! points that reach a panic when the whole image fails to link.
#![no_std]
#![no_main]

use core::hint::black_box;

use graspspan::certificate::LeverCone;
use graspspan::cone::sin_cos_of_atan;
use graspspan::contact::validate_contacts;
use graspspan::force::cones_span;
use graspspan::math::scalar;
use graspspan::torque::lever_cones_span;
use graspspan::{Contact, FrictionCone, Grasp, Span, TorqueSet, Vec3};
use graspspan_firmware::{opaque, opaque_grasp};

#[cfg(not(feature = "locate-panics"))]
graspspan_firmware::unlinkable_panic_handler!();

/// With `locate-panics` the image links, for reading its disassembly.
#[cfg(feature = "locate-panics")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}

/// Opaque scalars, and a count that is not known to be in 1..=4.
static NUMBERS: [f32; 4] = [0.5, 1.0, -2.0, 3.0];
static COUNT: usize = 4;
static FACETS: u32 = 8;
static CONFIG: graspspan::closure::GjkConfig = graspspan::closure::GjkConfig::DEFAULT;
static INDEX: usize = 0;

const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Is entry `name` part of this build?
const fn selected(name: &str) -> bool {
    match option_env!("GRASPSPAN_NOPANIC_ONLY") {
        None => true,
        Some(only) => same(only, name),
    }
}

/// Calls each named entry point unless `GRASPSPAN_NOPANIC_ONLY` names
/// another one (decided at compile time, so unselected code is not linked).
macro_rules! call_entries {
    ($($(#[$attr:meta])* $name:ident),* $(,)?) => {
        $( $(#[$attr])* if const { selected(stringify!($name)) } { $name(); } )*
    };
}

#[cfg_attr(target_arch = "arm", cortex_m_rt::entry)]
#[cfg_attr(target_arch = "riscv32", riscv_rt::entry)]
fn main() -> ! {
    loop {
        // The entry names `qemu-test` passes in GRASPSPAN_NOPANIC_ONLY.
        call_entries!(
            filter,
            filter_report,
            filter_batch,
            forces_span,
            torques_span,
            verify_force_certificate,
            verify_torque_certificate,
            validate,
            cones,
            torque_sets,
            math,
            force_closure,
            closure_gjk,
            verify_wrench_certificate,
            wrench_disks,
            quality,
            #[cfg(feature = "capi")]
            c_api,
        );
    }
}

fn vec_a() -> Vec3 {
    Vec3::new(
        opaque(&NUMBERS[0]),
        opaque(&NUMBERS[1]),
        opaque(&NUMBERS[2]),
    )
}

fn vec_b() -> Vec3 {
    Vec3::new(
        opaque(&NUMBERS[3]),
        opaque(&NUMBERS[2]),
        opaque(&NUMBERS[1]),
    )
}

fn count() -> usize {
    opaque(&COUNT)
}

/// A slice of up to four copies of `x` whose length is not known.
fn some<T>(xs: &[T; 4]) -> &[T] {
    xs.get(..count().min(4)).unwrap_or(&[])
}

fn contacts_of(g: &Grasp) -> &[Contact] {
    some(&g.contacts)
}

#[inline(never)]
fn filter() {
    let _ = black_box(graspspan::filter(&opaque_grasp()));
}

#[inline(never)]
fn filter_report() {
    if let Ok(report) = black_box(graspspan::filter_report(&opaque_grasp())) {
        black_box(report.passes());
        black_box(report.forces.certificate());
        black_box(report.torques.map(|t| t.spans()));
    }
}

#[inline(never)]
fn filter_batch() {
    let grasps = [opaque_grasp(); 4];
    let mut passes = [false; 4];
    let out = passes.get_mut(..opaque(&INDEX).min(4)).unwrap_or(&mut []);
    let _ = black_box(graspspan::filter::filter_batch(some(&grasps), out));
}

#[inline(never)]
fn forces_span() {
    let _ = black_box(graspspan::forces_span(contacts_of(&opaque_grasp())));
}

#[inline(never)]
fn torques_span() {
    let _ = black_box(graspspan::torques_span(
        contacts_of(&opaque_grasp()),
        vec_a(),
    ));
}

#[inline(never)]
fn verify_force_certificate() {
    let g = opaque_grasp();
    let _ = black_box(graspspan::verify_force_certificate(
        contacts_of(&g),
        vec_b(),
    ));
}

#[inline(never)]
fn verify_torque_certificate() {
    let g = opaque_grasp();
    let r = graspspan::verify_torque_certificate(contacts_of(&g), vec_a(), vec_b());
    let _ = black_box(r);
}

#[inline(never)]
fn validate() {
    let g = opaque_grasp();
    let _ = black_box(g.validate());
    let _ = black_box(validate_contacts(contacts_of(&g)));
    let _ = black_box(g.contacts[0].validate(opaque(&INDEX)));
}

#[inline(never)]
fn cones() {
    let g = opaque_grasp();
    if let Ok(cone) = FrictionCone::of_contact(&g.contacts[0], opaque(&INDEX)) {
        black_box(cones_span(some(&[cone; 4])));
    }
    black_box(
        Span::DoesNotSpan {
            certificate: vec_a(),
        }
        .spans(),
    );
}

#[inline(never)]
fn torque_sets() {
    let c = opaque_grasp().contacts[0];
    let Ok(cone) = FrictionCone::of_contact(&c, 0) else {
        return;
    };
    let lever = c.position - vec_a();
    let lc = LeverCone {
        lever,
        lever_norm: lever.norm(),
        cone,
    };
    black_box(lever_cones_span(some(&[lc; 4])));
    black_box(TorqueSet::of(&lc));
}

#[inline(never)]
fn math() {
    let (a, b) = (vec_a(), vec_b());
    let s = opaque(&NUMBERS[2]);
    black_box((
        a.dot(b),
        a.cross(b),
        a.norm_squared(),
        a.norm(),
        a.max_abs(),
    ));
    black_box((
        a.is_finite(),
        a.rescaled(),
        a.normalized(),
        a + b,
        a - b,
        -a,
        a * s,
    ));
    black_box((
        scalar::sqrt(s),
        scalar::pow2_scale_for(s),
        sin_cos_of_atan(s),
    ));
}

fn opaque_certificate() -> graspspan::WrenchCertificate {
    graspspan::WrenchCertificate::new(vec_a(), vec_b(), vec_a())
}

#[inline(never)]
fn force_closure() {
    if let Ok(c) = black_box(graspspan::force_closure(&opaque_grasp())) {
        black_box(c.is_force_closure());
        black_box(c.certificate().map(|c| c.rescaled()));
    }
}

#[inline(never)]
fn quality() {
    let g = opaque_grasp();
    let mut config = graspspan::QualityConfig::for_grasp(&g);
    config.tolerance = opaque(&NUMBERS[0]);
    config.max_iterations = count() as u32;
    if let Ok(q) = black_box(graspspan::quality(&g, &config)) {
        black_box(q.converged(config.tolerance));
    }
}

#[inline(never)]
fn closure_gjk() {
    use graspspan::closure::{baseline_gjk, exact_gjk, force_closure_gjk};
    let g = opaque_grasp();
    let config = opaque(&CONFIG);
    let _ = black_box(force_closure_gjk(&g, opaque(&FACETS)));
    let _ = black_box(exact_gjk(&g, &config));
    let _ = black_box(baseline_gjk(&g, opaque(&FACETS), &config));
}

#[inline(never)]
fn verify_wrench_certificate() {
    let g = opaque_grasp();
    let _ = black_box(graspspan::verify_wrench_certificate(
        &g,
        &opaque_certificate(),
    ));
}

#[inline(never)]
fn wrench_disks() {
    use graspspan::closure::{baseline, gjk, wrench};
    let g = opaque_grasp();
    let c = opaque_certificate();
    let s = opaque(&NUMBERS[1]);
    let d = [opaque(&NUMBERS[0]), s, s, s, s, s];
    black_box(wrench::centroid(&g));
    let _ = black_box(wrench::certificate_admits(&g, &c, s));
    black_box(wrench::kernel_admits(&g, &c));
    black_box((gjk::dot6(&d, &d), gjk::lower_or_nan(s, d[0])));
    if let Ok(disks) = wrench::WrenchDisks::of_grasp(&g) {
        black_box(disks.certificate_of(&d));
        let disk = disks.disks[0];
        black_box((disk.wrench(vec_a()), disk.force_direction(&d)));
        black_box((disk.lowest_point(&d), disk.centre()));
    }
    if let Ok(pyramids) = baseline::Pyramids::of_grasp(&g, opaque(&FACETS)) {
        black_box(pyramids.disks.origin);
    }
}

#[cfg(feature = "capi")]
#[inline(never)]
fn c_api() {
    use graspspan::capi::*;
    let g = opaque_grasp();
    let contact = |c: &Contact| graspspan_contact {
        position: c_vec(c.position),
        normal: c_vec(c.normal),
        mu: c.mu,
    };
    let cg = graspspan_grasp {
        contacts: g.contacts.each_ref().map(contact),
    };
    let grasps = [cg; 4];
    let mut report = core::mem::MaybeUninit::<graspspan_report>::uninit();
    let mut passes = [false; 4];
    let mut spans = false;
    let n = count().min(4);
    // Pointers the optimizer cannot prove non-null.
    let grasp_ptr = opaque(&grasps.as_ptr());
    let contacts_ptr = opaque(&cg.contacts.as_ptr());
    // SAFETY: every pointer is NULL or valid for `n <= 4` elements.
    unsafe {
        black_box(graspspan_filter(grasp_ptr, opaque(&passes.as_mut_ptr())));
        black_box(graspspan_filter_report(
            grasp_ptr,
            opaque(&report.as_mut_ptr()),
        ));
        black_box(graspspan_filter_batch(grasp_ptr, n, passes.as_mut_ptr()));
        black_box(graspspan_forces_span(contacts_ptr, n, &mut spans));
        let origin = c_vec(vec_a());
        black_box(graspspan_torques_span(contacts_ptr, n, origin, &mut spans));
    }
    let mut closure = core::mem::MaybeUninit::<graspspan_closure>::uninit();
    // SAFETY: as above.
    unsafe {
        black_box(graspspan_force_closure(
            grasp_ptr,
            opaque(&closure.as_mut_ptr()),
        ));
        let facets = opaque(&FACETS);
        black_box(graspspan_force_closure_gjk(
            grasp_ptr,
            facets,
            closure.as_mut_ptr(),
        ));
    }
    let mut holds = false;
    let mut index = 0usize;
    let mut closures = [graspspan_closure::default(); 4];
    // SAFETY: as above.
    unsafe {
        let (a, b) = (c_vec(vec_a()), c_vec(vec_b()));
        black_box(graspspan_verify_force_certificate(
            contacts_ptr,
            n,
            a,
            &mut holds,
        ));
        black_box(graspspan_verify_torque_certificate(
            contacts_ptr,
            n,
            a,
            b,
            &mut holds,
        ));
        black_box(graspspan_verify_wrench_certificate(
            grasp_ptr, a, b, a, &mut holds,
        ));
        black_box(graspspan_filter_batch_indexed(
            grasp_ptr,
            n,
            passes.as_mut_ptr(),
            &mut index,
        ));
        black_box(graspspan_force_closure_batch(
            grasp_ptr,
            n,
            closures.as_mut_ptr(),
            &mut index,
        ));
        let mut config = graspspan_quality_config::default();
        let mut q = core::mem::MaybeUninit::<graspspan_quality>::uninit();
        black_box(graspspan_quality_config_default(grasp_ptr, &mut config));
        black_box(graspspan_grasp_quality(
            grasp_ptr,
            &config,
            opaque(&q.as_mut_ptr()),
        ));
    }
    black_box(graspspan_status_str(opaque(&(n as u32))));
    black_box(graspspan_version());
}

#[cfg(feature = "capi")]
fn c_vec(v: Vec3) -> graspspan::capi::graspspan_vec3 {
    graspspan::capi::graspspan_vec3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}
