//! The GPPC dynamic track: `version 2` scenarios and their `.patch` files.
//!
//! ```text
//! version 2
//! height H
//! width W
//! cost 1 octile
//! patch <patch file, relative to the scenario>
//! commands
//! P <bucket> <patch id> <x> <y>
//! Q <bucket> <start x> <start y> <goal x> <goal y> <cost>
//! ```
//!
//! The grid starts all passable; commands run in order, a `P` overwriting the rectangle with
//! top-left corner `(x, y)` with the patch's cells, a `Q` asking for the optimal cost on the map
//! as it is then (`-1`: no path). The patch file is `type patch`, `patches N`, then `N` blocks
//! `patch i` / `height h` / `width w` / `map` / `h` rows in the `.map` alphabet.

use std::path::{Path, PathBuf};

use super::scen::{parse_length, version_is};
use super::{
    LineReader, ParseError, ParseErrorKind, is_free_byte, parse_num, read_dims, read_rows,
    read_text_limited, snippet,
};
use crate::{CellChange, ChangeSet, GridError, GridMap, Limits};

/// Which kind of scenario a `.scen` file holds.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum ScenKind {
    /// A Moving AI version 1 scenario: parse with [`super::parse_scen`].
    V1,
    /// A GPPC dynamic (version 2) scenario: parse with [`parse_dynamic_scen`].
    Dynamic,
}

/// Detects the kind of a scenario by its first non-blank line: `version 2` (or `2.0`) means
/// [`ScenKind::Dynamic`], anything else [`ScenKind::V1`] (whose parser reports what is wrong).
///
/// ```
/// use adfa_grid_maps::movingai::{detect_scen_kind, ScenKind};
/// assert_eq!(detect_scen_kind("\nversion 2\nheight 3\n"), ScenKind::Dynamic);
/// assert_eq!(detect_scen_kind("version 1\n"), ScenKind::V1);
/// ```
pub fn detect_scen_kind(text: &str) -> ScenKind {
    let mut lines = LineReader::new(text);
    let Some((_, first)) = lines.next_nonblank() else {
        return ScenKind::V1;
    };
    let mut tokens = first.split_ascii_whitespace();
    match (tokens.next(), tokens.next(), tokens.next()) {
        (Some("version"), Some(v), None) if version_is(v, 2.0) => ScenKind::Dynamic,
        _ => ScenKind::V1,
    }
}

/// One command of a dynamic scenario.
#[derive(Clone, Debug, PartialEq)]
pub enum DynamicCommand {
    /// `P`: paste a patch with its top-left corner at `(x, y)`.
    Paste {
        /// The bucket.
        bucket: u32,
        /// Index into the [`PatchSet`]. Not checked by the parser: see [`PatchSet::check`].
        patch: usize,
        /// Column of the top-left corner.
        x: u32,
        /// Row of the top-left corner.
        y: u32,
        /// 1-based line of the command.
        line: usize,
    },
    /// `Q`: a query on the map as it is at this point.
    Query {
        /// The bucket.
        bucket: u32,
        /// Start cell `(x, y)`.
        start: (u32, u32),
        /// Goal cell `(x, y)`.
        goal: (u32, u32),
        /// The stored optimal cost; negative (`-1`) when there is no path.
        optimal: f64,
        /// One unit in the last printed digit of the cost (see [`super::printed_tolerance`]).
        tolerance: f64,
        /// 1-based line of the command.
        line: usize,
    },
}

impl DynamicCommand {
    /// The command's 1-based line.
    pub fn line(&self) -> usize {
        match *self {
            DynamicCommand::Paste { line, .. } | DynamicCommand::Query { line, .. } => line,
        }
    }
}

/// A parsed dynamic (version 2) scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct DynamicScenario {
    /// Map height (checked with [`GridMap::check_size`]).
    pub height: u32,
    /// Map width.
    pub width: u32,
    /// The `cost` header, whitespace-normalised (e.g. `"1 octile"`).
    pub cost_model: String,
    /// The `patch` header: the patch file, relative to the scenario file (see
    /// [`DynamicScenario::patch_path`]).
    pub patch_file: String,
    /// The commands in order.
    pub commands: Vec<DynamicCommand>,
}

impl DynamicScenario {
    /// The starting map: `width × height`, all passable, within [`Limits::default`].
    ///
    /// This allocates two bytes per padded cell (see [`GridMap`]). The size comes from a two-line header, so
    /// it is checked against the limit first: see [`DynamicScenario::initial_grid_with`].
    ///
    /// # Errors
    /// As [`DynamicScenario::initial_grid_with`].
    pub fn initial_grid(&self) -> Result<GridMap, GridError> {
        self.initial_grid_with(&Limits::default())
    }

    /// The starting map, refused with [`GridError::TooLarge`] before allocating when it has
    /// more than `limits.max_cells` padded cells.
    ///
    /// ```
    /// use adfa_grid_maps::{GridError, Limits, movingai::parse_dynamic_scen_with};
    /// let text = "version 2\nheight 60000\nwidth 60000\ncost 1 octile\npatch p\ncommands\n";
    /// let scen = parse_dynamic_scen_with(text, &Limits::unlimited()).unwrap();
    /// let err = scen.initial_grid_with(&Limits::new(1 << 20)).unwrap_err();
    /// assert!(matches!(err, GridError::TooLarge { max_cells: 1048576, .. }));
    /// ```
    ///
    /// # Errors
    /// [`GridError::EmptyGrid`] or [`GridError::TooLarge`].
    pub fn initial_grid_with(&self, limits: &Limits) -> Result<GridMap, GridError> {
        limits.check_grid(self.width, self.height)?;
        GridMap::new(self.width, self.height)
    }

    /// Where the patch file is when the scenario was read from `scen_path`.
    pub fn patch_path(&self, scen_path: &Path) -> PathBuf {
        scen_path
            .parent()
            .unwrap_or(Path::new(""))
            .join(&self.patch_file)
    }

    /// Number of `Q` commands.
    pub fn query_count(&self) -> usize {
        self.commands
            .iter()
            .filter(|c| matches!(c, DynamicCommand::Query { .. }))
            .count()
    }

    /// Number of `P` commands.
    pub fn paste_count(&self) -> usize {
        self.commands
            .iter()
            .filter(|c| matches!(c, DynamicCommand::Paste { .. }))
            .count()
    }
}

/// Parses a GPPC dynamic scenario (`version 2`).
///
/// The first non-blank line must be `version 2`; then `height`, `width`, `cost` and `patch`
/// headers in any order (each exactly once), then `commands` and one `P` or `Q` command per
/// line (blank lines skipped, fields separated by spaces or tabs).
///
/// # Errors
/// [`ParseErrorKind::MissingHeader`], [`ParseErrorKind::BadVersion`],
/// [`ParseErrorKind::BadHeader`], [`ParseErrorKind::DuplicateHeader`],
/// [`ParseErrorKind::BadNumber`], [`ParseErrorKind::Grid`] (bad map size),
/// [`ParseErrorKind::UnknownCommand`] or [`ParseErrorKind::WrongFieldCount`], with the line.
/// The map size is checked against [`Limits::default`] (see [`parse_dynamic_scen_with`]).
///
/// ```
/// use adfa_grid_maps::movingai::{parse_dynamic_scen, DynamicCommand};
/// let text = "version 2\nheight 4\nwidth 5\ncost 1 octile\npatch p.patch\ncommands\n\
///             P 0 0 1 1\nQ 0 0 0 4 3 5.24264068712\n";
/// let scen = parse_dynamic_scen(text).unwrap();
/// assert_eq!((scen.width, scen.height, scen.cost_model.as_str()), (5, 4, "1 octile"));
/// assert_eq!(scen.commands[0], DynamicCommand::Paste { bucket: 0, patch: 0, x: 1, y: 1, line: 7 });
/// ```
pub fn parse_dynamic_scen(text: &str) -> Result<DynamicScenario, ParseError> {
    parse_dynamic_scen_with(text, &Limits::default())
}

/// As [`parse_dynamic_scen`], refusing a map size over `limits.max_cells` padded cells
/// ([`ParseErrorKind::Grid`]) at the `height`/`width` header.
///
/// # Errors
/// As [`parse_dynamic_scen`].
pub fn parse_dynamic_scen_with(text: &str, limits: &Limits) -> Result<DynamicScenario, ParseError> {
    let mut lines = LineReader::new(text);
    let Some((n, first)) = lines.next_nonblank() else {
        return Err(ParseError::new(
            lines.eof_line(),
            ParseErrorKind::MissingHeader {
                expected: "version 2",
            },
        ));
    };
    let mut tokens = first.split_ascii_whitespace();
    if tokens.next() != Some("version") {
        return Err(ParseError::new(
            n,
            ParseErrorKind::MissingHeader {
                expected: "version 2",
            },
        ));
    }
    if !(tokens.next().is_some_and(|v| version_is(v, 2.0)) && tokens.next().is_none()) {
        let text = first
            .trim_ascii()
            .strip_prefix("version")
            .unwrap_or_default();
        return Err(ParseError::new(
            n,
            ParseErrorKind::BadVersion {
                text: snippet(text),
                expected: "2",
            },
        ));
    }

    let mut height: Option<(u32, usize)> = None;
    let mut width: Option<(u32, usize)> = None;
    let mut cost: Option<String> = None;
    let mut patch: Option<String> = None;
    let commands_line = loop {
        let Some((n, line)) = lines.next_nonblank() else {
            let expected = if height.is_none() {
                "height"
            } else if width.is_none() {
                "width"
            } else if cost.is_none() {
                "cost"
            } else if patch.is_none() {
                "patch"
            } else {
                "commands"
            };
            return Err(ParseError::new(
                lines.eof_line(),
                ParseErrorKind::MissingHeader { expected },
            ));
        };
        let key = line.split_ascii_whitespace().next().unwrap_or_default();
        let rest = line
            .trim_ascii_start()
            .get(key.len()..)
            .unwrap_or_default()
            .trim_ascii();
        let bad = |expected| {
            ParseError::new(
                n,
                ParseErrorKind::BadHeader {
                    expected,
                    found: snippet(line),
                },
            )
        };
        let duplicate = |name| ParseError::new(n, ParseErrorKind::DuplicateHeader { name });
        match key {
            "commands" if rest.is_empty() => break n,
            "height" | "width" => {
                let (slot, name, shape) = if key == "height" {
                    (&mut height, "height", "`height <rows>`")
                } else {
                    (&mut width, "width", "`width <columns>`")
                };
                if slot.is_some() {
                    return Err(duplicate(name));
                }
                if rest.is_empty() || rest.split_ascii_whitespace().nth(1).is_some() {
                    return Err(bad(shape));
                }
                *slot = Some((parse_num(name, rest, n)?, n));
            }
            "cost" => {
                if cost.is_some() {
                    return Err(duplicate("cost"));
                }
                if rest.is_empty() {
                    return Err(bad("`cost <model>`"));
                }
                cost = Some(rest.split_ascii_whitespace().collect::<Vec<_>>().join(" "));
            }
            "patch" => {
                if patch.is_some() {
                    return Err(duplicate("patch"));
                }
                if rest.is_empty() {
                    return Err(bad("`patch <file>`"));
                }
                patch = Some(rest.to_string());
            }
            _ => return Err(bad("`height`, `width`, `cost`, `patch` or `commands`")),
        }
    };
    let missing =
        |expected| ParseError::new(commands_line, ParseErrorKind::MissingHeader { expected });
    let (height, height_line) = height.ok_or_else(|| missing("height"))?;
    let (width, width_line) = width.ok_or_else(|| missing("width"))?;
    let cost_model = cost.ok_or_else(|| missing("cost"))?;
    let patch_file = patch.ok_or_else(|| missing("patch"))?;
    limits
        .check_grid(width, height)
        .map_err(|e| ParseError::new(height_line.max(width_line), e.into()))?;

    let mut commands = Vec::new();
    while let Some((n, line)) = lines.next_nonblank() {
        let mut fields = [""; 7];
        let mut found = 0;
        for token in line.split_ascii_whitespace() {
            if let Some(slot) = fields.get_mut(found) {
                *slot = token;
            }
            found += 1;
        }
        let expected = match fields[0] {
            "P" => 5,
            "Q" => 7,
            _ => {
                return Err(ParseError::new(
                    n,
                    ParseErrorKind::UnknownCommand {
                        text: snippet(line),
                    },
                ));
            }
        };
        if found != expected {
            return Err(ParseError::new(
                n,
                ParseErrorKind::WrongFieldCount { found, expected },
            ));
        }
        let bucket = parse_num("bucket", fields[1], n)?;
        commands.push(if expected == 5 {
            DynamicCommand::Paste {
                bucket,
                patch: parse_num("patch id", fields[2], n)?,
                x: parse_num("x", fields[3], n)?,
                y: parse_num("y", fields[4], n)?,
                line: n,
            }
        } else {
            let (optimal, tolerance) = parse_length("cost", fields[6], n)?;
            DynamicCommand::Query {
                bucket,
                start: (
                    parse_num("start x", fields[2], n)?,
                    parse_num("start y", fields[3], n)?,
                ),
                goal: (
                    parse_num("goal x", fields[4], n)?,
                    parse_num("goal y", fields[5], n)?,
                ),
                optimal,
                tolerance,
                line: n,
            }
        });
    }
    Ok(DynamicScenario {
        height,
        width,
        cost_model,
        patch_file,
        commands,
    })
}

/// Reads and parses a dynamic scenario file.
///
/// # Errors
/// As [`parse_dynamic_scen`], plus [`ParseErrorKind::Io`] and [`ParseErrorKind::NotUtf8`];
/// every error carries `path`.
pub fn read_dynamic_scen(path: &Path) -> Result<DynamicScenario, ParseError> {
    read_dynamic_scen_with(path, &Limits::default())
}

/// As [`read_dynamic_scen`] with the map size checked against `limits`, and files longer
/// than [`Limits::max_text_bytes`] refused ([`ParseErrorKind::FileTooLarge`]).
///
/// # Errors
/// As [`read_dynamic_scen`].
pub fn read_dynamic_scen_with(path: &Path, limits: &Limits) -> Result<DynamicScenario, ParseError> {
    let text = read_text_limited(path, limits.max_text_bytes())?;
    parse_dynamic_scen_with(&text, limits).map_err(|e| e.with_file(path))
}

/// One patch: a rectangle of free and blocked cells.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Patch {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Row-major cells, `width * height` of them; `true` is passable.
    pub free: Vec<bool>,
}

impl Patch {
    /// Whether the patch cell at column `px`, row `py` is passable (`false` outside the patch).
    pub fn is_free(&self, px: u32, py: u32) -> bool {
        px < self.width
            && py < self.height
            && self
                .free
                .get(py as usize * self.width as usize + px as usize)
                .copied()
                == Some(true)
    }

    /// The changes that paste this patch with its top-left corner at `(x, y)`: every cell of
    /// the rectangle, free or blocked, row by row. Coordinates past `u32::MAX` saturate (and so
    /// fall outside any map). Missing entries of a short [`Patch::free`] count as blocked.
    pub fn changes_at(&self, x: u32, y: u32) -> ChangeSet {
        let mut changes = ChangeSet::default();
        for py in 0..self.height {
            for px in 0..self.width {
                let (cx, cy) = (x.saturating_add(px), y.saturating_add(py));
                if self.is_free(px, py) {
                    changes.free(cx, cy);
                } else {
                    changes.block(cx, cy);
                }
            }
        }
        changes
    }
}

/// The patches of a `.patch` file, indexed by id.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct PatchSet {
    /// Patch `i` is `patches[i]`.
    pub patches: Vec<Patch>,
}

impl PatchSet {
    /// Checks that patch `id` exists and, with its top-left corner at `(x, y)`, fits a
    /// `grid_width × grid_height` map; returns the patch.
    ///
    /// # Errors
    /// [`ParseErrorKind::UnknownPatch`] or [`ParseErrorKind::PatchOutOfBounds`].
    pub fn check(
        &self,
        id: usize,
        x: u32,
        y: u32,
        grid_width: u32,
        grid_height: u32,
    ) -> Result<&Patch, ParseErrorKind> {
        let patch = self.patches.get(id).ok_or(ParseErrorKind::UnknownPatch {
            id,
            count: self.patches.len(),
        })?;
        if u64::from(x) + u64::from(patch.width) > u64::from(grid_width)
            || u64::from(y) + u64::from(patch.height) > u64::from(grid_height)
        {
            return Err(ParseErrorKind::PatchOutOfBounds {
                id,
                x,
                y,
                patch_width: patch.width,
                patch_height: patch.height,
                grid_width,
                grid_height,
            });
        }
        Ok(patch)
    }

    /// Checks every `P` command of `scen` with [`PatchSet::check`] against the scenario's map
    /// size, reporting the first bad one at its line.
    ///
    /// # Errors
    /// As [`PatchSet::check`].
    pub fn check_scenario(&self, scen: &DynamicScenario) -> Result<(), ParseError> {
        for command in &scen.commands {
            if let DynamicCommand::Paste {
                patch, x, y, line, ..
            } = *command
            {
                self.check(patch, x, y, scen.width, scen.height)
                    .map_err(|kind| ParseError::new(line, kind))?;
            }
        }
        Ok(())
    }

    /// Pastes patch `id` onto `grid` with its top-left corner at `(x, y)` and returns the cells
    /// that changed (the result of [`ChangeSet::apply`]).
    ///
    /// # Errors
    /// [`ParseErrorKind::UnknownPatch`] or [`ParseErrorKind::PatchOutOfBounds`] (the grid is
    /// then untouched), as a [`ParseError`] with line 0: attach the command's line with
    /// [`ParseError::at_line`].
    ///
    /// ```
    /// use adfa_grid_maps::{GridMap, movingai::parse_patches};
    /// let set = parse_patches("type patch\npatches 1\npatch 0\nheight 1\nwidth 2\nmap\n@.\n").unwrap();
    /// let mut grid = GridMap::new(3, 3).unwrap();
    /// let changed = set.paste(0, 1, 2, &mut grid).unwrap();
    /// assert_eq!(changed.len(), 1);
    /// assert!(!grid.is_free_xy(1, 2));
    /// assert!(set.paste(0, 2, 2, &mut grid).is_err());
    /// ```
    pub fn paste(
        &self,
        id: usize,
        x: u32,
        y: u32,
        grid: &mut GridMap,
    ) -> Result<Vec<CellChange>, ParseError> {
        let patch = self
            .check(id, x, y, grid.width(), grid.height())
            .map_err(|k| ParseError::new(0, k))?;
        patch
            .changes_at(x, y)
            .apply(grid)
            .map_err(|e| ParseError::new(0, e.into()))
    }
}

/// Parses a `.patch` file: `type patch` and `patches N` (either order), then `N` blocks
/// `patch i` (numbered `0..N` in order) / `height h` / `width w` (either order) / `map` /
/// `h` rows of `w` cells. Blank lines between blocks are ignored.
///
/// The declared count is not trusted for allocation: a header claiming 10⁹ patches costs
/// nothing until blocks actually appear.
///
/// # Errors
/// Header errors as in [`super::parse_map`]; [`ParseErrorKind::BadPatchId`] for a block out of
/// sequence; [`ParseErrorKind::WrongPatchCount`] when the file ends early,
/// [`ParseErrorKind::WrongRowCount`] when it ends inside a block;
/// [`ParseErrorKind::UnexpectedLine`] for text after the last block.
///
/// Each patch's size is checked against [`Limits::default`] (see [`parse_patches_with`]).
pub fn parse_patches(text: &str) -> Result<PatchSet, ParseError> {
    parse_patches_with(text, &Limits::default())
}

/// As [`parse_patches`], refusing a patch of more than `limits.max_cells` padded cells
/// ([`ParseErrorKind::Grid`]) at its header. A patch takes one byte per cell, and only as
/// many cells as the input holds are ever reserved.
///
/// # Errors
/// As [`parse_patches`].
pub fn parse_patches_with(text: &str, limits: &Limits) -> Result<PatchSet, ParseError> {
    let mut lines = LineReader::new(text);
    let mut ty = false;
    let mut count: Option<usize> = None;
    let mut pending = None;
    while let Some((n, line)) = lines.next_nonblank() {
        let mut tokens = line.split_ascii_whitespace();
        let key = tokens.next().unwrap_or_default();
        let value = tokens.next();
        let extra = tokens.next().is_some();
        let bad = |expected| {
            ParseError::new(
                n,
                ParseErrorKind::BadHeader {
                    expected,
                    found: snippet(line),
                },
            )
        };
        match key {
            "type" => {
                if ty {
                    return Err(ParseError::new(
                        n,
                        ParseErrorKind::DuplicateHeader { name: "type" },
                    ));
                }
                if value != Some("patch") || extra {
                    return Err(bad("`type patch`"));
                }
                ty = true;
            }
            "patches" => {
                if count.is_some() {
                    return Err(ParseError::new(
                        n,
                        ParseErrorKind::DuplicateHeader { name: "patches" },
                    ));
                }
                let (Some(value), false) = (value, extra) else {
                    return Err(bad("`patches <count>`"));
                };
                count = Some(parse_num("patch count", value, n)?);
            }
            "patch" => {
                pending = Some((n, line));
                break;
            }
            _ => return Err(bad("`type patch` or `patches <count>`")),
        }
    }
    let header_end = pending.map_or(lines.eof_line(), |(n, _)| n);
    if !ty {
        return Err(ParseError::new(
            header_end,
            ParseErrorKind::MissingHeader {
                expected: "type patch",
            },
        ));
    }
    let Some(count) = count else {
        return Err(ParseError::new(
            header_end,
            ParseErrorKind::MissingHeader {
                expected: "patches",
            },
        ));
    };

    let mut patches = Vec::new();
    for id in 0..count {
        let Some((n, line)) = pending.take().or_else(|| lines.next_nonblank()) else {
            return Err(ParseError::new(
                lines.eof_line(),
                ParseErrorKind::WrongPatchCount {
                    found: id,
                    expected: count,
                },
            ));
        };
        let mut tokens = line.split_ascii_whitespace();
        let (Some("patch"), Some(value), None) = (tokens.next(), tokens.next(), tokens.next())
        else {
            return Err(ParseError::new(
                n,
                ParseErrorKind::BadHeader {
                    expected: "`patch <id>`",
                    found: snippet(line),
                },
            ));
        };
        let found: usize = parse_num("patch id", value, n)?;
        if found != id {
            return Err(ParseError::new(
                n,
                ParseErrorKind::BadPatchId {
                    found,
                    expected: id,
                },
            ));
        }
        let (width, height) = read_dims(&mut lines, false, limits)?;
        let cells = width as usize * height as usize; // fits: `read_dims` checked the size
        let mut free = Vec::new();
        if lines.remaining_len() >= cells {
            free.reserve_exact(cells);
        }
        read_rows(&mut lines, width, height, |_, row| {
            free.extend(row.iter().map(|&b| is_free_byte(b)));
        })?;
        patches.push(Patch {
            width,
            height,
            free,
        });
    }
    if let Some((n, line)) = pending.take().or_else(|| lines.next_nonblank()) {
        return Err(ParseError::new(
            n,
            ParseErrorKind::UnexpectedLine {
                text: snippet(line),
            },
        ));
    }
    Ok(PatchSet { patches })
}

/// Reads and parses a `.patch` file.
///
/// # Errors
/// As [`parse_patches`], plus [`ParseErrorKind::Io`] and [`ParseErrorKind::NotUtf8`]; every
/// error carries `path`.
pub fn read_patches(path: &Path) -> Result<PatchSet, ParseError> {
    read_patches_with(path, &Limits::default())
}

/// As [`read_patches`] under `limits`: files longer than [`Limits::max_text_bytes`] are
/// refused ([`ParseErrorKind::FileTooLarge`]), larger patches as in [`parse_patches_with`].
///
/// # Errors
/// As [`read_patches`], plus [`ParseErrorKind::FileTooLarge`].
pub fn read_patches_with(path: &Path, limits: &Limits) -> Result<PatchSet, ParseError> {
    let text = read_text_limited(path, limits.max_text_bytes())?;
    parse_patches_with(&text, limits).map_err(|e| e.with_file(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    const PATCHES: &str = "type patch\npatches 2\npatch 0\nheight 2\nwidth 2\nmap\n@.\n.@\n\n\
                           patch 1\nwidth 3\nheight 1\nmap\n@@@\n";

    #[test]
    fn parses_patches() {
        let set = parse_patches(PATCHES).unwrap();
        assert_eq!(set.patches.len(), 2);
        assert_eq!(set.patches[0].free, [false, true, true, false]);
        assert_eq!((set.patches[1].width, set.patches[1].height), (3, 1));
    }

    #[test]
    fn changes_cover_the_whole_rectangle() {
        let set = parse_patches(PATCHES).unwrap();
        let cs = set.patches[0].changes_at(3, 4);
        let cells: Vec<_> = cs.changes.iter().map(|c| (c.x, c.y, c.free)).collect();
        assert_eq!(
            cells,
            [(3, 4, false), (4, 4, true), (3, 5, true), (4, 5, false)]
        );
        let cs = set.patches[1].changes_at(u32::MAX - 1, 0);
        assert_eq!(cs.changes[2].x, u32::MAX);
    }

    #[test]
    fn paste_is_bounds_checked() {
        let set = parse_patches(PATCHES).unwrap();
        let mut grid = GridMap::new(3, 3).unwrap();
        let e = set.paste(2, 0, 0, &mut grid).unwrap_err();
        assert_eq!(e.kind, ParseErrorKind::UnknownPatch { id: 2, count: 2 });
        let e = set.paste(1, 1, 0, &mut grid).unwrap_err();
        assert!(matches!(
            e.kind,
            ParseErrorKind::PatchOutOfBounds { id: 1, x: 1, .. }
        ));
        let e = set.paste(0, u32::MAX, u32::MAX, &mut grid).unwrap_err();
        assert!(matches!(e.kind, ParseErrorKind::PatchOutOfBounds { .. }));
        assert_eq!(grid.free_count(), 9);
        assert_eq!(set.paste(1, 0, 2, &mut grid).unwrap().len(), 3);
        // (1, 1) gets blocked and (1, 2) freed; (2, 1) stays free and (2, 2) blocked.
        assert_eq!(set.paste(0, 1, 1, &mut grid).unwrap().len(), 2);
        assert!(!grid.is_free_xy(1, 1) && grid.is_free_xy(1, 2) && !grid.is_free_xy(2, 2));
    }

    #[test]
    fn huge_patch_count_is_not_preallocated() {
        let e = parse_patches("type patch\npatches 1000000000\n").unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::WrongPatchCount {
                found: 0,
                expected: 1_000_000_000
            }
        );
        assert_eq!(e.line, 3);
        let e = parse_patches("type patch\npatches 99999999999999999999999\n").unwrap_err();
        assert!(matches!(
            e.kind,
            ParseErrorKind::BadNumber {
                field: "patch count",
                ..
            }
        ));
    }

    #[test]
    fn detects_kind() {
        assert_eq!(detect_scen_kind("version 2.0\r\n"), ScenKind::Dynamic);
        assert_eq!(detect_scen_kind(""), ScenKind::V1);
        assert_eq!(detect_scen_kind("version 2 x\n"), ScenKind::V1);
        assert_eq!(detect_scen_kind("0 a.map 1 1 0 0 0 0 0\n"), ScenKind::V1);
    }
}
