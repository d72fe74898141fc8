//! CIE 1976 L*a*b* (CIE 015:2018 §8.2.1) and the colour differences CIE 1976 (ΔE*ab),
//! CIE 1994 (ΔE*94, CIE 116-1995) and CIEDE2000 (CIE 142-2001; implemented as in Sharma, Wu &
//! Dalal, "The CIEDE2000 color-difference formula: implementation notes...", Color Res. Appl.
//! 30(1), 2005).

use crate::error::Result;
use crate::fastmath;

const EPSILON: f64 = 216.0 / 24389.0;
const KAPPA: f64 = 24389.0 / 27.0;

/// f(t) below (6/29)³ as CIE 015:2018 §8.2.1 writes it, (841/108)·t + 4/29 (the
/// same line as (κt + 16)/116; a multiply rather than a division, within an ulp of it).
#[inline(always)]
fn f_linear(t: f64) -> f64 {
    (841.0 / 108.0) * t + 4.0 / 29.0
}

#[inline]
fn f(t: f64) -> f64 {
    if t > EPSILON {
        fastmath::cbrt(t)
    } else {
        f_linear(t)
    }
}

#[inline]
fn f_inv(t: f64) -> f64 {
    let t3 = t * t * t;
    if t3 > EPSILON {
        t3
    } else {
        (116.0 * t - 16.0) / KAPPA
    }
}

/// XYZ → L*a*b* relative to `white` (XYZ of the reference white, same scale as `xyz`).
#[inline]
pub fn xyz_to_lab(xyz: [f64; 3], white: [f64; 3]) -> [f64; 3] {
    let fx = f(xyz[0] / white[0]);
    let fy = f(xyz[1] / white[1]);
    let fz = f(xyz[2] / white[2]);
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// `f` of every value (at most `fastmath::BLOCK`), in place: the cube roots vectorised
/// (`fastmath`), the same bits as `f`.
#[inline(always)]
fn f_in_place(t: &mut [f64]) {
    // The linear segment's value where it applies, NaN where the root does (a NaN ratio gives
    // NaN either way), computed before the roots replace the ratios: no copy of the ratios is
    // kept (copying is one more pass, and on Zen 3 about 30× slower when the destination sits
    // a few bytes past the source modulo 4096, a stack buffer beside an array being at any
    // such offset).
    let mut linear = [0.0f64; fastmath::BLOCK];
    let linear = &mut linear[..t.len()];
    for (l, &r) in linear.iter_mut().zip(t.iter()) {
        *l = linear_or_nan(r);
    }
    fastmath::cbrt_in_place(t);
    for (v, &l) in t.iter_mut().zip(linear.iter()) {
        // Written every time (a blend), not only where it changes (a masked store, slower).
        *v = root_or_linear(*v, l);
    }
}

/// `f`'s linear segment at the ratio r, or NaN where `f` takes the cube root (a NaN ratio is
/// NaN either way): kept beside the ratios while the roots replace them in place.
#[inline(always)]
fn linear_or_nan(r: f64) -> f64 {
    if r > EPSILON {
        f64::NAN
    } else {
        f_linear(r)
    }
}

/// `f` from the ratio's cube root and `linear_or_nan` of it.
#[inline(always)]
fn root_or_linear(root: f64, linear: f64) -> f64 {
    if linear.is_nan() {
        root
    } else {
        linear
    }
}

/// Rows of three per block of `xyz_to_lab_rows`: a whole number of rows within a block, and
/// 480 values, a whole number of the cube root's steps on eight lanes (sixteen values) and on
/// four (eight). 510 values left six a block to its scalar remainder (2.5 % of a conversion);
/// 504, whole steps on four lanes, left eight on eight lanes (a tenth of the root's time in a
/// profile on AVX-512).
const LAB_ROWS: usize = fastmath::BLOCK / 3 / 16 * 16;

fastmath::avx2_twin! {
    /// XYZ rows (flat, three values a row) → L*a*b* rows in `out` relative to `white`: the values
    /// of `xyz_to_lab` row by row, with the cube roots vectorised, block by block.
    pub fn xyz_to_lab_rows(xyz: &[f64], white: [f64; 3], out: &mut [f64]) {
        // Three passes a block: the ratios (and the linear segment's values beside them, NaN
        // where the root applies, as `f_in_place`), the roots, then the segment choice with
        // the row formula.
        let mut linear = [0.0f64; 3 * LAB_ROWS];
        for (xs, os) in xyz.chunks(3 * LAB_ROWS).zip(out.chunks_mut(3 * LAB_ROWS)) {
            let linear = &mut linear[..os.len()];
            for ((o, l), x) in os.chunks_exact_mut(3).zip(linear.chunks_exact_mut(3)).zip(xs.chunks_exact(3)) {
                for c in 0..3 {
                    let r = x[c] / white[c];
                    o[c] = r;
                    l[c] = linear_or_nan(r);
                }
            }
            fastmath::cbrt_in_place(os);
            for (o, l) in os.chunks_exact_mut(3).zip(linear.chunks_exact(3)) {
                let f = [0, 1, 2].map(|c| root_or_linear(o[c], l[c]));
                let (fx, fy, fz) = (f[0], f[1], f[2]);
                o.copy_from_slice(&[116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]);
            }
        }
    }
}

fastmath::avx2_twin! {
    /// The CIE 1976 lightness of every relative luminance Y/Yn, in place (`lightness`
    /// vectorised, block by block).
    pub fn lightness_in_place(y_relative: &mut [f64]) {
        for block in y_relative.chunks_mut(fastmath::BLOCK) {
            f_in_place(block);
            for v in block {
                *v = 116.0 * *v - 16.0;
            }
        }
    }
}

/// L*a*b* → XYZ relative to `white`.
#[inline]
pub fn lab_to_xyz([l, a, b]: [f64; 3], white: [f64; 3]) -> [f64; 3] {
    let fy = (l + 16.0) / 116.0;
    let fx = fy + a / 500.0;
    let fz = fy - b / 200.0;
    [f_inv(fx) * white[0], luminance(l) * white[1], f_inv(fz) * white[2]]
}

/// Rectangular (J, a, b) → polar (J, C, h): C = √(a² + b²), h = atan2(b, a) in degrees, in
/// [0, 360) (CIE 015:2018 §8.2.1.3 for CIELAB's C*ab, h_ab; the same for CIELUV's C*uv, h_uv).
#[inline]
pub fn to_polar([j, a, b]: [f64; 3]) -> [f64; 3] {
    polar_of(j, a, b, fastmath::atan2(b, a))
}

/// (J, C, h) from J, a, b and atan2(b, a).
#[inline(always)]
fn polar_of(j: f64, a: f64, b: f64, angle: f64) -> [f64; 3] {
    let h = angle.to_degrees();
    // atan2 is within [−180°, 180°]: negative angles move up a turn (what rem_euclid would do,
    // without its fmod call); 360 itself (from −ε) folds to 0. −0 stays −0.
    let h = if h < 0.0 { h + 360.0 } else { h };
    [j, fastmath::hypot(a, b), if h >= 360.0 { 0.0 } else { h }]
}

/// `to_polar` of rows of three (flat) into `out`, the arctangents vectorised (the same bits).
pub fn to_polar_rows(jab: &[f64], out: &mut [f64]) {
    let a: Vec<f64> = jab.chunks_exact(3).map(|r| r[1]).collect();
    let b: Vec<f64> = jab.chunks_exact(3).map(|r| r[2]).collect();
    let mut angle = vec![0.0; a.len()];
    fastmath::atan2_slices(&b, &a, &mut angle);
    for ((o, r), h) in out.chunks_exact_mut(3).zip(jab.chunks_exact(3)).zip(angle) {
        o.copy_from_slice(&polar_of(r[0], r[1], r[2], h));
    }
}

/// Polar (J, C, h in degrees) → rectangular (J, a, b).
#[inline]
pub fn from_polar([j, c, h]: [f64; 3]) -> [f64; 3] {
    let (s, co) = h.to_radians().sin_cos();
    [j, c * co, c * s]
}

/// The CIE 1976 lightness L* of the relative luminance Y/Yn (CIE 015:2018 eq. 8.1 with its
/// linear segment below (6/29)³).
#[inline]
pub fn lightness(y_relative: f64) -> f64 {
    116.0 * f(y_relative) - 16.0
}

/// Relative luminance Y/Yn of a CIE 1976 lightness L* (the inverse of `lightness`).
#[inline]
pub fn luminance(l: f64) -> f64 {
    if l > KAPPA * EPSILON {
        let fy = (l + 16.0) / 116.0;
        fy * fy * fy
    } else {
        l / KAPPA
    }
}

/// A colour-difference formula over CIELAB.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeltaE {
    /// CIE 1976 ΔE*ab: the Euclidean distance in CIELAB.
    Cie1976,
    /// CIE 1994, graphic-arts weights (kL = 1, K1 = 0.045, K2 = 0.015).
    Cie1994,
    /// CIE 1994, textile weights (kL = 2, K1 = 0.048, K2 = 0.014).
    Cie1994Textiles,
    /// CIEDE2000 (CIE 142-2001) with kL = kC = kH = 1.
    Cie2000,
    /// CIEDE2000 with the textile industry's lightness weight kL = 2 (kC = kH = 1).
    Cie2000Textiles,
}

impl DeltaE {
    /// The canonical names `from_name` takes (textile weights are chosen by variant).
    pub const NAMES: [&'static str; 3] = ["CIE 2000", "CIE 1976", "CIE 1994"];

    /// The formula of a name; unknown names are an error with suggestions.
    pub fn from_name(name: &str) -> Result<Self> {
        use DeltaE::*;
        crate::names::lookup(
            "delta E method",
            name,
            &[
                ("CIE 2000", Cie2000),
                ("CIEDE2000", Cie2000),
                ("CIE 1976", Cie1976),
                ("CIE76", Cie1976),
                ("CIE 1994", Cie1994),
                ("CIE94", Cie1994),
            ],
            &Self::NAMES,
        )
    }
}

/// The colour difference between two L*a*b* colours (the first is the reference for CIE 1994).
pub fn delta_e(lab1: [f64; 3], lab2: [f64; 3], method: DeltaE) -> f64 {
    match method {
        DeltaE::Cie1976 => {
            ((lab1[0] - lab2[0]).powi(2) + (lab1[1] - lab2[1]).powi(2) + (lab1[2] - lab2[2]).powi(2)).sqrt()
        }
        DeltaE::Cie1994 => delta_e_1994(lab1, lab2, 1.0, 0.045, 0.015),
        DeltaE::Cie1994Textiles => delta_e_1994(lab1, lab2, 2.0, 0.048, 0.014),
        DeltaE::Cie2000 => delta_e_2000(lab1, lab2),
        DeltaE::Cie2000Textiles => delta_e_2000_weighted(lab1, lab2, 2.0),
    }
}

fn delta_e_1994(lab1: [f64; 3], lab2: [f64; 3], k_l: f64, k1: f64, k2: f64) -> f64 {
    let c1 = lab1[1].hypot(lab1[2]);
    let c2 = lab2[1].hypot(lab2[2]);
    let dl = lab1[0] - lab2[0];
    let dc = c1 - c2;
    let da = lab1[1] - lab2[1];
    let db = lab1[2] - lab2[2];
    // ΔH² can come out a hair below zero from rounding.
    let dh2 = (da * da + db * db - dc * dc).max(0.0);
    let s_c = 1.0 + k1 * c1;
    let s_h = 1.0 + k2 * c1;
    ((dl / k_l).powi(2) + (dc / s_c).powi(2) + dh2 / (s_h * s_h)).sqrt()
}

/// CIEDE2000 with kL = kC = kH = 1.
pub fn delta_e_2000(lab1: [f64; 3], lab2: [f64; 3]) -> f64 {
    delta_e_2000_weighted(lab1, lab2, 1.0)
}

/// CIEDE2000 with lightness weight `k_l` (CIE 142-2001's parametric factor; kC = kH = 1).
pub fn delta_e_2000_weighted(lab1: [f64; 3], lab2: [f64; 3], k_l: f64) -> f64 {
    let [l1, a1, b1] = lab1;
    let [l2, a2, b2] = lab2;
    let c_bar = 0.5 * (a1.hypot(b1) + a2.hypot(b2));
    let c7 = c_bar.powi(7);
    let g = 0.5 * (1.0 - (c7 / (c7 + 25f64.powi(7))).sqrt());
    let a1p = (1.0 + g) * a1;
    let a2p = (1.0 + g) * a2;
    let c1p = a1p.hypot(b1);
    let c2p = a2p.hypot(b2);
    let hue = |b: f64, a: f64| {
        if b == 0.0 && a == 0.0 {
            0.0
        } else {
            let h = b.atan2(a).to_degrees();
            if h < 0.0 {
                h + 360.0
            } else {
                h
            }
        }
    };
    let h1p = hue(b1, a1p);
    let h2p = hue(b2, a2p);
    let dlp = l2 - l1;
    let dcp = c2p - c1p;
    let chroma_zero = c1p * c2p == 0.0;
    let dhp = if chroma_zero {
        0.0
    } else {
        let d = h2p - h1p;
        if d > 180.0 {
            d - 360.0
        } else if d < -180.0 {
            d + 360.0
        } else {
            d
        }
    };
    let d_hp = 2.0 * (c1p * c2p).sqrt() * (dhp / 2.0).to_radians().sin();
    let l_bar = 0.5 * (l1 + l2);
    let cp_bar = 0.5 * (c1p + c2p);
    let hp_bar = if chroma_zero {
        h1p + h2p
    } else if (h1p - h2p).abs() <= 180.0 {
        0.5 * (h1p + h2p)
    } else if h1p + h2p < 360.0 {
        0.5 * (h1p + h2p + 360.0)
    } else {
        0.5 * (h1p + h2p - 360.0)
    };
    let t = 1.0 - 0.17 * (hp_bar - 30.0).to_radians().cos()
        + 0.24 * (2.0 * hp_bar).to_radians().cos()
        + 0.32 * (3.0 * hp_bar + 6.0).to_radians().cos()
        - 0.20 * (4.0 * hp_bar - 63.0).to_radians().cos();
    let d_theta = 30.0 * (-((hp_bar - 275.0) / 25.0).powi(2)).exp();
    let cp7 = cp_bar.powi(7);
    let r_c = 2.0 * (cp7 / (cp7 + 25f64.powi(7))).sqrt();
    let l50 = (l_bar - 50.0).powi(2);
    let s_l = 1.0 + 0.015 * l50 / (20.0 + l50).sqrt();
    let s_c = 1.0 + 0.045 * cp_bar;
    let s_h = 1.0 + 0.015 * cp_bar * t;
    let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
    let (tl, tc, th) = (dlp / (k_l * s_l), dcp / s_c, d_hp / s_h);
    (tl * tl + tc * tc + th * th + r_t * tc * th).sqrt()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    #[test]
    fn lab_round_trip_and_white() {
        let white = [0.95047, 1.0, 1.08883];
        let lab = xyz_to_lab(white, white);
        assert!((lab[0] - 100.0).abs() < 1e-12 && lab[1].abs() < 1e-12 && lab[2].abs() < 1e-12);
        for xyz in [[0.2, 0.3, 0.4], [0.001, 0.002, 0.0005], [0.9, 0.5, 0.01]] {
            let back = lab_to_xyz(xyz_to_lab(xyz, white), white);
            for k in 0..3 {
                assert!((back[k] - xyz[k]).abs() < 1e-14, "{xyz:?} -> {back:?}");
            }
        }
    }

    /// Rows spanning both branches of f, negatives, zeros, NaN and infinities.
    pub(crate) fn awkward_rows() -> Vec<f64> {
        let mut v: Vec<f64> = (0..3000).map(|i| ((i * 7919) % 2003) as f64 / 1000.0 - 0.3).collect();
        v.extend([0.0, 0.0, 0.0, f64::NAN, 0.5, f64::INFINITY, -1.0, 1e-300, 1e300, EPSILON, 0.0, -0.0]);
        v
    }

    #[test]
    fn vectorised_rows_are_the_row_function() {
        let white = [0.95047, 1.0, 1.08883];
        let xyz = awkward_rows();
        let mut out = vec![0.0; xyz.len()];
        xyz_to_lab_rows(&xyz, white, &mut out);
        let mut l = xyz.iter().map(|y| y / white[1]).collect::<Vec<_>>();
        lightness_in_place(&mut l);
        for (i, row) in xyz.chunks(3).enumerate() {
            let want = xyz_to_lab([row[0], row[1], row[2]], white);
            for c in 0..3 {
                let got = out[3 * i + c];
                assert!(
                    got.to_bits() == want[c].to_bits() || (got.is_nan() && want[c].is_nan()),
                    "{row:?}: {got} vs {want:?}"
                );
            }
        }
        let mut polar = vec![0.0; xyz.len()];
        to_polar_rows(&out, &mut polar);
        for (row, got) in out.chunks(3).zip(polar.chunks(3)) {
            let want = to_polar([row[0], row[1], row[2]]);
            for c in 0..3 {
                assert!(got[c].to_bits() == want[c].to_bits() || (got[c].is_nan() && want[c].is_nan()), "{row:?}");
            }
        }
        for (y, got) in xyz.iter().zip(&l) {
            let want = lightness(y / white[1]);
            assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()), "{y}");
        }
        // The vectorised root is libm's to within an ulp: L* of 18 % grey to 1e-13.
        assert!((lightness(0.18) - (116.0 * 0.18f64.cbrt() - 16.0)).abs() < 1e-13);
    }

    #[test]
    fn sharma_first_pairs() {
        // Sharma, Wu & Dalal (2005) Table 1, pairs 1 and 17 (the full 34 are a Python test).
        assert!((delta_e_2000([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485]) - 2.0425).abs() < 1e-4);
        assert!((delta_e_2000([50.0, 2.5, 0.0], [73.0, 25.0, -18.0]) - 27.1492).abs() < 1e-4);
        // Greys differing in L only: ΔE00 = |ΔL| / (kL·SL), SL = 1 + 0.015·25/√45 at L̄ = 55.
        let s_l = 1.0 + 0.015 * 25.0 / 45f64.sqrt();
        let textiles = delta_e([50.0, 0.0, 0.0], [60.0, 0.0, 0.0], DeltaE::Cie2000Textiles);
        assert!((textiles - 10.0 / (2.0 * s_l)).abs() < 1e-12);
    }
}
