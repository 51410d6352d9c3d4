//! Looks: the fixed-function state a scene's authors saw when they designed
//! it, as data the renderer turns into uniforms and samplers.
//!
//! A scene file does not say how it was lit: the course's reference engine
//! and the 2021 project's engine drew the same triangles with different
//! OpenGL state (global ambient, normal rescaling, texture filters), and
//! each dialect's scenes were tuned by eye against its own engine. So the
//! dialect chooses a look, and `--look` overrides it. What a dialect's
//! elements *mean* (a 2021 `<color>` is `glColor`, its camera, its aligned
//! paths) is decided by the loader and is the same under every look.

use std::fmt;
use std::str::FromStr;

use crate::model::Dialect;

/// A named set of fixed-function rules.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Look {
    /// The 2021 project's engine: OpenGL's defaults (global ambient 0.2, no
    /// `GL_NORMALIZE`), nearest-mipmap-linear minification, per vertex.
    Y2021,
    /// The course's reference engine: global ambient 1, `GL_RESCALE_NORMAL`,
    /// linear filtering of the full-size image only, per vertex.
    Course,
    /// Our own best: per-pixel lighting, trilinear filtering, renormalised
    /// normals; the dialect's global ambient, since its scenes' materials
    /// were balanced against it.
    Modern,
}

/// How normals are turned into eye space.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NormalRule {
    /// Made unit length after the transform (`GL_NORMALIZE`).
    Normalize,
    /// Multiplied by the factor that makes a uniform scale's normals unit
    /// (`GL_RESCALE_NORMAL`): exact for uniform scales, and for others the
    /// factor GL takes from the third row of the inverse matrix.
    Rescale,
    /// Left as the inverse-transpose makes them (neither enabled), so a
    /// model scaled by s is lit 1/s as brightly.
    Raw,
}

/// How model textures are sampled when they are smaller on screen than
/// their texels (magnification is linear in every look).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TextureFilter {
    /// `GL_LINEAR` on the full-size image, no mipmaps.
    Linear,
    /// `GL_NEAREST_MIPMAP_LINEAR`: the nearest texel of the two nearest
    /// mipmap levels, blended (OpenGL's default minification filter).
    NearestMipmapLinear,
    /// `GL_LINEAR_MIPMAP_LINEAR`.
    Trilinear,
}

/// The rules of one look for one dialect's scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LookRules {
    /// `GL_LIGHT_MODEL_AMBIENT`, the same in r, g and b.
    pub global_ambient: f32,
    /// How normals are kept unit length, or not, after the model-view
    /// transform; decides how scaled models are lit.
    pub normals: NormalRule,
    /// How model textures are minified.
    pub filter: TextureFilter,
    /// Lighting per pixel instead of per vertex.
    pub per_pixel: bool,
}

/// OpenGL's default `GL_LIGHT_MODEL_AMBIENT`, which the 2021 engine never changed.
pub const GL_DEFAULT_GLOBAL_AMBIENT: f32 = 0.2;
/// The course references' global ambient.
pub const COURSE_GLOBAL_AMBIENT: f32 = 1.0;

impl Look {
    /// Every look, in the order `--help` lists them.
    pub const ALL: [Look; 3] = [Look::Y2021, Look::Course, Look::Modern];

    /// The look a dialect's scenes were made for.
    pub fn for_dialect(dialect: Dialect) -> Look {
        match dialect {
            Dialect::World => Look::Course,
            Dialect::Scene2021 => Look::Y2021,
        }
    }

    /// The name `--look` takes and `inspect` prints.
    pub fn name(self) -> &'static str {
        match self {
            Look::Y2021 => "2021",
            Look::Course => "course",
            Look::Modern => "modern",
        }
    }

    /// The rules of this look for a scene of `dialect`.
    pub fn rules(self, dialect: Dialect) -> LookRules {
        match self {
            Look::Y2021 => LookRules {
                global_ambient: GL_DEFAULT_GLOBAL_AMBIENT,
                normals: NormalRule::Raw,
                filter: TextureFilter::NearestMipmapLinear,
                per_pixel: false,
            },
            Look::Course => LookRules {
                global_ambient: COURSE_GLOBAL_AMBIENT,
                normals: NormalRule::Rescale,
                filter: TextureFilter::Linear,
                per_pixel: false,
            },
            Look::Modern => LookRules {
                global_ambient: Look::for_dialect(dialect).rules(dialect).global_ambient,
                normals: NormalRule::Normalize,
                filter: TextureFilter::Trilinear,
                per_pixel: true,
            },
        }
    }
}

impl fmt::Display for Look {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A `--look` value that names no look.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown look `{0}` (expected 2021, course or modern)")]
pub struct UnknownLook(pub String);

impl FromStr for Look {
    type Err = UnknownLook;

    fn from_str(s: &str) -> Result<Look, UnknownLook> {
        match s.trim().to_ascii_lowercase().as_str() {
            "2021" => Ok(Look::Y2021),
            "course" => Ok(Look::Course),
            "modern" => Ok(Look::Modern),
            _ => Err(UnknownLook(s.to_string())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_dialect_gets_the_look_of_its_engine() {
        assert_eq!(Look::for_dialect(Dialect::World), Look::Course);
        assert_eq!(Look::for_dialect(Dialect::Scene2021), Look::Y2021);
    }

    #[test]
    fn names_round_trip_and_unknown_names_say_what_is_allowed() {
        for look in Look::ALL {
            assert_eq!(look.name().parse::<Look>(), Ok(look));
        }
        assert_eq!("COURSE".parse::<Look>(), Ok(Look::Course));
        let err = "gl".parse::<Look>().unwrap_err().to_string();
        assert!(err.contains("2021, course or modern"), "{err}");
    }

    #[test]
    fn the_2021_look_is_opengls_defaults() {
        let r = Look::Y2021.rules(Dialect::Scene2021);
        assert_eq!(r.global_ambient, 0.2);
        assert_eq!(r.normals, NormalRule::Raw);
        assert_eq!(r.filter, TextureFilter::NearestMipmapLinear);
        assert!(!r.per_pixel);
    }

    #[test]
    fn the_course_look_is_the_references_state() {
        let r = Look::Course.rules(Dialect::World);
        assert_eq!(r.global_ambient, 1.0);
        assert_eq!(r.normals, NormalRule::Rescale);
        assert_eq!(r.filter, TextureFilter::Linear);
        assert!(!r.per_pixel);
    }

    #[test]
    fn modern_keeps_the_dialects_ambient_and_modernises_the_rest() {
        assert_eq!(Look::Modern.rules(Dialect::World).global_ambient, 1.0);
        assert_eq!(Look::Modern.rules(Dialect::Scene2021).global_ambient, 0.2);
        let r = Look::Modern.rules(Dialect::World);
        assert_eq!(r.normals, NormalRule::Normalize);
        assert_eq!(r.filter, TextureFilter::Trilinear);
        assert!(r.per_pixel);
    }
}
