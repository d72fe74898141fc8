//! The 8/16-bit RGB kernel of `Pipeline::apply_int` on CPUs with AVX2 and FMA but not AVX-512
//! (or with `CHROMATA_AVX512=0`, or for curves whose exponents the AVX-512 cubics miss): decode → 3×3 matrix → encode → dither → quantise, eight values
//! an instruction, the arithmetic of `int_avx512` on half as many lanes, in place of the lookup
//! tables (whose loads and segment lookups were half of the table kernel's time on AVX2).
//!
//! The power x^g, as there, splits x = m·2^e, so that no logarithm or exponential is evaluated.
//! AVX2's permute (`vpermps`) picks one of eight floats, so the tables are shaped for eight:
//! - the octave's factor 2^(g·e), for the 64 octaves of [2^−63, 1], is the product of two
//!   8-entry tables indexed by e's low and high three bits, 2^(g·8(a − 7))·2^(g·(b − 7)) for
//!   e = 8a + b (exactly 1·1 in the top octave, where most codes are; elsewhere one rounding
//!   more, under 1e-7 relative); where every argument used is in the top eight octaves
//!   (`Curve::narrow`: sRGB's and ROMM's decoding, BT.709's both ways), the second factor is 1
//!   and one permute does (10 % of the 16-bit kernel);
//! - m^g is a quartic on one of eight segments of [1, 2) (six coefficients, the constant kept to
//!   twice float32's precision), where `int_avx512` takes a cubic on sixteen: one permute a
//!   coefficient instead of two and a blend. Within 1.2e-8 relative for the named curves'
//!   exponents (0.4–2.6; the rounding of the coefficients to float32 dominates, as for the
//!   cubics), and within 3e-8 up to 4.5, where `int_avx512`'s cubics stop at 3.3.
//!
//! 8-bit codes are decoded by the exact table of the 256 codes (the pipeline's, in the L1
//! cache: 20 % faster than computing it on Zen 3) and encoded by cubics without the split
//! constant (within 2e-7 relative: two permutes fewer).
//! The matrix works on planes of eight pixels gathered from three vectors by blends: each
//! channel comes out in its own rotation of the pixel order, two of them turned into the
//! first's by one permute each, and the results turned back, so that blends alone interleave
//! them (four permutes and twelve blends for eight pixels).
//!
//! Accuracy: within ½ LSB + 0.02 of the exact float64 pipeline before the dither, on every code
//! of every channel, as `int_avx512` (the kernel-level tests in `int_tests` run both). The
//! curves are the `ToePower` form; the others, gamut mapping, and exponents whose quartics miss
//! (`Curve::fits`) keep the table path. The pixel count of a call is padded to `PIXELS` by the
//! pipeline, so that the codes do not depend on the split into threads or tiles.

use super::int_avx512::{segment_error, segment_polynomial};
use super::pipeline::{HighlightBlend, IntSample};
use super::transfer::ToePower;
use std::arch::x86_64::*;

/// Values per step of `encode`: four vectors, whose codes are packed and stored together.
const STEP: usize = 32;

/// The pixel counts the kernel takes are multiples of this: whole steps of `decode` and
/// `encode` (32 values) and whole groups of 8 pixels of `mix` (24 values).
pub const PIXELS: usize = 32;

/// x^g on eight lanes for x ∈ [2^−63, 1] by tables that sit in registers (see the module's
/// comment): the octave's factor by two permutes and a product, m^g by a quartic on one of
/// eight segments of [1, 2) picked by m's top three fraction bits (a permute a coefficient), in
/// m's other twenty fraction bits as an integer.
#[derive(Clone, Debug)]
struct Power {
    /// 2^(g·(b − 7)) for the exponent's low three bits b.
    low: [f32; 8],
    /// 2^(g·8(a − 7)) for the biased exponent's bits 3–5, a (the exponents 64 + 8a + b).
    high: [f32; 8],
    /// Each segment's quartic in n = (m − its start)·2²³ ∈ [0, 2²⁰), ascending powers, and the
    /// rounding error of its constant term (m^g at the segment's start, so kept to twice
    /// float32's precision: the sum rounds once, at the end).
    coefficients: [[f32; 8]; 6],
    /// The same, cubics without the constant's rounding error, for 8-bit codes.
    coarse: [[f32; 8]; 4],
    /// The largest relative error of the quartics and of the cubics (float32 coefficients,
    /// evaluated in float64).
    error: (f64, f64),
}

impl Power {
    /// The tables of x^g: each segment's quartic interpolates m^g at Chebyshev nodes, computed
    /// in float64, then rounded to float32.
    fn new(g: f64) -> Power {
        let (mut coefficients, mut coarse) = ([[0f32; 8]; 6], [[0f32; 8]; 4]);
        for k in 0..8 {
            let quartic = segment_polynomial(g, 5, k, 8);
            for (q, c) in quartic.iter().enumerate() {
                coefficients[q][k] = *c as f32;
            }
            coefficients[5][k] = (quartic[0] - quartic[0] as f32 as f64) as f32;
            for (q, c) in segment_polynomial(g, 4, k, 8).into_iter().enumerate() {
                coarse[q][k] = c as f32;
            }
        }
        let error = (
            segment_error(g, &coefficients.each_ref().map(|r| &r[..]), true),
            segment_error(g, &coarse.each_ref().map(|r| &r[..]), false),
        );
        Power {
            low: std::array::from_fn(|b| (g * (b as f64 - 7.0)).exp2() as f32),
            high: std::array::from_fn(|a| (g * 8.0 * (a as f64 - 7.0)).exp2() as f32),
            coefficients,
            coarse,
            error,
        }
    }
}

/// A `Power`'s tables loaded into registers.
#[derive(Clone, Copy)]
struct PowerRegisters {
    low: __m256,
    high: __m256,
    coefficients: [__m256; 6],
}

/// `power`'s tables in registers, the quartics' (`FINE`) or the cubics' (the highest and the
/// constant's rounding error zero).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn registers<const FINE: bool>(power: &Power) -> PowerRegisters {
    // SAFETY: each load reads the 8 floats of an 8-float array.
    let load = |t: &[f32; 8]| unsafe { _mm256_loadu_ps(t.as_ptr()) };
    PowerRegisters {
        low: load(&power.low),
        high: load(&power.high),
        coefficients: std::array::from_fn(|q| match (FINE, q) {
            (true, q) => load(&power.coefficients[q]),
            (false, 4 | 5) => _mm256_setzero_ps(),
            (false, q) => load(&power.coarse[q]),
        }),
    }
}

/// x^g for x in [2^−63, 1]. One vector at a time: with AVX2's sixteen registers, four
/// interleaved (as `int_avx512` does with thirty-two) spilled to the stack, and the CPU
/// overlaps the iterations of the callers' loops by itself.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn power<const FINE: bool, const NARROW: bool>(x: __m256, r: &PowerRegisters) -> __m256 {
    let bits = _mm256_castps_si256(x);
    // `vpermps` reads the index's low three bits: of the biased exponent e (64 + 8a + b), b;
    // of e/8, a. In the top eight octaves (`NARROW`: x ≥ 2^−7) a = 7, whose factor is 1.
    let e = _mm256_srli_epi32::<23>(bits);
    let octave = if NARROW {
        _mm256_permutevar8x32_ps(r.low, e)
    } else {
        _mm256_mul_ps(_mm256_permutevar8x32_ps(r.high, _mm256_srli_epi32::<3>(e)), _mm256_permutevar8x32_ps(r.low, e))
    };
    // m's top three fraction bits, the segment; the other twenty, the position in it.
    let segment = _mm256_srli_epi32::<20>(bits);
    let t = _mm256_cvtepi32_ps(_mm256_and_si256(bits, _mm256_set1_epi32(0xF_FFFF)));
    let c = |q: usize| _mm256_permutevar8x32_ps(r.coefficients[q], segment);
    let m = if FINE {
        let high = _mm256_fmadd_ps(_mm256_fmadd_ps(c(4), t, c(3)), t, c(2));
        let rest = _mm256_fmadd_ps(high, _mm256_mul_ps(t, t), _mm256_fmadd_ps(c(1), t, c(5)));
        _mm256_add_ps(c(0), rest)
    } else {
        _mm256_fmadd_ps(_mm256_fmadd_ps(_mm256_fmadd_ps(c(3), t, c(2)), t, c(1)), t, c(0))
    };
    _mm256_mul_ps(octave, m)
}

/// A curve in float32, as the kernel uses it, with the tables of its power for the one
/// direction it is used in.
#[derive(Clone, Debug)]
pub struct Curve {
    a: f32,
    toe: f32,
    slope: f32,
    toe_decoded: f32,
    power: Power,
    /// Whether the power's quartics fit (see `fits`), decided when built.
    fits: bool,
    /// Whether every argument of the power that is used (those of the values above the toe)
    /// is in the top eight octaves, [2^−7, 1], whose factors one permute looks up: sRGB's and
    /// ROMM's decoding, BT.709's both ways.
    narrow: bool,
}

impl Curve {
    /// The float32 constants of a toe-power curve, for decoding (`decoding`) or encoding.
    pub fn new(c: ToePower, decoding: bool) -> Curve {
        let g = if decoding { 1.0 / c.p } else { c.p };
        let power = Power::new(g);
        // A pure power's encoding also needs p ≥ 0.35 (gammas up to 2.85): its values below
        // 2^−62 stand for their power, which is then under 0.02 of a 16-bit code.
        let pure_encoding = !decoding && c.toe == 0.0 && c.toe_decoded == 0.0;
        let fits = power.error.0 <= 3e-8 && power.error.1 <= 2e-5 && !(pure_encoding && g < 0.35);
        // The least argument used: (y + a − 1)/a at the decoding's toe, or the encoding's toe
        // (a pure power: none, its arguments reach 2^−63).
        let least = if decoding { (c.toe_decoded + c.a - 1.0) / c.a } else { c.toe };
        let narrow = least >= 2f64.powi(-7);
        Curve {
            a: c.a as f32,
            toe: c.toe as f32,
            slope: c.slope as f32,
            toe_decoded: c.toe_decoded as f32,
            power,
            fits,
            narrow,
        }
    }

    /// Whether the power's quartics are within 3e-8 (0.002 of a 16-bit code), and a pure
    /// power's encoding has p ≥ 0.35. True for the exponents up to 4.5 (every named curve's
    /// are 0.4–2.6), false from 5; beyond, the table kernel runs, as for the curves of other
    /// forms.
    pub fn fits(&self) -> bool {
        self.fits
    }
}

/// Whether this kernel can run: the CPU has AVX2 and FMA. Read once.
pub fn available() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(|| std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma"))
}

/// Eight codes from `p` as floats (`T` is u8 or u16, the sealed `IntSample`).
///
/// # Safety
/// `p` is valid for 8 reads; the CPU has AVX2.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn load<T: IntSample>(p: *const T) -> __m256 {
    // SAFETY: the caller's promise; one byte per u8 code, two per u16 code.
    _mm256_cvtepi32_ps(unsafe {
        if T::MAX == 255 {
            _mm256_cvtepu8_epi32(_mm_loadl_epi64(p as *const __m128i))
        } else {
            _mm256_cvtepu16_epi32(_mm_loadu_si128(p as *const __m128i))
        }
    })
}

/// Decodes the codes (`codes.len()` a multiple of `STEP`) into `lin`: code/max, then the
/// curve's decoding (None: linear codes), the code's scaling folded into the curve's.
///
/// # Safety
/// The CPU has AVX2 and FMA (`available`); `lin.len() ≥ codes.len()`.
#[target_feature(enable = "avx2,fma")]
pub unsafe fn decode<T: IntSample>(codes: &[T], lin: &mut [f32], curve: Option<&Curve>) {
    assert!(codes.len().is_multiple_of(STEP) && lin.len() >= codes.len());
    let max = T::MAX as f32;
    let registers = curve.map(|c| registers::<true>(&c.power));
    for j in (0..codes.len()).step_by(8) {
        // SAFETY: j + 8 ≤ codes.len() (a multiple of STEP).
        let code = unsafe { load(codes.as_ptr().add(j)) };
        let x = match (curve, &registers) {
            (Some(c), Some(r)) => {
                // The power's argument (y + a − 1)/a of y = code/max, in [2^−63, 1] for every
                // code above the toe; the toe's codes (code 0 among them, so that a pure power
                // decodes it to 0 exactly) take the toe.
                let (scale, offset) = (_mm256_set1_ps(1.0 / (max * c.a)), _mm256_set1_ps((c.a - 1.0) / c.a));
                let u = _mm256_fmadd_ps(code, scale, offset);
                let x = if c.narrow { power::<true, true>(u, r) } else { power::<true, false>(u, r) };
                let (toe, slope) =
                    (_mm256_set1_ps((c.toe_decoded * max).max(0.5)), _mm256_set1_ps(1.0 / (max * c.slope)));
                let below = _mm256_cmp_ps::<_CMP_LT_OQ>(code, toe);
                _mm256_blendv_ps(x, _mm256_mul_ps(code, slope), below)
            }
            _ => _mm256_mul_ps(code, _mm256_set1_ps(1.0 / max)),
        };
        // SAFETY: as the load; lin.len() ≥ codes.len().
        unsafe { _mm256_storeu_ps(lin.as_mut_ptr().add(j), x) };
    }
}

/// The matrix `m` on the RGB pixels of `lin` (interleaved, a multiple of 8 pixels), in place,
/// with the highlight blend `highlights` for the pixels whose smallest input channel exceeds
/// its knee (pixel by pixel, as the table path computes it). Returns how many pixels came out
/// with a channel outside [0, 1] or NaN (the encoded values are outside it exactly then).
///
/// # Safety
/// The CPU has AVX2 and FMA (`available`).
#[target_feature(enable = "avx2,fma")]
pub unsafe fn mix(lin: &mut [f32], m: &[[f32; 3]; 3], highlights: Option<HighlightBlend>) -> usize {
    assert!(lin.len().is_multiple_of(24));
    // Eight pixels in three vectors: v0 = r0 g0 b0 r1 g1 b1 r2 g2, v1 = b2 r3 g3 b3 r4 g4 b4 r5,
    // v2 = g5 b5 r6 g6 b6 r7 g7 b7. Blending on lanes {0, 3, 6}, {1, 4, 7} and {2, 5} gathers a
    // channel: the reds as pixels 0 3 6 1 4 7 2 5, the greens in that order turned right by a
    // lane, the blues by two; so blends alone undo it when the results are in the same turns.
    const A: i32 = 0b0100_1001;
    const B: i32 = 0b1001_0010;
    const C: i32 = 0b0010_0100;
    let turn = |v: [i32; 8]| _mm256_setr_epi32(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
    let (green_to_red, blue_to_red) = (turn([1, 2, 3, 4, 5, 6, 7, 0]), turn([2, 3, 4, 5, 6, 7, 0, 1]));
    let (red_to_green, red_to_blue) = (turn([7, 0, 1, 2, 3, 4, 5, 6]), turn([6, 7, 0, 1, 2, 3, 4, 5]));
    let mm = m.map(|row| row.map(|v| _mm256_set1_ps(v)));
    let knee = highlights.map(|h| _mm256_set1_ps(h.knee));
    let mut clipped = 0;
    for pixels in lin.chunks_exact_mut(24) {
        // SAFETY: 24 floats in the chunk.
        let [v0, v1, v2] = [0, 8, 16].map(|o| unsafe { _mm256_loadu_ps(pixels.as_ptr().add(o)) });
        let r = _mm256_blend_ps::<C>(_mm256_blend_ps::<B>(v0, v1), v2);
        let g = _mm256_permutevar8x32_ps(_mm256_blend_ps::<A>(_mm256_blend_ps::<C>(v0, v1), v2), green_to_red);
        let b = _mm256_permutevar8x32_ps(_mm256_blend_ps::<B>(_mm256_blend_ps::<A>(v0, v1), v2), blue_to_red);
        let [x, y, z] = matrix8(r, g, b, &mm, highlights, knee);
        clipped += outside_unit(x, y, z) as usize;
        let (y, z) = (_mm256_permutevar8x32_ps(y, red_to_green), _mm256_permutevar8x32_ps(z, red_to_blue));
        let w0 = _mm256_blend_ps::<C>(_mm256_blend_ps::<B>(x, y), z);
        let w1 = _mm256_blend_ps::<A>(_mm256_blend_ps::<C>(x, y), z);
        let w2 = _mm256_blend_ps::<B>(_mm256_blend_ps::<A>(x, y), z);
        for (o, w) in [(0, w0), (8, w1), (16, w2)] {
            // SAFETY: as the loads.
            unsafe { _mm256_storeu_ps(pixels.as_mut_ptr().add(o), w) };
        }
    }
    clipped
}

/// m·(r, g, b) on 8 pixels (planes), with the highlight blend for those above the knee.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn matrix8(
    r: __m256,
    g: __m256,
    b: __m256,
    mm: &[[__m256; 3]; 3],
    highlights: Option<HighlightBlend>,
    knee: Option<__m256>,
) -> [__m256; 3] {
    // m2·b + (m1·g + m0·r) by fused multiply-adds, as `int_avx512`.
    let row = |w: &[__m256; 3]| _mm256_fmadd_ps(w[2], b, _mm256_fmadd_ps(w[1], g, _mm256_mul_ps(w[0], r)));
    let (mut x, mut y, mut z) = (row(&mm[0]), row(&mm[1]), row(&mm[2]));
    if let (Some(h), Some(knee)) = (highlights, knee) {
        let above = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(_mm256_min_ps(_mm256_min_ps(r, g), b), knee));
        if above != 0 {
            let planes = |v: [__m256; 3]| {
                let mut a = [[0f32; 8]; 3];
                for (a, v) in a.iter_mut().zip(v) {
                    // SAFETY: 8 floats in a.
                    unsafe { _mm256_storeu_ps(a.as_mut_ptr(), v) };
                }
                a
            };
            let mut o = planes([x, y, z]);
            h.apply_lanes(above as u32, &planes([r, g, b]), &mut o);
            // SAFETY: 8 floats in each.
            [x, y, z] = o.map(|p| unsafe { _mm256_loadu_ps(p.as_ptr()) });
        }
    }
    [x, y, z]
}

/// How many of the eight lanes have x, y or z outside [0, 1] (or NaN), by the bits, as
/// `int_avx512::outside_unit`: as unsigned integers the floats of [+0, 1] are those ≤ 1's bits
/// and every negative float and NaN is above (−0 turned into +0 first by adding +0).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn outside_unit(x: __m256, y: __m256, z: __m256) -> u32 {
    let bits = |v: __m256| _mm256_castps_si256(_mm256_add_ps(v, _mm256_setzero_ps()));
    let largest = _mm256_max_epu32(_mm256_max_epu32(bits(x), bits(y)), bits(z));
    let one = _mm256_set1_epi32(1.0f32.to_bits() as i32);
    // (AVX2 has no unsigned compare: a lane is inside when max(largest, 1) is 1.)
    let inside = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_max_epu32(largest, one), one)));
    8 - inside.count_ones()
}

/// Encodes the linear values of `lin` (a multiple of `STEP`) by the curve (None: linear) and
/// quantises them into `dst`: v·max + offset, truncated, saturated to [0, max], the offset
/// being the block's dither plus ½ (`noise`: the pipeline's `block_offsets`) when given, else ½.
/// Values are clamped to [0, 1] first (NaN to 0).
///
/// # Safety
/// The CPU has AVX2 and FMA (`available`); `dst` and `noise` (if given) are at least as long
/// as `lin`.
#[target_feature(enable = "avx2,fma")]
pub unsafe fn encode<T: IntSample>(lin: &[f32], dst: &mut [T], curve: Option<&Curve>, noise: Option<&[f32]>) {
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
#[target_feature(enable = "avx2,fma")]
unsafe fn encode_with<T: IntSample, const DITHER: bool>(
    lin: &[f32],
    dst: &mut [T],
    curve: Option<&Curve>,
    noise: &[f32],
) {
    let fine = T::MAX != 255;
    let registers = curve.map(|c| if fine { registers::<true>(&c.power) } else { registers::<false>(&c.power) });
    let (zero, one, max, half) =
        (_mm256_setzero_ps(), _mm256_set1_ps(1.0), _mm256_set1_ps(T::MAX as f32), _mm256_set1_ps(0.5));
    // The power's domain starts at 2^−63; values below the toe take it, on their value clamped
    // to [0, 1] (0 must give 0 whatever the dither); a pure power's "toe" is below 2^−62, where
    // x itself stands for x^p (within 0.02 of a 16-bit code for p ≥ 0.35, `Curve::fits`).
    let least = _mm256_set1_ps(f32::from_bits((127 - 63) << 23));
    let toe = _mm256_set1_ps(curve.map_or(0.0, |c| c.toe.max(f32::from_bits((127 - 62) << 23))));
    for j in (0..lin.len()).step_by(STEP) {
        let mut codes = [_mm256_setzero_si256(); 4];
        for (k, code) in codes.iter_mut().enumerate() {
            // max(·, 0) sends NaN (the second operand) and negatives to 0.
            // SAFETY: j + 8k + 8 ≤ lin.len() (a multiple of STEP).
            let x = _mm256_min_ps(_mm256_max_ps(unsafe { _mm256_loadu_ps(lin.as_ptr().add(j + 8 * k)) }, zero), one);
            let e = match (curve, &registers) {
                (Some(c), Some(r)) => {
                    let u = _mm256_max_ps(x, least);
                    let e = match (fine, c.narrow) {
                        (true, true) => power::<true, true>(u, r),
                        (true, false) => power::<true, false>(u, r),
                        (false, true) => power::<false, true>(u, r),
                        (false, false) => power::<false, false>(u, r),
                    };
                    let (a, a1, slope) = (_mm256_set1_ps(c.a), _mm256_set1_ps(c.a - 1.0), _mm256_set1_ps(c.slope));
                    let below = _mm256_cmp_ps::<_CMP_LT_OQ>(x, toe);
                    _mm256_blendv_ps(_mm256_fmsub_ps(a, e, a1), _mm256_mul_ps(x, slope), below)
                }
                _ => x,
            };
            // e ∈ [0, 1 + ε] and the offset in (0, 1): the code before truncation is in
            // [0, max + 1], which the saturating packs bring back to max.
            // SAFETY: j + 8k + 8 ≤ lin.len() ≤ noise.len() with the dither.
            let offset = if DITHER { unsafe { _mm256_loadu_ps(noise.as_ptr().add(j + 8 * k)) } } else { half };
            *code = _mm256_cvttps_epi32(_mm256_fmadd_ps(e, max, offset));
        }
        // SAFETY: j + STEP ≤ lin.len() ≤ dst.len().
        unsafe { store::<T>(codes, dst.as_mut_ptr().add(j)) };
    }
}

/// Stores 32 codes (four vectors of eight, each in [0, `T::MAX` + 1]) as `T` at `dst`, in order,
/// by unsigned saturating packs (which work within 128-bit lanes) and a permute of the lanes.
///
/// # Safety
/// `dst` is valid for 32 writes of `T`; the CPU has AVX2.
#[inline]
#[target_feature(enable = "avx2,fma")]
unsafe fn store<T: IntSample>(codes: [__m256i; 4], dst: *mut T) {
    // Packing a with b gives a0–3 b0–3 | a4–7 b4–7.
    let (ab, cd) = (_mm256_packus_epi32(codes[0], codes[1]), _mm256_packus_epi32(codes[2], codes[3]));
    // SAFETY: the caller's promise: 64 bytes of u16 codes, or 32 of u8.
    unsafe {
        if T::MAX == 65535 {
            _mm256_storeu_si256(dst as *mut __m256i, _mm256_permute4x64_epi64::<0b11_01_10_00>(ab));
            _mm256_storeu_si256(dst.add(16) as *mut __m256i, _mm256_permute4x64_epi64::<0b11_01_10_00>(cd));
        } else {
            // Bytes as 32-bit groups: a0–3 b0–3 c0–3 d0–3 | a4–7 b4–7 c4–7 d4–7.
            let bytes = _mm256_packus_epi16(ab, cd);
            let ordered = _mm256_permutevar8x32_epi32(bytes, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
            _mm256_storeu_si256(dst as *mut __m256i, ordered);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_power_is_within_a_hundredth_of_a_code() {
        // Against f64's powf, for the exponents of the curves the kernel takes (sRGB,
        // BT.709/2020, BT.1886, ROMM, Adobe RGB's 563/256, 2.2) both ways, on 2²² points of
        // (0, 1) and 2¹⁸ log-spaced points of [2^−63, 1]: the quartics within 0.01 of a 16-bit
        // code, the cubics of an 8-bit code.
        if !available() {
            return;
        }
        let uniform = (0..1u32 << 22).map(|k| (k as f32 + 0.5) / (1u32 << 22) as f32);
        let logs = (0..1u32 << 18).map(|k| (-63.0 * (1.0 - k as f64 / (1u32 << 18) as f64)).exp2() as f32);
        let xs: Vec<f32> = uniform.chain(logs).collect();
        fn run<const FINE: bool, const NARROW: bool>(tables: &Power, xs: &[f32]) -> Vec<f32> {
            // SAFETY: the CPU has the features (checked by the caller); 8 floats a step.
            unsafe {
                let r = registers::<FINE>(tables);
                let mut out = vec![0f32; xs.len()];
                for (x, o) in xs.chunks_exact(8).zip(out.chunks_exact_mut(8)) {
                    _mm256_storeu_ps(o.as_mut_ptr(), power::<FINE, NARROW>(_mm256_loadu_ps(x.as_ptr()), &r));
                }
                out
            }
        }
        for g in [2.4, 1.0 / 0.45, 1.8, 2.2, 563.0 / 256.0] {
            for p in [g, 1.0 / g] {
                let power = Power::new(p);
                assert!(power.error.0 < 1.2e-8, "x^{p}: the quartics' error {}", power.error.0);
                assert!(power.error.1 < 2e-7, "x^{p}: the cubics' error {}", power.error.1);
                let (fine, coarse) = (run::<true, false>(&power, &xs), run::<false, false>(&power, &xs));
                for (out, codes) in [(&fine, 65535.0), (&coarse, 255.0)] {
                    let worst =
                        xs.iter().zip(out).map(|(x, o)| (*o as f64 - (*x as f64).powf(p)).abs()).fold(0.0, f64::max);
                    assert!(worst * codes < 0.01, "x^{p}: {} of a code of {codes}", worst * codes);
                }
                // In the top eight octaves the narrow form (one permute for the octave) gives
                // the same bits: the other factor there is 2⁰ = 1.
                let top: Vec<usize> = (0..xs.len()).filter(|&i| xs[i] >= 1.0 / 128.0).collect();
                let (fine_narrow, coarse_narrow) = (run::<true, true>(&power, &xs), run::<false, true>(&power, &xs));
                assert!(top.iter().all(|&i| fine[i].to_bits() == fine_narrow[i].to_bits()), "x^{p}");
                assert!(top.iter().all(|&i| coarse[i].to_bits() == coarse_narrow[i].to_bits()), "x^{p}");
            }
        }
    }

    #[test]
    fn a_pixel_is_outside_when_a_channel_is_outside_the_unit_interval_or_nan() {
        // The bit test against the float compares, on the edges: ±0, 1 and its neighbours, the
        // smallest subnormals, ±∞, NaN of both signs, in every channel.
        if !available() {
            return;
        }
        let edges = crate::rgb::int_tests::EDGES;
        for a in edges {
            for b in edges {
                for lanes in edges.chunks_exact(8) {
                    for turn in 0..3 {
                        let pixel = |k: usize| {
                            let mut p = [a, b, lanes[k]];
                            p.rotate_left(turn);
                            p
                        };
                        let channel = |c: usize| {
                            let v: [f32; 8] = std::array::from_fn(|k| pixel(k)[c]);
                            // SAFETY: 8 floats.
                            unsafe { _mm256_loadu_ps(v.as_ptr()) }
                        };
                        // SAFETY: the CPU has the features (checked above).
                        let count = unsafe { outside_unit(channel(0), channel(1), channel(2)) };
                        let expected = (0..8).filter(|&k| !pixel(k).iter().all(|v| (0.0..=1.0).contains(v))).count();
                        assert_eq!(count as usize, expected, "{a} {b} {lanes:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_matrix_takes_each_pixels_own_channels_and_puts_them_back_in_place() {
        // Distinct values in every channel of 64 pixels, through a matrix that keeps each
        // channel apart (a permutation with distinct scales), against the same arithmetic pixel
        // by pixel: the blends and turns must not mix pixels up.
        if !available() {
            return;
        }
        let m = [[0.0, 0.5, 0.0], [0.0, 0.0, 0.25], [2.0, 0.0, 0.0]];
        let src: Vec<f32> = (0..3 * 64).map(|i| i as f32 / 1024.0).collect();
        let mut lin = src.clone();
        // SAFETY: the CPU has the features (checked above); 64 pixels.
        let clipped = unsafe { mix(&mut lin, &m, None) };
        for (p, (s, o)) in src.chunks_exact(3).zip(lin.chunks_exact(3)).enumerate() {
            assert_eq!(o, [0.5 * s[1], 0.25 * s[2], 2.0 * s[0]], "pixel {p}");
        }
        assert_eq!(clipped, src.chunks_exact(3).filter(|s| 2.0 * s[0] > 1.0).count());
    }
}
