//! [`AnytimeConfig`]: what an anytime driver runs and how it treats its deadline.

use super::{EpsSchedule, PaperSchedule};
use std::sync::Arc;

/// Options of an anytime search (the budget is passed per query; its relative time limit
/// counts from the start of each run).
///
/// ```
/// use adfa_search_core::{AnytimeConfig, EpsList};
/// let cfg = AnytimeConfig::new("2.5,1.5,1".parse::<EpsList>().unwrap())
///     .with_at_least_one_solution(true);
/// assert!(cfg.at_least_one_solution);
/// ```
#[derive(Clone, Debug)]
pub struct AnytimeConfig {
    /// The ε steps (default: the paper's 2.5 → 1.5 → 1).
    pub schedule: Arc<dyn EpsSchedule>,
    /// When true, the first iteration ignores the deadline, so a reachable goal always
    /// yields a solution. It still obeys the expansion limit and the cancel flag (those are
    /// hard limits); later iterations obey the whole budget.
    pub at_least_one_solution: bool,
}

impl Default for AnytimeConfig {
    fn default() -> Self {
        AnytimeConfig::new(PaperSchedule)
    }
}

impl AnytimeConfig {
    /// A configuration running `schedule`, without the at-least-one-solution policy.
    pub fn new(schedule: impl EpsSchedule + 'static) -> Self {
        AnytimeConfig {
            schedule: Arc::new(schedule),
            at_least_one_solution: false,
        }
    }

    /// Sets the at-least-one-solution policy.
    pub fn with_at_least_one_solution(mut self, on: bool) -> Self {
        self.at_least_one_solution = on;
        self
    }
}
