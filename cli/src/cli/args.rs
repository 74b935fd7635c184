//! Parsers for argument values shared by the commands.

use super::CliError;
use adfa::planner::Algorithm;
use adfa_grid_maps::{Cell, GridMap};

/// Parses an algorithm of the registry that `command` runs (`allowed`); any other registry
/// name is refused with what to use instead.
pub fn parse_algo_among(
    s: &str,
    allowed: &[Algorithm],
    command: &str,
    instead: &str,
) -> Result<Algorithm, String> {
    let a: Algorithm = s.trim().parse().map_err(|e| format!("{e}"))?;
    if allowed.contains(&a) {
        Ok(a)
    } else {
        let names: Vec<&str> = allowed.iter().map(|a| a.as_str()).collect();
        Err(format!(
            "{a} does not run in `adfa {command}` (choose from {}){instead}",
            names.join(", ")
        ))
    }
}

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
/// The command line reads signed coordinates, so that a negative one is reported as outside
/// the map (in the grid's words) rather than as a parse error.
pub fn free_cell(grid: &GridMap, (x, y): (i64, i64), what: &str) -> Result<Cell, CliError> {
    let (Ok(ux), Ok(uy)) = (u32::try_from(x), u32::try_from(y)) else {
        return Err(CliError::new(format!(
            "{what} cell ({x}, {y}) is outside the {}x{} map",
            grid.width(),
            grid.height()
        )));
    };
    grid.free_cell(ux, uy)
        .map_err(|e| CliError::new(format!("{what} {e}")))
}

/// Parses a duration: a number with `s`, `ms` or `us` (`20ms`, `1.5s`, `0`), at most a year.
/// Zero is valid: the search reports that no solution was found in time (or, with
/// `--at-least-one`, returns the first one).
pub fn parse_duration(s: &str) -> Result<std::time::Duration, String> {
    const YEAR_SECS: u64 = 86_400 * 365;
    let t = s.trim();
    let (num, nanos_per_unit) = if let Some(n) = t.strip_suffix("ms") {
        (n, 1_000_000)
    } else if let Some(n) = t.strip_suffix("us") {
        (n, 1_000)
    } else if let Some(n) = t.strip_suffix('s') {
        (n, 1_000_000_000)
    } else if t == "0" {
        ("0", 1_000_000_000)
    } else {
        return Err(format!("'{s}' is not a duration (use e.g. 20ms, 1.5s)"));
    };
    let out_of_range = || format!("duration '{s}' must be between 0 and one year");
    let num = num.trim();
    // Whole numbers exactly (`1500ms` is 1.5 s to the nanosecond), others through f64.
    let nanos = match num.parse::<u64>() {
        Ok(n) => n.checked_mul(nanos_per_unit).ok_or_else(out_of_range)?,
        Err(_) => {
            let v: f64 = num
                .parse()
                .map_err(|_| format!("'{s}' is not a duration"))?;
            let secs = v * (nanos_per_unit as f64 * 1e-9);
            if !secs.is_finite() || !(0.0..=YEAR_SECS as f64).contains(&secs) {
                return Err(out_of_range());
            }
            let d = std::time::Duration::from_secs_f64(secs);
            u64::try_from(d.as_nanos()).map_err(|_| out_of_range())?
        }
    };
    if nanos > YEAR_SECS * 1_000_000_000 {
        return Err(out_of_range());
    }
    Ok(std::time::Duration::from_nanos(nanos))
}

/// Parses an ε schedule: strictly decreasing numbers from at most [`MAX_EPS`] down to at
/// least 1 (`2.5,1.5,1`). The last step is the bound the search ends with: usually 1
/// (optimal), but `3,2` is valid (stop at a path within 2 × optimal).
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
