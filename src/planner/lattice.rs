//! The exact body models of [`GridPlanner`]: the rectangle checked at every pose and along
//! every move and turn, on the footprint crate's lattice.
//!
//! [`BodyModel::Exact`] plans over `LatticeSpace::eight_headings(..).with_unheaded_starts()`
//! (the 8 grid directions, 45° turns in place whose sweep is checked, the start heading
//! free), [`BodyModel::Lattice`] over `LatticeSpace::new` (16 headings, 22.5° turns in
//! place). Both stack the planner's cost layer on the lattice ([`OnCell`]) for the "F"
//! algorithms, search with the lattice's Euclidean heuristic ([`EuclideanTo`], symmetric, so
//! D* Lite and AD* run too), and keep one [`PoseChecker`] per map, updated locally on
//! [`GridPlanner::apply`], whose affected poses ([`LatticeChanges`]) are exactly what the
//! replanner is told at the next update.
//!
//! ```
//! use adfa::footprint::Footprint;
//! use adfa::grid::{ChangeSet, GridMap};
//! use adfa::planner::{Algorithm, Body, BodyModel, GridPlanner, PlannerOptions};
//! let mut grid = GridMap::new(40, 30).unwrap();
//! for y in 0..20 { grid.set_free(20, y, false).unwrap(); } // a wall, a gap at the bottom
//! let options = PlannerOptions {
//!     body: Body::Footprint(Footprint::new(0.6, 0.3, 0.1).unwrap()), // 6 × 3 cells
//!     body_model: BodyModel::Lattice,
//!     frame: adfa::planner::MapFrame::with_resolution(0.1),
//!     ..PlannerOptions::default()
//! };
//! let mut planner = GridPlanner::new(grid, Algorithm::DstarLite, options).unwrap();
//! planner.plan((5, 5), (35, 5)).unwrap();
//! assert_eq!(planner.path_xy().last(), Some(&(35, 5)));
//! let robot = planner.poses()[6]; // the robot drives 6 lattice moves
//! let mut blob = ChangeSet::default();
//! blob.block(20, 26); // the gap narrows
//! planner.apply(&blob).unwrap();
//! let out = planner.update_pose(robot).unwrap(); // D* Lite repairs its search
//! assert_eq!(planner.poses().first(), Some(&robot));
//! assert!(out.cost.is_some());
//! assert_eq!(planner.pose_path_m().len(), planner.poses().len()); // x, y, θ in metres
//! ```

use super::layer::{Layer, LayerCosts};
use super::pose_space::{LatticePlannerSpace, PoseHeuristics};
use super::{Algorithm, Body, GridPlanner, PlannerError, PlannerOptions, Search};
use adfa_footprint::{
    Footprint, HEADINGS, LatticeChanges, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace,
    OnCell, PoseChecker, heading_angle,
};
use adfa_grid_maps::{Cell, CellChange, Connectivity, GridMap};
use adfa_search_core::{Layered, ReplanOutcome, Replanner, SearchSpace, path_cost};
use core::f64::consts::PI;

/// How a [`GridPlanner`] models the robot's body.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, Default)]
pub enum BodyModel {
    /// A point on the map dilated by the body's inscribed radius, on the grid of cells (the
    /// paper's FA* model; exact for a body that may turn in place where it fits).
    #[default]
    Dilated,
    /// The exact rectangle on the 8-connected grid: poses (cell, one of the 8 grid
    /// directions), the body facing each move and free along it, 45° turns in place with
    /// their sweep checked; a plan starts at any heading. Needs [`Body::Footprint`].
    Exact,
    /// The (x, y, θ) lattice with 16 headings: forward moves along each heading's primitive
    /// and 22.5° turns in place, every one checked. Needs [`Body::Footprint`].
    Lattice,
}

impl BodyModel {
    /// The name in reports: `dilated`, `exact`, `lattice`.
    pub fn as_str(self) -> &'static str {
        match self {
            BodyModel::Dilated => "dilated",
            BodyModel::Exact => "exact",
            BodyModel::Lattice => "lattice",
        }
    }

    /// Whether the planner searches poses (cell, heading) with the exact body.
    pub fn is_exact(self) -> bool {
        self != BodyModel::Dilated
    }

    /// Heading indices between neighbouring headings: 2 for [`BodyModel::Exact`] (even
    /// headings only), 1 otherwise.
    pub fn heading_step(self) -> usize {
        if self == BodyModel::Exact { 2 } else { 1 }
    }
}

/// A replanner over [`LatticePlannerSpace`].
pub(crate) type BoxedPoseReplanner = Box<dyn for<'a> Replanner<LatticePlannerSpace<'a>> + Send>;

/// The pose side of a planner with an exact body model: the checker and change list kept
/// in step with the map, the replanner, and the path's cells.
pub(crate) struct PoseModel {
    model: BodyModel,
    costs: LatticeCosts<f64>,
    checker: PoseChecker,
    /// The lazy 2D cost-to-go of the forward searches ([`PlannerOptions::cost_to_go`]),
    /// reset whenever the map changes.
    ctg: Option<LatticeCostToGo<f64>>,
    changes: LatticeChanges,
    replanner: BoxedPoseReplanner,
    /// The path's cells (turns in place merged), refreshed after every call.
    cells: Vec<Cell>,
    goal: Option<LatticePose>,
    /// The poses handed to the replanner at the next update.
    changed: Vec<LatticePose>,
}

impl PoseModel {
    /// The model for `grid` (checks the body fits the map and the options suit the lattice).
    pub(crate) fn new(
        grid: &GridMap,
        algorithm: Algorithm,
        options: &PlannerOptions,
        log: &super::anytime::Log,
    ) -> Result<PoseModel, PlannerError> {
        let model = options.body_model;
        let Body::Footprint(fp) = options.body else {
            return Err(PlannerError::NeedsFootprint(model));
        };
        check_options(&fp, options)?;
        let checker = PoseChecker::new(grid, &fp)?;
        let replanner = registry_replanner!(
            algorithm,
            options,
            PoseHeuristics,
            LatticePlannerSpace<'_>,
            LatticePose,
            BoxedPoseReplanner,
            log
        )?;
        Ok(PoseModel {
            model,
            costs: LatticeCosts::unit(options.turn_cost),
            checker,
            ctg: options.cost_to_go.then(|| LatticeCostToGo::new(grid)),
            changes: LatticeChanges::new(model.heading_step()),
            replanner,
            cells: Vec::new(),
            goal: None,
            changed: Vec::new(),
        })
    }

    /// The searched space on `grid` under `layer`.
    pub(crate) fn space<'a>(
        &'a self,
        grid: &'a GridMap,
        layer: &'a Layer,
    ) -> Result<LatticePlannerSpace<'a>, PlannerError> {
        let goal = self.goal.map_or(Cell::from_index(0), |g| g.cell);
        let start = self.poses().first().map_or(goal, |p| p.cell);
        let ends = (goal, start);
        space_of(
            self.model,
            &self.checker,
            self.costs,
            grid,
            layer,
            self.ctg.as_ref(),
            ends,
        )
    }

    /// The checker (kept in step with the map).
    pub(crate) fn checker(&self) -> &PoseChecker {
        &self.checker
    }

    /// Whether the body stands free at `cell` at some heading of the model.
    pub(crate) fn fits(&self, grid: &GridMap, cell: Cell) -> bool {
        self.best_heading(grid, cell, 0.0).is_some()
    }

    /// The free heading of the model at `cell` nearest the grid angle `want` (as `adfa plan
    /// --lattice` picks a start heading).
    fn best_heading(&self, grid: &GridMap, cell: Cell, want: f64) -> Option<LatticePose> {
        if !grid.contains(cell) || !grid.is_free(cell) {
            return None;
        }
        (0..HEADINGS)
            .step_by(self.model.heading_step())
            .filter(|&h| self.checker.pose_free(cell, h))
            .min_by(|&a, &b| {
                angle_gap(heading_angle(a), want).total_cmp(&angle_gap(heading_angle(b), want))
            })
            .map(|h| LatticePose {
                cell,
                heading: h as u8,
            })
    }

    /// The start and goal poses of a plan between cells: the start faces the goal (the
    /// exact model starts unheaded instead), the goal pose is the heading of arriving from
    /// the start, each the nearest free heading.
    fn query_poses(
        &self,
        grid: &GridMap,
        start: Cell,
        goal: Cell,
    ) -> Result<(LatticePose, LatticePose), PlannerError> {
        let want = grid_angle(grid, start, goal);
        let bad = |what, c: Cell| {
            let (x, y) = grid.xy(c);
            PlannerError::InvalidCell {
                what,
                x,
                y,
                why: "is no place for the body: it collides there at every heading",
            }
        };
        let s = self
            .best_heading(grid, start, want)
            .ok_or_else(|| bad("start", start))?;
        let g = self
            .best_heading(grid, goal, want)
            .ok_or_else(|| bad("goal", goal))?;
        let s = if self.model == BodyModel::Exact {
            LatticePose::unheaded(start)
        } else {
            s
        };
        Ok((s, g))
    }

    /// The robot's pose at `cell`: its first pose there on the current path, else (off the
    /// path) unheaded for the exact model, the free heading facing the goal on the lattice.
    fn robot_pose(&self, grid: &GridMap, cell: Cell) -> Option<LatticePose> {
        if let Some(&p) = self.replanner.path().iter().find(|p| p.cell == cell) {
            return Some(p);
        }
        if self.model == BodyModel::Exact {
            return self.fits(grid, cell).then(|| LatticePose::unheaded(cell));
        }
        let goal = self.goal?;
        self.best_heading(grid, cell, grid_angle(grid, cell, goal.cell))
    }

    fn plan(
        &mut self,
        grid: &GridMap,
        layer: &Layer,
        start: LatticePose,
        goal: LatticePose,
    ) -> Result<ReplanOutcome<LatticePose, f64>, PlannerError> {
        let ctg = self.ctg.as_ref();
        let ends = (goal.cell, start.cell);
        let space = space_of(
            self.model,
            &self.checker,
            self.costs,
            grid,
            layer,
            ctg,
            ends,
        )?;
        check_pose(self.model, &space, "start", start)?;
        check_pose(self.model, &space, "goal", goal)?;
        let out = self.replanner.plan(&space, start, goal);
        self.changes.clear();
        self.goal = Some(goal);
        self.refresh_cells();
        Ok(out?)
    }

    /// Brings the checker up to date after `applied` changed `grid`, and records the
    /// affected poses (of the changed cells, and of `layer_changed`, the cells whose layer
    /// cost changed).
    pub(crate) fn apply(
        &mut self,
        grid: &GridMap,
        applied: &[CellChange],
        layer_changed: &[Cell],
    ) -> Result<(), PlannerError> {
        self.changes.apply(grid, &mut self.checker, applied)?;
        if let Some(ctg) = &mut self.ctg {
            if !applied.is_empty() || !layer_changed.is_empty() {
                ctg.reset();
            }
        }
        for c in applied {
            if let Some(cell) = grid.cell(c.x, c.y) {
                self.changes.add_cells(&[cell]);
            }
        }
        self.changes.add_cells(layer_changed);
        Ok(())
    }

    fn update(
        &mut self,
        grid: &GridMap,
        layer: &Layer,
        robot: LatticePose,
    ) -> Result<ReplanOutcome<LatticePose, f64>, PlannerError> {
        if self.goal.is_none() {
            return Err(PlannerError::NotPlanned);
        }
        let (ctg, goal) = (self.ctg.as_ref(), self.goal.map_or(robot.cell, |g| g.cell));
        let ends = (goal, robot.cell);
        let space = space_of(
            self.model,
            &self.checker,
            self.costs,
            grid,
            layer,
            ctg,
            ends,
        )?;
        // Checked before the changes are handed over: a refused robot loses none of them.
        check_pose(self.model, &space, "robot", robot)?;
        self.changed.clear();
        let poses = self.changes.poses_for(grid);
        for (i, &p) in poses.iter().enumerate() {
            self.changed.push(p);
            // The exact model's unheaded states (starts only) change with their cell.
            let last_of_cell = poses.get(i + 1).is_none_or(|n| n.cell != p.cell);
            if self.model == BodyModel::Exact && last_of_cell {
                self.changed.push(LatticePose::unheaded(p.cell));
            }
        }
        self.changes.clear();
        let out = self.replanner.update(&space, robot, &self.changed);
        self.refresh_cells();
        Ok(out?)
    }

    fn refresh_cells(&mut self) {
        self.cells.clear();
        for p in self.replanner.path() {
            if self.cells.last() != Some(&p.cell) {
                self.cells.push(p.cell);
            }
        }
    }

    /// The path's cells, turns in place merged.
    pub(crate) fn cells(&self) -> &[Cell] {
        &self.cells
    }

    /// The path as poses.
    pub(crate) fn poses(&self) -> &[LatticePose] {
        self.replanner.path()
    }

    /// The path's cost on the current space.
    pub(crate) fn path_cost(&self, grid: &GridMap, layer: &Layer) -> Option<f64> {
        let p = self.poses();
        if p.is_empty() {
            return None;
        }
        path_cost(&self.space(grid, layer).ok()?, p)
    }

    /// The goal pose.
    pub(crate) fn goal(&self) -> Option<LatticePose> {
        self.goal
    }
}

/// Checks a pose given by the caller: on the map, a heading of the model (or unheaded,
/// for the exact model's robot), the body free there.
fn check_pose(
    model: BodyModel,
    space: &LatticePlannerSpace<'_>,
    what: &'static str,
    pose: LatticePose,
) -> Result<(), PlannerError> {
    let grid = space.lattice().grid();
    let bad = |why| {
        let (x, y) = if grid.contains(pose.cell) {
            grid.xy(pose.cell)
        } else {
            (u32::MAX, u32::MAX)
        };
        PlannerError::InvalidPose {
            what,
            x,
            y,
            heading: pose.heading,
            why,
        }
    };
    if !grid.contains(pose.cell) {
        return Err(bad("is not a cell of this map"));
    }
    let step = model.heading_step();
    let heading_ok = if pose.is_unheaded() {
        model == BodyModel::Exact && what != "goal"
    } else {
        usize::from(pose.heading) < HEADINGS && usize::from(pose.heading) % step == 0
    };
    if !heading_ok {
        return Err(bad(if step == 2 {
            "needs an even heading 0..16 (the exact model's 8 grid directions; the start may be unheaded)"
        } else {
            "needs a heading 0..16"
        }));
    }
    // The robot is where it is (it may stand in a cell that became costly); the goal
    // must be a pose the body can enter.
    if !space.is_valid_node(pose) {
        return Err(bad("is not free for the body"));
    }
    Ok(())
}

/// The lattice of `model` on `grid` under `layer`, with the cost-to-go `ctg` of searches
/// toward `ends.0` started at `ends.1`.
fn space_of<'a>(
    model: BodyModel,
    checker: &'a PoseChecker,
    costs: LatticeCosts<f64>,
    grid: &'a GridMap,
    layer: &'a Layer,
    ctg: Option<&'a LatticeCostToGo<f64>>,
    ends: (Cell, Cell),
) -> Result<LatticePlannerSpace<'a>, PlannerError> {
    let lattice = match model {
        BodyModel::Exact => {
            LatticeSpace::eight_headings(grid, checker, costs)?.with_unheaded_starts()
        }
        _ => LatticeSpace::new(grid, checker, costs)?,
    };
    let costs = !matches!(layer, Layer::Nothing);
    let layered = Layered::new(lattice, OnCell(LayerCosts::new(layer)));
    Ok(LatticePlannerSpace::new(
        layered, costs, ctg, ends.0, ends.1,
    ))
}

/// Options the exact models cannot honour.
fn check_options(fp: &Footprint, o: &PlannerOptions) -> Result<(), PlannerError> {
    let bad = |name, reason: String| Err(PlannerError::InvalidParameter { name, reason });
    if o.connectivity != Connectivity::Eight {
        return bad(
            "connectivity",
            format!(
                "the {} body model has its own moves (use Connectivity::Eight)",
                o.body_model.as_str()
            ),
        );
    }
    if !(o.turn_cost >= 0.0 && o.turn_cost.is_finite()) {
        return bad(
            "turn_cost",
            format!("{} (must be finite and >= 0)", o.turn_cost),
        );
    }
    let (a, b) = (fp.resolution(), o.frame.resolution);
    if (a - b).abs() > 1e-9 * a.max(b) {
        return bad(
            "body",
            format!("the footprint's resolution {a} is not the map frame's {b}"),
        );
    }
    if let Some(r) = o.layer_radius {
        if !(r >= 0.0 && r.is_finite()) {
            return bad("layer_radius", format!("{r} (must be finite and >= 0)"));
        }
    }
    Ok(())
}

/// The grid angle (from +x towards +y, rows down) from `from` to `to`.
fn grid_angle(grid: &GridMap, from: Cell, to: Cell) -> f64 {
    let (x, y) = grid.xy(from);
    let (tx, ty) = grid.xy(to);
    (f64::from(ty) - f64::from(y)).atan2(f64::from(tx) - f64::from(x))
}

fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).abs() % (2.0 * PI);
    if d > PI { 2.0 * PI - d } else { d }
}

/// The pose methods of a [`GridPlanner`] with an exact [`BodyModel`].
impl GridPlanner {
    /// The body model.
    pub fn body_model(&self) -> BodyModel {
        match &self.search {
            Search::Cells(_) => BodyModel::Dilated,
            Search::Poses(m) => m.model,
        }
    }

    fn pose_model(&self) -> Result<&PoseModel, PlannerError> {
        match &self.search {
            Search::Poses(m) => Ok(m),
            Search::Cells(_) => Err(PlannerError::NotExact),
        }
    }

    /// Plans from pose `start` to pose `goal` (exact models only), replacing any earlier
    /// plan. Headings are 0..16 ([`adfa_footprint::PRIMITIVES`]), even ones only for
    /// [`BodyModel::Exact`], whose start may also be [`LatticePose::unheaded`].
    ///
    /// # Errors
    /// [`PlannerError::NotExact`] for the dilated model; [`PlannerError::InvalidPose`] for a
    /// pose outside the map, of a heading the model has not, or where the body collides;
    /// [`PlannerError::Replan`] when the search fails.
    pub fn plan_poses(
        &mut self,
        start: LatticePose,
        goal: LatticePose,
    ) -> Result<ReplanOutcome<LatticePose, f64>, PlannerError> {
        self.pending.clear();
        self.log.clear();
        let (grid, layer) = (&self.grid, &self.layer);
        let m = match &mut self.search {
            Search::Poses(m) => m,
            Search::Cells(_) => return Err(PlannerError::NotExact),
        };
        let out = m.plan(grid, layer, start, goal)?;
        self.goal = Some(goal.cell);
        Ok(out)
    }

    /// Replans for a robot standing at pose `robot` (exact models only), handing the
    /// replanner exactly the poses the changes since the last call affect.
    ///
    /// # Errors
    /// [`PlannerError::NotExact`] for the dilated model; [`PlannerError::NotPlanned`] before
    /// a plan; [`PlannerError::InvalidPose`] for a robot pose outside the map, of a heading
    /// the model has not, or where the body collides; [`PlannerError::Replan`] when the
    /// replanner fails.
    pub fn update_pose(
        &mut self,
        robot: LatticePose,
    ) -> Result<ReplanOutcome<LatticePose, f64>, PlannerError> {
        self.pending.clear();
        self.log.clear();
        let (grid, layer) = (&self.grid, &self.layer);
        let m = match &mut self.search {
            Search::Poses(m) => m,
            Search::Cells(_) => return Err(PlannerError::NotExact),
        };
        m.update(grid, layer, robot)
    }

    /// The current path as poses (cell, heading), robot first; empty for the dilated model
    /// or without a path. An exact-model plan from an unheaded start begins with the
    /// unheaded pose.
    pub fn poses(&self) -> &[LatticePose] {
        match &self.search {
            Search::Poses(m) => m.poses(),
            Search::Cells(_) => &[],
        }
    }

    /// The goal pose of the current plan (exact models).
    pub fn goal_pose(&self) -> Option<LatticePose> {
        match &self.search {
            Search::Poses(m) => m.goal(),
            Search::Cells(_) => None,
        }
    }

    /// The current path's poses in metres and radians in the planner's
    /// [`MapFrame`](super::MapFrame): the centre of each pose's cell and the body's heading
    /// there (an unheaded start takes the heading of its first move); empty for the dilated
    /// model.
    pub fn pose_path_m(&self) -> Vec<(f64, f64, f64)> {
        let p = self.poses();
        let h = self.grid.height();
        p.iter()
            .enumerate()
            .map(|(i, q)| {
                let heading = if q.is_unheaded() {
                    p.get(i + 1).map_or(0, |n| n.heading)
                } else {
                    q.heading
                };
                let (x, y) = self.grid.xy(q.cell);
                let (mx, my) = self.frame.cell_centre(x, y, h);
                // Rows run down the map: a grid angle turns the other way in metres.
                let theta = self.frame.yaw - heading_angle(usize::from(heading));
                (mx, my, theta.sin().atan2(theta.cos()))
            })
            .collect()
    }

    /// The pose checker of an exact model, in step with the map (for checks).
    pub fn pose_checker(&self) -> Option<&PoseChecker> {
        match &self.search {
            Search::Poses(m) => Some(m.checker()),
            Search::Cells(_) => None,
        }
    }

    /// The space an exact model searches, as it is now (for checks and fresh searches);
    /// `None` for the dilated model.
    pub fn lattice_space(&self) -> Option<LatticePlannerSpace<'_>> {
        match &self.search {
            Search::Poses(m) => m.space(&self.grid, &self.layer).ok(),
            Search::Cells(_) => None,
        }
    }

    /// `plan` between cells for an exact model.
    pub(super) fn plan_cells_exact(
        &mut self,
        start: Cell,
        goal: Cell,
    ) -> Result<ReplanOutcome<Cell, f64>, PlannerError> {
        let grid = &self.grid;
        let (s, g) = self.pose_model()?.query_poses(grid, start, goal)?;
        self.plan_poses(s, g).map(on_cells)
    }

    /// `update_at` for an exact model.
    pub(super) fn update_cell_exact(
        &mut self,
        robot: Cell,
    ) -> Result<ReplanOutcome<Cell, f64>, PlannerError> {
        let grid = &self.grid;
        let (x, y) = grid.xy(robot);
        let pose = self
            .pose_model()?
            .robot_pose(grid, robot)
            .ok_or(PlannerError::InvalidCell {
                what: "robot",
                x,
                y,
                why: "is no place for the body: it collides there at every heading",
            })?;
        self.update_pose(pose).map(on_cells)
    }
}

/// A pose outcome as a cell outcome (the relay pose's cell).
fn on_cells(o: ReplanOutcome<LatticePose, f64>) -> ReplanOutcome<Cell, f64> {
    ReplanOutcome {
        status: o.status,
        action: o.action,
        cost: o.cost,
        relay: o.relay.map(|p| p.cell),
        bound: o.bound,
        stats: o.stats,
        searches: o.searches,
    }
}
