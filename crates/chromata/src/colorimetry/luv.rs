//! CIE 1976 L*u*v* (CIELUV, CIE 015:2018 §8.2.2) and its polar form L*C*uv h_uv, relative to a
//! reference white given as XYZ on the same scale as the colours.
//!
//! u* = 13 L* (u′ − u′n), v* = 13 L* (v′ − v′n) with the CIE 1976 UCS u′v′ of the colour and of the
//! white. Black (X + 15Y + 3Z = 0) has L* = 0 and so u* = v* = 0, not NaN: the product with
//! L* = 0 is defined although u′v′ is not.

use crate::colorimetry::chromaticity::xyz_to_upvp;
use crate::colorimetry::lab::{lightness, lightness_in_place, luminance};
use crate::fastmath;

/// XYZ → L*u*v* relative to `white` (XYZ of the reference white, same scale as `xyz`).
#[inline]
pub fn xyz_to_luv(xyz: [f64; 3], white: [f64; 3]) -> [f64; 3] {
    luv_of(xyz, lightness(xyz[1] / white[1]), xyz_to_upvp(white))
}

/// L*u*v* of a colour from its L* and the white's u′v′ (one division for the colour's u′v′).
#[inline(always)]
fn luv_of(xyz: [f64; 3], l: f64, [un, vn]: [f64; 2]) -> [f64; 3] {
    let d = xyz[0] + 15.0 * xyz[1] + 3.0 * xyz[2];
    if d == 0.0 {
        return [l, 0.0, 0.0];
    }
    let r = 1.0 / d;
    let (u, v) = (4.0 * xyz[0] * r, 9.0 * xyz[1] * r);
    [l, 13.0 * l * (u - un), 13.0 * l * (v - vn)]
}

fastmath::avx2_twin! {
    /// XYZ rows (flat, three a row) → L*u*v* rows in `out`: the values of `xyz_to_luv` row by
    /// row, with the lightness's cube roots vectorised, block by block.
    pub fn xyz_to_luv_rows(xyz: &[f64], white: [f64; 3], out: &mut [f64]) {
        let white_upvp = xyz_to_upvp(white);
        let mut l = [0.0f64; fastmath::BLOCK];
        for (xs, os) in xyz.chunks(3 * fastmath::BLOCK).zip(out.chunks_mut(3 * fastmath::BLOCK)) {
            let l = &mut l[..xs.len() / 3];
            for (l, x) in l.iter_mut().zip(xs.chunks_exact(3)) {
                *l = x[1] / white[1];
            }
            lightness_in_place(l);
            for ((o, x), &l) in os.chunks_exact_mut(3).zip(xs.chunks_exact(3)).zip(l.iter()) {
                o.copy_from_slice(&luv_of([x[0], x[1], x[2]], l, white_upvp));
            }
        }
    }
}

/// L*u*v* → XYZ relative to `white`. L* = 0 is black (XYZ = 0).
#[inline]
pub fn luv_to_xyz(luv: [f64; 3], white: [f64; 3]) -> [f64; 3] {
    xyz_of(luv, xyz_to_upvp(white), white[1])
}

fastmath::avx2_twin! {
    /// L*u*v* rows (flat, three a row) → XYZ rows in `out`: `luv_to_xyz` row by row with the
    /// white's chromaticity computed once, compiled for AVX2 or AVX-512 (`xyz_of` picks its
    /// cases by selects, so the rows run as vectors).
    pub fn luv_to_xyz_rows(luv: &[f64], white: [f64; 3], out: &mut [f64]) {
        let white_upvp = xyz_to_upvp(white);
        for (o, c) in out.chunks_exact_mut(3).zip(luv.chunks_exact(3)) {
            o.copy_from_slice(&xyz_of([c[0], c[1], c[2]], white_upvp, white[1]));
        }
    }
}

/// XYZ of L*u*v* from the white's u′v′ and Y: every operation done and the case picked at the
/// end (black for L* = 0, NaN where v′ = 0), so that a loop of rows runs as vectors.
#[inline(always)]
fn xyz_of([l, us, vs]: [f64; 3], [un, vn]: [f64; 2], white_y: f64) -> [f64; 3] {
    // Divisions as written (not reciprocals): where v′ is small the formula amplifies every
    // rounding, and these are colour-science's operations.
    let (u, v) = (us / (13.0 * l) + un, vs / (13.0 * l) + vn);
    let y = luminance(l) * white_y;
    let (x, z) = (y * 9.0 * u / (4.0 * v), y * (12.0 - 3.0 * u - 20.0 * v) / (4.0 * v));
    let xyz = if v == 0.0 { [f64::NAN; 3] } else { [x, y, z] };
    if l == 0.0 {
        [0.0; 3]
    } else {
        xyz
    }
}

/// L*u*v* → the colour's CIE 1976 UCS chromaticity u′v′: u′ = u*/(13 L*) + u′n. Black (L* = 0)
/// has no chromaticity: NaN.
#[inline]
pub fn luv_to_upvp([l, u, v]: [f64; 3], white: [f64; 3]) -> [f64; 2] {
    if l == 0.0 {
        return [f64::NAN; 2];
    }
    let [un, vn] = xyz_to_upvp(white);
    [u / (13.0 * l) + un, v / (13.0 * l) + vn]
}

/// A CIE 1976 UCS chromaticity u′v′ at lightness L* → L*u*v* relative to `white`.
#[inline]
pub fn upvp_to_luv([u, v]: [f64; 2], l: f64, white: [f64; 3]) -> [f64; 3] {
    let [un, vn] = xyz_to_upvp(white);
    [l, 13.0 * l * (u - un), 13.0 * l * (v - vn)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cie_015_worked_values() {
        // colour-science 0.4.7's own test vector (colour/models/tests/test_cie_luv.py), XYZ of a
        // sample against the D65 white (0.3127, 0.3290): L*u*v* = 41.5278752, 96.83626271, 17.75210407.
        let white = [0.3127 / 0.3290, 1.0, (1.0 - 0.3127 - 0.3290) / 0.3290];
        let luv = xyz_to_luv([0.20654008, 0.12197225, 0.05136952], white);
        for (a, b) in luv.iter().zip([41.52787529, 96.83626054, 17.75210149]) {
            assert!((a - b).abs() < 1e-6, "{luv:?}");
        }
        let back = luv_to_xyz(luv, white);
        for (a, b) in back.iter().zip([0.20654008, 0.12197225, 0.05136952]) {
            assert!((a - b).abs() < 1e-12, "{back:?}");
        }
        assert_eq!(xyz_to_luv([0.0; 3], white), [0.0; 3]);
    }

    #[test]
    fn inverse_rows_are_the_row_function() {
        let white = [0.95047, 1.0, 1.08883];
        let mut luv = crate::colorimetry::lab::tests::awkward_rows().iter().map(|v| v * 60.0).collect::<Vec<_>>();
        // A row whose v′ is exactly 0 (the NaN case), checked to be one.
        let vn = xyz_to_upvp(white)[1];
        luv.extend([0.5, 1.0, -vn * 6.5]);
        assert!(luv_to_xyz([0.5, 1.0, -vn * 6.5], white)[0].is_nan());
        let mut out = vec![0.0; luv.len()];
        luv_to_xyz_rows(&luv, white, &mut out);
        for (row, got) in luv.chunks(3).zip(out.chunks(3)) {
            let want = luv_to_xyz([row[0], row[1], row[2]], white);
            for c in 0..3 {
                assert!(got[c].to_bits() == want[c].to_bits() || (got[c].is_nan() && want[c].is_nan()), "{row:?}");
            }
        }
    }

    #[test]
    fn vectorised_rows_are_the_row_function() {
        let white = [0.95047, 1.0, 1.08883];
        let xyz = crate::colorimetry::lab::tests::awkward_rows();
        let mut out = vec![0.0; xyz.len()];
        xyz_to_luv_rows(&xyz, white, &mut out);
        for (row, got) in xyz.chunks(3).zip(out.chunks(3)) {
            let want = xyz_to_luv([row[0], row[1], row[2]], white);
            for c in 0..3 {
                assert!(
                    got[c].to_bits() == want[c].to_bits() || (got[c].is_nan() && want[c].is_nan()),
                    "{row:?}: {got:?} vs {want:?}"
                );
            }
        }
        assert_eq!(luv_to_xyz([0.0; 3], white), [0.0; 3]);
    }
}
