//! [`DStarLite`]: optimal incremental replanning (Koenig & Likhachev 2002, optimized version).

use super::keyed_heap::KeyedHeap;
use super::marks::Marks;
use super::{
    HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner, check_plan, check_robot,
};

use crate::{
    Budget, BudgetLimit, Cost, DenseSpace, Heuristic, Predecessors, SearchStats, SearchStatus,
};
use num_traits::{Bounded, Zero};
use std::time::Instant;

type Key = (u64, u64);

/// D* Lite: a backward search from the goal whose `g`/`rhs` values are repaired after every
/// change instead of recomputed, with the `km` key modifier so the queue survives the robot's
/// moves. Every path it returns is optimal on the current space.
///
/// State lives in flat arrays over the space's dense indices (`g`, `rhs`, an indexed heap):
/// no hashing. Needs [`Predecessors`] and a symmetric heuristic (the factory is asked for the
/// estimate toward the robot's node). Expansions count vertex expansions (a node's `g` set
/// to `rhs` or to infinity), comparable with A*'s node expansions.
///
/// [`update`](Replanner::update) relies on `changed`: for each changed node `v`, the `rhs` of
/// `v`, of its predecessors and of its successors on the current space is recomputed. That
/// covers every edge incident to `v` and, on grids, the diagonal moves passing `v`'s corner.
///
/// Budget: [`DStarLite::budget`] is resolved when each `plan`/`update` call starts; the
/// clock is read every [`CHECK_INTERVAL`](crate::budget::CHECK_INTERVAL) vertex expansions
/// and the expansion limit counts the call's expansions. An interrupted repair keeps its
/// queue and resumes on the next update (with or without new changes). While it is
/// interrupted the `g` values are half-repaired, so no path is extracted from them: the old
/// path's longest still-valid prefix from the robot is kept instead (status
/// `BudgetExhausted`, action [`ReplanAction::KeptPrefix`]); an interrupted first `plan`
/// holds an empty path.
#[derive(Debug)]
pub struct DStarLite<N, C: Cost, F> {
    /// Builds the heuristic toward a node.
    pub heuristics: F,
    /// Budget of each `plan`/`update` call.
    pub budget: Budget,
    /// Whether the last repair was interrupted (its queue is still to be processed).
    pending: bool,
    g: Vec<C>,
    rhs: Vec<C>,
    /// The key each open node was queued with, as costs (for the tolerant stop test).
    kval: Vec<(C, C)>,
    open: KeyedHeap<Key>,
    km: C,
    start: Option<N>,
    last: Option<N>,
    goal: Option<N>,
    bound: usize,
    path: Vec<N>,
    buf: Vec<(N, C)>,
    nbrs: Vec<(N, C)>,
    marks: Marks,
    affected: Vec<N>,
}

impl<N, C: Cost, F> DStarLite<N, C, F> {
    /// D* Lite with the given heuristic factory.
    pub fn new(heuristics: F) -> Self {
        DStarLite {
            heuristics,
            budget: Budget::unlimited(),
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

    /// Replaces the budget of each `plan`/`update` call.
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }

    /// The current `g` of the node with dense index `index` (cost to the goal; the maximum
    /// cost value stands for infinity).
    pub fn g_of(&self, index: usize) -> Option<C> {
        self.g.get(index).copied()
    }
}

/// The heap order of a key.
#[inline]
fn ordered<C: Cost>(k: (C, C)) -> Key {
    (k.0.key(), k.1.key())
}

/// The stop test of `ComputeShortestPath`: whether the top key `a` may still be below the
/// start's key `b`. Float sums that are equal in exact arithmetic can differ in the last bit,
/// so first components within a relative 1e-9 count as tied, and ties keep the loop going
/// (in exact arithmetic every tied node but the start has a smaller second component, so the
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
fn min_c<C: Cost>(a: C, b: C) -> C {
    if b < a { b } else { a }
}

impl<N, C, F> DStarLite<N, C, F>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    fn key<H: Heuristic<N, C>>(&self, i: usize, node: N, h: &H) -> (C, C) {
        let inf = C::max_value();
        let m = min_c(self.g[i], self.rhs[i]);
        if m >= inf {
            return (inf, inf);
        }
        (
            m.add_saturating(h.estimate(node)).add_saturating(self.km),
            m,
        )
    }

    fn update_vertex<H: Heuristic<N, C>>(
        &mut self,
        i: usize,
        node: N,
        h: &H,
        stats: &mut SearchStats,
    ) {
        if self.g[i] != self.rhs[i] {
            let k = self.key(i, node, h);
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
        let inf = S::Cost::max_value();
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
                best = Err(crate::SearchError::IndexOutOfBounds {
                    index: mi,
                    bound: self.bound,
                }
                .into());
                break;
            }
            if let Err(e) = Self::check_edge(node, m, c) {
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

    fn check_edge(from: N, to: N, c: C) -> Result<(), ReplanError> {
        if c.is_valid_edge() {
            Ok(())
        } else {
            Err(crate::SearchError::InvalidEdgeCost {
                from: format!("{from:?}"),
                to: format!("{to:?}"),
                cost: format!("{c}"),
            }
            .into())
        }
    }

    /// Repairs until the start is consistent; `Ok(Some(limit))` when `budget` ran out first
    /// (the queue then holds the rest of the work).
    fn compute_shortest_path<S, H>(
        &mut self,
        space: &S,
        h: &H,
        budget: &Budget,
        stats: &mut SearchStats,
    ) -> Result<Option<BudgetLimit>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        H: Heuristic<N, C>,
    {
        let inf = S::Cost::max_value();
        let start = self.start.expect("planned");
        let goal = self.goal.expect("planned");
        let si = space.index(start);
        let max_expansions = budget.max_expansions.unwrap_or(u64::MAX);
        let clocked = budget.deadline_at.is_some() || budget.cancel.is_some();
        let mut steps = 0u64;
        let mut nbrs = core::mem::take(&mut self.nbrs);
        let result = loop {
            let Some((k_old, ui)) = self.open.top() else {
                break Ok(None);
            };
            let ui = ui as usize;
            if !(key_below(self.kval[ui], self.key(si, start, h)) || self.rhs[si] > self.g[si]) {
                break Ok(None);
            }
            // Between iterations the queue holds exactly the inconsistent vertices, so the
            // repair may stop here and resume later.
            if stats.expanded >= max_expansions {
                break Ok(Some(BudgetLimit::Expansions));
            }
            if clocked && steps % crate::budget::CHECK_INTERVAL == 0 {
                if let Some(limit) = budget.interrupted() {
                    break Ok(Some(limit));
                }
            }
            steps += 1;
            let u = space.node(ui);
            let k_new = self.key(ui, u, h);
            if k_old < ordered(k_new) {
                self.kval[ui] = k_new;
                self.open.upsert(ui as u32, ordered(k_new));
            } else if self.g[ui] > self.rhs[ui] {
                // Over-consistent: settle it and relax its predecessors.
                self.g[ui] = self.rhs[ui];
                self.open.remove(ui as u32);
                stats.expanded += 1;
                if !space.is_valid_node(u) {
                    continue; // only the goal can get here; nothing enters an invalid node
                }
                let gu = self.g[ui];
                nbrs.clear();
                space.predecessors(u, &mut nbrs);
                for &(s, c) in &nbrs {
                    if let Err(e) = Self::check_edge(s, u, c) {
                        self.nbrs = nbrs;
                        return Err(e);
                    }
                    let si2 = space.index(s);
                    if si2 >= self.bound {
                        self.nbrs = nbrs;
                        return Err(crate::SearchError::IndexOutOfBounds {
                            index: si2,
                            bound: self.bound,
                        }
                        .into());
                    }
                    if s != goal && space.is_valid_node(s) {
                        let via = c.add_saturating(gu);
                        if via < self.rhs[si2] {
                            self.rhs[si2] = via;
                            self.update_vertex(si2, s, h, stats);
                        }
                    }
                }
            } else {
                // Under-consistent: make it infinite and re-derive what depended on it.
                let g_old = self.g[ui];
                self.g[ui] = inf;
                stats.expanded += 1;
                nbrs.clear();
                space.predecessors(u, &mut nbrs);
                for &(s, c) in &nbrs {
                    let si2 = space.index(s);
                    if si2 >= self.bound {
                        self.nbrs = nbrs;
                        return Err(crate::SearchError::IndexOutOfBounds {
                            index: si2,
                            bound: self.bound,
                        }
                        .into());
                    }
                    if s != goal && self.rhs[si2] == c.add_saturating(g_old) {
                        match self.best_successor_cost(space, s) {
                            Ok(b) => self.rhs[si2] = b,
                            Err(e) => {
                                self.nbrs = nbrs;
                                return Err(e);
                            }
                        }
                    }
                    self.update_vertex(si2, s, h, stats);
                }
                if u != goal {
                    match self.best_successor_cost(space, u) {
                        Ok(b) => self.rhs[ui] = b,
                        Err(e) => {
                            self.nbrs = nbrs;
                            return Err(e);
                        }
                    }
                }
                self.update_vertex(ui, u, h, stats);
            }
        };
        self.nbrs = nbrs;
        result
    }

    /// Follows `argmin c(s, s') + g(s')` from the start to the goal into `self.path`.
    fn extract_path<S: DenseSpace<Node = N, Cost = C>>(&mut self, space: &S) -> Option<C> {
        let inf = S::Cost::max_value();
        let start = self.start.expect("planned");
        let goal = self.goal.expect("planned");
        self.path.clear();
        if self.rhs[space.index(start)] >= inf && start != goal {
            return None;
        }
        let mut s = start;
        let mut cost = S::Cost::zero();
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

    /// Drops the old path's travelled part up to `robot` and returns the length of its
    /// still-valid prefix (0 when the robot is not on it).
    fn valid_prefix<S: DenseSpace<Node = N, Cost = C>>(&mut self, space: &S, robot: N) -> usize {
        let Some(r) = self.path.iter().position(|&n| n == robot) else {
            return 0;
        };
        self.path.drain(..r);
        (1..self.path.len())
            .find(|&i| {
                !space.is_valid_node(self.path[i])
                    || space.edge_cost(self.path[i - 1], self.path[i]).is_none()
            })
            .unwrap_or(self.path.len())
    }

    /// Out of budget: keeps the first `keep` nodes of the old path.
    fn keep_prefix<S: DenseSpace<Node = N, Cost = C>>(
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

    fn finish<S: DenseSpace<Node = N, Cost = C>>(
        &mut self,
        space: &S,
        action: ReplanAction,
        stats: SearchStats,
    ) -> ReplanOutcome<N, C> {
        match self.extract_path(space) {
            Some(cost) => ReplanOutcome {
                status: SearchStatus::Found,
                action,
                cost: Some(cost),
                relay: None,
                bound: 1.0,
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

impl<S, F> Replanner<S> for DStarLite<S::Node, S::Cost, F>
where
    S: DenseSpace + Predecessors,
    F: HeuristicFactory<S>,
{
    fn plan(
        &mut self,
        space: &S,
        start: S::Node,
        goal: S::Node,
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let t0 = Instant::now();
        let budget = self.budget.resolve_at(t0);
        self.path.clear();
        self.pending = false;
        let bound = space.node_bound();
        if bound > u32::MAX as usize - 1 {
            return Err(crate::SearchError::TooManyNodes(bound).into());
        }
        check_plan(space, start, goal)?;
        let gi = space.index(goal);
        let inf = S::Cost::max_value();
        self.bound = bound;
        self.g.clear();
        self.g.resize(bound, inf);
        self.rhs.clear();
        self.rhs.resize(bound, inf);
        self.kval.clear();
        self.kval.resize(bound, (inf, inf));
        self.open.reset(bound);
        self.km = S::Cost::zero();
        self.start = Some(start);
        self.last = Some(start);
        self.goal = Some(goal);
        self.rhs[gi] = S::Cost::zero();
        let h = self.heuristics.toward(space, start);
        let mut stats = SearchStats::default();
        if space.is_valid_node(goal) {
            self.update_vertex(gi, goal, &h, &mut stats);
        }
        let mut out = match self.compute_shortest_path(space, &h, &budget, &mut stats)? {
            Some(limit) => {
                self.pending = true;
                self.keep_prefix(space, 0, limit, stats)
            }
            None => self.finish(space, ReplanAction::Full, stats),
        };
        out.stats.elapsed = t0.elapsed();
        Ok(out)
    }

    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let t0 = Instant::now();
        let budget = self.budget.resolve_at(t0);
        let goal = self.goal.ok_or(ReplanError::NotPlanned)?;
        if space.node_bound() != self.bound {
            return Err(ReplanError::BoundChanged {
                planned: self.bound,
                now: space.node_bound(),
            });
        }
        check_robot(space, robot)?;
        self.start = Some(robot);
        let keep = self.valid_prefix(space, robot);
        let h = self.heuristics.toward(space, robot);
        let mut stats = SearchStats::default();
        // The nodes whose outgoing edges may have changed.
        self.marks.clear(self.bound);
        self.affected.clear();
        let mut nbrs = core::mem::take(&mut self.nbrs);
        for &v in changed {
            let vi = space.index(v);
            if vi >= self.bound {
                self.nbrs = nbrs;
                return Err(crate::SearchError::IndexOutOfBounds {
                    index: vi,
                    bound: self.bound,
                }
                .into());
            }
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
        // With changes, or with an interrupted repair to resume, the queue's keys are
        // re-based at the robot (km) and the repair runs.
        let mut interrupted = None;
        if !self.affected.is_empty() || self.pending {
            let last = self.last.unwrap_or(robot);
            self.km = self.km.add_saturating(h.estimate(last));
            self.last = Some(robot);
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
                self.update_vertex(ui, u, &h, &mut stats);
            }
            self.affected = affected;
            interrupted = self.compute_shortest_path(space, &h, &budget, &mut stats)?;
            self.pending = interrupted.is_some();
        }
        let mut out = match interrupted {
            Some(limit) => self.keep_prefix(space, keep, limit, stats),
            None => self.finish(space, ReplanAction::Repaired, stats),
        };
        out.stats.elapsed = t0.elapsed();
        Ok(out)
    }

    fn path(&self) -> &[S::Node] {
        &self.path
    }

    fn goal(&self) -> Option<S::Node> {
        self.goal
    }
}

impl<N: Copy, C: Cost, F> DStarLite<N, C, F> {
    /// The current path (as [`Replanner::path`], without naming the space type).
    pub fn path(&self) -> &[N] {
        &self.path
    }

    /// The goal of the current plan (as [`Replanner::goal`], without naming the space type).
    pub fn goal(&self) -> Option<N> {
        self.goal
    }
}
