// The far-lit impostor variants (impostor_far.rs): one vertex-to-fragment
// struct and one pair of entry points per (textured, light count), each
// carrying only the varyings its fragment reads (a varying costs a software
// rasteriser per triangle and per block of pixels, read or not: on the
// 4,096-sphere grid, dropping the unused ones took the frame from about 50
// to 66 fps). Override constants cannot change a struct, so the variants are
// written out here; what they share is in impostor_far.wgsl, and the pulled
// vertex stages are in impostor_pull.wgsl. Names: `far_plain{N}` and
// `far_textured{N}` for N lights, N up to `FAR_LIGHTS` (impostor_far.rs).
//
// Appended to impostor_far.wgsl.

struct Out_far_plain0 {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) base: vec4<f32>,
};

fn far_plain0_vertex(k: u32, i: InstanceIn) -> Out_far_plain0 {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    var base = select(far_base(m), m.diffuse, globals.flags.y == 0u);
    return Out_far_plain0(q.clip, q.on_ray, q.sphere, vec4<f32>(base, m.shininess));
}

@vertex
fn vs_far_plain0(@builtin(vertex_index) k: u32, i: InstanceIn) -> Out_far_plain0 {
    return far_plain0_vertex(k, i);
}

@fragment
fn fs_far_plain0(f: Out_far_plain0) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    var c = f.base.xyz;
    let t = vec3<f32>(1.0);
    return far_fragment(r, c, t);
}

struct Out_far_plain1 {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) base: vec4<f32>,
    @location(3) @interpolate(flat) a0: vec4<f32>,
    @location(4) @interpolate(flat) b0: vec4<f32>,
    @location(5) @interpolate(flat) c0: vec4<f32>,
};

fn far_plain1_vertex(k: u32, i: InstanceIn) -> Out_far_plain1 {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    var base = select(far_base(m), m.diffuse, globals.flags.y == 0u);
    let l0 = far_light(0u, q.sphere.xyz, m);
    base += l0.ambient;
    return Out_far_plain1(q.clip, q.on_ray, q.sphere, vec4<f32>(base, m.shininess), l0.l_kd_r, l0.h_kd_g, l0.ks_kd_b);
}

@vertex
fn vs_far_plain1(@builtin(vertex_index) k: u32, i: InstanceIn) -> Out_far_plain1 {
    return far_plain1_vertex(k, i);
}

@fragment
fn fs_far_plain1(f: Out_far_plain1) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    var c = f.base.xyz;
    c += far_term(r.normal, f.a0, f.b0, f.c0, f.base.w);
    let t = vec3<f32>(1.0);
    return far_fragment(r, c, t);
}

struct Out_far_plain2 {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) base: vec4<f32>,
    @location(3) @interpolate(flat) a0: vec4<f32>,
    @location(4) @interpolate(flat) b0: vec4<f32>,
    @location(5) @interpolate(flat) c0: vec4<f32>,
    @location(6) @interpolate(flat) a1: vec4<f32>,
    @location(7) @interpolate(flat) b1: vec4<f32>,
    @location(8) @interpolate(flat) c1: vec4<f32>,
};

fn far_plain2_vertex(k: u32, i: InstanceIn) -> Out_far_plain2 {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    var base = select(far_base(m), m.diffuse, globals.flags.y == 0u);
    let l0 = far_light(0u, q.sphere.xyz, m);
    base += l0.ambient;
    let l1 = far_light(1u, q.sphere.xyz, m);
    base += l1.ambient;
    return Out_far_plain2(q.clip, q.on_ray, q.sphere, vec4<f32>(base, m.shininess), l0.l_kd_r, l0.h_kd_g, l0.ks_kd_b, l1.l_kd_r, l1.h_kd_g, l1.ks_kd_b);
}

@vertex
fn vs_far_plain2(@builtin(vertex_index) k: u32, i: InstanceIn) -> Out_far_plain2 {
    return far_plain2_vertex(k, i);
}

@fragment
fn fs_far_plain2(f: Out_far_plain2) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    var c = f.base.xyz;
    c += far_term(r.normal, f.a0, f.b0, f.c0, f.base.w);
    c += far_term(r.normal, f.a1, f.b1, f.c1, f.base.w);
    let t = vec3<f32>(1.0);
    return far_fragment(r, c, t);
}

struct Out_far_textured0 {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) base: vec4<f32>,
    @location(3) @interpolate(flat) axis_x: vec3<f32>,
    @location(4) @interpolate(flat) axis_y: vec3<f32>,
    @location(5) @interpolate(flat) axis_z: vec3<f32>,
};

fn far_textured0_vertex(k: u32, i: InstanceIn) -> Out_far_textured0 {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    var base = select(far_base(m), m.diffuse, globals.flags.y == 0u);
    return Out_far_textured0(q.clip, q.on_ray, q.sphere, vec4<f32>(base, m.shininess), q.axis_x, q.axis_y, q.axis_z);
}

@vertex
fn vs_far_textured0(@builtin(vertex_index) k: u32, i: InstanceIn) -> Out_far_textured0 {
    return far_textured0_vertex(k, i);
}

@fragment
fn fs_far_textured0(f: Out_far_textured0) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    var c = f.base.xyz;
    let t = impostor_texel(r.normal, f.axis_x, f.axis_y, f.axis_z);
    return far_fragment(r, c, t);
}

struct Out_far_textured1 {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) base: vec4<f32>,
    @location(3) @interpolate(flat) axis_x: vec3<f32>,
    @location(4) @interpolate(flat) axis_y: vec3<f32>,
    @location(5) @interpolate(flat) axis_z: vec3<f32>,
    @location(6) @interpolate(flat) a0: vec4<f32>,
    @location(7) @interpolate(flat) b0: vec4<f32>,
    @location(8) @interpolate(flat) c0: vec4<f32>,
};

fn far_textured1_vertex(k: u32, i: InstanceIn) -> Out_far_textured1 {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    var base = select(far_base(m), m.diffuse, globals.flags.y == 0u);
    let l0 = far_light(0u, q.sphere.xyz, m);
    base += l0.ambient;
    return Out_far_textured1(q.clip, q.on_ray, q.sphere, vec4<f32>(base, m.shininess), q.axis_x, q.axis_y, q.axis_z, l0.l_kd_r, l0.h_kd_g, l0.ks_kd_b);
}

@vertex
fn vs_far_textured1(@builtin(vertex_index) k: u32, i: InstanceIn) -> Out_far_textured1 {
    return far_textured1_vertex(k, i);
}

@fragment
fn fs_far_textured1(f: Out_far_textured1) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    var c = f.base.xyz;
    c += far_term(r.normal, f.a0, f.b0, f.c0, f.base.w);
    let t = impostor_texel(r.normal, f.axis_x, f.axis_y, f.axis_z);
    return far_fragment(r, c, t);
}

struct Out_far_textured2 {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) base: vec4<f32>,
    @location(3) @interpolate(flat) axis_x: vec3<f32>,
    @location(4) @interpolate(flat) axis_y: vec3<f32>,
    @location(5) @interpolate(flat) axis_z: vec3<f32>,
    @location(6) @interpolate(flat) a0: vec4<f32>,
    @location(7) @interpolate(flat) b0: vec4<f32>,
    @location(8) @interpolate(flat) c0: vec4<f32>,
    @location(9) @interpolate(flat) a1: vec4<f32>,
    @location(10) @interpolate(flat) b1: vec4<f32>,
    @location(11) @interpolate(flat) c1: vec4<f32>,
};

fn far_textured2_vertex(k: u32, i: InstanceIn) -> Out_far_textured2 {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    var base = select(far_base(m), m.diffuse, globals.flags.y == 0u);
    let l0 = far_light(0u, q.sphere.xyz, m);
    base += l0.ambient;
    let l1 = far_light(1u, q.sphere.xyz, m);
    base += l1.ambient;
    return Out_far_textured2(q.clip, q.on_ray, q.sphere, vec4<f32>(base, m.shininess), q.axis_x, q.axis_y, q.axis_z, l0.l_kd_r, l0.h_kd_g, l0.ks_kd_b, l1.l_kd_r, l1.h_kd_g, l1.ks_kd_b);
}

@vertex
fn vs_far_textured2(@builtin(vertex_index) k: u32, i: InstanceIn) -> Out_far_textured2 {
    return far_textured2_vertex(k, i);
}

@fragment
fn fs_far_textured2(f: Out_far_textured2) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    var c = f.base.xyz;
    c += far_term(r.normal, f.a0, f.b0, f.c0, f.base.w);
    c += far_term(r.normal, f.a1, f.b1, f.c1, f.base.w);
    let t = impostor_texel(r.normal, f.axis_x, f.axis_y, f.axis_z);
    return far_fragment(r, c, t);
}
