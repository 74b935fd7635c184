//! Parsers for argument values shared by the commands.

use super::CliError;
use adfa_grid_maps::{Cell, GridMap};

/// Parses `X,Y` into two non-negative integers.
pub fn parse_xy(s: &str) -> Result<(i64, i64), String> {
    let (x, y) = s
        .split_once(',')
        .ok_or_else(|| format!("'{s}' is not of the form X,Y"))?;
    let parse = |t: &str| {
        t.trim()
            .parse::<i64>()
            .map_err(|_| format!("'{t}' in '{s}' is not a whole number"))
    };
    let (x, y) = (parse(x)?, parse(y)?);
    if x < 0 || y < 0 {
        return Err(format!("coordinates must not be negative: '{s}'"));
    }
    Ok((x, y))
}

/// Parses a heuristic weight: a finite number ≥ 1.
pub fn parse_eps(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if !v.is_finite() || v < 1.0 {
        return Err(format!("epsilon must be a finite number >= 1, got '{s}'"));
    }
    Ok(v)
}

/// Resolves a coordinate to a free cell of `grid`, naming `what` (start/goal) in errors.
pub fn free_cell(grid: &GridMap, (x, y): (i64, i64), what: &str) -> Result<Cell, CliError> {
    grid.free_cell(x, y)
        .map_err(|e| CliError::new(format!("{what} {e}")))
}
