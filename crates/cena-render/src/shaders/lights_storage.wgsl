// The light list where the vertex stage can read storage buffers: as long
// as the scene needs.
@group(0) @binding(1) var<storage, read> lights: array<Light>;
