//! Crate-internal: carrying the open list of one ARA* iteration over to the next.
//!
//! Between iterations the open list is rebuilt in place: stale heap entries are dropped, the
//! inconsistent nodes (closed nodes that got a cheaper `g`) and the goal are appended, every
//! entry is re-keyed with the new ε and the vector is heapified in O(n). The heap's own
//! allocation is reused, so nothing is allocated once warm.

use crate::engine::Entry;
use crate::{Cost, DenseSpace, Engine, Heuristic};
use std::collections::BinaryHeap;

/// The entries of OPEN ∪ INCONS ∪ {goal}, taken out of the engine between iterations.
pub(crate) struct Gathered<K> {
    entries: Vec<Entry<K>>,
}

impl<N: Copy + core::fmt::Debug, C: Cost> Engine<N, C> {
    /// Takes the live open entries, the inconsistent slots and `extra` (the goal) out of the
    /// engine, and returns them with the least unweighted `g + h` among them (`None` when
    /// there are none): a lower bound on the optimal cost when `h` is admissible.
    pub(crate) fn gather_open<S, H>(
        &mut self,
        space: &S,
        heuristic: &H,
        extra: Option<u32>,
    ) -> (Gathered<C::Key>, Option<C>)
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
    {
        let cur = self.current;
        let slots = &self.slots;
        let mut entries = core::mem::take(&mut self.heap).into_vec();
        entries.retain(|e| {
            let s = &slots[e.slot as usize];
            s.stamp == cur && s.g.key() == e.g
        });
        let placeholder = |slot: u32| Entry {
            f: slots[slot as usize].g.key(),
            g: slots[slot as usize].g.key(),
            slot,
        };
        entries.extend(self.inconsistent.drain(..).map(placeholder));
        entries.extend(extra.map(placeholder));
        let mut lb: Option<C> = None;
        for e in &entries {
            let s = &slots[e.slot as usize];
            let v =
                s.g.add_saturating(heuristic.estimate(space.node(e.slot as usize)));
            if lb.is_none_or(|b| v < b) {
                lb = Some(v);
            }
        }
        (Gathered { entries }, lb)
    }

    /// Starts the next iteration with the gathered nodes open, keyed `g + eps·h`
    /// (duplicates dropped).
    ///
    /// Nodes whose key exceeds the goal's at both ε = 1 and ε = `eps` exceed it at every ε in
    /// between, so they can never be expanded before the goal in this or a later iteration
    /// (the goal stays open, and its key only falls): they are left out (not open, `g` kept;
    /// a cheaper path reopens them as usual). With `h = 0` on the goal this is `g + h > g(goal)`.
    pub(crate) fn reopen_gathered<S, H>(
        &mut self,
        space: &S,
        heuristic: &H,
        gathered: Gathered<C::Key>,
        eps: f64,
        goal_slot: u32,
    ) where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
    {
        let goal_g = self.slots[goal_slot as usize].g;
        let goal_h = heuristic.estimate(space.node(goal_slot as usize));
        let goal_one = goal_g.add_saturating(goal_h);
        let goal_eps = goal_g.add_saturating(goal_h.weighted(eps));
        self.begin_iteration();
        let cur = self.current;
        let slots = &mut self.slots;
        let mut entries = gathered.entries;
        entries.retain_mut(|e| {
            let s = &mut slots[e.slot as usize];
            if s.stamp == cur {
                return false; // already reinserted (a node improved twice while closed)
            }
            let h = heuristic.estimate(space.node(e.slot as usize));
            let f = s.g.add_saturating(h.weighted(eps));
            if e.slot != goal_slot && f > goal_eps && s.g.add_saturating(h) > goal_one {
                return false;
            }
            s.stamp = cur;
            e.f = f.key();
            e.g = s.g.key();
            true
        });
        self.heap = BinaryHeap::from(entries);
    }

    /// Gives the gathered buffer back to the heap, empty (the search is over).
    pub(crate) fn drop_gathered(&mut self, gathered: Gathered<C::Key>) {
        let mut entries = gathered.entries;
        entries.clear();
        self.heap = BinaryHeap::from(entries);
    }
}
