//! Stencils: the cell offsets an oriented body (or a set of sampled bodies) overlaps,
//! computed once per heading with parry2d's exact cuboid–cuboid test.
//!
//! Every pose the planners check sits at a fixed offset from a cell centre (grid poses at
//! the centre, sweep samples at fixed fractions of a primitive), so its overlap with obstacle
//! squares depends only on the relative offsets. The stencil stores those offsets (as padded
//! index deltas, sorted by the distance of their square from the reference point); the exact
//! test of a pose is then a scan for an obstacle among the entries not closer than the
//! nearest obstacle (known from the distance field), plus a map-bounds check.

use parry2d::math::{Pose, Vector};
use parry2d::query::details::intersection_test_cuboid_cuboid;
use parry2d::shape::Cuboid;

/// One oriented rectangle relative to a cell centre: centre, angle, half extents (cells).
#[derive(Copy, Clone, Debug, PartialEq)]
pub(crate) struct Rect {
    pub cx: f64,
    pub cy: f64,
    pub angle: f64,
    pub hx: f64,
    pub hy: f64,
}

impl Rect {
    pub fn corners(&self) -> [(f64, f64); 4] {
        let (s, c) = self.angle.sin_cos();
        let at = |u: f64, v: f64| (self.cx + c * u - s * v, self.cy + s * u + c * v);
        [
            at(-self.hx, -self.hy),
            at(self.hx, -self.hy),
            at(self.hx, self.hy),
            at(-self.hx, self.hy),
        ]
    }

    /// Whether this rectangle, shifted by `(sx, sy)`, and the unit square centred on
    /// `(px, py)` intersect (closed sets), by parry2d. Coordinates are made relative before
    /// the f32 conversion.
    pub fn hits_square(&self, sx: f64, sy: f64, px: f64, py: f64) -> bool {
        let body = Cuboid::new(Vector::new(self.hx as f32, self.hy as f32));
        let square = Cuboid::new(Vector::new(0.5, 0.5));
        let rel = Pose::new(
            Vector::new((self.cx + sx - px) as f32, (self.cy + sy - py) as f32),
            self.angle as f32,
        );
        // Pose of the square in the body's frame.
        let pos12 = rel.inverse();
        intersection_test_cuboid_cuboid(&pos12, &body, &square)
    }
}

/// Distance from the origin to the unit square centred on `(dx, dy)`.
pub(crate) fn square_distance(dx: i32, dy: i32) -> f32 {
    let h = |t: i32| (f64::from(t.unsigned_abs()) - 0.5).max(0.0);
    h(dx).hypot(h(dy)) as f32
}

#[derive(Clone, Debug)]
pub(crate) struct Stencil {
    /// (padded index delta, distance of the square from the reference point), by distance.
    pub entries: Vec<(isize, f32)>,
    /// Bounding box of the rectangles relative to the reference point: min x, max x, min y,
    /// max y (cells).
    pub bounds: [f64; 4],
    /// Largest per-axis offset of any entry.
    pub reach: i32,
    /// Distance of the farthest entry.
    pub outer: f32,
}

impl Stencil {
    pub fn build(rects: &[Rect], stride: usize) -> Stencil {
        let mut bounds = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for r in rects {
            for (x, y) in r.corners() {
                bounds[0] = bounds[0].min(x);
                bounds[1] = bounds[1].max(x);
                bounds[2] = bounds[2].min(y);
                bounds[3] = bounds[3].max(y);
            }
        }
        let lo_x = (bounds[0] - 0.5).floor() as i32;
        let hi_x = (bounds[1] + 0.5).ceil() as i32;
        let lo_y = (bounds[2] - 0.5).floor() as i32;
        let hi_y = (bounds[3] + 0.5).ceil() as i32;
        let mut entries = Vec::new();
        let mut reach = 0;
        for dy in lo_y..=hi_y {
            for dx in lo_x..=hi_x {
                let (fx, fy) = (f64::from(dx), f64::from(dy));
                let hit = rects.iter().any(|r| {
                    // Cheap rejection by the rectangle's bounding circle.
                    let rad = r.hx.hypot(r.hy) + 0.75;
                    (r.cx - fx).hypot(r.cy - fy) <= rad && r.hits_square(0.0, 0.0, fx, fy)
                });
                if hit {
                    entries.push((
                        dx as isize + dy as isize * stride as isize,
                        square_distance(dx, dy),
                    ));
                    reach = reach.max(dx.abs()).max(dy.abs());
                }
            }
        }
        entries.sort_by(|a, b| a.1.total_cmp(&b.1));
        let outer = entries.last().map_or(0.0, |e| e.1);
        Stencil {
            entries,
            bounds,
            reach,
            outer,
        }
    }

    /// Whether the stencil placed at padded index `i` (map cell `(x, y)`) on a `w × h` map
    /// overlaps an obstacle (`free[j] == false`) or leaves the map, given that no obstacle is
    /// closer than `d` to the cell centre.
    #[inline]
    pub fn collides(
        &self,
        free: &[bool],
        i: usize,
        (x, y): (f64, f64),
        (w, h): (f64, f64),
        d: f32,
    ) -> bool {
        let b = &self.bounds;
        if x + b[0] < -0.5 || x + b[1] > w - 0.5 || y + b[2] < -0.5 || y + b[3] > h - 0.5 {
            return true;
        }
        let start = self.entries.partition_point(|e| e.1 < d - 1e-4);
        let base = i as isize;
        self.entries[start..]
            .iter()
            .any(|&(delta, _)| !free[(base + delta) as usize])
    }
}
