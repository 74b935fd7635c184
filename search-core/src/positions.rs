//! [`EuclideanBy`]: the straight-line heuristic from node positions, for any graph whose
//! nodes have coordinates (petgraph graphs, roadmaps, meshes), as a plain heuristic and as a
//! heuristic factory for the replanners.

use crate::replan::HeuristicFactory;
use crate::{Cost, Heuristic, SearchSpace};

/// Builds the straight-line distance between node positions toward any target.
///
/// `position` maps a node to its `[x, y]` coordinates; the estimate is `scale ×` the
/// Euclidean distance, admissible (and consistent) whenever every edge costs at least
/// `scale ×` the distance between its ends (e.g. edge lengths in the same unit, `scale` 1).
///
/// One line for a petgraph graph whose node weights hold positions:
///
/// ```
/// use adfa_search_core::{DStarLite, EuclideanBy, PetgraphSpace, Replanner};
/// use petgraph::graph::UnGraph;
/// let mut g = UnGraph::<[f64; 2], f64>::new_undirected();
/// let (a, b, c) = (g.add_node([0.0, 0.0]), g.add_node([3.0, 4.0]), g.add_node([6.0, 0.0]));
/// g.add_edge(a, b, 5.0);
/// g.add_edge(b, c, 5.0);
/// g.add_edge(a, c, 11.0);
/// let space = PetgraphSpace::weights(&g);
/// let mut dstar = DStarLite::new(EuclideanBy::new(|n| g[n]));
/// assert_eq!(dstar.plan(&space, a, c).unwrap().cost, Some(10.0));
/// ```
#[derive(Copy, Clone, Debug)]
pub struct EuclideanBy<P> {
    position: P,
    scale: f64,
}

impl<P> EuclideanBy<P> {
    /// The straight-line distance between positions (scale 1).
    pub fn new(position: P) -> Self {
        EuclideanBy {
            position,
            scale: 1.0,
        }
    }

    /// The straight-line distance times `scale` (e.g. a cost per metre). A NaN, infinite or
    /// negative scale is taken as 0 (the zero heuristic, still admissible).
    pub fn scaled(position: P, scale: f64) -> Self {
        let scale = if scale.is_finite() && scale > 0.0 {
            scale
        } else {
            0.0
        };
        EuclideanBy { position, scale }
    }

    /// The heuristic toward the node at `target`.
    pub fn toward_position(&self, target: [f64; 2]) -> EuclideanFrom<P>
    where
        P: Clone,
    {
        EuclideanFrom {
            position: self.position.clone(),
            target,
            scale: self.scale,
        }
    }
}

/// The straight-line distance to one target position (built by [`EuclideanBy`]).
#[derive(Copy, Clone, Debug)]
pub struct EuclideanFrom<P> {
    position: P,
    target: [f64; 2],
    scale: f64,
}

impl<N, C: Cost, P: Fn(N) -> [f64; 2]> Heuristic<N, C> for EuclideanFrom<P> {
    #[inline]
    fn estimate(&self, node: N) -> C {
        let p = (self.position)(node);
        let d = (p[0] - self.target[0]).hypot(p[1] - self.target[1]) * self.scale;
        if !d.is_finite() {
            return C::zero();
        }
        // Round integer costs down (never up), so the estimate stays admissible.
        match C::from_f64(d) {
            Some(c) if c.to_f64() <= d => c,
            _ => C::from_f64(d - 1.0).unwrap_or_else(C::zero),
        }
    }
}

impl<S, P> HeuristicFactory<S> for EuclideanBy<P>
where
    S: SearchSpace,
    P: Fn(S::Node) -> [f64; 2] + Clone,
{
    type Heuristic<'s>
        = EuclideanFrom<P>
    where
        S: 's;
    #[inline]
    fn toward(&self, _space: &S, target: S::Node) -> EuclideanFrom<P> {
        self.toward_position((self.position)(target))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_scale_and_round_down_for_integer_costs() {
        let pos = |n: u32| [f64::from(n), 0.0];
        let h = EuclideanBy::scaled(pos, 1.5).toward_position([4.0, 0.0]);
        assert_eq!(Heuristic::<u32, f64>::estimate(&h, 0), 6.0);
        assert_eq!(Heuristic::<u32, u32>::estimate(&h, 1), 4); // 4.5 rounds down
        let zero = EuclideanBy::scaled(pos, f64::NAN).toward_position([4.0, 0.0]);
        assert_eq!(Heuristic::<u32, f64>::estimate(&zero, 0), 0.0);
        let far = EuclideanBy::new(|_: u32| [f64::NAN, 0.0]).toward_position([0.0, 0.0]);
        assert_eq!(Heuristic::<u32, u32>::estimate(&far, 7), 0);
        assert_eq!(Heuristic::<u32, f64>::estimate(&far, 7), 0.0);
    }
}
