//! The backward incremental core of [`DStarLite`](super::DStarLite) and
//! [`AdStar`](super::AdStar): `g`/`rhs` values over dense indices, the keyed OPEN heap with
//! the `km` modifier, the repair loop (D* Lite's `ComputeShortestPath`, AD*'s
//! `ComputeOrImprovePath`), the repair of changed nodes, path extraction and the kept prefix
//! of a call that ran out of budget. What differs between the two (the key, AD*'s CLOSED and
//! INCONS lists) comes in through [`Rules`].

use super::keyed_heap::KeyedHeap;
use super::marks::Marks;
use super::{ReplanAction, ReplanError, ReplanOutcome};
use crate::{
    Budget, BudgetLimit, Cost, DenseSpace, Heuristic, Predecessors, SearchError, SearchSpace,
    SearchStats, SearchStatus,
};

/// The heap order of a key.
pub(super) type Key = (u64, u64);

/// The heap order of a key given as costs.
#[inline]
pub(super) fn ordered<C: Cost>(k: (C, C)) -> Key {
    (k.0.key(), k.1.key())
}

/// The stop test of the repair loop: whether the top key `a` may still be below the start's
/// key `b`. Float sums that are equal in exact arithmetic can differ in the last bit, so
/// first components within a relative 1e-9 count as tied, and ties keep the loop going (in
/// exact arithmetic every tied node but the start has a smaller second component, so the
/// exact rule processes them too). Continuing a little longer is always safe; stopping
/// early is not.
#[inline]
fn key_below<C: Cost>(a: (C, C), b: (C, C)) -> bool {
    if b.0 >= C::max_value() {
        return a.0 < b.0;
    }
    let (a1, b1) = (a.0.to_f64(), b.0.to_f64());
    a1 <= b1 + 1e-9 * b1.abs().max(1.0)
}

#[inline]
pub(super) fn min_c<C: Cost>(a: C, b: C) -> C {
    if b < a { b } else { a }
}

fn index_error(index: usize, bound: usize) -> ReplanError {
    SearchError::IndexOutOfBounds { index, bound }.into()
}

#[inline]
fn check_edge<N: core::fmt::Debug, C: Cost>(from: N, to: N, c: C) -> Result<(), ReplanError> {
    if c.is_valid_edge() {
        Ok(())
    } else {
        Err(edge_error(from, to, c))
    }
}

#[cold]
#[inline(never)]
fn edge_error<N: core::fmt::Debug, C: Cost>(from: N, to: N, c: C) -> ReplanError {
    SearchError::InvalidEdgeCost {
        from: format!("{from:?}"),
        to: format!("{to:?}"),
        cost: format!("{c}"),
    }
    .into()
}

/// Drops the travelled part of `path` up to `robot` and returns the length of its
/// still-valid prefix on `space` (0 when the robot is not on it).
pub(super) fn valid_prefix<S: SearchSpace>(
    path: &mut Vec<S::Node>,
    space: &S,
    robot: S::Node,
) -> usize {
    let Some(r) = path.iter().position(|&n| n == robot) else {
        return 0;
    };
    path.drain(..r);
    (1..path.len())
        .find(|&i| !space.is_valid_node(path[i]) || space.edge_cost(path[i - 1], path[i]).is_none())
        .unwrap_or(path.len())
}

/// What a backward incremental search adds to the shared core.
pub(super) trait Rules<C: Cost> {
    /// Whether an under-consistent expansion takes the node out of OPEN before re-deriving
    /// its predecessors (AD*), rather than re-keying it in place at the end (D* Lite). Only
    /// the heap's order among tied keys and the `generated` count depend on it.
    const REMOVE_RAISED: bool;

    /// The key of a node with these `g`, `rhs`, heuristic and `km` values.
    fn key(&self, g: C, rhs: C, h: C, km: C) -> (C, C);

    /// Whether the start's own values still call for work although the top key is not
    /// below the start's (D* Lite: `rhs > g`; AD*: `rhs ≠ g`).
    fn start_unsettled(&self, g: C, rhs: C) -> bool;

    /// An inconsistent node (`under`: `g < rhs`) is about to be queued: `false` keeps it
    /// out of OPEN (AD* puts closed over-consistent nodes on INCONS).
    fn admit(&mut self, index: usize, under: bool) -> bool;

    /// An over-consistent expansion settled the node at `index`.
    fn settled(&mut self, index: usize);
}

/// The state of a backward incremental search from the goal (see the module doc).
#[derive(Debug)]
pub(super) struct Backward<N, C: Cost> {
    /// Whether the last repair was interrupted (its queue is still to be processed).
    pub(super) pending: bool,
    pub(super) g: Vec<C>,
    pub(super) rhs: Vec<C>,
    /// The key each open node was queued with, as costs (for the tolerant stop test).
    pub(super) kval: Vec<(C, C)>,
    pub(super) open: KeyedHeap<Key>,
    pub(super) km: C,
    /// The robot's node (the backward search's target).
    pub(super) start: Option<N>,
    /// The robot's node when `km` was last re-based.
    pub(super) last: Option<N>,
    pub(super) goal: Option<N>,
    /// The space's node bound when planning.
    pub(super) bound: usize,
    pub(super) path: Vec<N>,
    buf: Vec<(N, C)>,
    nbrs: Vec<(N, C)>,
    marks: Marks,
    affected: Vec<N>,
}

impl<N, C: Cost> Default for Backward<N, C> {
    fn default() -> Self {
        Backward {
            pending: false,
            g: Vec::new(),
            rhs: Vec::new(),
            kval: Vec::new(),
            open: KeyedHeap::default(),
            km: C::zero(),
            start: None,
            last: None,
            goal: None,
            bound: 0,
            path: Vec::new(),
            buf: Vec::new(),
            nbrs: Vec::new(),
            marks: Marks::default(),
            affected: Vec::new(),
        }
    }
}

impl<N, C> Backward<N, C>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    /// Forgets everything and starts a plan from `start` to `goal`: every `g` and `rhs`
    /// infinite but the goal's `rhs` (0), OPEN empty (the caller queues the goal).
    ///
    /// # Errors
    /// Too many nodes, a goal outside the space, an invalid start.
    pub(super) fn reset<S: DenseSpace<Node = N, Cost = C>>(
        &mut self,
        space: &S,
        start: N,
        goal: N,
    ) -> Result<(), ReplanError> {
        self.path.clear();
        self.pending = false;
        let bound = space.node_bound();
        if bound > u32::MAX as usize - 1 {
            return Err(SearchError::TooManyNodes(bound).into());
        }
        let gi = space.index(goal);
        if gi >= bound {
            return Err(ReplanError::InvalidGoal(format!("{goal:?}")));
        }
        if space.index(start) >= bound || !space.is_valid_node(start) {
            return Err(ReplanError::InvalidRobot(format!("{start:?}")));
        }
        let inf = C::max_value();
        self.bound = bound;
        self.g.clear();
        self.g.resize(bound, inf);
        self.rhs.clear();
        self.rhs.resize(bound, inf);
        self.kval.clear();
        self.kval.resize(bound, (inf, inf));
        self.open.reset(bound);
        self.km = C::zero();
        self.start = Some(start);
        self.last = Some(start);
        self.goal = Some(goal);
        self.rhs[gi] = C::zero();
        Ok(())
    }

    /// Starts an update: checks the call (before touching any state), moves the start to
    /// `robot`, drops the old path's travelled part and collects the nodes whose outgoing
    /// edges may have changed (each changed node, its predecessors and its successors).
    /// Returns the goal and the length of the old path's still-valid prefix.
    ///
    /// # Errors
    /// Not planned, a changed node bound, an invalid robot, a changed node outside the space.
    pub(super) fn begin_update<S: DenseSpace<Node = N, Cost = C> + Predecessors>(
        &mut self,
        space: &S,
        robot: N,
        changed: &[N],
    ) -> Result<(N, usize), ReplanError> {
        let goal = self.goal.ok_or(ReplanError::NotPlanned)?;
        if space.node_bound() != self.bound {
            return Err(ReplanError::BoundChanged {
                planned: self.bound,
                now: space.node_bound(),
            });
        }
        if space.index(robot) >= self.bound || !space.is_valid_node(robot) {
            return Err(ReplanError::InvalidRobot(format!("{robot:?}")));
        }
        for &v in changed {
            let vi = space.index(v);
            if vi >= self.bound {
                return Err(index_error(vi, self.bound));
            }
        }
        self.start = Some(robot);
        let keep = valid_prefix(&mut self.path, space, robot);
        self.marks.clear(self.bound);
        self.affected.clear();
        let mut nbrs = core::mem::take(&mut self.nbrs);
        for &v in changed {
            nbrs.clear();
            space.predecessors(v, &mut nbrs);
            space.successors(v, &mut nbrs);
            for n in core::iter::once(v).chain(nbrs.iter().map(|&(n, _)| n)) {
                let ni = space.index(n);
                if ni < self.bound && self.marks.get(ni).is_none() {
                    self.marks.set(ni, 0);
                    self.affected.push(n);
                }
            }
        }
        self.nbrs = nbrs;
        Ok((goal, keep))
    }

    /// Whether the last [`begin_update`](Self::begin_update) found nodes to repair.
    pub(super) fn has_affected(&self) -> bool {
        !self.affected.is_empty()
    }

    /// Recomputes the `rhs` of every node collected by
    /// [`begin_update`](Self::begin_update) and queues it as the rules say.
    pub(super) fn repair_affected<S, H, R>(
        &mut self,
        space: &S,
        h: &H,
        rules: &mut R,
        stats: &mut SearchStats,
    ) -> Result<(), ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
        R: Rules<C>,
    {
        let goal = self.goal.expect("planned");
        let affected = core::mem::take(&mut self.affected);
        for &u in &affected {
            let ui = space.index(u);
            if u != goal {
                match self.best_successor_cost(space, u) {
                    Ok(b) => self.rhs[ui] = b,
                    Err(e) => {
                        self.affected = affected;
                        return Err(e);
                    }
                }
            }
            self.update_state(ui, u, h, rules, stats);
        }
        self.affected = affected;
        Ok(())
    }

    /// The key of the node with index `i`.
    #[inline]
    pub(super) fn key<H: Heuristic<N, C>, R: Rules<C>>(
        &self,
        i: usize,
        node: N,
        h: &H,
        rules: &R,
    ) -> (C, C) {
        rules.key(self.g[i], self.rhs[i], h.estimate(node), self.km)
    }

    /// `UpdateVertex` / `UpdateState` (after `rhs` was recomputed): queue an inconsistent
    /// node (unless the rules keep it out), take a consistent one out of OPEN.
    pub(super) fn update_state<H: Heuristic<N, C>, R: Rules<C>>(
        &mut self,
        i: usize,
        node: N,
        h: &H,
        rules: &mut R,
        stats: &mut SearchStats,
    ) {
        if self.g[i] != self.rhs[i] {
            if !rules.admit(i, self.g[i] < self.rhs[i]) {
                self.open.remove(i as u32);
                return;
            }
            let k = self.key(i, node, h, rules);
            if !self.open.contains(i as u32) {
                stats.generated += 1;
            }
            self.kval[i] = k;
            self.open.upsert(i as u32, ordered(k));
        } else {
            self.open.remove(i as u32);
        }
    }

    /// `min over successors s' of c(node, s') + g(s')`, infinity for an invalid node.
    fn best_successor_cost<S: DenseSpace<Node = N, Cost = C>>(
        &mut self,
        space: &S,
        node: N,
    ) -> Result<C, ReplanError> {
        let inf = C::max_value();
        if !space.is_valid_node(node) {
            return Ok(inf);
        }
        let mut buf = core::mem::take(&mut self.buf);
        buf.clear();
        space.successors(node, &mut buf);
        let mut best = Ok(inf);
        for &(m, c) in &buf {
            let mi = space.index(m);
            if mi >= self.bound {
                best = Err(index_error(mi, self.bound));
                break;
            }
            if let Err(e) = check_edge(node, m, c) {
                best = Err(e);
                break;
            }
            let gm = self.g[mi];
            if let Ok(b) = &mut best {
                if gm < inf {
                    *b = min_c(*b, c.add_saturating(gm));
                }
            }
        }
        self.buf = buf;
        best
    }

    /// Repairs until the start is consistent and no queued key is below its key;
    /// `Ok(Some(limit))` when `budget` ran out first (the queue then holds the rest of the
    /// work, and the search may resume from it later).
    pub(super) fn repair<S, H, R>(
        &mut self,
        space: &S,
        h: &H,
        rules: &mut R,
        budget: &Budget,
        stats: &mut SearchStats,
    ) -> Result<Option<BudgetLimit>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        H: Heuristic<N, C>,
        R: Rules<C>,
    {
        // The neighbour buffer is taken for the loop and put back however it ends.
        let mut nbrs = core::mem::take(&mut self.nbrs);
        let result = (|| -> Result<Option<BudgetLimit>, ReplanError> {
            let inf = C::max_value();
            let start = self.start.expect("planned");
            let goal = self.goal.expect("planned");
            let si = space.index(start);
            let max_expansions = budget.max_expansions.unwrap_or(u64::MAX);
            let clocked = budget.deadline_at.is_some() || budget.cancel.is_some();
            let mut steps = 0u64;
            loop {
                let Some((k_old, ui)) = self.open.top() else {
                    return Ok(None);
                };
                let ui = ui as usize;
                if !(key_below(self.kval[ui], self.key(si, start, h, rules))
                    || rules.start_unsettled(self.g[si], self.rhs[si]))
                {
                    return Ok(None);
                }
                // Between iterations the queue holds exactly the inconsistent vertices (but
                // those kept out by the rules), so the repair may stop here and resume later.
                if stats.expanded >= max_expansions {
                    return Ok(Some(BudgetLimit::Expansions));
                }
                if clocked && steps % crate::budget::CHECK_INTERVAL == 0 {
                    if let Some(limit) = budget.interrupted() {
                        return Ok(Some(limit));
                    }
                }
                steps += 1;
                let u = space.node(ui);
                let k_new = self.key(ui, u, h, rules);
                if k_old < ordered(k_new) {
                    // A stale key (the robot moved, km re-based it): queue it at its true key.
                    self.kval[ui] = k_new;
                    self.open.upsert(ui as u32, ordered(k_new));
                } else if self.g[ui] > self.rhs[ui] {
                    // Over-consistent: settle it and relax its predecessors.
                    self.g[ui] = self.rhs[ui];
                    self.open.remove(ui as u32);
                    rules.settled(ui);
                    stats.expanded += 1;
                    if !space.is_valid_node(u) {
                        continue; // only the goal can get here; nothing enters an invalid node
                    }
                    let gu = self.g[ui];
                    nbrs.clear();
                    space.predecessors(u, &mut nbrs);
                    for &(s, c) in nbrs.iter() {
                        check_edge(s, u, c)?;
                        let si2 = space.index(s);
                        if si2 >= self.bound {
                            return Err(index_error(si2, self.bound));
                        }
                        if s != goal && space.is_valid_node(s) {
                            let via = c.add_saturating(gu);
                            if via < self.rhs[si2] {
                                self.rhs[si2] = via;
                                self.update_state(si2, s, h, rules, stats);
                            }
                        }
                    }
                } else {
                    // Under-consistent: make it infinite and re-derive what depended on it.
                    let g_old = self.g[ui];
                    self.g[ui] = inf;
                    if R::REMOVE_RAISED {
                        self.open.remove(ui as u32);
                    }
                    stats.expanded += 1;
                    nbrs.clear();
                    space.predecessors(u, &mut nbrs);
                    for &(s, c) in nbrs.iter() {
                        let si2 = space.index(s);
                        if si2 >= self.bound {
                            return Err(index_error(si2, self.bound));
                        }
                        if s != goal && self.rhs[si2] == c.add_saturating(g_old) {
                            self.rhs[si2] = self.best_successor_cost(space, s)?;
                        }
                        self.update_state(si2, s, h, rules, stats);
                    }
                    if u != goal {
                        self.rhs[ui] = self.best_successor_cost(space, u)?;
                    }
                    self.update_state(ui, u, h, rules, stats);
                }
            }
        })();
        self.nbrs = nbrs;
        result
    }

    /// Follows `argmin c(s, s') + g(s')` from the start to the goal into `self.path`.
    fn extract_path<S: DenseSpace<Node = N, Cost = C>>(&mut self, space: &S) -> Option<C> {
        let inf = C::max_value();
        let start = self.start.expect("planned");
        let goal = self.goal.expect("planned");
        self.path.clear();
        if self.rhs[space.index(start)] >= inf && start != goal {
            return None;
        }
        let mut s = start;
        let mut cost = C::zero();
        self.path.push(s);
        let mut buf = core::mem::take(&mut self.buf);
        while s != goal {
            if self.path.len() > self.bound {
                self.path.clear();
                break;
            }
            buf.clear();
            space.successors(s, &mut buf);
            let mut best: Option<(C, N, C)> = None;
            for &(m, c) in &buf {
                let gm = self.g[space.index(m)];
                if gm >= inf {
                    continue;
                }
                let via = c.add_saturating(gm);
                if best.is_none_or(|(b, _, _)| via < b) {
                    best = Some((via, m, c));
                }
            }
            match best {
                Some((_, m, c)) => {
                    cost = cost.add_saturating(c);
                    s = m;
                    self.path.push(s);
                }
                None => {
                    self.path.clear();
                    break;
                }
            }
        }
        self.buf = buf;
        (!self.path.is_empty()).then_some(cost)
    }

    /// Out of budget: keeps the first `keep` nodes of the old path (bound ∞).
    pub(super) fn keep_prefix<S: DenseSpace<Node = N, Cost = C>>(
        &mut self,
        space: &S,
        keep: usize,
        limit: BudgetLimit,
        stats: SearchStats,
    ) -> ReplanOutcome<N, C> {
        self.path.truncate(keep);
        let complete = keep > 0 && self.path.last() == self.goal.as_ref();
        let mut o = ReplanOutcome::empty(
            SearchStatus::BudgetExhausted(limit),
            ReplanAction::KeptPrefix {
                nodes: keep,
                complete,
            },
        );
        o.cost = crate::path_cost(space, &self.path);
        o.stats = stats;
        o.searches = 1;
        o
    }

    /// After a completed repair: extracts the path and reports it with `bound` (status
    /// `NoPath` and bound ∞ when the goal is unreachable).
    pub(super) fn finish<S: DenseSpace<Node = N, Cost = C>>(
        &mut self,
        space: &S,
        action: ReplanAction,
        stats: SearchStats,
        bound: f64,
    ) -> ReplanOutcome<N, C> {
        match self.extract_path(space) {
            Some(cost) => ReplanOutcome {
                status: SearchStatus::Found,
                action,
                cost: Some(cost),
                relay: None,
                bound,
                stats,
                searches: 1,
            },
            None => {
                let mut o = ReplanOutcome::empty(SearchStatus::NoPath, action);
                o.stats = stats;
                o.searches = 1;
                o
            }
        }
    }
}
