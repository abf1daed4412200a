//! The `optimal` squeeze's solver against an independent exact LP solver: brute-force
//! vertex enumeration of the full programme in (s, t, m, v) (every 4-constraint
//! subsystem solved, the feasible vertices kept, the lexicographic minimum of
//! (v, s) taken). The programme is pointed (t and m are bounded by the cone
//! rows, v ≥ 0, s by the normal-force row), so its optimum is a vertex.
//! 10⁴ random problems for each of: feasible, infeasible (a force cap below what
//! the load needs) and degenerate (μ = 0, zero loads, offsets at the slope
//! breakpoint, equal predictions, f_min = f_max) cases.

use dualarm::control::grasp_force_optimization::{optimal_internal_wrench, InternalWrench, PadCones};
use dualarm::plant::ContactWrench;

/// One LP row `g · (s, t, m, v) ≤ h`.
type Row = ([f64; 4], f64);

fn rows(p: &[ContactWrench; 2], c: &PadCones) -> Vec<Row> {
    let (kl, kw, w, l, dy) = (c.friction_slope, c.moment_slope, c.half_width, c.width, c.offset_difference);
    let (a1, b1, c1, a2, b2, c2) = (p[0].f, p[0].lambda, p[0].n, p[1].f, p[1].lambda, p[1].n);
    let mut r = Vec::new();
    for sg in [1.0, -1.0] {
        // sg (b1 + t) ≤ kl (a1 + s) + v
        r.push(([-kl, sg, 0.0, -1.0], kl * a1 - sg * b1));
        // sg (b2 − t) ≤ kl (a2 + s) + v
        r.push(([-kl, -sg, 0.0, -1.0], kl * a2 - sg * b2));
        // sg (c1 + m) ≤ kw (a1 + s) + w v
        r.push(([-kw, 0.0, sg, -w], kw * a1 - sg * c1));
        // sg (c2 + dy s − l t − m) ≤ kw (a2 + s) + w v
        r.push(([sg * dy - kw, -sg * l, -sg, -w], kw * a2 - sg * c2));
    }
    for a in [a1, a2] {
        // a + s ≥ f_min − v
        r.push(([-1.0, 0.0, 0.0, -1.0], a - c.min_normal_force));
        if c.max_normal_force.is_finite() {
            r.push(([1.0, 0.0, 0.0, -1.0], c.max_normal_force - a));
        }
    }
    r.push(([0.0, 0.0, 0.0, -1.0], 0.0));
    r
}

/// Solves the 4×4 system by Gaussian elimination with partial pivoting; None if singular.
fn solve4(mut a: [[f64; 5]; 4]) -> Option<[f64; 4]> {
    let scale = a.iter().flat_map(|r| r[..4].iter()).fold(0.0f64, |m, x| m.max(x.abs())).max(1.0);
    for col in 0..4 {
        let piv = (col..4).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs())).unwrap();
        if a[piv][col].abs() < 1e-12 * scale {
            return None;
        }
        a.swap(col, piv);
        for row in 0..4 {
            if row != col {
                let f = a[row][col] / a[col][col];
                for k in col..5 {
                    a[row][k] -= f * a[col][k];
                }
            }
        }
    }
    Some([a[0][4] / a[0][0], a[1][4] / a[1][1], a[2][4] / a[2][2], a[3][4] / a[3][3]])
}

/// The lexicographic minimum of (v, s) over the vertices: (v*, s*).
fn brute_force(p: &[ContactWrench; 2], c: &PadCones) -> (f64, f64) {
    let r = rows(p, c);
    let n = r.len();
    let mut best: Option<(f64, f64)> = None;
    let mut vertices = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                for l in k + 1..n {
                    let mut a = [[0.0; 5]; 4];
                    for (row, &idx) in [i, j, k, l].iter().enumerate() {
                        a[row][..4].copy_from_slice(&r[idx].0);
                        a[row][4] = r[idx].1;
                    }
                    let Some(x) = solve4(a) else { continue };
                    let ok = r.iter().all(|(g, h)| g.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>() <= h + 1e-9 * (1.0 + h.abs()));
                    if ok {
                        vertices.push(x);
                    }
                }
            }
        }
    }
    let v_star = vertices.iter().map(|x| x[3]).fold(f64::INFINITY, f64::min);
    for x in &vertices {
        if x[3] <= v_star + 1e-9 * (1.0 + v_star.abs()) {
            best = Some(match best {
                None => (x[3], x[0]),
                Some((v, s)) => (v.min(x[3]), s.min(x[0])),
            });
        }
    }
    best.expect("the programme always has a vertex")
}

/// Every constraint of `y` holds with its own violation, to `tol`.
fn satisfies(p: &[ContactWrench; 2], c: &PadCones, y: &InternalWrench, tol: f64) -> bool {
    rows(p, c).iter().all(|(g, h)| {
        let x = [y.squeeze, y.tangential, y.moment, y.violation];
        g.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>() <= h + tol * (1.0 + h.abs())
    })
}

/// A small deterministic generator (SplitMix64), so the test needs no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[((self.next() * v.len() as f64) as usize).min(v.len() - 1)]
    }
}

fn random_wrench(rng: &mut Rng) -> ContactWrench {
    ContactWrench { f: rng.uniform(-100.0, 200.0), lambda: rng.uniform(-100.0, 100.0), n: rng.uniform(-5.0, 5.0) }
}

fn random_cones(rng: &mut Rng) -> PadCones {
    let margin = rng.uniform(0.0, 0.5);
    let w = rng.uniform(0.01, 0.1);
    let f_min = rng.uniform(0.0, 20.0);
    PadCones {
        friction_slope: (1.0 - margin) * rng.uniform(0.1, 2.0),
        moment_slope: (1.0 - margin) * w,
        half_width: w,
        width: rng.uniform(0.1, 0.5),
        offset_difference: rng.uniform(-0.05, 0.05),
        min_normal_force: f_min,
        max_normal_force: f64::INFINITY,
    }
}

fn check(p: &[ContactWrench; 2], c: &PadCones, what: &str) -> bool {
    let y = optimal_internal_wrench(p, c);
    let (v, s) = brute_force(p, c);
    let tol = |x: f64| 1e-9 * x.abs().max(1.0);
    assert!((y.violation - v).abs() <= tol(v), "{what}: violation {} against {v}\n{p:?}\n{c:?}", y.violation);
    assert!((y.squeeze - s).abs() <= tol(s), "{what}: squeeze {} against {s}\n{p:?}\n{c:?}", y.squeeze);
    assert!(satisfies(p, c, &y, 1e-9), "{what}: the returned wrench breaks a constraint\n{y:?}\n{p:?}\n{c:?}");
    y.infeasible()
}

const CASES: usize = 10_000;

#[test]
fn matches_vertex_enumeration_on_feasible_problems() {
    let mut rng = Rng(1);
    let mut turned = 0;
    for _ in 0..CASES {
        let p = [random_wrench(&mut rng), random_wrench(&mut rng)];
        let c = random_cones(&mut rng);
        let infeasible = check(&p, &c, "uncapped");
        // without a cap, squeezing harder always helps unless the offsets turn the
        // pads' wrenches faster than the cones open: |ΔY| ≥ k_λ L + 2 k_w
        if c.offset_difference.abs() < c.friction_slope * c.width + 2.0 * c.moment_slope {
            assert!(!infeasible, "{p:?} {c:?}");
        } else {
            turned += 1;
        }
    }
    println!("{turned} of {CASES} uncapped problems with offsets beyond the breakpoint");
}

#[test]
fn matches_vertex_enumeration_on_infeasible_problems() {
    let mut rng = Rng(2);
    let mut infeasible = 0;
    for _ in 0..CASES {
        let p = [random_wrench(&mut rng), random_wrench(&mut rng)];
        let mut c = random_cones(&mut rng);
        // a cap at most what the tangential load alone needs
        let need = p[0].lambda.abs().max(p[1].lambda.abs()) / c.friction_slope;
        c.max_normal_force = c.min_normal_force + rng.uniform(0.0, need.max(1.0));
        infeasible += usize::from(check(&p, &c, "capped"));
    }
    println!("{infeasible} of {CASES} capped problems infeasible");
    assert!(infeasible > CASES / 2, "the generator must produce mostly infeasible problems: {infeasible}");
}

#[test]
fn matches_vertex_enumeration_on_degenerate_problems() {
    let mut rng = Rng(3);
    let mut infeasible = 0;
    for k in 0..CASES {
        // dyadic values: the degenerate coincidences below hold exactly in floating point
        let mut c = PadCones {
            friction_slope: rng.pick(&[0.0, 0.5, 1.0]),
            moment_slope: rng.pick(&[0.0, 0.0625]),
            half_width: 0.0625,
            width: 0.25,
            offset_difference: 0.0,
            min_normal_force: rng.pick(&[0.0, 8.0]),
            max_normal_force: rng.pick(&[f64::INFINITY, 8.0, 16.0]),
        };
        c.max_normal_force = c.max_normal_force.max(c.min_normal_force);
        // ΔY at a breakpoint: one pair's slope k_λ ± (2 k_w ∓ ΔY)/L is exactly 0
        c.offset_difference =
            rng.pick(&[0.0, c.friction_slope * c.width + 2.0 * c.moment_slope, -(c.friction_slope * c.width + 2.0 * c.moment_slope), 2.0 * c.moment_slope]);
        let pick =
            |rng: &mut Rng| ContactWrench { f: rng.pick(&[0.0, 4.0, -4.0, 16.0]), lambda: rng.pick(&[0.0, 2.0, -2.0, 8.0]), n: rng.pick(&[0.0, 0.25, -0.25]) };
        let p1 = pick(&mut rng);
        let p = if k % 3 == 0 { [p1, p1] } else { [p1, pick(&mut rng)] };
        infeasible += usize::from(check(&p, &c, "degenerate"));
    }
    println!("{infeasible} of {CASES} degenerate problems infeasible");
    assert!(infeasible > CASES / 10 && infeasible < CASES * 9 / 10, "{infeasible}");
}
