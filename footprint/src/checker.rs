//! [`CollisionChecker`]: the exact oriented-rectangle test of arbitrary poses, with obstacle
//! cells indexed in an rstar R-tree (broad phase) and parry2d's cuboid–cuboid test (narrow
//! phase).

use crate::body::Body;
use crate::stencil::Rect;
use crate::{Footprint, FootprintError};
use adfa_grid_maps::{CellChange, GridMap};
use rstar::{AABB, RTree};

/// The obstacle cells of a grid as points `[x, y]` in an R-tree, kept up to date with
/// [`ObstacleIndex::update`].
#[derive(Clone, Debug)]
pub struct ObstacleIndex {
    tree: RTree<[i32; 2]>,
    width: u32,
    height: u32,
}

impl ObstacleIndex {
    /// Indexes the obstacle cells of `grid` (bulk load).
    ///
    /// Memory: roughly 20 bytes per obstacle cell.
    pub fn new(grid: &GridMap) -> Self {
        let pts: Vec<[i32; 2]> = grid
            .cells()
            .filter(|&c| !grid.is_free(c))
            .map(|c| {
                let (x, y) = grid.xy(c);
                [x as i32, y as i32]
            })
            .collect();
        ObstacleIndex {
            tree: RTree::bulk_load(pts),
            width: grid.width(),
            height: grid.height(),
        }
    }

    /// Indexes the obstacle cells of padded free flags (`width + 2` per row, one border
    /// cell around the map, as [`GridMap::raw`]).
    pub(crate) fn from_free(free: &[bool], width: u32, height: u32) -> Self {
        let stride = width as usize + 2;
        let mut pts = Vec::new();
        for y in 0..height as usize {
            let row = (y + 1) * stride + 1;
            for x in 0..width as usize {
                if !free[row + x] {
                    pts.push([x as i32, y as i32]);
                }
            }
        }
        ObstacleIndex {
            tree: RTree::bulk_load(pts),
            width,
            height,
        }
    }

    /// Number of obstacle cells.
    pub fn len(&self) -> usize {
        self.tree.size()
    }

    /// Whether there are no obstacle cells.
    pub fn is_empty(&self) -> bool {
        self.tree.size() == 0
    }

    /// Applies cell changes (as returned by `ChangeSet::apply`).
    pub fn update(&mut self, changes: &[CellChange]) {
        for c in changes {
            let p = [c.x as i32, c.y as i32];
            if c.free {
                self.tree.remove(&p);
            } else if self.tree.locate_at_point(p).is_none() {
                self.tree.insert(p);
            }
        }
    }

    /// Calls `f` for every obstacle cell with `x0 ≤ x ≤ x1`, `y0 ≤ y ≤ y1` until it returns
    /// `true`; returns whether it did.
    pub fn any_in(
        &self,
        x0: i32,
        y0: i32,
        x1: i32,
        y1: i32,
        mut f: impl FnMut(i32, i32) -> bool,
    ) -> bool {
        let env = AABB::from_corners([x0, y0], [x1, y1]);
        self.tree.locate_in_envelope(env).any(|p| f(p[0], p[1]))
    }
}

/// The exact collision test of a footprint at any pose `(x, y, θ)` (cells, cell centres at
/// integers; θ from +x towards +y): the body (shrunk by
/// [`CONTACT_TOLERANCE`](crate::CONTACT_TOLERANCE)) collides when it leaves the map or
/// intersects an obstacle cell's square.
///
/// ```
/// use adfa_footprint::{CollisionChecker, Footprint};
/// use adfa_grid_maps::GridMap;
/// let mut grid = GridMap::new(20, 20).unwrap();
/// grid.set_free(10, 13, false).unwrap();
/// let fp = Footprint::new(8.0, 4.0, 1.0).unwrap(); // 8 × 4 cells
/// let checker = CollisionChecker::new(&grid, &fp).unwrap();
/// assert!(!checker.collides(10.0, 10.0, 0.0)); // lying along x: the obstacle is 3 below
/// assert!(checker.collides(10.0, 10.0, std::f64::consts::FRAC_PI_2)); // standing along y
/// assert!(checker.collides(1.0, 10.0, 0.0)); // leaves the map
/// ```
#[derive(Clone, Debug)]
pub struct CollisionChecker {
    body: Body,
    index: ObstacleIndex,
}

impl CollisionChecker {
    /// Indexes `grid`'s obstacles for `footprint`.
    ///
    /// # Errors
    /// [`FootprintError::LargerThanMap`] when the body cannot fit the map.
    pub fn new(grid: &GridMap, footprint: &Footprint) -> Result<Self, FootprintError> {
        footprint.check_fits(grid)?;
        Ok(CollisionChecker {
            body: Body::new(footprint),
            index: ObstacleIndex::new(grid),
        })
    }

    /// [`CollisionChecker::new`] from padded free flags (the footprint already checked).
    pub(crate) fn from_free(body: &Body, free: &[bool], width: u32, height: u32) -> Self {
        CollisionChecker {
            body: *body,
            index: ObstacleIndex::from_free(free, width, height),
        }
    }

    /// The obstacle index.
    pub fn index(&self) -> &ObstacleIndex {
        &self.index
    }

    /// Applies cell changes to the index.
    pub fn update(&mut self, changes: &[CellChange]) {
        self.index.update(changes);
    }

    /// Whether the body at `(x, y, θ)` collides.
    pub fn collides(&self, x: f64, y: f64, theta: f64) -> bool {
        self.rect_collides(&self.body.tested(x, y, theta))
    }

    pub(crate) fn rect_collides(&self, r: &Rect) -> bool {
        let (w, h) = (f64::from(self.index.width), f64::from(self.index.height));
        let cs = r.corners();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for (x, y) in cs {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !(x0 >= -0.5 && x1 <= w - 0.5 && y0 >= -0.5 && y1 <= h - 0.5) {
            return true; // leaves the map (or NaN)
        }
        let (ix0, ix1) = ((x0 - 0.5).ceil() as i32, (x1 + 0.5).floor() as i32);
        let (iy0, iy1) = ((y0 - 0.5).ceil() as i32, (y1 + 0.5).floor() as i32);
        self.index.any_in(ix0, iy0, ix1, iy1, |px, py| {
            r.hits_square(0.0, 0.0, f64::from(px), f64::from(py))
        })
    }
}
