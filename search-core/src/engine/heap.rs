//! The open list: a 4-ary min-heap of 16-byte entries with lazy deletion.
//!
//! A 4-ary heap has half the depth of a binary one and its children share a cache line,
//! which matters more than the extra comparisons per level on large frontiers.

/// One open-list entry: priority `f`, tie-break `tie` (larger first: the deepest node wins
/// among equal `f`), and the node's slot.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) struct Entry<K> {
    pub f: K,
    pub tie: u32,
    pub slot: u32,
}

impl<K: Ord + Copy> Entry<K> {
    /// Whether `self` must leave the heap before `other`.
    #[inline(always)]
    fn before(&self, other: &Self) -> bool {
        self.f < other.f || (self.f == other.f && self.tie > other.tie)
    }
}

const ARITY: usize = 4;

/// A d-ary (d = 4) min-heap ordered by [`Entry::before`].
#[derive(Clone, Debug)]
pub(crate) struct OpenList<K> {
    data: Vec<Entry<K>>,
}

impl<K: Ord + Copy> OpenList<K> {
    pub fn new() -> Self {
        OpenList { data: Vec::new() }
    }

    #[inline]
    pub fn clear(&mut self) {
        self.data.clear();
    }

    #[inline]
    #[allow(dead_code)] // used by the anytime drivers
    pub fn len(&self) -> usize {
        self.data.len()
    }

    /// The entries in no particular order.
    #[inline]
    #[allow(dead_code)] // used by the anytime drivers
    pub fn entries(&self) -> &[Entry<K>] {
        &self.data
    }

    #[inline]
    pub fn push(&mut self, e: Entry<K>) {
        let mut i = self.data.len();
        self.data.push(e);
        // Sift up with a hole: move parents down until `e` fits.
        while i > 0 {
            let parent = (i - 1) / ARITY;
            let p = self.data[parent];
            if !e.before(&p) {
                break;
            }
            self.data[i] = p;
            i = parent;
        }
        self.data[i] = e;
    }

    #[inline]
    pub fn pop(&mut self) -> Option<Entry<K>> {
        let last = self.data.pop()?;
        let n = self.data.len();
        if n == 0 {
            return Some(last);
        }
        let top = self.data[0];
        // Sift the last entry down from the root with a hole.
        let mut i = 0;
        loop {
            let first = i * ARITY + 1;
            if first >= n {
                break;
            }
            let end = (first + ARITY).min(n);
            let mut best = first;
            let mut best_e = self.data[first];
            for c in first + 1..end {
                let ce = self.data[c];
                if ce.before(&best_e) {
                    best = c;
                    best_e = ce;
                }
            }
            if !best_e.before(&last) {
                break;
            }
            self.data[i] = best_e;
            i = best;
        }
        self.data[i] = last;
        Some(top)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pops_in_order_with_ties_toward_larger_tie() {
        let mut h = OpenList::new();
        let mut state = 12345u64;
        let mut items = Vec::new();
        for slot in 0..2000u32 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let e = Entry {
                f: (state >> 58) as u32,
                tie: (state >> 20) as u32 % 7,
                slot,
            };
            items.push(e);
            h.push(e);
            if slot % 3 == 0 {
                // interleave pops to exercise partial heaps
                let popped = h.pop().unwrap();
                items.retain(|x| x.slot != popped.slot);
                assert!(items.iter().all(|x| !x.before(&popped)));
            }
        }
        let mut prev: Option<Entry<u32>> = None;
        while let Some(e) = h.pop() {
            if let Some(p) = prev {
                assert!(!e.before(&p), "{e:?} popped after {p:?}");
            }
            prev = Some(e);
        }
    }
}
