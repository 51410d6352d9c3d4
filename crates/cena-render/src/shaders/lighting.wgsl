// OpenGL 1.x fixed-function lighting, evaluated in eye space with a
// non-local viewer (GL_LIGHT_MODEL_LOCAL_VIEWER = false, GL's default).

struct Light {
    position: vec4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    spot: vec4<f32>,
    attenuation: vec4<f32>,
};

// The light list `lights` is declared beside this file, in one of two
// forms: lights_storage.wgsl or lights_uniform.wgsl (`shaders.rs`).

// The frame's light count where the pipeline was specialised for it
// (`pipelines::light_count_key`), else LIGHTS_DYNAMIC: read from globals.
const LIGHTS_DYNAMIC: u32 = 4294967295u;
override LIGHT_COUNT: u32 = LIGHTS_DYNAMIC;

struct Material {
    diffuse: vec3<f32>,
    ambient: vec3<f32>,
    specular: vec3<f32>,
    emissive: vec3<f32>,
    shininess: f32,
};

// GL defines x^0 = 1 (even for x = 0) and clamps the base at 0.
// Written with `select` rather than `if`, as is the rest of this file: a
// SIMD rasteriser (llvmpipe) runs both sides of a divergent branch under a
// mask anyway, and straight-line code is cheaper for it.
fn gl_pow(x: f32, e: f32) -> f32 {
    let p = pow(max(x, 1e-30), e);
    return select(select(p, 0.0, x <= 0.0), 1.0, e == 0.0);
}

// The unit direction from eye-space point `p` to `light`, and the light's
// distance attenuation there (none for a directional light).
struct LightAt {
    l: vec3<f32>,
    attenuation: f32,
};

fn light_at(light: Light, p: vec3<f32>) -> LightAt {
    let directional = light.position.w == 0.0;
    let d = light.position.xyz - p;
    let dist = length(d);
    let a = light.attenuation;
    return LightAt(
        safe_normalize(select(d, light.position.xyz, directional)),
        select(1.0 / max(a.x + a.y * dist + a.z * dist * dist, 1e-20), 1.0, directional),
    );
}

fn light_contribution(light: Light, p: vec3<f32>, n: vec3<f32>, m: Material) -> vec3<f32> {
    let at = light_at(light, p);
    let l = at.l;
    let attenuation = at.attenuation;
    let cos_angle = dot(-l, light.spot.xyz);
    let cone = select(gl_pow(cos_angle, light.attenuation.w), 0.0, cos_angle < light.spot.w);
    let spot = select(1.0, cone, light.spot.w >= -1.0);
    let n_dot_l = dot(n, l);
    let h = safe_normalize(l + vec3<f32>(0.0, 0.0, 1.0));
    let lit = light.diffuse.xyz * m.diffuse * n_dot_l
        + light.specular.xyz * m.specular * gl_pow(max(dot(n, h), 0.0), m.shininess);
    let c = light.ambient.xyz * m.ambient + select(vec3<f32>(0.0), lit, n_dot_l > 0.0);
    return attenuation * spot * c;
}

// The lit colour, clamped as GL clamps the vertex colour.
fn shade(p: vec3<f32>, n: vec3<f32>, m: Material) -> vec3<f32> {
    if globals.flags.y == 0u {
        return m.diffuse;
    }
    var c = m.emissive + globals.global_ambient.xyz * m.ambient;
    if LIGHT_COUNT != LIGHTS_DYNAMIC {
        // A count fixed when the pipeline is made: the compiler unrolls the
        // loop, which a software rasteriser runs far faster (by a third of
        // the frame on the impostor grid) than one bounded by a uniform.
        for (var i = 0u; i < LIGHT_COUNT; i++) {
            c += light_contribution(lights[i], p, n, m);
        }
    } else {
        let count = globals.flags.x;
        for (var i = 0u; i < count; i++) {
            c += light_contribution(lights[i], p, n, m);
        }
    }
    return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
}
