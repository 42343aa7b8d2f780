import { describe, expect, test } from 'vitest';
import { HermitePath, parseSVG } from '../../src/hermite-path.ts';
import { MAX_SVG_DEPTH, MAX_SVG_DOCUMENT_LENGTH, parseSVGDocument } from '../../src/io/svg-document.ts';
import { parseTransform } from '../../src/io/svg-transform.ts';
import { thrown } from '../support/assert.ts';

const NS = 'xmlns="http://www.w3.org/2000/svg"';
const svg = (body: string, attrs = '') => `<svg ${NS} ${attrs}>${body}</svg>`;

/** Largest |distance(P(u), centre) − radius| over a dense sample of every subpath (for circles). */
function radialError(p: HermitePath, cx: number, cy: number, r: number): number {
  let worst = 0;
  for (const s of p.subpaths) {
    const xs = s.sample(2001);
    for (let i = 0; i < xs.length; i += 2)
      worst = Math.max(worst, Math.abs(Math.hypot(xs[i]! - cx, xs[i + 1]! - cy) - r));
  }
  return worst;
}

describe('parseSVG: shapes with known geometry', () => {
  test('rect, rounded rect (rx only, rx and ry, clamped), line, polyline, polygon', () => {
    const doc = parseSVG(
      svg(
        '<rect x="1" y="2" width="10" height="6"/>' +
          '<rect x="0" y="0" width="10" height="6" rx="2"/>' +
          '<rect width="10" height="6" rx="20" ry="1"/>' +
          '<line x1="0" y1="0" x2="3" y2="4"/>' +
          '<polyline points="0,0 1,0 1,1"/>' +
          '<polygon points="0 0 2 0 2 2"/>',
      ),
    );
    expect(doc.paths).toHaveLength(6);
    const [rect, rounded, clamped, line, polyline, polygon] = doc.paths as HermitePath[];
    expect(Array.from(rect!.bounds().min)).toEqual([1, 2]);
    expect(Array.from(rect!.bounds().max)).toEqual([11, 8]);
    expect(rect!.length()).toBeCloseTo(32, 12);
    expect(rect!.subpaths[0]!.closed).toBe(true);
    expect(rect!.subpaths[0]!.segmentCount).toBe(4); // no zero-length closing segment
    // Rounded: ry = rx = 2; straight sides 6 and 2, four quarter arcs of radius 2 (perimeter 16 + 4π, to the arc
    // tolerance 0.25 · relative error of the length ≲ 1e-3 for the default tolerance).
    expect(Array.from(rounded!.bounds().max)).toEqual([10, 6]);
    expect(rounded!.length()).toBeCloseTo(16 + 4 * Math.PI, 2);
    expect(radialError(new HermitePath([rounded!.subpaths[0]!.subspline(1, 2)]), 8, 2, 2)).toBeLessThan(0.25);
    expect(rounded!.contains([0.1, 0.1])).toBe(false); // the cut corner
    expect(rounded!.contains([5, 3])).toBe(true);
    // rx = 20 clamps to 5 (half the width): the horizontal sides vanish, and no zero-length segment is left.
    const c = clamped!.subpaths[0]!;
    for (let i = 0; i < c.segmentCount; i++) {
      const b = c.segmentBezier(i);
      expect(Math.hypot(b[6]! - b[0]!, b[7]! - b[1]!)).toBeGreaterThan(0.5);
    }
    expect(line!.subpaths[0]!.closed).toBe(false);
    expect(line!.length()).toBeCloseTo(5, 12);
    expect(polyline!.subpaths[0]!.segmentCount).toBe(2);
    expect(polygon!.subpaths[0]!.closed).toBe(true);
    expect(polygon!.contains([1.5, 0.5])).toBe(true);
  });

  test('circles and ellipses within the tolerance (bound stated: tolerance / largest stretch of the transform)', () => {
    for (const tolerance of [0.25, 1e-3, 1e-6]) {
      const doc = parseSVG(
        svg(
          '<circle cx="5" cy="6" r="4"/><g transform="scale(10)"><circle cx="1" cy="1" r="1"/></g>' +
            '<ellipse cx="0" cy="0" rx="3" ry="3"/>',
        ),
        { tolerance },
      );
      const [c, scaled, e] = doc.paths as HermitePath[];
      // The arc bound r·e(δ) is an outward bulge ≤ tolerance, plus rounding (≲ 1e-14 at these scales).
      expect(radialError(c!, 5, 6, 4), `tolerance ${tolerance}`).toBeLessThanOrEqual(tolerance + 1e-12);
      expect(radialError(scaled!, 10, 10, 10), `scaled, tolerance ${tolerance}`).toBeLessThanOrEqual(tolerance + 1e-12);
      expect(radialError(e!, 0, 0, 3)).toBeLessThanOrEqual(tolerance + 1e-12);
      // And not absurdly many pieces: the tightest tolerance still has the fewest pieces that meet it.
      expect(c!.subpaths[0]!.segmentCount).toBeLessThan(64);
    }
  });

  test('a rotated ellipse: the bounds of the exact rotated ellipse, to the tolerance', () => {
    const doc = parseSVG(svg('<ellipse cx="1" cy="2" rx="4" ry="1" transform="rotate(30 1 2)"/>'), {
      tolerance: 1e-9,
    });
    const b = doc.paths[0]!.bounds();
    const c = Math.cos(Math.PI / 6);
    const s = Math.sin(Math.PI / 6);
    const hx = Math.hypot(4 * c, 1 * s); // half-widths of the rotated ellipse's bounding box
    const hy = Math.hypot(4 * s, 1 * c);
    // Bounds of the cubic approximation: within the tolerance (plus ~1e-15 rounding) of the ellipse's.
    expect(Math.abs(b.max[0]! - (1 + hx))).toBeLessThan(2e-9);
    expect(Math.abs(b.min[1]! - (2 - hy))).toBeLessThan(2e-9);
  });
});

describe('parseSVG: transforms, groups, viewBox, fill-rule', () => {
  test('nested groups compose parent · child, with the element transform last', () => {
    const doc = parseSVG(
      svg(
        '<g transform="translate(-20,-30)"><g transform="scale(2)"><path d="M10 15h1v1h-1z" transform="translate(1 1)"/></g></g>',
      ),
    );
    // (10, 15) → translate(1,1) → (11, 16) → scale 2 → (22, 32) → translate(−20, −30) → (2, 2).
    expect(Array.from(doc.paths[0]!.bounds().min)).toEqual([2, 2]);
    expect(Array.from(doc.paths[0]!.bounds().max)).toEqual([4, 4]);
  });

  test('every transform function against its matrix', () => {
    const cases: [string, number[]][] = [
      ['matrix(1 2 3 4 5 6)', [1, 2, 3, 4, 5, 6]],
      ['translate(5)', [1, 0, 0, 1, 5, 0]],
      ['translate(5,-6)', [1, 0, 0, 1, 5, -6]],
      ['scale(2)', [2, 0, 0, 2, 0, 0]],
      ['scale(2 3)', [2, 0, 0, 3, 0, 0]],
      ['rotate(90)', [0, 1, -1, 0, 0, 0]],
      ['rotate(90 5 5)', [0, 1, -1, 0, 10, 0]],
      ['skewX(45)', [1, 0, 1, 1, 0, 0]],
      ['skewY(45)', [1, 1, 0, 1, 0, 0]],
      ['translate(10) , scale(2)', [2, 0, 0, 2, 10, 0]],
      ['  ', [1, 0, 0, 1, 0, 0]],
      ['scale(1e1)rotate(180)', [-10, 0, -0, -10, 0, 0]], // c = 10·(−sin 180°) = −0
    ];
    for (const [text, m] of cases) expect(Array.from(parseTransform(text, 0)), text).toEqual(m);
    const r = parseTransform('rotate(30)', 0);
    expect(r[0]).toBeCloseTo(Math.cos(Math.PI / 6), 15);
    expect(r[1]).toBeCloseTo(0.5, 15);
  });

  test('a transformed path is the exact image: points and control points mapped', () => {
    const d = 'M0 0C1 2 3 2 4 0L4 -1Z';
    const m = [0.5, -1.25, 2, 0.75, 3, -7];
    const doc = parseSVG(svg(`<path d="${d}" transform="matrix(${m.join(' ')})"/>`));
    const expected = HermitePath.fromSVGPath(d).transform(m);
    expect(doc.paths[0]!.toSVGPath()).toBe(expected.toSVGPath());
  });

  test('viewBox, width and height on the root; units; percentages; nested svg viewport', () => {
    const doc = parseSVG(
      svg(
        '<rect width="50%" height="25%"/><svg x="10" y="10" width="20" height="20" viewBox="0 0 10 10"><rect width="10" height="10"/></svg>',
        'viewBox="0,0,200 100" width="2in" height="50%"',
      ),
    );
    expect(doc.viewBox).toEqual([0, 0, 200, 100]);
    expect(doc.width).toBe(192);
    expect(doc.height).toBe(null);
    expect(Array.from(doc.paths[0]!.bounds().max)).toEqual([100, 25]);
    // The nested viewport maps its 10 × 10 viewBox onto 20 × 20 at (10, 10).
    expect(Array.from(doc.paths[1]!.bounds().min)).toEqual([10, 10]);
    expect(Array.from(doc.paths[1]!.bounds().max)).toEqual([30, 30]);
    expect(parseSVG(svg('<rect width="1in" height="2.54cm"/>')).paths[0]!.bounds().max[1]).toBeCloseTo(96, 12);
  });

  test('fill-rule: attribute, style (which wins), inherited through groups, inherit', () => {
    const doc = parseSVG(
      svg(
        '<g fill-rule="evenodd"><path d="M0 0H1V1Z"/><path style="fill-rule: nonzero" d="M0 0H1V1Z"/>' +
          '<g style="fill:red;fill-rule:nonzero" fill-rule="evenodd"><path d="M0 0H1V1Z" fill-rule="inherit"/></g></g>' +
          '<path d="M0 0H1V1Z"/>',
      ),
    );
    expect(doc.paths.map((p) => p.fillRule)).toEqual(['evenodd', 'nonzero', 'nonzero', 'nonzero']);
    expect(() => parseSVG(svg('<path fill-rule="odd" d="M0 0H1V1Z"/>'))).toThrow(/fill-rule/);
  });

  test('a two-contour icon keeps both contours, with its hole', () => {
    const heart =
      'M12 21 C5 15 2 11 2 7.5 C2 4.5 4.5 2 7.5 2 C9.2 2 10.9 2.9 12 4.3 C13.1 2.9 14.8 2 16.5 2 C19.5 2 22 4.5 22 7.5 C22 11 19 15 12 21 Z ' +
      'M12 17 C8 13.5 5 11 5 8 C5 6.3 6.3 5 8 5 C9.5 5 11 6 12 8 C13 6 14.5 5 16 5 C17.7 5 19 6.3 19 8 C19 11 16 13.5 12 17 Z';
    const doc = parseSVG(svg(`<path fill-rule="evenodd" d="${heart}"/>`, 'viewBox="0 0 24 24"'));
    const p = doc.paths[0]!;
    expect(p.subpaths).toHaveLength(2);
    expect(p.contains([12, 19])).toBe(true); // between the contours
    expect(p.contains([12, 12])).toBe(false); // in the hole
    expect(p.contains([1, 1])).toBe(false);
  });
});

describe('parseSVG: what is ignored and what is refused', () => {
  test('defs, symbol, clipPath, script, style, foreignObject, use, image, text and other namespaces draw nothing', () => {
    const doc = parseSVG(
      svg(
        '<defs><path id="a" d="M0 0H1V1Z"/></defs><symbol><rect width="1" height="1"/></symbol>' +
          '<clipPath><circle r="1"/></clipPath><script>alert(1)</script><style>path{fill:red}</style>' +
          '<foreignObject><div xmlns="http://www.w3.org/1999/xhtml"><svg><rect width="1" height="1"/></svg></div></foreignObject>' +
          '<use href="#a"/><use xlink:href="http://example.com/x.svg#a" xmlns:xlink="http://www.w3.org/1999/xlink"/>' +
          '<image href="http://example.com/x.png"/><x:rect xmlns:x="urn:other" width="1" height="1"/>' +
          '<text>hi</text><g display="none"><rect width="1" height="1"/></g><g style="display:none"><circle r="1"/></g>' +
          '<path onclick="alert(1)" id="kept" d="M0 0L1 1"/>',
      ),
    );
    expect(doc.paths).toHaveLength(1);
    expect(doc.ids).toEqual(['kept']);
  });

  test('the five predefined entities and character references are decoded; others and DOCTYPE are refused', () => {
    const doc = parseSVG(svg('<path id="a&amp;b&#x3c;&#62;&quot;&apos;" d="M0&#32;0L1 1"/>'));
    expect(doc.ids).toEqual(['a&b<>"\'']);
    expect(thrown(() => parseSVG(svg('<path d="&ent;"/>')))).toBeInstanceOf(SyntaxError);
    expect(() => parseSVG(svg('<path d="&ent;"/>'))).toThrow(/entity "&ent;" is not declared/);
    expect(() => parseSVG(svg('<text>&lol;</text>'))).toThrow(/not declared/);
    const laughs =
      '<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;">]>' +
      svg('<text>&lol2;</text>');
    expect(() => parseSVG(laughs)).toThrow(/DOCTYPE.*refused.*offset 21/);
    const xxe = `<!DOCTYPE svg [<!ENTITY x SYSTEM "file:///etc/passwd">]>${svg('<text>&x;</text>')}`;
    expect(() => parseSVG(xxe)).toThrow(/DOCTYPE/);
    expect(() => parseSVG(svg('<path d="&#0;"/>'))).toThrow(/legal XML character/);
  });

  test('malformed markup: each a SyntaxError with the character offset', () => {
    const cases: [string, RegExp][] = [
      ['<svg><g></svg>', /end tag <\/g> at offset 8/],
      ['<svg><path d="M0 0"></svg>', /<\/path> at offset 20/],
      ['<svg a="1" a="2"/>', /second "a" attribute.*offset 11/],
      ['<svg a=1/>', /quoted attribute value at offset 7/],
      ['<svg a="<"/>', /no "<" in an attribute value at offset 8/],
      ['<svg/><svg/>', /only one root element.*offset 6/],
      ['text<svg/>', /only whitespace.*offset 0/],
      ['<svg><!-- open', /comment.*offset 5/],
      ['<svg>', /end tag <\/svg> at offset 5/],
      ['', /a root element at offset 0/],
      ['<html/>', /root element must be <svg>/],
      [svg('<path d="M0 0 L x"/>'), /d attribute at offset \d+.*expected a number at offset \d+/],
      [svg('<g transform="rotate(1 2)"/>'), /rotate\(…\) with 1 or 3 arguments/],
      [svg('<g transform="spin(1)"/>'), /transform function.*offset/],
      [svg('<rect width="1em" height="1"/>'), /unit "em" is not supported/],
      [svg('<polygon points="0 0 1"/>'), /pairs/],
    ];
    for (const [text, message] of cases) {
      const e = thrown(() => parseSVG(text));
      expect(e instanceof SyntaxError || e instanceof RangeError, text).toBe(true);
      expect((e as Error).message, text).toMatch(message);
    }
    // The offset of a path-data error points into the document: at the "x".
    const text = svg('<path d="M0 0 L x"/>');
    const offset = text.indexOf('x"');
    expect((thrown(() => parseSVG(text)) as Error).message).toContain(`at offset ${offset}`);
  });

  test('size limits: long input, deep nesting, bad options — clear errors, no hang', () => {
    expect(() => parseSVGDocument(' '.repeat(MAX_SVG_DOCUMENT_LENGTH + 1))).toThrow(/MAX_SVG_DOCUMENT_LENGTH/);
    const deep = `<svg>${'<g>'.repeat(MAX_SVG_DEPTH)}${'</g>'.repeat(MAX_SVG_DEPTH)}</svg>`;
    expect(() => parseSVG(deep)).toThrow(/nest deeper than 256/);
    expect(() => parseSVG(123 as unknown as string)).toThrow(TypeError);
    expect(() => parseSVG('<svg/>', { tolerance: 0 })).toThrow(/tolerance/);
    expect(() => parseSVG('<svg/>', { tol: 1 } as never)).toThrow(/not a known option/);
    // A big, flat document parses (linear time; no assertion on time).
    const many = svg('<rect width="1" height="1"/>'.repeat(20000));
    expect(parseSVG(many).paths).toHaveLength(20000);
  });
});
