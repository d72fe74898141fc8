//! Vectorised elementary functions for the elementwise colour-space kernels: the real cube
//! root, the natural logarithm, the exponential, the power and the two-argument arctangent,
//! each as a scalar function and an in-place slice kernel that runs four lanes at a time with
//! AVX2 and gives the same bits as the scalar function. The logarithm, exponential, power and
//! cube root slice kernels run eight lanes at a time where the CPU has AVX-512F (`wide`: the
//! same operations, so the same bits; 1.3–1.6× faster curves on AMD Zen 5).
//!
//! Same bits: the cube root, logarithm, exponential and power kernels need AVX2 and FMA (every
//! x86-64 CPU with AVX2 has FMA) and fuse each multiply-add; on such a CPU the scalar function
//! is the kernel's first lane, so a value and a slice of values agree. Elsewhere the scalar
//! and slice functions run the same formulas portably, each multiply-add rounded twice: a last
//! bit may differ between the two kinds of machine, both within the bounds below (tested
//! both ways). The arctangent kernel is unfused AVX2 and its scalar function the same
//! operations.
//!
//! The real cube root (CIELAB, CIELUV, CIE 1964 U*V*W*): glibc's `cbrt` costs about 19 ns a
//! value on the project machine, most of an XYZ → L*a*b* conversion. Here the root is first
//! estimated to about 5 bits by the classic bit-level trick (a third of the double's high word
//! plus a bias, as in Kahan's and FreeBSD msun's `cbrt`), then refined by three steps of
//! Halley's method for t³ = a (cubic convergence: 5 → 15 → 45 → more than 53 bits): the first
//! two with a single division (divisions are what the kernel waits on), the last in correction
//! form t + t·(a − t³)/(2t³ + a) so that its rounding stays within an ulp. Magnitudes outside
//! 10⁻⁶⁰…10⁵⁵ (where the two steps' intermediates would underflow or overflow), zero,
//! infinities and NaN take the standard library's root. Within 1 ulp of libm's `cbrt` (tested
//! over 4·10⁶ values spanning 10⁻³⁶…10³⁶, the mantissas of [1, 8) and the whole fast range).
//! AVX2: 1.7 ns a value (2.0 with three divisions and no FMA; single thread, in cache).

//! The natural logarithm (the camera log curves, ACEScc): x = 2^e·m with m in [√½, √2), then
//! ln m = 2 atanh s = 2s + 2s·z·p(z), s = (m − 1)/(m + 1), |s| ≤ 0.1716, z = s², p the minimax
//! polynomial of degree 6 for (atanh s/s − 1)/z (`scripts/fastmath_coefficients.py`), and
//! e·ln 2 added in two parts (ln 2's leading 32 bits times e is exact). Within 2 ulp of libm's
//! `ln` (tested as the cube root is); zero, negatives, subnormals, infinities and NaN take the
//! standard library's value.

//! The exponential: x = k·ln 2 + r with k the nearest integer to x/ln 2 (Cody–Waite, ln 2 in
//! the two parts above), |r| ≤ ln 2/2, e^r = 1 + r + r²·p(r) with p the minimax polynomial of
//! degree 9 for (e^r − 1 − r)/r², times 2^k put into the exponent bits. Within 1 ulp of libm's
//! `exp` for |x| ≤ 708; beyond, and for infinities and NaN, the standard library's value.
//!
//! The power a^p for a scalar exponent p: e^(p·ln a) for normal positive a; NaN for a finite
//! negative a and a finite exponent that is not an integer; the standard library's `powf` for
//! every other a (zero, negatives, subnormals, infinities, NaN) and for an infinite or NaN p. Its
//! relative error grows with |p·ln a| (the logarithm's error and the rounding of p·ln a are
//! multiplied by it): within 2 + 3|p·ln a| ulp of libm's `powf` (tested; for a ≥ 10⁻⁶ and
//! p ≤ 2.4 that is ≤ 102 ulp, 2·10⁻¹⁴ relative, far below any code value).
//! For a curve's constant exponent, `FixedPower` (`fastmath::power`) tabulates x^p once and
//! is twice as fast on AVX-512 and within 8 ulp everywhere in its range (`powf_fixed`).

//! The arctangent atan2(y, x): t = min(|x|, |y|)/max(|x|, |y|) in [0, 1], then
//! atan t = atan c + atan u with c = j/8 the nearest eighth (atan c tabulated to 106 bits, from
//! mpmath at 50 digits) and u = (t − c)/(1 + tc), |u| ≤ 1/16, by its Taylor series to u¹³/13;
//! then π/2 − θ when |y| > |x|, π − θ when x < 0 (π/2 and π in two parts), and y's sign.
//! Within 2 ulp of libm's `atan2` (tested); zeros on both sides, infinities and NaN take the
//! standard library's value. `hypot` is √(a² + b²) where a² + b² neither overflows nor loses
//! precision to underflow, else the standard library's.

//! Speed, per value on one thread in cache: the polynomials are summed in Estrin's order
//! (pairs, then pairs of pairs): the vector kernels were limited by Horner's dependency chain,
//! not by the issue width (four vectors a step gained nothing). ln 2.3 ns (Taylor, Horner) →
//! 1.95 (Estrin) → 1.17 (fused, minimax, reduced in the bits); exp 2.4 → 1.7 → 1.17; the
//! power 5.45 → 3.0 → 2.4 (its logarithms and exponentials in two passes a block). A
//! table-driven logarithm (glibc's design: 128 entries, three gathers a vector) took 2.05 ns:
//! Zen 3's gathers cost more than the division and series they replace. Curves built on these
//! run block by block (`map_ln`, 512 values, in the first-level cache) with their
//! glue compiled for AVX2, as are row kernels (`map_rows_into`, `avx2_twin!`): the glue is
//! plain arithmetic, which Rust never fuses, so its roundings are the plain build's.

use std::mem::MaybeUninit;

mod lanes;
mod power;
pub use power::{
    map_power_staged, map_power_staged_in_place, powf_fixed, powf_fixed_in_place, powf_fixed_kernel, FixedPower,
    PowerTable,
};
#[cfg(target_arch = "x86_64")]
pub(crate) mod wide;
pub(crate) use lanes::lanes_fn;
#[cfg(test)]
use lanes::Lanes;
pub(crate) use lanes::{map_lanes_staged, map_lanes_staged_in_place};

/// Added to a third of the high word: ≈ (1023 − 1023/3)·2²⁰, lowered so that the estimate's
/// relative error (≤ 3.2 %) is balanced over a binade.
const THIRD_BIAS: u32 = 715_094_163;

/// Where the refinement's intermediates (up to ≈ 243·a^(16/3) in `two_halley_steps`) neither
/// underflow nor overflow, with a margin.
const FAST_MIN: f64 = 1e-60;
const FAST_MAX: f64 = 1e55;

#[inline(always)]
fn estimate(a: f64) -> f64 {
    let hi = (a.to_bits() >> 32) as u32;
    f64::from_bits(((hi / 3 + THIRD_BIAS) as u64) << 32)
}

/// Two steps of Halley's method t → t(t³ + 2a)/(2t³ + a) with one division: with n, d the first
/// step's numerator and denominator (t₁ = tn/d), the second is
/// tn·((tn)³ + 2a·d³) / (d·(2(tn)³ + a·d³)). Divisions are what the kernel waits on.
#[inline(always)]
fn two_halley_steps(t: f64, a: f64) -> f64 {
    let t3 = t * t * t;
    let (n, d) = (2.0 * a + t3, 2.0 * t3 + a);
    let tn = t * n;
    let u = tn * tn * tn;
    let v = a * (d * d * d);
    tn * (2.0 * v + u) / (d * (2.0 * u + v))
}

/// The last Halley step in correction form, t + t(a − t³)/(2t³ + a), so that its rounding
/// stays within an ulp.
#[inline(always)]
fn halley_correction(t: f64, a: f64) -> f64 {
    let t3 = t * t * t;
    t + t * (a - t3) / (2.0 * t3 + a)
}

/// The real cube root of `x` (negative for negative `x`), within 1 ulp of libm's: the AVX2
/// kernel's lane where the CPU has AVX2 and FMA, else the same formula with each multiply-add
/// rounded twice (as `ln`).
#[inline]
pub fn cbrt(x: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        return unsafe { avx2::cbrt1(x) };
    }
    cbrt_portable(x)
}

/// `cbrt` without the vector unit.
#[inline]
fn cbrt_portable(x: f64) -> f64 {
    let a = x.abs();
    if !(FAST_MIN..FAST_MAX).contains(&a) {
        return x.cbrt();
    }
    halley_correction(two_halley_steps(estimate(a), a), a).copysign(x)
}

lanes_fn! {
    /// Every value replaced by its real cube root (`cbrt`, the same bits), four at a time where
    /// the CPU has AVX2 and FMA, in two passes a block (`map_lanes_staged`): the two Halley steps,
    /// then the correction (2.05–2.19 ns a value against 2.28–2.41 in one pass beside it, one
    /// thread, in cache).
    pub fn cbrt_in_place(values: &mut [f64]) {
        map_lanes_staged_in_place(values, |x| x.cbrt_start(), |x, t| x.cbrt_finish(t), cbrt);
    }
}

/// ln 2 in two parts: the first with its low 32 bits zero (so e·LN2_HI is exact for any
/// exponent e), the second the rest of the true ln 2 (not of the double LN_2: the exponential's
/// reduction needs ln 2 to more than 53 bits).
const LN2_HI: f64 = f64::from_bits(std::f64::consts::LN_2.to_bits() & 0xFFFF_FFFF_0000_0000);
const LN2_LO: f64 = 4.749_325_039_031_672_6e-7; // ln 2 (60 digits) − LN2_HI, rounded

/// The atanh series after its first term, (atanh s/s − 1)/z in z = s² for z ≤ ((√2 − 1)/(√2 + 1))²:
/// the minimax polynomial of degree 6 (constant term first), its error weighted by z below 2⁻⁵⁹
/// of ln m (`scripts/fastmath_coefficients.py`, mpmath at 60 digits; the Taylor series needs
/// degree 8 for the same).
const ATANH_SERIES: [f64; 7] = [
    0.333_333_333_333_336_7,
    0.199_999_999_997_073_38,
    0.142_857_143_711_938_1,
    0.111_110_992_865_922_62,
    0.090_917_821_630_598_37,
    0.076_570_252_760_563_56,
    0.073_979_748_502_914_29,
];

/// The bits of √½ rounded down (0x3FE6A09E667F3BCC), and what added to x's bits carries into the
/// exponent field exactly when x's mantissa is at least √2·(its binade's start).
const SQRT_HALF_BITS: u64 = 0x3FE6_A09E_667F_3BCC;
const REDUCTION_SHIFT: u64 = 0x3FF0_0000_0000_0000 - SQRT_HALF_BITS;

/// 2⁵² as a double: OR-ing a small integer into its mantissa and subtracting it converts the
/// integer to a double with bit operations only (AVX2 has no 64-bit integer conversion).
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// Σ ATANH_SERIES[k]·z^k by Estrin's scheme (pairs, then pairs of pairs): a third of Horner's
/// dependency chain, which is what limits the vector kernels (the AVX2 kernel performs the same
/// operations in the same order, each multiply-add fused).
#[inline(always)]
fn atanh_series(z: f64) -> f64 {
    let c = &ATANH_SERIES;
    let z2 = z * z;
    let z4 = z2 * z2;
    let (a0, a1, a2) = (c[1] * z + c[0], c[3] * z + c[2], c[5] * z + c[4]);
    let (b0, b1) = (a1 * z2 + a0, c[6] * z2 + a2);
    b1 * z4 + b0
}

/// The natural logarithm of `x`, within 2 ulp of libm's: the AVX2 kernel's lane where the CPU
/// has AVX2 and FMA (so that a value and a slice of values give the same bits), else the same
/// formula with each multiply-add rounded twice.
#[inline]
pub fn ln(x: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        return unsafe { avx2::ln1(x) };
    }
    ln_portable(x)
}

/// `ln` without the vector unit: every multiply-add rounded twice.
#[inline]
fn ln_portable(x: f64) -> f64 {
    if !(f64::MIN_POSITIVE..f64::INFINITY).contains(&x) {
        return x.ln();
    }
    // x = 2^e·m with m in [√½, √2), without a branch: shifted by 1 − √½ in the bits, x's
    // exponent field is e + 1023 and its mantissa field, shifted back, is m's.
    let shifted = x.to_bits() + REDUCTION_SHIFT;
    let m = f64::from_bits((shifted & 0x000F_FFFF_FFFF_FFFF) + SQRT_HALF_BITS);
    let e = f64::from_bits(TWO_52.to_bits() | (shifted >> 52)) - (TWO_52 + 1023.0);
    let s = (m - 1.0) / (m + 1.0);
    let z = s * s;
    let p = atanh_series(z);
    let two_s = s + s;
    e * LN2_HI + (two_s + (two_s * z * p + e * LN2_LO))
}

/// Whether the vector kernels run: AVX2 and FMA (every x86-64 CPU with AVX2 since 2013 has
/// FMA; one without takes the portable loops, which give its scalar functions' bits).
#[cfg(target_arch = "x86_64")]
#[inline]
fn vector_kernels() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

/// Every value replaced by its natural logarithm (`ln`, the same bits), four at a time where
/// the CPU has AVX2 and FMA.
pub fn ln_in_place(values: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX-512F (checked just above).
        unsafe { wide::ln_in_place(values) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        unsafe { avx2::ln_in_place(values) };
        return;
    }
    for v in values {
        *v = ln_portable(*v);
    }
}

/// Values per block of the fused maps: the block's temporaries stay in the first-level cache.
pub const BLOCK: usize = 512;

/// Defines a function twice, as written and compiled for AVX2 (only AVX2, no fused
/// multiply-adds: every operation rounds as in the plain build, so the two give the same bits),
/// and calls the second where the CPU has AVX2: for kernels whose loops of plain arithmetic the
/// compiler vectorises four lanes wide. Arguments are plain names with their types; no return
/// value.
macro_rules! avx2_twin {
    ($(#[$meta:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $body:block) => {
        $(#[$meta])*
        $vis fn $name($($arg: $ty),*) {
            #[inline(always)]
            fn body($($arg: $ty),*) $body
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            fn avx2($($arg: $ty),*) {
                body($($arg),*)
            }
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f,avx2")]
            fn avx512($($arg: $ty),*) {
                body($($arg),*)
            }
            #[cfg(target_arch = "x86_64")]
            if $crate::fastmath::wide::available() {
                // SAFETY: the CPU has AVX-512F and AVX2 (`available` checked them).
                unsafe { avx512($($arg),*) };
                return;
            }
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU has AVX2 (checked just above).
                unsafe { avx2($($arg),*) };
                return;
            }
            body($($arg),*)
        }
    };
}
pub(crate) use avx2_twin;

/// `out[i] = finish(x[i], ln(arg(x[i])))` with the logarithms vectorised: the same bits as the
/// scalar composition with `ln`. For curves with a logarithmic segment (`finish` chooses the
/// segment; where it takes the other one, `arg` may be anything). Block by block, the glue
/// loops compiled for AVX2 where the CPU has it (only AVX2, no fused multiply-adds: the same
/// roundings).
pub fn map_ln(x: &[f64], out: &mut [f64], arg: impl Fn(f64) -> f64, finish: impl Fn(f64, f64) -> f64) {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX-512F (checked just above).
        unsafe { wide::map_ln(x, out, arg, finish) };
        return;
    }
    map_staged(x, out, arg, ln_in_place, finish)
}

/// `out[i] = finish(x[i], exp(arg(x[i])))` with the exponentials vectorised: the same bits as
/// the scalar composition with `exp` (as `map_ln`).
pub fn map_exp(x: &[f64], out: &mut [f64], arg: impl Fn(f64) -> f64, finish: impl Fn(f64, f64) -> f64) {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX-512F (checked just above).
        unsafe { wide::map_exp(x, out, arg, finish) };
        return;
    }
    map_staged(x, out, arg, exp_in_place, finish)
}

/// `out[i] = finish(x[i], f(arg(x[i])))` with `f` one of this module's slice kernels, run in
/// place on a block (`ln_in_place`, `exp_in_place`, `|b| powf_in_place(b, p)`): the same bits
/// as the scalar composition, as `map_ln`.
pub fn map_staged(
    x: &[f64],
    out: &mut [f64],
    arg: impl Fn(f64) -> f64,
    kernel: impl Fn(&mut [f64]),
    finish: impl Fn(f64, f64) -> f64,
) {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX-512F (checked just above).
        unsafe { wide::map_staged(x, out, arg, kernel, finish) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        unsafe { avx2::map_staged(x, out, arg, kernel, finish) };
        return;
    }
    map_staged_blocks(x, out, arg, kernel, finish);
}

#[inline(always)]
pub(crate) fn map_staged_blocks(
    x: &[f64],
    out: &mut [f64],
    arg: impl Fn(f64) -> f64,
    kernel: impl Fn(&mut [f64]),
    finish: impl Fn(f64, f64) -> f64,
) {
    for (xs, os) in x.chunks(BLOCK).zip(out.chunks_mut(BLOCK)) {
        for (o, &v) in os.iter_mut().zip(xs) {
            *o = arg(v);
        }
        kernel(os);
        for (o, &v) in os.iter_mut().zip(xs) {
            *o = finish(v, *o);
        }
    }
}

/// `f` of every row of `N` values into rows of `M` (written into `dst`, which may be new
/// memory), the loop compiled for AVX2 where the CPU has it (the same bits: Rust never fuses
/// plain arithmetic), so that simple arithmetic runs four lanes wide.
pub fn map_rows_into<const N: usize, const M: usize>(
    src: &[f64],
    dst: &mut [MaybeUninit<f64>],
    f: &impl Fn([f64; N]) -> [f64; M],
) {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX-512F (checked just above).
        unsafe { wide::map_rows_into(src, dst, f) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        unsafe { avx2::map_rows_into(src, dst, f) };
        return;
    }
    rows_loop(src, dst, f);
}

#[inline(always)]
pub(crate) fn rows_loop<const N: usize, const M: usize>(
    src: &[f64],
    dst: &mut [MaybeUninit<f64>],
    f: &impl Fn([f64; N]) -> [f64; M],
) {
    // The row length known at compile time: moving a row in and out is N and M register moves
    // rather than a bounds-checked copy of a runtime length.
    for (s, d) in src.chunks_exact(N).zip(dst.chunks_exact_mut(M)) {
        let row: [f64; N] = std::array::from_fn(|k| s[k]);
        for (d, v) in d.iter_mut().zip(f(row)) {
            d.write(v);
        }
    }
}

/// Where `exp` uses its own reduction: e^x is normal and k fits the exponent.
const EXP_LIMIT: f64 = 708.0;

/// 1.5·2⁵²: adding it rounds a double of magnitude below 2⁵¹ to the nearest integer, which is
/// then in the low bits of the sum.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// (e^r − 1 − r)/r² for |r| ≤ ln 2/2: the minimax polynomial of degree 9 (constant term first),
/// its error weighted by r²/e^r below 2⁻⁵⁵ (`scripts/fastmath_coefficients.py`; the Taylor
/// series needs degree 11 for the same).
const EXP_SERIES: [f64; 10] = [
    0.500_000_000_000_000_1,
    0.166_666_666_666_666_74,
    0.041_666_666_666_624_16,
    0.008_333_333_333_322_215,
    0.001_388_888_891_719_838_6,
    0.000_198_412_698_865_663_99,
    2.480_152_132_015_615_4e-5,
    2.755_724_236_484_932e-6,
    2.762_007_679_916_989_5e-7,
    2.511_003_917_993_252e-8,
];

/// Σ EXP_SERIES[k]·r^k by Estrin's scheme, as `atanh_series` (the AVX2 kernel performs the same
/// operations in the same order, each multiply-add fused).
#[inline(always)]
fn exp_series(r: f64) -> f64 {
    let c = &EXP_SERIES;
    let r2 = r * r;
    let r4 = r2 * r2;
    let r8 = r4 * r4;
    // (Pairs written out: an array's `map` was not inlined into the AVX twins' loops.)
    let (a0, a1, a2) = (c[1] * r + c[0], c[3] * r + c[2], c[5] * r + c[4]);
    let (a3, a4) = (c[7] * r + c[6], c[9] * r + c[8]);
    let (b0, b1) = (a1 * r2 + a0, a3 * r2 + a2);
    a4 * r8 + (b1 * r4 + b0)
}

/// e^x, within 1 ulp of libm's: the AVX2 kernel's lane where the CPU has AVX2 and FMA, else the
/// same formula with each multiply-add rounded twice (as `ln`).
#[inline]
pub fn exp(x: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        return unsafe { avx2::exp1(x) };
    }
    exp_portable(x)
}

/// `exp` without the vector unit.
#[inline]
fn exp_portable(x: f64) -> f64 {
    if !(x.abs() <= EXP_LIMIT) {
        return x.exp();
    }
    let shifted = x * std::f64::consts::LOG2_E + ROUNDER;
    let k = shifted - ROUNDER;
    let r = (x - k * LN2_HI) - k * LN2_LO;
    let p = exp_series(r);
    let er = 1.0 + (r * r * p + r);
    let scale = f64::from_bits(((shifted.to_bits().wrapping_sub(ROUNDER.to_bits())).wrapping_add(1023)) << 52);
    er * scale
}

/// Every value replaced by e^value (`exp`, the same bits), four at a time where the CPU has
/// AVX2 and FMA.
pub fn exp_in_place(values: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if wide::available() {
        // SAFETY: the CPU has AVX-512F (checked just above).
        unsafe { wide::exp_in_place(values) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        unsafe { avx2::exp_in_place(values) };
        return;
    }
    for v in values {
        *v = exp_portable(*v);
    }
}

/// Every value replaced by e^value − 1, accurate also where e^value is close to 1 (libm's
/// `exp_m1`, within 4 ulp of it: tested), vectorised: where |x| ≥ ln 2 as `exp_in_place`'s
/// value less 1 (there e^x/(e^x − 1) ≤ 2, so the subtraction costs at most a bit), below that
/// from `exp`'s own series, e^h − 1 = h + h²·s(h) at h = x/2 (|h| < ln 2/2, where the series
/// holds), doubled once as (e^h − 1)(e^h − 1 + 2). ±0 stays ±0; NaN, ±∞ as `f64::exp_m1`.
pub fn expm1_in_place(values: &mut [f64]) {
    let mut arguments = [0.0; BLOCK];
    for block in values.chunks_mut(BLOCK) {
        let x = &mut arguments[..block.len()];
        x.copy_from_slice(block);
        exp_in_place(block);
        expm1_from_exp(x, block);
    }
}

avx2_twin! {
    /// `expm1_in_place`'s choice per value between e^x − 1 (`e`, from `exp_in_place`) and the
    /// series near 0 (the loop compiled for AVX2/AVX-512 where the CPU has them: a select).
    fn expm1_from_exp(x: &[f64], e: &mut [f64]) {
        // (A block with no value near 0, as Planck's law's usually, skips the series: a fold,
        // which vectorises, not `any`, whose early exit does not.)
        if !x.iter().fold(false, |near, &x| near | (x.abs() < std::f64::consts::LN_2)) {
            for e in e.iter_mut() {
                *e -= 1.0;
            }
            return;
        }
        for (e, &x) in e.iter_mut().zip(x) {
            let h = 0.5 * x;
            let m = h + h * h * exp_series(h);
            let near_zero = m * (m + 2.0);
            *e = if x == 0.0 {
                x
            } else if x.abs() < std::f64::consts::LN_2 {
                near_zero
            } else {
                *e - 1.0
            };
        }
    }
}

/// a^p for a scalar exponent p (see the module's notes on its accuracy): e^(p·ln a) for normal
/// positive a; NaN for finite negative a and a finite exponent that is not an integer (as IEEE 754's
/// pow, but always the one NaN, `f64::NAN`, which the vector kernel gives too); the standard
/// library's `powf` for every other a, and for an infinite or NaN exponent.
#[inline]
pub fn powf(a: f64, p: f64) -> f64 {
    // An infinite or NaN exponent to the standard library too: e^(p·ln a) would make 1^∞ NaN
    // (∞·0), where IEEE 754 gives 1.
    if !(f64::MIN_POSITIVE..f64::INFINITY).contains(&a) || !p.is_finite() {
        if a < 0.0 && a.is_finite() && not_an_integer(p) {
            return f64::NAN;
        }
        return a.powf(p);
    }
    exp(p * ln(a))
}

/// sign(a)·|a|^p (`powf` of |a|, the sign kept: colour-science's `spow`, the continuation of a
/// power law below zero that the lightness models and uniform colour spaces use).
#[inline]
pub fn spow(a: f64, p: f64) -> f64 {
    with_sign_of(a, |m| powf(m, p))
}

/// `spow` through `powf_fixed` (p's table where it has one): for models whose exponent is a
/// constant of the model, so that their slices can run the table kernel with the same bits.
#[inline]
pub fn spow_fixed(a: f64, p: f64) -> f64 {
    with_sign_of(a, |m| powf_fixed(m, p))
}

/// `power(|a|)` with a's sign put back (a negative a gives −power(−a)).
#[inline(always)]
fn with_sign_of(a: f64, power: impl Fn(f64) -> f64) -> f64 {
    if a < 0.0 {
        -power(-a)
    } else {
        power(a)
    }
}

/// Whether p is finite and not an integer: a negative base has no real power then.
#[inline]
fn not_an_integer(p: f64) -> bool {
    p.is_finite() && p.fract() != 0.0
}

lanes_fn! {
    /// `out[i] = powf(a[i], p)` (the same bits), four at a time where the CPU has AVX2 and FMA:
    /// p·ln a for a block, then its exponentials (two passes, `map_lanes_staged`: 2.4 ns a value
    /// against 3.0 in one); a step of eight with a lane outside the kernels' ranges takes the
    /// scalar `powf`. With an exponent that is not an integer, negative values are NaN in their
    /// lanes (|a| goes through the kernels, its result dropped): as the scalar path would give,
    /// without sending every step with a negative value to it (a few % of negatives sent over a
    /// quarter of the steps to the scalar loop, 3.4× the time of all-positive input).
    pub fn powf_slice(a: &[f64], p: f64, out: &mut [f64]) {
        if not_an_integer(p) {
            map_lanes_staged(a, out, |x| x.abs().ln_times(p), |x, t| {
                let (power, ok) = t.exp();
                (x.lt(x.splat(0.0)).select(x.splat(f64::NAN), power), ok)
            }, |v| powf(v, p));
        } else {
            map_lanes_staged(a, out, |x| x.ln_times(p), |_, t| t.exp(), |v| powf(v, p));
        }
    }
}

lanes_fn! {
    /// `values[i] = powf(values[i], p)` in place (the same bits as `powf_slice`).
    pub fn powf_in_place(values: &mut [f64], p: f64) {
        if not_an_integer(p) {
            map_lanes_staged_in_place(values, |x| x.abs().ln_times(p), |x, t| {
                let (power, ok) = t.exp();
                (x.lt(x.splat(0.0)).select(x.splat(f64::NAN), power), ok)
            }, |v| powf(v, p));
        } else {
            map_lanes_staged_in_place(values, |x| x.ln_times(p), |_, t| t.exp(), |v| powf(v, p));
        }
    }
}

/// atan(j/8) for j = 0…8 in two parts (leading double, then the rest), from mpmath at 50 digits.
const ATAN_EIGHTHS_HI: [f64; 9] = [
    0.0,
    0.124_354_994_546_761_44,
    0.244_978_663_126_864_14,
    0.358_770_670_270_572_25,
    0.463_647_609_000_806_1,
    0.558_599_315_343_562_4,
    0.643_501_108_793_284_4,
    0.718_829_999_621_624_5,
    0.785_398_163_397_448_3,
];
const ATAN_EIGHTHS_LO: [f64; 9] = [
    0.0,
    -3.125_324_142_453_938_3e-18,
    1.069_875_561_873_445_1e-17,
    -2.462_381_558_263_863_5e-17,
    2.269_877_745_296_168_7e-17,
    -5.455_630_548_591_626_4e-18,
    1.583_478_505_144_428_6e-17,
    -2.147_838_844_445_698_3e-17,
    3.061_616_997_868_383e-17,
];
/// π/2 and π in two parts.
const HALF_PI_HI: f64 = std::f64::consts::FRAC_PI_2;
const HALF_PI_LO: f64 = 6.123_233_995_736_766e-17;
const PI_HI: f64 = std::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_2e-16;
/// The arctangent series after its first term: (−1)^k/(2k + 1), k = 1…6 (Horner order last first).
const ATAN_SERIES: [f64; 6] = [-1.0 / 3.0, 1.0 / 5.0, -1.0 / 7.0, 1.0 / 9.0, -1.0 / 11.0, 1.0 / 13.0];

/// atan2(y, x) in radians, within 2 ulp of libm's.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    if !(den > 0.0 && den < f64::INFINITY && num < f64::INFINITY) {
        return y.atan2(x);
    }
    let t = num / den;
    let j = (t * 8.0 + 0.5).floor();
    let c = j * 0.125;
    let u = (t - c) / (1.0 + t * c);
    let z = u * u;
    let mut p = ATAN_SERIES[5];
    for k in (0..5).rev() {
        p = p * z + ATAN_SERIES[k];
    }
    let i = j as usize;
    let mut theta = ATAN_EIGHTHS_HI[i] + (ATAN_EIGHTHS_LO[i] + (u + u * z * p));
    if swap {
        theta = (HALF_PI_HI - theta) + HALF_PI_LO;
    }
    if x < 0.0 {
        theta = (PI_HI - theta) + PI_LO;
    }
    theta.copysign(y)
}

/// `out[i] = atan2(y[i], x[i])` (the same bits), four at a time where the CPU has AVX2.
pub fn atan2_slices(y: &[f64], x: &[f64], out: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        unsafe { avx2::atan2_slices(y, x, out) };
        return;
    }
    for ((o, &y), &x) in out.iter_mut().zip(y).zip(x) {
        *o = atan2(y, x);
    }
}

/// √(a² + b²), within about an ulp of libm's `hypot` (which it falls back on where a² + b²
/// would overflow or underflow).
#[inline]
pub fn hypot(a: f64, b: f64) -> f64 {
    let s = a * a + b * b;
    if (1e-290..f64::INFINITY).contains(&s) {
        s.sqrt()
    } else {
        a.hypot(b)
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use std::arch::x86_64::*;

    /// a·b + c rounded once (fused).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn madd(a: __m256d, b: __m256d, c: __m256d) -> __m256d {
        _mm256_fmadd_pd(a, b, c)
    }

    /// The first lane of a vector.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn lane0(v: __m256d) -> f64 {
        _mm256_cvtsd_f64(v)
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn atan2_slices(y: &[f64], x: &[f64], out: &mut [f64]) {
        let n = out.len().min(y.len()).min(x.len());
        let sign = _mm256_set1_pd(-0.0);
        let (zero, inf) = (_mm256_setzero_pd(), _mm256_set1_pd(f64::INFINITY));
        let mut i = 0;
        while i + 4 <= n {
            // SAFETY: i + 4 ≤ n ≤ every slice's length.
            let (yv, xv) = unsafe { (_mm256_loadu_pd(y.as_ptr().add(i)), _mm256_loadu_pd(x.as_ptr().add(i))) };
            let (ax, ay) = (_mm256_andnot_pd(sign, xv), _mm256_andnot_pd(sign, yv));
            let swap = _mm256_cmp_pd::<_CMP_GT_OQ>(ay, ax);
            let num = _mm256_blendv_pd(ay, ax, swap);
            let den = _mm256_blendv_pd(ax, ay, swap);
            let fast = _mm256_and_pd(
                _mm256_and_pd(_mm256_cmp_pd::<_CMP_GT_OQ>(den, zero), _mm256_cmp_pd::<_CMP_LT_OQ>(den, inf)),
                _mm256_cmp_pd::<_CMP_LT_OQ>(num, inf),
            );
            if _mm256_movemask_pd(fast) != 0b1111 {
                for k in i..i + 4 {
                    out[k] = super::atan2(y[k], x[k]);
                }
                i += 4;
                continue;
            }
            let t = _mm256_div_pd(num, den);
            let j = _mm256_floor_pd(_mm256_add_pd(_mm256_mul_pd(t, _mm256_set1_pd(8.0)), _mm256_set1_pd(0.5)));
            let c = _mm256_mul_pd(j, _mm256_set1_pd(0.125));
            let u = _mm256_div_pd(_mm256_sub_pd(t, c), _mm256_add_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(t, c)));
            let z = _mm256_mul_pd(u, u);
            let mut p = _mm256_set1_pd(super::ATAN_SERIES[5]);
            for k in (0..5).rev() {
                p = _mm256_add_pd(_mm256_mul_pd(p, z), _mm256_set1_pd(super::ATAN_SERIES[k]));
            }
            // Scalar loads rather than two `vgatherdpd` (slow on Zen 3).
            let mut idx = [0i32; 4];
            // SAFETY: a 16-byte store into the 16-byte array.
            unsafe { _mm_storeu_si128(idx.as_mut_ptr() as *mut __m128i, _mm256_cvttpd_epi32(j)) };
            // j is in 0…8 (t in [0, 1]), the tables have 9 entries.
            let (h, l) = (&super::ATAN_EIGHTHS_HI, &super::ATAN_EIGHTHS_LO);
            let at = |k: usize| idx[k] as usize;
            let hi = _mm256_setr_pd(h[at(0)], h[at(1)], h[at(2)], h[at(3)]);
            let lo = _mm256_setr_pd(l[at(0)], l[at(1)], l[at(2)], l[at(3)]);
            let series = _mm256_add_pd(u, _mm256_mul_pd(_mm256_mul_pd(u, z), p));
            let mut theta = _mm256_add_pd(hi, _mm256_add_pd(lo, series));
            let swapped = _mm256_add_pd(
                _mm256_sub_pd(_mm256_set1_pd(super::HALF_PI_HI), theta),
                _mm256_set1_pd(super::HALF_PI_LO),
            );
            theta = _mm256_blendv_pd(theta, swapped, swap);
            let left = _mm256_cmp_pd::<_CMP_LT_OQ>(xv, zero);
            let flipped =
                _mm256_add_pd(_mm256_sub_pd(_mm256_set1_pd(super::PI_HI), theta), _mm256_set1_pd(super::PI_LO));
            theta = _mm256_blendv_pd(theta, flipped, left);
            let signed = _mm256_or_pd(_mm256_andnot_pd(sign, theta), _mm256_and_pd(sign, yv));
            // SAFETY: as above.
            unsafe { _mm256_storeu_pd(out.as_mut_ptr().add(i), signed) };
            i += 4;
        }
        for k in i..n {
            out[k] = super::atan2(y[k], x[k]);
        }
    }

    /// Applies a four-lane kernel to `values` in place, eight values a step: `fast` marks the lanes the kernel
    /// handles, the others take `fallback` (the standard library's function); the remainder
    /// takes `scalar`, the same operations one value at a time.
    #[inline(always)]
    fn map4(
        values: &mut [f64],
        kernel: impl Fn(__m256d) -> __m256d,
        fast: impl Fn(__m256d) -> __m256d,
        fallback: fn(f64) -> f64,
        scalar: fn(f64) -> f64,
    ) {
        let mut chunks = values.chunks_exact_mut(8);
        for c in &mut chunks {
            // SAFETY: `c` holds exactly eight f64 (unaligned loads and stores).
            let (x0, x1) = unsafe { (_mm256_loadu_pd(c.as_ptr()), _mm256_loadu_pd(c.as_ptr().add(4))) };
            // SAFETY: the callers are AVX2 functions, so the CPU has AVX (movemask).
            let lanes = unsafe { _mm256_movemask_pd(fast(x0)) | (_mm256_movemask_pd(fast(x1)) << 4) };
            // Two independent vectors per step: the out-of-order core overlaps their chains.
            let (r0, r1) = (kernel(x0), kernel(x1));
            let slow = (lanes != 0xFF).then(|| <[f64; 8]>::try_from(&c[..]).unwrap_or([f64::NAN; 8]));
            // SAFETY: as above.
            unsafe {
                _mm256_storeu_pd(c.as_mut_ptr(), r0);
                _mm256_storeu_pd(c.as_mut_ptr().add(4), r1);
            }
            if let Some(orig) = slow {
                for (k, v) in c.iter_mut().enumerate() {
                    if lanes & (1 << k) == 0 {
                        *v = fallback(orig[k]);
                    }
                }
            }
        }
        for v in chunks.into_remainder() {
            *v = scalar(*v);
        }
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn map_staged(
        x: &[f64],
        out: &mut [f64],
        arg: impl Fn(f64) -> f64,
        kernel: impl Fn(&mut [f64]),
        finish: impl Fn(f64, f64) -> f64,
    ) {
        super::map_staged_blocks(x, out, arg, kernel, finish)
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn map_rows_into<const N: usize, const M: usize>(
        src: &[f64],
        dst: &mut [std::mem::MaybeUninit<f64>],
        f: &impl Fn([f64; N]) -> [f64; M],
    ) {
        super::rows_loop(src, dst, f)
    }

    /// `super::exp_portable`'s formula, fused, on four lanes with |x| ≤ 708 (others fixed up by
    /// the caller).
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn exp4(x: __m256d) -> __m256d {
        let rounder = _mm256_set1_pd(super::ROUNDER);
        let shifted = madd(x, _mm256_set1_pd(std::f64::consts::LOG2_E), rounder);
        let k = _mm256_sub_pd(shifted, rounder);
        // x − k·LN2_HI is exact (k·LN2_HI is, and the two are close); then k·LN2_LO fused.
        // −k·c + v in one rounding (`fnmadd`): the same as (−k)·c + v, k being an integer.
        let r =
            _mm256_fnmadd_pd(k, _mm256_set1_pd(super::LN2_LO), _mm256_fnmadd_pd(k, _mm256_set1_pd(super::LN2_HI), x));
        // super::exp_series, operation for operation.
        let c = |k: usize| _mm256_set1_pd(super::EXP_SERIES[k]);
        let r2 = _mm256_mul_pd(r, r);
        let r4 = _mm256_mul_pd(r2, r2);
        let r8 = _mm256_mul_pd(r4, r4);
        let a = [0, 2, 4, 6, 8].map(|k| madd(c(k + 1), r, c(k)));
        let (b0, b1) = (madd(a[1], r2, a[0]), madd(a[3], r2, a[2]));
        let p = madd(a[4], r8, madd(b1, r4, b0));
        let er = _mm256_add_pd(_mm256_set1_pd(1.0), madd(r2, p, r));
        // (k + 1023) << 52 from the bits of k + ROUNDER, in one wrapping add.
        let bias = 1023u64.wrapping_sub(super::ROUNDER.to_bits()) as i64;
        let scale = _mm256_slli_epi64::<52>(_mm256_add_epi64(_mm256_castpd_si256(shifted), _mm256_set1_epi64x(bias)));
        _mm256_mul_pd(er, _mm256_castsi256_pd(scale))
    }

    /// `super::exp` of one value: the kernel's first lane, or the standard library's outside
    /// its range.
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn exp1(x: f64) -> f64 {
        if !(x.abs() <= super::EXP_LIMIT) {
            return x.exp();
        }
        lane0(exp4(_mm256_set1_pd(x)))
    }

    #[target_feature(enable = "avx2,fma")]
    pub(super) fn exp_in_place(values: &mut [f64]) {
        let (limit, sign) = (_mm256_set1_pd(super::EXP_LIMIT), _mm256_set1_pd(-0.0));
        let fast = |x| _mm256_cmp_pd::<_CMP_LE_OQ>(_mm256_andnot_pd(sign, x), limit);
        map4(values, |x| exp4(x), fast, f64::exp, super::exp);
    }

    /// `super::ln_portable`'s formula, fused, on four lanes in the normal positive range (others
    /// fixed up by the caller).
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn ln4(x: __m256d) -> __m256d {
        let one = _mm256_set1_pd(1.0);
        let two_52 = _mm256_set1_pd(super::TWO_52);
        let shifted = _mm256_add_epi64(_mm256_castpd_si256(x), _mm256_set1_epi64x(super::REDUCTION_SHIFT as i64));
        let mantissa = _mm256_and_si256(shifted, _mm256_set1_epi64x(0x000F_FFFF_FFFF_FFFF));
        let m = _mm256_castsi256_pd(_mm256_add_epi64(mantissa, _mm256_set1_epi64x(super::SQRT_HALF_BITS as i64)));
        let exponent = _mm256_or_si256(_mm256_castpd_si256(two_52), _mm256_srli_epi64::<52>(shifted));
        // (2⁵² + field) − (2⁵² + 1023): one exact subtraction (integers below 2⁵³).
        let e = _mm256_sub_pd(_mm256_castsi256_pd(exponent), _mm256_set1_pd(super::TWO_52 + 1023.0));
        let s = _mm256_div_pd(_mm256_sub_pd(m, one), _mm256_add_pd(m, one));
        let z = _mm256_mul_pd(s, s);
        // super::atanh_series, operation for operation.
        let c = |k: usize| _mm256_set1_pd(super::ATANH_SERIES[k]);
        let z2 = _mm256_mul_pd(z, z);
        let z4 = _mm256_mul_pd(z2, z2);
        let (a0, a1, a2) = (madd(c(1), z, c(0)), madd(c(3), z, c(2)), madd(c(5), z, c(4)));
        let (b0, b1) = (madd(a1, z2, a0), madd(c(6), z2, a2));
        let p = madd(b1, z4, b0);
        let two_s = _mm256_add_pd(s, s);
        let tail = madd(_mm256_mul_pd(two_s, z), p, _mm256_mul_pd(e, _mm256_set1_pd(super::LN2_LO)));
        madd(e, _mm256_set1_pd(super::LN2_HI), _mm256_add_pd(two_s, tail))
    }

    /// `super::ln` of one value: the kernel's first lane, or the standard library's outside the
    /// normal positive range.
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn ln1(x: f64) -> f64 {
        if !(f64::MIN_POSITIVE..f64::INFINITY).contains(&x) {
            return x.ln();
        }
        lane0(ln4(_mm256_set1_pd(x)))
    }

    #[target_feature(enable = "avx2,fma")]
    pub(super) fn ln_in_place(values: &mut [f64]) {
        let (lo, hi) = (_mm256_set1_pd(f64::MIN_POSITIVE), _mm256_set1_pd(f64::INFINITY));
        let fast = |x| _mm256_and_pd(_mm256_cmp_pd::<_CMP_GE_OQ>(x, lo), _mm256_cmp_pd::<_CMP_LT_OQ>(x, hi));
        map4(values, |x| ln4(x), fast, f64::ln, super::ln);
    }

    /// `super::two_halley_steps`, fused.
    #[target_feature(enable = "avx2,fma")]
    fn two_halley_steps(t: __m256d, a: __m256d, two: __m256d) -> __m256d {
        let t3 = _mm256_mul_pd(_mm256_mul_pd(t, t), t);
        let (n, d) = (madd(two, a, t3), madd(two, t3, a));
        let tn = _mm256_mul_pd(t, n);
        let u = _mm256_mul_pd(_mm256_mul_pd(tn, tn), tn);
        let v = _mm256_mul_pd(a, _mm256_mul_pd(_mm256_mul_pd(d, d), d));
        _mm256_div_pd(_mm256_mul_pd(tn, madd(two, v, u)), _mm256_mul_pd(d, madd(two, u, v)))
    }

    /// `super::cbrt_portable`'s formula, fused, on four lanes in the fast range (other lanes
    /// are fixed up by the caller).
    #[target_feature(enable = "avx2,fma")]
    fn cbrt4(x: __m256d) -> __m256d {
        cbrt4_finish(x, cbrt4_start(x))
    }

    /// The first part of `cbrt4`: the estimate of |x|'s root and the two Halley steps.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn cbrt4_start(x: __m256d) -> __m256d {
        let a = _mm256_andnot_pd(_mm256_set1_pd(-0.0), x);
        // The estimate: ⌊hi / 3⌋ = (hi · 0xAAAAAAAB) >> 33 for every 32-bit hi.
        let hi = _mm256_srli_epi64::<32>(_mm256_castpd_si256(a));
        let third = _mm256_srli_epi64::<33>(_mm256_mul_epu32(hi, _mm256_set1_epi64x(0xAAAA_AAAB)));
        let biased = _mm256_add_epi64(third, _mm256_set1_epi64x(super::THIRD_BIAS as i64));
        let t = _mm256_castsi256_pd(_mm256_slli_epi64::<32>(biased));
        two_halley_steps(t, a, _mm256_set1_pd(2.0))
    }

    /// The rest of `cbrt4` from `cbrt4_start`'s t: `super::halley_correction` and x's sign.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn cbrt4_finish(x: __m256d, t: __m256d) -> __m256d {
        let sign = _mm256_set1_pd(-0.0);
        let a = _mm256_andnot_pd(sign, x);
        let t3 = _mm256_mul_pd(_mm256_mul_pd(t, t), t);
        let step = _mm256_div_pd(_mm256_mul_pd(t, _mm256_sub_pd(a, t3)), madd(_mm256_set1_pd(2.0), t3, a));
        let t = _mm256_add_pd(t, step);
        // copysign: the magnitude of t with the sign of x.
        _mm256_or_pd(_mm256_andnot_pd(sign, t), _mm256_and_pd(sign, x))
    }

    /// `super::cbrt` of one value: the kernel's first lane, or the standard library's outside
    /// the fast range.
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn cbrt1(x: f64) -> f64 {
        if !(super::FAST_MIN..super::FAST_MAX).contains(&x.abs()) {
            return x.cbrt();
        }
        lane0(cbrt4(_mm256_set1_pd(x)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64).abs_diff(b.to_bits() as i64)
    }

    /// 10⁶ values log-uniform over 10⁻³⁶…10³⁶, both signs, plus 3·10⁶ mantissas of [1, 8).
    fn values() -> Vec<f64> {
        let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut v: Vec<f64> = (0..1_000_000)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                let e = (s >> 11) as f64 / (1u64 << 53) as f64;
                let m = (e * 166.0 - 83.0).exp();
                if s & 1 == 0 {
                    m
                } else {
                    -m
                }
            })
            .collect();
        v.extend((0..3_000_000).map(|i| 1.0 + 7.0 * i as f64 / 3e6));
        v
    }

    #[test]
    fn within_one_ulp_of_libm() {
        let worst = values().into_iter().map(|x| ulps(cbrt(x), x.cbrt())).max().unwrap();
        assert!(worst <= 1, "{worst} ulps");
        let worst = values().into_iter().map(|x| ulps(cbrt_portable(x), x.cbrt())).max().unwrap();
        assert!(worst <= 1, "portable: {worst} ulps");
        // The whole fast range, where the two steps' intermediates are largest and smallest.
        for k in -60..56 {
            for j in 0..400 {
                let x = 10f64.powi(k) * (1.0 + j as f64 / 40.0);
                assert!(ulps(cbrt(x), x.cbrt()) <= 1 && ulps(cbrt_portable(x), x.cbrt()) <= 1, "{x}");
            }
        }
        for x in [8.0, -27.0, 0.125, 1e-300, 1e300, 1e-210, 1e210, 1e-60, 1e55, 0.999_999e55, 1.000_001e-60, 0.000001] {
            assert!(ulps(cbrt(x), x.cbrt()) <= 1 && ulps(cbrt_portable(x), x.cbrt()) <= 1, "{x}");
        }
    }

    #[test]
    fn ln_within_two_ulp_of_libm() {
        let mut worst = 0;
        for x in values().into_iter().map(f64::abs).chain([
            1.0,
            2.0,
            0.5,
            std::f64::consts::E,
            1e-300,
            1e300,
            f64::MAX,
            1.0 + 1e-15,
            1.0 - 1e-16,
        ]) {
            // The dispatched function (the vector lane on an AVX2 + FMA machine) and the
            // portable one (unfused), both against libm.
            for got in [ln(x), ln_portable(x)] {
                let want = x.ln();
                // Near x = 1 the logarithm is near 0: count ulps of the result or 1e-300 absolute.
                let u = ulps(got, want);
                assert!(u <= 2 || (got - want).abs() < 1e-300, "{x}: {got} vs {want}");
                worst = worst.max(u);
            }
        }
        assert!(worst <= 2, "{worst}");
        let specials = [0.0, -0.0, -1.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e-310, f64::MIN_POSITIVE];
        for x in specials {
            let (got, want) = (ln(x), x.ln());
            assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()) || ulps(got, want) <= 2, "{x}");
        }
    }

    #[test]
    fn ln_vector_kernel_gives_the_scalar_bits() {
        let mut input: Vec<f64> = values().into_iter().take(100_003).collect();
        input[3] = 0.0;
        input[4] = f64::NAN;
        input[5] = f64::INFINITY;
        input[100] = 1e-315;
        let mut v = input.clone();
        ln_in_place(&mut v);
        for (x, r) in input.iter().zip(&v) {
            let s = ln(*x);
            assert!(r.to_bits() == s.to_bits() || (r.is_nan() && s.is_nan()), "{x}: {r} vs {s}");
        }
        let mut out = vec![0.0; input.len()];
        map_ln(&input, &mut out, |x| x * 2.0, |x, l| if x > 0.0 { l } else { -x });
        for (x, r) in input.iter().zip(&out) {
            let s = if *x > 0.0 { ln(x * 2.0) } else { -x };
            assert!(r.to_bits() == s.to_bits() || (r.is_nan() && s.is_nan()), "{x}");
        }
    }

    #[test]
    fn ln2_parts_add_up_to_ln2() {
        assert_eq!(LN2_HI + LN2_LO, std::f64::consts::LN_2);
        assert_eq!(LN2_HI.to_bits() & 0xFFFF_FFFF, 0);
    }

    #[test]
    fn exp_within_one_ulp_of_libm_and_the_vector_kernel_gives_the_scalar_bits() {
        let mut input: Vec<f64> = (0..400_001).map(|i| (i as f64 / 200_000.0 - 1.0) * 708.0).collect();
        input.extend([
            0.0,
            -0.0,
            1e-300,
            -1e-20,
            1.0,
            -1.0,
            708.0,
            -708.0,
            709.0,
            -745.0,
            800.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]);
        let worst = input.iter().filter(|x| x.is_finite()).map(|&x| ulps(exp(x), x.exp())).max().unwrap();
        assert!(worst <= 1, "{worst} ulps");
        let worst = input.iter().filter(|x| x.is_finite()).map(|&x| ulps(exp_portable(x), x.exp())).max().unwrap();
        assert!(worst <= 1, "portable: {worst} ulps");
        let mut v = input.clone();
        exp_in_place(&mut v);
        for (x, r) in input.iter().zip(&v) {
            let s = exp(*x);
            assert!(r.to_bits() == s.to_bits() || (r.is_nan() && s.is_nan()), "{x}: {r} vs {s}");
            assert!(ulps(s, x.exp()) <= 1 || (s.is_nan() && x.is_nan()), "{x}");
        }
    }

    #[test]
    fn expm1_within_four_ulp_of_libm_near_zero_and_far_from_it() {
        // Dense over ±2 ln 2 (both branches and their switch), log-spaced magnitudes down to
        // subnormals, and the exponential's whole range.
        let mut input: Vec<f64> = (0..400_001).map(|i| (i as f64 / 200_000.0 - 1.0) * 1.4).collect();
        for k in 0..=3000 {
            let m = 10f64.powf(-320.0 + k as f64 * 0.107);
            input.extend([m, -m]);
        }
        input.extend((0..100_001).map(|i| (i as f64 / 50_000.0 - 1.0) * 708.0));
        let ln2 = std::f64::consts::LN_2;
        input.extend([ln2, -ln2, ln2.next_up(), ln2.next_down(), 1e-300, 709.0, -745.0, 800.0]);
        let mut v = input.clone();
        expm1_in_place(&mut v);
        let worst = input.iter().zip(&v).map(|(&x, &r)| ulps(r, x.exp_m1())).max().unwrap();
        assert!(worst <= 4, "{worst} ulps");
        let specials = [0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        let mut v = specials;
        expm1_in_place(&mut v);
        for (x, r) in specials.iter().zip(v) {
            let e = x.exp_m1();
            assert!(r.to_bits() == e.to_bits() || (r.is_nan() && e.is_nan()), "{x}: {r} against {e}");
        }
    }

    #[test]
    fn powf_error_bound_and_the_vector_kernel_gives_the_scalar_bits() {
        let mut a: Vec<f64> = (0..200_001).map(|i| 10f64.powf(i as f64 / 20_000.0 - 6.0)).collect();
        a.extend([0.0, -0.0, -0.25, -2.0, 1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e-310]);
        // Negatives among positives, in the vector steps (one in five, and subnormal and huge ones).
        a.extend((1..4000).map(|i| if i % 5 == 0 { -(i as f64) / 3000.0 } else { i as f64 / 3000.0 }));
        a.extend([-1e-310, -1e300, -f64::MIN_POSITIVE, 0.5, 0.5, 0.5, 0.5, 0.5]);
        for p in
            [2.2, 1.0 / 2.2, 2.4, 1.0 / 2.4, 0.45, 0.159_301_757_812_5, 78.84375, -1.5, 0.0, 2.0, 3.0, f64::INFINITY]
        {
            let mut out = vec![0.0; a.len()];
            powf_slice(&a, p, &mut out);
            for (&x, &r) in a.iter().zip(&out) {
                let (s, want) = (powf(x, p), x.powf(p));
                assert!(r.to_bits() == s.to_bits() || (r.is_nan() && s.is_nan()), "{x}^{p}: {r} vs {s}");
                if x < 0.0 && x.is_finite() && p.is_finite() && p.fract() != 0.0 {
                    // No real power: NaN, as IEEE 754 (and libm) give, and always f64::NAN's bits.
                    assert!(want.is_nan() && r.to_bits() == f64::NAN.to_bits(), "{x}^{p}: {r}");
                    continue;
                }
                if x.is_normal() && x > 0.0 && want.is_normal() && p.is_finite() {
                    let bound = 2.0 + 3.0 * (p * x.ln()).abs();
                    assert!(ulps(s, want) as f64 <= bound, "{x}^{p}: {s} vs {want}");
                    let portable = exp_portable(p * ln_portable(x));
                    assert!(ulps(portable, want) as f64 <= bound, "portable {x}^{p}: {portable} vs {want}");
                } else {
                    // Zero, infinite, NaN or subnormal results: the same, or within 1e-300.
                    let same = s.to_bits() == want.to_bits() || (s.is_nan() && want.is_nan());
                    assert!(same || (s - want).abs() < 1e-300, "{x}^{p}: {s} vs {want}");
                }
            }
        }
    }

    #[test]
    fn fused_maps_give_the_scalar_compositions_bits() {
        // Blocks of 512 and a ragged end, negatives (the other segment), NaN and ±∞.
        let mut x: Vec<f64> = (0..5003).map(|i| (i as f64 - 300.0) / 997.0).collect();
        x.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e-310]);
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        let arg = |v: f64| v * 1.7 + 0.2;
        let finish = |v: f64, l: f64| if v > -0.1 { l * 3.0 + v } else { v * 0.5 };
        let mut out = vec![0.0; x.len()];
        map_ln(&x, &mut out, arg, finish);
        for (&v, &r) in x.iter().zip(&out) {
            assert!(same(r, finish(v, ln(arg(v)))), "ln at {v}: {r}");
        }
        // The exponential's range ends (±708) and beyond, in every lane of a group.
        let wide_arg = |v: f64| v * 160.0;
        map_exp(&x, &mut out, wide_arg, finish);
        for (&v, &r) in x.iter().zip(&out) {
            assert!(same(r, finish(v, exp(wide_arg(v)))), "exp at {v}: {r}");
        }
        // A kernel in lanes: the scalar formula's operations; steps of eight with a lane the
        // power does not handle (v ≤ 0, NaN, ±∞, the subnormal) are recomputed by the formula.
        // Out of place and in place, blocks of 512 and a ragged end.
        let scalar = |v: f64| if v <= 0.05 { v * 0.5 } else { powf(v * 1.7, 2.4) + v };
        let first = |v: Lanes| (v * v.splat(1.7)).ln_times(2.4);
        let second = |v: Lanes, t: Lanes| {
            let (power, ok) = t.exp();
            (v.le(v.splat(0.05)).select(v * v.splat(0.5), power + v), ok)
        };
        map_lanes_staged(&x, &mut out, first, second, scalar);
        let mut in_place = x.clone();
        map_lanes_staged_in_place(&mut in_place, first, second, scalar);
        for ((&v, &r), &q) in x.iter().zip(&out).zip(&in_place) {
            assert!(same(r, scalar(v)) && same(q, r), "lanes at {v}: {r}, in place {q}");
        }
        let mut rows = vec![MaybeUninit::new(0.0); 2 * x.len()];
        map_rows_into::<1, 2>(&x, &mut rows, &|[v]| [1e6 / v, v * 0.5 + 1.0]);
        // SAFETY: initialised above.
        let rows: Vec<f64> = rows.iter().map(|v| unsafe { v.assume_init() }).collect();
        assert!(x.iter().zip(rows.chunks(2)).all(|(v, r)| same(r[0], 1e6 / v) && same(r[1], v * 0.5 + 1.0)));
    }

    #[test]
    fn atan2_within_two_ulp_of_libm_and_the_vector_kernel_gives_the_scalar_bits() {
        let mut y = Vec::new();
        let mut x = Vec::new();
        let mut s: u64 = 0x2545_F491_4F6C_DD1D;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let e = (s >> 11) as f64 / (1u64 << 53) as f64;
            let m = (e * 60.0 - 30.0).exp();
            if s & 1 == 0 {
                m
            } else {
                -m
            }
        };
        for _ in 0..400_000 {
            y.push(next());
            x.push(next());
        }
        // Grids over every eighth, both axes, the diagonals and the specials.
        for k in -800..=800 {
            let t = k as f64 / 100.0;
            y.extend([t, 1.0, -t, t]);
            x.extend([1.0, t, -1.0, t]);
        }
        let specials = [0.0, -0.0, 1.0, -1.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e-310, 1e300];
        for a in specials {
            for b in specials {
                y.push(a);
                x.push(b);
            }
        }
        let mut out = vec![0.0; y.len()];
        atan2_slices(&y, &x, &mut out);
        let mut worst = 0;
        for ((&y, &x), &r) in y.iter().zip(&x).zip(&out) {
            let (s, want) = (atan2(y, x), y.atan2(x));
            assert!(r.to_bits() == s.to_bits() || (r.is_nan() && s.is_nan()), "atan2({y}, {x}): {r} vs {s}");
            if want.is_nan() {
                assert!(s.is_nan());
            } else if want.abs() > 1e-300 {
                let u = ulps(s, want);
                assert!(u <= 2, "atan2({y}, {x}): {s} vs {want}");
                worst = worst.max(u);
            } else {
                assert!(
                    (s - want).abs() <= 1e-300 && s.is_sign_negative() == want.is_sign_negative(),
                    "atan2({y}, {x})"
                );
            }
        }
        assert!(worst <= 2);
        for (a, b) in [(3.0, 4.0), (1e-200, 1e-200), (1e200, 1e200), (0.0, 0.0), (f64::INFINITY, f64::NAN), (0.3, -0.4)]
        {
            let (h, want) = (hypot(a, b), a.hypot(b));
            assert!(h == want || ulps(h, want) <= 1 || (h.is_nan() && want.is_nan()), "hypot({a}, {b})");
        }
    }

    #[test]
    fn special_values_are_the_standard_librarys() {
        let specials = [
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            1e-310,
            -1e-310,
            f64::MIN_POSITIVE,
            f64::MAX,
            -f64::MAX,
        ];
        let mut v = specials.to_vec();
        cbrt_in_place(&mut v);
        for (x, r) in specials.iter().zip(&v) {
            let want = x.cbrt();
            assert!(r.to_bits() == want.to_bits() || (r.is_nan() && want.is_nan()), "{x}: {r} vs {want}");
            let s = cbrt(*x);
            assert!(s.to_bits() == want.to_bits() || (s.is_nan() && want.is_nan()), "{x}: {s} vs {want}");
        }
    }

    #[test]
    fn vector_kernel_gives_the_scalar_bits() {
        // Odd lengths exercise the remainder; the specials sit inside a vector of normal values.
        let mut input = values();
        input.truncate(100_003);
        input[17] = f64::NAN;
        input[18] = 0.0;
        input[1001] = f64::INFINITY;
        input[5000] = 1e-320;
        let mut v = input.clone();
        cbrt_in_place(&mut v);
        for (x, r) in input.iter().zip(&v) {
            let s = cbrt(*x);
            assert!(r.to_bits() == s.to_bits() || (r.is_nan() && s.is_nan()), "{x}: {r} vs {s}");
        }
    }
}
