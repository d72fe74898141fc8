//! Colour-matching functions besides the CIE XYZ observers: the cone fundamentals (LMS) and the
//! RGB colour-matching functions of the colour-matching experiments the CIE observers were built
//! from — colour-science's `MSDS_CMFS_LMS` and `MSDS_CMFS_RGB`:
//!
//! - Stockman & Sharpe (2000) 2° and 10° cone fundamentals, 390–830 nm, 1 nm (the basis of
//!   CIE 170-1:2006 and of the CIE 2015 observers);
//! - Smith & Pokorny (1975) normal trichromats, 380–780 nm, 5 nm;
//! - Wright & Guild's 1931 2° RGB colour-matching functions (Broadbent 2009's recalculation from
//!   the original data), 380–780 nm, 5 nm — the CIE 1931 observer's source;
//! - Stiles & Burch (1955) 2° and (1959) 10° RGB colour-matching functions, 390–730 and
//!   390–830 nm, 5 nm — the CIE 1964 observer's source.
//!
//! CVRL's tables (cvrl.org), via colour-science 0.4.7 (BSD-3,
//! `colour/colorimetry/datasets/cmfs.py`). Sprague-interpolated between samples, as
//! colour-science does; `colorimetry::cmf_transformations` turns them into XYZ.

use crate::error::Result;
use crate::invalid;
use crate::spectral::csv::SpectralTable;
use crate::spectral::data;
use crate::spectral::interpolation::{resample_points, Extrapolation, Interpolation};

/// What a set of functions matches with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Cone fundamentals l̄, m̄, s̄.
    Lms,
    /// Colour-matching functions r̄, ḡ, b̄ of three monochromatic primaries.
    Rgb,
}

type TableFn = fn() -> &'static SpectralTable;

/// The sets, by colour-science's names.
const SETS: [(&str, Kind, TableFn); 6] = [
    ("Stockman & Sharpe 2 Degree Cone Fundamentals", Kind::Lms, data::stockman_sharpe_2),
    ("Stockman & Sharpe 10 Degree Cone Fundamentals", Kind::Lms, data::stockman_sharpe_10),
    ("Smith & Pokorny 1975 Normal Trichromats", Kind::Lms, data::smith_pokorny_1975),
    ("Wright & Guild 1931 2 Degree RGB CMFs", Kind::Rgb, data::wright_guild_1931),
    ("Stiles & Burch 1955 2 Degree RGB CMFs", Kind::Rgb, data::stiles_burch_1955),
    ("Stiles & Burch 1959 10 Degree RGB CMFs", Kind::Rgb, data::stiles_burch_1959),
];

/// The names of the sets of one kind, in order.
pub fn names(kind: Kind) -> Vec<&'static str> {
    SETS.iter().filter(|s| s.1 == kind).map(|s| s.0).collect()
}

/// The canonical name of a set (case- and punctuation-insensitive, with suggestions when
/// unknown).
pub fn canonical_name(name: &str) -> Result<&'static str> {
    let all: Vec<&str> = SETS.iter().map(|s| s.0).collect();
    let entries: Vec<(&str, &str)> = all.iter().map(|n| (*n, *n)).collect();
    crate::names::lookup("colour-matching functions", name, &entries, &all)
}

/// A set's table (three columns) and its kind.
pub fn table(name: &str) -> Result<(&'static SpectralTable, Kind)> {
    let name = canonical_name(name)?;
    let (_, kind, table) = SETS.iter().find(|s| s.0 == name).expect("a canonical name is a set");
    Ok((table(), *kind))
}

/// A set's three functions at each of `wavelengths` (nm), Sprague-interpolated: NaN for a
/// wavelength outside the table or not finite.
pub fn at(name: &str, wavelengths: &[f64]) -> Result<Vec<[f64; 3]>> {
    let (t, _) = table(name)?;
    let (lo, hi) = (t.wavelengths[0], *t.wavelengths.last().ok_or_else(|| invalid!("an empty table"))?);
    let inside = |w: f64| (lo..=hi).contains(&w);
    // Outside wavelengths (and NaN) are evaluated at the table's start, then replaced by NaN.
    let targets: Vec<f64> = wavelengths.iter().map(|&w| if inside(w) { w } else { lo }).collect();
    let v = resample_points(&t.wavelengths, &t.values, &targets, Interpolation::Sprague, Extrapolation::Constant)?;
    Ok(wavelengths
        .iter()
        .zip(v.chunks_exact(3))
        .map(|(&w, c)| if inside(w) { [c[0], c[1], c[2]] } else { [f64::NAN; 3] })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tables_are_whole_and_normalised_and_interpolate_through_their_samples() {
        // CVRL's cone fundamentals are normalised to a peak of 1 in each of l̄, m̄, s̄ (checked
        // on the tables); Sprague interpolation passes through every sample; outside the table
        // and for NaN the functions are NaN. (Their values are checked against the CIE 2015
        // observers they define, in `colorimetry::cmf_transformations`.)
        for name in names(Kind::Lms).into_iter().take(2) {
            let (t, _) = table(name).unwrap();
            let n = t.wavelengths.len();
            assert_eq!((n, t.wavelengths[0], t.wavelengths[n - 1]), (441, 390.0, 830.0));
            for k in 0..3 {
                let peak = t.values[k * n..(k + 1) * n].iter().cloned().fold(f64::MIN, f64::max);
                assert!((peak - 1.0).abs() < 1e-4, "{name} {k}: {peak}"); // (at 1 nm samples)
            }
        }
        for name in names(Kind::Rgb) {
            let (t, kind) = table(name).unwrap();
            assert_eq!(kind, Kind::Rgb);
            let n = t.wavelengths.len();
            let got = at(name, &t.wavelengths).unwrap();
            for (i, g) in got.iter().enumerate() {
                for k in 0..3 {
                    assert!((g[k] - t.values[k * n + i]).abs() < 1e-12, "{name} {i}");
                }
            }
        }
        assert_eq!(names(Kind::Rgb).len(), 3);
        assert!(at("stiles burch 1959 10 degree rgb cmfs", &[200.0, f64::NAN]).unwrap().iter().all(|v| v[0].is_nan()));
        assert!(canonical_name("Stockman Sharpe 2").is_err());
    }
}
