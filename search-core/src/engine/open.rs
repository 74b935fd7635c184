//! The engine's open list: a bucket queue while the search is monotone, the general heap
//! otherwise. Both pop in exactly the same order.

use super::buckets::{ExactBuckets, RangeBuckets};
use super::heap::{Entry, HeapQueue};

/// Open entries, popped least first in [`Entry`] order.
///
/// Every query starts on a bucket queue ([`ExactBuckets`] for integer costs, whose pop is a
/// vector pop; [`RangeBuckets`] for floats, whose pop walks the heap of one bucket). The
/// first entry outside the bucket window (weighted A*, an inconsistent heuristic, costs too
/// large for the window, float priorities too close to zero) moves everything to the
/// [`HeapQueue`] for the rest of the query. The order never depends on which one holds the
/// entries.
///
/// Both bucket queues are kept and each call says which one the cost type uses (`exact`:
/// [`Cost::BUCKET_SHIFT`](crate::Cost::BUCKET_SHIFT) is 0), a constant in the engine, so
/// the choice costs nothing at run time; the other one stays empty.
#[derive(Clone, Debug)]
pub(crate) struct OpenList {
    exact: ExactBuckets,
    range: RangeBuckets,
    heap: HeapQueue,
    bucketed: bool,
    /// Whether a query may start on buckets (tests turn it off to compare with the heap).
    buckets_allowed: bool,
}

impl OpenList {
    /// An empty list whose float bucket queue groups keys by their bits above `shift`
    /// ([`Cost::BUCKET_SHIFT`](crate::Cost::BUCKET_SHIFT)).
    pub fn new(shift: u32) -> Self {
        OpenList {
            exact: ExactBuckets::new(),
            range: RangeBuckets::new(shift),
            heap: HeapQueue::new(),
            bucketed: true,
            buckets_allowed: true,
        }
    }

    /// Runs every later query on the heap only.
    #[cfg(test)]
    pub fn disallow_buckets(&mut self) {
        self.buckets_allowed = false;
        self.clear();
    }

    /// Whether the entries are on the bucket queue now.
    #[cfg(test)]
    pub fn is_bucketed(&self) -> bool {
        self.bucketed
    }

    /// Empties the list; the next query starts on buckets again.
    pub fn clear(&mut self) {
        self.exact.clear();
        self.range.clear();
        self.heap.clear();
        self.bucketed = self.buckets_allowed;
    }

    /// Takes the entries out (in no particular order), leaving the list empty and on the heap
    /// (the anytime drivers re-key them with a weight).
    pub fn take_entries(&mut self) -> Vec<Entry> {
        self.move_to_heap();
        self.heap.take_entries()
    }

    /// Replaces the contents with `entries`, on the heap.
    pub fn set_entries(&mut self, entries: Vec<Entry>) {
        self.move_to_heap();
        self.heap.clear();
        self.heap.set_entries(entries);
    }

    /// Adds an entry.
    #[inline(always)]
    pub fn push(&mut self, e: Entry, exact: bool) {
        if self.bucketed {
            let pushed = if exact {
                self.exact.try_push(e)
            } else {
                self.range.try_push(e)
            };
            match pushed {
                Ok(()) => return,
                Err(_) => self.move_to_heap(),
            }
        }
        self.heap.push(e);
    }

    /// Removes the least entry. The bucket queues may drop entries whose slot fails `live`
    /// unseen (the caller would skip them as stale), the heap never does: `live` must stay
    /// false for a slot once it is false.
    #[inline(always)]
    pub fn pop(&mut self, live: impl Fn(u32) -> bool, exact: bool) -> Option<Entry> {
        if !self.bucketed {
            self.heap.pop()
        } else if exact {
            self.exact.pop(live)
        } else {
            self.range.pop(live)
        }
    }

    /// The slot the next pop probably returns (a prefetch hint).
    #[inline(always)]
    pub fn peek_slot(&self, exact: bool) -> Option<u32> {
        if !self.bucketed {
            self.heap.peek_slot()
        } else if exact {
            self.exact.peek_slot()
        } else {
            self.range.peek_slot()
        }
    }

    /// Moves every bucketed entry to the heap, for the rest of the query.
    #[cold]
    fn move_to_heap(&mut self) {
        if self.bucketed {
            self.bucketed = false;
            let (exact, range) = (&mut self.exact, &mut self.range);
            self.heap.extend_with(|v| {
                exact.drain_into(v);
                range.drain_into(v);
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Non-monotone pushes (below the least f, far above it) switch to the heap mid-way; the
    /// order stays the sorted order.
    #[test]
    fn order_survives_the_switch_to_the_heap() {
        for (far, shift) in [(false, 0), (true, 0), (false, 2), (true, 2)] {
            let mut open = OpenList::new(shift);
            let mut model: Vec<Entry> = Vec::new();
            let mut state = 7u64;
            for step in 0..3000u32 {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let base = model.iter().min().map_or(500, |e| e.f());
                let f = match (step, far) {
                    (1500, false) => base - 8,
                    (1500, true) => base + 10_000,
                    _ => base + (state >> 60),
                };
                let e = Entry::new(f, (state >> 17) as u32 % 9, step);
                open.push(e, shift == 0);
                model.push(e);
                if step % 2 == 1 {
                    model.sort();
                    assert_eq!(
                        open.pop(|_| true, shift == 0),
                        Some(model.remove(0)),
                        "step {step}"
                    );
                }
            }
            assert!(!open.bucketed, "the odd push moved the list to the heap");
            model.sort();
            for want in model {
                assert_eq!(open.pop(|_| true, shift == 0), Some(want));
            }
            assert_eq!(open.pop(|_| true, shift == 0), None);
        }
    }
}
