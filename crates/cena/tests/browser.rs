//! The browser build in a real browser (issue 19): Debian's chromium,
//! headless, driven by `web/tests/browser.mjs` (puppeteer-core) on the page
//! `scripts/build-web.sh` built, compared with `cena render` through
//! cena-compare.
//!
//! - 1: the demo at `?time=30&paused`;
//! - 2: its first frame, a screenshot;
//! - 3: that screenshot against `cena render` of the same scene, time and
//!   size: IoU of the lit pixels ≥ 0.95 and mean RGB error ≤ 0.03;
//! - the viewer's input: F1 (help), Tab (panel) and a left drag (orbit)
//!   each change the picture;
//! - 4: a course test folder (phase 4) uploaded through the page's own
//!   folder input, its models made in the page by cena's generator from
//!   the XML comments, compared the same way with `cena conformance`'s
//!   working copy rendered by `cena render`;
//! - 5: a broken scene uploaded the same way shows its `file:line:col` and
//!   source line in the page, and the last good scene stays drawn.
//!
//! Screenshots, native renders and `metrics.txt` are written to
//! `target/browser-test/` (kept after the run). Needs [`Need::Browser`]
//! (and the course files for step 4); `.ci/run` builds and installs all of
//! it and sets `CENA_REQUIRE_BROWSER`.

use std::path::{Path, PathBuf};
use std::process::Command;

use cena_compare::{load_rgba, surface_score};
use cena_testkit::{Need, workspace_root};

const MIN_IOU: f64 = 0.95;
const MAX_RGB_ERROR: f64 = 0.03;

/// What the browser test needs, or why it cannot run.
fn browser_tools(root: &Path) -> Result<(String, PathBuf), String> {
    let dist = root.join("web/dist");
    for f in ["index.html", "pkg/cena_web.js", "pkg/cena_web_bg.wasm"] {
        if !dist.join(f).is_file() {
            return Err(format!(
                "{} is missing (run scripts/build-web.sh)",
                dist.join(f).display()
            ));
        }
    }
    let modules = root.join("web/tests/node_modules/puppeteer-core");
    if !modules.is_dir() {
        return Err(format!(
            "{} is missing (npm ci in web/tests)",
            modules.display()
        ));
    }
    let node = std::env::var("NODE").unwrap_or_else(|_| "node".into());
    match Command::new(&node).arg("--version").output() {
        Ok(o) if o.status.success() => {}
        _ => return Err(format!("{node} does not run (install node ≥ 18)")),
    }
    let chromium =
        PathBuf::from(std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into()));
    if !chromium.is_file() {
        return Err(format!(
            "{} is missing (apt-get install chromium)",
            chromium.display()
        ));
    }
    Ok((node, chromium))
}

fn cena(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(args)
        .output()
        .expect("cena runs");
    assert!(
        out.status.success(),
        "cena {} failed:\n{}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Scores `web` against `native`, appends the line to `metrics`, and
/// returns it with whether it passes.
fn score(name: &str, web: &Path, native: &Path, metrics: &mut String) -> (bool, String) {
    let a = load_rgba(web).expect("the browser's screenshot reads");
    let b = load_rgba(native).expect("the native render reads");
    let line = match surface_score(&a, &b) {
        Ok(s) => {
            let pass = s.iou >= MIN_IOU && s.mean_rgb_error <= MAX_RGB_ERROR;
            format!(
                "{name}: IoU {:.4} (≥ {MIN_IOU}), mean RGB error {:.4} (≤ {MAX_RGB_ERROR}), lit \
                 pixels {} web / {} native: {}",
                s.iou,
                s.mean_rgb_error,
                s.ours_pixels,
                s.reference_pixels,
                if pass { "pass" } else { "FAIL" }
            )
        }
        Err(e) => format!("{name}: cannot compare: {e}: FAIL"),
    };
    metrics.push_str(&line);
    metrics.push('\n');
    if !line.ends_with("pass") {
        let diff = web.with_extension("diff.png");
        if let Ok(d) = cena_compare::diff::abs_diff(&a, &b, 8.0) {
            let _ = cena_compare::save_png(&d, &diff);
        }
        return (
            false,
            format!(
                "{line}\n  web {}, native {}, diff {}",
                web.display(),
                native.display(),
                diff.display()
            ),
        );
    }
    (true, line)
}

/// `cena web` stopped when dropped.
struct Server(std::process::Child);

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts `cena web` on a free port with the built page and `scene`'s
/// folder, and returns it with the address it printed (the page with
/// `?scene=/scene/NAME`).
fn cena_web(root: &Path, scene: &Path) -> (Server, String) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(["web", "--port", "0", "--dist"])
        .arg(root.join("web/dist"))
        .arg(scene)
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("cena web runs");
    let stdout = child.stdout.take().expect("piped stdout");
    let server = Server(child);
    let mut line = String::new();
    std::io::BufReader::new(stdout)
        .read_line(&mut line)
        .expect("cena web says where it serves");
    let url = line
        .split_whitespace()
        .find(|w| w.starts_with("http://127.0.0.1:"))
        .unwrap_or_else(|| panic!("no address in {line:?}"))
        .to_string();
    (server, url)
}

/// A scene with an error at a known place: line 3, column 33.
const BROKEN: &str = "<world>\n  <group>\n    <transform><translate x=\"1\" y=\"oops\" z=\"0\"/></transform>\n  </group>\n</world>\n";

#[test]
fn the_browser_draws_what_cena_render_draws() {
    let root = workspace_root().canonicalize().expect("the workspace root");
    let (node, chromium) = match browser_tools(&root) {
        Ok(t) => t,
        Err(why) => return Need::Browser.missing(why),
    };
    let Some(course) = cena_testkit::course_if_present() else {
        return Need::Course.missing("the course files are not here (CENA_SHARED)");
    };
    let folder = course.join("test_files_phase_4");
    let out = root.join("target/browser-test");
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&out).expect("the output folder");
    let broken = out.join("broken");
    std::fs::create_dir_all(&broken).expect("the broken folder");
    std::fs::write(broken.join("broken.xml"), BROKEN).expect("the broken scene");

    // `cena web` serving the page and a scene folder with an include.
    let hosted_scene = root.join("scenes/tests/2021/full.xml");
    let (_server, hosted_url) = cena_web(&root, &hosted_scene);
    let run = Command::new(&node)
        .env("CHROMIUM", &chromium)
        .arg(root.join("web/tests/browser.mjs"))
        .args(["--backend", "webgl2", "--pick", "test_4_1.xml"])
        .arg("--hosted")
        .arg(&hosted_url)
        .arg("--out")
        .arg(&out)
        .arg("--folder")
        .arg(&folder)
        .arg("--broken")
        .arg(&broken)
        .output()
        .expect("node runs");
    let report_path = out.join("web-webgl2.json");
    let report = std::fs::read_to_string(&report_path).unwrap_or_default();
    assert!(
        run.status.success(),
        "the browser driver failed:\n{}{}\nreport: {report}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let report: serde_json::Value = serde_json::from_str(&report).expect("the report is JSON");

    // Step 3: the demo against cena render at the screenshot's size.
    let web_demo = out.join("web-demo-webgl2.png");
    let (w, h) = image::image_dimensions(&web_demo).expect("the demo screenshot");
    let size = [w.to_string(), h.to_string()];
    let native_demo = out.join("native-demo.png");
    let demo = root.join("scenes/solar-system.xml");
    cena(&[
        "render",
        demo.to_str().unwrap(),
        "--time",
        "30",
        "--width",
        &size[0],
        "--height",
        &size[1],
        "-o",
        native_demo.to_str().unwrap(),
    ]);
    let mut metrics = format!(
        "backend {} ({}); first frame at {} ms after navigation start\n",
        report["demo"]["backend"], report["demo"]["adapter"], report["demo"]["firstFrameMs"]
    );
    let mut failures = Vec::new();
    let (ok, line) = score("demo, t = 30", &web_demo, &native_demo, &mut metrics);
    if !ok {
        failures.push(line);
    }

    // The viewer's input in the page: the panel (Tab), the help (F1) and a
    // drag of the orbit camera each change the picture.
    let demo_img = load_rgba(&web_demo).expect("the demo screenshot");
    for (what, file) in [
        ("Tab (panel)", "panel"),
        ("F1 (help)", "help"),
        ("a left drag (orbit)", "dragged"),
    ] {
        let path = out.join(format!("web-{file}-webgl2.png"));
        let img = load_rgba(&path).expect("the input screenshot");
        let changed = cena_compare::metrics::compare(&img, &demo_img)
            .map(|s| s.fraction_differing)
            .unwrap_or(0.0);
        metrics.push_str(&format!(
            "{what}: {:.1}% of pixels changed\n",
            changed * 100.0
        ));
        if changed < 0.01 {
            failures.push(format!(
                "{what} changed only {:.2}% of the canvas ({})",
                changed * 100.0,
                path.display()
            ));
        }
    }

    // The demo animates when not paused.
    let (a, b) = (
        load_rgba(&out.join("web-running-a-webgl2.png")).expect("the running demo, first"),
        load_rgba(&out.join("web-running-b-webgl2.png")).expect("the running demo, later"),
    );
    let moved = cena_compare::metrics::compare(&a, &b)
        .map(|s| s.fraction_differing)
        .unwrap_or(0.0);
    metrics.push_str(&format!(
        "the demo running: {:.2}% of pixels changed over 10 frames\n",
        moved * 100.0
    ));
    if moved < 0.0005 {
        failures.push(format!(
            "the running demo did not move ({:.3}% changed)",
            moved * 100.0
        ));
    }

    // Step 4: the course scene, its models made natively by conformance.
    let web_course = out.join("web-course-webgl2.png");
    let (w, h) = image::image_dimensions(&web_course).expect("the course screenshot");
    let conf = out.join("conformance");
    let xml = folder.join("test_4_1.xml");
    cena(&[
        "conformance",
        xml.to_str().unwrap(),
        "--out",
        conf.to_str().unwrap(),
        "--time",
        "30",
    ]);
    let native_course = out.join("native-course.png");
    let copy = conf.join("test_4_1/test_4_1.xml");
    cena(&[
        "render",
        copy.to_str().unwrap(),
        "--time",
        "30",
        "--width",
        &w.to_string(),
        "--height",
        &h.to_string(),
        "-o",
        native_course.to_str().unwrap(),
    ]);
    let notes = report["course"]["messages"].as_str().unwrap_or("");
    metrics.push_str(&format!("course notes in the page:\n{notes}\n"));
    let (ok, line) = score(
        "course test_4_1 (dropped folder), t = 30",
        &web_course,
        &native_course,
        &mut metrics,
    );
    if !ok {
        failures.push(line);
    }

    // A hosted scene (?scene=/scene/full.xml from `cena web`): its include
    // and the files both name, fetched relative to it.
    let web_hosted = out.join("web-hosted-webgl2.png");
    let (w, h) = image::image_dimensions(&web_hosted).expect("the hosted screenshot");
    let native_hosted = out.join("native-hosted.png");
    cena(&[
        "render",
        hosted_scene.to_str().unwrap(),
        "--time",
        "30",
        "--width",
        &w.to_string(),
        "--height",
        &h.to_string(),
        "-o",
        native_hosted.to_str().unwrap(),
    ]);
    let (ok, line) = score(
        "scenes/tests/2021/full.xml (served by cena web, with an include), t = 30",
        &web_hosted,
        &native_hosted,
        &mut metrics,
    );
    if !ok {
        failures.push(line);
    }

    // Step 5: the broken scene's place in the page, the last scene still drawn.
    let shown = report["broken"]["messages"].as_str().unwrap_or("");
    metrics.push_str(&format!("broken scene, the page says:\n{shown}\n"));
    if !shown.contains("broken.xml:3:33") || !shown.contains("oops") {
        failures.push(format!(
            "the page does not show broken.xml:3:33 and its line: {shown:?}"
        ));
    }
    let (before, after) = (
        &report["broken"]["frames"],
        &report["broken"]["framesAfter"],
    );
    metrics.push_str(&format!(
        "frames drawn after the error: {before} then {after}\n"
    ));
    std::fs::write(out.join("metrics.txt"), &metrics).expect("metrics.txt");
    eprintln!("{metrics}");
    assert!(
        failures.is_empty(),
        "{}\n(all: {})",
        failures.join("\n"),
        out.join("metrics.txt").display()
    );
}

#[test]
fn webgpu_draws_frames_without_an_error() {
    let root = workspace_root().canonicalize().expect("the workspace root");
    let (node, chromium) = match browser_tools(&root) {
        Ok(t) => t,
        Err(why) => return Need::Browser.missing(why),
    };
    let out = root.join("target/browser-test-webgpu");
    let _ = std::fs::remove_dir_all(&out);
    let run = Command::new(&node)
        .env("CHROMIUM", &chromium)
        .arg(root.join("web/tests/browser.mjs"))
        .args(["--backend", "webgpu", "--frames", "30"])
        .arg("--out")
        .arg(&out)
        .output()
        .expect("node runs");
    let report = std::fs::read_to_string(out.join("web-webgpu.json")).unwrap_or_default();
    assert!(
        run.status.success(),
        "the browser driver failed on WebGPU:\n{}{}\nreport: {report}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let report: serde_json::Value = serde_json::from_str(&report).expect("the report is JSON");
    assert_eq!(report["demo"]["backend"], "webgpu", "{report}");
    let frames: u64 = report["demo"]["frames"]
        .as_str()
        .and_then(|f| f.parse().ok())
        .unwrap_or(0);
    assert!(frames >= 30, "only {frames} frames on WebGPU: {report}");
    eprintln!(
        "WebGPU ({}): {frames} frames, first at {} ms",
        report["demo"]["adapter"], report["demo"]["firstFrameMs"]
    );
}
