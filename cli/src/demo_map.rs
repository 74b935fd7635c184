//! The embedded demo map: a building floor of the adfa team's drawing, generated
//! deterministically (no data files): 16 m × 10 m at 0.05 m cells (320 × 200 cells), with
//! outer walls, a corridor, rooms with doors, pillars and scattered rubble.

use adfa_grid_maps::GridMap;
use adfa_search_core::rng::SplitMix64;

/// Cell size of the demo map in metres.
pub const RESOLUTION: f64 = 0.05;
/// Width of the demo map in cells.
pub const WIDTH: u32 = 320;
/// Height of the demo map in cells.
pub const HEIGHT: u32 = 200;
/// Start cell (x, y) of the demo query: the top-left room.
pub const START: (i64, i64) = (20, 22);
/// Goal cell (x, y) of the demo query: the bottom-right room.
pub const GOAL: (i64, i64) = (300, 178);
/// Body of the demo robot: length × width in metres (a mid-size quadruped).
pub const BODY: (f64, f64) = (0.7, 0.3);

/// A draw in `0..n` for the map's rubble (the workspace's SplitMix64, by modulo as the map
/// was first drawn: the map stays the same).
fn below(rng: &mut SplitMix64, n: u32) -> u32 {
    rng.next_mod(u64::from(n)) as u32
}

fn block(grid: &mut GridMap, x0: u32, y0: u32, x1: u32, y1: u32) {
    for y in y0..y1.min(HEIGHT) {
        for x in x0..x1.min(WIDTH) {
            grid.set_free(x, y, false).expect("inside the map");
        }
    }
}

fn clear(grid: &mut GridMap, x0: u32, y0: u32, x1: u32, y1: u32) {
    for y in y0..y1.min(HEIGHT) {
        for x in x0..x1.min(WIDTH) {
            grid.set_free(x, y, true).expect("inside the map");
        }
    }
}

/// The demo map.
///
/// ```
/// let g = adfa_cli::demo_map::grid();
/// assert_eq!((g.width(), g.height()), (320, 200));
/// ```
pub fn grid() -> GridMap {
    let mut g = GridMap::new(WIDTH, HEIGHT).expect("a valid size");
    let wall = 4; // 0.2 m walls
    // Outer walls.
    block(&mut g, 0, 0, WIDTH, wall);
    block(&mut g, 0, HEIGHT - wall, WIDTH, HEIGHT);
    block(&mut g, 0, 0, wall, HEIGHT);
    block(&mut g, WIDTH - wall, 0, WIDTH, HEIGHT);
    // A corridor from west to east between y = 84 and y = 116 (1.6 m wide).
    block(&mut g, 0, 80, WIDTH, 84);
    block(&mut g, 0, 116, WIDTH, 120);
    // Rooms north and south of the corridor, 80 cells (4 m) wide.
    for i in 1..4 {
        let x = i * 80;
        block(&mut g, x, 0, x + wall, 80);
        block(&mut g, x, 120, x + wall, HEIGHT);
    }
    // Doors into the corridor: 0.9 m (18 cells) in every room, at varying offsets.
    for (i, off) in [(0u32, 30u32), (1, 50), (2, 14), (3, 40)] {
        let x = i * 80 + off;
        clear(&mut g, x, 80, x + 18, 84);
        let x = i * 80 + (70 - off).max(10);
        clear(&mut g, x, 116, x + 18, 120);
    }
    // Doors between neighbouring northern rooms (some) and a narrow 0.5 m gap (passable by a
    // point, not by the 0.7 m × 0.3 m body turned sideways... only lengthwise).
    clear(&mut g, 80, 30, 84, 48);
    clear(&mut g, 240, 20, 244, 30);
    // Pillars along the corridor.
    for x in (40..WIDTH - 20).step_by(60) {
        block(&mut g, x, 96, x + 6, 104);
    }
    // Furniture: tables in some rooms.
    block(&mut g, 120, 20, 150, 40);
    block(&mut g, 180, 140, 200, 175);
    block(&mut g, 20, 140, 60, 150);
    // Rubble: small random blocks, away from the start and goal.
    let mut rng = SplitMix64::new(0x00AD_FA5E_ED00_2024);
    for _ in 0..120 {
        let (x, y) = (below(&mut rng, WIDTH), below(&mut rng, HEIGHT));
        let (w, h) = (1 + below(&mut rng, 4), 1 + below(&mut rng, 4));
        let near =
            |(px, py): (i64, i64)| (i64::from(x) - px).abs() < 20 && (i64::from(y) - py).abs() < 20;
        if near(START) || near(GOAL) || (84..116).contains(&y) {
            continue;
        }
        block(&mut g, x, y, x + w, y + h);
    }
    g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_map_is_deterministic_and_has_free_endpoints() {
        let g = grid();
        assert_eq!(g, grid());
        assert!(g.is_free_offset((0, 0), START.0, START.1));
        assert!(g.is_free_offset((0, 0), GOAL.0, GOAL.1));
        let space = adfa_grid_maps::GridSpace::eight(&g);
        let (s, t) = (
            g.offset((0, 0), START.0, START.1).unwrap(),
            g.offset((0, 0), GOAL.0, GOAL.1).unwrap(),
        );
        let r = adfa_search_core::dijkstra(&space, s, t).unwrap();
        assert!(r.solution().is_some(), "the demo goal is reachable");
    }
}
