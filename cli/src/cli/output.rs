//! Everything the commands write to stdout and stderr goes through here, so that writing
//! never panics (`println!` panics when the write fails):
//!
//! - a **closed stdout pipe** (`adfa ... | head -c 10`) ends the output quietly: nothing more is
//!   written, nothing is said on stderr, and the exit code is the command's own (as if the
//!   output had been read);
//! - **any other stdout error** (a full disk, `> /dev/full`) is an error of the command: one
//!   line `adfa: cannot write output: …` on stderr and exit 2;
//! - **stderr** is written with errors ignored: a closed or full stderr loses the message, and
//!   the exit code still tells what happened.
//!
//! Messages for stderr have their control characters escaped ([`quote::escaped`]), whatever
//! their origin, as a last guard for text from input (file names, file contents, arguments).

use super::CliError;
use adfa_grid_maps::quote;
use std::io::{self, Write};
use std::sync::atomic::{AtomicBool, Ordering};

/// Set once stdout turned out to be a closed pipe: later output is dropped.
static STDOUT_CLOSED: AtomicBool = AtomicBool::new(false);

/// Writes `text` to stdout and flushes it.
///
/// # Errors
/// `cannot write output: …` for any write error but a closed pipe (see the module).
pub fn print(text: &str) -> Result<(), CliError> {
    write_to(&mut io::stdout().lock(), text.as_bytes(), &STDOUT_CLOSED)
}

/// [`print`] on any writer, with its own closed flag.
fn write_to(w: &mut impl Write, bytes: &[u8], closed: &AtomicBool) -> Result<(), CliError> {
    if closed.load(Ordering::Relaxed) {
        return Ok(());
    }
    match w.write_all(bytes).and_then(|()| w.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {
            closed.store(true, Ordering::Relaxed);
            Ok(())
        }
        Err(e) => Err(CliError::new(format!("cannot write output: {e}"))),
    }
}

/// Writes `text` to stderr as it is (clap's usage text), ignoring errors.
pub fn eprint_raw(text: &str) {
    let _ = io::stderr().lock().write_all(text.as_bytes());
}

/// The one stderr line of a failed command, `adfa: <message>`: line breaks become spaces and
/// control characters are escaped. Errors writing it are ignored.
pub fn error_line(message: &str) {
    let line = message.replace(['\n', '\r'], " ");
    let _ = writeln!(io::stderr().lock(), "adfa: {}", quote::escaped(&line));
}

/// `print!` through [`print`]: evaluates to `Result<(), CliError>`.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::output::print(&format!($($arg)*))
    };
}

/// `println!` through [`print`]: evaluates to `Result<(), CliError>`.
macro_rules! outln {
    () => {
        $crate::cli::output::print("\n")
    };
    ($($arg:tt)*) => {
        $crate::cli::output::print(&format!("{}\n", format_args!($($arg)*)))
    };
}

pub(crate) use {out, outln};

#[cfg(test)]
mod tests {
    use super::*;

    /// A writer that fails with `kind` after `ok` bytes.
    struct Failing {
        ok: usize,
        kind: io::ErrorKind,
        written: Vec<u8>,
    }

    impl Write for Failing {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if self.written.len() >= self.ok {
                return Err(io::Error::from(self.kind));
            }
            let n = buf.len().min(self.ok - self.written.len());
            self.written.extend_from_slice(&buf[..n]);
            Ok(n)
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn a_closed_pipe_ends_output_quietly_and_other_errors_are_one_message() {
        let closed = AtomicBool::new(false);
        let mut w = Failing {
            ok: 4,
            kind: io::ErrorKind::BrokenPipe,
            written: Vec::new(),
        };
        assert!(write_to(&mut w, b"0123456789", &closed).is_ok());
        assert!(closed.load(Ordering::Relaxed));
        // Later output is dropped without trying.
        w.ok = usize::MAX;
        assert!(write_to(&mut w, b"more", &closed).is_ok());
        assert_eq!(w.written, b"0123");

        let closed = AtomicBool::new(false);
        let mut w = Failing {
            ok: 0,
            kind: io::ErrorKind::StorageFull,
            written: Vec::new(),
        };
        let e = write_to(&mut w, b"x", &closed).unwrap_err();
        assert!(e.0.starts_with("cannot write output: "), "{e}");
        assert!(!closed.load(Ordering::Relaxed));
    }
}
