//! A group's transform list as a chain of glTF nodes.
//!
//! cena applies any number of transforms in document order; a glTF node has
//! exactly one translation, rotation and scale, applied as `T · R · S`. So
//! consecutive transforms are packed into one node while they fit that
//! order (a translate, then rotates, then scales), and a new child node
//! starts when one does not. An animated transform takes the slot it
//! drives, and the values it replaces are written at their t = 0 pose so a
//! viewer that ignores animation still shows the scene's first frame.

use cena_scene::Transform;
use glam::{Quat, Vec3};

/// What drives the animated slots of a stage.
#[derive(Debug, Clone, PartialEq)]
pub enum Motion {
    /// `rotate time=`: a full turn about `axis` every `period` seconds.
    Spin { period: f32, axis: Vec3 },
    /// A Catmull-Rom translate; `index` is its place in the group's list,
    /// the key of its up-vector table when `align` is set.
    Path {
        points: Vec<Vec3>,
        period: f32,
        align: bool,
        index: usize,
    },
}

/// One glTF node's worth of transforms.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    pub translation: Vec3,
    pub rotation: Quat,
    pub scale: Vec3,
    /// The last TRS slot used: 0 none, 1 translation, 2 rotation, 3 scale.
    level: u8,
    pub motion: Option<Motion>,
}

impl Default for Stage {
    fn default() -> Self {
        Stage {
            translation: Vec3::ZERO,
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
            level: 0,
            motion: None,
        }
    }
}

impl Stage {
    /// Whether the stage's rotation slot is driven by its motion.
    pub fn animates_rotation(&self) -> bool {
        matches!(
            self.motion,
            Some(Motion::Spin { .. }) | Some(Motion::Path { align: true, .. })
        )
    }

    /// Whether the stage's translation slot is driven by its motion.
    pub fn animates_translation(&self) -> bool {
        matches!(self.motion, Some(Motion::Path { .. }))
    }

    /// Folds `tr` into this stage if it fits after what is already there.
    fn absorb(&mut self, tr: &Transform, index: usize) -> bool {
        match tr {
            Transform::Translate(v) if self.level <= 1 && !self.animates_translation() => {
                self.translation += *v;
                self.level = 1;
            }
            Transform::Rotate { angle_deg, axis }
                if self.level <= 2 && !self.animates_rotation() =>
            {
                self.rotation = (self.rotation * static_rotation(*angle_deg, *axis)).normalize();
                self.level = 2;
            }
            Transform::Scale(v) => {
                self.scale *= *v;
                self.level = 3;
            }
            Transform::RotateTimed { period, axis } if self.level <= 1 && self.motion.is_none() => {
                self.motion = Some(Motion::Spin {
                    period: *period,
                    axis: *axis,
                });
                self.level = 2;
            }
            Transform::CatmullRom {
                points,
                period,
                align,
                ..
            } if self.level == 0 && self.motion.is_none() => {
                self.motion = Some(Motion::Path {
                    points: points.clone(),
                    period: *period,
                    align: *align,
                    index,
                });
                self.level = if *align { 2 } else { 1 };
            }
            _ => return false,
        }
        true
    }
}

/// The rotation `rotate angle= x= y= z=` makes (right-handed, as glRotate).
pub fn static_rotation(angle_deg: f32, axis: Vec3) -> Quat {
    match axis.try_normalize() {
        Some(a) if angle_deg.is_finite() => Quat::from_axis_angle(a, angle_deg.to_radians()),
        _ => Quat::IDENTITY,
    }
}

/// The stages of a transform list: always at least one, so models and
/// children have a node to hang from.
pub fn stages(transforms: &[Transform]) -> Vec<Stage> {
    let mut out = vec![Stage::default()];
    for (index, tr) in transforms.iter().enumerate() {
        let fits = out.last_mut().is_some_and(|s| s.absorb(tr, index));
        if !fits {
            let mut next = Stage::default();
            let took = next.absorb(tr, index);
            debug_assert!(took, "an empty stage takes any transform");
            out.push(next);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Mat4;

    fn matrix(s: &Stage) -> Mat4 {
        Mat4::from_scale_rotation_translation(s.scale, s.rotation, s.translation)
    }

    #[test]
    fn translate_rotate_scale_pack_into_one_node_and_a_second_translate_starts_another() {
        let list = vec![
            Transform::Translate(Vec3::new(1.0, 2.0, 3.0)),
            Transform::Rotate {
                angle_deg: 30.0,
                axis: Vec3::Y,
            },
            Transform::Rotate {
                angle_deg: 10.0,
                axis: Vec3::X,
            },
            Transform::Scale(Vec3::new(2.0, 1.0, 0.5)),
            Transform::Translate(Vec3::X),
        ];
        let st = stages(&list);
        assert_eq!(st.len(), 2, "{st:?}");
        let composed = st.iter().fold(Mat4::IDENTITY, |m, s| m * matrix(s));
        let expected = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0))
            * Mat4::from_rotation_y(30f32.to_radians())
            * Mat4::from_rotation_x(10f32.to_radians())
            * Mat4::from_scale(Vec3::new(2.0, 1.0, 0.5))
            * Mat4::from_translation(Vec3::X);
        assert!(
            composed.abs_diff_eq(expected, 1e-5),
            "{composed} vs {expected}"
        );
    }

    #[test]
    fn animated_transforms_get_their_own_slots() {
        let list = vec![
            Transform::Rotate {
                angle_deg: 5.0,
                axis: Vec3::Z,
            },
            Transform::RotateTimed {
                period: 4.0,
                axis: Vec3::Y,
            },
            Transform::CatmullRom {
                points: vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z],
                period: 3.0,
                align: true,
                fixed_up: false,
            },
            Transform::Scale(Vec3::splat(2.0)),
        ];
        let st = stages(&list);
        assert_eq!(st.len(), 3, "{st:?}");
        assert!(st[0].motion.is_none());
        assert!(st[1].animates_rotation() && !st[1].animates_translation());
        assert!(st[2].animates_rotation() && st[2].animates_translation());
        assert_eq!(st[2].scale, Vec3::splat(2.0));
    }

    #[test]
    fn an_empty_list_still_has_one_stage() {
        assert_eq!(stages(&[]), vec![Stage::default()]);
    }
}
