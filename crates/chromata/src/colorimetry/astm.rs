//! ASTM E308-15 tristimulus integration for measured spectra at 1, 5, 10 or 20 nm, with the
//! tristimulus weighting factors of ASTM E2022-16 (computed from the 1 nm CIE observer and
//! illuminant by its third-order Lagrange interpolating coefficients, as the standard does to
//! build its tables) — how colour-measurement labs report.
//!
//! - 1 nm, and 5 nm with the "omission" method (E308 §7.2.2): summation of the 1 nm / 5 nm
//!   observer and illuminant over the practice range 360–780 nm.
//! - 10 nm and 20 nm (and 5 nm without omission): E2022's weighting factors for that interval,
//!   the weights beyond the measured range added into its end wavelengths (E308 §7.3.2); at
//!   20 nm with the "interpolation" method the data is first interpolated to 10 nm by E308's
//!   third-order Lagrange formulas (its end values extrapolated) and the 10 nm factors used.
//!
//! Everything is linear in the spectrum, so each case is one set of weights on the measured
//! wavelengths (`TristimulusWeights`), applied to every spectrum of a batch as three dots.

use super::{Scale, SpectralShape, TristimulusWeights};
use crate::error::Result;
use crate::invalid;
use crate::spectral::interpolation::{grid, Interpolation};
use crate::spectral::observer::Observer;
use crate::spectral::spectrum::Spectrum;

/// ASTM E308's practice range, nm.
pub const PRACTICE_RANGE: (f64, f64) = (360.0, 780.0);

/// The choices E308 leaves to the user (colour-science's names and defaults).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct E308Options {
    /// Sum over 360–780 nm (true) or the observer's whole table.
    pub use_practice_range: bool,
    /// 5 nm data by the omission method (true) or with 5 nm weighting factors.
    pub mi_5nm_omission_method: bool,
    /// 20 nm data interpolated to 10 nm first (true) or with 20 nm weighting factors.
    pub mi_20nm_interpolation_method: bool,
}

impl Default for E308Options {
    fn default() -> Self {
        E308Options { use_practice_range: true, mi_5nm_omission_method: true, mi_20nm_interpolation_method: true }
    }
}

/// The Lagrange interpolating coefficients L_j(r) on the nodes 0, 1, …, n − 1.
pub fn lagrange_coefficients(r: f64, n: usize) -> Vec<f64> {
    (0..n).map(|j| (0..n).filter(|&i| i != j).map(|i| (r - i as f64) / (j as f64 - i as f64)).product()).collect()
}

/// ASTM E2022-16's third-order Lagrange interpolating coefficients (its Table 5 at 10 nm) for
/// the `interval − 1` wavelengths inside an interval: "boundary" (3 nodes, the first and last
/// intervals: r = 1/i … 1 − 1/i) or "inner" (4 nodes, at r + 1), one row per wavelength.
pub fn lagrange_table(interval: usize, inner: bool) -> Vec<Vec<f64>> {
    (1..interval)
        .map(|k| {
            let r = k as f64 / interval as f64;
            if inner {
                lagrange_coefficients(r + 1.0, 4)
            } else {
                lagrange_coefficients(r, 3)
            }
        })
        .collect()
}

/// ASTM E2022 tristimulus weighting factors `(rows, 3)` for `interval` (nm, ≥ 2) from the 1 nm
/// observer `cmf` (rows x̄ȳz̄ per wavelength) and illuminant `s` on the same 1 nm grid, scaled by
/// `k` (default: Σ W_y = 100). Row r is the wavelength start + r·interval.
pub fn weighting_factors_e2022(cmf: &[[f64; 3]], s: &[f64], interval: usize, k: Option<f64>) -> Result<Vec<[f64; 3]>> {
    let w_c = cmf.len();
    if interval < 2 || w_c < 3 * interval + 1 || s.len() != w_c {
        return Err(invalid!(
            "ASTM E2022 weighting factors need an interval ≥ 2 nm and at least 3 intervals of 1 nm data"
        ));
    }
    let c_c = lagrange_table(interval, false);
    let c_b = lagrange_table(interval, true);
    let r_c = c_b.len();
    let mut w: Vec<[f64; 3]> = (0..w_c).step_by(interval).map(|j| cmf[j].map(|v| v * s[j])).collect();
    let i_c = w.len();
    let i_cm = i_c - 1;
    let w_lif = w_c - (w_c - 1) % interval - 1 - r_c;
    let sy = |h: usize, ch: usize| s[h] * cmf[h][ch];
    for ch in 0..3 {
        for h in 0..r_c {
            for g in 0..3 {
                w[g][ch] += c_c[h][g] * sy(h + 1, ch);
            }
        }
        for h in 0..r_c {
            for g in (i_cm - 2..=i_cm).rev() {
                w[g][ch] += c_c[r_c - h - 1][i_cm - g] * sy(h + w_lif, ch);
            }
        }
        for h in 0..i_c.saturating_sub(3) {
            for g in 0..r_c {
                let w_i = (r_c + 1) * (h + 1) + 1 + g;
                for t in 0..4 {
                    w[h + t][ch] += c_b[g][t] * sy(w_i, ch);
                }
            }
        }
        for h in (w_c - (w_c - 1) % interval)..w_c {
            w[i_cm][ch] += sy(h, ch);
        }
    }
    let total_y: f64 = w.iter().map(|r| r[1]).sum();
    let k = k.unwrap_or(if total_y == 0.0 { 0.0 } else { 100.0 / total_y });
    Ok(w.into_iter().map(|r| r.map(|v| v * k)).collect())
}

/// The observer's 1 nm table on [start, end] and the illuminant (None: equal energy) on it.
pub fn one_nm_tables(
    observer: Observer,
    illuminant: Option<&Spectrum>,
    range: (f64, f64),
) -> Result<(Vec<[f64; 3]>, Vec<f64>)> {
    let t = observer.table();
    let n = t.wavelengths.len();
    let w = grid(range.0, range.1, 1.0)?;
    let cmf: Vec<[f64; 3]> = w
        .iter()
        .map(|&l| {
            let i = (l - t.wavelengths[0]).round() as usize;
            [t.values[i], t.values[n + i], t.values[2 * n + i]]
        })
        .collect();
    Ok((cmf, super::illuminant_on(illuminant, &w)?))
}

/// The uniform interval of `w` in whole nm, if it is one.
fn uniform_interval(w: &[f64]) -> Option<usize> {
    if w.len() < 2 {
        return None;
    }
    let d = w[1] - w[0];
    let i = d.round();
    let ok = i >= 1.0 && (d - i).abs() < 1e-9 && w.windows(2).all(|p| ((p[1] - p[0]) - d).abs() < 1e-9);
    ok.then_some(i as usize)
}

impl TristimulusWeights {
    /// ASTM E308 weights for spectra on `source` (1, 5, 10 or 20 nm), as reflectances under
    /// `illuminant` (None: equal energy): the perfect reflector at Y = 1, or with `k` E308's
    /// X = k·Σ S·x̄·R·Δλ as the standard writes it (k = 683 lm/W for absolute values), the same
    /// sum at every interval (the weighting factors' 1 nm sums).
    pub fn astm_e308(
        source: &[f64],
        method: Interpolation,
        observer: Observer,
        illuminant: Option<&Spectrum>,
        options: E308Options,
        k: Option<f64>,
    ) -> Result<Self> {
        if let Some(k) = k.filter(|k| !k.is_finite()) {
            return Err(invalid!("the normalisation constant k must be finite, got {k}"));
        }
        let interval = uniform_interval(source).filter(|i| [1, 5, 10, 20].contains(i)).ok_or_else(|| {
            invalid!(
                "ASTM E308 takes spectra measured every 1, 5, 10 or 20 nm; resample the data onto one of those grids"
            )
        })?;
        let t = observer.table();
        let table = (t.wavelengths[0], *t.wavelengths.last().expect("observer table is not empty"));
        let range = if options.use_practice_range {
            (PRACTICE_RANGE.0.max(table.0), PRACTICE_RANGE.1.min(table.1))
        } else {
            table
        };
        if interval == 1 || (interval == 5 && options.mi_5nm_omission_method) {
            let shape = SpectralShape { start: range.0, end: range.1, step: interval as f64 };
            return Self::new(source, method, observer, illuminant, shape, k.map_or(Scale::Relative, Scale::Constant));
        }
        // The measured wavelengths within the range (the data is trimmed to it, as E308).
        let first = source.iter().position(|&w| w >= range.0 - 1e-9);
        let last = source.iter().rposition(|&w| w <= range.1 + 1e-9);
        let (first, last) = match (first, last) {
            (Some(a), Some(b)) if b >= a + 2 => (a, b),
            _ => return Err(invalid!("the spectrum has fewer than 3 wavelengths within {}–{} nm", range.0, range.1)),
        };
        let (start, end) = (source[first], source[last]);
        if interval >= 10 && ((start % 10.0).abs() > 1e-9 || (end % 10.0).abs() > 1e-9) {
            return Err(invalid!(
                "ASTM E308 at {interval} nm needs data starting and ending on a multiple of 10 nm, got {start}–{end} nm"
            ));
        }
        let (cmf, s) = one_nm_tables(observer, illuminant, range)?;
        let factor_interval = if interval == 20 && options.mi_20nm_interpolation_method { 10 } else { interval };
        let w = weighting_factors_e2022(&cmf, &s, factor_interval, Some(1.0))?;
        // The factors as 1 nm sums; normalised so that the perfect reflector has Y = 1 unless k.
        let total_y: f64 = w.iter().map(|r| r[1]).sum();
        let scale = match k {
            Some(k) => k,
            None if total_y > 0.0 => 1.0 / total_y,
            None => {
                return Err(invalid!(
                    "the illuminant has no luminance in {}–{} nm (Σ S·ȳ = {total_y})",
                    range.0,
                    range.1
                ))
            }
        };
        let offset = (start - range.0) / factor_interval as f64;
        if (offset - offset.round()).abs() > 1e-9 {
            return Err(invalid!(
                "the spectrum's wavelengths ({start} nm, …) are not on the {factor_interval} nm grid from {} nm",
                range.0
            ));
        }
        // Fold the factors beyond the measured range into its ends (E308 §7.3.2).
        let i0 = offset.round() as usize;
        let n_f = ((end - start) / factor_interval as f64).round() as usize + 1;
        let mut folded = w[i0..i0 + n_f].to_vec();
        for r in &w[..i0] {
            for c in 0..3 {
                folded[0][c] += r[c];
            }
        }
        for r in &w[(i0 + n_f).min(w.len())..] {
            for c in 0..3 {
                folded[n_f - 1][c] += r[c];
            }
        }
        // Weights per measured wavelength (0 outside the range).
        let mut weights = vec![[0.0f64; 4]; source.len()];
        if factor_interval == interval {
            for (j, f) in folded.iter().enumerate() {
                weights[first + j] = [f[0] * scale, f[1] * scale, f[2] * scale, 0.0];
            }
        } else {
            // 20 nm → 10 nm by E308's Lagrange formulas: node values kept, the midpoints from the
            // four nearest nodes, the nodes beyond the ends extrapolated by cubics.
            let m = last - first + 1;
            let node = |k: isize| -> Vec<(usize, f64)> {
                if k < 0 {
                    vec![(0, 3.0), (1, -3.0), (2, 1.0)]
                } else if k as usize >= m {
                    vec![(m - 3, 1.0), (m - 2, -3.0), (m - 1, 3.0)]
                } else {
                    vec![(k as usize, 1.0)]
                }
            };
            let mut add = |j: usize, c: f64, f: &[f64; 3]| {
                for ch in 0..3 {
                    weights[first + j][ch] += c * f[ch] * scale;
                }
            };
            for (t, f) in folded.iter().enumerate() {
                if t % 2 == 0 {
                    add(t / 2, 1.0, f);
                } else {
                    let k = (t / 2) as isize;
                    for (dk, c) in [(-1isize, -0.0625), (0, 0.5625), (1, 0.5625), (2, -0.0625)] {
                        for (j, cj) in node(k + dk) {
                            add(j, c * cj, f);
                        }
                    }
                }
            }
        }
        Ok(TristimulusWeights { source: source.to_vec(), weights })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lagrange_coefficients_sum_to_one_and_reproduce_cubics() {
        for r in [0.1, 0.5, 1.3, 1.9] {
            let c = lagrange_coefficients(r, 4);
            assert!((c.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            // Exact for a cubic: Σ L_j(r) p(j) = p(r).
            let p = |x: f64| 2.0 - x + 0.5 * x * x - 0.25 * x * x * x;
            let v: f64 = c.iter().enumerate().map(|(j, cj)| cj * p(j as f64)).sum();
            assert!((v - p(r)).abs() < 1e-12);
        }
    }

    #[test]
    fn k_gives_the_standards_sum_at_every_interval() {
        // ASTM E308 §7.1: X = k·Σ S·x̄·R·Δλ. For a constant R the weighting factors' sum is the
        // 1 nm sum of ȳ over the practice range (E2022's Lagrange coefficients sum to one and
        // the factors beyond the data fold into its ends); the 5 nm omission method sums the
        // 5 nm table with Δλ = 5. Built here from the observer table directly.
        let t = Observer::Cie1931_2.table();
        let n = t.wavelengths.len();
        let y_at = |l: f64| t.values[n + (l - t.wavelengths[0]).round() as usize];
        let sum_1nm: f64 = (360..=780).map(|l| y_at(l as f64)).sum();
        let sum_5nm: f64 = (360..=780).step_by(5).map(|l| 5.0 * y_at(l as f64)).sum();
        let (k, r) = (683.0, 0.5);
        for (interval, opts, expected) in [
            (1usize, E308Options::default(), sum_1nm),
            (5, E308Options::default(), sum_5nm),
            (5, E308Options { mi_5nm_omission_method: false, ..Default::default() }, sum_1nm),
            (10, E308Options::default(), sum_1nm),
            (20, E308Options::default(), sum_1nm),
            (20, E308Options { mi_20nm_interpolation_method: false, ..Default::default() }, sum_1nm),
        ] {
            let w: Vec<f64> = (0..=(420 / interval)).map(|j| 360.0 + (j * interval) as f64).collect();
            let tw = TristimulusWeights::astm_e308(&w, Interpolation::Linear, Observer::Cie1931_2, None, opts, Some(k))
                .unwrap();
            let y = tw.apply_row(&vec![r; w.len()])[1];
            assert!((y / (k * r * expected) - 1.0).abs() < 1e-12, "{interval} nm {opts:?}: {y}");
        }
        let w: Vec<f64> = (36..=78).map(|j| 10.0 * j as f64).collect();
        let bad = TristimulusWeights::astm_e308(
            &w,
            Interpolation::Linear,
            Observer::Cie1931_2,
            None,
            E308Options::default(),
            Some(f64::NAN),
        );
        assert!(bad.is_err());
    }

    #[test]
    fn perfect_reflector_has_y_one_at_every_interval() {
        for interval in [1usize, 5, 10, 20] {
            let w: Vec<f64> = (0..=(420 / interval)).map(|k| 360.0 + (k * interval) as f64).collect();
            for opts in [
                E308Options::default(),
                E308Options {
                    mi_5nm_omission_method: false,
                    mi_20nm_interpolation_method: false,
                    ..Default::default()
                },
            ] {
                let tw =
                    TristimulusWeights::astm_e308(&w, Interpolation::Linear, Observer::Cie1931_2, None, opts, None)
                        .unwrap();
                let xyz = tw.apply_row(&vec![1.0; w.len()]);
                assert!((xyz[1] - 1.0).abs() < 1e-12, "{interval} nm {opts:?}: {xyz:?}");
            }
        }
    }
}
