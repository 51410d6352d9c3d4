//! WGSL sources, assembled from shared pieces. The light list is declared as
//! a runtime-sized storage array where the vertex stage can read storage
//! buffers, else as a fixed uniform array sized from the adapter's limits.

const COMMON: &str = include_str!("shaders/common.wgsl");
const LIGHTING: &str = include_str!("shaders/lighting.wgsl");
const LIT: &str = include_str!("shaders/lit.wgsl");
const WIRE: &str = include_str!("shaders/wire.wgsl");
const LINES: &str = include_str!("shaders/lines.wgsl");
const SKY: &str = include_str!("shaders/sky.wgsl");
const IMPOSTOR: &str = include_str!("shaders/impostor.wgsl");
const IMPOSTOR_FAR: &str = include_str!("shaders/impostor_far.wgsl");
const IMPOSTOR_FAR_VARIANTS: &str = include_str!("shaders/impostor_far_variants.wgsl");
const IMPOSTOR_PULL: &str = include_str!("shaders/impostor_pull.wgsl");

/// How the shaders see the light list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum LightBinding {
    Storage,
    /// A uniform array of this many lights.
    Uniform(u32),
}

/// The shader modules, one source each.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum ShaderKind {
    Lit,
    Wire,
    Lines,
    Sky,
}

impl ShaderKind {
    pub const ALL: [ShaderKind; 4] = [Self::Lit, Self::Wire, Self::Lines, Self::Sky];
}

/// The full WGSL text of one module.
pub(crate) fn source(kind: ShaderKind, lights: LightBinding) -> String {
    match kind {
        ShaderKind::Lit => {
            let decl = match lights {
                LightBinding::Storage => {
                    "@group(0) @binding(1) var<storage, read> lights: array<Light>;".to_string()
                }
                LightBinding::Uniform(n) => {
                    format!("@group(0) @binding(1) var<uniform> lights: array<Light, {n}>;")
                }
            };
            format!(
                "{COMMON}\n{}\n{LIT}",
                LIGHTING.replace("//LIGHTS_DECL", &decl)
            )
        }
        ShaderKind::Wire => format!("{COMMON}\n{WIRE}"),
        ShaderKind::Lines => format!("{COMMON}\n{LINES}"),
        ShaderKind::Sky => format!("{COMMON}\n{SKY}"),
    }
}

/// The lit shaders with the sphere-impostor entry points (`impostor.rs`);
/// `pulled` adds the storage-buffer vertex stage, which only adapters that
/// read storage buffers there may compile.
pub(crate) fn impostor_source(lights: LightBinding, pulled: bool) -> String {
    let lit = source(ShaderKind::Lit, lights);
    let pull = if pulled { IMPOSTOR_PULL } else { "" };
    [
        lit.as_str(),
        IMPOSTOR,
        IMPOSTOR_FAR,
        IMPOSTOR_FAR_VARIANTS,
        pull,
    ]
    .join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn validate(kind: ShaderKind, lights: LightBinding) {
        check(&format!("{kind:?}"), &source(kind, lights));
    }

    fn check(kind: &str, src: &str) {
        let src = src.to_string();
        let module = naga::front::wgsl::parse_str(&src)
            .unwrap_or_else(|e| panic!("{kind} does not parse:\n{}", e.emit_to_string(&src)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{kind} is invalid:\n{}", e.emit_to_string(&src)));
    }

    #[test]
    fn every_shader_parses_and_validates_with_storage_lights() {
        for kind in ShaderKind::ALL {
            validate(kind, LightBinding::Storage);
        }
    }

    #[test]
    fn the_impostor_shaders_parse_and_validate() {
        check(
            "impostor",
            &impostor_source(LightBinding::Uniform(170), false),
        );
        check(
            "impostor pulled",
            &impostor_source(LightBinding::Storage, true),
        );
    }

    #[test]
    fn every_shader_parses_and_validates_with_uniform_lights() {
        for kind in ShaderKind::ALL {
            validate(kind, LightBinding::Uniform(170));
        }
    }
}
