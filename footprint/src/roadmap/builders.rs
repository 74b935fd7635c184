//! Roadmap builders: a seeded probabilistic roadmap and a visibility graph over inflated
//! obstacle corners.

use super::geometry::{Bounds, Point2, Polygon, orient, sub};
use super::graph::{NodeId, Roadmap};
use super::obstacles::ObstacleId;
use super::{RoadmapConfig, RoadmapError};
use adfa_search_core::rng::SplitMix64;

/// Settings of a probabilistic roadmap (PRM): uniform samples in a box, each connected to its
/// `neighbours` nearest samples.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct PrmConfig {
    /// Sampling area.
    pub bounds: Bounds,
    /// Number of usable nodes to place.
    pub samples: usize,
    /// Each node is connected to this many nearest nodes (k-nearest PRM).
    pub neighbours: usize,
    /// Connections longer than this (metres) are not tried (default: unlimited).
    pub max_edge_length: f64,
    /// Seed of the sampler: the same seed and obstacles give the same roadmap.
    pub seed: u64,
    /// Keep candidate edges that obstacles block (so that removing an obstacle frees them);
    /// default true. With false only the edges usable at build time are stored.
    pub keep_blocked_edges: bool,
    /// Give up after this many samples in total, usable or not (default `20 × samples`): a
    /// nearly full map yields fewer nodes instead of looping.
    pub max_attempts: usize,
}

impl PrmConfig {
    /// `samples` nodes in `bounds`, k = `neighbours`, seeded with `seed`.
    pub fn new(bounds: Bounds, samples: usize, neighbours: usize, seed: u64) -> Self {
        PrmConfig {
            bounds,
            samples,
            neighbours,
            max_edge_length: f64::INFINITY,
            seed,
            keep_blocked_edges: true,
            max_attempts: samples.saturating_mul(20),
        }
    }

    fn validate(&self) -> Result<(), RoadmapError> {
        self.bounds.validate()?;
        if self.max_edge_length.is_nan() || self.max_edge_length <= 0.0 {
            return Err(RoadmapError::InvalidSetting(format!(
                "max_edge_length {} must be positive",
                self.max_edge_length
            )));
        }
        if self.samples > u32::MAX as usize / 2 {
            return Err(RoadmapError::TooLarge);
        }
        Ok(())
    }
}

/// Settings of a visibility graph: a node just outside every convex obstacle corner, offset
/// by the node radius (the inscribed radius plus clearance, see
/// [`RoadmapConfig::node_radius`]) plus `margin`, and an edge between every two nodes the
/// footprint can drive between.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct VisibilityConfig {
    /// Extra offset of corner nodes beyond the node radius, metres (default 1 mm), so that
    /// nodes do not sit exactly on the boundary of the free space.
    pub margin: f64,
    /// Drop corner nodes outside this box (default: none dropped).
    pub bounds: Option<Bounds>,
    /// A sharp corner whose mitred offset point would lie farther than `max_miter` times the
    /// offset from the corner gets two bevel nodes instead (default 2).
    pub max_miter: f64,
    /// Keep blocked node pairs as (unusable) edges; default false, since a visibility graph
    /// has `O(n²)` candidate pairs.
    pub keep_blocked_edges: bool,
}

impl Default for VisibilityConfig {
    fn default() -> Self {
        VisibilityConfig {
            margin: 1e-3,
            bounds: None,
            max_miter: 2.0,
            keep_blocked_edges: false,
        }
    }
}

impl VisibilityConfig {
    fn validate(&self) -> Result<(), RoadmapError> {
        if !(self.margin.is_finite() && self.margin >= 0.0) {
            return Err(RoadmapError::InvalidSetting(format!(
                "margin {} must be a non-negative distance",
                self.margin
            )));
        }
        if !(self.max_miter.is_finite() && self.max_miter >= 1.0) {
            return Err(RoadmapError::InvalidSetting(format!(
                "max_miter {} must be at least 1",
                self.max_miter
            )));
        }
        if let Some(b) = &self.bounds {
            b.validate()?;
        }
        Ok(())
    }
}

impl Roadmap {
    /// A probabilistic roadmap among `obstacles`.
    ///
    /// # Errors
    /// Invalid config, bounds or settings; [`RoadmapError::InvalidPolygon`].
    pub fn prm(
        config: RoadmapConfig,
        obstacles: Vec<Polygon>,
        prm: &PrmConfig,
    ) -> Result<Roadmap, RoadmapError> {
        let mut rm = Roadmap::new(config)?;
        for p in obstacles {
            rm.add_obstacle(p)?;
        }
        rm.add_prm_samples(prm)?;
        Ok(rm)
    }

    /// A visibility graph among `obstacles`.
    ///
    /// ```
    /// use adfa_footprint::roadmap::{Polygon, Roadmap, RoadmapConfig, VisibilityConfig};
    /// use adfa_search_core::astar;
    /// let box_ = Polygon::rectangle([2.0, -1.0], [3.0, 1.0]).unwrap();
    /// let mut rm = Roadmap::visibility(RoadmapConfig::new(0.5, 0.5).unwrap(), vec![box_], &VisibilityConfig::default()).unwrap();
    /// assert_eq!(rm.node_count(), 4); // one node per corner
    /// let s = rm.add_node([0.0, 0.0]).unwrap();
    /// let g = rm.add_node([5.0, 0.0]).unwrap();
    /// rm.connect_visible(s).unwrap();
    /// rm.connect_visible(g).unwrap();
    /// let path = astar(&rm, s, g, rm.euclidean(g)).unwrap().solution().unwrap().clone();
    /// assert_eq!(path.nodes.len(), 4); // start, two corners on one side, goal
    /// assert!(path.cost > 5.0 && path.cost < 6.0);
    /// ```
    ///
    /// # Errors
    /// Invalid config or settings; [`RoadmapError::InvalidPolygon`].
    pub fn visibility(
        config: RoadmapConfig,
        obstacles: Vec<Polygon>,
        vis: &VisibilityConfig,
    ) -> Result<Roadmap, RoadmapError> {
        let mut rm = Roadmap::new(config)?;
        for p in obstacles {
            rm.add_obstacle(p)?;
        }
        rm.add_visibility_nodes(vis)?;
        Ok(rm)
    }

    /// Adds PRM samples (only usable positions) and connects each to its nearest nodes, old
    /// or new. Returns the new nodes.
    ///
    /// # Errors
    /// Invalid bounds or settings; [`RoadmapError::TooLarge`].
    pub fn add_prm_samples(&mut self, prm: &PrmConfig) -> Result<Vec<NodeId>, RoadmapError> {
        prm.validate()?;
        let mut rng = SplitMix64::new(prm.seed);
        let (lo, hi) = (prm.bounds.min, prm.bounds.max);
        let mut accepted = Vec::with_capacity(prm.samples);
        let mut attempts = 0usize;
        while accepted.len() < prm.samples && attempts < prm.max_attempts {
            attempts += 1;
            let p = [rng.range(lo[0], hi[0]), rng.range(lo[1], hi[1])];
            if self.point_is_free(p) {
                accepted.push(p);
            }
        }
        // Number the samples along a Z-order curve: nodes close in the plane get close ids,
        // so a search touches far fewer cache lines than with ids in sampling order.
        accepted.sort_by_cached_key(|&p| morton_key(p, &prm.bounds));
        let mut added = Vec::with_capacity(accepted.len());
        for p in accepted {
            added.push(NodeId(self.push_node(p)?));
        }
        self.rebuild_node_tree();
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(added.len() * prm.neighbours);
        for &n in &added {
            let p = self.position(n).expect("just added");
            let max2 = prm.max_edge_length * prm.max_edge_length;
            pairs.extend(
                self.nearest_with_distance_2(p)
                    .filter(|&(m, q, _)| m != n.0 && q != p)
                    .take_while(|&(_, _, d2)| d2 <= max2)
                    .take(prm.neighbours)
                    .map(|(m, _, _)| (n.0.min(m), n.0.max(m))),
            );
        }
        pairs.sort_unstable();
        pairs.dedup();
        for (a, b) in pairs {
            self.push_edge_checked(a, b, !prm.keep_blocked_edges)?;
        }
        self.rebuild_edge_tree();
        Ok(added)
    }

    /// Adds a node outside every convex corner of every obstacle (inflated by the node radius
    /// plus the margin; see [`VisibilityConfig`]) where the footprint can stand, and connects
    /// each new node to every node, old or new, it can drive to. Returns the new nodes.
    ///
    /// # Errors
    /// Invalid settings; [`RoadmapError::TooLarge`].
    pub fn add_visibility_nodes(
        &mut self,
        vis: &VisibilityConfig,
    ) -> Result<Vec<NodeId>, RoadmapError> {
        vis.validate()?;
        let offset = self.config().node_radius() + vis.margin;
        let mut candidates: Vec<Point2> = Vec::new();
        let ids: Vec<ObstacleId> = self.obstacles().map(|(id, _)| id).collect();
        for id in ids {
            let poly = self.obstacle(id).expect("listed").points();
            corner_offsets(poly, offset, vis.max_miter, &mut candidates);
        }
        let mut added = Vec::new();
        for p in candidates {
            if vis.bounds.is_some_and(|b| !b.contains(p)) || !self.point_is_free(p) {
                continue;
            }
            added.push(NodeId(self.push_node(p)?));
        }
        self.rebuild_node_tree();
        let total = self.node_count() as u32;
        let first_new = added.first().map_or(total, |n| n.0);
        for &n in &added {
            for m in 0..total {
                // Each new-new pair once (m < n), each new-old pair once.
                if m == n.0 || (m >= first_new && m > n.0) || !self.is_node_free(NodeId(m)) {
                    continue;
                }
                self.push_edge_checked(n.0, m, !vis.keep_blocked_edges)?;
            }
        }
        self.rebuild_edge_tree();
        Ok(added)
    }
}

/// The Z-order (Morton) key of `p` quantised to 16 bits per axis over `bounds`.
fn morton_key(p: Point2, bounds: &Bounds) -> u32 {
    let q = |v: f64, lo: f64, hi: f64| (((v - lo) / (hi - lo)).clamp(0.0, 1.0) * 65535.0) as u32;
    let spread = |mut x: u32| {
        x &= 0xFFFF;
        x = (x | (x << 8)) & 0x00FF_00FF;
        x = (x | (x << 4)) & 0x0F0F_0F0F;
        x = (x | (x << 2)) & 0x3333_3333;
        (x | (x << 1)) & 0x5555_5555
    };
    spread(q(p[0], bounds.min[0], bounds.max[0]))
        | (spread(q(p[1], bounds.min[1], bounds.max[1])) << 1)
}

/// Offset points outside the convex corners of a counter-clockwise polygon.
fn corner_offsets(poly: &[Point2], offset: f64, max_miter: f64, out: &mut Vec<Point2>) {
    let n = poly.len();
    let right_normal = |d: Point2| {
        let len = d[0].hypot(d[1]);
        [d[1] / len, -d[0] / len]
    };
    for i in 0..n {
        let (prev, v, next) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
        if orient(prev, v, next) <= 0.0 {
            continue; // reflex or flat: never on a shortest path around this polygon
        }
        let n1 = right_normal(sub(v, prev));
        let n2 = right_normal(sub(next, v));
        let denom = 1.0 + n1[0] * n2[0] + n1[1] * n2[1];
        let miter = [(n1[0] + n2[0]) / denom, (n1[1] + n2[1]) / denom];
        if denom > 1e-9 && miter[0].hypot(miter[1]) <= max_miter {
            out.push([v[0] + offset * miter[0], v[1] + offset * miter[1]]);
        } else {
            out.push([v[0] + offset * n1[0], v[1] + offset * n1[1]]);
            out.push([v[0] + offset * n2[0], v[1] + offset * n2[1]]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_corners_are_mitred_at_the_offset() {
        let sq = Polygon::rectangle([0.0, 0.0], [1.0, 1.0]).unwrap();
        let mut out = Vec::new();
        corner_offsets(sq.points(), 0.5, 2.0, &mut out);
        assert_eq!(out.len(), 4);
        for p in &out {
            // Each lies diagonally out from a corner, 0.5 away from both sides.
            let dx = if p[0] > 0.5 { p[0] - 1.0 } else { -p[0] };
            let dy = if p[1] > 0.5 { p[1] - 1.0 } else { -p[1] };
            assert!(
                (dx - 0.5).abs() < 1e-12 && (dy - 0.5).abs() < 1e-12,
                "{p:?}"
            );
        }
        // A needle-sharp triangle gets bevel pairs at its sharp corners.
        let tri = Polygon::new(vec![[0.0, 0.0], [10.0, 0.5], [0.0, 1.0]]).unwrap();
        let mut out = Vec::new();
        corner_offsets(tri.points(), 0.1, 2.0, &mut out);
        assert_eq!(out.len(), 4); // the sharp tip beveled (2), the two base corners mitred
    }
}
