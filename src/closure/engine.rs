//! The complete tests' engine (Section VI of the paper runs GJK on
//! primitive wrenches): Wolfe's method ([`super::gjk`]) first, and where it
//! ends undecided the f64 interior search ([`super::interior`]) from its
//! last simplex. The policy that combines the two lives here, so that each
//! of them depends only on the shared vocabulary ([`super::space`]).

use super::gjk::{wolfe, GjkConfig, GjkExit, GjkResult};
use super::interior::{confirms_inside, search_with_simplex, Interior, Tilted, TILTS};
use super::space::{SupportMap, Vec6, MAX_SIMPLEX};

/// Most pivots of the interior search after an undecided run.
pub const SEARCH_PIVOTS: usize = 64;

/// [`super::gjk::run`] for a set whose "inside" answer matters (the baseline's force
/// closure): when Wolfe's method ends undecided (its 7-point simplex has
/// the origin too near a facet, or it stalled, met a degenerate simplex or
/// hit its cap), an f64 simplex-pivot search ([`super::interior::search`],
/// at most [`SEARCH_PIVOTS`] swaps, starting from the engine's last
/// simplex) decides "inside" or proposes a separating direction to
/// `certify`; otherwise the run's own exit stands. Wolfe's own "inside" is
/// believed only once the f64 frame confirms it
/// ([`super::interior::confirms_inside`]): the f32 test alone can answer
/// "inside" wrongly where levers of different scales (13.5 against unit
/// ones) meet a huge friction (mu = 2.6e13).
pub fn run_with_interior_search<S: SupportMap>(
    set: &S,
    config: &GjkConfig,
    certify: impl FnMut(&Vec6) -> bool,
) -> GjkResult {
    run_keeping_simplex(set, config, certify, false, |_| false).0
}

/// [`run_with_interior_search`], also returning the 7-point simplex of
/// support points that proves a [`GjkExit::Inside`] exit (Wolfe's own,
/// confirmed by the f64 frame, or the interior search's); `None` for every
/// other exit. With `tilt`, a search that ends neither inside nor
/// separated is followed by one more on the [`Tilted`] set, whose "inside"
/// simplex is kept (for symmetric grasps; see [`Tilted`]). `proves_inside`
/// is the caller's own proof of Wolfe's "inside" simplex (the complete
/// test's closure witness); where it holds, the f64 frame's confirmation
/// is not needed.
pub(crate) fn run_keeping_simplex<S: SupportMap>(
    set: &S,
    config: &GjkConfig,
    mut certify: impl FnMut(&Vec6) -> bool,
    tilt: bool,
    mut proves_inside: impl FnMut(&[Vec6; MAX_SIMPLEX]) -> bool,
) -> (GjkResult, Option<[Vec6; MAX_SIMPLEX]>) {
    let (result, simplex, margin) = wolfe(set, config, &mut certify);
    match result.exit {
        GjkExit::Separated => return (result, None),
        GjkExit::Inside
            if proves_inside(&simplex.points) || confirms_inside(&simplex.points, margin) =>
        {
            return (result, Some(simplex.points))
        }
        _ => {}
    }
    let seeds = simplex.points.get(..simplex.len).unwrap_or(&[]);
    match search_with_simplex(set, seeds, margin, SEARCH_PIVOTS) {
        (Interior::Inside, points) => (
            GjkResult {
                exit: GjkExit::Inside,
                ..result
            },
            Some(points),
        ),
        (Interior::Separated(direction), _) if certify(&direction) => (
            GjkResult {
                exit: GjkExit::Separated,
                direction,
                ..result
            },
            None,
        ),
        _ => {
            // An f32 "inside" the f64 frame did not confirm is not believed.
            let exit = match result.exit {
                GjkExit::Inside => GjkExit::Stalled,
                exit => exit,
            };
            let tilted = match tilt {
                true => search_with_simplex(&Tilted(set, TILTS[0]), &[], margin, SEARCH_PIVOTS),
                false => (Interior::Undecided, [[0.0; 6]; MAX_SIMPLEX]),
            };
            match tilted {
                (Interior::Inside, points) => (
                    GjkResult {
                        exit: GjkExit::Inside,
                        ..result
                    },
                    Some(points),
                ),
                _ => (GjkResult { exit, ..result }, None),
            }
        }
    }
}

/// [`super::gjk::run`], also returning Wolfe's 7-point simplex after a
/// [`GjkExit::Inside`] exit (for builds without the interior search; the
/// closure witness built from it is checked on its own).
#[cfg(not(feature = "exact-search"))]
pub(crate) fn run_keeping_wolfe_simplex<S: SupportMap>(
    set: &S,
    config: &GjkConfig,
    mut certify: impl FnMut(&Vec6) -> bool,
) -> (GjkResult, Option<[Vec6; MAX_SIMPLEX]>) {
    let (result, simplex, _) = wolfe(set, config, &mut certify);
    let inside = (result.exit == GjkExit::Inside).then_some(simplex.points);
    (result, inside)
}

/// The 7-point simplex of support points of `set` that Wolfe's method
/// ends on when it finds the origin inside (confirmed by the f64 frame),
/// else the one the interior search after it ends on, whatever its verdict
/// (`None` when it cannot start). No separation is certified. The quality
/// measure proves its own starting simplex from it.
pub(crate) fn last_simplex<S: SupportMap>(
    set: &S,
    config: &GjkConfig,
) -> Option<[Vec6; MAX_SIMPLEX]> {
    let (result, simplex, margin) = wolfe(set, config, &mut |_: &Vec6| false);
    if result.exit == GjkExit::Inside && confirms_inside(&simplex.points, margin) {
        return Some(simplex.points);
    }
    let seeds = simplex.points.get(..simplex.len).unwrap_or(&[]);
    match search_with_simplex(set, seeds, margin, SEARCH_PIVOTS) {
        (Interior::Undecided, points) if points == [[0.0; 6]; MAX_SIMPLEX] => None,
        (_, points) => Some(points),
    }
}
