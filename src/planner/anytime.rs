//! The anytime algorithms' improvement list, kept for [`GridPlanner::improvements`]: ARA*
//! (alone or inside the splicing of ADFA*) and AD* wrapped so that each call leaves its
//! improvements in a log the planner reads.
//!
//! [`GridPlanner::improvements`]: super::GridPlanner::improvements

use adfa_search_core::{
    AdStar, AdStarStart, AraStar, DenseSpace, Goal, Heuristic, HeuristicFactory, Improvement,
    PathSearch, Predecessors, ReplanError, ReplanOutcome, Replanner, SearchError, SearchOutcome,
    SearchQuery, SearchStatus,
};
use std::sync::{Arc, Mutex, PoisonError};

/// Shared between the planner and its (boxed) replanner: the improvements of the last call,
/// and whether AD*'s next `plan` runs the whole schedule.
#[derive(Clone, Debug, Default)]
pub(crate) struct Log(Arc<Mutex<LogState>>);

#[derive(Debug, Default)]
struct LogState {
    improvements: Vec<Improvement<f64>>,
    full_schedule: bool,
}

impl Log {
    fn with<R>(&self, f: impl FnOnce(&mut LogState) -> R) -> R {
        f(&mut self.0.lock().unwrap_or_else(PoisonError::into_inner))
    }

    /// The improvements of the last call.
    pub(crate) fn improvements(&self) -> Vec<Improvement<f64>> {
        self.with(|s| s.improvements.clone())
    }

    /// Forgets the improvements (a call of a non-anytime algorithm, or one that failed).
    pub(crate) fn clear(&self) {
        self.with(|s| s.improvements.clear());
    }

    /// Sets whether AD*'s `plan` runs ε down the whole schedule.
    pub(crate) fn set_full_schedule(&self, on: bool) {
        self.with(|s| s.full_schedule = on);
    }

    fn set(&self, list: &[Improvement<f64>]) {
        self.with(|s| {
            s.improvements.clear();
            s.improvements.extend_from_slice(list);
        });
    }

    fn full_schedule(&self) -> bool {
        self.with(|s| s.full_schedule)
    }
}

/// ARA* as a [`PathSearch`] that logs each search's improvements (nodes `N`: cells or
/// poses).
pub(crate) struct LoggedAra<N> {
    ara: AraStar<N, f64>,
    log: Log,
}

impl<N> LoggedAra<N> {
    pub(crate) fn new(ara: AraStar<N, f64>, log: Log) -> Self {
        LoggedAra { ara, log }
    }
}

impl<S, N> PathSearch<S> for LoggedAra<N>
where
    S: DenseSpace<Node = N, Cost = f64>,
    AraStar<N, f64>: PathSearch<S>,
{
    fn search_path<G, H>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, N, G, H>,
        path: &mut Vec<N>,
    ) -> Result<SearchOutcome<N, f64>, SearchError>
    where
        G: Goal<N> + ?Sized,
        H: Heuristic<N, f64>,
    {
        let out = self.ara.search_path(space, query, path);
        self.log.set(self.ara.improvements());
        out
    }
}

/// AD* that logs its improvements; its `plan` runs ε down the whole schedule within the
/// budget when the log says so ([`AdStar::run_anytime`]), one iteration otherwise (nodes
/// `N`, heuristic factory `F`).
pub(crate) struct LoggedAdStar<N, F> {
    ad: AdStar<N, f64, F>,
    log: Log,
}

impl<N, F> LoggedAdStar<N, F> {
    pub(crate) fn new(ad: AdStar<N, f64, F>, log: Log) -> Self {
        LoggedAdStar { ad, log }
    }

    fn log_one(&self, out: &ReplanOutcome<N, f64>) {
        match (out.status, out.cost) {
            (SearchStatus::Found, Some(cost)) => self.log.set(&[Improvement {
                eps: out.bound,
                cost,
                bound: out.bound,
                seconds: out.stats.elapsed.as_secs_f64(),
                expansions: out.stats.expanded,
            }]),
            _ => self.log.clear(),
        }
    }
}

impl<S, N, F> Replanner<S> for LoggedAdStar<N, F>
where
    S: DenseSpace<Node = N, Cost = f64> + Predecessors,
    N: Copy + Eq + core::hash::Hash + core::fmt::Debug,
    F: HeuristicFactory<S>,
{
    fn plan(&mut self, space: &S, start: N, goal: N) -> Result<ReplanOutcome<N, f64>, ReplanError> {
        self.log.clear();
        if !self.log.full_schedule() {
            let out = self.ad.plan(space, start, goal)?;
            self.log_one(&out);
            return Ok(out);
        }
        let budget = self.ad.budget.clone();
        let run = self
            .ad
            .run_anytime(space, AdStarStart::Plan { start, goal }, &budget)?;
        self.log.set(&run.improvements);
        Ok(ReplanOutcome {
            stats: run.stats,
            searches: run.calls,
            ..run.last
        })
    }

    fn update(
        &mut self,
        space: &S,
        robot: N,
        changed: &[N],
    ) -> Result<ReplanOutcome<N, f64>, ReplanError> {
        self.log.clear();
        let out = self.ad.update(space, robot, changed)?;
        self.log_one(&out);
        Ok(out)
    }

    fn path(&self) -> &[N] {
        self.ad.path()
    }

    fn goal(&self) -> Option<N> {
        self.ad.goal()
    }
}
