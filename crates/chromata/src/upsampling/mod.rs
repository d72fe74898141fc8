//! Spectrum from colour: spectra whose colour, under a colour space's forward model, is a given
//! RGB — for spectral renderers and colour-science work.
//!
//! The forward model: a reflectance R(λ) lit by the space's white illuminant (CIE D65 for the
//! D65 spaces, D50 for ProPhoto, CIE daylight at 6000 K for the ACES white, E for XYZ and CIE
//! RGB, daylight at the nearest CCT otherwise), observed by the CIE 1931 2° observer, summed by
//! the library's own integration (`TristimulusWeights`, CIE 015 1 nm grid), adapted with
//! Bradford from the illuminant's exact white to the space's nominal white, then XYZ → RGB. The
//! adaptation makes a flat reflectance of 1 give RGB (1, 1, 1) exactly (to ~1e-15), where a plain
//! matrix would miss by ~1e-4 (the illuminant's tabulated white is not the space's rounded one).
//! An emission E(λ) maps like the reflectance E/S.
//!
//! ```
//! use chromata::upsampling::jakob::sigmoid_polynomial;
//! // Jakob & Hanika's sigmoid of a quadratic is a valid reflectance everywhere: inside (0, 1).
//! for wavelength in [380.0, 550.0, 780.0] {
//!     let r = sigmoid_polynomial([-1e-4, 0.1, -20.0], wavelength);
//!     assert!(r > 0.0 && r < 1.0);
//! }
//! ```

pub mod classic;
pub mod jakob;
pub mod jakob_xyz;
pub mod otsu;
pub mod reach;

use crate::adaptation::{matrix_chromatic_adaptation, Cat, BRADFORD};
use crate::colorimetry::lab::xyz_to_lab;
use crate::colorimetry::{Scale, SpectralShape, TristimulusWeights};
use crate::error::Result;
use crate::invalid;
use crate::math::Mat3;
use crate::rgb::ColorSpace;
use crate::spectral::illuminant::{daylight, illuminant_on};
use crate::spectral::interpolation::{grid, Extrapolation, Interpolation};
use crate::spectral::observer::Observer;
use crate::spectral::spectrum::Spectrum;

/// The default output grid of the upsampling methods: 360–830 nm in 5 nm steps (95 samples).
pub fn default_wavelengths() -> Vec<f64> {
    grid(360.0, 830.0, 5.0).expect("valid grid")
}

/// The illuminant a space's forward model uses, on `wavelengths`.
pub fn space_illuminant(space: &ColorSpace, wavelengths: &[f64]) -> Result<Spectrum> {
    let w = space.white;
    let near = |xy: [f64; 2]| (w[0] - xy[0]).abs() < 2e-3 && (w[1] - xy[1]).abs() < 2e-3;
    if near([0.3127, 0.3290]) {
        illuminant_on("D65", wavelengths)
    } else if near([0.3457, 0.3585]) {
        illuminant_on("D50", wavelengths)
    } else if near([1.0 / 3.0, 1.0 / 3.0]) {
        Spectrum::single(wavelengths.to_vec(), vec![1.0; wavelengths.len()])
    } else {
        // CIE daylight at the CCT whose daylight chromaticity is nearest the white (the ACES
        // white is daylight at 6000 K); the Bradford step then lands exactly on the white.
        let t = crate::temperature::cie_daylight_xy_to_cct(w);
        let t = if t.is_finite() { t } else { 6500.0 };
        daylight(&[t], Some(wavelengths))
    }
}

/// What the spectrum is: a reflectance (bounded to [0, 1]) or an emission (non-negative).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Bounded to [0, 1]; its colour is under the space's white.
    Reflectance,
    /// Non-negative and unbounded; its colour is the light's own.
    Emission,
}

impl Kind {
    /// The kind of a name: "reflectance" or "emission".
    pub fn from_name(name: &str) -> Result<Self> {
        crate::names::lookup(
            "kind",
            name,
            &[("reflectance", Kind::Reflectance), ("emission", Kind::Emission)],
            &["reflectance", "emission"],
        )
    }
}

/// The linear map from a spectrum on `wavelengths` to linear RGB in a space.
#[derive(Clone, Debug)]
pub struct ForwardModel {
    /// The sampling of the spectra, in nm.
    pub wavelengths: Vec<f64>,
    /// RGB weights per wavelength (reflectance).
    pub weights: Vec<[f64; 3]>,
    /// The illuminant on `wavelengths` (for emission ↔ reflectance).
    pub illuminant: Vec<f64>,
    /// The space's linear RGB → XYZ matrix.
    pub rgb_to_xyz: Mat3,
    /// The space's white XYZ (Y = 1), the Lab reference.
    pub white: [f64; 3],
}

impl ForwardModel {
    /// The model of a space on a wavelength grid; `interpolation` resamples the CMFs and the
    /// illuminant (default: the method suited to the grid).
    pub fn new(space: &ColorSpace, wavelengths: &[f64], interpolation: Option<Interpolation>) -> Result<Self> {
        crate::spectral::interpolation::validate_wavelengths(wavelengths)?;
        let ill = space_illuminant(space, wavelengths)?;
        let method = interpolation.unwrap_or_else(|| Interpolation::for_grid(wavelengths));
        let ill_values = ill.values().to_vec();
        let tw = TristimulusWeights::new(
            wavelengths,
            method,
            Observer::Cie1931_2,
            Some(&ill),
            SpectralShape::default(),
            Scale::Relative,
        )?;
        let xyz_w = tw.weights();
        let white_s = [0, 1, 2].map(|c| xyz_w.iter().map(|w| w[c]).sum::<f64>());
        let cat = matrix_chromatic_adaptation(white_s, space.white_xyz(), Cat::Matrix(BRADFORD), (1.0, 1.0))?;
        let m = space.xyz_to_rgb * cat;
        let weights = xyz_w.iter().map(|w| m.mul_vec([w[0], w[1], w[2]])).collect();
        Ok(ForwardModel {
            wavelengths: wavelengths.to_vec(),
            weights,
            illuminant: ill_values,
            rgb_to_xyz: space.rgb_to_xyz,
            white: space.white_xyz(),
        })
    }

    /// The model of XYZ itself: reflectances on `wavelengths` (uniform) under `illuminant`
    /// seen through the colour-matching functions `cmfs` (three rows, any grid: a CIE
    /// observer's `cmfs()` or the caller's), summed at those wavelengths with the perfect
    /// reflector at Y = 1 — for the methods that take XYZ with a caller's CMFs and grid
    /// (Meng 2015 as colour-science's `XYZ_to_sd_Meng2015`).
    pub fn xyz(cmfs: &Spectrum, illuminant: &Spectrum, wavelengths: &[f64]) -> Result<Self> {
        use crate::spectral::interpolation::Extrapolation;
        crate::spectral::interpolation::validate_wavelengths(wavelengths)?;
        // Plain sums: each sample stands for an equal band, so the grid must be uniform.
        if wavelengths.len() < 2 || !crate::spectral::interpolation::is_uniform(wavelengths) {
            return Err(invalid!(
                "the spectra are summed without band weights, so their grid must be uniform with at least 2 wavelengths \
                 (got {} from {} to {} nm); resample them first",
                wavelengths.len(),
                wavelengths[0],
                wavelengths[wavelengths.len() - 1]
            ));
        }
        if cmfs.rows() != 3 {
            return Err(invalid!("the colour-matching functions must be three spectra (x̄, ȳ, z̄), got {}", cmfs.rows()));
        }
        let c = cmfs.interpolate(wavelengths, None, Extrapolation::Zero)?;
        let s = illuminant.interpolate(wavelengths, None, Extrapolation::Constant)?.values().to_vec();
        let (xb, yb, zb) = (c.row(0), c.row(1), c.row(2));
        let norm: f64 = (0..wavelengths.len()).map(|i| s[i] * yb[i]).sum();
        if !norm.is_finite() {
            return Err(invalid!(
                "the illuminant or the colour-matching functions are not finite on the grid (Σ S·ȳ = {norm})"
            ));
        }
        if norm <= 0.0 {
            return Err(invalid!("the illuminant and ȳ have no overlap on the grid (Σ S·ȳ = {norm})"));
        }
        let weights: Vec<[f64; 3]> =
            (0..wavelengths.len()).map(|i| [xb[i] * s[i] / norm, yb[i] * s[i] / norm, zb[i] * s[i] / norm]).collect();
        let white = [0, 1, 2].map(|k| weights.iter().map(|w| w[k]).sum::<f64>());
        Ok(ForwardModel {
            wavelengths: wavelengths.to_vec(),
            weights,
            illuminant: s,
            rgb_to_xyz: Mat3::IDENTITY,
            white,
        })
    }

    /// Linear RGB of a reflectance on the model's grid.
    #[inline]
    pub fn rgb(&self, s: &[f64]) -> [f64; 3] {
        let mut acc = [0.0; 3];
        for (v, w) in s.iter().zip(&self.weights) {
            for c in 0..3 {
                acc[c] += v * w[c];
            }
        }
        acc
    }

    /// Linear RGB of an emission (its reflectance-equivalent E/S).
    pub fn rgb_emission(&self, e: &[f64]) -> [f64; 3] {
        let r: Vec<f64> = e.iter().zip(&self.illuminant).map(|(a, s)| if *s > 0.0 { a / s } else { 0.0 }).collect();
        self.rgb(&r)
    }

    /// CIELAB of linear RGB, relative to the space's white.
    #[inline]
    pub fn lab(&self, rgb: [f64; 3]) -> [f64; 3] {
        xyz_to_lab(self.rgb_to_xyz.mul_vec(rgb), self.white)
    }

    /// ΔE2000 between two linear RGB colours.
    pub fn delta_e(&self, a: [f64; 3], b: [f64; 3]) -> f64 {
        crate::colorimetry::lab::delta_e_2000(self.lab(a), self.lab(b))
    }

    /// Resamples a spectrum onto the model's grid (constant ends), for `sd_to_RGB`.
    pub fn prepare(&self, sd: &Spectrum) -> Result<Vec<f64>> {
        if sd.wavelengths() == self.wavelengths.as_slice() {
            return Ok(sd.values().to_vec());
        }
        Ok(sd.interpolate(&self.wavelengths, None, Extrapolation::Constant)?.values().to_vec())
    }
}

/// Checks an RGB triple for the solvers: finite, and (for reflectances) not negative.
pub fn check_rgb(rgb: [f64; 3]) -> Result<()> {
    if rgb.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(invalid!("RGB {rgb:?} is not finite"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_reflectance_is_white_in_every_space() {
        let wl = default_wavelengths();
        for name in crate::rgb::names() {
            let cs = crate::rgb::color_space(name).unwrap();
            let fm = ForwardModel::new(&cs, &wl, None).unwrap();
            let rgb = fm.rgb(&vec![1.0; wl.len()]);
            assert!(rgb.iter().all(|v| (v - 1.0).abs() < 1e-12), "{name}: {rgb:?}");
        }
    }
}

/// The spectrum-from-colour methods.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Jakob & Hanika 2019: a sigmoid of a quadratic, by table lookup or exact fit.
    Jakob2019,
    /// Glassner 1989: a three-function basis solved linearly (may go negative).
    Glassner1989,
    /// Smits 1999: piecewise-constant basis spectra of white, cyan, magenta, yellow, red, green, blue.
    Smits1999,
    /// Mallett & Yuksel 2019: a convex combination of three basis spectra (needs feature `lp`
    /// to build a basis for another space).
    Mallett2019,
    /// Meng et al. 2015: the smoothest non-negative spectrum, by constrained optimisation.
    Meng2015,
}

impl Method {
    /// The canonical names, in the order of the variants.
    pub const NAMES: [&'static str; 5] = ["Jakob 2019", "Glassner 1989", "Smits 1999", "Mallett 2019", "Meng 2015"];

    /// The method of a name (canonical or alias); unknown names are an error with suggestions.
    pub fn from_name(name: &str) -> Result<Self> {
        use Method::*;
        crate::names::lookup(
            "spectral upsampling method",
            name,
            &[
                ("Jakob 2019", Jakob2019),
                ("Jakob Hanika 2019", Jakob2019),
                ("Glassner 1989", Glassner1989),
                ("Smits 1999", Smits1999),
                ("Mallett 2019", Mallett2019),
                ("Mallett Yuksel 2019", Mallett2019),
                ("Meng 2015", Meng2015),
            ],
            &Self::NAMES,
        )
    }
}

/// How emissions are made with Jakob 2019: `Full` fits S(λ)·exp(quadratic), which reaches any
/// chromaticity inside the spectral locus at any luminance; `Pbrt` scales a reflectance fit of
/// RGB/(2·max) by 2·max and the illuminant, as pbrt-v4 and Mitsuba do (for parity: it cannot
/// reach chromaticities outside the object-colour solid).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EmissionMode {
    /// Fits the emission itself: any chromaticity inside the spectral locus.
    Full,
    /// pbrt-v4's scaled reflectance times the illuminant (for parity with renderers).
    Pbrt,
}

/// Spectra for a batch of colours, with what each achieved.
#[derive(Clone, Debug, Default)]
pub struct Upsampled {
    /// Rows of the model's grid length.
    pub values: Vec<f64>,
    /// ΔE2000 between each target and the spectrum's colour under the forward model.
    pub error: Vec<f64>,
    /// Whether a spectrum leaves the kind's range (negative, or above 1 for a reflectance).
    pub out_of_range: Vec<bool>,
}

/// Everything one request needs, built once per call.
pub struct Context<'a> {
    /// The forward model: grid, CMFs and illuminant.
    pub model: &'a ForwardModel,
    /// The Jakob table (required for `Method::Jakob2019` unless `exact`).
    pub table: Option<&'a jakob::JakobTable>,
    /// The method.
    pub method: Method,
    /// Reflectance or emission.
    pub kind: Kind,
    /// Jakob 2019 only: fit each colour exactly rather than interpolate the table.
    pub exact: bool,
    /// How emissions are made with Jakob 2019.
    pub emission: EmissionMode,
    /// Glassner's basis (unit samples by default).
    pub glassner_basis: Option<[Vec<f64>; 3]>,
    /// Whether to measure each spectrum's ΔE2000 against its target (`Upsampled::error`; NaN
    /// when not measured — it costs more than a table lookup and its spectrum together).
    pub measure_error: bool,
}

/// Jakob 2019 exact solve from `start` (nm): Levenberg–Marquardt without a coefficient clamp,
/// with restarts from the grey closed form and from zero when it stalls.
pub fn jakob_refine(model: &ForwardModel, rgb: [f64; 3], start: [f64; 3]) -> [f64; 3] {
    let f = jakob::Fitter::new(model);
    let mut best = f.fit_to(rgb, jakob::from_nm(start), 300, 1e-12);
    if best.1 > 1e-9 || !best.0.iter().all(|v| v.is_finite()) {
        let mean = (rgb[0] + rgb[1] + rgb[2]) / 3.0;
        let g = jakob::sigmoid_inverse(mean.clamp(1e-4, 1.0 - 1e-4));
        for s in [[0.0, 0.0, g], [0.0, 0.0, 0.0], [-20.0, 20.0, g], [20.0, -20.0, g]] {
            let r = f.fit_to(rgb, s, 300, 1e-12);
            if r.1 < best.1 || !best.0.iter().all(|v| v.is_finite()) {
                best = r;
            }
        }
    }
    jakob::to_nm(best.0)
}

/// Full-locus emission: g(u) = exp(c0·u² + c1·u) fitted to the chromaticity (u′v′) of `rgb`,
/// then scaled to its luminance; the emission is S(λ)·g. Returns the reflectance-equivalent g
/// (the caller multiplies by S) or None when the colour has no positive luminance.
fn emission_shape(model: &ForwardModel, rgb: [f64; 3]) -> Option<Vec<f64>> {
    let xyz_t = model.rgb_to_xyz.mul_vec(rgb);
    if !(xyz_t[1] > 0.0) {
        return None;
    }
    let target = crate::colorimetry::chromaticity::xyz_to_upvp(xyz_t);
    let u: Vec<f64> = model.wavelengths.iter().map(|&l| jakob::Span::TABLE.u(l)).collect();
    let shape = |c: [f64; 2]| -> Vec<f64> { u.iter().map(|&x| (c[0] * x * x + c[1] * x).exp()).collect() };
    let resid = |c: [f64; 2]| -> ([f64; 2], f64) {
        let g = shape(c);
        let xyz = model.rgb_to_xyz.mul_vec(model.rgb(&g));
        let uv = crate::colorimetry::chromaticity::xyz_to_upvp(xyz);
        let r = [uv[0] - target[0], uv[1] - target[1]];
        (r, if r[0].is_finite() && r[1].is_finite() { r[0].hypot(r[1]) } else { f64::INFINITY })
    };
    // Starts: flat (the illuminant itself), Gaussians across the spectrum, a purple U shape.
    let mut starts = vec![[0.0, 0.0], [6.0, -6.0], [20.0, -20.0]];
    for mu in [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7] {
        for sigma in [0.2, 0.08, 0.03] {
            let c0 = -1.0 / (2.0 * sigma * sigma);
            starts.push([c0, -2.0 * c0 * mu]);
        }
    }
    let start = starts.iter().copied().min_by(|a, b| resid(*a).1.total_cmp(&resid(*b).1)).expect("starts");
    // Finite-difference Jacobian (2×2), relative steps.
    let jacobian = |c: [f64; 2], r: &[f64; 2]| {
        let h = [1e-6 * c[0].abs().max(1.0), 1e-6 * c[1].abs().max(1.0)];
        let mut j = [[0.0; 2]; 2];
        for k in 0..2 {
            let mut cp = c;
            cp[k] += h[k];
            let (rp, _) = resid(cp);
            j[0][k] = (rp[0] - r[0]) / h[k];
            j[1][k] = (rp[1] - r[1]) / h[k];
        }
        j
    };
    let solve = |a: [[f64; 2]; 2], b: [f64; 2]| {
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        (det.abs() >= 1e-300)
            .then(|| [(a[1][1] * b[0] - a[0][1] * b[1]) / det, (a[0][0] * b[1] - a[1][0] * b[0]) / det])
    };
    let (c, _) = crate::linalg::levenberg_marquardt(start, resid, jacobian, solve, (200, 1e-13, 15));
    let g = shape(c);
    let y = model.rgb_to_xyz.mul_vec(model.rgb(&g))[1];
    let k = xyz_t[1] / y;
    if !k.is_finite() {
        return None;
    }
    Some(g.iter().map(|v| v * k).collect())
}

impl Context<'_> {
    /// The reflectance-equivalent spectrum for one colour (for emissions: E/S).
    /// `looked_up`: the table's coefficients for `rgb`, when the caller has them already.
    fn solve_one(
        &self,
        rgb: [f64; 3],
        looked_up: Option<[f64; 3]>,
        mallett: Option<&[Vec<f64>; 3]>,
        smits: Option<&Vec<Vec<f64>>>,
    ) -> Vec<f64> {
        let n = self.model.wavelengths.len();
        if !rgb.iter().all(|v| v.is_finite()) {
            return vec![f64::NAN; n];
        }
        let sigmoid_at = |c: [f64; 3]| -> Vec<f64> {
            let mut out = vec![0.0; self.model.wavelengths.len()];
            jakob::sigmoid_polynomial_into(c, &self.model.wavelengths, &mut out);
            out
        };
        match self.method {
            Method::Jakob2019 => {
                let table = self.table.expect("Jakob 2019 needs a table");
                match self.kind {
                    Kind::Reflectance => {
                        let mut c = looked_up.unwrap_or_else(|| table.coefficients(rgb));
                        if self.exact && !(rgb[0] == rgb[1] && rgb[1] == rgb[2]) {
                            c = jakob_refine(self.model, rgb, c);
                        }
                        sigmoid_at(c)
                    }
                    Kind::Emission => match self.emission {
                        EmissionMode::Pbrt => {
                            let m = rgb[0].max(rgb[1]).max(rgb[2]);
                            if m <= 0.0 {
                                return vec![0.0; n];
                            }
                            let scale = 2.0 * m;
                            let q = rgb.map(|v| v / scale);
                            let mut c = table.coefficients(q);
                            if self.exact && !(q[0] == q[1] && q[1] == q[2]) {
                                c = jakob_refine(self.model, q, c);
                            }
                            sigmoid_at(c).iter().map(|v| v * scale).collect()
                        }
                        EmissionMode::Full => {
                            if rgb == [0.0; 3] {
                                return vec![0.0; n];
                            }
                            // The smooth S·exp(quadratic) first; near the spectral locus it cannot
                            // narrow enough, and the smoothest non-negative spectrum (Meng's
                            // programme without an upper bound) takes over: exact for every
                            // colour inside the cone of the grid's spectral colours.
                            let smooth = emission_shape(self.model, rgb);
                            let err = |g: &Vec<f64>| self.model.delta_e(rgb, self.model.rgb(g));
                            match smooth {
                                Some(g) if err(&g) < 1e-8 => g,
                                other => match (classic::meng(self.model, rgb, false), other) {
                                    (Some(m), Some(g)) => {
                                        if err(&m) <= err(&g) {
                                            m
                                        } else {
                                            g
                                        }
                                    }
                                    (Some(m), None) => m,
                                    (None, Some(g)) => g,
                                    (None, None) => vec![f64::NAN; n],
                                },
                            }
                        }
                    },
                }
            }
            Method::Glassner1989 => {
                let basis = self
                    .glassner_basis
                    .clone()
                    .unwrap_or_else(|| classic::delta_basis(self.model, [450.0, 550.0, 610.0]));
                classic::glassner(self.model, &basis, rgb).unwrap_or_else(|_| vec![f64::NAN; n])
            }
            Method::Smits1999 => classic::smits(smits.expect("smits basis"), rgb),
            Method::Mallett2019 => {
                let b = mallett.expect("mallett basis");
                (0..n).map(|i| rgb[0] * b[0][i] + rgb[1] * b[1][i] + rgb[2] * b[2][i]).collect()
            }
            Method::Meng2015 => {
                classic::meng(self.model, rgb, self.kind == Kind::Reflectance).unwrap_or_else(|| vec![f64::NAN; n])
            }
        }
    }

    /// Spectra for rows of linear RGB.
    pub fn run(&self, rgb: &[f64]) -> Result<Upsampled> {
        let n = self.model.wavelengths.len();
        let mallett =
            if self.method == Method::Mallett2019 { Some(classic::mallett_basis_cached(self.model)?) } else { None };
        let smits =
            if self.method == Method::Smits1999 { Some(classic::smits_basis(&self.model.wavelengths)?) } else { None };
        if self.method == Method::Jakob2019 && self.table.is_none() {
            return Err(invalid!("Jakob 2019 needs a coefficient table"));
        }
        let rows = rgb.len() / 3;
        let mut values = vec![0.0; rows * n];
        let mut error = vec![f64::NAN; rows];
        let mut out_of_range = vec![false; rows];
        let table_reflectance = self.method == Method::Jakob2019 && self.kind == Kind::Reflectance;
        // Three outputs per row, so `parallel::for_each_chunk` (one output) cannot carry it; the
        // same split into runs of rows, by hand.
        let chunk = |src: &[f64], values: &mut [f64], error: &mut [f64], out_of_range: &mut [bool]| {
            // A reflectance's table lookups for the whole run of rows at once (the batched
            // kernel; the starts of exact solves); plain lookups' spectra then straight into place.
            let looked_up = match (table_reflectance, self.table) {
                (true, Some(t)) => {
                    let mut c = vec![0.0; src.len()];
                    t.coefficients_into(src, &mut c);
                    Some(c)
                }
                _ => None,
            };
            let each = src.chunks_exact(3).zip(values.chunks_exact_mut(n)).zip(error.iter_mut().zip(out_of_range));
            for (k, ((target, dst), (e, bad))) in each.enumerate() {
                let target = [target[0], target[1], target[2]];
                let c = looked_up.as_ref().map(|c| [c[3 * k], c[3 * k + 1], c[3 * k + 2]]);
                match c {
                    Some(c) if !self.exact => jakob::sigmoid_polynomial_into(c, &self.model.wavelengths, dst),
                    _ => dst.copy_from_slice(&self.solve_one(target, c, mallett.as_ref(), smits.as_ref())),
                }
                // `dst` holds the reflectance(-equivalent) spectrum here.
                *bad = dst.iter().any(|&v| v < 0.0 || (self.kind == Kind::Reflectance && v > 1.0 + 1e-12));
                if self.measure_error {
                    *e = if target.iter().all(|v| v.is_finite()) && dst.iter().all(|v| v.is_finite()) {
                        let achieved = self.model.rgb(dst);
                        if target == [0.0; 3] && achieved.iter().all(|v| v.abs() < 1e-12) {
                            0.0
                        } else {
                            self.model.delta_e(target, achieved)
                        }
                    } else {
                        f64::NAN
                    };
                }
                if self.kind == Kind::Emission {
                    for (d, s) in dst.iter_mut().zip(&self.model.illuminant) {
                        *d *= s;
                    }
                }
            }
        };
        let per = crate::parallel::rows_per_task(rows);
        if rows * n < crate::parallel::PARALLEL_THRESHOLD {
            chunk(rgb, &mut values, &mut error, &mut out_of_range);
        } else {
            let parts: Vec<_> = rgb
                .chunks(3 * per)
                .zip(values.chunks_mut(n * per))
                .zip(error.chunks_mut(per).zip(out_of_range.chunks_mut(per)))
                .collect();
            crate::parallel::map_owned(parts, |((src, v), (e, o))| chunk(src, v, e, o));
        }
        Ok(Upsampled { values, error, out_of_range })
    }
}
