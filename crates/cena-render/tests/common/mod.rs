//! Helpers for the GPU tests: scenes built in code, a device when one
//! exists, and images written under target/ when a check fails.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

use cena_mesh::Mesh;
use cena_render::{Frame, Gpu, LoadSettings, RenderOptions, SceneRenderer};
use cena_scene::{
    Camera, FileRef, Light, LightKind, Material, MeshId, Model, Node, NodeId, Scene, Span,
    TextureId, Transform, Window,
};
use glam::Vec3;

/// A device on lavapipe/llvmpipe (or a real GPU); `None` prints why the
/// test skips (or fails it under `CENA_REQUIRE_GPU`).
#[track_caller]
pub fn gpu() -> Option<Gpu> {
    cena_testkit::gpu_or_skip(Gpu::headless())
}

/// A 16×16 grid of `sphere 1 slices stacks`, 3 units apart on the XZ
/// plane, lit by one directional light, seen from `distance` at 45°: the
/// level-of-detail and impostor tests' small spheres.
pub fn sphere_grid(distance: f32, slices: u32, stacks: u32) -> SceneBuilder {
    let eye = Vec3::new(0.0, distance * 0.7, distance * 0.7);
    let mut b = SceneBuilder::new(eye, Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, slices, stacks));
    for i in 0..256 {
        let at = Vec3::new(
            (i % 16) as f32 * 3.0 - 22.5,
            0.0,
            (i / 16) as f32 * 3.0 - 22.5,
        );
        b.model(
            mesh,
            vec![Transform::Translate(at)],
            material(Vec3::new(0.8, 0.6, 0.3), Vec3::splat(0.2)),
            None,
        );
    }
    b.scene
        .lights
        .push(directional(Vec3::new(0.3, 1.0, 0.5), Vec3::ONE));
    b
}

/// What one frame of `b` at `size`² drew (levels, impostors, triangles).
pub fn frame_stats(b: &SceneBuilder, size: u32, options: RenderOptions) -> cena_render::FrameStats {
    let gpu = gpu().expect("checked by the caller");
    let mut r = b.renderer(&gpu);
    let target = cena_render::Offscreen::new(&gpu, size, size).expect("offscreen target");
    let frame = Frame::from_scene_camera(&b.scene.camera, 1.0, 0.0, options);
    r.render(&gpu, &target.target(), &b.scene, &frame)
        .expect("the renderer's own scene")
}

/// A scene under construction, with its files in a temporary folder.
pub struct SceneBuilder {
    pub scene: Scene,
    pub dir: tempfile::TempDir,
}

pub fn material(diffuse: Vec3, ambient: Vec3) -> Material {
    Material {
        diffuse,
        ambient,
        specular: Vec3::ZERO,
        emissive: Vec3::ZERO,
        shininess: 0.0,
    }
}

pub fn directional(towards: Vec3, diffuse: Vec3) -> Light {
    Light {
        kind: LightKind::Directional { direction: towards },
        ambient: Vec3::ZERO,
        diffuse,
        specular: Vec3::ONE,
        attenuation: [1.0, 0.0, 0.0],
        enabled: true,
    }
}

impl SceneBuilder {
    pub fn new(camera_at: Vec3, look_at: Vec3, up: Vec3, fov_deg: f32) -> Self {
        let dir = tempfile::tempdir().expect("temp dir");
        let source = dir.path().join("scene.xml");
        // Start from the loader's own empty scene so new fields get their defaults.
        let opts = cena_scene::LoadOptions { check_files: false };
        let mut scene = cena_scene::load_str_with("<world></world>", &source, &opts)
            .expect("an empty world loads");
        scene.window = Window {
            width: 256,
            height: 256,
        };
        scene.camera = Camera {
            position: camera_at,
            look_at,
            up,
            fov_deg,
            near: 0.1,
            far: 1000.0,
        };
        Self { scene, dir }
    }

    fn span(&self, line: u32) -> Span {
        Span {
            file: self.scene.source.clone().into(),
            line,
            col: 5,
        }
    }

    /// Writes `mesh` as a .3d file and registers it.
    pub fn mesh(&mut self, name: &str, mesh: &Mesh) -> MeshId {
        let path = self.dir.path().join(name);
        cena_mesh::write_model(&path, mesh).expect("write model");
        self.mesh_path(name, path)
    }

    /// Registers a model path that may not exist.
    pub fn mesh_path(&mut self, name: &str, path: PathBuf) -> MeshId {
        let line = 10 + self.scene.meshes.len() as u32;
        self.scene.meshes.push(FileRef {
            written: name.to_string(),
            path,
            span: self.span(line),
        });
        MeshId(self.scene.meshes.len() as u32 - 1)
    }

    /// Registers an image file (which may not exist).
    pub fn texture(&mut self, name: &str) -> (TextureId, PathBuf) {
        let path = self.dir.path().join(name);
        let line = 30 + self.scene.textures.len() as u32;
        self.scene.textures.push(FileRef {
            written: name.to_string(),
            path: path.clone(),
            span: self.span(line),
        });
        (TextureId(self.scene.textures.len() as u32 - 1), path)
    }

    /// A top-level group with one model.
    pub fn model(
        &mut self,
        mesh: MeshId,
        transforms: Vec<Transform>,
        material: Material,
        texture: Option<TextureId>,
    ) -> NodeId {
        let id = NodeId(self.scene.nodes.len() as u32);
        let span = self.span(50 + id.0);
        self.scene.nodes.push(Node {
            name: None,
            parent: None,
            transforms: transforms.into(),
            models: vec![Model {
                mesh,
                texture,
                material: material.into(),
                material_source: cena_scene::MaterialSource::Xml,
                span: span.clone(),
            }]
            .into(),
            children: Vec::new(),
            span,
        });
        self.scene.roots.push(id);
        id
    }

    pub fn renderer(&self, gpu: &Gpu) -> SceneRenderer {
        SceneRenderer::new(
            gpu,
            &self.scene,
            cena_render::OFFSCREEN_FORMAT,
            &LoadSettings::default(),
        )
        .expect("scene loads")
    }

    /// Renders the scene's camera view at `size`².
    pub fn render(&self, gpu: &Gpu, size: u32, options: RenderOptions) -> image::RgbaImage {
        let mut r = self.renderer(gpu);
        let frame = Frame::from_scene_camera(&self.scene.camera, 1.0, 0.0, options);
        cena_render::render_to_image(gpu, &mut r, &self.scene, (size, size), &frame)
            .expect("render")
    }
}

/// Where failing tests leave their images: target/test-images/.
pub fn out_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/test-images");
    std::fs::create_dir_all(&dir).expect("create target/test-images");
    dir
}

/// Saves `img` as target/test-images/NAME.png and returns the path.
pub fn save(img: &image::RgbaImage, name: &str) -> PathBuf {
    let path = out_dir().join(format!("{name}.png"));
    img.save(&path).expect("save test image");
    path
}

/// Pixels whose RGB sum is above `threshold`.
pub fn lit_pixels(img: &image::RgbaImage, threshold: u32) -> usize {
    img.pixels()
        .filter(|p| p.0[0] as u32 + p.0[1] as u32 + p.0[2] as u32 > threshold)
        .count()
}

/// Per-channel absolute difference, and how many pixels differ by more than `tol`.
pub fn diff(a: &image::RgbaImage, b: &image::RgbaImage, tol: u8) -> (image::RgbaImage, usize) {
    let mut count = 0;
    let d = image::RgbaImage::from_fn(a.width(), a.height(), |x, y| {
        let (p, q) = (a.get_pixel(x, y).0, b.get_pixel(x, y).0);
        let c = [0, 1, 2].map(|k| p[k].abs_diff(q[k]));
        if c.iter().any(|&v| v > tol) {
            count += 1;
        }
        image::Rgba([c[0], c[1], c[2], 255])
    });
    (d, count)
}

/// Fraction of `a`'s line pixels with a line pixel of `b` within 1 px.
pub fn near_fraction(a: &image::RgbaImage, b: &image::RgbaImage) -> f32 {
    let on = |img: &image::RgbaImage, x: i64, y: i64| {
        x >= 0
            && y >= 0
            && x < img.width() as i64
            && y < img.height() as i64
            && img.get_pixel(x as u32, y as u32).0[0] > 128
    };
    let (mut total, mut near) = (0, 0);
    for y in 0..a.height() as i64 {
        for x in 0..a.width() as i64 {
            if !on(a, x, y) {
                continue;
            }
            total += 1;
            if (-1..=1).any(|dy| (-1..=1).any(|dx| on(b, x + dx, y + dy))) {
                near += 1;
            }
        }
    }
    near as f32 / total.max(1) as f32
}
