// Sphere impostors lit from afar: where every light is directional or a
// point light many radii away (impostor_far.rs, `FarLights`), the direction
// to each light and its attenuation hardly change over the sphere, so the
// vertex stage evaluates them once at the centre and passes per light the
// diffuse and specular colours already attenuated and multiplied by the
// material. Each fragment is left with a dot product per light (and the
// specular power where the group has any specular), instead of the whole
// `light_contribution`: on a software rasteriser that was most of an
// impostor's cost. GL's non-local viewer makes the half vector depend on
// the light direction only, so it is per sphere too.
//
// Appended to impostor.wgsl; the entry points, one pair per (textured,
// light count) with only the varyings that variant reads, are in
// impostor_far_variants.wgsl (varyings cost a software rasteriser per
// triangle and per pixel block, read or not).

// False when no instance of the group has a specular colour: the power is
// then left out.
override IMPOSTOR_SPECULAR: bool = true;

// One light as seen from the sphere's centre `c`, packed as the varyings
// carry it: xyz the unit direction to the light, the half vector and the
// attenuated specular colour times the material's; w of the three the
// attenuated diffuse colour times the material's.
struct FarLight {
    l_kd_r: vec4<f32>,
    h_kd_g: vec4<f32>,
    ks_kd_b: vec4<f32>,
    ambient: vec3<f32>,
};

fn far_light(j: u32, c: vec3<f32>, m: Material) -> FarLight {
    let light = lights[j];
    let at = light_at(light, c);
    let l = at.l;
    let att = at.attenuation;
    let kd = att * light.diffuse.xyz * m.diffuse;
    return FarLight(
        vec4<f32>(l, kd.r),
        vec4<f32>(safe_normalize(l + vec3<f32>(0.0, 0.0, 1.0)), kd.g),
        vec4<f32>(att * light.specular.xyz * m.specular, kd.b),
        att * light.ambient.xyz * m.ambient,
    );
}

// The unlit part: emissive and global ambient (every light's ambient is
// added by the generated vertex stage).
fn far_base(m: Material) -> vec3<f32> {
    return m.emissive + globals.global_ambient.xyz * m.ambient;
}

// What one packed light adds at normal `n`, as `light_contribution`
// without its ambient term.
fn far_term(n: vec3<f32>, a: vec4<f32>, b: vec4<f32>, c: vec4<f32>, shininess: f32) -> vec3<f32> {
    let n_dot_l = dot(n, a.xyz);
    var lit = vec3<f32>(a.w, b.w, c.w) * n_dot_l;
    if IMPOSTOR_SPECULAR {
        lit += c.xyz * gl_pow(max(dot(n, b.xyz), 0.0), shininess);
    }
    return select(vec3<f32>(0.0), lit, n_dot_l > 0.0);
}

fn far_fragment(r: RayHit, colour: vec3<f32>, texel: vec3<f32>) -> ImpostorFragment {
    let depth = impostor_depth(r.point);
    if !r.hit {
        discard;
    }
    return ImpostorFragment(vec4<f32>(clamp(colour, vec3<f32>(0.0), vec3<f32>(1.0)) * texel, 1.0), depth);
}
