//! Bucket queues for monotone searches (A* with a consistent heuristic, Dijkstra): open
//! entries grouped by their priority in a sliding window of [`WINDOW`] buckets, popped in
//! exactly the order of the heap.
//!
//! - [`ExactBuckets`]: one bucket per value of `f` (integer costs); the current bucket is a
//!   sorted vector, so a pop is a vector pop.
//! - [`RangeBuckets`]: a bucket per range of `f` (floats); the current bucket is a small
//!   heap, so a pop walks a heap of one bucket instead of the whole open list.
//!
//! Both refuse an entry whose bucket lies outside the window (below the current bucket, or
//! `WINDOW` or more above it); the open list then moves everything to the heap.

mod exact;
mod later;
mod range;

pub(crate) use exact::ExactBuckets;
pub(crate) use range::RangeBuckets;

/// Words of the occupancy bitmap.
const WORDS: usize = 8;
/// Buckets held at once (a power of two). With integer costs a bucket is one value of `f`,
/// so A* with a consistent heuristic fits while edge costs stay below 256 (the paper's
/// 10 / 14, or 100 / 141): a successor's `f` exceeds its parent's by at most twice the edge
/// cost.
pub(crate) const WINDOW: usize = 64 * WORDS;
const MASK: u64 = WINDOW as u64 - 1;

/// Keeps the values of `v[from..]` that pass `keep`, in order, without a branch per value
/// (about one in five fails on a grid, unpredictably).
#[inline]
fn retain_live<T: Copy>(v: &mut Vec<T>, from: usize, keep: impl Fn(T) -> bool) {
    let mut k = from;
    for i in from..v.len() {
        let x = v[i];
        v[k] = x;
        k += usize::from(keep(x));
    }
    v.truncate(k);
}

/// Which of the [`WINDOW`] buckets after the current one hold entries.
#[derive(Clone, Debug, Default)]
struct Marks([u64; WORDS]);

impl Marks {
    #[inline]
    fn any(&self) -> bool {
        self.0.iter().any(|&w| w != 0)
    }

    #[inline]
    fn set(&mut self, i: usize) {
        self.0[i / 64] |= 1 << (i % 64);
    }

    #[inline]
    fn unset(&mut self, i: usize) {
        self.0[i / 64] &= !(1 << (i % 64));
    }

    /// Takes every mark, calling `each` with its bucket index.
    fn take_each(&mut self, mut each: impl FnMut(usize)) {
        for w in 0..WORDS {
            while self.0[w] != 0 {
                let i = w * 64 + self.0[w].trailing_zeros() as usize;
                self.0[w] &= self.0[w] - 1;
                each(i);
            }
        }
    }

    /// Steps from bucket index `i` (not marked) to the next marked one, cyclically (1 when
    /// none is marked).
    fn steps_to_next(&self, i: usize) -> u64 {
        let (w, b) = (i / 64, i % 64);
        let above = self.0[w] & ((!1u64) << b);
        if above != 0 {
            return u64::from(above.trailing_zeros()) - b as u64;
        }
        (1..=WORDS)
            .map(|k| (w + k) % WORDS)
            .find(|&ww| self.0[ww] != 0)
            .map_or(1, |ww| {
                let j = ww * 64 + self.0[ww].trailing_zeros() as usize;
                ((j + WINDOW - i) % WINDOW) as u64
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::heap::Entry;

    /// The operations both bucket queues share, for the tests below.
    trait Queue {
        fn try_push(&mut self, e: Entry) -> Result<(), Entry>;
        fn pop(&mut self) -> Option<Entry>;
        fn len(&self) -> usize;
        fn is_empty(&self) -> bool;
        fn drain_into(&mut self, out: &mut Vec<Entry>);
    }

    macro_rules! queue {
        ($t:ty) => {
            impl Queue for $t {
                fn try_push(&mut self, e: Entry) -> Result<(), Entry> {
                    <$t>::try_push(self, e)
                }
                fn pop(&mut self) -> Option<Entry> {
                    <$t>::pop(self, |_| true)
                }
                fn len(&self) -> usize {
                    <$t>::len(self)
                }
                fn is_empty(&self) -> bool {
                    <$t>::is_empty(self)
                }
                fn drain_into(&mut self, out: &mut Vec<Entry>) {
                    <$t>::drain_into(self, out)
                }
            }
        };
    }
    queue!(ExactBuckets);
    queue!(RangeBuckets);

    /// Every queue under test with the key bits it ignores (`shift`).
    fn queues() -> Vec<(Box<dyn Queue>, u32)> {
        vec![
            (Box::new(ExactBuckets::new()), 0),
            (Box::new(RangeBuckets::new(0)), 0),
            (Box::new(RangeBuckets::new(3)), 3),
            (Box::new(RangeBuckets::new(40)), 40),
        ]
    }

    #[test]
    fn pops_in_entry_order_while_monotone() {
        for (mut q, shift) in queues() {
            let mut model: Vec<Entry> = Vec::new();
            let mut state = 99u64;
            let mut f_now = 1000u64;
            for step in 0..5000u32 {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                // Ahead of the last pop by up to half the window of buckets (mostly near),
                // also when the queue ran empty (the successors of the only open node: the
                // first one must not move the window's floor).
                let ahead = if state % 5 == 0 {
                    state >> 56
                } else {
                    state >> 60
                };
                let f = f_now + (ahead << shift) + (state >> 30) % (1 << shift);
                let e = Entry::new(f, (state >> 20) as u32 % 50, step);
                q.try_push(e).expect("fits the window");
                model.push(e);
                if state % 3 == 0 {
                    model.sort();
                    let want = model.remove(0);
                    assert_eq!(q.pop(), Some(want), "shift {shift}");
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
    }

    #[test]
    fn refuses_entries_outside_the_window() {
        for (mut q, shift) in queues().into_iter().filter(|(_, s)| *s == 0) {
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
                "below the floor"
            );
            assert!(q.try_push(Entry::new(5200 + WINDOW as u64, 0, 2)).is_err());
            assert_eq!((q.len(), q.is_empty()), (1, false), "shift {shift}");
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

    /// Entries failing `live` when their bucket becomes current never come out; the rest
    /// keep their order (a bucket made only of dead entries is skipped).
    #[test]
    fn dead_entries_are_dropped_when_their_bucket_becomes_current() {
        let live = |slot: u32| slot % 3 != 0;
        let mut exact = ExactBuckets::new();
        let mut range = RangeBuckets::new(2);
        let mut want = Vec::new();
        for slot in 0..300u32 {
            // f 100 holds slots 0, 3, 6, … only: all dead.
            let f = if slot % 3 == 0 && slot < 30 {
                100
            } else {
                101 + u64::from(slot % 40)
            };
            let e = Entry::new(f << 2, slot % 7, slot);
            exact.try_push(Entry::new(f, slot % 7, slot)).unwrap();
            range.try_push(e).unwrap();
            if live(slot) {
                want.push(e);
            }
        }
        want.sort();
        // Keys 4·f for the range queue (2 ignored bits) order the entries as f does.
        let slots = |popped: Vec<Entry>| popped.iter().map(|e| e.slot()).collect::<Vec<_>>();
        let from_exact = slots(core::iter::from_fn(|| exact.pop(live)).collect());
        let from_range = slots(core::iter::from_fn(|| range.pop(live)).collect());
        assert_eq!(from_range, slots(want.clone()));
        assert_eq!(from_exact, slots(want));
    }

    #[test]
    fn steps_wrap_around_the_window() {
        let mut m = Marks::default();
        m.set(5);
        m.set(300);
        assert_eq!(m.steps_to_next(0), 5);
        assert_eq!(m.steps_to_next(5 + 1), 294);
        assert_eq!(m.steps_to_next(400), (WINDOW - 400 + 5) as u64);
        m.unset(5);
        assert_eq!(m.steps_to_next(400), (WINDOW - 400 + 300) as u64);
        let mut seen = Vec::new();
        m.take_each(|i| seen.push(i));
        assert_eq!(seen, vec![300]);
        assert!(!m.any());
    }
}
