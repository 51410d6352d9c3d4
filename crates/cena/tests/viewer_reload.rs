//! Hot reload in a running window: an edit shows up, and a broken edit
//! keeps the last good picture on screen with the error until it is fixed.

mod viewer_support;

use viewer_support::*;

/// The scene with the sphere moved up and the box gone: easy to tell apart.
fn edited() -> String {
    scene_xml(FRONT, "").replace(r#"<model file="box.3d">"#, r#"<model file="sphere.3d">"#)
}

#[test]
fn an_edited_scene_file_is_picked_up() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    write(dir.path(), "v2.xml", &edited());
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n2 screenshot before.png\n3 edit scene.xml with v2.xml\n4 wait-reload 5000\n",
    );
    let out = view_scripted(
        &wrap,
        dir.path(),
        6,
        "keys.txt",
        "after.png",
        "cena view with an edit",
    );
    assert!(
        stdout(&out).contains("reloaded scene.xml"),
        "{}",
        stdout(&out)
    );
    let v1 = render(dir.path(), "v2.xml", "unused.png", &[]);
    std::fs::write(dir.path().join("v1.xml"), scene_xml(FRONT, "")).unwrap();
    let v1_ref = render(dir.path(), "v1.xml", "v1.png", &[]);
    assert_matches(
        "before-edit",
        &load(&dir.path().join("before.png")),
        &v1_ref,
        &SAME_FRAME,
    );
    assert_matches(
        "after-edit",
        &load(&dir.path().join("after.png")),
        &v1,
        &SAME_FRAME,
    );
}

#[test]
fn a_broken_edit_shows_the_error_and_keeps_the_last_good_frame() {
    let Some(wrap) = display() else { return };
    let dir = models();
    let good = scene_xml(FRONT, "");
    write(dir.path(), "scene.xml", &good);
    write(dir.path(), "good.xml", &good);
    // Line 16 loses a closing quote: malformed XML at a known place.
    let broken = good.replace(r#"<diffuse R="60""#, r#"<diffuse R="60"#);
    assert_ne!(broken, good);
    write(dir.path(), "broken.xml", &broken);
    write(dir.path(), "fixed.xml", &edited());
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n\
         2 edit scene.xml with broken.xml\n\
         3 wait-reload 5000\n\
         5 screenshot broken.png\n\
         6 edit scene.xml with fixed.xml\n\
         7 wait-reload 5000\n",
    );
    let out = view_scripted(
        &wrap,
        dir.path(),
        9,
        "keys.txt",
        "fixed.png",
        "cena view through a broken edit",
    );
    let err = stderr(&out);
    assert!(
        err.contains("scene.xml:16:") && err.contains("keeping the last good scene"),
        "the error must name file:line:col: {err}"
    );
    assert!(stdout(&out).contains("(fixed)"), "{}", stdout(&out));

    let shot = load(&dir.path().join("broken.png"));
    let good_ref = render(dir.path(), "good.xml", "good.png", &[]);
    // Above the error banner, the last good scene is still drawn ...
    let rows = WIDTH * 3 / 5;
    assert_matches(
        "kept-frame",
        &top(&shot, rows),
        &top(&good_ref, rows),
        &SAME_FRAME,
    );
    // ... and the banner (dark red) covers the bottom rows.
    let red = (0..WIDTH)
        .filter(|&x| {
            let p = shot.get_pixel(x, WIDTH - 4).0;
            p[0] > 60 && p[1] < 20 && p[2] < 20
        })
        .count();
    assert!(
        red > WIDTH as usize / 2,
        "no error banner at the bottom ({red} red pixels)"
    );

    let fixed_ref = render(dir.path(), "fixed.xml", "fixed-ref.png", &[]);
    assert_matches(
        "after-fix",
        &load(&dir.path().join("fixed.png")),
        &fixed_ref,
        &SAME_FRAME,
    );
}

#[test]
fn an_edited_model_file_is_picked_up() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n2 edit box.3d with sphere.3d\n3 wait-reload 5000\n",
    );
    let out = view_scripted(
        &wrap,
        dir.path(),
        5,
        "keys.txt",
        "after.png",
        "cena view with a model edit",
    );
    assert!(stdout(&out).contains("reloaded box.3d"), "{}", stdout(&out));
    // Rendered after the edit, so box.3d is now a sphere on disk.
    let expected = render(dir.path(), "scene.xml", "ref.png", &[]);
    assert_matches(
        "model-edit",
        &load(&dir.path().join("after.png")),
        &expected,
        &SAME_FRAME,
    );
}

#[test]
fn a_model_made_after_the_scene_names_it_is_picked_up() {
    let Some(wrap) = display() else { return };
    let dir = front_scene();
    // The scene is edited first to name a model that does not exist yet;
    // then the model is made (as a student runs the generator after
    // writing the scene), with no further edit of the scene.
    let later =
        scene_xml(FRONT, "").replace(r#"<model file="box.3d">"#, r#"<model file="late.3d">"#);
    write(dir.path(), "later.xml", &later);
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n\
         2 edit scene.xml with later.xml\n\
         3 wait-reload 5000\n\
         5 edit late.3d with sphere.3d\n\
         6 wait-reload 5000\n",
    );
    let out = view_scripted(
        &wrap,
        dir.path(),
        8,
        "keys.txt",
        "after.png",
        "cena view with a model made late",
    );
    assert!(stderr(&out).contains("late.3d"), "{}", stderr(&out));
    assert!(stdout(&out).contains("(fixed)"), "{}", stdout(&out));
    let expected = render(dir.path(), "scene.xml", "ref.png", &[]);
    assert_matches(
        "late-model",
        &load(&dir.path().join("after.png")),
        &expected,
        &SAME_FRAME,
    );
}
