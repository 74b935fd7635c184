//! A bucket queue over whole-number priorities for monotone searches (A* with a consistent
//! heuristic and integer costs): one bucket per `f` value in a sliding window of
//! [`WINDOW`] values, exactly the order of the heap (see [`BucketQueue`]).

use super::heap::Entry;

/// Words of the occupancy bitmap.
const WORDS: usize = 8;
/// Width of the window of `f` values held at once (a power of two): enough for A* with a
/// consistent heuristic and edge costs up to 255 (the paper's 10 / 14, or 100 / 141).
pub(crate) const WINDOW: usize = 64 * WORDS;
const MASK: u64 = WINDOW as u64 - 1;

/// Open entries bucketed by `f`, for as long as every entry pushed has an `f` in
/// `current_f .. current_f + WINDOW` (the caller falls back to the heap otherwise).
///
/// Order is exactly the entry order ([`Entry`]'s `u128`): the current bucket (least `f`) is
/// kept sorted and pops from its end; a bucket is sorted once, when it
/// becomes current. Pushes into the current bucket are inserted from the end; in a monotone
/// search they are appends, because a successor with the same `f` has a larger `g` than
/// every entry left in the bucket (the popped node had the largest). Pushes into later
/// buckets are appends.
///
/// With A* on a grid the window is wide enough when the heuristic is consistent and edge
/// costs are below `WINDOW / 2`: a successor's `f` exceeds its parent's by at most twice the
/// edge cost.
#[derive(Clone, Debug)]
pub(crate) struct BucketQueue {
    /// Bucket `f % WINDOW` holds the entries of priority `f`, stored as the complement of
    /// their low 64 bits ([`Entry::low`]: tie and slot), so that ascending `u64` order is
    /// popping order read from the end.
    buckets: Box<[Vec<u64>; WINDOW]>,
    /// Bit `i`: bucket `i` is non-empty and is not the current one.
    later: [u64; WORDS],
    /// `f` of the current bucket; every entry has `f` in `current_f .. current_f + WINDOW`.
    current_f: u64,
}

impl BucketQueue {
    pub fn new() -> Self {
        BucketQueue {
            buckets: Box::new(core::array::from_fn(|_| Vec::new())),
            later: [0; WORDS],
            current_f: 0,
        }
    }

    fn current(&self) -> &Vec<u64> {
        &self.buckets[(self.current_f & MASK) as usize]
    }

    /// Whether no entry is held.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.current().is_empty() && !self.any_later()
    }

    #[inline]
    fn any_later(&self) -> bool {
        self.later.iter().any(|&w| w != 0)
    }

    #[inline]
    fn mark_later(&mut self, i: usize) {
        self.later[i / 64] |= 1 << (i % 64);
    }

    /// Calls `each` with every non-empty bucket's index and clears the bitmap.
    fn for_each_held(&mut self, mut each: impl FnMut(&mut Self, usize)) {
        self.mark_later((self.current_f & MASK) as usize);
        for w in 0..WORDS {
            while self.later[w] != 0 {
                let i = w * 64 + self.later[w].trailing_zeros() as usize;
                self.later[w] &= self.later[w] - 1;
                each(self, i);
            }
        }
    }

    /// Steps from bucket `i` (not marked) to the next marked one, cyclically.
    fn steps_to_next(&self, i: usize) -> u64 {
        let (w, b) = (i / 64, i % 64);
        let above = self.later[w] & ((!1u64) << b);
        if above != 0 {
            return u64::from(above.trailing_zeros()) - b as u64;
        }
        for k in 1..=WORDS {
            let ww = (w + k) % WORDS;
            if self.later[ww] != 0 {
                let j = ww * 64 + self.later[ww].trailing_zeros() as usize;
                return ((j + WINDOW - i) % WINDOW) as u64;
            }
        }
        unreachable!("called with a marked bucket")
    }

    /// Number of entries held (walks the buckets).
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.buckets.iter().map(Vec::len).sum()
    }

    pub fn clear(&mut self) {
        self.for_each_held(|q, i| q.buckets[i].clear());
    }

    /// Moves every entry to the end of `out` (in no particular order), leaving the queue empty.
    pub fn drain_into(&mut self, out: &mut Vec<Entry>) {
        self.for_each_held(|q, i| {
            let f = q.current_f + ((i as u64).wrapping_sub(q.current_f) & MASK);
            out.extend(q.buckets[i].drain(..).map(|v| Entry::from_parts(f, !v)));
        });
    }

    /// Adds `e` if its `f` fits the window; gives it back otherwise (nothing changed).
    #[inline(always)]
    pub fn try_push(&mut self, e: Entry) -> Result<(), Entry> {
        let f = e.f();
        let mut ahead = f.wrapping_sub(self.current_f);
        if ahead >= WINDOW as u64 {
            if !self.is_empty() {
                return Err(e);
            }
            // Empty: any f opens a new window. (An empty queue keeps the last popped f, the
            // lower bound for the successors of the node just popped.)
            self.current_f = f;
            ahead = 0;
        }
        let i = (f & MASK) as usize;
        let b = &mut self.buckets[i];
        let v = !e.low();
        b.push(v);
        if ahead == 0 {
            // Keep the current bucket sorted: usually `e` is the new least (largest `v`).
            let mut k = b.len() - 1;
            while k > 0 && b[k - 1] > v {
                b[k] = b[k - 1];
                k -= 1;
            }
            b[k] = v;
        } else {
            self.mark_later(i);
        }
        Ok(())
    }

    /// Removes the least entry.
    #[inline(always)]
    pub fn pop(&mut self) -> Option<Entry> {
        let i = (self.current_f & MASK) as usize;
        if let Some(v) = self.buckets[i].pop() {
            return Some(Entry::from_parts(self.current_f, !v));
        }
        if !self.any_later() {
            return None;
        }
        self.advance(i);
        let j = (self.current_f & MASK) as usize;
        self.buckets[j]
            .pop()
            .map(|v| Entry::from_parts(self.current_f, !v))
    }

    /// Makes the next non-empty bucket after `i` (the empty current one) current.
    #[cold]
    fn advance(&mut self, i: usize) {
        self.current_f += self.steps_to_next(i);
        let j = (self.current_f & MASK) as usize;
        self.later[j / 64] &= !(1 << (j % 64));
        self.buckets[j].sort_unstable();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pops_in_entry_order_while_monotone() {
        let mut q = BucketQueue::new();
        let mut model: Vec<Entry> = Vec::new();
        let mut state = 99u64;
        let mut f_now = 1000u64;
        for step in 0..5000u32 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            // Pushes stay within the window above the least f (monotone search).
            // Ahead of the last pop, across every word of the bitmap (0..WINDOW, mostly
            // near), also when the queue ran empty (the successors of the only open node:
            // the first one must not move the window's floor).
            let ahead = if state % 5 == 0 {
                state >> 55
            } else {
                state >> 60
            };
            let f = f_now + ahead;
            let e = Entry::new(f, (state >> 20) as u32 % 50, step);
            q.try_push(e).expect("fits the window");
            model.push(e);
            if state % 3 == 0 {
                model.sort();
                let want = model.remove(0);
                assert_eq!(q.pop(), Some(want));
                f_now = want.f();
            }
            assert_eq!(q.len(), model.len());
        }
        model.sort();
        for want in model {
            assert_eq!(q.pop(), Some(want));
        }
        assert_eq!(q.pop(), None);
    }

    #[test]
    fn refuses_entries_outside_the_window() {
        let mut q = BucketQueue::new();
        // Far from the initial window: opens a new one at f = 5000.
        q.try_push(Entry::new(5000, 0, 9)).unwrap();
        assert_eq!(q.pop(), Some(Entry::new(5000, 0, 9)));
        q.try_push(Entry::new(5100, 0, 8)).unwrap();
        assert_eq!(q.pop(), Some(Entry::new(5100, 0, 8)));
        // The window's floor is the last pop (5100) while the queue is empty.
        q.try_push(Entry::new(5300, 0, 0)).unwrap();
        q.try_push(Entry::new(5200, 0, 7)).unwrap();
        assert_eq!(q.pop(), Some(Entry::new(5200, 0, 7)));
        // Now the floor is 5200 and one entry (5300) is held.
        assert!(
            q.try_push(Entry::new(5199, 0, 1)).is_err(),
            "below the least f"
        );
        assert!(q.try_push(Entry::new(5200 + WINDOW as u64, 0, 2)).is_err());
        assert!(q.try_push(Entry::new(100 + WINDOW as u64, 0, 2)).is_err());
        assert_eq!(q.len(), 1);
        assert!(!q.is_empty());
        let mut all = Vec::new();
        q.drain_into(&mut all);
        assert_eq!(all, vec![Entry::new(5300, 0, 0)]);
        assert_eq!(q.pop(), None);
        assert!(q.is_empty());
        // Empty again: any f starts a new window.
        q.try_push(Entry::new(7, 0, 3)).unwrap();
        assert_eq!(q.pop(), Some(Entry::new(7, 0, 3)));
    }
}
