//! # Spectral data
//!
//! Spectra and everything they are made of: the `Spectrum` type and its resampling
//! (`interpolation`: Sprague per CIE 167:2005, cubic spline, linear), spectral CSV files
//! (`csv`), the CIE standard observers (`observer`: CIE 1931 2°, 1964 10°, CIE 170-2:2015),
//! the CIE illuminants (`illuminant`: A, B, C, the D series at any CCT, E, FL, HP, LED; CIE
//! 015:2018), measured lamps (`light_sources`: NIST CQS, RIT), cone fundamentals and the RGB
//! colour-matching functions of the 1931–1959 experiments (`matching_functions`), model spectra (`generation`: Gaussians, Ohno 2005 LEDs), Planck's law (`planck`),
//! operations on measured spectra (`processing`: Stearns & Stearns' bandpass correction,
//! spectral uniformity)
//! and the tables compiled into the crate (`data`, from the
//! CIE's own tables; provenance in `data/PROVENANCE.md`).
//!
//! ```
//! use chromata::spectral::illuminant::illuminant;
//! let d65 = illuminant("D65").unwrap();
//! assert_eq!(d65.wavelengths()[0], 300.0);
//! ```

pub mod csv;
pub mod data;
pub mod generation;
pub mod illuminant;
pub mod interpolation;
pub mod light_sources;
pub mod matching_functions;
pub mod observer;
pub mod planck;
pub mod processing;
pub mod spectrum;
