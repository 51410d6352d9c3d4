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
    write(
        dir.path(),
        "keys.txt",
        "0 key Space\n\
         2 edit scene.xml with bomb.xml\n\
         3 wait-reload 5000\n",
    );
    let out = view_scripted(
        &wrap,
        dir.path(),
        5,
        "keys.txt",
        "bomb.png",
        "cena view through a bomb",
    );
    let err = stderr(&out);
    assert!(
        err.contains("the scene expands to more than 10,000,000 model instances")
            && err.contains("keeping the last good scene"),
        "the bomb must be refused by the budget: {err}"
    );
    let shot = load(&dir.path().join("bomb.png"));
    let good_ref = render(dir.path(), "good.xml", "good.png", &[]);
    // Above the error banner, the last good scene is still drawn.
    let rows = WIDTH * 3 / 5;
    assert_matches(
        "kept-frame",
        &top(&shot, rows),
        &top(&good_ref, rows),
        &SAME_FRAME,
    );
}
