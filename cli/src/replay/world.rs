//! The replay world: the map and the obstacle blobs that come and go.

use super::rng::SplitMix64;
use adfa_grid_maps::{Cell, ChangeSet, GridMap};

/// An obstacle blob: the cells it blocked when it appeared.
#[derive(Clone, Debug)]
struct Blob {
    cells: Vec<Cell>,
    born: u32,
}

/// How blobs are drawn each tick.
#[derive(Copy, Clone, Debug)]
pub(crate) struct BlobParams {
    pub per_tick: u32,
    pub max_radius: u32,
    pub sensor: u32,
    pub vanish: f64,
}

/// The map as the robot meets it: the base map plus the blobs alive now.
pub(crate) struct World {
    pub grid: GridMap,
    base: GridMap,
    /// Number of live blobs covering each cell (padded index).
    cover: Vec<u16>,
    blobs: Vec<Blob>,
    seen: Vec<u32>,
    stamp: u32,
}

impl World {
    pub fn new(map: &GridMap) -> Self {
        World {
            grid: map.clone(),
            base: map.clone(),
            cover: vec![0; map.padded_len()],
            blobs: Vec::new(),
            seen: vec![0; map.padded_len()],
            stamp: 0,
        }
    }

    /// One tick of map changes: some older blobs vanish, new ones appear within `sensor`
    /// nodes ahead on `remaining` (the robot's path from its cell) or next to it. Never blocks
    /// `robot` or `goal`. Returns the cells whose passability changed, each once.
    pub fn tick(
        &mut self,
        rng: &mut SplitMix64,
        tick: u32,
        robot: Cell,
        goal: Cell,
        remaining: &[Cell],
        p: &BlobParams,
    ) -> Vec<Cell> {
        let mut changes = ChangeSet::default();
        // Vanish: one draw per older blob, in order.
        let mut keep = Vec::with_capacity(self.blobs.len());
        for blob in core::mem::take(&mut self.blobs) {
            if blob.born < tick && rng.chance(p.vanish) {
                for &c in &blob.cells {
                    let n = &mut self.cover[c.index()];
                    *n -= 1;
                    if *n == 0 {
                        let (x, y) = self.grid.xy(c);
                        changes.free(x, y);
                    }
                }
            } else {
                keep.push(blob);
            }
        }
        self.blobs = keep;
        // Appear: a fixed number of draws per blob, so runs stay in step across algorithms.
        for _ in 0..p.per_tick {
            let pick = rng.next_u64();
            let (r, disc, hx, hy) = {
                let r = if p.max_radius == 0 {
                    0
                } else {
                    1 + rng.below(u64::from(p.max_radius)) as i64
                };
                let disc = rng.chance(0.5);
                (r, disc, rng.range_i64(0, r), rng.range_i64(0, r))
            };
            let (ox, oy) = (rng.range_i64(-r, r), rng.range_i64(-r, r));
            if remaining.len() < 2 {
                // No path ahead: an empty blob keeps the blob list (and so the vanish draws of
                // later ticks) in step with the other algorithms.
                self.blobs.push(Blob {
                    cells: Vec::new(),
                    born: tick,
                });
                continue;
            }
            let ahead = (remaining.len() - 1).min(p.sensor.max(1) as usize) as u64;
            let j = 1 + ((u128::from(pick) * u128::from(ahead)) >> 64) as usize;
            let (cx, cy) = self.grid.xy(remaining[j]);
            let (cx, cy) = (i64::from(cx) + ox, i64::from(cy) + oy);
            let mut cells = Vec::new();
            let (ex, ey) = if disc { (r, r) } else { (hx, hy) };
            for dy in -ey..=ey {
                for dx in -ex..=ex {
                    if disc && dx * dx + dy * dy > r * r + r {
                        continue;
                    }
                    let Some(c) = self.base.offset((0, 0), cx + dx, cy + dy) else {
                        continue;
                    };
                    if c == robot || c == goal || !self.base.is_free(c) {
                        continue;
                    }
                    let n = &mut self.cover[c.index()];
                    if *n == u16::MAX {
                        continue;
                    }
                    if *n == 0 {
                        let (x, y) = self.grid.xy(c);
                        changes.block(x, y);
                    }
                    *n += 1;
                    cells.push(c);
                }
            }
            self.blobs.push(Blob { cells, born: tick });
        }
        self.apply(&changes)
    }

    /// Takes back the blobs that appeared on `tick` (they stay in the list, empty, so later
    /// draws stay in step) and returns the cells whose passability changed.
    pub fn undo_appeared(&mut self, tick: u32) -> Vec<Cell> {
        let mut changes = ChangeSet::default();
        for blob in self.blobs.iter_mut().filter(|b| b.born == tick) {
            for c in blob.cells.drain(..) {
                let n = &mut self.cover[c.index()];
                *n -= 1;
                if *n == 0 {
                    let (x, y) = self.grid.xy(c);
                    changes.free(x, y);
                }
            }
        }
        self.apply(&changes)
    }

    /// Applies `changes` to the grid and returns the cells whose passability changed, each
    /// once.
    fn apply(&mut self, changes: &ChangeSet) -> Vec<Cell> {
        // Blob cells come from the map, so applying cannot fail.
        let applied = changes.apply(&mut self.grid).unwrap_or_default();
        let cells: Vec<Cell> = applied
            .iter()
            .filter_map(|c| self.grid.cell(c.x, c.y))
            .collect();
        self.dedup(cells)
    }

    /// The cells' current states as a change set (to hand the same changes to a planner
    /// keeping its own copy of the map).
    pub fn changes_of(&self, cells: &[Cell]) -> ChangeSet {
        let mut set = ChangeSet::default();
        for &c in cells {
            let (x, y) = self.grid.xy(c);
            if self.grid.is_free(c) {
                set.free(x, y);
            } else {
                set.block(x, y);
            }
        }
        set
    }

    /// Removes repeated cells, keeping the first occurrence.
    pub fn dedup(&mut self, cells: Vec<Cell>) -> Vec<Cell> {
        if self.stamp == u32::MAX {
            self.seen.fill(0);
            self.stamp = 0;
        }
        self.stamp += 1;
        let mut out = Vec::new();
        for c in cells {
            if self.seen[c.index()] != self.stamp {
                self.seen[c.index()] = self.stamp;
                out.push(c);
            }
        }
        out
    }
}
