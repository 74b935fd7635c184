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

/// Largest heuristic weight accepted: far beyond any useful one, small enough that
/// `ε·h` stays finite on every representable map.
pub const MAX_EPS: f64 = 1e9;

/// Parses a heuristic weight: a number from 1 to [`MAX_EPS`].
pub fn parse_eps(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if !(1.0..=MAX_EPS).contains(&v) {
        return Err(format!(
            "epsilon must be a number from 1 to {MAX_EPS:e}, got '{s}'"
        ));
    }
    Ok(v)
}

/// Resolves a coordinate to a free cell of `grid`, naming `what` (start/goal) in errors.
pub fn free_cell(grid: &GridMap, (x, y): (i64, i64), what: &str) -> Result<Cell, CliError> {
    grid.free_cell(x, y)
        .map_err(|e| CliError::new(format!("{what} {e}")))
}

/// Parses a duration: a positive number with `s`, `ms` or `us` (`20ms`, `1.5s`), at most a
/// year. A deadline of 0 is refused: it can only end the search before it starts.
pub fn parse_duration(s: &str) -> Result<std::time::Duration, String> {
    let t = s.trim();
    let (num, scale) = if let Some(n) = t.strip_suffix("ms") {
        (n, 1e-3)
    } else if let Some(n) = t.strip_suffix("us") {
        (n, 1e-6)
    } else if let Some(n) = t.strip_suffix('s') {
        (n, 1.0)
    } else if t == "0" {
        ("0", 1.0)
    } else {
        return Err(format!("'{s}' is not a duration (use e.g. 20ms, 1.5s)"));
    };
    let v: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a duration"))?;
    let secs = v * scale;
    if !secs.is_finite() || !(0.0..=86_400.0 * 365.0).contains(&secs) {
        return Err(format!("duration '{s}' must be between 0 and one year"));
    }
    if secs < 0.999e-6 {
        return Err(format!(
            "duration '{s}' leaves no time to search: give at least 1us"
        ));
    }
    Ok(std::time::Duration::from_secs_f64(secs))
}

/// Parses an ε schedule: decreasing numbers from [`MAX_EPS`] down to 1, ending at 1
/// (`2.5,1.5,1`).
pub fn parse_schedule(s: &str) -> Result<adfa_search_core::EpsList, String> {
    let list = s
        .parse::<adfa_search_core::EpsList>()
        .map_err(|e| e.to_string())?;
    if list.steps().iter().any(|&e| e > MAX_EPS) {
        return Err(format!(
            "epsilon schedule '{s}' has a step above {MAX_EPS:e}"
        ));
    }
    Ok(list)
}
