//! Rotation of bands 0..=2 in closed form: band 1 is the rotation matrix with rows and
//! columns permuted to `(y, z, x)`; band 2 is the action `Q -> R Q R^T` on the traceless
//! symmetric `Q` with `f(d) = 1/4 sqrt(15/pi) d^T Q d` on band 2 (MATH.md (26)).

use crate::real::Real;

/// Bands 0..=2 in closed form: `out[..n]` from `input[..n]`, `n = (lmax+1)^2 <= 9`, for the
/// rotation matrix `r` (exactly orthonormal up to rounding). Never inlined: in `by_matrix`
/// its frame and the general path's are then alternatives on the stack, not a sum.
#[inline(never)]
pub(super) fn rotate_l2<T: Real>(lmax: usize, r: &[T; 9], input: &[T], out: &mut [T]) {
    let at = |k: usize| input.get(k).copied().unwrap_or(T::ZERO);
    let mut res = [T::ZERO; 9];
    res[0] = at(0);
    let [r00, r01, r02, r10, r11, r12, r20, r21, r22] = *r;
    let rows = [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]];
    let dot = |a: [T; 3], b: [T; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    if lmax >= 1 {
        // Band 1 is `R` acting on the vector (x, y, z) = (a_{1,1}, a_{1,-1}, a_{1,0}).
        let [x, y, z] = rows.map(|row| dot(row, [at(3), at(1), at(2)]));
        res[1] = y;
        res[2] = z;
        res[3] = x;
    }
    if lmax >= 2 {
        // Band 2 as a traceless symmetric Q with f = 1/4 sqrt(15/pi) d^T Q d on the unit
        // sphere (MATH.md (26): C2 = 2 C22, C20 = C22 / sqrt 3), rotated to R Q R^T.
        let s3 = T::from_f64(0.577_350_269_189_625_76); // 1/sqrt(3)
        let h3 = T::from_f64(0.866_025_403_784_438_65); // sqrt(3)/2
        let (am2, am1, a0, a1, a2) = (at(4), at(5), at(6), at(7), at(8));
        let q = [
            [a2 - a0 * s3, am2, a1],
            [am2, -a2 - a0 * s3, am1],
            [a1, am1, (a0 + a0) * s3],
        ];
        // Row i of R Q is (R_i . Q_j)_j, Q being symmetric; (R Q R^T)_ij = (R Q)_i . R_j.
        let [t0, t1, t2] = rows.map(|ri| q.map(|qj| dot(ri, qj)));
        let [r0, r1, r2] = rows;
        res[4] = dot(t0, r1);
        res[5] = dot(t1, r2);
        res[6] = h3 * dot(t2, r2);
        res[7] = dot(t0, r2);
        res[8] = T::HALF * (dot(t0, r0) - dot(t1, r1));
    }
    for (o, v) in out.iter_mut().zip(res) {
        *o = v;
    }
}
