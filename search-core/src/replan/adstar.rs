//! [`AdStar`]: Anytime Dynamic A* (Likhachev, Ferguson, Gordon, Stentz & Thrun, ICAPS 2005).

use super::keyed_heap::KeyedHeap;
use super::marks::Marks;
use super::{
    HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner, check_plan, check_robot,
};

use crate::anytime::MAX_SCHEDULE_STEPS;
use crate::{
    Budget, BudgetLimit, Cost, DenseSpace, EpsList, EpsSchedule, Heuristic, Predecessors,
    SearchError, SearchStats, SearchStatus,
};
use num_traits::{Bounded, Zero};
use std::time::Instant;

type Key = (u64, u64);

/// Mark of a node expanded (over-consistent) in the current iteration.
const CLOSED: u32 = 1;
/// Mark of a closed node that became under-consistent: it may be expanded again.
const REOPENED: u32 = 0;

/// Default number of changed nodes in one update from which AD* raises ε back to the first
/// step of its schedule (the paper's "significant changes").
pub const DEFAULT_SIGNIFICANT_CHANGE: usize = 64;

/// AD*: anytime and incremental at once. A backward search from the goal like
/// [`DStarLite`](super::DStarLite) (`g`/`rhs` values repaired after changes, the `km` key
/// modifier), whose over-consistent nodes are ordered with an ε-inflated heuristic, with
/// an INCONS list as in ARA*: every path it returns costs at most ε × the optimum of the
/// current space, and ε falls one step of the schedule per call while the map is still.
///
/// Each [`plan`](Replanner::plan) or [`update`](Replanner::update) call runs one iteration
/// of the paper's main loop (Fig. 4):
/// 1. the changed nodes are repaired (as in D* Lite, see [`Replanner::update`]);
/// 2. when the call lists at least [`significant_change`](AdStar::significant_change)
///    changed nodes, ε goes back to the first step of the schedule; otherwise, when the
///    previous iteration completed, ε falls one step (it stays at the last step);
/// 3. the INCONS list moves into OPEN, OPEN is re-keyed for the robot's node and ε, CLOSED is
///    emptied, and `ComputeOrImprovePath` runs. When ε and the robot's keys allow it (ε
///    unchanged and INCONS empty, e.g. always once ε = 1) the re-keying is skipped and
///    the `km` key modifier re-bases the queue instead, so converged AD* costs what D* Lite
///    costs.
///
/// So `update(space, robot, &[])` on a still map is the anytime "improve" step (also
/// available as [`AdStar::improve`]). [`ReplanOutcome::bound`] is the ε of the completed
/// iteration (the proven bound of the path); [`AdStar::epsilon`] and
/// [`AdStar::proven_bound`] read the current values.
///
/// State lives in flat arrays over the space's dense indices (`g`, `rhs`, an indexed heap,
/// stamped CLOSED marks): no hashing, no allocation per expansion. Needs [`Predecessors`]
/// and a symmetric, consistent heuristic (the factory is asked for the estimate toward the
/// robot's node), so it runs over grids, [`Layered`](crate::Layered) cost layers, lattices
/// and roadmaps alike.
///
/// Changes: as for D* Lite, the `rhs` of each changed node, of its predecessors and of its
/// successors *on the new space* is recomputed. On a space whose edges are not symmetric
/// (the lattice) under a [`Layered`](crate::Layered) layer that makes a node impassable,
/// the edges into that node are gone from the new space, so list its old predecessors in
/// `changed` too.
///
/// Closed nodes that become over-consistent go to INCONS (as in the paper); closed nodes
/// that become under-consistent are reopened and repaired in the same iteration (float
/// round-off can close a node an ulp before the under-consistent node its `g` depends on,
/// which would otherwise leave a dead end in the path).
///
/// Budget: [`AdStar::budget`] is resolved when each call starts; the clock is read every
/// [`CHECK_INTERVAL`](crate::budget::CHECK_INTERVAL) expansions and the expansion limit
/// counts the call's expansions. An interrupted iteration keeps its queue (and its ε) and
/// resumes on the next call; meanwhile the old path's longest still-valid prefix is kept
/// (status `BudgetExhausted`, action [`ReplanAction::KeptPrefix`], bound ∞).
///
/// ```
/// use adfa_search_core::replan::{AdStar, Replanner};
/// use adfa_search_core::{DenseSpace, Predecessors, SearchSpace};
/// /// An open 4-connected 20 × 20 grid; nodes in `walls` are blocked.
/// struct Grid { walls: Vec<usize> }
/// impl SearchSpace for Grid {
///     type Node = usize;
///     type Cost = u32;
///     fn successors(&self, n: usize, out: &mut Vec<(usize, u32)>) {
///         let (x, y) = (n % 20, n / 20);
///         let mut push = |m: usize| if !self.walls.contains(&m) { out.push((m, 1)) };
///         if x > 0 { push(n - 1) }
///         if x < 19 { push(n + 1) }
///         if y > 0 { push(n - 20) }
///         if y < 19 { push(n + 20) }
///     }
///     fn is_valid_node(&self, n: usize) -> bool { n < 400 && !self.walls.contains(&n) }
/// }
/// impl DenseSpace for Grid {
///     fn node_bound(&self) -> usize { 400 }
///     fn index(&self, n: usize) -> usize { n }
///     fn node(&self, i: usize) -> usize { i }
/// }
/// impl Predecessors for Grid {
///     fn predecessors(&self, n: usize, out: &mut Vec<(usize, u32)>) {
///         if self.is_valid_node(n) { self.successors(n, out) }
///     }
/// }
/// let manhattan = |_: &Grid, t: usize| move |n: usize| {
///     ((n % 20).abs_diff(t % 20) + (n / 20).abs_diff(t / 20)) as u32
/// };
/// let mut space = Grid { walls: (0..15).map(|y| y * 20 + 10).collect() };
/// let mut ad = AdStar::new(manhattan); // ε: 2.5, 1.5, 1 (the paper's schedule)
/// let first = ad.plan(&space, 0, 19).unwrap();
/// assert_eq!((first.bound, ad.epsilon()), (2.5, 2.5));
/// assert!(first.cost.unwrap() as f64 <= 2.5 * 49.0); // the optimum is 49
/// // The map is still: each call lowers ε one step and improves the path.
/// assert_eq!(ad.improve(&space).unwrap().bound, 1.5);
/// let best = ad.improve(&space).unwrap();
/// assert_eq!((best.bound, best.cost), (1.0, Some(49)));
/// // The robot moves and the wall grows: repaired at ε = 1, the path stays optimal.
/// space.walls.push(15 * 20 + 10);
/// let out = ad.update(&space, 1, &[15 * 20 + 10]).unwrap();
/// assert_eq!((out.bound, out.cost), (1.0, Some(50)));
/// assert_eq!(ad.path().first(), Some(&1));
/// ```
#[derive(Debug)]
pub struct AdStar<N, C: Cost, F> {
    /// Builds the heuristic toward a node.
    pub heuristics: F,
    /// Budget of each `plan`/`update` call.
    pub budget: Budget,
    /// Number of changed nodes in one update from which ε is raised back to the first step
    /// of the schedule ([`DEFAULT_SIGNIFICANT_CHANGE`] by default; `usize::MAX` never
    /// raises it).
    pub significant_change: usize,
    /// The ε values, strictly decreasing, all ≥ 1.
    schedule: Vec<f64>,
    /// Index of the current ε in `schedule`.
    step: usize,
    /// The ε the queue's keys were computed with (`None`: re-key before searching).
    keyed_eps: Option<f64>,
    /// Bound proven for the current path (∞ when there is none or it is only a prefix).
    proven: f64,
    /// Whether the last iteration was interrupted (its queue is still to be processed).
    pending: bool,
    g: Vec<C>,
    rhs: Vec<C>,
    /// The key each open node was queued with, as costs (for the tolerant stop test).
    kval: Vec<(C, C)>,
    open: KeyedHeap<Key>,
    /// CLOSED of the current iteration (stamped: emptied in O(1)).
    closed: Marks,
    /// INCONS: closed nodes that became inconsistent (may hold stale entries).
    incons: Vec<u32>,
    in_incons: Vec<bool>,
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

impl<N, C: Cost, F> AdStar<N, C, F> {
    /// AD* with the given heuristic factory and the paper's schedule 2.5, 1.5, 1.
    pub fn new(heuristics: F) -> Self {
        AdStar {
            heuristics,
            budget: Budget::unlimited(),
            significant_change: DEFAULT_SIGNIFICANT_CHANGE,
            schedule: vec![2.5, 1.5, 1.0],
            step: 0,
            keyed_eps: None,
            proven: f64::INFINITY,
            pending: false,
            g: Vec::new(),
            rhs: Vec::new(),
            kval: Vec::new(),
            open: KeyedHeap::default(),
            closed: Marks::default(),
            incons: Vec::new(),
            in_incons: Vec::new(),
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

    /// Replaces the ε schedule (takes effect at the next [`plan`](Replanner::plan); an
    /// ongoing plan keeps its position, clamped to the new schedule).
    ///
    /// # Errors
    /// [`SearchError::InvalidSchedule`] unless the schedule has 1 to
    /// [`MAX_SCHEDULE_STEPS`] strictly decreasing finite steps ≥ 1.
    pub fn with_schedule<E: EpsSchedule + ?Sized>(
        mut self,
        schedule: &E,
    ) -> Result<Self, SearchError> {
        let steps: Vec<f64> = (0..=MAX_SCHEDULE_STEPS)
            .map_while(|k| schedule.epsilon(k))
            .collect();
        let list = EpsList::new(steps)?;
        self.schedule = list.steps().to_vec();
        self.step = self.step.min(self.schedule.len() - 1);
        self.keyed_eps = None;
        Ok(self)
    }

    /// Replaces the budget of each `plan`/`update` call.
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }

    /// Sets [`AdStar::significant_change`].
    pub fn with_significant_change(mut self, nodes: usize) -> Self {
        self.significant_change = nodes;
        self
    }

    /// The current ε: that of the last completed iteration, or of the interrupted one.
    pub fn epsilon(&self) -> f64 {
        self.schedule[self.step]
    }

    /// The suboptimality bound proven for the current path (`cost ≤ bound × optimal`):
    /// the ε of the iteration that produced it, ∞ when there is no complete path.
    pub fn proven_bound(&self) -> f64 {
        self.proven
    }

    /// The schedule's ε values.
    pub fn schedule(&self) -> &[f64] {
        &self.schedule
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

/// The tolerant stop test (see D* Lite): whether the top key `a` may still be below `b`.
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

/// The AD* key of a node: `[rhs + ε·h; rhs]` when over-consistent, `[g + h; g]` otherwise,
/// shifted by `km`.
#[inline]
fn key_of<C: Cost>(g: C, rhs: C, h: C, eps: f64, km: C) -> (C, C) {
    let inf = C::max_value();
    if g > rhs {
        (rhs.add_saturating(h.weighted(eps)).add_saturating(km), rhs)
    } else if g >= inf {
        (inf, inf)
    } else {
        (g.add_saturating(h).add_saturating(km), g)
    }
}

fn index_error(index: usize, bound: usize) -> ReplanError {
    SearchError::IndexOutOfBounds { index, bound }.into()
}

impl<N, C, F> AdStar<N, C, F>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    fn key<H: Heuristic<N, C>>(&self, i: usize, node: N, h: &H) -> (C, C) {
        key_of(
            self.g[i],
            self.rhs[i],
            h.estimate(node),
            self.epsilon(),
            self.km,
        )
    }

    /// The paper's `UpdateState` (after `rhs` was recomputed): queue an inconsistent node,
    /// or put it on INCONS when it was expanded in this iteration.
    fn update_state<H: Heuristic<N, C>>(
        &mut self,
        i: usize,
        node: N,
        h: &H,
        stats: &mut SearchStats,
    ) {
        if self.g[i] != self.rhs[i] {
            if self.closed.get(i) == Some(CLOSED) {
                if self.g[i] < self.rhs[i] {
                    // Under-consistent: reopened, so that its `g` (too low now) is raised
                    // in this iteration. Float keys may close a node an ulp before the
                    // under-consistent node it depends on; deferring it would leave a
                    // dead end in the path.
                    self.closed.set(i, REOPENED);
                } else {
                    self.open.remove(i as u32);
                    if !self.in_incons[i] {
                        self.in_incons[i] = true;
                        self.incons.push(i as u32);
                    }
                    return;
                }
            }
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
                best = Err(index_error(mi, self.bound));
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
            Err(SearchError::InvalidEdgeCost {
                from: format!("{from:?}"),
                to: format!("{to:?}"),
                cost: format!("{c}"),
            }
            .into())
        }
    }

    /// Starts an iteration: empties CLOSED and, unless the queue's keys are still valid
    /// lower bounds for this ε (then `km` re-bases them), moves INCONS into OPEN and
    /// re-keys OPEN for the robot's node.
    fn begin_iteration<S, H>(&mut self, space: &S, robot: N, h: &H)
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
    {
        self.closed.clear(self.bound);
        let eps = self.epsilon();
        let rekey = self.keyed_eps != Some(eps) || !self.incons.is_empty();
        if !rekey {
            let last = self.last.unwrap_or(robot);
            self.km = self.km.add_saturating(h.estimate(last).weighted(eps));
            self.last = Some(robot);
            return;
        }
        self.km = C::zero();
        self.last = Some(robot);
        let incons = core::mem::take(&mut self.incons);
        for &i in &incons {
            let iu = i as usize;
            self.in_incons[iu] = false;
            if self.g[iu] != self.rhs[iu] {
                // Any key: the re-keying below sets it.
                self.open.upsert(i, (0, 0));
            }
        }
        self.incons = incons;
        self.incons.clear();
        let (g, rhs, kval) = (&self.g, &self.rhs, &mut self.kval);
        self.open.rekey(|i| {
            let iu = i as usize;
            let k = key_of(g[iu], rhs[iu], h.estimate(space.node(iu)), eps, C::zero());
            kval[iu] = k;
            ordered(k)
        });
        self.keyed_eps = Some(eps);
    }

    /// `ComputeOrImprovePath`; `Ok(Some(limit))` when `budget` ran out first (the queue then
    /// holds the rest of the work).
    fn compute_or_improve_path<S, H>(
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
            if !(key_below(self.kval[ui], self.key(si, start, h)) || self.rhs[si] != self.g[si]) {
                break Ok(None);
            }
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
                // A stale key (the robot moved, km re-based it): queue it at its true key.
                self.kval[ui] = k_new;
                self.open.upsert(ui as u32, ordered(k_new));
            } else if self.g[ui] > self.rhs[ui] {
                // Over-consistent: settle it, close it and relax its predecessors.
                self.g[ui] = self.rhs[ui];
                self.open.remove(ui as u32);
                self.closed.set(ui, CLOSED);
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
                        return Err(index_error(si2, self.bound));
                    }
                    if s != goal && space.is_valid_node(s) {
                        let via = c.add_saturating(gu);
                        if via < self.rhs[si2] {
                            self.rhs[si2] = via;
                            self.update_state(si2, s, h, stats);
                        }
                    }
                }
            } else {
                // Under-consistent: make it infinite and re-derive what depended on it.
                let g_old = self.g[ui];
                self.g[ui] = inf;
                self.open.remove(ui as u32);
                stats.expanded += 1;
                nbrs.clear();
                space.predecessors(u, &mut nbrs);
                for &(s, c) in &nbrs {
                    let si2 = space.index(s);
                    if si2 >= self.bound {
                        self.nbrs = nbrs;
                        return Err(index_error(si2, self.bound));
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
                    self.update_state(si2, s, h, stats);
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
                self.update_state(ui, u, h, stats);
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
        self.proven = f64::INFINITY;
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
            Some(cost) => {
                self.proven = self.epsilon();
                ReplanOutcome {
                    status: SearchStatus::Found,
                    action,
                    cost: Some(cost),
                    relay: None,
                    bound: self.proven,
                    stats,
                    searches: 1,
                }
            }
            None => {
                self.proven = f64::INFINITY;
                let mut o = ReplanOutcome::empty(SearchStatus::NoPath, action);
                o.stats = stats;
                o.searches = 1;
                o
            }
        }
    }

    /// Runs one iteration from `robot` and builds the outcome.
    fn iterate<S, H>(
        &mut self,
        space: &S,
        h: &H,
        budget: &Budget,
        keep: usize,
        action: ReplanAction,
        mut stats: SearchStats,
    ) -> Result<ReplanOutcome<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        H: Heuristic<N, C>,
    {
        let robot = self.start.expect("planned");
        self.begin_iteration(space, robot, h);
        let interrupted = self.compute_or_improve_path(space, h, budget, &mut stats)?;
        self.pending = interrupted.is_some();
        Ok(match interrupted {
            Some(limit) => self.keep_prefix(space, keep, limit, stats),
            None => self.finish(space, action, stats),
        })
    }
}

impl<N, C, F> AdStar<N, C, F>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    /// The anytime step while the map is still: the same as
    /// [`update`](Replanner::update) with the robot where it was and no changes (ε falls
    /// one step when the last iteration completed, and the path is improved).
    ///
    /// # Errors
    /// As [`Replanner::update`].
    pub fn improve<S>(&mut self, space: &S) -> Result<ReplanOutcome<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        F: HeuristicFactory<S>,
    {
        let robot = self.start.ok_or(ReplanError::NotPlanned)?;
        self.update(space, robot, &[])
    }
}

impl<S, F> Replanner<S> for AdStar<S::Node, S::Cost, F>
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
        self.proven = f64::INFINITY;
        let bound = space.node_bound();
        if bound > u32::MAX as usize - 1 {
            return Err(SearchError::TooManyNodes(bound).into());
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
        self.in_incons.clear();
        self.in_incons.resize(bound, false);
        self.incons.clear();
        self.open.reset(bound);
        self.closed.clear(bound);
        self.km = S::Cost::zero();
        self.step = 0;
        self.keyed_eps = None;
        self.start = Some(start);
        self.last = Some(start);
        self.goal = Some(goal);
        self.rhs[gi] = S::Cost::zero();
        let h = self.heuristics.toward(space, start);
        let mut stats = SearchStats::default();
        if space.is_valid_node(goal) {
            self.update_state(gi, goal, &h, &mut stats);
        }
        let mut out = self.iterate(space, &h, &budget, 0, ReplanAction::Full, stats)?;
        out.stats.elapsed = t0.elapsed();
        Ok(out)
    }

    /// The robot is at `robot` and the nodes in `changed` changed: repairs them (the `rhs`
    /// of each changed node, of its predecessors and of its successors is recomputed, as in
    /// D* Lite), sets ε (raised to the first step on a significant change, else one step
    /// lower when the last iteration completed) and runs one iteration.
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
        // Check every changed node before touching any state.
        for &v in changed {
            let vi = space.index(v);
            if vi >= self.bound {
                return Err(index_error(vi, self.bound));
            }
        }
        self.start = Some(robot);
        let keep = self.valid_prefix(space, robot);
        let h = self.heuristics.toward(space, robot);
        let mut stats = SearchStats::default();
        // The nodes whose outgoing edges may have changed.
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
        // ε for this iteration (the paper's Fig. 4).
        if changed.len() >= self.significant_change {
            self.step = 0;
        } else if !self.pending {
            self.step = (self.step + 1).min(self.schedule.len() - 1);
        }
        // Repair the changed edges: `UpdateState` of every affected node. The previous
        // iteration's CLOSED still holds, so a closed node goes to INCONS, as in the paper.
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
            self.update_state(ui, u, &h, &mut stats);
        }
        self.affected = affected;
        let mut out = self.iterate(space, &h, &budget, keep, ReplanAction::Repaired, stats)?;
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

impl<N: Copy, C: Cost, F> AdStar<N, C, F> {
    /// The current path (as [`Replanner::path`], without naming the space type).
    pub fn path(&self) -> &[N] {
        &self.path
    }

    /// The goal of the current plan (as [`Replanner::goal`], without naming the space type).
    pub fn goal(&self) -> Option<N> {
        self.goal
    }
}
