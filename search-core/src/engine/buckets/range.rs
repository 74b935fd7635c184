//! [`RangeBuckets`]: a bucket per range of priorities (float keys), the current one a heap.

use super::{MASK, WINDOW, later::LaterBuckets, retain_live};
use crate::engine::heap::{Entry, HeapQueue};

/// Open entries grouped into buckets by `f.key() >> shift`, for as long as every entry
/// pushed falls in `current .. current + WINDOW` (the caller falls back to the heap
/// otherwise).
///
/// The current bucket (the least) lives in a small [`HeapQueue`]; later buckets are block
/// lists (`LaterBuckets`), appended to, and heapified in O(n) when they become current
/// (after dropping the entries of closed nodes). Every entry of a bucket is below every entry
/// of a later one, so the pop order is exactly the entry order. A pop walks a heap of one
/// bucket instead of the whole open list.
#[derive(Clone, Debug)]
pub(crate) struct RangeBuckets {
    current_heap: HeapQueue,
    /// Bucket `b % WINDOW` holds the entries of bucket number `b`, for `b` after `current`.
    later: LaterBuckets<Entry>,
    /// Number of the current bucket; every entry's bucket is in `current .. current + WINDOW`.
    current: u64,
    shift: u32,
}

impl RangeBuckets {
    /// An empty queue grouping keys by their bits above `shift`.
    pub fn new(shift: u32) -> Self {
        RangeBuckets {
            current_heap: HeapQueue::new(),
            later: LaterBuckets::new(),
            current: 0,
            shift,
        }
    }

    /// Whether no entry is held.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.current_heap.is_empty() && !self.later.any()
    }

    /// Number of entries held (walks the buckets).
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.current_heap.len() + self.later.len()
    }

    pub fn clear(&mut self) {
        self.current_heap.clear();
        self.later.take_all(|_, _| {});
    }

    /// Moves every entry to the end of `out` (in no particular order), leaving the queue empty.
    pub fn drain_into(&mut self, out: &mut Vec<Entry>) {
        self.current_heap.drain_into(out);
        self.later.take_all(|_, items| out.extend_from_slice(items));
    }

    /// Adds `e` if its bucket fits the window; gives it back otherwise (nothing changed).
    #[inline(always)]
    pub fn try_push(&mut self, e: Entry) -> Result<(), Entry> {
        let bucket = e.f() >> self.shift;
        let mut ahead = bucket.wrapping_sub(self.current);
        if ahead >= WINDOW as u64 {
            if !self.is_empty() {
                return Err(e);
            }
            // Empty: any bucket opens a new window. (An empty queue keeps the bucket of the
            // last pop, the floor for the successors of the node just popped.)
            self.current = bucket;
            ahead = 0;
        }
        if ahead == 0 {
            self.current_heap.push(e);
        } else {
            let i = (bucket & MASK) as usize;
            self.later.push(i, e);
        }
        Ok(())
    }

    /// The slot of the entry the next pop returns if nothing is pushed first (`None` if
    /// that is in a later bucket: the hint is only for the current one).
    #[inline(always)]
    pub fn peek_slot(&self) -> Option<u32> {
        self.current_heap.peek_slot()
    }

    /// Removes the least entry. Entries of a bucket whose slot fails `live` when the bucket
    /// becomes current are dropped unseen (stale entries of closed nodes).
    #[inline(always)]
    pub fn pop(&mut self, live: impl Fn(u32) -> bool) -> Option<Entry> {
        loop {
            if let Some(e) = self.current_heap.pop_inline() {
                return Some(e);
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
        let i = (self.current & MASK) as usize;
        self.current += self.later.steps_to_next(i);
        let j = (self.current & MASK) as usize;
        let later = &mut self.later;
        self.current_heap.extend_with(|v| {
            let from = v.len();
            later.take(j, v);
            retain_live(v, from, |e| live(e.slot()));
        });
    }
}
