// Declarations every cena shader shares: the per-frame uniforms, the
// per-instance attributes and the model's texture.

// A mesh vertex, as cena_mesh::Vertex lays it out.
struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
};

struct Globals {
    view: mat4x4<f32>,
    view_proj: mat4x4<f32>,
    sky_inv: mat4x4<f32>,
    global_ambient: vec4<f32>,
    // x: light count, y: lighting on (1) or off (0), z: the normal rule
    // (NORMALS_* below).
    flags: vec4<u32>,
    // Eye to clip, for shaders that place points in eye space (impostors).
    proj: mat4x4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

// No normal matrix: `normal_matrix` derives it from the model matrix, which
// keeps each instance 128 bytes instead of 176 (the CPU writes every one
// every frame).
struct InstanceIn {
    @location(3) m0: vec4<f32>,
    @location(4) m1: vec4<f32>,
    @location(5) m2: vec4<f32>,
    @location(6) m3: vec4<f32>,
    // xyz diffuse; w the sphere's object-space radius for impostor instances.
    @location(7) diffuse: vec4<f32>,
    @location(8) ambient: vec4<f32>,
    // xyz specular, w shininess.
    @location(9) specular: vec4<f32>,
    @location(10) emissive: vec4<f32>,
};

// `InstanceRaw` as a storage buffer holds it, for the paths that read
// instances by index instead of as instanced attributes (impostor_pull.wgsl).
struct InstanceStore {
    m0: vec4<f32>,
    m1: vec4<f32>,
    m2: vec4<f32>,
    m3: vec4<f32>,
    diffuse: vec4<f32>,
    ambient: vec4<f32>,
    specular: vec4<f32>,
    emissive: vec4<f32>,
};

fn instance_from_store(s: InstanceStore) -> InstanceIn {
    return InstanceIn(
        s.m0, s.m1, s.m2, s.m3, s.diffuse, s.ambient, s.specular, s.emissive,
    );
}

@group(1) @binding(0) var model_texture: texture_2d<f32>;
@group(1) @binding(1) var model_sampler: sampler;

fn model_matrix(i: InstanceIn) -> mat4x4<f32> {
    return mat4x4<f32>(i.m0, i.m1, i.m2, i.m3);
}

// A matrix that turns normals the way the inverse-transpose of the model's
// 3×3 does, up to length (every caller normalises after it): the 3×3's
// cofactors, times the sign of its determinant so a mirror keeps normals
// outward. The columns are first scaled so the largest entry is 1, so huge
// and tiny scales neither overflow nor vanish; a model flattened by a zero
// scale gets its plane's normal.
fn normal_matrix(i: InstanceIn) -> mat3x3<f32> {
    let big = max(max(max_abs(i.m0.xyz), max_abs(i.m1.xyz)), max_abs(i.m2.xyz));
    let k = 1.0 / max(big, 1e-30);
    let a = i.m0.xyz * k;
    let b = i.m1.xyz * k;
    let c = i.m2.xyz * k;
    let cof = mat3x3<f32>(cross(b, c), cross(c, a), cross(a, b));
    return cof * select(1.0, -1.0, dot(a, cof[0]) < 0.0);
}

// A look's normal rule (`RenderOptions::normal_rule_flag`).
const NORMALS_NORMALIZE: u32 = 0u;
const NORMALS_RESCALE: u32 = 1u;
const NORMALS_RAW: u32 = 2u;

// An eye-space normal `n = view * nm * normal`, with `nm` from
// `normal_matrix(i)`, made as the frame's rule says: unit (GL_NORMALIZE);
// scaled so a uniform scale's normals are unit, by the length of the third
// column of the inverse-transpose (GL_RESCALE_NORMAL: GL takes it from the
// third row of the inverse); or left as the true inverse-transpose makes
// it (neither), so a model scaled by s is lit 1/s as brightly.
fn look_normal(n: vec3<f32>, nm: mat3x3<f32>, i: InstanceIn) -> vec3<f32> {
    let rule = globals.flags.z;
    if rule == NORMALS_RESCALE {
        return n / max(length(nm[2]), 1e-30);
    }
    if rule == NORMALS_RAW {
        // `nm` is the cofactor matrix of the model's 3×3 with its columns
        // divided by `big`, up to sign: the inverse-transpose times
        // big⁻² |det M|, which is |det| / big⁻¹ of the divided columns.
        let big = max(max(max_abs(i.m0.xyz), max_abs(i.m1.xyz)), max_abs(i.m2.xyz));
        let k = 1.0 / max(big, 1e-30);
        let det = abs(dot(i.m0.xyz * k, cross(i.m1.xyz * k, i.m2.xyz * k)));
        if det > 1e-12 {
            return n * (k / det);
        }
    }
    return safe_normalize(n);
}

fn max_abs(v: vec3<f32>) -> f32 {
    let a = abs(v);
    return max(max(a.x, a.y), a.z);
}

// A unit vector, or +Z for a zero one (degenerate normals must not turn
// into NaNs that blank a whole triangle). A select, not an if: SIMD
// rasterisers run both sides of a divergent branch anyway.
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let len2 = dot(v, v);
    return select(vec3<f32>(0.0, 0.0, 1.0), v * inverseSqrt(max(len2, 1e-24)), len2 > 1e-24);
}

// The .3d files follow OpenGL: t = 0 is the bottom row of the image.
fn sample_model_texture(uv: vec2<f32>) -> vec4<f32> {
    return textureSample(model_texture, model_sampler, vec2<f32>(uv.x, 1.0 - uv.y));
}
