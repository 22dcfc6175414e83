//! The vocabulary of wrench space R^6 that the complete tests share
//! (Section II of the paper: a grasp is force closure when its contact
//! wrenches positively span R^6): points and directions, the support map a
//! convex set is given by, and the size of a simplex. Every engine of
//! `closure` depends on this module and on nothing else of `closure`.

/// A point (or direction) of wrench space: three force components, then
/// three (scaled) torque components.
pub type Vec6 = [f32; 6];

/// Most points of an affinely independent set in R^6.
pub const MAX_SIMPLEX: usize = 7;

/// What the engine needs from a convex set.
pub trait SupportMap {
    /// A point of the set minimising `x·w` (the support point in direction
    /// `−x`).
    fn lowest_point(&self, x: &Vec6) -> Vec6;
    /// A point of the set to start from.
    fn start_point(&self) -> Vec6;
}

/// Dot product in R^6.
#[inline]
pub fn dot6(a: &Vec6, b: &Vec6) -> f32 {
    a.iter().zip(b.iter()).map(|(x, y)| x * y).sum()
}

/// Is `v` lower than `best`, or NaN (so that a NaN reaches the engine's
/// finiteness checks instead of being skipped)?
#[inline]
pub fn lower_or_nan(v: f32, best: f32) -> bool {
    v < best || v.is_nan()
}
