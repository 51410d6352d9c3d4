use super::*;

fn parse(text: &str) -> Result<Script, ScriptError> {
    Script::parse(text, Path::new("keys.txt"), Path::new("/s"))
}

#[test]
fn parses_every_command() {
    let s = parse(
        "# a test\n\
         10 key F\n\
         20 drag 100,100 200,120 button=right\n\
         30 scroll -2\n\
         40 click 256,256\n\
         41 move 3,4\n\
         50 edit scene.xml with broken.xml\n\
         51 wait-reload\n\
         60 screenshot out.png   # trailing comment\n\
         70 note hello  world\n\
         71 down w\n\
         72 up Shift\n",
    )
    .expect("valid script");
    let cmds: Vec<_> = s.events.iter().map(|e| e.command.clone()).collect();
    assert_eq!(
        cmds,
        vec![
            Command::Key(Key::Letter('F')),
            Command::Drag {
                from: Vec2::new(100.0, 100.0),
                to: Vec2::new(200.0, 120.0),
                button: Button::Right
            },
            Command::Scroll(-2.0),
            Command::Click(Vec2::new(256.0, 256.0)),
            Command::Move(Vec2::new(3.0, 4.0)),
            Command::Edit {
                target: PathBuf::from("/s/scene.xml"),
                source: PathBuf::from("/s/broken.xml")
            },
            Command::WaitReload { timeout_ms: 3000 },
            Command::Screenshot(PathBuf::from("/s/out.png")),
            Command::Note("hello  world".into()),
            Command::KeyDown(Key::Letter('W')),
            Command::KeyUp(Key::Shift),
        ]
    );
    assert_eq!(s.events[0].line, 2);
    assert_eq!(s.last_frame(), Some(72));
}

#[test]
fn drag_button_defaults_to_left() {
    let s = parse("5 drag 1,2 3,4").unwrap();
    assert!(matches!(
        s.events[0].command,
        Command::Drag {
            button: Button::Left,
            ..
        }
    ));
}

#[test]
fn events_are_ordered_by_frame_keeping_line_order() {
    let s = parse("9 key A\n3 key B\n9 key C\n").unwrap();
    let lines: Vec<u32> = s.events.iter().map(|e| e.line).collect();
    assert_eq!(lines, vec![2, 1, 3]);
    assert_eq!(s.at(9).count(), 2);
}

fn error(text: &str) -> String {
    parse(text).expect_err("should fail").to_string()
}

#[test]
fn errors_point_at_line_and_column() {
    assert_eq!(
        error("10 key F\n  x key F"),
        "keys.txt:2:3: expected a frame number, found 'x'"
    );
    assert!(error("1 kye F").starts_with("keys.txt:1:3: unknown command 'kye'"));
    assert!(error("1 key FF").starts_with("keys.txt:1:7: unknown key 'FF'"));
    assert_eq!(
        error("1 drag 1,2"),
        "keys.txt:1:11: expected a pixel X,Y, found the end of the line"
    );
    assert_eq!(
        error("1 click 1;2"),
        "keys.txt:1:9: expected a pixel X,Y, found '1;2'"
    );
    assert_eq!(
        error("1 scroll 2 3"),
        "keys.txt:1:12: unexpected '3' at the end of the event"
    );
    assert_eq!(
        error("1 edit a.xml by b.xml"),
        "keys.txt:1:14: expected 'with', found 'by'"
    );
    assert!(error("1 drag 1,1 2,2 button=top").contains("1:16: expected button="));
}

#[test]
fn columns_count_characters_not_bytes() {
    assert_eq!(
        error("é 1 key F"),
        "keys.txt:1:1: expected a frame number, found 'é'"
    );
    assert!(error("1 note ok\n1 ção").starts_with("keys.txt:2:3: unknown command 'ção'"));
}

#[test]
fn parses_edit_commands() {
    use super::edit_cmds::{EditCommand as E, GroupName, LightValue};
    let s = parse(
        "0 select Sun / group 1\n0 select @3\n1 set translate 1 2 3\n1 set rotate 90 0 1 0\n\
         1 set scale 2 2 2\n1 set name A B\n1 set point 2 4 0 -1.5\n2 set light 1 cutoff 30\n2 set light 2 diffuse 1 0.5 0\n\
         2 set camera\n3 undo\n3 redo\n4 save\n4 save b.xml\n5 resolve keep\n5 resolve save-as c.xml\n\
         6 add-group\n6 add-group Moon\n6 duplicate\n6 delete\n7 add-model m.3d\n7 generate sphere 1 8 8\n",
    )
    .expect("valid edit script");
    let cmds: Vec<E> = s
        .events
        .iter()
        .map(|e| match &e.command {
            Command::Editing(c) => c.clone(),
            other => panic!("not an edit command: {other:?}"),
        })
        .collect();
    assert_eq!(
        cmds,
        vec![
            E::Select(GroupName::Path("Sun / group 1".into())),
            E::Select(GroupName::Number(3)),
            E::Translate(glam::Vec3::new(1.0, 2.0, 3.0)),
            E::Rotate(90.0, glam::Vec3::Y),
            E::Scale(glam::Vec3::splat(2.0)),
            E::Name("A B".into()),
            E::Point(2, glam::Vec3::new(4.0, 0.0, -1.5)),
            E::Light(1, LightValue::Cutoff(30.0)),
            E::Light(2, LightValue::Diffuse(glam::Vec3::new(1.0, 0.5, 0.0))),
            E::Camera,
            E::Undo,
            E::Redo,
            E::Save(None),
            E::Save(Some(PathBuf::from("/s/b.xml"))),
            E::KeepMine,
            E::SaveAsTheirs(PathBuf::from("/s/c.xml")),
            E::AddGroup(None),
            E::AddGroup(Some("Moon".into())),
            E::Duplicate,
            E::Delete,
            E::AddModel("m.3d".into()),
            E::Generate("sphere".into(), "1 8 8".into()),
        ]
    );
}

#[test]
fn edit_command_errors_point_at_the_word() {
    assert_eq!(
        error("1 set translate 1 x 3"),
        "keys.txt:1:19: expected a number, found 'x'"
    );
    assert!(error("1 set colour 1").starts_with("keys.txt:1:7: unknown setting 'colour'"));
    assert!(error("1 select @0").starts_with("keys.txt:1:10: expected @N"));
    assert!(error("1 resolve maybe").starts_with("keys.txt:1:11: expected keep, theirs"));
    assert!(error("1 set point x 1 2 3").starts_with("keys.txt:1:13: expected a point number"));
    assert!(error("1 set light 1 glow 1").starts_with("keys.txt:1:15: unknown light field"));
}
