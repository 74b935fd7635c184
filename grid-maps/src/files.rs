//! Reading user-supplied files and writing output files, safely.
//!
//! Every reader of a user path in adfa (maps, scenario files, patch files, JSON graphs) opens
//! it with [`open_regular`] and reads at most a byte cap with [`read_capped`]:
//!
//! - only **regular files** are read. A FIFO would block the reader forever and a device such
//!   as `/dev/zero` never ends, so anything else (folder, FIFO, device, socket) is refused with
//!   [`FileError::NotRegular`] *before it is opened* (from `std::fs::metadata` of the path).
//!   The path could be swapped for a FIFO between that check and the open: on Unix the open
//!   is non-blocking (`O_NONBLOCK`, which regular files ignore), so even then it returns at
//!   once, and the opened handle's own metadata is checked again;
//! - reading stops one byte past the cap ([`Read::take`]), so an over-long file costs at most
//!   the cap in memory and time before [`FileError::TooLarge`].
//!
//! Output files are written with [`write_whole`]: to a temporary file in the same folder,
//! renamed over the target only once everything was written, so a full disk leaves the old
//! file (or none), never a truncated one.
//!
//! ```
//! use adfa_grid_maps::files::{FileError, read_capped, write_whole};
//! use std::io::Write as _;
//! let dir = std::env::temp_dir().join(format!("adfa-files-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! let file = dir.join("a.txt");
//! write_whole(&file, |w| w.write_all(b"hello")).unwrap();
//! assert_eq!(read_capped(&file, 5).unwrap(), b"hello");
//! assert!(matches!(read_capped(&file, 4), Err(FileError::TooLarge { max_bytes: 4 })));
//! assert!(matches!(read_capped(&dir, 4), Err(FileError::NotRegular { what: "a directory" })));
//! std::fs::remove_dir_all(&dir).unwrap();
//! ```

use std::fs::{File, Metadata, OpenOptions};
use std::io::{self, BufWriter, Read};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use thiserror::Error;

/// Why a file could not be read.
#[derive(Debug, Error)]
pub enum FileError {
    /// The path names something other than a regular file.
    #[error("cannot read file: not a regular file ({what})")]
    NotRegular {
        /// What it is: `"a directory"`, `"a FIFO"`, `"a character device"`, …
        what: &'static str,
    },
    /// The file is longer than the cap.
    #[error("file is larger than {max_bytes} bytes, the most the size limit allows")]
    TooLarge {
        /// The largest size accepted.
        max_bytes: u64,
    },
    /// Opening or reading failed.
    #[error("cannot read file: {0}")]
    Io(#[from] io::Error),
}

/// What a non-regular file is, for [`FileError::NotRegular`].
fn kind_of(meta: &Metadata) -> Option<&'static str> {
    let ty = meta.file_type();
    if ty.is_file() {
        return None;
    }
    if ty.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if ty.is_fifo() {
            return Some("a FIFO");
        }
        if ty.is_char_device() {
            return Some("a character device");
        }
        if ty.is_block_device() {
            return Some("a block device");
        }
        if ty.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a file")
}

fn check_regular(meta: &Metadata) -> Result<(), FileError> {
    match kind_of(meta) {
        None => Ok(()),
        Some(what) => Err(FileError::NotRegular { what }),
    }
}

/// Opens `path` for reading if it is a regular file (symbolic links followed).
///
/// # Errors
/// [`FileError::NotRegular`] for a folder, FIFO, device or socket, without opening it;
/// [`FileError::Io`] when it does not exist or cannot be opened.
pub fn open_regular(path: &Path) -> Result<File, FileError> {
    check_regular(&std::fs::metadata(path)?)?;
    let mut options = OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        // Returns at once should the path have become a FIFO since the check above.
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path)?;
    check_regular(&file.metadata()?)?;
    Ok(file)
}

/// Appends what is left of `reader`, at most `max_bytes` bytes in all in `buf` (counting what
/// `buf` already holds).
///
/// # Errors
/// [`FileError::TooLarge`] after reading one byte more than allowed; [`FileError::Io`].
pub fn read_rest_capped(
    reader: &mut impl Read,
    buf: &mut Vec<u8>,
    max_bytes: u64,
) -> Result<(), FileError> {
    let room = max_bytes.saturating_sub(buf.len() as u64);
    reader.take(room.saturating_add(1)).read_to_end(buf)?;
    if buf.len() as u64 > max_bytes {
        return Err(FileError::TooLarge { max_bytes });
    }
    Ok(())
}

/// The bytes of the regular file `path`, at most `max_bytes` of them.
///
/// # Errors
/// As [`open_regular`] and [`read_rest_capped`].
pub fn read_capped(path: &Path, max_bytes: u64) -> Result<Vec<u8>, FileError> {
    let mut file = open_regular(path)?;
    let mut buf = Vec::new();
    read_rest_capped(&mut file, &mut buf, max_bytes)?;
    Ok(buf)
}

/// Writes a file whole: `write` fills a temporary file next to `path` (named
/// `.NAME.PID-N.tmp`), which is flushed, synced and renamed over `path`. On any error the
/// temporary file is removed and `path` is left as it was, so a full disk never leaves a
/// truncated file behind.
///
/// A `path` that exists and is neither a regular file nor a folder (`/dev/stdout`, a FIFO,
/// `/dev/full`) is written in place: it cannot be replaced. A symbolic link is followed (its
/// target is replaced, not the link).
///
/// # Errors
/// Any error of creating, writing, syncing or renaming; the error of `write` itself.
pub fn write_whole(
    path: &Path,
    write: impl FnOnce(&mut BufWriter<File>) -> io::Result<()>,
) -> io::Result<()> {
    let mut target = PathBuf::from(path);
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            if let Ok(resolved) = std::fs::canonicalize(path) {
                target = resolved;
            }
        }
        _ => {}
    }
    if let Ok(meta) = std::fs::metadata(&target) {
        if !meta.is_file() && !meta.is_dir() {
            let mut w = BufWriter::new(OpenOptions::new().write(true).open(&target)?);
            write(&mut w)?;
            w.into_inner().map_err(io::IntoInnerError::into_error)?;
            return Ok(());
        }
    }
    let name = target.file_name().ok_or_else(|| {
        io::Error::new(io::ErrorKind::InvalidInput, "the path does not name a file")
    })?;
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let tmp_name = format!(
        ".{}.{}-{}.tmp",
        name.to_string_lossy(),
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    );
    let tmp = target.with_file_name(tmp_name);
    let file = OpenOptions::new().write(true).create_new(true).open(&tmp)?;
    let result = (|| {
        let mut w = BufWriter::new(file);
        write(&mut w)?;
        let file = w.into_inner().map_err(io::IntoInnerError::into_error)?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&tmp, &target)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write as _;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("adfa-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn names(d: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_failed_write_leaves_the_old_file_and_no_temporary() {
        let d = dir("fail");
        let f = d.join("out.svg");
        std::fs::write(&f, "old, complete").unwrap();
        let e = write_whole(&f, |w| {
            w.write_all(&[b'x'; 100_000])?;
            Err(io::Error::new(io::ErrorKind::StorageFull, "disk full"))
        })
        .unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::StorageFull);
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "old, complete");
        assert_eq!(names(&d), ["out.svg"]);
        // Without an old file, nothing is left at all.
        let g = d.join("new.svg");
        assert!(write_whole(&g, |_| Err(io::Error::other("no"))).is_err());
        assert_eq!(names(&d), ["out.svg"]);
        // A good write replaces the file.
        write_whole(&f, |w| w.write_all(b"new")).unwrap();
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "new");
        assert_eq!(names(&d), ["out.svg"]);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn devices_are_written_in_place_and_refused_as_input() {
        // `/dev/null` stays a device.
        write_whole(Path::new("/dev/null"), |w| w.write_all(b"x")).unwrap();
        assert!(!std::fs::metadata("/dev/null").unwrap().is_file());
        if Path::new("/dev/full").exists() {
            let e = write_whole(Path::new("/dev/full"), |w| w.write_all(&[0; 10_000]));
            assert!(e.is_err());
        }
        assert!(matches!(
            read_capped(Path::new("/dev/zero"), 1 << 30),
            Err(FileError::NotRegular {
                what: "a character device"
            })
        ));
        assert!(matches!(
            read_capped(Path::new("/nonexistent/x"), 10),
            Err(FileError::Io(e)) if e.kind() == io::ErrorKind::NotFound
        ));
    }

    #[test]
    fn reading_stops_one_byte_past_the_cap() {
        let d = dir("cap");
        let f = d.join("a");
        std::fs::write(&f, [7u8; 1000]).unwrap();
        assert_eq!(read_capped(&f, 1000).unwrap().len(), 1000);
        let mut file = open_regular(&f).unwrap();
        let mut buf = vec![0; 10];
        assert!(matches!(
            read_rest_capped(&mut file, &mut buf, 500),
            Err(FileError::TooLarge { max_bytes: 500 })
        ));
        assert_eq!(buf.len(), 501);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
