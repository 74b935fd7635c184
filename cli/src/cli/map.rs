//! `adfa map info|convert`, and the map loading shared by the commands: Moving AI `.map` or
//! ROS map_server YAML (by extension), world coordinates in metres on YAML maps.

use super::output::outln;
use super::{CliError, CliResult};
use adfa_grid_maps::movingai::{read_map_with, write_map};
use adfa_grid_maps::ros::{
    self, MapMeta, Occupancy, Origin, RobotMap, RosMapError, UnknownPolicy, read_robot_map,
    write_robot_map,
};
use adfa_grid_maps::{GridMap, Limits};
use clap::{Args, Subcommand, ValueEnum};
use serde::Serialize;
use std::path::{Path, PathBuf};

impl From<RosMapError> for CliError {
    fn from(e: RosMapError) -> Self {
        CliError(e.to_string())
    }
}

/// What unknown cells of a ROS map become (`--unknown`).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default, ValueEnum)]
pub enum UnknownArg {
    /// Blocked.
    #[default]
    Obstacle,
    /// Free.
    Free,
}

impl From<UnknownArg> for UnknownPolicy {
    fn from(u: UnknownArg) -> Self {
        match u {
            UnknownArg::Obstacle => UnknownPolicy::Obstacle,
            UnknownArg::Free => UnknownPolicy::Free,
        }
    }
}

/// Whether `path` names a ROS map_server YAML file (`.yaml` / `.yml`, any case).
pub fn is_ros_yaml(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("yaml") || e.eq_ignore_ascii_case("yml"))
}

/// A map loaded for planning: the grid, and for ROS maps the robot map behind it.
pub struct LoadedMap {
    /// The grid to plan on (unknown cells as `--unknown` says).
    pub grid: GridMap,
    /// The ROS map (values, resolution, origin), `None` for a Moving AI map.
    pub robot: Option<RobotMap>,
    /// The ROS YAML's metadata.
    pub meta: Option<MapMeta>,
}

/// Loads a Moving AI `.map` or, by its extension, a ROS YAML map.
pub fn load_map(path: &Path, limits: &Limits, unknown: UnknownArg) -> Result<LoadedMap, CliError> {
    if is_ros_yaml(path) {
        let (meta, robot) = read_robot_map(path, limits)?;
        let grid = robot
            .to_grid(unknown.into(), limits)
            .map_err(|e| CliError::new(format!("{}: {e}", path.display())))?;
        Ok(LoadedMap {
            grid,
            robot: Some(robot),
            meta: Some(meta),
        })
    } else {
        Ok(LoadedMap {
            grid: read_map_with(path, limits)?,
            robot: None,
            meta: None,
        })
    }
}

/// The grid of a Moving AI `.map` or (by extension) a ROS YAML map, unknown cells blocked;
/// errors as one line (for the scenario loader of `adfa replay`/`adfa scen`).
pub fn read_grid(path: &Path, limits: &Limits) -> Result<GridMap, String> {
    load_map(path, limits, UnknownArg::Obstacle)
        .map(|m| m.grid)
        .map_err(|e| e.0)
}

/// A point in the map frame: metres, and an optional heading in radians.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct WorldPoint {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// Heading (rad, counter-clockwise from the map frame's x axis).
    pub theta: Option<f64>,
}

/// Parses `X,Y[,THETA]`: finite numbers (metres, radians).
pub fn parse_world(s: &str) -> Result<WorldPoint, String> {
    let parts: Vec<&str> = s.split(',').collect();
    if !(2..=3).contains(&parts.len()) {
        return Err(format!("'{s}' is not of the form X,Y or X,Y,THETA"));
    }
    let num = |t: &str| match t.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("'{t}' in '{s}' is not a finite number")),
    };
    Ok(WorldPoint {
        x: num(parts[0])?,
        y: num(parts[1])?,
        theta: parts.get(2).map(|t| num(t)).transpose()?,
    })
}

/// A resolved start or goal: its cell, and for world points given with one, the heading in
/// grid terms (`atan2(Δrow, Δcolumn)`).
#[derive(Copy, Clone, Debug)]
pub struct Endpoint {
    /// Column and row.
    pub xy: (i64, i64),
    /// Grid heading, when THETA was given.
    pub grid_theta: Option<f64>,
}

/// Resolves `--start`/`--goal` (cells) or `--start-m`/`--goal-m` (metres) to a cell, checking
/// that it is inside the map and on a free cell; `what` names it in errors.
pub fn endpoint(
    map: &LoadedMap,
    cell: Option<(i64, i64)>,
    world: Option<WorldPoint>,
    what: &str,
) -> Result<Endpoint, CliError> {
    let (xy, grid_theta, label) = match (cell, world) {
        (Some(xy), None) => (xy, None, format!("cell ({},{})", xy.0, xy.1)),
        (None, Some(p)) => {
            let robot = map.robot.as_ref().ok_or_else(|| {
                CliError::new(format!(
                    "--{what}-m needs a ROS map (--map M.yaml): a Moving AI map has no origin or resolution"
                ))
            })?;
            let (cx, cy) = robot.world_to_cell(p.x, p.y).ok_or_else(|| {
                let (w, h) = (robot.width(), robot.height());
                let corners = [(0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1)]
                    .map(|(x, y)| robot.cell_centre(x, y));
                let min_x = corners.iter().map(|c| c.0).fold(f64::INFINITY, f64::min);
                let max_x = corners.iter().map(|c| c.0).fold(f64::NEG_INFINITY, f64::max);
                let min_y = corners.iter().map(|c| c.1).fold(f64::INFINITY, f64::min);
                let max_y = corners.iter().map(|c| c.1).fold(f64::NEG_INFINITY, f64::max);
                CliError::new(format!(
                    "{what} ({}, {}) m is outside the map (cell centres span x {min_x:.3}..{max_x:.3} m, y {min_y:.3}..{max_y:.3} m)",
                    p.x, p.y
                ))
            })?;
            (
                (i64::from(cx), i64::from(cy)),
                p.theta.map(|t| robot.heading_to_grid(t)),
                format!("({}, {}) m, cell ({cx},{cy}),", p.x, p.y),
            )
        }
        (Some(_), Some(_)) => {
            return Err(CliError::new(format!(
                "give --{what} (cells) or --{what}-m (metres), not both"
            )));
        }
        (None, None) => {
            return Err(CliError::new(format!(
                "--{what} (cells) or --{what}-m (metres) is required"
            )));
        }
    };
    if let Some(robot) = &map.robot {
        let class = u32::try_from(xy.0)
            .ok()
            .zip(u32::try_from(xy.1).ok())
            .and_then(|(x, y)| robot.occupancy(x, y));
        match class {
            Some(Occupancy::Occupied) => {
                return Err(CliError::new(format!(
                    "{what} {label} is in an occupied cell"
                )));
            }
            Some(Occupancy::Unknown) if !map.grid.is_free_offset((0, 0), xy.0, xy.1) => {
                return Err(CliError::new(format!(
                    "{what} {label} is in an unknown cell (--unknown free to plan through unknown space)"
                )));
            }
            _ => {}
        }
    }
    if !map.grid.is_free_offset((0, 0), xy.0, xy.1) {
        super::args::free_cell(&map.grid, xy, what)?;
    }
    Ok(Endpoint { xy, grid_theta })
}

/// The cell size: `--resolution`, or the ROS map's; both must agree when both are given.
pub fn resolution(flag: Option<f64>, map: &LoadedMap) -> Result<Option<f64>, CliError> {
    match (flag, &map.robot) {
        (Some(r), Some(robot)) if (r - robot.resolution()).abs() > 1e-9 * r.max(1.0) => {
            Err(CliError::new(format!(
                "--resolution {r} contradicts the map's resolution {} (omit --resolution with a ROS map)",
                robot.resolution()
            )))
        }
        (Some(r), _) => Ok(Some(r)),
        (None, Some(robot)) => Ok(Some(robot.resolution())),
        (None, None) => Ok(None),
    }
}

/// The path's cell centres in the map frame (`[x, y]`), with map-frame headings (`[x, y, θ]`)
/// when `grid_headings` (grid angles, one per cell) are given.
pub fn path_m(
    robot: &RobotMap,
    cells: &[[u32; 2]],
    grid_headings: Option<&[f64]>,
) -> Vec<Vec<f64>> {
    cells
        .iter()
        .enumerate()
        .map(|(i, &[x, y])| {
            let (wx, wy) = robot.cell_centre(x, y);
            match grid_headings.and_then(|h| h.get(i)) {
                Some(&g) => vec![wx, wy, robot.heading_from_grid(g)],
                None => vec![wx, wy],
            }
        })
        .collect()
}

/// The cells of `robot` that are unknown, for drawing.
pub fn unknown_cells(robot: &RobotMap) -> Vec<(u32, u32)> {
    let w = robot.width();
    robot
        .values()
        .iter()
        .enumerate()
        .filter(|&(_, &v)| Occupancy::of(v) == Occupancy::Unknown)
        .map(|(i, _)| {
            (
                (i as u64 % u64::from(w)) as u32,
                (i as u64 / u64::from(w)) as u32,
            )
        })
        .collect()
}

/// Colour of unknown cells in SVG pictures.
pub const UNKNOWN_COLOUR: &str = "#a9b4c2";

/// Arguments of `adfa map`.
#[derive(Args, Debug)]
pub struct MapArgs {
    #[command(subcommand)]
    command: MapCommand,
}

#[derive(Subcommand, Debug)]
enum MapCommand {
    /// Size, resolution, origin and free/occupied/unknown counts of a map.
    Info(InfoArgs),
    /// Convert between ROS map_server YAML (+ PGM) and Moving AI `.map`, by extension.
    Convert(ConvertArgs),
}

/// Arguments of `adfa map info`.
#[derive(Args, Debug)]
struct InfoArgs {
    /// A ROS YAML (`.yaml`, `.yml`) or Moving AI `.map` file.
    file: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

/// Arguments of `adfa map convert`.
#[derive(Args, Debug)]
struct ConvertArgs {
    /// Input: ROS YAML or Moving AI `.map`.
    input: PathBuf,
    /// Output: `.yaml`/`.yml` (writes a trinary PGM beside it, same name) or `.map`.
    output: PathBuf,
    /// What unknown cells become in a `.map`.
    #[arg(long, value_enum, default_value_t = UnknownArg::Obstacle)]
    unknown: UnknownArg,
    /// Cell size in metres of a YAML written from a `.map`.
    #[arg(long, allow_hyphen_values = true, value_parser = super::plan::parse_positive, default_value = "1.0")]
    resolution: f64,
    /// Origin X,Y[,YAW] (metres, radians) of a YAML written from a `.map`.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_world, default_value = "0,0,0")]
    origin: WorldPoint,
}

/// The JSON report of `adfa map info`.
#[derive(Serialize, Debug)]
pub struct MapInfo {
    /// `ros` or `movingai`.
    pub format: &'static str,
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Metres per cell (ROS maps).
    pub resolution: Option<f64>,
    /// `[x, y, yaw]` (ROS maps).
    pub origin: Option<[f64; 3]>,
    /// Free cells.
    pub free: u64,
    /// Occupied (blocked) cells.
    pub occupied: u64,
    /// Unknown cells (ROS maps; 0 for `.map`).
    pub unknown: u64,
    /// The image file (ROS maps).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub image: Option<String>,
    /// `trinary`, `scale` or `raw` (ROS maps).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode: Option<&'static str>,
    /// Map-frame extent of the map's corners: `[min x, min y, max x, max y]` (ROS maps).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bounds_m: Option<[f64; 4]>,
}

/// Runs `adfa map`.
pub fn run(args: MapArgs, limits: &Limits) -> CliResult {
    match args.command {
        MapCommand::Info(a) => info(&a, limits),
        MapCommand::Convert(a) => convert(&a, limits),
    }
}

fn info(args: &InfoArgs, limits: &Limits) -> CliResult {
    let loaded = load_map(&args.file, limits, UnknownArg::Obstacle)?;
    let report = match (&loaded.robot, &loaded.meta) {
        (Some(robot), Some(meta)) => {
            let c = robot.counts();
            let o = robot.origin();
            let (w, h) = (f64::from(robot.width()), f64::from(robot.height()));
            let (s, co) = o.yaw.sin_cos();
            let r = robot.resolution();
            let corners = [(0.0, 0.0), (w, 0.0), (0.0, h), (w, h)].map(|(lx, ly)| {
                (
                    o.x + co * lx * r - s * ly * r,
                    o.y + s * lx * r + co * ly * r,
                )
            });
            let fold = |f: fn(f64, f64) -> f64, init: f64, pick: fn(&(f64, f64)) -> f64| {
                corners.iter().map(pick).fold(init, f)
            };
            MapInfo {
                format: "ros",
                width: robot.width(),
                height: robot.height(),
                resolution: Some(r),
                origin: Some([o.x, o.y, o.yaw]),
                free: c.free,
                occupied: c.occupied,
                unknown: c.unknown,
                image: Some(
                    ros::image_path(meta, &args.file)
                        .to_string_lossy()
                        .into_owned(),
                ),
                mode: Some(meta.mode.name()),
                bounds_m: Some([
                    fold(f64::min, f64::INFINITY, |c| c.0),
                    fold(f64::min, f64::INFINITY, |c| c.1),
                    fold(f64::max, f64::NEG_INFINITY, |c| c.0),
                    fold(f64::max, f64::NEG_INFINITY, |c| c.1),
                ]),
            }
        }
        _ => {
            let g = &loaded.grid;
            let free = g.free_count() as u64;
            MapInfo {
                format: "movingai",
                width: g.width(),
                height: g.height(),
                resolution: None,
                origin: None,
                free,
                occupied: u64::from(g.width()) * u64::from(g.height()) - free,
                unknown: 0,
                image: None,
                mode: None,
                bounds_m: None,
            }
        }
    };
    if args.json {
        outln!("{}", serde_json::to_string(&report)?)?;
        return Ok(0);
    }
    outln!(
        "{}: {} map, {}x{} cells",
        args.file.display(),
        report.format,
        report.width,
        report.height
    )?;
    if let (Some(r), Some([x, y, yaw])) = (report.resolution, report.origin) {
        outln!("resolution {r} m/cell, origin ({x}, {y}) m, yaw {yaw} rad")?;
        if let Some([x0, y0, x1, y1]) = report.bounds_m {
            outln!("extent x {x0:.3}..{x1:.3} m, y {y0:.3}..{y1:.3} m (map frame)")?;
        }
        if yaw != 0.0 {
            outln!(
                "note: non-zero yaw: adfa rotates the grid by it in world<->cell conversions (Nav2's costmaps ignore it)"
            )?;
        }
    }
    outln!(
        "free {}, occupied {}, unknown {}",
        report.free,
        report.occupied,
        report.unknown
    )?;
    Ok(0)
}

fn convert(args: &ConvertArgs, limits: &Limits) -> CliResult {
    let loaded = load_map(&args.input, limits, args.unknown)?;
    if is_ros_yaml(&args.output) {
        let robot = match loaded.robot {
            Some(r) => r,
            None => RobotMap::from_grid(
                &loaded.grid,
                args.resolution,
                Origin {
                    x: args.origin.x,
                    y: args.origin.y,
                    yaw: args.origin.theta.unwrap_or(0.0),
                },
            )?,
        };
        let image = write_robot_map(&robot, &args.output)?;
        let c = robot.counts();
        outln!(
            "wrote {} and {} ({}x{}, free {}, occupied {}, unknown {})",
            args.output.display(),
            image.display(),
            robot.width(),
            robot.height(),
            c.free,
            c.occupied,
            c.unknown
        )?;
    } else if args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("map"))
    {
        std::fs::write(&args.output, write_map(&loaded.grid))
            .map_err(|e| CliError::new(format!("{}: cannot write: {e}", args.output.display())))?;
        let g = &loaded.grid;
        outln!(
            "wrote {} ({}x{}, free {}, blocked {})",
            args.output.display(),
            g.width(),
            g.height(),
            g.free_count(),
            u64::from(g.width()) * u64::from(g.height()) - g.free_count() as u64
        )?;
    } else {
        return Err(CliError::new(format!(
            "{}: unknown output format (use .yaml/.yml for ROS, .map for Moving AI)",
            args.output.display()
        )));
    }
    Ok(0)
}
