// OpenGL 1.x fixed-function lighting, evaluated in eye space with a
// non-local viewer (GL_LIGHT_MODEL_LOCAL_VIEWER = false, GL's default).

struct Light {
    position: vec4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    spot: vec4<f32>,
    attenuation: vec4<f32>,
};

//LIGHTS_DECL

struct Material {
    diffuse: vec3<f32>,
    ambient: vec3<f32>,
    specular: vec3<f32>,
    emissive: vec3<f32>,
    shininess: f32,
};

// GL defines x^0 = 1 (even for x = 0) and clamps the base at 0.
fn gl_pow(x: f32, e: f32) -> f32 {
    if e == 0.0 {
        return 1.0;
    }
    if x <= 0.0 {
        return 0.0;
    }
    return pow(x, e);
}

fn light_contribution(light: Light, p: vec3<f32>, n: vec3<f32>, m: Material) -> vec3<f32> {
    var l: vec3<f32>;
    var attenuation = 1.0;
    if light.position.w == 0.0 {
        l = safe_normalize(light.position.xyz);
    } else {
        let d = light.position.xyz - p;
        let dist = length(d);
        l = safe_normalize(d);
        let a = light.attenuation;
        attenuation = 1.0 / max(a.x + a.y * dist + a.z * dist * dist, 1e-20);
    }
    var spot = 1.0;
    if light.spot.w >= -1.0 {
        let cos_angle = dot(-l, light.spot.xyz);
        if cos_angle < light.spot.w {
            spot = 0.0;
        } else {
            spot = gl_pow(cos_angle, light.attenuation.w);
        }
    }
    var c = light.ambient.xyz * m.ambient;
    let n_dot_l = dot(n, l);
    if n_dot_l > 0.0 {
        c += light.diffuse.xyz * m.diffuse * n_dot_l;
        let h = safe_normalize(l + vec3<f32>(0.0, 0.0, 1.0));
        c += light.specular.xyz * m.specular * gl_pow(max(dot(n, h), 0.0), m.shininess);
    }
    return attenuation * spot * c;
}

// The lit colour, clamped as GL clamps the vertex colour.
fn shade(p: vec3<f32>, n: vec3<f32>, m: Material) -> vec3<f32> {
    if globals.flags.y == 0u {
        return m.diffuse;
    }
    var c = m.emissive + globals.global_ambient.xyz * m.ambient;
    let count = globals.flags.x;
    for (var i = 0u; i < count; i++) {
        c += light_contribution(lights[i], p, n, m);
    }
    return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
}
