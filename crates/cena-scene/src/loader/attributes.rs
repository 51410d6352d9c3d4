//! The helpers both dialects use to read attributes: case-insensitive
//! names, warnings for attributes not understood, numbers that must be
//! finite, flags and required values. Apart from [`Cx`]'s element walking
//! because this is where values are checked and parsed, with the fast
//! number parser and its test.

use glam::Vec3;
use roxmltree::Attribute;

use super::{Cx, XNode};
use crate::error::SceneError;

impl Cx<'_> {
    /// The attribute called `name`, in any case.
    pub fn attr<'a, 'i>(&self, n: XNode<'a, 'i>, name: &str) -> Option<Attribute<'a, 'i>> {
        n.attributes().find(|a| a.name().eq_ignore_ascii_case(name))
    }

    /// Warns about each attribute of `n` not in `known` (lower case).
    pub fn known_attrs(&mut self, n: XNode, known: &[&str]) {
        for a in n.attributes() {
            // Compared without lowercasing a copy: every attribute of every
            // element passes here.
            if !known.iter().any(|k| a.name().eq_ignore_ascii_case(k)) {
                let expected = if known.is_empty() {
                    "none".to_string()
                } else {
                    // Each name once (a dialect's spelling may equal the other's).
                    let mut names: Vec<&str> = Vec::with_capacity(known.len());
                    for k in known {
                        if !names.contains(k) {
                            names.push(k);
                        }
                    }
                    names.join(", ")
                };
                let span = self.attr_span(&a);
                self.warn(
                    span,
                    format!(
                        "unknown attribute `{}` on <{}> ignored (expected: {expected})",
                        a.name(),
                        n.tag_name().name()
                    ),
                );
            }
        }
    }

    /// A finite number, or `None` when the attribute is absent.
    pub fn num(&mut self, n: XNode, name: &str) -> Result<Option<f32>, SceneError> {
        let Some(a) = self.attr(n, name) else {
            return Ok(None);
        };
        parse_number(a.value()).map(Some).ok_or_else(|| {
            let hint = if a.value().contains(',') {
                "a number such as 0.5 (with a dot, not a comma)"
            } else {
                "a finite number such as 1, -2.5 or 1e-3"
            };
            self.bad_value(&a, hint)
        })
    }

    /// A finite number, or `default` when absent.
    pub fn num_or(&mut self, n: XNode, name: &str, default: f32) -> Result<f32, SceneError> {
        Ok(self.num(n, name)?.unwrap_or(default))
    }

    /// Three numbered attributes into a vector, each defaulting on its own.
    pub fn vec3(&mut self, n: XNode, names: [&str; 3], default: Vec3) -> Result<Vec3, SceneError> {
        Ok(Vec3::new(
            self.num_or(n, names[0], default.x)?,
            self.num_or(n, names[1], default.y)?,
            self.num_or(n, names[2], default.z)?,
        ))
    }

    /// An error for attribute `a` whose value is not what it must be.
    pub fn bad_value(&self, a: &Attribute, expected: &str) -> SceneError {
        SceneError::BadValue {
            span: self.attr_span(a),
            attribute: a.name().to_string(),
            value: a.value().to_string(),
            expected: expected.to_string(),
        }
    }

    /// A required attribute, or an error saying what it is for.
    pub fn required<'a, 'i>(
        &self,
        n: XNode<'a, 'i>,
        name: &str,
        expected: &str,
    ) -> Result<Attribute<'a, 'i>, SceneError> {
        self.attr(n, name)
            .ok_or_else(|| SceneError::MissingAttribute {
                span: self.span(n),
                element: n.tag_name().name().to_string(),
                attribute: name.to_string(),
                expected: expected.to_string(),
            })
    }

    /// A boolean written as true/false, 1/0 or yes/no in any case.
    pub fn flag(&mut self, n: XNode, name: &str) -> Result<Option<bool>, SceneError> {
        let Some(a) = self.attr(n, name) else {
            return Ok(None);
        };
        match a.value().trim().to_ascii_lowercase().as_str() {
            "true" | "1" | "yes" | "on" => Ok(Some(true)),
            "false" | "0" | "no" | "off" => Ok(Some(false)),
            _ => Err(self.bad_value(&a, "true or false")),
        }
    }
}

/// Parses a finite f32, allowing surrounding spaces; NaN and infinities are
/// refused because no transform or colour can use them.
pub(crate) fn parse_number(s: &str) -> Option<f32> {
    let s = s.trim();
    // A whole number of up to seven digits (as most coordinates of
    // generated scenes are) is exact in an f32: the same value the full
    // parse gives, without it.
    let digits = s.strip_prefix('-').unwrap_or(s);
    if (1..=7).contains(&digits.len()) && digits.bytes().all(|b| b.is_ascii_digit()) {
        let n = digits
            .bytes()
            .fold(0u32, |n, b| n * 10 + u32::from(b - b'0')) as f32;
        return Some(if digits.len() < s.len() { -n } else { n });
    }
    s.parse::<f32>().ok().filter(|v| v.is_finite())
}

#[cfg(test)]
mod number_tests {
    use super::parse_number;

    #[test]
    fn whole_numbers_parse_as_the_full_parse_does() {
        let std = |s: &str| s.trim().parse::<f32>().ok().filter(|v| v.is_finite());
        let mut cases: Vec<String> = (0..10_000_000u32)
            .step_by(997)
            .chain([0, 1, 9, 10, 9_999_999, 8_388_609, 1_234_567])
            .flat_map(|n| [format!("{n}"), format!("-{n}"), format!(" {n:07} ")])
            .collect();
        cases.extend(
            [
                "-0",
                "00",
                "-",
                "",
                " ",
                "12345678",
                "+5",
                "1.5",
                "-2.25",
                "1e3",
                "0x1",
                "1 2",
                "٣",
                "-00000001",
                "inf",
                "NaN",
            ]
            .map(String::from),
        );
        for s in &cases {
            assert_eq!(
                parse_number(s).map(f32::to_bits),
                std(s).map(f32::to_bits),
                "{s:?}"
            );
        }
    }
}
