//! The course's `generator` binary: `generator <primitive> ... <out>`,
//! sharing all of its code with `cena generate` through `cena-cli`. It
//! uses nothing of `cena`'s library, so it links no window, GPU or X11
//! code (and runs none of it before `main`).

use std::process::ExitCode;

use cena_cli::generate::{HELP, generate_from_args};
use cena_cli::{HugePageAllocator, UsageError};

/// The generator's few, large, short-lived buffers get huge pages. Only
/// here: a long-running process that allocates a large block every frame
/// (`cena bench`'s readback) is better served by the system allocator,
/// which keeps freed blocks for the next one instead of mapping anew.
#[global_allocator]
static ALLOCATOR: HugePageAllocator = HugePageAllocator;

fn main() -> ExitCode {
    let mut args = Vec::new();
    for (i, a) in std::env::args_os().skip(1).enumerate() {
        match a.into_string() {
            Ok(s) => args.push(s),
            Err(_) => {
                return cena_cli::exit_code(Err(UsageError(format!(
                    "argument {} is not valid UTF-8",
                    i + 1
                ))
                .into()));
            }
        }
    }
    match args.first().map(String::as_str) {
        Some("-h" | "--help" | "help") => {
            print!("{HELP}");
            return ExitCode::SUCCESS;
        }
        Some("-V" | "--version") => {
            println!("generator (cena) {}", env!("CARGO_PKG_VERSION"));
            return ExitCode::SUCCESS;
        }
        None => {
            eprint!("{HELP}");
            return ExitCode::from(2);
        }
        _ => {}
    }
    cena_cli::generate::wake_cores_for(&args);
    let force = args.iter().any(|a| a == "--force");
    cena_cli::exit_code(generate_from_args(&args, force).map(|_| ()))
}
