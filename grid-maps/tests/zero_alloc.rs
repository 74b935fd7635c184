//! A warm engine answers queries without touching the allocator (counting global allocator).

use adfa_grid_maps::{Cell, Connectivity, GridMap, GridSpace, MoveCosts, Octile};
use adfa_search_core::{Cost, Engine, Heuristic, SearchParams, SearchQuery, Target};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell as Counter;

/// Counts the allocations of the current thread only (the test harness allocates on others).
struct Counting;

thread_local! {
    static ALLOCATIONS: Counter<usize> = const { Counter::new(0) };
}

fn count() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// A 120 × 90 grid with a wall down the middle (open at both ends).
fn walled_grid() -> GridMap {
    let mut grid = GridMap::new(120, 90).unwrap();
    for y in 5..85 {
        grid.set_free(60, y, false).unwrap();
    }
    grid
}

/// Allocations made by a second run of `run` (the first warms the buffers up).
fn warm_allocations(mut run: impl FnMut()) -> usize {
    run();
    let before = allocations();
    run();
    allocations() - before
}

/// Three queries across a wall, each with the octile heuristic and with none (Dijkstra).
fn run_queries<C: Cost>(
    space: &GridSpace<'_, C>,
    engine: &mut Engine<Cell, C>,
    path: &mut Vec<Cell>,
) {
    let grid = space.grid();
    for ((sx, sy), (gx, gy)) in [
        ((1, 1), (118, 88)),
        ((118, 1), (2, 80)),
        ((10, 45), (110, 45)),
    ] {
        let (s, g) = (grid.cell(sx, sy).unwrap(), grid.cell(gx, gy).unwrap());
        let octile = Octile::new(space, g);
        for zero_h in [false, true] {
            let h = |c| {
                if zero_h {
                    C::zero()
                } else {
                    octile.estimate(c)
                }
            };
            let params = SearchParams::astar();
            let o = engine
                .search_into(space, s, &Target(g), &h, &params, path, &mut ())
                .unwrap();
            assert!(o.status.is_found());
        }
    }
}

#[test]
fn warm_queries_allocate_nothing() {
    let grid = walled_grid();
    // f64 costs run on the float bucket queue, the paper's integer costs on the integer one
    // (Dijkstra with f64 falls back to the heap at its first push).
    let unit = GridSpace::eight(&grid);
    let paper = GridSpace::new(&grid, Connectivity::Eight, MoveCosts::paper());
    let (mut unit_engine, mut paper_engine) = (Engine::new(), Engine::new());
    let mut path = Vec::new();
    let n = warm_allocations(|| {
        run_queries(&unit, &mut unit_engine, &mut path);
        run_queries(&paper, &mut paper_engine, &mut path);
    });
    assert_eq!(n, 0, "warm queries allocated {n} times");
}

#[test]
fn slot_is_sixteen_bytes_for_f64() {
    assert_eq!(Engine::<adfa_grid_maps::Cell, f64>::bytes_per_node(), 16);
    assert_eq!(Engine::<adfa_grid_maps::Cell, u32>::bytes_per_node(), 12);
}

#[test]
fn warm_ara_star_allocates_nothing() {
    use adfa_search_core::{AnytimeConfig, AnytimeSearch, AraStar, PaperSchedule};
    let grid = walled_grid();
    let space = GridSpace::eight(&grid);
    let (s, g) = (grid.cell(1, 1).unwrap(), grid.cell(118, 88).unwrap());
    let h = Octile::new(&space, g);
    let mut ara = AraStar::new(AnytimeConfig::new(PaperSchedule));
    let mut path = Vec::new();
    let n = warm_allocations(|| {
        let o = ara
            .search_anytime(
                &space,
                SearchQuery::new(s, &Target(g), &h),
                &mut path,
                |_, _| {},
            )
            .unwrap();
        assert!(o.cost.is_some());
    });
    assert_eq!(n, 0, "a warm ARA* query allocated {n} times");
}
