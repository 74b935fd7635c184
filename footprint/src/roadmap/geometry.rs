//! Plain f64 planar geometry of the roadmap: points, boxes, validated polygons.
//!
//! Nothing here uses parry: these are the exact predicates (point in polygon, convexity,
//! simplicity, ear clipping) that obstacles are validated and decomposed with.

use super::RoadmapError;

/// A point or vector of the plane, `[x, y]` in metres.
pub type Point2 = [f64; 2];

#[inline]
pub(crate) fn sub(a: Point2, b: Point2) -> Point2 {
    [a[0] - b[0], a[1] - b[1]]
}

#[inline]
pub(crate) fn cross(a: Point2, b: Point2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

#[inline]
pub(crate) fn dot(a: Point2, b: Point2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Euclidean distance between two points.
#[inline]
pub fn distance(a: Point2, b: Point2) -> f64 {
    let d = sub(b, a);
    (d[0] * d[0] + d[1] * d[1]).sqrt()
}

/// `(b - a) × (c - a)`: positive when `a, b, c` turn counter-clockwise.
#[inline]
pub(crate) fn orient(a: Point2, b: Point2, c: Point2) -> f64 {
    cross(sub(b, a), sub(c, a))
}

/// An axis-aligned rectangle `min ≤ p ≤ max` (sampling area of a probabilistic roadmap).
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: Point2,
    /// Upper-right corner.
    pub max: Point2,
}

impl Bounds {
    /// The box with corners `min` and `max`.
    ///
    /// # Errors
    /// [`RoadmapError::InvalidBounds`] unless both corners are finite and `min < max` on both axes.
    pub fn new(min: Point2, max: Point2) -> Result<Self, RoadmapError> {
        let b = Bounds { min, max };
        b.validate()?;
        Ok(b)
    }

    pub(crate) fn validate(&self) -> Result<(), RoadmapError> {
        let ok = self.min.iter().chain(&self.max).all(|v| v.is_finite())
            && self.min[0] < self.max[0]
            && self.min[1] < self.max[1];
        if ok {
            Ok(())
        } else {
            Err(RoadmapError::InvalidBounds {
                min: self.min,
                max: self.max,
            })
        }
    }

    /// Whether `p` lies in the box (borders included).
    pub fn contains(&self, p: Point2) -> bool {
        (self.min[0]..=self.max[0]).contains(&p[0]) && (self.min[1]..=self.max[1]).contains(&p[1])
    }
}

/// A simple polygon (no self-intersections), stored counter-clockwise.
///
/// ```
/// use adfa_footprint::roadmap::Polygon;
/// // An L shape given clockwise: stored counter-clockwise.
/// let l = Polygon::new(vec![[0.0, 0.0], [0.0, 2.0], [1.0, 2.0], [1.0, 1.0], [2.0, 1.0], [2.0, 0.0]]).unwrap();
/// assert!(l.contains([0.5, 1.5]));
/// assert!(!l.contains([1.5, 1.5]));
/// assert!(!l.is_convex());
/// assert!((l.area() - 3.0).abs() < 1e-12);
/// assert!(Polygon::new(vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]).is_err()); // a bow tie
/// ```
#[derive(Clone, PartialEq, Debug)]
pub struct Polygon {
    points: Vec<Point2>,
}

impl Polygon {
    /// Validates `points` as a simple polygon: at least three distinct vertices, all finite,
    /// non-zero area, no two edges crossing or touching except neighbours at their shared
    /// vertex. Repeated consecutive vertices (and a closing copy of the first) are dropped;
    /// clockwise input is reversed.
    ///
    /// # Errors
    /// [`RoadmapError::InvalidPolygon`] with the reason.
    pub fn new(mut points: Vec<Point2>) -> Result<Self, RoadmapError> {
        let bad = |reason: &str| Err(RoadmapError::InvalidPolygon(reason.to_string()));
        if points.iter().flatten().any(|v| !v.is_finite()) {
            return bad("a vertex coordinate is not finite");
        }
        points.dedup();
        while points.len() > 1 && points.first() == points.last() {
            points.pop();
        }
        if points.len() < 3 {
            return bad("fewer than 3 distinct vertices");
        }
        let area2 = signed_area2(&points);
        let scale = points
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1.0);
        if area2.abs() <= 1e-12 * scale * scale {
            return bad("zero area");
        }
        if area2 < 0.0 {
            points.reverse();
        }
        if !is_simple(&points) {
            return bad("edges cross or touch (the polygon is not simple)");
        }
        Ok(Polygon { points })
    }

    /// The axis-aligned rectangle with corners `min` and `max`.
    ///
    /// # Errors
    /// As [`Polygon::new`] (a rectangle of zero width or height, non-finite corners).
    pub fn rectangle(min: Point2, max: Point2) -> Result<Self, RoadmapError> {
        Polygon::new(vec![min, [max[0], min[1]], max, [min[0], max[1]]])
    }

    /// The regular polygon with `sides` vertices on the circle of `radius` around `centre`.
    ///
    /// # Errors
    /// As [`Polygon::new`] (fewer than 3 sides, zero or non-finite radius).
    pub fn regular(centre: Point2, radius: f64, sides: usize) -> Result<Self, RoadmapError> {
        let sides = sides.min(4096);
        let pts = (0..sides)
            .map(|i| {
                let a = core::f64::consts::TAU * i as f64 / sides as f64;
                [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
            })
            .collect();
        Polygon::new(pts)
    }

    /// The vertices, counter-clockwise.
    pub fn points(&self) -> &[Point2] {
        &self.points
    }

    /// The area (positive).
    pub fn area(&self) -> f64 {
        signed_area2(&self.points) / 2.0
    }

    /// The bounding box `(min, max)`.
    pub fn aabb(&self) -> (Point2, Point2) {
        aabb_of(&self.points)
    }

    /// Whether every interior angle is at most 180°.
    pub fn is_convex(&self) -> bool {
        let n = self.points.len();
        (0..n).all(|i| {
            let (a, b, c) = (
                self.points[i],
                self.points[(i + 1) % n],
                self.points[(i + 2) % n],
            );
            orient(a, b, c) >= 0.0
        })
    }

    /// Whether `p` lies strictly inside (even-odd rule; points on the boundary may go either way).
    pub fn contains(&self, p: Point2) -> bool {
        let mut inside = false;
        let n = self.points.len();
        let mut j = n - 1;
        for i in 0..n {
            let (a, b) = (self.points[i], self.points[j]);
            if (a[1] > p[1]) != (b[1] > p[1])
                && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]
            {
                inside = !inside;
            }
            j = i;
        }
        inside
    }

    /// Triangles `[i, j, k]` (counter-clockwise vertex indices) covering the polygon, by ear
    /// clipping in f64.
    pub(crate) fn triangulate(&self) -> Option<Vec<[usize; 3]>> {
        let pts = &self.points;
        let mut idx: Vec<usize> = (0..pts.len()).collect();
        let mut out = Vec::with_capacity(pts.len().saturating_sub(2));
        while idx.len() > 3 {
            let m = idx.len();
            let ear = (0..m).find(|&i| {
                let (a, b, c) = (idx[(i + m - 1) % m], idx[i], idx[(i + 1) % m]);
                if orient(pts[a], pts[b], pts[c]) <= 0.0 {
                    return false; // reflex or flat
                }
                idx.iter()
                    .filter(|&&q| q != a && q != b && q != c)
                    .all(|&q| !in_triangle_closed(pts[q], pts[a], pts[b], pts[c]))
            })?;
            out.push([idx[(ear + m - 1) % m], idx[ear], idx[(ear + 1) % m]]);
            idx.remove(ear);
        }
        out.push([idx[0], idx[1], idx[2]]);
        Some(out)
    }
}

pub(crate) fn aabb_of(points: &[Point2]) -> (Point2, Point2) {
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    for p in points {
        for k in 0..2 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    (min, max)
}

fn signed_area2(points: &[Point2]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| cross(points[i], points[(i + 1) % n]))
        .sum::<f64>()
}

fn in_triangle_closed(p: Point2, a: Point2, b: Point2, c: Point2) -> bool {
    orient(a, b, p) >= 0.0 && orient(b, c, p) >= 0.0 && orient(c, a, p) >= 0.0
}

/// Whether closed segments `ab` and `cd` share a point.
pub(crate) fn segments_intersect(a: Point2, b: Point2, c: Point2, d: Point2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: Point2, q: Point2, r: Point2, o: f64| {
        o == 0.0
            && r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4)
}

fn is_simple(points: &[Point2]) -> bool {
    let n = points.len();
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        for j in i + 1..n {
            let (c, d) = (points[j], points[(j + 1) % n]);
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if adjacent {
                // Neighbours share one vertex; they must not fold back onto each other.
                let (p, q, r) = if j == i + 1 { (a, b, d) } else { (c, a, b) };
                if orient(p, q, r) == 0.0 && dot(sub(p, q), sub(r, q)) > 0.0 {
                    return false;
                }
                continue;
            }
            if segments_intersect(a, b, c, d) {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangulation_covers_the_area() {
        let l = Polygon::new(vec![
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ])
        .unwrap();
        let tris = l.triangulate().unwrap();
        assert_eq!(tris.len(), 4);
        let p = l.points();
        let area: f64 = tris
            .iter()
            .map(|t| orient(p[t[0]], p[t[1]], p[t[2]]) / 2.0)
            .sum();
        assert!((area - l.area()).abs() < 1e-12);
        assert!(tris.iter().all(|t| orient(p[t[0]], p[t[1]], p[t[2]]) > 0.0));
    }

    #[test]
    fn invalid_polygons() {
        assert!(Polygon::new(vec![[0.0, 0.0], [1.0, 0.0]]).is_err());
        assert!(Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).is_err());
        assert!(Polygon::new(vec![[0.0, 0.0], [1.0, f64::NAN], [2.0, 1.0]]).is_err());
        assert!(Polygon::regular([0.0, 0.0], 0.0, 6).is_err());
        assert!(Polygon::regular([0.0, 0.0], 1.0, 2).is_err());
        // A spike folding back onto its edge.
        assert!(Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0]]).is_err());
        let sq = Polygon::rectangle([0.0, 0.0], [1.0, 1.0]).unwrap();
        assert!(sq.is_convex() && sq.contains([0.5, 0.5]) && !sq.contains([1.5, 0.5]));
        // Closing duplicate and repeated vertices are dropped.
        let t = Polygon::new(vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 0.0],
            [0.0, 1.0],
            [0.0, 0.0],
        ]);
        assert_eq!(t.unwrap().points().len(), 3);
    }
}
