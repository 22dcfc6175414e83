//! Arrays to grasps (Section II's contacts: position, inward normal, Coulomb
//! `mu`), read in one pass without per-grasp Python work.
//!
//! Positions and normals are `(..., 4, 3)` arrays, `mu` is `(..., 4)` or a
//! scalar; their leading dimensions broadcast to one batch shape by NumPy's
//! rules. Each array becomes a [`Source`] that yields one grasp's values by
//! flat index: a borrowed contiguous slice (the common case, no copy), one
//! grasp's values shared by the whole batch (a scalar `mu`, a single normal
//! set), or, for any other broadcast or strided layout, one owned `f32` copy
//! made in logical order. Values are taken to `f32` (round to nearest), the
//! kernel's precision.

use graspspan::{Contact, Grasp, Vec3};
use numpy::ndarray::{ArrayViewD, IxDyn};

/// A floating-point element type the bindings read directly.
pub trait Float: Copy + Send + Sync {
    /// The value rounded to the nearest `f32`.
    fn to_f32(self) -> f32;
    /// A contiguous slice of this type as a source.
    fn slice_source<const K: usize>(values: &[Self]) -> Source<'_, K>;
}

impl Float for f32 {
    #[inline]
    fn to_f32(self) -> f32 {
        self
    }
    fn slice_source<const K: usize>(values: &[f32]) -> Source<'_, K> {
        Source::F32(values)
    }
}

impl Float for f64 {
    #[inline]
    fn to_f32(self) -> f32 {
        self as f32
    }
    fn slice_source<const K: usize>(values: &[f64]) -> Source<'_, K> {
        Source::F64(values)
    }
}

/// One input array broadcast to the batch: `K` values per grasp, in C order
/// (`K = 12` for positions and normals, `K = 4` for `mu`).
///
/// Invariant: the slice variants hold exactly `K` values per grasp of the
/// batch ([`Source::new`] builds them from the broadcast view itself).
pub enum Source<'a, const K: usize> {
    /// Contiguous `f32` data, borrowed.
    F32(&'a [f32]),
    /// Contiguous `f64` data, borrowed; rounded to `f32` when read.
    F64(&'a [f64]),
    /// A copy made for a layout that is neither contiguous nor shared.
    Owned(Vec<f32>),
    /// The same values for every grasp.
    Shared([f32; K]),
}

impl<'a, const K: usize> Source<'a, K> {
    /// The source of `view` broadcast to `batch` followed by the per-grasp
    /// shape `grasp` (`K` values); `None` when it does not broadcast.
    pub fn new<T: Float>(
        view: &ArrayViewD<'a, T>,
        batch: &[usize],
        grasp: &[usize],
    ) -> Option<Source<'a, K>> {
        let shape: Vec<usize> = batch.iter().chain(grasp).copied().collect();
        let b = view.broadcast(IxDyn(&shape))?;
        let shared = b
            .shape()
            .iter()
            .zip(b.strides())
            .take(batch.len())
            .all(|(&len, &stride)| len <= 1 || stride == 0);
        if shared {
            let mut values = [0.0f32; K];
            for (v, x) in values.iter_mut().zip(b.iter()) {
                *v = x.to_f32();
            }
            return Some(Source::Shared(values));
        }
        // An array that already has the full shape, in C order, is read in
        // place (borrowed for 'a, no copy).
        if view.shape() == shape.as_slice() {
            if let Some(values) = view.to_slice() {
                return Some(T::slice_source(values));
            }
        }
        Some(Source::Owned(b.iter().map(|x| x.to_f32()).collect()))
    }

    /// The `K` values of grasp `i`. `i` is below the batch size by the
    /// callers' loops; were it not, the values would be NaN, which the kernel
    /// refuses with an error rather than answering.
    #[inline]
    pub fn get(&self, i: usize) -> [f32; K] {
        let range = i.saturating_mul(K)..i.saturating_mul(K).saturating_add(K);
        let mut out = [f32::NAN; K];
        match self {
            Source::Shared(values) => out = *values,
            Source::F32(values) => {
                if let Some(v) = values.get(range) {
                    out.copy_from_slice(v);
                }
            }
            Source::F64(values) => {
                if let Some(v) = values.get(range) {
                    for (o, x) in out.iter_mut().zip(v) {
                        *o = *x as f32;
                    }
                }
            }
            Source::Owned(values) => {
                if let Some(v) = values.get(range) {
                    out.copy_from_slice(v);
                }
            }
        }
        out
    }
}

impl<const K: usize> Source<'_, K> {
    /// Calls `put(j, values)` for grasps `start + j`, `j < len`: one match
    /// per call, then a tight loop (the filter's block conversion). Should
    /// the range exceed the data (it cannot: callers stay in the batch),
    /// nothing is put and the caller's NaN placeholders stay.
    #[inline]
    pub fn for_each(&self, start: usize, len: usize, mut put: impl FnMut(usize, [f32; K])) {
        let range = start.saturating_mul(K)..start.saturating_add(len).saturating_mul(K);
        match self {
            Source::Shared(values) => (0..len).for_each(|j| put(j, *values)),
            Source::F32(values) => {
                let chunks = values.get(range).unwrap_or(&[]).chunks_exact(K);
                for (j, c) in chunks.enumerate() {
                    let mut v = [0.0; K];
                    v.copy_from_slice(c);
                    put(j, v);
                }
            }
            Source::F64(values) => {
                let chunks = values.get(range).unwrap_or(&[]).chunks_exact(K);
                for (j, c) in chunks.enumerate() {
                    let mut v = [0.0; K];
                    for (o, x) in v.iter_mut().zip(c) {
                        *o = *x as f32;
                    }
                    put(j, v);
                }
            }
            Source::Owned(values) => {
                let chunks = values.get(range).unwrap_or(&[]).chunks_exact(K);
                for (j, c) in chunks.enumerate() {
                    let mut v = [0.0; K];
                    v.copy_from_slice(c);
                    put(j, v);
                }
            }
        }
    }
}

/// A contact of NaNs: a grasp slot nothing was written to is refused by the
/// kernel, never answered.
const NAN_CONTACT: Contact = Contact::new(
    Vec3::new(f32::NAN, f32::NAN, f32::NAN),
    Vec3::new(f32::NAN, f32::NAN, f32::NAN),
    f32::NAN,
);

/// Three contact vectors (12 values, C order) as `Vec3`s of the four contacts.
#[inline]
fn vectors(v: &[f32; 12]) -> [Vec3; 4] {
    let at = |k: usize| v.get(k).copied().unwrap_or(f32::NAN);
    let vector = |c: usize| Vec3::new(at(3 * c), at(3 * c + 1), at(3 * c + 2));
    [vector(0), vector(1), vector(2), vector(3)]
}

/// A grasp from 12 position values, 12 normal values (C order, contact by
/// contact) and four `mu`; a missing value reads as NaN (refused by the
/// kernel).
#[inline(always)]
fn assemble<T: Float>(p: &[T], n: &[T], mu: [f32; 4]) -> Grasp {
    let vector = |s: &[T], c: usize| {
        let at = |k: usize| s.get(3 * c + k).map_or(f32::NAN, |x| x.to_f32());
        Vec3::new(at(0), at(1), at(2))
    };
    // Four explicit calls: `[0, 1, 2, 3].map(..)` is not inlined here and
    // costs about 200 instructions per grasp.
    let contact = |c: usize| {
        let mu = mu.get(c).copied().unwrap_or(f32::NAN);
        Contact::new(vector(p, c), vector(n, c), mu)
    };
    Grasp::new([contact(0), contact(1), contact(2), contact(3)])
}

/// A batch of grasps read from three broadcast arrays.
pub struct Grasps<'a> {
    /// Positions, 12 values per grasp.
    pub positions: Source<'a, 12>,
    /// Inward normals, 12 values per grasp.
    pub normals: Source<'a, 12>,
    /// Friction coefficients, 4 values per grasp.
    pub mu: Source<'a, 4>,
    /// Number of grasps (the product of the batch shape).
    pub len: usize,
}

impl Grasps<'_> {
    /// Grasps `start..start + len` into `block` (cleared first). Positions
    /// and normals both contiguous of one type (the common case) are read in
    /// one pass, row by row; any other layout one input array at a time.
    #[inline(never)]
    pub fn fill(&self, start: usize, len: usize, block: &mut Vec<Grasp>) {
        block.clear();
        match (&self.positions, &self.normals) {
            (Source::F32(p), Source::F32(n)) => self.fill_rows(p, n, start, len, block),
            (Source::F64(p), Source::F64(n)) => self.fill_rows(p, n, start, len, block),
            _ => self.fill_by_array(start, len, block),
        }
    }

    /// One pass over contiguous positions and normals.
    fn fill_rows<T: Float>(
        &self,
        p: &[T],
        n: &[T],
        start: usize,
        len: usize,
        block: &mut Vec<Grasp>,
    ) {
        let range = start.saturating_mul(12)..start.saturating_add(len).saturating_mul(12);
        let (Some(p), Some(n)) = (p.get(range.clone()), n.get(range)) else {
            return self.fill_by_array(start, len, block);
        };
        let rows = p.chunks_exact(12).zip(n.chunks_exact(12));
        match &self.mu {
            Source::Shared(mu) => block.extend(rows.map(|(p, n)| assemble(p, n, *mu))),
            mu => block.extend(
                rows.enumerate()
                    .map(|(j, (p, n))| assemble(p, n, mu.get(start + j))),
            ),
        }
    }

    /// One input array at a time, over NaN placeholders.
    fn fill_by_array(&self, start: usize, len: usize, block: &mut Vec<Grasp>) {
        block.clear();
        block.resize(len, Grasp::new([NAN_CONTACT; 4]));
        self.positions.for_each(start, len, |j, v| {
            if let Some(g) = block.get_mut(j) {
                for (c, p) in g.contacts.iter_mut().zip(vectors(&v)) {
                    c.position = p;
                }
            }
        });
        self.normals.for_each(start, len, |j, v| {
            if let Some(g) = block.get_mut(j) {
                for (c, n) in g.contacts.iter_mut().zip(vectors(&v)) {
                    c.normal = n;
                }
            }
        });
        self.mu.for_each(start, len, |j, v| {
            if let Some(g) = block.get_mut(j) {
                for (c, mu) in g.contacts.iter_mut().zip(v) {
                    c.mu = mu;
                }
            }
        });
    }

    /// Grasp `i` of the batch (flat C-order index).
    #[inline]
    pub fn grasp(&self, i: usize) -> Grasp {
        assemble(&self.positions.get(i), &self.normals.get(i), self.mu.get(i))
    }
}

/// NumPy's broadcasting of leading shapes (aligned on the right; each
/// dimension equal or 1); `None` when they do not broadcast.
pub fn broadcast_shapes(shapes: &[&[usize]]) -> Option<Vec<usize>> {
    let ndim = shapes.iter().map(|s| s.len()).max().unwrap_or(0);
    let mut out = vec![1usize; ndim];
    for shape in shapes {
        let offset = ndim - shape.len();
        for (o, &d) in out.iter_mut().skip(offset).zip(shape.iter()) {
            if *o == 1 {
                *o = d;
            } else if d != 1 && d != *o {
                return None;
            }
        }
    }
    Some(out)
}
