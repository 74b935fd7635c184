//! The open list: a binary min-heap of 16-byte entries with lazy deletion, behind a small
//! sorted buffer for entries that are popped next anyway (see [`OpenList`]).
//!
//! Entries are single `u128`s, so ordering two of them is one integer comparison; pops use
//! Floyd's bottom-up sift (the whole search ran 14 % fewer instructions than with the textbook
//! sift-down, on random512-30-0 under callgrind). Measured
//! against `std::collections::BinaryHeap` with (f, g, slot) entries and against 4- and 8-ary
//! layouts on random512-30-0 (user time of 120 long queries: binary u128 1.20–1.30 s, 4-ary
//! 1.29–1.42 s, std 1.53 s), the binary layout was fastest.

/// One open-list entry packed into a `u128`: priority `f` (high 64 bits), the complement of
/// the tie-break key (larger tie first: the deepest node wins among equal `f`), then the slot
/// (a deterministic last resort). One integer comparison orders two entries.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Entry(u128);

impl Entry {
    #[inline(always)]
    pub fn new(f: u64, tie: u32, slot: u32) -> Self {
        Entry((u128::from(f) << 64) | (u128::from(!tie) << 32) | u128::from(slot))
    }

    #[inline(always)]
    pub fn slot(self) -> u32 {
        self.0 as u32
    }

    /// Whether `self` must leave the heap before `other`.
    #[inline(always)]
    fn before(&self, other: &Self) -> bool {
        self.0 < other.0
    }
}

/// Capacity of the hot buffer in front of the heap.
const HOT: usize = 16;

/// A binary min-heap ordered by [`Entry::before`], fronted by a small sorted "hot" buffer.
///
/// On grids with an octile heuristic and ties toward larger `g`, about a quarter of the
/// entries pushed are already smaller than the heap's top (a successor with the same `f` and
/// a larger `g`): they are popped next. Those go to the hot buffer (kept sorted, smallest
/// last: inserting the newest, deepest entry is usually an append) and skip the heap both
/// ways. `pop` takes the smaller of the buffer's last entry and the heap's top, so the order
/// is exactly the heap order over both.
#[derive(Clone, Debug)]
pub(crate) struct OpenList {
    data: Vec<Entry>,
    hot: [Entry; HOT],
    hot_len: usize,
}

impl OpenList {
    pub fn new() -> Self {
        OpenList {
            data: Vec::new(),
            hot: [Entry(0); HOT],
            hot_len: 0,
        }
    }

    #[inline]
    pub fn clear(&mut self) {
        self.data.clear();
        self.hot_len = 0;
    }

    /// Takes the entries out (in no particular order), leaving the list empty.
    pub fn take_entries(&mut self) -> Vec<Entry> {
        let mut all = core::mem::take(&mut self.data);
        all.extend_from_slice(&self.hot[..self.hot_len]);
        self.hot_len = 0;
        all
    }

    /// Replaces the contents with `entries`, heapified in O(n) (bottom-up).
    pub fn set_entries(&mut self, entries: Vec<Entry>) {
        self.data = entries;
        self.hot_len = 0;
        let n = self.data.len();
        for i in (0..n / 2).rev() {
            self.sift_down(i);
        }
    }

    /// Adds an entry.
    #[inline]
    pub fn push(&mut self, e: Entry) {
        let hot_has_room = self.hot_len < HOT;
        if hot_has_room && self.data.first().is_none_or(|top| e.before(top)) {
            self.push_hot(e);
        } else {
            self.push_heap(e);
        }
    }

    /// Inserts into the sorted hot buffer (largest first); `hot_len < HOT`.
    #[inline]
    fn push_hot(&mut self, e: Entry) {
        let mut i = self.hot_len;
        while i > 0 && self.hot[i - 1].before(&e) {
            self.hot[i] = self.hot[i - 1];
            i -= 1;
        }
        self.hot[i] = e;
        self.hot_len += 1;
    }

    /// Removes the smallest entry.
    #[inline]
    pub fn pop(&mut self) -> Option<Entry> {
        if self.hot_len > 0 {
            let h = self.hot[self.hot_len - 1];
            if self.data.first().is_none_or(|top| h.before(top)) {
                self.hot_len -= 1;
                return Some(h);
            }
        }
        self.pop_heap()
    }

    fn sift_down(&mut self, mut hole: usize) {
        let d = self.data.as_mut_slice();
        let n = d.len();
        let e = d[hole];
        loop {
            let mut child = 2 * hole + 1;
            if child >= n {
                break;
            }
            if child + 1 < n && d[child + 1].before(&d[child]) {
                child += 1;
            }
            if !d[child].before(&e) {
                break;
            }
            d[hole] = d[child];
            hole = child;
        }
        d[hole] = e;
    }

    #[inline]
    fn push_heap(&mut self, e: Entry) {
        self.data.push(e);
        let d = self.data.as_mut_slice();
        let mut hole = d.len() - 1;
        // Sift up with a hole: move parents down until `e` fits.
        while hole > 0 {
            let parent = (hole - 1) / 2;
            // SAFETY: parent < hole < d.len().
            let p = unsafe { *d.get_unchecked(parent) };
            if !e.before(&p) {
                break;
            }
            // SAFETY: hole < d.len().
            unsafe { *d.get_unchecked_mut(hole) = p };
            hole = parent;
        }
        d[hole] = e;
    }

    /// Removes the smallest entry. Floyd's variant: the hole left by the root walks down to
    /// a leaf along the smaller children (one comparison per level), then the last entry is
    /// sifted up from there (usually zero or one level).
    #[inline]
    fn pop_heap(&mut self) -> Option<Entry> {
        let last = self.data.pop()?;
        let d = self.data.as_mut_slice();
        let n = d.len();
        if n == 0 {
            return Some(last);
        }
        let top = d[0];
        // The descent works on byte offsets (the children of the entry at offset `o` are at
        // `2·o + 16` and `2·o + 32`): no index scaling in the loop.
        const SIZE: usize = core::mem::size_of::<Entry>();
        let end = n * SIZE;
        let base = d.as_mut_ptr().cast::<u8>();
        let mut hole = 0;
        let mut child = SIZE;
        while child + SIZE < end {
            // SAFETY: child + SIZE < end = n·SIZE, so both children are whole entries inside
            // `d`; hole < child. Offsets are multiples of SIZE, so the pointers are aligned.
            unsafe {
                let left = *base.add(child).cast::<Entry>();
                let right = *base.add(child + SIZE).cast::<Entry>();
                let right_smaller = right.before(&left);
                let (c, v) = if right_smaller {
                    (child + SIZE, right)
                } else {
                    (child, left)
                };
                *base.add(hole).cast::<Entry>() = v;
                hole = c;
            }
            child = 2 * hole + SIZE;
        }
        let mut hole = hole / SIZE;
        let child = child / SIZE;
        if child + 1 == n {
            d[hole] = d[child];
            hole = child;
        }
        while hole > 0 {
            let parent = (hole - 1) / 2;
            // SAFETY: parent < hole < n.
            let p = unsafe { *d.get_unchecked(parent) };
            if !last.before(&p) {
                break;
            }
            // SAFETY: hole < n.
            unsafe { *d.get_unchecked_mut(hole) = p };
            hole = parent;
        }
        d[hole] = last;
        Some(top)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hot_buffer_keeps_heap_order() {
        // Descending pushes: each is below the top, so the hot buffer fills and overflows.
        let mut h = OpenList::new();
        let mut model = Vec::new();
        for i in (0..200u32).rev() {
            let e = Entry::new(u64::from(i / 3), i % 5, i);
            h.push(e);
            model.push(e);
            if i % 7 == 0 {
                model.sort();
                assert_eq!(h.pop(), Some(model.remove(0)));
            }
        }
        let mut taken = h.take_entries();
        taken.sort();
        model.sort();
        assert_eq!(taken, model, "take_entries returns the hot entries too");
        h.set_entries(taken);
        for want in model {
            assert_eq!(h.pop(), Some(want));
        }
        assert!(h.pop().is_none());
    }

    #[test]
    fn set_entries_heapifies() {
        let mut h = OpenList::new();
        let v: Vec<Entry> = (0..500u32)
            .map(|i| Entry::new(u64::from((i * 7919) % 211), i % 3, i))
            .collect();
        h.set_entries(v.clone());
        let mut sorted = v;
        sorted.sort();
        for want in sorted {
            assert_eq!(h.pop(), Some(want));
        }
        assert!(h.pop().is_none());
    }

    #[test]
    fn pops_in_order_with_ties_toward_larger_tie() {
        let mut h = OpenList::new();
        let mut state = 12345u64;
        let mut items = Vec::new();
        for slot in 0..2000u32 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let e = Entry::new(state >> 58, (state >> 20) as u32 % 7, slot);
            items.push(e);
            h.push(e);
            if slot % 3 == 0 {
                // interleave pops to exercise partial heaps
                let popped = h.pop().unwrap();
                items.retain(|x| x.slot() != popped.slot());
                assert!(items.iter().all(|x| !x.before(&popped)));
            }
        }
        let mut prev: Option<Entry> = None;
        while let Some(e) = h.pop() {
            if let Some(p) = prev {
                assert!(!e.before(&p), "{e:?} popped after {p:?}");
            }
            prev = Some(e);
        }
    }
}
