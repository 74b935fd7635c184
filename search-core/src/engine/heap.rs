//! The open list: a binary min-heap of (f, g, slot) entries with lazy deletion.

use core::cmp::Ordering;

/// One open-list entry. Ordered so that the std max-heap pops the smallest `f` first and,
/// among equal `f`, the largest `g` (deepest node) first.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) struct Entry<K> {
    pub f: K,
    pub g: K,
    pub slot: u32,
}

impl<K: Ord> Ord for Entry<K> {
    #[inline(always)]
    fn cmp(&self, other: &Self) -> Ordering {
        other.f.cmp(&self.f).then_with(|| self.g.cmp(&other.g))
    }
}

impl<K: Ord> PartialOrd for Entry<K> {
    #[inline(always)]
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
