//! Path checks: connectivity and cost of a node sequence on a space.

use crate::{Cost, SearchSpace};
use num_traits::Zero;

/// The cost of walking `nodes` on `space` (sum of [`SearchSpace::edge_cost`]), or `None` when
/// two consecutive nodes are not joined by an edge or a node is invalid. An empty path has no
/// cost; a single valid node costs zero.
///
/// ```
/// use adfa_search_core::{path_cost, SearchSpace};
/// struct Line;
/// impl SearchSpace for Line {
///     type Node = i32;
///     type Cost = u32;
///     fn successors(&self, n: i32, out: &mut Vec<(i32, u32)>) { out.push((n + 1, 2)); }
/// }
/// assert_eq!(path_cost(&Line, &[0, 1, 2]), Some(4));
/// assert_eq!(path_cost(&Line, &[0, 2]), None);
/// ```
pub fn path_cost<S: SearchSpace>(space: &S, nodes: &[S::Node]) -> Option<S::Cost> {
    let first = *nodes.first()?;
    if !space.is_valid_node(first) {
        return None;
    }
    let mut total = S::Cost::zero();
    for w in nodes.windows(2) {
        if !space.is_valid_node(w[1]) {
            return None;
        }
        total = total.add_saturating(space.edge_cost(w[0], w[1])?);
    }
    Some(total)
}

/// Whether two costs agree within a relative tolerance `rel` (plus an absolute 1e-9), for
/// comparing float path costs summed in different orders.
pub fn costs_agree<C: Cost>(a: C, b: C, rel: f64) -> bool {
    let (a, b) = (a.to_f64(), b.to_f64());
    (a - b).abs() <= 1e-9 + rel * a.abs().max(b.abs())
}
