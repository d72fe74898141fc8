//! The 8/16-bit RGB kernel of `Pipeline::apply_int` on CPUs with AVX-512: decode → 3×3 matrix →
//! encode → dither → quantise, sixteen values an instruction, with the transfer curves
//! computed, not looked up.
//!
//! Why arithmetic: on an AVX-512 CPU (measured on Zen 5) a table lookup costs 0.2–0.4 ns a
//! value whether by scalar loads or by gathers, and the table kernel makes two a value; a
//! float32 power on sixteen lanes (exponent and mantissa by `vgetexpps`/`vgetmantps`, log₂ of
//! the mantissa and 2^fraction by polynomials, `vscalefps`) costs less, and four of them
//! interleaved keep the FMA pipes busy despite the polynomials' dependency chains.
//!
//! Accuracy: the polynomials are least-squares fits on Chebyshev nodes (log₂(1 + f)/f of degree
//! 7 on [√½ − 1, √2 − 1], max error 2.9e-7; 2^t of degree 5 on [−½, ½], 7.7e-8), so a power is
//! within ~5e-7 relative of the exact one, about 0.03 of a 16-bit code after the encoding: the
//! result is within ½ LSB + 0.05 of the exact float64 pipeline before the dither, on every code
//! of every channel (tested for sRGB, Rec.709, Rec.2020, Display P3, Adobe RGB and ProPhoto).
//! The curves are the `ToePower` form (a linear toe and a shifted power); the others, gamut
//! mapping and pixel counts that are not a multiple of 64 keep the table path. The results
//! differ from the table path's (AVX2 or scalar) by at most a code where either rounds the
//! other way; they do not depend on the thread count.

use super::pipeline::{HighlightBlend, IntSample};
use super::transfer::ToePower;
use std::arch::x86_64::*;

/// log₂(1 + f)/f on [√½ − 1, √2 − 1], ascending powers of f (degree 8, max error 4.4e-8).
/// (Fitted coefficients, as float32 rounds them: the first is near log₂ e, not it.)
#[allow(clippy::approx_constant, clippy::excessive_precision)]
const LOG2: [f32; 9] = [
    1.442_695,
    -0.721_347_33,
    0.480_910_6,
    -0.360_704_84,
    0.287_918_33,
    -0.238_920_35,
    0.215_669_86,
    -0.207_421_03,
    0.126_148_46,
];
/// 2^t on [−½, ½], ascending powers of t (degree 6, max error 1.9e-9).
#[allow(clippy::approx_constant, clippy::excessive_precision)]
const EXP2: [f32; 7] = [1.0, 0.693_147_2, 0.240_226_5, 0.055_503_272, 0.009_618_025, 0.001_340_043_3, 0.000_154_697_32];

/// Values per step: four vectors, interleaved so that their dependency chains overlap.
pub const STEP: usize = 64;

/// The pixel counts the kernel takes are multiples of this: whole steps of `decode` and
/// `encode` (64 values) and whole groups of 16 pixels of `mix`.
pub const PIXELS: usize = 64;

/// A curve in float32, as the kernel uses it.
#[derive(Clone, Copy, Debug)]
pub struct Curve {
    a: f32,
    p: f32,
    toe: f32,
    slope: f32,
    toe_decoded: f32,
}

impl Curve {
    /// The float32 constants of a toe-power curve.
    pub fn new(c: ToePower) -> Curve {
        Curve {
            a: c.a as f32,
            p: c.p as f32,
            toe: c.toe as f32,
            slope: c.slope as f32,
            toe_decoded: c.toe_decoded as f32,
        }
    }
}

/// Whether this kernel runs: the CPU has AVX-512 F, BW, DQ and VL, and the eight-lane kernels
/// are on (`fastmath::wide::available`: `CHROMATA_AVX512=0` turns both off, the table path
/// runs). Read once.
pub fn available() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(|| {
        crate::fastmath::wide::available()
            && std::arch::is_x86_feature_detected!("avx512bw")
            && std::arch::is_x86_feature_detected!("avx512dq")
            && std::arch::is_x86_feature_detected!("avx512vl")
    })
}

/// x^p for four vectors of positive, finite, normal x.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl")]
fn pow4(x: [__m512; 4], p: f32) -> [__m512; 4] {
    let (half, one, sqrt2, p) =
        (_mm512_set1_ps(0.5), _mm512_set1_ps(1.0), _mm512_set1_ps(std::f32::consts::SQRT_2), _mm512_set1_ps(p));
    // x = m·2^e with m ∈ [1, 2), then m ∈ [√½, √2) so that f = m − 1 is small either side.
    let mut e = x.map(|x| _mm512_getexp_ps(x));
    let mut f = x.map(|x| _mm512_getmant_ps::<_MM_MANT_NORM_1_2, _MM_MANT_SIGN_ZERO>(x));
    for k in 0..4 {
        let big = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(f[k], sqrt2);
        f[k] = _mm512_sub_ps(_mm512_mask_mul_ps(f[k], big, f[k], half), one);
        e[k] = _mm512_mask_add_ps(e[k], big, e[k], one);
    }
    // The polynomials by Estrin's scheme (pairs, then pairs of pairs): dependency chains of
    // 3–4 multiply-adds, not Horner's 8 and 6, so that the out-of-order core overlaps vectors.
    let c = |v: f32| _mm512_set1_ps(v);
    let mut r = f;
    for k in 0..4 {
        let (f1, f2) = (f[k], _mm512_mul_ps(f[k], f[k]));
        let f4 = _mm512_mul_ps(f2, f2);
        let p01 = _mm512_fmadd_ps(c(LOG2[1]), f1, c(LOG2[0]));
        let p23 = _mm512_fmadd_ps(c(LOG2[3]), f1, c(LOG2[2]));
        let p45 = _mm512_fmadd_ps(c(LOG2[5]), f1, c(LOG2[4]));
        let p67 = _mm512_fmadd_ps(c(LOG2[7]), f1, c(LOG2[6]));
        let high = _mm512_fmadd_ps(c(LOG2[8]), f4, _mm512_fmadd_ps(p67, f2, p45));
        let q = _mm512_fmadd_ps(high, f4, _mm512_fmadd_ps(p23, f2, p01));
        // p·log₂ x = p·e + p·f·q = n + t, n an integer and |t| ≤ ½, with t from p·e − n by
        // one rounding (a fused multiply-add) rather than from the rounded p·log₂ x, whose
        // error grows with |e|; x^p = 2^t·2^n.
        let pfq = _mm512_mul_ps(p, _mm512_mul_ps(f1, q));
        let n =
            _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(_mm512_fmadd_ps(p, e[k], pfq));
        let t = _mm512_add_ps(_mm512_fmsub_ps(p, e[k], n), pfq);
        let t2 = _mm512_mul_ps(t, t);
        let p01 = _mm512_fmadd_ps(c(EXP2[1]), t, c(EXP2[0]));
        let p23 = _mm512_fmadd_ps(c(EXP2[3]), t, c(EXP2[2]));
        let p45 = _mm512_fmadd_ps(c(EXP2[5]), t, c(EXP2[4]));
        let high = _mm512_fmadd_ps(c(EXP2[6]), t2, p45);
        let q = _mm512_fmadd_ps(_mm512_fmadd_ps(high, t2, p23), t2, p01);
        r[k] = _mm512_scalef_ps(q, n);
    }
    r
}

/// Sixteen codes from `p` as integers (`T` is u8 or u16, the sealed `IntSample`).
///
/// # Safety
/// `p` is valid for 16 reads.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl")]
unsafe fn load<T: IntSample>(p: *const T) -> __m512i {
    // SAFETY: the caller's promise; one byte per u8 code, two per u16 code.
    unsafe {
        if T::MAX == 255 {
            _mm512_cvtepu8_epi32(_mm_loadu_si128(p as *const __m128i))
        } else {
            _mm512_cvtepu16_epi32(_mm256_loadu_si256(p as *const __m256i))
        }
    }
}

/// Sixteen codes (each in [0, `T::MAX`]) to `p`, by unsigned saturating narrowing.
///
/// # Safety
/// `p` is valid for 16 writes.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl")]
unsafe fn store<T: IntSample>(p: *mut T, v: __m512i) {
    // SAFETY: the caller's promise.
    unsafe {
        if T::MAX == 255 {
            _mm_storeu_si128(p as *mut __m128i, _mm512_cvtusepi32_epi8(v))
        } else {
            _mm256_storeu_si256(p as *mut __m256i, _mm512_cvtusepi32_epi16(v))
        }
    }
}

/// Decodes the codes (`codes.len()` a multiple of `STEP`) into `lin`: code/max, then the
/// curve's decoding (None: linear codes), the code's scaling folded into the curve's.
///
/// # Safety
/// The CPU has AVX-512 F, BW, DQ and VL (`available`); `lin.len() ≥ codes.len()`.
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl")]
pub unsafe fn decode<T: IntSample>(codes: &[T], lin: &mut [f32], curve: Option<Curve>) {
    assert!(codes.len().is_multiple_of(STEP) && lin.len() >= codes.len());
    let max = T::MAX as f32;
    for j in (0..codes.len()).step_by(STEP) {
        // SAFETY: j + 16k + 16 ≤ codes.len() (a multiple of STEP).
        let code: [__m512; 4] =
            std::array::from_fn(|k| _mm512_cvtepi32_ps(unsafe { load(codes.as_ptr().add(j + 16 * k)) }));
        let x = match curve {
            None => code.map(|c| _mm512_mul_ps(c, _mm512_set1_ps(1.0 / max))),
            Some(c) => {
                // The power's argument (y + a − 1)/a of y = code/max, kept normal (the toe's
                // codes take the toe below).
                let (scale, offset) = (_mm512_set1_ps(1.0 / (max * c.a)), _mm512_set1_ps((c.a - 1.0) / c.a));
                let u =
                    code.map(|v| _mm512_max_ps(_mm512_fmadd_ps(v, scale, offset), _mm512_set1_ps(f32::MIN_POSITIVE)));
                let mut x = pow4(u, 1.0 / c.p);
                let (toe, slope) = (_mm512_set1_ps(c.toe_decoded * max), _mm512_set1_ps(1.0 / (max * c.slope)));
                for k in 0..4 {
                    let below = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(code[k], toe);
                    x[k] = _mm512_mask_mul_ps(x[k], below, code[k], slope);
                }
                x
            }
        };
        for (k, x) in x.iter().enumerate() {
            // SAFETY: as the loads; lin.len() ≥ codes.len().
            unsafe { _mm512_storeu_ps(lin.as_mut_ptr().add(j + 16 * k), *x) };
        }
    }
}

/// The matrix `m` on the interleaved RGB pixels of `lin` (a multiple of 16 pixels), in place,
/// with the highlight blend `highlights` for the pixels whose smallest input channel exceeds
/// its knee (computed as the table path computes it, pixel by pixel, so that a pixel's result
/// does not depend on its neighbours). Returns how many pixels came out with a channel outside
/// [0, 1] (the encoded values are outside it exactly then: the curves are increasing with
/// f(0) = 0 and f(1) = 1).
///
/// # Safety
/// The CPU has AVX-512 F, BW, DQ and VL (`available`).
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl")]
pub unsafe fn mix(lin: &mut [f32], m: &[[f32; 3]; 3], highlights: Option<HighlightBlend>) -> usize {
    assert!(lin.len().is_multiple_of(48));
    let idx = |v: [i32; 16]| {
        _mm512_setr_epi32(
            v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13], v[14], v[15],
        )
    };
    // The planes of 16 pixels from three vectors: elements of the first two, then the third's.
    let (r01, r2) = (
        idx([0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 0, 0, 0, 0, 0]),
        idx([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 17, 20, 23, 26, 29]),
    );
    let (g01, g2) = (
        idx([1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 0, 0, 0, 0, 0]),
        idx([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 18, 21, 24, 27, 30]),
    );
    let (b01, b2) = (
        idx([2, 5, 8, 11, 14, 17, 20, 23, 26, 29, 0, 0, 0, 0, 0, 0]),
        idx([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 16, 19, 22, 25, 28, 31]),
    );
    // And back: each output vector from the r and g planes, then the b plane's elements.
    let (o0, o0b) = (
        idx([0, 16, 0, 1, 17, 0, 2, 18, 0, 3, 19, 0, 4, 20, 0, 5]),
        idx([0, 1, 16, 3, 4, 17, 6, 7, 18, 9, 10, 19, 12, 13, 20, 15]),
    );
    let (o1, o1b) = (
        idx([21, 0, 6, 22, 0, 7, 23, 0, 8, 24, 0, 9, 25, 0, 10, 26]),
        idx([0, 21, 2, 3, 22, 5, 6, 23, 8, 9, 24, 11, 12, 25, 14, 15]),
    );
    let (o2, o2b) = (
        idx([0, 11, 27, 0, 12, 28, 0, 13, 29, 0, 14, 30, 0, 15, 31, 0]),
        idx([26, 1, 2, 27, 4, 5, 28, 7, 8, 29, 10, 11, 30, 13, 14, 31]),
    );
    let mm = m.map(|row| row.map(|v| _mm512_set1_ps(v)));
    let (zero, one) = (_mm512_setzero_ps(), _mm512_set1_ps(1.0));
    let knee = highlights.map(|h| _mm512_set1_ps(h.knee));
    let mut clipped = 0;
    for pixels in lin.chunks_exact_mut(48) {
        // SAFETY: 48 floats in the chunk.
        let [v0, v1, v2] = [0, 16, 32].map(|o| unsafe { _mm512_loadu_ps(pixels.as_ptr().add(o)) });
        let r = _mm512_permutex2var_ps(_mm512_permutex2var_ps(v0, r01, v1), r2, v2);
        let g = _mm512_permutex2var_ps(_mm512_permutex2var_ps(v0, g01, v1), g2, v2);
        let b = _mm512_permutex2var_ps(_mm512_permutex2var_ps(v0, b01, v1), b2, v2);
        // m·(r, g, b) as the scalar path sums it: (m0·r + m1·g) + m2·b, the products rounded.
        let row = |w: &[__m512; 3]| {
            _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(w[0], r), _mm512_mul_ps(w[1], g)), _mm512_mul_ps(w[2], b))
        };
        let (mut x, mut y, mut z) = (row(&mm[0]), row(&mm[1]), row(&mm[2]));
        if let (Some(h), Some(knee)) = (highlights, knee) {
            let above = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(_mm512_min_ps(_mm512_min_ps(r, g), b), knee);
            if above != 0 {
                // The few pixels above the knee, one by one.
                let [pr, pg, pb, mut px, mut py, mut pz] = [r, g, b, x, y, z].map(|v| {
                    let mut a = [0f32; 16];
                    // SAFETY: 16 floats in a.
                    unsafe { _mm512_storeu_ps(a.as_mut_ptr(), v) };
                    a
                });
                for lane in (0..16).filter(|&l| above & (1 << l) != 0) {
                    let o = h.apply([pr[lane], pg[lane], pb[lane]], [px[lane], py[lane], pz[lane]]);
                    (px[lane], py[lane], pz[lane]) = (o[0], o[1], o[2]);
                }
                // SAFETY: 16 floats in each.
                (x, y, z) = unsafe {
                    (_mm512_loadu_ps(px.as_ptr()), _mm512_loadu_ps(py.as_ptr()), _mm512_loadu_ps(pz.as_ptr()))
                };
            }
        }
        let inside = |v: __m512| _mm512_cmp_ps_mask::<_CMP_GE_OQ>(v, zero) & _mm512_cmp_ps_mask::<_CMP_LE_OQ>(v, one);
        clipped += (!(inside(x) & inside(y) & inside(z))).count_ones() as usize;
        let w0 = _mm512_permutex2var_ps(_mm512_permutex2var_ps(x, o0, y), o0b, z);
        let w1 = _mm512_permutex2var_ps(_mm512_permutex2var_ps(x, o1, y), o1b, z);
        let w2 = _mm512_permutex2var_ps(_mm512_permutex2var_ps(x, o2, y), o2b, z);
        for (o, w) in [(0, w0), (16, w1), (32, w2)] {
            // SAFETY: as the loads.
            unsafe { _mm512_storeu_ps(pixels.as_mut_ptr().add(o), w) };
        }
    }
    clipped
}

/// Encodes the linear values of `lin` (a multiple of `STEP`) by the curve (None: linear) and
/// quantises them into `dst`: v·max + noise + ½, truncated, saturated to [0, max], with the
/// block's dither `noise` when given. Values are clamped to [0, 1] first (NaN to 0): the codes
/// of values outside are 0 and max either way.
///
/// # Safety
/// The CPU has AVX-512 F, BW, DQ and VL (`available`); `dst` and `noise` (if given) are at
/// least as long as `lin`.
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl")]
pub unsafe fn encode<T: IntSample>(lin: &[f32], dst: &mut [T], curve: Option<Curve>, noise: Option<&[f32]>) {
    assert!(lin.len().is_multiple_of(STEP) && dst.len() >= lin.len() && noise.is_none_or(|n| n.len() >= lin.len()));
    // SAFETY: the caller's promise and the lengths asserted; one loop per case, so that the
    // noise's presence is not tested per vector.
    unsafe {
        match noise {
            Some(noise) => encode_with::<T, true>(lin, dst, curve, noise),
            None => encode_with::<T, false>(lin, dst, curve, &[]),
        }
    }
}

/// `encode`, with the dither (`DITHER`: `noise` as long as `lin`) or without.
///
/// # Safety
/// As `encode`.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl")]
unsafe fn encode_with<T: IntSample, const DITHER: bool>(
    lin: &[f32],
    dst: &mut [T],
    curve: Option<Curve>,
    noise: &[f32],
) {
    let (zero, one, max, half) =
        (_mm512_setzero_ps(), _mm512_set1_ps(1.0), _mm512_set1_ps(T::MAX as f32), _mm512_set1_ps(0.5));
    for j in (0..lin.len()).step_by(STEP) {
        // SAFETY: j + 16k + 16 ≤ lin.len(). max(·, tiny) sends NaN and negatives to a positive
        // normal (the power's domain), whose code is 0.
        let x: [__m512; 4] = std::array::from_fn(|k| {
            let v = unsafe { _mm512_loadu_ps(lin.as_ptr().add(j + 16 * k)) };
            _mm512_min_ps(_mm512_max_ps(v, _mm512_set1_ps(f32::MIN_POSITIVE)), one)
        });
        let e = match curve {
            None => x,
            Some(c) => {
                let mut e = pow4(x, c.p);
                for k in 0..4 {
                    let power = _mm512_fmsub_ps(_mm512_set1_ps(c.a), e[k], _mm512_set1_ps(c.a - 1.0));
                    let toe = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(x[k], _mm512_set1_ps(c.toe));
                    e[k] = _mm512_mask_mul_ps(power, toe, x[k], _mm512_set1_ps(c.slope));
                }
                e
            }
        };
        for (k, e) in e.iter().enumerate() {
            let at = j + 16 * k;
            // SAFETY: noise.len() ≥ lin.len() with the dither (asserted by `encode`).
            let offset =
                if DITHER { _mm512_add_ps(unsafe { _mm512_loadu_ps(noise.as_ptr().add(at)) }, half) } else { half };
            // e ∈ [0, 1 + ε]: the code before truncation is ≥ 0 (the noise ≥ −½) and at most
            // max + 1, which the unsigned saturating narrowing brings back to max.
            let y = _mm512_max_ps(_mm512_fmadd_ps(*e, max, offset), zero);
            // SAFETY: dst.len() ≥ lin.len().
            unsafe { store(dst.as_mut_ptr().add(at), _mm512_cvttps_epu32(y)) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rgb::gamut::Gamut;
    use crate::rgb::pipeline::Pipeline;
    use crate::rgb::{color_space, transfer::Transfer};

    #[test]
    fn the_power_is_within_a_hundredth_of_a_16_bit_code() {
        // Against f64's powf on 2²² points of (0, 1), for the exponents of the curves the
        // kernel takes (sRGB, BT.709/2020, BT.1886, ROMM, Adobe RGB's 563/256, 2.2), both ways.
        if !available() {
            return;
        }
        for g in [2.4, 1.0 / 0.45, 1.8, 2.2, 563.0 / 256.0] {
            for p in [g, 1.0 / g] {
                let mut worst = 0.0f64;
                for k in (0u32..1 << 22).step_by(STEP) {
                    let xs: [f32; STEP] = std::array::from_fn(|j| ((k + j as u32) as f32 + 0.5) / (1u32 << 22) as f32);
                    // SAFETY: the CPU has the features (checked above); 64 floats in xs.
                    let r =
                        unsafe { pow4(std::array::from_fn(|q| _mm512_loadu_ps(xs.as_ptr().add(16 * q))), p as f32) };
                    let mut out = [0f32; STEP];
                    for (q, r) in r.iter().enumerate() {
                        // SAFETY: as above.
                        unsafe { _mm512_storeu_ps(out.as_mut_ptr().add(16 * q), *r) };
                    }
                    for (x, o) in xs.iter().zip(out) {
                        worst = worst.max((o as f64 - (*x as f64).powf(p as f32 as f64)).abs() * 65535.0);
                    }
                }
                assert!(worst < 0.01, "x^{p}: {worst} of a code");
            }
        }
    }

    #[test]
    fn the_codes_of_every_channel_are_within_half_a_code_of_the_exact_pipeline() {
        // Issue 16's bar on the arithmetic kernel: sRGB to each space and each space to sRGB,
        // every code of each channel alone and as a grey (and with the other channels at their
        // maximum), against the float64 pipeline on code/max: rounded, within ½ code + 0.02
        // (the power's error and float32's); dithered, within 1 code + 0.02; the same clip count
        // as the float64 pipeline's.
        if !available() {
            return;
        }
        fn check<T: IntSample + Into<u32> + Default + Copy>(p: &Pipeline, label: &str, step: usize) {
            let top = T::MAX;
            let mut codes = Vec::new();
            for k in (0..=top).step_by(step) {
                for pixel in [[k, 0, 0], [0, k, 0], [0, 0, k], [k, k, k]] {
                    codes.extend(pixel.map(T::from_u32));
                }
            }
            run(p, label, codes, [0.52, 1.02]);
            // Saturated colours, whose channels cancel in the matrix to near 0, where the
            // encodings are steepest: float32's rounding of the sum shows (the tables' kernel,
            // with the same matrix arithmetic, measured 0.535 codes rounded, this one 0.558).
            let mut codes = Vec::new();
            for k in (0..=top).step_by(step) {
                for pixel in [[k, top, top], [top, k, top], [top, top, k], [top, k, 0]] {
                    codes.extend(pixel.map(T::from_u32));
                }
            }
            run(p, label, codes, [0.6, 1.1]);
        }
        fn run<T: IntSample + Into<u32> + Default + Copy>(p: &Pipeline, label: &str, codes: Vec<T>, bounds: [f64; 2]) {
            let top = T::MAX;
            let exact: Vec<[f64; 3]> = codes
                .chunks_exact(3)
                .map(|c| p.apply_pixel(std::array::from_fn(|k| c[k].into() as f64 / top as f64)))
                .collect();
            // The clip count: every pixel clearly outside [0, 1], and perhaps those within
            // float32's rounding of it.
            let outside =
                |margin: f64| exact.iter().filter(|o| !o.iter().all(|v| (-margin..=1.0 + margin).contains(v))).count();
            let (fewest, most) = (outside(1e-6), outside(-1e-6));
            for (seed, bound) in [(None, bounds[0]), (Some(0x5EED), bounds[1])] {
                let mut out = vec![T::default(); codes.len()];
                let clipped = p.apply_int(&codes, &mut out, 3, seed);
                let mut worst = 0.0f64;
                for ((o, e), c) in out.chunks_exact(3).zip(&exact).zip(codes.chunks_exact(3)) {
                    for k in 0..3 {
                        let d = (o[k].into() as f64 - e[k].clamp(0.0, 1.0) * top as f64).abs();
                        assert!(
                            d <= bound,
                            "{label}, {top}, seed {seed:?}: {:?} gave {:?}, exact {:?}",
                            c.iter().map(|&v| v.into()).collect::<Vec<u32>>(),
                            o.iter().map(|&v| v.into()).collect::<Vec<u32>>(),
                            e.map(|v| v * top as f64)
                        );
                        worst = worst.max(d);
                    }
                }
                assert!(worst <= bound, "{label} {top} seed {seed:?}: {worst} codes");
                assert!((fewest..=most).contains(&clipped), "{label}: {clipped} clipped, not {fewest}–{most}");
            }
        }
        let srgb = color_space("sRGB").unwrap();
        for name in ["sRGB", "Rec.709", "Rec.2020", "Display P3", "Adobe RGB (1998)", "ProPhoto RGB"] {
            let other = color_space(name).unwrap();
            for (from, to) in [(&srgb, &other), (&other, &srgb)] {
                let p = Pipeline::new(from.transfer, to.xyz_to_rgb * from.rgb_to_xyz, Gamut::Keep, to.transfer);
                let label = format!("{} → {}", from.name, to.name);
                check::<u8>(&p, &label, 1);
                // Every 16-bit code for sRGB → Rec.2020, every 13th for the others in a debug
                // build (the Python tests take every code of all of them through RGB_to_RGB).
                let every = to.name == "Rec.2020" || !cfg!(debug_assertions);
                check::<u16>(&p, &label, if every { 1 } else { 13 });
            }
        }
        // Linear codes either side.
        let p = Pipeline::new(Transfer::Linear, srgb.xyz_to_rgb * srgb.rgb_to_xyz, Gamut::Keep, Transfer::Srgb);
        check::<u16>(&p, "linear → sRGB", 3);
        let p = Pipeline::new(Transfer::Srgb, srgb.rgb_to_xyz, Gamut::Keep, Transfer::Linear);
        check::<u16>(&p, "sRGB → linear XYZ", 3);
    }

    #[test]
    fn the_arithmetic_kernel_is_within_a_code_of_the_tables_and_the_same_for_any_split() {
        // The same image by the tables (`with_table_kernels`) and by this kernel, with highlight
        // preservation, in place and not,
        // and in two runs of different lengths (the thread split): within 1 code of the tables;
        // the same codes in place and for any split.
        if !available() {
            return;
        }
        let m = crate::math::Mat3([[1.6, -0.1, 0.0], [0.0, 0.9, 0.1], [-0.2, 0.0, 1.3]]);
        for highlights in [false, true] {
            let mut p = Pipeline::new(Transfer::Srgb, m, Gamut::Keep, Transfer::Bt2020);
            if highlights {
                p = p.preserving_highlights();
            }
            let tables = p.clone().with_table_kernels();
            let n = 3 * (40_000 + 17);
            let src: Vec<u16> = (0..n).map(|i| ((i * 7919 + 13) % 65536) as u16).collect();
            let (mut a, mut b) = (vec![0u16; n], vec![0u16; n]);
            let (ca, cb) = (p.apply_int(&src, &mut a, 3, Some(3)), tables.apply_int(&src, &mut b, 3, Some(3)));
            assert!(a.iter().zip(&b).all(|(x, y)| x.abs_diff(*y) <= 1));
            assert!(ca.abs_diff(cb) <= 2, "{ca} {cb}");
            let mut inplace = src.clone();
            p.apply_int_in_place(&mut inplace, 3, Some(3));
            assert_eq!(inplace, a);
            // A run that ends inside a block (as an image cut into tiles does) gives the same
            // codes as the whole, highlights included.
            let part = 3 * (1024 * 5 + 37);
            let mut c = vec![0u16; part];
            p.apply_int(&src[..part], &mut c, 3, Some(3));
            assert_eq!(c, a[..part]);
        }
    }
}
