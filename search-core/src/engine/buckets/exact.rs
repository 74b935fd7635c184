//! [`ExactBuckets`]: one bucket per whole-number priority, the current one kept sorted.

use super::{MASK, Marks, WINDOW};
use crate::engine::heap::Entry;

/// Open entries bucketed by `f` (integer keys), for as long as every entry pushed has an `f`
/// in `current_f .. current_f + WINDOW`.
///
/// The current bucket (least `f`) is kept sorted and pops from its end; a bucket is sorted
/// once, when it becomes current. Pushes into the current bucket are inserted from the end;
/// in a monotone search they are appends, because a successor with the same `f` has a
/// larger `g` than every entry left in the bucket (the popped node had the largest). Pushes
/// into later buckets are appends. Measured against keeping the current bucket in a heap:
/// fewer instructions and mispredictions (the sort of a whole bucket is cheaper than its
/// pops from a heap).
#[derive(Clone, Debug)]
pub(crate) struct ExactBuckets {
    /// Bucket `f % WINDOW` holds the entries of priority `f`, stored as the complement of
    /// their low 64 bits ([`Entry::low`]: tie and slot), so that ascending `u64` order is
    /// popping order read from the end.
    buckets: Box<[Vec<u64>; WINDOW]>,
    /// Non-empty buckets other than the current one.
    later: Marks,
    /// `f` of the current bucket; every entry has `f` in `current_f .. current_f + WINDOW`.
    current_f: u64,
}

impl ExactBuckets {
    pub fn new() -> Self {
        ExactBuckets {
            buckets: Box::new(core::array::from_fn(|_| Vec::new())),
            later: Marks::default(),
            current_f: 0,
        }
    }

    fn current(&self) -> &Vec<u64> {
        &self.buckets[(self.current_f & MASK) as usize]
    }

    /// Whether no entry is held.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.current().is_empty() && !self.later.any()
    }

    /// Number of entries held (walks the buckets).
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.buckets.iter().map(Vec::len).sum()
    }

    pub fn clear(&mut self) {
        self.later.set((self.current_f & MASK) as usize);
        let buckets = &mut self.buckets;
        self.later.take_each(|i| buckets[i].clear());
    }

    /// Moves every entry to the end of `out` (in no particular order), leaving the queue empty.
    pub fn drain_into(&mut self, out: &mut Vec<Entry>) {
        self.later.set((self.current_f & MASK) as usize);
        let (buckets, current_f) = (&mut self.buckets, self.current_f);
        self.later.take_each(|i| {
            let f = current_f + ((i as u64).wrapping_sub(current_f) & MASK);
            out.extend(buckets[i].drain(..).map(|v| Entry::from_parts(f, !v)));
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
            // floor for the successors of the node just popped.)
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
            self.later.set(i);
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
        if !self.later.any() {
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
        self.current_f += self.later.steps_to_next(i);
        let j = (self.current_f & MASK) as usize;
        self.later.unset(j);
        self.buckets[j].sort_unstable();
    }
}
