//! `cena conformance` on the synthetic course kits of `tests/kits/`: every
//! class of kit the command must handle without flags (window frames of
//! every colour and system, bare images, client sizes 512, 600x450 and
//! 800, references with and without axes, scripts beside the tests,
//! comments naming other files, swapped numbers, unloadable scenes).
//!
//! The kits hold only scenes and scripts. Their screenshots are made here:
//! each reference is drawn by the conformance run's own rules from the
//! models `tests/kits/EXPECTED` names (the truth), then put in the window
//! frame it names. With the course folder (`CENA_SHARED`), four course
//! screenshots are put in new frames as well. Skips without a GPU adapter
//! unless `CENA_REQUIRE_GPU` is set.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use cena::conformance::{Backend, Look, open_gpu, render_look};
use cena_compare::synthetic::{WindowStyle, client_offset, wrap};
use cena_compare::{Rgba, RgbaImage};

/// One `[kit/test]` section of EXPECTED.
#[derive(Debug, Default, Clone)]
struct Expected {
    kit: String,
    test: String,
    frame: String,
    client: Option<(u32, u32)>,
    axes: Option<bool>,
    make: Vec<String>,
    course: Option<String>,
    expect: String,
    notes: Vec<String>,
}

fn kits_dir() -> PathBuf {
    cena_testkit::workspace_root().join("tests/kits")
}

fn parse_expected(text: &str) -> Vec<Expected> {
    let mut out: Vec<Expected> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            let (kit, test) = name.split_once('/').expect("[kit/test]");
            out.push(Expected {
                kit: kit.into(),
                test: test.into(),
                ..Default::default()
            });
            continue;
        }
        let (key, value) = line
            .split_once('=')
            .unwrap_or_else(|| panic!("EXPECTED:{}: expected key = value", i + 1));
        let (key, value) = (key.trim(), value.trim().to_string());
        let e = out.last_mut().expect("a [kit/test] section first");
        match key {
            "frame" => e.frame = value,
            "client" => {
                let (w, h) = value.split_once('x').expect("WxH");
                e.client = Some((w.parse().unwrap(), h.parse().unwrap()));
            }
            "axes" => e.axes = Some(value == "yes"),
            "make" => e.make.push(value),
            "course" => e.course = Some(value),
            "expect" => e.expect = value,
            "note" => e.notes.push(value),
            other => panic!("EXPECTED:{}: unknown key {other}", i + 1),
        }
    }
    out
}

fn rgb(s: &str) -> [u8; 3] {
    let v: Vec<u8> = s.split(',').map(|c| c.trim().parse().unwrap()).collect();
    [v[0], v[1], v[2]]
}

/// The window style a frame name stands for; `None` for bare pictures.
fn style(frame: &str) -> Option<WindowStyle> {
    let (name, arg) = frame.split_once(' ').unwrap_or((frame, ""));
    match name {
        "windows-light" => Some(WindowStyle::WINDOWS_LIGHT),
        "windows-dark" => Some(WindowStyle::WINDOWS_DARK),
        "accent" => Some(WindowStyle::windows_accent(rgb(arg))),
        "mac" => Some(WindowStyle::MAC),
        "gnome-dark" => Some(WindowStyle::GNOME_DARK),
        "windows-7" => Some(WindowStyle::WINDOWS_7),
        "bare" | "border" => None,
        other => panic!("unknown frame {other}"),
    }
}

/// The screenshot of `client` in `frame`, and where the client lands.
fn framed(client: &RgbaImage, frame: &str) -> (RgbaImage, (u32, u32)) {
    if let Some(s) = style(frame) {
        return (wrap(client, &s), client_offset(&s));
    }
    if let Some(c) = frame.strip_prefix("border ") {
        let [r, g, b] = rgb(c);
        let mut img = RgbaImage::from_pixel(
            client.width() + 2,
            client.height() + 2,
            Rgba([r, g, b, 255]),
        );
        image::imageops::replace(&mut img, client, 1, 1);
        return (img, (1, 1));
    }
    (client.clone(), (0, 0))
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let dest = to.join(p.file_name().unwrap());
        if p.is_dir() {
            copy_dir(&p, &dest);
        } else {
            std::fs::copy(&p, &dest).unwrap();
        }
    }
}

/// Draws a test's reference from its truth and frames it beside the scene.
fn make_reference(
    gpu: &cena_render::Gpu,
    e: &Expected,
    kit: &Path,
    truth_root: &Path,
) -> (u32, u32) {
    let xml = kit.join(format!("{}.xml", e.test));
    let truth = truth_root.join(&e.kit).join(&e.test);
    std::fs::create_dir_all(&truth).unwrap();
    let truth_xml = truth.join(format!("{}.xml", e.test));
    std::fs::copy(&xml, &truth_xml).unwrap();
    for m in &e.make {
        let mut words: Vec<String> = m.split_whitespace().map(str::to_string).collect();
        for w in words.iter_mut() {
            if w.ends_with(".patch") {
                *w = kit.join(&*w).to_string_lossy().into_owned();
            }
        }
        let last = words.len() - 1;
        let out = truth.join(&words[last]);
        std::fs::create_dir_all(out.parent().unwrap()).unwrap();
        words[last] = out.to_string_lossy().into_owned();
        cena::generate::generate_from_args(&words, false)
            .unwrap_or_else(|err| panic!("{}/{}: make {m}: {err:#}", e.kit, e.test));
    }
    let look = if cena::conformance::find_tests(&xml).unwrap()[0].look() == Look::Wireframe {
        Look::Wireframe
    } else {
        Look::Lit
    };
    let size = e.client.expect("client = WxH");
    let axes = e.axes.expect("axes = yes|no");
    let client = render_look(gpu, &truth_xml, look, size, axes, 0.0)
        .unwrap_or_else(|err| panic!("{}/{}: {err:#}", e.kit, e.test));
    let (shot, at) = framed(&client, &e.frame);
    cena_compare::save_png(&shot, &kit.join(format!("{}.png", e.test))).unwrap();
    at
}

/// Puts a course test and its screenshot's client area, in a new frame,
/// into the reframed kit.
fn reframe_course(e: &Expected, course: &Path, kit: &Path) -> (u32, u32) {
    let rel = e.course.as_ref().unwrap();
    let xml = course.join(format!("{rel}.xml"));
    std::fs::create_dir_all(kit).unwrap();
    std::fs::copy(&xml, kit.join(format!("{}.xml", e.test))).unwrap();
    let case = &cena::conformance::find_tests(&xml).unwrap()[0];
    let png = case
        .reference
        .clone()
        .expect("the course test's screenshot");
    let shot = cena_compare::load_rgba(&png).unwrap();
    let (area, client) = cena_compare::crop_client(&shot, 512, 512).unwrap();
    assert!(area.is_whole(), "{}: {area:?}", png.display());
    let (framed, at) = framed(&client, &e.frame);
    cena_compare::save_png(&framed, &kit.join(format!("{}.png", e.test))).unwrap();
    if let Some(t) = std::fs::read_dir(course)
        .unwrap()
        .flatten()
        .find(|f| f.path().extension().is_some_and(|x| x == "patch"))
    {
        std::fs::copy(t.path(), kit.join(t.file_name())).unwrap();
    }
    at
}

/// The test's line in the table, and its notes.
fn report_for(stdout: &str, test: &str) -> (String, Vec<String>) {
    let line = stdout
        .lines()
        .find(|l| l.split_whitespace().next() == Some(test))
        .unwrap_or_else(|| panic!("no line for {test} in\n{stdout}"))
        .to_string();
    let prefix = format!("{test}: note: ");
    let notes = stdout
        .lines()
        .filter_map(|l| l.strip_prefix(&prefix))
        .map(str::to_string)
        .collect();
    (line, notes)
}

#[test]
fn every_kind_of_kit_is_scored_without_flags() {
    let expected = parse_expected(
        &std::fs::read_to_string(kits_dir().join("EXPECTED")).expect("tests/kits/EXPECTED"),
    );
    let Some(gpu) = cena_testkit::gpu_or_skip(open_gpu(Backend::Auto)) else {
        return;
    };
    // Without the course folder only the reframed course tests are left
    // out (said as a skip; a failure under CENA_REQUIRE_COURSE).
    let course = cena_testkit::course();
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR")).join("conformance_kits");
    let _ = std::fs::remove_dir_all(&tmp);
    let kits = tmp.join("kits");
    copy_dir(&kits_dir(), &kits);
    std::fs::remove_file(kits.join("EXPECTED")).unwrap();
    let _ = std::fs::remove_file(kits.join("README.md"));

    // Every reference, and where its client area lies.
    let mut at: BTreeMap<(String, String), (u32, u32, u32, u32)> = BTreeMap::new();
    let mut by_kit: BTreeMap<String, Vec<&Expected>> = BTreeMap::new();
    for e in &expected {
        let kit = kits.join(&e.kit);
        let spot = match (&e.course, &course) {
            (Some(_), None) => continue,
            (Some(_), Some(c)) => {
                let (x, y) = reframe_course(e, c, &kit);
                Some((x, y, 512, 512))
            }
            (None, _) if e.frame == "none" => None,
            (None, _) => {
                let (x, y) = make_reference(&gpu, e, &kit, &tmp.join("truth"));
                let (w, h) = e.client.unwrap();
                Some((x, y, w, h))
            }
        };
        if let Some(s) = spot {
            at.insert((e.kit.clone(), e.test.clone()), s);
        }
        by_kit.entry(e.kit.clone()).or_default().push(e);
    }

    let mut problems = Vec::new();
    for (kit, tests) in &by_kit {
        let out = tmp.join("out").join(kit);
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_cena"))
            .arg("conformance")
            .arg(kits.join(kit))
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&run.stdout).into_owned();
        let stderr = String::from_utf8_lossy(&run.stderr).into_owned();
        println!("== {kit}\n{stdout}{stderr}");
        let all_pass = tests.iter().all(|e| e.expect == "pass");
        if run.status.success() != all_pass {
            problems.push(format!(
                "{kit}: exit status {:?}, expected {}",
                run.status.code(),
                if all_pass { "success" } else { "failure" }
            ));
        }
        for e in tests {
            let name = format!("{kit}/{}", e.test);
            let (line, notes) = report_for(&stdout, &e.test);
            if let Some(why) = e.expect.strip_prefix("not evaluated: ") {
                if !line.contains("not evaluated: ") || !line.contains(why) {
                    problems.push(format!(
                        "{name}: expected 'not evaluated: …{why}…', got: {line}"
                    ));
                }
            } else if !line.ends_with("PASS") {
                problems.push(format!("{name}: expected PASS, got: {line}"));
            } else if e.course.is_none()
                && !(line.contains("F 1.000") || line.contains("IoU 1.000"))
            {
                // Drawn by the same rules from the same models: any
                // difference is the pipeline's (a crop, a size, the axes).
                problems.push(format!("{name}: expected a perfect score, got: {line}"));
            }
            if let Some(&(x, y, w, h)) = at.get(&(kit.clone(), e.test.clone())) {
                let want = format!("{w}x{h}+{x}+{y}");
                let cols: Vec<&str> = line.split_whitespace().collect();
                if cols.get(2) != Some(&want.as_str()) {
                    problems.push(format!("{name}: client area should be {want}: {line}"));
                }
                let axes = match (e.axes, &e.course) {
                    (Some(false), _) => "no",
                    _ => "yes",
                };
                if cols.get(3) != Some(&axes) {
                    problems.push(format!("{name}: axes should be {axes}: {line}"));
                }
            }
            for n in &e.notes {
                if !notes.iter().any(|got| got.contains(n.as_str())) {
                    problems.push(format!("{name}: no note containing '{n}' in {notes:#?}"));
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} problem(s):\n{}\n(outputs under {})",
        problems.len(),
        problems.join("\n"),
        tmp.display()
    );
}

#[test]
fn the_expected_table_names_only_committed_tests() {
    let expected = parse_expected(&std::fs::read_to_string(kits_dir().join("EXPECTED")).unwrap());
    assert!(expected.len() >= 15, "{}", expected.len());
    for e in expected.iter().filter(|e| e.course.is_none()) {
        let xml = kits_dir().join(&e.kit).join(format!("{}.xml", e.test));
        assert!(
            xml.is_file(),
            "{} is listed in EXPECTED but missing",
            xml.display()
        );
        assert!(!e.expect.is_empty(), "{}/{}: no expect", e.kit, e.test);
        if e.frame != "none" {
            assert!(
                e.client.is_some() && e.axes.is_some() && !e.make.is_empty(),
                "{e:?}"
            );
        }
    }
}
