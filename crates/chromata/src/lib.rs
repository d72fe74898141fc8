//! chromata: colour science around light sources, exact to the CIE standards.
//!
//! The pure-Rust core of the chromata library, one folder per domain:
//!
//! - `spectral` — spectra, resampling, CSV files, the CIE observers and illuminants, Planck's law;
//! - `colorimetry` — tristimulus integration, chromaticity coordinates, CIELAB and ΔE;
//! - `temperature` — the Planckian locus, CCT and Duv both ways, DNG temperature/tint;
//! - `rgb` — RGB spaces from primaries and white, transfer functions, compiled transforms,
//!   gamut mapping;
//! - `adaptation` — von Kries-type chromatic adaptation transforms, CAT16, non-linear Bradford;
//! - `upsampling` — spectra from RGB colours (Jakob & Hanika 2019 and the classic methods);
//! - `image` — image files with their metadata, ICC profiles (feature `image`);
//!
//! and small shared parts beside them: `math` (3×3 matrices), `fastmath` (vectorised elementary
//! functions), `linalg`, `parallel` (the
//! fork-safe thread pool, feature `parallel`), `names` (name matching), `files` (regular-file
//! checks, atomic writes with feature `fs`), `cache` (bounded process-wide caches), `error`. Plain functions over plain data; no Python
//! in here. Features: `parallel`, `fs`, `image`, `lp` (the Mallett 2019 basis), all on by
//! default; with none the crate depends on two small crates only (strsim, for name suggestions,
//! and robust, exact geometric predicates for convex hulls).

#![warn(missing_docs)]

pub mod adaptation;
mod cache;
pub mod camera;
pub mod colorimetry;
pub mod error;
pub mod fastmath;
pub mod files;
#[cfg(feature = "image")]
pub mod image;
pub mod linalg;
pub mod math;
pub mod names;
pub mod parallel;
pub mod quality;
pub mod rgb;
pub mod solve;
pub mod spectral;
pub mod temperature;
mod tiff_ifd;
pub mod upsampling;

pub use colorimetry::{sd_to_xyz, Scale, SpectralShape, TristimulusWeights};
pub use error::{Error, Result};
pub use math::{Mat3, Vec3};
pub use spectral::interpolation::{Extrapolation, Interpolation};
pub use spectral::observer::Observer;
pub use spectral::spectrum::Spectrum;
