//! [`MapFrame`]: cells to metres, as ROS map_server places a map.

use super::PlannerError;

/// Where a grid lies in the world: metres per cell and the pose of the map's lower-left
/// corner, as in a ROS map_server YAML (`resolution`, `origin: [x, y, yaw]`). Row 0 is the
/// top row of the grid (the first row of the image).
///
/// ```
/// use adfa::planner::MapFrame;
/// let f = MapFrame { resolution: 0.05, x: -1.0, y: 2.0, yaw: 0.0 };
/// // cell (0, 9) is the bottom-left cell of a 10-row map: its centre is 2.5 cm in.
/// let (mx, my) = f.cell_centre(0, 9, 10);
/// assert!((mx - -0.975).abs() < 1e-12 && (my - 2.025).abs() < 1e-12);
/// ```
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct MapFrame {
    /// Metres per cell.
    pub resolution: f64,
    /// x of the lower-left corner (m).
    pub x: f64,
    /// y of the lower-left corner (m).
    pub y: f64,
    /// Rotation of the grid about that corner, counter-clockwise (rad).
    pub yaw: f64,
}

impl Default for MapFrame {
    /// 1 m cells, lower-left corner at the origin, no rotation.
    fn default() -> Self {
        MapFrame {
            resolution: 1.0,
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
        }
    }
}

impl MapFrame {
    /// Cells of `resolution` metres, lower-left corner at the origin.
    pub fn with_resolution(resolution: f64) -> Self {
        MapFrame {
            resolution,
            ..MapFrame::default()
        }
    }

    /// The frame of a ROS robot map.
    pub fn of_robot_map(map: &adfa_grid_maps::ros::RobotMap) -> Self {
        let o = map.origin();
        MapFrame {
            resolution: map.resolution(),
            x: o.x,
            y: o.y,
            yaw: o.yaw,
        }
    }

    /// The world position (m) of the centre of cell (`x`, `y`) on a map `height` rows tall.
    pub fn cell_centre(&self, x: u32, y: u32, height: u32) -> (f64, f64) {
        let lx = (f64::from(x) + 0.5) * self.resolution;
        let ly = (f64::from(height) - f64::from(y) - 0.5) * self.resolution;
        let (s, c) = self.yaw.sin_cos();
        (self.x + c * lx - s * ly, self.y + s * lx + c * ly)
    }

    pub(crate) fn check(&self) -> Result<(), PlannerError> {
        let bad = |name, v: f64| PlannerError::InvalidParameter {
            name,
            reason: format!(
                "{v} (must be finite{})",
                if name == "resolution" { " and > 0" } else { "" }
            ),
        };
        if !(self.resolution > 0.0 && self.resolution.is_finite()) {
            return Err(bad("resolution", self.resolution));
        }
        for (name, v) in [
            ("origin x", self.x),
            ("origin y", self.y),
            ("origin yaw", self.yaw),
        ] {
            if !v.is_finite() {
                return Err(bad(name, v));
            }
        }
        Ok(())
    }
}
