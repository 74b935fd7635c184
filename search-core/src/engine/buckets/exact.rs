//! [`ExactBuckets`]: one bucket per whole-number priority, the current one kept sorted.

use super::{MASK, WINDOW, later::LaterBuckets, retain_live};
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
    /// The current bucket: its entries stored as the complement of their low 64 bits
    /// ([`Entry::low`]: tie and slot), sorted ascending, so that popping order is read from
    /// the end.
    current: Vec<u64>,
    /// Bucket `f % WINDOW` holds the entries of priority `f` (in the same form), for `f`
    /// after `current_f`.
    later: LaterBuckets<u64>,
    /// `f` of the current bucket; every entry has `f` in `current_f .. current_f + WINDOW`.
    current_f: u64,
}

impl ExactBuckets {
    pub fn new() -> Self {
        ExactBuckets {
            current: Vec::new(),
            later: LaterBuckets::new(),
            current_f: 0,
        }
    }

    /// Whether no entry is held.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.current.is_empty() && !self.later.any()
    }

    /// Number of entries held (walks the buckets).
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.current.len() + self.later.len()
    }

    pub fn clear(&mut self) {
        self.current.clear();
        self.later.take_all(|_, _| {});
    }

    /// Moves every entry to the end of `out` (in no particular order), leaving the queue empty.
    pub fn drain_into(&mut self, out: &mut Vec<Entry>) {
        let current_f = self.current_f;
        out.extend(
            self.current
                .drain(..)
                .map(|v| Entry::from_parts(current_f, !v)),
        );
        self.later.take_all(|i, items| {
            let f = current_f + ((i as u64).wrapping_sub(current_f) & MASK);
            out.extend(items.iter().map(|&v| Entry::from_parts(f, !v)));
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
        let v = !e.low();
        if ahead == 0 {
            // Keep the current bucket sorted: usually `e` is the new least (largest `v`).
            let b = &mut self.current;
            b.push(v);
            let mut k = b.len() - 1;
            while k > 0 && b[k - 1] > v {
                b[k] = b[k - 1];
                k -= 1;
            }
            b[k] = v;
        } else {
            self.later.push((f & MASK) as usize, v);
        }
        Ok(())
    }

    /// The slot of the entry the next pop returns if nothing is pushed first (`None` if
    /// that is in a later bucket: the hint is only for the current one).
    #[inline(always)]
    pub fn peek_slot(&self) -> Option<u32> {
        self.current.last().map(|&v| !(v as u32))
    }

    /// Removes the least entry. Entries of a bucket whose slot fails `live` when the bucket
    /// becomes current are dropped unseen (stale entries of closed nodes).
    #[inline(always)]
    pub fn pop(&mut self, live: impl Fn(u32) -> bool) -> Option<Entry> {
        loop {
            if let Some(v) = self.current.pop() {
                return Some(Entry::from_parts(self.current_f, !v));
            }
            if !self.later.any() {
                return None;
            }
            self.advance(&live);
        }
    }

    /// Makes the next non-empty bucket current (the current one is empty).
    #[cold]
    fn advance(&mut self, live: &impl Fn(u32) -> bool) {
        let i = (self.current_f & MASK) as usize;
        self.current_f += self.later.steps_to_next(i);
        let j = (self.current_f & MASK) as usize;
        self.later.take(j, &mut self.current);
        // The low 32 bits of a stored value are the complemented slot.
        retain_live(&mut self.current, 0, |v| live(!(v as u32)));
        self.current.sort_unstable();
    }
}
