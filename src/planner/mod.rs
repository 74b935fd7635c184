//! [`GridPlanner`]: one robot planner on an occupancy grid that owns the map-change glue.
//!
//! Built from a grid, a resolution, a body and a cost layer, with one [`Algorithm`] from the
//! registry, it plans, takes map changes, and replans from the robot's cell:
//!
//! ```
//! use adfa::grid::{ChangeSet, GridMap};
//! use adfa::planner::{Algorithm, GridPlanner, PlannerOptions};
//! let mut grid = GridMap::new(60, 40).unwrap();
//! for y in 5..35 { grid.set_free(30, y, false).unwrap(); } // a wall, gaps top and bottom
//! let mut planner = GridPlanner::new(grid, Algorithm::Dfa, PlannerOptions::default()).unwrap();
//! planner.plan((5, 20), (55, 20)).unwrap();
//! let robot = planner.path_xy()[10]; // the robot walks 10 cells
//! let mut blob = ChangeSet::default();
//! blob.block(robot.0 + 3, robot.1); // an obstacle appears ahead
//! planner.apply(&blob).unwrap();
//! let out = planner.update(robot).unwrap(); // DFA* splices from a relay point
//! assert_eq!(planner.path_xy().first(), Some(&robot));
//! assert_eq!(planner.path_xy().last(), Some(&(55, 20)));
//! assert!(out.cost.is_some());
//! ```
//!
//! It is a thin composition of the library's strategies: the space is
//! `Layered<GridSpace, LayerCosts>` (the grid under a layer that blocks the cells within the
//! body's inscribed radius of an obstacle and, for the "F" algorithms, adds the chosen
//! layer's costs), the replanner one of `FromScratch`, `Splicing`, `DStarLite` and `AdStar`
//! with the [`GridDistanceTo`] heuristic. For research variants, compose those directly (see
//! the crate's README). With an exact [`BodyModel`] (`Exact`, `Lattice`) the same
//! replanners run over the footprint crate's (cell, heading) lattice instead
//! ([`LatticePlannerSpace`]; see [`BodyModel`] and [`GridPlanner::plan_poses`]).
//!
//! Diagonal moves never cut the corners of the map's obstacle cells; the dilation blocks
//! entering cells, as the paper's FA* does. A robot standing inside the dilation (an
//! obstacle appeared next to it) still plans and moves out; the goal must be a cell the body
//! can enter.

#[macro_use]
mod registry;
mod algorithm;
mod anytime;
mod frame;
mod lattice;
mod layer;
mod pose_space;

pub use algorithm::{Algorithm, UnknownAlgorithm};
pub use frame::MapFrame;
pub use lattice::BodyModel;
pub use layer::{LayerChoice, LayerCosts};
pub use pose_space::{LatticePlannerSpace, LayeredLattice};

use adfa_footprint::{Footprint, FootprintError};
use adfa_grid_maps::{
    Cell, ChangeSet, Connectivity, GridDistanceTo, GridError, GridMap, GridSpace, LayerError,
    MoveCosts, ObstacleLevel,
};
use adfa_search_core::replan::RelayRule;
use adfa_search_core::{
    EpsList, Improvement, Layered, ReplanError, ReplanOutcome, Replanner, SearchError,
    SpliceTarget, path_cost,
};
use lattice::PoseModel;
use layer::Layer;
use std::time::Duration;

/// The space every [`GridPlanner`] algorithm searches: the grid under the planner's layer
/// (the dilation by the body's inscribed radius, and the "F" algorithms' costs).
pub type PlannerSpace<'a> = Layered<GridSpace<'a, f64>, LayerCosts<'a>>;

/// A replanner the planner can hold: any [`Replanner`] over [`PlannerSpace`].
type BoxedReplanner = Box<dyn for<'a> Replanner<PlannerSpace<'a>> + Send>;

/// What the planner searches: cells (the dilated model) or poses (the exact models).
enum Search {
    Cells(BoxedReplanner),
    Poses(Box<PoseModel>),
}

/// The robot's body as the grid planner sees it.
#[derive(Copy, Clone, Debug, PartialEq, Default)]
pub enum Body {
    /// A point: only the map's own obstacle cells are blocked.
    #[default]
    Point,
    /// A disc of this radius in metres: cells whose centre is closer to an obstacle are
    /// blocked (the map is dilated by `radius / resolution` cells).
    Disc(f64),
    /// A rectangular footprint: the map is dilated by its inscribed radius (the paper's FA*
    /// model, exact for a body that may turn in place where it fits).
    Footprint(Footprint),
}

/// Everything a [`GridPlanner`] can be told besides the grid and the algorithm. Start from
/// [`PlannerOptions::default`] and set what you need.
#[derive(Clone, Debug)]
pub struct PlannerOptions {
    /// 8-connected (default: costs 1 and √2 per cell, no corner cutting) or 4-connected.
    pub connectivity: Connectivity,
    /// Where cells are in metres (default: 1 m cells, origin at the lower-left corner).
    pub frame: MapFrame,
    /// The robot's body (default: a point).
    pub body: Body,
    /// How the body is modelled (default: [`BodyModel::Dilated`], the map dilated by the
    /// body's inscribed radius); the exact models need [`Body::Footprint`].
    pub body_model: BodyModel,
    /// Cost of one 22.5° heading step of a turn in place, in cells, for the exact body
    /// models (default 0.25, as `adfa plan --lattice`; a 45° turn of
    /// [`BodyModel::Exact`] costs two steps).
    pub turn_cost: f64,
    /// The dilation radius (cells) of the exact models' cost layer (`None`, the default:
    /// the body's inscribed radius). The exact models check the body themselves, so the
    /// layer only adds its costs; the dilated model's layer always uses the body radius.
    pub layer_radius: Option<f64>,
    /// Whether the exact models' searches toward the goal use the lazy 2D cost-to-go
    /// ([`LatticeCostToGo`](adfa_footprint::LatticeCostToGo), as `adfa plan --lattice`: the
    /// same optimal costs as the Euclidean heuristic, fewer expansions; default true). It
    /// is rebuilt lazily after every map change. D* Lite and AD* search backward toward the
    /// robot and always use the Euclidean heuristic.
    pub cost_to_go: bool,
    /// The cost layer of the "F" algorithms (default: the paper's obstacle level in unit
    /// costs).
    pub layer: LayerChoice,
    /// Relay rule of the splicing algorithms (default: the paper's minimum f).
    pub relay: RelayRule,
    /// Where spliced searches end (default: the goal, as in the paper).
    pub splice: SpliceTarget,
    /// Heuristic weight of `wastar` (default 2.5).
    pub weight: f64,
    /// The ε schedule of the anytime algorithms (default: the paper's 2.5 down to 1).
    pub schedule: EpsList,
    /// Time limit of each `plan`/`update` call (`None`: none), resolved when the call starts.
    /// When it runs out, an update keeps the longest still-valid part of the path. The
    /// anytime algorithms (ARA*, ADFA*, AD*) always return a first solution: they outlast
    /// the limit only while they hold no complete path. Every other algorithm holds no path
    /// after a first `plan` that runs out: give the first plan the time it needs. AD* runs
    /// one ε iteration per call: calling
    /// [`GridPlanner::update`] again on a still map lowers ε one step.
    pub time_limit: Option<Duration>,
    /// Whether the anytime algorithms (ARA*, ADFA*, AD*) outlast the time limit while they
    /// hold no complete path (default `true`: a first solution is always returned). With
    /// `false` a call that runs out of time first returns without one.
    pub at_least_one: bool,
    /// Whether every algorithm searches over the cost layer, not only the "F" ones (default
    /// `false`). With `true`, A*, Dijkstra, weighted A* and ARA* charge the layer's costs
    /// as FA* does (e.g. a footprint plan that keeps clear of obstacles whatever the
    /// search).
    pub layer_costs_always: bool,
    /// Whether AD* plans afresh (at the first ε) when repairing a broken path costs more
    /// than its last fresh plan's first iteration did (default `false`; see
    /// `AdStar::fresh_fallback`). On den602d's replay (10 queries, seed 7) `true` expands
    /// 1.6× the nodes in the updates at 20 ms per call and 28–36× at 1 ms, at a higher mean
    /// cost ratio; it gives AD* a bounded path sooner after one change deep in its search
    /// tree (the quality profile).
    pub adstar_fresh_fallback: bool,
}

impl Default for PlannerOptions {
    fn default() -> Self {
        PlannerOptions {
            connectivity: Connectivity::Eight,
            frame: MapFrame::default(),
            body: Body::Point,
            body_model: BodyModel::Dilated,
            turn_cost: 0.25,
            layer_radius: None,
            cost_to_go: true,
            layer: LayerChoice::default(),
            relay: RelayRule::MinF,
            splice: SpliceTarget::Goal,
            weight: 2.5,
            schedule: EpsList::paper(),
            time_limit: None,
            at_least_one: true,
            layer_costs_always: false,
            adstar_fresh_fallback: false,
        }
    }
}

/// What can go wrong building or running a [`GridPlanner`].
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum PlannerError {
    /// A parameter out of range (NaN, negative, zero resolution, ...).
    #[error("invalid {name}: {reason}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// The cost layer could not be built or updated.
    #[error(transparent)]
    Layer(#[from] LayerError),
    /// A change or a cell outside the grid.
    #[error(transparent)]
    Grid(#[from] GridError),
    /// A start, goal or robot cell outside the map or where the body does not fit.
    #[error("{what} ({x}, {y}) {why}")]
    InvalidCell {
        /// `start`, `goal` or `robot`.
        what: &'static str,
        /// Column.
        x: u32,
        /// Row.
        y: u32,
        /// Why.
        why: &'static str,
    },
    /// A [`Cell`] that is not one of this map's (e.g. a cell of another, larger map handed
    /// to [`GridPlanner::update_at`]).
    #[error("{what} cell index {index} is outside this {width}x{height} map")]
    ForeignCell {
        /// `robot`.
        what: &'static str,
        /// The cell's index ([`Cell::index`]).
        index: usize,
        /// Columns of this map.
        width: u32,
        /// Rows of this map.
        height: u32,
    },
    /// `update` before `plan`.
    #[error("update called before plan: there is no goal yet")]
    NotPlanned,
    /// The replanner failed.
    #[error(transparent)]
    Replan(#[from] ReplanError),
    /// An exact body model ([`BodyModel::Exact`], [`BodyModel::Lattice`]) without a
    /// [`Body::Footprint`].
    #[error("the {} body model needs a rectangular body (Body::Footprint)", .0.as_str())]
    NeedsFootprint(BodyModel),
    /// A pose method ([`GridPlanner::plan_poses`], ...) on a planner of the dilated model.
    #[error("poses need an exact body model (BodyModel::Exact or BodyModel::Lattice)")]
    NotExact,
    /// A start, goal or robot pose of an exact model outside the map, of a heading the
    /// model has not, or where the body collides.
    #[error("{what} pose ({x}, {y}) heading {heading} {why}")]
    InvalidPose {
        /// `start`, `goal` or `robot`.
        what: &'static str,
        /// Column.
        x: u32,
        /// Row.
        y: u32,
        /// Heading index (16: unheaded).
        heading: u8,
        /// Why.
        why: &'static str,
    },
    /// The footprint does not fit the map (exact models).
    #[error(transparent)]
    Footprint(#[from] FootprintError),
}

impl From<SearchError> for PlannerError {
    fn from(e: SearchError) -> Self {
        PlannerError::Replan(ReplanError::Search(e))
    }
}

/// A robot planner on an occupancy grid: the map, its dilation by the body, the cost layer
/// and one replanner, kept in step through [`GridPlanner::apply`] and
/// [`GridPlanner::update`]. See the [module docs](self) for an example.
pub struct GridPlanner {
    algorithm: Algorithm,
    connectivity: Connectivity,
    frame: MapFrame,
    radius: f64,
    /// The map as sensed.
    grid: GridMap,
    /// The layer: the dilation by the body radius, with the cost layer's costs for the "F"
    /// algorithms.
    layer: Layer,
    search: Search,
    /// Cells changed since the last `plan`/`update`, for the replanner.
    pending: Vec<Cell>,
    goal: Option<Cell>,
    /// The anytime algorithms' improvements of the last call.
    log: anytime::Log,
}

impl core::fmt::Debug for GridPlanner {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("GridPlanner")
            .field("algorithm", &self.algorithm)
            .field("body_model", &self.body_model())
            .field("size", &(self.grid.width(), self.grid.height()))
            .field("radius_cells", &self.radius)
            .field("path_nodes", &self.path().len())
            .finish_non_exhaustive()
    }
}

impl GridPlanner {
    /// A planner on `grid` running `algorithm`.
    ///
    /// # Errors
    /// [`PlannerError::InvalidParameter`] for a non-positive or non-finite resolution, a
    /// negative or NaN body radius or weight below 1; [`PlannerError::Layer`] for layer
    /// parameters the layer rejects.
    pub fn new(
        grid: GridMap,
        algorithm: Algorithm,
        options: PlannerOptions,
    ) -> Result<GridPlanner, PlannerError> {
        options.frame.check()?;
        let radius = body_radius_cells(&options.body, options.frame.resolution)?;
        if !(options.weight >= 1.0 && options.weight.is_finite()) {
            return Err(PlannerError::InvalidParameter {
                name: "weight",
                reason: format!("{} (must be a finite number >= 1)", options.weight),
            });
        }
        let log = anytime::Log::default();
        let (layer, search) = if options.body_model.is_exact() {
            // The lattice checks the body: the layer only adds the "F" algorithms' costs.
            let costs = algorithm.uses_layer() || options.layer_costs_always;
            let r = if costs {
                options.layer_radius.unwrap_or(radius)
            } else {
                0.0
            };
            let poses = PoseModel::new(&grid, algorithm, &options, &log)?;
            let layer = Layer::build(&grid, options.layer, r, costs)?;
            (layer, Search::Poses(Box::new(poses)))
        } else {
            let costs = algorithm.uses_layer() || options.layer_costs_always;
            let layer = Layer::build(&grid, options.layer, radius, costs)?;
            (
                layer,
                Search::Cells(build_replanner(algorithm, &options, &log)?),
            )
        };
        Ok(GridPlanner {
            algorithm,
            connectivity: options.connectivity,
            frame: options.frame,
            radius,
            grid,
            layer,
            search,
            pending: Vec::new(),
            goal: None,
            log,
        })
    }

    /// The algorithm.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// The map as sensed (with every applied change).
    pub fn grid(&self) -> &GridMap {
        &self.grid
    }

    /// Whether the body may enter `cell`: a free map cell beyond the body's inscribed radius
    /// from every obstacle (exact models: where the body stands free at some heading).
    pub fn is_free_for_body(&self, cell: Cell) -> bool {
        let free =
            self.grid.contains(cell) && self.grid.is_free(cell) && self.layer.entry(cell).is_some();
        match &self.search {
            Search::Cells(_) => free,
            Search::Poses(m) => free && m.fits(&self.grid, cell),
        }
    }

    /// The body's inscribed radius in cells (0 for a point).
    pub fn radius_cells(&self) -> f64 {
        self.radius
    }

    /// The frame that turns cells into metres.
    pub fn frame(&self) -> &MapFrame {
        &self.frame
    }

    /// The paper's obstacle level the planner searches over (for drawing it), when its layer
    /// is one: the "F" algorithms (or [`PlannerOptions::layer_costs_always`]) with
    /// [`LayerChoice::Level`].
    pub fn level(&self) -> Option<&ObstacleLevel<f64>> {
        match &self.layer {
            Layer::Level(l) => Some(l),
            _ => None,
        }
    }

    /// The space the replanner searches, as it is now (for checks and fresh searches); for
    /// the exact models the grid under their layer, while they search
    /// [`GridPlanner::lattice_space`].
    pub fn space(&self) -> PlannerSpace<'_> {
        Self::space_of(&self.grid, &self.layer, self.connectivity)
    }

    /// Plans from `start` to `goal` (columns, rows), replacing any earlier plan. The exact
    /// models plan between poses: on the lattice the start faces the goal, the goal pose is
    /// the heading of arriving from the start (each the nearest free heading), and
    /// [`BodyModel::Exact`] starts unheaded (see [`GridPlanner::plan_poses`] to choose).
    ///
    /// # Errors
    /// [`PlannerError::InvalidCell`] when either is outside the map or where the body does
    /// not fit; [`PlannerError::Replan`] when the search fails.
    pub fn plan(
        &mut self,
        start: (u32, u32),
        goal: (u32, u32),
    ) -> Result<ReplanOutcome<Cell, f64>, PlannerError> {
        let s = self.body_cell("start", start)?;
        let g = self.body_cell("goal", goal)?;
        self.log.clear();
        let Search::Cells(replanner) = &mut self.search else {
            return self.plan_cells_exact(s, g);
        };
        self.pending.clear();
        self.goal = Some(g);
        let space = Self::space_of(&self.grid, &self.layer, self.connectivity);
        Ok(replanner.plan(&space, s, g)?)
    }

    /// As [`GridPlanner::plan`], for a robot that wants the best path the time limit allows
    /// from this one plan: AD* then lowers ε along the whole schedule within the time limit
    /// (its `plan` runs one ε iteration, leaving the next to each
    /// [`GridPlanner::update`]), as ARA* and ADFA* do in every call. The other algorithms
    /// plan as [`GridPlanner::plan`] does. The iterations are in
    /// [`GridPlanner::improvements`]; the outcome's counters and time cover them all.
    ///
    /// ```
    /// use adfa::grid::GridMap;
    /// use adfa::planner::{Algorithm, GridPlanner, PlannerOptions};
    /// let grid = GridMap::new(40, 30).unwrap();
    /// let mut ad = GridPlanner::new(grid, Algorithm::Adstar, PlannerOptions::default()).unwrap();
    /// let out = ad.plan_anytime((1, 1), (38, 28)).unwrap();
    /// assert_eq!(out.bound, 1.0); // the schedule's last ε
    /// let steps: Vec<f64> = ad.improvements().iter().map(|i| i.eps).collect();
    /// assert_eq!(steps, [2.5, 1.5, 1.0]);
    /// // Each proven bound is at most its ε (on an open map cost / h(goal) proves 1 already).
    /// assert!(ad.improvements().iter().all(|i| i.bound <= i.eps));
    /// ```
    ///
    /// # Errors
    /// As [`GridPlanner::plan`].
    pub fn plan_anytime(
        &mut self,
        start: (u32, u32),
        goal: (u32, u32),
    ) -> Result<ReplanOutcome<Cell, f64>, PlannerError> {
        self.log.set_full_schedule(true);
        let out = self.plan(start, goal);
        self.log.set_full_schedule(false);
        out
    }

    /// The solutions the last [`GridPlanner::plan`] (or [`GridPlanner::update`]) of an
    /// anytime algorithm found, in order: one per ε iteration that completed (ARA*, ADFA*;
    /// AD* one per call, or the whole schedule's after [`GridPlanner::plan_anytime`]), each
    /// with its ε, cost, proven bound, and the seconds and expansions since the search
    /// started. Empty for the other algorithms, and when no iteration completed. After an
    /// ADFA* update it lists the last splice search's iterations.
    pub fn improvements(&self) -> Vec<Improvement<f64>> {
        self.log.improvements()
    }

    /// Applies `changes` to the map (cells becoming blocked or free) and brings the
    /// dilation and the layer up to date locally. Returns the number of cells whose state
    /// actually changed. The replanner sees them at the next [`GridPlanner::update`].
    ///
    /// # Errors
    /// [`PlannerError::Grid`] when a change lies outside the map (nothing is applied then).
    pub fn apply(&mut self, changes: &ChangeSet) -> Result<usize, PlannerError> {
        let applied = changes.apply(&mut self.grid)?;
        if applied.is_empty() {
            return Ok(0);
        }
        let update = self.layer.update(&self.grid, &applied)?;
        if let Search::Poses(m) = &mut self.search {
            m.apply(&self.grid, &applied, &update.changed)?;
        }
        for c in &applied {
            if let Some(cell) = self.grid.cell(c.x, c.y) {
                self.pending.push(cell);
            }
        }
        self.pending.extend_from_slice(&update.changed);
        Ok(applied.len())
    }

    /// Replans for a robot standing at `robot` (columns, rows), handing the replanner the
    /// cells changed since the last call.
    ///
    /// # Errors
    /// [`PlannerError::NotPlanned`] before [`GridPlanner::plan`];
    /// [`PlannerError::InvalidCell`] for a robot outside the map; [`PlannerError::Replan`]
    /// when the replanner fails.
    pub fn update(&mut self, robot: (u32, u32)) -> Result<ReplanOutcome<Cell, f64>, PlannerError> {
        let cell = self.map_cell("robot", robot)?;
        self.update_at(cell)
    }

    /// As [`GridPlanner::update`], with the robot's cell (e.g. a node of
    /// [`GridPlanner::path`]). The exact models take the robot's first pose at that cell on
    /// the current path (off the path: unheaded for [`BodyModel::Exact`], the free heading
    /// facing the goal on the lattice); [`GridPlanner::update_pose`] says which.
    ///
    /// # Errors
    /// As [`GridPlanner::update`]; [`PlannerError::ForeignCell`] for a cell that is not one
    /// of this map's.
    pub fn update_at(&mut self, robot: Cell) -> Result<ReplanOutcome<Cell, f64>, PlannerError> {
        if self.goal.is_none() {
            return Err(PlannerError::NotPlanned);
        }
        if !self.grid.contains(robot) {
            return Err(PlannerError::ForeignCell {
                what: "robot",
                index: robot.index(),
                width: self.grid.width(),
                height: self.grid.height(),
            });
        }
        self.log.clear();
        let Search::Cells(replanner) = &mut self.search else {
            return self.update_cell_exact(robot);
        };
        self.pending.sort_unstable_by_key(|c| c.index());
        self.pending.dedup();
        let space = Self::space_of(&self.grid, &self.layer, self.connectivity);
        let out = replanner.update(&space, robot, &self.pending);
        self.pending.clear();
        Ok(out?)
    }

    /// The current path, robot (or start) first, as cells; empty when there is none. For
    /// the exact models the cells of [`GridPlanner::poses`], turns in place merged.
    pub fn path(&self) -> &[Cell] {
        match &self.search {
            Search::Cells(r) => Replanner::<PlannerSpace<'_>>::path(&**r),
            Search::Poses(m) => m.cells(),
        }
    }

    /// The current path as (column, row) pairs.
    pub fn path_xy(&self) -> Vec<(u32, u32)> {
        self.path().iter().map(|&c| self.grid.xy(c)).collect()
    }

    /// The current path in metres: the centres of its cells in the planner's
    /// [`MapFrame`].
    pub fn path_m(&self) -> Vec<(f64, f64)> {
        self.path()
            .iter()
            .map(|&c| {
                let (x, y) = self.grid.xy(c);
                self.frame.cell_centre(x, y, self.grid.height())
            })
            .collect()
    }

    /// The current path's cost on the current space (`None`: no path, or one the last
    /// changes broke and no update has repaired yet).
    pub fn path_cost(&self) -> Option<f64> {
        if let Search::Poses(m) = &self.search {
            return m.path_cost(&self.grid, &self.layer);
        }
        let p = self.path();
        if p.is_empty() {
            return None;
        }
        path_cost(&self.space(), p)
    }

    /// The current path's length in metres.
    pub fn path_length_m(&self) -> f64 {
        self.grid.path_length(self.path()) * self.frame.resolution
    }

    /// The goal of the current plan.
    pub fn goal(&self) -> Option<Cell> {
        self.goal
    }

    fn space_of<'a>(
        grid: &'a GridMap,
        layer: &'a Layer,
        connectivity: Connectivity,
    ) -> PlannerSpace<'a> {
        Layered::new(
            GridSpace::new(grid, connectivity, MoveCosts::unit()),
            LayerCosts::new(layer),
        )
    }

    fn map_cell(&self, what: &'static str, (x, y): (u32, u32)) -> Result<Cell, PlannerError> {
        self.grid.cell(x, y).ok_or(PlannerError::InvalidCell {
            what,
            x,
            y,
            why: "is outside the map",
        })
    }

    fn body_cell(&self, what: &'static str, xy: (u32, u32)) -> Result<Cell, PlannerError> {
        let cell = self.map_cell(what, xy)?;
        let bad = |why| PlannerError::InvalidCell {
            what,
            x: xy.0,
            y: xy.1,
            why,
        };
        if !self.grid.is_free(cell) {
            return Err(bad("is an obstacle"));
        }
        // The robot may stand inside the dilation (it is where it is, and may step out); the
        // goal must be a cell the body can enter.
        if what == "goal" && !self.body_model().is_exact() && self.layer.entry(cell).is_none() {
            return Err(bad(
                "is too close to an obstacle for the body (within its inscribed radius)",
            ));
        }
        Ok(cell)
    }
}

fn body_radius_cells(body: &Body, resolution: f64) -> Result<f64, PlannerError> {
    let r = match body {
        Body::Point => 0.0,
        Body::Disc(m) => *m / resolution,
        Body::Footprint(f) => f.inscribed_radius() / resolution,
    };
    if r.is_finite() && r >= 0.0 {
        Ok(r)
    } else {
        Err(PlannerError::InvalidParameter {
            name: "body",
            reason: format!("radius {r} cells (must be finite and >= 0)"),
        })
    }
}

/// The registry's algorithm as a replanner over [`PlannerSpace`].
fn build_replanner(
    algorithm: Algorithm,
    o: &PlannerOptions,
    log: &anytime::Log,
) -> Result<BoxedReplanner, PlannerError> {
    registry_replanner!(
        algorithm,
        o,
        GridDistanceTo,
        PlannerSpace<'_>,
        Cell,
        BoxedReplanner,
        log
    )
}

#[cfg(test)]
mod tests;
