//! chromata: colour science around light sources, exact to the CIE standards.
//!
//! The pure-Rust core of the chromata library: spectra and their resampling, the CIE observers
//! and illuminants, integration to tristimulus values, chromaticity coordinates, CIELAB and
//! colour differences. Plain functions over plain data; no Python in here.

pub mod adaptation;
pub mod chromaticity;
pub mod colorimetry;
pub mod csv;
pub mod data;
pub mod error;
pub mod files;
pub mod gamut;
#[cfg(feature = "image")]
pub mod icc;
pub mod illuminant;
#[cfg(feature = "image")]
pub mod image;
pub mod interpolation;
pub mod lab;
pub mod linalg;
pub mod locus;
pub mod math;
pub mod names;
pub mod observer;
pub mod parallel;
pub mod pipeline;
pub mod planck;
pub mod rgb;
pub mod spectrum;
pub mod temperature;
pub mod transfer;
pub mod upsampling;

pub use colorimetry::{sd_to_xyz, Scale, SpectralShape, TristimulusWeights};
pub use error::{Error, Result};
pub use interpolation::{Extrapolation, Interpolation};
pub use math::{Mat3, Vec3};
pub use observer::Observer;
pub use spectrum::Spectrum;
