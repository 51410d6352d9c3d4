//! Soak test of the viewer's hot reload: a running `cena view` sees its
//! scene file, a model and a texture rewritten many times, some rewrites
//! broken. It must not crash, must keep showing the last good scene after
//! each broken rewrite, and its memory must not grow: RSS at the end within
//! 10 % of RSS after the first fifth of the run (the first minute of the
//! full five-minute run).
//!
//! Ignored by default. `CENA_SOAK_SECS` sets the planned length (default
//! 300 s, which makes 500 rewrites; shorter runs scale both down):
//! `CENA_SOAK_SECS=60 cargo test -p cena --test soak -- --ignored --nocapture`

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const FULL_SECS: u64 = 300;
const FULL_REWRITES: u64 = 500;
/// Frames drawn between rewrites, so they spread over the run as a user's
/// edits would (about 0.6 s apart at 60 frames a second).
const IDLE_FRAMES: u64 = 36;

fn cena() -> &'static str {
    env!("CARGO_BIN_EXE_cena")
}

/// An Xvfb of our own (24-bit), so the viewer is our direct child and its
/// RSS can be read; `None` when `DISPLAY` is already set.
struct Display {
    name: String,
    server: Option<Child>,
}

impl Drop for Display {
    fn drop(&mut self) {
        if let Some(s) = self.server.as_mut() {
            let _ = s.kill();
            let _ = s.wait();
        }
    }
}

/// The caller's display, or an Xvfb started for the test; `None` after
/// saying that the test skips (it fails instead under `CENA_REQUIRE_DISPLAY`).
#[track_caller]
fn display() -> Option<Display> {
    if let Some(d) = std::env::var_os("DISPLAY").filter(|d| !d.is_empty()) {
        return Some(Display {
            name: d.to_string_lossy().into_owned(),
            server: None,
        });
    }
    let mut server = match Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1280x1024x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
    {
        Ok(s) => s,
        Err(e) => {
            cena_testkit::Need::Display
                .missing(format_args!("no DISPLAY, and Xvfb cannot start ({e})"));
            return None;
        }
    };
    let mut line = String::new();
    let out = server.stdout.take().expect("piped stdout");
    BufReader::new(out)
        .read_line(&mut line)
        .expect("Xvfb prints its display");
    Some(Display {
        name: format!(":{}", line.trim()),
        server: Some(server),
    })
}

fn run_ok(dir: &Path, args: &[&str]) {
    let out = Command::new(cena())
        .current_dir(dir)
        .args(args)
        .output()
        .expect("cena runs");
    assert!(out.status.success(), "cena {args:?}: {out:?}");
}

fn scene(colour: &str) -> String {
    format!(
        r#"<world>
  <window width="480" height="480"/>
  <camera> <position x="0" y="1" z="6"/> <lookAt x="0" y="0" z="0"/> </camera>
  <lights> <light type="point" posx="4" posy="6" posz="8"/> </lights>
  <group>
    <models>
      <model file="model.3d"> <texture file="tex.png"/> </model>
    </models>
    <group>
      <transform> <translate x="2" y="0" z="0"/> </transform>
      <models> <model file="box.3d"> <color> <diffuse {colour}/> </color> </model> </models>
    </group>
  </group>
</world>
"#
    )
}

fn png(path: &Path, rgb: [u8; 3]) {
    image::RgbaImage::from_fn(16, 16, |x, y| {
        let k = if (x / 4 + y / 4) % 2 == 0 { 1 } else { 2 };
        image::Rgba([rgb[0] / k, rgb[1] / k, rgb[2] / k, 255])
    })
    .save(path)
    .expect("write texture");
}

/// The files the rewrites copy from: good and broken versions of each.
fn variants(dir: &Path) {
    run_ok(dir, &["generate", "sphere", "1", "12", "8", "model.3d"]);
    run_ok(dir, &["generate", "sphere", "1", "12", "8", "v_model_a.3d"]);
    run_ok(
        dir,
        &["generate", "cone", "1", "2", "12", "2", "v_model_b.3d"],
    );
    run_ok(dir, &["generate", "box", "1", "1", "box.3d"]);
    std::fs::write(dir.join("v_model_bad.3d"), "3\n1\n0 0 0\n").expect("write");
    std::fs::write(dir.join("scene.xml"), scene(r#"R="200" G="40" B="40""#)).expect("write");
    std::fs::write(dir.join("v_scene_a.xml"), scene(r#"R="200" G="40" B="40""#)).expect("write");
    std::fs::write(dir.join("v_scene_b.xml"), scene(r#"R="40" G="200" B="40""#)).expect("write");
    let broken = scene(r#"R="40" G="oops" B="40""#);
    std::fs::write(dir.join("v_scene_bad.xml"), broken).expect("write");
    png(&dir.join("tex.png"), [250, 250, 250]);
    png(&dir.join("v_tex_a.png"), [250, 250, 250]);
    png(&dir.join("v_tex_b.png"), [250, 200, 60]);
    std::fs::write(dir.join("v_tex_bad.png"), b"\x89PNG truncated").expect("write");
}

/// One rewrite of the cycle: (target, source, broken).
const CYCLE: [(&str, &str, bool); 10] = [
    ("scene.xml", "v_scene_b.xml", false),
    ("model.3d", "v_model_b.3d", false),
    ("tex.png", "v_tex_b.png", false),
    ("scene.xml", "v_scene_bad.xml", true),
    ("scene.xml", "v_scene_a.xml", false),
    ("model.3d", "v_model_bad.3d", true),
    ("model.3d", "v_model_a.3d", false),
    ("tex.png", "v_tex_bad.png", false),
    ("tex.png", "v_tex_a.png", false),
    ("scene.xml", "v_scene_a.xml", false),
];

/// The viewer's input script: pause, then each rewrite followed by a wait
/// for its reload; around every broken rewrite, a screenshot before and
/// after, which must show the same scene.
fn script(rewrites: u64) -> (String, Vec<(String, String)>) {
    let mut s = String::from("0 key Space\n");
    let mut pairs = Vec::new();
    let mut frame = 2;
    for i in 0..rewrites {
        let (target, source, broken) = CYCLE[(i % CYCLE.len() as u64) as usize];
        if broken {
            let before = format!("before_{i}.png");
            s += &format!("{frame} screenshot {before}\n");
            frame += 1;
            pairs.push((before, format!("after_{i}.png")));
        }
        s += &format!(
            "{frame} edit {target} with {source}\n{} wait-reload 10000\n",
            frame + 1
        );
        frame += 3 + IDLE_FRAMES;
        if broken {
            s += &format!("{frame} screenshot after_{i}.png\n");
            frame += 1;
        }
    }
    s += &format!("{} note done\n", frame + 1);
    (s, pairs)
}

fn rss_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// The top half of a screenshot: the error banner of a broken
/// edit sits at the bottom and is expected to differ.
fn top(path: &Path) -> image::RgbaImage {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8();
    let h = img.height() / 2;
    image::imageops::crop_imm(&img, 0, 0, img.width(), h).to_image()
}

fn differing_fraction(a: &image::RgbaImage, b: &image::RgbaImage) -> f64 {
    assert_eq!(a.dimensions(), b.dimensions());
    let diff = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > 2))
        .count();
    diff as f64 / (a.width() * a.height()) as f64
}

#[test]
#[ignore = "long: run with CENA_SOAK_SECS=N -- --ignored"]
fn viewer_survives_hundreds_of_hot_reloads_without_growing() {
    let secs: u64 = std::env::var("CENA_SOAK_SECS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(FULL_SECS);
    let rewrites = (FULL_REWRITES * secs / FULL_SECS).max(20);
    let Some(display) = display() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    variants(dir.path());
    let (text, pairs) = script(rewrites);
    std::fs::write(dir.path().join("keys.txt"), text).expect("write script");
    let frames = (rewrites * (6 + IDLE_FRAMES) + 20).to_string();
    let mut child = Command::new(cena())
        .current_dir(dir.path())
        .env("DISPLAY", &display.name)
        .args([
            "view",
            "scene.xml",
            "--frames",
            &frames,
            "--script",
            "keys.txt",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("cena view starts");
    let pid = child.id();
    // Sample RSS while it runs; the readers drain the pipes so it never blocks.
    // RSS is read each time the viewer reports a rewrite, so the baseline
    // and the end compare the same process after the same kind of work.
    let out_reader = std::thread::spawn({
        let s = child.stdout.take().expect("stdout");
        move || {
            let mut text = String::new();
            let mut rss_at_edit = Vec::new();
            for line in BufReader::new(s).lines().map_while(Result::ok) {
                if line.starts_with("edited ") {
                    rss_at_edit.push(rss_kib(pid).unwrap_or(0));
                }
                text += &line;
                text.push('\n');
            }
            (text, rss_at_edit)
        }
    });
    let err_reader = std::thread::spawn({
        let mut s = child.stderr.take().expect("stderr");
        move || std::io::read_to_string(&mut s).unwrap_or_default()
    });
    let start = Instant::now();
    let limit = Duration::from_secs(secs * 4 + 120);
    let status = loop {
        if let Some(st) = child.try_wait().expect("wait on viewer") {
            break st;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("the viewer ran for more than {}s: hung?", limit.as_secs());
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    let (stdout, rss) = out_reader.join().expect("stdout reader");
    let stderr = err_reader.join().expect("stderr reader");
    let total = start.elapsed();
    assert!(
        status.success() && !stderr.contains("panicked at"),
        "viewer failed with {status}\nstdout tail: {}\nstderr tail: {}",
        tail(&stdout),
        tail(&stderr)
    );
    assert!(
        stdout.contains("note (frame"),
        "the script did not finish: {}",
        tail(&stdout)
    );
    let broken = stderr.matches("keeping the last good scene").count();
    assert!(
        broken > 0,
        "no broken rewrite was reported: {}",
        tail(&stderr)
    );

    for (before, after) in &pairs {
        let (b, a) = (dir.path().join(before), dir.path().join(after));
        let d = differing_fraction(&top(&b), &top(&a));
        if d >= 0.005 {
            keep_for_inspection(&[&b, &a]);
        }
        assert!(
            d < 0.005,
            "{after} differs from {before} in {:.2}% of pixels",
            d * 100.0
        );
    }

    // Baseline: after the first fifth of the rewrites (the first minute of
    // the full run); end: after the last.
    let first = rss.len() / 5;
    let (baseline, last) = (rss[first], rss[rss.len() - 1]);
    eprintln!(
        "soak: {rewrites} rewrites ({broken} broken reported) in {:.0}s; RSS {baseline} KiB \
         after rewrite {first}, {last} KiB after the last; {} screenshot pairs equal",
        total.as_secs_f64(),
        pairs.len()
    );
    assert!(
        last as f64 <= baseline as f64 * 1.10,
        "RSS grew from {baseline} KiB after rewrite {first} to {last} KiB after rewrite {}",
        rss.len()
    );
}

fn tail(s: &str) -> String {
    let lines: Vec<&str> = s.lines().collect();
    lines[lines.len().saturating_sub(15)..].join("\n")
}

/// Copies failing screenshots where a person can look at them.
fn keep_for_inspection(files: &[&Path]) {
    let keep = std::env::temp_dir().join("cena-soak-failure");
    let _ = std::fs::create_dir_all(&keep);
    for f in files {
        if let Some(name) = f.file_name() {
            let _ = std::fs::copy(f, keep.join(name));
        }
    }
    eprintln!("soak: the differing screenshots are in {}", keep.display());
}
