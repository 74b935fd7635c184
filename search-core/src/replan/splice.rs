//! [`Splicing`]: the paper's DA* (DFA* on a space carrying the FA* layer).

use super::marks::Marks;
use super::relay::{MinF, RelayCandidate, RelayPolicy, SecondDifference, TurningRule};
use super::{
    HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner, check_plan, check_update,
};
use crate::{
    BestFirst, Budget, BudgetLimit, Cost, DenseSpace, Heuristic, PathSearch, SearchOutcome,
    SearchQuery, SearchSpace, SearchStats, SearchStatus, Target, costs_agree,
};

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
    crate::space::forward_dense_space!();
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
    /// The goal, the path and the buffers every call reuses (the fields above are settings).
    held: Held<N, C>,
}

/// What a splicing replanner keeps between calls: the goal, the path with its step costs and
/// turning marks, and the scratch buffers of the searches and splices.
#[derive(Debug)]
struct Held<N, C> {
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

impl<N, C> Default for Held<N, C> {
    fn default() -> Self {
        Held {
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
            held: Held::default(),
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
            held: self.held,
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
        &self.held.turning
    }

    /// The current path (as [`Replanner::path`], without naming the space type).
    pub fn path(&self) -> &[N] {
        &self.held.path
    }
}

impl<N: Copy, C, P, R, F, T> Splicing<N, C, P, R, F, T> {
    /// The goal of the current plan (as [`Replanner::goal`], without naming the space type).
    pub fn goal(&self) -> Option<N> {
        self.held.goal
    }
}

/// The work of one call so far: the searches run and their summed counters.
#[derive(Copy, Clone, Debug, Default)]
struct Work {
    stats: SearchStats,
    searches: u32,
}

impl Work {
    /// Counts one more search.
    fn add(&mut self, stats: &SearchStats) {
        self.stats.accumulate(stats);
        self.searches += 1;
    }

    /// An outcome without a path, carrying this work.
    fn outcome<N, C>(self, status: SearchStatus, action: ReplanAction) -> ReplanOutcome<N, C> {
        let mut out = ReplanOutcome::empty(status, action);
        out.stats = self.stats;
        out.searches = self.searches;
        out
    }

    /// The outcome of a successful splice (spliced paths carry no suboptimality bound).
    fn spliced<N, C>(self, target: SpliceTarget, cost: C, relay: N) -> ReplanOutcome<N, C> {
        let mut out = self.outcome(SearchStatus::Found, ReplanAction::Spliced { target });
        out.cost = Some(cost);
        out.relay = Some(relay);
        out
    }
}

/// One `plan`/`update` call: the goal, heuristic and resolved budget shared by every inner
/// search, and the work done so far.
struct Call<'c, N, H> {
    goal: Target<N>,
    heuristic: &'c H,
    budget: &'c Budget,
    work: Work,
}

impl<'c, N: Copy, H> Call<'c, N, H> {
    fn new(goal: N, heuristic: &'c H, budget: &'c Budget) -> Self {
        Call {
            goal: Target(goal),
            heuristic,
            budget,
            work: Work::default(),
        }
    }

    fn goal(&self) -> N {
        self.goal.0
    }

    /// A query from `start` to any node of `goal`, under the call's heuristic and budget.
    fn query<'q, G: ?Sized>(&'q self, start: N, goal: &'q G) -> SearchQuery<'q, N, G, H> {
        SearchQuery::new(start, goal, self.heuristic).within(self.budget)
    }

    /// A query from `start` to the goal.
    fn to_goal(&self, start: N) -> SearchQuery<'_, N, Target<N>, H> {
        self.query(start, &self.goal)
    }
}

/// Where the remaining path is broken (indices into it).
#[derive(Copy, Clone, Debug)]
struct Cut {
    /// The first invalid node (the path's length when only its end is missing).
    first: usize,
    /// The last invalid node: the valid suffix starts after it.
    last: usize,
}

/// The relay point a splice starts from.
#[derive(Copy, Clone, Debug)]
struct Relay<N> {
    /// Its index on the path.
    index: usize,
    /// Its node.
    node: N,
    /// Where the path is broken.
    cut: Cut,
}

/// How one splice attempt ended.
enum Attempt<N, C> {
    /// The call is over with this outcome (spliced, or out of budget with the prefix kept).
    Done(ReplanOutcome<N, C>),
    /// The search proved the goal unreachable from the relay.
    Unreachable,
    /// Nothing usable came out (a piece that did not rejoin, a missing edge): try on.
    Failed,
}

impl<N, C> Held<N, C>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    fn clear_path(&mut self) {
        self.path.clear();
        self.step.clear();
        self.turning.clear();
    }

    /// Drops the travelled prefix up to `robot`, re-basing `g` there (eq. 3); `false` when
    /// the robot is not on the path.
    fn drop_travelled(&mut self, robot: N) -> bool {
        let Some(r) = self.path.iter().position(|&n| n == robot) else {
            return false;
        };
        self.path.drain(..r);
        self.step.drain(..r);
        self.turning.drain(..r);
        self.step[0] = C::zero();
        true
    }

    /// Validates the path on `space`, refreshing the step costs of valid edges: `None` when
    /// nothing is invalid and the path reaches `goal`. A path stopping short of the goal
    /// (kept when an earlier call ran out of budget) is invalid past its end, and has no
    /// suffix to rejoin.
    fn validate<S>(&mut self, space: &S, goal: N, on_cost_increase: bool) -> Option<Cut>
    where
        S: DenseSpace<Node = N, Cost = C>,
    {
        let mut first = None;
        let mut last = 0;
        for i in 1..self.path.len() {
            let ok = space.is_valid_node(self.path[i])
                && match space.edge_cost(self.path[i - 1], self.path[i]) {
                    Some(c) => {
                        let worse = on_cost_increase
                            && c > self.step[i]
                            && !costs_agree(c, self.step[i], 1e-12);
                        if !worse {
                            self.step[i] = c;
                        }
                        !worse
                    }
                    None => false,
                };
            if !ok {
                first.get_or_insert(i);
                last = i;
            }
        }
        let len = self.path.len();
        match first {
            _ if self.path.last() != Some(&goal) => Some(Cut {
                first: first.unwrap_or(len),
                last: len - 1,
            }),
            Some(first) => Some(Cut { first, last }),
            None => None,
        }
    }

    /// Installs the piece (or, with `from_joined`, the joined walk) as the path: cuts loops,
    /// costs every edge and marks the turning points. Returns the cost, or `None` if an edge
    /// is missing.
    fn install<S, H, T>(
        &mut self,
        space: &S,
        heuristic: &H,
        from_joined: bool,
        turning_rule: &T,
    ) -> Option<C>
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
        turning_rule.mark(
            space,
            &self.path,
            &self.g_buf,
            &self.h_buf,
            &mut self.turning,
        );
        Some(g)
    }

    /// The cost of the held path, from the step costs of its last validation.
    fn cost(&self) -> C {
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
        work: Work,
    ) -> ReplanOutcome<N, C> {
        self.path.truncate(nodes);
        self.step.truncate(nodes);
        self.turning.truncate(nodes);
        if let Some(last) = self.turning.last_mut() {
            *last = true; // the end of a kept prefix is where the next search may start
        }
        let complete = self.path.last() == Some(&goal);
        let mut out = work.outcome(
            SearchStatus::BudgetExhausted(limit),
            ReplanAction::KeptPrefix { nodes, complete },
        );
        out.cost = (!self.path.is_empty()).then(|| self.cost());
        out
    }

    /// Accounts for one splice search from `relay`: what ends the attempt unless a path was
    /// found (out of budget: the still-valid prefix is kept).
    fn after_search<H>(
        &mut self,
        o: &SearchOutcome<N, C>,
        call: &mut Call<'_, N, H>,
        relay: &Relay<N>,
    ) -> Option<Attempt<N, C>> {
        call.work.add(&o.stats);
        match o.status {
            SearchStatus::Found => None,
            SearchStatus::NoPath => Some(Attempt::Unreachable),
            SearchStatus::BudgetExhausted(limit) => Some(Attempt::Done(self.keep_prefix(
                relay.cut.first,
                call.goal(),
                limit,
                call.work,
            ))),
        }
    }

    /// Marks the old path's valid suffix (and the goal) with their indices, for
    /// [`SpliceTarget::Rejoin`].
    fn mark_suffix<S: DenseSpace<Node = N>>(&mut self, space: &S, cut: Cut, goal: N) {
        let len = self.path.len();
        self.marks.clear(space.node_bound());
        for j in cut.last + 1..len {
            self.marks.set(space.index(self.path[j]), j as u32);
        }
        self.marks.set(space.index(goal), (len - 1) as u32);
    }

    /// Marks the valid suffix short of the goal and fills `to_go[j]`, the cost from
    /// `path[j]` to the goal along the old path, for [`SpliceTarget::RejoinCheapest`].
    fn mark_shortcuts<S: DenseSpace<Node = N>>(&mut self, space: &S, cut: Cut) {
        let len = self.path.len();
        self.marks.clear(space.node_bound());
        self.to_go.clear();
        self.to_go.resize(len, C::zero());
        let mut acc = C::zero();
        for j in (cut.last + 1..len).rev() {
            self.to_go[j] = acc;
            acc = acc.add_saturating(self.step[j]);
        }
        for j in cut.last + 1..len - 1 {
            self.marks.set(space.index(self.path[j]), j as u32);
        }
    }

    /// Joins the old prefix, the new piece and (when the piece rejoined) the old suffix
    /// into the joined walk; returns where the splice ended, `None` when a rejoin search
    /// ended off the suffix.
    fn join<S>(
        &mut self,
        space: &S,
        relay: &Relay<N>,
        target: SpliceTarget,
        reached: Option<N>,
        goal: N,
    ) -> Option<SpliceTarget>
    where
        S: DenseSpace<Node = N, Cost = C>,
    {
        // Where the old path takes over after the piece: after the node the piece reached
        // (Rejoin), or after the node whose shortcut edge ends the piece (RejoinCheapest,
        // unless the real edge is as cheap: then the piece simply reached the goal).
        let n = self.piece.len();
        let (piece_end, tail_from) = match target {
            SpliceTarget::Goal => (n, None),
            SpliceTarget::Rejoin => {
                let j = self.marks.get(space.index(reached?))? as usize;
                (n, Some(j))
            }
            SpliceTarget::RejoinCheapest => {
                let shortcut = (n >= 2).then(|| self.piece[n - 2]).and_then(|q| {
                    let j = self.marks.get(space.index(q))? as usize;
                    let real = space.edge_cost(q, goal);
                    real.is_none_or(|c| c > self.to_go[j]).then_some(j)
                });
                match shortcut {
                    Some(j) => (n - 1, Some(j)),
                    None => (n, None),
                }
            }
        };
        self.joined.clear();
        self.joined.extend_from_slice(&self.path[..relay.index]);
        self.joined.extend_from_slice(&self.piece[..piece_end]);
        match tail_from {
            Some(j) => {
                self.joined.extend_from_slice(&self.path[j + 1..]);
                Some(SpliceTarget::Rejoin)
            }
            None => Some(SpliceTarget::Goal),
        }
    }
}

impl<N, C, P, R, F, T> Splicing<N, C, P, R, F, T>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    /// A full search from `from` to the goal; installs the result. Out of budget, keeps the
    /// first `keep` nodes of the old path (none when `keep` is 0).
    fn full<S, H>(
        &mut self,
        space: &S,
        from: N,
        call: &mut Call<'_, N, H>,
        keep: usize,
    ) -> Result<ReplanOutcome<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        P: PathSearch<S>,
        H: Heuristic<N, C>,
        T: TurningRule<S>,
    {
        let goal = call.goal();
        if !space.is_valid_node(goal) {
            self.held.clear_path();
            return Ok(call.work.outcome(SearchStatus::NoPath, ReplanAction::Full));
        }
        let o = self
            .search
            .search_path(space, call.to_goal(from), &mut self.held.piece)?;
        call.work.add(&o.stats);
        if let SearchStatus::BudgetExhausted(limit) = o.status {
            return Ok(self.held.keep_prefix(keep, goal, limit, call.work));
        }
        let mut out = call.work.outcome(o.status, ReplanAction::Full);
        if o.status.is_found() {
            let installed = self
                .held
                .install(space, call.heuristic, false, &self.turning_rule);
            if let Some(cost) = installed {
                out.cost = Some(cost);
                out.bound = o.bound;
                return Ok(out);
            }
            // The search reported an edge the space does not confirm: treat as no path.
            out.status = SearchStatus::NoPath;
        }
        self.held.clear_path();
        Ok(out)
    }

    /// Step 4: the relay, picked by the policy among the turning points strictly before the
    /// first invalid node, plus the robot's node.
    fn choose_relay<H>(&mut self, heuristic: &H, cut: Cut) -> Relay<N>
    where
        R: RelayPolicy<C>,
        H: Heuristic<N, C>,
    {
        let held = &mut self.held;
        held.candidates.clear();
        let mut g = C::zero();
        for i in 0..cut.first {
            if i > 0 {
                g = g.add_saturating(held.step[i]);
            }
            if i == 0 || held.turning[i] {
                held.candidates.push(RelayCandidate {
                    index: i,
                    g,
                    h: heuristic.estimate(held.path[i]),
                });
            }
        }
        let index = self
            .policy
            .choose(&held.candidates, cut.first)
            .min(cut.first - 1);
        Relay {
            index,
            node: held.path[index],
            cut,
        }
    }

    /// Installs the joined walk as the spliced path.
    fn install_splice<S, H>(
        &mut self,
        space: &S,
        call: &Call<'_, N, H>,
        relay: &Relay<N>,
        target: SpliceTarget,
    ) -> Attempt<N, C>
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
        T: TurningRule<S>,
    {
        match self
            .held
            .install(space, call.heuristic, true, &self.turning_rule)
        {
            Some(cost) => Attempt::Done(call.work.spliced(target, cost, relay.node)),
            None => Attempt::Failed,
        }
    }

    /// Step 5: a search from the relay to `target` (the goal, the old path's valid suffix,
    /// or the cheaper of the two through [`SuffixShortcut`]), spliced after the old prefix.
    fn splice<S, H>(
        &mut self,
        space: &S,
        call: &mut Call<'_, N, H>,
        relay: &Relay<N>,
        target: SpliceTarget,
    ) -> Result<Attempt<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        P: PathSearch<S> + for<'a> PathSearch<SuffixShortcut<'a, S>>,
        H: Heuristic<N, C>,
        T: TurningRule<S>,
    {
        let held = &mut self.held;
        let from = relay.node;
        let o = match target {
            SpliceTarget::Goal => {
                self.search
                    .search_path(space, call.to_goal(from), &mut held.piece)?
            }
            SpliceTarget::Rejoin => {
                held.mark_suffix(space, relay.cut, call.goal());
                let marks = &held.marks;
                let on_suffix = |n: N| marks.get(space.index(n)).is_some();
                self.search
                    .search_path(space, call.query(from, &on_suffix), &mut held.piece)?
            }
            SpliceTarget::RejoinCheapest => {
                held.mark_shortcuts(space, relay.cut);
                let via = SuffixShortcut {
                    inner: space,
                    marks: &held.marks,
                    to_go: &held.to_go,
                    goal: call.goal(),
                };
                self.search
                    .search_path(&via, call.to_goal(from), &mut held.piece)?
            }
        };
        if let Some(end) = held.after_search(&o, call, relay) {
            return Ok(end);
        }
        Ok(
            match held.join(space, relay, target, o.reached, call.goal()) {
                Some(spliced) => self.install_splice(space, call, relay, spliced),
                None => Attempt::Failed,
            },
        )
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
        check_plan(space, start, goal)?;
        self.held.goal = Some(goal);
        self.held.clear_path();
        let h = self.heuristics.toward(space, goal);
        let budget = self.budget.resolve();
        self.full(space, start, &mut Call::new(goal, &h, &budget), 0)
    }

    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        _changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let goal = check_update(self.held.goal, space, robot)?;
        let budget = self.budget.resolve();
        let h = self.heuristics.toward(space, goal);
        let call = &mut Call::new(goal, &h, &budget);
        // 1. Drop the travelled prefix (re-basing g at the robot, eq. 3).
        if !space.is_valid_node(goal) || !self.held.drop_travelled(robot) {
            return self.full(space, robot, call, 0);
        }
        // 2. Validate on the current map; 3. untouched: keep it.
        let on_cost_increase = self.invalidate_on_cost_increase;
        let Some(cut) = self.held.validate(space, goal, on_cost_increase) else {
            let mut out = ReplanOutcome::empty(SearchStatus::Found, ReplanAction::Kept);
            out.cost = Some(self.held.cost());
            return Ok(out);
        };
        // 4. The relay point.
        let relay = self.choose_relay(&h, cut);
        // 5. Splice: rejoin the old suffix (5a, 5a'), then to the goal (5b) unless the goal
        //    is already proven unreachable from the relay.
        let tried = match self.splice(space, call, &relay, self.target)? {
            Attempt::Failed if self.target != SpliceTarget::Goal => {
                self.splice(space, call, &relay, SpliceTarget::Goal)?
            }
            tried => tried,
        };
        match tried {
            Attempt::Done(out) => Ok(out),
            // 6. Fall back to a full search from the robot (pointless if that is what just
            //    failed).
            Attempt::Unreachable if relay.index == 0 => {
                self.held.clear_path();
                Ok(call.work.outcome(SearchStatus::NoPath, ReplanAction::Full))
            }
            _ => self.full(space, robot, call, cut.first),
        }
    }

    fn path(&self) -> &[S::Node] {
        &self.held.path
    }

    fn goal(&self) -> Option<S::Node> {
        self.held.goal
    }
}
