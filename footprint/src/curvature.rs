//! [`PathSmoother::round_corners`]: a light curvature pass over a smoothed path, rounding
//! its corners with body-checked circular arcs.

use crate::body::CONTACT_TOLERANCE;
use crate::smooth::angle_diff;
use crate::{PathSmoother, SmoothPose, SmoothedPath, TURN_SAMPLE_GAP};

/// Smallest arc radius tried, cells (a corner that takes no arc this wide stays a turn in
/// place).
pub const MIN_ARC_RADIUS: f64 = 1.0;

/// One piece of a [`RoundedPath`] (cells; headings in radians from +x towards +y).
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum PathPiece {
    /// Drive straight from `from` to `to` with the body along the segment.
    Line {
        /// Start point.
        from: (f64, f64),
        /// End point.
        to: (f64, f64),
    },
    /// Drive along a circular arc, the body tangent to it (heading = the arc's direction).
    Arc {
        /// Centre of the circle.
        centre: (f64, f64),
        /// Radius.
        radius: f64,
        /// Heading at the arc's start.
        heading: f64,
        /// Signed heading change along the arc (positive: towards +y).
        sweep: f64,
    },
    /// Turn in place at `at` from `heading` by `sweep` (the shorter way).
    Turn {
        /// The reference point.
        at: (f64, f64),
        /// Heading before the turn.
        heading: f64,
        /// Signed heading change.
        sweep: f64,
    },
}

impl PathPiece {
    /// The pose at fraction `t` (0..=1) of the piece.
    pub fn pose_at(&self, t: f64) -> SmoothPose {
        match *self {
            PathPiece::Line { from, to } => SmoothPose {
                x: from.0 + t * (to.0 - from.0),
                y: from.1 + t * (to.1 - from.1),
                theta: (to.1 - from.1).atan2(to.0 - from.0),
            },
            PathPiece::Arc {
                centre,
                radius,
                heading,
                sweep,
            } => arc_pose(centre, radius, heading, sweep, t),
            PathPiece::Turn { at, heading, sweep } => SmoothPose {
                x: at.0,
                y: at.1,
                theta: heading + t * sweep,
            },
        }
    }

    /// Distance the reference point travels, cells (0 for a turn in place).
    pub fn length(&self) -> f64 {
        match *self {
            PathPiece::Line { from, to } => (to.0 - from.0).hypot(to.1 - from.1),
            PathPiece::Arc { radius, sweep, .. } => radius * sweep.abs(),
            PathPiece::Turn { .. } => 0.0,
        }
    }
}

/// The pose at fraction `t` of an arc: the reference point at `centre + σ·r·(sin θ, −cos θ)`
/// with `θ` the heading and `σ` the sweep's sign (the centre on the inner side).
fn arc_pose(centre: (f64, f64), r: f64, heading: f64, sweep: f64, t: f64) -> SmoothPose {
    let th = heading + t * sweep;
    let s = sweep.signum();
    SmoothPose {
        x: centre.0 + s * r * th.sin(),
        y: centre.1 - s * r * th.cos(),
        theta: th,
    }
}

/// The result of [`PathSmoother::round_corners`].
#[derive(Clone, Debug, PartialEq)]
pub struct RoundedPath {
    /// The motion, piece by piece, each starting where the previous one ends.
    pub pieces: Vec<PathPiece>,
    /// Distance travelled, cells (never more than the smoothed path's).
    pub length: f64,
    /// Corners rounded by an arc.
    pub arcs: usize,
    /// Corners left as turns in place (no free arc of radius ≥ [`MIN_ARC_RADIUS`]).
    pub turns_in_place: usize,
    /// Largest heading change per cell driven on an arc (`1 / radius`; 0 without arcs).
    pub max_curvature: f64,
    /// Smallest distance-field value (cells) at the sampled reference points of the arcs and
    /// of the smoothed path ([`SmoothedPath::min_clearance`]).
    pub min_clearance: f64,
}

impl PathSmoother<'_> {
    /// Rounds each corner of `path` (from [`PathSmoother::smooth`] with this smoother) with
    /// the widest circular arc, tangent to both segments, of radius at most `max_radius`
    /// cells (halving down to [`MIN_ARC_RADIUS`]) whose tangent points stay within the
    /// middle of each adjacent segment and whose motion is free: bodies sampled along the
    /// arc, each grown by half the largest distance any body point travels to the next
    /// sample (so the sweep is covered, conservative by at most [`TURN_SAMPLE_GAP`]), with
    /// the checker's exact test; the sampled reference points keep the smoother's minimum
    /// clearance, or the smoothed path's own if lower. A corner without such an arc stays a
    /// turn in place. The straight pieces are parts of the smoothed segments, so the motion
    /// stays collision-free, and an arc is shorter than the two tangent pieces it replaces
    /// (`r·|φ| ≤ 2·r·tan(|φ|/2)`), so the path is never longer.
    ///
    /// Corners sharper than 170° stay turns in place.
    ///
    /// ```
    /// use adfa_footprint::{Footprint, PathSmoother, PoseChecker};
    /// use adfa_grid_maps::GridMap;
    /// let mut grid = GridMap::new(40, 40).unwrap();
    /// for y in 8..40 {
    ///     for x in 0..30 {
    ///         grid.set_free(x, y, false).unwrap(); // inside the corner: no shortcut
    ///     }
    /// }
    /// let fp = Footprint::new(0.4, 0.2, 0.1).unwrap();
    /// let checker = PoseChecker::new(&grid, &fp).unwrap();
    /// let sm = PathSmoother::new(&grid, &checker);
    /// let path: Vec<_> = (5..=35)
    ///     .map(|x| grid.cell(x, 4).unwrap())
    ///     .chain((5..=35).map(|y| grid.cell(35, y).unwrap()))
    ///     .collect();
    /// let s = sm.smooth(&path).unwrap();
    /// assert_eq!(s.turns, 1);
    /// let r = sm.round_corners(&s, 5.0);
    /// assert!(r.length < s.length);
    /// assert_eq!((r.arcs, r.turns_in_place), (1, 0));
    /// ```
    pub fn round_corners(&self, path: &SmoothedPath, max_radius: f64) -> RoundedPath {
        let pts: Vec<(f64, f64)> = path.poses.iter().map(|p| (p.x, p.y)).collect();
        let keep = self.min_clearance().min(path.min_clearance);
        let seg = |k: usize| {
            let (p, q) = (pts[k], pts[k + 1]);
            ((q.0 - p.0).hypot(q.1 - p.1), (q.1 - p.1).atan2(q.0 - p.0))
        };
        let mut out = RoundedPath {
            pieces: Vec::new(),
            length: 0.0,
            arcs: 0,
            turns_in_place: 0,
            max_curvature: 0.0,
            min_clearance: path.min_clearance,
        };
        let Some(&first) = pts.first() else {
            return out;
        };
        let mut cur = first;
        for (k, &p) in pts
            .iter()
            .enumerate()
            .take(pts.len().saturating_sub(1))
            .skip(1)
        {
            let ((l_in, a), (l_out, b)) = (seg(k - 1), seg(k));
            let phi = angle_diff(a, b);
            if phi.abs() < 1e-9 {
                continue;
            }
            let arc = if phi.abs() <= 170f64.to_radians() {
                self.widest_arc(p, a, phi, 0.5 * l_in.min(l_out), max_radius, keep)
            } else {
                None
            };
            match arc {
                Some((r, t, centre, clearance)) => {
                    let start = (p.0 - a.cos() * t, p.1 - a.sin() * t);
                    out.pieces.push(PathPiece::Line {
                        from: cur,
                        to: start,
                    });
                    out.pieces.push(PathPiece::Arc {
                        centre,
                        radius: r,
                        heading: a,
                        sweep: phi,
                    });
                    cur = (p.0 + b.cos() * t, p.1 + b.sin() * t);
                    out.arcs += 1;
                    out.max_curvature = out.max_curvature.max(1.0 / r);
                    out.min_clearance = out.min_clearance.min(clearance);
                }
                None => {
                    out.pieces.push(PathPiece::Line { from: cur, to: p });
                    out.pieces.push(PathPiece::Turn {
                        at: p,
                        heading: a,
                        sweep: phi,
                    });
                    cur = p;
                    out.turns_in_place += 1;
                }
            }
        }
        if let Some(&last) = pts.last() {
            if pts.len() > 1 {
                out.pieces.push(PathPiece::Line {
                    from: cur,
                    to: last,
                });
            }
        }
        // Lines of zero length (a tangent point on a vertex) carry no motion.
        out.pieces
            .retain(|q| !matches!(q, PathPiece::Line { .. }) || q.length() > 1e-12);
        out.length = out.pieces.iter().map(PathPiece::length).sum();
        out
    }

    /// The widest free arc at corner `p` (arriving at heading `a`, turning by `phi`) with
    /// tangent length at most `room`: (radius, tangent length, centre, smallest field value).
    fn widest_arc(
        &self,
        p: (f64, f64),
        a: f64,
        phi: f64,
        room: f64,
        max_radius: f64,
        keep: f64,
    ) -> Option<(f64, f64, (f64, f64), f64)> {
        let half = (phi.abs() / 2.0).tan();
        let body = self.checker().body();
        let mut r = max_radius;
        while r >= MIN_ARC_RADIUS {
            let t = r * half;
            if t <= room {
                let start = (p.0 - a.cos() * t, p.1 - a.sin() * t);
                let s = phi.signum();
                let centre = (start.0 - s * r * a.sin(), start.1 + s * r * a.cos());
                // A body point at distance ρ ≤ r_circ from the reference point travels at
                // most (r + ρ)·δ between samples δ apart in heading, so every point of the
                // sweep is within half of that of one of the two sampled bodies.
                let reach = r + body.r_circ.max(1e-9);
                let n = (phi.abs() * reach / (2.0 * TURN_SAMPLE_GAP))
                    .ceil()
                    .max(1.0) as usize;
                let grow = reach * phi.abs() / n as f64 / 2.0;
                let mut clearance = f64::INFINITY;
                let free = (0..=n).all(|j| {
                    let q = arc_pose(centre, r, a, phi, j as f64 / n as f64);
                    if self.checker().rect_collides(&body.rect(
                        q.x,
                        q.y,
                        q.theta,
                        grow - CONTACT_TOLERANCE,
                    )) {
                        return false;
                    }
                    let d = self
                        .grid()
                        .offset((0, 0), q.x.round() as i64, q.y.round() as i64)
                        .map_or(0.0, |c| f64::from(self.checker().field().distance(c)));
                    clearance = clearance.min(d);
                    d >= keep
                });
                if free {
                    return Some((r, t, centre, clearance));
                }
            }
            r /= 2.0;
        }
        None
    }
}
