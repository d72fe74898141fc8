//! The vector kernels on eight lanes (AVX-512F), for CPUs that have it: the logarithm, the
//! exponential, the power and the cube root of the four-lane kernels (`fastmath::avx2`,
//! `lanes::Lanes`) with the same operations in the same order, each multiply-add fused as
//! there. IEEE 754 arithmetic is lane by lane, so the eight-lane results are the four-lane
//! ones bit for bit, and so the scalar functions' (`fastmath::ln` is the four-lane kernel's
//! first lane): a slice gives the same bits on an AVX2 and an AVX-512 CPU (tested wherever
//! the tests run on AVX-512, by every "vector kernel gives the scalar bits" test).
//!
//! Why: on a CPU that executes 512-bit operations at full width (AMD Zen 4 and 5, Intel since
//! Ice Lake) a vector of eight costs about what one of four does, and numpy's own loops use
//! AVX-512 there. `CHROMATA_AVX512=0` in the environment turns these kernels off (the
//! four-lane ones run), for comparison or for CPUs whose clock drops under 512-bit work
//! (Intel Skylake-SP).
//!
//! [`Lanes`] and [`Mask`] mirror `lanes::Lanes` and `lanes::Mask` method for method, so a
//! kernel body written once in `lanes_fn!` runs on either: the macro compiles the body a
//! second time for AVX-512 with this module's `map_lanes_staged` (and `fastmath` itself) in
//! scope in place of the four-lane ones.

use std::arch::x86_64::*;
use std::sync::OnceLock;

// The names a `lanes_fn!` body reaches through `fastmath::` besides the staged maps.
pub(crate) use super::powf_slice;

/// Whether the eight-lane kernels run: the CPU has AVX-512F (and AVX2 and FMA, for the
/// scalar functions they must agree with), and `CHROMATA_AVX512` is not "0". Read once.
pub(crate) fn available() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| {
        std::arch::is_x86_feature_detected!("avx512f")
            && super::vector_kernels()
            && std::env::var_os("CHROMATA_AVX512").is_none_or(|v| v != "0")
    })
}

/// a·b + c rounded once.
#[inline]
#[target_feature(enable = "avx512f")]
fn madd(a: __m512d, b: __m512d, c: __m512d) -> __m512d {
    _mm512_fmadd_pd(a, b, c)
}

#[inline]
#[target_feature(enable = "avx512f")]
fn splat(v: f64) -> __m512d {
    _mm512_set1_pd(v)
}

/// |x| (AVX-512F has the bitwise operations on integers; the same bits as `andnot_pd`).
#[inline]
#[target_feature(enable = "avx512f")]
fn abs8(x: __m512d) -> __m512d {
    _mm512_castsi512_pd(_mm512_andnot_si512(_mm512_castpd_si512(splat(-0.0)), _mm512_castpd_si512(x)))
}

/// The magnitude of `x` with the sign of `sign`.
#[inline]
#[target_feature(enable = "avx512f")]
fn copysign8(x: __m512d, sign: __m512d) -> __m512d {
    let bit = _mm512_castpd_si512(splat(-0.0));
    _mm512_castsi512_pd(_mm512_or_si512(
        _mm512_andnot_si512(bit, _mm512_castpd_si512(x)),
        _mm512_and_si512(bit, _mm512_castpd_si512(sign)),
    ))
}

/// `avx2::exp4` on eight lanes.
#[inline]
#[target_feature(enable = "avx512f")]
fn exp8(x: __m512d) -> __m512d {
    let rounder = splat(super::ROUNDER);
    let shifted = madd(x, splat(std::f64::consts::LOG2_E), rounder);
    let k = _mm512_sub_pd(shifted, rounder);
    let r = _mm512_fnmadd_pd(k, splat(super::LN2_LO), _mm512_fnmadd_pd(k, splat(super::LN2_HI), x));
    let c = |k: usize| splat(super::EXP_SERIES[k]);
    let r2 = _mm512_mul_pd(r, r);
    let r4 = _mm512_mul_pd(r2, r2);
    let r8 = _mm512_mul_pd(r4, r4);
    let a = [0, 2, 4, 6, 8].map(|k| madd(c(k + 1), r, c(k)));
    let (b0, b1) = (madd(a[1], r2, a[0]), madd(a[3], r2, a[2]));
    let p = madd(a[4], r8, madd(b1, r4, b0));
    let er = _mm512_add_pd(splat(1.0), madd(r2, p, r));
    let bias = 1023u64.wrapping_sub(super::ROUNDER.to_bits()) as i64;
    let scale = _mm512_slli_epi64::<52>(_mm512_add_epi64(_mm512_castpd_si512(shifted), _mm512_set1_epi64(bias)));
    _mm512_mul_pd(er, _mm512_castsi512_pd(scale))
}

/// `avx2::ln4` on eight lanes.
#[inline]
#[target_feature(enable = "avx512f")]
fn ln8(x: __m512d) -> __m512d {
    let one = splat(1.0);
    let shifted = _mm512_add_epi64(_mm512_castpd_si512(x), _mm512_set1_epi64(super::REDUCTION_SHIFT as i64));
    let mantissa = _mm512_and_si512(shifted, _mm512_set1_epi64(0x000F_FFFF_FFFF_FFFF));
    let m = _mm512_castsi512_pd(_mm512_add_epi64(mantissa, _mm512_set1_epi64(super::SQRT_HALF_BITS as i64)));
    let exponent = _mm512_or_si512(_mm512_castpd_si512(splat(super::TWO_52)), _mm512_srli_epi64::<52>(shifted));
    let e = _mm512_sub_pd(_mm512_castsi512_pd(exponent), splat(super::TWO_52 + 1023.0));
    let s = _mm512_div_pd(_mm512_sub_pd(m, one), _mm512_add_pd(m, one));
    let z = _mm512_mul_pd(s, s);
    let c = |k: usize| splat(super::ATANH_SERIES[k]);
    let z2 = _mm512_mul_pd(z, z);
    let z4 = _mm512_mul_pd(z2, z2);
    let (a0, a1, a2) = (madd(c(1), z, c(0)), madd(c(3), z, c(2)), madd(c(5), z, c(4)));
    let (b0, b1) = (madd(a1, z2, a0), madd(c(6), z2, a2));
    let p = madd(b1, z4, b0);
    let two_s = _mm512_add_pd(s, s);
    let tail = madd(_mm512_mul_pd(two_s, z), p, _mm512_mul_pd(e, splat(super::LN2_LO)));
    madd(e, splat(super::LN2_HI), _mm512_add_pd(two_s, tail))
}

/// `avx2::cbrt4_start` on eight lanes: the estimate of |x|'s root and two Halley steps.
#[inline]
#[target_feature(enable = "avx512f")]
fn cbrt8_start(x: __m512d) -> __m512d {
    let a = abs8(x);
    let hi = _mm512_srli_epi64::<32>(_mm512_castpd_si512(a));
    let third = _mm512_srli_epi64::<33>(_mm512_mul_epu32(hi, _mm512_set1_epi64(0xAAAA_AAAB)));
    let biased = _mm512_add_epi64(third, _mm512_set1_epi64(super::THIRD_BIAS as i64));
    let t = _mm512_castsi512_pd(_mm512_slli_epi64::<32>(biased));
    let two = splat(2.0);
    // avx2::two_halley_steps.
    let t3 = _mm512_mul_pd(_mm512_mul_pd(t, t), t);
    let (n, d) = (madd(two, a, t3), madd(two, t3, a));
    let tn = _mm512_mul_pd(t, n);
    let u = _mm512_mul_pd(_mm512_mul_pd(tn, tn), tn);
    let v = _mm512_mul_pd(a, _mm512_mul_pd(_mm512_mul_pd(d, d), d));
    _mm512_div_pd(_mm512_mul_pd(tn, madd(two, v, u)), _mm512_mul_pd(d, madd(two, u, v)))
}

/// `avx2::cbrt4_finish` on eight lanes: the Halley correction and x's sign.
#[inline]
#[target_feature(enable = "avx512f")]
fn cbrt8_finish(x: __m512d, t: __m512d) -> __m512d {
    let a = abs8(x);
    let t3 = _mm512_mul_pd(_mm512_mul_pd(t, t), t);
    let step = _mm512_div_pd(_mm512_mul_pd(t, _mm512_sub_pd(a, t3)), madd(splat(2.0), t3, a));
    copysign8(_mm512_add_pd(t, step), x)
}

/// Where lo ≤ x < hi (false for NaN).
#[inline]
#[target_feature(enable = "avx512f")]
fn within(x: __m512d, lo: f64, hi: f64) -> __mmask8 {
    _mm512_cmp_pd_mask::<_CMP_GE_OQ>(x, splat(lo)) & _mm512_cmp_pd_mask::<_CMP_LT_OQ>(x, splat(hi))
}

/// `avx2::map4` on eight lanes, sixteen values a step.
#[inline]
#[target_feature(enable = "avx512f")]
fn map8(
    values: &mut [f64],
    kernel: impl Fn(__m512d) -> __m512d,
    fast: impl Fn(__m512d) -> __mmask8,
    fallback: fn(f64) -> f64,
    scalar: fn(f64) -> f64,
) {
    let mut chunks = values.chunks_exact_mut(16);
    for c in &mut chunks {
        // SAFETY: `c` holds exactly sixteen f64 (unaligned loads and stores).
        let (x0, x1) = unsafe { (_mm512_loadu_pd(c.as_ptr()), _mm512_loadu_pd(c.as_ptr().add(8))) };
        let lanes = fast(x0) as u32 | ((fast(x1) as u32) << 8);
        let (r0, r1) = (kernel(x0), kernel(x1));
        let slow = (lanes != 0xFFFF).then(|| <[f64; 16]>::try_from(&c[..]).unwrap_or([f64::NAN; 16]));
        // SAFETY: as above.
        unsafe {
            _mm512_storeu_pd(c.as_mut_ptr(), r0);
            _mm512_storeu_pd(c.as_mut_ptr().add(8), r1);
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

/// Values of a group of `fused8`: four vectors (LLVM vectorises the argument and finish loops
/// of 32 values, not those of 8 or 16, below its trip-count threshold).
const GROUP: usize = 32;

/// `out[i] = finish(x[i], f(arg(x[i])))` with f's eight-lane `kernel` where `fast` holds and
/// its one-value `scalar` elsewhere and for the last values short of a group: the three steps
/// of a group run together, with no passes over a block between them. The same bits as
/// `map_staged` with f's in-place kernel, `kernel` and `scalar` being the same function where
/// `fast` holds. Lanes outside are done again after their block, one by one, so that the group
/// loop makes no calls (a kernel's tables stay in registers).
#[inline]
#[target_feature(enable = "avx512f,fma")]
pub(super) fn fused8(
    x: &[f64],
    out: &mut [f64],
    arg: impl Fn(f64) -> f64,
    kernel: impl Fn(__m512d) -> __m512d,
    fast: impl Fn(__m512d) -> __mmask8,
    scalar: impl Fn(f64) -> f64,
    finish: impl Fn(f64, f64) -> f64,
) {
    let n = x.len().min(out.len());
    let (x, out) = (&x[..n], &mut out[..n]);
    let whole = n - n % GROUP;
    for (xs, os) in x[..whole].chunks(super::BLOCK).zip(out[..whole].chunks_mut(super::BLOCK)) {
        let mut slow = [0u8; super::BLOCK / 8];
        for ((xg, og), slow) in
            xs.chunks_exact(GROUP).zip(os.chunks_exact_mut(GROUP)).zip(slow.chunks_exact_mut(GROUP / 8))
        {
            let mut a = [0.0; GROUP];
            for (a, &v) in a.iter_mut().zip(xg) {
                *a = arg(v);
            }
            for (a, slow) in a.chunks_exact_mut(8).zip(slow.iter_mut()) {
                // SAFETY: `a` holds exactly eight f64 (unaligned load and store).
                let v = unsafe { _mm512_loadu_pd(a.as_ptr()) };
                *slow = !fast(v);
                unsafe { _mm512_storeu_pd(a.as_mut_ptr(), kernel(v)) };
            }
            for ((o, &v), &f) in og.iter_mut().zip(xg).zip(&a) {
                *o = finish(v, f);
            }
        }
        if slow.iter().any(|&m| m != 0) {
            for ((xc, oc), &slow) in xs.chunks_exact(8).zip(os.chunks_exact_mut(8)).zip(&slow) {
                for (i, (o, &v)) in oc.iter_mut().zip(xc).enumerate() {
                    if slow & (1 << i) != 0 {
                        *o = finish(v, scalar(arg(v)));
                    }
                }
            }
        }
    }
    for (o, &v) in out[whole..].iter_mut().zip(&x[whole..]) {
        *o = finish(v, scalar(arg(v)));
    }
}

/// `fastmath::map_ln` on eight lanes, the steps fused (`fused8`; the same bits).
#[target_feature(enable = "avx512f,fma")]
pub(super) fn map_ln(x: &[f64], out: &mut [f64], arg: impl Fn(f64) -> f64, finish: impl Fn(f64, f64) -> f64) {
    let fast = |x| within(x, f64::MIN_POSITIVE, f64::INFINITY);
    fused8(x, out, arg, |x| ln8(x), fast, super::ln, finish);
}

/// `fastmath::map_exp` on eight lanes, the steps fused (`fused8`; the same bits).
#[target_feature(enable = "avx512f,fma")]
pub(super) fn map_exp(x: &[f64], out: &mut [f64], arg: impl Fn(f64) -> f64, finish: impl Fn(f64, f64) -> f64) {
    let fast = |x| _mm512_cmp_pd_mask::<_CMP_LE_OQ>(abs8(x), splat(super::EXP_LIMIT));
    fused8(x, out, arg, |x| exp8(x), fast, super::exp, finish);
}

/// `fastmath::map_staged` with its glue loops compiled for AVX-512F (plain arithmetic, never
/// fused: the same roundings as the plain build).
#[target_feature(enable = "avx512f")]
pub(super) fn map_staged(
    x: &[f64],
    out: &mut [f64],
    arg: impl Fn(f64) -> f64,
    kernel: impl Fn(&mut [f64]),
    finish: impl Fn(f64, f64) -> f64,
) {
    super::map_staged_blocks(x, out, arg, kernel, finish)
}

/// `fastmath::map_rows_into` with its loop compiled for AVX-512F (the same bits, as there).
#[target_feature(enable = "avx512f")]
pub(super) fn map_rows_into<const N: usize, const M: usize>(
    src: &[f64],
    dst: &mut [std::mem::MaybeUninit<f64>],
    f: &impl Fn([f64; N]) -> [f64; M],
) {
    super::rows_loop(src, dst, f)
}

/// `fastmath::ln_in_place` on eight lanes (the caller checks `available`).
#[target_feature(enable = "avx512f")]
pub(super) fn ln_in_place(values: &mut [f64]) {
    map8(values, |x| ln8(x), |x| within(x, f64::MIN_POSITIVE, f64::INFINITY), f64::ln, super::ln);
}

/// `fastmath::exp_in_place` on eight lanes (the caller checks `available`).
#[target_feature(enable = "avx512f")]
pub(super) fn exp_in_place(values: &mut [f64]) {
    let fast = |x| _mm512_cmp_pd_mask::<_CMP_LE_OQ>(abs8(x), splat(super::EXP_LIMIT));
    map8(values, |x| exp8(x), fast, f64::exp, super::exp);
}

/// Eight f64 lanes of an AVX-512 register: `lanes::Lanes` on eight lanes (see the module's
/// notes). Exists only inside `map_lanes_staged` on a CPU with AVX-512F.
#[derive(Clone, Copy)]
pub struct Lanes(__m512d);

/// A lane-wise condition, from a comparison of [`Lanes`].
#[derive(Clone, Copy)]
pub struct Mask(__mmask8);

macro_rules! lanes_op {
    ($trait:ident, $method:ident, $intrinsic:ident) => {
        impl std::ops::$trait for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, other: Lanes) -> Lanes {
                // SAFETY: a Lanes exists only where the CPU has AVX-512F (module notes).
                Lanes(unsafe { $intrinsic(self.0, other.0) })
            }
        }
    };
}

lanes_op!(Add, add, _mm512_add_pd);
lanes_op!(Sub, sub, _mm512_sub_pd);
lanes_op!(Mul, mul, _mm512_mul_pd);
lanes_op!(Div, div, _mm512_div_pd);

// SAFETY (every method): a Lanes or Mask exists only where the CPU has AVX-512F, AVX2 and FMA.
impl Lanes {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(self, v: f64) -> Lanes {
        Lanes(unsafe { splat(v) })
    }

    /// Where `self < other` (false where either is NaN).
    #[inline(always)]
    pub fn lt(self, other: Lanes) -> Mask {
        Mask(unsafe { _mm512_cmp_pd_mask::<_CMP_LT_OQ>(self.0, other.0) })
    }

    /// Where `self <= other` (false where either is NaN).
    #[inline(always)]
    pub fn le(self, other: Lanes) -> Mask {
        Mask(unsafe { _mm512_cmp_pd_mask::<_CMP_LE_OQ>(self.0, other.0) })
    }

    /// |self|.
    #[inline(always)]
    pub fn abs(self) -> Lanes {
        Lanes(unsafe { abs8(self.0) })
    }

    /// The magnitude of `self` with the sign of `sign`.
    #[inline(always)]
    pub fn copysign(self, sign: Lanes) -> Lanes {
        Lanes(unsafe { copysign8(self.0, sign.0) })
    }

    /// `lanes::Lanes::ln_times`: p·ln(self), and where `self` is normal, positive and finite.
    #[inline(always)]
    pub fn ln_times(self, p: f64) -> (Lanes, Mask) {
        unsafe {
            let normal = within(self.0, f64::MIN_POSITIVE, f64::INFINITY);
            (Lanes(_mm512_mul_pd(splat(p), ln8(self.0))), Mask(normal))
        }
    }

    /// `lanes::Lanes::exp`: e^self, and where |self| is within the exponential's range.
    #[inline(always)]
    pub fn exp(self) -> (Lanes, Mask) {
        unsafe {
            let in_range = _mm512_cmp_pd_mask::<_CMP_LE_OQ>(abs8(self.0), splat(super::EXP_LIMIT));
            (Lanes(exp8(self.0)), Mask(in_range))
        }
    }

    /// `lanes::Lanes::cbrt_start`.
    #[inline(always)]
    pub fn cbrt_start(self) -> (Lanes, Mask) {
        unsafe {
            let fast = within(abs8(self.0), super::FAST_MIN, super::FAST_MAX);
            (Lanes(cbrt8_start(self.0)), Mask(fast))
        }
    }

    /// `lanes::Lanes::cbrt_finish`.
    #[inline(always)]
    pub fn cbrt_finish(self, t: Lanes) -> (Lanes, Mask) {
        (Lanes(unsafe { cbrt8_finish(self.0, t.0) }), Mask(0xFF))
    }
}

impl Mask {
    /// `if_true` where the condition holds, else `if_false`.
    #[inline(always)]
    pub fn select(self, if_true: Lanes, if_false: Lanes) -> Lanes {
        Lanes(unsafe { _mm512_mask_blend_pd(self.0, if_false.0, if_true.0) })
    }

    /// Where both hold.
    #[inline(always)]
    pub fn and(self, other: Mask) -> Mask {
        Mask(self.0 & other.0)
    }

    #[inline(always)]
    fn all(self) -> bool {
        self.0 == 0xFF
    }
}

/// `lanes::map_lanes_staged` on eight lanes (called from the AVX-512 body of a `lanes_fn!`,
/// which checked `available`).
pub fn map_lanes_staged(
    x: &[f64],
    out: &mut [f64],
    first: impl Fn(Lanes) -> (Lanes, Mask),
    second: impl Fn(Lanes, Lanes) -> (Lanes, Mask),
    scalar: impl Fn(f64) -> f64,
) {
    let n = out.len().min(x.len());
    // SAFETY: the CPU has AVX-512F (the caller's check); both slices hold n values and do not
    // overlap (a shared and an exclusive borrow).
    unsafe { staged(x.as_ptr(), out.as_mut_ptr(), n, first, second, scalar) }
}

/// `map_lanes_staged` with `values` as both input and output.
pub fn map_lanes_staged_in_place(
    values: &mut [f64],
    first: impl Fn(Lanes) -> (Lanes, Mask),
    second: impl Fn(Lanes, Lanes) -> (Lanes, Mask),
    scalar: impl Fn(f64) -> f64,
) {
    let p = values.as_mut_ptr();
    // SAFETY: as `map_lanes_staged`; one pointer for reading and writing.
    unsafe { staged(p, p, values.len(), first, second, scalar) }
}

/// `lanes::staged_loop` on eight lanes, sixteen values a step.
///
/// # Safety
/// The CPU has AVX-512F, AVX2 and FMA; `src` is readable and `dst` writable for n values; the
/// two are either the same pointer or do not overlap.
#[target_feature(enable = "avx512f,avx2,fma")]
unsafe fn staged(
    src: *const f64,
    dst: *mut f64,
    n: usize,
    first: impl Fn(Lanes) -> (Lanes, Mask),
    second: impl Fn(Lanes, Lanes) -> (Lanes, Mask),
    scalar: impl Fn(f64) -> f64,
) {
    // SAFETY: the caller's promises.
    unsafe { super::lanes::staged_loop(src, dst, n, first, second, scalar) }
}

impl super::lanes::StagedLanes for Lanes {
    type Mask = Mask;
    const LANES: usize = 8;
    #[inline(always)]
    unsafe fn load(p: *const f64) -> Self {
        // SAFETY: the caller's promise.
        Lanes(unsafe { _mm512_loadu_pd(p) })
    }
    #[inline(always)]
    unsafe fn store(self, p: *mut f64) {
        // SAFETY: the caller's promise.
        unsafe { _mm512_storeu_pd(p, self.0) }
    }
    #[inline(always)]
    fn both(a: Mask, b: Mask) -> bool {
        a.and(b).all()
    }
}

// (two vectors of eight a step: 32 steps a block, one bit each in `redo`)
const _: () = assert!(super::lanes::STAGE_BLOCK / 16 <= u64::BITS as usize);

#[cfg(test)]
mod tests {
    use super::*;

    /// Values over every branch: normal magnitudes of both signs from 10⁻³⁰⁰ to 10³⁰⁰, the
    /// exponential's range and past it, zeros, subnormals, infinities and NaN.
    fn values() -> Vec<f64> {
        let mut v: Vec<f64> = (0..20_000).map(|i| 10f64.powf(-300.0 + 600.0 * i as f64 / 20_000.0)).collect();
        v.extend((0..20_000).map(|i| -750.0 + 1500.0 * i as f64 / 20_000.0));
        v.extend([0.0, -0.0, 5e-324, -1e-310, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1.0, 2.0, 0.5]);
        let negatives: Vec<f64> = v.iter().map(|x| -x).collect();
        v.extend(negatives);
        v
    }

    fn same_bits(a: &[f64], b: &[f64], what: &str) {
        for (k, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()), "{what} {k}: {x} {y}");
        }
    }

    #[test]
    fn eight_lanes_give_the_four_lane_bits() {
        if !available() {
            eprintln!("no AVX-512F on this CPU (or CHROMATA_AVX512=0): nothing to compare");
            return;
        }
        let v = values();
        let (mut wide, mut four) = (v.clone(), v.clone());
        // SAFETY: `available` checked AVX-512F, AVX2 and FMA.
        unsafe {
            ln_in_place(&mut wide);
            super::super::avx2::ln_in_place(&mut four);
        }
        same_bits(&wide, &four, "ln");
        let (mut wide, mut four) = (v.clone(), v.clone());
        unsafe {
            exp_in_place(&mut wide);
            super::super::avx2::exp_in_place(&mut four);
        }
        same_bits(&wide, &four, "exp");
        // The staged maps with the power's and the cube root's stages, against the scalar
        // functions (the four-lane kernels' first lanes).
        for p in [2.4, 1.0 / 2.4, 0.45, -1.5] {
            let mut out = vec![0.0; v.len()];
            map_lanes_staged(
                &v,
                &mut out,
                |x| x.abs().ln_times(p),
                |x, t| {
                    let (power, ok) = t.exp();
                    (x.lt(x.splat(0.0)).select(x.splat(f64::NAN), power), ok)
                },
                |a| super::super::powf(a, p),
            );
            let scalar: Vec<f64> = v.iter().map(|&a| super::super::powf(a, p)).collect();
            same_bits(&out, &scalar, "powf");
        }
        let mut roots = v.clone();
        map_lanes_staged_in_place(&mut roots, |x| x.cbrt_start(), |x, t| x.cbrt_finish(t), super::super::cbrt);
        let scalar: Vec<f64> = v.iter().map(|&a| super::super::cbrt(a)).collect();
        same_bits(&roots, &scalar, "cbrt");
        // And the dispatching slice functions, which take these kernels here.
        let mut out = vec![0.0; v.len()];
        for p in [2.4, 3.0, -2.0] {
            super::super::powf_slice(&v, p, &mut out);
            same_bits(&out, &v.iter().map(|&a| super::super::powf(a, p)).collect::<Vec<_>>(), "powf_slice");
        }
    }
}
