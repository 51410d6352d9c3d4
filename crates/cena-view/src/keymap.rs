//! Keys and what they do. Keys have names of their own (not winit's) so an
//! input script and a real keyboard go through one table, and the help
//! overlay and the docs are printed from that same table.

use winit::keyboard::{Key as WKey, KeyCode, NamedKey, PhysicalKey};

/// A key the viewer knows about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Key {
    /// A letter, upper case.
    Letter(char),
    /// Space.
    Space,
    /// Tab.
    Tab,
    /// Escape.
    Escape,
    /// `+` (also `=` and the keypad's).
    Plus,
    /// `-` (also the keypad's).
    Minus,
    /// `[`.
    BracketLeft,
    /// `]`.
    BracketRight,
    /// Arrow up.
    Up,
    /// Arrow down.
    Down,
    /// Arrow left.
    Left,
    /// Arrow right.
    Right,
    /// Either Shift.
    Shift,
    /// F1.
    F1,
    /// F12.
    F12,
}

impl Key {
    /// Parses a script name: a letter, `Space`, `Tab`, `Esc`, `+`, `-`, `[`,
    /// `]`, `Up`, `Down`, `Left`, `Right`, `Shift`, `F1`, `F12`
    /// (case-insensitive).
    pub fn from_name(name: &str) -> Option<Key> {
        let mut chars = name.chars();
        if let (Some(c), None) = (chars.next(), chars.clone().next())
            && c.is_ascii_alphabetic()
        {
            return Some(Key::Letter(c.to_ascii_uppercase()));
        }
        Some(match name.to_ascii_lowercase().as_str() {
            "space" => Key::Space,
            "tab" => Key::Tab,
            "esc" | "escape" => Key::Escape,
            "+" | "plus" | "=" => Key::Plus,
            "-" | "minus" => Key::Minus,
            "[" => Key::BracketLeft,
            "]" => Key::BracketRight,
            "up" => Key::Up,
            "down" => Key::Down,
            "left" => Key::Left,
            "right" => Key::Right,
            "shift" => Key::Shift,
            "f1" => Key::F1,
            "f12" => Key::F12,
            _ => return None,
        })
    }

    /// From a winit key event. `+` and `-` come from the logical key so
    /// they work on any layout and on the keypad; the rest from the
    /// physical key so WASD stays put on AZERTY.
    pub fn from_winit(physical: &PhysicalKey, logical: &WKey) -> Option<Key> {
        if let WKey::Character(s) = logical {
            match s.as_str() {
                "+" | "=" => return Some(Key::Plus),
                "-" | "_" => return Some(Key::Minus),
                _ => {}
            }
        }
        if let WKey::Named(NamedKey::Shift) = logical {
            return Some(Key::Shift);
        }
        let PhysicalKey::Code(code) = physical else {
            return None;
        };
        Some(match code {
            KeyCode::Space => Key::Space,
            KeyCode::Tab => Key::Tab,
            KeyCode::Escape => Key::Escape,
            KeyCode::NumpadAdd | KeyCode::Equal => Key::Plus,
            KeyCode::NumpadSubtract | KeyCode::Minus => Key::Minus,
            KeyCode::BracketLeft => Key::BracketLeft,
            KeyCode::BracketRight => Key::BracketRight,
            KeyCode::ArrowUp => Key::Up,
            KeyCode::ArrowDown => Key::Down,
            KeyCode::ArrowLeft => Key::Left,
            KeyCode::ArrowRight => Key::Right,
            KeyCode::ShiftLeft | KeyCode::ShiftRight => Key::Shift,
            KeyCode::F1 => Key::F1,
            KeyCode::F12 => Key::F12,
            other => return letter(*other).map(Key::Letter),
        })
    }
}

fn letter(code: KeyCode) -> Option<char> {
    // KeyCode's Debug names letters "KeyA".."KeyZ"; matching 26 arms by hand
    // would say the same thing at length.
    let name = format!("{code:?}");
    let c = name.strip_prefix("Key")?;
    let mut chars = c.chars();
    match (chars.next(), chars.next()) {
        (Some(ch), None) if ch.is_ascii_uppercase() => Some(ch),
        _ => None,
    }
}

/// What a key press does (movement keys are read as held state instead).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// F: wireframe or solid.
    ToggleWireframe,
    /// X: axes.
    ToggleAxes,
    /// P: the animation paths.
    TogglePaths,
    /// N: normals.
    ToggleNormals,
    /// B: bounds.
    ToggleBounds,
    /// L: lighting.
    ToggleLighting,
    /// Space: pause.
    TogglePause,
    /// `+`: faster.
    FasterTime,
    /// `-`: slower.
    SlowerTime,
    /// `[`: a frame back (paused).
    StepBack,
    /// `]`: a frame on (paused).
    StepForward,
    /// F12: a screenshot (the app saves it).
    Screenshot,
    /// F1: the help overlay.
    ToggleHelp,
    /// Tab: the inspector panel.
    TogglePanel,
    /// C: the next camera mode.
    CycleCamera,
    /// H: back to the scene's camera.
    ResetCamera,
    /// G: edit mode (the app's extension).
    ToggleEditMode,
    /// T: the next gizmo tool (edit mode).
    CycleTool,
    /// Esc: quit.
    Quit,
}

/// The press actions, in help-overlay order, with their key and meaning.
pub const BINDINGS: &[(Key, Action, &str, &str)] = &[
    (
        Key::Letter('F'),
        Action::ToggleWireframe,
        "F",
        "wireframe / solid",
    ),
    (Key::Letter('X'), Action::ToggleAxes, "X", "axes"),
    (
        Key::Letter('P'),
        Action::TogglePaths,
        "P",
        "Catmull-Rom paths",
    ),
    (Key::Letter('N'), Action::ToggleNormals, "N", "normals"),
    (
        Key::Letter('B'),
        Action::ToggleBounds,
        "B",
        "bounding boxes",
    ),
    (
        Key::Letter('L'),
        Action::ToggleLighting,
        "L",
        "lighting on / off",
    ),
    (
        Key::Space,
        Action::TogglePause,
        "Space",
        "pause / resume time",
    ),
    (Key::Plus, Action::FasterTime, "+", "time twice as fast"),
    (Key::Minus, Action::SlowerTime, "-", "time half as fast"),
    (
        Key::BracketLeft,
        Action::StepBack,
        "[",
        "one frame back (paused)",
    ),
    (
        Key::BracketRight,
        Action::StepForward,
        "]",
        "one frame on (paused)",
    ),
    (
        Key::F12,
        Action::Screenshot,
        "F12",
        "screenshot beside the scene",
    ),
    (Key::F1, Action::ToggleHelp, "F1", "this help"),
    (Key::Tab, Action::TogglePanel, "Tab", "inspector panel"),
    (
        Key::Letter('C'),
        Action::CycleCamera,
        "C",
        "camera: orbit, free-fly, follow",
    ),
    (
        Key::Letter('H'),
        Action::ResetCamera,
        "H",
        "back to the scene camera",
    ),
    (
        Key::Letter('G'),
        Action::ToggleEditMode,
        "G",
        "edit mode (gizmo, fields, save)",
    ),
    (
        Key::Letter('T'),
        Action::CycleTool,
        "T",
        "edit: gizmo move, rotate, scale",
    ),
    (Key::Escape, Action::Quit, "Esc", "quit"),
];

/// Held-key and mouse controls, for the help overlay.
pub const CONTROLS: &[(&str, &str)] = &[
    ("left drag", "orbit: turn · free-fly/follow: look around"),
    ("right / middle drag", "orbit: pan"),
    ("wheel", "orbit/follow: zoom · free-fly: speed"),
    ("click", "pick a model (shown in the panel)"),
    ("W A S D / arrows", "orbit: turn · free-fly: move"),
    ("Q / E", "orbit: zoom out / in · free-fly: down / up"),
    ("Shift", "faster"),
    ("Ctrl+Z / Ctrl+Shift+Z", "edit: undo / redo"),
    ("Ctrl+S", "edit: save"),
];

/// The press action bound to a key, if any.
pub fn action_for(key: Key) -> Option<Action> {
    BINDINGS
        .iter()
        .find(|(k, ..)| *k == key)
        .map(|(_, a, ..)| *a)
}

/// Whether a key is a movement key (read as held state each frame).
pub fn is_motion_key(key: Key) -> bool {
    matches!(
        key,
        Key::Letter('W' | 'A' | 'S' | 'D' | 'Q' | 'E')
            | Key::Up
            | Key::Down
            | Key::Left
            | Key::Right
            | Key::Shift
    )
}

/// The motion that a set of held keys asks for.
pub fn motion(held: &std::collections::HashSet<Key>) -> crate::camera::Motion {
    let axis = |pos: &[Key], neg: &[Key]| {
        let on = |ks: &[Key]| ks.iter().any(|k| held.contains(k));
        (on(pos) as i32 - on(neg) as i32) as f32
    };
    crate::camera::Motion {
        forward: axis(&[Key::Letter('W'), Key::Up], &[Key::Letter('S'), Key::Down]),
        right: axis(
            &[Key::Letter('D'), Key::Right],
            &[Key::Letter('A'), Key::Left],
        ),
        up: axis(&[Key::Letter('E')], &[Key::Letter('Q')]),
        fast: held.contains(&Key::Shift),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_parse_case_insensitively() {
        assert_eq!(Key::from_name("f"), Some(Key::Letter('F')));
        assert_eq!(Key::from_name("F12"), Some(Key::F12));
        assert_eq!(Key::from_name("esc"), Some(Key::Escape));
        assert_eq!(Key::from_name("+"), Some(Key::Plus));
        assert_eq!(Key::from_name("]"), Some(Key::BracketRight));
        assert_eq!(Key::from_name("ff"), None);
        assert_eq!(Key::from_name("1"), None);
    }

    #[test]
    fn every_action_has_exactly_one_key() {
        let keys: HashSet<Key> = BINDINGS.iter().map(|b| b.0).collect();
        assert_eq!(keys.len(), BINDINGS.len(), "a key is bound twice");
        for (k, ..) in BINDINGS {
            assert!(!is_motion_key(*k), "{k:?} is both an action and motion");
        }
        assert_eq!(action_for(Key::Letter('F')), Some(Action::ToggleWireframe));
        assert_eq!(action_for(Key::Letter('W')), None);
    }

    #[test]
    fn winit_letters_map_by_physical_position() {
        let k = Key::from_winit(
            &PhysicalKey::Code(KeyCode::KeyW),
            &WKey::Character("z".into()),
        );
        assert_eq!(k, Some(Key::Letter('W')));
        let plus = Key::from_winit(
            &PhysicalKey::Code(KeyCode::Digit1),
            &WKey::Character("+".into()),
        );
        assert_eq!(plus, Some(Key::Plus));
        assert_eq!(
            Key::from_winit(
                &PhysicalKey::Code(KeyCode::Digit1),
                &WKey::Character("1".into())
            ),
            None
        );
    }

    #[test]
    fn opposite_keys_cancel() {
        let held: HashSet<Key> = [Key::Letter('W'), Key::Down, Key::Letter('D'), Key::Shift]
            .into_iter()
            .collect();
        let m = motion(&held);
        assert_eq!((m.forward, m.right, m.up, m.fast), (0.0, 1.0, 0.0, true));
    }
}
