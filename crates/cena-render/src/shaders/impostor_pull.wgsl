// Sphere impostors without instancing: instance `k / 6` is read from a
// storage buffer (lavapipe runs its vertex pipeline once per instance of an
// instanced draw, which costs more than the two triangles themselves).
// Appended to impostor.wgsl.

@group(2) @binding(0) var<storage, read> impostor_instances: array<InstanceStore>;

@vertex
fn vs_impostor_pulled(@builtin(vertex_index) k: u32) -> ImpostorOut {
    return impostor_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}

@vertex
fn vs_impostor_plain_pulled(@builtin(vertex_index) k: u32) -> PlainOut {
    return impostor_plain_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}

// The far-lit variants (impostor_far_variants.wgsl), their instances read
// the same way.

@vertex
fn vs_far_plain0_pulled(@builtin(vertex_index) k: u32) -> Out_far_plain0 {
    return far_plain0_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}

@vertex
fn vs_far_plain1_pulled(@builtin(vertex_index) k: u32) -> Out_far_plain1 {
    return far_plain1_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}

@vertex
fn vs_far_plain2_pulled(@builtin(vertex_index) k: u32) -> Out_far_plain2 {
    return far_plain2_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}

@vertex
fn vs_far_textured0_pulled(@builtin(vertex_index) k: u32) -> Out_far_textured0 {
    return far_textured0_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}

@vertex
fn vs_far_textured1_pulled(@builtin(vertex_index) k: u32) -> Out_far_textured1 {
    return far_textured1_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}

@vertex
fn vs_far_textured2_pulled(@builtin(vertex_index) k: u32) -> Out_far_textured2 {
    return far_textured2_vertex(k, instance_from_store(impostor_instances[k / 3u]));
}
