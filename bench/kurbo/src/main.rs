//! The kurbo peer of Hermite's benchmark. Usage: `hermite-kurbo-peer <input.json> <output.json> [override-json]`.
//!
//! One command per call (`"command"` in the input): eval, arclen, inv_arclen, nearest, flatten, offset, fit. Each
//! runs kurbo's own calls the way a kurbo user writes them, times them like `bench/lib/timing.mjs` (warm-up, rounds,
//! the median over rounds of the mean time per operation) and writes the results (values, lengths, points, cubics)
//! so that the JavaScript side measures the errors with its own reference. The interface is in README.md.

use std::hint::black_box;
use std::time::Instant;

use kurbo::offset::offset_cubic;
use kurbo::simplify::SimplifyBezPath;
use kurbo::{
    fit_to_bezpath, fit_to_bezpath_opt, BezPath, CubicBez, ParamCurve, ParamCurveArclen, ParamCurveExtrema,
    ParamCurveNearest, PathEl, PathSeg, Point, Rect, Shape,
};
use serde_json::{json, Map, Value};

const KURBO_VERSION: &str = "0.13.1";

/// The timing settings, with the names and defaults of bench/lib/timing.mjs (full mode).
struct Timing {
    warmup_ms: f64,
    warmup_ops: usize,
    rounds: usize,
    min_round_ms: f64,
    max_reps_per_round: usize,
}

impl Timing {
    fn from(v: Option<&Value>) -> Timing {
        let get = |k: &str, d: f64| v.and_then(|o| o.get(k)).and_then(Value::as_f64).unwrap_or(d);
        Timing {
            warmup_ms: get("warmupMs", 400.0),
            warmup_ops: get("warmupOps", 3.0) as usize,
            rounds: (get("rounds", 9.0) as usize).max(1),
            min_round_ms: get("minRoundMs", 60.0),
            max_reps_per_round: (get("maxRepsPerRound", 10_000.0) as usize).max(1),
        }
    }
}

/// Times `op` (with an untimed `prepare` before each call). Returns the median ms per call and every round's mean.
fn time_op<S, R>(t: &Timing, mut prepare: impl FnMut() -> S, mut op: impl FnMut(S) -> R) -> (f64, Vec<f64>) {
    let start = Instant::now();
    let mut k = 0;
    while k < t.warmup_ops || start.elapsed().as_secs_f64() * 1e3 < t.warmup_ms {
        let s = prepare();
        black_box(op(black_box(s)));
        k += 1;
    }
    let mut rounds = Vec::with_capacity(t.rounds);
    for _ in 0..t.rounds {
        let mut total = 0.0;
        let mut reps = 0;
        loop {
            let s = prepare();
            let t0 = Instant::now();
            black_box(op(black_box(s)));
            total += t0.elapsed().as_secs_f64() * 1e3;
            reps += 1;
            if total >= t.min_round_ms || reps >= t.max_reps_per_round {
                break;
            }
        }
        rounds.push(total / reps as f64);
    }
    let mut sorted = rounds.clone();
    sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let mid = sorted.len() / 2;
    let median = if sorted.len() % 2 == 1 { sorted[mid] } else { 0.5 * (sorted[mid - 1] + sorted[mid]) };
    (median, rounds)
}

fn floats(input: &Value, key: &str) -> Vec<f64> {
    input
        .get(key)
        .and_then(Value::as_array)
        .unwrap_or_else(|| fail(&format!("input: \"{key}\" must be an array of numbers")))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| fail(&format!("input: \"{key}\" holds a non-number"))))
        .collect()
}

fn number(input: &Value, key: &str) -> f64 {
    input.get(key).and_then(Value::as_f64).unwrap_or_else(|| fail(&format!("input: \"{key}\" must be a number")))
}

fn fail(message: &str) -> ! {
    eprintln!("hermite-kurbo-peer: {message}");
    std::process::exit(2);
}

/// The input's cubics: `beziers` holds 8 numbers per segment (x0 y0 x1 y1 x2 y2 x3 y3).
fn cubics(input: &Value) -> Vec<CubicBez> {
    let b = floats(input, "beziers");
    if b.len() % 8 != 0 || b.is_empty() {
        fail("input: \"beziers\" must hold 8 numbers per segment");
    }
    b.chunks_exact(8)
        .map(|c| CubicBez::new((c[0], c[1]), (c[2], c[3]), (c[4], c[5]), (c[6], c[7])))
        .collect()
}

/// One BezPath (move_to, then one curve_to per segment), as a kurbo user holds a spline.
fn bezpath(cs: &[CubicBez]) -> BezPath {
    let mut path = BezPath::new();
    path.move_to(cs[0].p0);
    for c in cs {
        path.curve_to(c.p1, c.p2, c.p3);
    }
    path
}

/// A path's segments as flat cubics (8 numbers each; lines and quadratics raised exactly) and the number of
/// subpaths (move_to elements).
fn path_cubics(path: &BezPath, out: &mut Vec<f64>) -> usize {
    for seg in path.segments() {
        let c = match seg {
            PathSeg::Cubic(c) => c,
            PathSeg::Quad(q) => q.raise(),
            PathSeg::Line(l) => CubicBez::new(l.p0, l.p0.lerp(l.p1, 1.0 / 3.0), l.p0.lerp(l.p1, 2.0 / 3.0), l.p1),
        };
        out.extend_from_slice(&[c.p0.x, c.p0.y, c.p1.x, c.p1.y, c.p2.x, c.p2.y, c.p3.x, c.p3.y]);
    }
    path.elements().iter().filter(|e| matches!(e, PathEl::MoveTo(_))).count()
}

fn timing_json(ms: f64, rounds: &[f64]) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("ms".into(), json!(ms));
    m.insert("roundsMs".into(), json!(rounds));
    m
}

/// W1: `count` points evenly in u over the spline, u_j = j·segments/(count − 1), each by `CubicBez::eval` on its
/// segment (the loop of the JS peers).
fn eval(input: &Value, t: &Timing) -> Value {
    let cs = cubics(input);
    let count = number(input, "count") as usize;
    let n = cs.len();
    let mut out = vec![0.0; 2 * count];
    let (ms, rounds) = time_op(
        t,
        || (),
        |_| {
            for j in 0..count {
                let u = (j * n) as f64 / (count - 1) as f64;
                let i = (u.floor() as usize).min(n - 1);
                let p = cs[i].eval(u - i as f64);
                out[2 * j] = p.x;
                out[2 * j + 1] = p.y;
            }
        },
    );
    let mut m = timing_json(ms, &rounds);
    m.insert("points".into(), json!(out));
    Value::Object(m)
}

/// W2: the total length, `Shape::perimeter(accuracy)` on the BezPath (the sum of each segment's `arclen`), at each
/// accuracy.
fn arclen(input: &Value, t: &Timing) -> Value {
    let path = bezpath(&cubics(input));
    let results: Vec<Value> = floats(input, "accuracies")
        .into_iter()
        .map(|accuracy| {
            let mut length = 0.0;
            let (ms, rounds) = time_op(t, || (), |_| length = path.perimeter(accuracy));
            let mut m = timing_json(ms, &rounds);
            m.insert("accuracy".into(), json!(accuracy));
            m.insert("length".into(), json!(length));
            Value::Object(m)
        })
        .collect();
    json!({ "results": results })
}

/// W3: `count` points at equal arc length, cold: inside the timing, each segment's `arclen(accuracy)` (the table),
/// then per point the segment holding s_j = j·L/(count − 1) and `inv_arclen(s_j − start, accuracy)` on it.
fn inv_arclen(input: &Value, t: &Timing) -> Value {
    let cs = cubics(input);
    let count = number(input, "count") as usize;
    let results: Vec<Value> = floats(input, "accuracies")
        .into_iter()
        .map(|accuracy| {
            let mut out = vec![0.0; 2 * count];
            let (ms, rounds) = time_op(
                t,
                || (),
                |_| {
                    let lengths: Vec<f64> = cs.iter().map(|c| c.arclen(accuracy)).collect();
                    let total: f64 = lengths.iter().sum();
                    let mut i = 0;
                    let mut start = 0.0;
                    for j in 0..count {
                        let s = if j == count - 1 { total } else { total * j as f64 / (count - 1) as f64 };
                        while i + 1 < cs.len() && s > start + lengths[i] {
                            start += lengths[i];
                            i += 1;
                        }
                        let tt = cs[i].inv_arclen(s - start, accuracy);
                        let p = cs[i].eval(tt);
                        out[2 * j] = p.x;
                        out[2 * j + 1] = p.y;
                    }
                },
            );
            let mut m = timing_json(ms, &rounds);
            m.insert("accuracy".into(), json!(accuracy));
            m.insert("points".into(), json!(out));
            Value::Object(m)
        })
        .collect();
    json!({ "results": results })
}

/// The squared distance from `p` to a rectangle (0 inside).
fn box_distance_sq(r: &Rect, p: Point) -> f64 {
    let dx = (r.x0 - p.x).max(0.0).max(p.x - r.x1);
    let dy = (r.y0 - p.y).max(0.0).max(p.y - r.y1);
    dx * dx + dy * dy
}

/// W4: per query, every segment whose tight bounding box (`bounding_box()`, built once, untimed; its time is
/// reported) can beat the best squared distance so far gets `nearest(q, accuracy)`. Two ways to cull, each timed:
/// `"index"` visits the segments in order and skips a box that cannot beat the best so far; `"sorted"` sorts the
/// boxes by their distance to q first and stops at the first box that cannot beat it (fewer `nearest` calls).
fn nearest(input: &Value, t: &Timing) -> Value {
    let cs = cubics(input);
    let q = floats(input, "queries");
    let accuracy = number(input, "accuracy");
    let n = q.len() / 2;
    let t_box = Instant::now();
    let boxes: Vec<Rect> = cs.iter().map(ParamCurveExtrema::bounding_box).collect();
    let box_ms = t_box.elapsed().as_secs_f64() * 1e3;
    let mut results = Vec::new();
    for cull in ["index", "sorted"] {
        let mut distance = vec![0.0; n];
        let mut param = vec![0.0; n];
        let mut segment = vec![0usize; n];
        let mut visited = 0usize;
        let mut order: Vec<(f64, usize)> = Vec::with_capacity(cs.len());
        let (ms, rounds) = time_op(
            t,
            || (),
            |_| {
                visited = 0;
                for k in 0..n {
                    let p = Point::new(q[2 * k], q[2 * k + 1]);
                    let mut best = f64::INFINITY;
                    let (mut bi, mut bt) = (0, 0.0);
                    let mut visit = |i: usize, best: &mut f64| {
                        visited += 1;
                        let r = cs[i].nearest(p, accuracy);
                        if r.distance_sq < *best {
                            *best = r.distance_sq;
                            bi = i;
                            bt = r.t;
                        }
                    };
                    if cull == "index" {
                        for i in 0..cs.len() {
                            if box_distance_sq(&boxes[i], p) < best {
                                visit(i, &mut best);
                            }
                        }
                    } else {
                        order.clear();
                        order.extend(boxes.iter().enumerate().map(|(i, b)| (box_distance_sq(b, p), i)));
                        order.sort_unstable_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
                        for &(d, i) in order.iter() {
                            if d >= best {
                                break;
                            }
                            visit(i, &mut best);
                        }
                    }
                    distance[k] = best.sqrt();
                    param[k] = bt;
                    segment[k] = bi;
                }
            },
        );
        let mut m = timing_json(ms, &rounds);
        m.insert("cull".into(), json!(cull));
        m.insert("visitedPerQuery".into(), json!(visited as f64 / n as f64));
        m.insert("distances".into(), json!(distance));
        m.insert("t".into(), json!(param));
        m.insert("segments".into(), json!(segment));
        results.push(Value::Object(m));
    }
    json!({ "accuracy": accuracy, "boxMs": box_ms, "results": results })
}

/// W5: `kurbo::flatten(&path, tolerance, callback)` on the BezPath, the points collected in a Vec.
fn flatten(input: &Value, t: &Timing) -> Value {
    let path = bezpath(&cubics(input));
    let tolerance = number(input, "tolerance");
    let mut out: Vec<f64> = Vec::with_capacity(1 << 16);
    let (ms, rounds) = time_op(
        t,
        || (),
        |_| {
            out.clear();
            kurbo::flatten(&path, tolerance, |el| match el {
                PathEl::MoveTo(p) | PathEl::LineTo(p) => {
                    out.push(p.x);
                    out.push(p.y);
                }
                _ => {}
            });
        },
    );
    let mut m = timing_json(ms, &rounds);
    m.insert("count".into(), json!(out.len() / 2));
    m.insert("points".into(), json!(out));
    Value::Object(m)
}

/// Issue 14: the offset by `distance` of every segment, `kurbo::offset::offset_cubic(c, d, tolerance, &mut tmp)`,
/// one subpath per source segment, at each tolerance.
fn offset(input: &Value, t: &Timing) -> Value {
    let cs = cubics(input);
    let d = number(input, "distance");
    let results: Vec<Value> = floats(input, "tolerances")
        .into_iter()
        .map(|tolerance| {
            let mut pieces: Vec<BezPath> = Vec::new();
            let (ms, rounds) = time_op(
                t,
                || (),
                |_| {
                    pieces.clear();
                    let mut tmp = BezPath::new();
                    for c in &cs {
                        offset_cubic(*c, d, tolerance, &mut tmp);
                        pieces.push(tmp.clone());
                    }
                },
            );
            let mut flat = Vec::new();
            let mut subpaths = 0;
            for p in &pieces {
                subpaths += path_cubics(p, &mut flat);
            }
            let mut m = timing_json(ms, &rounds);
            m.insert("tolerance".into(), json!(tolerance));
            m.insert("count".into(), json!(flat.len() / 8));
            m.insert("subpaths".into(), json!(subpaths));
            m.insert("cubics".into(), json!(flat));
            Value::Object(m)
        })
        .collect();
    json!({ "distance": d, "results": results })
}

/// Issue 14: a smooth fit of the polyline through `points`: `fit_to_bezpath` and/or `fit_to_bezpath_opt` on
/// `SimplifyBezPath::new(polyline)` (kurbo's ParamCurveFit source for a path), at each tolerance.
fn fit(input: &Value, t: &Timing) -> Value {
    let pts = floats(input, "points");
    if pts.len() < 4 || pts.len() % 2 != 0 {
        fail("input: \"points\" must hold x, y pairs, at least two points");
    }
    let mut polyline = BezPath::new();
    polyline.move_to((pts[0], pts[1]));
    for p in pts[2..].chunks_exact(2) {
        polyline.line_to((p[0], p[1]));
    }
    let methods: Vec<String> = match input.get("methods").and_then(Value::as_array) {
        Some(a) => a.iter().filter_map(|m| m.as_str().map(String::from)).collect(),
        None => vec!["fit_to_bezpath".into(), "fit_to_bezpath_opt".into()],
    };
    let mut results = Vec::new();
    for tolerance in floats(input, "tolerances") {
        for method in &methods {
            let mut result = BezPath::new();
            let (ms, rounds) = time_op(
                t,
                || SimplifyBezPath::new(polyline.iter()),
                |source| {
                    result = match method.as_str() {
                        "fit_to_bezpath" => fit_to_bezpath(&source, tolerance),
                        "fit_to_bezpath_opt" => fit_to_bezpath_opt(&source, tolerance),
                        other => fail(&format!("fit: unknown method \"{other}\"")),
                    };
                },
            );
            let mut flat = Vec::new();
            let subpaths = path_cubics(&result, &mut flat);
            let mut m = timing_json(ms, &rounds);
            m.insert("method".into(), json!(method));
            m.insert("tolerance".into(), json!(tolerance));
            m.insert("count".into(), json!(flat.len() / 8));
            m.insert("subpaths".into(), json!(subpaths));
            m.insert("cubics".into(), json!(flat));
            results.push(Value::Object(m));
        }
    }
    json!({ "results": results })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 && args.len() != 4 {
        fail("usage: hermite-kurbo-peer <input.json> <output.json> [override-json]");
    }
    let text = std::fs::read_to_string(&args[1]).unwrap_or_else(|e| fail(&format!("cannot read {}: {e}", args[1])));
    let mut input: Value = serde_json::from_str(&text).unwrap_or_else(|e| fail(&format!("input is not JSON: {e}")));
    // The optional third argument: a JSON object whose keys replace the input's (the timing, one accuracy, …), so
    // that the bench writes the geometry once and runs one round at a time, interleaved with its own cases.
    if let Some(extra) = args.get(3) {
        let extra: Value = serde_json::from_str(extra).unwrap_or_else(|e| fail(&format!("override is not JSON: {e}")));
        if let (Value::Object(m), Value::Object(e)) = (&mut input, extra) {
            m.extend(e);
        } else {
            fail("input and override must be JSON objects");
        }
    }
    let command = input.get("command").and_then(Value::as_str).unwrap_or_else(|| fail("input: no \"command\""));
    let timing = Timing::from(input.get("timing"));
    let mut output = match command {
        "eval" => eval(&input, &timing),
        "arclen" => arclen(&input, &timing),
        "inv_arclen" => inv_arclen(&input, &timing),
        "nearest" => nearest(&input, &timing),
        "flatten" => flatten(&input, &timing),
        "offset" => offset(&input, &timing),
        "fit" => fit(&input, &timing),
        other => fail(&format!("unknown command \"{other}\"")),
    };
    if let Value::Object(m) = &mut output {
        m.insert("command".into(), json!(command));
        m.insert("kurbo".into(), json!(KURBO_VERSION));
    }
    let text = serde_json::to_string(&output).unwrap();
    std::fs::write(&args[2], text).unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", args[2])));
}
