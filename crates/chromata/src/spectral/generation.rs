//! Model spectra: Gaussians (by σ or by full width at half maximum) and Ohno's LED model
//! (Ohno 2005, "Spectral design considerations for white LED color rendering", Opt. Eng. 44(11):
//! S(λ) = (g + 2g⁵)/3 with g = exp(−((λ − λ0)/Δλ0.5)²), Δλ0.5 the half spectral width), and
//! sums of LEDs with peak power ratios, which lighting engineers use to design lamps for a target
//! CCT and colour rendering. Each parameter row gives one spectrum on the same wavelengths.

use crate::error::Result;
use crate::parallel::for_each_row;

/// exp(−(λ − μ)² / 2σ²) on `wavelengths`.
#[inline]
pub fn gaussian(wavelengths: &[f64], mu: f64, sigma: f64, out: &mut [f64]) {
    let k = -0.5 / (sigma * sigma);
    for (o, &l) in out.iter_mut().zip(wavelengths) {
        *o = (k * (l - mu) * (l - mu)).exp();
    }
}

/// σ of a Gaussian of full width at half maximum `fwhm`: fwhm / (2 √(2 ln 2)).
#[inline]
pub fn fwhm_to_sigma(fwhm: f64) -> f64 {
    fwhm / (2.0 * (2.0 * std::f64::consts::LN_2).sqrt())
}

/// Ohno 2005's single LED of peak `peak` (nm) and half spectral width `half_width` (nm), scaled
/// by `power` and added to `out`.
#[inline]
pub fn add_led_ohno2005(wavelengths: &[f64], peak: f64, half_width: f64, power: f64, out: &mut [f64]) {
    for (o, &l) in out.iter_mut().zip(wavelengths) {
        let r = (l - peak) / half_width;
        let g = (-r * r).exp();
        *o += power * (g + 2.0 * g.powi(5)) / 3.0;
    }
}

/// Gaussians, one per (μ, σ) pair of `params` (rows of 2), on `wavelengths`: rows × n values.
pub fn gaussians(wavelengths: &[f64], params: &[f64]) -> Result<Vec<f64>> {
    let n = wavelengths.len();
    let rows = params.len() / 2;
    let mut out = crate::parallel::try_zeros(rows, n, || format!("{rows} Gaussians × {n} wavelengths"))?;
    for_each_row(params, 2, &mut out, n, |p, o| gaussian(wavelengths, p[0], p[1], o));
    Ok(out)
}

/// Sums of Ohno 2005 LEDs: `rows` spectra, each from `k` (peak, half width, power) triples of
/// `params` (rows × k × 3); rows × n values. No LEDs (`k = 0`) sum to zero.
pub fn multi_leds(wavelengths: &[f64], params: &[f64], rows: usize, k: usize) -> Result<Vec<f64>> {
    let n = wavelengths.len();
    let mut out = crate::parallel::try_zeros(rows, n, || format!("{rows} LED spectra × {n} wavelengths"))?;
    if rows > 0 && k > 0 {
        for_each_row(params, 3 * k, &mut out, n, |p, o| {
            for led in p.chunks_exact(3) {
                add_led_ohno2005(wavelengths, led[0], led[1], led[2], o);
            }
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_and_half_maximum() {
        let w: Vec<f64> = (360..=830).map(f64::from).collect();
        let s = gaussians(&w, &[555.0, fwhm_to_sigma(50.0)]).unwrap();
        assert_eq!(s[195], 1.0);
        // Half maximum 25 nm either side of the peak.
        assert!((s[195 + 25] - 0.5).abs() < 1e-12 && (s[195 - 25] - 0.5).abs() < 1e-12);
        let led = multi_leds(&w, &[555.0, 25.0, 2.0], 1, 1).unwrap();
        assert_eq!(multi_leds(&w, &[], 2, 0).unwrap(), vec![0.0; 2 * w.len()]);
        // A table past any memory is an error, not an abort.
        assert!(matches!(multi_leds(&w, &[], usize::MAX / 2, 0), Err(crate::Error::OutOfMemory { .. })));
        assert!((led[195] - 2.0).abs() < 1e-15);
    }
}
