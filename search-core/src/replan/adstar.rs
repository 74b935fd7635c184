//! [`AdStar`]: Anytime Dynamic A* (Likhachev, Ferguson, Gordon, Stentz & Thrun, ICAPS 2005).

use super::backward::{Backward, Rules, ordered};
use super::marks::Marks;
use super::{HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner};

use crate::anytime::MAX_SCHEDULE_STEPS;
use crate::{
    Budget, BudgetLimit, Cost, DenseSpace, EpsList, EpsSchedule, Heuristic, Predecessors,
    SearchError, SearchStats, SearchStatus,
};
use std::time::Instant;

/// Mark of a node expanded (over-consistent) in the current iteration.
const CLOSED: u32 = 1;
/// Mark of a closed node that became under-consistent: it may be expanded again.
const REOPENED: u32 = 0;

/// The paper's count of changed nodes in one update from which AD* raises ε back to the
/// first step of its schedule, for [`EpsRaise::ChangedNodes`] (the default was this count
/// before [`EpsRaise::OnOverrun`]).
pub const DEFAULT_SIGNIFICANT_CHANGE: usize = 64;

/// When AD* raises ε back to the first step of its schedule: the paper's "if significant
/// changes were observed" (Fig. 4), made precise. Otherwise ε falls one step per completed
/// iteration and stays at the last.
///
/// A higher ε buys a path sooner at a looser bound, so it pays only when the repairs at the
/// current ε do not fit the time limit. Measured on den602d (`adfa replay --queries 10
/// --seed 7 --time-limit 20ms`): a change lists 14 nodes at the median and 84 at most on
/// the grid, but 43 (median) to 197 on the FA\* obstacle level, which spreads each changed
/// cell to its neighbours' levels. With [`EpsRaise::ChangedNodes`]`(64)` a quarter of the
/// level's updates went back to ε = 2.5 (mean cost ratio 1.0035, against 1.0007 with
/// [`EpsRaise::OnOverrun`]), while every ε = 1 repair fitted in the limit.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum EpsRaise {
    /// When the map changed while an iteration below the first ε was unfinished (the previous
    /// call ran out of its budget): repairs at that ε do not keep up with the limit, so the
    /// next path comes from the first ε. On a still map an unfinished iteration resumes, and
    /// at the first ε it always resumes (so a tight limit still converges). The default.
    #[default]
    OnOverrun,
    /// When one update lists at least this many changed nodes (the paper's count rule; see
    /// [`DEFAULT_SIGNIFICANT_CHANGE`]).
    ChangedNodes(usize),
    /// Never: ε only falls.
    Never,
}

impl EpsRaise {
    /// Whether an update listing `changed` nodes goes back to the first ε, given whether
    /// the previous iteration is `pending` (ran out of budget) at schedule step `step`.
    pub fn raises(self, changed: usize, pending: bool, step: usize) -> bool {
        match self {
            EpsRaise::OnOverrun => pending && step > 0 && changed > 0,
            EpsRaise::ChangedNodes(n) => changed >= n,
            EpsRaise::Never => false,
        }
    }
}

/// AD*: anytime and incremental at once. A backward search from the goal like
/// [`DStarLite`](super::DStarLite) (`g`/`rhs` values repaired after changes, the `km` key
/// modifier), whose over-consistent nodes are ordered with an ε-inflated heuristic, with
/// an INCONS list as in ARA*: every path it returns costs at most ε × the optimum of the
/// current space, and ε falls one step of the schedule per call while the map is still.
///
/// Each [`plan`](Replanner::plan) or [`update`](Replanner::update) call runs one iteration
/// of the paper's main loop (Fig. 4):
/// 1. the changed nodes are repaired (as in D* Lite, see [`Replanner::update`]);
/// 2. when [`AdStar::raise`] says the changes are significant (by default: the map changed
///    while an iteration below the first ε was unfinished, see [`EpsRaise`]), ε goes back
///    to the first step of the schedule; otherwise, when the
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
/// use adfa_search_core::replan::{AdStar, ReplanAction, Replanner};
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
/// // The robot moves and a far change is repaired at ε = 1: the path stays optimal.
/// space.walls.push(19 * 20);
/// let out = ad.update(&space, 1, &[19 * 20]).unwrap();
/// assert_eq!((out.action, out.bound, out.cost), (ReplanAction::Repaired, 1.0, Some(48)));
/// assert_eq!(ad.path().first(), Some(&1));
/// // The wall grows across the path: the repair goes on at ε = 1 (with `fresh_fallback` on,
/// // AD* would plan afresh at ε = 2.5 once the repair outgrew its first plan).
/// space.walls.push(15 * 20 + 10);
/// let out = ad.update(&space, 1, &[15 * 20 + 10]).unwrap();
/// assert_eq!((out.action, out.bound, out.cost), (ReplanAction::Repaired, 1.0, Some(50)));
/// ```
#[derive(Debug)]
pub struct AdStar<N, C: Cost, F> {
    /// Builds the heuristic toward a node.
    pub heuristics: F,
    /// Budget of each `plan`/`update` call.
    pub budget: Budget,
    /// When ε goes back to the first step of the schedule ([`EpsRaise::OnOverrun`] by
    /// default).
    pub raise: EpsRaise,
    /// When set, a call that starts without a complete, still-valid path to the goal (the
    /// first plan, or an update whose changes broke the path) ignores the budget's time
    /// limit and cancel flag until its iteration finds one (as ARA*'s
    /// `with_at_least_one_solution`), so a deadline never leaves the robot without a path to
    /// the goal; the expansion limit still holds. Off by default.
    pub at_least_one_solution: bool,
    /// When set (off by default), an update that starts without a complete, still-valid path
    /// (its changes broke the path) gives up repairing once the repair has expanded as many
    /// nodes as the last fresh plan's first iteration did, and plans afresh from the robot
    /// at the first ε (the paper's "or replan from scratch"): such an update then costs at
    /// most about twice a fresh first iteration. A blockage deep in the search tree raises
    /// every `g` behind it with un-inflated keys, so its repair can cost more than starting
    /// over: on den602d, 25 cells blocked at the middle of a 1079-long optimal path took
    /// 24,336 expansions to repair at ε = 1, where a fresh ε = 2.5 search needs 9,214.
    /// The outcome's action is then [`ReplanAction::Full`]. It is off by default because a
    /// robot pays for it: on den602d (`adfa replay --queries 10 --seed 7`, `adstar`) the
    /// fallback fired 27 times in 6,030 updates at 20 ms per call and raised the updates'
    /// expansions from 498,572 to 796,899 (each fresh plan descends ε again), and under 1 ms
    /// per call, where iterations seldom finish, from about 0.5 M to 14–17 M at a mean cost
    /// ratio of 1.02–1.03 instead of 1.0002. It buys a bounded path sooner after one change deep
    /// in the search tree (den602d's quality profile: bound 1.44 at 5 ms instead of none
    /// before 10 ms).
    pub fresh_fallback: bool,
    /// Expansions of the last fresh plan's first iteration (`None`: none completed yet).
    fresh_expansions: Option<u64>,
    /// The ε values, strictly decreasing, all ≥ 1.
    schedule: Vec<f64>,
    /// Index of the current ε in `schedule`.
    step: usize,
    /// The ε the queue's keys were computed with (`None`: re-key before searching).
    keyed_eps: Option<f64>,
    /// Bound proven for the current path (∞ when there is none or it is only a prefix).
    proven: f64,
    core: Backward<N, C>,
    rules: Inflated,
}

/// AD*'s rules in the shared backward core: the ε-inflated key of over-consistent nodes,
/// CLOSED and INCONS.
#[derive(Debug, Default)]
struct Inflated {
    /// The current ε (kept equal to `schedule[step]`).
    eps: f64,
    /// CLOSED of the current iteration (stamped: emptied in O(1)).
    closed: Marks,
    /// INCONS: closed nodes that became inconsistent (may hold stale entries).
    incons: Vec<u32>,
    in_incons: Vec<bool>,
}

impl<C: Cost> Rules<C> for Inflated {
    const REMOVE_RAISED: bool = true;

    #[inline]
    fn key(&self, g: C, rhs: C, h: C, km: C) -> (C, C) {
        key_of(g, rhs, h, self.eps, km)
    }

    #[inline]
    fn start_unsettled(&self, g: C, rhs: C) -> bool {
        rhs != g
    }

    #[inline]
    fn admit(&mut self, i: usize, under: bool) -> bool {
        if self.closed.get(i) != Some(CLOSED) {
            return true;
        }
        if under {
            // Under-consistent: reopened, so that its `g` (too low now) is raised in this
            // iteration. Float keys may close a node an ulp before the under-consistent
            // node it depends on; deferring it would leave a dead end in the path.
            self.closed.set(i, REOPENED);
            return true;
        }
        if !self.in_incons[i] {
            self.in_incons[i] = true;
            self.incons.push(i as u32);
        }
        false
    }

    #[inline]
    fn settled(&mut self, i: usize) {
        self.closed.set(i, CLOSED);
    }
}

impl<N, C: Cost, F> AdStar<N, C, F> {
    /// AD* with the given heuristic factory and the paper's schedule 2.5, 1.5, 1.
    pub fn new(heuristics: F) -> Self {
        AdStar {
            heuristics,
            budget: Budget::unlimited(),
            raise: EpsRaise::OnOverrun,
            at_least_one_solution: false,
            fresh_fallback: false,
            fresh_expansions: None,
            schedule: vec![2.5, 1.5, 1.0],
            step: 0,
            keyed_eps: None,
            proven: f64::INFINITY,
            core: Backward::default(),
            rules: Inflated {
                eps: 2.5,
                ..Inflated::default()
            },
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
        self.set_step(self.step.min(self.schedule.len() - 1));
        self.keyed_eps = None;
        Ok(self)
    }

    /// Replaces the budget of each `plan`/`update` call.
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }

    /// Sets [`AdStar::at_least_one_solution`].
    pub fn with_at_least_one_solution(mut self, on: bool) -> Self {
        self.at_least_one_solution = on;
        self
    }

    /// Sets [`AdStar::fresh_fallback`].
    pub fn with_fresh_fallback(mut self, on: bool) -> Self {
        self.fresh_fallback = on;
        self
    }

    /// Sets [`AdStar::raise`].
    pub fn with_raise(mut self, raise: EpsRaise) -> Self {
        self.raise = raise;
        self
    }

    /// Raises ε when one update lists at least `nodes` changed nodes
    /// ([`EpsRaise::ChangedNodes`]; `usize::MAX` never raises it).
    pub fn with_significant_change(mut self, nodes: usize) -> Self {
        self.raise = EpsRaise::ChangedNodes(nodes);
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
        self.core.g.get(index).copied()
    }

    /// The current path, as [`Replanner::path`] (without naming the space's type).
    pub fn current_path(&self) -> &[N] {
        &self.core.path
    }

    /// Moves to step `step` of the schedule.
    fn set_step(&mut self, step: usize) {
        self.step = step;
        self.rules.eps = self.schedule[step];
    }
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

impl<N, C, F> AdStar<N, C, F>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    /// Starts an iteration: empties CLOSED and, unless the queue's keys are still valid
    /// lower bounds for this ε (then `km` re-bases them), moves INCONS into OPEN and
    /// re-keys OPEN for the robot's node.
    fn begin_iteration<S, H>(&mut self, space: &S, robot: N, h: &H)
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
    {
        let (core, rules) = (&mut self.core, &mut self.rules);
        let eps = rules.eps;
        // An interrupted iteration at the same ε resumes where it stopped: its CLOSED set
        // and INCONS list stay (only the robot's move re-bases the keys through `km`).
        // Starting a new iteration instead would reopen everything it had closed: on a
        // 400 × 400 grid under a 0.5 ms limit that cost 4.3× the expansions of one
        // uninterrupted iteration, and on den602d under 1–3 ms per call no robot ever got
        // its first path. Every new iteration starts with CLOSED empty, as in the paper.
        let resuming = core.pending && self.keyed_eps == Some(eps);
        if !resuming {
            rules.closed.clear(core.bound);
        }
        let rekey = !resuming && (self.keyed_eps != Some(eps) || !rules.incons.is_empty());
        if !rekey {
            let last = core.last.unwrap_or(robot);
            core.km = core.km.add_saturating(h.estimate(last).weighted(eps));
            core.last = Some(robot);
            return;
        }
        core.km = C::zero();
        core.last = Some(robot);
        for &i in &rules.incons {
            let iu = i as usize;
            rules.in_incons[iu] = false;
            if core.g[iu] != core.rhs[iu] {
                // Any key: the re-keying below sets it.
                core.open.upsert(i, (0, 0));
            }
        }
        rules.incons.clear();
        let (g, rhs, kval) = (&core.g, &core.rhs, &mut core.kval);
        core.open.rekey(|i| {
            let iu = i as usize;
            let k = key_of(g[iu], rhs[iu], h.estimate(space.node(iu)), eps, C::zero());
            kval[iu] = k;
            ordered(k)
        });
        self.keyed_eps = Some(eps);
    }

    /// Runs one iteration (`ComputeOrImprovePath`) from the robot and builds the outcome.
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
        let robot = self.core.start.expect("planned");
        self.begin_iteration(space, robot, h);
        let interrupted = self
            .core
            .repair(space, h, &mut self.rules, budget, &mut stats)?;
        self.core.pending = interrupted.is_some();
        let mut out = match interrupted {
            Some(limit) => self.core.keep_prefix(space, keep, limit, stats),
            None => self.core.finish(space, action, stats, self.epsilon()),
        };
        // The heuristic is admissible toward the robot, so `h(goal)` is a lower bound on the
        // optimum: `cost / h(goal)` is proven too (it is often tighter than ε at the first
        // steps, as ARA*'s `cost / min (g + h)`).
        if let (Some(cost), Some(goal)) = (out.solution(), self.core.goal) {
            let lb = h.estimate(goal);
            out.bound = out
                .bound
                .min(crate::anytime::lower_bound_ratio(cost, Some(lb)))
                .max(1.0);
        }
        self.proven = out.bound;
        Ok(out)
    }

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
        let robot = self.core.start.ok_or(ReplanError::NotPlanned)?;
        self.update(space, robot, &[])
    }
}

impl<N: PartialEq, C: Cost, F> AdStar<N, C, F> {
    /// Whether the held path, of which the first `valid` nodes are still valid, is complete
    /// and valid to the goal.
    fn holds_complete_path(&self, valid: usize) -> bool {
        valid > 0
            && valid == self.core.path.len()
            && self.core.goal.is_some()
            && self.core.path.last() == self.core.goal.as_ref()
    }

    /// The budget of a call: `resolved`, without its clock when
    /// [`AdStar::at_least_one_solution`] is set and the call starts without a complete,
    /// still-valid path to the goal (`valid`: the length of the held path's valid prefix).
    fn call_budget(&self, resolved: Budget, valid: usize) -> Budget {
        if self.at_least_one_solution && !self.holds_complete_path(valid) {
            Budget {
                time_limit: None,
                deadline_at: None,
                cancel: None,
                ..resolved
            }
        } else {
            resolved
        }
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
        let mut out = self.fresh_plan(space, start, goal, budget)?;
        out.stats.elapsed = t0.elapsed();
        Ok(out)
    }

    /// The robot is at `robot` and the nodes in `changed` changed: repairs them (the `rhs`
    /// of each changed node, of its predecessors and of its successors is recomputed, as in
    /// D* Lite), sets ε (raised to the first step when [`AdStar::raise`] says so, else one
    /// step lower when the last iteration completed) and runs one iteration; see
    /// [`AdStar::fresh_fallback`] for when it plans afresh instead.
    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let t0 = Instant::now();
        let budget = self.budget.resolve_at(t0);
        let (goal, keep) = self.core.begin_update(space, robot, changed)?;
        let broken = !self.holds_complete_path(keep);
        let budget = self.call_budget(budget, keep);
        let h = self.heuristics.toward(space, robot);
        let mut stats = SearchStats::default();
        // ε for this iteration (the paper's Fig. 4).
        if self
            .raise
            .raises(changed.len(), self.core.pending, self.step)
        {
            self.set_step(0);
        } else if !self.core.pending {
            self.set_step((self.step + 1).min(self.schedule.len() - 1));
        }
        // Repair the changed edges: `UpdateState` of every affected node. The previous
        // iteration's CLOSED still holds, so a closed node goes to INCONS, as in the paper.
        self.core
            .repair_affected(space, &h, &mut self.rules, &mut stats)?;
        // A broken path whose repair outgrows a fresh plan's first iteration plans afresh.
        let cap = self
            .fresh_expansions
            .filter(|_| self.fresh_fallback && broken)
            .filter(|&c| budget.max_expansions.is_none_or(|m| c < m));
        let repair_budget = match cap {
            Some(c) => Budget {
                max_expansions: Some(c),
                ..budget.clone()
            },
            None => budget.clone(),
        };
        let mut out = self.iterate(
            space,
            &h,
            &repair_budget,
            keep,
            ReplanAction::Repaired,
            stats,
        )?;
        if cap.is_some() && out.status == SearchStatus::BudgetExhausted(BudgetLimit::Expansions) {
            out = self.fall_back(space, robot, goal, budget, out)?;
        }
        out.stats.elapsed = t0.elapsed();
        Ok(out)
    }

    fn path(&self) -> &[S::Node] {
        &self.core.path
    }

    fn goal(&self) -> Option<S::Node> {
        self.core.goal
    }
}

impl<N, C, F> AdStar<N, C, F>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    /// A fresh plan within the resolved `budget`: forgets the search, queues the goal and
    /// runs the first iteration at the first ε.
    fn fresh_plan<S>(
        &mut self,
        space: &S,
        start: N,
        goal: N,
        budget: Budget,
    ) -> Result<ReplanOutcome<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        F: HeuristicFactory<S>,
    {
        self.proven = f64::INFINITY;
        self.fresh_expansions = None;
        self.core.reset(space, start, goal)?;
        let budget = self.call_budget(budget, 0);
        let bound = self.core.bound;
        self.rules.in_incons.clear();
        self.rules.in_incons.resize(bound, false);
        self.rules.incons.clear();
        self.rules.closed.clear(bound);
        self.set_step(0);
        self.keyed_eps = None;
        let h = self.heuristics.toward(space, start);
        let mut stats = SearchStats::default();
        if space.is_valid_node(goal) {
            let gi = space.index(goal);
            self.core
                .update_state(gi, goal, &h, &mut self.rules, &mut stats);
        }
        let out = self.iterate(space, &h, &budget, 0, ReplanAction::Full, stats)?;
        if !self.core.pending {
            self.fresh_expansions = Some(out.stats.expanded);
        }
        Ok(out)
    }

    /// [`AdStar::fresh_fallback`]: the repair of a broken path (outcome `repaired`) ran
    /// into its cap, so the robot plans afresh with what is left of `budget`; the repair's
    /// expansions are counted in the outcome. When that plan runs out of budget too, the
    /// old path's still-valid prefix (which `repaired` kept) is kept.
    fn fall_back<S>(
        &mut self,
        space: &S,
        robot: N,
        goal: N,
        mut budget: Budget,
        repaired: ReplanOutcome<N, C>,
    ) -> Result<ReplanOutcome<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        F: HeuristicFactory<S>,
    {
        let used = repaired.stats;
        budget.max_expansions = budget
            .max_expansions
            .map(|m| m.saturating_sub(used.expanded));
        let prefix = core::mem::take(&mut self.core.path);
        let mut out = self.fresh_plan(space, robot, goal, budget)?;
        if self.core.path.is_empty() && out.status != SearchStatus::NoPath {
            let limit = match out.status {
                SearchStatus::BudgetExhausted(limit) => limit,
                _ => BudgetLimit::Expansions,
            };
            self.core.path = prefix;
            let keep = self.core.path.len();
            let stats = out.stats;
            out = self.core.keep_prefix(space, keep, limit, stats);
        }
        out.stats.expanded += used.expanded;
        out.stats.generated += used.generated;
        Ok(out)
    }
}

impl<N: Copy, C: Cost, F> AdStar<N, C, F> {
    /// The current path (as [`Replanner::path`], without naming the space type).
    pub fn path(&self) -> &[N] {
        &self.core.path
    }

    /// The goal of the current plan (as [`Replanner::goal`], without naming the space type).
    pub fn goal(&self) -> Option<N> {
        self.core.goal
    }
}
