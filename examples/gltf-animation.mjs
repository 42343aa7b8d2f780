// A glTF animation export: an object moves along a spline at constant speed (keys sampled by arc length) while it
// turns (a rotation track of unit quaternions) and pulses (a scale track); the clip is written as a .glb that
// three.js, Blender or any glTF viewer plays, then read back to check it.
// Run: npm run build:lib && node examples/gltf-animation.mjs [out.glb]
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { Clip, exportGLTF, HermiteSpline, importGLTF, KeyframeTrack } from 'hermite';

const path = HermiteSpline.interpolate(
  [
    [0, 0, 0],
    [2, 1, 0],
    [4, 0, 1],
    [6, 1, 1],
  ],
  { method: 'catmull-rom', alpha: 0.5 },
);
const seconds = 3;
const keys = 31;
const positions = path.sampleByLength(keys); // constant speed: equal arc length between keys
const times = Array.from({ length: keys }, (_, j) => (seconds * j) / (keys - 1));
const translation = new KeyframeTrack({
  times,
  values: Array.from({ length: keys }, (_, j) => Array.from(positions.subarray(3 * j, 3 * j + 3))),
});
const half = (a) => [0, 0, Math.sin(a / 2), Math.cos(a / 2)]; // a turn by a about z, as a unit quaternion
const rotation = new KeyframeTrack({
  times: [0, 1.5, 3],
  values: [half(0), half(Math.PI / 2), half(Math.PI)],
  kind: 'rotation',
});
const scale = new KeyframeTrack({
  times: [0, 1.5, 3],
  values: [
    [1, 1, 1],
    [1.5, 1.5, 1.5],
    [1, 1, 1],
  ],
});
const clip = new Clip({
  name: 'along-the-path',
  tracks: { 'box/translation': translation, 'box/rotation': rotation, 'box/scale': scale },
});
const glb = exportGLTF(clip); // Uint8Array, a binary glTF
if (process.argv[2]) writeFileSync(process.argv[2], glb);

const back = importGLTF(glb);
const p = back.tracks.get('box/translation').value(1.5);
const q = translation.value(1.5);
assert.ok(Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) < 1e-5); // float32 in the file
console.log(`clip '${back.name}': ${back.tracks.size} tracks over ${back.duration} s, ${glb.length} bytes of GLB`);
console.log(`at 1.5 s the box is at (${Array.from(p, (x) => x.toFixed(4))})`);
