//! Stamped per-node marks: "is this node in the set, and at which position", with O(1)
//! clearing (a new stamp) and no hashing.

/// Marks over dense node indices. A mark is valid only for the current stamp.
#[derive(Clone, Debug, Default)]
pub(crate) struct Marks {
    stamp: Vec<u32>,
    value: Vec<u32>,
    current: u32,
}

impl Marks {
    /// Forgets every mark and makes room for indices below `bound`.
    pub(crate) fn clear(&mut self, bound: usize) {
        if self.stamp.len() < bound {
            self.stamp.resize(bound, 0);
            self.value.resize(bound, 0);
        }
        if self.current == u32::MAX {
            self.stamp.fill(0);
            self.current = 0;
        }
        self.current += 1;
    }

    /// Marks `index` with `value`.
    #[inline]
    pub(crate) fn set(&mut self, index: usize, value: u32) {
        self.stamp[index] = self.current;
        self.value[index] = value;
    }

    /// The value marked at `index`, if any.
    #[inline]
    pub(crate) fn get(&self, index: usize) -> Option<u32> {
        (self.stamp.get(index) == Some(&self.current)).then(|| self.value[index])
    }
}
