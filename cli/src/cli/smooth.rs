//! Footprint paths after the search: the whole-body motion check of paths whose model does
//! not check the body (`--body dilated`).

use super::CliError;
use adfa_footprint::{Footprint, PathSmoother, PoseChecker, SmoothError};
use adfa_grid_maps::{Cell, GridMap};

/// Where the body collides when it drives `path` (each straight run with the body along it,
/// turning in place the shorter way where the direction changes), as one sentence; `None`
/// when the whole motion is free.
pub(super) fn motion_fault(
    grid: &GridMap,
    fp: &Footprint,
    path: &[Cell],
) -> Result<Option<String>, CliError> {
    let checker = PoseChecker::new(grid, fp).map_err(|e| CliError::new(e.to_string()))?;
    Ok(match PathSmoother::new(grid, &checker).check(path) {
        Ok(()) => None,
        Err(SmoothError::RawPathCollides { what, at, .. }) => Some(format!(
            "the dilated model's path is not collision-free for the {} x {} m body: it collides {} at cell ({},{}); --body exact and --lattice check the whole body",
            fp.length(),
            fp.width(),
            if what == "turn" {
                "turning in place"
            } else {
                "on the straight run ending"
            },
            at.0,
            at.1
        )),
        Err(e) => return Err(CliError::new(e.to_string())),
    })
}
