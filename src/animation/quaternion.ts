/**
 * Unit quaternions for rotation tracks, stored x, y, z, w as in glTF, and the rotation tangent rule.
 *
 * A rotation track's `'hermite'` segments are evaluated exactly as glTF 2.0 defines CUBICSPLINE rotations: the cubic
 * Hermite of the four components (docs/formulas.md F1/F15), then normalized, q(t) = h(t)/|h(t)|. So a track exported to
 * glTF plays back identically in any conforming viewer. `'linear'` segments are glTF's slerp (Appendix C:
 * shortest path), `'step'` holds the key. What makes the curve spherical is the tangent rule:
 *
 * - `'auto'`: the quaternion Catmull–Rom of docs/formulas.md F20 (the `splines` package's quaternion Kochanek–Bartels with
 *   T = C = B = 0). With ρ_i = log(q_{i+1}·q_i⁻¹)/h_i (half the angular velocity of the slerp from key i to key i + 1,
 *   a pure quaternion, per second), ω_i = (h_i·ρ_{i−1} + h_{i−1}·ρ_i)/(h_{i−1} + h_i), and the tangent is the 4-vector
 *   dq/dt = ω_i·q_i, which lies in the tangent space of the unit sphere at q_i. Because that tangent is orthogonal to
 *   q_i, the normalized Hermite has exactly this velocity at the key: the angular velocity 2ω_i is continuous (C1).
 *   Ends, the analogue of the natural end (F11): ω_0 = (3ρ_0 − ω_1)/2 and ω_{n−1} = (3ρ_{n−2} − ω_{n−2})/2 (exact for
 *   rotations about a fixed axis, where the rule reduces to the scalar one on the angle); two keys give ω = ρ_0.
 * - `'linear'`: in = ρ_{i−1}·q_i, out = ρ_i·q_i (the slerp velocities); `'flat'`: 0; `'free'`, `'broken'`: given.
 * Rotation end tangents do not depend on the wrap mode. Keys are stored as given, never hemisphere-flipped (q and −q
 * are the same rotation, but flipping a key of a Hermite segment changes its curve, which glTF defines on the stored
 * triplets): ρ follows the arc of S³ between the stored keys, the path the cubic takes. Give consecutive keys a
 * non-negative dot product for the short way round; `'linear'` (slerp) takes the short way by itself.
 * @see E. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985, doi 10.1145/325165.325242;
 *   the Python package `splines` 0.3.3, `splines.quaternion.KochanekBartels`; glTF 2.0 Appendix C.
 * @module
 */
import { TANGENT_MODES } from './track-options.ts';

/** Writes the Hamilton product a·b of quaternions stored (x, y, z, w) at offsets `ao` and `bo` into `out` at `oo`. */
export function quatMultiply(
  out: Float64Array,
  oo: number,
  a: ArrayLike<number>,
  ao: number,
  b: ArrayLike<number>,
  bo: number,
): Float64Array {
  const ax = a[ao]!;
  const ay = a[ao + 1]!;
  const az = a[ao + 2]!;
  const aw = a[ao + 3]!;
  const bx = b[bo]!;
  const by = b[bo + 1]!;
  const bz = b[bo + 2]!;
  const bw = b[bo + 3]!;
  out[oo] = aw * bx + ax * bw + ay * bz - az * by;
  out[oo + 1] = aw * by - ax * bz + ay * bw + az * bx;
  out[oo + 2] = aw * bz + ax * by - ay * bx + az * bw;
  out[oo + 3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/**
 * log q of a unit quaternion: the pure quaternion (axis·θ/2, 0) for q = (axis·sin(θ/2), cos(θ/2)); written at `oo`.
 * Uses atan2(|v|, w), accurate for all angles. With no axis (|v| = 0, q = ±1, the identity rotation) it returns 0.
 */
export function quatLog(out: Float64Array, oo: number, q: ArrayLike<number>, qo: number): Float64Array {
  const x = q[qo]!;
  const y = q[qo + 1]!;
  const z = q[qo + 2]!;
  const w = q[qo + 3]!;
  const s = Math.hypot(x, y, z);
  const f = s > 1e-300 ? Math.atan2(s, w) / s : 1 / w;
  out[oo] = x * f;
  out[oo + 1] = y * f;
  out[oo + 2] = z * f;
  out[oo + 3] = 0;
  return out;
}

/** exp of the pure quaternion (v, 0): (v·sin|v|/|v|, cos|v|), a unit quaternion; written at `oo`. */
export function quatExp(out: Float64Array, oo: number, v: ArrayLike<number>, vo: number): Float64Array {
  const x = v[vo]!;
  const y = v[vo + 1]!;
  const z = v[vo + 2]!;
  const a = Math.hypot(x, y, z);
  const f = a > 1e-8 ? Math.sin(a) / a : 1 - (a * a) / 6;
  out[oo] = x * f;
  out[oo + 1] = y * f;
  out[oo + 2] = z * f;
  out[oo + 3] = Math.cos(a);
  return out;
}

const scratch = new Float64Array(16);

/** ρ = log(q_b·q_a⁻¹)/h for unit quaternions at offsets a, b of `values`, written (pure) into `out` at `oo`. */
function relativeLog(out: Float64Array, oo: number, values: Float64Array, a: number, b: number, h: number): void {
  scratch[0] = -values[a]!;
  scratch[1] = -values[a + 1]!;
  scratch[2] = -values[a + 2]!;
  scratch[3] = values[a + 3]!;
  quatMultiply(scratch, 4, values, b, scratch, 0);
  quatLog(out, oo, scratch, 4);
  for (let k = 0; k < 3; k++) out[oo + k]! /= h;
}

/** Writes the tangent ω·q (ω pure, 3 components at `wo`) of the unit quaternion at `qo` into `out` at `oo`. */
function tangentOf(out: Float64Array, oo: number, omega: Float64Array, wo: number, q: Float64Array, qo: number) {
  scratch[8] = omega[wo]!;
  scratch[9] = omega[wo + 1]!;
  scratch[10] = omega[wo + 2]!;
  scratch[11] = 0;
  quatMultiply(out, oo, scratch, 8, q, qo);
}

/**
 * Resolves the tangents dq/dt (4-vectors per second) of a rotation track's keys from their modes (module header).
 * @param modes tangent-mode codes per key (only auto, linear, flat, free and broken reach here).
 */
export function resolveRotationTangents(
  times: Float64Array,
  values: Float64Array,
  modes: Uint8Array,
  givenIn: Float64Array | null,
  givenOut: Float64Array | null,
): { inTangents: Float64Array; outTangents: Float64Array } {
  const n = times.length;
  const inT = new Float64Array(4 * n);
  const outT = new Float64Array(4 * n);
  const unit = values.slice();
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    const r = Math.hypot(unit[o]!, unit[o + 1]!, unit[o + 2]!, unit[o + 3]!);
    for (let k = 0; k < 4; k++) unit[o + k]! /= r;
  }
  // rho[4s …] = ρ_s for segment s; omega[4i …] = ω_i (pure, 3 used components).
  const rho = new Float64Array(4 * Math.max(n - 1, 1));
  for (let s = 0; s < n - 1; s++) relativeLog(rho, 4 * s, unit, 4 * s, 4 * s + 4, times[s + 1]! - times[s]!);
  const omega = new Float64Array(4 * n);
  for (let i = 1; i < n - 1; i++) {
    const hp = times[i]! - times[i - 1]!;
    const hn = times[i + 1]! - times[i]!;
    for (let k = 0; k < 3; k++) omega[4 * i + k] = (hn * rho[4 * (i - 1) + k]! + hp * rho[4 * i + k]!) / (hp + hn);
  }
  if (n === 2) {
    for (let k = 0; k < 3; k++) omega[k] = omega[4 + k] = rho[k]!;
  } else if (n > 2) {
    const e = n - 1;
    for (let k = 0; k < 3; k++) {
      omega[k] = (3 * rho[k]! - omega[4 + k]!) / 2;
      omega[4 * e + k] = (3 * rho[4 * (e - 1) + k]! - omega[4 * (e - 1) + k]!) / 2;
    }
  }
  const AUTO = TANGENT_MODES.indexOf('auto');
  const LINEAR = TANGENT_MODES.indexOf('linear');
  const FREE = TANGENT_MODES.indexOf('free');
  const BROKEN = TANGENT_MODES.indexOf('broken');
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    const mode = modes[i]!;
    if (mode === AUTO && n > 1) {
      tangentOf(inT, o, omega, o, unit, o);
      outT.set(inT.subarray(o, o + 4), o);
    } else if (mode === LINEAR && n > 1) {
      tangentOf(inT, o, rho, 4 * (i > 0 ? i - 1 : 0), unit, o);
      tangentOf(outT, o, rho, 4 * (i < n - 1 ? i : n - 2), unit, o);
    } else if (mode === FREE || mode === BROKEN) {
      for (let k = 0; k < 4; k++) {
        inT[o + k] = (givenIn ?? givenOut)![o + k]!;
        outT[o + k] = (givenOut ?? givenIn)![o + k]!;
      }
    }
  }
  return { inTangents: inT, outTangents: outT };
}

/**
 * Slerp between the keys at offsets a and b (glTF Appendix C), with its time derivatives, into `out` (value at 0,
 * velocity at 4, acceleration at 8). The shortest path: q₁ is replaced by sign(q₀·q₁)·q₁ (the same rotation), except
 * that u = 1 gives the stored q₁. The angle between the keys on S³ is a = 2·atan2(|q₁ − q₀|, |q₁ + q₀|), stable
 * for tiny angles; q(u) = (sin((1−u)a)·q₀ + sin(ua)·q₁)/sin a, dq/du = a·(cos(ua)·q₁ − cos((1−u)a)·q₀)/sin a and
 * d²q/du² = −a²·q(u); divided by h and h² for time. Coincident keys give q₀ and zero derivatives. The inputs are
 * unit up to `QUATERNION_NORM_TOLERANCE`; the value is normalized.
 */
export function slerpInto(out: Float64Array, values: Float64Array, a: number, b: number, u: number, h: number): void {
  // Shortest path (glTF Appendix C: s = d/|d|): interpolate towards sign(q₀·q₁)·q₁, the same rotation as q₁.
  let dot = 0;
  for (let k = 0; k < 4; k++) dot += values[a + k]! * values[b + k]!;
  const sign = dot < 0 ? -1 : 1;
  let dm = 0;
  let dp = 0;
  for (let k = 0; k < 4; k++) {
    const x = values[a + k]!;
    const y = sign * values[b + k]!;
    dm += (y - x) * (y - x);
    dp += (y + x) * (y + x);
  }
  const angle = 2 * Math.atan2(Math.sqrt(dm), Math.sqrt(dp));
  const s = Math.sin(angle);
  if (!(s > 1e-300)) {
    for (let k = 0; k < 4; k++) {
      out[k] = values[a + k]!;
      out[4 + k] = out[8 + k] = 0;
    }
  } else {
    const c0 = Math.sin((1 - u) * angle) / s;
    const c1 = Math.sin(u * angle) / s;
    const d0 = (-angle * Math.cos((1 - u) * angle)) / s / h;
    const d1 = (angle * Math.cos(u * angle)) / s / h;
    for (let k = 0; k < 4; k++) {
      out[k] = c0 * values[a + k]! + c1 * sign * values[b + k]!;
      out[4 + k] = d0 * values[a + k]! + d1 * sign * values[b + k]!;
    }
  }
  // At u = 1 the key q₁ itself, as stored: the whole motion is negated there (−q is the same rotation, and value,
  // velocity and acceleration keep one sign, so ω = q̇·q⁻¹ is unchanged).
  const r = (u === 1 ? sign : 1) * Math.hypot(out[0]!, out[1]!, out[2]!, out[3]!);
  const w2 = -(angle / h) * (angle / h);
  for (let k = 0; k < 4; k++) {
    out[k]! /= r;
    out[4 + k]! /= r;
    out[8 + k] = s > 1e-300 ? w2 * out[k]! : 0;
  }
}

/**
 * Normalizes a curve h(t) in R⁴ and its derivatives: q = h/r with r = |h|, r′ = q·h′, q′ = (h′ − r′·q)/r,
 * r″ = (|h′|² + h·h″ − r′²)/r, q″ = (h″ − 2r′·q′ − r″·q)/r. `buf` holds h, h′, h″ at 0, 4, 8 and receives q, q′, q″.
 * @returns false when |h| = 0 (the caller falls back to a key); true otherwise.
 */
export function normalizeCurve(buf: Float64Array, order: number): boolean {
  const r = Math.hypot(buf[0]!, buf[1]!, buf[2]!, buf[3]!);
  if (!(r > 0) || !Number.isFinite(r)) return false;
  for (let k = 0; k < 4; k++) buf[k]! /= r;
  if (order === 0) return true;
  let r1 = 0;
  for (let k = 0; k < 4; k++) r1 += buf[k]! * buf[4 + k]!;
  let h1h1 = 0;
  let hh2 = 0;
  for (let k = 0; k < 4; k++) {
    h1h1 += buf[4 + k]! * buf[4 + k]!;
    hh2 += buf[k]! * r * buf[8 + k]!;
  }
  for (let k = 0; k < 4; k++) buf[4 + k] = (buf[4 + k]! - r1 * buf[k]!) / r;
  if (order === 1) return true;
  const r2 = (h1h1 + hh2 - r1 * r1) / r;
  for (let k = 0; k < 4; k++) buf[8 + k] = (buf[8 + k]! - 2 * r1 * buf[4 + k]! - r2 * buf[k]!) / r;
  return true;
}
