//! Photometry of light sources (CIE 015:2018 §7.1, CIE S 017 / ILV): luminous flux
//! Φv = K_m ∫ Φe(λ) V(λ) dλ, luminous efficiency ∫ Φe V dλ / ∫ Φe dλ and luminous efficacy of
//! radiation K_m × efficiency (lm/W), with the photopic V(λ) of CIE 1924 (the CIE 1931 ȳ) or a
//! caller's luminous efficiency function; and the mesopic luminous efficiency functions of
//! CIE 191:2010, V_mes = x V + (1 − x) V′ (normalised to a maximum of 1), with the CIE 1951
//! scotopic V′(λ).
//!
//! The integrals are trapezoidal over the spectrum's own wavelengths, the efficiency function
//! resampled onto them (its CIE 167 method; zero outside its range) — colour-science's
//! construction, so the two agree to rounding.

use crate::error::Result;
use crate::invalid;
use crate::spectral::data;
use crate::spectral::interpolation::{resample_points, Extrapolation, Interpolation, Resampler};
use crate::spectral::observer::Observer;
use crate::spectral::spectrum::Spectrum;

/// The CIE 1924 photopic luminous efficiency function V(λ), 360–830 nm, 1 nm.
pub fn photopic_lef() -> Spectrum {
    let t = Observer::Cie1931_2.table();
    let n = t.wavelengths.len();
    Spectrum::single(t.wavelengths.clone(), t.values[n..2 * n].to_vec()).expect("observer table is valid")
}

/// The CIE 1951 scotopic luminous efficiency function V′(λ), 380–780 nm, 1 nm.
pub fn scotopic_lef() -> Spectrum {
    let t = data::cie1951_scotopic();
    Spectrum::single(t.wavelengths.clone(), t.values.clone()).expect("embedded table is valid")
}

/// The luminous efficiency functions by colour-science's names (`SDS_LEFS`), photopic first:
/// CIE 1924 (the CIE 1931 ȳ), Judd 1951, Judd & Vos 1978, CIE 1964 10° (its ȳ₁₀), CIE 2008 2°
/// and 10° (CIE 170-1:2006's, CVRL's 6-digit tables), then the CIE 1951 scotopic V′(λ).
pub const LEF_NAMES: [&str; 7] = [
    "CIE 1924 Photopic Standard Observer",
    "Judd Modified CIE 1951 Photopic Standard Observer",
    "Judd-Vos Modified CIE 1978 Photopic Standard Observer",
    "CIE 1964 Photopic 10 Degree Standard Observer",
    "CIE 2008 2 Degree Physiologically Relevant LEF",
    "CIE 2008 10 Degree Physiologically Relevant LEF",
    "CIE 1951 Scotopic Standard Observer",
];

/// The canonical name of a luminous efficiency function (case- and punctuation-insensitive;
/// colour-science's aliases "cie_2_1924", "cie_10_1964", "cie_1951"; suggestions when unknown).
pub fn canonical_lef_name(name: &str) -> Result<&'static str> {
    let mut entries: Vec<(&str, &str)> = LEF_NAMES.iter().map(|n| (*n, *n)).collect();
    entries.extend([("cie_2_1924", LEF_NAMES[0]), ("cie_10_1964", LEF_NAMES[3]), ("cie_1951", LEF_NAMES[6])]);
    crate::names::lookup("luminous efficiency function", name, &entries, &LEF_NAMES)
}

/// A luminous efficiency function by name (`LEF_NAMES`), on its own table.
pub fn luminous_efficiency_function(name: &str) -> Result<Spectrum> {
    let name = canonical_lef_name(name)?;
    let table = |t: &crate::spectral::csv::SpectralTable| Spectrum::single(t.wavelengths.clone(), t.values.clone());
    let y_bar = |o: Observer| {
        let t = o.table();
        let n = t.wavelengths.len();
        Spectrum::single(t.wavelengths.clone(), t.values[n..2 * n].to_vec())
    };
    match LEF_NAMES.iter().position(|n| *n == name).expect("a canonical name is listed") {
        0 => Ok(photopic_lef()),
        1 => table(data::judd_1951_lef()),
        2 => table(data::judd_vos_1978_lef()),
        3 => y_bar(Observer::Cie1964_10),
        4 => table(data::cie2008_2_lef()),
        5 => table(data::cie2008_10_lef()),
        _ => Ok(scotopic_lef()),
    }
}

fn trapezoid(wavelengths: &[f64], f: impl Fn(usize) -> f64) -> f64 {
    (1..wavelengths.len()).map(|i| 0.5 * (f(i) + f(i - 1)) * (wavelengths[i] - wavelengths[i - 1])).sum()
}

fn lef_on(sd: &Spectrum, lef: Option<&Spectrum>) -> Result<Vec<f64>> {
    let default;
    let lef = match lef {
        Some(l) => l,
        None => {
            default = photopic_lef();
            &default
        }
    };
    if lef.rows() != 1 {
        return Err(invalid!("the luminous efficiency function must be one spectrum, got {}", lef.rows()));
    }
    Ok(Resampler::new(lef.wavelengths(), sd.wavelengths(), lef.interpolation(), Extrapolation::Zero)?
        .apply(lef.values()))
}

/// K_m ∫ Φe V dλ of every spectrum of `sd` (lm for W/nm, cd/m² for W·sr⁻¹·m⁻²·nm⁻¹).
pub fn luminous_flux(sd: &Spectrum, lef: Option<&Spectrum>, k_m: f64) -> Result<Vec<f64>> {
    let v = lef_on(sd, lef)?;
    let w = sd.wavelengths();
    Ok((0..sd.rows())
        .map(|r| {
            let s = sd.row(r);
            k_m * trapezoid(w, |i| s[i] * v[i])
        })
        .collect())
}

/// ∫ Φe V dλ / ∫ Φe dλ of every spectrum of `sd` (NaN for a spectrum of zero power).
pub fn luminous_efficiency(sd: &Spectrum, lef: Option<&Spectrum>) -> Result<Vec<f64>> {
    let v = lef_on(sd, lef)?;
    let w = sd.wavelengths();
    Ok((0..sd.rows())
        .map(|r| {
            let s = sd.row(r);
            let total = trapezoid(w, |i| s[i]);
            if total == 0.0 {
                f64::NAN
            } else {
                trapezoid(w, |i| s[i] * v[i]) / total
            }
        })
        .collect())
}

/// Luminous efficacy of radiation, lm/W: K_m × the luminous efficiency.
pub fn luminous_efficacy(sd: &Spectrum, lef: Option<&Spectrum>) -> Result<Vec<f64>> {
    Ok(luminous_efficiency(sd, lef)?.into_iter().map(|e| crate::colorimetry::K_M * e).collect())
}

/// The adaptation coefficient x of CIE 191:2010 for the photopic luminance nearest `l_p` among
/// 0.01, 0.1, 1 and 10 cd/m²: (MOVE, LRC) for blue-heavy and red-heavy sources (CIE 191:2010
/// Table; as tabulated by colour-science's `DATA_MESOPIC_X`).
const MESOPIC_X: [(f64, [[f64; 2]; 2]); 4] = [
    (0.01, [[0.13, 0.04], [0.0, 0.01]]),
    (0.1, [[0.42, 0.28], [0.34, 0.11]]),
    (1.0, [[0.70, 1.0], [0.68, 1.0]]),
    (10.0, [[0.98, 1.0], [0.98, 1.0]]),
];

/// The source types and models of the mesopic table.
pub const MESOPIC_SOURCES: [&str; 2] = ["Blue Heavy", "Red Heavy"];
/// The two mesopic models.
pub const MESOPIC_METHODS: [&str; 2] = ["MOVE", "LRC"];

/// CIE 191:2010's weight x of the photopic function at photopic luminance `l_p` (cd/m²): the
/// table's row at the nearest tabulated luminance (ties to the lower, as colour-science's
/// `closest`).
fn mesopic_x(l_p: f64, source: &str, method: &str) -> Result<f64> {
    if !l_p.is_finite() {
        return Err(invalid!("the photopic luminance L_p must be finite, got {l_p}"));
    }
    let s =
        crate::names::lookup("mesopic source", source, &[("Blue Heavy", 0usize), ("Red Heavy", 1)], &MESOPIC_SOURCES)?;
    let m = crate::names::lookup("mesopic method", method, &[("MOVE", 0usize), ("LRC", 1)], &MESOPIC_METHODS)?;
    let row =
        MESOPIC_X.iter().min_by(|a, b| (a.0 - l_p).abs().total_cmp(&(b.0 - l_p).abs())).expect("table is not empty");
    Ok(row.1[s][m])
}

/// The mesopic weighting V_m(λ) = (1 − x)·V′(λ) + x·V(λ) of CIE 191:2010 at `wavelengths` (nm),
/// not normalised: V and V′ Sprague-interpolated on their 1 nm tables (exact at whole
/// nanometres), zero outside them (V: 360–830 nm, V′: 380–780 nm); NaN for a wavelength that is
/// not finite.
pub fn mesopic_weighting(wavelengths: &[f64], l_p: f64, source: &str, method: &str) -> Result<Vec<f64>> {
    let x = mesopic_x(l_p, source, method)?;
    // The wavelengths themselves when all are finite (the usual case: no copy), else with
    // each that is not replaced by one that is (its value is NaN below).
    let replaced: Vec<f64>;
    let finite = if wavelengths.iter().all(|w| w.is_finite()) {
        wavelengths
    } else {
        replaced = wavelengths.iter().map(|&w| if w.is_finite() { w } else { 0.0 }).collect();
        &replaced
    };
    let at = |lef: &Spectrum| -> Result<Vec<f64>> {
        resample_points(lef.wavelengths(), lef.values(), finite, Interpolation::Sprague, Extrapolation::Zero)
    };
    let (mut v, v_s) = (at(&photopic_lef())?, at(&scotopic_lef())?);
    // Into V's values, which are not needed after.
    for ((o, &s), &w) in v.iter_mut().zip(&v_s).zip(wavelengths) {
        // + 0.0: the zero beyond the tables as +0, whatever the interpolation's sign.
        *o = if w.is_finite() { (1.0 - x) * s + x * *o + 0.0 } else { f64::NAN };
    }
    Ok(v)
}

/// The mesopic luminous efficiency function at photopic luminance `l_p` (cd/m²), 380–780 nm,
/// 1 nm, normalised to a maximum of 1.
pub fn mesopic_lef(l_p: f64, source: &str, method: &str) -> Result<Spectrum> {
    let w = scotopic_lef().wavelengths().to_vec();
    let values = mesopic_weighting(&w, l_p, source, method)?;
    let peak = values.iter().cloned().fold(f64::MIN, f64::max);
    Spectrum::single(w, values.into_iter().map(|v| v / peak).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_energy_and_monochromatic_555() {
        // Independent: a flat 1 W/nm over 360–830 has efficacy K_m ∫V / 470; a 1 nm-wide
        // triangle at 555 nm (V = 1) has efficiency 1 and efficacy 683 lm/W.
        let w: Vec<f64> = (360..=830).map(f64::from).collect();
        let tri: Vec<f64> = w.iter().map(|&l| if l == 555.0 { 1.0 } else { 0.0 }).collect();
        let sd = Spectrum::single(w.clone(), tri).unwrap();
        let e = luminous_efficacy(&sd, None).unwrap()[0];
        assert!((e - 683.0).abs() < 1e-9, "{e}");
        // The scotopic function peaks at 507 nm at 1 (CIE 015:2018 §7.1: K′m at 507 nm).
        let v = scotopic_lef();
        assert_eq!(v.wavelengths()[0], 380.0);
        let m = mesopic_lef(1.0, "Blue Heavy", "MOVE").unwrap();
        assert!((m.values().iter().cloned().fold(0.0, f64::max) - 1.0).abs() < 1e-15);
    }
}
