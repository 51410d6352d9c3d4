//! Scene values in words, shared by `cena inspect` and the viewer's panel
//! so the two print a transform the same way.

use cena_scene::Transform;
use glam::Vec3;

/// A vector as `(x y z)`, each number as short as it reads back exactly.
pub fn fmt_v(v: Vec3) -> String {
    format!("({} {} {})", v.x, v.y, v.z)
}

/// A transform in words, the one formatter for it (`cena inspect`'s tree,
/// the viewer panel): `rotate 360° every 20 s about (0 1 0)`. A
/// Catmull-Rom path lists its points only `with_points`.
pub fn transform_text(tr: &Transform, with_points: bool) -> String {
    match tr {
        Transform::Translate(v) => format!("translate {}", fmt_v(*v)),
        Transform::Rotate { angle_deg, axis } => {
            format!("rotate {angle_deg}° about {}", fmt_v(*axis))
        }
        Transform::RotateTimed { period, axis } => {
            format!("rotate 360° every {period} s about {}", fmt_v(*axis))
        }
        Transform::Scale(v) => format!("scale {}", fmt_v(*v)),
        Transform::CatmullRom {
            points,
            period,
            align,
            ..
        } => {
            let mut s = format!(
                "translate along a Catmull-Rom loop of {} points every {period} s{}",
                points.len(),
                if *align { ", aligned" } else { "" },
            );
            if with_points {
                s.push_str(": ");
                s.push_str(
                    &points
                        .iter()
                        .map(|p| fmt_v(*p))
                        .collect::<Vec<_>>()
                        .join(" "),
                );
            }
            s
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transforms_read_as_words() {
        let rot = Transform::RotateTimed {
            period: 20.0,
            axis: Vec3::Y,
        };
        assert_eq!(
            transform_text(&rot, false),
            "rotate 360° every 20 s about (0 1 0)"
        );
        assert_eq!(
            transform_text(&Transform::Translate(Vec3::new(1.0, -2.5, 0.0)), true),
            "translate (1 -2.5 0)"
        );
    }
}
