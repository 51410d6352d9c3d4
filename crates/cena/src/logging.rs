//! Logging set-up shared by every binary: warnings by default, more with `-v`.

/// Installs a stderr subscriber; `RUST_LOG` overrides the verbosity flag.
pub fn init(verbose: u8) {
    let level = match verbose {
        0 => "warn",
        1 => "info",
        2 => "debug",
        _ => "trace",
    };
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(level));
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        // Colour codes only for a terminal, not in a log file or a pipe.
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .with_target(false)
        .without_time()
        .try_init();
}

/// Prints a scene's load warnings the one way every command does:
/// `file:line:col: warning: message` with the source line and a caret,
/// file by file (in the order each is first warned about), and in line
/// order within a file, whatever order the loader's passes found them in.
pub fn print_scene_warnings(scene: &cena_scene::Scene) {
    for w in in_source_order(&scene.warnings) {
        eprintln!("{}", w.render());
    }
}

fn in_source_order(warnings: &[cena_scene::Warning]) -> Vec<&cena_scene::Warning> {
    let mut files: Vec<&std::path::Path> = Vec::new();
    let mut keyed: Vec<_> = warnings
        .iter()
        .map(|w| {
            let file = match files.iter().position(|f| *f == w.span.file) {
                Some(i) => i,
                None => {
                    files.push(&w.span.file);
                    files.len() - 1
                }
            };
            ((file, w.span.line, w.span.col), w)
        })
        .collect();
    keyed.sort_by_key(|(key, _)| *key);
    keyed.into_iter().map(|(_, w)| w).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use cena_scene::{Span, Warning};

    fn warning(file: &str, line: u32, col: u32) -> Warning {
        Warning {
            span: Span {
                file: file.into(),
                line,
                col,
            },
            message: format!("{file} {line}"),
        }
    }

    #[test]
    fn warnings_come_file_by_file_in_line_order() {
        let ws = [
            warning("main.xml", 9, 1),
            warning("inc.xml", 3, 2),
            warning("main.xml", 2, 5),
            warning("inc.xml", 1, 1),
            warning("main.xml", 2, 1),
        ];
        let order: Vec<_> = in_source_order(&ws)
            .iter()
            .map(|w| {
                (
                    w.span.file.to_string_lossy().into_owned(),
                    w.span.line,
                    w.span.col,
                )
            })
            .collect();
        let expect = [
            ("main.xml", 2, 1),
            ("main.xml", 2, 5),
            ("main.xml", 9, 1),
            ("inc.xml", 1, 1),
            ("inc.xml", 3, 2),
        ];
        let expect: Vec<_> = expect
            .iter()
            .map(|(f, l, c)| (f.to_string(), *l, *c))
            .collect();
        assert_eq!(order, expect);
    }
}
