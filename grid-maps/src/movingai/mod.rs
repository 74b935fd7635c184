//! Moving AI benchmark formats: `.map`, `.scen` (version 1) and the GPPC dynamic `version 2`
//! scenario with its `.patch` file.
//!
//! All parsers work on `&str` and report a [`ParseError`] carrying the 1-based line number and a
//! typed [`ParseErrorKind`]; the `read_*` functions read a file first (rejecting non-UTF-8 input)
//! and attach its path to any error. They read regular files only, and no more than a cap (see
//! [`crate::files`]): a FIFO or a device is refused unopened, and a map file is read no further
//! than its header allows. Input text repeated in an error message has its control characters
//! escaped ([`crate::quote`]). They never panic, and header values are validated before
//! anything is allocated, so arbitrary input is safe to feed them. Map and patch sizes are
//! checked against [`Limits::default`](crate::Limits) (a fixed 2²⁸ cells); the
//! `*_with` variants take other [`Limits`].
//!
//! Common conventions of every format:
//! - lines end in `\n` or `\r\n`; a leading UTF-8 byte-order mark is ignored;
//! - blank lines are ignored between header lines, scenario lines and patch blocks, and at the
//!   end of a file (but not in the middle of a map's rows);
//! - map rows may carry trailing spaces or tabs, which are not cells.
//!
//! ```
//! use adfa_grid_maps::movingai::{parse_map, parse_scen};
//! let grid = parse_map("type octile\nheight 2\nwidth 3\nmap\n..@\n.T.\n").unwrap();
//! assert_eq!((grid.width(), grid.height()), (3, 2));
//! assert!(!grid.is_free_xy(2, 0) && !grid.is_free_xy(1, 1));
//!
//! let scen = parse_scen("version 1\n0\tx.map\t3\t2\t0\t0\t2\t1\t2.41421356\n").unwrap();
//! assert_eq!(scen.queries[0].goal, (2, 1));
//! assert_eq!(scen.queries[0].tolerance, 1e-8);
//! ```

pub mod dynamic;
pub mod error;
pub mod map;
pub mod scen;

pub use dynamic::{
    DynamicCommand, DynamicScenario, Patch, PatchSet, ScenKind, detect_scen_kind,
    parse_dynamic_scen, parse_dynamic_scen_with, parse_patches, parse_patches_with,
    read_dynamic_scen, read_dynamic_scen_with, read_patches, read_patches_with,
};
pub use error::{ParseError, ParseErrorKind};
pub use map::{parse_map, parse_map_with, read_map, read_map_with, write_map};
pub use scen::{ScenQuery, Scenario, parse_scen, printed_tolerance, read_scen};

use std::path::Path;
use std::str::FromStr;

use crate::Limits;
use crate::files::{self, FileError};
use crate::quote;

/// Lines of a text with their 1-based numbers, without the `\n` / `\r\n` terminator.
#[derive(Clone, Debug)]
pub(crate) struct LineReader<'a> {
    rest: &'a str,
    line: usize,
}

impl<'a> LineReader<'a> {
    pub(crate) fn new(text: &'a str) -> Self {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        LineReader {
            rest: text,
            line: 0,
        }
    }

    /// The next line, blank or not.
    pub(crate) fn next_line(&mut self) -> Option<(usize, &'a str)> {
        if self.rest.is_empty() {
            return None;
        }
        let (line, rest) = match self.rest.split_once('\n') {
            Some((line, rest)) => (line, rest),
            None => (self.rest, ""),
        };
        self.rest = rest;
        self.line += 1;
        Some((self.line, line.strip_suffix('\r').unwrap_or(line)))
    }

    /// The next line that is not blank.
    pub(crate) fn next_nonblank(&mut self) -> Option<(usize, &'a str)> {
        while let Some((n, line)) = self.next_line() {
            if !is_blank(line) {
                return Some((n, line));
            }
        }
        None
    }

    /// Bytes not yet read.
    pub(crate) fn remaining_len(&self) -> usize {
        self.rest.len()
    }

    /// Whether everything not yet read is blank.
    pub(crate) fn rest_is_blank(&self) -> bool {
        is_blank(self.rest)
    }

    /// The number a line after the last one read would have: where "missing" content is
    /// reported at the end of the input.
    pub(crate) fn eof_line(&self) -> usize {
        self.line + 1
    }
}

pub(crate) fn is_blank(s: &str) -> bool {
    s.bytes().all(|b| b.is_ascii_whitespace())
}

/// At most 60 characters of `s`, for error messages, with control characters escaped
/// ([`quote::escaped`]).
pub(crate) fn snippet(s: &str) -> String {
    const MAX: usize = 60;
    let s = s.trim_ascii();
    match s.char_indices().nth(MAX) {
        Some((i, _)) => format!("{}…", quote::escaped(&s[..i])),
        None => quote::escaped(s).into_owned(),
    }
}

/// Parses a numeric field, reporting [`ParseErrorKind::BadNumber`] at `line`.
pub(crate) fn parse_num<T: FromStr>(
    field: &'static str,
    text: &str,
    line: usize,
) -> Result<T, ParseError> {
    text.parse().map_err(|_| {
        ParseError::new(
            line,
            ParseErrorKind::BadNumber {
                field,
                text: snippet(text),
            },
        )
    })
}

/// A [`FileError`] as an error of the whole file (line 0) at `path`.
pub(crate) fn file_error(path: &Path, e: FileError) -> ParseError {
    let kind = match e {
        FileError::NotRegular { what } => ParseErrorKind::NotRegularFile { what },
        FileError::TooLarge { max_bytes } => ParseErrorKind::FileTooLarge { max_bytes },
        FileError::Io(e) => ParseErrorKind::Io {
            kind: e.kind(),
            message: e.to_string(),
        },
    };
    ParseError::new(0, kind).with_file(path)
}

/// Reads a regular file as UTF-8 text of at most [`Limits::default`]'s
/// [`Limits::max_text_bytes`]; errors carry the path.
pub(crate) fn read_text(path: &Path) -> Result<String, ParseError> {
    read_text_limited(path, Limits::default().max_text_bytes())
}

/// Reads a regular file ([`files::open_regular`]) of at most `max_bytes` bytes as UTF-8 text
/// (a longer file is refused with [`ParseErrorKind::FileTooLarge`] after reading
/// `max_bytes + 1` bytes); errors carry the path.
pub(crate) fn read_text_limited(path: &Path, max_bytes: u64) -> Result<String, ParseError> {
    let bytes = files::read_capped(path, max_bytes).map_err(|e| file_error(path, e))?;
    into_text(path, bytes)
}

/// `bytes` as UTF-8 text, or [`ParseErrorKind::NotUtf8`] at the line of the first bad byte.
pub(crate) fn into_text(path: &Path, bytes: Vec<u8>) -> Result<String, ParseError> {
    String::from_utf8(bytes).map_err(|e| {
        let valid = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let line = 1 + bytes[..valid.min(bytes.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        ParseError::new(line, ParseErrorKind::NotUtf8).with_file(path)
    })
}

const INVALID: u8 = 0;
const FREE: u8 = 1;
const BLOCKED: u8 = 2;

/// Cell class of every byte: passable `.` `G` `S`, blocked `@` `O` `T` `W`, anything else invalid.
const CELL_CLASS: [u8; 256] = {
    let mut table = [INVALID; 256];
    table[b'.' as usize] = FREE;
    table[b'G' as usize] = FREE;
    table[b'S' as usize] = FREE;
    table[b'@' as usize] = BLOCKED;
    table[b'O' as usize] = BLOCKED;
    table[b'T' as usize] = BLOCKED;
    table[b'W' as usize] = BLOCKED;
    table
};

/// Whether a (validated) cell byte is passable.
#[inline]
pub(crate) fn is_free_byte(b: u8) -> bool {
    CELL_CLASS[b as usize] == FREE
}

/// Reads `height` rows of `width` cells from `lines`, handing each validated row (all bytes are
/// map-alphabet ASCII, exactly `width` of them) to `sink` with its row index.
pub(crate) fn read_rows(
    lines: &mut LineReader<'_>,
    width: u32,
    height: u32,
    mut sink: impl FnMut(u32, &[u8]),
) -> Result<(), ParseError> {
    let expected_rows = height as usize;
    for y in 0..height {
        let Some((n, raw)) = lines.next_line() else {
            return Err(ParseError::new(
                lines.eof_line(),
                ParseErrorKind::WrongRowCount {
                    found: y as usize,
                    expected: expected_rows,
                },
            ));
        };
        let row = raw.trim_end_matches([' ', '\t', '\r']);
        let bytes = row.as_bytes();
        if bytes.len() != width as usize || bytes.iter().any(|&b| CELL_CLASS[b as usize] == INVALID)
        {
            if let Some(i) = bytes
                .iter()
                .position(|&b| CELL_CLASS[b as usize] == INVALID)
            {
                // Every byte before `i` is ASCII, so `i` is a char boundary.
                let ch = row
                    .get(i..)
                    .and_then(|s| s.chars().next())
                    .unwrap_or('\u{fffd}');
                return Err(ParseError::new(
                    n,
                    ParseErrorKind::UnknownCell { ch, column: i },
                ));
            }
            if bytes.is_empty() && lines.rest_is_blank() {
                return Err(ParseError::new(
                    n,
                    ParseErrorKind::WrongRowCount {
                        found: y as usize,
                        expected: expected_rows,
                    },
                ));
            }
            return Err(ParseError::new(
                n,
                ParseErrorKind::WrongRowLength {
                    row: y as usize,
                    found: bytes.len(),
                    expected: width as usize,
                },
            ));
        }
        sink(y, bytes);
    }
    Ok(())
}

/// Reads the dimension header of a map (`want_type`: `type octile` required) or of a patch block:
/// `height`/`width` lines in either order, ended by `map`. Returns `(width, height)`, checked
/// with [`Limits::check_grid`].
pub(crate) fn read_dims(
    lines: &mut LineReader<'_>,
    want_type: bool,
    limits: &Limits,
) -> Result<(u32, u32), ParseError> {
    let mut ty: Option<usize> = None;
    let mut height: Option<(u32, usize)> = None;
    let mut width: Option<(u32, usize)> = None;
    let expected_key = if want_type {
        "`type octile`, `height`, `width` or `map`"
    } else {
        "`height`, `width` or `map`"
    };
    let map_line = loop {
        let Some((n, line)) = lines.next_nonblank() else {
            let expected = if want_type && ty.is_none() {
                "type octile"
            } else if height.is_none() {
                "height"
            } else if width.is_none() {
                "width"
            } else {
                "map"
            };
            return Err(ParseError::new(
                lines.eof_line(),
                ParseErrorKind::MissingHeader { expected },
            ));
        };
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
            "map" if value.is_none() => break n,
            "type" if want_type => {
                if ty.is_some() {
                    return Err(ParseError::new(
                        n,
                        ParseErrorKind::DuplicateHeader { name: "type" },
                    ));
                }
                if value != Some("octile") || extra {
                    return Err(bad("`type octile`"));
                }
                ty = Some(n);
            }
            "height" | "width" => {
                let (slot, name, shape) = if key == "height" {
                    (&mut height, "height", "`height <rows>`")
                } else {
                    (&mut width, "width", "`width <columns>`")
                };
                if slot.is_some() {
                    return Err(ParseError::new(n, ParseErrorKind::DuplicateHeader { name }));
                }
                let (Some(value), false) = (value, extra) else {
                    return Err(bad(shape));
                };
                *slot = Some((parse_num(name, value, n)?, n));
            }
            _ => return Err(bad(expected_key)),
        }
    };
    if want_type && ty.is_none() {
        return Err(ParseError::new(
            map_line,
            ParseErrorKind::MissingHeader {
                expected: "type octile",
            },
        ));
    }
    let Some((height, height_line)) = height else {
        return Err(ParseError::new(
            map_line,
            ParseErrorKind::MissingHeader { expected: "height" },
        ));
    };
    let Some((width, width_line)) = width else {
        return Err(ParseError::new(
            map_line,
            ParseErrorKind::MissingHeader { expected: "width" },
        ));
    };
    limits
        .check_grid(width, height)
        .map_err(|e| ParseError::new(height_line.max(width_line), e.into()))?;
    Ok((width, height))
}
