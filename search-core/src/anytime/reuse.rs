//! Crate-internal: carrying the open list of one ARA* iteration over to the next.
//!
//! Between iterations the open list is rebuilt in place: stale heap entries are dropped, the
//! inconsistent nodes (closed nodes that got a cheaper `g`) and the goal are appended, every
//! entry is re-keyed with the new ε and the vector is heapified in O(n). The heap's own
//! allocation is reused, so nothing is allocated once warm.

use crate::engine::Entry;
use crate::{Cost, DenseSpace, Engine, Heuristic};

/// The entries of OPEN ∪ INCONS ∪ {goal}, taken out of the engine between iterations.
pub(crate) struct Gathered {
    entries: Vec<Entry>,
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
    ) -> (Gathered, Option<C>)
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
    {
        let cur = self.current;
        let slots = &self.slots;
        let mut entries = self.open.take_entries();
        // Live entries are those of open nodes (duplicates of one node are dropped when the
        // next iteration reinserts it).
        entries.retain(|e| slots[e.slot() as usize].stamp == cur);
        let placeholder = |slot: u32| {
            let g = slots[slot as usize].g;
            Entry::new(g.key(), g.tie_key(), slot)
        };
        entries.extend(self.inconsistent.drain(..).map(placeholder));
        entries.extend(extra.map(placeholder));
        let mut lb: Option<C> = None;
        for e in &entries {
            let s = &slots[e.slot() as usize];
            let v =
                s.g.add_saturating(heuristic.estimate(space.node(e.slot() as usize)));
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
        gathered: Gathered,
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
            let s = &mut slots[e.slot() as usize];
            if s.stamp == cur {
                return false; // already reinserted (a node improved twice while closed)
            }
            let h = heuristic.estimate(space.node(e.slot() as usize));
            let f = s.g.add_saturating(h.weighted(eps));
            if e.slot() != goal_slot && f > goal_eps && s.g.add_saturating(h) > goal_one {
                return false;
            }
            s.stamp = cur;
            *e = Entry::new(f.key(), s.g.tie_key(), e.slot());
            true
        });
        self.open.set_entries(entries);
    }

    /// Gives the gathered buffer back to the heap, empty (the search is over).
    pub(crate) fn drop_gathered(&mut self, gathered: Gathered) {
        let mut entries = gathered.entries;
        entries.clear();
        self.open.set_entries(entries);
    }
}

#[cfg(test)]
mod tests {
    use crate::{AnytimeSearch, AraStar, DenseSpace, SearchQuery, SearchSpace, Target};

    /// A 16×16 8-connected grid with a wall, costs 10/14 (no corner rule needed here).
    struct Grid;
    const W: i32 = 16;
    fn blocked(x: i32, y: i32) -> bool {
        x == 8 && y < 13
    }
    impl SearchSpace for Grid {
        type Node = (i32, i32);
        type Cost = u32;
        fn successors(&self, (x, y): (i32, i32), out: &mut Vec<((i32, i32), u32)>) {
            for dx in -1..=1 {
                for dy in -1..=1 {
                    let (nx, ny) = (x + dx, y + dy);
                    if (dx, dy) != (0, 0)
                        && (0..W).contains(&nx)
                        && (0..W).contains(&ny)
                        && !blocked(nx, ny)
                    {
                        out.push(((nx, ny), if dx != 0 && dy != 0 { 14 } else { 10 }));
                    }
                }
            }
        }
    }
    impl DenseSpace for Grid {
        fn node_bound(&self) -> usize {
            (W * W) as usize
        }
        fn index(&self, (x, y): (i32, i32)) -> usize {
            (y * W + x) as usize
        }
        fn node(&self, i: usize) -> (i32, i32) {
            (i as i32 % W, i as i32 / W)
        }
    }

    #[test]
    fn stamp_wraparound_between_iterations_keeps_results() {
        let goal = (15, 0);
        let h = |(x, y): (i32, i32)| {
            let (dx, dy) = ((goal.0 - x).unsigned_abs(), (goal.1 - y).unsigned_abs());
            10 * dx.max(dy) + 4 * dx.min(dy)
        };
        let mut fresh = AraStar::default();
        let want = fresh
            .run(&Grid, SearchQuery::new((0, 0), &Target(goal), &h))
            .unwrap();
        assert!(
            want.improvements.len() >= 2,
            "several iterations, so the wrap falls between them"
        );
        for offset in [1034, 1032, 1030, 1028, 1026, 1024, 1020] {
            // Every begin_query / begin_iteration adds 2: land the wrap on every step.
            // (Stamps only grow: jump forward from a used engine, never back.)
            let mut warm = AraStar::default();
            warm.run(&Grid, SearchQuery::new((3, 5), &Target(goal), &h))
                .unwrap();
            warm.engine.current = u32::MAX - offset;
            warm.engine.query_base = warm.engine.current;
            for _ in 0..3 {
                let got = warm
                    .run(&Grid, SearchQuery::new((0, 0), &Target(goal), &h))
                    .unwrap();
                assert_eq!(got.path, want.path, "offset {offset}");
                assert_eq!(got.stats.expanded, want.stats.expanded, "offset {offset}");
                assert_eq!(
                    got.improvements,
                    want.improvements
                        .iter()
                        .zip(&got.improvements)
                        .map(|(w, g)| crate::Improvement {
                            seconds: g.seconds,
                            ..*w
                        })
                        .collect::<Vec<_>>()
                );
            }
        }
    }
}
