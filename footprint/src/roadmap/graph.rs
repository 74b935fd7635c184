//! The [`Roadmap`] graph: nodes, edges, obstacles, and its search-space implementation.

use super::adjacency::AdjStore;
use super::changes::{RoadmapChange, RoadmapChanges};
use super::geometry::{Point2, Polygon, distance};
use super::obstacles::{ObstacleId, ObstacleSet, Probe};
use super::{RoadmapConfig, RoadmapError};
use adfa_search_core::{DenseSpace, Heuristic, Predecessors, SearchSpace};
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{AABB, RTree};

/// A node of a [`Roadmap`]: its dense index.
#[derive(Copy, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub struct NodeId(pub u32);

impl NodeId {
    /// The dense index.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// An edge of a [`Roadmap`]: its index in [`Roadmap::edges`].
#[derive(Copy, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub struct EdgeId(pub u32);

/// One undirected edge, as reported by [`Roadmap::edges`].
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct RoadmapEdge {
    /// This edge's id.
    pub id: EdgeId,
    /// One end.
    pub a: NodeId,
    /// The other end.
    pub b: NodeId,
    /// Euclidean length (the edge cost), metres.
    pub length: f64,
    /// Whether the swept footprint is clear of every obstacle (and both ends are usable).
    pub free: bool,
}

#[derive(Copy, Clone, Debug)]
struct EdgeRecord {
    a: u32,
    b: u32,
    length: f64,
    /// Number of obstacles overlapping the swept footprint.
    blockers: u32,
}

/// One adjacency entry: the neighbour, the edge id (with [`BLOCKED`] set while the edge is
/// unusable, kept in sync by [`Roadmap::refresh_edge`]) and the edge length, so expanding a
/// node reads only its own adjacency list.
#[derive(Copy, Clone, Debug, Default)]
struct Adj {
    to: u32,
    edge: u32,
    length: f64,
}

const BLOCKED: u32 = 1 << 31;

type NodeEntry = GeomWithData<Point2, u32>;
type EdgeEntry = GeomWithData<Rectangle<Point2>, u32>;

/// A geometric roadmap for a rectangular footprint (see the [module docs](super)).
///
/// Node ids are dense (`0..node_count()`), so the engine searches it with flat arrays. Edge
/// costs are Euclidean lengths in metres; blocked edges and nodes stay in the graph (so that
/// removing an obstacle can free them again) but are never produced as successors.
#[derive(Clone, Debug)]
pub struct Roadmap {
    config: RoadmapConfig,
    positions: Vec<Point2>,
    node_blockers: Vec<u32>,
    adjacency: AdjStore<Adj>,
    edges: Vec<EdgeRecord>,
    node_tree: RTree<NodeEntry>,
    edge_tree: RTree<EdgeEntry>,
    pub(crate) obstacles: ObstacleSet,
    /// Scratch buffer for obstacle hits.
    hits: Vec<u32>,
}

impl Roadmap {
    /// An empty roadmap for the footprint in `config`.
    ///
    /// # Errors
    /// As [`RoadmapConfig::validate`].
    pub fn new(config: RoadmapConfig) -> Result<Self, RoadmapError> {
        config.validate()?;
        Ok(Roadmap {
            config,
            positions: Vec::new(),
            node_blockers: Vec::new(),
            adjacency: AdjStore::default(),
            edges: Vec::new(),
            node_tree: RTree::new(),
            edge_tree: RTree::new(),
            obstacles: ObstacleSet::default(),
            hits: Vec::new(),
        })
    }

    /// The footprint and collision settings.
    pub fn config(&self) -> &RoadmapConfig {
        &self.config
    }

    /// Number of nodes (usable or not).
    pub fn node_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of edges (usable or not).
    pub fn edge_count(&self) -> usize {
        self.edges.len()
    }

    /// The position of a node, or `None` for an unknown id.
    pub fn position(&self, node: NodeId) -> Option<Point2> {
        self.positions.get(node.index()).copied()
    }

    /// All nodes with their positions.
    pub fn nodes(&self) -> impl Iterator<Item = (NodeId, Point2)> + '_ {
        self.positions
            .iter()
            .enumerate()
            .map(|(i, &p)| (NodeId(i as u32), p))
    }

    /// All edges, usable or not.
    pub fn edges(&self) -> impl Iterator<Item = RoadmapEdge> + '_ {
        (0..self.edges.len()).map(|i| self.edge(EdgeId(i as u32)).expect("in range"))
    }

    /// One edge, or `None` for an unknown id.
    pub fn edge(&self, id: EdgeId) -> Option<RoadmapEdge> {
        let e = self.edges.get(id.0 as usize)?;
        Some(RoadmapEdge {
            id,
            a: NodeId(e.a),
            b: NodeId(e.b),
            length: e.length,
            free: self.edge_free(e),
        })
    }

    /// Whether a node exists and its disc (see [`RoadmapConfig::node_radius`]) is clear.
    pub fn is_node_free(&self, node: NodeId) -> bool {
        self.node_blockers.get(node.index()) == Some(&0)
    }

    #[inline(always)]
    fn edge_free(&self, e: &EdgeRecord) -> bool {
        e.blockers == 0
            && self.node_blockers[e.a as usize] == 0
            && self.node_blockers[e.b as usize] == 0
    }

    /// The positions of a path's nodes (unknown ids are skipped).
    pub fn path_points(&self, path: &[NodeId]) -> Vec<Point2> {
        path.iter().filter_map(|&n| self.position(n)).collect()
    }

    /// The nearest usable node to `p` (by straight-line distance), or `None` when there is none.
    pub fn nearest_free_node(&self, p: Point2) -> Option<NodeId> {
        if !p.iter().all(|v| v.is_finite()) {
            return None;
        }
        self.node_tree
            .nearest_neighbor_iter(p)
            .map(|e| NodeId(e.data))
            .find(|&n| self.is_node_free(n))
    }

    /// The admissible, consistent Euclidean heuristic towards `goal` (zero for unknown ids).
    pub fn euclidean(&self, goal: NodeId) -> Euclidean<'_> {
        Euclidean {
            positions: &self.positions,
            goal: self.position(goal).unwrap_or([f64::NAN; 2]),
        }
    }

    // ---- footprint probes ----

    fn node_probe(&self, p: Point2) -> Probe {
        Probe::Disc {
            centre: p,
            radius: self.config.node_radius(),
        }
    }

    /// The footprint swept from `a` to `b` at heading `a → b` (exact for the translation).
    fn edge_probe(&self, a: Point2, b: Point2) -> Probe {
        let c = self.config.clearance;
        Probe::Rect {
            centre: [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0],
            half: [
                (self.config.length + distance(a, b)) / 2.0 + c,
                self.config.width / 2.0 + c,
            ],
            angle: (b[1] - a[1]).atan2(b[0] - a[0]),
        }
    }

    /// Whether the footprint can drive straight from `a` to `b` (heading `a → b`) without
    /// overlapping an obstacle, and stand at both ends. `false` for non-finite or equal points.
    pub fn segment_is_free(&self, a: Point2, b: Point2) -> bool {
        if !a.iter().chain(&b).all(|v| v.is_finite()) || a == b {
            return false;
        }
        !self.obstacles.any_hit(&self.edge_probe(a, b))
            && !self.obstacles.any_hit(&self.node_probe(a))
            && !self.obstacles.any_hit(&self.node_probe(b))
    }

    /// Whether the footprint can stand at `p` (its node disc is clear).
    pub fn point_is_free(&self, p: Point2) -> bool {
        p.iter().all(|v| v.is_finite()) && !self.obstacles.any_hit(&self.node_probe(p))
    }

    // ---- building ----

    /// Adds a node at `p` (usable or not, depending on the obstacles) without edges.
    ///
    /// # Errors
    /// [`RoadmapError::InvalidPoint`] for non-finite coordinates, [`RoadmapError::TooLarge`].
    pub fn add_node(&mut self, p: Point2) -> Result<NodeId, RoadmapError> {
        let id = self.push_node(p)?;
        self.node_tree.insert(GeomWithData::new(p, id));
        Ok(NodeId(id))
    }

    /// Adds a node without indexing it (builders bulk-load the tree afterwards).
    pub(crate) fn push_node(&mut self, p: Point2) -> Result<u32, RoadmapError> {
        if !p.iter().all(|v| v.is_finite()) {
            return Err(RoadmapError::InvalidPoint(p[0], p[1]));
        }
        let id = u32::try_from(self.positions.len())
            .ok()
            .filter(|&i| i < u32::MAX - 1)
            .ok_or(RoadmapError::TooLarge)?;
        let mut hits = core::mem::take(&mut self.hits);
        hits.clear();
        self.obstacles.hits_into(&self.node_probe(p), &mut hits);
        for &o in &hits {
            if let Some(rec) = self.obstacles.get_mut(ObstacleId(o)) {
                rec.blocked_nodes.push(id);
            }
        }
        self.node_blockers.push(hits.len() as u32);
        self.hits = hits;
        self.positions.push(p);
        self.adjacency.add_node();
        Ok(id)
    }

    pub(crate) fn rebuild_node_tree(&mut self) {
        let entries = self
            .positions
            .iter()
            .enumerate()
            .map(|(i, &p)| GeomWithData::new(p, i as u32))
            .collect();
        self.node_tree = RTree::bulk_load(entries);
    }

    pub(crate) fn rebuild_edge_tree(&mut self) {
        self.adjacency.compact();
        let entries = (0..self.edges.len())
            .map(|i| {
                let e = self.edges[i];
                GeomWithData::new(self.edge_rect(e.a, e.b), i as u32)
            })
            .collect();
        self.edge_tree = RTree::bulk_load(entries);
    }

    fn edge_rect(&self, a: u32, b: u32) -> Rectangle<Point2> {
        let aabb = self
            .edge_probe(self.positions[a as usize], self.positions[b as usize])
            .aabb();
        Rectangle::from_aabb(aabb)
    }

    /// The edge between `a` and `b`, if any.
    pub fn find_edge(&self, a: NodeId, b: NodeId) -> Option<EdgeId> {
        self.adjacency
            .get(a.index())?
            .iter()
            .find(|adj| adj.to == b.0)
            .map(|adj| EdgeId(adj.edge & !BLOCKED))
    }

    /// Connects `a` and `b` with an undirected edge (returning the existing one if they are
    /// already joined). The edge is kept even when an obstacle blocks it, so that removing the
    /// obstacle frees it; `RoadmapEdge::free` tells which.
    ///
    /// # Errors
    /// [`RoadmapError::UnknownNode`], [`RoadmapError::ZeroLengthEdge`] (also for `a == b`),
    /// [`RoadmapError::TooLarge`].
    pub fn connect(&mut self, a: NodeId, b: NodeId) -> Result<EdgeId, RoadmapError> {
        let id = self.push_edge(a, b)?;
        let e = self.edges[id.0 as usize];
        self.edge_tree
            .insert(GeomWithData::new(self.edge_rect(e.a, e.b), id.0));
        Ok(id)
    }

    /// Adds an edge without indexing it (builders bulk-load the tree afterwards).
    pub(crate) fn push_edge(&mut self, a: NodeId, b: NodeId) -> Result<EdgeId, RoadmapError> {
        self.position(a).ok_or(RoadmapError::UnknownNode(a.0))?;
        self.position(b).ok_or(RoadmapError::UnknownNode(b.0))?;
        Ok(self
            .push_edge_checked(a.0, b.0, false)?
            .expect("kept when blocked"))
    }

    /// Adds the edge `a – b` between known nodes unless it exists (then returns it); with
    /// `only_free`, a blocked edge is not added (`Ok(None)`). Not indexed in the edge tree.
    pub(crate) fn push_edge_checked(
        &mut self,
        a: u32,
        b: u32,
        only_free: bool,
    ) -> Result<Option<EdgeId>, RoadmapError> {
        let (pa, pb) = (self.positions[a as usize], self.positions[b as usize]);
        if pa == pb {
            return Err(RoadmapError::ZeroLengthEdge(a, b));
        }
        if let Some(e) = self.find_edge(NodeId(a), NodeId(b)) {
            return Ok(Some(e));
        }
        let id = u32::try_from(self.edges.len())
            .ok()
            .filter(|&i| i < BLOCKED - 1)
            .ok_or(RoadmapError::TooLarge)?;
        let mut hits = core::mem::take(&mut self.hits);
        hits.clear();
        self.obstacles
            .hits_into(&self.edge_probe(pa, pb), &mut hits);
        if only_free && !hits.is_empty() {
            self.hits = hits;
            return Ok(None);
        }
        for &o in &hits {
            if let Some(rec) = self.obstacles.get_mut(ObstacleId(o)) {
                rec.blocked_edges.push(id);
            }
        }
        self.edges.push(EdgeRecord {
            a,
            b,
            length: distance(pa, pb),
            blockers: hits.len() as u32,
        });
        self.hits = hits;
        let flag = if self.edge_free(&self.edges[id as usize]) {
            0
        } else {
            BLOCKED
        };
        let length = self.edges[id as usize].length;
        self.adjacency.push(
            a as usize,
            Adj {
                to: b,
                edge: id | flag,
                length,
            },
        );
        self.adjacency.push(
            b as usize,
            Adj {
                to: a,
                edge: id | flag,
                length,
            },
        );
        Ok(Some(EdgeId(id)))
    }

    /// Nodes by increasing distance from `p`: `(id, position, squared distance)`.
    pub(crate) fn nearest_with_distance_2(
        &self,
        p: Point2,
    ) -> impl Iterator<Item = (u32, Point2, f64)> + '_ {
        self.node_tree
            .nearest_neighbor_iter_with_distance_2(p)
            .map(|(e, d2)| (e.data, *e.geom(), d2))
    }

    /// Connects `node` to up to `k` nearest other nodes within `max_length` (metres); with
    /// `only_free`, candidates whose swept footprint is blocked are skipped instead of added.
    /// Returns the number of edges added.
    ///
    /// # Errors
    /// [`RoadmapError::UnknownNode`], [`RoadmapError::TooLarge`].
    pub fn connect_nearest(
        &mut self,
        node: NodeId,
        k: usize,
        max_length: f64,
        only_free: bool,
    ) -> Result<usize, RoadmapError> {
        let p = self
            .position(node)
            .ok_or(RoadmapError::UnknownNode(node.0))?;
        let max2 = if max_length.is_nan() {
            0.0
        } else {
            max_length * max_length
        };
        let candidates: Vec<u32> = self
            .nearest_with_distance_2(p)
            .filter(|&(m, q, _)| m != node.0 && q != p)
            .take_while(|&(_, _, d2)| d2 <= max2)
            .map(|(m, _, _)| m)
            .collect();
        let before = self.edges.len();
        let mut connected = 0;
        for m in candidates {
            if connected == k {
                break;
            }
            if let Some(e) = self.push_edge_checked(node.0, m, only_free)? {
                connected += 1;
                if e.0 as usize >= before {
                    let rect = self.edge_rect(node.0, m);
                    self.edge_tree.insert(GeomWithData::new(rect, e.0));
                }
            }
        }
        Ok(self.edges.len() - before)
    }

    /// Connects `node` to every other node it can drive to in a straight line with a clear
    /// swept footprint (visibility-graph style; `O(nodes)` footprint tests). Returns the
    /// number of edges added.
    ///
    /// # Errors
    /// [`RoadmapError::UnknownNode`], [`RoadmapError::TooLarge`].
    pub fn connect_visible(&mut self, node: NodeId) -> Result<usize, RoadmapError> {
        self.position(node)
            .ok_or(RoadmapError::UnknownNode(node.0))?;
        let before = self.edges.len();
        for m in 0..self.positions.len() as u32 {
            if m == node.0 || self.node_blockers[m as usize] != 0 {
                continue;
            }
            if self.positions[m as usize] == self.positions[node.index()] {
                continue;
            }
            if let Some(e) = self.push_edge_checked(node.0, m, true)? {
                if e.0 as usize >= before {
                    let rect = self.edge_rect(node.0, m);
                    self.edge_tree.insert(GeomWithData::new(rect, e.0));
                }
            }
        }
        Ok(self.edges.len() - before)
    }

    // ---- obstacles ----

    /// The obstacles, with their ids.
    pub fn obstacles(&self) -> impl Iterator<Item = (ObstacleId, &Polygon)> + '_ {
        self.obstacles
            .slots
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.as_ref().map(|r| (ObstacleId(i as u32), &r.polygon)))
    }

    /// The polygon of an obstacle.
    pub fn obstacle(&self, id: ObstacleId) -> Option<&Polygon> {
        self.obstacles.get(id).map(|r| &r.polygon)
    }

    /// Adds an obstacle and returns its id and what it changed: the edges and nodes that were
    /// usable and no longer are.
    ///
    /// # Errors
    /// [`RoadmapError::InvalidPolygon`] when the polygon has no area at f32 precision,
    /// [`RoadmapError::TooLarge`].
    pub fn add_obstacle(
        &mut self,
        polygon: Polygon,
    ) -> Result<(ObstacleId, RoadmapChanges), RoadmapError> {
        let (mut min, mut max) = polygon.aabb();
        // Pad like the part boxes: parry works in f32.
        let pad = 1e-5 * (1.0 + min.iter().chain(&max).fold(0.0f64, |m, v| m.max(v.abs())));
        min = [min[0] - pad, min[1] - pad];
        max = [max[0] + pad, max[1] + pad];
        let id = self.obstacles.insert(polygon).ok_or_else(|| {
            RoadmapError::InvalidPolygon("no area at single precision".to_string())
        })?;
        let mut changes = RoadmapChanges::default();
        let rec = self.obstacles.get(id).expect("just inserted");
        // Nodes: discs whose box meets the polygon's box.
        let r = self.config.node_radius();
        let near = AABB::from_corners([min[0] - r, min[1] - r], [max[0] + r, max[1] + r]);
        let nodes: Vec<u32> = self
            .node_tree
            .locate_in_envelope(near)
            .map(|e| e.data)
            .filter(|&n| rec.hits(&self.node_probe(self.positions[n as usize])))
            .collect();
        // Edges: swept rectangles whose box meets the polygon's box.
        let edges: Vec<u32> = self
            .edge_tree
            .locate_in_envelope_intersecting(AABB::from_corners(min, max))
            .map(|e| e.data)
            .filter(|&i| {
                let e = self.edges[i as usize];
                rec.hits(
                    &self.edge_probe(self.positions[e.a as usize], self.positions[e.b as usize]),
                )
            })
            .collect();
        for &i in &edges {
            let e = self.edges[i as usize];
            if self.edge_free(&e) {
                changes.push(RoadmapChange::EdgeBlocked {
                    edge: EdgeId(i),
                    a: NodeId(e.a),
                    b: NodeId(e.b),
                });
            }
            self.edges[i as usize].blockers += 1;
        }
        for &n in &nodes {
            if self.node_blockers[n as usize] == 0 {
                changes.push(RoadmapChange::NodeBlocked(NodeId(n)));
                // Its usable edges become unusable too.
                for adj in &self.adjacency[n as usize] {
                    let e = adj.edge & !BLOCKED;
                    let rec = self.edges[e as usize];
                    if self.edge_free(&rec) {
                        changes.push(RoadmapChange::EdgeBlocked {
                            edge: EdgeId(e),
                            a: NodeId(rec.a),
                            b: NodeId(rec.b),
                        });
                    }
                }
            }
            self.node_blockers[n as usize] += 1;
        }
        self.refresh_around(&nodes, &edges);
        let rec = self.obstacles.get_mut(id).expect("just inserted");
        rec.blocked_nodes = nodes;
        rec.blocked_edges = edges;
        changes.dedup();
        Ok((id, changes))
    }

    /// Removes an obstacle and returns what it changed: the edges and nodes it alone blocked,
    /// now usable again.
    ///
    /// # Errors
    /// [`RoadmapError::UnknownObstacle`].
    pub fn remove_obstacle(&mut self, id: ObstacleId) -> Result<RoadmapChanges, RoadmapError> {
        let rec = self
            .obstacles
            .remove(id)
            .ok_or(RoadmapError::UnknownObstacle(id.0))?;
        let mut changes = RoadmapChanges::default();
        for &n in &rec.blocked_nodes {
            self.node_blockers[n as usize] -= 1;
        }
        for &i in &rec.blocked_edges {
            self.edges[i as usize].blockers -= 1;
        }
        self.refresh_around(&rec.blocked_nodes, &rec.blocked_edges);
        for &n in &rec.blocked_nodes {
            if self.node_blockers[n as usize] == 0 {
                changes.push(RoadmapChange::NodeFreed(NodeId(n)));
                for adj in &self.adjacency[n as usize] {
                    let e = adj.edge & !BLOCKED;
                    let rec = self.edges[e as usize];
                    if self.edge_free(&rec) {
                        changes.push(RoadmapChange::EdgeFreed {
                            edge: EdgeId(e),
                            a: NodeId(rec.a),
                            b: NodeId(rec.b),
                        });
                    }
                }
            }
        }
        for &i in &rec.blocked_edges {
            let e = self.edges[i as usize];
            if self.edge_free(&e) {
                changes.push(RoadmapChange::EdgeFreed {
                    edge: EdgeId(i),
                    a: NodeId(e.a),
                    b: NodeId(e.b),
                });
            }
        }
        changes.dedup();
        Ok(changes)
    }

    /// Re-derives the usable flag of edge `e` in both adjacency entries.
    fn refresh_edge(&mut self, e: u32) {
        let rec = self.edges[e as usize];
        let flag = if self.edge_free(&rec) { 0 } else { BLOCKED };
        for end in [rec.a, rec.b] {
            for adj in &mut self.adjacency[end as usize] {
                if adj.edge & !BLOCKED == e {
                    adj.edge = e | flag;
                }
            }
        }
    }

    /// Refreshes the flags of `edges` and of every edge at `nodes`.
    fn refresh_around(&mut self, nodes: &[u32], edges: &[u32]) {
        for &e in edges {
            self.refresh_edge(e);
        }
        for &n in nodes {
            for k in 0..self.adjacency[n as usize].len() {
                let e = self.adjacency[n as usize][k].edge & !BLOCKED;
                self.refresh_edge(e);
            }
        }
    }

    /// Turning points of a path on this roadmap (see [`turning_points`](super::turning_points)).
    pub fn turning_points(&self, path: &[NodeId], min_angle: f64) -> Vec<usize> {
        let pts: Vec<Point2> = path
            .iter()
            .map(|&n| self.position(n).unwrap_or([f64::NAN; 2]))
            .collect();
        super::turning_points(&pts, min_angle)
    }
}

impl SearchSpace for Roadmap {
    type Node = NodeId;
    type Cost = f64;

    #[inline]
    fn successors(&self, node: NodeId, out: &mut Vec<(NodeId, f64)>) {
        let Some(adj) = self.adjacency.get(node.index()) else {
            return;
        };
        if self.node_blockers[node.index()] != 0 {
            return;
        }
        out.extend(
            adj.iter()
                .filter(|a| a.edge & BLOCKED == 0)
                .map(|a| (NodeId(a.to), a.length)),
        );
    }

    fn edge_cost(&self, from: NodeId, to: NodeId) -> Option<f64> {
        let e = self.find_edge(from, to)?;
        let rec = &self.edges[e.0 as usize];
        self.edge_free(rec).then_some(rec.length)
    }

    fn is_valid_node(&self, node: NodeId) -> bool {
        self.is_node_free(node)
    }
}

impl DenseSpace for Roadmap {
    #[inline]
    fn node_bound(&self) -> usize {
        self.positions.len()
    }
    #[inline(always)]
    fn index(&self, node: NodeId) -> usize {
        node.index()
    }
    #[inline(always)]
    fn node(&self, index: usize) -> NodeId {
        NodeId(index as u32)
    }
}

impl Predecessors for Roadmap {
    /// Edges are undirected: the predecessors are the successors.
    fn predecessors(&self, node: NodeId, out: &mut Vec<(NodeId, f64)>) {
        self.successors(node, out)
    }
}

/// Straight-line distance to a goal position: admissible and consistent for a [`Roadmap`]
/// (edge costs are Euclidean lengths). From [`Roadmap::euclidean`].
#[derive(Copy, Clone, Debug)]
pub struct Euclidean<'a> {
    positions: &'a [Point2],
    goal: Point2,
}

impl Euclidean<'_> {
    /// The goal position.
    pub fn goal(&self) -> Point2 {
        self.goal
    }
}

impl Heuristic<NodeId, f64> for Euclidean<'_> {
    #[inline]
    fn estimate(&self, node: NodeId) -> f64 {
        match self.positions.get(node.index()) {
            Some(&p) if self.goal[0].is_finite() => distance(p, self.goal),
            _ => 0.0,
        }
    }
}
