//! The course command lines, word by word. Every error names the argument
//! and says what is allowed, in one line.

use std::path::Path;

use cena_mesh::Shape;
use cena_mesh::patch::parse_patch_file;

use crate::UsageError;

const PRIMITIVES: &str = "plane, box, sphere, cone, cylinder, torus, ring, patch or bezier";

fn size(primitive: &str, name: &str, word: &str) -> Result<f32, UsageError> {
    let too_large = || {
        UsageError(format!(
            "{primitive}: {name} must be a number greater than 0 and at most about 3.4e38, got '{word}', which is too large"
        ))
    };
    match word.trim().parse::<f64>() {
        Ok(v) if v.is_infinite() && v > 0.0 => Err(too_large()),
        Ok(v) if v > 0.0 => {
            let v32 = v as f32;
            if !v32.is_finite() {
                Err(too_large())
            } else if v32 < f32::MIN_POSITIVE {
                // Subnormal or zero as a float: every vertex would be 0.
                Err(UsageError(format!(
                    "{primitive}: {name} must be at least about 1.2e-38, got '{word}', which is too small"
                )))
            } else {
                Ok(v32)
            }
        }
        _ => Err(UsageError(format!(
            "{primitive}: {name} must be a number greater than 0, got '{word}'"
        ))),
    }
}

/// [`size`] that also takes 0 (a ring's RIN: 0 makes a disc).
fn size_or_zero(primitive: &str, name: &str, word: &str) -> Result<f32, UsageError> {
    match word.trim().parse::<f64>() {
        Ok(0.0) => Ok(0.0),
        _ => size(primitive, name, word)
            .map_err(|e| UsageError(e.0.replace("a number greater than 0", "a number, 0 or more"))),
    }
}

fn count(primitive: &str, name: &str, word: &str, min: u32) -> Result<u32, UsageError> {
    let w = word.trim();
    // `10.0` is a whole number too, as students often write it.
    let whole = w.parse::<u32>().ok().or_else(|| {
        w.parse::<f64>()
            .ok()
            .filter(|v| v.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(v))
            .map(|v| v as u32)
    });
    match whole {
        Some(v) if v >= min => Ok(v),
        _ if !w.is_empty() && w.bytes().all(|b| b.is_ascii_digit()) => Err(UsageError(format!(
            "{primitive}: {name} must be a whole number of at least {min}, got '{word}', which is too large"
        ))),
        _ => Err(UsageError(format!(
            "{primitive}: {name} must be a whole number of at least {min}, got '{word}'"
        ))),
    }
}

fn arity(primitive: &str, usage: &str, got: usize) -> UsageError {
    UsageError(format!(
        "{primitive}: wrong number of parameters ({got}); usage: generator {primitive} {usage} OUT"
    ))
}

/// Parses `primitive params...` (no output file) into a [`Shape`]. For
/// `patch`/`bezier` the patch file is read here; its errors name the file,
/// line and column.
pub fn parse_shape(args: &[String]) -> anyhow::Result<Shape> {
    let Some((name, p)) = args.split_first() else {
        return Err(UsageError(format!("expected a primitive: {PRIMITIVES}")).into());
    };
    let prim = name.to_ascii_lowercase();
    let n = p.len();
    let prim = prim.as_str();
    let shape = match prim {
        "plane" => match n {
            1 | 2 => Shape::Plane {
                length: size(prim, "LENGTH", &p[0])?,
                divisions: if n == 2 {
                    count(prim, "DIVISIONS", &p[1], 1)?
                } else {
                    1
                },
            },
            _ => return Err(arity(prim, "LENGTH [DIVISIONS]", n).into()),
        },
        "box" => match n {
            2 => {
                let l = size(prim, "LENGTH", &p[0])?;
                Shape::Box {
                    x: l,
                    y: l,
                    z: l,
                    divisions: count(prim, "DIVISIONS", &p[1], 1)?,
                }
            }
            3 | 4 => Shape::Box {
                x: size(prim, "X", &p[0])?,
                y: size(prim, "Y", &p[1])?,
                z: size(prim, "Z", &p[2])?,
                divisions: if n == 4 {
                    count(prim, "DIVISIONS", &p[3], 1)?
                } else {
                    1
                },
            },
            _ => return Err(arity(prim, "LENGTH DIVISIONS | X Y Z [DIVISIONS]", n).into()),
        },
        "sphere" => {
            if n != 3 {
                return Err(arity(prim, "RADIUS SLICES STACKS", n).into());
            }
            Shape::Sphere {
                radius: size(prim, "RADIUS", &p[0])?,
                slices: count(prim, "SLICES", &p[1], 3)?,
                stacks: count(prim, "STACKS", &p[2], 2)?,
            }
        }
        "cone" | "cylinder" => {
            if n != 4 {
                return Err(arity(prim, "RADIUS HEIGHT SLICES STACKS", n).into());
            }
            let (radius, height) = (size(prim, "RADIUS", &p[0])?, size(prim, "HEIGHT", &p[1])?);
            let slices = count(prim, "SLICES", &p[2], 3)?;
            let stacks = count(prim, "STACKS", &p[3], 1)?;
            if prim == "cone" {
                Shape::Cone {
                    radius,
                    height,
                    slices,
                    stacks,
                }
            } else {
                Shape::Cylinder {
                    radius,
                    height,
                    slices,
                    stacks,
                }
            }
        }
        "torus" => {
            if n != 4 {
                return Err(arity(prim, "R r SLICES STACKS", n).into());
            }
            let (major, minor) = (size(prim, "R", &p[0])?, size(prim, "r", &p[1])?);
            if minor >= major {
                return Err(UsageError(format!(
                    "torus: r (the tube radius, {minor}) must be smaller than R ({major})"
                ))
                .into());
            }
            Shape::Torus {
                major,
                minor,
                slices: count(prim, "SLICES", &p[2], 3)?,
                stacks: count(prim, "STACKS", &p[3], 3)?,
            }
        }
        "ring" => {
            if n != 3 {
                return Err(arity(prim, "RIN ROUT SLICES", n).into());
            }
            let inner = size_or_zero(prim, "RIN", &p[0])?;
            let outer = size(prim, "ROUT", &p[1])?;
            if outer <= inner {
                return Err(UsageError(format!(
                    "ring: ROUT ({outer}) must be greater than RIN ({inner})"
                ))
                .into());
            }
            Shape::Ring {
                inner,
                outer,
                slices: count(prim, "SLICES", &p[2], 3)?,
            }
        }
        "patch" | "bezier" => {
            if n != 2 {
                return Err(arity(prim, "FILE.patch TESSELLATION", n).into());
            }
            let tessellation = count(prim, "TESSELLATION", &p[1], 1)?;
            let patches = parse_patch_file(Path::new(&p[0]))?;
            Shape::Patch {
                patches,
                tessellation,
            }
        }
        other => {
            return Err(UsageError(format!(
                "unknown primitive '{other}': expected {PRIMITIVES}"
            ))
            .into());
        }
    };
    Ok(shape)
}
