//! `Spectrum`: one or more spectral distributions on one wavelength grid (nm), wavelength on the
//! last axis. A set of colour-matching functions is a Spectrum of three rows. Each spectrum
//! carries the interpolation its data calls for (CIE 167:2005: Sprague for uniform smooth data;
//! the CIE D series linearly), used whenever it is resampled for integration.

use crate::error::Result;
use crate::invalid;
use crate::spectral::interpolation::{validate_wavelengths, Extrapolation, Interpolation, Resampler};

/// A batch of spectra sampled on one wavelength grid (any leading shape), with the
/// interpolation method used to resample it.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    wavelengths: Vec<f64>,
    values: Vec<f64>,
    shape: Vec<usize>,
    interpolation: Interpolation,
}

impl Spectrum {
    /// A batch of spectra: `values` is row-major with leading `shape` and `wavelengths.len()`
    /// values per row. Fails on an invalid grid or a size mismatch.
    pub fn new(wavelengths: Vec<f64>, values: Vec<f64>, shape: Vec<usize>) -> Result<Self> {
        validate_wavelengths(&wavelengths)?;
        let rows: usize = shape.iter().product();
        if values.len() != rows * wavelengths.len() {
            return Err(invalid!(
                "{} values do not fill shape {:?} × {} wavelengths",
                values.len(),
                shape,
                wavelengths.len()
            ));
        }
        let interpolation = Interpolation::for_grid(&wavelengths);
        Ok(Spectrum { wavelengths, values, shape, interpolation })
    }

    /// A single spectrum.
    pub fn single(wavelengths: Vec<f64>, values: Vec<f64>) -> Result<Self> {
        Self::new(wavelengths, values, vec![])
    }

    /// The same data, resampled by `method` from now on (e.g. linear for the CIE D series).
    pub fn with_interpolation(mut self, method: Interpolation) -> Self {
        self.interpolation = method;
        self
    }

    /// The wavelengths, nm.
    pub fn wavelengths(&self) -> &[f64] {
        &self.wavelengths
    }

    /// All values, row-major.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The wavelengths and the values (row-major), moved out (no copy of a large batch).
    pub fn into_parts(self) -> (Vec<f64>, Vec<f64>) {
        (self.wavelengths, self.values)
    }

    /// The leading (batch) shape; empty for a single spectrum.
    pub fn shape(&self) -> &[usize] {
        &self.shape
    }

    /// The number of spectra.
    pub fn rows(&self) -> usize {
        self.shape.iter().product()
    }

    /// The values of the `i`-th spectrum.
    pub fn row(&self, i: usize) -> &[f64] {
        let n = self.wavelengths.len();
        &self.values[i * n..(i + 1) * n]
    }

    /// The interpolation used when the spectrum is resampled.
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// Resampled onto `wavelengths` by `method` (default: this spectrum's own).
    pub fn interpolate(
        &self,
        wavelengths: &[f64],
        method: Option<Interpolation>,
        extrapolation: Extrapolation,
    ) -> Result<Spectrum> {
        validate_wavelengths(wavelengths)?;
        let method = method.unwrap_or(self.interpolation);
        let r = Resampler::new(&self.wavelengths, wavelengths, method, extrapolation)?;
        Ok(Spectrum {
            wavelengths: wavelengths.to_vec(),
            values: r.apply(&self.values),
            shape: self.shape.clone(),
            interpolation: self.interpolation,
        })
    }

    /// The part of the grid within [start, end].
    pub fn trim(&self, start: f64, end: f64) -> Result<Spectrum> {
        let keep: Vec<usize> = (0..self.wavelengths.len())
            .filter(|&i| self.wavelengths[i] >= start && self.wavelengths[i] <= end)
            .collect();
        if keep.is_empty() {
            return Err(invalid!(
                "trimming to [{start}, {end}] leaves no wavelengths (the data spans {}–{} nm)",
                self.wavelengths[0],
                self.wavelengths[self.wavelengths.len() - 1]
            ));
        }
        let values = (0..self.rows()).flat_map(|r| keep.iter().map(move |&i| self.row(r)[i])).collect();
        Ok(Spectrum {
            wavelengths: keep.iter().map(|&i| self.wavelengths[i]).collect(),
            values,
            shape: self.shape.clone(),
            interpolation: self.interpolation,
        })
    }

    /// Every value through `f`.
    pub fn map(&self, f: impl Fn(f64) -> f64) -> Spectrum {
        Spectrum { values: self.values.iter().map(|&v| f(v)).collect(), ..self.clone() }
    }

    /// Element-wise combination with a spectrum on the same grid; a single spectrum broadcasts
    /// against a batch.
    pub fn zip_with(&self, other: &Spectrum, f: impl Fn(f64, f64) -> f64) -> Result<Spectrum> {
        if self.wavelengths != other.wavelengths {
            return Err(invalid!("spectra are on different wavelength grids; interpolate one onto the other first"));
        }
        let n = self.wavelengths.len();
        let (big, shape) = if self.rows() >= other.rows() { (self, &self.shape) } else { (other, &other.shape) };
        if !(self.shape == other.shape || self.rows() == 1 || other.rows() == 1) {
            return Err(invalid!("batch shapes {:?} and {:?} do not broadcast", self.shape, other.shape));
        }
        let values = (0..big.rows() * n)
            .map(|k| {
                let a = self.values[if self.rows() == 1 { k % n } else { k }];
                let b = other.values[if other.rows() == 1 { k % n } else { k }];
                f(a, b)
            })
            .collect();
        Ok(Spectrum {
            wavelengths: self.wavelengths.clone(),
            values,
            shape: shape.clone(),
            interpolation: self.interpolation,
        })
    }

    /// Each row scaled so that its maximum is `to`.
    pub fn normalize_max(&self, to: f64) -> Spectrum {
        let n = self.wavelengths.len();
        let values = self
            .values
            .chunks(n)
            .flat_map(|row| {
                let peak = row.iter().cloned().fold(f64::NAN, f64::max);
                row.iter().map(move |v| v * to / peak).collect::<Vec<_>>()
            })
            .collect();
        Spectrum { values, ..self.clone() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn construction_checks_sizes_and_grid() {
        assert!(Spectrum::new(vec![400.0, 410.0], vec![1.0, 2.0, 3.0], vec![]).is_err());
        assert!(Spectrum::new(vec![410.0, 400.0], vec![1.0, 2.0], vec![]).is_err());
        let s = Spectrum::new(vec![400.0, 410.0], vec![1.0, 2.0, 3.0, 4.0], vec![2]).unwrap();
        assert_eq!(s.row(1), &[3.0, 4.0]);
    }

    #[test]
    fn arithmetic_broadcasts_a_single_spectrum() {
        let batch = Spectrum::new(vec![400.0, 410.0], vec![1.0, 2.0, 3.0, 4.0], vec![2]).unwrap();
        let one = Spectrum::single(vec![400.0, 410.0], vec![10.0, 100.0]).unwrap();
        assert_eq!(batch.zip_with(&one, |a, b| a * b).unwrap().values(), &[10.0, 200.0, 30.0, 400.0]);
        let other = Spectrum::single(vec![400.0, 420.0], vec![1.0, 1.0]).unwrap();
        assert!(batch.zip_with(&other, |a, b| a + b).is_err());
    }

    #[test]
    fn trim_and_normalize() {
        let s = Spectrum::single(vec![400.0, 410.0, 420.0], vec![1.0, 4.0, 2.0]).unwrap();
        assert_eq!(s.trim(405.0, 420.0).unwrap().wavelengths(), &[410.0, 420.0]);
        assert!(s.trim(500.0, 600.0).is_err());
        assert_eq!(s.normalize_max(1.0).values(), &[0.25, 1.0, 0.5]);
    }
}
