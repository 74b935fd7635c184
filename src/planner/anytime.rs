//! The anytime algorithms' improvement list, kept for [`GridPlanner::improvements`]: ARA*
//! (alone or inside the splicing of ADFA*) and AD* wrapped so that each call leaves its
//! improvements in a log the planner reads.
//!
//! [`GridPlanner::improvements`]: super::GridPlanner::improvements

use adfa_grid_maps::{Cell, GridDistanceTo};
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

/// ARA* as a [`PathSearch`] that logs each search's improvements.
pub(crate) struct LoggedAra {
    ara: AraStar<Cell, f64>,
    log: Log,
}

impl LoggedAra {
    pub(crate) fn new(ara: AraStar<Cell, f64>, log: Log) -> Self {
        LoggedAra { ara, log }
    }
}

impl<S> PathSearch<S> for LoggedAra
where
    S: DenseSpace<Node = Cell, Cost = f64>,
    AraStar<Cell, f64>: PathSearch<S>,
{
    fn search_path<G, H>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, Cell, G, H>,
        path: &mut Vec<Cell>,
    ) -> Result<SearchOutcome<Cell, f64>, SearchError>
    where
        G: Goal<Cell> + ?Sized,
        H: Heuristic<Cell, f64>,
    {
        let out = self.ara.search_path(space, query, path);
        self.log.set(self.ara.improvements());
        out
    }
}

/// AD* that logs its improvements; its `plan` runs ε down the whole schedule within the
/// budget when the log says so ([`AdStar::run_anytime`]), one iteration otherwise.
pub(crate) struct LoggedAdStar {
    ad: AdStar<Cell, f64, GridDistanceTo>,
    log: Log,
}

impl LoggedAdStar {
    pub(crate) fn new(ad: AdStar<Cell, f64, GridDistanceTo>, log: Log) -> Self {
        LoggedAdStar { ad, log }
    }

    fn log_one(&self, out: &ReplanOutcome<Cell, f64>) {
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

impl<S> Replanner<S> for LoggedAdStar
where
    S: DenseSpace<Node = Cell, Cost = f64> + Predecessors,
    GridDistanceTo: HeuristicFactory<S>,
{
    fn plan(
        &mut self,
        space: &S,
        start: Cell,
        goal: Cell,
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError> {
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
        robot: Cell,
        changed: &[Cell],
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError> {
        self.log.clear();
        let out = self.ad.update(space, robot, changed)?;
        self.log_one(&out);
        Ok(out)
    }

    fn path(&self) -> &[Cell] {
        self.ad.current_path()
    }

    fn goal(&self) -> Option<Cell> {
        Replanner::<S>::goal(&self.ad)
    }
}
