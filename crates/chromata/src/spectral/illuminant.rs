//! CIE standard and tabulated illuminants (CIE 015:2018, CIE S 014-2), the indoor daylight
//! illuminants ID65 and ID50 (CIE 184:2009), the CIE daylight (D series) model built from S0,
//! S1, S2 (and D60 from it, which the CIE does not tabulate), illuminant A from its defining
//! formula, the CIE-tabulated white points, and ISO 7589:2002's illuminants for photographic
//! sensitometry.
//!
//! Interpolation: the D series (D50…D75, D60, ID65, ID50 and `daylight`) is resampled linearly — the CIE's 1 nm
//! D65 table was made that way from the 5 nm one, and Sprague on the jagged 5 nm data moves
//! saturated colours by up to 0.02 ΔE2000; ISO 7589:2002's sensitometric illuminants (10 nm,
//! as jagged) linearly too, as colour-science; every other illuminant (smooth or measured
//! data) by Sprague (CIE 167:2005).

use crate::error::Result;
use crate::spectral::csv::SpectralTable;
use crate::spectral::data;
use crate::spectral::interpolation::{Extrapolation, Interpolation};
use crate::spectral::observer::Observer;
use crate::spectral::spectrum::Spectrum;

type TableFn = fn() -> &'static SpectralTable;

/// Where an illuminant's data comes from.
#[derive(Clone, Copy)]
enum Source {
    /// A column of a compiled table.
    Table(TableFn),
    /// Equal energy, 1.0 over 300–830 nm.
    Flat,
    /// The CIE daylight model at this CCT (K), on the basis' 300–830 nm at 5 nm.
    Daylight(f64),
}

use Source::{Daylight, Flat, Table};

/// Every named illuminant and where its data is.
const SOURCES: &[(&str, Source)] = &[
    ("A", Table(data::illuminants_a_c_d)),
    ("B", Table(data::illuminant_b)),
    ("C", Table(data::illuminants_a_c_d)),
    ("D50", Table(data::illuminants_a_c_d)),
    ("D55", Table(data::illuminants_a_c_d)),
    // D60 (the ACES white's illuminant): not tabulated by the CIE; the daylight model at the
    // nominal 6000 K on the 1968 temperature scale, 6000 × 1.4388/1.4380 K (as D65 is 6500 K's).
    ("D60", Daylight(6000.0 * 1.4388 / 1.4380)),
    ("D65", Table(data::illuminants_a_c_d)),
    ("D75", Table(data::illuminants_a_c_d)),
    // CIE 184:2009 indoor daylight (daylight through window glass), 300–780 nm, 5 nm.
    ("ID65", Table(data::indoor_daylight)),
    ("ID50", Table(data::indoor_daylight)),
    ("E", Flat),
    ("FL1", Table(data::illuminants_fl)),
    ("FL2", Table(data::illuminants_fl)),
    ("FL3", Table(data::illuminants_fl)),
    ("FL4", Table(data::illuminants_fl)),
    ("FL5", Table(data::illuminants_fl)),
    ("FL6", Table(data::illuminants_fl)),
    ("FL7", Table(data::illuminants_fl)),
    ("FL8", Table(data::illuminants_fl)),
    ("FL9", Table(data::illuminants_fl)),
    ("FL10", Table(data::illuminants_fl)),
    ("FL11", Table(data::illuminants_fl)),
    ("FL12", Table(data::illuminants_fl)),
    ("FL3.1", Table(data::illuminants_fl3)),
    ("FL3.2", Table(data::illuminants_fl3)),
    ("FL3.3", Table(data::illuminants_fl3)),
    ("FL3.4", Table(data::illuminants_fl3)),
    ("FL3.5", Table(data::illuminants_fl3)),
    ("FL3.6", Table(data::illuminants_fl3)),
    ("FL3.7", Table(data::illuminants_fl3)),
    ("FL3.8", Table(data::illuminants_fl3)),
    ("FL3.9", Table(data::illuminants_fl3)),
    ("FL3.10", Table(data::illuminants_fl3)),
    ("FL3.11", Table(data::illuminants_fl3)),
    ("FL3.12", Table(data::illuminants_fl3)),
    ("FL3.13", Table(data::illuminants_fl3)),
    ("FL3.14", Table(data::illuminants_fl3)),
    ("FL3.15", Table(data::illuminants_fl3)),
    ("HP1", Table(data::illuminants_hp)),
    ("HP2", Table(data::illuminants_hp)),
    ("HP3", Table(data::illuminants_hp)),
    ("HP4", Table(data::illuminants_hp)),
    ("HP5", Table(data::illuminants_hp)),
    ("LED-B1", Table(data::illuminants_led)),
    ("LED-B2", Table(data::illuminants_led)),
    ("LED-B3", Table(data::illuminants_led)),
    ("LED-B4", Table(data::illuminants_led)),
    ("LED-B5", Table(data::illuminants_led)),
    ("LED-BH1", Table(data::illuminants_led)),
    ("LED-RGB1", Table(data::illuminants_led)),
    ("LED-V1", Table(data::illuminants_led)),
    ("LED-V2", Table(data::illuminants_led)),
    // ISO 7589:2002, photographic sensitometry (10 nm; resampled linearly, as colour-science).
    ("ISO 7589 Photographic Daylight", Table(data::iso_7589_illuminants)),
    ("ISO 7589 Sensitometric Daylight", Table(data::iso_7589_illuminants)),
    ("ISO 7589 Studio Tungsten", Table(data::iso_7589_illuminants)),
    ("ISO 7589 Sensitometric Studio Tungsten", Table(data::iso_7589_illuminants)),
    ("ISO 7589 Photoflood", Table(data::iso_7589_illuminants)),
    ("ISO 7589 Sensitometric Photoflood", Table(data::iso_7589_illuminants)),
    ("ISO 7589 Sensitometric Printer", Table(data::iso_7589_sensitometric_printer)),
];

/// The names `illuminant` accepts, in the CIE's order.
pub fn names() -> Vec<&'static str> {
    SOURCES.iter().map(|(n, _)| *n).collect()
}

/// The canonical spelling of an illuminant name (case- and punctuation-insensitive).
pub fn canonical_name(name: &str) -> Result<&'static str> {
    let entries: Vec<(&str, &str)> = SOURCES.iter().map(|(n, _)| (*n, *n)).collect();
    crate::names::lookup("illuminant", name, &entries, &names())
}

/// True for the CIE daylight illuminants, which are resampled linearly.
pub fn is_daylight(name: &str) -> bool {
    matches!(name, "D50" | "D55" | "D60" | "D65" | "D75" | "ID65" | "ID50")
}

/// A named illuminant's tabulated relative spectral distribution (5 nm; E is 1.0 everywhere on
/// 300–830 nm).
pub fn illuminant(name: &str) -> Result<Spectrum> {
    let name = canonical_name(name)?;
    let source = SOURCES.iter().find(|(n, _)| *n == name).expect("canonical name is listed").1;
    let spectrum = match source {
        Flat => {
            let wl: Vec<f64> = (0..=106).map(|i| 300.0 + 5.0 * i as f64).collect();
            let n = wl.len();
            Spectrum::single(wl, vec![1.0; n])?
        }
        Daylight(cct) => daylight(&[cct], None)?,
        Table(table) => {
            let t = table();
            let values = t.column(name).expect("illuminant column exists").to_vec();
            // C starts with zeros below 320 nm in CIE 015 (no data there), as does B's file.
            Spectrum::single(t.wavelengths.clone(), values)?
        }
    };
    Ok(if is_daylight(name) || name.starts_with("ISO 7589") {
        spectrum.with_interpolation(Interpolation::Linear)
    } else {
        spectrum
    })
}

/// A named illuminant on the given wavelengths: A from its defining formula, the others
/// resampled by their own method with constant extension at the ends.
pub fn illuminant_on(name: &str, wavelengths: &[f64]) -> Result<Spectrum> {
    let name = canonical_name(name)?;
    if name == "A" {
        crate::spectral::interpolation::validate_wavelengths(wavelengths)?;
        return Spectrum::single(wavelengths.to_vec(), wavelengths.iter().map(|&w| illuminant_a(w)).collect());
    }
    illuminant(name)?.interpolate(wavelengths, None, Extrapolation::Constant)
}

/// CIE illuminant A's relative spectral distribution at `wavelength_nm`, from its defining
/// formula (CIE 015:2018 eq. 3.1): 100·(560/λ)⁵·(e^(1.435e7/(2848·560)) − 1)/(e^(1.435e7/(2848·λ)) − 1).
pub fn illuminant_a(wavelength_nm: f64) -> f64 {
    let c2: f64 = 1.435e7;
    100.0 * (560.0 / wavelength_nm).powi(5) * (c2 / (2848.0 * 560.0)).exp_m1()
        / (c2 / (2848.0 * wavelength_nm)).exp_m1()
}

/// The valid CCT range of the CIE daylight model (CIE 015:2018 §3.1.3), kelvin.
pub const DAYLIGHT_RANGE: (f64, f64) = (4000.0, 25000.0);

/// Chromaticity (xD, yD) of CIE daylight at `cct` (CIE 015:2018 eqs. 3.3–3.4), or None outside
/// 4000–25000 K.
pub fn daylight_xy(cct: f64) -> Option<[f64; 2]> {
    if !(cct >= DAYLIGHT_RANGE.0 && cct <= DAYLIGHT_RANGE.1) {
        return None;
    }
    let t = cct;
    let x = if t <= 7000.0 {
        -4.6070e9 / t.powi(3) + 2.9678e6 / t.powi(2) + 0.09911e3 / t + 0.244063
    } else {
        -2.0064e9 / t.powi(3) + 1.9018e6 / t.powi(2) + 0.24748e3 / t + 0.237040
    };
    Some([x, crate::temperature::daylight_locus_y(x)])
}

/// The daylight weights M1, M2 for chromaticity (xD, yD), unrounded (CIE 015:2018 eq. 3.5).
pub fn daylight_m_from_xy(xy: [f64; 2]) -> (f64, f64) {
    let [x, y] = xy;
    let m = 0.0241 + 0.2562 * x - 0.7341 * y;
    ((-1.3515 - 1.7703 * x + 5.9114 * y) / m, (0.0300 - 31.4424 * x + 30.0717 * y) / m)
}

/// A daylight weight rounded to three decimals, as CIE 015:2018 §3.1.3 prescribes.
fn three_decimals(m: f64) -> f64 {
    (m * 1000.0).round() / 1000.0
}

/// M1, M2 at `cct`, rounded to three decimals as CIE 015:2018 §3.1.3 prescribes.
pub fn daylight_m(cct: f64) -> Option<(f64, f64)> {
    let (m1, m2) = daylight_m_from_xy(daylight_xy(cct)?);
    Some((three_decimals(m1), three_decimals(m2)))
}

/// CIE daylight S0 + M1·S1 + M2·S2 for each CCT: rows `(ccts.len(), n)` on the basis' 5 nm grid
/// (300–830 nm) or, when given, on `wavelengths` (the basis resampled linearly). A CCT outside
/// 4000–25000 K gives a row of NaN. The result interpolates linearly.
pub fn daylight(ccts: &[f64], wavelengths: Option<&[f64]>) -> Result<Spectrum> {
    daylight_from_weights(ccts.iter().map(|&cct| daylight_m(cct)), ccts.len(), wavelengths)
}

/// CIE daylight for chromaticities (xD, yD), as colour-science's `sd_CIE_illuminant_D_series`:
/// M1, M2 from the chromaticity (CIE 015:2018 eq. 3.5), rounded to three decimals when `round`
/// (§3.1.3), for any chromaticity (no CCT range: the model's extrapolation is the caller's);
/// a chromaticity whose weights are not finite gives a row of NaN. Grid as `daylight`.
pub fn daylight_from_xy(xys: &[[f64; 2]], round: bool, wavelengths: Option<&[f64]>) -> Result<Spectrum> {
    let three = |m: f64| if round { three_decimals(m) } else { m };
    let weights = xys.iter().map(|&xy| {
        let (m1, m2) = daylight_m_from_xy(xy);
        (m1.is_finite() && m2.is_finite()).then(|| (three(m1), three(m2)))
    });
    daylight_from_weights(weights, xys.len(), wavelengths)
}

/// S0 + M1·S1 + M2·S2 for each pair of weights (None: a row of NaN), `count` rows.
fn daylight_from_weights(
    weights: impl Iterator<Item = Option<(f64, f64)>>,
    count: usize,
    wavelengths: Option<&[f64]>,
) -> Result<Spectrum> {
    let t = data::daylight_basis();
    let basis =
        Spectrum::new(t.wavelengths.clone(), t.values.clone(), vec![3])?.with_interpolation(Interpolation::Linear);
    let basis = match wavelengths {
        Some(wl) => basis.interpolate(wl, None, Extrapolation::Constant)?,
        None => basis,
    };
    let (s0, s1, s2) = (basis.row(0), basis.row(1), basis.row(2));
    // The weights as rows of two (NaN for none), then every spectrum written in parallel
    // straight into its place: 10⁵ spectra are 85 MB, which a serial collect grew by copies.
    let m: Vec<f64> = weights.flat_map(|w| w.map_or([f64::NAN; 2], |(m1, m2)| [m1, m2])).collect();
    debug_assert_eq!(m.len(), 2 * count);
    let what = || format!("{count} spectra × {} wavelengths", s0.len());
    let values = crate::parallel::try_map_chunks(&m, 2, s0.len(), what, |rows, out| {
        for (w, o) in rows.chunks_exact(2).zip(out.chunks_exact_mut(s0.len())) {
            let (m1, m2) = (w[0], w[1]);
            for (i, v) in o.iter_mut().enumerate() {
                // NaN weights (no spectrum) give NaN throughout.
                *v = s0[i] + m1 * s1[i] + m2 * s2[i];
            }
        }
    })?;
    Ok(Spectrum::new(basis.wavelengths().to_vec(), values, vec![count])?.with_interpolation(Interpolation::Linear))
}

/// CIE-tabulated white points (x, y).
/// - A, B, C, D50, D55, D65, D75, both observers: CIE 015:2004 Table T.3 (5 decimals).
/// - FL1–FL12 (2°, 4 decimals): CIE 015:2004 Table T.8.1.
/// - FL3.1–FL3.15, HP1–HP5, LED-* (2°, 4 decimals): CIE 015:2018 Tables 10.3, 10.4, 10.6.
/// (The 2° values were transcribed via colour-science 0.4.7's `CCS_ILLUMINANTS`; the tests
/// check each against the value computed from its tabulated spectrum, to the table's rounding.
/// No 10° values are tabulated here for these lamps: they are computed from the spectra.)
/// - E: (1/3, 1/3) by definition.
const WHITE_POINTS_2: &[(&str, [f64; 2])] = &[
    ("A", [0.44758, 0.40745]),
    ("B", [0.34842, 0.35161]),
    ("C", [0.31006, 0.31616]),
    ("D50", [0.34567, 0.35851]),
    ("D55", [0.33243, 0.34744]),
    ("D65", [0.31272, 0.32903]),
    ("D75", [0.29903, 0.31488]),
    ("FL1", [0.3131, 0.3371]),
    ("FL2", [0.3721, 0.3751]),
    ("FL3", [0.4091, 0.3941]),
    ("FL4", [0.4402, 0.4031]),
    ("FL5", [0.3138, 0.3452]),
    ("FL6", [0.3779, 0.3882]),
    ("FL7", [0.3129, 0.3292]),
    ("FL8", [0.3458, 0.3586]),
    ("FL9", [0.3741, 0.3727]),
    ("FL10", [0.3458, 0.3588]),
    ("FL11", [0.3805, 0.3769]),
    ("FL12", [0.4370, 0.4042]),
    ("FL3.1", [0.4407, 0.4033]),
    ("FL3.2", [0.3808, 0.3734]),
    ("FL3.3", [0.3153, 0.3439]),
    ("FL3.4", [0.4429, 0.4043]),
    ("FL3.5", [0.3749, 0.3672]),
    ("FL3.6", [0.3488, 0.3600]),
    ("FL3.7", [0.4384, 0.4045]),
    ("FL3.8", [0.3820, 0.3832]),
    ("FL3.9", [0.3499, 0.3591]),
    ("FL3.10", [0.3455, 0.3560]),
    ("FL3.11", [0.3245, 0.3434]),
    ("FL3.12", [0.4377, 0.4037]),
    ("FL3.13", [0.3830, 0.3724]),
    ("FL3.14", [0.3447, 0.3609]),
    ("FL3.15", [0.3127, 0.3288]),
    ("HP1", [0.5330, 0.4150]),
    ("HP2", [0.4778, 0.4158]),
    ("HP3", [0.4302, 0.4075]),
    ("HP4", [0.3812, 0.3797]),
    ("HP5", [0.3776, 0.3713]),
    ("LED-B1", [0.4560, 0.4078]),
    ("LED-B2", [0.4357, 0.4012]),
    ("LED-B3", [0.3756, 0.3723]),
    ("LED-B4", [0.3422, 0.3502]),
    ("LED-B5", [0.3118, 0.3236]),
    ("LED-BH1", [0.4474, 0.4066]),
    ("LED-RGB1", [0.4557, 0.4211]),
    ("LED-V1", [0.4548, 0.4044]),
    ("LED-V2", [0.3781, 0.3775]),
];

const WHITE_POINTS_10: &[(&str, [f64; 2])] = &[
    ("A", [0.45117, 0.40594]),
    ("B", [0.34980, 0.35270]),
    ("C", [0.31039, 0.31905]),
    ("D50", [0.34773, 0.35952]),
    ("D55", [0.33412, 0.34877]),
    ("D65", [0.31382, 0.33100]),
    ("D75", [0.29968, 0.31740]),
];

/// The CIE-tabulated white point of a named illuminant for the CIE 1931 2° or 1964 10°
/// observer; `Ok(None)` where the CIE tabulates none (compute it from the spectrum instead).
pub fn tabulated_white_point(name: &str, observer: Observer) -> Result<Option<[f64; 2]>> {
    let name = canonical_name(name)?;
    if name == "E" {
        return Ok(Some([1.0 / 3.0, 1.0 / 3.0]));
    }
    let table = match observer {
        Observer::Cie1931_2 => WHITE_POINTS_2,
        Observer::Cie1964_10 => WHITE_POINTS_10,
        _ => return Ok(None),
    };
    Ok(table.iter().find(|(n, _)| *n == name).map(|(_, xy)| *xy))
}

/// CIE 015:2018 Table 4's tristimulus values of the CIE illuminants (Y = 100), to its two
/// decimals, for the CIE 1931 2° and 1964 10° observers: (name, 2°, 10°). The CIE computed
/// them from the 5 nm tables over 380–780 nm (the test rebuilds every value that way).
const TRISTIMULUS_015: &[(&str, [f64; 3], [f64; 3])] = &[
    ("A", [109.85, 100.00, 35.58], [111.14, 100.00, 35.20]),
    ("C", [98.07, 100.00, 118.22], [97.29, 100.00, 116.14]),
    ("D50", [96.42, 100.00, 82.51], [96.72, 100.00, 81.43]),
    ("D55", [95.68, 100.00, 92.14], [95.80, 100.00, 90.93]),
    ("D65", [95.04, 100.00, 108.88], [94.81, 100.00, 107.32]),
    ("D75", [94.97, 100.00, 122.61], [94.42, 100.00, 120.64]),
];

/// The illuminants CIE 015:2018 tabulates tristimulus values for (`tabulated_tristimulus`).
pub fn tabulated_tristimulus_names() -> Vec<&'static str> {
    TRISTIMULUS_015.iter().map(|(n, _, _)| *n).collect()
}

/// CIE 015:2018's tabulated XYZ (Y = 100) of a named illuminant for the CIE 1931 2° or 1964 10°
/// observer (colour-science's `TVS_ILLUMINANTS`); `Ok(None)` where the CIE tabulates none.
pub fn tabulated_tristimulus(name: &str, observer: Observer) -> Result<Option<[f64; 3]>> {
    let name = canonical_name(name)?;
    let row = TRISTIMULUS_015.iter().find(|(n, _, _)| *n == name);
    Ok(match observer {
        Observer::Cie1931_2 => row.map(|r| r.1),
        Observer::Cie1964_10 => row.map(|r| r.2),
        _ => None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// CIE 015:2018 Table 4 rebuilt: the 5 nm tables (illuminant and CMFs) summed over 380–780 nm,
    /// Y = 100, round to every printed value (within half its last digit, plus 2e-4 where a
    /// value sits on the rounding edge).
    #[test]
    fn tabulated_tristimulus_values_are_the_cie_sums_rounded() {
        let w: Vec<f64> = (0..=80).map(|i| 380.0 + 5.0 * i as f64).collect();
        for observer in [Observer::Cie1931_2, Observer::Cie1964_10] {
            let cmfs = observer.cmfs().interpolate(&w, None, Extrapolation::Zero).unwrap();
            for name in tabulated_tristimulus_names() {
                let s = illuminant_on(name, &w).unwrap();
                let sum = |r: usize| cmfs.row(r).iter().zip(s.values()).map(|(a, b)| a * b).sum::<f64>();
                let y = sum(1);
                let expected = tabulated_tristimulus(name, observer).unwrap().unwrap();
                for (r, e) in expected.iter().enumerate() {
                    let v = 100.0 * sum(r) / y;
                    assert!((v - e).abs() <= 0.005 + 2e-4, "{name} {observer:?} [{r}]: {v} against {e}");
                }
            }
        }
        assert_eq!(tabulated_tristimulus("FL2", Observer::Cie1931_2).unwrap(), None);
        assert_eq!(tabulated_tristimulus("D65", Observer::Cie2015_2).unwrap(), None);
        assert!(tabulated_tristimulus("D66", Observer::Cie1931_2).is_err());
    }

    #[test]
    fn every_listed_illuminant_loads_and_names_are_unambiguous() {
        let all = names();
        for name in &all {
            let s = illuminant(name).unwrap();
            assert!(s.values().iter().all(|v| v.is_finite() && *v >= 0.0), "{name}");
        }
        let mut canon: Vec<String> = all.iter().map(|n| crate::names::canonical(n)).collect();
        canon.sort();
        canon.dedup();
        assert_eq!(canon.len(), all.len());
        assert!(illuminant("d 65").is_ok() && illuminant("led-rgb1").is_ok());
        let err = illuminant("D66").unwrap_err().to_string();
        assert!(err.contains("D66") && err.contains("FL3.15"), "{err}");
    }

    #[test]
    fn formula_a_matches_the_table() {
        // CIE 015:2018 tabulates A to 6 significant figures from the same formula.
        let a = illuminant("A").unwrap();
        for (w, v) in a.wavelengths().iter().zip(a.values()) {
            assert!((illuminant_a(*w) - v).abs() <= 5e-6 * v.max(1.0), "{w}: {} vs {v}", illuminant_a(*w));
        }
    }

    #[test]
    fn daylight_rebuilds_the_tabulated_d_series() {
        // CIE 015:2018: D65 etc. are the daylight model at nominal CCT × 1.4388/1.4380
        // (the c2 change); the tabulated SPDs are given to 3–4 significant decimals.
        for (name, nominal) in [("D50", 5000.0), ("D55", 5500.0), ("D65", 6500.0), ("D75", 7500.0)] {
            let d = daylight(&[nominal * 1.4388 / 1.4380], None).unwrap();
            let table = illuminant(name).unwrap();
            for (w, v) in table.wavelengths().iter().zip(table.values()) {
                let i = d.wavelengths().iter().position(|x| x == w).unwrap();
                assert!((d.values()[i] - v).abs() <= 1e-3, "{name} {w}: {} vs {v}", d.values()[i]);
            }
        }
        assert!(daylight(&[3999.0, 25001.0, f64::NAN], None).unwrap().values().iter().all(|v| v.is_nan()));
    }
}
