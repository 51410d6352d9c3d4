//! Elements both dialects share (`<window>`, `<camera>`, `<skybox>`) and
//! the defaults of the statement and of OpenGL.

use glam::Vec3;

use crate::error::SceneError;
use crate::loader::{Cx, XNode, tag};
use crate::model::{Camera, Culling, Light, LightKind, Material, Skybox, Window};

/// The window when the file gives none.
pub const DEFAULT_WINDOW: Window = Window {
    width: 800,
    height: 600,
};

/// The 2021 engine's window, which a `<scene>` file without `<window>` gets.
pub const WINDOW_2021: Window = Window {
    width: 1366,
    height: 768,
};

/// Largest window side we accept; beyond it no GPU can make the surface.
const MAX_WINDOW_SIDE: u32 = 16_384;

impl Material {
    /// The course's default with no `<color>`: diffuse 200, ambient 50,
    /// specular 0, emissive 0 (of 255), shininess 0.
    pub const WORLD_DEFAULT: Material = Material {
        diffuse: Vec3::splat(200.0 / 255.0),
        ambient: Vec3::splat(50.0 / 255.0),
        specular: Vec3::ZERO,
        emissive: Vec3::ZERO,
        shininess: 0.0,
    };

    /// OpenGL's default material, which the 2021 dialect starts from.
    pub const GL_DEFAULT: Material = Material {
        diffuse: Vec3::splat(0.8),
        ambient: Vec3::splat(0.2),
        specular: Vec3::ZERO,
        emissive: Vec3::ZERO,
        shininess: 0.0,
    };
}

impl Light {
    /// OpenGL's defaults for lights other than light 0: diffuse and specular
    /// white (the course lights are expected to light the scene), ambient
    /// black, no attenuation.
    pub fn gl_default(kind: LightKind) -> Light {
        Light {
            kind,
            ambient: Vec3::ZERO,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            attenuation: [1.0, 0.0, 0.0],
            enabled: true,
        }
    }
}

impl Camera {
    /// The course's defaults for what `<camera>` leaves out, and the camera
    /// of a `<world>` with none: on +Z looking at the origin.
    pub const WORLD_DEFAULT: Camera = Camera {
        position: Vec3::new(0.0, 0.0, 10.0),
        look_at: Vec3::ZERO,
        up: Vec3::Y,
        fov_deg: 60.0,
        near: 1.0,
        far: 1000.0,
    };

    /// The 2021 engine's orbit camera where it starts: radius 150, α = 0,
    /// β = 0.5 rad, so at (0, 150 sin 0.5, 150 cos 0.5) looking at the
    /// origin; fov 90, near 1, far 1000.
    pub const ORBIT_2021: Camera = Camera {
        position: Vec3::new(0.0, 71.913_83, 131.637_38),
        look_at: Vec3::ZERO,
        up: Vec3::Y,
        fov_deg: 90.0,
        near: 1.0,
        far: 1000.0,
    };
}

/// `<window width height/>`: both required, positive whole numbers.
pub(crate) fn window(cx: &mut Cx, n: XNode) -> Result<Window, SceneError> {
    cx.known_attrs(n, &["width", "height"]);
    let side = |cx: &mut Cx, name: &str| -> Result<u32, SceneError> {
        let a = cx.required(n, name, "the window size in pixels")?;
        let expected = format!("a whole number of pixels from 1 to {MAX_WINDOW_SIDE}");
        let v =
            crate::loader::parse_number(a.value()).ok_or_else(|| cx.bad_value(&a, &expected))?;
        if v < 1.0 || v > MAX_WINDOW_SIDE as f32 || v.fract() != 0.0 {
            return Err(cx.bad_value(&a, &expected));
        }
        Ok(v as u32)
    };
    Ok(Window {
        width: side(cx, "width")?,
        height: side(cx, "height")?,
    })
}

/// `<camera>` with `<position>`, `<lookAt>`, `<up>`, `<projection>`, each
/// optional with the course's defaults.
pub(crate) fn camera(cx: &mut Cx, n: XNode, base: Camera) -> Result<Camera, SceneError> {
    cx.known_attrs(n, &[]);
    let mut cam = base;
    let xyz = ["x", "y", "z"];
    for c in cx.children(n) {
        match &*tag(c) {
            "position" => {
                cx.known_attrs(c, &xyz);
                cam.position = cx.vec3(c, xyz, Vec3::ZERO)?;
            }
            "lookat" => {
                cx.known_attrs(c, &xyz);
                cam.look_at = cx.vec3(c, xyz, Vec3::ZERO)?;
            }
            "up" => {
                cx.known_attrs(c, &xyz);
                cam.up = cx.vec3(c, xyz, Vec3::ZERO)?;
                if cam.up == Vec3::ZERO {
                    return Err(invalid(
                        cx,
                        c,
                        "up is the zero vector (expected a direction such as 0 1 0)",
                    ));
                }
            }
            "projection" => projection(cx, c, &mut cam)?,
            _ => cx.unknown_element(c, "camera", "position, lookAt, up or projection"),
        }
    }
    if cam.position == cam.look_at {
        return Err(invalid(
            cx,
            n,
            "the camera's position equals its lookAt (expected two different points)",
        ));
    }
    let view = (cam.look_at - cam.position).normalize();
    if view.cross(cam.up.normalize()).length() < 1e-6 {
        let span = cx.span(n);
        cx.warn(
            span,
            "the camera's up is parallel to its view direction; the picture's roll is arbitrary",
        );
    }
    Ok(cam)
}

fn projection(cx: &mut Cx, c: XNode, cam: &mut Camera) -> Result<(), SceneError> {
    cx.known_attrs(c, &["fov", "near", "far"]);
    cam.fov_deg = cx.num_or(c, "fov", cam.fov_deg)?;
    cam.near = cx.num_or(c, "near", cam.near)?;
    cam.far = cx.num_or(c, "far", cam.far)?;
    if !(cam.fov_deg > 0.0 && cam.fov_deg < 180.0) {
        return Err(attr_invalid(
            cx,
            c,
            "fov",
            "a vertical field of view between 0 and 180 degrees",
        ));
    }
    if cam.near <= 0.0 {
        return Err(attr_invalid(
            cx,
            c,
            "near",
            "a near plane distance greater than 0",
        ));
    }
    if cam.far <= cam.near {
        return Err(attr_invalid(
            cx,
            c,
            "far",
            "a far plane beyond the near plane (far > near)",
        ));
    }
    let ratio = f64::from(cam.far) / f64::from(cam.near);
    if ratio > 1e7 {
        // A 32-bit depth buffer has no precision left at such ratios, and
        // near the float limits the projection itself breaks down.
        let span = cx.span(c);
        cx.warn(
            span,
            format!(
                "far / near = {ratio:.0e}: the depth test cannot tell surfaces apart \
                 at that ratio (keep it under about 1e6, for example with a larger near)"
            ),
        );
    }
    Ok(())
}

/// Reads a `<skybox>` into `slot`; a second one in the file replaces the
/// first, with a warning at it.
pub(crate) fn set_skybox(
    cx: &mut Cx,
    n: XNode,
    slot: &mut Option<Skybox>,
) -> Result<(), SceneError> {
    if slot.is_some() {
        let span = cx.span(n);
        cx.warn(span, "a second <skybox>; it replaces the first");
    }
    *slot = Some(skybox(cx, n)?);
    Ok(())
}

/// `<skybox file=/>` (one equirectangular image) or the 2021 six-face form
/// `<skybox model culling top bottom left right front back/>`.
fn skybox(cx: &mut Cx, n: XNode) -> Result<Skybox, SceneError> {
    const FACES: [&str; 6] = ["top", "bottom", "left", "right", "front", "back"];
    if let Some(a) = cx.attr(n, "file") {
        cx.known_attrs(n, &["file"]);
        return Ok(Skybox::Equirect {
            texture: cx.texture(&a)?,
        });
    }
    cx.known_attrs(
        n,
        &[
            "model", "culling", "top", "bottom", "left", "right", "front", "back",
        ],
    );
    let model = cx.required(
        n,
        "model",
        "the box model whose strips take the six faces, or use file= for one image",
    )?;
    let span = cx.span(n);
    let mesh = cx.mesh(&model, span)?;
    let culling = match cx.attr(n, "culling") {
        None => Culling::Inverted,
        Some(a) => match a.value().trim().to_ascii_lowercase().as_str() {
            "inverted" => Culling::Inverted,
            "normal" => Culling::Normal,
            _ => return Err(cx.bad_value(&a, "inverted or normal")),
        },
    };
    let mut faces = [crate::model::TextureId(0); 6];
    for (slot, face) in faces.iter_mut().zip(FACES) {
        let a = cx.required(
            n,
            face,
            "an image for each of top, bottom, left, right, front, back",
        )?;
        *slot = cx.texture(&a)?;
    }
    Ok(Skybox::SixFaces {
        model: mesh,
        culling,
        faces,
    })
}

/// An [`SceneError::Invalid`] at element `n`.
pub(crate) fn invalid(cx: &Cx, n: XNode, message: &str) -> SceneError {
    SceneError::Invalid {
        span: cx.span(n),
        message: message.to_string(),
    }
}

/// A [`SceneError::BadValue`] for attribute `name` of `n` (which exists or
/// defaulted; a defaulted one is reported at the element).
pub(crate) fn attr_invalid(cx: &Cx, n: XNode, name: &str, expected: &str) -> SceneError {
    match cx.attr(n, name) {
        Some(a) => cx.bad_value(&a, expected),
        None => SceneError::Invalid {
            span: cx.span(n),
            message: format!(
                "the default {name} does not fit the other values (expected {expected})"
            ),
        },
    }
}

/// Checks a light or rotation axis is usable.
pub(crate) fn nonzero(cx: &Cx, n: XNode, v: Vec3, what: &str) -> Result<Vec3, SceneError> {
    if v.length_squared() > 0.0 && v.is_finite() {
        Ok(v)
    } else {
        Err(invalid(
            cx,
            n,
            &format!("{what} is the zero vector (expected a non-zero x y z)"),
        ))
    }
}

/// A spot cutoff must be what OpenGL accepts: 0–90 degrees, or 180 (no cone).
pub(crate) fn check_cutoff(cx: &Cx, n: XNode, name: &str, v: f32) -> Result<f32, SceneError> {
    if (0.0..=90.0).contains(&v) || v == 180.0 {
        Ok(v)
    } else {
        Err(attr_invalid(
            cx,
            n,
            name,
            "a cutoff angle from 0 to 90 degrees, or 180 for none",
        ))
    }
}

/// A spot exponent must be 0–128 as in OpenGL.
pub(crate) fn check_exponent(cx: &Cx, n: XNode, name: &str, v: f32) -> Result<f32, SceneError> {
    if (0.0..=128.0).contains(&v) {
        Ok(v)
    } else {
        Err(attr_invalid(cx, n, name, "a spot exponent from 0 to 128"))
    }
}
