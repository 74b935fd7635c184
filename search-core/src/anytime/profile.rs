//! [`QualityProfile`]: an anytime search's best-so-far cost and proven bound at given
//! instants of one query (1, 2, 5, 10, 20 and 50 ms by default).
//!
//! A profile is read off the [`Improvement`] list of a run: at each instant, the best cost
//! found so far and the tightest bound proven so far. Both are proven together: if a later
//! iteration proves `cost' ≤ b·optimal`, every cheaper earlier path is within `b` too. Run
//! the search once with the last instant as its time limit ([`profile_anytime`] does that
//! for an [`AnytimeSearch`]; [`AdStar::run_anytime`](crate::AdStar::run_anytime) records
//! AD*'s iterations the same way) and sample the list.

use super::{AnytimeSearch, Improvement};
use crate::{Budget, Cost, DenseSpace, Goal, Heuristic, SearchError};
use std::time::Duration;

/// The instants of the default profile, in milliseconds.
pub const DEFAULT_PROFILE_MS: [u64; 6] = [1, 2, 5, 10, 20, 50];

/// The default profile instants: 1, 2, 5, 10, 20 and 50 ms.
pub fn default_instants() -> Vec<Duration> {
    DEFAULT_PROFILE_MS
        .iter()
        .map(|&ms| Duration::from_millis(ms))
        .collect()
}

/// The state of an anytime run at one instant.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct ProfilePoint<C> {
    /// Time since the query started.
    pub at: Duration,
    /// The best cost found by then (`None`: no solution yet).
    pub cost: Option<C>,
    /// The tightest bound proven by then (`cost ≤ bound × optimal`; ∞ without a solution).
    pub bound: f64,
    /// Expansions when the solution of `cost` or `bound`, whichever came last, was reported
    /// (0 without a solution).
    pub expansions: u64,
}

/// Best-so-far cost and proven bound of one anytime query at a list of instants.
///
/// ```
/// use adfa_search_core::{Improvement, QualityProfile};
/// use std::time::Duration;
/// let imp = |cost: u32, bound: f64, ms: f64| Improvement {
///     eps: bound, cost, bound, seconds: ms / 1e3, expansions: 0,
/// };
/// let list = [imp(30, 2.5, 0.5), imp(24, 1.5, 3.0), imp(20, 1.0, 30.0)];
/// let ms = |m| Duration::from_millis(m);
/// let p = QualityProfile::from_improvements(&list, &[ms(1), ms(2), ms(5), ms(50)]);
/// let at = |i: usize| (p.points[i].cost, p.points[i].bound);
/// assert_eq!([at(0), at(1), at(2), at(3)], [(Some(30), 2.5), (Some(30), 2.5), (Some(24), 1.5), (Some(20), 1.0)]);
/// assert_eq!(p.at(ms(5)).unwrap().cost, Some(24));
/// ```
#[derive(Clone, PartialEq, Debug)]
pub struct QualityProfile<C> {
    /// One point per instant, in the order of the instants given.
    pub points: Vec<ProfilePoint<C>>,
    /// The improvements the profile was read from.
    pub improvements: Vec<Improvement<C>>,
}

impl<C: Cost> QualityProfile<C> {
    /// The profile of a run that reported `improvements` (seconds since the query started),
    /// sampled at `instants`: at each, the lowest cost and the lowest bound among the
    /// improvements reported by then.
    pub fn from_improvements(improvements: &[Improvement<C>], instants: &[Duration]) -> Self {
        let points = instants
            .iter()
            .map(|&at| {
                let mut point = ProfilePoint {
                    at,
                    cost: None,
                    bound: f64::INFINITY,
                    expansions: 0,
                };
                for imp in improvements
                    .iter()
                    .filter(|i| i.seconds <= at.as_secs_f64())
                {
                    let cheaper = point.cost.is_none_or(|c| imp.cost < c);
                    if cheaper {
                        point.cost = Some(imp.cost);
                    }
                    if cheaper || imp.bound < point.bound {
                        point.bound = point.bound.min(imp.bound);
                        point.expansions = imp.expansions;
                    }
                }
                point
            })
            .collect();
        QualityProfile {
            points,
            improvements: improvements.to_vec(),
        }
    }

    /// The point at `instant`, if it is one of the profile's instants.
    pub fn at(&self, instant: Duration) -> Option<&ProfilePoint<C>> {
        self.points.iter().find(|p| p.at == instant)
    }
}

/// Runs `search` once from `start` to `goal` with the last (largest) of `instants` as its
/// time limit (replacing `budget`'s relative limit; its deadline, expansion limit and cancel
/// flag stay), and returns its profile at `instants`.
///
/// # Errors
/// As [`AnytimeSearch::search_anytime`].
pub fn profile_anytime<S, A, G, H>(
    search: &mut A,
    space: &S,
    start: S::Node,
    goal: &G,
    heuristic: &H,
    budget: &Budget,
    instants: &[Duration],
) -> Result<QualityProfile<S::Cost>, SearchError>
where
    S: DenseSpace,
    A: AnytimeSearch<S>,
    G: Goal<S::Node> + ?Sized,
    H: Heuristic<S::Node, S::Cost>,
{
    let horizon = instants.iter().copied().max().unwrap_or_default();
    let budget = budget.clone().with_time_limit(horizon);
    let mut path = Vec::new();
    let query = crate::SearchQuery::new(start, goal, heuristic).within(&budget);
    search.search_anytime(space, query, &mut path, |_, _| {})?;
    Ok(QualityProfile::from_improvements(
        search.improvements(),
        instants,
    ))
}
