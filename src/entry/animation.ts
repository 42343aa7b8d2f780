/**
 * `hermite/animation`: keyframe tracks and clips, their tangent modes and wrap modes, glTF and Lottie import and
 * export, CSS and Web Animations easing. The same bindings as the root `hermite` exports under these names, for
 * applications that import by area; both entries tree-shake alike.
 * @module
 */
export {
  Clip,
  type ClipJSON,
  type ClipOptions,
  type ClipTrackJSON,
  type ClipTracks,
  parseTrackName,
  TARGET_PATHS,
  type TargetPath,
  type TrackTarget,
} from '../animation/clip.ts';
export {
  type CSSLinearEasing,
  cssLinearStops,
  DEFAULT_EASING_TOLERANCE,
  type EasingStop,
  MAX_EASING_PIECES,
  MAX_EASING_STOPS,
  toCSSLinear,
} from '../animation/css-easing.ts';
export { cubicBezierTrack, toCSSCubicBezier } from '../animation/cubic-bezier.ts';
export {
  type ExportGLTFOptions,
  exportGLTF,
  GLTF_GENERATOR,
  type GLTFAsset,
  type GLTFDocument,
} from '../animation/gltf-export.ts';
export { type ImportGLTFOptions, importGLTF } from '../animation/gltf-import.ts';
export { KeyframeTrack } from '../animation/keyframe-track.ts';
export { MAX_TRACK_KEYS, TRACK_JSON_FORMAT, TRACK_JSON_VERSION, type TrackJSON } from '../animation/track-json.ts';
export {
  DEFAULT_WEIGHT,
  INTERPOLATIONS,
  type Interpolation,
  type KeyframeTrackOptions,
  type KeyVectors,
  MIN_QUATERNION_NORM,
  QUATERNION_NORM_TOLERANCE,
  TANGENT_MODES,
  type TangentMode,
  TRACK_KINDS,
  type TrackKind,
  type TrackWrap,
  WRAP_MODES,
  type WrapMode,
} from '../animation/track-options.ts';
export {
  toWebAnimationKeyframes,
  type WebAnimationKeyframe,
  type WebAnimationTiming,
  webAnimationTiming,
} from '../animation/web-animations.ts';
export { solveWeightedTime } from '../animation/weighted.ts';
export {
  fromLottie,
  LOTTIE_LIMITS,
  LOTTIE_SPATIAL_TOLERANCE,
  type LottieDocumentInput,
  type LottieImport,
  type LottieJSON,
  type LottieLayerInfo,
  type LottiePathInput,
  type LottieProperty,
  type LottieShape,
  type LottieSkipped,
  type LottieTrackInfo,
  type LottieTrackReport,
  lottieLayerTransform,
  type ToLottieOptions,
  toLottie,
} from '../lottie.ts';
