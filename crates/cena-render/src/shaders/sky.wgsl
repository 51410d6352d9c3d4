// Skyboxes, drawn first without depth writes: the 2021 six-texture box
// centred on the camera, or one equirectangular image.

struct SkyOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_box(v: VertexIn, i: InstanceIn) -> SkyOut {
    let clip = globals.view_proj * (model_matrix(i) * vec4<f32>(v.position, 1.0));
    return SkyOut(clip, v.uv);
}

@fragment
fn fs_box(f: SkyOut) -> @location(0) vec4<f32> {
    return vec4<f32>(sample_model_texture(f.uv).rgb, 1.0);
}

struct FullOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) ndc: vec2<f32>,
};

// One triangle that covers the screen.
@vertex
fn vs_full(@builtin(vertex_index) index: u32) -> FullOut {
    let x = f32((index << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(index & 2u) * 2.0 - 1.0;
    return FullOut(vec4<f32>(x, y, 0.0, 1.0), vec2<f32>(x, y));
}

const PI: f32 = 3.14159265358979;

@fragment
fn fs_equirect(f: FullOut) -> @location(0) vec4<f32> {
    let h = globals.sky_inv * vec4<f32>(f.ndc, 1.0, 1.0);
    let d = safe_normalize(h.xyz / h.w);
    let u = atan2(d.x, -d.z) / (2.0 * PI) + 0.5;
    let v = acos(clamp(d.y, -1.0, 1.0)) / PI;
    return vec4<f32>(textureSampleLevel(model_texture, model_sampler, vec2<f32>(u, v), 0.0).rgb, 1.0);
}

// The sky cache (skybox.rs) drawn back one texel per pixel, for targets
// that cannot be copied into (a GL window's surface).
@fragment
fn fs_sky_copy(f: FullOut) -> @location(0) vec4<f32> {
    return vec4<f32>(textureLoad(model_texture, vec2<i32>(f.clip.xy), 0).rgb, 1.0);
}
