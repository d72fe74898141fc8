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
//!    identity with a central-difference Jacobian, to a relative step of 1e-12. colour-science's
//!    two other objectives (`IdtObjective`): the sum of the Jzazbz distances (3×3), and the sum
//!    of the Oklab distances with B 3×6 on root-polynomial terms; both by damped Newton steps
//!    on the sum of norms (`linalg::minimise_by_differences`).
//!
//! Every spectrum is sampled on one wavelength grid; the sums are plain sums over it.

use crate::adaptation::{matrix_chromatic_adaptation, Cat};
use crate::error::Result;
use crate::invalid;
use crate::linalg::{minimise_by_differences, Loss};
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

/// The objective an IDT matrix is fitted to (colour-science's optimisation factories). Each
/// fits B from white-balanced camera RGB (or its expansion) to ACES2065-1, each row of B summing
/// to 1 so that the neutral stays neutral, starting from the identity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IdtObjective {
    /// RAW to ACES v1 (`optimisation_factory_rawtoaces_v1`): least squares on the CIELAB
    /// differences, the ACES white as CIELAB's; B is 3×3. Its value: √(Σ ΔE*ab²).
    RawtoacesV1,
    /// `optimisation_factory_Jzazbz`: the sum of the patches' Jzazbz distances (Safdar et al.
    /// 2017, the XYZ taken as absolute); B is 3×3.
    Jzazbz,
    /// `optimisation_factory_Oklab_15`: the sum of the patches' Oklab distances (Ottosson
    /// 2020), B 3×6 on Finlayson et al. 2015's root-polynomial terms of degree 2 (R, G, B,
    /// √RG, √GB, √RB), fifteen free entries.
    Oklab15,
}

impl IdtObjective {
    /// By name: "rawtoaces v1", "Jzazbz", "Oklab 15" (colour's factory names also:
    /// "optimisation_factory_Jzazbz", …).
    pub fn from_name(name: &str) -> Result<Self> {
        use IdtObjective::*;
        let entries = [
            ("rawtoaces v1", RawtoacesV1),
            ("optimisation_factory_rawtoaces_v1", RawtoacesV1),
            ("Jzazbz", Jzazbz),
            ("optimisation_factory_Jzazbz", Jzazbz),
            ("Oklab 15", Oklab15),
            ("optimisation_factory_Oklab_15", Oklab15),
        ];
        crate::names::lookup("IDT objective", name, &entries, &["rawtoaces v1", "Jzazbz", "Oklab 15"])
    }

    /// The camera-side terms B applies to: 3, or 6 for `Oklab15`.
    pub fn terms(self) -> usize {
        if self == IdtObjective::Oklab15 {
            6
        } else {
            3
        }
    }
}

/// The IDT matrix B `(3 × terms)`, row-major, fitted by `objective`: white-balanced camera
/// `rgb` → ACES2065-1, fitted to the training `xyz` (adapted to the ACES white); `rgb_to_xyz`
/// and `white` are ACES2065-1's matrix and white (Y = 1). Returns B and the objective's value
/// there (colour-science's objective function's value).
pub fn idt_matrix(
    rgb: &[[f64; 3]],
    xyz: &[[f64; 3]],
    rgb_to_xyz: Mat3,
    white: [f64; 3],
    objective: IdtObjective,
) -> Result<(Vec<f64>, f64)> {
    let terms = objective.terms();
    let free = 3 * (terms - 1);
    // Three patches give nine residuals for the six free entries of a 3×3 B (two would fit any
    // B exactly); a 3×6 B needs six for its fifteen.
    let needed = free / 3 + 1;
    if rgb.len() != xyz.len() || rgb.len() < needed {
        return Err(invalid!(
            "the camera RGB and XYZ must be the same patches, at least {needed} (B has {free} free entries), got {} and {}",
            rgb.len(),
            xyz.len()
        ));
    }
    if !rgb.iter().chain(xyz).flatten().all(|v| v.is_finite()) {
        return Err(invalid!("the training colours are not all finite"));
    }
    let to_model_rows = |xyz: &[f64], out: &mut [f64]| match objective {
        IdtObjective::RawtoacesV1 => crate::colorimetry::lab::xyz_to_lab_rows(xyz, white, out),
        IdtObjective::Jzazbz => crate::colorimetry::uniform::xyz_to_jzazbz_rows(xyz, out),
        IdtObjective::Oklab15 => crate::colorimetry::uniform::xyz_to_oklab_rows(xyz, out),
    };
    let mut target = vec![0.0; 3 * xyz.len()];
    to_model_rows(xyz.as_flattened(), &mut target);
    let expansion = super::correction::Expansion::Finlayson2015 { degree: 2, root: true };
    // Each patch's terms, padded with zeros to six (fixed-length products in the loop below).
    let camera: Vec<[f64; 6]> = rgb
        .iter()
        .map(|c| {
            let mut t = [0.0; 6];
            if terms == 3 {
                t[..3].copy_from_slice(c);
            } else {
                expansion.expand(*c, &mut t);
            }
            t
        })
        .collect();
    // B from the free entries: each row's last entry makes the row sum to 1.
    let matrix = |x: &[f64]| -> Vec<f64> {
        let mut m = Vec::with_capacity(3 * terms);
        for row in x.chunks_exact(terms - 1) {
            m.extend_from_slice(row);
            m.push(1.0 - row.iter().sum::<f64>());
        }
        m
    };
    let residuals = |x: &[f64], out: &mut Vec<f64>| {
        // ACES2065-1 → XYZ folded into B once: XYZ = (A·B)·terms.
        let b = matrix(x);
        let mut m = [[0.0; 6]; 3];
        for (r, row) in m.iter_mut().enumerate() {
            for (c, v) in row[..terms].iter_mut().enumerate() {
                *v = (0..3).map(|k| rgb_to_xyz.0[r][k] * b[k * terms + c]).sum();
            }
        }
        let xyz: Vec<f64> =
            camera.iter().flat_map(|c| (0..3).map(move |r| (0..6).map(|k| m[r][k] * c[k]).sum::<f64>())).collect();
        out.clear();
        out.resize(xyz.len(), 0.0);
        to_model_rows(&xyz, out);
        for (v, t) in out.iter_mut().zip(&target) {
            *v -= t;
        }
    };
    let start: Vec<f64> = (0..3).flat_map(|r| (0..terms - 1).map(move |c| if r == c { 1.0 } else { 0.0 })).collect();
    let loss = if objective == IdtObjective::RawtoacesV1 { Loss::SumOfSquares } else { Loss::SumOfNorms(3) };
    let (x, cost) = minimise_by_differences(&start, residuals, loss, 500);
    let value = if loss == Loss::SumOfSquares { cost.sqrt() } else { cost };
    Ok((matrix(&x), value))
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
    /// CMFs (a Luther camera) has an exact IDT: each objective's fit finds the matrix that maps
    /// its white-balanced RGB back to the adapted XYZ in ACES RGB, with a difference ≈ 0 (the
    /// RAW to ACES value is the root of the summed squared ΔE*ab, the others sums of distances;
    /// Oklab's 3×6 B has the 3×3 one in its first columns and zeros on the root terms).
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
        let (exact, error) = idt_matrix(&rgb, &xyz, aces.rgb_to_xyz, white, IdtObjective::RawtoacesV1).unwrap();
        assert!(error < 1e-6, "ΔE {error} {exact:?}");
        for objective in [IdtObjective::Jzazbz, IdtObjective::Oklab15] {
            let (b, value) = idt_matrix(&rgb, &xyz, aces.rgb_to_xyz, white, objective).unwrap();
            let k = objective.terms();
            assert!(value < 1e-7, "{objective:?} {value} {b:?}");
            for r in 0..3 {
                assert!((b[r * k..(r + 1) * k].iter().sum::<f64>() - 1.0).abs() < 1e-12);
                for c in 0..k {
                    let expected = if c < 3 { exact[r * 3 + c] } else { 0.0 };
                    assert!((b[r * k + c] - expected).abs() < 1e-5, "{objective:?} {b:?} {exact:?}");
                }
            }
        }
        for row in exact.chunks(3) {
            assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        assert!(idt_matrix(&rgb[..2], &xyz[..2], aces.rgb_to_xyz, white, IdtObjective::RawtoacesV1).is_err());
        assert!(idt_matrix(&rgb[..5], &xyz[..5], aces.rgb_to_xyz, white, IdtObjective::Oklab15).is_err());
        assert!(IdtObjective::from_name("optimisation_factory_Oklab_15").unwrap() == IdtObjective::Oklab15);
        assert_eq!(whitepoint_preserving([[0.5, 0.25, 9.0]; 3], [1.0; 3]).0[0], [0.5, 0.25, 0.25]);
        assert_eq!(camera_rgb_to_aces([0.5, 2.0, 0.1], &Mat3::IDENTITY, [2.0, 1.0, 1.0], 1.0, true), [1.0, 1.0, 0.1]);
    }
}
