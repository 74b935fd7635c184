//! Map changes on the lattice: which (cell, heading) states a changed cell affects, for
//! incremental replanning ([`D* Lite`](adfa_search_core::replan::DStarLite) needs the exact
//! list; splicing and from-scratch replanners validate their paths themselves).

use crate::headings::HEADINGS;
use crate::lattice::{LatticeEuclidean, LatticePose, LatticeSpace};
use crate::{FootprintError, PoseChecker};
use adfa_grid_maps::{Cell, CellChange, CellRect, GridMap};
use adfa_search_core::{Cost, HeuristicFactory, Layered, NodeCost};

/// The lattice nodes changed by one batch of map changes, kept between calls so that no
/// update allocates once the buffers have grown.
///
/// A forward move `p → q` depends on the grid at `q`, the body at both end poses and along
/// the sweep from `p`; a turn at `c` on the sweep at `c`. Each of these is a test of cells
/// within the checker's reach of the pose's own cell, so every pose whose validity or
/// incident edges can change lies at a cell of the rectangles [`PoseChecker::update`]
/// invalidates (each changed cell grown by the checker's reach). Those rectangles are grown
/// by 2 more cells (the longest forward move): D\* Lite finds the predecessors of a changed
/// pose on the new map, and a pose that became invalid has none, so the sources of the moves
/// into it must be listed themselves. A cell cost layer (the obstacle level) adds the poses
/// within 2 cells of each cell whose entry cost changed, for the same reason.
///
/// ```
/// use adfa_footprint::{Footprint, LatticeChanges, PoseChecker};
/// use adfa_grid_maps::{ChangeSet, GridMap};
/// let mut grid = GridMap::new(30, 30).unwrap();
/// let fp = Footprint::new(0.5, 0.3, 0.1).unwrap();
/// let mut checker = PoseChecker::new(&grid, &fp).unwrap();
/// let mut changes = ChangeSet::default();
/// changes.block(15, 15);
/// let applied = changes.apply(&mut grid).unwrap();
/// let mut lc = LatticeChanges::new(1);
/// lc.apply(&grid, &mut checker, &applied).unwrap();
/// let poses = lc.poses_for(&grid);
/// assert!(poses.iter().any(|p| grid.xy(p.cell) == (15, 15)));
/// assert!(!poses.iter().any(|p| grid.xy(p.cell) == (2, 2))); // beyond the body's reach
/// ```
#[derive(Clone, Debug)]
pub struct LatticeChanges {
    step: usize,
    poses: Vec<LatticePose>,
    cells: Vec<Cell>,
    rects: Vec<CellRect>,
}

impl LatticeChanges {
    /// Collects changes for a lattice with `heading_step` between headings (1 for
    /// [`LatticeSpace::new`](crate::LatticeSpace::new), 2 for
    /// [`LatticeSpace::eight_headings`](crate::LatticeSpace::eight_headings)); other values
    /// are clamped to 1..=16.
    pub fn new(heading_step: usize) -> Self {
        LatticeChanges {
            step: heading_step.clamp(1, HEADINGS),
            poses: Vec::new(),
            cells: Vec::new(),
            rects: Vec::new(),
        }
    }

    /// Forgets the poses collected so far.
    pub fn clear(&mut self) {
        self.poses.clear();
        self.cells.clear();
        self.rects.clear();
    }

    /// Brings `checker` up to date after `changes` (as returned by
    /// [`ChangeSet::apply`](adfa_grid_maps::ChangeSet::apply)) were applied to `grid`, and adds
    /// every lattice pose whose validity or incident edges may have changed.
    ///
    /// # Errors
    /// [`FootprintError::SizeMismatch`] when `grid` is not the checker's grid.
    pub fn apply(
        &mut self,
        grid: &GridMap,
        checker: &mut PoseChecker,
        changes: &[CellChange],
    ) -> Result<(), FootprintError> {
        // NOTE: `PoseChecker::update` is the local update (distance field, R-tree, cached
        // states within reach); its returned rectangles are the affected region.
        let rects = checker.update(grid, changes)?;
        self.rects.extend(rects);
        Ok(())
    }

    /// Adds the poses at each of `cells` (e.g. the cells whose obstacle-level entry cost
    /// changed, [`LayerUpdate::changed`](adfa_grid_maps::LayerUpdate::changed)).
    pub fn add_cells(&mut self, cells: &[Cell]) {
        self.cells.extend_from_slice(cells);
    }

    /// Every affected pose, each once, sorted; valid until the next call on `self`.
    pub fn poses_for(&mut self, grid: &GridMap) -> &[LatticePose] {
        self.poses.clear();
        // A pose that became invalid lists no predecessors any more, so the sources of the
        // forward moves into the region (up to 2 cells behind) are listed too.
        let (w, h) = (grid.width(), grid.height());
        for r in &mut self.rects {
            *r = r.grown(MOVE_REACH, w, h);
        }
        CellRect::merge_touching(&mut self.rects);
        for r in &self.rects {
            for cell in r.cells(grid) {
                push_cell(&mut self.poses, cell, self.step);
            }
        }
        for &cell in &self.cells {
            if grid.contains(cell) {
                let r = CellRect::new(
                    grid.xy(cell).0,
                    grid.xy(cell).1,
                    grid.xy(cell).0,
                    grid.xy(cell).1,
                )
                .grown(MOVE_REACH, w, h);
                for c in r.cells(grid) {
                    push_cell(&mut self.poses, c, self.step);
                }
            }
        }
        self.poses.sort_unstable();
        self.poses.dedup();
        &self.poses
    }

    /// The poses of the last [`LatticeChanges::poses_for`] call (empty before any).
    pub fn poses(&self) -> &[LatticePose] {
        &self.poses
    }
}

/// Cells per axis of the longest forward move (the 26.6° primitives, (2, 1)).
const MOVE_REACH: u32 = 2;

fn push_cell(out: &mut Vec<LatticePose>, cell: Cell, step: usize) {
    out.extend((0..HEADINGS).step_by(step).map(|h| LatticePose {
        cell,
        heading: h as u8,
    }));
}

/// The lattice's Euclidean heuristic ([`LatticeSpace::euclidean`]) toward a pose's cell as a
/// replanning [`HeuristicFactory`], for the lattice with or without a cell cost layer
/// ([`OnCell`](crate::OnCell) over the obstacle level; entry costs are non-negative, so it
/// stays admissible). It is symmetric, as D* Lite's backward search needs.
#[derive(Copy, Clone, Debug, Default)]
pub struct EuclideanTo;

impl<'a, C: Cost> HeuristicFactory<LatticeSpace<'a, C>> for EuclideanTo {
    type Heuristic<'s>
        = LatticeEuclidean<C>
    where
        LatticeSpace<'a, C>: 's;
    fn toward<'s>(
        &self,
        space: &'s LatticeSpace<'a, C>,
        target: LatticePose,
    ) -> Self::Heuristic<'s> {
        space.euclidean(target.cell)
    }
}

impl<'a, C: Cost, L: NodeCost<LatticePose, C>> HeuristicFactory<Layered<LatticeSpace<'a, C>, L>>
    for EuclideanTo
{
    type Heuristic<'s>
        = LatticeEuclidean<C>
    where
        Layered<LatticeSpace<'a, C>, L>: 's;
    fn toward<'s>(
        &self,
        space: &'s Layered<LatticeSpace<'a, C>, L>,
        target: LatticePose,
    ) -> Self::Heuristic<'s> {
        space.inner.euclidean(target.cell)
    }
}
