//! Two perceptually uniform colour spaces whose Euclidean distances are colour differences, used
//! as objectives when fitting camera matrices (`camera::idt`) and for colour differences:
//!
//! - **Jzazbz** (Safdar, Cui, Kim & Luo 2017, Optics Express 25(13) 15131): XYZ (D65, absolute,
//!   cd/m²) → a cone space after a blue–yellow correction of X and Y, each cone signal by the
//!   SMPTE ST 2084 inverse EOTF (10 000 cd/m² peak) with the paper's re-optimised exponent
//!   m₂ = 1.7·2523/32, then the opponent matrix and the lightness compression J = (1 + d)·I /
//!   (1 + d·I) − d₀.
//! - **Oklab** (Ottosson 2020, "A perceptual color space for image processing"): XYZ (D65,
//!   relative, white Y = 1) → LMS by M₁, the cube root, then M₂.
//!
//! Both continue below zero by sign-preserving powers (colour-science's `spow`), so negative
//! inputs map without NaN; the inverses undo the forward maps to rounding (Jzazbz's where the
//! cone signals are not negative: its inverse clamps them to 0, as the ST 2084 EOTF does).

use crate::fastmath;
use crate::math::{Mat3, Vec3};
use std::sync::OnceLock;

use fastmath::spow;

// Safdar et al. 2017, eqs. 1–9 (the constants as published).
const JZ_B: f64 = 1.15;
const JZ_G: f64 = 0.66;
const JZ_D: f64 = -0.56;
const JZ_D0: f64 = 1.629_549_953_282_156_6e-11;
const PQ_M1: f64 = 2610.0 / 4096.0 / 4.0;
const JZ_M2: f64 = 1.7 * 2523.0 / 32.0;
const PQ_C1: f64 = 3424.0 / 4096.0;
const PQ_C2: f64 = 2413.0 / 4096.0 * 32.0;
const PQ_C3: f64 = 2392.0 / 4096.0 * 32.0;
const PQ_PEAK: f64 = 10_000.0;

const JZ_XYZ_TO_LMS: Mat3 =
    Mat3([[0.41478972, 0.579999, 0.0146480], [-0.2015100, 1.120649, 0.0531008], [-0.0166008, 0.264800, 0.6684799]]);
const JZ_LMS_P_TO_IZAZBZ: Mat3 =
    Mat3([[0.5, 0.5, 0.0], [3.524000, -4.066708, 0.542708], [0.199076, 1.096799, -1.295875]]);

/// XYZ (D65, absolute: cd/m²) → Jz, az, bz (Safdar et al. 2017).
pub fn xyz_to_jzazbz([x, y, z]: Vec3) -> Vec3 {
    let xp = JZ_B * x - (JZ_B - 1.0) * z;
    let yp = JZ_G * y - (JZ_G - 1.0) * x;
    let lms = JZ_XYZ_TO_LMS.mul_vec([xp, yp, z]);
    let lms_p = lms.map(|c| {
        let yp = spow(c / PQ_PEAK, PQ_M1);
        spow((PQ_C1 + PQ_C2 * yp) / (PQ_C3 * yp + 1.0), JZ_M2)
    });
    let [i, a, b] = JZ_LMS_P_TO_IZAZBZ.mul_vec(lms_p);
    [(1.0 + JZ_D) * i / (1.0 + JZ_D * i) - JZ_D0, a, b]
}

/// `xyz_to_jzazbz` over rows of XYZ (3 values each) into `out` (the same length), the powers
/// vectorised (`fastmath::powf_in_place`): the same bits as the per-colour function.
pub fn xyz_to_jzazbz_rows(xyz: &[f64], out: &mut [f64]) {
    debug_assert_eq!(xyz.len(), out.len());
    for (x, o) in xyz.chunks_exact(3).zip(out.chunks_exact_mut(3)) {
        let xp = JZ_B * x[0] - (JZ_B - 1.0) * x[2];
        let yp = JZ_G * x[1] - (JZ_G - 1.0) * x[0];
        o.copy_from_slice(&JZ_XYZ_TO_LMS.mul_vec([xp, yp, x[2]]));
    }
    // spow(c / peak, m₁), then spow of the rational function to m₂: |·| through the slice
    // power, the sign put back (as `spow`).
    let mut negative: Vec<bool> = out.iter().map(|&c| c < 0.0).collect();
    for c in out.iter_mut() {
        *c = c.abs() / PQ_PEAK;
    }
    fastmath::powf_in_place(out, PQ_M1);
    for (c, &neg) in out.iter_mut().zip(&negative) {
        let yp = if neg { -*c } else { *c };
        *c = (PQ_C1 + PQ_C2 * yp) / (PQ_C3 * yp + 1.0);
    }
    for (c, neg) in out.iter_mut().zip(negative.iter_mut()) {
        *neg = *c < 0.0;
        *c = c.abs();
    }
    fastmath::powf_in_place(out, JZ_M2);
    for (o, neg) in out.chunks_exact_mut(3).zip(negative.chunks_exact(3)) {
        let lms_p: [f64; 3] = std::array::from_fn(|k| if neg[k] { -o[k] } else { o[k] });
        let [i, a, b] = JZ_LMS_P_TO_IZAZBZ.mul_vec(lms_p);
        o.copy_from_slice(&[(1.0 + JZ_D) * i / (1.0 + JZ_D * i) - JZ_D0, a, b]);
    }
}

/// Jz, az, bz → XYZ (D65, absolute), the inverse of `xyz_to_jzazbz`.
pub fn jzazbz_to_xyz([j, a, b]: Vec3) -> Vec3 {
    let jd = j + JZ_D0;
    let i = jd / (1.0 + JZ_D - JZ_D * jd);
    let [to_lms_p, to_xyz] = *inverses(&JZ_INVERSES, [JZ_LMS_P_TO_IZAZBZ, JZ_XYZ_TO_LMS]);
    let lms = to_lms_p.mul_vec([i, a, b]).map(|n| {
        let vp = spow(n, 1.0 / JZ_M2);
        PQ_PEAK * spow((vp - PQ_C1).max(0.0) / (PQ_C2 - PQ_C3 * vp), 1.0 / PQ_M1)
    });
    let [xp, yp, z] = to_xyz.mul_vec(lms);
    let x = (xp + (JZ_B - 1.0) * z) / JZ_B;
    [x, (yp + (JZ_G - 1.0) * x) / JZ_G, z]
}

/// `jzazbz_to_xyz` over rows (3 values each) into `out`, the powers vectorised: the same bits as
/// the per-colour function.
pub fn jzazbz_to_xyz_rows(jab: &[f64], out: &mut [f64]) {
    debug_assert_eq!(jab.len(), out.len());
    let [to_lms_p, to_xyz] = *inverses(&JZ_INVERSES, [JZ_LMS_P_TO_IZAZBZ, JZ_XYZ_TO_LMS]);
    for (v, o) in jab.chunks_exact(3).zip(out.chunks_exact_mut(3)) {
        let jd = v[0] + JZ_D0;
        let i = jd / (1.0 + JZ_D - JZ_D * jd);
        o.copy_from_slice(&to_lms_p.mul_vec([i, v[1], v[2]]));
    }
    // spow(n, 1/m₂), the PQ ratio clamped at 0, spow(·, 1/m₁)·peak; signs as `spow`.
    let mut negative: Vec<bool> = out.iter().map(|&c| c < 0.0).collect();
    for c in out.iter_mut() {
        *c = c.abs();
    }
    fastmath::powf_in_place(out, 1.0 / JZ_M2);
    for (c, neg) in out.iter_mut().zip(negative.iter_mut()) {
        let vp = if *neg { -*c } else { *c };
        let ratio = (vp - PQ_C1).max(0.0) / (PQ_C2 - PQ_C3 * vp);
        *neg = ratio < 0.0;
        *c = ratio.abs();
    }
    fastmath::powf_in_place(out, 1.0 / PQ_M1);
    for (o, neg) in out.chunks_exact_mut(3).zip(negative.chunks_exact(3)) {
        let lms: [f64; 3] = std::array::from_fn(|k| PQ_PEAK * if neg[k] { -o[k] } else { o[k] });
        let [xp, yp, z] = to_xyz.mul_vec(lms);
        let x = (xp + (JZ_B - 1.0) * z) / JZ_B;
        o.copy_from_slice(&[x, (yp + (JZ_G - 1.0) * x) / JZ_G, z]);
    }
}

// Ottosson 2020: M₁ (XYZ → LMS) and M₂ (LMS′ → Lab) as published.
const OK_XYZ_TO_LMS: Mat3 = Mat3([
    [0.8189330101, 0.3618667424, -0.1288597137],
    [0.0329845436, 0.9293118715, 0.0361456387],
    [0.0482003018, 0.2643662691, 0.6338517070],
]);
const OK_LMS_TO_LAB: Mat3 = Mat3([
    [0.2104542553, 0.7936177850, -0.0040720468],
    [1.9779984951, -2.4285922050, 0.4505937099],
    [0.0259040371, 0.7827717662, -0.8086757660],
]);

/// XYZ (D65, white Y = 1) → Oklab L, a, b (Ottosson 2020).
pub fn xyz_to_oklab(xyz: Vec3) -> Vec3 {
    OK_LMS_TO_LAB.mul_vec(OK_XYZ_TO_LMS.mul_vec(xyz).map(fastmath::cbrt))
}

/// `xyz_to_oklab` over rows of XYZ (3 values each) into `out`, the cube roots vectorised
/// (`fastmath::cbrt_in_place`): the same bits as the per-colour function.
pub fn xyz_to_oklab_rows(xyz: &[f64], out: &mut [f64]) {
    debug_assert_eq!(xyz.len(), out.len());
    for (x, o) in xyz.chunks_exact(3).zip(out.chunks_exact_mut(3)) {
        o.copy_from_slice(&OK_XYZ_TO_LMS.mul_vec([x[0], x[1], x[2]]));
    }
    fastmath::cbrt_in_place(out);
    for o in out.chunks_exact_mut(3) {
        let lab = OK_LMS_TO_LAB.mul_vec([o[0], o[1], o[2]]);
        o.copy_from_slice(&lab);
    }
}

/// Oklab L, a, b → XYZ (D65, white Y = 1), the inverse of `xyz_to_oklab`.
pub fn oklab_to_xyz(lab: Vec3) -> Vec3 {
    let [to_lms, to_xyz] = *inverses(&OK_INVERSES, [OK_LMS_TO_LAB, OK_XYZ_TO_LMS]);
    to_xyz.mul_vec(to_lms.mul_vec(lab).map(|c| c * c * c))
}

static JZ_INVERSES: OnceLock<[Mat3; 2]> = OnceLock::new();
static OK_INVERSES: OnceLock<[Mat3; 2]> = OnceLock::new();

/// The inverses of a space's two published matrices, computed once (as colour-science takes
/// them: the inverse of the forward matrix).
fn inverses(cell: &'static OnceLock<[Mat3; 2]>, forward: [Mat3; 2]) -> &'static [Mat3; 2] {
    cell.get_or_init(|| forward.map(|m| m.inverse().expect("the published matrices are invertible")))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The papers' own anchors: Oklab's white (D65 XYZ 0.950, 1, 1.089) is L = 1, a = b = 0 to
    /// the matrices' 10 digits (Ottosson 2020, "the table of test values": X 0.950, Y 1.000,
    /// Z 1.089 → 1.000, 0.000, 0.000), and its red test value X 1, Y 0, Z 0 → 0.450, 1.236,
    /// −0.019; Jzazbz keeps a neutral's az, bz near 0 (the matrix rows sum to 0) and J of black
    /// is −d₀ + (1 + d)·I(0) / (1 + d·I(0)), ≈ 0. The inverses undo the forward maps.
    #[test]
    fn published_anchors_and_round_trips() {
        let w = xyz_to_oklab([0.950, 1.0, 1.089]);
        assert!((w[0] - 1.0).abs() < 1e-3 && w[1].abs() < 1e-3 && w[2].abs() < 1e-3, "{w:?}");
        let r = xyz_to_oklab([1.0, 0.0, 0.0]);
        for (g, e) in r.iter().zip([0.450, 1.236, -0.019]) {
            assert!((g - e).abs() < 5e-4, "{r:?}");
        }
        // The row kernels: the same bits as the per-colour functions, negative values included.
        let rows: Vec<f64> =
            (0..300).map(|k| ((k * 37 % 101) as f64 / 40.0 - 0.3) * if k % 7 == 0 { 100.0 } else { 1.0 }).collect();
        let (mut jz, mut ok, mut back) = (vec![0.0; 300], vec![0.0; 300], vec![0.0; 300]);
        xyz_to_jzazbz_rows(&rows, &mut jz);
        xyz_to_oklab_rows(&rows, &mut ok);
        jzazbz_to_xyz_rows(&jz, &mut back);
        for (k, x) in rows.chunks_exact(3).enumerate() {
            let x = [x[0], x[1], x[2]];
            assert_eq!(
                jz[3 * k..3 * k + 3].iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                xyz_to_jzazbz(x).map(f64::to_bits).to_vec(),
                "{x:?}"
            );
            assert_eq!(
                ok[3 * k..3 * k + 3].iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                xyz_to_oklab(x).map(f64::to_bits).to_vec(),
                "{x:?}"
            );
            let j = [jz[3 * k], jz[3 * k + 1], jz[3 * k + 2]];
            let b = &back[3 * k..3 * k + 3];
            let e = jzazbz_to_xyz(j);
            assert!(
                b.iter().zip(e).all(|(p, q)| p.to_bits() == q.to_bits() || (p.is_nan() && q.is_nan())),
                "{j:?} {b:?} {e:?}"
            );
        }
        let black = xyz_to_jzazbz([0.0; 3]);
        assert!(black.iter().all(|v| v.abs() < 1e-9), "{black:?}");
        for xyz in [[0.2, 0.3, 0.4], [95.0, 100.0, 108.0], [-0.01, 0.02, 0.5], [1e3, 9e2, 1.2e3]] {
            let back = jzazbz_to_xyz(xyz_to_jzazbz(xyz));
            let ok = oklab_to_xyz(xyz_to_oklab(xyz));
            // (Jzazbz's inverse clamps a negative cone signal to 0, as the ST 2084 EOTF does.)
            let exact_jz = xyz[0] >= 0.0;
            for k in 0..3 {
                assert!(!exact_jz || (back[k] - xyz[k]).abs() <= 1e-10 * xyz[k].abs().max(1.0), "{xyz:?} {back:?}");
                assert!((ok[k] - xyz[k]).abs() <= 1e-12 * xyz[k].abs().max(1.0), "{xyz:?} {ok:?}");
            }
        }
    }
}
