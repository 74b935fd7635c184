//! Relay points: the path's turning points (eq. 2) and the policies choosing among them.

use crate::{Cost, SearchSpace};

/// Which nodes of a new path are turning points: the relay candidates of a splicing
/// replanner. One method; the default rule is the paper's eq. 2 ([`SecondDifference`]).
pub trait TurningRule<S: SearchSpace> {
    /// Writes one flag per node of `path` into `out` (cleared first). `g` holds cumulative
    /// costs from the path's first node and `h` the heuristic of each node.
    fn mark(&self, space: &S, path: &[S::Node], g: &[S::Cost], h: &[S::Cost], out: &mut Vec<bool>);
}

/// The paper's turning points (eq. 2): the second difference of `g` or `h` is non-zero
/// (see [`turning_points`]).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct SecondDifference;

impl<S: SearchSpace> TurningRule<S> for SecondDifference {
    fn mark(&self, _: &S, _: &[S::Node], g: &[S::Cost], h: &[S::Cost], out: &mut Vec<bool>) {
        turning_points(g, h, out);
    }
}

/// Marks the turning points of a path (the paper's eq. 2): interior node `i` is marked when
/// the second difference of `g` or of `h` along the path is non-zero there, i.e. when the
/// step cost or the heuristic's rate of change differs before and after `i`. The first and
/// last nodes are never marked. `g` holds cumulative costs from the path's first node and `h`
/// the heuristic of each node; `out` is cleared and gets one flag per node.
///
/// Differences are taken in `f64` with a relative tolerance of 1e-9, so float costs summed in
/// different orders (1 + √2 + 1 …) do not create spurious turning points.
///
/// ```
/// use adfa_search_core::replan::turning_points;
/// // East, east, then north-east, north-east (octile, goal far to the north-east):
/// let s2 = 2f64.sqrt();
/// let g = [0.0, 1.0, 2.0, 2.0 + s2, 2.0 + 2.0 * s2];
/// let h = [9.0, 8.0, 7.0, 7.0 - s2, 7.0 - 2.0 * s2];
/// let mut marks = Vec::new();
/// turning_points(&g, &h, &mut marks);
/// assert_eq!(marks, vec![false, false, true, false, false]);
/// ```
pub fn turning_points<C: Cost>(g: &[C], h: &[C], out: &mut Vec<bool>) {
    out.clear();
    let n = g.len().min(h.len());
    out.resize(n, false);
    for i in 1..n.saturating_sub(1) {
        out[i] = second_difference_nonzero(g[i - 1], g[i], g[i + 1])
            || second_difference_nonzero(h[i - 1], h[i], h[i + 1]);
    }
}

#[inline]
fn second_difference_nonzero<C: Cost>(a: C, b: C, c: C) -> bool {
    let (a, b, c) = (a.to_f64(), b.to_f64(), c.to_f64());
    let d = (c - b) - (b - a);
    let scale = a.abs().max(b.abs()).max(c.abs()).max(1.0);
    d.abs() > 1e-9 * scale
}

/// A relay candidate: a node of the remaining path before its first invalid node.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct RelayCandidate<C> {
    /// Position on the remaining path (0 is the robot's node).
    pub index: usize,
    /// Cost from the robot along the path, re-based at the robot (eq. 3).
    pub g: C,
    /// Heuristic estimate to the goal.
    pub h: C,
}

impl<C: Cost> RelayCandidate<C> {
    /// `f = g + h` (eq. 3 with the search's heuristic).
    pub fn f(&self) -> C {
        self.g.add_saturating(self.h)
    }
}

/// Chooses the relay point among the candidates.
///
/// `candidates` is never empty, is sorted by index and starts with the robot (index 0);
/// every candidate lies strictly before `first_invalid`, the index of the first node of the
/// remaining path that is no longer valid. Returns the chosen candidate's `index`.
pub trait RelayPolicy<C: Cost> {
    /// The chosen path index.
    fn choose(&self, candidates: &[RelayCandidate<C>], first_invalid: usize) -> usize;
}

/// The paper's rule (eq. 4): the candidate of minimum `f = g + h`, ties (within a relative
/// 1e-9) toward the end of the path, i.e. closest to the invalid node.
///
/// With a consistent heuristic `f` never decreases along a path, so this picks the last
/// turning point of the stretch where the path still heads straight for the goal.
///
/// ```
/// use adfa_search_core::replan::{MinF, RelayCandidate, RelayPolicy};
/// let c = |index, g: u32, h: u32| RelayCandidate { index, g, h };
/// let cands = [c(0, 0, 50), c(3, 30, 20), c(5, 50, 10), c(8, 80, 0)];
/// assert_eq!(MinF.choose(&cands, 9), 3); // f = 50, 50, 60, 80: last of the ties
/// ```
#[derive(Copy, Clone, PartialEq, Eq, Debug, Default)]
pub struct MinF;

impl<C: Cost> RelayPolicy<C> for MinF {
    fn choose(&self, candidates: &[RelayCandidate<C>], _first_invalid: usize) -> usize {
        let mut best: Option<(f64, usize)> = None;
        for c in candidates {
            let f = c.f().to_f64();
            best = match best {
                Some((bf, bi)) if f > bf + 1e-9 * bf.abs().max(1.0) => Some((bf, bi)),
                Some((bf, _)) if f >= bf => Some((bf, c.index)),
                _ => Some((f, c.index)),
            };
        }
        best.map_or(0, |(_, i)| i)
    }
}

/// The last candidate at least `margin` nodes before the first invalid node (the robot when
/// there is none): a local detour that starts just far enough ahead of the blockage to get
/// around it.
///
/// ```
/// use adfa_search_core::replan::{LastBefore, RelayCandidate, RelayPolicy};
/// let c = |index| RelayCandidate { index, g: index as u32, h: 0 };
/// let cands = [c(0), c(4), c(7), c(9)];
/// assert_eq!(LastBefore { margin: 3 }.choose(&cands, 10), 7);
/// assert_eq!(LastBefore { margin: 3 }.choose(&cands, 5), 0);
/// ```
#[derive(Copy, Clone, PartialEq, Eq, Debug)]
pub struct LastBefore {
    /// Minimum distance, in path nodes, between the relay and the first invalid node.
    pub margin: usize,
}

impl<C: Cost> RelayPolicy<C> for LastBefore {
    fn choose(&self, candidates: &[RelayCandidate<C>], first_invalid: usize) -> usize {
        candidates
            .iter()
            .rev()
            .find(|c| c.index + self.margin <= first_invalid)
            .map_or(0, |c| c.index)
    }
}

/// A relay policy chosen at run time (for command lines and configs).
#[derive(Copy, Clone, PartialEq, Eq, Debug, Default)]
pub enum RelayRule {
    /// [`MinF`], the paper's rule.
    #[default]
    MinF,
    /// [`LastBefore`] with this margin.
    LastBefore(usize),
    /// Always the robot's node (splice nothing of the old prefix).
    Robot,
}

impl<C: Cost> RelayPolicy<C> for RelayRule {
    fn choose(&self, candidates: &[RelayCandidate<C>], first_invalid: usize) -> usize {
        match *self {
            RelayRule::MinF => MinF.choose(candidates, first_invalid),
            RelayRule::LastBefore(margin) => {
                LastBefore { margin }.choose(candidates, first_invalid)
            }
            RelayRule::Robot => 0,
        }
    }
}
