//! A research variant written outside the library, plugged in through the traits:
//!
//! 1. a user-defined cost layer (`NodeCost`): a wall-proximity penalty computed by a BFS the
//!    user writes, stacked onto a grid with `Layered`;
//! 2. a user-defined search strategy (`PathSearch`): weighted A* first, then — if the budget
//!    allows — plain A*, keeping the better path ("two-shot anytime");
//! 3. a user-defined turning rule (which path nodes may be relay points): direction changes
//!    with enough clearance, plugged into the library's splicing replanner.
//!
//! Run: `cargo run --example custom_strategy`

use adfa::core::replan::{Replanner, Splicing, TurningRule};
use adfa::core::{
    BestFirst, DenseSpace, Goal, Heuristic, Layered, NodeCost, PathSearch, SearchError,
    SearchOutcome, SearchParams, SearchQuery, Target, astar, path_cost,
};
use adfa::grid::{Cell, GridMap, GridSpace, Octile};
use std::collections::VecDeque;

/// Penalty for entering a cell close to a wall: `weight × (radius − d)` for a cell at BFS
/// distance `d < radius` from the nearest blocked cell.
struct WallPenalty {
    distance: Vec<u32>,
    radius: u32,
    weight: f64,
}

impl WallPenalty {
    fn new(grid: &GridMap, radius: u32, weight: f64) -> Self {
        let mut distance = vec![u32::MAX; grid.padded_len()];
        let mut queue = VecDeque::new();
        for c in grid.cells() {
            if !grid.is_free(c) {
                distance[c.index()] = 0;
                queue.push_back(c);
            }
        }
        while let Some(c) = queue.pop_front() {
            let (x, y) = grid.xy(c);
            for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                if let Some(n) = grid.offset((x, y), dx, dy) {
                    if distance[n.index()] == u32::MAX {
                        distance[n.index()] = distance[c.index()] + 1;
                        queue.push_back(n);
                    }
                }
            }
        }
        WallPenalty {
            distance,
            radius,
            weight,
        }
    }

    fn clearance(&self, c: Cell) -> u32 {
        self.distance[c.index()]
    }
}

impl NodeCost<Cell, f64> for WallPenalty {
    fn entry_cost(&self, c: Cell) -> Option<f64> {
        let d = self.distance[c.index()];
        Some(self.weight * f64::from(self.radius.saturating_sub(d)))
    }
}

/// The grid with the user's layer, as the replanner sees it.
type Walled<'g> = Layered<GridSpace<'g, f64>, WallPenalty>;

/// Turning points (direction changes) with at least `min_clearance` cells to the nearest
/// wall: a user-defined choice of relay candidates.
struct OpenTurns {
    min_clearance: u32,
}

impl TurningRule<Walled<'_>> for OpenTurns {
    fn mark(&self, space: &Walled<'_>, path: &[Cell], _: &[f64], _: &[f64], out: &mut Vec<bool>) {
        let grid = space.inner.grid();
        let step = |a: Cell, b: Cell| {
            let ((ax, ay), (bx, by)) = (grid.xy(a), grid.xy(b));
            (i64::from(bx) - i64::from(ax), i64::from(by) - i64::from(ay))
        };
        out.clear();
        out.resize(path.len(), false);
        for i in 1..path.len().saturating_sub(1) {
            out[i] = step(path[i - 1], path[i]) != step(path[i], path[i + 1])
                && space.layer.clearance(path[i]) >= self.min_clearance;
        }
    }
}

/// Weighted A* for a quick first path, then A* with whatever budget is left; the better wins.
struct TwoShot<N, C: adfa::core::Cost> {
    fast: BestFirst<N, C>,
    exact: BestFirst<N, C>,
}

impl<S: DenseSpace> PathSearch<S> for TwoShot<S::Node, S::Cost> {
    fn search_path<G, H>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        let first = self.fast.search_path(space, query, path)?;
        if query.budget.interrupted().is_some() || !first.status.is_found() {
            return Ok(first);
        }
        let mut better = Vec::new();
        let second = self.exact.search_path(space, query, &mut better)?;

        match (second.status.is_found(), second.cost, first.cost) {
            (true, Some(c2), Some(c1)) if c2 <= c1 => {
                *path = better;
                let mut o = second;
                o.stats.accumulate(&first.stats);
                Ok(o)
            }
            _ => Ok(first),
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // A 60 × 40 room with two walls and a doorway.
    let mut grid = GridMap::new(60, 40)?;
    for y in 0..30 {
        grid.set_free(20, y, false)?;
    }
    for y in 10..40 {
        grid.set_free(40, y, false)?;
    }
    let space = GridSpace::eight(&grid);
    let (start, goal) = (grid.free_cell(2, 2)?, grid.free_cell(57, 37)?);
    let h = Octile::new(&space, goal);

    // Plain A* hugs the wall ends.
    let plain_run = astar(&space, start, goal, h)?;
    let plain = plain_run.solution().ok_or("no path")?;

    // The user's layer, stacked on the library's grid space.
    let layered = Layered::new(space, WallPenalty::new(&grid, 4, 0.5));
    let penalty = &layered.layer;
    let mut strategy = TwoShot {
        fast: BestFirst::weighted(2.0),
        exact: BestFirst::astar(),
    };
    let mut path = Vec::new();
    let o = strategy.search_path(
        &layered,
        SearchQuery::new(start, &Target(goal), &h),
        &mut path,
    )?;
    let min_clearance = |p: &[Cell]| p.iter().map(|&c| penalty.clearance(c)).min().unwrap_or(0);
    println!(
        "plain A*:   length {:.2}, min clearance {} cells, {} expansions",
        plain.cost,
        min_clearance(&plain.nodes),
        plain_run.stats.expanded
    );
    let length = path_cost(&space, &path).ok_or("invalid path")?;
    println!(
        "two-shot:   length {:.2} (layered cost {:.2}), min clearance {} cells, {} expansions",
        length,
        o.cost.unwrap_or(f64::NAN),
        min_clearance(&path),
        o.stats.expanded
    );
    assert!(min_clearance(&path) >= min_clearance(&plain.nodes));
    assert!(length + 1e-9 >= plain.cost);

    // The same layer under a plain engine call, for comparison with ε = 1 only.
    let check = adfa::core::Engine::new().search(
        &layered,
        start,
        &Target(goal),
        &h,
        &SearchParams::astar(),
    )?;
    let best = check.solution().ok_or("no path")?.cost;
    assert!(o.cost.unwrap_or(f64::INFINITY) <= best + 1e-9);

    // A user turning rule: relay candidates are the path's direction changes with at least
    // `min_clearance` cells of clearance, read from the layer of the space the replanner is
    // given. Plugged into the library's splicing replanner (DA*, MinF relay).
    let mut da = Splicing::da(|s: &Walled<'_>, goal: Cell| Octile::new(&s.inner, goal))
        .with_turning_rule(OpenTurns { min_clearance: 3 });
    let first = da.plan(&layered, start, goal)?;
    let old: Vec<Cell> = da.path().to_vec();
    // A crate lands in the middle of the path; the map and the layer are rebuilt.
    let mut changed_grid = grid.clone();
    let (cx, cy) = grid.xy(old[old.len() / 2]);
    let mut changed = Vec::new();
    for dy in -1..=1 {
        for dx in -1..=1 {
            if let Some(c) = grid.offset((cx, cy), dx, dy) {
                changed_grid.set(c, false);
                changed.push(c);
            }
        }
    }
    let changed_space = GridSpace::eight(&changed_grid);
    let changed_layered = Layered::new(changed_space, WallPenalty::new(&changed_grid, 4, 0.5));
    let again = da.update(&changed_layered, start, &changed)?;
    let relay = again.relay.ok_or("no relay: the path was kept")?;
    let spliced = da.path();
    assert!(path_cost(&changed_layered, spliced).is_some());
    assert!(spliced.iter().all(|&c| changed_grid.is_free(c)));
    println!(
        "splicing:   {:?} at relay {:?} (clearance {}), cost {:.2} -> {:.2}, {} expansions",
        again.action,
        grid.xy(relay),
        changed_layered.layer.clearance(relay),
        first.cost.unwrap_or(f64::NAN),
        again.cost.unwrap_or(f64::NAN),
        again.stats.expanded
    );
    Ok(())
}

#[test]
fn example_runs() {
    main().expect("the example runs");
}
