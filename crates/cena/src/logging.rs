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
        .event_format(Plain)
        .try_init();
}

/// Log lines in the form the scene's own warnings take: `FILE:LINE:COL:
/// warning: …` when the message starts with a place, else `warning: …`;
/// info lines bare. No colour codes, no level column, so a log file or a
/// grep reads the same as the terminal.
struct Plain;

impl<S, N> tracing_subscriber::fmt::FormatEvent<S, N> for Plain
where
    S: tracing::Subscriber + for<'a> tracing_subscriber::registry::LookupSpan<'a>,
    N: for<'a> tracing_subscriber::fmt::FormatFields<'a> + 'static,
{
    fn format_event(
        &self,
        ctx: &tracing_subscriber::fmt::FmtContext<'_, S, N>,
        mut writer: tracing_subscriber::fmt::format::Writer<'_>,
        event: &tracing::Event<'_>,
    ) -> std::fmt::Result {
        let mut message = String::new();
        ctx.field_format().format_fields(
            tracing_subscriber::fmt::format::Writer::new(&mut message),
            event,
        )?;
        writeln!(
            writer,
            "{}",
            with_level(*event.metadata().level(), &message)
        )
    }
}

/// `message` with its level word, after its leading `file:line:col: ` if any.
fn with_level(level: tracing::Level, message: &str) -> String {
    let word = match level {
        tracing::Level::ERROR => "error",
        tracing::Level::WARN => "warning",
        tracing::Level::INFO => return message.to_string(),
        tracing::Level::DEBUG => "debug",
        tracing::Level::TRACE => "trace",
    };
    match leading_place(message) {
        Some(end) => format!("{}: {word}: {}", &message[..end], &message[end + 2..]),
        None => format!("{word}: {message}"),
    }
}

/// The length of a leading `path:LINE:COL` followed by `": "`.
fn leading_place(message: &str) -> Option<usize> {
    let end = message.find(": ")?;
    let mut parts = message[..end].rsplitn(3, ':');
    let col = parts.next()?;
    let line = parts.next()?;
    let path = parts.next()?;
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    (digits(col) && digits(line) && !path.is_empty() && !path.contains(' ')).then_some(end)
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
            let file = match files.iter().position(|f| **f == *w.span.file) {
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
    fn log_lines_put_the_level_after_the_place() {
        use tracing::Level;
        assert_eq!(
            with_level(Level::WARN, "s.xml:3:46: cannot load texture"),
            "s.xml:3:46: warning: cannot load texture"
        );
        assert_eq!(
            with_level(Level::WARN, "lights: 300, but at most 256"),
            "warning: lights: 300, but at most 256"
        );
        assert_eq!(
            with_level(Level::INFO, "rendering on lavapipe"),
            "rendering on lavapipe"
        );
        assert_eq!(with_level(Level::ERROR, "a:1:2: b"), "a:1:2: error: b");
        assert_eq!(
            with_level(Level::WARN, "in 12:30: late"),
            "warning: in 12:30: late"
        );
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
