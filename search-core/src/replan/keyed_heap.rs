//! An indexed binary min-heap over dense node indices: push, decrease/increase key and
//! remove in O(log n), membership in O(1). No hashing.

const ABSENT: u32 = u32::MAX;

/// Min-heap of `(key, index)` with at most one entry per index.
#[derive(Clone, Debug)]
pub(crate) struct KeyedHeap<K> {
    heap: Vec<(K, u32)>,
    pos: Vec<u32>,
}

impl<K> Default for KeyedHeap<K> {
    fn default() -> Self {
        KeyedHeap {
            heap: Vec::new(),
            pos: Vec::new(),
        }
    }
}

impl<K: Ord + Copy> KeyedHeap<K> {
    /// Empties the heap and sizes it for indices below `bound`.
    pub(crate) fn reset(&mut self, bound: usize) {
        self.heap.clear();
        self.pos.clear();
        self.pos.resize(bound, ABSENT);
    }

    /// Number of entries.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.heap.len()
    }

    /// Whether `index` is in the heap.
    #[inline]
    pub(crate) fn contains(&self, index: u32) -> bool {
        self.pos[index as usize] != ABSENT
    }

    /// The minimum entry.
    #[inline]
    pub(crate) fn top(&self) -> Option<(K, u32)> {
        self.heap.first().copied()
    }

    /// Inserts `index` with `key`, or changes its key when present.
    pub(crate) fn upsert(&mut self, index: u32, key: K) {
        let p = self.pos[index as usize];
        if p == ABSENT {
            let at = self.heap.len();
            self.heap.push((key, index));
            self.pos[index as usize] = at as u32;
            self.sift_up(at);
        } else {
            let p = p as usize;
            let old = self.heap[p].0;
            self.heap[p].0 = key;
            if key < old {
                self.sift_up(p);
            } else {
                self.sift_down(p);
            }
        }
    }

    /// Removes `index` when present.
    pub(crate) fn remove(&mut self, index: u32) {
        let p = self.pos[index as usize];
        if p == ABSENT {
            return;
        }
        let p = p as usize;
        self.pos[index as usize] = ABSENT;
        let last = self.heap.pop().expect("an entry is present");
        if p < self.heap.len() {
            let old = self.heap[p].0;
            self.heap[p] = last;
            self.pos[last.1 as usize] = p as u32;
            if last.0 < old {
                self.sift_up(p);
            } else {
                self.sift_down(p);
            }
        }
    }

    /// Gives every entry the key `f(index)` and restores the heap order, in O(n).
    pub(crate) fn rekey(&mut self, mut f: impl FnMut(u32) -> K) {
        for e in &mut self.heap {
            e.0 = f(e.1);
        }
        for i in (0..self.heap.len() / 2).rev() {
            self.sift_down(i);
        }
    }

    fn sift_up(&mut self, mut i: usize) {
        while i > 0 {
            let parent = (i - 1) / 2;
            if self.heap[i].0 < self.heap[parent].0 {
                self.swap(i, parent);
                i = parent;
            } else {
                break;
            }
        }
    }

    fn sift_down(&mut self, mut i: usize) {
        let n = self.heap.len();
        loop {
            let (l, r) = (2 * i + 1, 2 * i + 2);
            let mut m = i;
            if l < n && self.heap[l].0 < self.heap[m].0 {
                m = l;
            }
            if r < n && self.heap[r].0 < self.heap[m].0 {
                m = r;
            }
            if m == i {
                break;
            }
            self.swap(i, m);
            i = m;
        }
    }

    #[inline]
    fn swap(&mut self, a: usize, b: usize) {
        self.heap.swap(a, b);
        self.pos[self.heap[a].1 as usize] = a as u32;
        self.pos[self.heap[b].1 as usize] = b as u32;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn behaves_like_a_sorted_map() {
        // Deterministic pseudo-random operations checked against a brute-force model.
        let mut heap = KeyedHeap::default();
        heap.reset(64);
        let mut model: Vec<Option<u64>> = vec![None; 64];
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..5000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let i = (x % 64) as u32;
            let key = (x >> 8) % 1000;
            match (x >> 40) % 3 {
                0 | 1 => {
                    heap.upsert(i, key);
                    model[i as usize] = Some(key);
                }
                _ => {
                    heap.remove(i);
                    model[i as usize] = None;
                }
            }
            let min = model.iter().filter_map(|k| *k).min();
            assert_eq!(heap.top().map(|(k, _)| k), min);
            if let Some((k, j)) = heap.top() {
                assert_eq!(model[j as usize], Some(k));
            }
            assert_eq!(heap.len(), model.iter().filter(|k| k.is_some()).count());
            for (j, k) in model.iter().enumerate() {
                assert_eq!(heap.contains(j as u32), k.is_some());
            }
        }
    }
}
