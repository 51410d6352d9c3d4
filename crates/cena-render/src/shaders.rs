//! WGSL sources, joined at compile time from shared pieces (`concat!` of
//! the files in `shaders/`): no WGSL text is built at run time. The light
//! list is declared as a runtime-sized storage array where the vertex stage
//! can read storage buffers, else as a uniform array of [`UNIFORM_LIGHTS`].
//! Everything else that varies between pipelines is an override constant.

/// The WGSL files of the lit module, in order, around the light list's
/// declaration (`$decl`).
macro_rules! lit {
    ($decl:literal) => {
        concat!(
            include_str!("shaders/common.wgsl"),
            "\n",
            include_str!("shaders/lighting.wgsl"),
            "\n",
            include_str!($decl),
            "\n",
            include_str!("shaders/lit.wgsl"),
        )
    };
}

/// The lit module with the sphere-impostor entry points, optionally with
/// the storage-buffer (pulled) vertex stages.
macro_rules! impostor {
    ($decl:literal) => {
        concat!(
            lit!($decl),
            "\n",
            include_str!("shaders/impostor.wgsl"),
            "\n",
            include_str!("shaders/impostor_far.wgsl"),
            "\n",
            include_str!("shaders/impostor_far_variants.wgsl"),
            "\n",
        )
    };
    ($decl:literal, pulled) => {
        concat!(impostor!($decl), include_str!("shaders/impostor_pull.wgsl"))
    };
}

/// Lights in the uniform form of the list: as many 96-byte lights as fit
/// the 16 KiB that every adapter must allow a uniform binding (WebGL2's and
/// downlevel limits included). `shaders/lights_uniform.wgsl` spells the same
/// number; a test holds them equal.
pub(crate) const UNIFORM_LIGHTS: u32 = 170;

/// How the shaders see the light list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum LightBinding {
    /// A runtime-sized storage array.
    Storage,
    /// A uniform array of [`UNIFORM_LIGHTS`].
    Uniform,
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
pub(crate) fn source(kind: ShaderKind, lights: LightBinding) -> &'static str {
    match (kind, lights) {
        (ShaderKind::Lit, LightBinding::Storage) => lit!("shaders/lights_storage.wgsl"),
        (ShaderKind::Lit, LightBinding::Uniform) => lit!("shaders/lights_uniform.wgsl"),
        (ShaderKind::Wire, _) => concat!(
            include_str!("shaders/common.wgsl"),
            "\n",
            include_str!("shaders/wire.wgsl")
        ),
        (ShaderKind::Lines, _) => concat!(
            include_str!("shaders/common.wgsl"),
            "\n",
            include_str!("shaders/lines.wgsl")
        ),
        (ShaderKind::Sky, _) => concat!(
            include_str!("shaders/common.wgsl"),
            "\n",
            include_str!("shaders/sky.wgsl")
        ),
    }
}

/// The lit shaders with the sphere-impostor entry points (`impostor.rs`);
/// `pulled` adds the storage-buffer vertex stage, which only adapters that
/// read storage buffers there may compile.
pub(crate) fn impostor_source(lights: LightBinding, pulled: bool) -> &'static str {
    match (lights, pulled) {
        (LightBinding::Storage, false) => impostor!("shaders/lights_storage.wgsl"),
        (LightBinding::Storage, true) => impostor!("shaders/lights_storage.wgsl", pulled),
        (LightBinding::Uniform, false) => impostor!("shaders/lights_uniform.wgsl"),
        (LightBinding::Uniform, true) => impostor!("shaders/lights_uniform.wgsl", pulled),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn validate(kind: ShaderKind, lights: LightBinding) {
        check(&format!("{kind:?}"), source(kind, lights));
    }

    fn check(kind: &str, src: &str) {
        let module = naga::front::wgsl::parse_str(src)
            .unwrap_or_else(|e| panic!("{kind} does not parse:\n{}", e.emit_to_string(src)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{kind} is invalid:\n{}", e.emit_to_string(src)));
    }

    #[test]
    fn every_shader_parses_and_validates_with_storage_lights() {
        for kind in ShaderKind::ALL {
            validate(kind, LightBinding::Storage);
        }
    }

    #[test]
    fn the_impostor_shaders_parse_and_validate() {
        check("impostor", impostor_source(LightBinding::Uniform, false));
        check(
            "impostor pulled",
            impostor_source(LightBinding::Storage, true),
        );
    }

    #[test]
    fn every_shader_parses_and_validates_with_uniform_lights() {
        for kind in ShaderKind::ALL {
            validate(kind, LightBinding::Uniform);
        }
    }

    #[test]
    fn the_uniform_light_array_fits_every_adapter_and_matches_its_wgsl() {
        let light = std::mem::size_of::<crate::gpu_types::LightRaw>() as u32;
        assert!(
            UNIFORM_LIGHTS * light <= 16384,
            "{UNIFORM_LIGHTS} lights of {light} bytes exceed the 16 KiB uniform minimum"
        );
        assert!(
            (UNIFORM_LIGHTS + 1) * light > 16384,
            "{UNIFORM_LIGHTS} is not the most that fit"
        );
        let decl = format!("array<Light, {UNIFORM_LIGHTS}>");
        assert!(
            source(ShaderKind::Lit, LightBinding::Uniform).contains(&decl),
            "lights_uniform.wgsl does not declare {decl}"
        );
    }
}
