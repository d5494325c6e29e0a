//! On-target conformance subset of spharm, for QEMU's mps2-an386 (Cortex-M4F, built for
//! thumbv7em-none-eabihf) and QEMU's microbit (Cortex-M0 without FPU, thumbv6m-none-eabi:
//! every float operation in software).
//!
//! A Rust firmware that depends on `spharm` as an ordinary `no_std` crate (the panic handler
//! is this crate's own) and checks, with f32 tolerances, against values known independently
//! of spharm: the closed forms MATH.md (26) for l <= 2 and (27) for l = 3, the Unsold
//! identity and the addition theorem (Legendre polynomials by Bonnet's recurrence) up to
//! l = 16, `A_hat_l`, the closed-form irradiance of delta lights, and rotations with
//! rational matrices, the code of docs/firmware.md, and `ShVec` (feature `shvec`, on by
//! default). Prints a line per failure and a last line `N passed, M failed`; the
//! semihosting exit status (QEMU's exit status) is non-zero on any failure or panic.
#![no_std]
#![no_main]

use core::f64::consts::PI;
use cortex_m_rt::{ExceptionFrame, entry, exception};
use cortex_m_semihosting::{debug, hprintln};
use libm::sqrt;

const BOARD: &str = if cfg!(target_abi = "eabihf") {
    "thumbv7em-none-eabihf, Cortex-M4F, QEMU mps2-an386"
} else {
    "thumbv6m-none-eabi, Cortex-M0 without FPU, QEMU microbit"
};

/// Pass and fail counts; every check is named and reports its worst element on failure.
struct Checks {
    passed: u32,
    failed: u32,
}

impl Checks {
    /// `max |got[i] - want[i]| <= tol` (NaN fails).
    fn close<G: Copy + Into<f64>>(&mut self, name: &str, got: &[G], want: &[f64], tol: f64) {
        let mut worst = 0.0f64;
        let mut at = 0;
        if got.len() != want.len() {
            self.fail(name, "length mismatch");
            return;
        }
        for (i, (&g, &w)) in got.iter().zip(want).enumerate() {
            let d = (g.into() - w).abs();
            if d > worst || d.is_nan() {
                worst = d;
                at = i;
            }
        }
        if worst <= tol {
            self.passed += 1;
        } else {
            self.failed += 1;
            hprintln!(
                "FAIL {}: [{}] got {:e} want {:e} (|diff| {:e} > {:e})",
                name,
                at,
                got[at].into(),
                want[at],
                worst,
                tol
            );
        }
    }

    fn ok(&mut self, name: &str, cond: bool) {
        if cond {
            self.passed += 1;
        } else {
            self.fail(name, "condition false");
        }
    }

    fn fail(&mut self, name: &str, why: &str) {
        self.failed += 1;
        hprintln!("FAIL {}: {}", name, why);
    }
}

fn unit(d: [f64; 3]) -> [f64; 3] {
    let n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    [d[0] / n, d[1] / n, d[2] / n]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn f32x3(d: [f64; 3]) -> [f32; 3] {
    [d[0] as f32, d[1] as f32, d[2] as f32]
}

/// The l <= 2 closed forms, MATH.md (26), at a unit direction.
fn table_l2(d: [f64; 3]) -> [f64; 9] {
    let [x, y, z] = d;
    let c0 = 0.5 * sqrt(1.0 / PI);
    let c1 = 0.5 * sqrt(3.0 / PI);
    let c2 = 0.5 * sqrt(15.0 / PI);
    let c20 = 0.25 * sqrt(5.0 / PI);
    let c22 = 0.25 * sqrt(15.0 / PI);
    [
        c0,
        c1 * y,
        c1 * z,
        c1 * x,
        c2 * x * y,
        c2 * y * z,
        c20 * (3.0 * z * z - 1.0),
        c2 * x * z,
        c22 * (x * x - y * y),
    ]
}

/// Band 3 in closed form (real basis, no Condon-Shortley phase), m = -3..=3.
fn table_l3(d: [f64; 3]) -> [f64; 7] {
    let [x, y, z] = d;
    let a = 0.25 * sqrt(35.0 / (2.0 * PI));
    let b = 0.5 * sqrt(105.0 / PI);
    let c = 0.25 * sqrt(21.0 / (2.0 * PI));
    let e = 0.25 * sqrt(7.0 / PI);
    [
        a * y * (3.0 * x * x - y * y),
        b * x * y * z,
        c * y * (5.0 * z * z - 1.0),
        e * (5.0 * z * z * z - 3.0 * z),
        c * x * (5.0 * z * z - 1.0),
        0.5 * b * (x * x - y * y) * z,
        a * x * (x * x - 3.0 * y * y),
    ]
}

/// Legendre polynomials `P_0..=P_L` at `t`, by Bonnet's recurrence.
fn legendre_p<const M: usize>(t: f64) -> [f64; M] {
    let mut p = [0.0; M];
    p[0] = 1.0;
    if M > 1 {
        p[1] = t;
    }
    for l in 2..M {
        let lf = l as f64;
        p[l] = ((2.0 * lf - 1.0) * t * p[l - 1] - (lf - 1.0) * p[l - 2]) / lf;
    }
    p
}

/// The rotation of the unit quaternion (1, 2, 3, 4)/sqrt(30), row-major: rational entries.
fn quat_rotation() -> [f64; 9] {
    let (w, x, y, z, s) = (1.0, 2.0, 3.0, 4.0, 2.0 / 30.0);
    [
        1.0 - s * (y * y + z * z),
        s * (x * y - w * z),
        s * (x * z + w * y),
        s * (x * y + w * z),
        1.0 - s * (x * x + z * z),
        s * (y * z - w * x),
        s * (x * z - w * y),
        s * (y * z + w * x),
        1.0 - s * (x * x + y * y),
    ]
}

fn mat_vec(r: &[f64; 9], d: [f64; 3]) -> [f64; 3] {
    [
        r[0] * d[0] + r[1] * d[1] + r[2] * d[2],
        r[3] * d[0] + r[4] * d[1] + r[5] * d[2],
        r[6] * d[0] + r[7] * d[1] + r[8] * d[2],
    ]
}

fn widen<const N: usize>(v: &[f32; N]) -> [f64; N] {
    v.map(f64::from)
}

const DIRS: [[f64; 3]; 8] = [
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.48, -0.6, 0.64],
    [-0.36, 0.48, -0.8],
    [0.6, 0.0, 0.8],
    [2.0, -3.0, 6.0],
];

/// `A_hat_l`, l = 0..=8, from the closed form MATH.md (35).
const A_HAT: [f64; 9] = [
    PI,
    2.0 * PI / 3.0,
    PI / 4.0,
    0.0,
    -PI / 24.0,
    0.0,
    PI / 64.0,
    0.0,
    -PI / 128.0,
];

fn fast_path(c: &mut Checks) {
    for d in DIRS {
        let u = unit(d);
        let want = table_l2(u);
        c.close(
            "eval_l2 (f32) vs MATH.md (26)",
            &spharm::eval_l2(f32x3(u)),
            &want,
            1e-6,
        );
        c.close(
            "eval_l2 (f64, soft double) vs MATH.md (26)",
            &spharm::eval_l2(u),
            &want,
            1e-14,
        );
        c.close(
            "eval_l1 (f32) vs MATH.md (26)",
            &spharm::basis::eval_l1(f32x3(u)),
            &want[..4],
            1e-6,
        );
        match spharm::eval_const::<f32, 9>(f32x3(d)) {
            Ok(y) => c.close(
                "eval_const::<f32, 9> of a non-unit direction",
                &y,
                &want,
                1e-6,
            ),
            Err(_) => c.fail("eval_const::<f32, 9>", "error"),
        }
    }
}

fn const_generic(c: &mut Checks) {
    for d in DIRS {
        let u = unit(d);
        let mut want = [0.0; 16];
        want[..9].copy_from_slice(&table_l2(u));
        want[9..].copy_from_slice(&table_l3(u));
        match spharm::eval_const::<f32, 16>(f32x3(d)) {
            Ok(y) => c.close(
                "eval_const::<f32, 16> vs l <= 3 closed forms",
                &y,
                &want,
                2e-6,
            ),
            Err(_) => c.fail("eval_const::<f32, 16>", "error"),
        }
        // LMAX = 8 by const generic against the runtime form and the Unsold identity.
        let y81: [f32; 81] = spharm::basis::eval_const_unit(f32x3(u));
        let mut dynamic = [0.0f32; 81];
        c.ok("eval(8)", spharm::eval(8, f32x3(d), &mut dynamic).is_ok());
        c.close(
            "eval_const_unit::<f32, 81> == eval(8)",
            &y81,
            &widen(&dynamic),
            2e-6,
        );
        let mut unsold = [0.0; 9];
        let mut want_u = [0.0; 9];
        for l in 0..=8 {
            unsold[l] = y81[l * l..(l + 1) * (l + 1)]
                .iter()
                .map(|&v| f64::from(v) * f64::from(v))
                .sum();
            want_u[l] = (2 * l + 1) as f64 / (4.0 * PI);
        }
        c.close(
            "eval_const::<f32, 81>: Unsold identity",
            &unsold,
            &want_u,
            4e-6,
        );
    }
}

fn runtime_lmax(c: &mut Checks) {
    const L: usize = 16;
    const N: usize = (L + 1) * (L + 1);
    let a_raw = [0.3, -1.2, 0.5];
    let b_raw = [-2.0, 0.25, 1.5];
    let (a, b) = (unit(a_raw), unit(b_raw));
    let mut ya = [7.0f32; N + 1];
    let mut yb = [0.0f32; N];
    c.ok("eval(16) a", spharm::eval(L, f32x3(a_raw), &mut ya).is_ok());
    c.ok("eval(16) leaves out[N] untouched", ya[N] == 7.0);
    c.ok("eval(16) b", spharm::eval(L, f32x3(b_raw), &mut yb).is_ok());
    let p: [f64; L + 1] = legendre_p(dot(a, b));
    let mut unsold = [0.0; L + 1];
    let mut addition = [0.0; L + 1];
    let mut want_u = [0.0; L + 1];
    let mut want_a = [0.0; L + 1];
    for l in 0..=L {
        for k in l * l..(l + 1) * (l + 1) {
            unsold[l] += f64::from(ya[k]) * f64::from(ya[k]);
            addition[l] += f64::from(ya[k]) * f64::from(yb[k]);
        }
        want_u[l] = (2 * l + 1) as f64 / (4.0 * PI);
        want_a[l] = want_u[l] * p[l];
    }
    c.close(
        "eval(16): Unsold sum_m Y_lm^2 = (2l+1)/(4pi)",
        &unsold,
        &want_u,
        2e-5,
    );
    c.close("eval(16): addition theorem", &addition, &want_a, 2e-5);

    // Every smaller lmax writes the same prefix.
    let mut ok = true;
    for lmax in 0..L {
        let mut y = [0.0f32; N];
        ok &= spharm::eval(lmax, f32x3(a_raw), &mut y).is_ok();
        let n = (lmax + 1) * (lmax + 1);
        ok &= y[..n]
            .iter()
            .zip(&ya[..n])
            .all(|(p, q)| (p - q).abs() <= 2e-6);
        ok &= y[n..].iter().all(|&v| v == 0.0);
    }
    c.ok(
        "eval(lmax) for lmax < 16 writes exactly the prefix of eval(16)",
        ok,
    );

    let mut yz = [0.0f32; N];
    c.ok(
        "eval(16) +z",
        spharm::eval(L, [0.0, 0.0, 3.0], &mut yz).is_ok(),
    );
    let mut want = [0.0; N];
    for l in 0..=L {
        want[l * l + l] = sqrt((2 * l + 1) as f64 / (4.0 * PI));
    }
    c.close(
        "eval(16): Y_lm(+z) = delta_m0 sqrt((2l+1)/(4pi))",
        &yz,
        &want,
        4e-6,
    );

    // f64 (software double on the M4F) to 1e-13.
    let mut yd = [0.0f64; N];
    c.ok("eval::<f64>(16)", spharm::eval(L, a_raw, &mut yd).is_ok());
    let mut unsold_d = [0.0; L + 1];
    for l in 0..=L {
        unsold_d[l] = yd[l * l..(l + 1) * (l + 1)].iter().map(|v| v * v).sum();
    }
    c.close(
        "eval::<f64>(16): Unsold identity",
        &unsold_d,
        &want_u,
        1e-13,
    );

    // Errors write nothing.
    let mut out = [7.0f32; 9];
    c.ok(
        "zero vector",
        spharm::eval(2, [0.0f32; 3], &mut out) == Err(spharm::Error::ZeroVector),
    );
    c.ok(
        "NaN",
        spharm::eval(2, [f32::NAN, 0.0, 1.0], &mut out) == Err(spharm::Error::NonFinite),
    );
    c.ok(
        "short buffer",
        spharm::eval(2, [0.0f32, 0.0, 1.0], &mut out[..8]).is_err(),
    );
    c.ok("errors write nothing", out.iter().all(|&v| v == 7.0));
}

fn irradiance(c: &mut Checks) {
    let mut a = [0.0f32; 9];
    for (l, v) in a.iter_mut().enumerate() {
        *v = spharm::irradiance::lambert(l).unwrap_or(f32::NAN);
    }
    c.close(
        "lambert(l) = pi, 2pi/3, pi/4, 0, -pi/24, 0, pi/64, 0, -pi/128",
        &a,
        &A_HAT,
        1e-6,
    );

    let lights = [[0.0, 0.0, 1.0], [1.0, 2.0, 2.0], [-0.6, 0.8, 0.0]];
    let colors = [[1.0, 0.5, 0.25], [0.2, 1.5, 0.7], [0.9, 0.1, 2.0]];
    let mut rgb = [0.0f32; 27];
    let mut chan8 = [[0.0f32; 81]; 3];
    let mut ok = true;
    for (d, col) in lights.iter().zip(&colors) {
        for ch in 0..3 {
            let i = col[ch] as f32;
            ok &= spharm::light::directional(2, f32x3(*d), i, &mut rgb[9 * ch..9 * ch + 9]).is_ok();
            ok &= spharm::light::directional(8, f32x3(*d), i, &mut chan8[ch]).is_ok();
        }
    }
    c.ok("project_directional", ok);
    let normals = [
        [0.0, 0.0, 1.0],
        [0.48, -0.6, 0.64],
        [-1.0, 0.0, 0.0],
        [0.2, 0.9, -0.1],
    ];
    for n in normals {
        let n = unit(n);
        let mut want2 = [0.0; 3];
        let mut want8 = [0.0; 3];
        for (d, col) in lights.iter().zip(&colors) {
            let p: [f64; 9] = legendre_p(dot(unit(*d), n));
            let (mut e2, mut e8) = (0.0, 0.0);
            for l in 0..=8 {
                let t = A_HAT[l] * (2 * l + 1) as f64 / (4.0 * PI) * p[l];
                if l <= 2 {
                    e2 += t;
                }
                e8 += t;
            }
            for ch in 0..3 {
                want2[ch] += col[ch] * e2;
                want8[ch] += col[ch] * e8;
            }
        }
        let light: &[f32; 27] = &rgb;
        let e = spharm::irradiance_l2_rgb(light, f32x3(n));
        c.close(
            "irradiance_l2_rgb of 3 delta lights: I (1/4 + c/2 + 5/32 (3c^2 - 1))",
            &e,
            &want2,
            1e-5,
        );
        let mut e2 = [0.0f32; 3];
        let mut e8 = [0.0f32; 3];
        for ch in 0..3 {
            e2[ch] = spharm::irradiance(2, &rgb[9 * ch..9 * ch + 9], f32x3(n)).unwrap_or(f32::NAN);
            e8[ch] = spharm::irradiance(8, &chan8[ch], f32x3(n)).unwrap_or(f32::NAN);
        }
        c.close("irradiance(2) of 3 delta lights", &e2, &want2, 1e-5);
        c.close(
            "irradiance(8) = sum A_l (2l+1)/(4pi) P_l",
            &e8,
            &want8,
            2e-5,
        );
    }
    let mut uniform = [0.0f32; 27];
    for ch in 0..3 {
        uniform[9 * ch] = sqrt(4.0 * PI) as f32;
    }
    let e = spharm::irradiance_l2_rgb(&uniform, [0.6, 0.0, -0.8]);
    c.close("constant environment: E = pi", &e, &[PI; 3], 1e-6);
    let l = spharm::irradiance::exit_radiance(1.0f32, core::f32::consts::PI);
    c.close("lambert_exit_radiance(1, pi) = 1", &[l], &[1.0], 1e-6);
}

fn rotation(c: &mut Checks) {
    let r = quat_rotation();
    let rf = r.map(|v| v as f32);
    let d = unit([0.48, -0.6, 0.64]);
    let rd = mat_vec(&r, d);
    let light = spharm::eval_l2(f32x3(d));
    let mut out = [0.0f32; 9];
    c.ok(
        "rotate(2)",
        spharm::rotate::by_matrix(2, &rf, &light, &mut out).is_ok(),
    );
    c.close(
        "rotate(2): delta light at d -> delta light at R d",
        &out,
        &table_l2(rd),
        2e-6,
    );

    // lmax 8 against the basis at R d (checked above), and the const-generic form at l <= 3.
    let mut in8 = [0.0f32; 81];
    let mut want8 = [0.0f32; 81];
    let mut out8 = [0.0f32; 81];
    let ok = spharm::eval(8, f32x3(d), &mut in8).is_ok()
        && spharm::eval(8, f32x3(rd), &mut want8).is_ok();
    c.ok(
        "rotate(8)",
        ok && spharm::rotate::by_matrix(8, &rf, &in8, &mut out8).is_ok(),
    );
    c.close(
        "rotate(8): delta light at d -> delta light at R d",
        &out8,
        &widen(&want8),
        1e-5,
    );
    let in16: [f32; 16] = spharm::basis::eval_const_unit(f32x3(d));
    let mut want16 = [0.0; 16];
    want16[..9].copy_from_slice(&table_l2(rd));
    want16[9..].copy_from_slice(&table_l3(rd));
    match spharm::rotate::by_matrix_const(&rf, &in16) {
        Ok(o) => c.close(
            "rotate_const::<f32, 16> vs l <= 3 closed forms at R d",
            &o,
            &want16,
            4e-6,
        ),
        Err(_) => c.fail("rotate_const::<f32, 16>", "error"),
    }

    // A quarter turn about +z sends x to y (band 1 is (y, z, x)).
    let mut b = [0.0f32; 4];
    c.ok(
        "rotate_z",
        spharm::rotate::about_z(
            1,
            core::f32::consts::FRAC_PI_2,
            &[0.0, 0.0, 0.0, 1.0],
            &mut b,
        )
        .is_ok(),
    );
    c.close(
        "rotate_z(pi/2) sends x to y",
        &b,
        &[0.0, 1.0, 0.0, 0.0],
        1e-6,
    );
    let reflection = [1.0f32, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
    c.ok(
        "a reflection is not a rotation",
        spharm::rotate::by_matrix(2, &reflection, &light, &mut out)
            == Err(spharm::Error::NotRotation),
    );
}

/// The Rust code of docs/firmware.md, copied by build.rs.
mod page {
    include!(concat!(env!("OUT_DIR"), "/firmware_page.rs"));
}

/// `A_hat_l` for any `l` (MATH.md (35)): `pi`, `2 pi/3`, 0 for odd `l >= 3`, and for even
/// `l` `2 pi (-1)^(l/2-1) / ((l+2)(l-1)) C(l, l/2) / 2^l`, the binomial as a product.
fn a_hat(l: usize) -> f64 {
    match l {
        0 => PI,
        1 => 2.0 * PI / 3.0,
        _ if l % 2 == 1 => 0.0,
        _ => {
            let mut c = 1.0;
            for j in 1..=l / 2 {
                c *= (2 * j - 1) as f64 / (2 * j) as f64;
            }
            let sign = if (l / 2) % 2 == 1 { 1.0 } else { -1.0 };
            sign * 2.0 * PI * c / ((l + 2) * (l - 1)) as f64
        }
    }
}

/// The irradiance at `n` of a unit delta light from `d`, bands `0..=b`:
/// `sum_l A_hat_l (2l+1)/(4 pi) P_l(d . n)` (addition theorem).
#[cfg(feature = "shvec")]
fn delta_irradiance(d: [f64; 3], n: [f64; 3], b: usize) -> f64 {
    let p: [f64; 17] = legendre_p(dot(d, n));
    (0..=b)
        .map(|l| a_hat(l) * (2 * l + 1) as f64 / (4.0 * PI) * p[l])
        .sum()
}

/// docs/firmware.md's `lighting` and `shade` against the closed form the page states.
fn firmware_page(c: &mut Checks) {
    c.close(
        "a_hat(l) closed form = A_HAT (l <= 8)",
        &core::array::from_fn::<f64, 9, _>(a_hat),
        &A_HAT,
        1e-15,
    );
    let d = unit([1.0, 2.0, 2.0]);
    let (sun, sky) = ([1.0, 0.5, 0.25], 0.2);
    let Ok(light) = page::lighting(f32x3([1.0, 2.0, 2.0]), f32x3(sun), sky as f32) else {
        c.fail("docs/firmware.md lighting", "error");
        return;
    };
    for n in [
        [0.0, 0.0, 1.0],
        [0.48, -0.6, 0.64],
        [-1.0, 0.0, 0.0],
        [0.2, 0.9, -0.1],
    ] {
        let n = unit(n);
        let x = dot(d, n);
        let e = 0.25 + x / 2.0 + 5.0 / 32.0 * (3.0 * x * x - 1.0);
        let want = sun.map(|i| i * e + PI * sky);
        c.close(
            "docs/firmware.md shade: I (1/4 + c/2 + 5/32 (3c^2 - 1)) + pi sky",
            &page::shade(&light, f32x3(n)),
            &want,
            2e-6,
        );
    }
}

/// `ShVec`: a band limit chosen at run time (by `bands_for_tolerance`) in a vector of
/// capacity 81 (bands 0..=8), against the closed forms of a delta light.
#[cfg(feature = "shvec")]
fn shvec(c: &mut Checks) {
    use spharm::irradiance::{ErrorMeasure, Tolerance};
    use spharm::{Error, ShVec};
    const L: usize = 16;
    let d = unit([0.48, -0.6, 0.64]);
    let mut sun = [0.0f32; (L + 1) * (L + 1)];
    c.ok(
        "directional(16)",
        spharm::light::directional(L, f32x3(d), 1.0, &mut sun).is_ok(),
    );
    // A unit delta light has |L_l|^2 = (2l+1)/(4 pi), so the RMS of E - E_b is
    // sqrt(sum_{l > b} A_l^2 (2l+1)/(4 pi) / (4 pi)); its mean irradiance is 1/4.
    let rms_tail = |b: usize| {
        let s: f64 = (b + 1..=L)
            .map(|l| a_hat(l) * a_hat(l) * (2 * l + 1) as f64 / (4.0 * PI))
            .sum();
        sqrt(s / (4.0 * PI))
    };
    let want = (0..=L).find(|&b| rms_tail(b) <= 0.05 * 0.25).unwrap_or(L);
    let pick = spharm::irradiance::bands_for_tolerance(
        L,
        &sun,
        1,
        ErrorMeasure::Rms,
        Tolerance::Relative(0.05f32),
    );
    c.ok(
        "bands_for_tolerance: 5% of the mean needs bands 0..=6",
        pick == Ok(6) && want == 6,
    );
    let Ok(mut v) = ShVec::<f32, 81>::from_slice(want, &sun) else {
        c.fail("ShVec::from_slice(6)", "error");
        return;
    };
    c.ok("ShVec lmax and len", v.lmax() == 6 && v.len() == 49);
    let peak = 49.0 / (4.0 * PI); // Unsold: sum_l (2l+1)/(4 pi)
    c.close(
        "ShVec eval at the light: 49/(4 pi)",
        &[v.eval(f32x3(d)).unwrap_or(f32::NAN)],
        &[peak],
        2e-5,
    );
    let normals = [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.2, 0.9, -0.1]];
    for n in normals {
        let n = unit(n);
        let e = v.irradiance(f32x3(n)).unwrap_or(f32::NAN);
        c.close(
            "ShVec irradiance(6)",
            &[e],
            &[delta_irradiance(d, n, 6)],
            2e-6,
        );
    }
    let r = quat_rotation();
    let turned = v.rotate(&r.map(|x| x as f32));
    let at = turned.map(|t| t.eval(f32x3(mat_vec(&r, d))).unwrap_or(f32::NAN));
    c.close(
        "ShVec rotate: the peak moves to R d",
        &[at.unwrap_or(f32::NAN)],
        &[peak],
        2e-5,
    );

    let before = v.clone();
    c.ok(
        "ShVec extend_to(9) > capacity: error, unchanged",
        v.extend_to(9)
            == Err(Error::BufferTooSmall {
                needed: 100,
                got: 81,
            })
            && v == before,
    );
    c.ok(
        "ShVec extend_to(8)",
        v.extend_to(8).is_ok() && v.len() == 81,
    );
    let n = unit([0.2, 0.9, -0.1]);
    c.close(
        "ShVec extended: the same irradiance",
        &[v.irradiance(f32x3(n)).unwrap_or(f32::NAN)],
        &[delta_irradiance(d, n, 6)],
        2e-6,
    );
    // Convolving with k_l = sqrt((2l+1)/(4 pi)) A_l turns lighting into irradiance
    // coefficients (MATH.md (13), (17)): then eval(n) is E(n).
    let kernel: [f32; 9] =
        core::array::from_fn(|l| (sqrt((2 * l + 1) as f64 / (4.0 * PI)) * a_hat(l)) as f32);
    let mut conv = v.clone();
    c.ok("ShVec convolve", conv.convolve(&kernel).is_ok());
    c.close(
        "ShVec convolved with Lambert, evaluated: E(n)",
        &[conv.eval(f32x3(n)).unwrap_or(f32::NAN)],
        &[delta_irradiance(d, n, 6)],
        2e-6,
    );
    v.truncate_to(2);
    c.close(
        "ShVec truncate_to(2): E_2(n)",
        &[v.irradiance(f32x3(n)).unwrap_or(f32::NAN)],
        &[delta_irradiance(d, n, 2)],
        2e-6,
    );
    c.ok(
        "ShVec::new(9) does not fit 81",
        ShVec::<f32, 81>::new(9).is_err(),
    );
    c.ok(
        "ShVec<f32, 81> is 4 * 81 + 4 bytes",
        core::mem::size_of::<ShVec<f32, 81>>() == 328,
    );
}

#[entry]
fn main() -> ! {
    hprintln!("spharm Rust firmware test ({})", BOARD);
    let mut c = Checks {
        passed: 0,
        failed: 0,
    };
    fast_path(&mut c);
    const_generic(&mut c);
    runtime_lmax(&mut c);
    irradiance(&mut c);
    rotation(&mut c);
    firmware_page(&mut c);
    #[cfg(feature = "shvec")]
    shvec(&mut c);
    hprintln!("{} passed, {} failed", c.passed, c.failed);
    debug::exit(if c.failed == 0 {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::wfi();
    }
}

#[exception]
unsafe fn HardFault(ef: &ExceptionFrame) -> ! {
    hprintln!("HardFault: {:?}", ef);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo<'_>) -> ! {
    hprintln!("panic: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
