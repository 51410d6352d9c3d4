// Sphere impostors without instancing: instance `k / 6` is read from a
// storage buffer (lavapipe runs its vertex pipeline once per instance of an
// instanced draw, which costs more than the two triangles themselves).
// Appended to impostor.wgsl.

@group(2) @binding(0) var<storage, read> impostor_instances: array<InstanceStore>;

@vertex
fn vs_impostor_pulled(@builtin(vertex_index) k: u32) -> ImpostorOut {
    return impostor_vertex(k, instance_from_store(impostor_instances[k / 6u]));
}

@vertex
fn vs_impostor_plain_pulled(@builtin(vertex_index) k: u32) -> PlainOut {
    return impostor_plain_vertex(k, instance_from_store(impostor_instances[k / 6u]));
}
