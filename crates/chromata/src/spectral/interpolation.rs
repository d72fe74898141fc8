//! Resampling spectral data onto other wavelengths.
//!
//! - Sprague (1880) fifth-order interpolation, as recommended by CIE 167:2005 for uniformly
//!   spaced data, with its boundary extension of two points at each end.
//! - A cubic spline with not-a-knot end conditions (the spline scipy's `CubicSpline` and
//!   `interp1d(kind="cubic")` build), for irregularly spaced data.
//! - Linear interpolation (how the CIE's own 1 nm D65 table was made from the 5 nm one).
//!
//! Outside the data, values are extended by the end values (CIE 015:2018 §7.2.2 recommends this
//! for missing data) or by zero. Every method is linear in the values, so a resampling is a fixed
//! matrix: `Resampler` builds it once for a pair of grids and applies it to any number of rows,
//! and its transpose carries integration weights back to the source grid (see `colorimetry`).

use crate::error::Result;
use crate::invalid;
use crate::parallel::for_each_row;

/// A spectral interpolation method (see the module comment).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// Sprague (1880) fifth-order interpolation, CIE 167:2005's choice for uniform data.
    Sprague,
    /// A cubic spline with not-a-knot ends (scipy's `CubicSpline`).
    Cubic,
    /// Straight lines between samples.
    Linear,
}

/// What a resampling gives outside the data's wavelengths.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Extrapolation {
    /// Extend with the first/last value (CIE 015:2018 recommendation).
    Constant,
    /// Zero outside the data.
    Zero,
}

impl Interpolation {
    /// The canonical names, in the order of the variants.
    pub const NAMES: [&'static str; 3] = ["Sprague", "Cubic", "Linear"];

    /// The method of a name (canonical or alias); unknown names are an error with suggestions.
    pub fn from_name(name: &str) -> Result<Self> {
        use Interpolation::*;
        crate::names::lookup(
            "interpolation method",
            name,
            &[
                ("Sprague", Sprague),
                ("Sprague 1880", Sprague),
                ("Cubic", Cubic),
                ("Cubic Spline", Cubic),
                ("Linear", Linear),
            ],
            &Self::NAMES,
        )
    }

    /// The canonical name.
    pub fn name(self) -> &'static str {
        match self {
            Interpolation::Sprague => "Sprague",
            Interpolation::Cubic => "Cubic",
            Interpolation::Linear => "Linear",
        }
    }

    /// The method CIE 167:2005 recommends for this grid: Sprague for uniform spacing, a cubic
    /// spline otherwise; linear where there are too few points for either.
    pub fn for_grid(wavelengths: &[f64]) -> Self {
        if wavelengths.len() >= 6 && is_uniform(wavelengths) {
            Interpolation::Sprague
        } else if wavelengths.len() >= 4 {
            Interpolation::Cubic
        } else {
            Interpolation::Linear
        }
    }
}

impl Extrapolation {
    /// The extrapolation of a name: "Constant" or "Zero".
    pub fn from_name(name: &str) -> Result<Self> {
        crate::names::lookup(
            "extrapolation",
            name,
            &[("Constant", Extrapolation::Constant), ("Zero", Extrapolation::Zero)],
            &["Constant", "Zero"],
        )
    }
}

/// Checks that `wavelengths` can be a spectral grid: at least one value, all finite, strictly
/// increasing.
pub fn validate_wavelengths(wavelengths: &[f64]) -> Result<()> {
    if wavelengths.is_empty() {
        return Err(invalid!("wavelengths are empty; a spectrum needs at least one wavelength"));
    }
    if let Some(i) = wavelengths.iter().position(|w| !w.is_finite()) {
        return Err(invalid!("wavelength {} (at index {i}) is not finite", wavelengths[i]));
    }
    if let Some(i) = wavelengths.windows(2).position(|p| p[1] <= p[0]) {
        return Err(invalid!(
            "wavelengths must be strictly increasing, but {} at index {} is followed by {}",
            wavelengths[i],
            i,
            wavelengths[i + 1]
        ));
    }
    Ok(())
}

/// True when the spacing is constant to a relative 1e-9 (tabulated grids written in decimal).
pub fn is_uniform(wavelengths: &[f64]) -> bool {
    if wavelengths.len() < 2 {
        return true;
    }
    let step = (wavelengths[wavelengths.len() - 1] - wavelengths[0]) / (wavelengths.len() - 1) as f64;
    wavelengths.windows(2).all(|p| ((p[1] - p[0]) - step).abs() <= 1e-9 * step.abs().max(1e-300))
}

/// `count` evenly spaced wavelengths from `start` to `end` inclusive with `step`.
pub fn grid(start: f64, end: f64, step: f64) -> Result<Vec<f64>> {
    if !(start.is_finite() && end.is_finite() && step.is_finite()) || step <= 0.0 || end < start {
        return Err(invalid!("a wavelength grid needs finite start <= end and step > 0, got ({start}, {end}, {step})"));
    }
    let count = ((end - start) / step + 1e-9).floor() as usize + 1;
    if count > 10_000_000 {
        return Err(invalid!("grid ({start}, {end}, {step}) has {count} wavelengths; at most 10^7 are allowed"));
    }
    Ok((0..count).map(|i| start + step * i as f64).collect())
}

/// Sprague boundary extension (CIE 167:2005, Table 1): two extra points before the data from its
/// first six, two after from its last six. Rows: r(-2), r(-1), r(n), r(n+1); all over 209.
const SPRAGUE_EDGE: [[f64; 6]; 4] = [
    [884.0, -1960.0, 3033.0, -2648.0, 1080.0, -180.0],
    [508.0, -540.0, 488.0, -367.0, 144.0, -24.0],
    [-24.0, 144.0, -367.0, 488.0, -540.0, 508.0],
    [-180.0, 1080.0, -2648.0, 3033.0, -1960.0, 884.0],
];

/// Sprague polynomial on [r0, r1] from r(-2)..r(3): row d holds the weights of t^d (over 24).
const SPRAGUE_POLY: [[f64; 6]; 6] = [
    [0.0, 0.0, 24.0, 0.0, 0.0, 0.0],
    [2.0, -16.0, 0.0, 16.0, -2.0, 0.0],
    [-1.0, 16.0, -30.0, 16.0, -1.0, 0.0],
    [-9.0, 39.0, -70.0, 66.0, -33.0, 7.0],
    [13.0, -64.0, 126.0, -124.0, 61.0, -12.0],
    [-5.0, 25.0, -50.0, 50.0, -25.0, 5.0],
];

/// One target wavelength as a weighted sum of source values.
#[derive(Clone, Debug)]
struct Stencil {
    start: usize,
    end: usize,
}

/// The cubic spline's precomputed parts: the Thomas-algorithm factors of the (not-a-knot) system
/// for the second derivatives, and each target's interval and position.
#[derive(Clone, Debug)]
struct SplinePlan {
    h: Vec<f64>,
    // Forward-eliminated tridiagonal system for M[1..n-1]: c' and the pivots.
    sub: Vec<f64>,
    c_prime: Vec<f64>,
    pivot: Vec<f64>,
    // Per target: interval index (or usize::MAX when outside), and x.
    targets: Vec<(usize, f64)>,
}

#[derive(Clone, Debug)]
enum Plan {
    Sparse { stencils: Vec<Stencil>, index: Vec<usize>, weight: Vec<f64> },
    Spline(Box<SplinePlan>),
}

/// A resampling from one wavelength grid to another, built once and applied to many rows.
#[derive(Clone, Debug)]
pub struct Resampler {
    source: Vec<f64>,
    target: Vec<f64>,
    extrapolation: Extrapolation,
    plan: Plan,
}

/// What resampling `source` at `target` by `method` needs: an increasing finite source with
/// enough points for the method (Sprague: 6, uniformly spaced; the cubic spline: 4) and finite
/// targets.
fn check_grids(source: &[f64], target: &[f64], method: Interpolation) -> Result<()> {
    validate_wavelengths(source)?;
    if let Some(w) = target.iter().find(|w| !w.is_finite()) {
        return Err(invalid!("target wavelength {w} is not finite"));
    }
    let n = source.len();
    match method {
        Interpolation::Sprague if n < 6 => {
            Err(invalid!("Sprague interpolation needs at least 6 points, got {n}; use \"linear\""))
        }
        Interpolation::Sprague if !is_uniform(source) => {
            Err(invalid!("Sprague interpolation needs uniformly spaced wavelengths; use \"cubic\" for irregular data"))
        }
        Interpolation::Cubic if n < 4 => {
            Err(invalid!("cubic spline interpolation needs at least 4 points, got {n}; use \"linear\""))
        }
        _ => Ok(()),
    }
}

impl Resampler {
    /// A resampling from `source` to `target` wavelengths; an error when `source` is not
    /// increasing and finite or has too few points for `method`.
    pub fn new(source: &[f64], target: &[f64], method: Interpolation, extrapolation: Extrapolation) -> Result<Self> {
        check_grids(source, target, method)?;
        let plan = match method {
            Interpolation::Sprague => sparse_plan(source, target, extrapolation, sprague_weights),
            Interpolation::Linear => sparse_plan(source, target, extrapolation, linear_weights),
            Interpolation::Cubic => Plan::Spline(Box::new(spline_plan(source, target))),
        };
        Ok(Resampler { source: source.to_vec(), target: target.to_vec(), extrapolation, plan })
    }

    /// The source wavelengths.
    pub fn source(&self) -> &[f64] {
        &self.source
    }

    /// The target wavelengths.
    pub fn target(&self) -> &[f64] {
        &self.target
    }

    /// Resamples one row of `source.len()` values into `dst` (`target.len()` values).
    pub fn apply_row(&self, src: &[f64], dst: &mut [f64]) {
        debug_assert_eq!(src.len(), self.source.len());
        debug_assert_eq!(dst.len(), self.target.len());
        match &self.plan {
            Plan::Sparse { stencils, index, weight } => {
                for (d, s) in dst.iter_mut().zip(stencils) {
                    *d = (s.start..s.end).map(|k| weight[k] * src[index[k]]).sum();
                }
            }
            Plan::Spline(p) => spline_apply(p, &self.source, self.extrapolation, src, dst),
        }
    }

    /// Resamples rows of `source.len()` values (row-major), in parallel when large.
    pub fn apply(&self, values: &[f64]) -> Vec<f64> {
        let (n, m) = (self.source.len(), self.target.len());
        let rows = values.len() / n;
        let mut out = vec![0.0; rows * m];
        for_each_row(values, n, &mut out, m, |src, dst| self.apply_row(src, dst));
        out
    }

    /// The transpose applied to `w` (one weight per target wavelength): the weights on the
    /// source values that give the same weighted sum, `Σ_k w_k·f(target_k) = Σ_j v_j·src_j`.
    pub fn transpose_apply(&self, w: &[f64]) -> Vec<f64> {
        let n = self.source.len();
        let mut out = vec![0.0; n];
        match &self.plan {
            Plan::Sparse { stencils, index, weight } => {
                for (wk, s) in w.iter().zip(stencils) {
                    for k in s.start..s.end {
                        out[index[k]] += wk * weight[k];
                    }
                }
            }
            Plan::Spline(_) => {
                // A spline's weights are global: apply the map to each unit vector.
                let mut unit = vec![0.0; n];
                let mut row = vec![0.0; self.target.len()];
                for j in 0..n {
                    unit[j] = 1.0;
                    self.apply_row(&unit, &mut row);
                    out[j] = row.iter().zip(w).map(|(a, b)| a * b).sum();
                    unit[j] = 0.0;
                }
            }
        }
        out
    }
}

/// Where `x` falls: `Inside(i, t)` for x in [src[i], src[i+1]) with t ∈ [0, 1), `Node(i)` at a
/// tabulated wavelength, or below/above the data.
enum Position {
    Node(usize),
    Inside(usize, f64),
    Below,
    Above,
}

fn locate(src: &[f64], x: f64) -> Position {
    locate_from(src, x, None)
}

/// `locate`, starting from the index a uniform grid's step puts `x` at (`uniform`: the first
/// wavelength and the step) and stepping to the exact place: the same answer as the binary
/// search, without its unpredictable branches (a sixth of a 10⁵-target plan).
#[inline]
fn locate_from(src: &[f64], x: f64, uniform: Option<(f64, f64)>) -> Position {
    let n = src.len();
    if x < src[0] {
        return Position::Below;
    }
    if x > src[n - 1] {
        return Position::Above;
    }
    // First index with src[i] > x.
    let i = match uniform {
        Some((start, step)) => {
            let mut i = (((x - start) / step) as usize + 1).min(n);
            while i < n && src[i] <= x {
                i += 1;
            }
            while i > 0 && src[i - 1] > x {
                i -= 1;
            }
            i
        }
        None => src.partition_point(|&w| w <= x),
    };
    if i > 0 && src[i - 1] == x {
        return Position::Node(i - 1);
    }
    let lo = i - 1;
    Position::Inside(lo, (x - src[lo]) / (src[lo + 1] - src[lo]))
}

/// The weights of a target inside an interval: (interval, position in it, terms to fill).
type WeightsFn = fn(&[f64], usize, f64, &mut Vec<(usize, f64)>);

/// The merged terms (source index, weight) of one target `x`: its interval's weights by
/// `inside`, a node's own value, the end values or nothing beyond the data.
fn stencil_terms(
    src: &[f64],
    x: f64,
    uniform: Option<(f64, f64)>,
    extrapolation: Extrapolation,
    inside: WeightsFn,
    terms: &mut Vec<(usize, f64)>,
    merged: &mut Vec<(usize, f64)>,
) {
    let n = src.len();
    terms.clear();
    merged.clear();
    match locate_from(src, x, uniform) {
        Position::Node(i) => terms.push((i, 1.0)),
        Position::Inside(i, t) => inside(src, i, t, terms),
        Position::Below if extrapolation == Extrapolation::Constant => terms.push((0, 1.0)),
        Position::Above if extrapolation == Extrapolation::Constant => terms.push((n - 1, 1.0)),
        _ => {}
    }
    // Terms name distinct source points unless a boundary-extended point was expanded (then
    // more than six): only those need merging.
    if terms.len() <= 6 {
        merged.extend_from_slice(terms);
    } else {
        for &(i, w) in terms.iter() {
            if let Some(k) = merged.iter().position(|&(j, _)| j == i) {
                merged[k].1 += w;
            } else {
                merged.push((i, w));
            }
        }
    }
}

fn sparse_plan(src: &[f64], target: &[f64], extrapolation: Extrapolation, inside: WeightsFn) -> Plan {
    let n = src.len();
    let uniform = (n >= 2 && is_uniform(src)).then(|| (src[0], src[1] - src[0]));
    let mut stencils = Vec::with_capacity(target.len());
    let mut index = Vec::with_capacity(6 * target.len());
    let mut weight = Vec::with_capacity(6 * target.len());
    let (mut terms, mut merged) = (Vec::new(), Vec::new());
    for &x in target {
        stencil_terms(src, x, uniform, extrapolation, inside, &mut terms, &mut merged);
        let start = index.len();
        index.extend(merged.iter().map(|&(i, _)| i));
        weight.extend(merged.iter().map(|&(_, w)| w));
        stencils.push(Stencil { start, end: index.len() });
    }
    Plan::Sparse { stencils, index, weight }
}

/// `rows` (row-major, `source.len()` values each) resampled at each of `targets` (any order,
/// repeats allowed), without building a plan: `out[t·rows + r]` is row r at target t, the same
/// values as `Resampler::new(source, targets, …).apply(rows)` for Sprague and linear
/// interpolation (the same weights summed in the same order); the cubic spline, whose weights
/// are global, goes through the `Resampler`. Targets are shared out among the threads.
pub fn resample_points(
    source: &[f64],
    rows: &[f64],
    targets: &[f64],
    method: Interpolation,
    extrapolation: Extrapolation,
) -> Result<Vec<f64>> {
    check_grids(source, targets, method)?;
    let n = source.len();
    let k = rows.len() / n;
    if rows.len() != k * n {
        return Err(invalid!("{} values are not whole rows of {n}", rows.len()));
    }
    let inside: WeightsFn = match method {
        Interpolation::Cubic => {
            let r = Resampler::new(source, targets, method, extrapolation)?;
            let by_row = r.apply(rows);
            let m = targets.len();
            return Ok((0..m * k).map(|j| by_row[(j % k) * m + j / k]).collect());
        }
        Interpolation::Sprague => sprague_weights,
        Interpolation::Linear => linear_weights,
    };
    let uniform = (n >= 2 && is_uniform(source)).then(|| (source[0], source[1] - source[0]));
    let mut out = crate::parallel::try_zeros(targets.len(), k, || "the resampled values".to_string())?;
    let sprague = method == Interpolation::Sprague;
    crate::parallel::for_each_chunk(targets, 1, &mut out, k, |ts, dst| {
        resample_run(source, rows, uniform, extrapolation, inside, sprague, ts, dst)
    });
    Ok(out)
}

crate::fastmath::avx2_twin! {
    /// `resample_points` of the targets `ts` into `dst` (a value for each of the source's rows
    /// a target). A Sprague target whose six points all lie on the grid (the usual case) takes
    /// its weights straight from the stencil and sums the same terms in the same order as the
    /// general path (so the same bits) without building the term lists; compiled for AVX2 or
    /// AVX-512 where the CPU has it, so that the stencil's six divisions are one or two
    /// vector divisions (the same bits: division is lane by lane).
    #[allow(clippy::too_many_arguments)]
    fn resample_run(
        source: &[f64],
        rows: &[f64],
        uniform: Option<(f64, f64)>,
        extrapolation: Extrapolation,
        inside: WeightsFn,
        sprague: bool,
        ts: &[f64],
        dst: &mut [f64],
    ) {
        let n = source.len();
        let k = rows.len() / n;
        let (mut terms, mut merged) = (Vec::with_capacity(42), Vec::with_capacity(12));
        let mut general = |x: f64, d: &mut [f64]| {
            stencil_terms(source, x, uniform, extrapolation, inside, &mut terms, &mut merged);
            for (r, v) in d.iter_mut().enumerate() {
                let row = &rows[r * n..(r + 1) * n];
                *v = merged.iter().map(|&(i, w)| w * row[i]).sum();
            }
        };
        let mut targets = ts.chunks_exact(STENCIL_LANES);
        let mut outputs = dst.chunks_exact_mut(STENCIL_LANES * k);
        for (xs, ds) in (&mut targets).zip(&mut outputs) {
            // Eight targets at a time: their intervals, then their stencils side by side (the
            // same operations lane by lane, so that the divisions are vector divisions); a
            // target that is not inside the grid's interior takes the general path.
            let (mut interval, mut position, mut interior) = ([0usize; STENCIL_LANES], [0.0; STENCIL_LANES], 0u32);
            if sprague {
                for (l, &x) in xs.iter().enumerate() {
                    if let Position::Inside(i, t) = locate_from(source, x, uniform) {
                        if i >= 2 && i + 3 < n {
                            (interval[l], position[l]) = (i, t);
                            interior |= 1 << l;
                        }
                    }
                }
            }
            if interior == 0 {
                // (Without the stencils: the loop below would handle these lanes too, but
                // computing them anyway cost 5 % of a mesopic-like call.)
                for (&x, d) in xs.iter().zip(ds.chunks_exact_mut(k)) {
                    general(x, d);
                }
                continue;
            }
            let w = sprague_stencils(position);
            for (l, d) in ds.chunks_exact_mut(k).enumerate() {
                if interior & (1 << l) == 0 {
                    general(xs[l], d);
                    continue;
                }
                let i = interval[l];
                for (r, v) in d.iter_mut().enumerate() {
                    let row = &rows[r * n + i - 2..r * n + i + 4];
                    *v = w.iter().zip(row).map(|(w, y)| w[l] * y).sum();
                }
            }
        }
        for (&x, d) in targets.remainder().iter().zip(outputs.into_remainder().chunks_exact_mut(k)) {
            general(x, d);
        }
    }
}

/// Targets a step of `resample_run`'s Sprague stencils.
const STENCIL_LANES: usize = 8;

/// The Sprague weights of the six points i − 2 … i + 3 around positions t of their intervals,
/// weight j of lane l at `[j][l]`, written across the lanes so that they vectorise (each lane
/// the same operations in the same order, so the same bits whatever the lane count).
#[inline(always)]
fn sprague_stencils<const L: usize>(t: [f64; L]) -> [[f64; L]; 6] {
    let mut powers = [[1.0; L]; 6];
    for (l, &t) in t.iter().enumerate() {
        powers[1][l] = t;
        powers[2][l] = t * t;
        powers[3][l] = t * t * t;
        powers[4][l] = t * t * t * t;
        powers[5][l] = t * t * t * t * t;
    }
    // Sums from `Iterator::sum`'s first value (its identity), as the weights were first written.
    let start: f64 = std::iter::empty::<f64>().sum();
    // (Loops, not `array::from_fn`: its closure was compiled apart, without the caller's
    // AVX-512, and called.)
    let mut w = [[start; L]; 6];
    for (j, w) in w.iter_mut().enumerate() {
        for (d, p) in powers.iter().enumerate() {
            for (s, p) in w.iter_mut().zip(p) {
                *s += SPRAGUE_POLY[d][j] * p;
            }
        }
        for s in w.iter_mut() {
            *s /= 24.0;
        }
    }
    w
}

fn linear_weights(_src: &[f64], i: usize, t: f64, terms: &mut Vec<(usize, f64)>) {
    terms.push((i, 1.0 - t));
    terms.push((i + 1, t));
}

/// The Sprague weights of the six points i − 2 … i + 3 around position t of interval i.
#[inline(always)]
fn sprague_stencil(t: f64) -> [f64; 6] {
    sprague_stencils([t]).map(|[w]| w)
}

fn sprague_weights(src: &[f64], i: usize, t: f64, terms: &mut Vec<(usize, f64)>) {
    let n = src.len() as isize;
    for (offset, w) in (-2isize..=3).zip(sprague_stencil(t)) {
        let k = i as isize + offset;
        if k >= 0 && k < n {
            terms.push((k as usize, w));
        } else {
            // A boundary-extended point: itself a combination of six real ones.
            let (row, base) = match k {
                -2 => (0, 0),
                -1 => (1, 0),
                _ if k == n => (2, n as usize - 6),
                _ => (3, n as usize - 6),
            };
            for (c, coef) in SPRAGUE_EDGE[row].iter().enumerate() {
                terms.push((base + c, w * coef / 209.0));
            }
        }
    }
}

fn spline_plan(src: &[f64], target: &[f64]) -> SplinePlan {
    let n = src.len();
    let h: Vec<f64> = src.windows(2).map(|p| p[1] - p[0]).collect();
    // Unknowns M[1..=n-2]; M[0] and M[n-1] follow from the not-a-knot conditions.
    let s = n - 2;
    let mut sub = vec![0.0; s];
    let mut diag = vec![0.0; s];
    let mut sup = vec![0.0; s];
    for r in 0..s {
        let i = r + 1;
        sub[r] = h[i - 1];
        diag[r] = 2.0 * (h[i - 1] + h[i]);
        sup[r] = h[i];
    }
    // Left: M0 = M1·(1 + h0/h1) − M2·h0/h1, folded into row 1.
    diag[0] += h[0] + h[0] * h[0] / h[1];
    sup[0] -= h[0] * h[0] / h[1];
    sub[0] = 0.0;
    // Right: M[n-1] = M[n-2]·(1 + h[n-2]/h[n-3]) − M[n-3]·h[n-2]/h[n-3], folded into row n-2.
    let (ha, hb) = (h[n - 3], h[n - 2]);
    diag[s - 1] += hb + hb * hb / ha;
    if s > 1 {
        sub[s - 1] -= hb * hb / ha;
    }
    sup[s - 1] = 0.0;
    // For n = 4 the two folds touch both rows of a 2×2 system; handled by the code above since
    // row 0 and row s-1 are distinct. For s == 1 (n = 3) cubic is refused earlier.
    let mut c_prime = vec![0.0; s];
    let mut pivot = vec![0.0; s];
    pivot[0] = diag[0];
    c_prime[0] = sup[0] / pivot[0];
    for r in 1..s {
        pivot[r] = diag[r] - sub[r] * c_prime[r - 1];
        c_prime[r] = sup[r] / pivot[r];
    }
    let targets = target
        .iter()
        .map(|&x| match locate(src, x) {
            Position::Node(i) => (i.min(n - 2), x),
            Position::Inside(i, _) => (i, x),
            Position::Below | Position::Above => (usize::MAX, x),
        })
        .collect();
    SplinePlan { h, sub, c_prime, pivot, targets }
}

fn spline_apply(p: &SplinePlan, src: &[f64], extrapolation: Extrapolation, y: &[f64], dst: &mut [f64]) {
    let n = src.len();
    let s = n - 2;
    let h = &p.h;
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    let mut m = vec![0.0; n];
    // Forward sweep on the right-hand side, then back substitution.
    let mut rhs = vec![0.0; s];
    for r in 0..s {
        let b = 6.0 * (d[r + 1] - d[r]);
        rhs[r] = if r == 0 { b / p.pivot[0] } else { (b - p.sub[r] * rhs[r - 1]) / p.pivot[r] };
    }
    for r in (0..s).rev() {
        m[r + 1] = if r == s - 1 { rhs[r] } else { rhs[r] - p.c_prime[r] * m[r + 2] };
    }
    m[0] = m[1] + h[0] * (m[1] - m[2]) / h[1];
    m[n - 1] = m[n - 2] + h[n - 2] * (m[n - 2] - m[n - 3]) / h[n - 3];
    for (out, &(i, x)) in dst.iter_mut().zip(&p.targets) {
        *out = if i == usize::MAX {
            match extrapolation {
                Extrapolation::Zero => 0.0,
                Extrapolation::Constant if x < src[0] => y[0],
                Extrapolation::Constant => y[n - 1],
            }
        } else if x == src[i] {
            y[i]
        } else if x == src[i + 1] {
            y[i + 1]
        } else {
            let hi = h[i];
            let a = (src[i + 1] - x) / hi;
            let b = (x - src[i]) / hi;
            a * y[i] + b * y[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * hi * hi / 6.0
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locating_from_the_step_is_the_binary_search() {
        let same = |a: Position, b: Position| match (a, b) {
            (Position::Node(i), Position::Node(j)) => i == j,
            (Position::Inside(i, t), Position::Inside(j, u)) => i == j && t.to_bits() == u.to_bits(),
            (Position::Below, Position::Below) | (Position::Above, Position::Above) => true,
            _ => false,
        };
        let uniform: Vec<f64> = (0..471).map(|i| 360.0 + i as f64).collect();
        let fifth: Vec<f64> = (0..85).map(|i| 360.0 + 5.0 * i as f64).collect();
        for src in [&uniform, &fifth] {
            let hint = Some((src[0], src[1] - src[0]));
            for k in 0..20_000 {
                let x = 350.0 + 0.024_7 * k as f64;
                assert!(same(locate_from(src, x, hint), locate(src, x)), "{x}");
            }
            for &x in src.iter() {
                assert!(same(locate_from(src, x, hint), locate(src, x)), "{x}");
            }
        }
        // A wrong hint only costs steps.
        assert!(same(locate_from(&fifth, 512.5, Some((0.0, 1.0))), locate(&fifth, 512.5)));
    }

    fn resample(src: &[f64], y: &[f64], target: &[f64], method: Interpolation) -> Vec<f64> {
        Resampler::new(src, target, method, Extrapolation::Constant).unwrap().apply(y)
    }

    #[test]
    fn every_method_reproduces_the_nodes() {
        let src: Vec<f64> = (0..10).map(|i| 400.0 + 10.0 * i as f64).collect();
        let y: Vec<f64> = src.iter().map(|w| (w / 37.0).sin()).collect();
        for method in [Interpolation::Sprague, Interpolation::Cubic, Interpolation::Linear] {
            assert_eq!(resample(&src, &y, &src, method), y, "{method:?}");
        }
    }

    #[test]
    fn points_give_the_resamplers_bits() {
        let src: Vec<f64> = (0..40).map(|i| 380.0 + 10.0 * i as f64).collect();
        let rows: Vec<f64> = (0..80).map(|i| ((i * 37 % 23) as f64).sin() + 2.0).collect();
        let mut targets: Vec<f64> =
            vec![370.0, 380.0, 381.3, 385.0, 395.5, 400.0, 512.25, 765.0, 771.0, 775.0, 770.0, 800.0, 383.0];
        // Runs of eight targets inside the grid's interior (resample_run's stencils side by
        // side), one with a node among them, and a tail.
        targets.extend((0..37).map(|i| 401.0 + 9.37 * i as f64));
        targets[20] = 430.0;
        for method in [Interpolation::Sprague, Interpolation::Linear, Interpolation::Cubic] {
            for ext in [Extrapolation::Constant, Extrapolation::Zero] {
                let p = resample_points(&src, &rows, &targets, method, ext).unwrap();
                let mut sorted = targets.clone();
                sorted.sort_by(f64::total_cmp);
                let r = Resampler::new(&src, &sorted, method, ext).unwrap().apply(&rows);
                for (t, &x) in targets.iter().enumerate() {
                    let j = sorted.iter().position(|&y| y == x).unwrap();
                    for row in 0..2 {
                        assert_eq!(
                            p[t * 2 + row].to_bits(),
                            r[row * sorted.len() + j].to_bits(),
                            "{method:?} {ext:?} {x}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn sprague_and_spline_are_exact_for_cubics() {
        // A polynomial of degree ≤ 3 is reproduced exactly by both: the not-a-knot spline of a
        // cubic is the cubic, and Sprague's quintic takes 4th-order derivative estimates from
        // six real points. (CIE 167's boundary extension is exact only for linear data, so the
        // two end intervals at each side are left out for Sprague.)
        let f = |w: f64| 0.3 + 0.01 * (w - 500.0) - 2e-5 * (w - 500.0).powi(2) + 3e-8 * (w - 500.0).powi(3);
        let src: Vec<f64> = (0..17).map(|i| 380.0 + 25.0 * i as f64).collect();
        let y: Vec<f64> = src.iter().map(|&w| f(w)).collect();
        let target: Vec<f64> = (380..=780).map(|w| w as f64 + 0.5).filter(|&w| w <= 780.0).collect();
        for method in [Interpolation::Sprague, Interpolation::Cubic] {
            let out = resample(&src, &y, &target, method);
            for (w, v) in target.iter().zip(out) {
                if method == Interpolation::Sprague && !(430.0..730.0).contains(w) {
                    continue;
                }
                assert!((v - f(*w)).abs() < 1e-12, "{method:?} at {w}: {v} vs {}", f(*w));
            }
        }
    }

    #[test]
    fn extrapolation_is_constant_or_zero() {
        let src = [500.0, 510.0, 520.0, 530.0];
        let y = [1.0, 2.0, 3.0, 5.0];
        let target = [490.0, 540.0];
        let c = Resampler::new(&src, &target, Interpolation::Linear, Extrapolation::Constant).unwrap();
        assert_eq!(c.apply(&y), vec![1.0, 5.0]);
        let z = Resampler::new(&src, &target, Interpolation::Cubic, Extrapolation::Zero).unwrap();
        assert_eq!(z.apply(&y), vec![0.0, 0.0]);
    }

    #[test]
    fn transpose_matches_the_forward_map() {
        let src: Vec<f64> = vec![400.0, 415.0, 423.0, 450.0, 470.0, 500.0, 520.0];
        let target: Vec<f64> = (390..=530).step_by(3).map(|w| w as f64).collect();
        let y: Vec<f64> = src.iter().map(|w| (w / 20.0).cos()).collect();
        let w: Vec<f64> = target.iter().map(|t| 1.0 + t / 1000.0).collect();
        for method in [Interpolation::Cubic, Interpolation::Linear] {
            let r = Resampler::new(&src, &target, method, Extrapolation::Constant).unwrap();
            let forward: f64 = r.apply(&y).iter().zip(&w).map(|(a, b)| a * b).sum();
            let back: f64 = r.transpose_apply(&w).iter().zip(&y).map(|(a, b)| a * b).sum();
            assert!((forward - back).abs() < 1e-10);
        }
    }

    #[test]
    fn bad_grids_are_refused() {
        assert!(validate_wavelengths(&[]).is_err());
        assert!(validate_wavelengths(&[400.0, 400.0]).is_err());
        assert!(validate_wavelengths(&[400.0, f64::NAN]).is_err());
        let irregular = [400.0, 410.0, 430.0, 440.0, 450.0, 470.0];
        assert!(Resampler::new(&irregular, &[420.0], Interpolation::Sprague, Extrapolation::Zero).is_err());
        assert!(Resampler::new(&[1.0, 2.0, 3.0], &[1.5], Interpolation::Cubic, Extrapolation::Zero).is_err());
    }
}
