// Loads a GLB written by `cena export` with three.js's GLTFLoader, in Node,
// and checks what three.js built against what cena says the scene holds
// (`cena inspect SCENE --json` at t = 0 and t = 5):
//   - one three.js object per glTF node;
//   - one Mesh per scene instance, one geometry per model file, one
//     material per distinct (material, texture);
//   - the KHR_lights_punctual lights, by type;
//   - the perspective camera (fov, near, far, aspect);
//   - one clip per timed transform, with its channel count and duration;
//   - every mesh's world position, with all clips played by an
//     AnimationMixer at t = 0 and t = 5, against cena's instance positions.
//
// Node has no image decoder: images are stubbed (each one "loads" as an
// empty 1×1 image), which the output says; their bytes are still checked
// to be PNG or JPEG. The parse itself must succeed.
//
// usage: node check.mjs FILE.glb INSPECT_T0.json INSPECT_T5.json
// Exit status: 0 when everything matches, 1 otherwise, 2 on bad usage.
import { readFile } from "node:fs/promises";
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

const [file, at0, at5] = process.argv.slice(2);
if (!file || !at0 || !at5) {
  console.error("usage: check.mjs FILE.glb INSPECT_T0.json INSPECT_T5.json");
  process.exit(2);
}

// --- Node has no DOM: the globals GLTFLoader's image path reaches for. ---
let stubbedImages = 0;
globalThis.self ??= globalThis;
globalThis.document ??= {
  createElementNS(_ns, tag) {
    const listeners = {};
    const element = {
      tagName: tag,
      width: 1,
      height: 1,
      addEventListener(type, fn) {
        (listeners[type] ??= []).push(fn);
      },
      removeEventListener(type, fn) {
        listeners[type] = (listeners[type] ?? []).filter((f) => f !== fn);
      },
    };
    Object.defineProperty(element, "src", {
      set() {
        stubbedImages++;
        queueMicrotask(() => (listeners.load ?? []).forEach((f) => f.call(element, {})));
      },
    });
    return element;
  },
};

let failures = 0;
function check(ok, what, detail) {
  console.log(`  ${ok ? "ok  " : "FAIL"} ${what}${detail ? `: ${detail}` : ""}`);
  if (!ok) failures++;
}

const bytes = await readFile(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const cena0 = JSON.parse(await readFile(at0, "utf8"));
const cena5 = JSON.parse(await readFile(at5, "utf8"));

const gltf = await new Promise((resolve, reject) => {
  new GLTFLoader().parse(buffer, "", resolve, reject);
}).catch((e) => {
  console.log(`${file}: three.js r${THREE.REVISION} could not parse it: ${e?.message ?? e}`);
  process.exit(1);
});
const json = gltf.parser.json;
console.log(`${file}: parsed by three.js r${THREE.REVISION} GLTFLoader`);

// Nodes: every glTF node became an object.
const nodeIndices = new Set();
for (const [, assoc] of gltf.parser.associations) {
  if (assoc.nodes !== undefined) nodeIndices.add(assoc.nodes);
}
const nodeCount = (json.nodes ?? []).length;
check(nodeIndices.size === nodeCount, "nodes", `${nodeIndices.size} objects for ${nodeCount} glTF nodes`);

// Meshes, geometries, materials.
const meshes = [];
gltf.scene.traverse((o) => o.isMesh && meshes.push(o));
const instances = cena0.instances;
check(meshes.length === instances.length, "meshes", `${meshes.length} meshes for ${instances.length} cena instances`);
const geometries = new Set(meshes.map((m) => m.geometry));
const files = new Set(instances.map((i) => i.model));
check(geometries.size === files.size, "shared geometry", `${geometries.size} geometries for ${files.size} model files`);
const materials = new Set(meshes.map((m) => m.material));
const looks = new Set(instances.map((i) => JSON.stringify([i.material, i.texture])));
check(materials.size === looks.size, "materials", `${materials.size} materials for ${looks.size} distinct cena looks`);
const textured = meshes.filter((m) => m.material.map).length;
const wantTextured = instances.filter((i) => i.texture !== null).length;
check(textured === wantTextured, "textured meshes", `${textured} with a base-colour map, cena has ${wantTextured}`);

// Images: bytes are PNG or JPEG; their pixels were not decoded here.
for (const [k, image] of (json.images ?? []).entries()) {
  let kind = "not embedded";
  if (image.bufferView !== undefined) {
    const view = new Uint8Array(await gltf.parser.getDependency("bufferView", image.bufferView));
    const png = [0x89, 0x50, 0x4e, 0x47].every((b, i) => view[i] === b);
    const jpeg = view[0] === 0xff && view[1] === 0xd8 && view[2] === 0xff;
    kind = png ? "PNG" : jpeg ? "JPEG" : "unknown";
  }
  check(kind === "PNG" || kind === "JPEG", `image ${k} (${image.name ?? ""})`, `${kind} bytes, ${image.mimeType}`);
}
if (stubbedImages > 0) {
  console.log(`  note ${stubbedImages} image load(s) stubbed: Node has no image decoder, so pixels were not decoded`);
}

// Lights: cena's enabled lights, a spot of 90° or more written as a point light.
const lightKind = (l) => (l.type === "spot" && l.cutoff < 90 ? "SpotLight" : l.type === "directional" ? "DirectionalLight" : "PointLight");
const want = {};
for (const l of cena0.lights.filter((l) => l.enabled !== false)) want[lightKind(l)] = (want[lightKind(l)] ?? 0) + 1;
const got = {};
gltf.scene.traverse((o) => o.isLight && (got[o.type] = (got[o.type] ?? 0) + 1));
const sortKeys = (o) => JSON.stringify(Object.fromEntries(Object.entries(o).sort()));
check(sortKeys(got) === sortKeys(want), "lights", `three.js ${sortKeys(got)}, cena ${sortKeys(want)}`);

// Camera.
const cam = gltf.cameras[0];
const c = cena0.camera;
const aspect = cena0.window.width / cena0.window.height;
const camOk =
  gltf.cameras.length === 1 &&
  cam.isPerspectiveCamera &&
  Math.abs(cam.fov - c.fov) < 1e-3 &&
  Math.abs(cam.near - c.near) < 1e-6 &&
  Math.abs(cam.far - c.far) < 1e-3 &&
  Math.abs(cam.aspect - aspect) < 1e-6;
check(camOk, "camera", cam ? `fov ${cam.fov.toFixed(4)} near ${cam.near} far ${cam.far} aspect ${cam.aspect.toFixed(4)}; cena fov ${c.fov} near ${c.near} far ${c.far} aspect ${aspect.toFixed(4)}` : "none");

// Animations: one clip per timed transform; rotate → 1 channel,
// Catmull-Rom → 1, plus 1 with align; the clip lasts one period (compared
// to 1e-6 relative: glTF stores the key times as 32-bit floats).
const byShape = (a, b) => a.channels - b.channels || a.duration - b.duration;
const wantClips = cena0.animations
  .map((a) => ({ channels: a.transform === "translate" && a.align ? 2 : 1, duration: Number(a.period) }))
  .sort(byShape);
const gotClips = gltf.animations.map((c) => ({ channels: c.tracks.length, duration: c.duration })).sort(byShape);
const clipsDiffer = (a, b) =>
  !b || a.channels !== b.channels || Math.abs(a.duration - b.duration) > 1e-6 * Math.max(1, a.duration);
const firstDiff = wantClips.findIndex((w, i) => clipsDiffer(w, gotClips[i]));
const clipsOk = wantClips.length === gotClips.length && firstDiff < 0;
const shape = (c) => (c ? `${c.channels} channel(s) over ${c.duration} s` : "none");
check(clipsOk, "animations", `${gotClips.length} clips for ${wantClips.length} timed transforms` +
  (firstDiff >= 0 ? `; first difference: cena ${shape(wantClips[firstDiff])}, three.js ${shape(gotClips[firstDiff])}` : ""));
const longest = gotClips.reduce((m, c) => Math.max(m, c.duration), 0);
console.log(`       channels: ${gotClips.reduce((n, c) => n + c.channels, 0)}, longest clip ${longest.toFixed(2)} s`);

// Positions at t = 0 and t = 5, every clip playing (each loops on its own).
const mixer = new THREE.AnimationMixer(gltf.scene);
for (const clip of gltf.animations) mixer.clipAction(clip).play();
for (const [t, cena] of [[0, cena0], [5, cena5]]) {
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  const want = cena.instances.map((i) => new THREE.Vector3(i.world[12], i.world[13], i.world[14]));
  const extent = Math.max(1, ...want.map((p) => p.length()));
  const tolerance = 1e-3 * extent;
  let worst = 0;
  let worstAt = -1;
  const n = Math.min(meshes.length, want.length);
  for (let k = 0; k < n; k++) {
    const d = meshes[k].getWorldPosition(new THREE.Vector3()).distanceTo(want[k]);
    if (d > worst) [worst, worstAt] = [d, k];
  }
  // Show one animated instance: the first whose position changes over time.
  const moves = (i, k) => k < n && i.world.slice(12, 15).some((v, j) => Math.abs(v - cena0.instances[k].world[12 + j]) > 1e-3);
  let shown = cena5.instances.findIndex((i, k) => i.group && moves(i, k));
  if (shown < 0) shown = cena5.instances.findIndex(moves);
  const s = shown >= 0 ? shown : 0;
  const fmt = (v) => `(${v.x.toFixed(4)}, ${v.y.toFixed(4)}, ${v.z.toFixed(4)})`;
  const mine = meshes[s] ? fmt(meshes[s].getWorldPosition(new THREE.Vector3())) : "-";
  console.log(`  t=${t}: '${cena.instances[s]?.group ?? ""}' three.js ${mine}, cena ${want[s] ? fmt(want[s]) : "-"}`);
  check(n > 0 && worst <= tolerance, `world positions at t=${t}`,
    `largest difference ${worst.toExponential(2)} (instance ${worstAt}) over ${n} meshes, tolerance ${tolerance.toExponential(2)}`);
}

console.log(failures === 0 ? `${file}: three.js agrees with cena` : `${file}: ${failures} check(s) failed`);
process.exit(failures === 0 ? 0 : 1);
