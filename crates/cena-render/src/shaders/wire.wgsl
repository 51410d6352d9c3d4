// Wireframe: white edges of front-facing triangles, no lighting. Either the
// rasteriser draws lines (PolygonMode::Line) or, where it cannot, the edges
// are found from barycentric coordinates on an expanded triangle list.

@vertex
fn vs_wire(v: VertexIn, i: InstanceIn) -> @builtin(position) vec4<f32> {
    return globals.view_proj * (model_matrix(i) * vec4<f32>(v.position, 1.0));
}

@fragment
fn fs_white() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0);
}

struct BaryIn {
    @location(0) position: vec3<f32>,
    @location(1) bary: vec3<f32>,
};

struct BaryOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) bary: vec3<f32>,
};

@vertex
fn vs_bary(v: BaryIn, i: InstanceIn) -> BaryOut {
    let clip = globals.view_proj * (model_matrix(i) * vec4<f32>(v.position, 1.0));
    return BaryOut(clip, v.bary);
}

// Keeps pixels whose centre is within 0.7 px of an edge: an edge shared by
// two triangles comes out one to two pixels wide, and a silhouette edge (whose
// other side is culled) still has no gaps.
@fragment
fn fs_bary(f: BaryOut) -> @location(0) vec4<f32> {
    let gx = dpdx(f.bary);
    let gy = dpdy(f.bary);
    let px = f.bary / max(sqrt(gx * gx + gy * gy), vec3<f32>(1e-12));
    if min(px.x, min(px.y, px.z)) > 0.7 {
        discard;
    }
    return vec4<f32>(1.0);
}
