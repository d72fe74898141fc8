//! Planck's law for a black body in vacuum (n = 1), with the radiation constants of
//! CIE 015:2018 §B.1: c1 = 3.741 771 85 × 10⁻¹⁶ W·m², c2 = 1.4388 × 10⁻² m·K (the value the CIE
//! uses with the ITS-90 temperature scale). Spectral radiance is c1/π · λ⁻⁵ / (exp(c2/λT) − 1).

/// First radiation constant, W·m² (CIE 015:2018).
pub const C1: f64 = 3.741_771_85e-16;
/// Second radiation constant, m·K (CIE 015:2018).
pub const C2: f64 = 1.4388e-2;

/// Spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ at `wavelength_nm` for temperature `t` (K).
/// T ≤ 0 or non-finite inputs give NaN.
#[inline]
pub fn spectral_radiance(wavelength_nm: f64, t: f64) -> f64 {
    if !(t > 0.0 && t.is_finite() && wavelength_nm > 0.0 && wavelength_nm.is_finite()) {
        return f64::NAN;
    }
    let lambda = wavelength_nm * 1e-9;
    // exp_m1 keeps the long-wavelength / high-temperature end accurate.
    C1 / std::f64::consts::PI / lambda.powi(5) / (C2 / (lambda * t)).exp_m1() * 1e-9
}

/// Radiance and its first two derivatives with respect to temperature, for Newton's method on
/// the Planckian locus: (L, ∂L/∂T, ∂²L/∂T²).
#[inline]
pub fn spectral_radiance_derivatives(wavelength_nm: f64, t: f64) -> (f64, f64, f64) {
    let l = spectral_radiance(wavelength_nm, t);
    let x = C2 / (wavelength_nm * 1e-9 * t);
    // g = e^x/(e^x − 1) computed stably for large x.
    let g = 1.0 / (-(-x).exp_m1());
    let d1 = l * x / t * g;
    // d/dT [x g / T] with dx/dT = −x/T and dg/dx = −g(g − 1).
    let d2 = l * (x * g / t).powi(2) + l * (x / (t * t)) * (-2.0 * g + x * g * (g - 1.0));
    (l, d1, d2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wien_peak_and_bad_temperatures() {
        // Wien's displacement law with c2: λmax·T = c2 / 4.965114231744276 (the root of
        // x = 5(1 − e^−x)).
        let t = 5000.0;
        let peak = C2 / 4.965_114_231_744_276 / t * 1e9;
        let l = |w: f64| spectral_radiance(w, t);
        assert!(l(peak) > l(peak - 0.01) && l(peak) > l(peak + 0.01));
        assert!(spectral_radiance(500.0, 0.0).is_nan());
        assert!(spectral_radiance(500.0, -5.0).is_nan());
        assert!(spectral_radiance(500.0, f64::INFINITY).is_nan());
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for &(w, t) in &[(400.0, 1000.0), (555.0, 6500.0), (780.0, 50_000.0)] {
            let (_, d1, d2) = spectral_radiance_derivatives(w, t);
            let f = |tt| spectral_radiance(w, tt);
            let h1 = t * 1e-6;
            let fd1 = (f(t + h1) - f(t - h1)) / (2.0 * h1);
            let h = t * 1e-4;
            let fd2 = (f(t + h) - 2.0 * f(t) + f(t - h)) / (h * h);
            assert!(((d1 - fd1) / d1).abs() < 1e-7, "{d1} {fd1}");
            assert!(((d2 - fd2) / d2).abs() < 1e-4, "{d2} {fd2}");
        }
    }
}
