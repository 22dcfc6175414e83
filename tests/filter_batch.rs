//! The batch filter answers exactly as the single call, grasp for grasp:
//! mesh grasps (mostly rejected by the cheap certificates), random grasps of
//! every kind, the labelled reference set (degenerate families included),
//! the refused grasps of `bad.txt` mixed in at every position of a block,
//! and every batch length around the block width (partial blocks). The
//! first error in slice order is returned, and the reference labels hold
//! for the batch as for the single call (labels are the independent
//! ground truth). Each comparison requires both answers from every source
//! of grasps in volume (minimum counts below: half of what they give).

use graspspan_testkit::mesh;

use graspspan::filter::BATCH_LANES;
use graspspan::{filter, filter_batch, Error, Grasp};
use graspspan_testkit::gen::{box_grasp, mixed_mu_grasp, sphere_grasp, wild_grasp};
use graspspan_testkit::*;
use rand::SeedableRng;

/// Sources of [`grasps`], in order, with their sizes.
fn sources() -> Vec<(&'static str, usize)> {
    let meshes = mesh::MODELS.len() * 3000;
    vec![
        ("meshes", meshes),
        ("random families", 4 * 3000),
        ("reference set", load_grasps().len()),
    ]
}

/// Minimum `[passing, rejected]` answers per source of [`grasps`]
/// (observed: meshes 548 / 11,452, random families 3,201 / 8,799,
/// reference set 796 / 2,004).
const ANSWERS_MIN: [[usize; 2]; 3] = [[274, 5726], [1600, 4399], [398, 1002]];

/// Minimum reference grasps whose label the batch must honour: `[label 0
/// with a rejecting test, force closure]` (observed 1,992 / 713).
const LABELS_MIN: [usize; 2] = [996, 356];

/// The grasps of the comparison, in a fixed order.
fn grasps() -> Vec<Grasp> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let mut out = Vec::new();
    let mu = mesh::mu_of_half_angle_deg(10.0);
    for name in mesh::MODELS {
        let m = mesh::Mesh::load_model(name).unwrap_or_else(|e| panic!("{e}"));
        out.extend(mesh::random_grasps(&m, mu, 3000, 9));
    }
    for _ in 0..3000 {
        out.push(sphere_grasp(&mut rng));
        out.push(box_grasp(&mut rng));
        out.push(mixed_mu_grasp(&mut rng));
        out.push(wild_grasp(&mut rng));
    }
    out.extend(load_grasps());
    out
}

/// The single call's answers and first error.
fn one_by_one(grasps: &[Grasp]) -> (Vec<bool>, Option<Error>) {
    let mut first = None;
    let answers = grasps
        .iter()
        .map(|g| match filter(g) {
            Ok(p) => p,
            Err(e) => {
                first = first.or(Some(e));
                false
            }
        })
        .collect();
    (answers, first)
}

#[test]
fn batch_equals_single_calls_grasp_for_grasp() {
    let all = grasps();
    let (expected, error) = one_by_one(&all);
    assert!(error.is_none());
    let mut passes = vec![true; all.len()];
    assert_eq!(filter_batch(&all, &mut passes), Ok(()));
    let differ = expected.iter().zip(&passes).filter(|(a, b)| a != b).count();
    assert_eq!(differ, 0, "{differ} of {} answers differ", all.len());
    // The comparison covers both answers of every source in volume.
    let mut start = 0;
    for ((name, len), [min_pass, min_reject]) in sources().into_iter().zip(ANSWERS_MIN) {
        let part = &expected[start..start + len];
        start += len;
        let passing = part.iter().filter(|&&p| p).count();
        println!("{name}: {passing} passing, {} rejected", len - passing);
        assert!(
            passing >= min_pass && len - passing >= min_reject,
            "{name}: {passing} passing (< {min_pass}) or {} rejected (< {min_reject})",
            len - passing
        );
    }
    assert_eq!(start, all.len());
}

#[test]
fn reference_labels_hold_for_the_batch() {
    let reference = load_reference();
    let grasps: Vec<Grasp> = reference.iter().map(|r| r.grasp).collect();
    let mut passes = vec![false; grasps.len()];
    assert_eq!(filter_batch(&grasps, &mut passes), Ok(()));
    let mut checked = [0usize; 2];
    for (r, &pass) in reference.iter().zip(&passes) {
        // Label 1: force closure, which the filter must pass; label 0 with
        // a rejecting test label: the filter must reject (outside the band,
        // as the reference README states for its labels).
        let labels = r.filter_labels();
        if r.closure == 1 {
            assert!(
                pass,
                "force-closure grasp rejected:\n{}",
                describe(&r.grasp)
            );
            checked[1] += 1;
        }
        if labels.contains(&0) {
            assert!(
                !pass,
                "grasp with a non-spanning test passed:\n{}",
                describe(&r.grasp)
            );
            checked[0] += 1;
        }
    }
    println!("labels honoured: {checked:?}");
    assert!(
        checked[0] >= LABELS_MIN[0] && checked[1] >= LABELS_MIN[1],
        "{checked:?}, minimum {LABELS_MIN:?}"
    );
}

#[test]
fn bad_grasps_at_every_block_position_and_partial_blocks() {
    let good = grasps();
    let bad = load_bad();
    assert!(bad.len() >= 24, "{} bad grasps", bad.len());
    let mut batches = 0;
    for (b, bad_grasp) in bad.iter().enumerate().take(24) {
        for len in 1..=3 * BATCH_LANES + 1 {
            let at = (b * 7 + len) % len;
            let mut batch: Vec<Grasp> = good.iter().skip(b * 31 + len).take(len).copied().collect();
            batch[at] = *bad_grasp;
            let (expected, error) = one_by_one(&batch);
            let mut passes = vec![true; len];
            assert_eq!(
                filter_batch(&batch, &mut passes),
                Err(error.unwrap_or(Error::NonFiniteOrigin))
            );
            assert_eq!(passes, expected, "bad grasp {b} at {at} of {len}");
            batches += 1;
        }
    }
    // 24 bad grasps in every length from 1 to 3 blocks + 1.
    assert_eq!(batches, 24 * (3 * BATCH_LANES + 1));
    let mut passes = vec![true; 3];
    assert_eq!(
        filter_batch(&good[..2], &mut passes),
        Err(Error::LengthMismatch {
            inputs: 2,
            outputs: 3
        })
    );
    assert_eq!(passes, [true; 3], "a refused batch writes nothing");
}
