// Overlay lines: axes and curves in world space, normals and bounds
// instanced with the models' own instance data.

struct LineIn {
    @location(0) position: vec3<f32>,
    // xyz a model-space normal, w a world-space length along it; w < 0
    // (the axes): the colour is tinted by the bound texture (below).
    @location(1) offset: vec4<f32>,
    @location(2) color: vec4<f32>,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    // 1 for the axes, tinted by the bound texture; 0 otherwise.
    @location(1) @interpolate(flat) tinted: u32,
};

// The bound texture as fixed-function GL samples it at texture coordinate
// (0, 0) with linear filtering and repeat wrapping: the mean of its four
// corner texels. The course engine drew its axes so, with the last model's
// texture left bound (white where it had none).
fn texel_at_origin() -> vec4<f32> {
    let far = vec2<i32>(textureDimensions(model_texture, 0)) - vec2<i32>(1);
    return 0.25 * (textureLoad(model_texture, vec2<i32>(0, 0), 0)
        + textureLoad(model_texture, vec2<i32>(far.x, 0), 0)
        + textureLoad(model_texture, vec2<i32>(0, far.y), 0)
        + textureLoad(model_texture, far, 0));
}

@vertex
fn vs_line(v: LineIn, i: InstanceIn) -> LineOut {
    var world = model_matrix(i) * vec4<f32>(v.position, 1.0);
    if v.offset.w > 0.0 {
        let n = safe_normalize(normal_matrix(i) * v.offset.xyz);
        world = vec4<f32>(world.xyz / world.w + n * v.offset.w, 1.0);
    }
    return LineOut(globals.view_proj * world, v.color, u32(v.offset.w < 0.0));
}

@fragment
fn fs_line(f: LineOut) -> @location(0) vec4<f32> {
    if f.tinted != 0u {
        return f.color * texel_at_origin();
    }
    return f.color;
}
