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
    LineReader, ParseError, ParseErrorKind, file_error, into_text, is_free_byte, read_dims,
    read_rows,
};
use crate::files::{self, FileError};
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
                let _ = grid.set_free(x as u32, y, true);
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

/// As [`read_map`] under `limits`: larger maps are refused as in [`parse_map_with`], and the
/// file is read no further than its header allows.
///
/// Only a regular file is read (a FIFO or device is refused unopened:
/// [`ParseErrorKind::NotRegularFile`]). Its first 64 KiB are read and, once they hold the
/// header, the rest is capped at what a `width × height` map can take: the header, then per row
/// two bytes per cell and two more (room for trailing blanks and `\r\n`), then 64 KiB for blank
/// lines at the end. A longer file is refused after reading one byte past that
/// ([`ParseErrorKind::LongerThanHeader`]); errors in the header are reported before the rest is
/// read. Files whose header does not fit in 64 KiB are capped at [`Limits::max_text_bytes`]
/// ([`ParseErrorKind::FileTooLarge`]).
///
/// ```
/// use adfa_grid_maps::{Limits, movingai::{ParseErrorKind, read_map_with}};
/// let path = std::env::temp_dir().join(format!("adfa-read-map-doc-{}.map", std::process::id()));
/// let mut text = b"type octile\nheight 1\nwidth 2\nmap\n..\n".to_vec();
/// text.resize(200_000, b'\n');
/// std::fs::write(&path, &text).unwrap();
/// let e = read_map_with(&path, &Limits::default()).unwrap_err();
/// assert!(matches!(e.kind, ParseErrorKind::LongerThanHeader { width: 2, height: 1, .. }));
/// std::fs::remove_file(&path).unwrap();
/// ```
///
/// # Errors
/// As [`read_map`], plus [`ParseErrorKind::NotRegularFile`],
/// [`ParseErrorKind::LongerThanHeader`] and [`ParseErrorKind::FileTooLarge`].
pub fn read_map_with(path: &Path, limits: &Limits) -> Result<GridMap, ParseError> {
    let text = read_map_text(path, limits)?;
    parse_map_with(&text, limits).map_err(|e| e.with_file(path))
}

/// Bytes of a map file read before its header caps the rest.
const HEADER_PREFIX: u64 = 64 * 1024;

/// Bytes allowed after the last row of a map (blank lines).
const TRAILING_SLACK: u64 = 64 * 1024;

/// The most bytes a map file with `header` bytes of header and `width × height` cells takes.
fn max_map_file_bytes(header: u64, width: u32, height: u32) -> u64 {
    let row = 2 * u64::from(width) + 2;
    header
        .saturating_add(u64::from(height).saturating_mul(row))
        .saturating_add(TRAILING_SLACK)
}

/// The text of the map file at `path`, read as [`read_map_with`] describes.
fn read_map_text(path: &Path, limits: &Limits) -> Result<String, ParseError> {
    use std::io::Read as _;
    let fail = |e| file_error(path, e);
    let max_bytes = limits.max_text_bytes();
    let mut file = files::open_regular(path).map_err(fail)?;
    let mut bytes = Vec::new();
    (&mut file)
        .take(HEADER_PREFIX)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(e.into()))?;
    if (bytes.len() as u64) < HEADER_PREFIX {
        // The whole file (a small map).
        return into_text(path, bytes);
    }
    // The complete, valid UTF-8 lines of the prefix.
    let valid = match std::str::from_utf8(&bytes) {
        Ok(s) => s,
        // Not UTF-8 (rather than a character cut at the end of the prefix): refused as such.
        Err(e) if e.error_len().is_some() => return into_text(path, bytes),
        Err(e) => std::str::from_utf8(&bytes[..e.valid_up_to()]).unwrap_or_default(),
    };
    let prefix = &valid[..valid.rfind('\n').map_or(0, |i| i + 1)];
    let mut lines = LineReader::new(prefix);
    let header_cap = match read_dims(&mut lines, true, limits) {
        Ok((width, height)) => {
            let header = (prefix.len() - lines.remaining_len()) as u64;
            let cap = max_map_file_bytes(header, width, height);
            (cap < max_bytes).then_some((cap, width, height))
        }
        // The header goes on past the prefix.
        Err(e)
            if matches!(e.kind, ParseErrorKind::MissingHeader { .. })
                && e.line == lines.eof_line() =>
        {
            None
        }
        Err(e) => return Err(e.with_file(path)),
    };
    let cap = header_cap.map_or(max_bytes, |(cap, _, _)| cap);
    match files::read_rest_capped(&mut file, &mut bytes, cap) {
        Ok(()) => into_text(path, bytes),
        Err(FileError::TooLarge { .. }) if header_cap.is_some() => {
            let (max_bytes, width, height) = header_cap.unwrap_or_default();
            Err(ParseError::new(
                0,
                ParseErrorKind::LongerThanHeader {
                    max_bytes,
                    width,
                    height,
                },
            )
            .with_file(path))
        }
        Err(e) => Err(fail(e)),
    }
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
    fn a_map_file_is_read_no_further_than_its_header_allows() {
        let dir = std::env::temp_dir().join(format!("adfa-map-cap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("m.map");
        let header = "type octile\nheight 3\nwidth 4\nmap\n";
        let body = "....\n....\n....\n";
        let allowed = max_map_file_bytes(header.len() as u64, 4, 3);
        // Exactly at the cap (rows, then blank lines): read and parsed.
        let mut text = format!("{header}{body}").into_bytes();
        text.resize(allowed as usize, b'\n');
        std::fs::write(&file, &text).unwrap();
        assert_eq!(read_map(&file).unwrap().width(), 4);
        // One byte more: refused, naming the cap.
        text.push(b'\n');
        std::fs::write(&file, &text).unwrap();
        let e = read_map(&file).unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::LongerThanHeader {
                max_bytes: allowed,
                width: 4,
                height: 3
            }
        );
        // A header error in a long file is reported from the prefix.
        let mut text = b"type octile\nheight x\n".to_vec();
        text.resize(1 << 20, b'.');
        std::fs::write(&file, &text).unwrap();
        let e = read_map(&file).unwrap_err();
        assert!(matches!(e.kind, ParseErrorKind::BadNumber { .. }), "{e}");
        assert_eq!(e.line, 2);
        // Bytes that are not UTF-8 in a long file: refused at their line.
        let mut text = b"type octile\nheight 2\n\xff\n".to_vec();
        text.resize(1 << 20, b'.');
        std::fs::write(&file, &text).unwrap();
        let e = read_map(&file).unwrap_err();
        assert_eq!((e.kind, e.line), (ParseErrorKind::NotUtf8, 3));
        // A header longer than the prefix (blank lines) falls back to the size limit.
        let mut text = vec![b'\n'; 100_000];
        text.extend_from_slice(format!("{header}{body}").as_bytes());
        std::fs::write(&file, &text).unwrap();
        assert_eq!(read_map(&file).unwrap().height(), 3);
        std::fs::remove_dir_all(&dir).unwrap();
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
