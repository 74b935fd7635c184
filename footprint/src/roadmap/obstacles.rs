//! Obstacle polygons as convex parry parts, indexed by their boxes in an rstar tree, and the
//! footprint probes tested against them.
//!
//! A convex polygon is one [`ConvexPolygon`] part; a non-convex one is ear-clipped into
//! triangles (in f64, see [`Polygon::triangulate`]), one part each. Every part keeps its own
//! local origin (its first vertex), so parry's f32 arithmetic works on small coordinates even
//! far from the map origin.

use super::geometry::{Point2, Polygon, aabb_of};
use parry2d::math::{Pose, Vector};
use parry2d::query::intersection_test;
use parry2d::shape::{Ball, ConvexPolygon, Cuboid, Shape};
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{AABB, RTree};

/// Identifies an obstacle of a [`Roadmap`](super::Roadmap) (stable until it is removed).
#[derive(Copy, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub struct ObstacleId(pub u32);

/// A region the footprint must not overlap.
#[derive(Copy, Clone, Debug)]
pub(crate) enum Probe {
    /// The footprint swept along an edge: a rectangle (centre, half extents, heading).
    Rect {
        centre: Point2,
        half: Point2,
        angle: f64,
    },
    /// A disc (the footprint at a node, for any heading).
    Disc { centre: Point2, radius: f64 },
}

impl Probe {
    /// The probe's axis-aligned bounding box.
    pub(crate) fn aabb(&self) -> AABB<Point2> {
        match *self {
            Probe::Rect {
                centre,
                half,
                angle,
            } => {
                let (s, c) = angle.sin_cos();
                let ex = (half[0] * c).abs() + (half[1] * s).abs();
                let ey = (half[0] * s).abs() + (half[1] * c).abs();
                AABB::from_corners(
                    [centre[0] - ex, centre[1] - ey],
                    [centre[0] + ex, centre[1] + ey],
                )
            }
            Probe::Disc { centre, radius } => AABB::from_corners(
                [centre[0] - radius, centre[1] - radius],
                [centre[0] + radius, centre[1] + radius],
            ),
        }
    }

    fn centre(&self) -> Point2 {
        match *self {
            Probe::Rect { centre, .. } | Probe::Disc { centre, .. } => centre,
        }
    }

    /// Exact test (parry, f32 in the part's local frame) against one part.
    fn hits(&self, part: &Part) -> bool {
        let c = self.centre();
        let rel = Vector::new(
            (c[0] - part.origin[0]) as f32,
            (c[1] - part.origin[1]) as f32,
        );
        let identity = Pose::identity();
        let result = match *self {
            Probe::Rect { half, angle, .. } => {
                let shape = Cuboid::new(Vector::new(half[0] as f32, half[1] as f32));
                intersection_test(
                    &Pose::new(rel, angle as f32),
                    &shape as &dyn Shape,
                    &identity,
                    &part.shape,
                )
            }
            Probe::Disc { radius, .. } => {
                let shape = Ball::new(radius as f32);
                intersection_test(
                    &Pose::new(rel, 0.0),
                    &shape as &dyn Shape,
                    &identity,
                    &part.shape,
                )
            }
        };
        // An unsupported pair cannot happen for these shapes; count it as a collision.
        result.map_or(true, |r| r.intersecting)
    }
}

/// One convex piece of an obstacle.
#[derive(Clone, Debug)]
struct Part {
    origin: Point2,
    shape: ConvexPolygon,
}

impl Part {
    /// The counter-clockwise convex piece `piece` in its own f32 frame (origin: its first
    /// vertex), taken as it is: parry's hull and polyline constructors drop vertices whose
    /// edges turn by less than about 1.5°, which cuts slivers off (a gap of millimetres
    /// along a long edge, which a body then grazes unseen). `None` when the piece is not
    /// strictly convex in f32: a triangle flat at single precision has no area to collide
    /// with, and a larger piece is triangulated by the caller instead.
    fn new(piece: &[Point2]) -> Option<Part> {
        let origin = piece[0];
        let local: Vec<Vector> = piece
            .iter()
            .map(|p| Vector::new((p[0] - origin[0]) as f32, (p[1] - origin[1]) as f32))
            .collect();
        let n = local.len();
        let strictly_convex = (0..n).all(|i| {
            let (a, b, c) = (local[i], local[(i + 1) % n], local[(i + 2) % n]);
            (b - a).perp_dot(c - b) > 0.0
        });
        if n < 3 || !strictly_convex {
            return None;
        }
        ConvexPolygon::from_convex_polyline_unmodified(local).map(|shape| Part { origin, shape })
    }
}

#[derive(Clone, Debug)]
pub(crate) struct ObstacleRecord {
    pub polygon: Polygon,
    parts: Vec<Part>,
    /// Nodes whose disc this obstacle overlaps.
    pub blocked_nodes: Vec<u32>,
    /// Edges whose swept footprint this obstacle overlaps.
    pub blocked_edges: Vec<u32>,
}

impl ObstacleRecord {
    fn new(polygon: Polygon) -> Option<Self> {
        let pts = polygon.points();
        // A convex polygon is one part when it stays strictly convex in its f32 frame;
        // otherwise (non-convex, or vertices nearly collinear) it is cut into triangles.
        let whole = polygon.is_convex().then(|| Part::new(pts)).flatten();
        let parts = match whole {
            Some(part) => vec![part],
            None => polygon
                .triangulate()?
                .iter()
                .filter_map(|t| Part::new(&t.map(|i| pts[i])))
                .collect(),
        };
        if parts.is_empty() {
            return None;
        }
        Some(ObstacleRecord {
            polygon,
            parts,
            blocked_nodes: Vec::new(),
            blocked_edges: Vec::new(),
        })
    }

    /// Whether this obstacle overlaps the probe.
    pub(crate) fn hits(&self, probe: &Probe) -> bool {
        self.parts.iter().any(|p| probe.hits(p))
    }
}

type PartEntry = GeomWithData<Rectangle<Point2>, (u32, u32)>;

/// The obstacles of a roadmap: slots (ids are never reused) and an rstar tree of part boxes.
#[derive(Clone, Debug, Default)]
pub(crate) struct ObstacleSet {
    pub slots: Vec<Option<ObstacleRecord>>,
    tree: RTree<PartEntry>,
}

impl ObstacleSet {
    /// Adds a polygon; `None` when it has no usable area in f32.
    pub(crate) fn insert(&mut self, polygon: Polygon) -> Option<ObstacleId> {
        let rec = ObstacleRecord::new(polygon)?;
        let id = u32::try_from(self.slots.len()).ok()?;
        for (k, part) in rec.parts.iter().enumerate() {
            self.tree
                .insert(GeomWithData::new(part_rect(part), (id, k as u32)));
        }
        self.slots.push(Some(rec));
        Some(ObstacleId(id))
    }

    /// Removes an obstacle and returns its record.
    pub(crate) fn remove(&mut self, id: ObstacleId) -> Option<ObstacleRecord> {
        let rec = self.slots.get_mut(id.0 as usize)?.take()?;
        for (k, part) in rec.parts.iter().enumerate() {
            self.tree
                .remove(&GeomWithData::new(part_rect(part), (id.0, k as u32)));
        }
        Some(rec)
    }

    pub(crate) fn get(&self, id: ObstacleId) -> Option<&ObstacleRecord> {
        self.slots.get(id.0 as usize)?.as_ref()
    }

    pub(crate) fn get_mut(&mut self, id: ObstacleId) -> Option<&mut ObstacleRecord> {
        self.slots.get_mut(id.0 as usize)?.as_mut()
    }

    /// Appends to `out` the distinct obstacles overlapping `probe` (candidates from the tree,
    /// then parry).
    pub(crate) fn hits_into(&self, probe: &Probe, out: &mut Vec<u32>) {
        let first = out.len();
        for e in self.tree.locate_in_envelope_intersecting(probe.aabb()) {
            let (o, k) = e.data;
            if out[first..].contains(&o) {
                continue;
            }
            let rec = self.slots[o as usize]
                .as_ref()
                .expect("tree holds live parts");
            if probe.hits(&rec.parts[k as usize]) {
                out.push(o);
            }
        }
    }

    /// Whether any obstacle overlaps `probe`.
    pub(crate) fn any_hit(&self, probe: &Probe) -> bool {
        self.tree
            .locate_in_envelope_intersecting(probe.aabb())
            .any(|e| {
                let (o, k) = e.data;
                let rec = self.slots[o as usize]
                    .as_ref()
                    .expect("tree holds live parts");
                probe.hits(&rec.parts[k as usize])
            })
    }
}

fn part_rect(part: &Part) -> Rectangle<Point2> {
    let pts: Vec<Point2> = part
        .shape
        .points()
        .iter()
        .map(|v| [part.origin[0] + v.x as f64, part.origin[1] + v.y as f64])
        .collect();
    let (min, max) = aabb_of(&pts);
    // Pad by the f32 rounding of the local coordinates, so the box never misses a contact.
    let pad = 1e-5
        * (1.0
            + max[0]
                .abs()
                .max(max[1].abs())
                .max(min[0].abs())
                .max(min[1].abs()));
    Rectangle::from_corners([min[0] - pad, min[1] - pad], [max[0] + pad, max[1] + pad])
}
