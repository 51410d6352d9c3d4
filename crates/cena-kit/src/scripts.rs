//! Generator commands from a test's own script: `test_N_M.sh`, `.bat` or
//! `.cmd` beside the scene, or a `Makefile` in its folder.
//!
//! Scripts are read, never run. A line (continuations joined: `\` in shell
//! and make, `^` in batch files) is split into commands at `&&`, `||`,
//! `;` and `|`, and into words with quotes removed. A command whose word
//! names a program called `generator` (any folder, any case, `.exe` or not:
//! `./generator`, `..\build\generator.exe`) gives the words after it up to
//! the first model file. Comments (`#`, `rem`, `::`) are skipped, and
//! simple variables are expanded: `NAME=value` (shell), `set NAME=value`
//! (batch), `NAME = value` / `:=` / `?=` (make), used as `$NAME`,
//! `${NAME}`, `$(NAME)` or `%NAME%`; in a Makefile `$@` is the rule's
//! target.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use cena_source::Source;

use crate::commands::{self, GeneratorCommand};

/// The scripts in `source` that may hold a test's generator commands, in
/// the order they are read: the test's own `.sh`, `.bat` and `.cmd`, then
/// the folder's Makefile.
pub fn scripts_for(source: &dyn Source, xml: &Path) -> Vec<PathBuf> {
    let Some(dir) = xml.parent() else {
        return Vec::new();
    };
    let stem = xml
        .file_stem()
        .map(|s| s.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let Ok(entries) = source.list(dir) else {
        return Vec::new();
    };
    let mut own = Vec::new();
    let mut makefiles = Vec::new();
    for entry in entries {
        let path = dir.join(&entry);
        if !source.is_file(&path) {
            continue;
        }
        let name = entry.to_ascii_lowercase();
        let is_own = ["sh", "bat", "cmd"]
            .iter()
            .any(|ext| name == format!("{stem}.{ext}"));
        if is_own {
            own.push(path);
        } else if name == "makefile" || name == "gnumakefile" {
            makefiles.push(path);
        }
    }
    own.sort();
    makefiles.sort();
    own.extend(makefiles);
    own
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Shell,
    Batch,
    Make,
}

fn kind_of(path: &Path) -> Kind {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if name.ends_with(".bat") || name.ends_with(".cmd") {
        Kind::Batch
    } else if name.ends_with("makefile") {
        Kind::Make
    } else {
        Kind::Shell
    }
}

/// Every generator command in the script at `path` in `source`, in order,
/// each knowing its file, line and column.
pub fn read_script(source: &dyn Source, path: &Path) -> std::io::Result<Vec<GeneratorCommand>> {
    let bytes = source.read(path)?;
    let text = String::from_utf8_lossy(&bytes);
    let mut cmds = parse_script(&text, kind_of(path));
    for c in &mut cmds {
        c.origin = path.to_path_buf();
    }
    Ok(cmds)
}

/// A logical line: the text with continuations joined, and where it began.
struct Logical {
    text: String,
    line: usize,
    /// Whether it began with a tab (a Makefile recipe line).
    recipe: bool,
}

fn logical_lines(text: &str, kind: Kind) -> Vec<Logical> {
    let cont = if kind == Kind::Batch { '^' } else { '\\' };
    let mut out: Vec<Logical> = Vec::new();
    let mut pending: Option<Logical> = None;
    for (i, raw) in text.lines().enumerate() {
        let raw = raw.trim_end_matches('\r');
        let (body, continues) = match raw.trim_end().strip_suffix(cont) {
            Some(b) => (b.to_string(), true),
            None => (raw.to_string(), false),
        };
        match pending.as_mut() {
            Some(p) => {
                p.text.push(' ');
                p.text.push_str(&body);
            }
            None => {
                pending = Some(Logical {
                    recipe: raw.starts_with('\t'),
                    text: body,
                    line: i + 1,
                });
            }
        }
        if !continues && let Some(p) = pending.take() {
            out.push(p);
        }
    }
    out.extend(pending);
    out
}

/// Splits a command line into words, removing quotes; `#` at a word's
/// start begins a comment in shell and make.
fn words(text: &str, kind: Kind) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quote: Option<char> = None;
    let mut in_word = false;
    for ch in text.chars() {
        match quote {
            Some(q) if ch == q => quote = None,
            Some(_) => cur.push(ch),
            None if ch == '"' || (ch == '\'' && kind != Kind::Batch) => {
                quote = Some(ch);
                in_word = true;
            }
            None if ch.is_whitespace() => {
                if in_word {
                    out.push(std::mem::take(&mut cur));
                    in_word = false;
                }
            }
            None if ch == '#' && !in_word && kind != Kind::Batch => break,
            None => {
                cur.push(ch);
                in_word = true;
            }
        }
    }
    if in_word {
        out.push(cur);
    }
    out
}

/// Expands `$NAME`, `${NAME}`, `$(NAME)`, `%NAME%` and `$@`.
fn expand(text: &str, vars: &HashMap<String, String>, target: Option<&str>) -> String {
    let mut out = String::with_capacity(text.len());
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    let name_char = |c: char| c.is_ascii_alphanumeric() || c == '_';
    while i < chars.len() {
        let c = chars[i];
        if c == '$' && i + 1 < chars.len() {
            let next = chars[i + 1];
            if next == '@'
                && let Some(t) = target
            {
                out.push_str(t);
                i += 2;
                continue;
            }
            let close = match next {
                '{' => Some('}'),
                '(' => Some(')'),
                _ => None,
            };
            if let Some(close) = close
                && let Some(len) = chars[i + 2..].iter().position(|&x| x == close)
            {
                let name: String = chars[i + 2..i + 2 + len].iter().collect();
                if let Some(v) = vars.get(&name) {
                    out.push_str(v);
                    i += 3 + len;
                    continue;
                }
            } else if close.is_none() {
                let len = chars[i + 1..].iter().take_while(|&&x| name_char(x)).count();
                let name: String = chars[i + 1..i + 1 + len].iter().collect();
                if let Some(v) = vars.get(&name) {
                    out.push_str(v);
                    i += 1 + len;
                    continue;
                }
            }
        } else if c == '%'
            && let Some(len) = chars[i + 1..].iter().position(|&x| x == '%')
        {
            let name: String = chars[i + 1..i + 1 + len].iter().collect();
            if let Some(v) = vars.get(&name.to_ascii_uppercase()) {
                out.push_str(v);
                i += 2 + len;
                continue;
            }
        }
        out.push(c);
        i += 1;
    }
    out
}

/// A variable assignment on this line, if it is one.
fn assignment(text: &str, kind: Kind) -> Option<(String, String)> {
    let t = text.trim();
    let t = match kind {
        Kind::Batch => {
            let lower = t.to_ascii_lowercase();
            let rest = lower.strip_prefix("set ").map(|_| t[4..].trim())?;
            let (n, v) = rest.trim_matches('"').split_once('=')?;
            return Some((n.trim().to_ascii_uppercase(), v.trim().to_string()));
        }
        Kind::Shell => t.strip_prefix("export ").unwrap_or(t),
        Kind::Make => t,
    };
    let (n, v) = if kind == Kind::Make {
        let at = t.find('=')?;
        let name = t[..at].trim_end_matches([':', '?', '+']).trim();
        (name, t[at + 1..].trim())
    } else {
        let (n, v) = t.split_once('=')?;
        if n.contains(char::is_whitespace) || v.starts_with(char::is_whitespace) {
            return None;
        }
        (n, v)
    };
    let ok = !n.is_empty() && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    let value = words(v, kind).join(" ");
    ok.then(|| (n.to_string(), value))
}

fn is_comment(text: &str, kind: Kind) -> bool {
    let t = text
        .trim_start()
        .trim_start_matches('@')
        .to_ascii_lowercase();
    match kind {
        Kind::Batch => t.starts_with("rem ") || t == "rem" || t.starts_with("::"),
        _ => t.starts_with('#'),
    }
}

fn parse_script(text: &str, kind: Kind) -> Vec<GeneratorCommand> {
    let mut vars: HashMap<String, String> = HashMap::new();
    let mut target: Option<String> = None;
    let mut out = Vec::new();
    for l in logical_lines(text, kind) {
        if is_comment(&l.text, kind) || l.text.trim().is_empty() {
            continue;
        }
        if kind == Kind::Make && !l.recipe {
            if let Some((n, v)) = assignment(&l.text, kind) {
                let v = expand(&v, &vars, None);
                vars.insert(n, v);
                continue;
            }
            if let Some((t, _)) = l.text.split_once(':') {
                target = t.split_whitespace().next().map(str::to_string);
                continue;
            }
        }
        if kind != Kind::Make
            && let Some((n, v)) = assignment(&l.text, kind)
        {
            let v = expand(&v, &vars, None);
            vars.insert(n, v);
            continue;
        }
        let line = expand(&l.text, &vars, target.as_deref());
        for part in line.split(['&', ';', '|']) {
            let ws = words(part, kind);
            let Some(g) = ws.iter().position(|w| commands::is_generator(w)) else {
                continue;
            };
            let after: Vec<&str> = ws[g + 1..].iter().map(String::as_str).collect();
            // The column of the generator word in the line as written.
            let col = l
                .text
                .to_ascii_lowercase()
                .find("generator")
                .map_or(1, |i| l.text[..i].chars().count() + 1);
            if let Some(cmd) = commands::from_words(&after, l.line, col) {
                out.push(cmd);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spelled(cmds: &[GeneratorCommand]) -> Vec<String> {
        cmds.iter().map(|c| c.words.join(" ")).collect()
    }

    #[test]
    fn shell_scripts_with_paths_variables_and_continuations() {
        let sh = "#!/bin/sh\n# make the models\nGEN=../build/generator\nOUT=models\n\
                  $GEN sphere 1 10 10 $OUT/sphere.3d && echo done\n\
                  \"${GEN}\" box 2 \\\n  3 box.3d # a comment\n\
                  ./generator cone 1 2 4 3 'cone.3d'\n\
                  echo generator is not run here\n";
        let cmds = parse_script(sh, Kind::Shell);
        assert_eq!(
            spelled(&cmds),
            [
                "sphere 1 10 10 models/sphere.3d",
                "box 2 3 box.3d",
                "cone 1 2 4 3 cone.3d"
            ]
        );
        assert_eq!((cmds[0].line, cmds[1].line, cmds[2].line), (5, 6, 8));
        assert_eq!(cmds[2].col, 3);
    }

    #[test]
    fn batch_files_with_exe_set_and_rem() {
        let bat = "@echo off\r\nrem generator sphere 9 9 9 no.3d\r\n:: nor this generator plane 1 x.3d\r\n\
                   set GEN=..\\build\\Release\\generator.exe\r\n\
                   %GEN% plane 2 3 plane.3d\r\n\
                   \"C:\\cg\\Generator.EXE\" patch teapot.patch 10 ^\r\n bezier.3d\r\n";
        let cmds = parse_script(bat, Kind::Batch);
        assert_eq!(
            spelled(&cmds),
            ["plane 2 3 plane.3d", "patch teapot.patch 10 bezier.3d"]
        );
        assert_eq!(cmds[1].line, 6);
    }

    #[test]
    fn makefiles_with_variables_and_targets() {
        let mk = "GEN := ./generator\nMODELS = sphere.3d box.3d\n\nall: $(MODELS)\n\n\
                  sphere.3d:\n\t$(GEN) sphere 1 8 8 $@\n\
                  box.3d: Makefile\n\t@${GEN} box 2 3 $@\n";
        let cmds = parse_script(mk, Kind::Make);
        assert_eq!(spelled(&cmds), ["sphere 1 8 8 sphere.3d", "box 2 3 box.3d"]);
        assert_eq!(cmds[1].line, 9);
    }

    #[test]
    fn scripts_beside_a_test_are_found_by_its_name() {
        let mut files = cena_source::Memory::new();
        for f in [
            "test_1_1.xml",
            "test_1_1.sh",
            "TEST_1_1.BAT",
            "test_1_2.sh",
            "Makefile",
            "test_1_1.cmd/not_a_script.txt",
        ] {
            files.insert(Path::new("phase_1").join(f), Vec::new());
        }
        let found: Vec<String> = scripts_for(&files, Path::new("phase_1/test_1_1.xml"))
            .iter()
            .map(|p| p.to_string_lossy().into_owned())
            .collect();
        assert_eq!(
            found,
            [
                "phase_1/TEST_1_1.BAT",
                "phase_1/test_1_1.sh",
                "phase_1/Makefile"
            ]
        );
        // A scene given by a bare name: its folder is the working one.
        files.insert("test_2_1.xml", Vec::new());
        files.insert("test_2_1.sh", Vec::new());
        assert_eq!(
            scripts_for(&files, Path::new("test_2_1.xml")),
            [Path::new("./test_2_1.sh")]
        );
    }

    #[test]
    fn read_script_records_the_file() {
        let mut files = cena_source::Memory::new();
        let p = Path::new("kit/test_2_1.sh");
        files.insert(p, b"generator sphere 1 8 8 s.3d\n".to_vec());
        let cmds = read_script(&files, p).unwrap();
        assert_eq!(cmds[0].at(), "test_2_1.sh:1:1");
        assert_eq!(cmds[0].origin, p);
        let err = read_script(&files, Path::new("kit/none.sh")).unwrap_err();
        assert_eq!(err.kind(), std::io::ErrorKind::NotFound);
    }
}
