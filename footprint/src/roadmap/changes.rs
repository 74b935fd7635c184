//! [`RoadmapChanges`]: what an obstacle edit did to the roadmap, for replanners.

use super::graph::{EdgeId, NodeId};

/// One change of usability.
#[derive(Copy, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub enum RoadmapChange {
    /// A usable edge became unusable (its swept footprint, or one of its ends, is now blocked).
    EdgeBlocked {
        /// The edge.
        edge: EdgeId,
        /// One end.
        a: NodeId,
        /// The other end.
        b: NodeId,
    },
    /// An unusable edge became usable.
    EdgeFreed {
        /// The edge.
        edge: EdgeId,
        /// One end.
        a: NodeId,
        /// The other end.
        b: NodeId,
    },
    /// A usable node became unusable.
    NodeBlocked(NodeId),
    /// An unusable node became usable.
    NodeFreed(NodeId),
}

/// The changes of one obstacle edit, each reported once (the roadmap analogue of the grids'
/// `ChangeSet` of applied cell changes).
///
/// A replanner keeps its path when [`RoadmapChanges::invalidates`] is false, and otherwise
/// re-searches from a relay within [`RoadmapChanges::valid_prefix`]; freed elements may make
/// a cheaper path possible.
///
/// ```
/// use adfa_footprint::roadmap::{NodeId, Polygon, Roadmap, RoadmapConfig};
/// let mut rm = Roadmap::new(RoadmapConfig::new(0.4, 0.2).unwrap()).unwrap();
/// let a = rm.add_node([0.0, 0.0]).unwrap();
/// let b = rm.add_node([4.0, 0.0]).unwrap();
/// rm.connect(a, b).unwrap();
/// let (id, changes) = rm.add_obstacle(Polygon::rectangle([1.9, -0.5], [2.1, 0.5]).unwrap()).unwrap();
/// assert_eq!(changes.blocked_edges().count(), 1);
/// assert!(changes.invalidates(&[a, b]));
/// assert_eq!(changes.valid_prefix(&[a, b]), 1); // the edge a → b is blocked
/// let freed = rm.remove_obstacle(id).unwrap();
/// assert_eq!(freed.freed_edges().count(), 1);
/// assert!(!freed.invalidates(&[a, b]));
/// ```
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct RoadmapChanges {
    /// The changes, sorted.
    pub changes: Vec<RoadmapChange>,
}

impl RoadmapChanges {
    pub(crate) fn push(&mut self, c: RoadmapChange) {
        self.changes.push(c);
    }

    pub(crate) fn dedup(&mut self) {
        self.changes.sort_unstable();
        self.changes.dedup();
    }

    /// Number of changes.
    pub fn len(&self) -> usize {
        self.changes.len()
    }

    /// Whether nothing changed.
    pub fn is_empty(&self) -> bool {
        self.changes.is_empty()
    }

    /// Edges that became unusable, as `(edge, a, b)`.
    pub fn blocked_edges(&self) -> impl Iterator<Item = (EdgeId, NodeId, NodeId)> + '_ {
        self.changes.iter().filter_map(|c| match *c {
            RoadmapChange::EdgeBlocked { edge, a, b } => Some((edge, a, b)),
            _ => None,
        })
    }

    /// Edges that became usable, as `(edge, a, b)`.
    pub fn freed_edges(&self) -> impl Iterator<Item = (EdgeId, NodeId, NodeId)> + '_ {
        self.changes.iter().filter_map(|c| match *c {
            RoadmapChange::EdgeFreed { edge, a, b } => Some((edge, a, b)),
            _ => None,
        })
    }

    /// Nodes that became unusable.
    pub fn blocked_nodes(&self) -> impl Iterator<Item = NodeId> + '_ {
        self.changes.iter().filter_map(|c| match *c {
            RoadmapChange::NodeBlocked(n) => Some(n),
            _ => None,
        })
    }

    /// Nodes that became usable.
    pub fn freed_nodes(&self) -> impl Iterator<Item = NodeId> + '_ {
        self.changes.iter().filter_map(|c| match *c {
            RoadmapChange::NodeFreed(n) => Some(n),
            _ => None,
        })
    }

    /// Every node touched by a change (ends of changed edges, changed nodes), sorted, once each.
    pub fn touched_nodes(&self) -> Vec<NodeId> {
        let mut v: Vec<NodeId> =
            self.changes
                .iter()
                .flat_map(|c| match *c {
                    RoadmapChange::EdgeBlocked { a, b, .. }
                    | RoadmapChange::EdgeFreed { a, b, .. } => [Some(a), Some(b)],
                    RoadmapChange::NodeBlocked(n) | RoadmapChange::NodeFreed(n) => [Some(n), None],
                })
                .flatten()
                .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// How many leading nodes of `path` stay usable together with the edges between them:
    /// `path.len()` when no blocked node or edge lies on it. A blocked node `i` gives `i`; a
    /// blocked edge `i → i + 1` gives `i + 1`.
    pub fn valid_prefix(&self, path: &[NodeId]) -> usize {
        let blocked_node = |n: NodeId| self.blocked_nodes().any(|m| m == n);
        let blocked_edge = |x: NodeId, y: NodeId| {
            self.blocked_edges()
                .any(|(_, a, b)| (a == x && b == y) || (a == y && b == x))
        };
        for (i, &n) in path.iter().enumerate() {
            if blocked_node(n) {
                return i;
            }
            if let Some(&next) = path.get(i + 1) {
                if blocked_edge(n, next) {
                    return i + 1;
                }
            }
        }
        path.len()
    }

    /// Whether a node or edge of `path` became unusable.
    pub fn invalidates(&self, path: &[NodeId]) -> bool {
        self.valid_prefix(path) < path.len()
    }
}
