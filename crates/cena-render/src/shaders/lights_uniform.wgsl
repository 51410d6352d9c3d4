// The light list where it cannot: a uniform array of 170 lights, the most
// that fit the 16 KiB every adapter must allow a uniform binding
// (`shaders::UNIFORM_LIGHTS`, checked by a test).
@group(0) @binding(1) var<uniform> lights: array<Light, 170>;
