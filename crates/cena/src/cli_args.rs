//! Command-line arguments that several subcommands share: the look of a
//! picture (`render`, `view`, `bench`, `engine --render`, `conformance`)
//! and the parsers of their values. One definition, so a flag means the
//! same thing in every command that takes it.

use cena_render::{Gpu, RenderOptions, Shading, Tuning};
use cena_scene::{Look, Scene};
use glam::Vec3;

use crate::UsageError;

/// The look of a render: shared by `render`, `bench` and `engine --render`.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct LookArgs {
    /// White edges of front-facing triangles, unlit (the phase 1–3 look).
    #[arg(long)]
    pub wireframe: bool,
    /// X red, Y green, Z blue lines through the origin.
    #[arg(long)]
    pub axes: bool,
    /// Draw the Catmull-Rom paths of animated translations.
    #[arg(long)]
    pub curves: bool,
    /// Draw a short line along each vertex normal.
    #[arg(long)]
    pub normals: bool,
    /// Draw each model's bounding box.
    #[arg(long)]
    pub bounds: bool,
    /// The fixed-function state to draw with: 2021 (the 2021 engine's: global
    /// ambient 0.2, normals not renormalised, nearest-mipmap-linear), course
    /// (the course references': global ambient 1, rescaled normals, linear)
    /// or modern (per-pixel, trilinear, renormalised). Default: the
    /// dialect's (<scene> 2021, <world> course).
    #[arg(long, value_parser = parse_look)]
    pub look: Option<Look>,
    /// Per-vertex (gouraud, as the course references) or per-pixel (phong)
    /// lighting, instead of the look's.
    #[arg(long, value_enum, ignore_case = true)]
    pub shading: Option<ShadingArg>,
    /// Multisampling: 1 or 4 (default 1 on software adapters, else 4).
    #[arg(long, value_parser = clap::builder::PossibleValuesParser::new(["1", "4"]))]
    pub msaa: Option<String>,
    /// Do not draw the scene's skybox.
    #[arg(long)]
    pub no_skybox: bool,
    /// Show each model's colour unlit.
    #[arg(long)]
    pub no_lighting: bool,
    /// Draw back faces too.
    #[arg(long)]
    pub no_backface_culling: bool,
    /// Draw every instance, even those outside the view.
    #[arg(long)]
    pub no_frustum_culling: bool,
    /// Sample textures at full size only (closest to the course screenshots).
    #[arg(long)]
    pub no_mipmaps: bool,
    /// Background colour as R,G,B in 0–1.
    #[arg(long, value_parser = parse_colour)]
    pub background: Option<Vec3>,
    /// Camera position X,Y,Z instead of the scene's.
    #[arg(long, value_parser = parse_vec3)]
    pub camera_position: Option<Vec3>,
    /// Camera look-at point X,Y,Z instead of the scene's.
    #[arg(long, value_parser = parse_vec3)]
    pub camera_look_at: Option<Vec3>,
    /// Vertical field of view in degrees instead of the scene's (between 0 and 180).
    #[arg(long, value_parser = parse_fov, allow_negative_numbers = true)]
    pub fov: Option<f32>,
}

/// `--shading`: the lighting model, when not the look's.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ShadingArg {
    #[default]
    Gouraud,
    Phong,
}

fn parse_look(s: &str) -> Result<Look, String> {
    s.parse::<Look>().map_err(|e| e.to_string())
}

fn parse_vec3(s: &str) -> Result<Vec3, String> {
    let parts: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("expected X,Y,Z numbers, found {s:?}"))?;
    match parts[..] {
        [x, y, z] if parts.iter().all(|v| v.is_finite()) => Ok(Vec3::new(x, y, z)),
        _ => Err(format!("expected three numbers X,Y,Z, found {s:?}")),
    }
}

/// A field of view the projection can use: the scene file's own rule.
fn parse_fov(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(f) if f > 0.0 && f < 180.0 => Ok(f),
        Ok(_) => Err(format!(
            "expected a vertical field of view between 0 and 180 degrees, found {s}"
        )),
        Err(_) => Err(format!("expected a number of degrees, found {s:?}")),
    }
}

/// A background colour, R,G,B each in 0–1 (as in the 2021 dialect; not
/// 0–255, which would be clamped to white without a word).
fn parse_colour(s: &str) -> Result<Vec3, String> {
    let expected =
        format!("expected a colour as R,G,B, each from 0 to 1 (such as 0.1,0.1,0.2), found {s:?}");
    let c = parse_vec3(s).map_err(|_| expected.clone())?;
    if c.min_element() < 0.0 || c.max_element() > 1.0 {
        return Err(expected);
    }
    Ok(c)
}

impl LookArgs {
    /// The look in force for `scene`: `--look`, else its dialect's.
    pub fn look_for(&self, scene: &Scene) -> Look {
        self.look
            .unwrap_or_else(|| Look::for_dialect(scene.dialect))
    }

    /// The renderer options these flags ask for on `gpu`, for `scene`
    /// (whose dialect picks the look unless `--look` names one).
    pub fn options(&self, gpu: &Gpu, scene: &Scene) -> RenderOptions {
        let msaa = self
            .msaa
            .as_deref()
            .and_then(|m| m.parse().ok())
            .unwrap_or_else(|| gpu.default_msaa());
        let bg = self.background.unwrap_or(Vec3::ZERO);
        let mut o = RenderOptions {
            wireframe: self.wireframe,
            axes: self.axes,
            curves: self.curves,
            normals: self.normals,
            bounds: self.bounds,
            lighting: !self.no_lighting,
            msaa,
            skybox: !self.no_skybox,
            background: [bg.x, bg.y, bg.z, 1.0],
            backface: !self.no_backface_culling,
            mipmaps: !self.no_mipmaps,
            tuning: Tuning {
                culling: !self.no_frustum_culling,
                ..Tuning::default()
            },
            ..RenderOptions::default()
        }
        .with_look(self.look_for(scene).rules(scene.dialect));
        if let Some(shading) = self.shading {
            o.shading = match shading {
                ShadingArg::Gouraud => Shading::Gouraud,
                ShadingArg::Phong => Shading::Phong,
            };
        }
        o
    }

    /// The scene's camera with the overrides applied; a usage error when
    /// they leave it looking nowhere (position on its look-at point), which
    /// the scene file's own camera is refused for too.
    pub fn camera(&self, scene: &Scene) -> anyhow::Result<cena_scene::Camera> {
        let mut c = scene.camera;
        if let Some(p) = self.camera_position {
            c.position = p;
        }
        if let Some(p) = self.camera_look_at {
            c.look_at = p;
        }
        if let Some(f) = self.fov {
            c.fov_deg = f;
        }
        if (self.camera_position.is_some() || self.camera_look_at.is_some())
            && c.position == c.look_at
        {
            return Err(UsageError(format!(
                "--camera-position and --camera-look-at leave the camera at the point it looks at \
                 ({}, {}, {}); expected two different points",
                c.position.x, c.position.y, c.position.z
            ))
            .into());
        }
        Ok(c)
    }
}
