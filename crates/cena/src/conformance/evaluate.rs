//! Rendering one prepared test and judging it against its screenshot.

use std::path::{Path, PathBuf};

use anyhow::{Context, anyhow};
use cena_compare::diff::{line_diff, surface_diff};
use cena_compare::{
    Axes, ClientArea, LineScore, RgbaImage, SurfaceScore, detect_axes, find_client_area,
};
use cena_render::Gpu;

use cena_render::{Frame, LoadSettings, Offscreen, SceneRenderer};

use super::discover::{Look, TestCase};
use super::prepare::prepare;
use super::timefit;
use crate::cli_args::{LookArgs, ShadingArg};
use crate::headless::RenderRequest;

/// A line pixel matches when the other image has one within this distance.
pub const LINE_TOLERANCE_PX: f32 = 2.0;
/// Colour errors are multiplied by this in lit diffs so small ones show.
const SURFACE_DIFF_GAIN: f32 = 4.0;

/// The bars a test must meet, the same for every test of a kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bars {
    /// Wireframe tests: the least line F-score.
    pub min_f_score: f64,
    /// Lit tests: the least IoU of the non-black masks.
    pub min_iou: f64,
    /// Lit tests: the largest mean RGB error (0–1) where both cover.
    pub max_rgb_error: f64,
}

impl Default for Bars {
    /// The bars of the renderer issue.
    fn default() -> Self {
        Self {
            min_f_score: 0.85,
            min_iou: 0.90,
            max_rgb_error: 0.08,
        }
    }
}

/// The figures of one test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Score {
    Lines(LineScore),
    Surface(SurfaceScore),
}

impl Score {
    /// One number to maximise when fitting the time: the F-score, or the
    /// IoU less the colour error.
    pub fn quality(&self) -> f64 {
        match self {
            Score::Lines(s) => s.f_score,
            Score::Surface(s) => s.iou - s.mean_rgb_error,
        }
    }

    /// The figures as a short phrase.
    pub fn describe(&self) -> String {
        match self {
            Score::Lines(s) => format!(
                "F {:.3} (P {:.3} R {:.3})",
                s.f_score, s.precision, s.recall
            ),
            Score::Surface(s) => format!("IoU {:.3}  err {:.3}", s.iou, s.mean_rgb_error),
        }
    }

    pub fn passes(&self, bars: &Bars) -> bool {
        match self {
            Score::Lines(s) => s.f_score >= bars.min_f_score,
            Score::Surface(s) => s.iou >= bars.min_iou && s.mean_rgb_error <= bars.max_rgb_error,
        }
    }
}

/// The three pictures of one test, all the size of the visible client area.
#[derive(Debug, Clone)]
pub struct Pictures {
    pub reference: RgbaImage,
    pub ours: RgbaImage,
    pub diff: RgbaImage,
}

/// Files written for one test, for the report and for failure messages.
#[derive(Debug, Clone, Default)]
pub struct Written {
    /// Our full render.
    pub actual: Option<PathBuf>,
    /// The reference's client area, as compared.
    pub reference: Option<PathBuf>,
    pub diff: Option<PathBuf>,
}

/// Everything known about one test after it ran.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub case: TestCase,
    /// The figures, or why there are none.
    pub score: Result<Score, String>,
    /// The scene time rendered (fitted for animated scenes unless fixed).
    pub time: f64,
    /// Where the client area is in the reference, as read from it.
    pub area: Option<ClientArea>,
    /// Whether the reference shows the axes (and so whether we draw them).
    pub axes: Option<Axes>,
    /// The size rendered: the reference's client area.
    pub render_size: (u32, u32),
    pub pictures: Option<Pictures>,
    pub written: Written,
    pub notes: Vec<String>,
}

impl Outcome {
    pub fn passes(&self, bars: &Bars) -> bool {
        self.score.as_ref().is_ok_and(|s| s.passes(bars))
    }
}

/// Prepares, renders and scores one test. Problems particular to the test
/// (a bad command, a missing reference) become a failed outcome; the run
/// goes on with the next test. `time` fixes the scene time; `None` fits
/// animated scenes' time to their screenshot (see [`super::timefit`]).
pub fn run_test(
    gpu: &Gpu,
    case: &TestCase,
    out_dir: &Path,
    size: (u32, u32),
    time: Option<f64>,
) -> Outcome {
    let mut outcome = Outcome {
        case: case.clone(),
        score: Err(String::new()),
        time: time.unwrap_or(0.0),
        area: None,
        axes: None,
        render_size: size,
        pictures: None,
        written: Written::default(),
        notes: Vec::new(),
    };
    let result = evaluate(gpu, case, out_dir, size, time, &mut outcome);
    outcome.score = result.map_err(|e| format!("{e:#}"));
    outcome
}

/// One scene loaded on the GPU, ready to be drawn at any time.
struct Shots<'g> {
    gpu: &'g Gpu,
    scene: cena_scene::Scene,
    renderer: SceneRenderer,
    target: Offscreen,
    camera: cena_scene::Camera,
    options: cena_render::RenderOptions,
}

impl<'g> Shots<'g> {
    fn new(
        gpu: &'g Gpu,
        scene: cena_scene::Scene,
        look: Look,
        size: (u32, u32),
        axes: bool,
    ) -> anyhow::Result<Self> {
        let req = request(look, size, axes);
        let settings = LoadSettings { keep_going: false };
        let renderer = SceneRenderer::new(gpu, &scene, cena_render::OFFSCREEN_FORMAT, &settings)?;
        Ok(Self {
            gpu,
            camera: req.look.camera(&scene)?,
            options: req.look.options(gpu, &scene),
            target: Offscreen::new(gpu, size.0, size.1)?,
            renderer,
            scene,
        })
    }

    fn at(&mut self, time: f64) -> anyhow::Result<RgbaImage> {
        let aspect = self.target.width as f32 / self.target.height as f32;
        let frame = Frame::from_scene_camera(&self.camera, aspect, time as f32, self.options);
        self.target
            .render(self.gpu, &mut self.renderer, &self.scene, &frame)?;
        Ok(self.target.read(self.gpu)?)
    }
}

/// Renders a scene the way the conformance run does (the course look of
/// `look`, at `size`, with or without the axes, at `time`), for tests
/// that need a reference drawn by the same rules, such as the synthetic
/// kits of `tests/kits/`.
pub fn render_look(
    gpu: &Gpu,
    xml: &Path,
    look: Look,
    size: (u32, u32),
    axes: bool,
    time: f64,
) -> anyhow::Result<RgbaImage> {
    let scene = cena_scene::load(xml).map_err(anyhow::Error::new)?;
    Shots::new(gpu, scene, look, size, axes)?.at(time)
}

/// Scores our render against the reference crop by the look's metric.
fn score(look: Look, ours: &RgbaImage, reference: &RgbaImage) -> anyhow::Result<Score> {
    Ok(match look {
        Look::Wireframe => Score::Lines(cena_compare::line_score_images(
            ours,
            reference,
            LINE_TOLERANCE_PX,
        )?),
        Look::Lit => Score::Surface(cena_compare::surface_score(ours, reference)?),
    })
}

/// The reference's client area and whether it shows the axes. The size
/// hint is the scene's `<window>` when it has one, else `--size`; the
/// picture has the last word.
fn read_reference(
    ref_path: &Path,
    hint: (u32, u32),
    outcome: &mut Outcome,
) -> anyhow::Result<(ClientArea, RgbaImage)> {
    let shot = cena_compare::load_rgba(ref_path)?;
    let area = find_client_area(&shot, hint.0, hint.1)
        .with_context(|| format!("reference {}", ref_path.display()))?;
    let full = (area.client_width, area.client_height);
    if full != hint {
        outcome.notes.push(format!(
            "the screenshot's client area is {}x{} ({}), not the {}x{} expected; rendered at {}x{}",
            full.0,
            full.1,
            area.frame.describe(),
            hint.0,
            hint.1,
            full.0,
            full.1
        ));
    }
    if !area.is_whole() {
        outcome.notes.push(format!(
            "the screenshot shows only {}x{} of the {}x{} client area; compared there",
            area.width, area.height, full.0, full.1
        ));
    }
    let reference = area.crop_screenshot(&shot);
    let axes = detect_axes(&reference);
    if !axes.shown {
        outcome
            .notes
            .push("the reference shows no axes; rendered without them".into());
    }
    outcome.area = Some(area);
    outcome.axes = Some(axes);
    outcome.render_size = full;
    Ok((area, reference))
}

/// The client size a scene asks for: its `<window>`, when it has one.
fn declared_window(xml: &Path, scene: &cena_scene::Scene) -> Option<(u32, u32)> {
    let text = std::fs::read(xml).ok()?;
    let text = String::from_utf8_lossy(&text).to_ascii_lowercase();
    text.contains("<window")
        .then_some((scene.window.width, scene.window.height))
        .filter(|&(w, h)| w > 0 && h > 0 && w <= 8192 && h <= 8192)
}

fn evaluate(
    gpu: &Gpu,
    case: &TestCase,
    out_dir: &Path,
    size: (u32, u32),
    fixed_time: Option<f64>,
    outcome: &mut Outcome,
) -> anyhow::Result<Score> {
    let prepared = prepare(case, out_dir)?;
    outcome.notes.extend(prepared.notes);
    let scene = cena_scene::load(&prepared.xml).map_err(anyhow::Error::new)?;
    let period = timefit::animation_period(&scene);
    let look = case.look();
    let hint = declared_window(&case.xml, &scene).unwrap_or(size);
    outcome.render_size = hint;
    let dir = out_dir.join(&case.name);
    let actual = dir.join("actual.png");

    let Some(ref_path) = case.reference.as_ref() else {
        let mut shots = Shots::new(gpu, scene, look, hint, true)?;
        cena_compare::save_png(&shots.at(outcome.time)?, &actual)?;
        outcome.written.actual = Some(actual);
        return Err(anyhow!(
            "{}: no reference screenshot beside it (looked for {}.png, .jpg and the name \
             without test_)",
            case.xml.display(),
            case.name
        ));
    };
    let (area, reference) = read_reference(ref_path, hint, outcome)?;
    let axes = outcome.axes.is_some_and(|a| a.shown);
    let mut shots = Shots::new(gpu, scene, look, outcome.render_size, axes)?;
    if let (None, Some(period)) = (fixed_time, period) {
        let at_zero = score(look, &area.crop_render(&shots.at(0.0)?), &reference)?;
        let (t, _) = timefit::fit_time(period, |t| -> anyhow::Result<f64> {
            let s = score(look, &area.crop_render(&shots.at(t)?), &reference)?;
            Ok(s.quality())
        })?;
        outcome.time = (t * 1000.0).round() / 1000.0;
        outcome.notes.push(format!(
            "animated (repeats every {period} s): the screenshot fits time {:.3} s best \
             (searched the whole period); at time 0 it scored {}",
            outcome.time,
            at_zero.describe()
        ));
    }
    let full = shots.at(outcome.time)?;
    cena_compare::save_png(&full, &actual)?;
    outcome.written.actual = Some(actual);
    let ours = area.crop_render(&full);
    let result = score(look, &ours, &reference)?;
    let diff = match look {
        Look::Wireframe => line_diff(&ours, &reference, LINE_TOLERANCE_PX)?,
        Look::Lit => surface_diff(&ours, &reference, SURFACE_DIFF_GAIN)?,
    };
    let ref_out = dir.join("reference.png");
    let diff_out = dir.join("diff.png");
    cena_compare::save_png(&reference, &ref_out)?;
    cena_compare::save_png(&diff, &diff_out)?;
    outcome.written.reference = Some(ref_out);
    outcome.written.diff = Some(diff_out);
    outcome.pictures = Some(Pictures {
        reference,
        ours,
        diff,
    });
    Ok(result)
}

/// The render settings of a look: the references' client size, time 0,
/// the axes when the reference shows them, Catmull-Rom paths always (the
/// course engines drew them; a scene without animated translations has
/// none), no multisampling, and the scene's dialect's look (for a
/// `<world>` test the course look, whose textures are sampled without
/// mipmaps as the references show: they alias at a distance instead of
/// blurring; for a `<scene>` test the 2021 engine's filtering).
fn request(look: Look, (width, height): (u32, u32), axes: bool) -> RenderRequest {
    RenderRequest {
        width,
        height,
        time: 0.0,
        look: LookArgs {
            wireframe: look == Look::Wireframe,
            axes,
            curves: true,
            shading: Some(ShadingArg::Gouraud),
            msaa: Some("1".into()),
            ..LookArgs::default()
        },
        keep_going: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_size_hint_is_the_scenes_window_only_when_it_has_one() {
        let dir = tempfile::tempdir().unwrap();
        let opts = cena_scene::LoadOptions { check_files: false };
        for (text, want) in [
            (
                "<world><window width=\"800\" height=\"600\"/><group/></world>",
                Some((800, 600)),
            ),
            ("<world><group/></world>", None),
        ] {
            let xml = dir.path().join("test_1_1.xml");
            std::fs::write(&xml, text).unwrap();
            let scene = cena_scene::load_with(&xml, &opts).unwrap();
            assert_eq!(declared_window(&xml, &scene), want, "{text}");
        }
    }

    #[test]
    fn the_axes_follow_the_reference_in_the_render_request() {
        assert!(request(Look::Wireframe, (64, 64), true).look.axes);
        let r = request(Look::Lit, (80, 60), false);
        assert!(!r.look.axes && !r.look.wireframe);
        assert_eq!((r.width, r.height), (80, 60));
    }
}
