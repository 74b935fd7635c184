//! Relay candidates of a geometric path: its turning points.

use super::geometry::{Point2, cross, dot, sub};
use super::{Euclidean, NodeId, Roadmap};
use adfa_search_core::HeuristicFactory;
use adfa_search_core::replan::TurningRule;

/// Indices of the turning points of a polyline: the interior points where the direction
/// changes by more than `min_angle` radians. Repeated points are skipped (a segment of zero
/// length has no direction); points with non-finite coordinates never count.
///
/// These are the relay candidates of a splicing replanner on a roadmap (the geometric
/// counterpart of the grid rule "second difference non-zero").
///
/// ```
/// use adfa_footprint::roadmap::turning_points;
/// let path = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.01], [2.0, 0.01], [2.0, 2.0], [0.0, 4.0]];
/// // 0.01 rad wobble at 1 is below 10°; the right angle at 2 (repeated at 3) and the 45° turn at 4 count.
/// assert_eq!(turning_points(&path, 10f64.to_radians()), vec![2, 4]);
/// ```
pub fn turning_points(points: &[Point2], min_angle: f64) -> Vec<usize> {
    let finite = |p: &Point2| p[0].is_finite() && p[1].is_finite();
    let mut out = Vec::new();
    // Indices of the first point of each run of equal points; usize::MAX marks a break.
    let distinct: Vec<usize> = {
        let mut v: Vec<usize> = Vec::new();
        for (i, p) in points.iter().enumerate() {
            if !finite(p) {
                v.push(usize::MAX); // a break in the polyline
                continue;
            }
            match v.last() {
                Some(&j) if j != usize::MAX && points[j] == *p => {}
                _ => v.push(i),
            }
        }
        v
    };
    for w in distinct.windows(3) {
        if w.contains(&usize::MAX) {
            continue;
        }
        let (a, b, c) = (points[w[0]], points[w[1]], points[w[2]]);
        let (u, v) = (sub(b, a), sub(c, b));
        let angle = cross(u, v).abs().atan2(dot(u, v));
        if angle > min_angle {
            out.push(w[1]);
        }
    }
    out
}

/// Relay candidates of a splicing replanner on a [`Roadmap`]: the geometric turning points
/// (direction change above `min_angle` radians, see [`turning_points`]) instead of the
/// grid rule. Plug in with
/// [`Splicing::with_turning_rule`](adfa_search_core::replan::Splicing::with_turning_rule).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct DirectionChange {
    /// Smallest direction change, in radians, that makes a turning point.
    pub min_angle: f64,
}

impl TurningRule<Roadmap> for DirectionChange {
    fn mark(&self, roadmap: &Roadmap, path: &[NodeId], _: &[f64], _: &[f64], out: &mut Vec<bool>) {
        out.clear();
        out.resize(path.len(), false);
        for i in roadmap.turning_points(path, self.min_angle) {
            out[i] = true;
        }
    }
}

/// Builds the straight-line heuristic ([`Roadmap::euclidean`]) for replanners: it borrows
/// the roadmap's positions, which a closure factory cannot express.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct EuclideanTo;

impl HeuristicFactory<Roadmap> for EuclideanTo {
    type Heuristic<'s> = Euclidean<'s>;
    fn toward<'s>(&self, roadmap: &'s Roadmap, target: NodeId) -> Euclidean<'s> {
        roadmap.euclidean(target)
    }
}
