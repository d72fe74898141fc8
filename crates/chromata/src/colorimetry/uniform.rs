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

/// sign(x)·|x|^p (powers of negative values keep the sign).
#[inline]
fn spow(x: f64, p: f64) -> f64 {
    if x < 0.0 {
        -fastmath::powf(-x, p)
    } else {
        fastmath::powf(x, p)
    }
}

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

/// Jz, az, bz → XYZ (D65, absolute), the inverse of `xyz_to_jzazbz`.
pub fn jzazbz_to_xyz([j, a, b]: Vec3) -> Vec3 {
    let jd = j + JZ_D0;
    let i = jd / (1.0 + JZ_D - JZ_D * jd);
    let to_lms_p = JZ_LMS_P_TO_IZAZBZ.inverse().expect("the published matrix is invertible");
    let lms = to_lms_p.mul_vec([i, a, b]).map(|n| {
        let vp = spow(n, 1.0 / JZ_M2);
        PQ_PEAK * spow((vp - PQ_C1).max(0.0) / (PQ_C2 - PQ_C3 * vp), 1.0 / PQ_M1)
    });
    let [xp, yp, z] = JZ_XYZ_TO_LMS.inverse().expect("the published matrix is invertible").mul_vec(lms);
    let x = (xp + (JZ_B - 1.0) * z) / JZ_B;
    [x, (yp + (JZ_G - 1.0) * x) / JZ_G, z]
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

/// Oklab L, a, b → XYZ (D65, white Y = 1), the inverse of `xyz_to_oklab`.
pub fn oklab_to_xyz(lab: Vec3) -> Vec3 {
    let lms = OK_LMS_TO_LAB.inverse().expect("the published matrix is invertible").mul_vec(lab).map(|c| c * c * c);
    OK_XYZ_TO_LMS.inverse().expect("the published matrix is invertible").mul_vec(lms)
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
