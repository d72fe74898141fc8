//! # Colorimetry
//!
//! From spectra to numbers: tristimulus integration (here), chromaticity coordinates
//! (`chromaticity`: xy, xyY, CIE 1960 uv, CIE 1976 u′v′), CIELAB and its LCh form with colour
//! differences (`lab`: ΔE*ab 1976, CIE 1994, CIEDE2000 per CIE 142-2001), lightness from
//! luminance and back by CIE 1976 and five other models (`lightness`), CIELUV (`luv`), CIE 1964
//! U*V*W* (`uvw`), dominant wavelength and purity (`dominant`), and the photometry of lights
//! (`photometry`: flux, efficiency, efficacy, mesopic functions of CIE 191:2010), and the CIE
//! observers from the experiments' RGB functions and the cone fundamentals
//! (`cmf_transformations`), whiteness and yellowness indices (`whiteness`), and the uniform
//! colour spaces Jzazbz (Safdar et al. 2017) and Oklab (Ottosson 2020) (`uniform`); the convex
//! hull of a point set, for membership in a mesh's volume (`hull`).
//! Standards: CIE 015:2018.
//!
//! Tristimulus values from spectra by summation (CIE 015:2018 §7): X = k Σ φ(λ) x̄(λ) Δλ.
//!
//! The default summation grid is CIE 015:2018's recommendation, 1 nm over 360–830 nm. Data on
//! another grid is resampled onto it (each spectrum by its own method, the observer by Sprague,
//! with constant extension at the ends). Resampling is linear in the data, so the whole
//! integration is three fixed weight vectors on the *input* grid: they are built once per call
//! and every spectrum of a batch then costs three dot products.
//!
//! ```
//! use chromata::colorimetry::{chromaticity::xyz_to_xy, sd_to_xyz, Scale, SpectralShape};
//! use chromata::spectral::illuminant::illuminant;
//! use chromata::Observer;
//! // The white point of D65 from its spectrum (CIE 015:2018 Table T.3: 0.31272, 0.32903).
//! let d65 = illuminant("D65").unwrap();
//! let xyz = sd_to_xyz(&d65, Observer::Cie1931_2, None, SpectralShape::default(), Scale::Relative).unwrap();
//! let [x, y] = xyz_to_xy([xyz[0], xyz[1], xyz[2]]);
//! assert!((x - 0.31272).abs() < 1e-5 && (y - 0.32903).abs() < 1e-5);
//! ```

pub mod astm;
pub mod chromaticity;
pub mod cmf_transformations;
pub mod dominant;
pub mod hull;
pub mod lab;
pub mod lightness;
pub mod luv;
pub mod photometry;
pub mod solid;
pub mod uniform;
pub mod uvw;
pub mod whiteness;

use crate::error::Result;
use crate::invalid;
use crate::parallel::for_each_row;
use crate::spectral::interpolation::{grid, Extrapolation, Interpolation, Resampler};
use crate::spectral::observer::Observer;
use crate::spectral::spectrum::Spectrum;

/// Maximum luminous efficacy for photopic vision, lm/W (CIE 015:2018 §7.1, rounded as there).
pub const K_M: f64 = 683.0;

/// The constant k of X = k·Σ S(λ)·x̄(λ)·R(λ)·Δλ (CIE 015:2018 §7.1, ASTM E308-15 §7.1).
/// `Relative` and `Absolute` apply to a light (no illuminant; S = 1): with an illuminant the
/// perfect reflecting diffuser has Y = 1. `Constant` is the caller's k in every case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    /// k = 1 / Σ ȳ Δλ: an equal-energy light of spectral value 1 has Y = 1.
    Relative,
    /// k = K_m = 683 lm/W: radiance in W·sr⁻¹·m⁻²·nm⁻¹ gives luminance in cd/m².
    Absolute,
    /// k as given, with or without an illuminant (E308's k = 683 lm/W for absolute lights, or
    /// any other normalisation).
    Constant(f64),
}

impl Scale {
    /// The scale of a name: "relative" or "absolute".
    pub fn from_name(name: &str) -> Result<Self> {
        crate::names::lookup(
            "scale",
            name,
            &[("relative", Scale::Relative), ("absolute", Scale::Absolute)],
            &["relative", "absolute"],
        )
    }
}

/// An illuminant's values on `grid` (None: equal energy, all ones), resampled by its own
/// interpolation and held at its end values beyond its table; an error for a batch.
pub fn illuminant_on(illuminant: Option<&Spectrum>, grid: &[f64]) -> Result<Vec<f64>> {
    match illuminant {
        None => Ok(vec![1.0; grid.len()]),
        Some(ill) => {
            if ill.rows() != 1 {
                return Err(invalid!("the illuminant must be a single spectrum, got shape {:?}", ill.shape()));
            }
            Ok(Resampler::new(ill.wavelengths(), grid, ill.interpolation(), Extrapolation::Constant)?
                .apply(ill.values()))
        }
    }
}

/// A summation grid (start, end, step) in nm, end inclusive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralShape {
    /// First wavelength, nm.
    pub start: f64,
    /// Last wavelength, nm (included).
    pub end: f64,
    /// Interval, nm.
    pub step: f64,
}

impl SpectralShape {
    /// CIE 015:2018 §7.1: 1 nm from 360 to 830 nm.
    pub const CIE_2018: SpectralShape = SpectralShape { start: 360.0, end: 830.0, step: 1.0 };

    /// The grid's wavelengths; an error for a non-positive step or a reversed range.
    pub fn wavelengths(&self) -> Result<Vec<f64>> {
        grid(self.start, self.end, self.step)
    }
}

impl Default for SpectralShape {
    fn default() -> Self {
        Self::CIE_2018
    }
}

/// Everything `TristimulusWeights::new` depends on, floats by their bits.
#[derive(PartialEq)]
struct WeightsKey {
    source: Vec<u64>,
    method: Interpolation,
    observer: Observer,
    illuminant: Option<(Vec<u64>, Vec<u64>, Interpolation)>,
    shape: [u64; 3],
    scale: (u8, u64),
}

/// A scale by its bits, for the weights cache's key.
fn scale_bits(scale: Scale) -> (u8, u64) {
    match scale {
        Scale::Relative => (0, 0),
        Scale::Absolute => (1, 0),
        Scale::Constant(k) => (2, k.to_bits()),
    }
}

/// The three weight vectors that turn a spectrum on `source` wavelengths into X, Y, Z.
#[derive(Clone, Debug)]
pub struct TristimulusWeights {
    /// The wavelengths the weights apply to.
    pub source: Vec<f64>,
    /// Interleaved per wavelength: [wx, wy, wz, 0].
    weights: Vec<[f64; 4]>,
}

impl TristimulusWeights {
    /// Weights for spectra on `source` (resampled by `method`) under `illuminant` (then the
    /// spectra are reflectances and the perfect diffuser has Y = 1), or as lights scaled by
    /// `scale`, summed on `shape` for `observer`.
    pub fn new(
        source: &[f64],
        method: Interpolation,
        observer: Observer,
        illuminant: Option<&Spectrum>,
        shape: SpectralShape,
        scale: Scale,
    ) -> Result<Self> {
        let grid = shape.wavelengths()?;
        let dl = shape.step;
        let cmfs = observer.cmfs().interpolate(&grid, Some(Interpolation::Sprague), Extrapolation::Zero)?;
        let (xb, yb, zb) = (cmfs.row(0), cmfs.row(1), cmfs.row(2));
        let m = grid.len();
        if let Scale::Constant(k) = scale {
            if !k.is_finite() {
                return Err(invalid!("the normalisation constant k must be finite, got {k}"));
            }
        }
        let (s, k): (Vec<f64>, f64) = match illuminant {
            Some(ill) => {
                if ill.rows() != 1 {
                    return Err(invalid!("the illuminant must be a single spectrum, got shape {:?}", ill.shape()));
                }
                let s = ill.interpolate(&grid, None, Extrapolation::Constant)?.values().to_vec();
                let norm: f64 = s.iter().zip(yb).map(|(a, b)| a * b * dl).sum();
                if !(norm.is_finite() && norm > 0.0) {
                    return Err(invalid!("the illuminant has no luminance on the summation grid (Σ S·ȳ·Δλ = {norm})"));
                }
                let k = if let Scale::Constant(k) = scale { k } else { 1.0 / norm };
                (s, k)
            }
            None => {
                let k = match scale {
                    Scale::Relative => 1.0 / yb.iter().map(|v| v * dl).sum::<f64>(),
                    Scale::Absolute => K_M,
                    Scale::Constant(k) => k,
                };
                (vec![1.0; m], k)
            }
        };
        let on_grid = |c: &[f64]| -> Vec<f64> { (0..m).map(|i| k * s[i] * c[i] * dl).collect() };
        let resampler = Resampler::new(source, &grid, method, Extrapolation::Constant)?;
        let wx = resampler.transpose_apply(&on_grid(xb));
        let wy = resampler.transpose_apply(&on_grid(yb));
        let wz = resampler.transpose_apply(&on_grid(zb));
        let weights = (0..source.len()).map(|j| [wx[j], wy[j], wz[j], 0.0]).collect();
        Ok(TristimulusWeights { source: source.to_vec(), weights })
    }

    /// `new`, remembered: the last few weight sets built (keyed by every input, bit for bit)
    /// are kept, so that summing one spectrum at a time does not rebuild the resampling
    /// operator and the interpolated observer each call. The lock is held only to look up or
    /// insert, never while building.
    pub fn cached(
        source: &[f64],
        method: Interpolation,
        observer: Observer,
        illuminant: Option<&Spectrum>,
        shape: SpectralShape,
        scale: Scale,
    ) -> Result<std::sync::Arc<Self>> {
        use std::sync::{Arc, Mutex};
        const KEEP: usize = 16;
        type Entry = (WeightsKey, Arc<TristimulusWeights>);
        static CACHE: Mutex<Vec<Entry>> = Mutex::new(Vec::new());
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
        let key = WeightsKey {
            source: bits(source),
            method,
            observer,
            illuminant: illuminant.map(|s| (bits(s.wavelengths()), bits(s.values()), s.interpolation())),
            shape: [shape.start.to_bits(), shape.end.to_bits(), shape.step.to_bits()],
            scale: scale_bits(scale),
        };
        {
            let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(k) = cache.iter().position(|(e, _)| *e == key) {
                let entry = cache.remove(k);
                let weights = entry.1.clone();
                cache.push(entry); // most recently used last
                return Ok(weights);
            }
        }
        let weights = Arc::new(Self::new(source, method, observer, illuminant, shape, scale)?);
        let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
        if cache.len() >= KEEP {
            cache.remove(0);
        }
        cache.push((key, weights.clone()));
        Ok(weights)
    }

    /// The weights per source wavelength: [wx, wy, wz, 0].
    pub fn weights(&self) -> &[[f64; 4]] {
        &self.weights
    }

    /// XYZ of one spectrum on the source grid.
    #[inline]
    pub fn apply_row(&self, row: &[f64]) -> [f64; 3] {
        let mut acc = [0.0f64; 4];
        for (v, w) in row.iter().zip(&self.weights) {
            for c in 0..4 {
                acc[c] += v * w[c];
            }
        }
        [acc[0], acc[1], acc[2]]
    }

    /// XYZ of every row of `values` (rows of `source.len()`), `(rows, 3)` row-major.
    pub fn apply(&self, values: &[f64]) -> Vec<f64> {
        let n = self.source.len();
        let mut out = vec![0.0; values.len() / n * 3];
        for_each_row(values, n, &mut out, 3, |src, dst| dst.copy_from_slice(&self.apply_row(src)));
        out
    }
}

/// XYZ of each spectrum of `sd`, shape `(rows, 3)`; see `TristimulusWeights::new`.
pub fn sd_to_xyz(
    sd: &Spectrum,
    observer: Observer,
    illuminant: Option<&Spectrum>,
    shape: SpectralShape,
    scale: Scale,
) -> Result<Vec<f64>> {
    let w = TristimulusWeights::cached(sd.wavelengths(), sd.interpolation(), observer, illuminant, shape, scale)?;
    Ok(w.apply(sd.values()))
}

/// The chromaticity (x, y) of a light.
pub fn sd_white_point(sd: &Spectrum, observer: Observer, shape: SpectralShape) -> Result<Vec<[f64; 2]>> {
    let xyz = sd_to_xyz(sd, observer, None, shape, Scale::Relative)?;
    Ok(xyz.chunks(3).map(|c| crate::colorimetry::chromaticity::xyz_to_xy([c[0], c[1], c[2]])).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::illuminant::{illuminant, tabulated_white_point};

    #[test]
    fn cached_weights_are_the_built_ones_and_are_reused() {
        let d65 = illuminant("D65").unwrap();
        let a = illuminant("A").unwrap();
        let wl = d65.wavelengths().to_vec();
        let shape = SpectralShape::default();
        let build = |ill: Option<&Spectrum>| {
            TristimulusWeights::cached(&wl, Interpolation::Sprague, Observer::Cie1931_2, ill, shape, Scale::Relative)
                .unwrap()
        };
        let first = build(Some(&a));
        let again = build(Some(&a));
        assert!(std::sync::Arc::ptr_eq(&first, &again));
        let fresh =
            TristimulusWeights::new(&wl, Interpolation::Sprague, Observer::Cie1931_2, Some(&a), shape, Scale::Relative)
                .unwrap();
        assert_eq!(first.weights(), fresh.weights());
        // Another illuminant (or none) is another key.
        assert_ne!(build(Some(&d65)).weights(), first.weights());
        assert_ne!(build(None).weights(), first.weights());
    }

    #[test]
    fn cie_white_points_at_5nm() {
        // CIE 015:2004 Table T.3 values were computed at 5 nm over 380–780 nm (except the 10°
        // D65 entry, computed at 1 nm).
        let shape = SpectralShape { start: 380.0, end: 780.0, step: 5.0 };
        for observer in [Observer::Cie1931_2, Observer::Cie1964_10] {
            for name in ["A", "C", "D50", "D55", "D65", "D75"] {
                let xy = sd_white_point(&illuminant(name).unwrap(), observer, shape).unwrap()[0];
                let mut expected = tabulated_white_point(name, observer).unwrap().unwrap();
                if observer == Observer::Cie1964_10 && name == "D65" {
                    expected = [0.31381, 0.33098];
                }
                let rounded = [(xy[0] * 1e5).round() / 1e5, (xy[1] * 1e5).round() / 1e5];
                assert_eq!(rounded, expected, "{name} {observer:?}: {xy:?}");
            }
        }
    }

    #[test]
    fn perfect_diffuser_has_y_one_and_weights_match_direct_summation() {
        let d65 = illuminant("D65").unwrap();
        let wl: Vec<f64> = (0..=80).map(|i| 380.0 + 5.0 * i as f64).collect();
        let flat = Spectrum::single(wl.clone(), vec![1.0; 81]).unwrap();
        let xyz = sd_to_xyz(&flat, Observer::Cie1931_2, Some(&d65), SpectralShape::default(), Scale::Relative).unwrap();
        assert!((xyz[1] - 1.0).abs() < 1e-14);
        // Independent construction: interpolate the reflectance to 1 nm, multiply, sum.
        let refl = Spectrum::single(wl.clone(), wl.iter().map(|w| 0.5 + 0.4 * (w / 40.0).sin()).collect()).unwrap();
        let grid = SpectralShape::default().wavelengths().unwrap();
        let r = refl.interpolate(&grid, None, Extrapolation::Constant).unwrap();
        let s = d65.interpolate(&grid, None, Extrapolation::Constant).unwrap();
        let cmf = Observer::Cie1931_2.cmfs();
        let (sr, ss, sx): (f64, f64, f64) = (0..grid.len()).fold((0.0, 0.0, 0.0), |a, i| {
            (
                a.0 + r.values()[i] * s.values()[i] * cmf.row(1)[i],
                a.1 + s.values()[i] * cmf.row(1)[i],
                a.2 + r.values()[i] * s.values()[i] * cmf.row(0)[i],
            )
        });
        let got = sd_to_xyz(&refl, Observer::Cie1931_2, Some(&d65), SpectralShape::default(), Scale::Relative).unwrap();
        assert!((got[1] - sr / ss).abs() < 1e-13 && (got[0] - sx / ss).abs() < 1e-13);
    }
}
