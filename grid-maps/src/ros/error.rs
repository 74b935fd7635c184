//! Errors of the ROS map reader and writer.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::GridError;

/// What went wrong reading or writing a ROS map; displays as one line, prefixed by the file.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMapError {
    /// The file concerned (the YAML or its image), when known.
    pub file: Option<PathBuf>,
    /// What went wrong.
    pub kind: RosMapErrorKind,
}

/// The kinds of [`RosMapError`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RosMapErrorKind {
    /// The file could not be read or written.
    #[error("{0}")]
    Io(String),
    /// The file is longer than the reader accepts.
    #[error("file of {bytes} bytes exceeds the limit of {limit} bytes")]
    FileTooLarge {
        /// Its size.
        bytes: u64,
        /// The limit in force.
        limit: u64,
    },
    /// The YAML text is not UTF-8 or not YAML.
    #[error("not a YAML map description: {0}")]
    Yaml(String),
    /// The YAML document is not a mapping of keys to values.
    #[error("the YAML document is not a mapping of keys (image, resolution, origin, ...)")]
    NotAMapping,
    /// A required key is absent.
    #[error("missing key '{0}'")]
    MissingKey(&'static str),
    /// A key has a value of the wrong type or range.
    #[error("key '{key}': {message}")]
    BadValue {
        /// The key.
        key: &'static str,
        /// What is wrong with its value.
        message: String,
    },
    /// The thresholds are not `0 <= free_thresh < occupied_thresh <= 1`.
    #[error(
        "thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1, got free_thresh {free} and occupied_thresh {occupied}"
    )]
    Thresholds {
        /// `free_thresh`.
        free: f64,
        /// `occupied_thresh`.
        occupied: f64,
    },
    /// The image is not a PGM/PPM or PNG file, or uses a variant this reader does not support.
    #[error("unsupported image: {0}")]
    UnsupportedImage(String),
    /// The image data is malformed.
    #[error("bad image: {0}")]
    BadImage(String),
    /// The image's size is empty or over the memory limit.
    #[error("{0}")]
    Grid(#[from] GridError),
}

impl RosMapError {
    /// An error of `kind` with no file attached.
    pub fn new(kind: RosMapErrorKind) -> Self {
        RosMapError { file: None, kind }
    }

    /// The same error, attributed to `path` (unless it already names a file).
    pub fn with_file(mut self, path: &Path) -> Self {
        if self.file.is_none() {
            self.file = Some(path.to_path_buf());
        }
        self
    }
}

impl From<RosMapErrorKind> for RosMapError {
    fn from(kind: RosMapErrorKind) -> Self {
        RosMapError::new(kind)
    }
}

impl From<GridError> for RosMapError {
    fn from(e: GridError) -> Self {
        RosMapError::new(RosMapErrorKind::Grid(e))
    }
}

impl fmt::Display for RosMapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(p) => write!(f, "{}: {}", p.display(), self.kind),
            None => write!(f, "{}", self.kind),
        }
    }
}

impl std::error::Error for RosMapError {}
