// Sphere impostors without instancing: instance `k / 6` is read from a
// storage buffer (lavapipe runs its vertex pipeline once per instance of an
// instanced draw, which costs more than the two triangles themselves).
// Appended to impostor.wgsl.

struct ImpostorStore {
    m0: vec4<f32>,
    m1: vec4<f32>,
    m2: vec4<f32>,
    m3: vec4<f32>,
    n0: vec4<f32>,
    n1: vec4<f32>,
    n2: vec4<f32>,
    diffuse: vec4<f32>,
    ambient: vec4<f32>,
    specular: vec4<f32>,
    emissive: vec4<f32>,
};

@group(2) @binding(0) var<storage, read> impostor_instances: array<ImpostorStore>;

@vertex
fn vs_impostor_pulled(@builtin(vertex_index) k: u32) -> ImpostorOut {
    let s = impostor_instances[k / 6u];
    let i = InstanceIn(
        s.m0, s.m1, s.m2, s.m3, s.n0, s.n1, s.n2,
        s.diffuse, s.ambient, s.specular, s.emissive,
    );
    return impostor_vertex(k, i);
}
