//! [`Splicing`]: the paper's DA* (DFA* on a space carrying the FA* layer).

use super::marks::Marks;
use super::relay::{MinF, RelayCandidate, RelayPolicy, SecondDifference, TurningRule};
use super::{HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner};
use crate::{
    BestFirst, Budget, BudgetLimit, Cost, DenseSpace, Heuristic, PathSearch, SearchSpace,
    SearchStats, SearchStatus, Target, costs_agree,
};
use num_traits::Zero;

/// Where a spliced search from the relay point ends.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash, Default)]
pub enum SpliceTarget {
    /// At the goal (the paper): the new piece replaces the whole rest of the path.
    #[default]
    Goal,
    /// At any node of the old path after its last invalid node (or the goal): the new piece
    /// bridges the blockage and the old path's still-valid suffix is kept. The search stops
    /// at the first suffix node it expands.
    Rejoin,
    /// At the goal, where every node of the old valid suffix may also finish along the old
    /// path at its remaining cost (a search over [`SuffixShortcut`]): the cheapest of "rejoin
    /// somewhere" and "a new way to the goal" within the searched region. Costs a few more
    /// expansions than [`SpliceTarget::Rejoin`] and repairs stale detours of the old suffix
    /// when a cheaper way opened.
    RejoinCheapest,
}

/// A space with extra edges: from every node of the old path's valid suffix straight to the
/// goal, costing the rest of the old path. Used by [`SpliceTarget::RejoinCheapest`]; the
/// shortcut edges are replaced by the old suffix when the path is spliced.
#[derive(Debug)]
pub struct SuffixShortcut<'a, S: SearchSpace> {
    inner: &'a S,
    marks: &'a Marks,
    to_go: &'a [S::Cost],
    goal: S::Node,
}

impl<S: SearchSpace> SuffixShortcut<'_, S> {
    fn shortcut(&self, node: S::Node) -> Option<S::Cost>
    where
        S: DenseSpace,
    {
        let p = self.marks.get(self.inner.index(node))? as usize;
        self.to_go.get(p).copied()
    }
}

impl<S: DenseSpace> SearchSpace for SuffixShortcut<'_, S> {
    type Node = S::Node;
    type Cost = S::Cost;
    #[inline]
    fn successors(&self, node: S::Node, out: &mut Vec<(S::Node, S::Cost)>) {
        self.inner.successors(node, out);
        if let Some(c) = self.shortcut(node) {
            out.push((self.goal, c));
        }
    }
    #[inline]
    fn successors_padded(&self, node: S::Node, out: &mut Vec<(S::Node, S::Cost)>) {
        self.inner.successors_padded(node, out);
        if let Some(c) = self.shortcut(node) {
            out.push((self.goal, c));
        }
    }
    fn edge_cost(&self, from: S::Node, to: S::Node) -> Option<S::Cost> {
        let real = self.inner.edge_cost(from, to);
        let short = if to == self.goal {
            self.shortcut(from)
        } else {
            None
        };
        match (real, short) {
            (Some(a), Some(b)) => Some(if b < a { b } else { a }),
            (a, b) => a.or(b),
        }
    }
    fn is_valid_node(&self, node: S::Node) -> bool {
        self.inner.is_valid_node(node)
    }
}

impl<S: DenseSpace> DenseSpace for SuffixShortcut<'_, S> {
    #[inline(always)]
    fn node_bound(&self) -> usize {
        self.inner.node_bound()
    }
    #[inline(always)]
    fn index(&self, node: S::Node) -> usize {
        self.inner.index(node)
    }
    #[inline(always)]
    fn node(&self, index: usize) -> S::Node {
        self.inner.node(index)
    }
    #[inline(always)]
    fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
        self.inner.prefetch_successors(index, slot)
    }
}

/// Incremental replanning by path splicing (DA*; DFA* when the space carries the FA* layer).
///
/// On every [`update`](Replanner::update):
/// 1. the travelled prefix up to the robot is dropped and `g` re-based at the robot (eq. 3);
/// 2. the remaining path is validated on the current space: a node is invalid when it is no
///    longer a valid node, when the edge entering it is gone, or (by default) when that edge
///    became more expensive;
/// 3. with nothing invalid the path is kept, re-costed, with zero expansions;
/// 4. otherwise the relay candidates are the turning points (eq. 2) strictly before the
///    first invalid node plus the robot's node, and the [`RelayPolicy`] picks one (paper:
///    [`MinF`], eq. 4);
/// 5. the inner [`PathSearch`] runs from the relay to the [`SpliceTarget`] and the result is
///    spliced: old prefix up to the relay, new piece, and for [`SpliceTarget::Rejoin`] the
///    rest of the old suffix. Loops are cut and every edge is re-costed on the current space.
///
/// If the rejoin search fails the goal is tried from the relay (unless the failure already
/// proves the goal unreachable from there), then a full search from the robot. Every path
/// this replanner holds is valid on the space of its last call: connected, through valid
/// nodes, with its cost summed from the space's edge costs. Spliced paths may be suboptimal.
///
/// Budget: [`Splicing::budget`] is resolved once per `plan`/`update` call and shared by
/// every inner search of that call, so a relative limit means "this much per update". When
/// an inner search runs out of budget, the call stops and keeps the longest still-valid
/// prefix of the old path (robot up to the node before the first invalid one), with status
/// `BudgetExhausted` and action [`ReplanAction::KeptPrefix`]; the next update treats a path
/// that stops short of the goal as invalid past its end and searches on from there. A first
/// `plan` that runs out of budget holds an empty path (the engine's partial path to its most
/// promising node is not kept: it may lead into a dead end).
#[derive(Debug)]
pub struct Splicing<N, C, P, R, F, T = SecondDifference> {
    /// The inner search (A* now, the anytime driver for ADFA*).
    pub search: P,
    /// The relay policy.
    pub policy: R,
    /// Builds the heuristic toward the goal (used for the searches and for eq. 2–4).
    pub heuristics: F,
    /// Marks the turning points of a new path: its relay candidates (default: the paper's
    /// eq. 2, [`SecondDifference`]).
    pub turning_rule: T,
    /// Where spliced searches end.
    pub target: SpliceTarget,
    /// Budget of each `plan`/`update` call (resolved when the call starts, shared by its
    /// inner searches).
    pub budget: Budget,
    /// Whether a node whose entering edge became more expensive counts as invalid (default
    /// `true`; with `false` such paths are kept and merely re-costed).
    pub invalidate_on_cost_increase: bool,
    goal: Option<N>,
    path: Vec<N>,
    /// `step[i]`: cost of the edge `path[i-1] → path[i]` when it was last validated; `step[0] = 0`.
    step: Vec<C>,
    turning: Vec<bool>,
    marks: Marks,
    piece: Vec<N>,
    joined: Vec<N>,
    g_buf: Vec<C>,
    h_buf: Vec<C>,
    to_go: Vec<C>,
    candidates: Vec<RelayCandidate<C>>,
}

impl<N: Copy + core::fmt::Debug, C: Cost, F> Splicing<N, C, BestFirst<N, C>, MinF, F> {
    /// DA* as in the paper: A* inside, [`MinF`] relay, splice to the goal.
    pub fn da(heuristics: F) -> Self {
        Splicing::new(BestFirst::astar(), MinF, heuristics)
    }
}

impl<N, C, P, R, F> Splicing<N, C, P, R, F> {
    /// A splicing replanner with the given inner search, relay policy and heuristic factory,
    /// splicing to the goal, without a search budget.
    pub fn new(search: P, policy: R, heuristics: F) -> Self {
        Splicing {
            search,
            policy,
            heuristics,
            turning_rule: SecondDifference,
            target: SpliceTarget::Goal,
            budget: Budget::unlimited(),
            invalidate_on_cost_increase: true,
            goal: None,
            path: Vec::new(),
            step: Vec::new(),
            turning: Vec::new(),
            marks: Marks::default(),
            piece: Vec::new(),
            joined: Vec::new(),
            g_buf: Vec::new(),
            h_buf: Vec::new(),
            to_go: Vec::new(),
            candidates: Vec::new(),
        }
    }
}

impl<N, C, P, R, F, T> Splicing<N, C, P, R, F, T> {
    /// Replaces the rule marking turning points (relay candidates), e.g. a geometric
    /// direction change on roadmaps.
    pub fn with_turning_rule<T2>(self, turning_rule: T2) -> Splicing<N, C, P, R, F, T2> {
        Splicing {
            search: self.search,
            policy: self.policy,
            heuristics: self.heuristics,
            turning_rule,
            target: self.target,
            budget: self.budget,
            invalidate_on_cost_increase: self.invalidate_on_cost_increase,
            goal: self.goal,
            path: self.path,
            step: self.step,
            turning: self.turning,
            marks: self.marks,
            piece: self.piece,
            joined: self.joined,
            g_buf: self.g_buf,
            h_buf: self.h_buf,
            to_go: self.to_go,
            candidates: self.candidates,
        }
    }

    /// Replaces the splice target.
    pub fn with_target(mut self, target: SpliceTarget) -> Self {
        self.target = target;
        self
    }

    /// Replaces the budget of each `plan`/`update` call (a relative time limit is "per
    /// call").
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }

    /// Turning-point marks (eq. 2) of the current path, one per node.
    pub fn turning_marks(&self) -> &[bool] {
        &self.turning
    }
}

/// The outcome of a successful splice (spliced paths carry no suboptimality bound).
fn spliced<N, C>(
    target: SpliceTarget,
    cost: C,
    relay: N,
    stats: SearchStats,
    searches: u32,
) -> ReplanOutcome<N, C> {
    ReplanOutcome {
        status: SearchStatus::Found,
        action: ReplanAction::Spliced { target },
        cost: Some(cost),
        relay: Some(relay),
        bound: f64::INFINITY,
        stats,
        searches,
    }
}

/// Result of validating the remaining path.
struct Validation {
    first_invalid: Option<usize>,
    last_invalid: usize,
}

impl<N, C, P, R, F, T> Splicing<N, C, P, R, F, T>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    fn clear_path(&mut self) {
        self.path.clear();
        self.step.clear();
        self.turning.clear();
    }

    /// Validates the path on `space`, refreshing the step costs of valid edges.
    fn validate<S: DenseSpace<Node = N, Cost = C>>(&mut self, space: &S) -> Validation {
        let mut first_invalid = None;
        let mut last_invalid = 0;
        for i in 1..self.path.len() {
            let ok = if space.is_valid_node(self.path[i]) {
                match space.edge_cost(self.path[i - 1], self.path[i]) {
                    Some(c) => {
                        let worse = self.invalidate_on_cost_increase
                            && c > self.step[i]
                            && !costs_agree(c, self.step[i], 1e-12);
                        if !worse {
                            self.step[i] = c;
                        }
                        !worse
                    }
                    None => false,
                }
            } else {
                false
            };
            if !ok {
                first_invalid.get_or_insert(i);
                last_invalid = i;
            }
        }
        Validation {
            first_invalid,
            last_invalid,
        }
    }

    /// Installs `nodes` (a connected walk on `space`) as the path: cuts loops, costs every
    /// edge and marks the turning points. Returns the cost, or `None` if an edge is missing.
    fn install<S, H>(&mut self, space: &S, heuristic: &H, from_joined: bool) -> Option<C>
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
        T: TurningRule<S>,
    {
        let src = if from_joined {
            core::mem::take(&mut self.joined)
        } else {
            core::mem::take(&mut self.piece)
        };
        // Loop erasure: a node seen again truncates the walk back to its first visit.
        self.marks.clear(space.node_bound());
        self.path.clear();
        for &n in &src {
            let i = space.index(n);
            if let Some(p) = self.marks.get(i) {
                let p = p as usize;
                if p < self.path.len() && self.path[p] == n {
                    self.path.truncate(p + 1);
                    continue;
                }
            }
            self.marks.set(i, self.path.len() as u32);
            self.path.push(n);
        }
        if from_joined {
            self.joined = src;
        } else {
            self.piece = src;
        }
        self.step.clear();
        self.g_buf.clear();
        self.h_buf.clear();
        let mut g = C::zero();
        for (k, &n) in self.path.iter().enumerate() {
            let c = if k == 0 {
                C::zero()
            } else {
                space.edge_cost(self.path[k - 1], n)?
            };
            g = g.add_saturating(c);
            self.step.push(c);
            self.g_buf.push(g);
            self.h_buf.push(heuristic.estimate(n));
        }
        self.turning_rule.mark(
            space,
            &self.path,
            &self.g_buf,
            &self.h_buf,
            &mut self.turning,
        );
        Some(g)
    }

    fn path_cost_now(&self) -> C {
        self.step
            .iter()
            .fold(C::zero(), |g, &c| g.add_saturating(c))
    }

    /// Out of budget: keeps the first `nodes` nodes of the path (its still-valid prefix).
    fn keep_prefix(
        &mut self,
        nodes: usize,
        goal: N,
        limit: BudgetLimit,
        stats: SearchStats,
        searches: u32,
    ) -> ReplanOutcome<N, C> {
        self.path.truncate(nodes);
        self.step.truncate(nodes);
        self.turning.truncate(nodes);
        if let Some(last) = self.turning.last_mut() {
            *last = true; // the end of a kept prefix is where the next search may start
        }
        let mut out = ReplanOutcome::empty(
            SearchStatus::BudgetExhausted(limit),
            ReplanAction::KeptPrefix {
                nodes,
                complete: self.path.last() == Some(&goal),
            },
        );
        out.cost = (!self.path.is_empty()).then(|| self.path_cost_now());
        out.stats = stats;
        out.searches = searches;
        out
    }
}

impl<N, C, P, R, F, T> Splicing<N, C, P, R, F, T>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    /// A full search from `from` to the goal; installs the result. Out of budget, keeps the
    /// first `keep` nodes of the old path (none when `keep` is 0).
    #[allow(clippy::too_many_arguments)]
    fn full<S, H>(
        &mut self,
        space: &S,
        from: N,
        goal: N,
        heuristic: &H,
        budget: &Budget,
        keep: usize,
        mut stats: SearchStats,
        mut searches: u32,
    ) -> Result<ReplanOutcome<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        P: PathSearch<S>,
        H: Heuristic<N, C>,
        T: TurningRule<S>,
    {
        if !space.is_valid_node(goal) {
            self.clear_path();
            return Ok(ReplanOutcome::empty(
                SearchStatus::NoPath,
                ReplanAction::Full,
            ));
        }
        let o = self.search.search_path(
            space,
            from,
            &Target(goal),
            heuristic,
            budget,
            &mut self.piece,
        )?;
        stats.accumulate(&o.stats);
        searches += 1;
        if let SearchStatus::BudgetExhausted(limit) = o.status {
            return Ok(self.keep_prefix(keep, goal, limit, stats, searches));
        }
        let mut out = ReplanOutcome::empty(o.status, ReplanAction::Full);
        out.stats = stats;
        out.searches = searches;
        if o.status.is_found() {
            if let Some(cost) = self.install(space, heuristic, false) {
                out.cost = Some(cost);
                out.bound = o.bound;
                return Ok(out);
            }
        }
        self.clear_path();
        if o.status.is_found() {
            // The search reported an edge the space does not confirm: treat as no path.
            out.status = SearchStatus::NoPath;
        }
        Ok(out)
    }
}

impl<S, P, R, F, T> Replanner<S> for Splicing<S::Node, S::Cost, P, R, F, T>
where
    S: DenseSpace,
    T: TurningRule<S>,
    P: PathSearch<S> + for<'a> PathSearch<SuffixShortcut<'a, S>>,
    R: RelayPolicy<S::Cost>,
    F: HeuristicFactory<S>,
{
    fn plan(
        &mut self,
        space: &S,
        start: S::Node,
        goal: S::Node,
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        if space.index(goal) >= space.node_bound() {
            return Err(ReplanError::InvalidGoal(format!("{goal:?}")));
        }
        if !space.is_valid_node(start) {
            return Err(ReplanError::InvalidRobot(format!("{start:?}")));
        }
        self.goal = Some(goal);
        self.clear_path();
        let h = self.heuristics.toward(space, goal);
        let budget = self.budget.resolve();
        self.full(
            space,
            start,
            goal,
            &h,
            &budget,
            0,
            SearchStats::default(),
            0,
        )
    }

    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        _changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let goal = self.goal.ok_or(ReplanError::NotPlanned)?;
        if !space.is_valid_node(robot) {
            return Err(ReplanError::InvalidRobot(format!("{robot:?}")));
        }
        let budget = self.budget.resolve();
        let h = self.heuristics.toward(space, goal);
        if !space.is_valid_node(goal) {
            let stats = SearchStats::default();
            return self.full(space, robot, goal, &h, &budget, 0, stats, 0);
        }
        // 1. Drop the travelled prefix (re-basing g at the robot, eq. 3).
        let Some(r) = self.path.iter().position(|&n| n == robot) else {
            let stats = SearchStats::default();
            return self.full(space, robot, goal, &h, &budget, 0, stats, 0);
        };
        self.path.drain(..r);
        self.step.drain(..r);
        self.turning.drain(..r);
        self.step[0] = S::Cost::zero();
        // 2. Validate on the current map. A path stopping short of the goal (kept when an
        //    earlier call ran out of budget) is invalid past its end, and has no suffix to
        //    rejoin.
        let reaches_goal = self.path.last() == Some(&goal);
        let mut v = self.validate(space);
        let first = match v.first_invalid {
            Some(first) => first,
            None if reaches_goal => {
                // 3. Untouched: keep it.
                let mut out = ReplanOutcome::empty(SearchStatus::Found, ReplanAction::Kept);
                out.cost = Some(self.path_cost_now());
                return Ok(out);
            }
            None => self.path.len(),
        };
        if !reaches_goal {
            v.last_invalid = self.path.len() - 1;
        }
        // 4. Relay candidates: turning points before the first invalid node, plus the robot.
        self.candidates.clear();
        let mut g = S::Cost::zero();
        for i in 0..first {
            if i > 0 {
                g = g.add_saturating(self.step[i]);
            }
            if i == 0 || self.turning[i] {
                self.candidates.push(RelayCandidate {
                    index: i,
                    g,
                    h: h.estimate(self.path[i]),
                });
            }
        }
        let relay_idx = self.policy.choose(&self.candidates, first).min(first - 1);
        let relay = self.path[relay_idx];
        let mut stats = SearchStats::default();
        let mut searches = 0;
        let mut goal_unreachable_from_relay = false;

        // 5a. Rejoin the valid suffix (which always contains the goal).
        if self.target == SpliceTarget::Rejoin {
            let len = self.path.len();
            self.marks.clear(space.node_bound());
            for j in v.last_invalid + 1..len {
                self.marks.set(space.index(self.path[j]), j as u32);
            }
            self.marks.set(space.index(goal), (len - 1) as u32);
            let o = {
                let marks = &self.marks;
                let on_suffix = |n: S::Node| marks.get(space.index(n)).is_some();
                self.search
                    .search_path(space, relay, &on_suffix, &h, &budget, &mut self.piece)?
            };
            stats.accumulate(&o.stats);
            searches += 1;
            if let SearchStatus::BudgetExhausted(limit) = o.status {
                return Ok(self.keep_prefix(first, goal, limit, stats, searches));
            }
            if o.status.is_found() {
                let join = o
                    .reached
                    .and_then(|q| self.marks.get(space.index(q)))
                    .map(|j| j as usize);
                if let Some(j) = join {
                    self.joined.clear();
                    self.joined.extend_from_slice(&self.path[..relay_idx]);
                    self.joined.extend_from_slice(&self.piece);
                    self.joined.extend_from_slice(&self.path[j + 1..]);
                    if let Some(cost) = self.install(space, &h, true) {
                        return Ok(spliced(SpliceTarget::Rejoin, cost, relay, stats, searches));
                    }
                }
            } else if o.status == SearchStatus::NoPath {
                goal_unreachable_from_relay = true;
            }
        }

        // 5a'. The cheapest of rejoining the valid suffix and a new way to the goal.
        if self.target == SpliceTarget::RejoinCheapest {
            let len = self.path.len();
            self.marks.clear(space.node_bound());
            self.to_go.clear();
            self.to_go.resize(len, S::Cost::zero());
            // to_go[j]: the cost from path[j] to the goal along the old path.
            let mut acc = S::Cost::zero();
            for j in (v.last_invalid + 1..len).rev() {
                self.to_go[j] = acc;
                acc = acc.add_saturating(self.step[j]);
            }
            for j in v.last_invalid + 1..len - 1 {
                self.marks.set(space.index(self.path[j]), j as u32);
            }
            let o = {
                let via = SuffixShortcut {
                    inner: space,
                    marks: &self.marks,
                    to_go: &self.to_go,
                    goal,
                };
                self.search
                    .search_path(&via, relay, &Target(goal), &h, &budget, &mut self.piece)?
            };
            stats.accumulate(&o.stats);
            searches += 1;
            if let SearchStatus::BudgetExhausted(limit) = o.status {
                return Ok(self.keep_prefix(first, goal, limit, stats, searches));
            }
            if o.status.is_found() {
                // Replace a final shortcut edge by the old suffix it stands for.
                let n = self.piece.len();
                let mut tail_from = None;
                if n >= 2 {
                    let q = self.piece[n - 2];
                    if let Some(j) = self.marks.get(space.index(q)) {
                        let j = j as usize;
                        let real = space.edge_cost(q, goal);
                        if real.is_none_or(|c| c > self.to_go[j]) {
                            tail_from = Some(j);
                        }
                    }
                }
                self.joined.clear();
                self.joined.extend_from_slice(&self.path[..relay_idx]);
                match tail_from {
                    Some(j) => {
                        self.joined.extend_from_slice(&self.piece[..n - 1]);
                        self.joined.extend_from_slice(&self.path[j + 1..]);
                    }
                    None => self.joined.extend_from_slice(&self.piece),
                }
                let target = if tail_from.is_some() {
                    SpliceTarget::Rejoin
                } else {
                    SpliceTarget::Goal
                };
                if let Some(cost) = self.install(space, &h, true) {
                    return Ok(spliced(target, cost, relay, stats, searches));
                }
            } else if o.status == SearchStatus::NoPath {
                goal_unreachable_from_relay = true;
            }
        }

        // 5b. Splice to the goal.
        if !goal_unreachable_from_relay {
            let o = self.search.search_path(
                space,
                relay,
                &Target(goal),
                &h,
                &budget,
                &mut self.piece,
            )?;
            stats.accumulate(&o.stats);
            searches += 1;
            if let SearchStatus::BudgetExhausted(limit) = o.status {
                return Ok(self.keep_prefix(first, goal, limit, stats, searches));
            }
            if o.status.is_found() {
                self.joined.clear();
                self.joined.extend_from_slice(&self.path[..relay_idx]);
                self.joined.extend_from_slice(&self.piece);
                if let Some(cost) = self.install(space, &h, true) {
                    return Ok(spliced(SpliceTarget::Goal, cost, relay, stats, searches));
                }
            } else if o.status == SearchStatus::NoPath {
                goal_unreachable_from_relay = true;
            }
        }

        // 6. Fall back to a full search from the robot (pointless if that is what just failed).
        if relay_idx == 0 && goal_unreachable_from_relay {
            self.clear_path();
            let mut out = ReplanOutcome::empty(SearchStatus::NoPath, ReplanAction::Full);
            out.stats = stats;
            out.searches = searches;
            return Ok(out);
        }
        self.full(space, robot, goal, &h, &budget, first, stats, searches)
    }

    fn path(&self) -> &[S::Node] {
        &self.path
    }

    fn goal(&self) -> Option<S::Node> {
        self.goal
    }
}
