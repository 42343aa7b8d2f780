// A three.js scene fed by the library: a tube swept along a 3-D spline (`sweep`), with rotation-minimizing frames
// (`rotationMinimizingFrames`) drawn as short normal lines. Geometry only, so it runs headless in Node; in a page,
// add a WebGLRenderer and render `scene` with `camera`.
// Run: npm run build:lib && node examples/three-sweep.mjs
import assert from 'node:assert/strict';
import { HermiteSpline, rotationMinimizingFrames, sweep } from 'hermite';
import * as THREE from 'three';

const path = HermiteSpline.interpolate(
  [
    [0, 0, 0],
    [1, 1, 0.5],
    [2, 0, 1],
    [3, -1, 1.5],
    [4, 0, 2],
  ],
  { method: 'catmull-rom', alpha: 0.5 },
);
const circle = HermiteSpline.interpolate(
  [
    [0.15, 0],
    [0, 0.15],
    [-0.15, 0],
    [0, -0.15],
  ],
  { method: 'natural', closed: true },
);
const mesh = sweep(circle, path, { samples: 64, caps: true });

const geometry = new THREE.BufferGeometry();
geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
geometry.setAttribute('normal', new THREE.BufferAttribute(mesh.normals, 3));
geometry.setAttribute('uv', new THREE.BufferAttribute(mesh.uvs, 2));
geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
geometry.computeBoundingBox();

// Frames at 20 parameters: a line from each point along its normal.
const [u0, uN] = path.domain;
const us = Array.from({ length: 20 }, (_, j) => u0 + ((uN - u0) * j) / 19);
const frames = rotationMinimizingFrames(path, us);
const segments = [];
for (let j = 0; j < us.length; j++) {
  const p = path.point(us[j]);
  const n = frames.normals.subarray(3 * j, 3 * j + 3);
  segments.push(p[0], p[1], p[2], p[0] + 0.4 * n[0], p[1] + 0.4 * n[1], p[2] + 0.4 * n[2]);
}
const normals = new THREE.BufferGeometry();
normals.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));

const scene = new THREE.Scene();
scene.add(new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0x4682b4 })));
scene.add(new THREE.LineSegments(normals, new THREE.LineBasicMaterial({ color: 0xff8800 })));
scene.add(new THREE.DirectionalLight(0xffffff, 2));
const camera = new THREE.PerspectiveCamera(45, 16 / 9, 0.1, 100);
camera.position.set(2, -4, 5);
camera.lookAt(2, 0, 1);

// Each frame is orthonormal and its tangent follows the curve.
for (let j = 0; j < us.length; j++) {
  const t = new THREE.Vector3().fromArray(frames.tangents, 3 * j);
  const n = new THREE.Vector3().fromArray(frames.normals, 3 * j);
  assert.ok(Math.abs(t.length() - 1) < 1e-12 && Math.abs(n.length() - 1) < 1e-12 && Math.abs(t.dot(n)) < 1e-12);
}
const box = geometry.boundingBox;
console.log(`tube: ${mesh.positions.length / 3} vertices, ${mesh.indices.length / 3} triangles`);
console.log(
  `bounds (${box.min.toArray().map((v) => v.toFixed(3))}) to (${box.max.toArray().map((v) => v.toFixed(3))})`,
);
console.log(`scene: ${scene.children.length} objects, ${us.length} frames drawn`);
