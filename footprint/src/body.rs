//! The body as rectangles in cell units, with the collision tolerance.

use crate::Footprint;
use crate::stencil::Rect;

/// Contacts and overlaps shallower than this (cells) are not collisions: the body is shrunk
/// by it on every side before testing. It makes exact contact (common on grids: a body
/// flush with a wall) a well-defined "free" and keeps results stable under rounding.
pub const CONTACT_TOLERANCE: f64 = 1e-4;

#[derive(Copy, Clone, Debug, PartialEq)]
pub(crate) struct Body {
    pub hl: f64,
    pub hw: f64,
    pub ox: f64,
    pub oy: f64,
    pub r_ins: f64,
    pub r_circ: f64,
}

impl Body {
    pub fn new(f: &Footprint) -> Self {
        let (hl, hw) = f.half_extents_cells();
        let (ox, oy) = f.offset_cells();
        Body {
            hl,
            hw,
            ox,
            oy,
            r_ins: f.inscribed_cells(),
            r_circ: f.circumscribed_cells(),
        }
    }

    /// The body at heading `angle`, with the reference point at `(x, y)`, its half extents
    /// changed by `margin` (negative: shrunk).
    pub fn rect(&self, x: f64, y: f64, angle: f64, margin: f64) -> Rect {
        let (s, c) = angle.sin_cos();
        Rect {
            cx: x + c * self.ox - s * self.oy,
            cy: y + s * self.ox + c * self.oy,
            angle,
            hx: (self.hl + margin).max(1e-6),
            hy: (self.hw + margin).max(1e-6),
        }
    }

    /// The tested (shrunk) body.
    pub fn tested(&self, x: f64, y: f64, angle: f64) -> Rect {
        self.rect(x, y, angle, -CONTACT_TOLERANCE)
    }
}
