//! The least value of `f = sum_k c_k Y_k` on the unit sphere for `3 <= lmax <= 64`: the
//! function on a grid (by separated sums, `O(lmax^3)`), Newton's method on the sphere from
//! the best grid points, and a bound from Bernstein's inequality on every cell of the grid
//! that no point of the cell is below the minimum found; cells where the bound fails seed
//! more Newton runs.
//!
//! **Grid.** `NT = 2 (lmax+1)` rings at `t_j = (j + 1/2) pi / NT` and `NP = 4 (lmax+1)`
//! azimuths `p_i = 2 pi i / NP` (spacing `pi / NT` in `t` and on the equator). On ring `j`,
//! `f(t_j, p) = sum_m A_m cos m p + B_m sin m p` with `A_m = sum_l c_{l,m} Nbar_l^m(z_j)`
//! and `B_m` from `c_{l,-m}` (MATH.md (25)): `O(lmax^2)` per ring for the Legendre columns
//! (`legendre::recurrence`, shared with the projections by rings), then `O(lmax)` per
//! point, four points at a time (`p`, `-p`, `p + pi`, `pi - p` share `cos m p`, `sin m p`
//! up to signs set by the parity of `m`).
//!
//! **Certificate.** Along ring `j`, `f` is a trigonometric polynomial of degree `lmax` in
//! `p` whose second derivative is at most `R_j = sum_m m^2 (|A_m| + |B_m|)`; along any great
//! circle (a meridian) it is at most `G = sum_l l^2 sqrt((2l+1)/(4 pi)) |c_l|`, `|c_l|` the
//! norm of band `l` (Bernstein's inequality for each band, whose maximum is at most
//! `sqrt((2l+1)/(4 pi)) |c_l|` by the addition theorem). Linear interpolation along the ring,
//! then along the meridian, bounds `f` on the cell between rings `j`, `j+1` and azimuths
//! `p_i`, `p_{i+1}` from below by the least of its four corners minus
//! `(G dt^2 + max(R_j, R_{j+1}) dp^2) / 8`; the polar caps are cells of ring 0 (or the last
//! ring) with the opposite azimuths (the meridian through the pole). A cell whose bound is
//! below the minimum found is refined by Newton's method from its least corner, unless that
//! corner is within two spacings of a minimum already refined.
//!
//! **Newton.** In the tangent plane at `p` (frame `u`, `w`), the gradient and Hessian of
//! `f(normalize(p + a u + b w))` by central differences over a stencil of six points
//! (step `1e-4` of the grid spacing), evaluated together ([`eval_lanes`]); the step is the
//! Newton step when the Hessian is positive definite, else steepest descent, inside a trust
//! region that starts at one grid spacing, doubles on success and shrinks on failure.

use super::minimum::EXTREMUM_LMAX;
use crate::legendre::recurrence::coefficients;
use crate::project::ring::Ring;
use crate::trig;

/// Orders of a ring's Fourier expansion (`lmax <= EXTREMUM_LMAX`).
const NM: usize = EXTREMUM_LMAX + 1;
/// Azimuths of the largest grid: `4 (EXTREMUM_LMAX + 1)`.
const NP_MAX: usize = 4 * NM;
/// Grid points refined first, at least two spacings apart.
const CANDIDATES: usize = 8;
/// Cells failing the certificate refined afterwards (the lowest bounds first).
const EXTRA: usize = 8;
/// Points of one evaluation by [`eval_lanes`].
const LANES: usize = 8;

/// `(A_m, B_m)` of `f` on the ring at `z` (`s = sqrt(1 - z^2)`), `m = 0..=lmax`.
fn ring_fourier(lmax: usize, c: &impl Fn(usize, usize) -> f64, z: f64, s: f64) -> [[f64; 2]; NM] {
    let mut out = [[0.0; 2]; NM];
    let mut ring = Ring::new(z.abs(), s, 1.0);
    for (m, o) in out.iter_mut().enumerate().take(lmax + 1) {
        let (mut a, mut b) = (0.0, 0.0);
        ring.column(lmax, m, |l, p| {
            // Nbar_l^m(-z) = (-1)^(l+m) Nbar_l^m(z).
            let p = if z < 0.0 && (l + m) % 2 == 1 { -p } else { p };
            let k = l * l + l;
            a += c(l, k + m) * p;
            if m > 0 {
                b += c(l, k - m) * p;
            }
        });
        *o = [a, b];
    }
    out
}

/// Calls `visit(i, f(t, p_i))` for the `np` azimuths of a ring with Fourier coefficients
/// `f` (`np` divisible by 4), each once; returns `R = sum_m m^2 (|A_m| + |B_m|)`.
fn ring_values(
    lmax: usize,
    f: &[[f64; 2]; NM],
    np: usize,
    mut visit: impl FnMut(usize, f64),
) -> f64 {
    let q = np / 4;
    let dp = 2.0 * core::f64::consts::PI / np as f64;
    for i in 0..=q {
        let (s1, c1) = trig::sincos(dp * i as f64);
        // [even m, odd m] parts of the cosine and sine sums.
        let (mut cs, mut sn) = ([0.0f64; 2], [0.0f64; 2]);
        let (mut cm, mut sm) = (1.0f64, 0.0f64);
        for (m, ab) in f.iter().enumerate().take(lmax + 1) {
            cs[m % 2] += ab[0] * cm;
            sn[m % 2] += ab[1] * sm;
            (cm, sm) = (cm * c1 - sm * s1, sm * c1 + cm * s1);
        }
        let (ce, co, se, so) = (cs[0], cs[1], sn[0], sn[1]);
        visit(i, ce + co + se + so);
        if i > 0 && i < q {
            visit(np - i, ce + co - se - so);
        }
        if i < q {
            visit(2 * q + i, ce - co + se - so);
        }
        if i > 0 {
            visit(2 * q - i, ce - co - se + so);
        }
    }
    let mut r = 0.0;
    for (m, ab) in f.iter().enumerate().take(lmax + 1) {
        r += (m * m) as f64 * (ab[0].abs() + ab[1].abs());
    }
    r
}

/// `f` at `LANES` unit directions together: the basis recurrence of `basis::recurrence` in
/// its standard form, its coefficients shared by the lanes. Near the poles the standard
/// column loses accuracy like `l^2` ulp (about `1e-12` of the band norm at `l = 64`), which
/// is below what the search resolves.
// Explicit lane indices: the lane loops vectorize.
#[allow(clippy::needless_range_loop)]
fn eval_lanes(
    lmax: usize,
    c: &impl Fn(usize, usize) -> f64,
    dirs: &[[f64; 3]; LANES],
) -> [f64; LANES] {
    let y00 = 0.282_094_791_773_878_14;
    let z = dirs.map(|d| d[2]);
    let mut sum = [c(0, 0) * y00; LANES];
    // The zonal column.
    let (mut p1, mut p2) = ([y00; LANES], [0.0; LANES]);
    for l in 1..=lmax {
        let [a, b] = coefficients::<f64>(l, 0);
        let cl = c(l, l * l + l);
        for g in 0..LANES {
            let p = a * z[g] * p1[g] - b * p2[g];
            p2[g] = p1[g];
            p1[g] = p;
            sum[g] += cl * p;
        }
    }
    // Sectoral seeds (x + i y)^m times the normalization, then each column.
    let mut sc = [core::f64::consts::SQRT_2 * y00; LANES];
    let mut ss = [0.0; LANES];
    for m in 1..=lmax {
        let [f, _] = coefficients::<f64>(m, m);
        for g in 0..LANES {
            let [x, y, _] = dirs[g];
            (sc[g], ss[g]) = (f * (sc[g] * x - ss[g] * y), f * (sc[g] * y + ss[g] * x));
        }
        let (cp, cn) = (c(m, m * m + 2 * m), c(m, m * m));
        let (mut pc, mut ps) = (sc, ss);
        let (mut qc, mut qs) = ([0.0; LANES], [0.0; LANES]);
        for g in 0..LANES {
            sum[g] += cp * pc[g] + cn * ps[g];
        }
        for l in m + 1..=lmax {
            let [a, b] = coefficients::<f64>(l, m);
            let k = l * l + l;
            let (cp, cn) = (c(l, k + m), c(l, k - m));
            for g in 0..LANES {
                let az = a * z[g];
                let nc = az * pc[g] - b * qc[g];
                let ns = az * ps[g] - b * qs[g];
                qc[g] = pc[g];
                qs[g] = ps[g];
                pc[g] = nc;
                ps[g] = ns;
                sum[g] += cp * nc + cn * ns;
            }
        }
    }
    sum
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let r = libm::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v.map(|c| c / r)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// A unit vector orthogonal to unit `p`, and a second one completing a right-handed frame.
fn tangent_frame(p: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let a = if p[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let d = dot(a, p);
    let u = unit([a[0] - d * p[0], a[1] - d * p[1], a[2] - d * p[2]]);
    let w = [
        p[1] * u[2] - p[2] * u[1],
        p[2] * u[0] - p[0] * u[2],
        p[0] * u[1] - p[1] * u[0],
    ];
    (u, w)
}

/// `f`, its gradient and its Hessian in the tangent plane at `p` (frame `u`, `w`) by central
/// differences of step `h` over six points, evaluated together.
fn local(
    lmax: usize,
    c: &impl Fn(usize, usize) -> f64,
    p: [f64; 3],
    h: f64,
) -> (f64, [f64; 2], [f64; 3]) {
    let (u, w) = tangent_frame(p);
    let at = |a: f64, b: f64| offset(p, (u, w), a, b);
    let pts = [
        p,
        at(h, 0.0),
        at(-h, 0.0),
        at(0.0, h),
        at(0.0, -h),
        at(h, h),
        at(-h, -h),
        p,
    ];
    let v = eval_lanes(lmax, c, &pts);
    let f0 = v[0];
    let g = [(v[1] - v[2]) / (2.0 * h), (v[3] - v[4]) / (2.0 * h)];
    let huu = (v[1] - 2.0 * f0 + v[2]) / (h * h);
    let hww = (v[3] - 2.0 * f0 + v[4]) / (h * h);
    // f(h,h) + f(-h,-h) = 2 f0 + h^2 (huu + 2 huw + hww) to third order.
    let huw = ((v[5] + v[6] - 2.0 * f0) / (h * h) - huu - hww) * 0.5;
    (f0, g, [huu, huw, hww])
}

/// `normalize(p + a u + b w)`.
fn offset(p: [f64; 3], (u, w): ([f64; 3], [f64; 3]), a: f64, b: f64) -> [f64; 3] {
    unit([
        p[0] + a * u[0] + b * w[0],
        p[1] + a * u[1] + b * w[1],
        p[2] + a * u[2] + b * w[2],
    ])
}

/// Newton's method on the sphere from `start` (see the module docs); `spacing` is the
/// grid's. Returns the point and `f` there, never above `f(start)`. It stops when the step
/// or the decrease the quadratic model predicts for it falls below `tol` (a ring of minima
/// has no isolated minimizer to converge to).
fn newton(
    lmax: usize,
    c: &impl Fn(usize, usize) -> f64,
    start: [f64; 3],
    spacing: f64,
    tol: f64,
) -> ([f64; 3], f64) {
    let h = 1e-4 * spacing;
    let mut radius = spacing;
    let mut p = start;
    let (mut fp, mut g, mut hess) = local(lmax, c, p, h);
    for _ in 0..40 {
        let [huu, huw, hww] = hess;
        // Newton's step on the Hessian shifted to be safely positive definite (a
        // Levenberg-Marquardt step): flat directions (a ring of minima) and saddles alike.
        let mean = 0.5 * (huu + hww);
        let half = libm::sqrt(0.25 * (huu - hww) * (huu - hww) + huw * huw);
        let floor = 1e-6 * (mean.abs() + half);
        let shift = if mean - half < floor {
            floor - (mean - half)
        } else {
            0.0
        };
        let (a, b, d) = (huu + shift, huw, hww + shift);
        let det = a * d - b * b;
        if det.is_nan() || det <= 0.0 {
            break;
        }
        let (mut da, mut db) = (-(d * g[0] - b * g[1]) / det, -(a * g[1] - b * g[0]) / det);
        let step = libm::sqrt(da * da + db * db);
        // Within about `step` of the minimizer: f is within (H/2) step^2 of its value,
        // about the predicted decrease -(g . step) / 2.
        if step < 1e-8 || -0.5 * (g[0] * da + g[1] * db) < tol {
            break;
        }
        if step > radius {
            (da, db) = (da * radius / step, db * radius / step);
        }
        let trial = offset(p, tangent_frame(p), da, db);
        let (ft, gt, ht) = local(lmax, c, trial, h);
        if ft < fp {
            (p, fp, g, hess) = (trial, ft, gt, ht);
            radius = (2.0 * radius).min(spacing);
        } else {
            radius = 0.25 * step.min(radius);
            if radius < 1e-10 {
                break;
            }
        }
    }
    (p, fp)
}

/// The best grid points, at least `2 spacing` apart (ascending values).
struct Best {
    pts: [([f64; 3], f64); CANDIDATES],
    near: f64,
}

impl Best {
    fn new(near: f64) -> Self {
        Best {
            pts: [([0.0, 0.0, 1.0], f64::INFINITY); CANDIDATES],
            near,
        }
    }

    /// Whether a point of value `v` would be kept.
    fn takes(&self, v: f64) -> bool {
        v < self.pts[CANDIDATES - 1].1
    }

    /// Offers point `p` of value `v` (a worse point close by is replaced, a better one
    /// makes `p` redundant).
    fn offer(&mut self, p: [f64; 3], v: f64) {
        if v.is_nan() || v >= self.pts[CANDIDATES - 1].1 {
            return;
        }
        let mut slot = CANDIDATES - 1;
        for (j, b) in self.pts.iter().enumerate() {
            if b.1.is_finite() && dot(b.0, p) > self.near {
                if b.1 <= v {
                    return;
                }
                slot = j;
                break;
            }
        }
        if let Some(b) = self.pts.get_mut(slot) {
            *b = (p, v);
        }
        // Bubbled up through pairs taken by `get_mut` (no indexing: no panic path in the
        // C ABI).
        for j in (1..=slot).rev() {
            if let Some([a, b]) = self.pts.get_mut(j - 1..=j) {
                if b.1 < a.1 {
                    core::mem::swap(a, b);
                }
            }
        }
    }
}

/// The grid of `lmax`: `(NT, NP)`.
fn grid(lmax: usize) -> (usize, usize) {
    (2 * (lmax + 1), 4 * (lmax + 1))
}

/// What [`scan`] reports.
enum Event {
    /// Azimuth `i` of ring `j` and the value there.
    Point(usize, usize, f64),
    /// Ring `j` is complete; `R_j`.
    Ring(usize, f64),
}

/// Visits the grid ring by ring: every azimuth of the ring (in no particular order), then
/// the ring's end.
fn scan(lmax: usize, c: &impl Fn(usize, usize) -> f64, mut visit: impl FnMut(Event)) {
    let (nt, np) = grid(lmax);
    let dt = core::f64::consts::PI / nt as f64;
    for j in 0..nt {
        let (s, z) = trig::sincos(dt * (j as f64 + 0.5));
        let f = ring_fourier(lmax, c, z, s);
        let r = ring_values(lmax, &f, np, |i, v| visit(Event::Point(j, i, v)));
        visit(Event::Ring(j, r));
    }
}

/// `v` rounded to f32 towards minus infinity (a stored lower bound).
fn f32_below(v: f64) -> f32 {
    let r = v as f32;
    if (r as f64) <= v || r.is_nan() {
        return r;
    }
    let b = r.to_bits();
    if r > 0.0 {
        f32::from_bits(b - 1)
    } else if r == 0.0 {
        -f32::from_bits(1)
    } else {
        f32::from_bits(b + 1)
    }
}

/// The global minimum of `sum_k c(l, k) Y_k` (band `l` of index `k`) over the unit sphere,
/// `3 <= lmax <= EXTREMUM_LMAX`, and a unit direction where it is taken (module docs).
pub(crate) fn search_min(lmax: usize, c: impl Fn(usize, usize) -> f64) -> ([f64; 3], f64) {
    search(lmax, c).best
}

/// Local minima found by [`search`]: the least, and all those refined.
pub(crate) struct Minima {
    pub best: ([f64; 3], f64),
    pub pts: [([f64; 3], f64); CANDIDATES + EXTRA],
    pub count: usize,
}

/// Newton's method from `p` for the grid of `lmax` (a local minimum near `p`).
pub(crate) fn refine(lmax: usize, c: impl Fn(usize, usize) -> f64, p: [f64; 3]) -> ([f64; 3], f64) {
    let lmax = lmax.min(EXTREMUM_LMAX);
    let (nt, _) = grid(lmax);
    let (_, scale) = bounds(lmax, &c);
    newton(
        lmax,
        &c,
        p,
        core::f64::consts::PI / nt as f64,
        1e-14 * scale,
    )
}

/// `(G, sum_l sqrt((2l+1)/(4 pi)) |c_l|)`: the bound on second derivatives along great
/// circles and the bound on `|f|`.
fn bounds(lmax: usize, c: &impl Fn(usize, usize) -> f64) -> (f64, f64) {
    let (mut g2, mut scale) = (0.0, 0.0);
    for l in 0..=lmax {
        let mut n2 = 0.0;
        for k in l * l..(l + 1) * (l + 1) {
            n2 += c(l, k) * c(l, k);
        }
        let band = libm::sqrt(n2 * (2 * l + 1) as f64 / (4.0 * core::f64::consts::PI));
        g2 += (l * l) as f64 * band;
        scale += band;
    }
    (g2, scale)
}

/// [`search_min`], with every local minimum it refined.
pub(crate) fn search(lmax: usize, c: impl Fn(usize, usize) -> f64) -> Minima {
    let lmax = lmax.min(EXTREMUM_LMAX);
    let (nt, np) = grid(lmax);
    let spacing = core::f64::consts::PI / nt as f64;
    let near = trig::cos(2.0 * spacing);
    let (dt, dp) = (spacing, 2.0 * core::f64::consts::PI / np as f64);
    // G, the meridian bound, and a rounding allowance.
    let (g2, scale) = bounds(lmax, &c);
    let slack = 1e-12 * scale;
    let margin = |ra: f64, rb: f64| (g2 * dt * dt + ra.max(rb) * dp * dp) / 8.0;
    let dir = |j: usize, i: usize| {
        let (s, z) = trig::sincos(dt * (j as f64 + 0.5));
        // np >= 1; checked_rem keeps the division-by-zero panic path out of the C ABI.
        let (sp, cp) = trig::sincos(dp * i.checked_rem(np).unwrap_or(0) as f64);
        [s * cp, s * sp, z]
    };
    // One sweep of the grid: the best points by value, and the cells whose lower bound is
    // below the best value seen so far (which only falls, so a cell that passes here
    // passes against the final minimum too), the lowest bounds first.
    let mut best = Best::new(near);
    let mut fail = Best::new(near);
    let mut running = f64::INFINITY;
    let mut r_max = 0.0f64;
    let mut prev = [0.0f32; NP_MAX];
    let mut cur = [0.0f32; NP_MAX];
    let mut r_prev = 0.0;
    scan(lmax, &c, |e| match e {
        Event::Point(j, i, v) => {
            if let Some(x) = cur.get_mut(i) {
                *x = f32_below(v);
            }
            if best.takes(v) {
                best.offer(dir(j, i), v);
            }
            running = running.min(v);
        }
        Event::Ring(j, r) => {
            r_max = r_max.max(r);
            let target = running - slack;
            // The cell with corners (ja, ia), (ja, ia + 1), (jb, ib), (jb, ib + 1).
            let mut check = |a: &[f32; NP_MAX],
                             ja: usize,
                             ia: usize,
                             b: &[f32; NP_MAX],
                             jb: usize,
                             ib: usize,
                             m: f64| {
                let value = |v: &[f32; NP_MAX], i: usize| {
                    v.get(i.checked_rem(np).unwrap_or(0))
                        .map_or(f64::NEG_INFINITY, |&x| x as f64)
                };
                let corners = [
                    (value(a, ia), ja, ia),
                    (value(a, ia + 1), ja, ia + 1),
                    (value(b, ib), jb, ib),
                    (value(b, ib + 1), jb, ib + 1),
                ];
                let least = corners
                    .iter()
                    .fold(corners[0], |x, v| if v.0 < x.0 { *v } else { x });
                let bound = least.0 - m;
                if bound < target && fail.takes(bound) {
                    fail.offer(dir(least.1, least.2), bound);
                }
            };
            for i in 0..np {
                if j == 0 {
                    // The north cap: ring 0 and the opposite azimuths.
                    check(&cur, 0, i, &cur, 0, i + np / 2, margin(r, r));
                } else {
                    check(&prev, j - 1, i, &cur, j, i, margin(r_prev, r));
                }
                if j + 1 == nt {
                    check(&cur, j, i, &cur, j, i + np / 2, margin(r, r));
                }
            }
            prev = cur;
            r_prev = r;
        }
    });
    // Newton from the best points, skipping those whose cells cannot hold anything below
    // the minimum found so far.
    let widest = margin(r_max, r_max);
    let mut found = [([0.0, 0.0, 1.0], f64::INFINITY); CANDIDATES + EXTRA];
    let mut count = 0;
    let mut out = ([0.0, 0.0, 1.0], f64::INFINITY);
    let refine = |p: [f64; 3],
                  out: &mut ([f64; 3], f64),
                  found: &mut [([f64; 3], f64)],
                  count: &mut usize| {
        let r = newton(lmax, &c, p, spacing, 1e-14 * scale);
        if let Some(slot) = found.get_mut(*count) {
            *slot = r;
            *count += 1;
        }
        if r.1 < out.1 {
            *out = r;
        }
    };
    for &(p, v) in best.pts.iter() {
        if v.is_finite() && v - widest < out.1 - slack {
            refine(p, &mut out, &mut found, &mut count);
        }
    }
    // Then the failing cells that are far from every refined minimum.
    for &(p, bound) in fail.pts.iter() {
        let far = found.iter().take(count).all(|(q, _)| dot(*q, p) <= near);
        if bound.is_finite() && bound < out.1 - slack && far {
            refine(p, &mut out, &mut found, &mut count);
        }
    }
    Minima {
        best: out,
        pts: found,
        count,
    }
}
