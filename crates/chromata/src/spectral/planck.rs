//! Planck's law for a black body in vacuum (n = 1), with the radiation constants of
//! CIE 015:2018 §B.1: c1 = 3.741 771 85 × 10⁻¹⁶ W·m², c2 = 1.4388 × 10⁻² m·K (the value the CIE
//! uses with the ITS-90 temperature scale). Spectral radiance is c1/π · λ⁻⁵ / (exp(c2/λT) − 1).

use crate::error::Result;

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

/// The constants of Planck's law in a medium: the first and second radiation constants and the
/// medium's refractive index (colour-science's `planck_law(..., c1, c2, n)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanckConstants {
    /// First radiation constant c1 = 2πhc², W·m².
    pub c1: f64,
    /// Second radiation constant c2 = hc/k, m·K.
    pub c2: f64,
    /// Refractive index of the medium (CIE 015:2018 uses 1).
    pub n: f64,
}

impl PlanckConstants {
    /// CIE 015:2018's constants, in vacuum.
    pub const CIE: PlanckConstants = PlanckConstants { c1: C1, c2: C2, n: 1.0 };

    /// The constants, or an error naming the first that is not finite and positive.
    pub fn new(c1: f64, c2: f64, n: f64) -> crate::Result<PlanckConstants> {
        for (name, v) in [("c1", c1), ("c2", c2), ("n", n)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(crate::Error::Invalid(format!("{name} must be finite and positive, got {v}")));
            }
        }
        Ok(PlanckConstants { c1, c2, n })
    }

    /// Spectral radiance in W·sr⁻¹·m⁻³ (per metre of wavelength) at `wavelength_m` (m) for
    /// temperature `t` (K): c1/(n²π) · λ⁻⁵ / (exp(c2/(nλT)) − 1). A wavelength or temperature
    /// that is not finite and positive gives NaN.
    #[inline]
    pub fn radiance(&self, wavelength_m: f64, t: f64) -> f64 {
        if !(t > 0.0 && t.is_finite() && wavelength_m > 0.0 && wavelength_m.is_finite()) {
            return f64::NAN;
        }
        // exp_m1 keeps the long-wavelength / high-temperature end accurate.
        self.c1
            / (self.n * self.n)
            / std::f64::consts::PI
            / wavelength_m.powi(5)
            / (self.c2 / (self.n * wavelength_m * t)).exp_m1()
    }
}

/// Spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ of a black body at each temperature (rows) and each
/// wavelength in nm (columns): `temperatures.len() × wavelengths_nm.len()` values, in parallel
/// for large tables. With `PlanckConstants::CIE` each value is `spectral_radiance`'s.
pub fn spectra(temperatures: &[f64], wavelengths_nm: &[f64], k: &PlanckConstants) -> Result<Vec<f64>> {
    // With CIE's constants exactly `spectral_radiance` (decided once, not per value).
    let cie = *k == PlanckConstants::CIE;
    by_rows(temperatures, wavelengths_nm.len(), |t, row| {
        for (o, &w) in row.iter_mut().zip(wavelengths_nm) {
            *o = if cie { spectral_radiance(w, t) } else { k.radiance(w * 1e-9, t) * 1e-9 };
        }
    })
}

/// Planck's law in colour-science's layout: the radiance (W·sr⁻¹·m⁻³) at each wavelength in
/// metres (rows) and each temperature (columns), `wavelengths_m.len() × temperatures.len()`.
/// e^x − 1 at x = c2/(nλT) runs vectorised and accurate at every temperature
/// (`fastmath::expm1_in_place`, within a few ulp of libm's `exp_m1`), so that each value is
/// `PlanckConstants::radiance`'s within a few ulp (tested), with no branch and no second pass.
/// Each thread's run of rows goes through three passes (the exponents, e^x − 1 of the whole
/// run, the prefactors) rather than three per row: colour-science's tables are often a few
/// dozen temperatures wide, too short a row for the vector kernel's set-up.
pub fn radiance_table(wavelengths_m: &[f64], temperatures: &[f64], k: &PlanckConstants) -> Result<Vec<f64>> {
    let columns = temperatures.len().max(1);
    by_row_runs(wavelengths_m, temperatures.len(), |ws, out| {
        for (&w, row) in ws.iter().zip(out.chunks_exact_mut(columns)) {
            exponents(k.c2, k.n * w, temperatures, row);
        }
        crate::fastmath::expm1_in_place(out);
        for (&w, row) in ws.iter().zip(out.chunks_exact_mut(columns)) {
            let prefactor = k.c1 / (k.n * k.n) / std::f64::consts::PI / w.powi(5);
            radiances(prefactor, positive_and_finite(w), temperatures, row);
        }
    })
}

crate::fastmath::avx2_twin! {
    /// Planck's exponent c2/(nλ·T) at every temperature, rounded as `PlanckConstants::radiance`
    /// rounds it (an error in x is one of x·ε in e^x: at x ~ 500, (c2/nλ)/T was 50 ulp off).
    fn exponents(c2: f64, nw: f64, temperatures: &[f64], row: &mut [f64]) {
        for (o, &t) in row.iter_mut().zip(temperatures) {
            *o = c2 / (nw * t);
        }
    }
}

crate::fastmath::avx2_twin! {
    /// The radiance from e^x − 1 (in `row`): `prefactor`/(e^x − 1), NaN where the wavelength
    /// or the temperature is not finite and positive (a select a lane).
    fn radiances(prefactor: f64, valid_wavelength: bool, temperatures: &[f64], row: &mut [f64]) {
        for (o, &t) in row.iter_mut().zip(temperatures) {
            let valid = valid_wavelength && positive_and_finite(t);
            *o = if valid { prefactor / *o } else { f64::NAN };
        }
    }
}

/// The Rayleigh–Jeans law in `radiance_table`'s layout (wavelengths in metres as rows).
pub fn rayleigh_jeans_table(wavelengths_m: &[f64], temperatures: &[f64]) -> Result<Vec<f64>> {
    by_rows(wavelengths_m, temperatures.len(), |w, row| scaled_row(rayleigh_jeans_factor(w), temperatures, row))
}

crate::fastmath::avx2_twin! {
    /// `rayleigh_jeans_at(factor, t)` of every temperature into `row` (the loop compiled for
    /// AVX2 where the CPU has it: a select and a multiply a lane).
    fn scaled_row(factor: f64, temperatures: &[f64], row: &mut [f64]) {
        for (o, &t) in row.iter_mut().zip(temperatures) {
            *o = rayleigh_jeans_at(factor, t);
        }
    }
}

/// A table of `rows.len() × columns` values, `fill(row value, its output row)` for each row,
/// rows in parallel for large tables; a table past the memory the system gives is an error.
fn by_rows(rows: &[f64], columns: usize, fill: impl Fn(f64, &mut [f64]) + Sync) -> Result<Vec<f64>> {
    by_row_runs(rows, columns, |rs, out| {
        for (&r, row) in rs.iter().zip(out.chunks_exact_mut(columns.max(1))) {
            fill(r, row);
        }
    })
}

/// `by_rows` with `fill(run of row values, their output rows)` called once per thread's run,
/// for kernels that work on many rows at a time.
fn by_row_runs(rows: &[f64], columns: usize, fill: impl Fn(&[f64], &mut [f64]) + Sync) -> Result<Vec<f64>> {
    let what = || format!("a table of {} × {columns} radiances", rows.len());
    crate::parallel::try_map_chunks(rows, 1, columns, what, fill)
}

/// Boltzmann's constant, J/K (exact in the SI since 2019; CODATA 2018).
pub const BOLTZMANN: f64 = 1.380_649e-23;
/// The speed of light in vacuum, m/s (exact).
pub const LIGHT_SPEED: f64 = 299_792_458.0;

/// The Rayleigh–Jeans law, Planck's long-wavelength limit: 2ckT/λ⁴ in W·sr⁻¹·m⁻³ at
/// `wavelength_m` (m) and `t` (K); NaN where either is not finite and positive.
#[inline]
pub fn rayleigh_jeans(wavelength_m: f64, t: f64) -> f64 {
    rayleigh_jeans_at(rayleigh_jeans_factor(wavelength_m), t)
}

/// 2ck/λ⁴, the Rayleigh–Jeans radiance per kelvin at `wavelength_m`; NaN where the wavelength
/// is not finite and positive.
#[inline]
fn rayleigh_jeans_factor(wavelength_m: f64) -> f64 {
    if wavelength_m > 0.0 && wavelength_m.is_finite() {
        2.0 * LIGHT_SPEED * BOLTZMANN / wavelength_m.powi(4)
    } else {
        f64::NAN
    }
}

/// The radiance from the factor at temperature `t` (branch-free, so that a row vectorises).
#[inline]
fn rayleigh_jeans_at(factor: f64, t: f64) -> f64 {
    if positive_and_finite(t) {
        factor * t
    } else {
        f64::NAN
    }
}

/// 0 < t < ∞ (false for NaN) as two comparisons: `t > 0.0 && t.is_finite()` compiled to a
/// chain of integer tests on the bits and mask operations, which made a vectorised row of
/// products twice as slow.
#[inline(always)]
fn positive_and_finite(t: f64) -> bool {
    t > 0.0 && t < f64::INFINITY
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
    fn constants_in_a_medium_and_the_cie_values() {
        let k = PlanckConstants::CIE;
        // The same bits as the per-nm function with CIE's constants.
        let s = spectra(&[2856.0, 6504.0], &[380.0, 555.0, 780.0], &k).unwrap();
        assert_eq!(s[1], spectral_radiance(555.0, 2856.0));
        assert_eq!(s[5], spectral_radiance(780.0, 6504.0));
        // In a medium of index n: L_n(λ) = n³·L_1(nλ) (the exponent's c2/(nλT) is vacuum's at
        // nλ; (nλ)⁻⁵ against λ⁻⁵ is n⁻⁵, the prefactor's n⁻² makes n³).
        let m = PlanckConstants::new(C1, C2, 1.5).unwrap();
        let (l, t) = (500e-9, 5000.0);
        let ratio = m.radiance(l, t) / (k.radiance(1.5 * l, t) * 1.5f64.powi(3));
        assert!((ratio - 1.0).abs() < 1e-14, "{ratio}");
        assert!(PlanckConstants::new(0.0, C2, 1.0).is_err());
        assert!(PlanckConstants::new(C1, f64::NAN, 1.0).is_err());
        // The vectorised table within 4 ulp of the per-value formula, over both branches of
        // e^x − 1 (x from 10⁻⁴ to 10³).
        let ws: Vec<f64> = (0..400).map(|i| 1e-7 * 1.02f64.powi(i)).collect();
        let ts: Vec<f64> = (0..300).map(|j| 200.0 * 1.013f64.powi(j)).collect();
        let table = radiance_table(&ws, &ts, &m).unwrap();
        for (i, &w) in ws.iter().enumerate() {
            for (j, &t) in ts.iter().enumerate() {
                let (a, b) = (table[i * ts.len() + j], m.radiance(w, t));
                assert!(a == b || ((a - b) / b).abs() < 4.0 * f64::EPSILON, "{w} {t}: {a} {b}");
            }
        }
        let table = radiance_table(&[500e-9, -1.0], &[5500.0, 0.0], &k).unwrap();
        assert!(table[0] > 0.0 && table[1].is_nan() && table[2].is_nan() && table[3].is_nan());
        // Rayleigh–Jeans is Planck's limit at long wavelengths: for x = c2/λT → 0 their ratio is
        // 2πckc2/c1 = c2/(hc/k) (with c1 = 2πhc²) times 1 + x/2 + …; CIE's c2 = 1.4388·10⁻²
        // (ITS-90) is 1.6·10⁻⁵ above hc/k. Here x = 1.4·10⁻⁶.
        let (l, t) = (1.0, 1.0e4);
        let ratio = rayleigh_jeans(l, t) / k.radiance(l, t);
        let expected = 2.0 * std::f64::consts::PI * LIGHT_SPEED * BOLTZMANN * C2 / C1;
        assert!((ratio / expected - 1.0).abs() < 1e-6, "{ratio} {expected}");
        assert!((expected - 1.0).abs() > 1e-5); // (the constants' difference is seen)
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
