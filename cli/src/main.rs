//! The `adfa` command-line tool: see `adfa --help`.
#![forbid(unsafe_code)]

fn main() {
    std::process::exit(adfa_cli::cli::main_with_args(std::env::args_os()));
}
