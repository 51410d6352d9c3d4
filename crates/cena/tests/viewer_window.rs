//! The viewer's window under a real display (Xvfb when none is set): what
//! it shows must be what `cena render` draws for the same camera and time,
//! and scripted input must change it as the keys and mouse say.

mod viewer_support;

use viewer_support::*;

#[test]
fn frames_and_screenshot_match_cena_render_at_the_same_time() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    let out = view(
        &wrap,
        dir.path(),
        &[
            "scene.xml",
            "--frames",
            "120",
            "--screenshot",
            "shot.png",
            "--report-fps",
        ],
    );
    assert_ok(&out, "cena view --frames 120");
    assert!(
        stdout(&out).contains("screenshot: shot.png"),
        "{}",
        stdout(&out)
    );
    assert!(
        stdout(&out).contains("frames: 119 timed"),
        "{}",
        stdout(&out)
    );
    // The CPU's and the GPU's share and the counts, as `cena bench` gives them.
    let report = stdout(&out);
    for prefix in [
        "cpu per frame: ",
        "gpu per frame: ",
        "instances: 2 drawn, 0 culled",
        // How frames reached the window (shared memory for a software
        // adapter under X11, the swap chain on a GPU).
        "present: window ",
    ] {
        assert!(
            report.lines().any(|l| l.starts_with(prefix)),
            "no `{prefix}` line in:\n{report}"
        );
    }
    let shot = load(&dir.path().join("shot.png"));
    assert_eq!(
        shot.dimensions(),
        (WIDTH, WIDTH),
        "the window takes the scene's size"
    );
    assert!(
        coverage(&shot) > 0.02,
        "screenshot is blank ({:.3} lit)",
        coverage(&shot)
    );
    // Frame k is drawn at k/60 s, so the last of 120 frames at 119/60 s.
    let expected = render(
        dir.path(),
        "scene.xml",
        "ref.png",
        &["--time", "1.98333333"],
    );
    assert_matches("view-vs-render", &shot, &expected, &SAME_FRAME);
    // And the time matters: the box has moved a good way since t = 0.
    let at_zero = render(dir.path(), "scene.xml", "ref0.png", &[]);
    let moved = cena_compare::compare(&shot, &at_zero).unwrap();
    assert!(
        moved.fraction_differing > 0.01,
        "animation did not advance: {moved:?}"
    );
}

/// What the display shows (read back from the X server with
/// `--window-shot`) is the frame drawn, through either way of presenting:
/// the swap chain, and the shared-memory copy a software adapter takes
/// by default under X11.
#[test]
fn the_window_shows_the_drawn_frame_through_either_present_path() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    for present in ["shared-memory", "surface"] {
        let shot = format!("shot-{present}.png");
        let shown = format!("shown-{present}.png");
        let out = view(
            &wrap,
            dir.path(),
            &[
                "scene.xml",
                "--frames",
                "30",
                "--present",
                present,
                "--screenshot",
                &shot,
                "--window-shot",
                &shown,
            ],
        );
        assert_ok(&out, &format!("cena view --present {present}"));
        assert!(
            stdout(&out).contains(&format!("window shot: {shown}")),
            "{}",
            stdout(&out)
        );
        let shown = load(&dir.path().join(&shown));
        let shot = load(&dir.path().join(&shot));
        assert_eq!(shown.dimensions(), (WIDTH, WIDTH));
        assert!(
            coverage(&shown) > 0.02,
            "the window shows nothing ({:.3} lit) with --present {present}",
            coverage(&shown)
        );
        assert_matches(&format!("window-{present}"), &shown, &shot, &SAME_FRAME);
    }
}

/// `cena bench`'s lever flags reach the window's renderer: far away, the
/// sphere is drawn coarser (an impostor) by default and in full with
/// `--no-lod`.
#[test]
fn lever_flags_reach_the_window() {
    let Some(wrap) = display() else { return };
    let dir = models();
    write(
        dir.path(),
        "scene.xml",
        &scene_xml(r#"x="0" y="0" z="120""#, ""),
    );
    let triangles = |extra: &[&str]| -> u64 {
        let mut args = vec!["scene.xml", "--frames", "3", "--report-fps"];
        args.extend_from_slice(extra);
        let out = view(&wrap, dir.path(), &args);
        assert_ok(&out, &format!("cena view {extra:?}"));
        let report = stdout(&out);
        let line = report
            .lines()
            .find(|l| l.starts_with("instances: "))
            .unwrap_or_else(|| panic!("no instances line in:\n{report}"));
        let n = line
            .split("triangles: ")
            .nth(1)
            .and_then(|t| t.split(' ').next())
            .and_then(|n| n.parse().ok());
        n.unwrap_or_else(|| panic!("no triangle count in `{line}`"))
    };
    let (levels, full) = (triangles(&[]), triangles(&["--no-lod"]));
    assert!(
        levels < full,
        "--no-lod should draw more triangles far away: {levels} with levels of detail, {full} without"
    );
}

#[test]
fn f_key_toggles_wireframe() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    write(
        dir.path(),
        "keys.txt",
        "0 key Space  # pause at t = 0\n1 key F\n",
    );
    view_scripted(
        &wrap,
        dir.path(),
        3,
        "keys.txt",
        "wire.png",
        "cena view with F pressed",
    );
    let shot = load(&dir.path().join("wire.png"));
    let wire = render(dir.path(), "scene.xml", "wire-ref.png", &["--wireframe"]);
    let solid = render(dir.path(), "scene.xml", "solid-ref.png", &[]);
    assert_matches("F-wireframe", &shot, &wire, &SAME_FRAME);
    let vs_solid = cena_compare::compare(&shot, &solid).unwrap();
    assert!(
        vs_solid.fraction_differing > 0.02,
        "wireframe looks solid: {vs_solid:?}"
    );

    // Pressing F again goes back to solid.
    write(dir.path(), "keys2.txt", "0 key Space\n1 key F\n2 key F\n");
    view_scripted(
        &wrap,
        dir.path(),
        3,
        "keys2.txt",
        "solid.png",
        "cena view with F pressed twice",
    );
    assert_matches(
        "FF-solid",
        &load(&dir.path().join("solid.png")),
        &solid,
        &SAME_FRAME,
    );
}

#[test]
fn left_drag_orbits_the_camera_around_the_look_at_point() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    // 64 px right in a 256 px window is a quarter of half a turn: the eye
    // goes from +Z a quarter-pi towards -X (the world turns with the mouse).
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n1 drag 100,128 164,128 button=left\n",
    );
    view_scripted(
        &wrap,
        dir.path(),
        3,
        "keys.txt",
        "drag.png",
        "cena view with a drag",
    );
    let shot = load(&dir.path().join("drag.png"));
    let a = std::f32::consts::FRAC_PI_4;
    let eye = format!("{},0,{}", -10.0 * a.sin(), 10.0 * a.cos());
    let expected = render(
        dir.path(),
        "scene.xml",
        "orbit.png",
        &[&format!("--camera-position={eye}")],
    );
    assert_matches("orbit-drag", &shot, &expected, &SAME_FRAME);
    let front = render(dir.path(), "scene.xml", "front.png", &[]);
    let moved = cena_compare::compare(&shot, &front).unwrap();
    assert!(
        moved.fraction_differing > 0.01,
        "the drag did not move the view: {moved:?}"
    );
}

#[test]
fn clicking_a_model_names_its_group() {
    let Some(wrap) = display() else { return };
    let dir = models();
    let named = r#"<group name="Marker"><transform><translate x="0" y="2.2" z="0"/></transform>
      <models><model file="box.3d"/></models></group>"#;
    write(dir.path(), "scene.xml", &scene_xml(FRONT, named));
    // The sphere is at the centre; the named box straight above it, 2.2
    // units up at 10 away with a 60° lens: 49 px above the centre.
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n1 click 128,128\n2 click 128,79\n3 click 5,250\n",
    );
    let out = view(
        &wrap,
        dir.path(),
        &["scene.xml", "--frames", "5", "--script", "keys.txt"],
    );
    assert_ok(&out, "cena view with clicks");
    let lines: Vec<String> = stdout(&out)
        .lines()
        .filter(|l| l.starts_with("picked:"))
        .map(String::from)
        .collect();
    assert_eq!(lines.len(), 3, "{lines:?}");
    assert!(
        lines[0].contains("group 1") && lines[0].contains("sphere.3d"),
        "{}",
        lines[0]
    );
    assert!(
        lines[1].contains("Marker") && lines[1].contains("box.3d"),
        "{}",
        lines[1]
    );
    assert_eq!(lines[2], "picked: nothing");
}

#[test]
fn engine_opens_the_viewer_and_renders_with_render() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    let engine = env!("CARGO_BIN_EXE_engine");
    let out = on_display(&wrap, engine)
        .current_dir(dir.path())
        .args([
            "scene.xml",
            "--frames",
            "1",
            "--screenshot",
            "e.png",
            "--no-vsync",
        ])
        .output()
        .unwrap();
    assert_ok(&out, "engine scene.xml --frames 1");
    let out = std::process::Command::new(engine)
        .current_dir(dir.path())
        .args(["scene.xml", "--render", "r.png"])
        .output()
        .unwrap();
    assert_ok(&out, "engine scene.xml --render r.png");
    let expected = render(dir.path(), "scene.xml", "ref.png", &[]);
    assert_matches(
        "engine-render",
        &load(&dir.path().join("r.png")),
        &expected,
        &cena_compare::Tolerance::EXACT,
    );
    assert_matches(
        "engine-view",
        &load(&dir.path().join("e.png")),
        &expected,
        &SAME_FRAME,
    );
}

#[test]
fn follow_camera_keeps_the_animated_box_in_the_centre() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    // C twice: orbit → free-fly → follow (the first animated model: the box).
    write(dir.path(), "keys.txt", "1 key C\n2 key C\n");
    let out = view_scripted(
        &wrap,
        dir.path(),
        90,
        "keys.txt",
        "f.png",
        "cena view following the box",
    );
    assert!(stdout(&out).contains("camera: follow"), "{}", stdout(&out));
    let shot = load(&dir.path().join("f.png"));
    // After 1.5 s the box has moved a quarter turn and more, yet sits in
    // the middle of the picture: bluish (diffuse 60,160,220, on whichever
    // face is turned to us), not the orange sphere nor the background.
    for (x, y) in [(128, 128), (124, 124), (132, 132)] {
        let p = shot.get_pixel(x, y).0;
        assert!(
            p[2] > p[0] + 10 && p[2] > 50,
            "pixel ({x},{y}) is {p:?}, not the blue box"
        );
    }
}

#[test]
fn f12_saves_beside_the_scene_and_esc_quits() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    write(dir.path(), "keys.txt", "1 key F12\n3 key Esc\n");
    // No --frames: only Esc ends this run.
    let out = view(
        &wrap,
        dir.path(),
        &[
            "scene.xml",
            "--script",
            "keys.txt",
            "--screenshot",
            "last.png",
        ],
    );
    assert_ok(&out, "cena view quit with Esc");
    let text = stdout(&out);
    let printed: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_prefix("screenshot: "))
        .collect();
    assert_eq!(printed.len(), 2, "{text}");
    let f12 = std::path::Path::new(printed[0]);
    let name = f12.file_name().unwrap().to_string_lossy().into_owned();
    assert!(
        name.starts_with("scene-") && name.ends_with(".png"),
        "{name}"
    );
    assert_eq!(
        f12.parent().unwrap(),
        std::path::Path::new(""),
        "beside scene.xml"
    );
    assert!(dir.path().join(f12).is_file());
    assert_eq!(printed[1], "last.png");
    assert!(coverage(&load(&dir.path().join("last.png"))) > 0.02);
}

/// `--width`/`--height` size the window instead of the scene's `<window>`;
/// a side of 0 is refused before any window opens.
#[test]
fn width_and_height_size_the_window() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    let out = view(
        &wrap,
        dir.path(),
        &[
            "scene.xml",
            "--frames",
            "3",
            "--width",
            "200",
            "--height",
            "150",
            "--screenshot",
            "small.png",
        ],
    );
    assert_ok(&out, "cena view --width 200 --height 150");
    let shot = load(&dir.path().join("small.png"));
    assert_eq!(shot.dimensions(), (200, 150));
    let out = view(&wrap, dir.path(), &["scene.xml", "--width", "0"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("--width 0"), "{}", stderr(&out));
}
