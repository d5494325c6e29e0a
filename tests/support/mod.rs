//! Shared test helpers: `assert_close!`, a seeded RNG, and direction and rotation generators.
#![allow(dead_code)]

/// Asserts `|got - want| <= tol`, printing both values, the difference, the tolerance and a
/// context message (symmetric in got and want).
#[macro_export]
macro_rules! assert_close {
    ($got:expr, $want:expr, $tol:expr, $($ctx:tt)+) => {{
        let (got, want, tol) = ($got as f64, $want as f64, $tol as f64);
        let diff = (got - want).abs();
        assert!(
            diff <= tol,
            "got {got:e}, want {want:e}, |diff| {diff:e} > tol {tol:e}: {}",
            format!($($ctx)+)
        );
    }};
}

/// splitmix64: small, seedable, good enough for test inputs. `SPHARM_SEED` overrides the
/// seed; the seed in use is printed so a failure can be replayed.
pub struct Rng(u64);

impl Rng {
    pub fn new(default_seed: u64) -> Self {
        let seed = std::env::var("SPHARM_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(default_seed);
        eprintln!("rng seed {seed} (set SPHARM_SEED to replay)");
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// A direction uniform on the unit sphere.
    pub fn unit(&mut self) -> [f64; 3] {
        let z = self.range(-1.0, 1.0);
        let p = self.range(-std::f64::consts::PI, std::f64::consts::PI);
        let s = (1.0 - z * z).sqrt();
        [s * p.cos(), s * p.sin(), z]
    }

    /// A rotation uniform on SO(3) ([`rotation_from`] of three uniforms), row-major.
    pub fn rotation(&mut self) -> [f64; 9] {
        let (u1, u2, u3) = (self.uniform(), self.uniform(), self.uniform());
        rotation_from(u1, u2, u3)
    }
}

/// The rotation matrix (row-major, acting on column vectors) of the unit quaternion that
/// Shoemake's method makes from three uniforms in [0, 1) (Graphics Gems III, 1992): uniform
/// on SO(3) when they are.
pub fn rotation_from(u1: f64, u2: f64, u3: f64) -> [f64; 9] {
    use std::f64::consts::PI;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (w, x, y, z) = (
        a * (2.0 * PI * u2).sin(),
        a * (2.0 * PI * u2).cos(),
        b * (2.0 * PI * u3).sin(),
        b * (2.0 * PI * u3).cos(),
    );
    [
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    ]
}

/// The band norm sqrt((2l+1)/(4 pi)): the largest |Y_{l,m}| can be (Unsold).
pub fn band_norm(l: usize) -> f64 {
    ((2 * l + 1) as f64 / (4.0 * std::f64::consts::PI)).sqrt()
}

/// Directions every identity is checked at besides random ones: poles, near-poles, the
/// equator and the axes.
pub fn special_directions() -> Vec<[f64; 3]> {
    let mut v = vec![
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.6, 0.8, 0.0],
        [-0.28, 0.96, 0.0],
    ];
    for s in [1e-8, 1e-150, 1e-300] {
        v.push([s * 0.6, s * 0.8, 1.0]);
        v.push([-s, 0.0, -1.0]);
    }
    v
}

/// Gauss-Legendre nodes and weights on [-1, 1] by Newton's method on P_n, in f64
/// (independent of the library's quadrature).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            loop {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    let (mut p0, mut p1) = (1.0, x);
                    for k in 2..=n {
                        let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                        p0 = p1;
                        p1 = p2;
                    }
                    let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                    return (x, 2.0 / ((1.0 - x * x) * dp * dp));
                }
            }
        })
        .collect()
}
