//! Edit mode's script commands, so every edit path runs headless:
//!
//! ```text
//! 5  key G                         # edit mode on (a key like any other)
//! 6  select Sun / group 1          # a group by its path in the panel
//! 6  select @3                     # ... or by its number (1 = first group)
//! 7  set translate 1 2 3           # the selected group's static transforms
//! 7  set rotate 90 0 1 0
//! 7  set scale 2 2 2
//! 7  set name Planet               # its name attribute
//! 7  set point 2 4 0 -1            # its curves' control point 2 (1 = first)
//! 8  set light 1 position 0 5 0    # position|direction|diffuse|ambient|specular|attenuation
//! 8  set light 1 cutoff 30
//! 8  set camera                    # the scene's camera from this view
//! 9  undo                          # also: redo
//! 10 save                          # or `save other.xml` (save as)
//! 11 resolve keep                  # the conflict prompt: keep | theirs | save-as FILE
//! 12 add-group Moon                # a child of the selection (name optional)
//! 12 duplicate                     # also: delete
//! 13 add-model models/box.3d       # to the selected group
//! 13 generate sphere 1 16 16       # write sphere_1_16_16.3d beside the scene, add it
//! ```
//!
//! A `drag` that starts on a gizmo handle (or a curve's control point)
//! drags it.

use super::{Command, LineParser, ScriptError};
use glam::Vec3;
use std::path::PathBuf;

/// How `select` names a group.
#[derive(Debug, Clone, PartialEq)]
pub enum GroupName {
    Path(String),
    /// 1-based, in the loader's order.
    Number(usize),
}

/// What `set light N` sets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightValue {
    Position(Vec3),
    Direction(Vec3),
    Diffuse(Vec3),
    Ambient(Vec3),
    Specular(Vec3),
    Attenuation(Vec3),
    Cutoff(f32),
}

/// An edit-mode script command.
#[derive(Debug, Clone, PartialEq)]
pub enum EditCommand {
    Select(GroupName),
    Translate(Vec3),
    Rotate(f32, Vec3),
    Scale(Vec3),
    Name(String),
    /// A control point of the selected group's curves (1-based, in
    /// document order) and its new x y z.
    Point(usize, Vec3),
    Light(usize, LightValue),
    Camera,
    Undo,
    Redo,
    Save(Option<PathBuf>),
    KeepMine,
    TakeTheirs,
    SaveAsTheirs(PathBuf),
    AddGroup(Option<String>),
    Duplicate,
    Delete,
    AddModel(String),
    Generate(String, String),
}

pub(super) const EDIT_COMMANDS: &str = "select, set, undo, redo, save, resolve, add-group, \
     duplicate, delete, add-model, generate";

impl LineParser<'_> {
    fn vec3(&mut self, what: &str) -> Result<Vec3, ScriptError> {
        let x = self.number::<f32>(what)?;
        let y = self.number::<f32>(what)?;
        let z = self.number::<f32>(what)?;
        Ok(Vec3::new(x, y, z))
    }

    fn rest_taken(&mut self) -> String {
        let t = self.rest().to_string();
        self.next = self.words.len();
        t
    }

    /// An edit command by name, or `None` when `name` is not one.
    pub(super) fn edit_command(&mut self, name: &str) -> Result<Option<Command>, ScriptError> {
        let c = match name {
            "select" => {
                let (col, _) = self.word("a group path or @N")?;
                self.next -= 1;
                let text = self.rest_taken();
                match text.strip_prefix('@') {
                    Some(n) => match n.parse::<usize>() {
                        Ok(n) if n >= 1 => EditCommand::Select(GroupName::Number(n)),
                        _ => {
                            return Err(
                                self.err(col, format!("expected @N (1 or more), found '{text}'"))
                            );
                        }
                    },
                    None => EditCommand::Select(GroupName::Path(text)),
                }
            }
            "set" => self.set()?,
            "undo" => EditCommand::Undo,
            "redo" => EditCommand::Redo,
            "save" => match self.words.get(self.next) {
                Some(_) => EditCommand::Save(Some(self.path("a file to save as")?)),
                None => EditCommand::Save(None),
            },
            "resolve" => {
                let (col, w) = self.word("keep, theirs or save-as")?;
                match w.to_ascii_lowercase().as_str() {
                    "keep" => EditCommand::KeepMine,
                    "theirs" => EditCommand::TakeTheirs,
                    "save-as" => EditCommand::SaveAsTheirs(self.path("a file to save as")?),
                    _ => {
                        return Err(self.err(
                            col,
                            format!("expected keep, theirs or save-as, found '{w}'"),
                        ));
                    }
                }
            }
            "add-group" => {
                let name = self.rest_taken();
                EditCommand::AddGroup((!name.is_empty()).then_some(name))
            }
            "duplicate" => EditCommand::Duplicate,
            "delete" => EditCommand::Delete,
            "add-model" => {
                let (_, w) = self.word("a model file")?;
                EditCommand::AddModel(w.to_string())
            }
            "generate" => {
                let (_, prim) = self.word("a primitive")?;
                EditCommand::Generate(prim.to_string(), self.rest_taken())
            }
            _ => return Ok(None),
        };
        Ok(Some(Command::Editing(c)))
    }

    fn set(&mut self) -> Result<EditCommand, ScriptError> {
        let (col, what) = self.word("translate, rotate, scale, name, point, light or camera")?;
        Ok(match what.to_ascii_lowercase().as_str() {
            "translate" => EditCommand::Translate(self.vec3("a number")?),
            "rotate" => {
                let a = self.number::<f32>("an angle in degrees")?;
                EditCommand::Rotate(a, self.vec3("a number")?)
            }
            "scale" => EditCommand::Scale(self.vec3("a number")?),
            "name" => EditCommand::Name(self.rest_taken()),
            "point" => {
                let n = self.number::<usize>("a point number (1 = first)")?;
                EditCommand::Point(n, self.vec3("a number")?)
            }
            "camera" => EditCommand::Camera,
            "light" => {
                let n = self.number::<usize>("a light number (1 = first)")?;
                let (c, field) = self.word("a light field")?;
                let v = match field.to_ascii_lowercase().as_str() {
                    "position" => LightValue::Position(self.vec3("a number")?),
                    "direction" => LightValue::Direction(self.vec3("a number")?),
                    "diffuse" => LightValue::Diffuse(self.vec3("a number (0 to 1)")?),
                    "ambient" => LightValue::Ambient(self.vec3("a number (0 to 1)")?),
                    "specular" => LightValue::Specular(self.vec3("a number (0 to 1)")?),
                    "attenuation" => LightValue::Attenuation(self.vec3("a number")?),
                    "cutoff" => LightValue::Cutoff(self.number("an angle in degrees")?),
                    _ => {
                        return Err(self.err(c, format!(
                            "unknown light field '{field}' (expected position, direction, diffuse, ambient, specular, attenuation or cutoff)"
                        )));
                    }
                };
                EditCommand::Light(n, v)
            }
            _ => {
                return Err(self.err(col, format!(
                    "unknown setting '{what}' (expected translate, rotate, scale, name, point, light or camera)"
                )));
            }
        })
    }
}
