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

/// What the test found: the lines for `metrics.txt`, and what failed.
#[derive(Default)]
struct Record {
    metrics: String,
    failures: Vec<String>,
}

impl Record {
    fn note(&mut self, line: &str) {
        self.metrics.push_str(line);
        self.metrics.push('\n');
    }

    fn fail(&mut self, why: String) {
        self.failures.push(why);
    }

    /// Scores `web` against `native` (IoU and mean RGB error), noting the
    /// line, and a failure with the three images' paths when it misses.
    fn score(&mut self, name: &str, web: &Path, native: &Path) {
        let a = load_rgba(web).expect("the browser's screenshot reads");
        let b = load_rgba(native).expect("the native render reads");
        let line = match surface_score(&a, &b) {
            Ok(s) => {
                let pass = s.iou >= MIN_IOU && s.mean_rgb_error <= MAX_RGB_ERROR;
                format!(
                    "{name}: IoU {:.4} (≥ {MIN_IOU}), mean RGB error {:.4} (≤ {MAX_RGB_ERROR}), \
                     lit pixels {} web / {} native: {}",
                    s.iou,
                    s.mean_rgb_error,
                    s.ours_pixels,
                    s.reference_pixels,
                    if pass { "pass" } else { "FAIL" }
                )
            }
            Err(e) => format!("{name}: cannot compare: {e}: FAIL"),
        };
        self.note(&line);
        if !line.ends_with("pass") {
            let diff = web.with_extension("diff.png");
            if let Ok(d) = cena_compare::diff::abs_diff(&a, &b, 8.0) {
                let _ = cena_compare::save_png(&d, &diff);
            }
            self.fail(format!(
                "{line}\n  web {}, native {}, diff {}",
                web.display(),
                native.display(),
                diff.display()
            ));
        }
    }

    /// Notes how much of the picture changed from `before` to `after`, and
    /// a failure below `at_least` (a fraction of the pixels).
    fn changed(&mut self, what: &str, before: &Path, after: &Path, at_least: f64) {
        let a = load_rgba(before).expect("a screenshot reads");
        let b = load_rgba(after).expect("a screenshot reads");
        let changed = cena_compare::metrics::compare(&a, &b)
            .map(|s| s.fraction_differing)
            .unwrap_or(0.0);
        self.note(&format!(
            "{what}: {:.2}% of pixels changed",
            changed * 100.0
        ));
        if changed < at_least {
            self.fail(format!(
                "{what} changed only {:.3}% of the canvas ({})",
                changed * 100.0,
                after.display()
            ));
        }
    }
}

/// `cena render SCENE --time 30` at the size of the browser's screenshot
/// `web`, into `native`.
fn render_like(scene: &Path, web: &Path, native: &Path) {
    let (w, h) = image::image_dimensions(web).expect("the browser's screenshot");
    cena(&[
        "render",
        scene.to_str().unwrap(),
        "--time",
        "30",
        "--width",
        &w.to_string(),
        "--height",
        &h.to_string(),
        "-o",
        native.to_str().unwrap(),
    ]);
}

/// Runs `web/tests/browser.mjs` with `args` on `backend`, writing into
/// `out`, and returns its report; fails with what it printed if it failed.
fn drive(
    root: &Path,
    tools: &(String, PathBuf),
    backend: &str,
    out: &Path,
    args: &[&std::ffi::OsStr],
) -> serde_json::Value {
    let (node, chromium) = tools;
    let run = Command::new(node)
        .env("CHROMIUM", chromium)
        .arg(root.join("web/tests/browser.mjs"))
        .args(["--backend", backend])
        .arg("--out")
        .arg(out)
        .args(args)
        .output()
        .expect("node runs");
    let report =
        std::fs::read_to_string(out.join(format!("web-{backend}.json"))).unwrap_or_default();
    assert!(
        run.status.success(),
        "the browser driver failed on {backend}:\n{}{}\nreport: {report}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    serde_json::from_str(&report).expect("the report is JSON")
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
    let tools = match browser_tools(&root) {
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
    let report = drive(
        &root,
        &tools,
        "webgl2",
        &out,
        &[
            "--pick".as_ref(),
            "test_4_1.xml".as_ref(),
            "--hosted".as_ref(),
            hosted_url.as_ref(),
            "--folder".as_ref(),
            folder.as_os_str(),
            "--broken".as_ref(),
            broken.as_os_str(),
        ],
    );
    let shot = |name: &str| out.join(format!("web-{name}-webgl2.png"));
    let mut r = Record::default();
    r.note(&format!(
        "backend {} ({}); first frame at {} ms after navigation start",
        report["demo"]["backend"], report["demo"]["adapter"], report["demo"]["firstFrameMs"]
    ));

    // Step 3: the demo against cena render at the screenshot's size.
    let native_demo = out.join("native-demo.png");
    render_like(
        &root.join("scenes/solar-system.xml"),
        &shot("demo"),
        &native_demo,
    );
    r.score("demo, t = 30", &shot("demo"), &native_demo);

    // The viewer's input in the page: the panel (Tab), the help (F1) and a
    // drag of the orbit camera each change the picture; and the demo moves
    // when not paused.
    for (what, file) in [
        ("Tab (panel)", "panel"),
        ("F1 (help)", "help"),
        ("a left drag (orbit)", "dragged"),
    ] {
        r.changed(what, &shot("demo"), &shot(file), 0.01);
    }
    r.changed(
        "the demo running, over 10 frames",
        &shot("running-a"),
        &shot("running-b"),
        0.0005,
    );

    // Step 4: the course scene, its models made natively by conformance.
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
    render_like(
        &conf.join("test_4_1/test_4_1.xml"),
        &shot("course"),
        &native_course,
    );
    let notes = report["course"]["messages"].as_str().unwrap_or("");
    r.note(&format!("course notes in the page:\n{notes}"));
    r.score(
        "course test_4_1 (dropped folder), t = 30",
        &shot("course"),
        &native_course,
    );

    // A hosted scene (?scene=/scene/full.xml from `cena web`): its include
    // and the files both name, fetched relative to it.
    let native_hosted = out.join("native-hosted.png");
    render_like(&hosted_scene, &shot("hosted"), &native_hosted);
    r.score(
        "scenes/tests/2021/full.xml (served by cena web, with an include), t = 30",
        &shot("hosted"),
        &native_hosted,
    );

    // Step 5: the broken scene's place in the page, the last scene still drawn.
    let shown = report["broken"]["messages"].as_str().unwrap_or("");
    r.note(&format!("broken scene, the page says:\n{shown}"));
    if !shown.contains("broken.xml:3:33") || !shown.contains("oops") {
        r.fail(format!(
            "the page does not show broken.xml:3:33 and its line: {shown:?}"
        ));
    }
    r.note(&format!(
        "frames drawn after the error: {} then {}",
        report["broken"]["frames"], report["broken"]["framesAfter"]
    ));
    std::fs::write(out.join("metrics.txt"), &r.metrics).expect("metrics.txt");
    eprintln!("{}", r.metrics);
    assert!(
        r.failures.is_empty(),
        "{}\n(all: {})",
        r.failures.join("\n"),
        out.join("metrics.txt").display()
    );
}

#[test]
fn webgpu_draws_frames_without_an_error() {
    let root = workspace_root().canonicalize().expect("the workspace root");
    let tools = match browser_tools(&root) {
        Ok(t) => t,
        Err(why) => return Need::Browser.missing(why),
    };
    let out = root.join("target/browser-test-webgpu");
    let _ = std::fs::remove_dir_all(&out);
    let report = drive(
        &root,
        &tools,
        "webgpu",
        &out,
        &["--frames".as_ref(), "30".as_ref()],
    );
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
