//! Draws the texture-space layout of every primitive's triangles into PNGs
//! under `docs/images/uv/`, so the pictures in `docs/uv-mapping.md` are
//! regenerated from the code itself:
//!
//! ```text
//! cargo run -p cena-mesh --example uv_pictures [OUT_DIR]
//! ```
//!
//! White lines are triangle edges in UV space; u runs right, v runs up (the
//! image's bottom row is v = 0). Front faces of the second layer of
//! two-sided or multi-part shapes are drawn in other colours so overlaps show.

use std::path::PathBuf;

use cena_mesh::shape::UvLayout;
use cena_mesh::{DEFAULT_VERTEX_LIMIT, Mesh, Primitives, Shape};
use image::{Rgb, RgbImage};

/// Which colour group (face, cap, layer, row) a triangle belongs to, from
/// its strip's index and its centre in model space.
type StripGroup = Box<dyn Fn(usize, [f32; 3]) -> usize>;

const SIZE: u32 = 384;
const MARGIN: u32 = 16;

fn plot(img: &mut RgbImage, x: f32, y: f32, c: Rgb<u8>) {
    let (w, h) = (img.width() as f32, img.height() as f32);
    if x >= 0.0 && y >= 0.0 && x < w && y < h {
        img.put_pixel(x as u32, y as u32, c);
    }
}

fn to_px(uv: [f32; 2]) -> (f32, f32) {
    let s = (SIZE - 2 * MARGIN) as f32;
    (MARGIN as f32 + uv[0] * s, MARGIN as f32 + (1.0 - uv[1]) * s)
}

fn line(img: &mut RgbImage, a: [f32; 2], b: [f32; 2], c: Rgb<u8>) {
    let (p, q) = (to_px(a), to_px(b));
    let steps = ((q.0 - p.0).abs().max((q.1 - p.1).abs()).ceil() as usize).max(1);
    for i in 0..=steps {
        let t = i as f32 / steps as f32;
        plot(img, p.0 + (q.0 - p.0) * t, p.1 + (q.1 - p.1) * t, c);
    }
}

/// Colour of a strip: the strip's group (face, cap, layer) cycles colours.
fn draw(mesh: &Mesh, group_of: &dyn Fn(usize, [f32; 3]) -> usize) -> RgbImage {
    const COLOURS: [Rgb<u8>; 6] = [
        Rgb([255, 255, 255]),
        Rgb([255, 120, 90]),
        Rgb([110, 200, 255]),
        Rgb([140, 255, 140]),
        Rgb([255, 220, 90]),
        Rgb([220, 140, 255]),
    ];
    let mut img = RgbImage::from_pixel(SIZE, SIZE, Rgb([24, 24, 32]));
    // The unit square of texture space.
    let frame = Rgb([90, 90, 110]);
    for (a, b) in [
        ([0.0, 0.0], [1.0, 0.0]),
        ([1.0, 0.0], [1.0, 1.0]),
        ([1.0, 1.0], [0.0, 1.0]),
        ([0.0, 1.0], [0.0, 0.0]),
    ] {
        line(&mut img, a, b, frame);
    }
    let Primitives::Strips(strips) = &mesh.primitives else {
        return img;
    };
    for (s, strip) in strips.iter().enumerate() {
        let one = Mesh {
            vertices: mesh.vertices.clone(),
            primitives: Primitives::Strips(vec![strip.clone()]),
        };
        for t in one.triangles() {
            let mut centre = [0.0; 3];
            for &i in &t {
                for (c, p) in centre.iter_mut().zip(mesh.vertices[i as usize].position) {
                    *c += p / 3.0;
                }
            }
            let c = COLOURS[group_of(s, centre) % COLOURS.len()];
            let uv = t.map(|i| mesh.vertices[i as usize].uv);
            for k in 0..3 {
                line(&mut img, uv[k], uv[(k + 1) % 3], c);
            }
        }
    }
    img
}

/// The course texture `name`, scaled into the drawing's unit square, when
/// the course folder is present.
fn course_texture(name: &str) -> Option<RgbImage> {
    let tex = image::open(
        cena_testkit::shared_dir()
            .join("course/test_files_phase_4")
            .join(name),
    )
    .ok()?
    .to_rgb8();
    let inner = SIZE - 2 * MARGIN;
    let scaled = image::imageops::resize(&tex, inner, inner, image::imageops::FilterType::Triangle);
    let mut img = RgbImage::from_pixel(SIZE, SIZE, Rgb([24, 24, 32]));
    image::imageops::overlay(&mut img, &scaled, i64::from(MARGIN), i64::from(MARGIN));
    Some(img)
}

/// Draws `mesh`'s UV edges over `background`.
fn overlay(mut background: RgbImage, mesh: &Mesh) -> RgbImage {
    for t in mesh.triangles() {
        let uv = t.map(|i| mesh.vertices[i as usize].uv);
        for k in 0..3 {
            line(&mut background, uv[k], uv[(k + 1) % 3], Rgb([0, 0, 0]));
        }
    }
    background
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/images/uv"));
    std::fs::create_dir_all(&out)?;
    let d = 4u32;
    // The course's layout (the default) under the plain names; the 2021
    // layout of the primitives where it differs under `<name>_2021`.
    let pictures: Vec<(&str, Shape, StripGroup)> = vec![
        // Each row of quads in its colour, from +Z (white) to −Z (blue).
        (
            "plane",
            Shape::Plane {
                length: 2.0,
                divisions: 3,
            },
            Box::new(|_, c| ((1.0 - c[2]) * 1.5) as usize),
        ),
        (
            "box",
            Shape::Box {
                x: 2.0,
                y: 2.0,
                z: 2.0,
                divisions: d,
            },
            Box::new(move |s, _| s / d as usize),
        ),
        (
            "sphere",
            Shape::Sphere {
                radius: 1.0,
                slices: 16,
                stacks: 8,
            },
            Box::new(|_, _| 0),
        ),
        // Strip 0 is the base, the rest the side.
        (
            "cone",
            Shape::Cone {
                radius: 1.0,
                height: 2.0,
                slices: 16,
                stacks: 4,
            },
            Box::new(|s, _| usize::from(s > 0)),
        ),
        // Strip 0 bottom cap, last strip top cap, the rest the side.
        (
            "cylinder",
            Shape::Cylinder {
                radius: 1.0,
                height: 2.0,
                slices: 16,
                stacks: 3,
            },
            Box::new(|s, _| match s {
                0 => 1,
                17 => 2,
                _ => 0,
            }),
        ),
        (
            "torus",
            Shape::Torus {
                major: 1.0,
                minor: 0.3,
                slices: 16,
                stacks: 8,
            },
            Box::new(|_, _| 0),
        ),
        (
            "ring",
            Shape::Ring {
                inner: 1.0,
                outer: 2.0,
                slices: 16,
            },
            Box::new(|s, _| s),
        ),
    ];
    for (name, shape, group) in pictures {
        for layout in [UvLayout::Course, UvLayout::Project2021] {
            let mesh = shape.build_with(layout, Some(DEFAULT_VERTEX_LIMIT))?;
            let file = match layout {
                UvLayout::Course => format!("{name}.png"),
                UvLayout::Project2021 => format!("{name}_2021.png"),
            };
            // Only where the 2021 layout differs does it get a picture.
            if layout == UvLayout::Project2021 && mesh == shape.build()? {
                continue;
            }
            let path = out.join(file);
            draw(&mesh, &group).save(&path)?;
            println!("wrote {}", path.display());
        }
    }
    for (name, shape, texture) in [
        (
            "cone_on_texture",
            Shape::Cone {
                radius: 1.0,
                height: 2.0,
                slices: 16,
                stacks: 4,
            },
            "cone.jpg",
        ),
        (
            "sphere_on_texture",
            Shape::Sphere {
                radius: 1.0,
                slices: 16,
                stacks: 8,
            },
            "earth.jpg",
        ),
    ] {
        let Some(bg) = course_texture(texture) else {
            eprintln!("skipping {name}: the course textures were not found (set CENA_SHARED)");
            continue;
        };
        let path = out.join(format!("{name}.png"));
        overlay(bg.clone(), &shape.build()?).save(&path)?;
        println!("wrote {}", path.display());
        let old = shape.build_with(UvLayout::Project2021, Some(DEFAULT_VERTEX_LIMIT))?;
        if old != shape.build()? {
            let path = out.join(format!(
                "{}_2021_on_texture.png",
                name.trim_end_matches("_on_texture")
            ));
            overlay(bg, &old).save(&path)?;
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}
