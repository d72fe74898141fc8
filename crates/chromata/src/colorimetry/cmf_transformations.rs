//! The CIE XYZ colour-matching functions from the functions they were made of — the
//! transformations colour-science names `RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs` and so on:
//!
//! - **Wright & Guild 1931 2° RGB → CIE 1931 2° XYZ** (CIE 1931; CIE 015:2018 §3.1): the
//!   chromaticity x = (0.49000 r + 0.31000 g + 0.20000 b)/(0.66697 r + 1.13240 g + 1.20063 b),
//!   y and z likewise (rows 0.17697 0.81240 0.01063 and 0.00000 0.01000 0.99000), of the
//!   normalised r̄ḡb̄; then x̄ = x/y·V, ȳ = V, z̄ = z/y·V with V the CIE 1924 photopic
//!   luminous efficiency function (the common denominator cancels in x/y and z/y).
//! - **Stiles & Burch 1959 10° RGB → CIE 1964 10° XYZ** (CIE 015:2018 §3.2): the matrix
//!   (0.341080 0.189145 0.387529; 0.139058 0.837460 0.073316; 0 0.039553 2.026200).
//! - **Stiles & Burch 1959 10° RGB → Stockman & Sharpe 10° LMS** (Stockman & Sharpe 2000):
//!   (0.1923252690 0.749548882 0.0675726702; 0.0192290085 0.940908496 0.113830196;
//!   0 0.0105107859 0.991427669), with s̄ = 0 above 505 nm.
//! - **Stockman & Sharpe 2° and 10° LMS → CIE 2015 2° and 10° XYZ** (CIE 170-2:2015): the
//!   matrices (1.94735469 −1.41445123 0.36476327; 0.68990272 0.34832189 0; 0 0 1.93485343) and
//!   (1.93986443 −1.34664359 0.43044935; 0.69283932 0.34967567 0; 0 0 2.14687945).
//!
//! Each takes wavelengths (nm) and gives x̄ȳz̄ (or l̄m̄s̄) at each, the source functions
//! Sprague-interpolated; NaN for a wavelength outside the source table or not finite
//! (colour-science extends the tables by their end values).

use crate::colorimetry::photometry::photopic_lef;
use crate::error::Result;
use crate::math::Mat3;
use crate::spectral::interpolation::{resample_points, Extrapolation, Interpolation};
use crate::spectral::matching_functions::at;

/// CIE 1931's transformation of Wright & Guild's r, g, b chromaticities (numerators).
const CIE1931_RGB_TO_XYZ: Mat3 =
    Mat3([[0.49000, 0.31000, 0.20000], [0.17697, 0.81240, 0.01063], [0.00000, 0.01000, 0.99000]]);
/// CIE 015's Stiles & Burch 1959 10° r̄ḡb̄ → CIE 1964 x̄₁₀ȳ₁₀z̄₁₀.
const CIE1964_RGB_TO_XYZ: Mat3 =
    Mat3([[0.341080, 0.189145, 0.387529], [0.139058, 0.837460, 0.073316], [0.000000, 0.039553, 2.026200]]);
/// Stockman & Sharpe 2000: Stiles & Burch 1959 10° r̄ḡb̄ → 10° l̄m̄s̄.
const SB1959_RGB_TO_LMS: Mat3 = Mat3([
    [0.1923252690, 0.749548882, 0.0675726702],
    [0.0192290085, 0.940908496, 0.113830196],
    [0.0000000000, 0.0105107859, 0.991427669],
]);
/// CIE 170-2:2015: 2° l̄m̄s̄ → x̄ȳz̄ (the CIE 2015 2° observer).
const CIE2015_LMS_TO_XYZ_2: Mat3 = Mat3([
    [1.94735469, -1.41445123, 0.36476327],
    [0.68990272, 0.34832189, 0.00000000],
    [0.00000000, 0.00000000, 1.93485343],
]);
/// CIE 170-2:2015: 10° l̄m̄s̄ → x̄ȳz̄ (the CIE 2015 10° observer).
const CIE2015_LMS_TO_XYZ_10: Mat3 = Mat3([
    [1.93986443, -1.34664359, 0.43044935],
    [0.69283932, 0.34967567, 0.00000000],
    [0.00000000, 0.00000000, 2.14687945],
]);

fn transformed(name: &str, m: &Mat3, wavelengths: &[f64]) -> Result<Vec<[f64; 3]>> {
    Ok(at(name, wavelengths)?.into_iter().map(|v| m.mul_vec(v)).collect())
}

/// The CIE 1931 2° x̄ȳz̄ from Wright & Guild's 1931 r̄ḡb̄ and V(λ).
pub fn rgb_2_degree_to_xyz_2_degree(wavelengths: &[f64]) -> Result<Vec<[f64; 3]>> {
    let rgb = at("Wright & Guild 1931 2 Degree RGB CMFs", wavelengths)?;
    let v = photopic_lef();
    let finite: Vec<f64> = wavelengths.iter().map(|&w| if w.is_finite() { w } else { 0.0 }).collect();
    let lum = resample_points(v.wavelengths(), v.values(), &finite, Interpolation::Sprague, Extrapolation::Constant)?;
    Ok(rgb
        .into_iter()
        .zip(lum)
        .map(|(c, l)| {
            let [x, y, z] = CIE1931_RGB_TO_XYZ.mul_vec(c);
            [x / y * l, l, z / y * l]
        })
        .collect())
}

/// The CIE 1964 10° x̄ȳz̄ from Stiles & Burch's 1959 10° r̄ḡb̄.
pub fn rgb_10_degree_to_xyz_10_degree(wavelengths: &[f64]) -> Result<Vec<[f64; 3]>> {
    transformed("Stiles & Burch 1959 10 Degree RGB CMFs", &CIE1964_RGB_TO_XYZ, wavelengths)
}

/// Stockman & Sharpe's 10° l̄m̄s̄ from Stiles & Burch's 1959 10° r̄ḡb̄ (s̄ = 0 above 505 nm).
pub fn rgb_10_degree_to_lms_10_degree(wavelengths: &[f64]) -> Result<Vec<[f64; 3]>> {
    let mut lms = transformed("Stiles & Burch 1959 10 Degree RGB CMFs", &SB1959_RGB_TO_LMS, wavelengths)?;
    for (v, &w) in lms.iter_mut().zip(wavelengths) {
        if w > 505.0 {
            v[2] = 0.0;
        }
    }
    Ok(lms)
}

/// The CIE 2015 2° x̄ȳz̄ from Stockman & Sharpe's 2° cone fundamentals.
pub fn lms_2_degree_to_xyz_2_degree(wavelengths: &[f64]) -> Result<Vec<[f64; 3]>> {
    transformed("Stockman & Sharpe 2 Degree Cone Fundamentals", &CIE2015_LMS_TO_XYZ_2, wavelengths)
}

/// The CIE 2015 10° x̄ȳz̄ from Stockman & Sharpe's 10° cone fundamentals.
pub fn lms_10_degree_to_xyz_10_degree(wavelengths: &[f64]) -> Result<Vec<[f64; 3]>> {
    transformed("Stockman & Sharpe 10 Degree Cone Fundamentals", &CIE2015_LMS_TO_XYZ_10, wavelengths)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::observer::Observer;

    /// The largest difference between `f` and an observer's table over the whole nanometres of
    /// `range`, and that observer's largest value.
    fn worst(f: fn(&[f64]) -> Result<Vec<[f64; 3]>>, o: Observer, range: (f64, f64), step: f64) -> f64 {
        let t = o.table();
        let n = t.wavelengths.len();
        let wl: Vec<f64> =
            t.wavelengths.iter().cloned().filter(|w| (range.0..=range.1).contains(w) && (w % step) == 0.0).collect();
        let got = f(&wl).unwrap();
        let mut worst = 0.0f64;
        for (w, g) in wl.iter().zip(got) {
            let i = t.wavelengths.iter().position(|x| x == w).unwrap();
            for k in 0..3 {
                worst = worst.max((g[k] - t.values[k * n + i]).abs());
            }
        }
        worst
    }

    #[test]
    fn the_transformations_give_back_the_cie_observers() {
        // Independent constructions: the CIE's own tables (CIE 015:2018 for 1931 and 1964, CIE
        // 170-2 / CVRL for 2015) against the transformations of the source functions. The 2015
        // observers are defined by the matrices on these fundamentals (to the tables' 6–7
        // digits); 1964 was made from these RGB functions by CIE 015's matrix (to ~1e-4, with
        // its rounding and smoothing); 1931 from Wright & Guild's data (colour-science's test
        // bound: 0.0025).
        assert!(worst(lms_2_degree_to_xyz_2_degree, Observer::Cie2015_2, (390.0, 830.0), 1.0) < 5e-6);
        assert!(worst(lms_10_degree_to_xyz_10_degree, Observer::Cie2015_10, (390.0, 830.0), 1.0) < 5e-6);
        // The historical observers differ from their sources' plain transformation: over the
        // whole tables at 5 nm by up to 0.066 (1964, its z̄ near its peak of 2.2) and 0.0067
        // (1931); colour-science's own test points and bounds (435, 545, 700 nm; 0.025 and
        // 0.0025) hold.
        for (f, o, bound) in [
            (rgb_10_degree_to_xyz_10_degree as fn(&[f64]) -> Result<Vec<[f64; 3]>>, Observer::Cie1964_10, 0.025),
            (rgb_2_degree_to_xyz_2_degree, Observer::Cie1931_2, 0.0025),
        ] {
            for w in [435.0, 545.0, 700.0] {
                assert!(worst(f, o, (w, w), 5.0) < bound, "{o:?} {w}");
            }
        }
        assert!(worst(rgb_10_degree_to_xyz_10_degree, Observer::Cie1964_10, (390.0, 830.0), 5.0) < 0.07);
        assert!(worst(rgb_2_degree_to_xyz_2_degree, Observer::Cie1931_2, (380.0, 780.0), 5.0) < 0.007);
        // s̄ above 505 nm is 0; outside the tables, NaN.
        let lms = rgb_10_degree_to_lms_10_degree(&[500.0, 600.0, 900.0, f64::NAN]).unwrap();
        assert!(lms[0][2] > 0.0 && lms[1][2] == 0.0 && lms[2][0].is_nan() && lms[3][1].is_nan());
    }
}
