//! [`Footprint`]: a rectangular body, its radii and its outline.

use crate::FootprintError;
use adfa_grid_maps::GridMap;

/// Largest body, in cells across its circumscribed circle.
const MAX_CELLS_ACROSS: f64 = 4096.0;

/// A rectangular robot body: `length` along its heading, `width` across, in metres, on a grid
/// of `resolution` metres per cell, with an optional offset of the body's centre from the
/// reference point that the planner moves (forward, left; metres).
///
/// Geometry is in cells with cell `(x, y)` centred at `(x, y)`; heading angles are measured
/// from +x towards +y.
///
/// ```
/// use adfa_footprint::Footprint;
/// let f = Footprint::new(0.6, 0.3, 0.05).unwrap();
/// assert!((f.inscribed_radius() - 0.15).abs() < 1e-12);
/// assert!((f.circumscribed_radius() - 0.6f64.hypot(0.3) / 2.0).abs() < 1e-12);
/// assert!((f.inscribed_cells() - 3.0).abs() < 1e-9);
/// assert!(Footprint::new(0.0, 0.3, 0.05).is_err());
/// assert!(Footprint::new(0.6, 0.3, f64::NAN).is_err());
/// ```
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct Footprint {
    length: f64,
    width: f64,
    resolution: f64,
    forward: f64,
    left: f64,
}

fn positive(name: &'static str, v: f64) -> Result<f64, FootprintError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(FootprintError::InvalidSize { name, value: v })
    }
}

impl Footprint {
    /// A `length × width` metre body centred on the reference point.
    ///
    /// # Errors
    /// [`FootprintError::InvalidSize`], [`FootprintError::InvalidResolution`] for values that
    /// are not positive and finite; [`FootprintError::TooManyCells`] for a body more than
    /// 4096 cells across.
    pub fn new(length: f64, width: f64, resolution: f64) -> Result<Self, FootprintError> {
        let length = positive("length", length)?;
        let width = positive("width", width)?;
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(FootprintError::InvalidResolution(resolution));
        }
        let f = Footprint {
            length,
            width,
            resolution,
            forward: 0.0,
            left: 0.0,
        };
        let across = 2.0 * f.circumscribed_cells();
        if !across.is_finite() || across > MAX_CELLS_ACROSS {
            return Err(FootprintError::TooManyCells { cells: across });
        }
        Ok(f)
    }

    /// Parses `"LxW"` (metres, `x` or `X` or `×` between) into a footprint at `resolution`.
    ///
    /// ```
    /// use adfa_footprint::Footprint;
    /// let f = Footprint::parse("0.6x0.3", 0.05).unwrap();
    /// assert_eq!((f.length(), f.width()), (0.6, 0.3));
    /// assert!(Footprint::parse("0.6", 0.05).is_err());
    /// assert!(Footprint::parse("-1x2", 0.05).is_err());
    /// ```
    ///
    /// # Errors
    /// [`FootprintError::Parse`] for malformed text, then as [`Footprint::new`].
    pub fn parse(text: &str, resolution: f64) -> Result<Self, FootprintError> {
        let t = text.trim();
        let (l, w) = t
            .split_once(['x', 'X', '×'])
            .ok_or_else(|| FootprintError::Parse(text.into()))?;
        let l: f64 = l
            .trim()
            .parse()
            .map_err(|_| FootprintError::Parse(text.into()))?;
        let w: f64 = w
            .trim()
            .parse()
            .map_err(|_| FootprintError::Parse(text.into()))?;
        Footprint::new(l, w, resolution)
    }

    /// The same body with its centre `forward` metres ahead of and `left` metres to the left
    /// of the reference point.
    ///
    /// # Errors
    /// [`FootprintError::InvalidOffset`] when an offset is not finite or the reference point
    /// would not lie strictly inside the body.
    pub fn with_offset(mut self, forward: f64, left: f64) -> Result<Self, FootprintError> {
        if !forward.is_finite()
            || !left.is_finite()
            || forward.abs() >= self.length / 2.0
            || left.abs() >= self.width / 2.0
        {
            return Err(FootprintError::InvalidOffset { forward, left });
        }
        self.forward = forward;
        self.left = left;
        Ok(self)
    }

    /// Length along the heading, metres.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Width across the heading, metres.
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Metres per cell.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Offset of the body centre from the reference point (forward, left), metres.
    pub fn offset(&self) -> (f64, f64) {
        (self.forward, self.left)
    }

    /// Whether the body is centred on the reference point (then headings θ and θ + π give
    /// the same body, which halves the collision cache).
    pub fn is_centred(&self) -> bool {
        self.forward == 0.0 && self.left == 0.0
    }

    /// Shortest distance from the reference point to the body's edge, metres: inside it the
    /// body overlaps an obstacle at every heading. `W/2` for a centred body.
    pub fn inscribed_radius(&self) -> f64 {
        (self.length / 2.0 - self.forward.abs()).min(self.width / 2.0 - self.left.abs())
    }

    /// Largest distance from the reference point to the body, metres: beyond it no heading
    /// collides. `√(L² + W²)/2` for a centred body.
    pub fn circumscribed_radius(&self) -> f64 {
        (self.length / 2.0 + self.forward.abs()).hypot(self.width / 2.0 + self.left.abs())
    }

    /// [`Footprint::inscribed_radius`] in cells: the dilation radius of FA*.
    pub fn inscribed_cells(&self) -> f64 {
        self.inscribed_radius() / self.resolution
    }

    /// [`Footprint::circumscribed_radius`] in cells.
    pub fn circumscribed_cells(&self) -> f64 {
        self.circumscribed_radius() / self.resolution
    }

    /// Half length and half width in cells.
    pub fn half_extents_cells(&self) -> (f64, f64) {
        (
            self.length / 2.0 / self.resolution,
            self.width / 2.0 / self.resolution,
        )
    }

    /// Offset of the body centre in cells (forward, left).
    pub fn offset_cells(&self) -> (f64, f64) {
        (self.forward / self.resolution, self.left / self.resolution)
    }

    /// The body's corners (cells, cell centres at integers) with the reference point at
    /// `(x, y)` and heading `theta` (radians from +x towards +y), counter-clockwise. Add ½ to
    /// both coordinates to draw on an `adfa_grid_maps::SvgMap` (feature `svg`).
    pub fn corners(&self, x: f64, y: f64, theta: f64) -> [(f64, f64); 4] {
        let (hl, hw) = self.half_extents_cells();
        let (ox, oy) = self.offset_cells();
        let (s, c) = theta.sin_cos();
        let at = |u: f64, v: f64| (x + c * u - s * v, y + s * u + c * v);
        [
            at(ox - hl, oy - hw),
            at(ox + hl, oy - hw),
            at(ox + hl, oy + hw),
            at(ox - hl, oy + hw),
        ]
    }

    /// The body's outline at `(x, y, θ)` in the coordinates of
    /// `adfa_grid_maps::SvgMap` (feature `svg`) (cell `(x, y)` spans `[x, x+1] × [y, y+1]`), ready for
    /// `SvgMap::polygon`.
    pub fn outline(&self, x: f64, y: f64, theta: f64) -> Vec<(f64, f64)> {
        self.corners(x, y, theta)
            .iter()
            .map(|&(a, b)| (a + 0.5, b + 0.5))
            .collect()
    }

    /// Checks that the body fits `grid` (`resolution`-metre cells) in some axis-aligned
    /// orientation.
    ///
    /// # Errors
    /// [`FootprintError::LargerThanMap`] otherwise.
    pub fn check_fits(&self, grid: &GridMap) -> Result<(), FootprintError> {
        let mw = f64::from(grid.width()) * self.resolution;
        let mh = f64::from(grid.height()) * self.resolution;
        let (l, w) = (self.length, self.width);
        if (l <= mw && w <= mh) || (w <= mw && l <= mh) {
            Ok(())
        } else {
            Err(FootprintError::LargerThanMap {
                length: l,
                width: w,
                map_width: mw,
                map_height: mh,
            })
        }
    }
}
