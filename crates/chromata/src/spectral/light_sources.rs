//! Measured spectra of real lamps, for testing colour rendering and quality metrics on the lamps
//! lighting engineers meet (colour-science's `SDS_LIGHT_SOURCES`; not CIE illuminants):
//!
//! - the NIST CQS 7.4 simulation spreadsheet's lamps (Ohno & Davis 2008): traditional sources
//!   (incandescent, fluorescent, HID), LED models and products, and Philips lamps, 380–780 nm at
//!   5 nm (`data/light_sources/nist_cqs_7.4_lamps_5nm.csv`);
//! - the RIT lamps of Pointer's gamut data (Pointer 1980; RIT MCSL), 380–780 nm at 5 nm;
//! - the Kinoton 75P cinema projector lamp, 380–780 nm at 2 nm (as colour-science ships it; its
//!   only stated source is a private communication).
//!
//! All via colour-science 0.4.7 (BSD-3, `colour/colorimetry/datasets/light_sources/sds.py`).
//! Resampled linearly (measured lamps have spikes that Sprague would overshoot; colour-science
//! uses linear interpolation for them too).

use crate::error::Result;
use crate::spectral::csv::SpectralTable;
use crate::spectral::data;
use crate::spectral::interpolation::Interpolation;
use crate::spectral::observer::Observer;
use crate::spectral::spectrum::Spectrum;
use std::sync::OnceLock;

type TableFn = fn() -> &'static SpectralTable;

/// The tables of lamps, in the order their names are listed.
const TABLES: [TableFn; 3] = [data::nist_cqs_lamps, data::rit_lamps, data::kinoton_lamp];

/// Every lamp name, table by table.
pub fn names() -> Vec<&'static str> {
    TABLES.iter().flat_map(|t| t().names.iter().map(|n| n.as_str())).collect()
}

/// The canonical spelling of a lamp's name (case- and punctuation-insensitive, with
/// suggestions when unknown).
pub fn canonical_name(name: &str) -> Result<&'static str> {
    let all = names();
    let entries: Vec<(&str, &str)> = all.iter().map(|n| (*n, *n)).collect();
    crate::names::lookup("light source", name, &entries, &all)
}

/// A lamp's measured relative spectral distribution.
pub fn light_source(name: &str) -> Result<Spectrum> {
    let name = canonical_name(name)?;
    let table =
        TABLES.iter().map(|t| t()).find(|t| t.names.iter().any(|n| n == name)).expect("a listed name is in a table");
    let values = table.column(name).expect("the lamp's column exists").to_vec();
    Ok(Spectrum::single(table.wavelengths.clone(), values)?.with_interpolation(Interpolation::Linear))
}

/// The lamps' chromaticities as their sources publish them (colour-science's
/// `CCS_LIGHT_SOURCES`): the RIT and NIST CQS 7.4 spreadsheets' x, y for the CIE 1931 2° and
/// 1964 10° observers, which they computed from these spectra over 380–780 nm at 5 nm
/// (`data/light_sources/published_chromaticities.csv`; the test rebuilds them to 4e-5).
fn published() -> &'static [(String, [f64; 4])] {
    static CELL: OnceLock<Vec<(String, [f64; 4])>> = OnceLock::new();
    CELL.get_or_init(|| {
        let text =
            include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/light_sources/published_chromaticities.csv"));
        text.lines()
            .skip(1)
            .filter(|l| !l.trim().is_empty())
            .map(|line| {
                // The name is everything before the last four fields (names may hold commas).
                let mut fields = line.rsplitn(5, ',');
                let mut v = [0.0; 4];
                for k in (0..4).rev() {
                    v[k] = fields.next().and_then(|f| f.trim().parse().ok()).expect("embedded table is well formed");
                }
                (fields.next().expect("embedded table is well formed").to_string(), v)
            })
            .collect()
    })
}

/// A lamp's chromaticity (x, y) as its source publishes it, for the CIE 1931 2° or 1964 10°
/// observer; `Ok(None)` for other observers (compute it from the spectrum instead).
pub fn published_chromaticity(name: &str, observer: Observer) -> Result<Option<[f64; 2]>> {
    let name = canonical_name(name)?;
    let row = published().iter().find(|(n, _)| n == name).map(|(_, v)| *v);
    Ok(match observer {
        Observer::Cie1931_2 => row.map(|v| [v[0], v[1]]),
        Observer::Cie1964_10 => row.map(|v| [v[2], v[3]]),
        _ => None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every lamp's published chromaticity, rebuilt from its spectrum the way its source made it
    /// (380–780 nm at 5 nm, the CIE 1931 2° and 1964 10° CMFs sampled there, plain sums): within
    /// 4e-5 (measured 1.9e-5 and 3.1e-5; the spreadsheets' own CMF tables and rounding).
    #[test]
    fn published_chromaticities_are_the_spectra_summed_as_their_sources_did() {
        use crate::spectral::interpolation::Extrapolation;
        let w: Vec<f64> = (0..=80).map(|i| 380.0 + 5.0 * i as f64).collect();
        assert_eq!(published().len(), names().len());
        for observer in [Observer::Cie1931_2, Observer::Cie1964_10] {
            let cmfs = observer.cmfs().interpolate(&w, None, Extrapolation::Zero).unwrap();
            for name in names() {
                let s = light_source(name).unwrap().interpolate(&w, None, Extrapolation::Constant).unwrap();
                let xyz: Vec<f64> =
                    (0..3).map(|r| cmfs.row(r).iter().zip(s.values()).map(|(a, b)| a * b).sum()).collect();
                let total = xyz[0] + xyz[1] + xyz[2];
                let xy = published_chromaticity(name, observer).unwrap().expect("every lamp is published");
                assert!(
                    (xyz[0] / total - xy[0]).abs() < 4e-5 && (xyz[1] / total - xy[1]).abs() < 4e-5,
                    "{name} {observer:?}"
                );
            }
        }
        assert_eq!(published_chromaticity("HPS", Observer::Cie2015_2).unwrap(), None);
    }

    #[test]
    fn every_lamp_loads_and_names_are_unambiguous() {
        let all = names();
        assert_eq!(all.len(), 56);
        for name in &all {
            let s = light_source(name).unwrap();
            assert!(
                s.values().iter().all(|v| v.is_finite() && *v >= 0.0) && s.values().iter().any(|v| *v > 0.0),
                "{name}"
            );
        }
        let mut canon: Vec<String> = all.iter().map(|n| crate::names::canonical(n)).collect();
        canon.sort();
        canon.dedup();
        assert_eq!(canon.len(), all.len());
        assert!(light_source("f32t8/tl841 (triphosphor)").is_ok());
        assert!(light_source("Neodymium Incandescent").unwrap_err().to_string().contains("Neodimium Incandescent"));
    }
}
