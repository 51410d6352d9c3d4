// Sphere impostors lit from afar: where every light is directional or a
// point light many radii away (impostor.rs, `FarLights`), the direction to
// each light and its attenuation hardly change over the sphere, so the
// vertex stage evaluates them once at the centre and passes per light the
// diffuse and specular colours already attenuated and multiplied by the
// material. Each fragment is left with a dot product per light (and the
// specular power where the group has any specular), instead of the whole
// `light_contribution`: on a software rasteriser that was most of an
// impostor's cost. GL's non-local viewer makes the half vector depend on
// the light direction only, so it is per sphere too.
//
// Appended to impostor.wgsl. The path is taken for at most FAR_LIGHTS
// lights (`LIGHT_COUNT` is specialised to the frame's count).

const FAR_LIGHTS: u32 = 2u;

// False when no instance of the group has a specular colour: the power is
// then left out.
override IMPOSTOR_SPECULAR: bool = true;

struct FarOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) on_ray: vec3<f32>,
    @location(1) @interpolate(flat) sphere: vec4<f32>,
    @location(2) @interpolate(flat) axis_x: vec3<f32>,
    @location(3) @interpolate(flat) axis_y: vec3<f32>,
    @location(4) @interpolate(flat) axis_z: vec3<f32>,
    // rgb: emissive, global and every light's ambient; w: shininess.
    @location(5) @interpolate(flat) base: vec4<f32>,
    // Per light: unit direction to it, half vector, attenuated diffuse and
    // specular colours times the material's.
    @location(6) @interpolate(flat) l0: vec3<f32>,
    @location(7) @interpolate(flat) h0: vec3<f32>,
    @location(8) @interpolate(flat) kd0: vec3<f32>,
    @location(9) @interpolate(flat) ks0: vec3<f32>,
    @location(10) @interpolate(flat) l1: vec3<f32>,
    @location(11) @interpolate(flat) h1: vec3<f32>,
    @location(12) @interpolate(flat) kd1: vec3<f32>,
    @location(13) @interpolate(flat) ks1: vec3<f32>,
};

// One light as seen from the sphere's centre `c`.
struct FarLight {
    l: vec3<f32>,
    h: vec3<f32>,
    kd: vec3<f32>,
    ks: vec3<f32>,
    ambient: vec3<f32>,
};

fn far_light(j: u32, c: vec3<f32>, m: Material) -> FarLight {
    if j >= far_light_count() {
        return FarLight(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
    }
    let light = lights[j];
    let directional = light.position.w == 0.0;
    let d = light.position.xyz - c;
    let l = safe_normalize(select(d, light.position.xyz, directional));
    let dist = length(d);
    let a = light.attenuation;
    let att = select(1.0 / max(a.x + a.y * dist + a.z * dist * dist, 1e-20), 1.0, directional);
    return FarLight(
        l,
        safe_normalize(l + vec3<f32>(0.0, 0.0, 1.0)),
        att * light.diffuse.xyz * m.diffuse,
        att * light.specular.xyz * m.specular,
        att * light.ambient.xyz * m.ambient,
    );
}

// The lights this pipeline evaluates: the specialised count, none when
// lighting is off.
fn far_light_count() -> u32 {
    if globals.flags.y == 0u {
        return 0u;
    }
    return min(LIGHT_COUNT, FAR_LIGHTS);
}

fn impostor_far_vertex(k: u32, i: InstanceIn) -> FarOut {
    let q = impostor_quad(k, i);
    let m = material(i);
    let c = q.sphere.xyz;
    let a = far_light(0u, c, m);
    let b = far_light(1u, c, m);
    var base = m.diffuse;
    if globals.flags.y != 0u {
        base = m.emissive + globals.global_ambient.xyz * m.ambient + a.ambient + b.ambient;
    }
    return FarOut(
        q.clip, q.on_ray, q.sphere, q.axis_x, q.axis_y, q.axis_z,
        vec4<f32>(base, m.shininess),
        a.l, a.h, a.kd, a.ks,
        b.l, b.h, b.kd, b.ks,
    );
}

@vertex
fn vs_impostor_far(@builtin(vertex_index) k: u32, i: InstanceIn) -> FarOut {
    return impostor_far_vertex(k, i);
}

// What one light adds at normal `n`, as `light_contribution` without its
// ambient term (in `base`).
fn far_term(n: vec3<f32>, l: vec3<f32>, h: vec3<f32>, kd: vec3<f32>, ks: vec3<f32>, shininess: f32) -> vec3<f32> {
    let n_dot_l = dot(n, l);
    var lit = kd * n_dot_l;
    if IMPOSTOR_SPECULAR {
        lit += ks * gl_pow(max(dot(n, h), 0.0), shininess);
    }
    return select(vec3<f32>(0.0), lit, n_dot_l > 0.0);
}

@fragment
fn fs_impostor_far(f: FarOut) -> ImpostorFragment {
    let r = ray_hit(f.on_ray, f.sphere);
    let t = impostor_texel(r.normal, f.axis_x, f.axis_y, f.axis_z);
    var c = f.base.xyz;
    if LIGHT_COUNT >= 1u {
        c += far_term(r.normal, f.l0, f.h0, f.kd0, f.ks0, f.base.w);
    }
    if LIGHT_COUNT >= 2u {
        c += far_term(r.normal, f.l1, f.h1, f.kd1, f.ks1, f.base.w);
    }
    let depth = impostor_depth(r.point);
    if !r.hit {
        discard;
    }
    return ImpostorFragment(vec4<f32>(clamp(c, vec3<f32>(0.0), vec3<f32>(1.0)) * t, 1.0), depth);
}
