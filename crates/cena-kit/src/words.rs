//! The course command lines, word by word: the generator's grammar, the
//! words after `generator` (no output file) into a [`Shape`]. Every error
//! names the argument and says what is allowed, in one line. The `generator`
//! binary, `cena generate`, conformance and the browser all read words here,
//! so they accept and refuse the same commands with the same messages.

use std::path::Path;

use cena_mesh::patch::parse_patch_file_from;
use cena_mesh::shape::UvLayout;
use cena_mesh::{Mesh, MeshError, Pieces, Shape};
use cena_source::Source;

/// Why the generator's words make no shape.
#[derive(Debug, thiserror::Error)]
pub enum WordsError {
    /// The words are wrong: a primitive, a parameter or their number. The
    /// message is one line naming the argument and what is allowed (the
    /// `generator` binary prints it as a usage error).
    #[error("{0}")]
    Usage(String),
    /// The words are right but the mesh is not: a `.patch` file that cannot
    /// be read or parsed (the message names its file, line and column), or
    /// a build that failed for another reason.
    #[error(transparent)]
    Mesh(#[from] MeshError),
}

const PRIMITIVES: &str = "plane, box, sphere, cone, cylinder, torus, ring, patch or bezier";

/// Why a word is not a number, for the messages: a decimal comma is named,
/// as students in comma locales often write one.
fn not_a_number(word: &str) -> String {
    let w = word.trim();
    if w.contains(',') && w.replace(',', ".").parse::<f64>().is_ok() {
        format!(
            "which is not a number (write {} with a decimal point)",
            w.replace(',', ".")
        )
    } else {
        "which is not a number".into()
    }
}

/// A size: a finite number greater than 0 (or, with `zero_ok`, 0 or more)
/// that an `f32` holds as a normal float.
fn size_in(primitive: &str, name: &str, word: &str, zero_ok: bool) -> Result<f32, WordsError> {
    let allowed = if zero_ok {
        "a number, 0 or more"
    } else {
        "a number greater than 0"
    };
    let fail = |why: &str| {
        WordsError::Usage(format!(
            "{primitive}: {name} must be {allowed}, got '{word}', {why}"
        ))
    };
    let v = match word.trim().parse::<f64>() {
        Ok(v) if !v.is_nan() => v,
        _ => return Err(fail(&not_a_number(word))),
    };
    if zero_ok && v == 0.0 {
        return Ok(0.0);
    }
    if v < 0.0 {
        return Err(fail("which is negative"));
    }
    if v == 0.0 {
        return Err(fail("which is 0"));
    }
    let v32 = v as f32;
    if !v32.is_finite() {
        Err(WordsError::Usage(format!(
            "{primitive}: {name} must be {allowed} and at most about 3.4e38, got '{word}', which is too large"
        )))
    } else if v32 < f32::MIN_POSITIVE {
        // Subnormal or zero as a float: every vertex would be 0.
        Err(WordsError::Usage(format!(
            "{primitive}: {name} must be at least about 1.2e-38, got '{word}', which is too small"
        )))
    } else {
        Ok(v32)
    }
}

fn size(primitive: &str, name: &str, word: &str) -> Result<f32, WordsError> {
    size_in(primitive, name, word, false)
}

/// [`size`] that also takes 0 (a ring's RIN: 0 makes a disc).
fn size_or_zero(primitive: &str, name: &str, word: &str) -> Result<f32, WordsError> {
    size_in(primitive, name, word, true)
}

/// A count: a whole number of at least `min` that a `u32` holds. `10.0` is
/// a whole number too, as students often write it.
fn count(primitive: &str, name: &str, word: &str, min: u32) -> Result<u32, WordsError> {
    let fail = |why: &str| {
        WordsError::Usage(format!(
            "{primitive}: {name} must be a whole number of at least {min}, got '{word}', {why}"
        ))
    };
    let w = word.trim();
    if let Ok(v) = w.parse::<u32>() {
        return if v >= min {
            Ok(v)
        } else {
            Err(fail("which is too small"))
        };
    }
    // Digits only, yet not a u32: more than 4294967295.
    if !w.is_empty()
        && w.trim_start_matches('+')
            .bytes()
            .all(|b| b.is_ascii_digit())
    {
        return Err(fail("which is too large"));
    }
    let v = match w.parse::<f64>() {
        Ok(v) if !v.is_nan() => v,
        _ => return Err(fail(&not_a_number(word))),
    };
    if v.is_infinite() {
        return Err(fail(if v > 0.0 {
            "which is too large"
        } else {
            "which is too small"
        }));
    }
    if v.fract() != 0.0 {
        return Err(fail("which is not a whole number"));
    }
    if v < f64::from(min) {
        Err(fail("which is too small"))
    } else if v > f64::from(u32::MAX) {
        Err(fail("which is too large"))
    } else {
        Ok(v as u32)
    }
}

/// Too few or too many parameters: `expected` is how many the forms take,
/// smallest first (e.g. `[2, 3, 4]` for `box`).
fn arity(primitive: &str, usage: &str, got: usize, expected: &[usize]) -> WordsError {
    let (lo, hi) = (expected[0], expected[expected.len() - 1]);
    let which = if got < lo { "too few" } else { "too many" };
    let want = match expected {
        [one] => one.to_string(),
        [a, b] => format!("{a} or {b}"),
        _ => format!("{lo} to {hi}"),
    };
    let plural = if got == 1 { "" } else { "s" };
    WordsError::Usage(format!(
        "{primitive}: {which} parameters before the output file ({got} parameter{plural}, expected {want}); usage: generator {primitive} {usage} OUT"
    ))
}

/// Whether `name` is a primitive made from a patch file (`patch`, or its
/// other name `bezier`, in any case): the one whose building starts
/// threads after reading a file (see `cena_mesh::threads::wake_cores`).
pub fn is_patch_primitive(name: &str) -> bool {
    ["patch", "bezier"]
        .iter()
        .any(|p| name.eq_ignore_ascii_case(p))
}

/// Parses `primitive params...` (no output file) into a [`Shape`]. For
/// `patch`/`bezier` the patch file is read here, from `source` (the disk,
/// or the files dropped on a web page); its errors name the file, line and
/// column.
pub fn parse_shape(source: &dyn Source, args: &[String]) -> Result<Shape, WordsError> {
    let Some((name, p)) = args.split_first() else {
        return Err(WordsError::Usage(format!(
            "expected a primitive: {PRIMITIVES}"
        )));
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
            _ => return Err(arity(prim, "LENGTH [DIVISIONS]", n, &[1, 2])),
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
            _ => {
                return Err(arity(
                    prim,
                    "LENGTH DIVISIONS | X Y Z [DIVISIONS]",
                    n,
                    &[2, 3, 4],
                ));
            }
        },
        "sphere" => {
            if n != 3 {
                return Err(arity(prim, "RADIUS SLICES STACKS", n, &[3]));
            }
            Shape::Sphere {
                radius: size(prim, "RADIUS", &p[0])?,
                slices: count(prim, "SLICES", &p[1], 3)?,
                stacks: count(prim, "STACKS", &p[2], 2)?,
            }
        }
        "cone" | "cylinder" => {
            if n != 4 {
                return Err(arity(prim, "RADIUS HEIGHT SLICES STACKS", n, &[4]));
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
                return Err(arity(prim, "R r SLICES STACKS", n, &[4]));
            }
            let (major, minor) = (size(prim, "R", &p[0])?, size(prim, "r", &p[1])?);
            if minor >= major {
                return Err(WordsError::Usage(format!(
                    "torus: r (the tube radius, {minor}) must be smaller than R ({major})"
                )));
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
                return Err(arity(prim, "RIN ROUT SLICES", n, &[3]));
            }
            let inner = size_or_zero(prim, "RIN", &p[0])?;
            let outer = size(prim, "ROUT", &p[1])?;
            if outer <= inner {
                return Err(WordsError::Usage(format!(
                    "ring: ROUT ({outer}) must be greater than RIN ({inner})"
                )));
            }
            Shape::Ring {
                inner,
                outer,
                slices: count(prim, "SLICES", &p[2], 3)?,
            }
        }
        name if is_patch_primitive(name) => {
            if n != 2 {
                return Err(arity(prim, "FILE.patch TESSELLATION", n, &[2]));
            }
            let tessellation = count(prim, "TESSELLATION", &p[1], 1)?;
            let patches = parse_patch_file_from(source, Path::new(&p[0]))?;
            Shape::Patch {
                patches,
                tessellation,
            }
        }
        other => {
            return Err(WordsError::Usage(format!(
                "unknown primitive '{other}': expected {PRIMITIVES}"
            )));
        }
    };
    Ok(shape)
}

/// Builds the mesh the words ask for (no output file), e.g. `["sphere",
/// "1", "10", "10"]`, in texture layout `layout`, refusing more than
/// `limit` vertices when there is one: [`parse_shape`] then
/// [`Shape::build_with`], a bad parameter or a too-large request being a
/// [`WordsError::Usage`] that starts with the primitive, as the generator
/// says it.
pub fn build_mesh(
    source: &dyn Source,
    args: &[String],
    layout: UvLayout,
    limit: Option<u64>,
) -> Result<Mesh, WordsError> {
    let shape = parse_shape(source, args)?;
    shape
        .build_with(layout, limit)
        .map_err(|e| shape_error(args, e))
}

/// What [`build_mesh`] would build, as pieces ([`cena_mesh::Pieces`]) where
/// the shape comes in pieces (a box), checked the same way and with the
/// same errors; `Ok(None)` for the others, a patch set's file unread.
pub fn build_pieces(
    source: &dyn Source,
    args: &[String],
    layout: UvLayout,
    limit: Option<u64>,
) -> Result<Option<Box<dyn Pieces>>, WordsError> {
    if args.first().is_some_and(|w| is_patch_primitive(w)) {
        return Ok(None);
    }
    let shape = parse_shape(source, args)?;
    shape
        .pieces_with(layout, limit)
        .map_err(|e| shape_error(args, e))
}

/// A bad parameter or a too-large request is a usage error that starts
/// with the primitive, as the generator says it.
fn shape_error(args: &[String], e: MeshError) -> WordsError {
    match e {
        MeshError::InvalidParameter { .. } | MeshError::TooLarge { .. } => {
            WordsError::Usage(format!("{}: {e}", args[0]))
        }
        other => WordsError::Mesh(other),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patch_primitives_are_known_by_either_name_in_any_case() {
        for name in ["patch", "bezier", "Patch", "BEZIER"] {
            assert!(is_patch_primitive(name), "{name}");
        }
        for name in ["sphere", "patches", "teapot", ""] {
            assert!(!is_patch_primitive(name), "{name}");
        }
    }
}
