//! A warm engine answers queries without touching the allocator (counting global allocator).

use adfa_grid_maps::{Connectivity, GridMap, GridSpace, MoveCosts, Octile};
use adfa_search_core::{Engine, Heuristic, SearchParams, Target, ZeroHeuristic};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the allocations of the current thread only (the test harness allocates on others).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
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

#[test]
fn warm_queries_allocate_nothing() {
    let mut grid = GridMap::new(120, 90).unwrap();
    for y in 5..85 {
        grid.set_free(60, y, false).unwrap();
    }
    let space = GridSpace::eight(&grid);
    let queries = [
        ((1, 1), (118, 88)),
        ((118, 1), (2, 80)),
        ((10, 45), (110, 45)),
    ];
    let mut engine = Engine::new();
    let mut path = Vec::new();
    let run = |engine: &mut Engine<_, f64>, path: &mut Vec<_>| {
        for &((sx, sy), (gx, gy)) in &queries {
            let (s, g) = (grid.cell(sx, sy).unwrap(), grid.cell(gx, gy).unwrap());
            let o = engine
                .search_into(
                    &space,
                    s,
                    &Target(g),
                    &Octile::new(&space, g),
                    &SearchParams::astar(),
                    path,
                    &mut (),
                )
                .unwrap();
            assert!(o.status.is_found());
            let o = engine
                .search_into(
                    &space,
                    s,
                    &Target(g),
                    &ZeroHeuristic,
                    &SearchParams::astar(),
                    path,
                    &mut (),
                )
                .unwrap();
            assert!(o.status.is_found());
        }
    };
    // The paper's integer costs run on the integer bucket queue, f64 on the float one.
    let paper = GridSpace::new(&grid, Connectivity::Eight, MoveCosts::paper());
    let mut paper_engine = Engine::new();
    let run_paper = |engine: &mut Engine<_, u32>, path: &mut Vec<_>| {
        for &((sx, sy), (gx, gy)) in &queries {
            let (s, g) = (grid.cell(sx, sy).unwrap(), grid.cell(gx, gy).unwrap());
            for zero_h in [false, true] {
                let h = Octile::new(&paper, g);
                let h = |c| if zero_h { 0 } else { h.estimate(c) };
                let o = engine
                    .search_into(
                        &paper,
                        s,
                        &Target(g),
                        &h,
                        &SearchParams::astar(),
                        path,
                        &mut (),
                    )
                    .unwrap();
                assert!(o.status.is_found());
            }
        }
    };
    run(&mut engine, &mut path); // warm-up: buffers grow to the largest query
    run_paper(&mut paper_engine, &mut path);
    let before = allocations();
    run(&mut engine, &mut path);
    run_paper(&mut paper_engine, &mut path);
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "warm queries allocated {} times",
        after - before
    );
}

#[test]
fn slot_is_sixteen_bytes_for_f64() {
    assert_eq!(Engine::<adfa_grid_maps::Cell, f64>::bytes_per_node(), 16);
    assert_eq!(Engine::<adfa_grid_maps::Cell, u32>::bytes_per_node(), 12);
}
