//! Sphere impostors: small generator spheres drawn as ray-cast triangles look
//! like their meshes (silhouette, lighting, texture the right way round,
//! depth against other geometry), and are kept out of the cases where they
//! would not (non-uniform scale, MSAA, a near eye, wireframe).

mod common;

use cena_compare::{Tolerance, check_match};
use cena_render::{FrameStats, RenderOptions, Shading, Tuning};
use cena_scene::Transform;
use common::{SceneBuilder, gpu, material, out_dir};
use glam::Vec3;

fn grid(distance: f32) -> SceneBuilder {
    common::sphere_grid(distance, 8, 8)
}

fn stats(b: &SceneBuilder, size: u32, options: RenderOptions) -> FrameStats {
    common::frame_stats(b, size, options)
}

fn meshes_only(o: RenderOptions) -> RenderOptions {
    RenderOptions {
        tuning: Tuning {
            impostors: false,
            lod: false,
            ..o.tuning
        },
        ..o
    }
}

/// Spheres 3–5 px across. The impostor is the true sphere, the mesh an
/// 8-sided polyhedron lit at its vertices: silhouette pixels move (by at
/// most `LOD_TOLERANCE_PX`) and per-pixel lighting differs from Gouraud.
/// Measured (Gouraud, lavapipe): 0.85% of pixels beyond 24/255, mean
/// 0.29%; allowed 2% and 0.6%.
const SMALL_SPHERES: Tolerance = Tolerance {
    max_mean_abs: 0.006,
    max_fraction_differing: 0.02,
    channel_slack: 24,
};

#[test]
fn a_far_grid_is_drawn_as_impostors_that_look_like_the_meshes() {
    let Some(gpu) = gpu() else { return };
    let b = grid(110.0);
    for shading in [Shading::Gouraud, Shading::Phong] {
        let on = RenderOptions {
            shading,
            ..RenderOptions::default()
        };
        let s = stats(&b, 256, on);
        assert_eq!(s.instances_impostor, 256, "{s:?}");
        assert_eq!(s.triangles, 256, "one triangle each: {s:?}");
        let with = b.render(&gpu, 256, on);
        let without = b.render(&gpu, 256, meshes_only(on));
        let name = format!("impostor_far_grid_{shading:?}").to_lowercase();
        check_match(&name, &with, &without, &SMALL_SPHERES, &out_dir())
            .unwrap_or_else(|e| panic!("{e}"));
        // One instanced draw per triangle (the path for adapters that cannot
        // read storage buffers in the vertex stage) draws the same picture.
        let instanced = RenderOptions {
            tuning: Tuning {
                instancing: false,
                ..on.tuning
            },
            ..on
        };
        assert_eq!(stats(&b, 256, instanced).instances_impostor, 256);
        let same = Tolerance {
            max_mean_abs: 0.001,
            max_fraction_differing: 0.001,
            channel_slack: 2,
        };
        let one_by_one = b.render(&gpu, 256, instanced);
        check_match(
            &format!("{name}_instanced"),
            &one_by_one,
            &with,
            &same,
            &out_dir(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
    }
}

/// Eight vertical stripes of different colours around the sphere (u), the
/// top half lighter than the bottom (v), so a texture drawn mirrored,
/// upside down or turned shows.
fn stripes(path: &std::path::Path) {
    let palette = [
        [230, 40, 40],
        [240, 150, 30],
        [230, 230, 40],
        [40, 200, 60],
        [40, 200, 220],
        [40, 60, 230],
        [150, 40, 220],
        [230, 40, 160],
    ];
    let img = image::RgbaImage::from_fn(256, 128, |x, y| {
        let [r, g, b] = palette[(x / 32) as usize];
        let k = if y < 64 { 1.0 } else { 0.45 };
        let f = |c: u8| (c as f32 * k) as u8;
        image::Rgba([f(r), f(g), f(b), 255])
    });
    img.save(path).expect("write texture");
}

/// One textured `sphere 1 64 32`, turned about a tilted axis, about 150 px
/// across, unlit: the impostor's texture coordinates against the mesh's.
/// Differences: the silhouette (the mesh is a polygon of 64 sides) and
/// texel filtering along stripe edges, whose mesh UVs are interpolated
/// linearly between slices. Measured: 0.13% of pixels beyond 24/255, mean
/// 0.05%; allowed 0.5% and 0.3% (a mirrored u gives about 20%).
#[test]
fn a_textured_turned_sphere_shows_its_texture_as_the_mesh_does() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 0.8, 3.2), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 64, 32));
    let (tex, path) = b.texture("stripes.png");
    stripes(&path);
    b.model(
        mesh,
        vec![Transform::Rotate {
            angle_deg: 35.0,
            axis: Vec3::new(0.3, 1.0, 0.2),
        }],
        material(Vec3::ONE, Vec3::ZERO),
        Some(tex),
    );
    let on = RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    };
    let s = stats(&b, 256, on);
    assert_eq!(s.instances_impostor, 1, "{s:?}");
    let with = b.render(&gpu, 256, on);
    let without = b.render(&gpu, 256, meshes_only(on));
    let tol = Tolerance {
        max_mean_abs: 0.003,
        max_fraction_differing: 0.005,
        channel_slack: 24,
    };
    check_match("impostor_textured", &with, &without, &tol, &out_dir())
        .unwrap_or_else(|e| panic!("{e}"));
}

/// A sphere half sunk into a box, unlit, in colours far apart: where the
/// sphere meets the box's top face is decided by the impostor's per-pixel
/// depth, and must be where the mesh's is. Measured: 0.006% of pixels
/// beyond 24/255; allowed 0.1%.
#[test]
fn an_impostor_meets_other_geometry_where_the_mesh_does() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 4.0, 8.0), Vec3::ZERO, Vec3::Y, 50.0);
    let sphere = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 64, 32));
    let block = b.mesh("b.3d", &cena_mesh::primitives::box_xyz(4.0, 4.0, 4.0, 1));
    b.model(
        block,
        vec![Transform::Translate(Vec3::new(0.0, -2.0, 0.0))],
        material(Vec3::new(0.2, 0.3, 0.9), Vec3::ZERO),
        None,
    );
    b.model(
        sphere,
        vec![Transform::Translate(Vec3::new(0.3, 0.1, 0.2))],
        material(Vec3::new(0.9, 0.5, 0.1), Vec3::ZERO),
        None,
    );
    let on = RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    };
    assert_eq!(stats(&b, 256, on).instances_impostor, 1);
    let with = b.render(&gpu, 256, on);
    let without = b.render(&gpu, 256, meshes_only(on));
    let tol = Tolerance {
        max_mean_abs: 0.001,
        max_fraction_differing: 0.001,
        channel_slack: 24,
    };
    check_match("impostor_depth", &with, &without, &tol, &out_dir())
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn impostors_stay_out_of_msaa_wireframe_stretched_and_near_spheres() {
    if gpu().is_none() {
        return;
    }
    let b = grid(110.0);
    let o = RenderOptions::default();
    assert_eq!(
        stats(&b, 256, RenderOptions { msaa: 4, ..o }).instances_impostor,
        0
    );
    let wire = RenderOptions {
        wireframe: true,
        ..o
    };
    assert_eq!(stats(&b, 256, wire).instances_impostor, 0);
    assert_eq!(
        stats(
            &b,
            256,
            RenderOptions {
                tuning: Tuning {
                    lod: false,
                    ..o.tuning
                },
                ..o
            }
        )
        .instances_impostor,
        0
    );

    let mut stretched = SceneBuilder::new(Vec3::new(0.0, 0.0, 60.0), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = stretched.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 8, 8));
    let m = material(Vec3::ONE, Vec3::ZERO);
    stretched.model(
        mesh,
        vec![Transform::Scale(Vec3::new(1.0, 2.0, 1.0))],
        m,
        None,
    );
    stretched.model(mesh, vec![Transform::Translate(Vec3::X * 4.0)], m, None);
    let s = stats(&stretched, 256, o);
    assert_eq!((s.instances_impostor, s.instances_drawn), (1, 2), "{s:?}");

    // The eye 1.5 radii from the centre: a triangle cannot stand in for it.
    let mut near = SceneBuilder::new(Vec3::new(0.0, 0.0, 1.5), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = near.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 8, 8));
    near.model(mesh, vec![], m, None);
    assert_eq!(stats(&near, 4, o).instances_impostor, 0);
}
