//! [`LaterBuckets`]: the buckets after the current one, as block lists in one shared arena.

use super::{Marks, WINDOW};

/// Entries per block.
const BLOCK: usize = 32;
/// No block.
const NONE: u32 = u32::MAX;

#[derive(Clone, Debug)]
struct Block<T> {
    items: [T; BLOCK],
    len: u32,
    next: u32,
}

/// [`WINDOW`] append-only buckets, each a linked list of fixed-size blocks taken from one
/// arena and given back when the bucket is emptied.
///
/// Memory follows the entries held (plus at most one partly filled block per bucket), not
/// the largest size each of the `WINDOW` buckets ever reached, as one vector per bucket
/// would (Dijkstra on a large open grid visits every bucket index with a frontier-sized
/// bucket). The arena only grows to the peak, so warm queries allocate nothing.
#[derive(Clone, Debug)]
pub(super) struct LaterBuckets<T> {
    blocks: Vec<Block<T>>,
    /// First block of the free list.
    free: u32,
    head: Box<[u32; WINDOW]>,
    tail: Box<[u32; WINDOW]>,
    /// The non-empty buckets.
    marks: Marks,
}

impl<T: Copy + Default> LaterBuckets<T> {
    pub fn new() -> Self {
        LaterBuckets {
            blocks: Vec::new(),
            free: NONE,
            head: Box::new([NONE; WINDOW]),
            tail: Box::new([NONE; WINDOW]),
            marks: Marks::default(),
        }
    }

    /// Whether some bucket holds an entry.
    #[inline]
    pub fn any(&self) -> bool {
        self.marks.any()
    }

    /// Steps from bucket `i` (empty) to the next non-empty one, cyclically.
    pub fn steps_to_next(&self, i: usize) -> u64 {
        self.marks.steps_to_next(i)
    }

    /// Number of entries held (walks the blocks).
    #[cfg(test)]
    pub fn len(&self) -> usize {
        (0..WINDOW)
            .map(|i| {
                let (mut b, mut n) = (self.head[i], 0);
                while b != NONE {
                    n += self.blocks[b as usize].len as usize;
                    b = self.blocks[b as usize].next;
                }
                n
            })
            .sum()
    }

    /// Appends `v` to bucket `i` (`i < WINDOW`).
    #[inline(always)]
    pub fn push(&mut self, i: usize, v: T) {
        let mut t = self.tail[i];
        if t == NONE || self.blocks[t as usize].len == BLOCK as u32 {
            t = self.new_tail(i);
        }
        let block = &mut self.blocks[t as usize];
        block.items[block.len as usize] = v;
        block.len += 1;
    }

    /// Links a fresh block to the end of bucket `i` and returns it.
    #[cold]
    fn new_tail(&mut self, i: usize) -> u32 {
        let b = if self.free != NONE {
            let b = self.free;
            self.free = self.blocks[b as usize].next;
            b
        } else {
            self.blocks.push(Block {
                items: [T::default(); BLOCK],
                len: 0,
                next: NONE,
            });
            (self.blocks.len() - 1) as u32
        };
        let block = &mut self.blocks[b as usize];
        block.len = 0;
        block.next = NONE;
        match self.tail[i] {
            NONE => {
                self.head[i] = b;
                self.marks.set(i);
            }
            t => self.blocks[t as usize].next = b,
        }
        self.tail[i] = b;
        b
    }

    /// Moves the entries of bucket `i` to the end of `out` and empties it.
    pub fn take(&mut self, i: usize, out: &mut Vec<T>) {
        self.release(i, |items| out.extend_from_slice(items));
        self.marks.unset(i);
    }

    /// Hands every entry to `out` with its bucket index, and empties all buckets.
    pub fn take_all(&mut self, mut out: impl FnMut(usize, &[T])) {
        let mut marks = core::mem::take(&mut self.marks);
        marks.take_each(|i| self.release(i, |items| out(i, items)));
    }

    /// Shows bucket `i`'s entries to `each`, block by block, and returns its blocks to the
    /// free list (the mark is the caller's).
    fn release(&mut self, i: usize, mut each: impl FnMut(&[T])) {
        let mut b = self.head[i];
        while b != NONE {
            let block = &self.blocks[b as usize];
            each(&block.items[..block.len as usize]);
            let next = block.next;
            self.blocks[b as usize].next = self.free;
            self.free = b;
            b = next;
        }
        self.head[i] = NONE;
        self.tail[i] = NONE;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Buckets filled and emptied in turn (as the window slides) reuse the same blocks: the
    /// arena stays at the peak held at once, however many bucket indices were used.
    #[test]
    fn blocks_are_recycled_across_buckets() {
        let mut later = LaterBuckets::<u64>::new();
        let mut out = Vec::new();
        let per_bucket = 1000;
        for round in 0..3 * WINDOW {
            let (now, next) = (round % WINDOW, (round + 1) % WINDOW);
            for v in 0..per_bucket {
                later.push(next, v);
            }
            out.clear();
            later.take(now, &mut out);
            let expected = if round == 0 { 0 } else { per_bucket as usize };
            assert_eq!(out.len(), expected);
            assert!(
                out.iter().copied().eq(0..expected as u64),
                "append order kept"
            );
        }
        let per_bucket_blocks = (per_bucket as usize).div_ceil(BLOCK);
        assert!(
            later.blocks.len() <= 2 * per_bucket_blocks,
            "{} blocks for two buckets of {per_bucket_blocks}",
            later.blocks.len()
        );
        assert_eq!(later.len(), per_bucket as usize);
        let mut seen = 0;
        later.take_all(|i, items| {
            assert_eq!(i, (3 * WINDOW) % WINDOW);
            seen += items.len();
        });
        assert_eq!(seen, per_bucket as usize);
        assert!(!later.any());
    }
}
