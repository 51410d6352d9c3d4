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
