//! x^p for one exponent p applied to many values (the transfer curves' powers: sRGB's 2.4,
//! BT.709's 0.45, DCDM's 2.6, …), by tables built once for p instead of e^(p·ln x).
//!
//! x = m·2^e with m in [1, 2), so x^p = m^p · 2^(p·e):
//! - m^p by a polynomial of degree 8 on one of sixteen segments [mⱼ, mⱼ + 1/16) of [1, 2) (m's
//!   leading four mantissa bits pick it), in u = 32·(m − mⱼ) ∈ [0, 2) (exact in floating
//!   point), its constant term libm's mⱼ^p. Each segment's polynomial is its Chebyshev
//!   interpolant (in s = u − 1 ∈ [−1, 1), then shifted) at eleven nodes (libm's `powf` there,
//!   less the segment's quadratic Taylor part, which is added back exactly; the sums
//!   compensated), truncated after degree 8; a segment whose two dropped terms exceed 2⁻⁵² of
//!   its smallest value (their rounding noise is a few tenths of that) makes the table
//!   refuse p (`FixedPower::new` is `None`, and the callers keep `fastmath::powf`): exponents
//!   above about 9 or below about −1.3 (ST 2084's m₂ = 78.84) need more terms. A table takes
//!   about 13 µs to build; up to 256 exponents' tables are kept (`FixedPower::shared`).
//! - 2^(p·e) for e in [−64, 63] as the product of two tabulated factors, 2^(p·8k) and
//!   2^(p·l) with e + 64 = 8k + l (each (2^n)^p from libm's `powf`, within half an ulp).
//!   Where |p·e| could leave the double's normal range the octaves are narrowed.
//! Values outside [2^e_min, 2^(e_max+1)) (zero, negatives, subnormals, the far octaves,
//! infinities, NaN) take `fastmath::powf` (+0 gives +0 for p > 0 without it).
//!
//! Accuracy: the polynomial's value within 3 ulp, then two roundings by the octave factors
//! and theirs: within 8 ulp of libm (tested over fifteen curve exponents, 2·10⁶ values each
//! spread over the tables' 128 octaves; at most 7 seen), against up to 2 + 3|p·ln x| ulp for
//! `fastmath::powf` (320 ulp for 2.4 at 2⁻⁶⁴). 1^p is exactly 1 (the first segment's
//! constant term is libm's 1^p). LLVM rewrites pow(2ⁿ, p) with a constant base as exp2(n·p),
//! n·p rounded: the tables' libm calls hide the base from it (`libm_pow`).
//!
//! Speed: on AVX-512 the coefficients of the sixteen segments sit in two registers each and a
//! `vpermi2pd` picks a lane's, as do the octave factors (`vpermpd`, `vpermi2pd`): some thirty
//! vector operations for eight values against about fifty for e^(p·ln x): 0.39 against 0.77
//! ns a value beyond a copy (one thread, in cache, AMD Zen 5). Without AVX-512 the same
//! operations run one value at a time (fused where the CPU has FMA; elsewhere `mul_add` is
//! the correctly rounded software fma: the same bits on every machine), which is slower than
//! the four-lane e^(p·ln x), so the curves (`powf_fixed`) keep `fastmath::powf` there.

use std::cell::Cell;
use std::sync::RwLock;

/// The polynomial's degree and its number of coefficients.
const DEGREE: usize = 8;
const TERMS: usize = DEGREE + 1;
/// Chebyshev nodes of the fit: two beyond the degree, whose coefficients bound the truncation.
const NODES: usize = DEGREE + 3;
/// The octave range the tables can cover: e in [−OCTAVE_BIAS, OCTAVE_BIAS − 1].
const OCTAVE_BIAS: i64 = 64;
/// |p|·(|e| + 8) kept below this, so that every factor and product stays a normal double.
const OCTAVE_LIMIT: f64 = 1000.0;
/// Below this |p|, e^(p·ln x) is the more accurate (within 2 + 3|p·ln x| ulp: 2–9 ulp over
/// [2⁻¹⁶, 1] for |p| = 0.25, against the tables' 8): PQ's m₁ and 1/m₂ stay with it.
const SMALLEST_EXPONENT: f64 = 0.25;
/// The distinct exponents whose tables are kept (about 1.3 KB each); beyond, a table is built
/// for the call and dropped.
const CACHED: usize = 256;

/// Values a block of the AVX-512 kernel (in the first-level cache).
#[cfg(target_arch = "x86_64")]
const BLOCK: usize = 512;

const MANTISSA: u64 = 0x000F_FFFF_FFFF_FFFF;
const SEGMENT: u64 = 0x000F_0000_0000_0000;
const ONE: u64 = 0x3FF0_0000_0000_0000;

/// The tables for x^p with one exponent p (see the module's notes).
#[derive(Clone, Debug)]
pub struct FixedPower {
    p: f64,
    /// coefficient k of segment j at `coefficients[k][j]` (constant term first).
    coefficients: [[f64; 16]; TERMS],
    /// 2^(p·(8k − 64)) for k = 0…15.
    octaves: [f64; 16],
    /// 2^(p·l) for l = 0…7.
    within_octave: [f64; 8],
    /// The fast range [low, high): 2^e_min and 2^(e_max + 1).
    low: f64,
    high: f64,
}

/// One exponent's tables as `FixedPower::shared` gives them: the process's (kept for its
/// life), or built for this caller when the cache is full.
#[derive(Debug)]
pub enum PowerTable {
    /// One of the tables kept for the process.
    Kept(&'static FixedPower),
    /// A table built for this caller.
    Built(Box<FixedPower>),
}

impl std::ops::Deref for PowerTable {
    type Target = FixedPower;
    fn deref(&self) -> &FixedPower {
        match self {
            PowerTable::Kept(t) => t,
            PowerTable::Built(t) => t,
        }
    }
}

/// libm's x^p. The base goes through `black_box`: LLVM rewrites pow(2ⁿ, p) with a constant
/// base as exp2(n·p), and n·p rounded makes (2⁵)^2.4 exactly 4096 (it is 1.4 ulp below).
#[inline]
fn libm_pow(x: f64, p: f64) -> f64 {
    std::hint::black_box(x).powf(p)
}

/// a + b as a sum and its rounding error (Knuth's TwoSum).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Σ terms, compensated (Neumaier): the Chebyshev constant term must be right to the last bit.
fn compensated_sum(terms: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut error) = (0.0, 0.0);
    for t in terms {
        let (s, e) = two_sum(sum, t);
        sum = s;
        error += e;
    }
    sum + error
}

/// Σ c[k]·u^k by Estrin's scheme, each multiply-add fused (the vector kernel's order).
#[inline(always)]
fn estrin(u: f64, c: [f64; TERMS]) -> f64 {
    let s = u;
    let s2 = s * s;
    let s4 = s2 * s2;
    let s8 = s4 * s4;
    let a0 = c[1].mul_add(s, c[0]);
    let a1 = c[3].mul_add(s, c[2]);
    let a2 = c[5].mul_add(s, c[4]);
    let a3 = c[7].mul_add(s, c[6]);
    let b0 = a1.mul_add(s2, a0);
    let b1 = a3.mul_add(s2, a2);
    c[8].mul_add(s8, b1.mul_add(s4, b0))
}

/// The coefficients of b(u − 1) from those of b(s) (a Taylor shift, the sums compensated).
fn shift_by_one(b: &[f64; TERMS]) -> [f64; TERMS] {
    let mut binomial = [[0.0f64; TERMS]; TERMS];
    for k in 0..TERMS {
        binomial[k][0] = 1.0;
        for i in 1..=k {
            binomial[k][i] = binomial[k - 1][i - 1] + if i < k { binomial[k - 1][i] } else { 0.0 };
        }
    }
    std::array::from_fn(|i| {
        compensated_sum((i..TERMS).rev().map(|k| {
            let sign = if (k - i) % 2 == 0 { 1.0 } else { -1.0 };
            sign * binomial[k][i] * b[k]
        }))
    })
}

/// The monomial coefficients of Σ c[k]·T_k(s) (T_k the Chebyshev polynomials), by the
/// recurrence T_{k+1} = 2s·T_k − T_{k−1} on the integer coefficient rows.
fn chebyshev_to_monomial(c: &[f64; TERMS]) -> [f64; TERMS] {
    let mut rows = [[0.0f64; TERMS]; TERMS];
    rows[0][0] = 1.0;
    rows[1][1] = 1.0;
    for k in 2..TERMS {
        for i in 0..TERMS {
            let up = if i > 0 { 2.0 * rows[k - 1][i - 1] } else { 0.0 };
            rows[k][i] = up - rows[k - 2][i];
        }
    }
    let mut b = [0.0; TERMS];
    for (i, bi) in b.iter_mut().enumerate() {
        *bi = compensated_sum((0..TERMS).rev().map(|k| c[k] * rows[k][i]));
    }
    b
}

/// The AVX-512 kernel's registers (coefficients, octave factors, range) loaded from `$table`,
/// and `$kernel`, x^p of eight values inside the range [`$low`, `$high`): shared by the in-place
/// power and the fused curve loop, each a function compiled for AVX-512F.
#[cfg(target_arch = "x86_64")]
macro_rules! avx512_kernel {
    ($table:expr, $kernel:ident, $low:ident, $high:ident) => {
        let c = &$table.coefficients;
        // SAFETY (every load): each array holds at least the sixteen or eight f64 loaded.
        let (lo, hi): ([__m512d; TERMS], [__m512d; TERMS]) = unsafe {
            (
                std::array::from_fn(|k| _mm512_loadu_pd(c[k].as_ptr())),
                std::array::from_fn(|k| _mm512_loadu_pd(c[k].as_ptr().add(8))),
            )
        };
        let (oct_lo, oct_hi, within) = unsafe {
            (
                _mm512_loadu_pd($table.octaves.as_ptr()),
                _mm512_loadu_pd($table.octaves.as_ptr().add(8)),
                _mm512_loadu_pd($table.within_octave.as_ptr()),
            )
        };
        let ($low, $high) = (_mm512_set1_pd($table.low), _mm512_set1_pd($table.high));
        let (mantissa, segment, one) =
            (_mm512_set1_epi64(MANTISSA as i64), _mm512_set1_epi64(SEGMENT as i64), _mm512_set1_epi64(ONE as i64));
        let bias = _mm512_set1_epi64(1023 - OCTAVE_BIAS);
        let scale = _mm512_set1_pd(32.0);
        let $kernel = |x: __m512d| -> __m512d {
            let bits = _mm512_castpd_si512(x);
            let j = _mm512_srli_epi64::<48>(bits);
            let octave = _mm512_sub_epi64(_mm512_srli_epi64::<52>(bits), bias);
            // (bits & mask) | one: ternary-logic table 0xEA.
            let m = _mm512_castsi512_pd(_mm512_ternarylogic_epi64::<0xEA>(bits, mantissa, one));
            let start = _mm512_castsi512_pd(_mm512_ternarylogic_epi64::<0xEA>(bits, segment, one));
            let s = _mm512_mul_pd(_mm512_sub_pd(m, start), scale);
            let k = |i: usize| _mm512_permutex2var_pd(lo[i], j, hi[i]);
            let s2 = _mm512_mul_pd(s, s);
            let s4 = _mm512_mul_pd(s2, s2);
            let s8 = _mm512_mul_pd(s4, s4);
            let a0 = _mm512_fmadd_pd(k(1), s, k(0));
            let a1 = _mm512_fmadd_pd(k(3), s, k(2));
            let a2 = _mm512_fmadd_pd(k(5), s, k(4));
            let a3 = _mm512_fmadd_pd(k(7), s, k(6));
            let b0 = _mm512_fmadd_pd(a1, s2, a0);
            let b1 = _mm512_fmadd_pd(a3, s2, a2);
            let polynomial = _mm512_fmadd_pd(k(8), s8, _mm512_fmadd_pd(b1, s4, b0));
            let within_factor = _mm512_permutexvar_pd(octave, within);
            let octave_factor = _mm512_permutex2var_pd(oct_lo, _mm512_srli_epi64::<3>(octave), oct_hi);
            _mm512_mul_pd(_mm512_mul_pd(polynomial, within_factor), octave_factor)
        };
    };
}

impl FixedPower {
    /// The tables for x^p, or `None` where a segment's polynomial would miss by more than
    /// 2⁻⁵² of its value (p above about 9 or below about −1.3; all of 0.25…9 fit, tested),
    /// where |p| < 0.25 (`fastmath::powf` is the more accurate there) or p is not finite.
    pub fn new(p: f64) -> Option<FixedPower> {
        if !p.is_finite() || p.abs() < SMALLEST_EXPONENT {
            return None;
        }
        let mut coefficients = [[0.0; 16]; TERMS];
        for j in 0..16 {
            let start = 1.0 + j as f64 / 16.0;
            // The segment's quadratic Taylor part, start^p·(1 + x·(p + q·x)) with
            // x = (s + 1)·w ≈ (m − start)/start, is taken out before the fit and added back
            // exactly: the Chebyshev sums then see values about 10⁻⁵ of the power's, so their own
            // roundings (and those of the nodes' T_k) stay far below an ulp of it.
            let a = libm_pow(start, p);
            let (w, q) = (1.0 / (32.0 * start), p * (p - 1.0) / 2.0);
            let taylor_rest = |s: f64| {
                let x = (s + 1.0) * w;
                a * x * (p + q * x)
            };
            let mut s = [0.0; NODES];
            let mut h = [0.0; NODES];
            for i in 0..NODES {
                s[i] = (std::f64::consts::PI * (i as f64 + 0.5) / NODES as f64).cos();
                // m = start + (s + 1)/32 is rarely a double: the power at the nearest double,
                // corrected to first order by the rest (m's rounding at 2⁻⁵² is 32 times
                // larger in s).
                let (shifted, shifted_error) = two_sum(s[i], 1.0);
                let offset = shifted / 32.0;
                let m = start + offset;
                let rest = (offset - (m - start)) + shifted_error / 32.0;
                let power = libm_pow(m, p);
                // power − a is exact (Sterbenz: the power is within a factor 2 of a).
                h[i] = ((power - a) - taylor_rest(s[i])) + power * (p * rest / m);
            }
            // Chebyshev coefficients by the discrete orthogonality at the nodes, T_k(sᵢ) by
            // the recurrence.
            let mut t = [[0.0; NODES]; NODES];
            for i in 0..NODES {
                t[0][i] = 1.0;
                t[1][i] = s[i];
                for k in 2..NODES {
                    t[k][i] = 2.0 * s[i] * t[k - 1][i] - t[k - 2][i];
                }
            }
            let mut c = [0.0; NODES];
            for k in 0..NODES {
                let sum = compensated_sum((0..NODES).map(|i| h[i] * t[k][i]));
                c[k] = sum * 2.0 / NODES as f64 * if k == 0 { 0.5 } else { 1.0 };
            }
            let smallest = a.min(libm_pow(start + 1.0 / 16.0, p));
            if !(c[DEGREE + 1].abs() + c[DEGREE + 2].abs() <= smallest * f64::EPSILON) {
                return None;
            }
            // The polynomial in u = s + 1 = 32·(m − start) ∈ [0, 2): its constant term is then
            // the value at the segment's start, exactly libm's start^p (so 1^p = 1).
            let b = shift_by_one(&chebyshev_to_monomial(&c[..TERMS].try_into().ok()?));
            // + a·(1 + p·w·u + q·w²·u²).
            coefficients[0][j] = a;
            coefficients[1][j] = b[1] + a * p * w;
            coefficients[2][j] = b[2] + a * q * w * w;
            for k in 3..TERMS {
                coefficients[k][j] = b[k];
            }
        }
        let reach = ((OCTAVE_LIMIT / p.abs()).floor() - 8.0).min(OCTAVE_BIAS as f64) as i64;
        let (e_min, e_max) = (-reach.min(OCTAVE_BIAS), reach.min(OCTAVE_BIAS - 1));
        if e_min > e_max {
            return None;
        }
        let power_of_two = |n: i64| libm_pow((2f64).powi(n as i32), p);
        Some(FixedPower {
            p,
            coefficients,
            octaves: std::array::from_fn(|k| {
                let n = 8 * k as i64 - OCTAVE_BIAS;
                if (e_min - 8..=e_max).contains(&n) {
                    power_of_two(n)
                } else {
                    1.0
                }
            }),
            within_octave: std::array::from_fn(|l| power_of_two(l as i64)),
            low: (2f64).powi(e_min as i32),
            high: (2f64).powi(e_max as i32 + 1),
        })
    }

    /// The table for p shared by every caller (built on first use; up to 256 exponents kept
    /// for the process, beyond that one built for the call), or `None` where
    /// `FixedPower::new` refuses p.
    ///
    /// Each thread remembers the last exponent it asked for, so that a curve's blocks (one
    /// lookup each, on every thread) touch no shared lock or reference count: with a lock and
    /// an `Arc` both threads' lookups bounced the same cache lines (1.6–3.6 % of a DCDM curve's
    /// samples at 10⁵ values, in `shared`).
    pub fn shared(p: f64) -> Option<PowerTable> {
        type Cache = RwLock<Vec<(u64, Option<&'static FixedPower>)>>;
        static CACHE: Cache = RwLock::new(Vec::new());
        thread_local! {
            static LAST: Cell<Option<(u64, Option<&'static FixedPower>)>> = const { Cell::new(None) };
        }
        let key = p.to_bits();
        if let Some((k, table)) = LAST.get() {
            if k == key {
                return table.map(PowerTable::Kept);
            }
        }
        let remember = |table: Option<&'static FixedPower>| {
            LAST.set(Some((key, table)));
            table.map(PowerTable::Kept)
        };
        if let Ok(cache) = CACHE.read() {
            if let Some(&(_, table)) = cache.iter().find(|(k, _)| *k == key) {
                return remember(table);
            }
        }
        let built = FixedPower::new(p);
        if let Ok(mut cache) = CACHE.write() {
            if let Some(&(_, table)) = cache.iter().find(|(k, _)| *k == key) {
                return remember(table);
            }
            if cache.len() < CACHED {
                // Kept for the process: at most CACHED tables of about 1.3 KB.
                let table = built.map(|t| &*Box::leak(Box::new(t)));
                cache.push((key, table));
                return remember(table);
            }
        }
        built.map(|t| PowerTable::Built(Box::new(t)))
    }

    /// The exponent.
    pub fn exponent(&self) -> f64 {
        self.p
    }

    /// x^p (see the module's notes on its accuracy).
    #[inline]
    pub fn pow(&self, x: f64) -> f64 {
        #[cfg(target_arch = "x86_64")]
        if super::vector_kernels() {
            // SAFETY: the CPU has FMA (checked just above).
            return unsafe { self.pow_fused(x) };
        }
        self.pow_portable(x)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma")]
    fn pow_fused(&self, x: f64) -> f64 {
        self.pow_portable(x)
    }

    #[inline(always)]
    fn pow_portable(&self, x: f64) -> f64 {
        if !(x >= self.low && x < self.high) {
            return self.outside(x);
        }
        let bits = x.to_bits();
        let j = ((bits >> 48) & 15) as usize;
        let octave = ((bits >> 52) as i64 - 1023 + OCTAVE_BIAS) as usize;
        let m = f64::from_bits((bits & MANTISSA) | ONE);
        let start = f64::from_bits((bits & SEGMENT) | ONE);
        let u = (m - start) * 32.0;
        let polynomial = estrin(u, std::array::from_fn(|k| self.coefficients[k][j]));
        polynomial * self.within_octave[octave & 7] * self.octaves[octave >> 3]
    }

    /// x^p where x is outside the tables' range.
    #[inline]
    fn outside(&self, x: f64) -> f64 {
        if x.to_bits() == 0 && self.p > 0.0 {
            0.0
        } else {
            super::powf(x, self.p)
        }
    }

    /// Every value replaced by its p-th power (`pow`, the same bits).
    pub fn pow_in_place(&self, values: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if super::wide::available() {
            // SAFETY: the CPU has AVX-512F (checked just above).
            unsafe { self.pow_in_place_avx512(values) };
            return;
        }
        #[cfg(target_arch = "x86_64")]
        if super::vector_kernels() {
            // SAFETY: the CPU has FMA (checked just above).
            unsafe { self.pow_in_place_fused(values) };
            return;
        }
        for v in values {
            *v = self.pow_portable(*v);
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma")]
    fn pow_in_place_fused(&self, values: &mut [f64]) {
        for v in values {
            *v = self.pow_portable(*v);
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,fma")]
    fn pow_in_place_avx512(&self, values: &mut [f64]) {
        use std::arch::x86_64::*;
        avx512_kernel!(self, kernel, low, high);
        // Lanes outside the tables keep their value in a block's first pass, which makes no
        // calls (so the tables stay in registers), and take `outside` in its second.
        let whole = values.len() - values.len() % 8;
        for block in values[..whole].chunks_mut(BLOCK) {
            let mut slow = [0u8; BLOCK / 8];
            for (chunk, slow) in block.chunks_exact_mut(8).zip(&mut slow) {
                // SAFETY: `chunk` holds exactly eight f64 (unaligned load and store).
                let x = unsafe { _mm512_loadu_pd(chunk.as_ptr()) };
                let fast = _mm512_cmp_pd_mask::<_CMP_GE_OQ>(x, low) & _mm512_cmp_pd_mask::<_CMP_LT_OQ>(x, high);
                unsafe { _mm512_storeu_pd(chunk.as_mut_ptr(), _mm512_mask_blend_pd(fast, x, kernel(x))) };
                *slow = !fast;
            }
            if slow.iter().any(|&m| m != 0) {
                for (chunk, &slow) in block.chunks_exact_mut(8).zip(&slow) {
                    for (i, v) in chunk.iter_mut().enumerate() {
                        if slow & (1 << i) != 0 {
                            *v = self.outside(*v);
                        }
                    }
                }
            }
        }
        for v in &mut values[whole..] {
            *v = self.pow_portable(*v);
        }
    }

    /// `out[i] = finish(x[i], arg(x[i])^p)`, the power by `pow` (the same bits as the three
    /// steps one after the other, as `fastmath::map_staged` runs them): on AVX-512 the three
    /// steps run together on 32 values at a time (`wide::fused8`), with no passes over a block
    /// in between.
    pub fn map_fused(&self, x: &[f64], out: &mut [f64], arg: impl Fn(f64) -> f64, finish: impl Fn(f64, f64) -> f64) {
        #[cfg(target_arch = "x86_64")]
        if super::wide::available() {
            // SAFETY: the CPU has AVX-512F (checked just above).
            unsafe { self.map_fused_avx512(x, out, arg, finish) };
            return;
        }
        for (o, &v) in out.iter_mut().zip(x) {
            *o = finish(v, self.pow(arg(v)));
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,fma")]
    fn map_fused_avx512(&self, x: &[f64], out: &mut [f64], arg: impl Fn(f64) -> f64, finish: impl Fn(f64, f64) -> f64) {
        use std::arch::x86_64::*;
        avx512_kernel!(self, kernel, low, high);
        let fast = |v| _mm512_cmp_pd_mask::<_CMP_GE_OQ>(v, low) & _mm512_cmp_pd_mask::<_CMP_LT_OQ>(v, high);
        super::wide::fused8(x, out, arg, kernel, fast, |a| self.pow_portable(a), finish);
    }
}

/// `out[i] = finish(x[i], powf_fixed(arg(x[i]), p))` (the same bits): with p's table the three
/// steps run together (`FixedPower::map_fused`), else as `fastmath::map_staged`'s passes. The
/// passes over a block between the steps were about a seventh of a curve's time (sRGB's
/// encoding, one thread, in cache, AMD Zen 5: 0.67 against 0.58 ns a value).
pub fn map_power_staged(
    x: &[f64],
    out: &mut [f64],
    arg: impl Fn(f64) -> f64,
    p: f64,
    finish: impl Fn(f64, f64) -> f64,
) {
    match table_for(p) {
        Some(table) => table.map_fused(x, out, arg, finish),
        None => super::map_staged(x, out, arg, |b: &mut [f64]| super::powf_in_place(b, p), finish),
    }
}

/// `map_power_staged` with `values` as both input and output: a block at a time through a
/// copy that stays in the first-level cache (the fused kernels read and write different
/// slices).
pub fn map_power_staged_in_place(
    values: &mut [f64],
    arg: impl Fn(f64) -> f64,
    p: f64,
    finish: impl Fn(f64, f64) -> f64,
) {
    let mut copy = [0.0; super::BLOCK];
    for block in values.chunks_mut(super::BLOCK) {
        let c = &mut copy[..block.len()];
        c.copy_from_slice(block);
        map_power_staged(c, block, &arg, p, &finish);
    }
}

/// The table `powf_fixed` uses for p: p's shared one where the CPU has AVX-512 (elsewhere the
/// tables' one-value-at-a-time loop takes 2.2 ns a value against 1.6 for the four-lane
/// e^(p·ln x) on AMD Zen 5, so `fastmath::powf` stays: the curves' bits then differ between
/// the two kinds of CPU by the two powers' few ulp).
fn table_for(p: f64) -> Option<PowerTable> {
    #[cfg(target_arch = "x86_64")]
    if super::wide::available() {
        return FixedPower::shared(p);
    }
    None
}

/// a^p through `p`'s table (`table_for`) where it has one, else `fastmath::powf`: for curves
/// whose exponent is a constant.
#[inline]
pub fn powf_fixed(a: f64, p: f64) -> f64 {
    match table_for(p) {
        Some(table) => table.pow(a),
        None => super::powf(a, p),
    }
}

/// Every value replaced by `powf_fixed(value, p)` (the same bits).
pub fn powf_fixed_in_place(values: &mut [f64], p: f64) {
    powf_fixed_kernel(p)(values)
}

/// `powf_fixed_in_place` with p's table looked up once, for a curve's blocks.
pub fn powf_fixed_kernel(p: f64) -> impl Fn(&mut [f64]) + Send + Sync {
    let table = table_for(p);
    move |values: &mut [f64]| match &table {
        Some(t) => t.pow_in_place(values),
        None => super::powf_in_place(values, p),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64).abs_diff(b.to_bits() as i64)
    }

    #[test]
    fn shared_tables_are_kept_once_and_remembered_by_each_thread() {
        let (a, b, c) = (FixedPower::shared(2.4), FixedPower::shared(1.0 / 2.4), FixedPower::shared(2.4));
        match (a, c) {
            (Some(PowerTable::Kept(x)), Some(PowerTable::Kept(y))) => assert!(std::ptr::eq(x, y)),
            other => panic!("2.4's table is kept: {other:?}"),
        }
        assert_eq!(b.map(|t| t.exponent()), Some(1.0 / 2.4));
        // A refused exponent is refused again, from the thread's memory too.
        assert!(FixedPower::shared(78.84).is_none() && FixedPower::shared(78.84).is_none());
        let there =
            std::thread::spawn(|| (FixedPower::shared(2.4).map(|t| t.pow(0.5)), FixedPower::shared(78.84).is_none()));
        assert_eq!(there.join().unwrap(), (Some(FixedPower::new(2.4).unwrap().pow(0.5)), true));
    }

    /// 2·10⁶ values log-uniform over the tables' whole range, both sides of 1.
    fn values(p: f64) -> Vec<f64> {
        let table = FixedPower::new(p).unwrap();
        let (a, b) = (table.low.ln(), table.high.ln());
        let mut s: u64 = 0x2545_F491_4F6C_DD1D;
        (0..2_000_000)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (a + (b - a) * ((s >> 11) as f64 / (1u64 << 53) as f64)).exp().min(table.high * (1.0 - 1e-16))
            })
            .collect()
    }

    /// The exponents of the transfer curves, lightness models and uniform spaces that use it.
    const EXPONENTS: [f64; 15] = [
        2.4,
        1.0 / 2.4,
        2.2,
        1.0 / 2.2,
        2.6,
        1.0 / 2.6,
        0.45,
        1.0 / 0.45,
        2.8,
        1.0 / 3.0,
        3.0,
        0.5,
        1.5,
        -1.2,
        16384.0 / 2610.0,
    ];

    #[test]
    fn within_eight_ulp_of_libm_for_every_curve_exponent() {
        // Reference: libm's pow (glibc: correctly rounded in nearly every case, < 1 ulp).
        let mut report = Vec::new();
        for p in EXPONENTS {
            let Some(table) = FixedPower::new(p) else {
                report.push(format!("p = {p}: no table"));
                continue;
            };
            let worst = values(p).into_iter().map(|x| ulps(table.pow(x), x.powf(p))).max().unwrap();
            if worst > 8 {
                report.push(format!("p = {p}: {worst} ulp"));
            }
        }
        assert!(report.is_empty(), "{report:?}");
    }

    #[test]
    fn exact_at_one_and_powers_of_two_within_an_ulp() {
        for p in EXPONENTS {
            let table = FixedPower::new(p).unwrap();
            assert_eq!(table.pow(1.0), 1.0, "p = {p}");
            for e in -60..60 {
                let x = (2f64).powi(e);
                assert!(ulps(table.pow(x), x.powf(p)) <= 2, "p = {p}, 2^{e}");
            }
        }
    }

    #[test]
    fn outside_the_tables_as_powf() {
        let table = FixedPower::new(2.4).unwrap();
        for x in [0.0, -0.0, -1.0, 5e-324, 1e-30, 1e30, f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            let (got, want) = (table.pow(x), super::super::powf(x, 2.4));
            assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()), "{x}: {got} {want}");
        }
    }

    #[test]
    fn fits_every_exponent_of_the_curves_range() {
        for i in 0..=875 {
            let p = 0.25 + i as f64 * 0.01;
            assert!(FixedPower::new(p).is_some(), "{p}");
        }
    }

    #[test]
    fn refuses_exponents_it_cannot_fit() {
        // ST 2084's m₂ = 2523/4096·128: its power changes too fast for sixteen segments.
        assert!(FixedPower::new(2523.0 / 4096.0 * 128.0).is_none());
        assert!(FixedPower::new(0.0).is_none());
        // ST 2084's m₁ and 1/m₂: small exponents, for which e^(p·ln x) is within 2–3 ulp.
        assert!(FixedPower::new(2610.0 / 16384.0).is_none());
        assert!(FixedPower::new(4096.0 / (2523.0 * 128.0)).is_none());
        assert!(FixedPower::new(f64::NAN).is_none());
        assert!(powf_fixed(0.5, 78.84375).to_bits() == super::super::powf(0.5, 78.84375).to_bits());
    }

    #[test]
    fn a_slice_gives_the_scalar_bits() {
        for p in EXPONENTS {
            let table = FixedPower::new(p).unwrap();
            let mut v: Vec<f64> = values(p).into_iter().take(100_003).collect();
            v.extend([0.0, -0.0, -2.0, 1e-300, 1e300, f64::NAN, f64::INFINITY, 1.0, 0.5]);
            let want: Vec<f64> = v.iter().map(|&x| table.pow(x)).collect();
            table.pow_in_place(&mut v);
            for (k, (a, b)) in v.iter().zip(&want).enumerate() {
                assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "p = {p}, {k}: {a} {b}");
            }
        }
    }

    #[test]
    fn portable_and_fused_agree() {
        // The portable path's mul_add is the correctly rounded fma: the same bits as FMA.
        let table = FixedPower::new(2.4).unwrap();
        for x in values(2.4).into_iter().take(10_000) {
            assert_eq!(table.pow_portable(x).to_bits(), table.pow(x).to_bits());
        }
    }

    #[test]
    fn the_fused_curve_loop_gives_the_steps_bits() {
        // sRGB's encoding shape: a branch on x, the power of |x|, the sign put back. Values of
        // every kind in every position of a group and a block (slow lanes among fast ones, a
        // tail shorter than a group), against the steps one value at a time.
        let finish = |x: f64, p: f64| if x.abs() <= 0.0031308 { 12.92 * x } else { (1.055 * p - 0.055).copysign(x) };
        let odd = [0.0, -0.0, -2.0, 1e-300, 5e-324, 1e300, f64::NAN, f64::INFINITY, -f64::INFINITY, 1.0, 0.5];
        for p in EXPONENTS {
            let table = FixedPower::new(p).unwrap();
            let mut x: Vec<f64> = values(p).into_iter().take(5_000).collect();
            for (k, &v) in odd.iter().enumerate() {
                x[k * 97 % 5_000] = v;
                x[(k * 389 + 13) % 5_000] = -v;
            }
            for n in [0, 1, 7, 31, 32, 33, 511, 512, 545, 5_000] {
                let mut out = vec![0.0; n];
                table.map_fused(&x[..n], &mut out, f64::abs, finish);
                for (k, (&o, &v)) in out.iter().zip(&x).enumerate() {
                    let want = finish(v, table.pow(v.abs()));
                    assert!(
                        o.to_bits() == want.to_bits() || (o.is_nan() && want.is_nan()),
                        "p = {p}, n = {n}, {k}: {o} {want}"
                    );
                }
            }
        }
    }
}
