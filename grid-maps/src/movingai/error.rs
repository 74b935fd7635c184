//! Errors of the Moving AI parsers.

use std::fmt;
use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::{GridError, quote};

/// A parse failure: where it happened (file and 1-based line) and what went wrong.
///
/// Displays as `<file>:<line>: <message>`, or `line <line>: <message>` when no file is known.
/// Line 0 means the error concerns the whole file (for example an I/O error); the line part is
/// then left out. Text from the input (the file name, a shortened line, a character) is shown
/// with its control characters escaped ([`quote::escaped`]).
///
/// ```
/// use adfa_grid_maps::movingai::{parse_map, ParseErrorKind};
/// let err = parse_map("type octile\nheight 1\nwidth 3\nmap\n..\n").unwrap_err();
/// assert_eq!(err.line, 5);
/// assert!(matches!(err.kind, ParseErrorKind::WrongRowLength { row: 0, found: 2, expected: 3 }));
/// assert_eq!(err.to_string(), "line 5: row 0 has 2 cells, expected 3");
/// let err = err.with_file("maps/x.map".as_ref());
/// assert_eq!(err.to_string(), "maps/x.map:5: row 0 has 2 cells, expected 3");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ParseError {
    /// The file being parsed, when known (set by the `read_*` functions or [`ParseError::with_file`]).
    pub file: Option<PathBuf>,
    /// 1-based line number of the offending line; 0 when the error concerns the whole file.
    pub line: usize,
    /// What went wrong.
    pub kind: ParseErrorKind,
}

impl ParseError {
    /// An error at `line` (1-based, 0 = whole file) with no file attached.
    pub fn new(line: usize, kind: ParseErrorKind) -> Self {
        ParseError {
            file: None,
            line,
            kind,
        }
    }

    /// The same error, attributed to the file at `path`.
    pub fn with_file(mut self, path: &Path) -> Self {
        self.file = Some(path.to_path_buf());
        self
    }

    /// The same error, attributed to `line` (for example the line of the `P` command whose
    /// paste failed).
    pub fn at_line(mut self, line: usize) -> Self {
        self.line = line;
        self
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.file, self.line) {
            (Some(file), 0) => write!(f, "{}: {}", quote::path(file), self.kind),
            (Some(file), line) => write!(f, "{}:{line}: {}", quote::path(file), self.kind),
            (None, 0) => write!(f, "{}", self.kind),
            (None, line) => write!(f, "line {line}: {}", self.kind),
        }
    }
}

impl std::error::Error for ParseError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        // The kind's message is already part of ours; hand on what lies beneath it.
        std::error::Error::source(&self.kind)
    }
}

/// The ways a Moving AI file can be malformed.
///
/// Cell coordinates in variants (`row`, `column`, `x`, `y`) are 0-based map coordinates, as in
/// the rest of the crate; line numbers live in [`ParseError::line`].
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParseErrorKind {
    /// A required header line was not found.
    #[error("missing `{expected}` header")]
    MissingHeader {
        /// The header that was expected, e.g. `"height"` or `"version 1"`.
        expected: &'static str,
    },
    /// A header line that is not the one expected here (or has the wrong shape).
    #[error("expected {expected}, found `{found}`")]
    BadHeader {
        /// What was expected, e.g. `` "`type octile`" ``.
        expected: &'static str,
        /// The offending line (shortened when long).
        found: String,
    },
    /// A header that appears twice.
    #[error("duplicate `{name}` header")]
    DuplicateHeader {
        /// The header's key.
        name: &'static str,
    },
    /// A field that should be a number but is not one, or is out of range (e.g. negative
    /// coordinates, a height beyond `u32`).
    #[error("bad {field} `{text}`")]
    BadNumber {
        /// The field's name, e.g. `"height"` or `"start x"`.
        field: &'static str,
        /// The text found (shortened when long).
        text: String,
    },
    /// A `version` line with an unsupported version.
    #[error("unsupported version `{text}`, expected {expected}")]
    BadVersion {
        /// The version text found.
        text: String,
        /// The version this parser reads.
        expected: &'static str,
    },
    /// A map row with too few or too many cells.
    #[error("row {row} has {found} cells, expected {expected}")]
    WrongRowLength {
        /// 0-based row (`y`) within the map or patch.
        row: usize,
        /// Cells found (trailing whitespace excluded).
        found: usize,
        /// The declared width.
        expected: usize,
    },
    /// Fewer (or more) map rows than declared.
    #[error("found {found} rows, expected {expected}")]
    WrongRowCount {
        /// Rows found.
        found: usize,
        /// The declared height.
        expected: usize,
    },
    /// A character outside the map alphabet (`.` `G` `S` passable, `@` `O` `T` `W` blocked).
    #[error("unknown cell character '{}' in column {column}", quote::escaped_char(*ch))]
    UnknownCell {
        /// The character.
        ch: char,
        /// 0-based column (`x`) of the character.
        column: usize,
    },
    /// A scenario line with the wrong number of whitespace-separated fields.
    #[error("found {found} fields, expected {expected}")]
    WrongFieldCount {
        /// Fields found.
        found: usize,
        /// Fields required.
        expected: usize,
    },
    /// A dynamic-scenario command that is neither `P` nor `Q`.
    #[error("unknown command `{text}` (expected `P` or `Q`)")]
    UnknownCommand {
        /// The offending line (shortened when long).
        text: String,
    },
    /// A `patch <id>` block out of sequence.
    #[error("patch block numbered {found}, expected {expected}")]
    BadPatchId {
        /// The id found.
        found: usize,
        /// The id expected (blocks are numbered 0, 1, 2, … in order).
        expected: usize,
    },
    /// A patch file with fewer patch blocks than its `patches` header declares.
    #[error("found {found} patches, expected {expected}")]
    WrongPatchCount {
        /// Complete blocks found.
        found: usize,
        /// The declared count.
        expected: usize,
    },
    /// Non-blank text where the file should have ended.
    #[error("unexpected text `{text}` after the last block")]
    UnexpectedLine {
        /// The offending line (shortened when long).
        text: String,
    },
    /// A paste of a patch id the patch file does not have.
    #[error("patch {id} does not exist (the patch file has {count})")]
    UnknownPatch {
        /// The requested id.
        id: usize,
        /// Number of patches available.
        count: usize,
    },
    /// A paste whose rectangle does not fit the map.
    #[error(
        "patch {id} ({patch_width}x{patch_height}) at ({x}, {y}) does not fit the \
         {grid_width}x{grid_height} map"
    )]
    PatchOutOfBounds {
        /// The patch id.
        id: usize,
        /// Column of the paste's top-left corner.
        x: u32,
        /// Row of the paste's top-left corner.
        y: u32,
        /// Patch width.
        patch_width: u32,
        /// Patch height.
        patch_height: u32,
        /// Map width.
        grid_width: u32,
        /// Map height.
        grid_height: u32,
    },
    /// The file could not be read.
    #[error("cannot read file: {message}")]
    Io {
        /// The I/O error's kind (e.g. `NotFound`).
        kind: std::io::ErrorKind,
        /// The I/O error's message.
        message: String,
    },
    /// The path is not a regular file (a folder, FIFO, device or socket): refused unopened.
    #[error("cannot read file: not a regular file ({what})")]
    NotRegularFile {
        /// What it is, e.g. `"a FIFO"` or `"a character device"`.
        what: &'static str,
    },
    /// A map file longer than its header allows: reading stopped there.
    #[error(
        "file is longer than its header allows: more than {max_bytes} bytes for a \
         {width}x{height} map"
    )]
    LongerThanHeader {
        /// The most bytes a `width × height` map file can take (see
        /// [`read_map`](super::read_map)).
        max_bytes: u64,
        /// Declared width.
        width: u32,
        /// Declared height.
        height: u32,
    },
    /// A file longer than the reader accepts under its [`Limits`](crate::Limits).
    #[error("file is larger than {max_bytes} bytes, the most the size limit allows")]
    FileTooLarge {
        /// The largest size accepted.
        max_bytes: u64,
    },
    /// The file is not valid UTF-8 ([`ParseError::line`] is the line of the first bad byte).
    #[error("file is not valid UTF-8")]
    NotUtf8,
    /// Declared dimensions that no [`GridMap`](crate::GridMap) can hold (zero or too large).
    #[error(transparent)]
    Grid(#[from] GridError),
}
