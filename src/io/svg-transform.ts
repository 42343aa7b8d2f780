/**
 * SVG `transform` attributes as affine matrices `[a, b, c, d, e, f]` (x′ = a·x + c·y + e, y′ = b·x + d·y + f, the
 * order of SVG's `matrix(…)`), and the few matrix operations the document reader needs.
 *
 * Grammar (SVG 1.1 §7.6, CSS Transforms 1 §"The SVG transform attribute"): a list of `matrix(a b c d e f)`,
 * `translate(tx [ty])`, `scale(sx [sy])`, `rotate(angle [cx cy])`, `skewX(angle)`, `skewY(angle)`, separated by
 * whitespace and/or one comma, arguments separated the same way; angles in degrees. The list is applied right to left
 * to a point (it is the product of the matrices in written order).
 * @module
 */

/** An SVG affine matrix `[a, b, c, d, e, f]`. */
export type SVGMatrix = readonly [number, number, number, number, number, number];

/** The identity matrix. */
export const IDENTITY: SVGMatrix = Object.freeze([1, 0, 0, 1, 0, 0]) as SVGMatrix;

/**
 * The product m·n: the map that applies n first, then m (so `multiply(parent, child)` is the child's CTM).
 * @example
 * ```ts
 * multiply([2, 0, 0, 2, 0, 0], [1, 0, 0, 1, 5, 0]); // [2, 0, 0, 2, 10, 0]: translate, then scale
 * ```
 */
export function multiply(m: SVGMatrix, n: SVGMatrix): SVGMatrix {
  const [a, b, c, d, e, f] = m;
  const [a2, b2, c2, d2, e2, f2] = n;
  return [a * a2 + c * b2, b * a2 + d * b2, a * c2 + c * d2, b * c2 + d * d2, a * e2 + c * f2 + e, b * e2 + d * f2 + f];
}

/**
 * The largest stretch of the matrix's linear part, its spectral norm σ_max = √((S + √(S² − 4Δ²))/2) with
 * S = a² + b² + c² + d² and Δ = ad − bc: the most any distance is multiplied by. Dividing an approximation's
 * tolerance by it keeps the mapped approximation within the tolerance.
 * @example
 * ```ts
 * maxStretch([2, 0, 0, 3, 10, 10]); // 3
 * ```
 */
export function maxStretch(m: SVGMatrix): number {
  const [a, b, c, d] = m;
  const s = a * a + b * b + c * c + d * d;
  const det = a * d - b * c;
  return Math.sqrt((s + Math.sqrt(Math.max(0, s * s - 4 * det * det))) / 2);
}

const ARITIES: Readonly<Record<string, readonly number[]>> = {
  matrix: [6],
  translate: [1, 2],
  scale: [1, 2],
  rotate: [1, 3],
  skewX: [1],
  skewY: [1],
};

const DEG = Math.PI / 180;

/** cos and sin of an angle in degrees, exact at multiples of 90° (so rotate(90) has no 6e-17 residue). */
function cosSin(degrees: number): [number, number] {
  const r = ((degrees % 360) + 360) % 360;
  if (r === 0) return [1, 0];
  if (r === 90) return [0, 1];
  if (r === 180) return [-1, 0];
  if (r === 270) return [0, -1];
  return [Math.cos(degrees * DEG), Math.sin(degrees * DEG)];
}

/** tan of an angle in degrees, exact at multiples of 180° and of 45°. */
function tanDegrees(degrees: number): number {
  const r = ((degrees % 180) + 180) % 180;
  if (r === 0) return 0;
  if (r === 45) return 1;
  if (r === 135) return -1;
  return Math.tan(degrees * DEG);
}

/** The matrix of one transform function with its arguments (arity already checked). */
function functionMatrix(name: string, v: number[]): SVGMatrix {
  switch (name) {
    case 'matrix':
      return [v[0]!, v[1]!, v[2]!, v[3]!, v[4]!, v[5]!];
    case 'translate':
      return [1, 0, 0, 1, v[0]!, v[1] ?? 0];
    case 'scale':
      return [v[0]!, 0, 0, v[1] ?? v[0]!, 0, 0];
    case 'rotate': {
      const [cos, sin] = cosSin(v[0]!);
      const r: SVGMatrix = [cos, sin, -sin, cos, 0, 0];
      if (v.length === 1) return r;
      // rotate(a, cx, cy) = translate(cx, cy) rotate(a) translate(−cx, −cy)
      const cx = v[1]!;
      const cy = v[2]!;
      return multiply(multiply([1, 0, 0, 1, cx, cy], r), [1, 0, 0, 1, -cx, -cy]);
    }
    case 'skewX':
      return [1, 0, tanDegrees(v[0]!), 1, 0, 0];
    default:
      return [1, tanDegrees(v[0]!), 0, 1, 0, 0];
  }
}

function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 10 || c === 13 || c === 12;
}

/**
 * Parses a `transform` attribute value into one matrix (the product of its functions in written order). An empty or
 * all-space value is the identity. `offset` is where the value starts in the document, for error messages.
 * @throws SyntaxError with the document offset for an unknown function, a missing parenthesis, a wrong number of
 *   arguments or a malformed number; RangeError for a non-finite number (e.g. `1e999`).
 * @example
 * ```ts
 * parseTransform('translate(10) rotate(90 5 5)', 0); // [0, 1, -1, 0, 20, 0]
 * ```
 */
export function parseTransform(value: string, offset: number): SVGMatrix {
  let m: SVGMatrix = IDENTITY;
  let i = 0;
  const n = value.length;
  const fail = (at: number, what: string) =>
    new SyntaxError(
      `parseSVG: transform: expected ${what} at offset ${offset + at}, found ${at >= n ? 'end of value' : JSON.stringify(value.slice(at, at + 10))}`,
    );
  const skip = () => {
    while (i < n && isSpace(value.charCodeAt(i))) i++;
  };
  skip();
  while (i < n) {
    const nameStart = i;
    while (i < n && /[a-zA-Z]/.test(value[i]!)) i++;
    const name = value.slice(nameStart, i);
    const arities = Object.hasOwn(ARITIES, name) ? ARITIES[name] : undefined;
    if (arities === undefined) {
      throw fail(nameStart, 'a transform function (matrix, translate, scale, rotate, skewX, skewY)');
    }
    skip();
    if (value[i] !== '(') throw fail(i, '"("');
    i++;
    const args: number[] = [];
    skip();
    while (i < n && value[i] !== ')') {
      if (args.length > 0) {
        if (value[i] === ',') {
          i++;
          skip();
        }
      }
      const start = i;
      const match = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?/.exec(value.slice(i, i + 64));
      if (match === null) throw fail(start, 'a number');
      i += match[0].length;
      const x = Number(match[0]);
      if (!Number.isFinite(x)) {
        throw new RangeError(`parseSVG: transform: the number ${match[0]} at offset ${offset + start} is not finite`);
      }
      args.push(x);
      skip();
    }
    if (value[i] !== ')') throw fail(i, '")"');
    if (!arities.includes(args.length)) {
      throw fail(nameStart, `${name}(…) with ${arities.join(' or ')} arguments (got ${args.length})`);
    }
    i++;
    m = multiply(m, functionMatrix(name, args));
    skip();
    if (value[i] === ',') {
      i++;
      skip();
      if (i >= n) throw fail(i, 'a transform function after ","');
    }
  }
  return m;
}
