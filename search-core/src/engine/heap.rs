//! The general open list: a 4-ary min-heap of 16-byte entries with lazy deletion, behind a small
//! sorted buffer for entries that are popped next anyway (see [`HeapQueue`]).
//!
//! Entries are single `u128`s, so ordering two of them is one integer comparison. Pops use
//! Floyd's bottom-up sift: the hole walks to a leaf along the smallest children, then the
//! last entry sifts up (usually zero or one level).
//!
//! Why 4-ary: a pop is a chain of dependent loads and compares, one per level, and that
//! chain (not the instruction count) bounds the search. Four children per node halve the
//! levels; the minimum of four is two independent compares and a third, without branches.
//! It runs more instructions than the binary layout (1.32 G against 1.19 G under callgrind,
//! 20 long random512-30-0 queries twice) but less time (the fastest of ten runs: 70–74 ms
//! against 74–79 ms, u32 costs). Measured and dropped: `std::collections::BinaryHeap`, a
//! binary heap (faster before the hot buffer), 8-ary, and a radix heap.

/// One open-list entry packed into a `u128`: priority `f` (high 64 bits), the complement of
/// the tie-break key (larger tie first: the deepest node wins among equal `f`), then the slot
/// (a deterministic last resort). One integer comparison orders two entries.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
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

    /// The entry with priority `f` and low bits `low` (as returned by [`Entry::low`]).
    #[inline(always)]
    pub fn from_parts(f: u64, low: u64) -> Self {
        Entry((u128::from(f) << 64) | u128::from(low))
    }

    /// The priority `f` (the high 64 bits).
    #[inline(always)]
    pub fn f(self) -> u64 {
        (self.0 >> 64) as u64
    }

    /// The tie-break and slot bits (the low 64): the order among entries of equal `f`.
    #[inline(always)]
    pub fn low(self) -> u64 {
        self.0 as u64
    }

    /// Whether `self` must leave the open list before `other`.
    #[inline(always)]
    pub fn before(&self, other: &Self) -> bool {
        self.0 < other.0
    }
}

/// Capacity of the hot buffer in front of the heap.
const HOT: usize = 16;

/// A 4-ary min-heap ordered by [`Entry::before`], fronted by a small sorted "hot" buffer.
///
/// On grids with an octile heuristic and ties toward larger `g`, about a quarter of the
/// entries pushed are already smaller than the heap's top (a successor with the same `f` and
/// a larger `g`): they are popped next. Those go to the hot buffer (kept sorted, smallest
/// last: inserting the newest, deepest entry is usually an append) and skip the heap both
/// ways. `pop` takes the smaller of the buffer's last entry and the heap's top, so the order
/// is exactly the heap order over both.
///
/// The heap array always ends with `ARITY` sentinels, so every group of children read
/// during a pop is complete.
#[derive(Clone, Debug)]
pub(crate) struct HeapQueue {
    /// `len` heap entries, then `ARITY` sentinels.
    data: Vec<Entry>,
    len: usize,
    hot: [Entry; HOT],
    hot_len: usize,
    /// The allocation `set_entries` replaced, taken back by the next `take_entries`, so an
    /// anytime search moving its entries out and in allocates nothing once warm.
    spare: Vec<Entry>,
}

/// Children per heap node.
const ARITY: usize = 4;
/// Above every real entry (real slots are below `u32::MAX`).
const SENTINEL: Entry = Entry(u128::MAX);

impl HeapQueue {
    pub fn new() -> Self {
        HeapQueue {
            data: vec![SENTINEL; ARITY],
            len: 0,
            hot: [Entry(0); HOT],
            hot_len: 0,
            spare: Vec::new(),
        }
    }

    #[inline]
    pub fn clear(&mut self) {
        self.data.clear();
        self.data.resize(ARITY, SENTINEL);
        self.len = 0;
        self.hot_len = 0;
    }

    /// Number of entries held.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.len + self.hot_len
    }

    /// Whether no entry is held.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0 && self.hot_len == 0
    }

    /// Moves the entries to the end of `out` (in no particular order), leaving the list empty.
    pub fn drain_into(&mut self, out: &mut Vec<Entry>) {
        out.extend_from_slice(&self.data[..self.len]);
        out.extend_from_slice(&self.hot[..self.hot_len]);
        self.clear();
    }

    /// Takes the entries out (in no particular order), leaving the list empty.
    pub fn take_entries(&mut self) -> Vec<Entry> {
        let spare = core::mem::take(&mut self.spare);
        let mut all = core::mem::replace(&mut self.data, spare);
        all.truncate(self.len);
        all.extend_from_slice(&self.hot[..self.hot_len]);
        self.clear();
        all
    }

    /// Replaces the contents with `entries`, heapified in O(n) (bottom-up).
    pub fn set_entries(&mut self, entries: Vec<Entry>) {
        self.spare = core::mem::replace(&mut self.data, entries);
        self.hot_len = 0;
        self.heapify();
    }

    /// Adds the entries `fill` appends to the current ones and restores the heap order in
    /// O(n), reusing the heap's allocation.
    pub fn extend_with(&mut self, fill: impl FnOnce(&mut Vec<Entry>)) {
        self.data.truncate(self.len);
        self.data.extend_from_slice(&self.hot[..self.hot_len]);
        self.hot_len = 0;
        fill(&mut self.data);
        self.heapify();
    }

    /// Makes every entry of `data` (no sentinels yet, hot buffer empty) the heap: appends
    /// the sentinels and restores the order bottom-up, in O(n).
    fn heapify(&mut self) {
        self.len = self.data.len();
        self.data.extend([SENTINEL; ARITY]);
        for i in (0..self.len.div_ceil(ARITY)).rev() {
            self.sift_down(i);
        }
    }

    /// Adds an entry.
    #[inline]
    pub fn push(&mut self, e: Entry) {
        let hot_has_room = self.hot_len < HOT;
        if hot_has_room && e.before(&self.data[0]) {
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

    /// The slot of the least entry, without removing it.
    #[inline(always)]
    pub fn peek_slot(&self) -> Option<u32> {
        let top = match self.hot_len {
            0 => self.data[0],
            n if self.hot[n - 1].before(&self.data[0]) => self.hot[n - 1],
            _ => self.data[0],
        };
        (top != SENTINEL).then(|| top.slot())
    }

    /// Removes the smallest entry.
    #[inline]
    pub fn pop(&mut self) -> Option<Entry> {
        if self.hot_len > 0 {
            let h = self.hot[self.hot_len - 1];
            if h.before(&self.data[0]) {
                self.hot_len -= 1;
                return Some(h);
            }
        }
        self.pop_heap()
    }

    /// [`HeapQueue::pop`] with the heap walk always inlined: the float buckets' pop, where
    /// it is the hot path (measured: 3 % fewer instructions on f64 grid searches). A copy
    /// rather than a shared helper: `pop` itself must stay as it is, because the integer
    /// engine's loop inlines the heap fallback differently when `pop` changes shape (15–22 M
    /// more instructions, 3–4.5 %, on the same searches: register spills).
    #[inline(always)]
    pub fn pop_inline(&mut self) -> Option<Entry> {
        if self.hot_len > 0 {
            let h = self.hot[self.hot_len - 1];
            if h.before(&self.data[0]) {
                self.hot_len -= 1;
                return Some(h);
            }
        }
        self.pop_heap_inline()
    }

    fn sift_down(&mut self, mut hole: usize) {
        let n = self.len;
        let d = self.data.as_mut_slice();
        let e = d[hole];
        loop {
            let first = ARITY * hole + 1;
            if first >= n {
                break;
            }
            let (c, v) = min_of_four(d, first);
            if !v.before(&e) {
                break;
            }
            d[hole] = v;
            hole = c;
        }
        d[hole] = e;
    }

    #[inline]
    fn push_heap(&mut self, e: Entry) {
        self.data.push(SENTINEL);
        let d = self.data.as_mut_slice();
        let mut hole = self.len;
        self.len += 1;
        while hole > 0 {
            let parent = (hole - 1) / ARITY;
            let p = d[parent];
            if !e.before(&p) {
                break;
            }
            d[hole] = p;
            hole = parent;
        }
        d[hole] = e;
    }

    /// Removes the smallest heap entry (Floyd's variant, see the module docs).
    #[inline]
    fn pop_heap(&mut self) -> Option<Entry> {
        self.pop_heap_inline()
    }

    /// [`HeapQueue::pop_heap`], always inlined.
    #[inline(always)]
    fn pop_heap_inline(&mut self) -> Option<Entry> {
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        let n = self.len;
        let top = self.data[0];
        let last = self.data[n];
        self.data[n] = SENTINEL;
        self.data.pop();
        if n == 0 {
            return Some(top);
        }
        let d = self.data.as_mut_slice();
        let mut hole = 0;
        loop {
            let first = ARITY * hole + 1;
            if first >= n {
                break;
            }
            let (c, v) = min_of_four(d, first);
            d[hole] = v;
            hole = c;
        }
        while hole > 0 {
            let parent = (hole - 1) / ARITY;
            let p = d[parent];
            if !last.before(&p) {
                break;
            }
            d[hole] = p;
            hole = parent;
        }
        d[hole] = last;
        Some(top)
    }
}

/// The smallest of the four entries from `first` (index and value), without branches.
#[inline(always)]
fn min_of_four(d: &[Entry], first: usize) -> (usize, Entry) {
    let g: &[Entry; 4] = d[first..first + 4].try_into().expect("four children");
    let (ia, va) = if g[1].before(&g[0]) {
        (1, g[1])
    } else {
        (0, g[0])
    };
    let (ic, vc) = if g[3].before(&g[2]) {
        (3, g[3])
    } else {
        (2, g[2])
    };
    if vc.before(&va) {
        (first + ic, vc)
    } else {
        (first + ia, va)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hot_buffer_keeps_heap_order() {
        // Descending pushes: each is below the top, so the hot buffer fills and overflows.
        let mut h = HeapQueue::new();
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
        let mut h = HeapQueue::new();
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
        let mut h = HeapQueue::new();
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
