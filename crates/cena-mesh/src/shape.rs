//! A generation request as data: what the `generator` command line asks for,
//! validated in one place so every front end (CLI, scene loader, tests)
//! rejects the same inputs with the same words.

use crate::MeshError;
use crate::patch::PatchSet;
use crate::primitives;
use crate::{Mesh, patch};

pub use crate::primitives::UvLayout;

/// Requests above this many vertices are refused unless forced: they take
/// gigabytes and are nearly always a typo.
pub const DEFAULT_VERTEX_LIMIT: u64 = 50_000_000;

/// One model to generate. Sizes are in scene units; counts are quads along
/// each direction.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A square in the XZ plane, centred, facing +Y (`generator plane`).
    Plane {
        /// Side of the square.
        length: f32,
        /// Quads along each side (at least 1).
        divisions: u32,
    },
    /// An axis-aligned box centred at the origin (`generator box`).
    Box {
        /// Side along X.
        x: f32,
        /// Side along Y.
        y: f32,
        /// Side along Z.
        z: f32,
        /// Quads along each edge of every face (at least 1).
        divisions: u32,
    },
    /// A sphere centred at the origin (`generator sphere`).
    Sphere {
        /// Distance from the centre to the surface.
        radius: f32,
        /// Divisions around Y (at least 3).
        slices: u32,
        /// Divisions from pole to pole (at least 2).
        stacks: u32,
    },
    /// A cone with its base on the XZ plane and its apex at `y = height`
    /// (`generator cone`).
    Cone {
        /// Radius of the base disc.
        radius: f32,
        /// Height of the apex above the base.
        height: f32,
        /// Divisions around Y (at least 3).
        slices: u32,
        /// Divisions from base to apex (at least 1).
        stacks: u32,
    },
    /// A capped cylinder about Y, centred at the origin (`generator cylinder`).
    Cylinder {
        /// Radius of the side and the caps.
        radius: f32,
        /// Full height, from `-height/2` to `+height/2`.
        height: f32,
        /// Divisions around Y (at least 3).
        slices: u32,
        /// Divisions along the height (at least 1).
        stacks: u32,
    },
    /// A torus about Y (`generator torus R r SLICES STACKS`).
    Torus {
        /// From the centre to the middle of the tube (`R`).
        major: f32,
        /// Radius of the tube (`r`); must be smaller than `major`.
        minor: f32,
        /// Divisions around Y (at least 3).
        slices: u32,
        /// Divisions around the tube (at least 3).
        stacks: u32,
    },
    /// A flat two-sided annulus in the XZ plane, as for planet rings
    /// (`generator ring`); `inner` 0 makes a disc.
    Ring {
        /// Radius of the hole (`Rin`, 0 or more).
        inner: f32,
        /// Radius of the outer rim (`Rout`), greater than `inner`.
        outer: f32,
        /// Divisions around Y (at least 3).
        slices: u32,
    },
    /// Bézier patches read from a `.patch` file (`generator patch`).
    Patch {
        /// The patches to tessellate; at least one.
        patches: PatchSet,
        /// Quads along each side of every patch (at least 1).
        tessellation: u32,
    },
}

fn bad(name: &'static str, value: impl ToString, allowed: &str) -> MeshError {
    MeshError::InvalidParameter {
        name,
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

fn positive(name: &'static str, v: f32) -> Result<(), MeshError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(name, v, "must be a finite number greater than 0"))
    }
}

fn non_negative(name: &'static str, v: f32) -> Result<(), MeshError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(bad(name, v, "must be a finite number, 0 or more"))
    }
}

fn at_least(name: &'static str, v: u32, min: u32) -> Result<(), MeshError> {
    if v >= min {
        Ok(())
    } else {
        Err(bad(
            name,
            v,
            &format!("must be a whole number of at least {min}"),
        ))
    }
}

impl Shape {
    /// Checks every parameter; the error names the first bad one and says
    /// what is allowed.
    pub fn validate(&self) -> Result<(), MeshError> {
        match *self {
            Shape::Plane { length, divisions } => {
                positive("length", length)?;
                at_least("divisions", divisions, 1)
            }
            Shape::Box { x, y, z, divisions } => {
                positive("x", x)?;
                positive("y", y)?;
                positive("z", z)?;
                at_least("divisions", divisions, 1)
            }
            Shape::Sphere {
                radius,
                slices,
                stacks,
            } => {
                positive("radius", radius)?;
                at_least("slices", slices, 3)?;
                at_least("stacks", stacks, 2)
            }
            Shape::Cone {
                radius,
                height,
                slices,
                stacks,
            }
            | Shape::Cylinder {
                radius,
                height,
                slices,
                stacks,
            } => {
                positive("radius", radius)?;
                positive("height", height)?;
                at_least("slices", slices, 3)?;
                at_least("stacks", stacks, 1)
            }
            Shape::Torus {
                major,
                minor,
                slices,
                stacks,
            } => {
                positive("R", major)?;
                positive("r", minor)?;
                // The outer rim is at R + r, which must itself be a float.
                if !(major + minor).is_finite() {
                    return Err(bad(
                        "R + r",
                        format!("{major:e} + {minor:e}"),
                        "must be at most about 3.4e38 (the torus's outer radius)",
                    ));
                }
                if minor >= major {
                    return Err(bad(
                        "r",
                        minor,
                        &format!("must be smaller than R ({major})"),
                    ));
                }
                at_least("slices", slices, 3)?;
                at_least("stacks", stacks, 3)
            }
            Shape::Ring {
                inner,
                outer,
                slices,
            } => {
                // Rin 0 is a disc (its centre's triangles are degenerate,
                // as a cone's apex is).
                non_negative("Rin", inner)?;
                positive("Rout", outer)?;
                if outer <= inner {
                    return Err(bad(
                        "Rout",
                        outer,
                        &format!("must be greater than Rin ({inner})"),
                    ));
                }
                at_least("slices", slices, 3)
            }
            Shape::Patch {
                ref patches,
                tessellation,
            } => {
                at_least("tessellation", tessellation, 1)?;
                if patches.patches.is_empty() {
                    return Err(bad(
                        "patches",
                        0,
                        "the patch file must hold at least one patch",
                    ));
                }
                Ok(())
            }
        }
    }

    /// How many vertices [`Shape::build`] will create, computed without
    /// building, in u64 so absurd requests cannot overflow.
    pub fn vertex_estimate(&self) -> u64 {
        self.vertex_estimate_with(UvLayout::default())
    }

    /// How many vertices [`Shape::build_with`] will create in `layout`.
    pub fn vertex_estimate_with(&self, layout: UvLayout) -> u64 {
        let w = u64::from;
        match *self {
            // The course's cone has its seam twice in every side row.
            Shape::Cone { slices, stacks, .. } if layout == UvLayout::Course => {
                1 + 2 * w(slices) + w(stacks) * (w(slices) + 1)
            }
            // The course's plane gives each row of quads its own vertices.
            Shape::Plane { divisions: d, .. } if layout == UvLayout::Course && d > 1 => {
                2 * w(d) * (w(d) + 1)
            }
            Shape::Plane { divisions: d, .. } => (w(d) + 1).pow(2),
            Shape::Box { divisions: d, .. } => 6 * (w(d) + 1).pow(2),
            Shape::Sphere { slices, stacks, .. } => {
                w(stacks).saturating_sub(1) * (w(slices) + 1) + 2 * w(slices)
            }
            Shape::Cone { slices, stacks, .. } => 1 + w(slices) * (w(stacks) + 2),
            Shape::Cylinder { slices, stacks, .. } => {
                2 * (w(slices) + 1) + (w(slices) + 1) * (w(stacks) + 1)
            }
            Shape::Torus { slices, stacks, .. } => (w(slices) + 1) * (w(stacks) + 1),
            // A disc (Rin 0) has one centre vertex per slice instead of a rim.
            Shape::Ring {
                inner: 0.0, slices, ..
            } => 2 * (2 * w(slices) + 1),
            Shape::Ring { slices, .. } => 4 * (w(slices) + 1),
            Shape::Patch {
                ref patches,
                tessellation,
            } => patches.patches.len() as u64 * (w(tessellation) + 1).pow(2),
        }
    }

    /// Validates, checks the size against `limit` (`None`: only the hard
    /// limit of 32-bit indices), and builds the mesh in the course's texture
    /// layout.
    pub fn build_limited(&self, limit: Option<u64>) -> Result<Mesh, MeshError> {
        self.build_with(UvLayout::default(), limit)
    }

    /// [`Shape::build_limited`] in the texture layout `layout`.
    pub fn build_with(&self, layout: UvLayout, limit: Option<u64>) -> Result<Mesh, MeshError> {
        self.check(layout, limit)?;
        Ok(self.build_unchecked(layout))
    }

    /// The shape in pieces ([`crate::Pieces`]), checked as
    /// [`Shape::build_with`] checks it, where it can be built a piece at a
    /// time (a box, a face a piece); `Ok(None)` for the others.
    pub fn pieces_with(
        &self,
        layout: UvLayout,
        limit: Option<u64>,
    ) -> Result<Option<Box<dyn crate::Pieces>>, MeshError> {
        self.check(layout, limit)?;
        Ok(match *self {
            Shape::Box { x, y, z, divisions } => Some(Box::new(primitives::BoxFaces::new(
                x, y, z, divisions, layout,
            ))),
            _ => None,
        })
    }

    /// Validates, and checks the size against `limit` and 32-bit indices.
    fn check(&self, layout: UvLayout, limit: Option<u64>) -> Result<(), MeshError> {
        self.validate()?;
        let estimate = self.vertex_estimate_with(layout);
        if let Some(limit) = limit.filter(|&l| estimate > l) {
            return Err(MeshError::TooLarge { estimate, limit });
        }
        if estimate >= u64::from(u32::MAX) {
            return Err(MeshError::TooLarge {
                estimate,
                limit: u64::from(u32::MAX) - 1,
            });
        }
        Ok(())
    }

    /// [`Shape::build_limited`] with [`DEFAULT_VERTEX_LIMIT`].
    pub fn build(&self) -> Result<Mesh, MeshError> {
        self.build_limited(Some(DEFAULT_VERTEX_LIMIT))
    }

    fn build_unchecked(&self, layout: UvLayout) -> Mesh {
        match *self {
            Shape::Plane { length, divisions } => primitives::plane_with(length, divisions, layout),
            Shape::Box { x, y, z, divisions } => {
                primitives::box_xyz_with(x, y, z, divisions, layout)
            }
            Shape::Sphere {
                radius,
                slices,
                stacks,
            } => primitives::sphere(radius, slices, stacks),
            Shape::Cone {
                radius,
                height,
                slices,
                stacks,
            } => primitives::cone_with(radius, height, slices, stacks, layout),
            Shape::Cylinder {
                radius,
                height,
                slices,
                stacks,
            } => primitives::cylinder(radius, height, slices, stacks),
            Shape::Torus {
                major,
                minor,
                slices,
                stacks,
            } => primitives::torus(major, minor, slices, stacks),
            Shape::Ring {
                inner,
                outer,
                slices,
            } => primitives::ring(inner, outer, slices),
            Shape::Patch {
                ref patches,
                tessellation,
            } => patch::tessellate_with(patches, tessellation, layout),
        }
    }
}
