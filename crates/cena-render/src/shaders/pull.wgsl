// Vertex pulling: many instances of a small mesh in one indexed draw with
// no instancing. Software Vulkan (lavapipe) runs its vertex pipeline once per
// instance of an instanced draw; here the merged index buffer holds one copy
// of the mesh's indices per instance, copy `j` offset by `j × n` (n = the
// mesh's vertex count), and the draw's base vertex adds the chunk's first
// instance. So vertex index `k` is vertex `k % n` of instance `k / n`, both
// read from storage buffers and lit exactly as the instanced path lights
// them (`to_eye`, `shade`, `material` from lit.wgsl). Indexed, so the
// driver's vertex cache still shades a shared vertex once.

@group(2) @binding(0) var<storage, read> pull_instances: array<InstanceStore>;
// Two vec4 per vertex: (px, py, pz, nx), (ny, nz, u, v), as `cena_mesh::Vertex`.
@group(2) @binding(1) var<storage, read> pull_vertices: array<vec4<f32>>;

// Vertex `k % n` of the mesh, as the vertex stage would have fetched it.
fn pull_vertex(k: u32) -> VertexIn {
    let n = arrayLength(&pull_vertices) / 2u;
    let j = k % n;
    let a = pull_vertices[2u * j];
    let b = pull_vertices[2u * j + 1u];
    return VertexIn(a.xyz, vec3<f32>(a.w, b.x, b.y), b.zw);
}

// Instance `k / n`, as the instanced attributes would have given it.
fn pull_instance(k: u32) -> InstanceIn {
    let n = arrayLength(&pull_vertices) / 2u;
    return instance_from_store(pull_instances[k / n]);
}
@vertex
fn vs_pull_gouraud(@builtin(vertex_index) k: u32) -> GouraudOut {
    let v = pull_vertex(k);
    let i = pull_instance(k);
    let e = to_eye(v, i);
    return GouraudOut(e.clip, shade(e.p, e.n, material(i)), v.uv);
}

@vertex
fn vs_pull_phong(@builtin(vertex_index) k: u32) -> PhongOut {
    let v = pull_vertex(k);
    let i = pull_instance(k);
    let e = to_eye(v, i);
    return PhongOut(e.clip, e.p, e.n, v.uv, i.diffuse, i.ambient, i.specular, i.emissive);
}
