//! The C layer's memory contract, written for Miri (`cargo +nightly miri
//! test --features capi --test capi_miri`), beyond `tests/capi.rs`:
//!
//! - inputs in allocations of exactly the size the count promises (so any
//!   read past them is an out-of-bounds error under Miri), and counts the
//!   contract refuses (5 contacts, a byte size overflowing `isize`) over a
//!   one-element allocation: refused before anything is read;
//! - `count = 0` with dangling (non-NULL, never allocated) pointers: nothing
//!   read or written;
//! - outputs in uninitialised memory (`MaybeUninit`): written, never read,
//!   and left uninitialised on error;
//! - misaligned pointers at the very end of an allocation: refused before
//!   the (out-of-bounds) read;
//! - every status string read to its NUL for every code and edge values;
//! - strided batches over allocations of exactly the size their layout
//!   addresses, stride 0, count 0 with dangling bases, and layouts whose
//!   last address overflows (refused before any read); the verifiers and
//!   the indexed batches over exact allocations.
//!
//! Small and I/O-free, so it also runs natively in the README's test
//! command, `cargo test --release --features capi,std` (without the `capi`
//! feature this file compiles to no tests).
#![cfg(feature = "capi")]

use core::mem::MaybeUninit;
use core::ptr::{self, NonNull};
use std::ffi::CStr;

use graspspan::capi::graspspan_status::*;
use graspspan::capi::*;

use graspspan_testkit::capi::{tetrahedron, v, Soa};

/// Fingers on a regular tetrahedron pressing to its centre, mu = 0.5:
/// force closure, every test spans.
fn tetra() -> graspspan_grasp {
    tetrahedron(0.5)
}

/// The same fingers all pushing along +z: the force test fails.
fn pushed() -> graspspan_grasp {
    let mut g = tetra();
    for c in g.contacts.iter_mut() {
        c.normal = v(0.0, 0.0, 1.0);
    }
    g
}

#[test]
fn contacts_read_exactly_count_elements() {
    let g = tetra();
    for count in 1..=4usize {
        // A heap allocation of exactly `count` contacts: Miri flags any
        // read beyond it.
        let exact: Box<[graspspan_contact]> = g.contacts[..count].to_vec().into_boxed_slice();
        let mut spans = MaybeUninit::<bool>::uninit();
        // SAFETY: `count` readable contacts, one writable bool.
        let s = unsafe { graspspan_forces_span(exact.as_ptr(), count, spans.as_mut_ptr()) };
        assert_eq!(s, GRASPSPAN_STATUS_OK);
        // SAFETY: written on OK.
        let forces = unsafe { spans.assume_init() };
        // One cone never spans R^3; all four (force closure) do.
        if count == 1 || count == 4 {
            assert_eq!(forces, count == 4);
        }
        let mut spans = MaybeUninit::<bool>::uninit();
        // SAFETY: as above.
        let s = unsafe {
            graspspan_torques_span(exact.as_ptr(), count, v(0.0, 0.0, 0.0), spans.as_mut_ptr())
        };
        assert_eq!(s, GRASPSPAN_STATUS_OK);
        // SAFETY: written on OK.
        let _ = unsafe { spans.assume_init() };
    }
}

#[test]
fn refused_counts_read_nothing() {
    let one: Box<[graspspan_contact]> = vec![tetra().contacts[0]].into_boxed_slice();
    let mut spans = true;
    for count in [5usize, 6, 1 << 20, usize::MAX / 28 + 1, usize::MAX] {
        // SAFETY: the allocation holds one contact; counts above 4 must be
        // refused before any read (Miri flags one past the first).
        unsafe {
            assert_eq!(
                graspspan_forces_span(one.as_ptr(), count, &mut spans),
                GRASPSPAN_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(
                graspspan_torques_span(one.as_ptr(), count, v(0.0, 0.0, 0.0), &mut spans),
                GRASPSPAN_STATUS_INVALID_ARGUMENT
            );
            // Also with NULL: any non-zero status, nothing written.
            assert_ne!(
                graspspan_forces_span(ptr::null(), count, &mut spans),
                GRASPSPAN_STATUS_OK
            );
        }
    }
    let g: Box<graspspan_grasp> = Box::new(tetra());
    let mut pass = MaybeUninit::<bool>::uninit();
    for count in [
        usize::MAX,
        isize::MAX as usize,
        (isize::MAX as usize) / 112 + 1,
    ] {
        // SAFETY: byte sizes above isize::MAX are refused before reading.
        let s = unsafe { graspspan_filter_batch(&*g, count, pass.as_mut_ptr()) };
        assert_eq!(s, GRASPSPAN_STATUS_INVALID_ARGUMENT, "count {count}");
    }
    assert!(spans);
}

#[test]
fn count_zero_with_dangling_pointers_touches_nothing() {
    let contacts = NonNull::<graspspan_contact>::dangling().as_ptr();
    let grasps = NonNull::<graspspan_grasp>::dangling().as_ptr();
    let passes = NonNull::<bool>::dangling().as_ptr();
    let mut spans = true;
    // SAFETY: with count 0 nothing may be read through the dangling
    // pointers (Miri flags any access).
    unsafe {
        assert_eq!(
            graspspan_filter_batch(grasps, 0, passes),
            GRASPSPAN_STATUS_OK
        );
        assert_eq!(
            graspspan_forces_span(contacts, 0, &mut spans),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        assert_eq!(
            graspspan_torques_span(contacts, 0, v(0.0, 0.0, 0.0), &mut spans),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        assert_eq!(
            graspspan_filter_batch(ptr::null(), 0, ptr::null_mut()),
            GRASPSPAN_STATUS_OK
        );
    }
    assert!(spans);
}

#[test]
fn batch_reads_and_writes_exactly_count() {
    for count in 1..=3usize {
        let grasps: Box<[graspspan_grasp]> = (0..count)
            .map(|i| if i % 2 == 0 { tetra() } else { pushed() })
            .collect();
        // Uninitialised outputs of exactly `count` bools.
        let mut passes: Box<[MaybeUninit<bool>]> = Box::new_uninit_slice(count);
        // SAFETY: `count` grasps, `count` writable bools, no overlap.
        let s = unsafe {
            graspspan_filter_batch(grasps.as_ptr(), count, passes.as_mut_ptr().cast::<bool>())
        };
        assert_eq!(s, GRASPSPAN_STATUS_OK);
        for (i, p) in passes.iter().enumerate() {
            // SAFETY: every element is written by a successful batch.
            assert_eq!(unsafe { p.assume_init() }, i % 2 == 0);
        }
    }
}

#[test]
fn outputs_in_uninitialised_memory() {
    let g = Box::new(pushed());
    let mut report = MaybeUninit::<graspspan_report>::uninit();
    // SAFETY: valid grasp, writable (uninitialised) report.
    let s = unsafe { graspspan_filter_report(&*g, report.as_mut_ptr()) };
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    // SAFETY: written on OK.
    let report = unsafe { report.assume_init() };
    assert!(!report.passes && !report.forces_span);
    assert!(report.force_certificate.z > 0.0);

    let mut closure = MaybeUninit::<graspspan_closure>::uninit();
    // SAFETY: as above.
    let s = unsafe { graspspan_force_closure(&*g, closure.as_mut_ptr()) };
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    // SAFETY: written on OK.
    assert!(!unsafe { closure.assume_init() }.force_closure);

    let mut closure = MaybeUninit::<graspspan_closure>::uninit();
    // SAFETY: as above.
    let s = unsafe { graspspan_force_closure_gjk(&*g, 32, closure.as_mut_ptr()) };
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    // SAFETY: written on OK.
    let _ = unsafe { closure.assume_init() };

    let mut pass = MaybeUninit::<bool>::uninit();
    // SAFETY: as above.
    let s = unsafe { graspspan_filter(&*g, pass.as_mut_ptr()) };
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    // SAFETY: written on OK.
    assert!(!unsafe { pass.assume_init() });
}

#[test]
fn errors_leave_uninitialised_outputs_alone() {
    let mut bad = tetra();
    bad.contacts[2].mu = -1.0;
    let mut report = MaybeUninit::<graspspan_report>::uninit();
    let mut closure = MaybeUninit::<graspspan_closure>::uninit();
    let mut pass = MaybeUninit::<bool>::uninit();
    // SAFETY: valid pointers; on error nothing is written (and the
    // uninitialised outputs are never read here).
    unsafe {
        assert_eq!(
            graspspan_filter_report(&bad, report.as_mut_ptr()),
            GRASPSPAN_STATUS_NEGATIVE_FRICTION
        );
        assert_eq!(
            graspspan_force_closure(&bad, closure.as_mut_ptr()),
            GRASPSPAN_STATUS_NEGATIVE_FRICTION
        );
        assert_eq!(
            graspspan_force_closure_gjk(&bad, 2, closure.as_mut_ptr()),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        assert_eq!(
            graspspan_filter(&bad, pass.as_mut_ptr()),
            GRASPSPAN_STATUS_NEGATIVE_FRICTION
        );
    }
}

#[test]
fn misaligned_pointers_at_the_end_of_an_allocation_are_refused() {
    // A buffer one byte longer than a grasp: base + 1 is misaligned and a
    // grasp read from it would run past... exactly to the end; a contact
    // read at base + 3 likewise. Both must be refused before reading.
    let size = core::mem::size_of::<graspspan_grasp>() + 4;
    let buf: Box<[u32]> = vec![0u32; size / 4].into_boxed_slice();
    let base = buf.as_ptr().cast::<u8>();
    let mut pass = true;
    let mut report = MaybeUninit::<graspspan_report>::uninit();
    // SAFETY: misaligned pointers into `buf`, refused before dereferencing.
    unsafe {
        let g = base.add(1).cast::<graspspan_grasp>();
        assert_eq!(
            graspspan_filter(g, &mut pass),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        assert_eq!(
            graspspan_filter_report(g, report.as_mut_ptr()),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        let c = base.add(size - 1).cast::<graspspan_contact>();
        assert_eq!(
            graspspan_forces_span(c, 1, &mut pass),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        // A misaligned output inside a real allocation.
        let mut out = [0u32; 40];
        let ok = tetra();
        let r = out
            .as_mut_ptr()
            .cast::<u8>()
            .add(2)
            .cast::<graspspan_report>();
        assert_eq!(
            graspspan_filter_report(&ok, r),
            GRASPSPAN_STATUS_INVALID_ARGUMENT
        );
        assert!(out.iter().all(|&w| w == 0));
    }
    assert!(pass);
}

#[test]
fn status_strings_end_in_nul_for_every_code() {
    let codes = (0u32..=8).chain([u32::MAX, u32::MAX - 1, 1 << 31, 255, 256]);
    for code in codes {
        let p = graspspan_status_str(code);
        assert!(!p.is_null());
        // SAFETY: the contract promises a static NUL-terminated string;
        // Miri checks the read stays inside it.
        let s = unsafe { CStr::from_ptr(p) }.to_str().unwrap();
        assert!(!s.is_empty());
    }
    // SAFETY: as above.
    let version = unsafe { CStr::from_ptr(graspspan_version()) };
    assert_eq!(version.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
}

#[test]
fn nan_payloads_and_subnormals_through_c() {
    let mut g = tetra();
    g.contacts[1].position.y = f32::from_bits(0x7FC0_1234);
    let mut pass = true;
    // SAFETY: valid pointers.
    let s = unsafe { graspspan_filter(&g, &mut pass) };
    assert_eq!(s, GRASPSPAN_STATUS_NON_FINITE);
    assert!(pass);
    // Subnormal normals are valid (non-zero) and normalised.
    let mut g = tetra();
    for c in g.contacts.iter_mut() {
        c.normal = v(c.normal.x * 1e-40, c.normal.y * 1e-40, c.normal.z * 1e-40);
    }
    let mut out = MaybeUninit::<graspspan_closure>::uninit();
    // SAFETY: valid pointers.
    let s = unsafe { graspspan_force_closure(&g, out.as_mut_ptr()) };
    assert_eq!(s, GRASPSPAN_STATUS_OK);
    // SAFETY: written on OK.
    assert!(unsafe { out.assume_init() }.force_closure);
}

#[test]
fn strided_batches_read_exactly_the_addressed_floats() {
    let grasps = [tetra(), pushed(), tetra()];
    let soa = Soa::of(&grasps);
    let layout = soa.layout();
    // Outputs in allocations of exactly `count` elements, uninitialised.
    let mut passes: Box<[MaybeUninit<bool>]> = Box::new_uninit_slice(3);
    let mut closures: Box<[MaybeUninit<graspspan_closure>]> = Box::new_uninit_slice(3);
    let mut first = MaybeUninit::<usize>::uninit();
    // SAFETY: the layout addresses exactly the three allocations; outputs
    // hold three elements.
    unsafe {
        let s = graspspan_filter_batch_strided(
            &layout,
            3,
            passes.as_mut_ptr().cast(),
            first.as_mut_ptr(),
        );
        assert_eq!((s, first.assume_init()), (GRASPSPAN_STATUS_OK, 3));
        let p: Vec<bool> = passes.iter().map(|b| b.assume_init()).collect();
        assert_eq!(p, [true, false, true]);
        let s = graspspan_force_closure_batch_strided(
            &layout,
            3,
            closures.as_mut_ptr().cast(),
            first.as_mut_ptr(),
        );
        assert_eq!((s, first.assume_init()), (GRASPSPAN_STATUS_OK, 3));
        let c: Vec<bool> = closures
            .iter()
            .map(|c| c.assume_init().force_closure)
            .collect();
        assert_eq!(c, [true, false, true]);
    }
    // A layout one grasp longer than the allocations would read past them:
    // the count is the caller's promise, so only count = 3 is tested; a
    // stride of 0 reads one float over and over.
    let one = [0.5f32];
    let mut shared = layout;
    shared.mu = graspspan_strided_float {
        base: one.as_ptr(),
        grasp_stride: 0,
        contact_stride: 0,
    };
    let mut passes = [MaybeUninit::<bool>::uninit(); 3];
    // SAFETY: as above, mu is one float.
    let s = unsafe {
        graspspan_filter_batch_strided(&shared, 3, passes.as_mut_ptr().cast(), first.as_mut_ptr())
    };
    assert_eq!(s, GRASPSPAN_STATUS_OK);
}

#[test]
fn strided_count_zero_and_refused_layouts_touch_nothing() {
    let dangling = NonNull::<f32>::dangling().as_ptr() as *const f32;
    let v = graspspan_strided_vec3 {
        base: dangling,
        grasp_stride: 48,
        contact_stride: 12,
        component_stride: 4,
    };
    let layout = graspspan_strided_grasps {
        positions: v,
        normals: v,
        mu: graspspan_strided_float {
            base: dangling,
            grasp_stride: 16,
            contact_stride: 4,
        },
    };
    let out = NonNull::<bool>::dangling().as_ptr();
    let results = NonNull::<graspspan_closure>::dangling().as_ptr();
    let mut first = MaybeUninit::<usize>::uninit();
    // SAFETY: count 0: nothing is read through the dangling pointers.
    unsafe {
        assert_eq!(
            graspspan_filter_batch_strided(&layout, 0, out, first.as_mut_ptr()),
            GRASPSPAN_STATUS_OK
        );
        assert_eq!(first.assume_init(), 0);
        assert_eq!(
            graspspan_force_closure_batch_strided(&layout, 0, results, first.as_mut_ptr()),
            GRASPSPAN_STATUS_OK
        );
        assert_eq!(
            graspspan_force_closure_batch(ptr::null(), 0, results, first.as_mut_ptr()),
            GRASPSPAN_STATUS_OK
        );
    }
    // Strides whose last address overflows: refused before any read, the
    // outputs left uninitialised.
    let mut huge = layout;
    huge.normals.grasp_stride = usize::MAX / 4 * 4;
    let mut passes = [MaybeUninit::<bool>::uninit(); 2];
    let mut untouched = MaybeUninit::<usize>::uninit();
    // SAFETY: refused before anything is read or written.
    let s = unsafe {
        graspspan_filter_batch_strided(&huge, 2, passes.as_mut_ptr().cast(), untouched.as_mut_ptr())
    };
    assert_eq!(s, GRASPSPAN_STATUS_INVALID_ARGUMENT);
}

#[test]
fn verifiers_and_indexed_batches_in_exact_allocations() {
    let g = pushed();
    let contacts: Box<[graspspan_contact]> = g.contacts.to_vec().into_boxed_slice();
    let mut holds = MaybeUninit::<bool>::uninit();
    // SAFETY: four contacts, one bool.
    unsafe {
        let s = graspspan_verify_force_certificate(
            contacts.as_ptr(),
            4,
            v(0.0, 0.0, 1.0),
            holds.as_mut_ptr(),
        );
        assert_eq!((s, holds.assume_init()), (GRASPSPAN_STATUS_OK, true));
        let s = graspspan_verify_torque_certificate(
            contacts.as_ptr(),
            4,
            v(0.0, 0.0, 0.0),
            v(0.0, 0.0, 1.0),
            holds.as_mut_ptr(),
        );
        assert_eq!(s, GRASPSPAN_STATUS_OK);
        let s = graspspan_verify_wrench_certificate(
            &g,
            v(0.0, 0.0, 1.0),
            v(0.0, 0.0, 0.0),
            v(0.0, 0.0, 0.0),
            holds.as_mut_ptr(),
        );
        assert_eq!((s, holds.assume_init()), (GRASPSPAN_STATUS_OK, true));
    }
    let grasps: Box<[graspspan_grasp]> = vec![tetra(), g].into_boxed_slice();
    let mut closures: Box<[MaybeUninit<graspspan_closure>]> = Box::new_uninit_slice(2);
    let mut first = MaybeUninit::<usize>::uninit();
    // SAFETY: two grasps, two closures, one size_t.
    unsafe {
        let s = graspspan_force_closure_batch(
            grasps.as_ptr(),
            2,
            closures.as_mut_ptr().cast(),
            first.as_mut_ptr(),
        );
        assert_eq!((s, first.assume_init()), (GRASPSPAN_STATUS_OK, 2));
        assert!(closures[0].assume_init().force_closure);
        assert!(!closures[1].assume_init().force_closure);
    }
    // The proof of each answer, read from exact allocations into
    // uninitialised memory: the witness of the first, the certificate of
    // the second.
    for (k, answer) in closures.iter().enumerate() {
        let grasp: Box<graspspan_grasp> = Box::new(grasps[k]);
        // SAFETY: initialised by the batch above.
        let closure: Box<graspspan_closure> = Box::new(unsafe { answer.assume_init() });
        let mut holds = MaybeUninit::<bool>::uninit();
        // SAFETY: one grasp, one closure, one bool.
        let s = unsafe { graspspan_verify_closure_proof(&*grasp, &*closure, holds.as_mut_ptr()) };
        // SAFETY: written on OK.
        assert_eq!(
            (s, unsafe { holds.assume_init() }),
            (GRASPSPAN_STATUS_OK, true)
        );
    }
}
