// Overlay lines: axes and curves in world space, normals and bounds
// instanced with the models' own instance data.

struct LineIn {
    @location(0) position: vec3<f32>,
    // xyz a model-space normal, w a world-space length along it.
    @location(1) offset: vec4<f32>,
    @location(2) color: vec4<f32>,
};

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_line(v: LineIn, i: InstanceIn) -> LineOut {
    var world = model_matrix(i) * vec4<f32>(v.position, 1.0);
    if v.offset.w > 0.0 {
        let n = safe_normalize(normal_matrix(i) * v.offset.xyz);
        world = vec4<f32>(world.xyz / world.w + n * v.offset.w, 1.0);
    }
    return LineOut(globals.view_proj * world, v.color);
}

@fragment
fn fs_line(f: LineOut) -> @location(0) vec4<f32> {
    return f.color;
}
