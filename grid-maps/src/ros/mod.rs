//! ROS `map_server` maps: a YAML file naming an image (PGM or PNG) beside it.
//!
//! [`read_robot_map`] reads one as Nav2's map server does (`nav2_map_server/src/map_io.cpp`):
//!
//! - each pixel's *shade* is the mean of its colour channels over the largest sample value
//!   (`v / 255` for an 8-bit grey image); in `trinary` mode an alpha channel, if any, is
//!   averaged in with them, as Nav2 does;
//! - the occupancy probability is `p = 1 − shade` (`shade` with `negate: 1`);
//! - `trinary` (the default): `p > occupied_thresh` → occupied (100), `p < free_thresh` →
//!   free (0), otherwise unknown (−1);
//! - `scale`: a pixel that is not fully opaque is unknown; otherwise as `trinary` at the
//!   thresholds, and in between `round((p − free) / (occupied − free) · 100)` (ties to even);
//! - `raw`: `round(shade · 255)` when it is 0..=100, otherwise unknown (`negate` does not
//!   apply, as in Nav2).
//!
//! A [`RobotMap`] keeps these values (−1, 0..=100). Its [`Occupancy`] classes follow Nav2's
//! static costmap layer with its defaults (`lethal_cost_threshold: 100`,
//! `trinary_costmap: true`): −1 is unknown, 100 occupied, everything else free.
//! [`RobotMap::to_grid`] turns it into a [`GridMap`] with an [`UnknownPolicy`].
//!
//! Geometry: row 0 of the image is the top of the map; the map frame's y axis points up.
//! `origin: [x, y, yaw]` is the pose of the lower-left corner of the lower-left cell. Unlike
//! much of ROS (Nav2's costmaps ignore it), the yaw is applied: the cell grid is rotated by
//! `yaw` about that corner in every [`RobotMap::cell_centre`] / [`RobotMap::world_to_cell`]
//! conversion.
//!
//! [`write_robot_map`] writes the YAML and a trinary PGM (free 254, occupied 0, unknown 205,
//! as Nav2's map saver does) that reads back to the same classes.

mod error;
mod image;
mod yaml;

pub use error::{RosMapError, RosMapErrorKind};
pub use image::{Image, decode_image};
pub use yaml::{parse_yaml, write_yaml};

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::{GridError, GridMap, Limits};

/// How pixel values become occupancy values (the YAML's `mode`).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum MapMode {
    /// Free, occupied or unknown by the thresholds.
    #[default]
    Trinary,
    /// As trinary at the thresholds, linear 0..100 between them; translucent pixels unknown.
    Scale,
    /// The pixel value itself (0..=100), anything else unknown.
    Raw,
}

impl MapMode {
    /// The YAML spelling: `trinary`, `scale` or `raw`.
    pub fn name(self) -> &'static str {
        match self {
            MapMode::Trinary => "trinary",
            MapMode::Scale => "scale",
            MapMode::Raw => "raw",
        }
    }
}

/// The pose of the map's lower-left corner in the map frame: metres and radians.
#[derive(Copy, Clone, Debug, PartialEq, Default)]
pub struct Origin {
    /// x of the lower-left corner (m).
    pub x: f64,
    /// y of the lower-left corner (m).
    pub y: f64,
    /// Rotation of the grid about that corner, counter-clockwise (rad).
    pub yaw: f64,
}

/// The contents of a map_server YAML file.
#[derive(Clone, Debug, PartialEq)]
pub struct MapMeta {
    /// The image file as written in the YAML (relative to the YAML's folder unless absolute).
    pub image: String,
    /// Metres per cell.
    pub resolution: f64,
    /// Pose of the lower-left corner.
    pub origin: Origin,
    /// Whether white means occupied.
    pub negate: bool,
    /// Probability above which a cell is occupied.
    pub occupied_thresh: f64,
    /// Probability below which a cell is free.
    pub free_thresh: f64,
    /// How values are interpreted.
    pub mode: MapMode,
}

impl MapMeta {
    /// The metadata [`write_robot_map`] writes: trinary, not negated, thresholds 0.65 and
    /// 0.196 (those of ROS's map saver, under which its 205 "unknown" grey stays unknown).
    pub fn trinary(image: impl Into<String>, resolution: f64, origin: Origin) -> Self {
        MapMeta {
            image: image.into(),
            resolution,
            origin,
            negate: false,
            occupied_thresh: 0.65,
            free_thresh: 0.196,
            mode: MapMode::Trinary,
        }
    }

    /// The occupancy value (−1 unknown, 0..=100) of one pixel of `image`, exactly as Nav2's
    /// `loadMapFromFile` computes it. `pixel` holds `image.channels` samples.
    pub fn value_of(&self, pixel: &[u16], channels: u8, max: u16) -> i8 {
        let max = f64::from(max.max(1));
        let (colour, alpha): (f64, Option<u16>) = match (channels, pixel) {
            (1, [g, ..]) => (f64::from(*g), None),
            (2, [g, a, ..]) => (f64::from(*g), Some(*a)),
            (3, [r, g, b, ..]) => ((f64::from(*r) + f64::from(*g) + f64::from(*b)) / 3.0, None),
            (4, [r, g, b, a, ..]) => (
                (f64::from(*r) + f64::from(*g) + f64::from(*b)) / 3.0,
                Some(*a),
            ),
            _ => return -1,
        };
        let mean = match (self.mode, alpha) {
            (MapMode::Trinary, Some(a)) => (3.0 * colour + f64::from(a)) / 4.0,
            _ => colour,
        };
        let shade = mean / max;
        let occ = if self.negate { shade } else { 1.0 - shade };
        match self.mode {
            MapMode::Trinary => {
                if self.occupied_thresh < occ {
                    100
                } else if occ < self.free_thresh {
                    0
                } else {
                    -1
                }
            }
            MapMode::Scale => {
                if alpha.is_some_and(|a| f64::from(a) != max) {
                    -1
                } else if self.occupied_thresh < occ {
                    100
                } else if occ < self.free_thresh {
                    0
                } else {
                    let v = ((occ - self.free_thresh) / (self.occupied_thresh - self.free_thresh)
                        * 100.0)
                        .round_ties_even();
                    v.clamp(0.0, 100.0) as i8
                }
            }
            MapMode::Raw => {
                let v = (shade * 255.0).round();
                if (0.0..=100.0).contains(&v) {
                    v as i8
                } else {
                    -1
                }
            }
        }
    }
}

/// The class of a map cell.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Occupancy {
    /// Value 0..=99.
    Free,
    /// Value 100.
    Occupied,
    /// Value −1.
    Unknown,
}

impl Occupancy {
    /// The class of an occupancy value (−1 unknown, ≥ 100 occupied, else free).
    pub fn of(value: i8) -> Self {
        if value < 0 {
            Occupancy::Unknown
        } else if value >= 100 {
            Occupancy::Occupied
        } else {
            Occupancy::Free
        }
    }
}

/// What unknown cells become in a [`GridMap`].
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum UnknownPolicy {
    /// Blocked (the default: a robot does not drive into space it has not seen).
    #[default]
    Obstacle,
    /// Free.
    Free,
}

/// Counts of each [`Occupancy`] class.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub struct OccupancyCounts {
    /// Free cells.
    pub free: u64,
    /// Occupied cells.
    pub occupied: u64,
    /// Unknown cells.
    pub unknown: u64,
}

/// A robot's occupancy map: per-cell values as in a ROS `OccupancyGrid` (−1 unknown, 0..=100),
/// its resolution and origin.
///
/// Cells are addressed as in [`GridMap`]: `x` the column, `y` the row, row 0 at the top (the
/// first row of the image, the largest map-frame y). A ROS `OccupancyGrid` stores the rows
/// the other way up; [`RobotMap::cell_centre`] and [`RobotMap::world_to_cell`] account for it.
///
/// ```
/// use adfa_grid_maps::ros::{Origin, RobotMap};
/// let map = RobotMap::new(4, 2, 0.5, Origin { x: 1.0, y: -1.0, yaw: 0.0 }, 0).unwrap();
/// assert_eq!(map.cell_centre(0, 1), (1.25, -0.75)); // bottom-left cell
/// assert_eq!(map.cell_centre(3, 0), (2.75, -0.25)); // top-right cell
/// assert_eq!(map.world_to_cell(1.01, -0.99), Some((0, 1)));
/// assert_eq!(map.world_to_cell(0.99, -0.99), None);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RobotMap {
    width: u32,
    height: u32,
    resolution: f64,
    origin: Origin,
    values: Vec<i8>,
}

impl RobotMap {
    /// A `width × height` map with every cell `value`.
    ///
    /// # Errors
    /// [`GridError::EmptyGrid`] / [`GridError::TooLarge`] as for a [`GridMap`], and
    /// [`RosMapErrorKind::BadValue`] for a resolution that is not finite and positive or an
    /// origin that is not finite.
    pub fn new(
        width: u32,
        height: u32,
        resolution: f64,
        origin: Origin,
        value: i8,
    ) -> Result<Self, RosMapError> {
        GridMap::check_size(width, height)?;
        check_geometry(resolution, origin)?;
        Ok(RobotMap {
            width,
            height,
            resolution,
            origin,
            values: vec![value; width as usize * height as usize],
        })
    }

    /// The map of a decoded image under `meta` (its mode, thresholds, negate, resolution and
    /// origin), checked against `limits`.
    ///
    /// # Errors
    /// [`RosMapErrorKind::Grid`] for an empty image or one over the limit,
    /// [`RosMapErrorKind::BadValue`] for bad geometry in `meta`.
    pub fn from_image(meta: &MapMeta, image: &Image, limits: &Limits) -> Result<Self, RosMapError> {
        limits.check_grid(image.width, image.height)?;
        check_geometry(meta.resolution, meta.origin)?;
        let c = usize::from(image.channels);
        let n = image.width as usize * image.height as usize;
        if image.samples.len() < n * c || c == 0 {
            return Err(RosMapError::new(RosMapErrorKind::BadImage(
                "fewer samples than pixels".into(),
            )));
        }
        let values = image.samples[..n * c]
            .chunks_exact(c)
            .map(|px| meta.value_of(px, image.channels, image.max))
            .collect();
        Ok(RobotMap {
            width: image.width,
            height: image.height,
            resolution: meta.resolution,
            origin: meta.origin,
            values,
        })
    }

    /// A map of `grid`'s cells: free 0, blocked 100.
    ///
    /// # Errors
    /// As [`RobotMap::new`] for the geometry.
    pub fn from_grid(grid: &GridMap, resolution: f64, origin: Origin) -> Result<Self, RosMapError> {
        let mut map = RobotMap::new(grid.width(), grid.height(), resolution, origin, 100)?;
        for y in 0..grid.height() {
            for x in 0..grid.width() {
                if grid.is_free_xy(x, y) {
                    map.values[y as usize * grid.width() as usize + x as usize] = 0;
                }
            }
        }
        Ok(map)
    }

    /// Columns.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Metres per cell.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Pose of the lower-left corner.
    pub fn origin(&self) -> Origin {
        self.origin
    }

    /// All values, row by row from the top.
    pub fn values(&self) -> &[i8] {
        &self.values
    }

    /// The value of cell (`x`, `y`) (row 0 at the top), `None` outside the map.
    pub fn value(&self, x: u32, y: u32) -> Option<i8> {
        if x < self.width && y < self.height {
            self.values
                .get(y as usize * self.width as usize + x as usize)
                .copied()
        } else {
            None
        }
    }

    /// Sets the value of cell (`x`, `y`); false (and no change) outside the map.
    pub fn set_value(&mut self, x: u32, y: u32, value: i8) -> bool {
        if x < self.width && y < self.height {
            self.values[y as usize * self.width as usize + x as usize] = value;
            true
        } else {
            false
        }
    }

    /// The class of cell (`x`, `y`), `None` outside the map.
    pub fn occupancy(&self, x: u32, y: u32) -> Option<Occupancy> {
        self.value(x, y).map(Occupancy::of)
    }

    /// How many cells are free, occupied, unknown.
    pub fn counts(&self) -> OccupancyCounts {
        let mut c = OccupancyCounts::default();
        for &v in &self.values {
            match Occupancy::of(v) {
                Occupancy::Free => c.free += 1,
                Occupancy::Occupied => c.occupied += 1,
                Occupancy::Unknown => c.unknown += 1,
            }
        }
        c
    }

    /// The grid to plan on: free cells free, occupied blocked, unknown as `unknown` says.
    ///
    /// # Errors
    /// [`GridError::TooLarge`] when the map exceeds `limits`.
    pub fn to_grid(&self, unknown: UnknownPolicy, limits: &Limits) -> Result<GridMap, GridError> {
        limits.check_grid(self.width, self.height)?;
        let mut grid = GridMap::filled(self.width, self.height, false)?;
        let w = self.width as usize;
        for (i, &v) in self.values.iter().enumerate() {
            let free = match Occupancy::of(v) {
                Occupancy::Free => true,
                Occupancy::Occupied => false,
                Occupancy::Unknown => unknown == UnknownPolicy::Free,
            };
            if free {
                let (x, y) = ((i % w) as u32, (i / w) as u32);
                let cell = grid.cell(x, y).ok_or(GridError::OutOfBounds {
                    x,
                    y,
                    width: self.width,
                    height: self.height,
                })?;
                grid.set(cell, true);
            }
        }
        Ok(grid)
    }

    /// The map-frame position (m) of the centre of cell (`x`, `y`) (row 0 at the top).
    pub fn cell_centre(&self, x: u32, y: u32) -> (f64, f64) {
        let lx = (f64::from(x) + 0.5) * self.resolution;
        let ly = (f64::from(self.height) - f64::from(y) - 0.5) * self.resolution;
        let (s, c) = self.origin.yaw.sin_cos();
        (
            self.origin.x + c * lx - s * ly,
            self.origin.y + s * lx + c * ly,
        )
    }

    /// The cell (`x`, `y`) (row 0 at the top) containing map-frame point (`wx`, `wy`) (m),
    /// `None` outside the map (or for a non-finite point). A point on a cell edge belongs to
    /// the cell above / right of it in the map's own (yaw-rotated) frame.
    pub fn world_to_cell(&self, wx: f64, wy: f64) -> Option<(u32, u32)> {
        let (dx, dy) = (wx - self.origin.x, wy - self.origin.y);
        let (s, c) = self.origin.yaw.sin_cos();
        let lx = c * dx + s * dy;
        let ly = -s * dx + c * dy;
        let col = (lx / self.resolution).floor();
        let row_up = (ly / self.resolution).floor();
        if !(col >= 0.0 && col < f64::from(self.width) && row_up >= 0.0)
            || row_up >= f64::from(self.height)
        {
            return None;
        }
        Some((col as u32, self.height - 1 - row_up as u32))
    }

    /// A map-frame heading (rad, counter-clockwise from the map's x axis) as a grid heading:
    /// the angle `atan2(Δrow, Δcolumn)` with rows growing downwards, in (−π, π].
    pub fn heading_to_grid(&self, theta: f64) -> f64 {
        wrap_angle(self.origin.yaw - theta)
    }

    /// A grid heading (`atan2(Δrow, Δcolumn)`, rows growing downwards) as a map-frame heading,
    /// in (−π, π].
    pub fn heading_from_grid(&self, grid_theta: f64) -> f64 {
        wrap_angle(self.origin.yaw - grid_theta)
    }

    /// The image [`write_robot_map`] writes: a binary PGM, free 254, occupied 0, unknown 205.
    pub fn to_pgm(&self) -> Vec<u8> {
        let header = format!("P5\n{} {}\n255\n", self.width, self.height);
        let mut out = Vec::with_capacity(header.len() + self.values.len());
        out.extend_from_slice(header.as_bytes());
        out.extend(self.values.iter().map(|&v| match Occupancy::of(v) {
            Occupancy::Free => 254u8,
            Occupancy::Occupied => 0,
            Occupancy::Unknown => 205,
        }));
        out
    }
}

/// An angle in (−π, π].
fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let r = (a + PI).rem_euclid(TAU) - PI;
    if r <= -PI { r + TAU } else { r }
}

fn check_geometry(resolution: f64, origin: Origin) -> Result<(), RosMapError> {
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(RosMapError::new(RosMapErrorKind::BadValue {
            key: "resolution",
            message: format!("must be a finite number > 0, got {resolution}"),
        }));
    }
    if !(origin.x.is_finite() && origin.y.is_finite() && origin.yaw.is_finite()) {
        return Err(RosMapError::new(RosMapErrorKind::BadValue {
            key: "origin",
            message: "must be three finite numbers".into(),
        }));
    }
    Ok(())
}

/// Largest YAML file accepted: map descriptions are a few hundred bytes.
pub const MAX_YAML_BYTES: u64 = 1 << 20;

/// Reads at most `limit` bytes of `path`, failing beyond.
fn read_limited(path: &Path, limit: u64) -> Result<Vec<u8>, RosMapError> {
    let io = |e: std::io::Error| {
        RosMapError::new(RosMapErrorKind::Io(format!("cannot read: {e}"))).with_file(path)
    };
    // Only regular files: a FIFO or device would block or never end.
    match std::fs::metadata(path) {
        Ok(m) if !m.is_file() => {
            return Err(RosMapError::new(RosMapErrorKind::Io(
                "cannot read: not a regular file".into(),
            ))
            .with_file(path));
        }
        Err(e) => return Err(io(e)),
        Ok(_) => {}
    }
    let file = std::fs::File::open(path).map_err(io)?;
    if let Ok(meta) = file.metadata() {
        if meta.is_dir() {
            return Err(RosMapError::new(RosMapErrorKind::Io(
                "cannot read: is a directory".into(),
            ))
            .with_file(path));
        }
        if meta.len() > limit {
            return Err(RosMapError::new(RosMapErrorKind::FileTooLarge {
                bytes: meta.len(),
                limit,
            })
            .with_file(path));
        }
    }
    let mut bytes = Vec::new();
    file.take(limit + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(RosMapError::new(RosMapErrorKind::FileTooLarge {
            bytes: bytes.len() as u64,
            limit,
        })
        .with_file(path));
    }
    Ok(bytes)
}

/// Reads and parses a map_server YAML file (see [`parse_yaml`]); errors name the file.
///
/// # Errors
/// As [`parse_yaml`], plus [`RosMapErrorKind::Io`] and [`RosMapErrorKind::FileTooLarge`]
/// (over [`MAX_YAML_BYTES`]).
pub fn read_meta(path: &Path) -> Result<MapMeta, RosMapError> {
    let bytes = read_limited(path, MAX_YAML_BYTES)?;
    let text = std::str::from_utf8(&bytes).map_err(|_| {
        RosMapError::new(RosMapErrorKind::Yaml("not UTF-8 text".into())).with_file(path)
    })?;
    parse_yaml(text).map_err(|e| e.with_file(path))
}

/// The image file `meta` names, relative to the folder of the YAML at `yaml_path`.
pub fn image_path(meta: &MapMeta, yaml_path: &Path) -> PathBuf {
    let image = Path::new(&meta.image);
    if image.is_absolute() {
        image.to_path_buf()
    } else {
        yaml_path
            .parent()
            .unwrap_or_else(|| Path::new(""))
            .join(image)
    }
}

/// Largest image file accepted under `limits`: 24 bytes per allowed cell (an ASCII RGB PPM)
/// plus 1 MiB.
pub fn max_image_bytes(limits: &Limits) -> u64 {
    limits.max_cells.saturating_mul(24).saturating_add(1 << 20)
}

/// Reads a map: the YAML at `path` and the image it names.
///
/// # Errors
/// As [`read_meta`]; for the image [`RosMapErrorKind::Io`] (missing or unreadable),
/// [`RosMapErrorKind::FileTooLarge`], [`RosMapErrorKind::UnsupportedImage`],
/// [`RosMapErrorKind::BadImage`] and [`RosMapErrorKind::Grid`] (over `limits`), naming the
/// image file.
pub fn read_robot_map(path: &Path, limits: &Limits) -> Result<(MapMeta, RobotMap), RosMapError> {
    let meta = read_meta(path)?;
    let image = image_path(&meta, path);
    let bytes = read_limited(&image, max_image_bytes(limits)).map_err(|mut e| {
        if let RosMapErrorKind::Io(msg) = &e.kind {
            e.kind = RosMapErrorKind::Io(format!("image named by {}: {msg}", path.display()));
        }
        e
    })?;
    let img = decode_image(&bytes, limits).map_err(|e| e.with_file(&image))?;
    let map = RobotMap::from_image(&meta, &img, limits).map_err(|e| e.with_file(&image))?;
    Ok((meta, map))
}

/// Writes `map` as the YAML file `yaml_path` and a trinary PGM beside it (same name, `.pgm`);
/// returns the image's path.
///
/// # Errors
/// [`RosMapErrorKind::Io`] when a file cannot be written, naming it.
pub fn write_robot_map(map: &RobotMap, yaml_path: &Path) -> Result<PathBuf, RosMapError> {
    let image = yaml_path.with_extension("pgm");
    let name = image
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "map.pgm".into());
    let meta = MapMeta::trinary(name, map.resolution, map.origin);
    let io = |p: &Path| {
        let p = p.to_path_buf();
        move |e: std::io::Error| {
            RosMapError::new(RosMapErrorKind::Io(format!("cannot write: {e}"))).with_file(&p)
        }
    };
    std::fs::write(&image, map.to_pgm()).map_err(io(&image))?;
    std::fs::write(yaml_path, write_yaml(&meta)).map_err(io(yaml_path))?;
    Ok(image)
}
