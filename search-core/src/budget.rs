//! Budgets: when a search must give up.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How often (in expansions) the engine reads the clock and the cancel flag.
pub const CHECK_INTERVAL: u64 = 64;

/// Limits on one search: a wall-clock deadline, a number of expansions and a cancel flag.
///
/// The deadline and the cancel flag are checked every [`CHECK_INTERVAL`] expansions, so a
/// search overruns its deadline by at most that many expansions (microseconds on grids).
///
/// ```
/// use adfa_search_core::Budget;
/// use std::time::Duration;
/// let b = Budget::unlimited().with_time_limit(Duration::from_millis(20)).with_max_expansions(10_000);
/// assert_eq!(b.max_expansions, Some(10_000));
/// ```
#[derive(Clone, Debug, Default)]
pub struct Budget {
    /// Give up at this instant.
    pub deadline: Option<Instant>,
    /// Give up after this many expansions.
    pub max_expansions: Option<u64>,
    /// Give up when this flag becomes true (set from another thread).
    pub cancel: Option<Arc<AtomicBool>>,
}

impl Budget {
    /// No limits.
    pub fn unlimited() -> Self {
        Budget::default()
    }

    /// Adds a deadline `limit` from now (saturating for absurd durations).
    pub fn with_time_limit(mut self, limit: Duration) -> Self {
        let now = Instant::now();
        self.deadline = Some(
            now.checked_add(limit)
                .unwrap_or(now + Duration::from_secs(86_400 * 365)),
        );
        self
    }

    /// Adds an absolute deadline.
    pub fn with_deadline(mut self, deadline: Instant) -> Self {
        self.deadline = Some(deadline);
        self
    }

    /// Adds an expansion limit.
    pub fn with_max_expansions(mut self, n: u64) -> Self {
        self.max_expansions = Some(n);
        self
    }

    /// Adds a cancel flag.
    pub fn with_cancel(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// Whether the clock or cancel flag says stop (the expansion count is checked by the engine).
    #[inline]
    pub fn interrupted(&self) -> Option<BudgetLimit> {
        if let Some(flag) = &self.cancel {
            if flag.load(Ordering::Relaxed) {
                return Some(BudgetLimit::Cancelled);
            }
        }
        if let Some(d) = self.deadline {
            if Instant::now() >= d {
                return Some(BudgetLimit::Deadline);
            }
        }
        None
    }
}

/// Which limit of a [`Budget`] ended a search.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum BudgetLimit {
    /// The wall-clock deadline passed.
    Deadline,
    /// The expansion limit was reached.
    Expansions,
    /// The cancel flag was set.
    Cancelled,
}
