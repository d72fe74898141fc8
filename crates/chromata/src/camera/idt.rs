//! ACES Input Device Transforms from a camera's spectral sensitivities, as the Academy's
//! RAW to ACES v1 (rawtoaces) and its procedure P-2013-001 make them (colour-science's
//! `matrix_idt` with its default `optimisation_factory_rawtoaces_v1`):
//!
//! 1. the illuminant is scaled so that the most sensitive channel sees 1 from it
//!    (`normalise_illuminant`), and the white-balance multipliers make the illuminant's camera
//!    response neutral, the smallest multiplier 1 (`white_balance_multipliers`);
//! 2. the training reflectances (rawtoaces' 190 patches by default) give white-balanced camera
//!    RGB and XYZ (perfect reflector Y = 1), the XYZ adapted to the ACES white by a von Kries
//!    transform (CAT02 by default);
//! 3. the 3×3 matrix B from white-balanced camera RGB to ACES2065-1 is fitted by least squares on
//!    the CIELAB differences (white: the ACES white), under the constraint that each row sums
//!    to 1 so that the neutral stays neutral (six free entries; `whitepoint_preserving`).
//!    rawtoaces minimises the same sum of squares with Ceres; here Levenberg–Marquardt from the
//!    identity with a central-difference Jacobian, to a relative step of 1e-12.
//!
//! Every spectrum is sampled on one wavelength grid; the sums are plain sums over it.

use crate::adaptation::{matrix_chromatic_adaptation, Cat};
use crate::colorimetry::lab::xyz_to_lab;
use crate::error::Result;
use crate::invalid;
use crate::math::Mat3;

/// The white-balance multipliers of camera `sensitivities` (R, G, B per wavelength) under
/// `illuminant` (one value per wavelength): 1 / Σ S·E per channel, scaled so that the smallest is 1.
pub fn white_balance_multipliers(sensitivities: &[[f64; 3]], illuminant: &[f64]) -> Result<[f64; 3]> {
    same_grid(sensitivities.len(), illuminant.len(), "sensitivities", "illuminant")?;
    finite(sensitivities.iter().flatten().copied(), "the camera sensitivities")?;
    finite(illuminant.iter().copied(), "the illuminant")?;
    let response = [0, 1, 2].map(|c| sensitivities.iter().zip(illuminant).map(|(s, e)| s[c] * e).sum::<f64>());
    if !response.iter().all(|v| v.is_finite() && *v > 0.0) {
        return Err(invalid!(
            "the camera's response to the illuminant must be positive in every channel, got {response:?}"
        ));
    }
    let w = response.map(|v| 1.0 / v);
    let least = w[0].min(w[1]).min(w[2]);
    Ok(w.map(|v| v / least))
}

/// The illuminant scaled so that the channel with the highest peak sensitivity sums to 1 under it.
pub fn normalise_illuminant(illuminant: &[f64], sensitivities: &[[f64; 3]]) -> Result<Vec<f64>> {
    same_grid(sensitivities.len(), illuminant.len(), "sensitivities", "illuminant")?;
    finite(sensitivities.iter().flatten().copied(), "the camera sensitivities")?;
    finite(illuminant.iter().copied(), "the illuminant")?;
    let peak = |c: usize| sensitivities.iter().map(|s| s[c]).fold(f64::NEG_INFINITY, f64::max);
    // numpy's argmax: the first channel of the highest peak.
    let channel = (0..3).fold(0, |best, c| if peak(c) > peak(best) { c } else { best });
    let sum: f64 = illuminant.iter().zip(sensitivities).map(|(e, s)| e * s[channel]).sum();
    if !(sum.is_finite() && sum != 0.0) {
        return Err(invalid!("the illuminant gives no response in the camera's most sensitive channel (Σ = {sum})"));
    }
    Ok(illuminant.iter().map(|e| e / sum).collect())
}

/// White-balanced camera RGB of each training reflectance (`training`: one row of the grid's
/// length per patch) under the illuminant, and the multipliers used.
pub fn training_rgb(
    training: &[f64],
    sensitivities: &[[f64; 3]],
    illuminant: &[f64],
) -> Result<(Vec<[f64; 3]>, [f64; 3])> {
    let n = sensitivities.len();
    rows_of(training.len(), n)?;
    let w = white_balance_multipliers(sensitivities, illuminant)?;
    let rgb = training
        .chunks_exact(n)
        .map(|r| [0, 1, 2].map(|c| w[c] * (0..n).map(|i| illuminant[i] * r[i] * sensitivities[i][c]).sum::<f64>()))
        .collect();
    Ok((rgb, w))
}

/// XYZ (the perfect reflector's Y = 1) of each training reflectance under the illuminant through
/// `cmfs`, adapted from the illuminant's white to `target_white` by `cat` (None: not adapted).
pub fn training_xyz(
    training: &[f64],
    cmfs: &[[f64; 3]],
    illuminant: &[f64],
    cat: Option<Cat>,
    target_white: [f64; 3],
) -> Result<Vec<[f64; 3]>> {
    let n = cmfs.len();
    same_grid(n, illuminant.len(), "colour-matching functions", "illuminant")?;
    rows_of(training.len(), n)?;
    let white = [0, 1, 2].map(|c| (0..n).map(|i| cmfs[i][c] * illuminant[i]).sum::<f64>());
    if !(white[1].is_finite() && white[1] > 0.0) {
        return Err(invalid!("the illuminant has no luminance on the grid (Σ S·ȳ = {})", white[1]));
    }
    let k = 1.0 / white[1];
    let adapt = match cat {
        Some(cat) => matrix_chromatic_adaptation(white.map(|v| v * k), target_white, cat, (1.0, 1.0))?,
        None => Mat3::IDENTITY,
    };
    Ok(training
        .chunks_exact(n)
        .map(|r| adapt.mul_vec([0, 1, 2].map(|c| k * (0..n).map(|i| illuminant[i] * r[i] * cmfs[i][c]).sum::<f64>())))
        .collect())
}

/// The matrix whose last column makes each row sum to the white's entry (rows of `m` beyond
/// their last column kept): `m[r][2] = rgb_w[r] − m[r][0] − m[r][1]`.
pub fn whitepoint_preserving(m: [[f64; 3]; 3], rgb_w: [f64; 3]) -> Mat3 {
    Mat3(std::array::from_fn(|r| [m[r][0], m[r][1], rgb_w[r] - m[r][0] - m[r][1]]))
}

/// The rawtoaces v1 IDT matrix B `(3 × 3)`: white-balanced camera `rgb` → ACES2065-1, fitted to
/// the training `xyz` (adapted to the ACES white) by least squares on their CIELAB differences,
/// rows summing to 1; `rgb_to_xyz` and `white` are ACES2065-1's matrix and white (Y = 1).
/// Returns B and the root of the sum of squared ΔE*ab (colour-science's objective value).
pub fn rawtoaces_v1_matrix(
    rgb: &[[f64; 3]],
    xyz: &[[f64; 3]],
    rgb_to_xyz: Mat3,
    white: [f64; 3],
) -> Result<(Mat3, f64)> {
    // Three patches give nine residuals for the six free entries; fewer leave B undetermined.
    if rgb.len() != xyz.len() || rgb.len() < 3 {
        return Err(invalid!(
            "the camera RGB and XYZ must be the same patches, at least 3 (B has six free entries), got {} and {}",
            rgb.len(),
            xyz.len()
        ));
    }
    if !rgb.iter().chain(xyz).flatten().all(|v| v.is_finite()) {
        return Err(invalid!("the training colours are not all finite"));
    }
    let target: Vec<[f64; 3]> = xyz.iter().map(|x| xyz_to_lab(*x, white)).collect();
    let matrix =
        |x: &[f64; 6]| whitepoint_preserving([[x[0], x[1], 0.0], [x[2], x[3], 0.0], [x[4], x[5], 0.0]], [1.0; 3]);
    let residuals = |x: &[f64; 6], out: &mut Vec<f64>| {
        out.clear();
        let m = rgb_to_xyz * matrix(x);
        for (c, t) in rgb.iter().zip(&target) {
            let lab = xyz_to_lab(m.mul_vec(*c), white);
            out.extend([lab[0] - t[0], lab[1] - t[1], lab[2] - t[2]]);
        }
    };
    let sum_sq = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
    let mut x = [1.0, 0.0, 0.0, 1.0, 0.0, 0.0];
    let (mut r, mut trial_r, mut plus) = (Vec::new(), Vec::new(), Vec::new());
    residuals(&x, &mut r);
    let mut cost = sum_sq(&r);
    let mut mu = 1e-3;
    let mut jac = vec![[0.0; 6]; r.len()];
    for _ in 0..200 {
        // Central differences: the residuals are smooth (CIELAB's cube root away from zero).
        for k in 0..6 {
            let h = 1e-7 * x[k].abs().max(1.0);
            let (mut xp, mut xm) = (x, x);
            xp[k] += h;
            xm[k] -= h;
            residuals(&xp, &mut plus);
            residuals(&xm, &mut trial_r);
            for (row, (p, m)) in jac.iter_mut().zip(plus.iter().zip(&trial_r)) {
                row[k] = (p - m) / (2.0 * h);
            }
        }
        let mut jtj = vec![0.0; 36];
        let mut g = vec![0.0; 6];
        for (row, ri) in jac.iter().zip(&r) {
            for a in 0..6 {
                g[a] += row[a] * ri;
                for b in 0..6 {
                    jtj[a * 6 + b] += row[a] * row[b];
                }
            }
        }
        let mut stepped = false;
        for _ in 0..12 {
            let mut a = jtj.clone();
            for k in 0..6 {
                a[k * 6 + k] += mu * jtj[k * 6 + k].max(1e-12);
            }
            let Some(d) = crate::linalg::solve(a, g.clone(), 6) else {
                mu *= 10.0;
                continue;
            };
            let trial: [f64; 6] = std::array::from_fn(|k| x[k] - d[k]);
            residuals(&trial, &mut trial_r);
            let trial_cost = sum_sq(&trial_r);
            if trial_cost.is_finite() && trial_cost <= cost {
                let small = d.iter().zip(&x).all(|(dk, xk)| dk.abs() <= 1e-12 * xk.abs().max(1.0));
                x = trial;
                std::mem::swap(&mut r, &mut trial_r);
                cost = trial_cost;
                mu = (mu * 0.3).max(1e-12);
                stepped = true;
                if small {
                    return Ok((matrix(&x), cost.sqrt()));
                }
                break;
            }
            mu *= 10.0;
        }
        if !stepped {
            break;
        }
    }
    Ok((matrix(&x), cost.sqrt()))
}

/// Camera RGB → ACES2065-1 relative exposure values by P-2013-001: k·B·(b ⊙ RGB / min b), the
/// white-balanced camera RGB first clipped to at most 1 with `clip` (so that saturated sensor
/// values stay neutral).
#[inline]
pub fn camera_rgb_to_aces(rgb: [f64; 3], b_matrix: &Mat3, multipliers: [f64; 3], k: f64, clip: bool) -> [f64; 3] {
    let least = multipliers[0].min(multipliers[1]).min(multipliers[2]);
    let balanced = std::array::from_fn(|c| {
        let v = multipliers[c] * rgb[c] / least;
        if clip {
            v.min(1.0)
        } else {
            v
        }
    });
    b_matrix.mul_vec(balanced).map(|v| v * k)
}

/// The ACES system's flare: 0.5 % of the 18 % grey added, then scaled so that the grey stays
/// 0.18 (SMPTE ST 2065-1 / Academy TB-2014-004).
pub const FLARE_PERCENTAGE: f64 = 0.005;
/// The flare modulation factor 0.18 / (0.18 + `FLARE_PERCENTAGE`).
pub const S_FLARE_FACTOR: f64 = 0.18 / (0.18 + FLARE_PERCENTAGE);

/// ACES2065-1 relative exposure values of reflectances (`reflectances`: rows of the grid's
/// length) lit by `illuminant`, as the ACES Reference Input Capture Device (`ricd`, r̄ ḡ b̄ per
/// wavelength) records them (Academy TB-2014-004): each channel normalised by the
/// illuminant's own exposure, the ACES flare added, then, with `cat`, the RICD's RGB — white
/// the illuminant's `illuminant_white` (XYZ, Y = 1) — adapted to the ACES white.
pub fn aces_relative_exposure_values(
    reflectances: &[f64],
    illuminant: &[f64],
    ricd: &[[f64; 3]],
    illuminant_white: [f64; 3],
    cat: Option<Cat>,
) -> Result<Vec<[f64; 3]>> {
    let n = ricd.len();
    same_grid(n, illuminant.len(), "RICD", "illuminant")?;
    rows_of(reflectances.len(), n)?;
    finite(illuminant.iter().copied(), "the illuminant")?;
    let k = [0, 1, 2].map(|c| 1.0 / (0..n).map(|i| illuminant[i] * ricd[i][c]).sum::<f64>());
    if !k.iter().all(|v| v.is_finite()) {
        return Err(invalid!("the illuminant gives the RICD no exposure in some channel"));
    }
    let to_aces = match cat {
        Some(cat) => {
            let aces = crate::rgb::color_space("ACES2065-1")?;
            let rgb_to_xyz = crate::rgb::normalized_primary_matrix(aces.primaries, illuminant_white)?;
            let adapt = matrix_chromatic_adaptation(illuminant_white, aces.white_xyz(), cat, (1.0, 1.0))?;
            Some(aces.xyz_to_rgb * adapt * rgb_to_xyz)
        }
        None => None,
    };
    Ok(reflectances
        .chunks_exact(n)
        .map(|s| {
            let e = [0, 1, 2].map(|c| {
                let exposure = k[c] * (0..n).map(|i| illuminant[i] * s[i] * ricd[i][c]).sum::<f64>();
                (exposure + FLARE_PERCENTAGE) * S_FLARE_FACTOR
            });
            to_aces.map_or(e, |m| m.mul_vec(e))
        })
        .collect())
}

fn finite(mut values: impl Iterator<Item = f64>, what: &str) -> Result<()> {
    if values.all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(invalid!("{what}: not every value is finite"))
    }
}

fn same_grid(a: usize, b: usize, what_a: &str, what_b: &str) -> Result<()> {
    if a == b && a > 0 {
        Ok(())
    } else {
        Err(invalid!("the {what_a} and the {what_b} must be on one grid, got {a} and {b} wavelengths"))
    }
}

fn rows_of(len: usize, n: usize) -> Result<()> {
    if len > 0 && len.is_multiple_of(n) {
        Ok(())
    } else {
        Err(invalid!("the training reflectances must be whole rows of the grid's {n} wavelengths, got {len} values"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::adaptation::CAT02;

    /// An independent construction: a camera whose sensitivities are an exact linear mix of the
    /// CMFs (a Luther camera) has an exact IDT: the fit finds the matrix that maps its
    /// white-balanced RGB back to the adapted XYZ in ACES RGB, with ΔE ≈ 0. (The returned error
    /// is the root of the sum of squared ΔE*ab over the patches.)
    #[test]
    fn a_luther_camera_is_fitted_exactly() {
        let obs = crate::spectral::observer::Observer::Cie1931_2.cmfs();
        let w: Vec<f64> = (0..=80).map(|i| 380.0 + 5.0 * i as f64).collect();
        let c = obs.interpolate(&w, None, crate::spectral::interpolation::Extrapolation::Zero).unwrap();
        let cmfs: Vec<[f64; 3]> = (0..w.len()).map(|i| [c.row(0)[i], c.row(1)[i], c.row(2)[i]]).collect();
        // Blue has both the highest peak and the largest response to D65, so the white-balanced
        // white is (1, 1, 1) and the row-sum constraint holds for the exact matrix.
        let mix = Mat3([[0.9, 0.2, 0.0], [0.0, 1.0, 0.0], [0.0, 0.05, 1.0]]);
        let sens: Vec<[f64; 3]> = cmfs.iter().map(|x| mix.mul_vec(*x)).collect();
        let ill = crate::spectral::illuminant::illuminant_on("D65", &w).unwrap().values().to_vec();
        let ill = normalise_illuminant(&ill, &sens).unwrap();
        let training: Vec<f64> = (0..40)
            .flat_map(|p| w.iter().map(move |l| 0.5 + 0.45 * ((l / 40.0 + p as f64 * 0.7).sin())).collect::<Vec<_>>())
            .collect();
        let (rgb, _) = training_rgb(&training, &sens, &ill).unwrap();
        let aces = crate::rgb::color_space("ACES2065-1").unwrap();
        let white = aces.white_xyz();
        let xyz = training_xyz(&training, &cmfs, &ill, Some(Cat::Matrix(CAT02)), white).unwrap();
        let (b, error) = rawtoaces_v1_matrix(&rgb, &xyz, aces.rgb_to_xyz, white).unwrap();
        assert!(error < 1e-6, "ΔE {error} {b:?}");
        for row in b.0 {
            assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        assert!(rawtoaces_v1_matrix(&rgb[..3], &xyz, aces.rgb_to_xyz, white).is_err());
        assert_eq!(whitepoint_preserving([[0.5, 0.25, 9.0]; 3], [1.0; 3]).0[0], [0.5, 0.25, 0.25]);
        assert_eq!(camera_rgb_to_aces([0.5, 2.0, 0.1], &Mat3::IDENTITY, [2.0, 1.0, 1.0], 1.0, true), [1.0, 1.0, 0.1]);
    }
}
