//! The classic spectrum-from-colour methods.
//!
//! - Glassner (1989), "How to derive a spectrum from an RGB triplet", IEEE CG&A 9(4): three basis
//!   functions (by default unit samples — delta functions — at 450, 550 and 610 nm), A = C⁻¹·RGB
//!   with C the basis functions' RGB. Exact colour; the spectrum can be negative, which is
//!   reported, never clipped.
//! - Smits (1999), "An RGB-to-spectrum conversion for reflectances", J. Graphics Tools 4(4): seven
//!   piecewise spectra (white, cyan, magenta, yellow, red, green, blue) combined by the ordering of
//!   the channels.
//! - Mallett & Yuksel (2019), "Spectral Primary Decomposition for Rendering with sRGB Reflectance",
//!   EGSR: RGB = r·B_r + g·B_g + b·B_b with basis spectra B ≥ 0, ΣB ≤ 1. The published basis was fitted
//!   under another colour model; here it is regenerated for this library's forward model by a
//!   linear programme (nearest in L1 to the published basis, reproducing the unit primaries
//!   exactly), which is infeasible when the primaries lie outside the object-colour solid
//!   (Display P3, Rec.2020).
//! - Meng, Simon, Hanika & Dachsbacher (2015), "Physically Meaningful Rendering using Tristimulus
//!   Colours", EGSR: the smoothest spectrum (least sum of squared differences of neighbouring
//!   samples) that reproduces the colour exactly and is ≥ 0 (and ≤ 1 for reflectances), by an
//!   active-set quadratic programme.

use super::ForwardModel;
use crate::error::Result;
use crate::invalid;
use crate::linalg::solve;
use crate::math::Mat3;
use crate::spectral::csv::parse;
use crate::spectral::interpolation::{Extrapolation, Interpolation};
use crate::spectral::spectrum::Spectrum;

/// Glassner: the basis coefficients and the spectrum on the model's grid, with each basis
/// function given on that grid.
pub fn glassner(model: &ForwardModel, basis: &[Vec<f64>; 3], rgb: [f64; 3]) -> Result<Vec<f64>> {
    let cols: Vec<[f64; 3]> = basis.iter().map(|b| model.rgb(b)).collect();
    let c = Mat3::from_cols(cols[0], cols[1], cols[2]);
    let inv = c.inverse().ok_or_else(|| invalid!("the three basis functions have linearly dependent colours"))?;
    let a = inv.mul_vec(rgb);
    Ok((0..model.wavelengths.len()).map(|i| a[0] * basis[0][i] + a[1] * basis[1][i] + a[2] * basis[2][i]).collect())
}

/// Unit samples (delta functions) at the grid wavelengths nearest to `at`.
pub fn delta_basis(model: &ForwardModel, at: [f64; 3]) -> [Vec<f64>; 3] {
    at.map(|l| {
        let k = model
            .wavelengths
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - l).abs().total_cmp(&(b.1 - l).abs()))
            .map(|(k, _)| k)
            .expect("non-empty grid");
        let mut v = vec![0.0; model.wavelengths.len()];
        v[k] = 1.0;
        v
    })
}

/// Smits' seven spectra resampled onto `wavelengths` (linear, constant ends):
/// [white, cyan, magenta, yellow, red, green, blue].
pub fn smits_basis(wavelengths: &[f64]) -> Result<Vec<Vec<f64>>> {
    let t = smits_table()?;
    let s = Spectrum::new(t.wavelengths.clone(), t.values.clone(), vec![7])?.with_interpolation(Interpolation::Linear);
    let r = s.interpolate(wavelengths, None, Extrapolation::Constant)?;
    Ok((0..7).map(|i| r.row(i).to_vec()).collect())
}

/// Smits' published table (ten wavelengths, 380–720 nm).
fn smits_table() -> Result<crate::spectral::csv::SpectralTable> {
    parse(
        include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/upsampling/smits1999_basis.csv")),
        "smits1999_basis.csv",
    )
}

/// Smits 1999 on its own ten wavelengths, as published and as colour-science's
/// `RGB_to_sd_Smits1999` gives it: the wavelengths, and for each RGB triple of `rgb` (linear,
/// three per colour, taken as they are) its spectrum, ten values per colour; NaN in a colour
/// gives NaN for that colour's spectrum.
pub fn smits_native(rgb: &[f64]) -> Result<(Vec<f64>, Vec<f64>)> {
    if !rgb.len().is_multiple_of(3) {
        return Err(invalid!("RGB comes in triples, got {} values", rgb.len()));
    }
    let t = smits_table()?;
    let basis = smits_basis(&t.wavelengths)?;
    let n = t.wavelengths.len();
    let mut out = Vec::with_capacity(rgb.len() / 3 * n);
    for c in rgb.chunks_exact(3) {
        if c.iter().all(|v| v.is_finite()) {
            out.extend(smits(&basis, [c[0], c[1], c[2]]));
        } else {
            out.extend(std::iter::repeat_n(f64::NAN, n));
        }
    }
    Ok((t.wavelengths, out))
}

/// Smits 1999 for one colour (Smits' algorithm, on linear RGB).
pub fn smits(basis: &[Vec<f64>], rgb: [f64; 3]) -> Vec<f64> {
    let [r, g, b] = rgb;
    let (w, c, m, y, red, green, blue) = (&basis[0], &basis[1], &basis[2], &basis[3], &basis[4], &basis[5], &basis[6]);
    let n = w.len();
    let mut out = vec![0.0; n];
    let mut add = |k: f64, v: &Vec<f64>| {
        for i in 0..n {
            out[i] += k * v[i];
        }
    };
    if r <= g && r <= b {
        add(r, w);
        if g <= b {
            add(g - r, c);
            add(b - g, blue);
        } else {
            add(b - r, c);
            add(g - b, green);
        }
    } else if g <= r && g <= b {
        add(g, w);
        if r <= b {
            add(r - g, m);
            add(b - r, blue);
        } else {
            add(b - g, m);
            add(r - b, red);
        }
    } else {
        add(b, w);
        if r <= g {
            add(r - b, y);
            add(g - r, green);
        } else {
            add(g - b, y);
            add(r - g, red);
        }
    }
    out
}

/// Mallett & Yuksel's published sRGB basis (red, green, blue rows) on its own grid, 380–780 nm
/// at 5 nm (colour-science's `MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019`).
pub fn mallett_published_table() -> Result<Spectrum> {
    let t = parse(
        include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/upsampling/mallett2019_srgb_basis.csv")),
        "mallett2019_srgb_basis.csv",
    )?;
    Spectrum::new(t.wavelengths.clone(), t.values.clone(), vec![3])
}

/// Mallett & Yuksel's published sRGB basis on `wavelengths` (linear, constant ends).
pub fn mallett_published(wavelengths: &[f64]) -> Result<[Vec<f64>; 3]> {
    let s = mallett_published_table()?.with_interpolation(Interpolation::Linear);
    let r = s.interpolate(wavelengths, None, Extrapolation::Constant)?;
    Ok([r.row(0).to_vec(), r.row(1).to_vec(), r.row(2).to_vec()])
}

/// Regenerates the Mallett basis for `model` by linear programming; an error when infeasible,
/// or when the crate is built without its `lp` feature.
#[cfg(not(feature = "lp"))]
pub fn mallett_basis(_model: &ForwardModel) -> Result<[Vec<f64>; 3]> {
    Err(crate::invalid!("the Mallett 2019 basis needs chromata's \"lp\" feature (its linear programme)"))
}

/// Regenerates the Mallett basis for `model` by linear programming; an error when infeasible.
#[cfg(feature = "lp")]
pub fn mallett_basis(model: &ForwardModel) -> Result<[Vec<f64>; 3]> {
    use microlp::{ComparisonOp, OptimizationDirection, Problem};
    let n = model.wavelengths.len();
    let prior = mallett_published(&model.wavelengths)?;
    let mut p = Problem::new(OptimizationDirection::Minimize);
    // b[c][i] ∈ [0, 1], t[c][i] ≥ |b − prior| (minimised).
    let b: Vec<Vec<_>> = (0..3).map(|_| (0..n).map(|_| p.add_var(0.0, (0.0, 1.0))).collect()).collect();
    let t: Vec<Vec<_>> = (0..3).map(|_| (0..n).map(|_| p.add_var(1.0, (0.0, f64::INFINITY))).collect()).collect();
    for c in 0..3 {
        for i in 0..n {
            p.add_constraint([(t[c][i], 1.0), (b[c][i], -1.0)], ComparisonOp::Ge, -prior[c][i]);
            p.add_constraint([(t[c][i], 1.0), (b[c][i], 1.0)], ComparisonOp::Ge, prior[c][i]);
        }
    }
    for i in 0..n {
        p.add_constraint([(b[0][i], 1.0), (b[1][i], 1.0), (b[2][i], 1.0)], ComparisonOp::Le, 1.0);
    }
    // The colour rows, scaled to a largest coefficient of 1 (the solver's advice).
    for c in 0..3 {
        for ch in 0..3 {
            let peak = model.weights.iter().map(|w| w[ch].abs()).fold(0.0, f64::max);
            let terms: Vec<_> = (0..n).map(|i| (b[c][i], model.weights[i][ch] / peak)).collect();
            p.add_constraint(terms, ComparisonOp::Eq, if c == ch { 1.0 / peak } else { 0.0 });
        }
    }
    let outcome = p.solve().map_err(|e| {
        invalid!(
            "Mallett 2019: no basis of reflectances reproduces this space's primaries ({e}); its primaries lie outside \
             the object-colour solid, so the method is infeasible here (it exists for sRGB)"
        )
    })?;
    let microlp::SolveOutcome::Solution(sol) = outcome else {
        return Err(invalid!("Mallett 2019: the linear programme was interrupted before a solution"));
    };
    let mut basis = [0, 1, 2].map(|c| (0..n).map(|i| sol[b[c][i]].clamp(0.0, 1.0)).collect::<Vec<f64>>());
    // The solver meets its constraints to ~1e-7; bring the sums back to ≤ 1 exactly.
    for i in 0..n {
        let total = basis[0][i] + basis[1][i] + basis[2][i];
        if total > 1.0 {
            for b in basis.iter_mut() {
                b[i] /= total;
            }
        }
    }
    Ok(basis)
}

/// `mallett_basis`, solved once per forward model (keyed by its weights) for the process.
pub fn mallett_basis_cached(model: &ForwardModel) -> Result<[Vec<f64>; 3]> {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    static CACHE: OnceLock<Mutex<HashMap<Vec<u64>, [Vec<f64>; 3]>>> = OnceLock::new();
    let key: Vec<u64> = model.weights.iter().flatten().map(|v| v.to_bits()).collect();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(b) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
        return Ok(b.clone());
    }
    let basis = mallett_basis(model)?;
    // At most 64 forward models kept.
    crate::cache::insert_bounded(&mut cache.lock().unwrap_or_else(|e| e.into_inner()), 64, key, basis.clone());
    Ok(basis)
}

/// Meng 2015: the smoothest spectrum with the exact colour, 0 ≤ s (≤ 1 when `upper`). Returns
/// None when the active-set iteration does not settle (the colour is then likely unreachable).
pub fn meng(model: &ForwardModel, rgb: [f64; 3], upper: bool) -> Option<Vec<f64>> {
    let n = model.wavelengths.len();
    // Q = DᵀD (first differences) + a tiny ridge that keeps every sub-block regular.
    let mut q = vec![0.0; n * n];
    for i in 0..n - 1 {
        q[i * n + i] += 1.0;
        q[(i + 1) * n + i + 1] += 1.0;
        q[i * n + i + 1] -= 1.0;
        q[(i + 1) * n + i] -= 1.0;
    }
    for i in 0..n {
        q[i * n + i] += 1e-9;
    }
    // Bound state per variable: 0 free, 1 at 0, 2 at 1.
    let mut state = vec![0u8; n];
    let mut s = vec![0.0; n];
    for _ in 0..(4 * n) {
        let free: Vec<usize> = (0..n).filter(|&i| state[i] == 0).collect();
        let m = free.len();
        let fixed_val = |i: usize| if state[i] == 2 { 1.0 } else { 0.0 };
        // KKT: [Q_FF A_Fᵀ; A_F 0] [s_F; μ] = [−Q_FB s_B; rgb − A_B s_B]
        let dim = m + 3;
        let mut k = vec![0.0; dim * dim];
        let mut rhs = vec![0.0; dim];
        for (a, &i) in free.iter().enumerate() {
            for (b, &j) in free.iter().enumerate() {
                k[a * dim + b] = q[i * n + j];
            }
            for ch in 0..3 {
                k[a * dim + m + ch] = model.weights[i][ch];
                k[(m + ch) * dim + a] = model.weights[i][ch];
            }
            rhs[a] = -(0..n).filter(|&j| state[j] != 0).map(|j| q[i * n + j] * fixed_val(j)).sum::<f64>();
        }
        for ch in 0..3 {
            rhs[m + ch] =
                rgb[ch] - (0..n).filter(|&j| state[j] != 0).map(|j| model.weights[j][ch] * fixed_val(j)).sum::<f64>();
        }
        let x = solve(k, rhs, dim)?;
        for i in 0..n {
            s[i] = fixed_val(i);
        }
        for (a, &i) in free.iter().enumerate() {
            s[i] = x[a];
        }
        let mu = [x[m], x[m + 1], x[m + 2]];
        // Most violated bound among the free variables.
        let hi = if upper { 1.0 } else { f64::INFINITY };
        let worst = free
            .iter()
            .map(|&i| {
                (
                    i,
                    if s[i] < 0.0 {
                        -s[i]
                    } else if s[i] > hi {
                        s[i] - hi
                    } else {
                        0.0
                    },
                )
            })
            .max_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((i, v)) = worst {
            if v > 1e-12 {
                state[i] = if s[i] < 0.0 { 1 } else { 2 };
                continue;
            }
        }
        // Multipliers of the active bounds: gradient of the Lagrangian.
        let grad = |i: usize| {
            (0..n).map(|j| q[i * n + j] * s[j]).sum::<f64>() + (0..3).map(|c| model.weights[i][c] * mu[c]).sum::<f64>()
        };
        let wrong = (0..n)
            .filter(|&i| state[i] != 0)
            .map(|i| (i, if state[i] == 1 { -grad(i) } else { grad(i) }))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        match wrong {
            Some((i, v)) if v > 1e-12 => state[i] = 0,
            _ => return Some(s.iter().map(|v| v.clamp(0.0, hi)).collect()),
        }
    }
    None
}
