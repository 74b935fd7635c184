//! [`AdjStore`]: all adjacency lists of a roadmap in one contiguous array.
//!
//! Each node owns a run `entries[start..start + len]` with room for `cap` entries. A list that
//! outgrows its room moves to the end of the array (leaving a hole); [`AdjStore::compact`]
//! re-packs every list in node order. After a builder compacts, the lists of nodes with nearby
//! ids are nearby in memory, so a search reads few cache lines per expansion (one separate
//! allocation per node would scatter them).

use core::ops::{Index, IndexMut};

#[derive(Clone, Debug, Default)]
pub(crate) struct AdjStore<T> {
    entries: Vec<T>,
    start: Vec<u32>,
    len: Vec<u32>,
    cap: Vec<u32>,
}

impl<T: Copy + Default> AdjStore<T> {
    /// Adds a node with an empty list.
    pub(crate) fn add_node(&mut self) {
        self.start.push(self.entries.len() as u32);
        self.len.push(0);
        self.cap.push(0);
    }

    /// The list of node `n`, or `None` for an unknown node.
    #[inline]
    pub(crate) fn get(&self, n: usize) -> Option<&[T]> {
        let s = *self.start.get(n)? as usize;
        Some(&self.entries[s..s + self.len[n] as usize])
    }

    /// Appends `item` to the list of node `n` (which must exist).
    pub(crate) fn push(&mut self, n: usize, item: T) {
        let (s, l, c) = (self.start[n] as usize, self.len[n], self.cap[n]);
        if l == c {
            // Move the list to the end with double the room.
            let new_cap = (c * 2).max(4);
            let new_start = self.entries.len();
            self.entries.extend_from_within(s..s + l as usize);
            self.entries
                .resize(new_start + new_cap as usize, T::default());
            self.start[n] = new_start as u32;
            self.cap[n] = new_cap;
        }
        let s = self.start[n] as usize;
        self.entries[s + l as usize] = item;
        self.len[n] = l + 1;
    }

    /// Re-packs every list in node order, without spare room.
    pub(crate) fn compact(&mut self) {
        let total: usize = self.len.iter().map(|&l| l as usize).sum();
        let mut packed = Vec::with_capacity(total);
        for n in 0..self.start.len() {
            let s = self.start[n] as usize;
            let l = self.len[n];
            self.start[n] = packed.len() as u32;
            self.cap[n] = l;
            packed.extend_from_slice(&self.entries[s..s + l as usize]);
        }
        self.entries = packed;
    }
}

impl<T> Index<usize> for AdjStore<T> {
    type Output = [T];
    #[inline]
    fn index(&self, n: usize) -> &[T] {
        let s = self.start[n] as usize;
        &self.entries[s..s + self.len[n] as usize]
    }
}

impl<T> IndexMut<usize> for AdjStore<T> {
    #[inline]
    fn index_mut(&mut self, n: usize) -> &mut [T] {
        let s = self.start[n] as usize;
        &mut self.entries[s..s + self.len[n] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_survive_growth_and_compaction() {
        let mut a = AdjStore::<u32>::default();
        for _ in 0..3 {
            a.add_node();
        }
        for i in 0..20 {
            a.push(i % 3, i as u32);
        }
        let want: Vec<Vec<u32>> = (0..3)
            .map(|n| (0..20).filter(|i| i % 3 == n).map(|i| i as u32).collect())
            .collect();
        for (n, w) in want.iter().enumerate() {
            assert_eq!(&a[n], w.as_slice());
        }
        a.compact();
        for (n, w) in want.iter().enumerate() {
            assert_eq!(a.get(n).unwrap(), w.as_slice());
        }
        assert_eq!(a.entries.len(), 20);
        a.push(1, 99);
        assert_eq!(a[1].last(), Some(&99));
        assert!(a.get(3).is_none());
    }
}
