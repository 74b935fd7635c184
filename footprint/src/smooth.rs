//! [`PathSmoother`]: shortcuts a planned path where the body's whole motion stays free.

use crate::body::CONTACT_TOLERANCE;
use crate::{PoseChecker, TURN_SAMPLE_GAP};
use adfa_grid_maps::{Cell, GridMap};
use thiserror::Error;

/// Why a path could not be smoothed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SmoothError {
    /// The path given is itself not executable: the body collides on the segment ending at
    /// vertex `to`, or turning in place at vertex `at` (vertex numbers along the polyline of
    /// direction changes).
    #[error("the raw path is not collision-free at vertex {vertex} ({what} at cell ({}, {}))", at.0, at.1)]
    RawPathCollides {
        /// Index of the vertex in [`SmoothedPath::raw_vertices`] order.
        vertex: usize,
        /// `"turn"` or `"segment"`.
        what: &'static str,
        /// The vertex's cell `(x, y)` (for a segment, the cell where it ends).
        at: (u32, u32),
    },
    /// A cell of the path is not on the grid the checker was built for.
    #[error("path cell {0} is not on the map")]
    OffMap(usize),
}

/// One pose of a smoothed path: the reference point (cells) and the heading (radians from +x
/// towards +y) the body has while it drives the segment starting there.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct SmoothPose {
    /// x in cells.
    pub x: f64,
    /// y in cells.
    pub y: f64,
    /// Heading in radians.
    pub theta: f64,
}

/// The result of [`PathSmoother::smooth`].
#[derive(Clone, Debug, PartialEq)]
pub struct SmoothedPath {
    /// The vertices of the smoothed polyline with the heading of the segment leaving each
    /// (the last keeps the heading it arrived with).
    pub poses: Vec<SmoothPose>,
    /// Length of the smoothed polyline, cells.
    pub length: f64,
    /// Direction changes of the smoothed path.
    pub turns: usize,
    /// Direction changes of the raw path.
    pub raw_turns: usize,
    /// Length of the raw path, cells.
    pub raw_length: f64,
    /// Number of vertices of the raw polyline (start, each direction change, end).
    pub raw_vertices: usize,
    /// Smallest distance-field value (cells) at the cells of the sampled reference points of
    /// the smoothed motion (the checker's field is capped just beyond the body's reach).
    pub min_clearance: f64,
}

/// Shortcuts a path (cells, e.g. an 8-connected footprint path or a lattice path's cells)
/// where the body can drive straight: the robot drives each segment with its heading along
/// the segment (translating along its own axis) and turns in place at the vertices.
///
/// Every candidate is footprint-checked, not by point line of sight: the segment's sweep by
/// body poses at most one body length apart (translation along the body's axis: their union is
/// the sweep exactly), each turn in place by sampled bodies grown to cover the gaps (at most
/// [`TURN_SAMPLE_GAP`] cells), all with the checker's exact oriented-rectangle test. With a
/// minimum clearance, sampled reference points must also keep that distance-field value.
/// Shortcuts replace sub-paths by straight segments, so the smoothed path is never longer
/// (triangle inequality); the raw path's own motion is checked the same way (an error if it
/// is not executable), so the result never collides.
///
/// ```
/// use adfa_footprint::{Footprint, FootprintGrid, PathSmoother, PoseChecker};
/// use adfa_grid_maps::{GridMap, MoveCosts};
/// use adfa_search_core::astar;
/// let grid = GridMap::new(40, 30).unwrap();
/// let fp = Footprint::new(0.4, 0.2, 0.1).unwrap();
/// let checker = PoseChecker::new(&grid, &fp).unwrap();
/// let space = FootprintGrid::new(&grid, &checker, MoveCosts::unit()).unwrap();
/// let (s, g) = (grid.cell(5, 5).unwrap(), grid.cell(30, 12).unwrap());
/// let path = astar(&space, s, g, space.octile(g)).unwrap().path.unwrap();
/// let smooth = PathSmoother::new(&grid, &checker).smooth(&path.nodes).unwrap();
/// assert!(smooth.length <= smooth.raw_length + 1e-9);
/// assert_eq!(smooth.turns, 0); // one straight segment
/// ```
#[derive(Copy, Clone, Debug)]
pub struct PathSmoother<'a> {
    grid: &'a GridMap,
    checker: &'a PoseChecker,
    min_clearance: f64,
}

/// Vertices of a polyline, cells.
type Polyline = Vec<(f64, f64)>;

fn heading(p: (f64, f64), q: (f64, f64)) -> f64 {
    (q.1 - p.1).atan2(q.0 - p.0)
}

pub(crate) fn angle_diff(a: f64, b: f64) -> f64 {
    let mut d = (b - a).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d -= std::f64::consts::TAU;
    }
    d
}

impl<'a> PathSmoother<'a> {
    /// A smoother with the checker's footprint on `grid` (no clearance requirement).
    pub fn new(grid: &'a GridMap, checker: &'a PoseChecker) -> Self {
        PathSmoother {
            grid,
            checker,
            min_clearance: 0.0,
        }
    }

    /// Shortcuts must also keep the reference point at least `cells` from obstacles (by the
    /// checker's distance field, at the sampled points' cells). The raw path is not held to
    /// it.
    pub fn with_min_clearance(mut self, cells: f64) -> Self {
        self.min_clearance = if cells.is_finite() {
            cells.max(0.0)
        } else {
            0.0
        };
        self
    }

    pub(crate) fn min_clearance(&self) -> f64 {
        self.min_clearance
    }

    pub(crate) fn checker(&self) -> &'a PoseChecker {
        self.checker
    }

    pub(crate) fn grid(&self) -> &'a GridMap {
        self.grid
    }

    fn point(&self, c: Cell) -> (f64, f64) {
        let (x, y) = self.grid.xy(c);
        (f64::from(x), f64::from(y))
    }

    /// Whether driving straight from `p` to `q` (heading along the segment) is free, and
    /// (with `clear`) keeps the clearance; returns the smallest field value seen.
    fn segment(&self, p: (f64, f64), q: (f64, f64), clear: bool) -> Option<f64> {
        let body = self.checker.body();
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let len = dx.hypot(dy);
        let th = dy.atan2(dx);
        let step = (2.0 * (body.hl - CONTACT_TOLERANCE)).clamp(1e-3, 0.5);
        let n = (len / step).ceil().max(1.0) as usize;
        let mut min_d = f64::INFINITY;
        for j in 0..=n {
            let t = j as f64 / n as f64;
            let (x, y) = (p.0 + t * dx, p.1 + t * dy);
            if self.checker.rect_collides(&body.tested(x, y, th)) {
                return None;
            }
            let d = self
                .grid
                .offset((0, 0), x.round() as i64, y.round() as i64)
                .map_or(0.0, |c| f64::from(self.checker.field().distance(c)));
            min_d = min_d.min(d);
            if clear && d < self.min_clearance {
                return None;
            }
        }
        Some(min_d)
    }

    /// Whether turning in place at `p` from `a` to `b` (the shorter way) sweeps free space.
    fn turn(&self, p: (f64, f64), a: f64, b: f64) -> bool {
        let d = angle_diff(a, b);
        if d.abs() < 1e-12 {
            return true;
        }
        let body = self.checker.body();
        let r = body.r_circ.max(1e-9);
        let max_step = 4.0 * (TURN_SAMPLE_GAP / (2.0 * r)).min(1.0).asin();
        let n = (d.abs() / max_step).ceil().max(1.0) as usize;
        let step = d / n as f64;
        let grow = 2.0 * r * (step.abs() / 4.0).sin();
        (0..=n).all(|j| {
            let th = a + step * j as f64;
            !self
                .checker
                .rect_collides(&body.rect(p.0, p.1, th, grow - CONTACT_TOLERANCE))
        })
    }

    /// The raw polyline of `path`: start, each direction change, end (repeated cells
    /// collapsed).
    fn vertices(&self, path: &[Cell]) -> Result<(Vec<Cell>, Polyline), SmoothError> {
        for (i, &c) in path.iter().enumerate() {
            if !self.grid.contains(c) {
                return Err(SmoothError::OffMap(i));
            }
        }
        let mut cells: Vec<Cell> = path.to_vec();
        cells.dedup();
        let mut verts: Vec<(f64, f64)> = Vec::new();
        for (i, &c) in cells.iter().enumerate() {
            let p = self.point(c);
            if i == 0 || i + 1 == cells.len() {
                verts.push(p);
                continue;
            }
            let (a, b) = (self.point(cells[i - 1]), self.point(cells[i + 1]));
            let d1 = (p.1 - a.1).atan2(p.0 - a.0);
            let d2 = (b.1 - p.1).atan2(b.0 - p.0);
            if angle_diff(d1, d2).abs() > 1e-9 {
                verts.push(p);
            }
        }
        Ok((cells, verts))
    }

    /// The raw motion of the polyline `verts`: each segment driven with the body along it,
    /// each direction change a turn in place (the shorter way).
    fn check_vertices(&self, verts: &[(f64, f64)]) -> Result<(), SmoothError> {
        let at = |p: (f64, f64)| (p.0 as u32, p.1 as u32);
        for (k, w) in verts.windows(2).enumerate() {
            if self.segment(w[0], w[1], false).is_none() {
                return Err(SmoothError::RawPathCollides {
                    vertex: k + 1,
                    what: "segment",
                    at: at(w[1]),
                });
            }
            if k > 0 && !self.turn(w[0], heading(verts[k - 1], w[0]), heading(w[0], w[1])) {
                return Err(SmoothError::RawPathCollides {
                    vertex: k,
                    what: "turn",
                    at: at(w[0]),
                });
            }
        }
        Ok(())
    }

    /// Checks that the body can execute `path` as it stands: each straight run of cells
    /// driven with the body along it, each direction change a turn in place the shorter way
    /// (the motion [`PathSmoother::smooth`] starts from). Use it on paths of models that do
    /// not check the body themselves, such as a point path on a dilated map.
    ///
    /// ```
    /// use adfa_footprint::{Footprint, PathSmoother, PoseChecker, SmoothError};
    /// use adfa_grid_maps::GridMap;
    /// let mut grid = GridMap::new(20, 20).unwrap();
    /// grid.set_free(14, 12, false).unwrap();
    /// let fp = Footprint::new(0.6, 0.2, 0.1).unwrap(); // 6 × 2 cells
    /// let checker = PoseChecker::new(&grid, &fp).unwrap();
    /// let sm = PathSmoother::new(&grid, &checker);
    /// let g = &grid;
    /// let row = |y, x0, x1| (x0..=x1).map(move |x| g.cell(x, y).unwrap());
    /// assert!(sm.check(&row(10, 3, 16).collect::<Vec<_>>()).is_ok());
    /// // Turning south at (12, 10): the front of the body sweeps over the obstacle.
    /// let turn: Vec<_> = row(10, 3, 12).chain((11..=16).map(|y| g.cell(12, y).unwrap())).collect();
    /// assert!(matches!(
    ///     sm.check(&turn),
    ///     Err(SmoothError::RawPathCollides { what: "turn", at: (12, 10), .. })
    /// ));
    /// ```
    ///
    /// # Errors
    /// As [`PathSmoother::smooth`]: [`SmoothError::OffMap`], [`SmoothError::RawPathCollides`].
    pub fn check(&self, path: &[Cell]) -> Result<(), SmoothError> {
        let (_, verts) = self.vertices(path)?;
        self.check_vertices(&verts)
    }

    /// Smooths `path` (consecutive cells, repeated cells allowed: turns in place of a lattice
    /// path collapse). The robot starts with the heading of the first segment.
    ///
    /// # Errors
    /// [`SmoothError::OffMap`] for a cell outside the map; [`SmoothError::RawPathCollides`]
    /// when the raw path's own motion (segments with the body along them, turns in place at
    /// its direction changes) is not free, e.g. an 8-connected footprint path that turns
    /// where the body cannot.
    pub fn smooth(&self, path: &[Cell]) -> Result<SmoothedPath, SmoothError> {
        let (cells, verts) = self.vertices(path)?;
        let dist = |p: (f64, f64), q: (f64, f64)| (q.0 - p.0).hypot(q.1 - p.1);
        let raw_length: f64 = verts.windows(2).map(|w| dist(w[0], w[1])).sum();
        let raw_turns = verts.len().saturating_sub(2);
        if verts.len() < 2 {
            let p = verts.first().copied().unwrap_or((0.0, 0.0));
            let d = cells
                .first()
                .map_or(0.0, |&c| f64::from(self.checker.field().distance(c)));
            return Ok(SmoothedPath {
                poses: vec![SmoothPose {
                    x: p.0,
                    y: p.1,
                    theta: 0.0,
                }],
                length: 0.0,
                turns: 0,
                raw_turns: 0,
                raw_length: 0.0,
                raw_vertices: verts.len(),
                min_clearance: d,
            });
        }
        // The raw motion must be executable (else nothing built on it is).
        self.check_vertices(&verts)?;
        // Greedy shortcuts: from each anchor, the farthest vertex reachable by one free
        // segment whose turn at the anchor (from the heading the robot arrived with) is free;
        // the raw next vertex always qualifies.
        let mut out: Vec<usize> = vec![0];
        let mut arrive: Option<f64> = None;
        let mut i = 0;
        while i + 1 < verts.len() {
            let mut best = i + 1;
            for j in (i + 2..verts.len()).rev() {
                let th = heading(verts[i], verts[j]);
                if arrive.is_none_or(|a| self.turn(verts[i], a, th))
                    && self.segment(verts[i], verts[j], true).is_some()
                {
                    // The turn at `j` towards the next raw vertex must stay possible.
                    let ok_next = j + 1 >= verts.len()
                        || self.turn(verts[j], th, heading(verts[j], verts[j + 1]));
                    if ok_next {
                        best = j;
                        break;
                    }
                }
            }
            if best == i + 1 {
                // The raw step: its turn at `i` from the shortcut heading must be free too.
                let th = heading(verts[i], verts[i + 1]);
                if let Some(a) = arrive {
                    if !self.turn(verts[i], a, th) {
                        // Fall back to the raw vertex before the shortcut's end.
                        return Err(SmoothError::RawPathCollides {
                            vertex: i,
                            what: "turn",
                            at: (verts[i].0 as u32, verts[i].1 as u32),
                        });
                    }
                }
            }
            arrive = Some(heading(verts[i], verts[best]));
            out.push(best);
            i = best;
        }
        let mut poses = Vec::with_capacity(out.len());
        let mut length = 0.0;
        let mut min_clearance = f64::INFINITY;
        let mut turns = 0;
        let mut last_th: Option<f64> = None;
        for (k, &v) in out.iter().enumerate() {
            let p = verts[v];
            let th = match out.get(k + 1) {
                Some(&n) => heading(p, verts[n]),
                None => last_th.unwrap_or(0.0),
            };
            if let (Some(a), true) = (last_th, k + 1 < out.len()) {
                if angle_diff(a, th).abs() > 1e-9 {
                    turns += 1;
                }
            }
            if let Some(&n) = out.get(k + 1) {
                length += dist(p, verts[n]);
                let m = self.segment(p, verts[n], false).unwrap_or(0.0);
                min_clearance = min_clearance.min(m);
            }
            poses.push(SmoothPose {
                x: p.0,
                y: p.1,
                theta: th,
            });
            last_th = Some(th);
        }
        Ok(SmoothedPath {
            poses,
            length,
            turns,
            raw_turns,
            raw_length,
            raw_vertices: verts.len(),
            min_clearance,
        })
    }
}
