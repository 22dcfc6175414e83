//! The ridge table of an expanding-polytope step of the Ferrari–Canny
//! measure (Ferrari & Canny, "Planning optimal grasps", ICRA 1992): the
//! new facets `R ∪ {p}` over the horizon ridges `R` meet each other at the
//! ridges `(R ∖ {w}) ∪ {p}`, so two of them are neighbours exactly when
//! their horizon ridges share four vertices. The table pairs those ridge
//! instances by the four shared vertices, in constant expected time each.
//!
//! Open addressing with linear probing in a power-of-two window of the
//! table sized to the step (twice its ridge instances, up to the whole
//! table; each instance opens at most one entry, and the table holds every
//! instance a step can have, so the window never fills); entries of
//! earlier steps are told apart by a stamp, so a step clears nothing. A
//! set met a third time (a visible region pinched at a 4-face) opens anew
//! and pairs with its fourth: every pairing is of instances with the same
//! vertices, which is all the polytope's lower bound relies on (see
//! `polytope`). Probing is bounded by the window; running out is reported.

use super::storage::Storage;

/// Most entries of the table: at least the most ridge instances a step can
/// offer (`5 · MAX_HORIZON`, each opening at most one entry), rounded up
/// to a power of two.
pub(crate) const CAPACITY: usize = 8192;

/// The four vertex indices (each below 256) of a ridge of new facets
/// besides the new point, packed in increasing order, one byte each.
pub(crate) type RidgeKey = u32;

/// Facet slot of an entry whose ridge has been paired (a tombstone: the
/// probe goes on past it).
const PAIRED: u16 = u16::MAX;

/// A ridge instance waiting for its partner: its vertex set, the step's
/// stamp, the new facet's slot and the facet's own slot of the ridge.
#[derive(Clone, Copy, Debug)]
struct Entry {
    key: RidgeKey,
    stamp: u32,
    facet: u16,
    slot: u8,
}

/// The ridge table (see the module docs).
pub(crate) struct RidgeTable {
    entries: Storage<Entry, CAPACITY>,
    stamp: u32,
}

/// The pairing of one step: the table's window and the step's stamp and
/// count of open instances, held apart from the table itself so that they
/// stay in registers while entries are written.
pub(crate) struct Pairing<'a> {
    entries: &'a mut [Entry],
    stamp: u32,
    mask: usize,
    open: usize,
}

impl RidgeTable {
    /// An empty table (its entries are made as steps first need them).
    pub(crate) fn new() -> RidgeTable {
        RidgeTable {
            entries: Storage::new(),
            stamp: 0,
        }
    }

    /// Starts the pairing of a step with `instances` ridge instances: a
    /// fresh stamp and a window of at least twice as many entries (or the
    /// whole table).
    pub(crate) fn begin(&mut self, instances: usize) -> Pairing<'_> {
        if self.stamp == u32::MAX {
            for e in self.entries.iter_mut() {
                e.stamp = 0;
            }
            self.stamp = 0;
        }
        self.stamp += 1;
        let window = (2 * instances).next_power_of_two().clamp(16, CAPACITY);
        while self.entries.len() < window {
            let stale = Entry {
                key: 0,
                stamp: 0,
                facet: PAIRED,
                slot: 0,
            };
            if self.entries.push(stale).is_err() {
                break;
            }
        }
        // The table has grown to the window (it holds CAPACITY >= window
        // entries), a power of two, so `mask` wraps the probe inside it; a
        // shorter slice would only make the probe report a full window.
        let entries = self.entries.get_mut(..window).unwrap_or_default();
        Pairing {
            mask: entries.len().saturating_sub(1),
            entries,
            stamp: self.stamp,
            open: 0,
        }
    }
}

impl Pairing<'_> {
    /// Offers the instance of ridge `key` at slot `slot` of facet `facet`:
    /// the open instance with the same vertices, now paired with it, or
    /// `None` after opening this one; `Err` when the window is full.
    pub(crate) fn pair(
        &mut self,
        key: RidgeKey,
        facet: u16,
        slot: u8,
    ) -> Result<Option<(u16, u8)>, ()> {
        // The high half of a 64-bit multiplicative hash, which every key
        // bit reaches.
        let mut at = (u64::from(key).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 32) as usize;
        for _ in 0..=self.mask {
            at &= self.mask;
            let Some(e) = self.entries.get_mut(at) else {
                return Err(());
            };
            if e.stamp != self.stamp {
                *e = Entry {
                    key,
                    stamp: self.stamp,
                    facet,
                    slot,
                };
                self.open += 1;
                return Ok(None);
            }
            if e.key == key && e.facet != PAIRED {
                let partner = (e.facet, e.slot);
                e.facet = PAIRED;
                self.open -= 1;
                return Ok(Some(partner));
            }
            at += 1;
        }
        Err(())
    }

    /// Has every instance offered since [`RidgeTable::begin`] been paired?
    pub(crate) fn all_paired(&self) -> bool {
        self.open == 0
    }
}

/// The keys of the ridges opposite slots `0..5` of a new facet with
/// vertices `vertices` (increasing, the new point last): for each, the
/// other four old vertices, in order.
#[inline]
pub(crate) fn ridge_keys(vertices: &[u16; 6]) -> [RidgeKey; 5] {
    let mut packed = 0u64;
    for (k, &v) in vertices.iter().take(5).enumerate() {
        packed |= u64::from(v & 0xff) << (8 * k);
    }
    core::array::from_fn(|j| {
        let low = packed & ((1u64 << (8 * j)) - 1);
        let high = (packed >> (8 * (j + 1))) << (8 * j);
        (low | high) as RidgeKey
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every key pairs with its second instance, a third opens anew and
    /// pairs with its fourth, and the table reports what stays open.
    #[test]
    fn pairs_by_vertex_set() {
        let mut table = RidgeTable::new();
        let mut t = table.begin(6);
        assert_eq!(t.pair(7, 1, 0), Ok(None));
        assert_eq!(t.pair(9, 2, 1), Ok(None));
        assert_eq!(t.pair(7, 3, 4), Ok(Some((1, 0))));
        assert_eq!(t.pair(7, 4, 2), Ok(None));
        assert!(!t.all_paired());
        assert_eq!(t.pair(9, 5, 3), Ok(Some((2, 1))));
        assert_eq!(t.pair(7, 6, 1), Ok(Some((4, 2))));
        assert!(t.all_paired());
        // A new step sees none of the old entries.
        let mut t = table.begin(2);
        assert_eq!(t.pair(7, 8, 0), Ok(None));
        assert!(!t.all_paired());
    }

    /// A full window (16 entries for 8 instances) still tells its keys
    /// apart, whatever their hashes, and refuses one more.
    #[test]
    fn a_full_window_is_probed_and_bounded() {
        let mut table = RidgeTable::new();
        let mut t = table.begin(8);
        for k in 0..16u32 {
            assert_eq!(t.pair(k << 24 | k, k as u16, 0), Ok(None));
        }
        assert_eq!(t.pair(99, 99, 0), Err(()));
        for k in (0..16u32).rev() {
            assert_eq!(t.pair(k << 24 | k, 100, 1), Ok(Some((k as u16, 0))));
        }
        assert!(t.all_paired());
    }

    #[test]
    fn keys_leave_out_one_vertex() {
        let v = [1u16, 2, 3, 4, 5, 9];
        let keys = ridge_keys(&v);
        assert_eq!(keys[0], 0x0504_0302);
        assert_eq!(keys[2], 0x0504_0201);
        assert_eq!(keys[4], 0x0403_0201);
    }
}
