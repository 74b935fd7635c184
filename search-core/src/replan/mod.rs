//! Incremental replanning: plan once, then follow the robot and the map changes.
//!
//! A [`Replanner`] owns the current path and whatever search state it keeps between calls,
//! but never a borrow of the space: the caller passes the space to every call, mutating the
//! map (grid, cost layer) in between.
//!
//! - [`Splicing`]: the paper's DA* (and DFA* when the space carries the FA* cost layer): keep
//!   the old path, validate it on the new map, pick a relay point by a [`RelayPolicy`], search
//!   only from there (to the goal or back onto the old path's valid suffix) and splice. Generic
//!   over the inner [`PathSearch`](crate::PathSearch), so the anytime driver plugs in too.
//! - [`DStarLite`]: Koenig & Likhachev's optimal incremental search (backward, with the `km`
//!   key modifier), on flat arrays.
//! - [`AdStar`]: Anytime Dynamic A* (Likhachev et al. 2005): D* Lite's backward repair
//!   with an ε-inflated heuristic and ARA*'s INCONS list. One iteration per call; ε falls one
//!   step of its schedule per call while the map is still ([`AdStar::improve`]) and is
//!   raised again after a significant change; every path carries its proven bound
//!   ([`ReplanOutcome::bound`] = ε of the completed iteration). At ε = 1 it is D* Lite (the
//!   `km` modifier re-bases its queue; no re-keying), and on the first plan at ε = 2.5 it
//!   expands far fewer nodes (measured in `tests/replan_adstar.rs`,
//!   `expansions_against_dstar_lite`).
//! - [`FromScratch`]: a fresh search from the robot every time, the honest reference.
//!
//! Budgets: each replanner holds a [`Budget`](crate::Budget) that is resolved when each
//! `plan`/`update` call starts and shared by every inner search of the call, so a relative
//! [`with_time_limit`](crate::Budget::with_time_limit) is a per-update limit (an absolute
//! [`with_deadline`](crate::Budget::with_deadline) is the same instant for every call). A
//! call that runs out of budget never throws away a path it still has: it keeps the longest
//! still-valid prefix of the old path ([`ReplanAction::KeptPrefix`], status
//! `BudgetExhausted`), and the next update continues from its end.
//!
//! ```
//! use adfa_search_core::replan::{FromScratch, Replanner, Splicing};
//! use adfa_search_core::{DenseSpace, SearchSpace};
//! /// A corridor 0..10; nodes in `blocked` are walls.
//! struct Corridor { blocked: Vec<usize> }
//! impl SearchSpace for Corridor {
//!     type Node = usize;
//!     type Cost = u32;
//!     fn successors(&self, n: usize, out: &mut Vec<(usize, u32)>) {
//!         for m in [n.wrapping_sub(1), n + 1] {
//!             if m < 10 && !self.blocked.contains(&m) { out.push((m, 1)); }
//!         }
//!     }
//!     fn is_valid_node(&self, n: usize) -> bool { n < 10 && !self.blocked.contains(&n) }
//! }
//! impl DenseSpace for Corridor {
//!     fn node_bound(&self) -> usize { 10 }
//!     fn index(&self, n: usize) -> usize { n }
//!     fn node(&self, i: usize) -> usize { i }
//! }
//! let h = |_: &Corridor, goal: usize| move |n: usize| goal.abs_diff(n) as u32;
//! let mut space = Corridor { blocked: vec![] };
//! let mut da = Splicing::da(h);
//! let first = da.plan(&space, 0, 9).unwrap();
//! assert_eq!(first.cost, Some(9));
//! // The robot walks to 3; a wall appears behind it: the path ahead is untouched.
//! space.blocked.push(1);
//! let again = da.update(&space, 3, &[1]).unwrap();
//! assert_eq!((again.cost, again.stats.expanded), (Some(6), 0));
//! assert_eq!(da.path().first(), Some(&3));
//! // A wall ahead cuts the corridor: no path any more.
//! space.blocked.push(6);
//! assert!(da.update(&space, 3, &[6]).unwrap().cost.is_none());
//! let mut astar = FromScratch::astar(h);
//! assert!(astar.plan(&space, 3, 9).unwrap().cost.is_none());
//!
//! // Out of time: a wall ahead cannot be searched around in a zero per-update limit, so the
//! // still-valid prefix of the path is kept (the robot keeps its plan up to the wall).
//! use adfa_search_core::replan::ReplanAction;
//! use adfa_search_core::{Budget, SearchStatus};
//! use std::time::Duration;
//! space.blocked.clear();
//! let mut da = Splicing::da(h);
//! da.plan(&space, 0, 9).unwrap();
//! da.budget = Budget::unlimited().with_time_limit(Duration::ZERO);
//! space.blocked.push(6);
//! let late = da.update(&space, 0, &[6]).unwrap();
//! assert!(matches!(late.status, SearchStatus::BudgetExhausted(_)));
//! assert_eq!(late.action, ReplanAction::KeptPrefix { nodes: 6, complete: false });
//! assert_eq!((da.path(), late.solution()), (&[0, 1, 2, 3, 4, 5][..], None));
//! // With time again (and the wall gone), the next update searches on from there.
//! da.budget = Budget::unlimited().with_time_limit(Duration::from_secs(1));
//! space.blocked.clear();
//! assert_eq!(da.update(&space, 2, &[6]).unwrap().solution(), Some(7));
//! ```

mod adstar;
mod adstar_run;
mod backward;
mod dstar_lite;
mod keyed_heap;
mod marks;
mod relay;
mod scratch;
mod splice;

pub use adstar::{AdStar, DEFAULT_SIGNIFICANT_CHANGE, EpsRaise};
pub use adstar_run::{AdStarRun, AdStarStart};
pub use dstar_lite::DStarLite;
pub use relay::{
    LastBefore, MinF, RelayCandidate, RelayPolicy, RelayRule, SecondDifference, TurningRule,
    turning_points,
};
pub use scratch::FromScratch;
pub use splice::{SpliceTarget, Splicing, SuffixShortcut};

use crate::{DenseSpace, Heuristic, SearchError, SearchSpace, SearchStats, SearchStatus};
use thiserror::Error;

/// Checks the arguments of [`Replanner::plan`]: the goal inside the space, the start a valid
/// node.
pub(crate) fn check_plan<S: DenseSpace>(
    space: &S,
    start: S::Node,
    goal: S::Node,
) -> Result<(), ReplanError> {
    if space.index(goal) >= space.node_bound() {
        return Err(ReplanError::InvalidGoal(format!("{goal:?}")));
    }
    check_robot(space, start)
}

/// Checks the robot's node: inside the space and valid.
pub(crate) fn check_robot<S: DenseSpace>(space: &S, robot: S::Node) -> Result<(), ReplanError> {
    if space.index(robot) >= space.node_bound() || !space.is_valid_node(robot) {
        return Err(ReplanError::InvalidRobot(format!("{robot:?}")));
    }
    Ok(())
}

/// Checks the arguments of [`Replanner::update`] (planned, the robot valid) and returns the
/// goal.
pub(crate) fn check_update<S: DenseSpace>(
    goal: Option<S::Node>,
    space: &S,
    robot: S::Node,
) -> Result<S::Node, ReplanError> {
    let goal = goal.ok_or(ReplanError::NotPlanned)?;
    check_robot(space, robot)?;
    Ok(goal)
}

/// Builds the heuristic toward a node: the goal for forward searches, the robot's cell for
/// D* Lite's backward search (which therefore needs a symmetric estimate, as every grid
/// metric is).
///
/// Implemented for closures and functions `Fn(&S, S::Node) -> H` whose heuristic owns its
/// data (grid metrics copy a few numbers). A heuristic that borrows the space (node
/// positions of a roadmap or a petgraph graph) needs the lifetime, so implement the trait on
/// a small type instead:
///
/// ```
/// use adfa_search_core::{DenseSpace, Heuristic, HeuristicFactory, SearchSpace};
/// /// Nodes on a line at the given positions, each linked to the next.
/// struct Line { x: Vec<f64> }
/// impl SearchSpace for Line {
///     type Node = usize;
///     type Cost = f64;
///     fn successors(&self, n: usize, out: &mut Vec<(usize, f64)>) {
///         if n + 1 < self.x.len() { out.push((n + 1, self.x[n + 1] - self.x[n])); }
///     }
/// }
/// /// Distance to the target, reading positions from the space.
/// struct ToTarget<'s> { x: &'s [f64], target: f64 }
/// impl Heuristic<usize, f64> for ToTarget<'_> {
///     fn estimate(&self, n: usize) -> f64 { (self.target - self.x[n]).abs() }
/// }
/// struct Distance;
/// impl HeuristicFactory<Line> for Distance {
///     type Heuristic<'s> = ToTarget<'s>;
///     fn toward<'s>(&self, line: &'s Line, target: usize) -> ToTarget<'s> {
///         ToTarget { x: &line.x, target: line.x[target] }
///     }
/// }
/// let line = Line { x: vec![0.0, 1.5, 4.0] };
/// assert_eq!(Distance.toward(&line, 2).estimate(0), 4.0);
/// ```
pub trait HeuristicFactory<S: SearchSpace> {
    /// The heuristic built; it may borrow the space.
    type Heuristic<'s>: Heuristic<S::Node, S::Cost>
    where
        S: 's;
    /// An admissible, consistent estimate of the cost between each node and `target`.
    fn toward<'s>(&self, space: &'s S, target: S::Node) -> Self::Heuristic<'s>;
}

impl<S, H, F> HeuristicFactory<S> for F
where
    S: SearchSpace,
    H: Heuristic<S::Node, S::Cost>,
    F: Fn(&S, S::Node) -> H,
{
    type Heuristic<'s>
        = H
    where
        S: 's;
    #[inline]
    fn toward(&self, space: &S, target: S::Node) -> H {
        self(space, target)
    }
}

/// What a replanning call did to the path.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum ReplanAction {
    /// The old path was still valid on the new map: kept (re-costed), zero expansions.
    Kept,
    /// A new piece was searched from a relay point and spliced into the old path.
    Spliced {
        /// Where the spliced search ended: back on the old path or at the goal.
        target: SpliceTarget,
    },
    /// A full search from the robot (first plan, from-scratch replanning, or a fallback).
    Full,
    /// Incremental repair of kept search state (D* Lite).
    Repaired,
    /// The call ran out of budget (status `BudgetExhausted`): the longest still-valid prefix
    /// of the old path was kept, from the robot up to the node before its first invalid
    /// node (the whole old path when nothing on it became invalid). The next update
    /// continues from there.
    KeptPrefix {
        /// Nodes kept, the robot's included (0: there was nothing to keep).
        nodes: usize,
        /// Whether the kept path still reaches the goal (the whole old path was valid).
        complete: bool,
    },
}

/// What one [`Replanner::plan`] or [`Replanner::update`] call returns.
#[derive(Clone, PartialEq, Debug)]
pub struct ReplanOutcome<N, C> {
    /// `Found` when [`Replanner::path`] leads from the robot to the goal; `NoPath` when the
    /// goal is unreachable (the path is then empty); `BudgetExhausted` when the budget of
    /// the call ended first: the action is then [`ReplanAction::KeptPrefix`] and the path
    /// is the old path's still-valid prefix (empty when there was none, e.g. on the first
    /// plan). [`ReplanOutcome::solution`] says whether the path reaches the goal.
    pub status: SearchStatus,
    /// What was done.
    pub action: ReplanAction,
    /// Cost of [`Replanner::path`] on the current space, when there is a path.
    pub cost: Option<C>,
    /// The relay point the splice started from (splicing replanners only).
    pub relay: Option<N>,
    /// Suboptimality bound proven for the path (`cost ≤ bound × optimal`): 1 for optimal
    /// searches, ε for weighted ones, `f64::INFINITY` for kept or spliced paths.
    pub bound: f64,
    /// Counters summed over every search of this call (vertex expansions for D* Lite).
    pub stats: SearchStats,
    /// Number of searches run by this call (0 for a kept path).
    pub searches: u32,
}

impl<N, C: Copy> ReplanOutcome<N, C> {
    /// The cost of [`Replanner::path`] when it leads to the goal, `None` otherwise (no path,
    /// or only a prefix kept when the budget ran out).
    pub fn solution(&self) -> Option<C> {
        let complete = match (self.status, self.action) {
            (SearchStatus::Found, _) => true,
            (_, ReplanAction::KeptPrefix { complete, .. }) => complete,
            _ => false,
        };
        if complete { self.cost } else { None }
    }
}

impl<N, C> ReplanOutcome<N, C> {
    /// An outcome with no path and no work done.
    pub(crate) fn empty(status: SearchStatus, action: ReplanAction) -> Self {
        ReplanOutcome {
            status,
            action,
            cost: None,
            relay: None,
            bound: f64::INFINITY,
            stats: SearchStats::default(),
            searches: 0,
        }
    }
}

/// What can go wrong while replanning.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ReplanError {
    /// [`Replanner::update`] was called before [`Replanner::plan`].
    #[error("update called before plan: there is no goal yet")]
    NotPlanned,
    /// The robot's node is not a valid node of the space.
    #[error("robot node {0} is not a valid node of the space")]
    InvalidRobot(String),
    /// The goal node is outside the space.
    #[error("goal node {0} is outside the space")]
    InvalidGoal(String),
    /// The space's node bound changed between calls (it must stay fixed for one plan).
    #[error("the space's node bound changed from {planned} to {now} since planning")]
    BoundChanged {
        /// Bound when planning.
        planned: usize,
        /// Bound now.
        now: usize,
    },
    /// An error of an inner search.
    #[error(transparent)]
    Search(#[from] SearchError),
}

/// An incremental planner: [`plan`](Replanner::plan) once, then
/// [`update`](Replanner::update) with the robot's position and the nodes whose passability or
/// entry cost changed since the last call.
///
/// `changed` lists nodes whose validity or entry cost changed; every edge incident to such a
/// node may have changed, and on grids so may the diagonal moves passing its corners (edges
/// between two neighbours of a changed node). Replanners that validate their path against the
/// space (splicing, from scratch) may ignore it; D* Lite relies on it.
pub trait Replanner<S: SearchSpace> {
    /// Plans from `start` to `goal`, forgetting any earlier plan.
    ///
    /// # Errors
    /// [`ReplanError::InvalidRobot`] for an invalid start, and errors of the inner search.
    fn plan(
        &mut self,
        space: &S,
        start: S::Node,
        goal: S::Node,
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError>;

    /// The robot is now at `robot` and the nodes in `changed` changed: returns the new path's
    /// outcome. The path is then [`Replanner::path`], starting at `robot`.
    ///
    /// # Errors
    /// [`ReplanError::NotPlanned`] before the first plan, [`ReplanError::InvalidRobot`] when the
    /// robot's node is invalid, and errors of the inner search.
    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError>;

    /// The current path from the robot's node toward the goal, both included: it reaches the
    /// goal iff the last outcome has a [`solution`](ReplanOutcome::solution). After a call
    /// that ran out of budget it is the old path's still-valid prefix, a valid walk from the
    /// robot that stops short of the goal (or empty, when nothing could be kept).
    fn path(&self) -> &[S::Node];

    /// The goal of the current plan.
    fn goal(&self) -> Option<S::Node>;
}
