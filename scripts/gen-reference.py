"""Generate test/fixtures/reference.json: reference values and derivatives from `splines` 0.3.3 and SciPy.

Run from the repository root:

    python3 -m venv .venv
    .venv/bin/pip install splines==0.3.3 scipy numpy
    .venv/bin/python scripts/gen-reference.py            # or, to keep the committed cases: … --append

Every case records the TypeScript options of `HermiteSpline.interpolate` (`method` + `options`), the points, the
knots the reference used, the evaluation parameters `us` (all knots, a few values just inside the ends and just
left of an interior knot, and seeded interior values; never outside the domain) and, per u, the point and the
derivatives of orders 1..3 with respect to u. Floats are written with Python's `repr`, which round-trips.

Both references evaluate with the same segment choice as docs/design.md §4: at an interior knot u_i the segment that
starts there (SciPy `PPoly` searches with side='right'; `splines._check_param` uses `bisect_right`), at the last
knot the end of the last segment.

Mappings (docs/formulas.md F5, F8, F9, F11, F13, F14):
- catmull-rom      -> splines.CatmullRom(vertices, grid | alpha, endconditions). splines computes alpha knots as
                      0, then u_{i+1} = u_i + |P_{i+1} - P_i|^alpha (closed: including the closing chord).
- kochanek-bartels -> splines.KochanekBartels(..., tcb). splines takes TCB triples for the n-2 interior vertices
                      of an open curve and for all n vertices (in vertex order) of a closed one; our API takes one
                      value per point and ignores the two end values on open curves, so we pass ours[1:-1].
- cardinal         -> splines.KochanekBartels(..., tcb=(tension, 0, 0)) (F8: (1 - T) x F5 on any grid).
- finite-difference-> splines has no FiniteDifference class in 0.3.3. On a uniform grid (equal spacing h) our rule
                      m_i = (v_{i-1} + v_i)/2 is exactly Catmull-Rom (F5 with equal intervals), so only uniform
                      cases are generated, against splines.CatmullRom. Non-uniform finite-difference has no
                      independent reference here.
- natural          -> scipy.interpolate.CubicSpline(knots, points, bc_type): 'natural', ((1, a), (1, b)) for
                      clamped, 'not-a-knot', and 'periodic' (points with the first appended at u_n) for closed;
                      per end (`ends: [start, end]`): a tangent or {derivative: 1, value} -> (1, value),
                      {derivative: 2, value} -> (2, value), 'natural', 'not-a-knot' (scipy_end).
                      Uniform-grid cases are also taken from splines.Natural (its non-uniform start row is wrong
                      in 0.3.3, docs/formulas.md F11, so it is not used on non-uniform grids).
- monotone         -> scipy.interpolate.PchipInterpolator(knots, points) (componentwise, SciPy's end rule).
- akima / makima   -> scipy.interpolate.Akima1DInterpolator(knots, points, method=...).
"""

import datetime
import json
import math
import os
import platform
import random
import sys

import numpy as np
import scipy
import splines
from scipy.interpolate import Akima1DInterpolator, CubicSpline, PchipInterpolator

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'test', 'fixtures', 'reference.json')
COMMAND = ('python3 -m venv .venv && .venv/bin/pip install splines==0.3.3 scipy numpy && '
           '.venv/bin/python scripts/gen-reference.py')

assert splines.__version__ == '0.3.3', f'expected splines 0.3.3, got {splines.__version__}'

RNG = random.Random(20240607)
INTERIOR_SAMPLES = 9


def fl(x):
    """A plain Python float (json writes its round-trip repr); refuses NaN and infinities."""
    v = float(x)
    if not math.isfinite(v):
        raise ValueError(f'non-finite value {v}')
    return v


def vec(a):
    return [fl(x) for x in np.atleast_1d(np.asarray(a, dtype=float))]


def evaluation_parameters(knots):
    """All knots, one value just inside each end, one just left of the middle interior knot, seeded interior values."""
    knots = [fl(k) for k in knots]
    u0, un = knots[0], knots[-1]
    span = un - u0
    eps = 1e-9 * span
    us = list(knots) + [u0 + eps, un - eps]
    if len(knots) > 2:
        us.append(knots[len(knots) // 2] - eps)
    us += [u0 + span * RNG.uniform(0.01, 0.99) for _ in range(INTERIOR_SAMPLES)]
    us = sorted(set(us))
    assert all(u0 <= u <= un for u in us)
    return us


def alpha_grid(points, alpha, closed):
    """The knots splines computes from alpha (splines._check_grid), for the record and for the evaluation points."""
    pts = np.asarray(points, dtype=float)
    if closed:
        pts = np.concatenate([pts, pts[:1]])
    grid = [0]
    for x0, x1 in zip(pts, pts[1:]):
        grid.append(grid[-1] + np.linalg.norm(x1 - x0) ** alpha)
    return grid


CASES = []


def add(name, method, options, points, knots, evaluate, source):
    """evaluate(u, order) -> vector of the reference spline."""
    us = evaluation_parameters(knots)
    case = {
        'name': name,
        'method': method,
        'options': options,
        'points': [vec(p) for p in points],
        'knots': [fl(k) for k in knots],
        'us': us,
        'source': source,
    }
    for key, order in (('values', 0), ('d1', 1), ('d2', 2), ('d3', 3)):
        case[key] = [vec(evaluate(u, order)) for u in us]
    assert all(len(v) == len(points[0]) for v in case['values'])
    CASES.append(case)


# --- reference wrappers -------------------------------------------------------------------------------------------


def splines_eval(curve):
    return lambda u, order: curve.evaluate(u, order)


def scipy_eval(poly):
    return lambda u, order: poly(u, order)


def splines_ends(ends):
    """Our `ends` option -> splines endconditions."""
    if ends is None:
        return 'natural'
    if isinstance(ends, str):
        return ends
    # lists: splines compares them to strings; an end may be 'natural' (issue 15's per-end cases)
    return [e if isinstance(e, str) else [float(x) for x in e] for e in ends]


def catmull_rom(name, points, *, knots=None, alpha=None, ends=None):
    closed = ends == 'closed'
    options = {}
    if knots is not None:
        options['knots'] = knots
    if alpha is not None:
        options['alpha'] = alpha
    if ends is not None:
        options['ends'] = ends
    verts = np.asarray(points, dtype=float)
    curve = splines.CatmullRom(verts, grid=knots, alpha=alpha, endconditions=splines_ends(ends))
    grid = curve.grid
    if knots is None and alpha is not None:
        assert np.allclose(grid, alpha_grid(points, alpha, closed), rtol=0, atol=0)
        assert grid[0] == 0
    add(name, 'catmull-rom', options, points, grid, splines_eval(curve), 'splines')


def per_vertex_tcb(n, closed, t, c, b):
    """Our per-point values (scalars broadcast) -> splines tcb triples (interior vertices only when open)."""

    def expand(v):
        return [v] * n if np.isscalar(v) else list(v)

    triples = list(zip(expand(t), expand(c), expand(b)))
    return triples if closed else triples[1:-1]


def kochanek_bartels(name, points, *, tension=0, continuity=0, bias=0, knots=None, alpha=None, ends=None,
                     method='kochanek-bartels'):
    closed = ends == 'closed'
    n = len(points)
    options = {}
    if knots is not None:
        options['knots'] = knots
    if alpha is not None:
        options['alpha'] = alpha
    if method == 'kochanek-bartels':
        options.update({'tension': tension, 'continuity': continuity, 'bias': bias})
    else:
        assert continuity == 0 and bias == 0
        options['tension'] = tension
    if ends is not None:
        options['ends'] = ends
    tcb = per_vertex_tcb(n, closed, tension, continuity, bias)
    verts = np.asarray(points, dtype=float)
    if not tcb:  # two-point open curve: no interior vertices
        tcb = np.zeros((0, 3))
    curve = splines.KochanekBartels(verts, grid=knots, tcb=tcb, alpha=alpha, endconditions=splines_ends(ends))
    add(name, method, options, points, curve.grid, splines_eval(curve), 'splines')


def finite_difference(name, points, *, knots=None, ends=None):
    """Uniform knots only: there finite-difference = Catmull-Rom (see the module docstring)."""
    closed = ends == 'closed'
    grid = knots if knots is not None else list(range(len(points) + (1 if closed else 0)))
    steps = np.diff(grid)
    assert np.all(steps == steps[0]), 'finite-difference reference needs an exactly uniform grid'
    options = {}
    if knots is not None:
        options['knots'] = knots
    if ends is not None:
        options['ends'] = ends
    curve = splines.CatmullRom(np.asarray(points, dtype=float), grid=knots, endconditions=splines_ends(ends))
    add(name, 'finite-difference', options, points, curve.grid, splines_eval(curve), 'splines')


def scipy_end(e):
    """One end of our `ends: [start, end]` -> SciPy's bc_type entry: a tangent vector or {derivative: 1, value} is
    (1, value), {derivative: 2, value} is (2, value), 'natural' and 'not-a-knot' are SciPy's strings."""
    if isinstance(e, str):
        return e
    if isinstance(e, dict):
        return (e['derivative'], np.asarray(e['value'], dtype=float))
    return (1, np.asarray(e, dtype=float))


def natural_scipy(name, points, knots, *, ends=None):
    closed = ends == 'closed'
    options = {'knots': knots}
    if ends is not None:
        options['ends'] = ends
    y = np.asarray(points, dtype=float)
    if closed:
        y = np.concatenate([y, y[:1]])
        bc = 'periodic'
    elif ends is None or ends == 'natural':
        bc = 'natural'
    elif ends == 'not-a-knot':
        bc = 'not-a-knot'
    else:
        bc = tuple(scipy_end(e) for e in ends)
    # extrapolate=False: with 'periodic' SciPy defaults to periodic extrapolation, which maps u_n back to u_0 and so
    # evaluates the START of segment 0 there (only d3 differs: the spline is C2). docs/design.md §4 wants the end of the
    # last segment at u_n, which is what PPoly does without wrapping; all our us are inside [u_0, u_n].
    cs = CubicSpline(np.asarray(knots, dtype=float), y, bc_type=bc, extrapolate=False)
    add(name, 'natural', options, points, knots, scipy_eval(cs), 'scipy')


def natural_splines_uniform(name, points, *, ends=None):
    """splines.Natural on its default uniform grid 0, 1, 2, ... (where its 0.3.3 start-row bug has no effect)."""
    options = {}
    if ends is not None:
        options['ends'] = ends
    curve = splines.Natural(np.asarray(points, dtype=float), endconditions=splines_ends(ends))
    add(name, 'natural', options, points, curve.grid, splines_eval(curve), 'splines')


def monotone(name, points, knots):
    p = PchipInterpolator(np.asarray(knots, dtype=float), np.asarray(points, dtype=float))
    add(name, 'monotone', {'knots': knots}, points, knots, scipy_eval(p), 'scipy')


def akima(name, method, points, knots):
    p = Akima1DInterpolator(np.asarray(knots, dtype=float), np.asarray(points, dtype=float), method=method)
    add(name, method, {'knots': knots}, points, knots, scipy_eval(p), 'scipy')


# --- data ------------------------------------------------------------------------------------------------------------

P1 = [[0.0], [2.0], [1.0], [4.0], [0.0], [-1.5], [0.5]]
P2 = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [2.5, -1.0], [5.0, -2.0], [6.5, 1.0]]
P3 = [[0.0, 0.0, 0.0], [1.0, 0.5, 2.0], [2.0, 2.0, 1.5], [0.5, 3.0, -1.0], [-1.0, 1.5, 0.5], [0.0, -0.5, 1.0]]
# A closed 2D loop (the first point is not repeated).
LOOP2 = [[1.0, 0.0], [0.3, 0.9], [-0.8, 0.6], [-1.1, -0.4], [0.0, -1.2], [0.9, -0.7]]
LOOP3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.5], [-1.0, 0.2, 1.0], [-0.3, -1.0, 0.0], [0.6, -0.6, -0.8]]
K7 = [0.0, 1.0, 3.0, 3.5, 6.0, 6.25, 8.0]  # non-uniform, 7 knots (docs/formulas.md F11's grid, extended)
K6 = [-1.0, 0.5, 1.0, 2.75, 3.0, 5.0]
KLOOP6 = [0.0, 0.7, 1.2, 2.5, 3.1, 4.0, 5.5]  # closed: n + 1 = 7 knots
KLOOP5 = [10.0, 11.5, 12.0, 13.75, 14.0, 16.0]
START2, END2 = [1.0, -0.5], [0.25, 2.0]
START3, END3 = [0.5, 1.0, -1.0], [-2.0, 0.0, 0.75]

# catmull-rom
catmull_rom('catmull-rom uniform 1D open', P1)
catmull_rom('catmull-rom alpha=0 2D open', P2, alpha=0)
catmull_rom('catmull-rom alpha=0.5 2D open', P2, alpha=0.5)
catmull_rom('catmull-rom alpha=1 2D open', P2, alpha=1)
catmull_rom('catmull-rom alpha=0.5 3D open', P3, alpha=0.5)
catmull_rom('catmull-rom knots 1D open', P1, knots=K7)
catmull_rom('catmull-rom knots 2D clamped', P2, knots=K7, ends=[START2, END2])
catmull_rom('catmull-rom knots 3D clamped', P3, knots=K6, ends=[START3, END3])
catmull_rom('catmull-rom uniform 2D closed', LOOP2, ends='closed')
catmull_rom('catmull-rom alpha=0.5 2D closed', LOOP2, alpha=0.5, ends='closed')
catmull_rom('catmull-rom alpha=1 3D closed', LOOP3, alpha=1, ends='closed')
catmull_rom('catmull-rom knots 2D closed', LOOP2, knots=KLOOP6, ends='closed')
catmull_rom('catmull-rom 3 points 2D open', P2[:3], knots=[0.0, 0.4, 2.0])
catmull_rom('catmull-rom 2 points 2D open', P2[:2], knots=[1.0, 3.0])

# kochanek-bartels
kochanek_bartels('kochanek-bartels one tcb uniform 1D open', P1, tension=0.3, continuity=-0.4, bias=0.5)
kochanek_bartels('kochanek-bartels one tcb knots 2D open', P2, tension=-0.2, continuity=0.6, bias=-0.3, knots=K7)
kochanek_bartels('kochanek-bartels one tcb alpha=0.5 3D open', P3, tension=0.1, continuity=0.2, bias=0.3, alpha=0.5)
kochanek_bartels('kochanek-bartels per-point tcb knots 2D open', P2,
                 tension=[0.9, 0.2, -0.5, 0.0, 0.7, -0.1, -0.9],
                 continuity=[-0.8, -1.0, 0.3, 0.5, 0.0, -0.6, 0.8],
                 bias=[0.5, 0.4, 0.0, -0.7, 0.25, 1.0, -0.5], knots=K7)
kochanek_bartels('kochanek-bartels per-point tcb knots 2D clamped', P2,
                 tension=[0.0, 0.2, -0.5, 0.0, 0.7, -0.1, 0.0],
                 continuity=[0.0, -1.0, 0.3, 0.5, 0.0, -0.6, 0.0],
                 bias=0.2, knots=K7, ends=[START2, END2])
kochanek_bartels('kochanek-bartels one tcb uniform 2D closed', LOOP2, tension=0.25, continuity=0.5, bias=-0.25,
                 ends='closed')
kochanek_bartels('kochanek-bartels per-point tcb knots 3D closed', LOOP3,
                 tension=[0.1, -0.3, 0.5, 0.0, 0.8],
                 continuity=[0.4, 0.0, -0.5, 1.0, -0.2],
                 bias=[-0.6, 0.3, 0.0, 0.2, 0.9], knots=KLOOP5, ends='closed')
kochanek_bartels('kochanek-bartels per-point tcb alpha=1 2D closed', LOOP2,
                 tension=[0.1, -0.3, 0.5, 0.0, 0.8, 0.2], continuity=0.3,
                 bias=[-0.6, 0.3, 0.0, 0.2, 0.9, -0.4], alpha=1, ends='closed')

# cardinal = KB with tcb = (tension, 0, 0)
kochanek_bartels('cardinal tension=0.5 uniform 1D open', P1, tension=0.5, method='cardinal')
kochanek_bartels('cardinal tension=-0.3 knots 2D open', P2, tension=-0.3, knots=K7, method='cardinal')
kochanek_bartels('cardinal per-point tension knots 3D clamped', P3, tension=[0.5, 0.1, 0.9, -0.4, 0.3, -0.5],
                 knots=K6, ends=[START3, END3], method='cardinal')
kochanek_bartels('cardinal tension=0.4 knots 2D closed', LOOP2, tension=0.4, knots=KLOOP6, ends='closed',
                 method='cardinal')

# finite-difference (uniform knots only; equals Catmull-Rom there)
finite_difference('finite-difference uniform 1D open', P1)
finite_difference('finite-difference uniform spacing 0.5 2D open', P2, knots=[2.0 + 0.5 * i for i in range(len(P2))])
finite_difference('finite-difference uniform 3D clamped', P3, ends=[START3, END3])
finite_difference('finite-difference uniform 2D closed', LOOP2, ends='closed')

# natural (SciPy CubicSpline)
natural_scipy('natural knots 1D natural-ends', P1, K7)
natural_scipy('natural knots 2D natural-ends', P2, K7)
natural_scipy('natural knots 3D natural-ends', P3, K6)
natural_scipy('natural knots 2D clamped', P2, K7, ends=[START2, END2])
natural_scipy('natural knots 3D clamped', P3, K6, ends=[START3, END3])
natural_scipy('natural knots 1D not-a-knot', P1, K7, ends='not-a-knot')
natural_scipy('natural knots 2D not-a-knot', P2, K7, ends='not-a-knot')
natural_scipy('natural 4 points not-a-knot 1D', P1[:4], [0.0, 0.5, 2.0, 2.25], ends='not-a-knot')
natural_scipy('natural 3 points not-a-knot 2D', P2[:3], [0.0, 0.4, 2.0], ends='not-a-knot')
natural_scipy('natural 2 points not-a-knot 2D', P2[:2], [1.0, 3.0], ends='not-a-knot')
natural_scipy('natural 2 points natural-ends 1D', P1[:2], [0.0, 2.5])
natural_scipy('natural 3 points natural-ends 2D', P2[:3], [0.0, 0.4, 2.0])
natural_scipy('natural knots 2D closed', LOOP2, KLOOP6, ends='closed')
natural_scipy('natural knots 3D closed', LOOP3, KLOOP5, ends='closed')
natural_scipy('natural 3 points 2D closed', LOOP2[:3], [0.0, 1.0, 2.5, 3.0], ends='closed')
natural_scipy('natural 2 points 1D closed', [[0.0], [2.0]], [0.0, 1.0, 3.5], ends='closed')
# Uniform grid: splines.Natural (unaffected by its start-row bug) agrees.
natural_splines_uniform('natural uniform 2D natural-ends', P2)
natural_splines_uniform('natural uniform 3D clamped', P3, ends=[START3, END3])
natural_splines_uniform('natural uniform 2D closed', LOOP2, ends='closed')

# monotone (PCHIP)
MONO1 = [[0.0], [0.0], [1.0], [3.0], [3.0], [3.0], [2.0], [-1.0], [0.5], [0.5], [4.0]]
MONO_K = [0.0, 0.5, 1.0, 2.5, 3.0, 3.2, 4.0, 6.0, 6.5, 8.0, 9.0]
monotone('monotone knots 1D flats and extrema', MONO1, MONO_K)
# End slopes: the start/end rule overshoots 3*delta and is clipped to it (sign(delta0) != sign(delta1)).
monotone('monotone uniform 1D clipped end slopes', [[0.0], [1.0], [-9.0], [-8.5], [0.5], [-9.5], [-8.5]],
         [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
# End slope whose sign differs from the first secant's: set to 0.
monotone('monotone uniform 1D zeroed end slopes', [[0.0], [0.1], [5.0], [5.2], [5.1], [0.0]],
         [0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
monotone('monotone knots 2D componentwise', P2, K7)
monotone('monotone knots 3D componentwise', P3, K6)
monotone('monotone 3 points 1D', [[0.0], [1.0], [1.5]], [0.0, 2.0, 2.5])

# akima / makima
AK1 = [[0.0], [1.0], [2.0], [3.0], [4.0], [2.0], [2.0], [2.0], [2.0], [5.0], [4.5]]  # linear and flat runs
AK_K = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.5, 6.0, 7.5, 8.0, 10.0]
for m in ('akima', 'makima'):
    akima(f'{m} knots 1D linear and flat runs', m, AK1, AK_K)
    akima(f'{m} knots 1D', m, P1, K7)
    akima(f'{m} knots 2D', m, P2, K7)
    akima(f'{m} knots 3D', m, P3, K6)
    akima(f'{m} 3 points 2D', m, P2[:3], [0.0, 0.4, 2.0])

# --- issue 15: SciPy's end conditions per end, `ends: [start, end]` -------------------------------------------------
# Appended after every earlier case, so that the shared RNG gives the earlier cases the same `us` (bit-identical).
# Each end is a tangent vector, {derivative: 1, value}, 'natural', 'not-a-knot' or {derivative: 2, value}; every pair
# of the five, on 7 (2-D), 4 (1-D), 3 (3-D) and 2 (2-D) points, against CubicSpline(bc_type=(start, end)).


def end_forms(dim, k):
    """The five forms of one end for a spline of dimension `dim`; k varies the values."""
    a = [0.75 - 0.5 * j + 0.25 * k for j in range(dim)]
    b = [-1.5 + 0.625 * j - 0.5 * k for j in range(dim)]
    return [
        ('tangent', a),
        ('d1', {'derivative': 1, 'value': b}),
        ('natural', 'natural'),
        ('not-a-knot', 'not-a-knot'),
        ('d2', {'derivative': 2, 'value': [2.5 - 1.25 * j + 0.5 * k for j in range(dim)]}),
    ]


PER_END_SETS = [
    ('2D 7 points', P2, K7),
    ('1D 4 points', P1[:4], [0.0, 0.5, 2.0, 2.25]),
    ('3D 3 points', P3[:3], [0.0, 0.4, 2.0]),
    ('2D 2 points', P2[:2], [1.0, 3.0]),
]
for label, pts, kn in PER_END_SETS:
    dim = len(pts[0])
    for sname, start in end_forms(dim, 0):
        for ename, end in end_forms(dim, 1):
            natural_scipy(f'natural per-end {label} ({sname}, {ename})', pts, kn, ends=[start, end])
# The two named cases, with SciPy's exact spelling: ((1, 0), ...) as a zero first derivative.
natural_scipy('natural per-end 2D 7 points (not-a-knot, (1, 0))', P2, K7,
              ends=['not-a-knot', {'derivative': 1, 'value': [0.0, 0.0]}])
natural_scipy('natural per-end 3D 6 points ((1, a), (2, b))', P3, K6,
              ends=[{'derivative': 1, 'value': START3}, {'derivative': 2, 'value': END3}])

# Local rules with one natural and one clamped end: splines takes endconditions=(start, end), each 'natural' or a
# tangent.
catmull_rom('catmull-rom per-end 2D (natural, tangent)', P2, knots=K7, ends=['natural', END2])
catmull_rom('catmull-rom per-end 3D (tangent, natural)', P3, alpha=0.5, ends=[START3, 'natural'])
kochanek_bartels('kochanek-bartels per-end 2D (tangent, natural)', P2, tension=0.2, continuity=-0.3, bias=0.1,
                 knots=K7, ends=[START2, 'natural'])

names = [c['name'] for c in CASES]
assert len(names) == len(set(names)), 'case names must be unique'

doc = {
    'description': 'Reference values and derivatives (orders 1-3 w.r.t. u) of Hermite tangent rules, from the Python '
                   'package splines and SciPy. Generated by scripts/gen-reference.py; do not edit by hand.',
    'provenance': {
        'python': platform.python_version(),
        'numpy': np.__version__,
        'scipy': scipy.__version__,
        'splines': splines.__version__,
        'command': COMMAND,
        'date': datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d'),
        'platform': platform.platform(),
    },
    'cases': CASES,
}

# --append keeps the cases already in the fixture verbatim and appends the new ones (by name). splines evaluates
# through NumPy matrix products whose last bit depends on the machine's SIMD kernels (AVX-512 or not), so a full
# regeneration elsewhere moves some splines cases by an ulp; appending keeps the committed cases bit-identical. The
# regenerated values of the kept cases are checked against the committed ones (1e-14 of the case scale, ~45 ulps; 1.4e-15 observed).
if '--append' in sys.argv[1:]:
    with open(OUT, encoding='utf-8') as f:
        old = json.load(f)
    kept = {c['name']: c for c in old['cases']}
    worst = 0.0
    for c in CASES:
        k = kept.get(c['name'])
        if k is None:
            continue
        for key in ('values', 'd1', 'd2', 'd3'):
            s = max([1.0] + [abs(x) for row in k[key] for x in row])
            for r0, r1 in zip(k[key], c[key]):
                for x0, x1 in zip(r0, r1):
                    worst = max(worst, abs(x0 - x1) / s)
    assert worst <= 1e-14, f'a kept case moved by {worst} of its scale: more than rounding (SIMD) differences'
    new = [c for c in CASES if c['name'] not in kept]
    old['cases'] = old['cases'] + new
    old['provenance'].setdefault('appended', []).append({
        'cases': len(new),
        'date': doc['provenance']['date'],
        'platform': doc['provenance']['platform'],
        'kept cases regenerated within': worst,
    })
    doc = old
    print(f'kept {len(kept)} cases (regenerated within {worst:.2e} of their scale), appended {len(new)}', file=sys.stderr)

os.makedirs(os.path.dirname(OUT), exist_ok=True)
with open(OUT, 'w', encoding='utf-8') as f:
    json.dump(doc, f, separators=(',', ':'), allow_nan=False)
    f.write('\n')
print(f'wrote {len(CASES)} cases, {os.path.getsize(OUT)} bytes to {os.path.relpath(OUT)}', file=sys.stderr)
