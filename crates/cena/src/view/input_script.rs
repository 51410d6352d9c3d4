//! Input scripts (`--script keys.txt`): input events at frame numbers, so
//! tests and demos can drive the viewer exactly the same way every run.
//!
//! One event a line, `FRAME COMMAND ARGS`; `#` starts a comment:
//!
//! ```text
//! 10 key F                          # press and release
//! 12 down W                         # hold ...
//! 40 up W                           # ... and let go
//! 20 drag 100,100 200,120 button=left
//! 30 scroll -2                      # wheel lines, positive zooms in
//! 40 click 256,256                  # pick the model under the pixel
//! 45 move 300,200                   # pointer moves (no button)
//! 50 edit scene.xml with broken.xml # overwrite a file, as a user's edit
//! 51 wait-reload 3000               # hold time still until a reload (ms)
//! 60 screenshot mid.png             # save this frame
//! 70 note anything                  # print a line, to mark the log
//! ```
//!
//! Paths are relative to the script's folder.

use super::keymap::Key;
pub use edit_cmds::{EditCommand, GroupName, LightValue};
use glam::Vec2;
use std::fmt;
use std::path::{Path, PathBuf};

/// A mouse button in a script.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Button {
    Left,
    Right,
    Middle,
}

/// What happens at a frame.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Key(Key),
    KeyDown(Key),
    KeyUp(Key),
    Drag {
        from: Vec2,
        to: Vec2,
        button: Button,
    },
    Scroll(f32),
    Click(Vec2),
    Move(Vec2),
    Edit {
        target: PathBuf,
        source: PathBuf,
    },
    WaitReload {
        timeout_ms: u64,
    },
    Screenshot(PathBuf),
    Note(String),
    /// An edit-mode command (see `edit_cmds`).
    Editing(EditCommand),
}

/// One scripted event and the line it came from (for messages).
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub frame: u64,
    pub line: u32,
    pub command: Command,
}

/// A parse error, pointing at the offending word.
#[derive(Debug, Clone, PartialEq)]
pub struct ScriptError {
    pub path: PathBuf,
    pub line: u32,
    pub col: u32,
    pub message: String,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}",
            self.path.display(),
            self.line,
            self.col,
            self.message
        )
    }
}

impl std::error::Error for ScriptError {}

/// A parsed script, events in frame order (stable for equal frames).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Script {
    pub events: Vec<Event>,
}

const COMMANDS: &str = "key, down, up, drag, scroll, click, move, edit, wait-reload, screenshot, note, or an edit command";

impl Script {
    /// Reads and parses a script file.
    pub fn load(path: &Path) -> anyhow::Result<Script> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow::anyhow!("cannot read script {}: {e}", path.display()))?;
        let base = path.parent().unwrap_or(Path::new("."));
        Ok(Script::parse(&text, path, base)?)
    }

    /// Parses script text; `path` names it in errors, `base` resolves paths.
    pub fn parse(text: &str, path: &Path, base: &Path) -> Result<Script, ScriptError> {
        let mut events = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let content = raw.split('#').next().unwrap_or("");
            let words = words(content);
            if words.is_empty() {
                continue;
            }
            let mut p = LineParser {
                path,
                base,
                line: i as u32 + 1,
                raw: content,
                words,
                next: 0,
            };
            events.push(p.event()?);
        }
        events.sort_by_key(|e| e.frame);
        Ok(Script { events })
    }

    /// The last frame any event happens at.
    pub fn last_frame(&self) -> Option<u64> {
        self.events.last().map(|e| e.frame)
    }

    /// The events of one frame.
    pub fn at(&self, frame: u64) -> impl Iterator<Item = &Event> {
        self.events.iter().filter(move |e| e.frame == frame)
    }
}

/// Words with their 1-based starting columns.
fn words(s: &str) -> Vec<(u32, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in s.char_indices() {
        match (c.is_whitespace(), start) {
            (false, None) => start = Some(i),
            (true, Some(b)) => {
                out.push((b, &s[b..i]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(b) = start {
        out.push((b, &s[b..]));
    }
    out.into_iter()
        .map(|(b, w)| (s[..b].chars().count() as u32 + 1, w))
        .collect()
}

struct LineParser<'a> {
    path: &'a Path,
    base: &'a Path,
    line: u32,
    raw: &'a str,
    words: Vec<(u32, &'a str)>,
    next: usize,
}

impl<'a> LineParser<'a> {
    fn err(&self, col: u32, message: String) -> ScriptError {
        ScriptError {
            path: self.path.to_path_buf(),
            line: self.line,
            col,
            message,
        }
    }

    fn end_col(&self) -> u32 {
        self.raw.trim_end().chars().count() as u32 + 1
    }

    fn word(&mut self, what: &str) -> Result<(u32, &'a str), ScriptError> {
        let w = self.words.get(self.next).copied();
        self.next += 1;
        w.ok_or_else(|| {
            self.err(
                self.end_col(),
                format!("expected {what}, found the end of the line"),
            )
        })
    }

    fn rest(&self) -> &'a str {
        match self.words.get(self.next) {
            Some(&(col, _)) => {
                let byte = self
                    .raw
                    .char_indices()
                    .nth(col as usize - 1)
                    .map_or(0, |c| c.0);
                self.raw[byte..].trim_end()
            }
            None => "",
        }
    }

    fn finish(&self) -> Result<(), ScriptError> {
        match self.words.get(self.next) {
            Some(&(col, w)) => {
                Err(self.err(col, format!("unexpected '{w}' at the end of the event")))
            }
            None => Ok(()),
        }
    }

    fn number<T: std::str::FromStr>(&mut self, what: &str) -> Result<T, ScriptError> {
        let (col, w) = self.word(what)?;
        w.parse()
            .map_err(|_| self.err(col, format!("expected {what}, found '{w}'")))
    }

    fn point(&mut self) -> Result<Vec2, ScriptError> {
        let (col, w) = self.word("a pixel X,Y")?;
        let parsed = w
            .split_once(',')
            .and_then(|(x, y)| Some(Vec2::new(x.trim().parse().ok()?, y.trim().parse().ok()?)))
            .filter(|p| p.is_finite());
        parsed.ok_or_else(|| self.err(col, format!("expected a pixel X,Y, found '{w}'")))
    }

    fn key(&mut self) -> Result<Key, ScriptError> {
        let (col, w) = self.word("a key name")?;
        Key::from_name(w).ok_or_else(|| {
            self.err(
                col,
                format!("unknown key '{w}' (expected a letter, Space, Tab, Esc, +, -, [, ], Up, Down, Left, Right, Shift, F1 or F12)"),
            )
        })
    }

    fn path(&mut self, what: &str) -> Result<PathBuf, ScriptError> {
        let (_, w) = self.word(what)?;
        Ok(self.base.join(w))
    }

    fn event(&mut self) -> Result<Event, ScriptError> {
        let frame = self.number::<u64>("a frame number")?;
        let (col, name) = self.word("a command")?;
        let command = match name.to_ascii_lowercase().as_str() {
            "key" => Command::Key(self.key()?),
            "down" => Command::KeyDown(self.key()?),
            "up" => Command::KeyUp(self.key()?),
            "drag" => {
                let from = self.point()?;
                let to = self.point()?;
                let button = self.button()?;
                Command::Drag { from, to, button }
            }
            "scroll" => Command::Scroll(self.number("wheel lines")?),
            "click" => Command::Click(self.point()?),
            "move" => Command::Move(self.point()?),
            "edit" => {
                let target = self.path("the file to edit")?;
                let (c, w) = self.word("'with'")?;
                if !w.eq_ignore_ascii_case("with") {
                    return Err(self.err(c, format!("expected 'with', found '{w}'")));
                }
                let source = self.path("the file holding the new text")?;
                Command::Edit { target, source }
            }
            "wait-reload" => Command::WaitReload {
                timeout_ms: if self.words.get(self.next).is_some() {
                    self.number("a timeout in milliseconds")?
                } else {
                    3000
                },
            },
            "screenshot" => Command::Screenshot(self.path("a PNG path")?),
            "note" | "edit-note" => {
                let text = self.rest().to_string();
                self.next = self.words.len();
                Command::Note(text)
            }
            other => match self.edit_command(other)? {
                Some(c) => c,
                None => {
                    return Err(self.err(
                        col,
                        format!(
                            "unknown command '{name}' (expected {COMMANDS}: {})",
                            edit_cmds::EDIT_COMMANDS
                        ),
                    ));
                }
            },
        };
        self.finish()?;
        Ok(Event {
            frame,
            line: self.line,
            command,
        })
    }

    fn button(&mut self) -> Result<Button, ScriptError> {
        let Some(&(col, w)) = self.words.get(self.next) else {
            return Ok(Button::Left);
        };
        self.next += 1;
        let value = w.strip_prefix("button=").unwrap_or(w);
        match value.to_ascii_lowercase().as_str() {
            "left" => Ok(Button::Left),
            "right" => Ok(Button::Right),
            "middle" => Ok(Button::Middle),
            _ => Err(self.err(
                col,
                format!("expected button=left|right|middle, found '{w}'"),
            )),
        }
    }
}

mod edit_cmds;
#[cfg(test)]
mod tests;
