//! Budgets: when a search must give up.
//!
//! A time limit is normally **relative**: [`Budget::with_time_limit`] says "this much time per
//! search", and every search (engine query, anytime run, replanner `plan`/`update` call)
//! resolves it against the clock when it starts ([`Budget::resolve`]). One budget can
//! therefore be built once and reused for every update of a walking robot. An **absolute**
//! deadline, the same instant for every search that uses the budget, is available too:
//! [`Budget::with_deadline`]. With both, the earlier one wins.
//!
//! ```
//! use adfa_search_core::Budget;
//! use std::time::{Duration, Instant};
//! let per_update = Budget::unlimited().with_time_limit(Duration::from_millis(20));
//! std::thread::sleep(Duration::from_millis(30));
//! // Built 30 ms ago, still worth 20 ms from the start of the next search.
//! let now = per_update.resolve();
//! assert!(now.interrupted().is_none());
//! assert!(now.deadline_at.unwrap() > Instant::now());
//! // An absolute deadline in the past has passed, however often the budget is reused.
//! let fixed = Budget::unlimited().with_deadline(Instant::now());
//! assert!(fixed.resolve().interrupted().is_some());
//! ```

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How often (in expansions) the engine reads the clock and the cancel flag.
pub const CHECK_INTERVAL: u64 = 64;

/// Limits on one search: a wall-clock limit (relative, resolved when each search starts, or
/// an absolute deadline), a number of expansions and a cancel flag.
///
/// The deadline and the cancel flag are checked every [`CHECK_INTERVAL`] expansions, so a
/// search overruns its deadline by at most that many expansions (microseconds on grids).
///
/// ```
/// use adfa_search_core::Budget;
/// use std::time::Duration;
/// let b = Budget::unlimited().with_time_limit(Duration::from_millis(20)).with_max_expansions(10_000);
/// assert_eq!(b.max_expansions, Some(10_000));
/// assert_eq!(b.time_limit, Some(Duration::from_millis(20)));
/// assert!(b.deadline_at.is_none()); // fixed only when a search starts
/// ```
#[derive(Clone, Debug, Default)]
pub struct Budget {
    /// Give up this long after the search started (resolved by [`Budget::resolve`] when each
    /// search starts).
    pub time_limit: Option<Duration>,
    /// Give up at this absolute instant, whenever the search started.
    pub deadline_at: Option<Instant>,
    /// Give up after this many expansions.
    pub max_expansions: Option<u64>,
    /// Give up when this flag becomes true (set from another thread).
    pub cancel: Option<Arc<AtomicBool>>,
}

/// About a century: what a limit too large for the clock saturates to.
const FOREVER: Duration = Duration::from_secs(86_400 * 365 * 100);

impl Budget {
    /// No limits.
    pub fn unlimited() -> Self {
        Budget::default()
    }

    /// Sets a relative time limit: each search using this budget gives up `limit` after it
    /// started. Replaces an earlier relative limit; an absolute deadline stays (the earlier
    /// of the two wins).
    pub fn with_time_limit(mut self, limit: Duration) -> Self {
        self.time_limit = Some(limit);
        self
    }

    /// Sets an absolute deadline: every search using this budget gives up at `deadline`.
    pub fn with_deadline(mut self, deadline: Instant) -> Self {
        self.deadline_at = Some(deadline);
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

    /// The deadline of a search starting at `start`: the earlier of the absolute deadline
    /// and `start + time_limit` (saturating for absurd limits).
    pub fn deadline_from(&self, start: Instant) -> Option<Instant> {
        let relative = self.time_limit.map(|limit| {
            start
                .checked_add(limit)
                .or_else(|| start.checked_add(FOREVER))
                .unwrap_or(start)
        });
        match (self.deadline_at, relative) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// This budget for a search starting at `start`: the relative limit turned into an
    /// absolute deadline ([`Budget::deadline_from`]); the result has no relative limit, so
    /// resolving it again changes nothing.
    pub fn resolve_at(&self, start: Instant) -> Budget {
        Budget {
            time_limit: None,
            deadline_at: self.deadline_from(start),
            max_expansions: self.max_expansions,
            cancel: self.cancel.clone(),
        }
    }

    /// This budget for a search starting now (see [`Budget::resolve_at`]). Every search and
    /// replanning call resolves its budget once, when it starts.
    pub fn resolve(&self) -> Budget {
        if self.time_limit.is_none() {
            return self.clone();
        }
        self.resolve_at(Instant::now())
    }

    /// Whether the clock or cancel flag says stop (the expansion count is checked by the
    /// engine). Reads the absolute deadline only: a relative limit counts once the budget
    /// is [resolved](Budget::resolve).
    #[inline]
    pub fn interrupted(&self) -> Option<BudgetLimit> {
        if let Some(flag) = &self.cancel {
            if flag.load(Ordering::Relaxed) {
                return Some(BudgetLimit::Cancelled);
            }
        }
        if let Some(d) = self.deadline_at {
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
