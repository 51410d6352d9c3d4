//! Sphere impostors lit from afar (`shaders/impostor_far.wgsl`): when a
//! frame's lights allow it, and the WGSL of its entry points.
//!
//! Every varying costs a software rasteriser per triangle (set-up) and per
//! block of pixels (interpolation), whether the fragment shader reads it or
//! not: on the 4,096-sphere grid, dropping the unused ones (a second
//! light's, the texture axes of an untextured group) took the frame from
//! about 50 to 66 fps. So each (textured, light count) pair gets its own
//! varyings and entry points, generated here into one module.

use std::fmt::Write;

use glam::Vec3;

/// How far from a point light, in radii of the sphere, an impostor is lit
/// from afar: the light's direction then turns by at most asin(1/64) =
/// 0.9° over the sphere (n·l off by under 1/64, 4/255 of the lit colour),
/// and its distance by 1/64 either way (attenuation within about 3%).
pub(crate) const FAR_RATIO: f32 = 64.0;

/// The most lights the far-lit impostor shader takes (`FAR_LIGHTS` in
/// shaders/impostor_far.wgsl).
pub(crate) const FAR_LIGHTS: usize = 2;

/// What the far-lit path needs of a frame's lights: the world positions of
/// its point lights (directional lights are far from everything). `None`
/// where the frame has more than [`FAR_LIGHTS`] lights or a spot light with
/// a cone, whose edge can cross a sphere: those impostors are lit per pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FarLights {
    points: [Vec3; FAR_LIGHTS],
    count: usize,
}

impl FarLights {
    /// For the enabled `lights` of a frame (`lighting` false: none count).
    pub fn of(lights: &[cena_scene::Light], lighting: bool) -> Option<Self> {
        use cena_scene::LightKind;
        let mut far = Self {
            points: [Vec3::ZERO; FAR_LIGHTS],
            count: 0,
        };
        if !lighting {
            return Some(far);
        }
        let mut enabled = 0;
        for l in lights.iter().filter(|l| l.enabled) {
            enabled += 1;
            if enabled > FAR_LIGHTS {
                return None;
            }
            let at = match l.kind {
                LightKind::Directional { .. } => continue,
                LightKind::Point { position } => position,
                LightKind::Spot {
                    position,
                    cutoff_deg,
                    ..
                } if cutoff_deg >= 180.0 => position,
                LightKind::Spot { .. } => return None,
            };
            far.points[far.count] = at;
            far.count += 1;
        }
        Some(far)
    }

    /// Whether a sphere at world `centre` with world `radius` is far from
    /// every point light.
    pub fn far_from(&self, centre: Vec3, radius: f32) -> bool {
        let min2 = (FAR_RATIO * radius) * (FAR_RATIO * radius);
        self.points[..self.count]
            .iter()
            .all(|p| p.distance_squared(centre) >= min2)
    }
}

/// The name of the variant for `textured` models under `lights` lights
/// (its entry points: `impostor::entry_points`).
pub(crate) fn variant_name(textured: bool, lights: u32) -> String {
    format!(
        "far_{}{lights}",
        if textured { "textured" } else { "plain" }
    )
}

/// The varyings and entry points of every variant; `pulled` adds the
/// vertex stages that read instances from storage (impostor_pull.wgsl
/// must come first).
pub(crate) fn wgsl(pulled: bool) -> String {
    let mut out = String::new();
    for textured in [false, true] {
        for lights in 0..=FAR_LIGHTS as u32 {
            variant(&mut out, textured, lights, pulled);
        }
    }
    out
}

fn variant(out: &mut String, textured: bool, lights: u32, pulled: bool) {
    let name = variant_name(textured, lights);
    let ty = format!("Out_{name}");
    varyings(out, &ty, textured, lights);
    vertex_stages(out, &name, &ty, textured, lights, pulled);
    fragment_stage(out, &name, &ty, textured, lights);
}

/// The variant's vertex-to-fragment struct: only what its fragment reads.
fn varyings(out: &mut String, ty: &str, textured: bool, lights: u32) {
    let _ = write!(
        out,
        "struct {ty} {{\n    @builtin(position) clip: vec4<f32>,\n    \
         @location(0) on_ray: vec3<f32>,\n    \
         @location(1) @interpolate(flat) sphere: vec4<f32>,\n    \
         @location(2) @interpolate(flat) base: vec4<f32>,\n"
    );
    let mut loc = 3;
    if textured {
        for axis in ["x", "y", "z"] {
            let _ = writeln!(
                out,
                "    @location({loc}) @interpolate(flat) axis_{axis}: vec3<f32>,"
            );
            loc += 1;
        }
    }
    for j in 0..lights {
        for part in ["a", "b", "c"] {
            let _ = writeln!(
                out,
                "    @location({loc}) @interpolate(flat) {part}{j}: vec4<f32>,"
            );
            loc += 1;
        }
    }
    out.push_str("};\n\n");
}

/// The shared vertex function and its instanced and pulled entry points.
fn vertex_stages(
    out: &mut String,
    name: &str,
    ty: &str,
    textured: bool,
    lights: u32,
    pulled: bool,
) {
    let _ = write!(
        out,
        "fn {name}_vertex(k: u32, i: InstanceIn) -> {ty} {{\n    \
         let q = impostor_quad(k, i);\n    let m = impostor_material(i);\n    \
         var base = select(far_base(m), m.diffuse, globals.flags.y == 0u);\n"
    );
    for j in 0..lights {
        let _ = writeln!(
            out,
            "    let l{j} = far_light({j}u, q.sphere.xyz, m);\n    base += l{j}.ambient;"
        );
    }
    let _ = write!(
        out,
        "    return {ty}(q.clip, q.on_ray, q.sphere, vec4<f32>(base, m.shininess)"
    );
    if textured {
        out.push_str(", q.axis_x, q.axis_y, q.axis_z");
    }
    for j in 0..lights {
        let _ = write!(out, ", l{j}.l_kd_r, l{j}.h_kd_g, l{j}.ks_kd_b");
    }
    out.push_str(");\n}\n\n");

    let _ = write!(
        out,
        "@vertex\nfn vs_{name}(@builtin(vertex_index) k: u32, i: InstanceIn) -> {ty} {{\n    \
         return {name}_vertex(k, i);\n}}\n\n"
    );
    if pulled {
        let _ = write!(
            out,
            "@vertex\nfn vs_{name}_pulled(@builtin(vertex_index) k: u32) -> {ty} {{\n    \
             return {name}_vertex(k, instance_from_store(impostor_instances[k / 6u]));\n}}\n\n"
        );
    }
}

/// The fragment entry point: the ray cast, one term per light, the texel.
fn fragment_stage(out: &mut String, name: &str, ty: &str, textured: bool, lights: u32) {
    let _ = write!(
        out,
        "@fragment\nfn fs_{name}(f: {ty}) -> ImpostorFragment {{\n    \
         let r = ray_hit(f.on_ray, f.sphere);\n    var c = f.base.xyz;\n"
    );
    for j in 0..lights {
        let _ = writeln!(
            out,
            "    c += far_term(r.normal, f.a{j}, f.b{j}, f.c{j}, f.base.w);"
        );
    }
    if textured {
        out.push_str("    let t = impostor_texel(r.normal, f.axis_x, f.axis_y, f.axis_z);\n");
    } else {
        out.push_str("    let t = vec3<f32>(1.0);\n");
    }
    out.push_str("    return far_fragment(r, c, t);\n}\n\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn far_lighting_needs_every_point_light_64_radii_away_and_no_spot_cone() {
        use cena_scene::{Light, LightKind};
        let light = Light::gl_default;
        let point = light(LightKind::Point {
            position: Vec3::new(0.0, 100.0, 0.0),
        });
        let sun = light(LightKind::Directional { direction: Vec3::Y });
        let far = FarLights::of(&[point, sun], true).expect("two lights");
        assert!(far.far_from(Vec3::ZERO, 1.0));
        assert!(far.far_from(Vec3::new(0.0, 36.0, 0.0), 1.0));
        assert!(!far.far_from(Vec3::new(0.0, 36.1, 0.0), 1.0));
        assert!(!far.far_from(Vec3::ZERO, 2.0));
        assert!(FarLights::of(&[point, sun, sun], true).is_none());
        assert!(
            FarLights::of(&[point, sun, sun], false)
                .is_some_and(|f| f.far_from(Vec3::Y * 99.0, 1.0))
        );
        let spot = |cutoff_deg| {
            light(LightKind::Spot {
                position: Vec3::Y * 1e3,
                direction: -Vec3::Y,
                cutoff_deg,
                exponent: 1.0,
            })
        };
        assert!(FarLights::of(&[spot(45.0)], true).is_none());
        assert!(FarLights::of(&[spot(180.0)], true).is_some_and(|f| f.far_from(Vec3::ZERO, 1.0)));
    }

    #[test]
    fn every_variant_has_its_entry_points() {
        let src = wgsl(true);
        for textured in [false, true] {
            for lights in 0..=FAR_LIGHTS as u32 {
                let (pulled, instanced, fragment) =
                    crate::impostor::entry_points(&variant_name(textured, lights));
                for e in [pulled, instanced, fragment] {
                    assert!(src.contains(&format!("fn {e}(")), "{e}");
                }
            }
        }
        assert!(!wgsl(false).contains("_pulled("));
    }
}
