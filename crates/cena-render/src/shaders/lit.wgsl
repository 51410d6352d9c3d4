// Lit models: Gouraud (per-vertex, as the references) and Phong (per-pixel).

fn material(i: InstanceIn) -> Material {
    return Material(i.diffuse.xyz, i.ambient.xyz, i.specular.xyz, i.emissive.xyz, i.specular.w);
}

struct Eye {
    clip: vec4<f32>,
    p: vec3<f32>,
    n: vec3<f32>,
};

// Position and normal in eye space, the normal made by the look's rule.
fn to_eye(v: VertexIn, i: InstanceIn) -> Eye {
    let world = model_matrix(i) * vec4<f32>(v.position, 1.0);
    let p = (globals.view * world).xyz;
    let nm = normal_matrix(i);
    let n = look_normal((globals.view * vec4<f32>(nm * v.normal, 0.0)).xyz, nm, i);
    return Eye(globals.view_proj * world, p, n);
}

struct GouraudOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec3<f32>,
    @location(1) uv: vec2<f32>,
};

@vertex
fn vs_gouraud(v: VertexIn, i: InstanceIn) -> GouraudOut {
    let e = to_eye(v, i);
    return GouraudOut(e.clip, shade(e.p, e.n, material(i)), v.uv);
}

@fragment
fn fs_gouraud(f: GouraudOut) -> @location(0) vec4<f32> {
    let t = sample_model_texture(f.uv);
    return vec4<f32>(f.color * t.rgb, 1.0);
}

struct PhongOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) p: vec3<f32>,
    @location(1) n: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) @interpolate(flat) diffuse: vec4<f32>,
    @location(4) @interpolate(flat) ambient: vec4<f32>,
    @location(5) @interpolate(flat) specular: vec4<f32>,
    @location(6) @interpolate(flat) emissive: vec4<f32>,
};

@vertex
fn vs_phong(v: VertexIn, i: InstanceIn) -> PhongOut {
    let e = to_eye(v, i);
    return PhongOut(e.clip, e.p, e.n, v.uv, i.diffuse, i.ambient, i.specular, i.emissive);
}

@fragment
fn fs_phong(f: PhongOut) -> @location(0) vec4<f32> {
    let m = Material(f.diffuse.xyz, f.ambient.xyz, f.specular.xyz, f.emissive.xyz, f.specular.w);
    // Per pixel only GL_NORMALIZE makes the interpolated normal unit again:
    // under the other rules its length is the point (how brightly a scaled
    // model is lit), exact on flat faces.
    let n = select(f.n, safe_normalize(f.n), globals.flags.z == NORMALS_NORMALIZE);
    let c = shade(f.p, n, m);
    let t = sample_model_texture(f.uv);
    return vec4<f32>(c * t.rgb, 1.0);
}
