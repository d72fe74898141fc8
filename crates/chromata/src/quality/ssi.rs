//! The Academy Spectral Similarity Index (SSI; AMPAS, Holm et al. 2016, the Academy's SSI
//! specification and its reference calculator): how closely a test light's spectrum follows a
//! reference's, 100 for the same shape.
//!
//! Both spectra are resampled linearly to 375–675 nm at 1 nm (zero outside their data),
//! integrated into thirty 10 nm bands centred on 380…670 nm (the trapezoid rule: weights ½, 1 × 9,
//! ½), each normalised to a sum of 1; the band differences relative to the reference plus 1/30
//! are weighted (the first five and last two bands reduced: 4/15, 22/45, 32/45, 40/45, 44/45 …
//! 11/15, 3/15), smoothed by [0.22, 0.56, 0.22] (zero beyond the ends), and
//! SSI = 100 − 32·√Σ(smoothed²), rounded to an integer unless asked not to.

use crate::error::Result;
use crate::spectral::interpolation::{Extrapolation, Interpolation, Resampler};
use crate::spectral::spectrum::Spectrum;

/// Bands, and the 1 nm grid's first wavelength and length.
const BANDS: usize = 30;
const GRID_START: f64 = 375.0;
const GRID_LEN: usize = 301;

/// The weights of the relative differences, band by band.
const WEIGHTS: [f64; BANDS] = {
    let mut w = [1.0; BANDS];
    w[0] = 4.0 / 15.0;
    w[1] = 22.0 / 45.0;
    w[2] = 32.0 / 45.0;
    w[3] = 40.0 / 45.0;
    w[4] = 44.0 / 45.0;
    w[28] = 11.0 / 15.0;
    w[29] = 3.0 / 15.0;
    w
};

/// The SSI of every test spectrum against the reference: a single reference serves every
/// test spectrum, a batch pairs with the test batch row by row (or a single test spectrum
/// with every reference). One value per pair, rounded when `round`.
pub fn spectral_similarity_index(test: &Spectrum, reference: &Spectrum, round: bool) -> Result<Vec<f64>> {
    let (t, r) = (bands(test)?, bands(reference)?);
    let n = t.len().max(r.len());
    if t.len() != r.len() && t.len() != 1 && r.len() != 1 {
        return Err(crate::error::Error::Invalid(format!(
            "the test and reference batches must have the same number of spectra, or one of them one, got {} and {}",
            t.len(),
            r.len()
        )));
    }
    Ok((0..n)
        .map(|i| {
            let ssi = index(&t[i.min(t.len() - 1)], &r[i.min(r.len() - 1)]);
            if round {
                ssi.round_ties_even()
            } else {
                ssi
            }
        })
        .collect())
}

/// Each spectrum's thirty band sums, normalised to a total of 1 (a zero total gives zeros, as
/// the reference calculator's safe division): each row resampled to the 1 nm grid and summed
/// into bands on its own, rows in parallel for large batches.
fn bands(sd: &Spectrum) -> Result<Vec<[f64; BANDS]>> {
    let grid: Vec<f64> = (0..GRID_LEN).map(|i| GRID_START + i as f64).collect();
    let resampler = Resampler::new(sd.wavelengths(), &grid, Interpolation::Linear, Extrapolation::Zero)?;
    let n = sd.wavelengths().len();
    let flat = crate::parallel::map_chunks(sd.values(), n, BANDS, |rows, out| {
        let mut fine = [0.0; GRID_LEN];
        for (row, b) in rows.chunks_exact(n).zip(out.chunks_exact_mut(BANDS)) {
            resampler.apply_row(row, &mut fine);
            for (i, band) in b.iter_mut().enumerate() {
                let s = &fine[10 * i..10 * i + 11];
                *band = 0.5 * s[0] + s[1..10].iter().sum::<f64>() + 0.5 * s[10];
            }
            let total: f64 = b.iter().sum();
            for v in b.iter_mut() {
                *v = safe_ratio(*v, total);
            }
        }
    });
    Ok(flat.chunks_exact(BANDS).map(|b| std::array::from_fn(|i| b[i])).collect())
}

/// a/b, 0 where b is 0 (the reference calculator's convention for an empty band).
fn safe_ratio(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        0.0
    } else {
        a / b
    }
}

/// 100 − 32·√Σ c², c the smoothed weighted relative differences.
fn index(t: &[f64; BANDS], r: &[f64; BANDS]) -> f64 {
    let d: [f64; BANDS] = std::array::from_fn(|i| safe_ratio(t[i] - r[i], r[i] + 1.0 / 30.0) * WEIGHTS[i]);
    let at = |i: isize| if (0..BANDS as isize).contains(&i) { d[i as usize] } else { 0.0 };
    let m: f64 = (0..BANDS as isize)
        .map(|i| {
            let c = 0.22 * at(i - 1) + 0.56 * at(i) + 0.22 * at(i + 1);
            c * c
        })
        .sum();
    100.0 - 32.0 * m.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::illuminant::illuminant;

    #[test]
    fn same_shape_is_100_and_the_academy_example() {
        let d65 = illuminant("D65").unwrap();
        assert_eq!(spectral_similarity_index(&d65, &d65, false).unwrap(), vec![100.0]);
        // Scaling does not matter (each is normalised).
        let twice = d65.map(|v| 2.0 * v);
        assert!((spectral_similarity_index(&twice, &d65, false).unwrap()[0] - 100.0).abs() < 1e-12);
        // colour-science's documented example (its docstring and tests): C against D65 is 94.
        let c = illuminant("C").unwrap();
        assert_eq!(spectral_similarity_index(&c, &d65, true).unwrap(), vec![94.0]);
    }
}
