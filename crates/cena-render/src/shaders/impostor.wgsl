// Sphere impostors: a generator sphere that covers a few pixels is drawn as
// one camera-facing triangle, and each fragment intersects its eye ray with
// the exact sphere (position, normal, depth and, for textured models, the
// generator's texture coordinates), then lights the hit point per pixel
// with the mesh path's own `shade`. One triangle instead of dozens; see
// impostor.rs for when it is chosen. Everything is in eye space, so a
// fragment does no matrix products but the depth's.
//
// Appended to the lit module (common.wgsl, lighting.wgsl, lit.wgsl).


struct ImpostorOut {
    @builtin(position) clip: vec4<f32>,
    // The triangle's corner in eye space; interpolated, it lies on the
    // fragment's eye ray (the eye is the origin).
    @location(0) on_ray: vec3<f32>,
    // xyz eye-space centre, w radius.
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    // The object's axes in eye space, unit length: eye to object is their
    // transpose.
    @location(2) @interpolate(flat) axis_x: vec3<f32>,
    @location(3) @interpolate(flat) axis_y: vec3<f32>,
    @location(4) @interpolate(flat) axis_z: vec3<f32>,
    @location(5) @interpolate(flat) diffuse: vec4<f32>,
    @location(6) @interpolate(flat) ambient: vec4<f32>,
    @location(7) @interpolate(flat) specular: vec4<f32>,
    @location(8) @interpolate(flat) emissive: vec4<f32>,
};

// One corner of an impostor's triangle, before anything is lit.
struct Corner {
    clip: vec4<f32>,
    on_ray: vec3<f32>,
    sphere: vec4<f32>,
    axis_x: vec3<f32>,
    axis_y: vec3<f32>,
    axis_z: vec3<f32>,
};

// Corner `k % 3` of the triangle of instance `i`. Its sphere is centred at the
// object's origin; the renderer puts the object-space radius in the unused
// w of the diffuse colour of impostor instances.
fn impostor_corner(k: u32, i: InstanceIn) -> Corner {
    let m = model_matrix(i);
    let scale = length(m[0].xyz);
    let radius = i.diffuse.w * scale;
    let centre = (globals.view * m[3]).xyz;
    let d = length(centre);
    let dir = centre / d;
    var helper = vec3<f32>(0.0, 1.0, 0.0);
    if abs(dir.y) > 0.9 {
        helper = vec3<f32>(1.0, 0.0, 0.0);
    }
    let u = normalize(cross(dir, helper));
    let v = cross(u, dir);
    // The cone of eye rays tangent to the sphere cuts the plane through its
    // centre in a circle of this radius.
    let h = radius * d / sqrt(max(d * d - radius * radius, 1e-12));
    // The equilateral triangle round that circle, its corners 2h from the
    // centre. One triangle rather than a quad's two: on a software
    // rasteriser a small sphere's cost is mostly per triangle (set-up,
    // binning, a fragment call per 4x4 block it touches) and per vertex, not
    // per pixel; its third more area costs less than the second triangle.
    let corner = k % 3u;
    var sx = 0.0;
    var sy = 2.0;
    if corner == 1u {
        sx = -1.7320508;
        sy = -1.0;
    }
    if corner == 2u {
        sx = 1.7320508;
        sy = -1.0;
    }
    let p = centre + h * (sx * u + sy * v);
    let to_eye = globals.view * (m * (1.0 / scale));
    return Corner(
        globals.proj * vec4<f32>(p, 1.0),
        p,
        vec4<f32>(centre, radius),
        to_eye[0].xyz,
        to_eye[1].xyz,
        to_eye[2].xyz,
    );
}

// The instance's material as an impostor's unit normals need it. Under the
// raw normal rule a sphere scaled by s has normals 1/s long, which scales
// N·L by 1/s and (N·H)^e by (1/s)^e: folded into the diffuse and specular
// colours, so the fragment lights with its exact unit normal.
fn impostor_material(i: InstanceIn) -> Material {
    let m = material(i);
    let k = select(1.0, 1.0 / length(i.m0.xyz), globals.flags.z == NORMALS_RAW);
    return Material(m.diffuse * k, m.ambient, m.specular * gl_pow(k, m.shininess), m.emissive, m.shininess);
}

// `impostor_material` packed back into the instance's colour slots (the
// diffuse's w, the object radius, and the specular's w, the shininess, kept).
fn impostor_diffuse(i: InstanceIn, m: Material) -> vec4<f32> {
    return vec4<f32>(m.diffuse, i.diffuse.w);
}

fn impostor_specular(i: InstanceIn, m: Material) -> vec4<f32> {
    return vec4<f32>(m.specular, i.specular.w);
}

fn impostor_vertex(k: u32, i: InstanceIn) -> ImpostorOut {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    return ImpostorOut(
        q.clip, q.on_ray, q.sphere, q.axis_x, q.axis_y, q.axis_z,
        impostor_diffuse(i, m), i.ambient, impostor_specular(i, m), i.emissive,
    );
}

@vertex
fn vs_impostor(@builtin(vertex_index) k: u32, i: InstanceIn) -> ImpostorOut {
    return impostor_vertex(k, i);
}

struct ImpostorFragment {
    @location(0) color: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

const TAU: f32 = 6.283185307179586;
const PI: f32 = 3.141592653589793;

// The generator's equirectangular mapping of an object-space direction:
// u = 0 at +Z turning towards +X, v = 0 at the south pole.
fn sphere_uv(o: vec3<f32>) -> vec2<f32> {
    return vec2<f32>(
        fract(atan2(o.x, o.z) / TAU + 1.0),
        1.0 - acos(clamp(o.y, -1.0, 1.0)) / PI,
    );
}

// Where a fragment's eye ray meets the sphere, its unit normal there, and
// whether it meets it at all (`hit` is false for the triangle's corners).
struct RayHit {
    point: vec3<f32>,
    normal: vec3<f32>,
    hit: bool,
};

fn ray_hit(on_ray: vec3<f32>, sphere: vec4<f32>) -> RayHit {
    let ray = normalize(on_ray);
    let centre = sphere.xyz;
    let radius = sphere.w;
    // Distance along the ray to the point nearest the centre, and the
    // squared miss distance: well conditioned however far the sphere is.
    let along = dot(ray, centre);
    let miss = centre - along * ray;
    let inside = radius * radius - dot(miss, miss);
    // Everything runs for every fragment (derivatives need uniform control
    // flow); a ray that misses takes its nearest point and is discarded.
    let point = (along - sqrt(max(inside, 0.0))) * ray;
    return RayHit(point, (point - centre) / radius, inside >= 0.0);
}

// The model texture at the generator's coordinates of eye-space normal `n`
// (untextured models use entry points without it).
fn impostor_texel(n: vec3<f32>, axis_x: vec3<f32>, axis_y: vec3<f32>, axis_z: vec3<f32>) -> vec3<f32> {
    let uv = sphere_uv(vec3<f32>(dot(axis_x, n), dot(axis_y, n), dot(axis_z, n)));
    // u jumps by 1 across the seam; keep the mip choice smooth there.
    var dx = dpdx(uv);
    var dy = dpdy(uv);
    dx.x -= round(dx.x);
    dy.x -= round(dy.x);
    return textureSampleGrad(
        model_texture,
        model_sampler,
        vec2<f32>(uv.x, 1.0 - uv.y),
        vec2<f32>(dx.x, -dx.y),
        vec2<f32>(dy.x, -dy.y),
    ).rgb;
}

fn impostor_depth(hit: vec3<f32>) -> f32 {
    let p = globals.proj;
    return (p[2].z * hit.z + p[3].z) / (p[2].w * hit.z + p[3].w);
}

@fragment
fn fs_impostor(f: ImpostorOut) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    let t = impostor_texel(r.normal, f.axis_x, f.axis_y, f.axis_z);
    let m = Material(f.diffuse.xyz, f.ambient.xyz, f.specular.xyz, f.emissive.xyz, f.specular.w);
    let c = shade(r.point, safe_normalize(r.normal), m);
    let depth = impostor_depth(r.point);
    if !r.hit {
        discard;
    }
    return ImpostorFragment(vec4<f32>(c * t, 1.0), depth);
}

// The same for untextured models, without the texture axes: a varying
// costs a software rasteriser whether it is read or not.
struct PlainOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) diffuse: vec4<f32>,
    @location(3) @interpolate(flat) ambient: vec4<f32>,
    @location(4) @interpolate(flat) specular: vec4<f32>,
    @location(5) @interpolate(flat) emissive: vec4<f32>,
};

fn impostor_plain_vertex(k: u32, i: InstanceIn) -> PlainOut {
    let q = impostor_corner(k, i);
    let m = impostor_material(i);
    return PlainOut(
        q.clip, q.on_ray, q.sphere, impostor_diffuse(i, m), i.ambient, impostor_specular(i, m),
        i.emissive,
    );
}

@vertex
fn vs_impostor_plain(@builtin(vertex_index) k: u32, i: InstanceIn) -> PlainOut {
    return impostor_plain_vertex(k, i);
}

@fragment
fn fs_impostor_plain(f: PlainOut) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    let m = Material(f.diffuse.xyz, f.ambient.xyz, f.specular.xyz, f.emissive.xyz, f.specular.w);
    let c = shade(r.point, safe_normalize(r.normal), m);
    let depth = impostor_depth(r.point);
    if !r.hit {
        discard;
    }
    return ImpostorFragment(vec4<f32>(c, 1.0), depth);
}
