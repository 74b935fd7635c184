//! [`AdStar::run_anytime`]: AD* as an anytime search for one query, its iterations timed.

use super::{AdStar, HeuristicFactory, ReplanError, ReplanOutcome, Replanner};
use crate::{Budget, Cost, DenseSpace, Improvement, Predecessors, SearchStats, SearchStatus};
use std::time::Instant;

/// How an anytime AD* run starts.
#[derive(Copy, Clone, PartialEq, Eq, Debug)]
pub enum AdStarStart<'a, N> {
    /// A fresh [`plan`](Replanner::plan): every earlier search is forgotten.
    Plan {
        /// The robot's node.
        start: N,
        /// The goal.
        goal: N,
    },
    /// An [`update`](Replanner::update) of the previous search: the robot is at `robot`
    /// and the nodes in `changed` changed.
    Update {
        /// The robot's node.
        robot: N,
        /// The changed nodes.
        changed: &'a [N],
    },
}

/// What [`AdStar::run_anytime`] returns.
#[derive(Clone, PartialEq, Debug)]
pub struct AdStarRun<N, C> {
    /// One entry per completed iteration that found a path (the first call's included):
    /// `eps` and `bound` are the iteration's ε, `cost` the lowest cost so far (a later
    /// iteration at a smaller ε may return a costlier path than an earlier one; the
    /// earlier is then still within the later bound), `seconds` and `expansions` count
    /// from the start of the run.
    pub improvements: Vec<Improvement<C>>,
    /// The outcome of the last call (its path is [`Replanner::path`]).
    pub last: ReplanOutcome<N, C>,
    /// Counters summed over every call of the run; `elapsed` is the run's time.
    pub stats: SearchStats,
    /// Number of calls (`plan`/`update` and [`improve`](AdStar::improve) steps).
    pub calls: u32,
}

impl<N, C, F> AdStar<N, C, F>
where
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    C: Cost,
{
    /// Runs AD* as an anytime search within `budget` (resolved once, when the run starts:
    /// a relative time limit covers the whole run, the expansion limit counts every call):
    /// `first` (a plan or an update), then [`improve`](AdStar::improve) steps until an
    /// iteration at the schedule's last ε has completed, the goal is unreachable, or the
    /// budget ends an iteration. [`AdStar::budget`] is restored afterwards.
    ///
    /// ```
    /// use adfa_search_core::replan::{AdStar, AdStarStart, Replanner};
    /// use adfa_search_core::{Budget, DenseSpace, Predecessors, SearchSpace};
    /// /// A corridor 0..50 of unit steps.
    /// struct Line;
    /// impl SearchSpace for Line {
    ///     type Node = usize;
    ///     type Cost = u32;
    ///     fn successors(&self, n: usize, out: &mut Vec<(usize, u32)>) {
    ///         if n > 0 { out.push((n - 1, 1)) }
    ///         if n < 49 { out.push((n + 1, 1)) }
    ///     }
    /// }
    /// impl DenseSpace for Line {
    ///     fn node_bound(&self) -> usize { 50 }
    ///     fn index(&self, n: usize) -> usize { n }
    ///     fn node(&self, i: usize) -> usize { i }
    /// }
    /// impl Predecessors for Line {
    ///     fn predecessors(&self, n: usize, out: &mut Vec<(usize, u32)>) { self.successors(n, out) }
    /// }
    /// let h = |_: &Line, t: usize| move |n: usize| n.abs_diff(t) as u32;
    /// let mut ad = AdStar::new(h);
    /// let run = ad
    ///     .run_anytime(&Line, AdStarStart::Plan { start: 0, goal: 49 }, &Budget::unlimited())
    ///     .unwrap();
    /// let eps: Vec<f64> = run.improvements.iter().map(|i| i.eps).collect();
    /// assert_eq!(eps, [2.5, 1.5, 1.0]); // one iteration per ε of the schedule
    /// // The corridor's first path is already optimal, and `cost / h` proves it.
    /// assert!(run.improvements.iter().all(|i| i.bound == 1.0));
    /// assert_eq!((run.last.cost, run.calls), (Some(49), 3));
    /// ```
    ///
    /// # Errors
    /// As [`Replanner::plan`] and [`Replanner::update`].
    pub fn run_anytime<S>(
        &mut self,
        space: &S,
        first: AdStarStart<'_, N>,
        budget: &Budget,
    ) -> Result<AdStarRun<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        F: HeuristicFactory<S>,
    {
        let t0 = Instant::now();
        let run_budget = budget.resolve_at(t0);
        let saved = core::mem::replace(&mut self.budget, run_budget.clone());
        let result = self.timed_iterations(space, first, &run_budget, t0);
        self.budget = saved;
        result
    }

    fn timed_iterations<S>(
        &mut self,
        space: &S,
        first: AdStarStart<'_, N>,
        run_budget: &Budget,
        t0: Instant,
    ) -> Result<AdStarRun<N, C>, ReplanError>
    where
        S: DenseSpace<Node = N, Cost = C> + Predecessors,
        F: HeuristicFactory<S>,
    {
        let last_eps = *self.schedule().last().expect("a schedule has a step");
        let mut out = match first {
            AdStarStart::Plan { start, goal } => self.plan(space, start, goal)?,
            AdStarStart::Update { robot, changed } => self.update(space, robot, changed)?,
        };
        let mut improvements: Vec<Improvement<C>> = Vec::new();
        let mut stats = SearchStats::default();
        let mut calls = 1;
        loop {
            stats.expanded += out.stats.expanded;
            stats.generated += out.stats.generated;
            let found = out.status == SearchStatus::Found;
            if let (true, Some(cost)) = (found, out.cost) {
                let best = improvements
                    .last()
                    .map_or(cost, |i| if i.cost < cost { i.cost } else { cost });
                improvements.push(Improvement {
                    eps: self.epsilon(),
                    cost: best,
                    bound: out.bound,
                    seconds: t0.elapsed().as_secs_f64(),
                    expansions: stats.expanded,
                });
            }
            if !found || self.epsilon() <= last_eps {
                break;
            }
            if let Some(m) = run_budget.max_expansions {
                self.budget.max_expansions = Some(m.saturating_sub(stats.expanded));
            }
            out = self.improve(space)?;
            calls += 1;
        }
        stats.elapsed = t0.elapsed();
        Ok(AdStarRun {
            improvements,
            last: out,
            stats,
            calls,
        })
    }
}
