//! The Moving AI `.map` format.
//!
//! ```text
//! type octile
//! height H
//! width W
//! map
//! <H rows of W characters>
//! ```
//!
//! Passable cells are `.` `G` `S`, blocked ones `@` `O` `T` `W`; (0, 0) is the top-left cell.

use std::fmt::Write as _;
use std::path::Path;

use super::{
    LineReader, ParseError, ParseErrorKind, is_free_byte, read_dims, read_rows, read_text_limited,
};
use crate::{GridMap, Limits};

/// Parses a `.map` file.
///
/// The header lines `type octile`, `height H`, `width W` may come in any order (each exactly
/// once) before the `map` line; then come exactly `H` rows of `W` cells. Trailing spaces and
/// tabs on a row are ignored, as are blank lines after the last row.
///
/// # Errors
/// A [`ParseError`] with the 1-based line of the problem: [`ParseErrorKind::BadHeader`],
/// [`ParseErrorKind::MissingHeader`], [`ParseErrorKind::DuplicateHeader`],
/// [`ParseErrorKind::BadNumber`], [`ParseErrorKind::Grid`] (zero or unrepresentable size),
/// [`ParseErrorKind::UnknownCell`], [`ParseErrorKind::WrongRowLength`] or
/// [`ParseErrorKind::WrongRowCount`] (too few rows, or non-blank lines after the last row).
///
/// The size is checked against [`Limits::default`] before anything is allocated; see
/// [`parse_map_with`] for another limit.
///
/// ```
/// use adfa_grid_maps::movingai::{parse_map, ParseErrorKind};
/// let grid = parse_map("type octile\r\nwidth 2\r\nheight 1\r\nmap\r\nG@\r\n").unwrap();
/// assert!(grid.is_free_xy(0, 0) && !grid.is_free_xy(1, 0));
///
/// let err = parse_map("type octile\nheight 1\nwidth 2\nmap\n.x\n").unwrap_err();
/// assert_eq!(err.line, 5);
/// assert_eq!(err.kind, ParseErrorKind::UnknownCell { ch: 'x', column: 1 });
/// ```
pub fn parse_map(text: &str) -> Result<GridMap, ParseError> {
    parse_map_with(text, &Limits::default())
}

/// As [`parse_map`], refusing maps of more than `limits.max_cells` padded cells
/// ([`ParseErrorKind::Grid`] with [`GridError::TooLarge`](crate::GridError::TooLarge)) before
/// allocating. The grid takes two bytes per padded cell.
///
/// ```
/// use adfa_grid_maps::{Limits, movingai::parse_map_with};
/// let text = "type octile\nheight 2\nwidth 3\nmap\n...\n...\n";
/// assert!(parse_map_with(text, &Limits::new(20)).is_ok()); // 5 × 4 padded cells
/// let err = parse_map_with(text, &Limits::new(19)).unwrap_err();
/// assert_eq!(err.to_string(), "line 3: grid size 3x2 exceeds the limit of 19 cells");
/// ```
///
/// # Errors
/// As [`parse_map`].
pub fn parse_map_with(text: &str, limits: &Limits) -> Result<GridMap, ParseError> {
    let mut lines = LineReader::new(text);
    let (width, height) = read_dims(&mut lines, true, limits)?;

    // A valid body holds at least `width * height` bytes. When the input is shorter the rows
    // are certainly malformed: find the error without allocating a grid the input cannot fill.
    let cells = u64::from(width) * u64::from(height);
    if (lines.remaining_len() as u64) < cells {
        let mut probe = lines.clone();
        read_rows(&mut probe, width, height, |_, _| {})?;
        return Err(ParseError::new(
            probe.eof_line(),
            ParseErrorKind::WrongRowCount {
                found: 0,
                expected: height as usize,
            },
        ));
    }

    let mut grid = GridMap::filled(width, height, false).map_err(|e| {
        // Unreachable: `read_dims` checked the size.
        ParseError::new(0, e.into())
    })?;
    read_rows(&mut lines, width, height, |y, row| {
        for (x, &b) in row.iter().enumerate() {
            if is_free_byte(b) {
                // In bounds: `row` has exactly `width` cells and `y < height`.
                let _ = grid.set_free(x as i64, i64::from(y), true);
            }
        }
    })?;

    if let Some((n, _)) = lines.next_nonblank() {
        let mut extra = 1;
        while lines.next_nonblank().is_some() {
            extra += 1;
        }
        return Err(ParseError::new(
            n,
            ParseErrorKind::WrongRowCount {
                found: height as usize + extra,
                expected: height as usize,
            },
        ));
    }
    Ok(grid)
}

/// Reads and parses a `.map` file.
///
/// # Errors
/// As [`parse_map`], plus [`ParseErrorKind::Io`] and [`ParseErrorKind::NotUtf8`]; every error
/// carries `path`.
pub fn read_map(path: &Path) -> Result<GridMap, ParseError> {
    read_map_with(path, &Limits::default())
}

/// As [`read_map`] under `limits`: files longer than [`Limits::max_text_bytes`] are refused
/// ([`ParseErrorKind::FileTooLarge`]) without being read whole, larger maps as in
/// [`parse_map_with`].
///
/// # Errors
/// As [`read_map`], plus [`ParseErrorKind::FileTooLarge`].
pub fn read_map_with(path: &Path, limits: &Limits) -> Result<GridMap, ParseError> {
    let text = read_text_limited(path, limits.max_text_bytes())?;
    parse_map_with(&text, limits).map_err(|e| e.with_file(path))
}

/// Writes `grid` in the `.map` format (`.` free, `@` blocked, `\n` line ends), so that
/// [`parse_map`] reads it back unchanged.
///
/// ```
/// use adfa_grid_maps::{GridMap, movingai::{parse_map, write_map}};
/// let mut grid = GridMap::new(3, 2).unwrap();
/// grid.set_free(1, 0, false).unwrap();
/// let text = write_map(&grid);
/// assert_eq!(text, "type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n");
/// assert_eq!(parse_map(&text).unwrap(), grid);
/// ```
pub fn write_map(grid: &GridMap) -> String {
    let (width, height) = (grid.width() as usize, grid.height() as usize);
    let mut out = String::with_capacity((width + 1) * height + 48);
    let _ = write!(out, "type octile\nheight {height}\nwidth {width}\nmap\n");
    let raw = grid.raw();
    let stride = grid.stride();
    for y in 0..height {
        let start = (y + 1) * stride + 1;
        let row = raw.get(start..start + width).unwrap_or_default();
        out.extend(row.iter().map(|&free| if free { '.' } else { '@' }));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(header: &str, rows: &str) -> String {
        format!("{header}map\n{rows}")
    }

    #[test]
    fn parses_alphabet_and_dims() {
        let g = parse_map(&map("type octile\nheight 2\nwidth 4\n", ".GS@\nOTW.\n")).unwrap();
        assert_eq!((g.width(), g.height()), (4, 2));
        let free: Vec<bool> = g.cells().map(|c| g.is_free(c)).collect();
        assert_eq!(free, [true, true, true, false, false, false, false, true]);
    }

    #[test]
    fn header_order_and_whitespace() {
        let g = parse_map("\n width\t3 \nheight 1\ntype   octile\n\nmap\n...  \t\n\n \n").unwrap();
        assert_eq!((g.width(), g.height()), (3, 1));
    }

    #[test]
    fn too_few_and_too_many_rows() {
        let e = parse_map(&map("type octile\nheight 3\nwidth 2\n", "..\n..\n")).unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::WrongRowCount {
                found: 2,
                expected: 3
            }
        );
        assert_eq!(e.line, 7);
        let e = parse_map(&map("type octile\nheight 3\nwidth 2\n", "..\n..\n\n\n")).unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::WrongRowCount {
                found: 2,
                expected: 3
            }
        );
        assert_eq!(e.line, 7);
        let e = parse_map(&map("type octile\nheight 1\nwidth 2\n", "..\n\n..\n@@\n")).unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::WrongRowCount {
                found: 3,
                expected: 1
            }
        );
        assert_eq!(e.line, 7);
    }

    #[test]
    fn blank_row_in_the_middle_is_a_short_row() {
        let e = parse_map(&map("type octile\nheight 3\nwidth 2\n", "..\n\n..\n")).unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::WrongRowLength {
                row: 1,
                found: 0,
                expected: 2
            }
        );
        assert_eq!(e.line, 6);
    }

    #[test]
    fn multibyte_characters_are_unknown_cells() {
        let e = parse_map(&map("type octile\nheight 1\nwidth 3\n", ".é.\n")).unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::UnknownCell {
                ch: 'é', column: 1
            }
        );
        let e = parse_map(&map("type octile\nheight 1\nwidth 2\n", "..\u{a0}\n")).unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::UnknownCell {
                ch: '\u{a0}',
                column: 2
            }
        );
    }

    #[test]
    fn huge_headers_do_not_allocate() {
        let e = parse_map("type octile\nheight 99999999999\nwidth 5\nmap\n").unwrap_err();
        assert!(matches!(
            e.kind,
            ParseErrorKind::BadNumber {
                field: "height",
                ..
            }
        ));
        assert_eq!(e.line, 2);
        let e = parse_map("type octile\nheight 66000\nwidth 66000\nmap\n").unwrap_err();
        assert!(matches!(
            e.kind,
            ParseErrorKind::Grid(crate::GridError::TooLarge { .. })
        ));
        assert_eq!(e.line, 3);
        // Representable (just under 2^32 padded cells) but far more than the input holds.
        let e = parse_map_with(
            "type octile\nheight 65000\nwidth 65000\nmap\n....\n",
            &Limits::unlimited(),
        )
        .unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::WrongRowLength {
                row: 0,
                found: 4,
                expected: 65000
            }
        );
        let e = parse_map("type octile\nheight 0\nwidth 5\nmap\n").unwrap_err();
        assert!(matches!(
            e.kind,
            ParseErrorKind::Grid(crate::GridError::EmptyGrid { .. })
        ));
    }

    #[test]
    fn write_is_parsed_back() {
        let mut g = GridMap::new(5, 3).unwrap();
        for (x, y) in [(0, 0), (4, 2), (2, 1)] {
            g.set_free(x, y, false).unwrap();
        }
        assert_eq!(parse_map(&write_map(&g)).unwrap(), g);
    }
}
