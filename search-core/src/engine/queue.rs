//! [`OpenQueue`]: the engine's open list for best-first searches written outside the engine.

use super::heap::Entry;
use super::open::OpenList;
use crate::Cost;
use core::marker::PhantomData;

/// A priority queue of node ids (`u32`) keyed by a cost: the open list the [`Engine`]
/// uses, for searches that keep their own state (a backward search resumed on demand, a
/// sweep over a cost layer).
///
/// It is a bucket queue while every pushed priority stays within a window above the least one
/// (A* with a consistent heuristic, Dijkstra), and moves to a 4-ary heap for good on the
/// first push outside it (so any order of pushes is still served correctly). Ids pop in the
/// order of `(priority, larger tie first, id)`, whichever structure holds them.
///
/// Stale entries (a node pushed again with a lower priority, then closed) are the caller's
/// to skip, as with any lazy-deletion heap; [`OpenQueue::pop_live`] lets the bucket queue
/// drop them in bulk.
///
/// [`Engine`]: crate::Engine
///
/// ```
/// use adfa_search_core::OpenQueue;
/// let mut q = OpenQueue::<f64>::new();
/// q.push(2.5, 0.0, 7);
/// q.push(1.0, 0.0, 3);
/// q.push(2.5, 1.0, 9); // same priority, larger tie: first
/// assert_eq!(q.peek(), Some(3));
/// assert_eq!((q.pop(), q.pop(), q.pop(), q.pop()), (Some(3), Some(9), Some(7), None));
/// ```
#[derive(Clone, Debug)]
pub struct OpenQueue<C> {
    open: OpenList,
    _c: PhantomData<C>,
}

impl<C: Cost> Default for OpenQueue<C> {
    fn default() -> Self {
        Self::new()
    }
}

impl<C: Cost> OpenQueue<C> {
    /// Whether this cost type's keys go to the exact (integer) bucket queue.
    const EXACT: bool = C::BUCKET_SHIFT == 0;

    /// An empty queue (it grows on use and keeps its storage across [`OpenQueue::clear`]).
    pub fn new() -> Self {
        OpenQueue {
            open: OpenList::new(C::BUCKET_SHIFT),
            _c: PhantomData,
        }
    }

    /// Empties the queue (back on buckets; storage kept).
    pub fn clear(&mut self) {
        self.open.clear();
    }

    /// Adds `id` with `priority`; among equal priorities, the larger `tie` pops first.
    #[inline(always)]
    pub fn push(&mut self, priority: C, tie: C, id: u32) {
        self.open
            .push(Entry::new(priority.key(), tie.tie_key(), id), Self::EXACT);
    }

    /// Removes the least entry and returns its id.
    #[inline(always)]
    pub fn pop(&mut self) -> Option<u32> {
        self.pop_live(|_| true)
    }

    /// [`OpenQueue::pop`], allowed to drop unseen the entries whose id fails `live` (the
    /// caller would skip them anyway). `live` must stay false for an id once it is false
    /// until the next [`OpenQueue::clear`] (closed stays closed).
    #[inline(always)]
    pub fn pop_live(&mut self, live: impl Fn(u32) -> bool) -> Option<u32> {
        self.open.pop(live, Self::EXACT).map(Entry::slot)
    }

    /// The id the next pop probably returns, if nothing is pushed first (a prefetch hint;
    /// `None` may also mean "not known cheaply").
    #[inline(always)]
    pub fn peek(&self) -> Option<u32> {
        self.open.peek_slot(Self::EXACT)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Random pushes and pops, monotone and not: the queue pops what a sorted model pops.
    #[test]
    fn pops_in_sorted_order() {
        for monotone in [true, false] {
            let mut q = OpenQueue::<f64>::new();
            let mut model: Vec<(u64, u32, u32)> = Vec::new();
            let mut state = 11u64;
            let mut floor = 100.0f64;
            for id in 0..4000u32 {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let r = (state >> 40) as f64 / (1u64 << 24) as f64;
                let p = if monotone {
                    floor + 3.0 * r
                } else {
                    1000.0 * r
                };
                let tie = ((state >> 20) % 5) as f64;
                q.push(p, tie, id);
                model.push((p.key(), !tie.tie_key(), id));
                if id % 3 == 2 {
                    model.sort();
                    let (k, _, want) = model.remove(0);
                    floor = f64::from_bits(k ^ (1 << 63)).max(floor);
                    assert_eq!(q.pop(), Some(want), "monotone {monotone}, step {id}");
                }
            }
            model.sort();
            for (_, _, want) in model {
                assert_eq!(q.pop(), Some(want));
            }
            assert_eq!(q.pop(), None);
        }
    }
}
