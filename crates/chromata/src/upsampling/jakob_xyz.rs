//! Jakob & Hanika (2019)'s sigmoid-of-a-quadratic reflectance fitted to a CIE XYZ colour seen
//! under an illuminant by an observer (colour-science's `find_coefficients_Jakob2019` and
//! `XYZ_to_sd_Jakob2019`), rather than to an RGB colour under a colour space's forward model
//! (`super::jakob_refine`). The model is `ForwardModel::xyz`: the reflectance summed on the
//! CMFs' grid under the illuminant, the perfect reflector at Y = 1.
//!
//! The objective is the paper's and colour-science's: ΔE*ab (CIE 1976) between the target and
//! the spectrum's colour, both in CIELAB relative to the illuminant's white. colour runs
//! L-BFGS-B on it and stops at `max_error` (ΔE 0.023 by default) after a continuation from a
//! grey; here Levenberg–Marquardt on the Lab residual (three equations, three unknowns: it
//! converges quadratically where a reflectance of the colour exists), from the caller's start,
//! then from greys of the target's lightness, then along a path of colours from that grey to
//! the target (4, 16, 64 steps), stopping at `max_error` as colour does.
//!
//! Coefficients are dimensionless on a `Span` (colour normalises over the CMFs' own first and
//! last wavelengths); `Span::to_nm` gives them in nm (colour's `dimensionalise=True`).

use super::jakob::{sigmoid_inverse, Fitter, Span};
use super::ForwardModel;

/// The fit of one colour: coefficients on the span (u-domain) and the final ΔE*ab.
pub type XyzFit = ([f64; 3], f64);

/// The coefficients on `span` whose reflectance has (as nearly as the model allows) CIE XYZ
/// `xyz` under `model`, from `start` (on `span`), stopping once ΔE*ab ≤ `max_error`; and that
/// ΔE*ab. A colour no reflectance has (outside the object-colour solid) gets the nearest the
/// search finds, with its ΔE. Non-finite XYZ or start give NaN coefficients and error.
pub fn fit_xyz(model: &ForwardModel, span: Span, xyz: [f64; 3], start: [f64; 3], max_error: f64) -> XyzFit {
    if !xyz.iter().chain(&start).all(|v| v.is_finite()) {
        return ([f64::NAN; 3], f64::NAN);
    }
    let fitter = Fitter::on_span(model, span);
    // `levenberg_marquardt` stops when the error is below its tolerance; colour stops at ≤.
    let tolerance = max_error.max(0.0) + 1e-12;
    let finite = |c: &[f64; 3]| c.iter().all(|v| v.is_finite());
    let mut best = fitter.fit_to(xyz, start, 300, tolerance);
    let consider = |r: XyzFit, best: &mut XyzFit| {
        if finite(&r.0) && (r.1 < best.1 || !finite(&best.0) || best.1.is_nan()) {
            *best = r;
        }
        best.1 < tolerance
    };
    if best.1 < tolerance && finite(&best.0) {
        return best;
    }
    let white = model.white;
    let lightness = (xyz[1] / white[1]).clamp(1e-4, 1.0 - 1e-4);
    let g = sigmoid_inverse(lightness);
    for s in [[0.0, 0.0, g], [0.0, 0.0, 0.0], [-20.0, 20.0, g], [20.0, -20.0, g]] {
        if consider(fitter.fit_to(xyz, s, 300, tolerance), &mut best) {
            return best;
        }
    }
    // Continuation: the grey of the target's lightness has the exact coefficients (0, 0, g);
    // each step starts from the last one's solution.
    let grey = white.map(|w| w * lightness);
    for steps in [4_usize, 16, 64] {
        let mut c = [0.0, 0.0, g];
        let mut last = ([f64::NAN; 3], f64::NAN);
        for i in 1..=steps {
            let t = i as f64 / steps as f64;
            let target = std::array::from_fn(|k| grey[k] + (xyz[k] - grey[k]) * t);
            let tol = if i == steps { tolerance } else { 1e-6 };
            last = fitter.fit_to(target, c, if i == steps { 300 } else { 60 }, tol);
            if !finite(&last.0) {
                break;
            }
            c = last.0;
        }
        if finite(&last.0) && consider(last, &mut best) {
            return best;
        }
    }
    if finite(&best.0) {
        best
    } else {
        ([f64::NAN; 3], f64::NAN)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::illuminant::illuminant_on;
    use crate::spectral::interpolation::grid;
    use crate::spectral::observer::Observer;

    fn model() -> ForwardModel {
        let w = grid(360.0, 780.0, 5.0).unwrap();
        let d65 = illuminant_on("D65", &w).unwrap();
        ForwardModel::xyz(&Observer::Cie1931_2.cmfs(), &d65, &w).unwrap()
    }

    /// An independent construction: a reflectance made from known coefficients, its XYZ summed
    /// here, then fitted back: the fit finds a spectrum of that colour and (the map from
    /// coefficients to XYZ being one-to-one for these) the coefficients themselves.
    #[test]
    fn known_reflectances_are_found_again() {
        let m = model();
        let span = Span::of(&m.wavelengths);
        for c in
            [[2.2667394, -7.6313081, 1.03185], [-31.377077, 26.810094, -6.1139927], [25.064246, -16.072039, 0.10431365]]
        {
            let xyz = m.wavelengths.iter().zip(&m.weights).fold([0.0; 3], |acc, (&l, w)| {
                let u = span.u(l);
                let r = super::super::jakob::sigmoid((c[0] * u + c[1]) * u + c[2]);
                [acc[0] + w[0] * r, acc[1] + w[1] * r, acc[2] + w[2] * r]
            });
            let (found, error) = fit_xyz(&m, span, xyz, [0.0; 3], 1e-9);
            assert!(error < 1e-9, "{c:?}: ΔE {error}");
            for k in 0..3 {
                assert!((found[k] - c[k]).abs() < 1e-5 * c[k].abs().max(1.0), "{c:?} → {found:?}");
            }
        }
    }

    #[test]
    fn unreachable_and_non_finite_colours() {
        let m = model();
        let span = Span::of(&m.wavelengths);
        // Brighter than the perfect reflector: no reflectance, a finite best with its ΔE.
        let (c, e) = fit_xyz(&m, span, [1.5, 1.6, 1.7], [0.0; 3], 0.023);
        assert!(c.iter().all(|v| v.is_finite()) && e > 1.0, "{c:?} {e}");
        let (c, e) = fit_xyz(&m, span, [f64::NAN, 0.1, 0.1], [0.0; 3], 0.023);
        assert!(c.iter().all(|v| v.is_nan()) && e.is_nan());
    }
}
