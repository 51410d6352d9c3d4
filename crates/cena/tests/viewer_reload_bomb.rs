//! Hot reload under the expansion budget (issue 22): an include bomb saved
//! over a good scene is refused like any broken edit, at once, and the
//! last good scene stays on screen.

mod viewer_support;

use viewer_support::*;

#[test]
fn a_bomb_saved_over_a_good_scene_keeps_the_last_good_scene() {
    let Some(wrap) = display() else { return };
    let dir = models();
    let good = scene_xml(FRONT, "");
    write(dir.path(), "scene.xml", &good);
    write(dir.path(), "good.xml", &good);
    // Nine files, each including the next ten times: 10^8 boxes.
    let includes = |file: &str| {
        format!(
            "<group>{}</group>",
            format!("<input file=\"{file}\"/>").repeat(10)
        )
    };
    for level in 2..9 {
        let next = format!("l{}.xml", level + 1);
        write(
            dir.path(),
            &format!("l{level}.xml"),
            &format!("<world>{}</world>", includes(&next)),
        );
    }
    write(
        dir.path(),
        "l9.xml",
        "<world><group><models><model file=\"box.3d\"/></models></group></world>",
    );
    let bomb = good.replace("</world>", &format!("{}</world>", includes("l2.xml")));
    assert_ne!(bomb, good);
    write(dir.path(), "bomb.xml", &bomb);
    write(dir.path(), "fixed.xml", &edited());
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n\
         2 edit scene.xml with bomb.xml\n\
         3 wait-reload 5000\n\
         5 edit scene.xml with fixed.xml\n\
         6 wait-reload 5000\n",
    );
    let out = view_scripted(
        &wrap,
        dir.path(),
        8,
        "keys.txt",
        "fixed.png",
        "cena view through a bomb",
    );
    let err = stderr(&out);
    assert!(
        err.contains("the scene expands to more than 10,000,000 model instances")
            && err.contains("keeping the last good scene"),
        "the bomb must be refused by the budget: {err}"
    );
    // The viewer kept running on the last good scene (the banner, which
    // shows the whole long message, covers the window, so no screenshot
    // of it is compared: viewer_reload.rs checks the kept frame) and took
    // the next good edit.
    assert!(stdout(&out).contains("(fixed)"), "{}", stdout(&out));
    let fixed_ref = render(dir.path(), "fixed.xml", "fixed-ref.png", &[]);
    assert_matches(
        "after-bomb-fixed",
        &load(&dir.path().join("fixed.png")),
        &fixed_ref,
        &SAME_FRAME,
    );
}

/// The scene with the sphere's model swapped for the box: easy to tell apart.
fn edited() -> String {
    scene_xml(FRONT, "").replace(r#"<model file="box.3d">"#, r#"<model file="sphere.3d">"#)
}
