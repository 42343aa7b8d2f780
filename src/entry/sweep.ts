/**
 * `hermite/sweep`: frames along a curve (rotation-minimizing, Frenet), sweeps, extrusions, lathes, patches and
 * surfaces, and their meshes (OBJ, GLB). The same bindings as the root `hermite` exports under these names, for
 * applications that import by area; both entries tree-shake alike.
 * @module
 */
export { type ExtrudeOptions, extrude, type LatheOptions, lathe } from '../sweep/extrude.ts';
export {
  type FrameClosure,
  type Frames,
  type RotationMinimizingFrameOptions,
  rotationMinimizingFrames,
} from '../sweep/frames.ts';
export { FRENET_PARALLEL, frenetFrames } from '../sweep/frenet.ts';
export { parseGLB, toGLB } from '../sweep/glb-mesh.ts';
export { MAX_MESH_VERTICES, type Mesh } from '../sweep/mesh.ts';
export { formatFloat32, MAX_OBJ_LENGTH, parseOBJ, toOBJ } from '../sweep/obj.ts';
export { type CornerVectors, HermitePatch, type HermitePatchInit } from '../sweep/patch.ts';
export { CORNER_SINE, DEFAULT_PROFILE_PIECES, MAX_SWEEP_SAMPLES } from '../sweep/profile.ts';
export {
  HermiteSurface,
  type HermiteSurfaceOptions,
  type SurfaceDirectionOptions,
  type SurfaceTessellateOptions,
} from '../sweep/surface.ts';
export { DEFAULT_RINGS_PER_SEGMENT, type SweepOptions, sweep } from '../sweep/sweep.ts';
export type { PathTrack } from '../sweep/track.ts';
export { RMF_MAX_TURN, RMF_STEPS_PER_SEGMENT } from '../sweep/transport.ts';
