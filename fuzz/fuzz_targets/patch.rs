//! GPPC `.patch` parser, then pastes of every patch onto a small map.
#![no_main]

use adfa_grid_maps::movingai::parse_patches_with;
use adfa_grid_maps::{GridMap, Limits};
use libfuzzer_sys::fuzz_target;

const LIMITS: Limits = Limits::new(1 << 14);

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(set) = parse_patches_with(text, &LIMITS) else {
        return;
    };
    let mut grid = GridMap::new(12, 9).expect("grid");
    for (id, p) in set.patches.iter().enumerate() {
        assert_eq!(p.free.len(), p.width as usize * p.height as usize);
        for (x, y) in [(0, 0), (3, 2), (11, 8), (u32::MAX, 0)] {
            let fits = set.check(id, x, y, grid.width(), grid.height()).is_ok();
            let before = grid.clone();
            match set.paste(id, x, y, &mut grid) {
                Ok(changed) => {
                    assert!(fits);
                    assert!(changed.len() <= p.free.len());
                    for py in 0..p.height {
                        for px in 0..p.width {
                            assert_eq!(grid.is_free_xy(x + px, y + py), p.is_free(px, py));
                        }
                    }
                }
                Err(_) => {
                    assert!(!fits);
                    assert_eq!(grid, before, "a failed paste leaves the map alone");
                }
            }
        }
        let _ = p.changes_at(u32::MAX - 1, 5);
    }
    let _ = set
        .paste(set.patches.len(), 0, 0, &mut grid)
        .expect_err("unknown patch id");
});
