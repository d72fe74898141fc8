//! Colour correction of camera RGB from a chart: a matrix that maps each patch's camera RGB,
//! expanded into polynomial terms, onto its reference colour (XYZ or a linear RGB), fitted by
//! least squares — colour-science's `colour.characterisation` correction with its three
//! expansions and its term orders, so a fitted matrix is interchangeable with colour's:
//!
//! - Cheung, Westland, Connah & Ripamonti 2004, "A comparative study of the characterisation of
//!   colour cameras by means of neural networks and polynomial transforms" (Coloration
//!   Technology 120), the augmented matrices of 3 to 35 terms (Westland & Ripamonti 2004's
//!   table);
//! - Finlayson, Mackiewicz & Hurlbert 2015, "Color Correction Using Root-Polynomial
//!   Regression" (IEEE TIP 24(5)): polynomials of degree 1–4 or their root-polynomial forms,
//!   each term a k-th root of a degree-k monomial (signed), so the correction is exposure
//!   invariant: scaling the RGB scales the result;
//! - Vandermonde: each channel's powers down from `degree`, then a constant.
//!
//! The fit is the minimal-norm least-squares solution by the pseudo-inverse (singular values
//! below 1e-15·σ_max dropped, as numpy's `pinv`, which colour calls), so more terms than
//! patches still give colour's matrix. Fit once, then `apply` it to any number of pixels.

use crate::error::Result;
use crate::invalid;

/// The term counts Cheung et al. 2004 define.
pub const CHEUNG_2004_TERMS: [usize; 14] = [3, 4, 5, 7, 8, 10, 11, 14, 16, 17, 19, 20, 22, 35];

/// The largest Vandermonde degree taken (the terms grow as 3·degree + 1).
pub const MAX_VANDERMONDE_DEGREE: usize = 16;

/// The most terms any expansion has (Vandermonde at its largest degree).
pub const MAX_TERMS: usize = 3 * MAX_VANDERMONDE_DEGREE + 1;

/// How camera RGB is expanded before the matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expansion {
    /// Cheung et al. 2004's augmented matrix of `terms` terms (`CHEUNG_2004_TERMS`).
    Cheung2004 {
        /// The number of terms.
        terms: usize,
    },
    /// Finlayson et al. 2015's polynomial (`root = false`) or root-polynomial of `degree` 1–4.
    Finlayson2015 {
        /// The degree, 1–4.
        degree: usize,
        /// Root-polynomial terms (exposure invariant) rather than plain monomials.
        root: bool,
    },
    /// Each channel's powers from `degree` down to 1, then a constant: 3·degree + 1 terms.
    Vandermonde {
        /// The highest power, 0–`MAX_VANDERMONDE_DEGREE`.
        degree: usize,
    },
}

impl Expansion {
    /// Cheung et al. 2004's expansion of `terms` terms; an error naming the nearest defined
    /// count otherwise.
    pub fn cheung_2004(terms: usize) -> Result<Self> {
        if CHEUNG_2004_TERMS.contains(&terms) {
            return Ok(Expansion::Cheung2004 { terms });
        }
        let nearest = CHEUNG_2004_TERMS.iter().min_by_key(|t| t.abs_diff(terms)).expect("terms are listed");
        Err(invalid!(
            "Cheung et al. 2004 define augmented matrices of {} terms, not {terms}; the nearest is {nearest}",
            CHEUNG_2004_TERMS.map(|t| t.to_string()).join(", ")
        ))
    }

    /// Finlayson et al. 2015's expansion of `degree` 1–4, root-polynomial or not.
    pub fn finlayson_2015(degree: usize, root: bool) -> Result<Self> {
        if (1..=4).contains(&degree) {
            Ok(Expansion::Finlayson2015 { degree, root })
        } else {
            Err(invalid!("Finlayson et al. 2015 define expansions of degree 1, 2, 3 or 4, not {degree}"))
        }
    }

    /// The Vandermonde expansion of `degree` 0–`MAX_VANDERMONDE_DEGREE`.
    pub fn vandermonde(degree: usize) -> Result<Self> {
        if degree <= MAX_VANDERMONDE_DEGREE {
            Ok(Expansion::Vandermonde { degree })
        } else {
            Err(invalid!("the Vandermonde expansion takes degrees 0–{MAX_VANDERMONDE_DEGREE}, not {degree}"))
        }
    }

    /// The expansions by name: "Cheung 2004" with `size` terms, "Finlayson 2015" or
    /// "Vandermonde" of degree `size` (`root` for Finlayson's root-polynomials).
    pub fn from_name(method: &str, size: usize, root: bool) -> Result<Self> {
        let names = ["Cheung 2004", "Finlayson 2015", "Vandermonde"];
        let method = crate::names::lookup(
            "colour correction method",
            method,
            &[(names[0], 0), (names[1], 1), (names[2], 2)],
            &names,
        )?;
        match method {
            0 => Self::cheung_2004(size),
            1 => Self::finlayson_2015(size, root),
            _ => Self::vandermonde(size),
        }
    }

    /// The number of terms one RGB expands into.
    pub fn terms(self) -> usize {
        match self {
            Expansion::Cheung2004 { terms } => terms,
            Expansion::Finlayson2015 { degree, root } => match (degree, root) {
                (1, _) => 3,
                (2, true) => 6,
                (2, false) => 9,
                (3, true) => 13,
                (3, false) => 19,
                (4, true) => 22,
                _ => 34,
            },
            Expansion::Vandermonde { degree } => 3 * degree + 1,
        }
    }

    /// The terms of `rgb` into `out` (`terms()` long), in colour-science's order.
    #[inline]
    pub fn expand(self, [r, g, b]: [f64; 3], out: &mut [f64]) {
        assert_eq!(out.len(), self.terms(), "Expansion::expand: one slot per term");
        match self {
            Expansion::Cheung2004 { terms } => cheung_2004(r, g, b, terms, &mut Terms { out, at: 0 }),
            Expansion::Finlayson2015 { degree, root: true } => {
                root_polynomial(r, g, b, degree, &mut Terms { out, at: 0 })
            }
            Expansion::Finlayson2015 { degree, root: false } => polynomial(r, g, b, degree, &mut Terms { out, at: 0 }),
            Expansion::Vandermonde { degree } => {
                // Powers by repeated multiplication, x·x·…·x, as numpy's `vander` makes them.
                let (mut pr, mut pg, mut pb) = (r, g, b);
                for slot in out[..3 * degree].chunks_exact_mut(3).rev() {
                    slot[0] = pr;
                    slot[1] = pg;
                    slot[2] = pb;
                    (pr, pg, pb) = (pr * r, pg * g, pb * b);
                }
                out[3 * degree] = 1.0;
            }
        }
    }
}

#[inline(always)]
fn cheung_2004<T: Channel>(r: T, g: T, b: T, terms: usize, t: &mut impl TermSink<T>) {
    let (rg, rb, gb, rgb) = (r * g, r * b, g * b, r * g * b);
    let (r2, g2, b2) = (r * r, g * g, b * b);
    let (r3, g3, b3) = (r2 * r, g2 * g, b2 * b);
    match terms {
        3 => t.extend([r, g, b]),
        4 => t.extend([r, g, b, T::ONE]),
        5 => t.extend([r, g, b, rgb, T::ONE]),
        7 => t.extend([r, g, b, rg, rb, gb, T::ONE]),
        8 => t.extend([r, g, b, rg, rb, gb, rgb, T::ONE]),
        10 => t.extend([r, g, b, rg, rb, gb, r2, g2, b2, T::ONE]),
        11 => t.extend([r, g, b, rg, rb, gb, r2, g2, b2, rgb, T::ONE]),
        14 => t.extend([r, g, b, rg, rb, gb, r2, g2, b2, rgb, r3, g3, b3, T::ONE]),
        16 => t.extend([r, g, b, rg, rb, gb, r2, g2, b2, rgb, r2 * g, g2 * b, b2 * r, r3, g3, b3]),
        17 => t.extend([r, g, b, rg, rb, gb, r2, g2, b2, rgb, r2 * g, g2 * b, b2 * r, r3, g3, b3, T::ONE]),
        19 => {
            t.extend([r, g, b, rg, rb, gb, r2, g2, b2, rgb, r2 * g, g2 * b, b2 * r, r2 * b, g2 * r, b2 * g, r3, g3, b3])
        }
        20 => t.extend([
            r,
            g,
            b,
            rg,
            rb,
            gb,
            r2,
            g2,
            b2,
            rgb,
            r2 * g,
            g2 * b,
            b2 * r,
            r2 * b,
            g2 * r,
            b2 * g,
            r3,
            g3,
            b3,
            T::ONE,
        ]),
        22 => t.extend([
            r,
            g,
            b,
            rg,
            rb,
            gb,
            r2,
            g2,
            b2,
            rgb,
            r2 * g,
            g2 * b,
            b2 * r,
            r2 * b,
            g2 * r,
            b2 * g,
            r3,
            g3,
            b3,
            r2 * gb,
            r * g2 * b,
            rg * b2,
        ]),
        _ => t.extend([
            r,
            g,
            b,
            rg,
            rb,
            gb,
            r2,
            g2,
            b2,
            rgb,
            r2 * g,
            g2 * b,
            b2 * r,
            r2 * b,
            g2 * r,
            b2 * g,
            r3,
            g3,
            b3,
            r3 * g,
            r3 * b,
            g3 * r,
            g3 * b,
            b3 * r,
            b3 * g,
            r2 * gb,
            r * g2 * b,
            rg * b2,
            r2 * g2,
            r2 * b2,
            g2 * b2,
            r2 * r2,
            g2 * g2,
            b2 * b2,
            T::ONE,
        ]),
    }
}

/// Signed root: sign(x)·|x|^(1/k) (colour-science's `spow`).
#[inline]
fn root(x: f64, k: i32) -> f64 {
    let a = x.abs();
    let m = match k {
        2 => a.sqrt(),
        // The library's cube root (within an ulp of libm's, a tenth of its time).
        3 => crate::fastmath::cbrt(a),
        _ => a.sqrt().sqrt(),
    };
    m.copysign(x)
}

/// Pixels a block of `ColourCorrection::apply_rows` holds: sixteen, so that a root-polynomial's
/// seven rows of cube roots are whole steps of the vector kernel (with eight, 56 values left
/// eight a block to its scalar tail: a third of Finlayson 2015's time at degree 3).
const LANES: usize = 16;

impl Expansion {
    /// The terms of `LANES` pixels (`rgb`: 3·LANES values) into `block` (one row of lanes per
    /// term): the root-polynomials as their monomials first, then each group of roots over
    /// the whole block (the cube roots by the library's vector kernel: the same bits as its
    /// scalar `cbrt`); every term as a product of the block's planes (`Plane`), lane by lane
    /// the scalar expansion's products (Cheung 2004's pixel by pixel).
    #[inline(always)]
    fn expand_block(self, rgb: &[f64], block: &mut [[f64; LANES]]) {
        let monomials = match self {
            Expansion::Finlayson2015 { degree, root: true } if degree >= 2 => Some(degree),
            _ => None,
        };
        if let Expansion::Vandermonde { degree } = self {
            // Straight into the block (see `LaneTerms`), each power from the last.
            for lane in 0..LANES {
                let (r, g, b) = (rgb[3 * lane], rgb[3 * lane + 1], rgb[3 * lane + 2]);
                let (mut pr, mut pg, mut pb) = (r, g, b);
                for k in (0..degree).rev() {
                    block[3 * k][lane] = pr;
                    block[3 * k + 1][lane] = pg;
                    block[3 * k + 2][lane] = pb;
                    (pr, pg, pb) = (pr * r, pg * g, pb * b);
                }
                block[3 * degree][lane] = 1.0;
            }
            return;
        }
        // Cheung 2004's terms pixel by pixel: as planes (its many arms' arrays of planes kept on
        // the stack) ten terms took 6.3–8.0 ns a pixel, against 4.2–5.5 so (one thread, in
        // cache, the builds alternated).
        if let Expansion::Cheung2004 { terms } = self {
            for lane in 0..LANES {
                let (r, g, b) = (rgb[3 * lane], rgb[3 * lane + 1], rgb[3 * lane + 2]);
                cheung_2004(r, g, b, terms, &mut LaneTerms { block: &mut *block, lane, at: 0 });
            }
            return;
        }
        // The block's channels as planes, each term then one vector expression over them.
        let [r, g, b]: [Plane; 3] = std::array::from_fn(|c| Plane(std::array::from_fn(|l| rgb[3 * l + c])));
        let sink = &mut PlaneRows { block: &mut *block, at: 0 };
        match self {
            Expansion::Cheung2004 { .. } => unreachable!("handled above"),
            Expansion::Finlayson2015 { degree, root: false } => polynomial(r, g, b, degree, sink),
            Expansion::Finlayson2015 { degree: 1, root: true } => sink.extend([r, g, b]),
            Expansion::Finlayson2015 { degree, root: true } => root_polynomial_monomials(r, g, b, degree, sink),
            Expansion::Vandermonde { .. } => unreachable!("handled above"),
        }
        if let Some(degree) = monomials {
            for row in &mut block[3..6] {
                row.iter_mut().for_each(|v| *v = v.abs().sqrt().copysign(*v));
            }
            if degree >= 3 {
                crate::fastmath::cbrt_in_place(block[6..13].as_flattened_mut());
            }
            if degree >= 4 {
                for row in &mut block[13..22] {
                    row.iter_mut().for_each(|v| *v = v.abs().sqrt().sqrt().copysign(*v));
                }
            }
        }
    }
}

/// The root-polynomial terms before their roots (each degree-k monomial of `root_polynomial`).
#[inline(always)]
fn root_polynomial_monomials<T: Channel>(r: T, g: T, b: T, degree: usize, t: &mut impl TermSink<T>) {
    t.extend([r, g, b, r * g, g * b, r * b]);
    if degree >= 3 {
        t.extend([r * g * g, g * b * b, r * b * b, g * r * r, b * g * g, b * r * r, r * g * b]);
    }
    if degree >= 4 {
        let (r3, g3, b3) = (r * r * r, g * g * g, b * b * b);
        t.extend([r3 * g, r3 * b, g3 * r, g3 * b, b3 * r, b3 * g, r * r * g * b, g * g * r * b, b * b * r * g]);
    }
}

/// What an expansion multiplies: one pixel's channel values, or a block's planes.
trait Channel: Copy + std::ops::Mul<Output = Self> {
    /// The constant term.
    const ONE: Self;
}

impl Channel for f64 {
    const ONE: f64 = 1.0;
}

/// One channel of a block's `LANES` pixels (lane l: pixel l), multiplied lane by lane: an
/// expansion's terms over a block as vector products, where pixel by pixel into the block's
/// rows they cost more than the rest of the block (scalar stores that the rows' vector loads
/// then wait on). With the blocks of sixteen, one thread, in cache, the builds alternated:
/// Finlayson 2015 at degree 3 17.5–20.5 → 8.0–9.2 ns a pixel, as polynomials 8.8–9.8 →
/// 5.2–6.2.
#[derive(Clone, Copy)]
struct Plane([f64; LANES]);

impl std::ops::Mul for Plane {
    type Output = Plane;
    #[inline(always)]
    fn mul(self, other: Plane) -> Plane {
        Plane(std::array::from_fn(|l| self.0[l] * other.0[l]))
    }
}

impl Channel for Plane {
    const ONE: Plane = Plane([1.0; LANES]);
}

/// Where an expansion writes its terms, one group after another (no allocation per pixel).
trait TermSink<T> {
    fn extend<const N: usize>(&mut self, values: [T; N]);
}

/// Terms into a slice (one pixel).
struct Terms<'a> {
    out: &'a mut [f64],
    at: usize,
}

impl TermSink<f64> for Terms<'_> {
    #[inline(always)]
    fn extend<const N: usize>(&mut self, values: [f64; N]) {
        self.out[self.at..self.at + N].copy_from_slice(&values);
        self.at += N;
    }
}

/// Terms into one lane of a block (term k of the pixel into `block[k][lane]`).
struct LaneTerms<'a> {
    block: &'a mut [[f64; LANES]],
    lane: usize,
    at: usize,
}

impl TermSink<f64> for LaneTerms<'_> {
    #[inline(always)]
    fn extend<const N: usize>(&mut self, values: [f64; N]) {
        for (row, v) in self.block[self.at..self.at + N].iter_mut().zip(values) {
            row[self.lane] = v;
        }
        self.at += N;
    }
}

/// A block's terms as its rows (term k into `block[k]`).
struct PlaneRows<'a> {
    block: &'a mut [[f64; LANES]],
    at: usize,
}

impl TermSink<Plane> for PlaneRows<'_> {
    #[inline(always)]
    fn extend<const N: usize>(&mut self, values: [Plane; N]) {
        for (row, v) in self.block[self.at..self.at + N].iter_mut().zip(values) {
            *row = v.0;
        }
        self.at += N;
    }
}

#[inline]
fn root_polynomial(r: f64, g: f64, b: f64, degree: usize, t: &mut impl TermSink<f64>) {
    t.extend([r, g, b]);
    if degree >= 2 {
        t.extend([root(r * g, 2), root(g * b, 2), root(r * b, 2)]);
    }
    if degree >= 3 {
        t.extend([
            root(r * g * g, 3),
            root(g * b * b, 3),
            root(r * b * b, 3),
            root(g * r * r, 3),
            root(b * g * g, 3),
            root(b * r * r, 3),
            root(r * g * b, 3),
        ]);
    }
    if degree >= 4 {
        let (r3, g3, b3) = (r * r * r, g * g * g, b * b * b);
        t.extend([
            root(r3 * g, 4),
            root(r3 * b, 4),
            root(g3 * r, 4),
            root(g3 * b, 4),
            root(b3 * r, 4),
            root(b3 * g, 4),
            root(r * r * g * b, 4),
            root(g * g * r * b, 4),
            root(b * b * r * g, 4),
        ]);
    }
}

#[inline(always)]
fn polynomial<T: Channel>(r: T, g: T, b: T, degree: usize, t: &mut impl TermSink<T>) {
    t.extend([r, g, b]);
    let (r2, g2, b2) = (r * r, g * g, b * b);
    if degree >= 2 {
        t.extend([r2, g2, b2, r * g, g * b, r * b]);
    }
    if degree >= 3 {
        t.extend([r2 * r, g2 * g, b2 * b, r * g2, g * b2, r * b2, g * r2, b * g2, b * r2, r * g * b]);
    }
    if degree >= 4 {
        t.extend([
            r2 * r2,
            g2 * g2,
            b2 * b2,
            r2 * r * g,
            r2 * r * b,
            g2 * g * r,
            g2 * g * b,
            b2 * b * r,
            b2 * b * g,
            r2 * g2,
            g2 * b2,
            r2 * b2,
            r2 * g * b,
            g2 * r * b,
            b2 * r * g,
        ]);
    }
}

/// A fitted colour correction: the expansion and its `3 × terms` matrix (row-major), which
/// maps the expanded camera RGB onto the reference colour.
#[derive(Clone, Debug, PartialEq)]
pub struct ColourCorrection {
    /// How each RGB is expanded.
    pub expansion: Expansion,
    /// The `3 × expansion.terms()` matrix, row-major (colour-science's CCM).
    pub matrix: Vec<f64>,
}

impl ColourCorrection {
    /// The least-squares correction taking the `test` colours (camera RGB of the patches) to the
    /// `reference` colours, one row each; an error when the counts differ, there are none, or
    /// a value is not finite (naming the row).
    pub fn fit(test: &[[f64; 3]], reference: &[[f64; 3]], expansion: Expansion) -> Result<Self> {
        if test.len() != reference.len() || test.is_empty() {
            return Err(invalid!(
                "the test and reference colours must be the same number of patches (at least one), got {} and {}",
                test.len(),
                reference.len()
            ));
        }
        for (what, rows) in [("test", test), ("reference", reference)] {
            if let Some(i) = rows.iter().position(|r| !r.iter().all(|v| v.is_finite())) {
                return Err(invalid!("the {what} colour of patch {i} is not finite: {:?}", rows[i]));
            }
        }
        let (n, t) = (test.len(), expansion.terms());
        let mut a = vec![0.0; n * t];
        for (row, rgb) in a.chunks_exact_mut(t).zip(test) {
            expansion.expand(*rgb, row);
        }
        if let Some(k) = a.iter().position(|v| !v.is_finite()) {
            return Err(invalid!("the expansion of test patch {} overflows: {:?}", k / t, test[k / t]));
        }
        let b: Vec<f64> = reference.iter().flatten().copied().collect();
        let x = crate::linalg::least_squares_pinv(&a, &b, n, t, 3, 1e-15)
            .ok_or_else(|| invalid!("the colour correction fit did not give finite values"))?;
        // X is terms × 3; the matrix is its transpose.
        let matrix = (0..3).flat_map(|c| (0..t).map(move |k| (k, c))).map(|(k, c)| x[k * 3 + c]).collect();
        Ok(ColourCorrection { expansion, matrix })
    }

    /// A correction from a known matrix (`3 × expansion.terms()`, row-major).
    pub fn new(expansion: Expansion, matrix: Vec<f64>) -> Result<Self> {
        if matrix.len() != 3 * expansion.terms() {
            return Err(invalid!(
                "the matrix of this expansion is 3 × {} ({} values), got {} values",
                expansion.terms(),
                3 * expansion.terms(),
                matrix.len()
            ));
        }
        Ok(ColourCorrection { expansion, matrix })
    }

    /// The corrected colour of one camera RGB (a NaN channel gives a NaN colour: every output
    /// mixes every term).
    #[inline]
    pub fn apply(&self, rgb: [f64; 3]) -> [f64; 3] {
        let mut out = [0.0; 3];
        self.apply_rows(&rgb, &mut out);
        out
    }

    /// `apply` on rows of RGB (`rgb` and `out` the same length, a multiple of 3). Sixteen
    /// pixels at a time (`LANES`): their terms side by side, so the three sums run across the
    /// pixels (vector lanes) instead of along one pixel's chain of additions.
    ///
    /// Compiled for AVX2 or AVX-512 where the CPU has it (plain arithmetic, never fused: the
    /// same bits). With the three sums side by side (`three_sums`): Cheung's 10 terms 5.4–6.2 →
    /// 3.9–4.3 ns a pixel on AMD Zen 5 (one thread, in cache, the two builds alternated).
    pub fn apply_rows(&self, rgb: &[f64], out: &mut [f64]) {
        assert_eq!(rgb.len(), out.len(), "ColourCorrection::apply_rows: one output per input value");
        apply_rows_vectorised(self, rgb, out);
    }

    #[inline(always)]
    fn apply_rows_body(&self, rgb: &[f64], out: &mut [f64]) {
        let t = self.expansion.terms();
        let mut block = [[0.0; LANES]; MAX_TERMS];
        let (m0, rest) = self.matrix.split_at(t);
        let (m1, m2) = rest.split_at(t);
        let mut inputs = rgb.chunks_exact(3 * LANES);
        let mut outputs = out.chunks_exact_mut(3 * LANES);
        for (x, o) in (&mut inputs).zip(&mut outputs) {
            self.expansion.expand_block(x, &mut block[..t]);
            let (a, b, c) = three_sums(m0, m1, m2, &block[..t]);
            for lane in 0..LANES {
                o[3 * lane..3 * lane + 3].copy_from_slice(&[a[lane], b[lane], c[lane]]);
            }
        }
        // The last pixels: padded with black to a block (so they take the same roots).
        let (x, o) = (inputs.remainder(), outputs.into_remainder());
        if !x.is_empty() {
            let mut padded = [0.0; 3 * LANES];
            padded[..x.len()].copy_from_slice(x);
            self.expansion.expand_block(&padded, &mut block[..t]);
            let (a, b, c) = three_sums(m0, m1, m2, &block[..t]);
            for (lane, px) in o.chunks_exact_mut(3).enumerate() {
                px.copy_from_slice(&[a[lane], b[lane], c[lane]]);
            }
        }
    }
}

/// The three outputs of a block of pixels, Σ m[k]·term[k] each in term order, side by side:
/// three independent chains of additions instead of one sum after another, whose chain of
/// additions bound it. A function, not a closure: a closure here was not inlined into the
/// AVX twins.
#[inline(always)]
fn three_sums(
    m0: &[f64],
    m1: &[f64],
    m2: &[f64],
    block: &[[f64; LANES]],
) -> ([f64; LANES], [f64; LANES], [f64; LANES]) {
    let (mut a, mut b, mut c) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    for (k, term) in block.iter().enumerate() {
        let (wa, wb, wc) = (m0[k], m1[k], m2[k]);
        for lane in 0..LANES {
            a[lane] += wa * term[lane];
            b[lane] += wb * term[lane];
            c[lane] += wc * term[lane];
        }
    }
    (a, b, c)
}

crate::fastmath::avx2_twin! {
    fn apply_rows_vectorised(c: &ColourCorrection, rgb: &[f64], out: &mut [f64]) {
        c.apply_rows_body(rgb, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn expansions() -> Vec<Expansion> {
        let mut all: Vec<Expansion> = CHEUNG_2004_TERMS.iter().map(|&t| Expansion::cheung_2004(t).unwrap()).collect();
        for d in 1..=4 {
            all.push(Expansion::finlayson_2015(d, true).unwrap());
            all.push(Expansion::finlayson_2015(d, false).unwrap());
        }
        all.extend((0..=5).map(|d| Expansion::vandermonde(d).unwrap()));
        all
    }

    /// Uniform numbers in [0, 1) from a linear congruential generator seeded with `seed`.
    fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// An independent construction: reference colours made from a known matrix on random
    /// patches are fitted back to that matrix, for every expansion with fewer terms than
    /// patches; the root-polynomial corrections scale with exposure (Finlayson 2015's point).
    #[test]
    fn known_corrections_are_recovered() {
        let mut next = uniform(7);
        let patches: Vec<[f64; 3]> = (0..60).map(|_| [next(), next(), next()]).collect();
        for e in expansions() {
            let t = e.terms();
            let truth = ColourCorrection::new(e, (0..3 * t).map(|_| next() - 0.5).collect()).unwrap();
            let reference: Vec<[f64; 3]> = patches.iter().map(|p| truth.apply(*p)).collect();
            let fitted = ColourCorrection::fit(&patches, &reference, e).unwrap();
            for (f, m) in fitted.matrix.iter().zip(&truth.matrix) {
                assert!((f - m).abs() < 1e-8, "{e:?}: {f} against {m}");
            }
        }
        for d in 1..=4 {
            let c = ColourCorrection::new(
                Expansion::finlayson_2015(d, true).unwrap(),
                vec![0.3; 3 * Expansion::finlayson_2015(d, true).unwrap().terms()],
            )
            .unwrap();
            let (a, b) = (c.apply([0.2, 0.5, 0.1]), c.apply([0.8, 2.0, 0.4]));
            for k in 0..3 {
                assert!((b[k] - 4.0 * a[k]).abs() < 1e-14, "degree {d}");
            }
        }
    }

    #[test]
    fn blocks_give_each_pixels_expansion_and_sums_bit_for_bit() {
        // The block path (planes of LANES pixels, the roots over whole rows, the three sums
        // across lanes) against the per-pixel `expand` and a plain sum in term order, for every
        // expansion, over whole blocks and a padded tail, with negative, zero, large and NaN
        // channels.
        let mut next = uniform(11);
        let mut rgb: Vec<f64> = (0..3 * (2 * LANES + 5)).map(|_| 2.4 * next() - 0.7).collect();
        rgb[4] = 0.0;
        rgb[9] = -0.0;
        rgb[13] = 1e150;
        rgb[20] = f64::NAN;
        for e in expansions() {
            let t = e.terms();
            let matrix: Vec<f64> = (0..3 * t).map(|_| 2.0 * next() - 1.0).collect();
            let c = ColourCorrection::new(e, matrix.clone()).unwrap();
            let mut out = vec![0.0; rgb.len()];
            c.apply_rows(&rgb, &mut out);
            let mut terms = vec![0.0; t];
            for (p, o) in rgb.chunks_exact(3).zip(out.chunks_exact(3)) {
                e.expand([p[0], p[1], p[2]], &mut terms);
                for (row, &got) in matrix.chunks_exact(t).zip(o) {
                    let want = row.iter().zip(&terms).fold(0.0, |s, (m, v)| s + m * v);
                    assert!(
                        got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                        "{e:?} {p:?}: {got} {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn refusals_and_terms() {
        assert!(Expansion::cheung_2004(6).unwrap_err().to_string().contains("the nearest is 5"));
        assert!(Expansion::finlayson_2015(5, true).is_err() && Expansion::vandermonde(17).is_err());
        assert_eq!(Expansion::finlayson_2015(4, false).unwrap().terms(), 34);
        let e = Expansion::cheung_2004(3).unwrap();
        assert!(ColourCorrection::fit(&[[0.1, 0.2, 0.3]], &[], e).is_err());
        let err = ColourCorrection::fit(&[[0.1, 0.2, 0.3], [f64::NAN, 0.0, 0.0]], &[[0.0; 3]; 2], e).unwrap_err();
        assert!(err.to_string().contains("patch 1"), "{err}");
        let c = ColourCorrection::new(e, vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).unwrap();
        // A NaN channel makes the pixel's colour NaN (every output mixes every term), no other.
        assert!(c.apply([f64::NAN, 0.5, 0.25]).iter().all(|v| v.is_nan()));
        assert_eq!(c.apply([0.1, 0.5, 0.25]), [0.1, 0.5, 0.25]);
        for e in expansions() {
            let mut v = vec![0.0; e.terms()];
            e.expand([0.1, 0.2, 0.3], &mut v);
        }
    }
}
