//! The 8/16-bit RGB kernel of `Pipeline::apply_int` on CPUs with AVX-512: decode → 3×3 matrix →
//! encode → dither → quantise, sixteen values an instruction, every table it uses held in
//! registers.
//!
//! Why registers: on an AVX-512 CPU (measured on Zen 5) a lookup in memory costs 0.2–0.4 ns a
//! value whether by scalar loads or by gathers, and a table kernel makes two a value. Here a
//! power x^g splits x = m·2^e and looks up the octave's factor 2^(g·e) (a 32- or 64-entry table
//! in two or four registers, `vpermi2ps`) and the coefficients of a cubic for m^g on one of
//! sixteen segments of [1, 2) (`vpermps`): about fifteen instructions, no logarithm or
//! exponential (`Power`). The 256 decoded values of 8-bit codes fit in sixteen registers as
//! byte planes, looked up by byte permutes (`decode_bytes`, AVX-512 VBMI), which also gather
//! each channel's codes, so that 8-bit pixels stay in planes of 64 (`planar`) until the encode
//! interleaves their codes back. Four vectors are interleaved to overlap the dependency chains.
//!
//! Accuracy: each segment's polynomial interpolates m^g at Chebyshev nodes, computed in float64
//! (the cubic's constant kept to twice float32's precision), so a 16-bit power is within ~1e-7
//! of the exact one, under 0.01 of a 16-bit code (0.0076 at worst, tested on 2²² + 2¹⁸ points
//! for each exponent); 8-bit codes take quadratics (under 0.01 of an 8-bit code, tested likewise)
//! and the exact decoding table. The result is within ½ LSB + 0.02 of the exact float64
//! pipeline before the dither, on every code of every channel (tested for sRGB, Rec.709,
//! Rec.2020, Display P3, Adobe RGB and ProPhoto; saturated colours within ½ LSB + 0.1, float32's
//! rounding of the matrix where channels cancel). The curves are the `ToePower` form (a linear
//! toe and a shifted power); the others, gamut mapping and pixel counts that are not a
//! multiple of 64 keep the table path. The results differ from the table path's (AVX2 or
//! scalar) by at most a code where either rounds the other way; they do not depend on the
//! thread count.

use super::pipeline::{HighlightBlend, IntSample};
use super::transfer::ToePower;
use std::arch::x86_64::*;

/// Values per step: four vectors, interleaved so that their dependency chains overlap.
pub const STEP: usize = 64;

/// The pixel counts the kernel takes are multiples of this: whole steps of `decode` and
/// `encode` (64 values), whole groups of 16 pixels of `mix`, and whole planes of 64 pixels in
/// the planar layout (`planar`).
pub const PIXELS: usize = 64;

/// x^g on sixteen lanes for x ∈ [2^−63, 1] (`WIDE`) or [2^−31, 1], by tables that sit in
/// registers: x = m·2^e, x^g = 2^(g·e)·m^g, the octave's factor 2^(g·e) looked up by e (one or
/// two 32-entry permutes, `vpermi2ps`) and m^g by a polynomial on one of sixteen segments of
/// [1, 2) picked by m's top four fraction bits (`vpermps` per coefficient), in m's other
/// nineteen fraction bits as an integer (so that the variable costs an `and` and a conversion).
/// No logarithm or exponential is evaluated, so it costs a third less than a power by log₂ and
/// 2^t.
#[derive(Clone, Debug)]
pub struct Power {
    /// 2^(g·(i − 63)): the factor of the octave whose biased exponent is 64 + i.
    octave: [f32; 64],
    /// Each segment's cubic in n = (m − its start)·2²³, an integer in [0, 2¹⁹), ascending powers
    /// (16-bit codes), and the rounding error of its constant term (so that the constant, m^g at
    /// the segment's start, is kept to twice float32's precision: the sum rounds once, at the
    /// end).
    fine: [[f32; 16]; 5],
    /// The same, quadratics (8-bit codes).
    coarse: [[f32; 16]; 3],
    /// The largest relative error of the cubics and of the quadratics (float32 coefficients,
    /// evaluated in float64) at 65 points of each segment: it grows with the exponent (m^g
    /// bends more), so `Curve::fits` refuses the exponents whose polynomials miss.
    error: (f64, f64),
}

impl Power {
    /// The tables of x^g: each segment's polynomial interpolates m^g at Chebyshev nodes (near the
    /// minimax polynomial: within ~5e-9 relative for the cubics and ~1e-6 for the quadratics, for
    /// the curves' exponents 0.4–2.4), computed in float64, then rounded to float32.
    pub fn new(g: f64) -> Power {
        let (mut fine, mut coarse) = ([[0f32; 16]; 5], [[0f32; 16]; 3]);
        for k in 0..16 {
            let cubic = segment_polynomial(g, 4, k, 16);
            for (q, c) in cubic.iter().enumerate() {
                fine[q][k] = *c as f32;
            }
            fine[4][k] = (cubic[0] - cubic[0] as f32 as f64) as f32;
            for (q, c) in segment_polynomial(g, 3, k, 16).into_iter().enumerate() {
                coarse[q][k] = c as f32;
            }
        }
        let error = (
            segment_error(g, &fine.each_ref().map(|r| &r[..]), true),
            segment_error(g, &coarse.each_ref().map(|r| &r[..]), false),
        );
        Power { octave: std::array::from_fn(|i| (g * (i as f64 - 63.0)).exp2() as f32), fine, coarse, error }
    }
}

/// The polynomial with `terms` coefficients (ascending powers) that interpolates m^g at
/// Chebyshev nodes on segment `k` of `segments` equal segments of [1, 2) (a power of two), in
/// n = (m − the segment's start)·2²³, the integer in m's fraction bits below the segment's:
/// computed in float64. (The nodes make it near the minimax polynomial.) Shared with the AVX2
/// kernel (`int_avx2`), whose segments are half as many.
pub(super) fn segment_polynomial(g: f64, terms: usize, k: usize, segments: usize) -> Vec<f64> {
    let bits = 23 - segments.trailing_zeros() as i32;
    // In s = n/2^bits ∈ [0, 1) (m = 1 + (k + s)/segments), then scaled to n by powers of two
    // (exact).
    let nodes: Vec<f64> =
        (0..terms).map(|j| 0.5 + 0.5 * (std::f64::consts::PI * (j as f64 + 0.5) / terms as f64).cos()).collect();
    let a: Vec<f64> = nodes.iter().flat_map(|s| (0..terms).map(move |q| s.powi(q as i32))).collect();
    let b: Vec<f64> = nodes.iter().map(|s| (1.0 + (k as f64 + s) / segments as f64).powf(g)).collect();
    let c = crate::linalg::solve(a, b, terms).expect("distinct nodes");
    c.iter().enumerate().map(|(q, c)| c * (-bits as f64 * q as f64).exp2()).collect()
}

/// The largest relative error against m^g of segment polynomials in float32 (`rows[q][k]`: the
/// coefficient of n^q on segment k, as `segment_polynomial` gives them; with `split`, the last
/// row is the rounding error of the constant, added last), evaluated in float64 at 65 points
/// of each segment. It grows with the exponent (m^g bends more).
pub(super) fn segment_error(g: f64, rows: &[&[f32]], split: bool) -> f64 {
    let segments = rows[0].len();
    let bits = 23 - segments.trailing_zeros() as i32;
    let terms = if split { rows.len() - 1 } else { rows.len() };
    let mut worst = 0f64;
    for k in 0..segments {
        for j in 0..=64 {
            let n = (j as f64 / 64.0 * ((1u32 << bits) - 1) as f64).round();
            let exact = (1.0 + (k as f64 + n / (1u32 << bits) as f64) / segments as f64).powf(g);
            let mut v = 0.0;
            for q in (0..terms).rev() {
                v = v * n + rows[q][k] as f64;
            }
            if split {
                v += rows[terms][k] as f64;
            }
            worst = worst.max((v / exact - 1.0).abs());
        }
    }
    worst
}

/// A `Power`'s tables loaded into registers (octaves, then the coefficients, highest unused for
/// quadratics).
#[derive(Clone, Copy)]
struct PowerRegisters {
    octave: [__m512; 4],
    coefficients: [__m512; 5],
}

/// `power`'s tables in registers, the cubics' (`FINE`) or the quadratics'.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
fn registers<const FINE: bool>(power: &Power) -> PowerRegisters {
    // SAFETY: each load reads 16 floats of a 16- or 64-float array.
    let load = |t: &[f32]| unsafe { _mm512_loadu_ps(t.as_ptr()) };
    PowerRegisters {
        octave: std::array::from_fn(|q| load(&power.octave[16 * q..])),
        coefficients: std::array::from_fn(|q| match (FINE, q) {
            (true, q) => load(&power.fine[q]),
            (false, 3 | 4) => _mm512_setzero_ps(),
            (false, q) => load(&power.coarse[q]),
        }),
    }
}

/// x^g for four vectors of x in the table's domain (`Power`; `WIDE`: [2^−63, 1], else
/// [2^−31, 1]); cubic segments (`FINE`) or quadratic.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
fn power4<const FINE: bool, const WIDE: bool>(x: [__m512; 4], r: &PowerRegisters) -> [__m512; 4] {
    let fraction = _mm512_set1_epi32(0x7_FFFF);
    let mut out = x;
    for k in 0..4 {
        let bits = _mm512_castps_si512(x[k]);
        // The biased exponent: its low five bits index a 32-entry table; bit 5 picks the half.
        let e = _mm512_srli_epi32::<23>(bits);
        let octave = if WIDE {
            let low = _mm512_permutex2var_ps(r.octave[0], e, r.octave[1]);
            let high = _mm512_permutex2var_ps(r.octave[2], e, r.octave[3]);
            _mm512_mask_blend_ps(_mm512_test_epi32_mask(e, _mm512_set1_epi32(32)), low, high)
        } else {
            _mm512_permutex2var_ps(r.octave[2], e, r.octave[3])
        };
        // `vpermps` reads the index's low four bits: m's top four fraction bits, the segment;
        // the other nineteen, the position in it.
        let segment = _mm512_srli_epi32::<19>(bits);
        let t = _mm512_cvtepi32_ps(_mm512_and_si512(bits, fraction));
        let c = |q: usize| _mm512_permutexvar_ps(segment, r.coefficients[q]);
        let m = if FINE {
            let rest =
                _mm512_fmadd_ps(_mm512_fmadd_ps(c(3), t, c(2)), _mm512_mul_ps(t, t), _mm512_fmadd_ps(c(1), t, c(4)));
            _mm512_add_ps(c(0), rest)
        } else {
            _mm512_fmadd_ps(_mm512_fmadd_ps(c(2), t, c(1)), t, c(0))
        };
        out[k] = _mm512_mul_ps(octave, m);
    }
    out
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
    /// Whether the power's polynomials fit (see `fits`), decided when built.
    fits: bool,
    /// The exact decoding of the 256 8-bit codes as byte planes (decoding curves only).
    bytes: Option<BytePlanes>,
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
        Curve {
            a: c.a as f32,
            toe: c.toe as f32,
            slope: c.slope as f32,
            toe_decoded: c.toe_decoded as f32,
            power,
            fits,
            bytes: None,
        }
    }

    /// The curve with the byte planes of `table`, the exact decoding of the 256 8-bit codes.
    pub fn with_bytes(self, table: &[f32]) -> Curve {
        Curve { bytes: Some(BytePlanes::new(table)), ..self }
    }

    /// Whether the power's polynomials are close enough for both sample types: the cubics
    /// within 3e-8 (0.002 of a 16-bit code) and the quadratics within 2e-5 (0.005 of an 8-bit
    /// code). True for the exponents up to 3.3 at least (every named curve's are 0.4–2.6: at 2.6
    /// the errors are 7.2e-9 and 3.1e-6), false from 3.5; beyond, the table kernel runs, as for
    /// the curves of other forms.
    ///
    /// A pure power's encoding also needs p ≥ 0.35 (gammas up to 2.85): its values below 2^−62
    /// stand for their power, which is then under 0.02 of a 16-bit code.
    pub fn fits(&self) -> bool {
        self.fits
    }
}

/// Whether this kernel runs: the CPU has AVX-512 F, BW, DQ and VL (and POPCNT), and the eight-lane kernels
/// are on (`fastmath::wide::available`: `CHROMATA_AVX512=0` turns both off, the table path
/// runs). Read once.
pub fn available() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(|| {
        crate::fastmath::wide::available()
            && std::arch::is_x86_feature_detected!("avx512bw")
            && std::arch::is_x86_feature_detected!("avx512dq")
            && std::arch::is_x86_feature_detected!("avx512vl")
            // For the clip count's `count_ones` (else a dozen scalar instructions a 16 pixels).
            && std::arch::is_x86_feature_detected!("popcnt")
    })
}

/// Sixteen codes from `p` as integers (`T` is u8 or u16, the sealed `IntSample`).
///
/// # Safety
/// `p` is valid for 16 reads.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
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
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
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

/// Whether a block of `T` codes through the decoding `curve` runs planar: 8-bit codes through a
/// curve on a CPU with AVX-512 VBMI, whose decoding looks the codes up in registers by byte
/// permutes (`decode_bytes`), and whose pixels are then kept as planes, 64 pixels at a time
/// (the values of `lin` as 64 reds, 64 greens, 64 blues), by the same byte permutes that look
/// them up and write them back (`encode`): no float permutes in `mix`.
pub fn planar<T: IntSample>(curve: Option<&Curve>) -> bool {
    T::MAX == 255 && curve.is_some_and(|c| c.bytes.is_some()) && vbmi()
}

/// Decodes the codes (`codes.len()` a multiple of `STEP`) into `lin`: code/max, then the
/// curve's decoding (None: linear codes), the code's scaling folded into the curve's. Planar
/// blocks (`planar`, as `planar()` decides it: 8-bit codes through a curve, with VBMI;
/// `codes.len()` then a multiple of 192) are looked up in the curve's byte planes, the exact
/// decoding of each code, by `decode_bytes`, and written as planes; else the curve is computed.
///
/// # Safety
/// The CPU has AVX-512 F, BW, DQ and VL (`available`); `lin.len() ≥ codes.len()`.
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
pub unsafe fn decode<T: IntSample>(codes: &[T], lin: &mut [f32], curve: Option<&Curve>, planar: bool) {
    assert!(codes.len().is_multiple_of(STEP) && lin.len() >= codes.len());
    if planar {
        assert!(self::planar::<T>(curve) && codes.len().is_multiple_of(192));
        let table = curve.and_then(|c| c.bytes.as_ref()).expect("planar blocks have the byte planes");
        // SAFETY: T is u8 (the sealed IntSample with MAX 255); the CPU has VBMI (asserted).
        let bytes = unsafe { std::slice::from_raw_parts(codes.as_ptr() as *const u8, codes.len()) };
        unsafe { decode_bytes(bytes, lin, table) };
        return;
    }
    let max = T::MAX as f32;
    let fine = T::MAX != 255;
    let registers = curve.map(|c| if fine { registers::<true>(&c.power) } else { registers::<false>(&c.power) });
    for j in (0..codes.len()).step_by(STEP) {
        // SAFETY: j + 16k + 16 ≤ codes.len() (a multiple of STEP).
        let code: [__m512; 4] =
            std::array::from_fn(|k| _mm512_cvtepi32_ps(unsafe { load(codes.as_ptr().add(j + 16 * k)) }));
        let x = match (curve, &registers) {
            (Some(c), Some(r)) => {
                // The power's argument (y + a − 1)/a of y = code/max. It is in the power's domain
                // [2^−31, 1] for every code above the toe (≥ 0.09 for sRGB, 0.16 for BT.709, 1/max
                // for the pure powers, whose code 0 gives 0 as bits and 2^(−31g) here, as good as
                // 0); the toe's codes, whose argument may be out of it, take the toe below.
                let (scale, offset) = (_mm512_set1_ps(1.0 / (max * c.a)), _mm512_set1_ps((c.a - 1.0) / c.a));
                let u = code.map(|v| _mm512_fmadd_ps(v, scale, offset));
                let mut x = if fine { power4::<true, false>(u, r) } else { power4::<false, false>(u, r) };
                // Code 0 takes the toe too, so that a pure power (no toe) decodes it to 0 exactly.
                let (toe, slope) =
                    (_mm512_set1_ps((c.toe_decoded * max).max(0.5)), _mm512_set1_ps(1.0 / (max * c.slope)));
                for k in 0..4 {
                    let below = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(code[k], toe);
                    x[k] = _mm512_mask_mul_ps(x[k], below, code[k], slope);
                }
                x
            }
            _ => code.map(|c| _mm512_mul_ps(c, _mm512_set1_ps(1.0 / max))),
        };
        for (k, x) in x.iter().enumerate() {
            // SAFETY: as the loads; lin.len() ≥ codes.len().
            unsafe { _mm512_storeu_ps(lin.as_mut_ptr().add(j + 16 * k), *x) };
        }
    }
}

/// Whether the CPU also has AVX-512 VBMI (byte permutes), for `decode_bytes`. Read once.
fn vbmi() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(|| std::arch::is_x86_feature_detected!("avx512vbmi"))
}

/// A 256-entry float32 table as four byte planes (`decode_bytes`): `.0[4b + q]` holds byte b
/// (little-endian) of entries 64q … 64q + 63. Built once, with the decoding curve.
#[derive(Clone, Debug)]
pub struct BytePlanes([[u8; 64]; 16]);

impl BytePlanes {
    /// The planes of `table` (256 values).
    pub fn new(table: &[f32]) -> BytePlanes {
        assert_eq!(table.len(), 256, "the decoding of the 256 codes");
        BytePlanes(std::array::from_fn(|row| {
            let (b, q) = (row / 4, row % 4);
            std::array::from_fn(|i| table[64 * q + i].to_le_bytes()[b])
        }))
    }
}

/// 8-bit RGB codes (`codes.len()` a multiple of 192: 64 pixels) decoded by a 256-entry table of
/// float32 into planes (per 64 pixels: their 64 reds, then greens, then blues), without gathers
/// (which cost more than computing the curve on Zen 5). The three byte planes of 64 pixels
/// are gathered from the three vectors of their codes by two byte permutes each; the table's
/// four byte planes sit in sixteen registers, each looked up by two 128-byte permutes
/// (`vpermi2b`, the code's low seven bits) and a blend on its top bit; the bytes are
/// interleaved back into floats by unpacking. The unpacks work within 128-bit lanes, so the
/// first permutes also put the codes in the order that makes the floats come out in place. The
/// values are the table's exactly.
///
/// # Safety
/// The CPU has AVX-512 F, BW, DQ, VL and VBMI; `lin.len() ≥ codes.len()`.
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,avx512vbmi")]
unsafe fn decode_bytes(codes: &[u8], lin: &mut [f32], table: &BytePlanes) {
    assert!(codes.len().is_multiple_of(192) && lin.len() >= codes.len());
    // plane[b][q]: byte b of the floats 64q … 64q + 63.
    // SAFETY: 64 bytes each.
    let plane: [[__m512i; 4]; 4] = std::array::from_fn(|b| {
        std::array::from_fn(|q| unsafe { _mm512_loadu_si512(table.0[4 * b + q].as_ptr() as *const _) })
    });
    // SAFETY: 64 bytes each (`DEINTERLEAVE`).
    let load = |b: &[u8; 64]| unsafe { _mm512_loadu_si512(b.as_ptr() as *const _) };
    let pick: [(__m512i, __m512i, __mmask64); 3] =
        std::array::from_fn(|c| (load(&DEINTERLEAVE.0[c]), load(&DEINTERLEAVE.1[c]), DEINTERLEAVE.2[c]));
    for (chunk, out) in codes.chunks_exact(192).zip(lin.chunks_exact_mut(192)) {
        // SAFETY: 192 bytes in the chunk.
        let v: [__m512i; 3] =
            std::array::from_fn(|q| unsafe { _mm512_loadu_si512(chunk.as_ptr().add(64 * q) as *const _) });
        for (c, (first, third, from_third)) in pick.iter().enumerate() {
            let codes =
                _mm512_mask_permutexvar_epi8(_mm512_permutex2var_epi8(v[0], *first, v[1]), *from_third, *third, v[2]);
            let high = _mm512_movepi8_mask(codes);
            // (Written out: a closure here was not inlined.)
            let (l0, h0) = (
                _mm512_permutex2var_epi8(plane[0][0], codes, plane[0][1]),
                _mm512_permutex2var_epi8(plane[0][2], codes, plane[0][3]),
            );
            let (l1, h1) = (
                _mm512_permutex2var_epi8(plane[1][0], codes, plane[1][1]),
                _mm512_permutex2var_epi8(plane[1][2], codes, plane[1][3]),
            );
            let (l2, h2) = (
                _mm512_permutex2var_epi8(plane[2][0], codes, plane[2][1]),
                _mm512_permutex2var_epi8(plane[2][2], codes, plane[2][3]),
            );
            let (l3, h3) = (
                _mm512_permutex2var_epi8(plane[3][0], codes, plane[3][1]),
                _mm512_permutex2var_epi8(plane[3][2], codes, plane[3][3]),
            );
            let (b0, b1) = (_mm512_mask_blend_epi8(high, l0, h0), _mm512_mask_blend_epi8(high, l1, h1));
            let (b2, b3) = (_mm512_mask_blend_epi8(high, l2, h2), _mm512_mask_blend_epi8(high, l3, h3));
            let (w01, w23) = (_mm512_unpacklo_epi8(b0, b1), _mm512_unpacklo_epi8(b2, b3));
            let (x01, x23) = (_mm512_unpackhi_epi8(b0, b1), _mm512_unpackhi_epi8(b2, b3));
            let floats = [
                _mm512_unpacklo_epi16(w01, w23),
                _mm512_unpackhi_epi16(w01, w23),
                _mm512_unpacklo_epi16(x01, x23),
                _mm512_unpackhi_epi16(x01, x23),
            ];
            for (k, f) in floats.iter().enumerate() {
                // SAFETY: 192 floats in `out`.
                unsafe { _mm512_storeu_si512(out.as_mut_ptr().add(64 * c + 16 * k) as *mut _, *f) };
            }
        }
    }
}

/// The matrix `m` on the RGB pixels of `lin` (interleaved, a multiple of 16 pixels; or
/// `planar`, in planes of 64 pixels, see `planar`), in place,
/// with the highlight blend `highlights` for the pixels whose smallest input channel exceeds
/// its knee (computed as the table path computes it, pixel by pixel, so that a pixel's result
/// does not depend on its neighbours). Returns how many pixels came out with a channel outside
/// [0, 1] (the encoded values are outside it exactly then: the curves are increasing with
/// f(0) = 0 and f(1) = 1).
///
/// # Safety
/// The CPU has AVX-512 F, BW, DQ and VL (`available`).
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
pub unsafe fn mix(lin: &mut [f32], m: &[[f32; 3]; 3], highlights: Option<HighlightBlend>, planar: bool) -> usize {
    assert!(lin.len().is_multiple_of(if planar { 192 } else { 48 }));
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
    let knee = highlights.map(|h| _mm512_set1_ps(h.knee));
    let mut clipped = 0;
    if planar {
        for planes in lin.chunks_exact_mut(192) {
            for q in (0..64).step_by(16) {
                // SAFETY: 192 floats in the chunk: the planes at 0, 64 and 128.
                let [r, g, b] = [0, 64, 128].map(|o| unsafe { _mm512_loadu_ps(planes.as_ptr().add(o + q)) });
                let [x, y, z] = matrix16(r, g, b, &mm, highlights, knee);
                clipped += outside_unit(x, y, z).count_ones() as usize;
                for (o, v) in [(0, x), (64, y), (128, z)] {
                    // SAFETY: as the loads.
                    unsafe { _mm512_storeu_ps(planes.as_mut_ptr().add(o + q), v) };
                }
            }
        }
        return clipped;
    }
    for pixels in lin.chunks_exact_mut(48) {
        // SAFETY: 48 floats in the chunk.
        let [v0, v1, v2] = [0, 16, 32].map(|o| unsafe { _mm512_loadu_ps(pixels.as_ptr().add(o)) });
        let r = _mm512_permutex2var_ps(_mm512_permutex2var_ps(v0, r01, v1), r2, v2);
        let g = _mm512_permutex2var_ps(_mm512_permutex2var_ps(v0, g01, v1), g2, v2);
        let b = _mm512_permutex2var_ps(_mm512_permutex2var_ps(v0, b01, v1), b2, v2);
        let [x, y, z] = matrix16(r, g, b, &mm, highlights, knee);
        let outside = outside_unit(x, y, z);
        clipped += outside.count_ones() as usize;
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

/// m·(r, g, b) on 16 pixels (planes), with the highlight blend for those above the knee.
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
fn matrix16(
    r: __m512,
    g: __m512,
    b: __m512,
    mm: &[[__m512; 3]; 3],
    highlights: Option<HighlightBlend>,
    knee: Option<__m512>,
) -> [__m512; 3] {
    // m·(r, g, b) by fused multiply-adds, m2·b + (m1·g + m0·r): three instructions instead
    // of five, and two roundings fewer than the scalar path's (m0·r + m1·g) + m2·b (so the
    // results may differ from the table kernel's where either rounds the other way).
    let row = |w: &[__m512; 3]| _mm512_fmadd_ps(w[2], b, _mm512_fmadd_ps(w[1], g, _mm512_mul_ps(w[0], r)));
    let (mut x, mut y, mut z) = (row(&mm[0]), row(&mm[1]), row(&mm[2]));
    if let (Some(h), Some(knee)) = (highlights, knee) {
        let above = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(_mm512_min_ps(_mm512_min_ps(r, g), b), knee);
        if above != 0 {
            let planes = |v: [__m512; 3]| {
                let mut a = [[0f32; 16]; 3];
                for (a, v) in a.iter_mut().zip(v) {
                    // SAFETY: 16 floats in a.
                    unsafe { _mm512_storeu_ps(a.as_mut_ptr(), v) };
                }
                a
            };
            let mut o = planes([x, y, z]);
            h.apply_lanes(above as u32, &planes([r, g, b]), &mut o);
            // SAFETY: 16 floats in each.
            [x, y, z] = o.map(|p| unsafe { _mm512_loadu_ps(p.as_ptr()) });
        }
    }
    [x, y, z]
}

/// The lanes where any of x, y, z is outside [0, 1] (or NaN), by the bits: as unsigned
/// integers, the floats of [+0, 1] are exactly those ≤ 1's bits, and every negative float and
/// every NaN is above them; −0 too, so each value is first added to +0 (which turns −0 into +0
/// and leaves the rest alone). Then the largest of the three is above 1's bits exactly when a
/// channel is outside. Six instructions instead of six compares and five mask operations
/// (10 % of the 16-bit kernel's time).
#[inline]
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
fn outside_unit(x: __m512, y: __m512, z: __m512) -> __mmask16 {
    let bits = |v: __m512| _mm512_castps_si512(_mm512_add_ps(v, _mm512_setzero_ps()));
    let largest = _mm512_max_epu32(_mm512_max_epu32(bits(x), bits(y)), bits(z));
    _mm512_cmpgt_epu32_mask(largest, _mm512_set1_epi32(1.0f32.to_bits() as i32))
}

/// Encodes the linear values of `lin` (a multiple of `STEP`) by the curve (None: linear) and
/// quantises them into `dst`: v·max + offset, truncated, saturated to [0, max], the offset
/// being the block's dither plus ½ (`noise`: the pipeline's `block_offsets`) when given, else ½.
/// Values are clamped to [0, 1] first (NaN to 0): the codes of values outside are 0 and max
/// either way.
///
/// # Safety
/// The CPU has AVX-512 F, BW, DQ and VL (`available`); `dst` and `noise` (if given) are at
/// least as long as `lin`.
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
pub unsafe fn encode<T: IntSample>(
    lin: &[f32],
    dst: &mut [T],
    curve: Option<&Curve>,
    noise: Option<&[f32]>,
    planar: bool,
) {
    assert!(lin.len().is_multiple_of(STEP) && dst.len() >= lin.len() && noise.is_none_or(|n| n.len() >= lin.len()));
    assert!(!planar || (T::MAX == 255 && vbmi() && lin.len().is_multiple_of(192)));
    // SAFETY: the caller's promise and the lengths asserted; one loop per case, so that the
    // noise's presence and the layout are not tested per vector.
    unsafe {
        match (noise, planar) {
            (Some(noise), false) => encode_interleaved::<T, true>(lin, dst, curve, noise),
            (None, false) => encode_interleaved::<T, false>(lin, dst, curve, &[]),
            (Some(noise), true) => encode_planar::<T, true>(lin, dst, curve, noise),
            (None, true) => encode_planar::<T, false>(lin, dst, curve, &[]),
        }
    }
}

/// `encode_with` from interleaved pixels, compiled for AVX-512 without VBMI.
///
/// # Safety
/// As `encode`.
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,popcnt")]
unsafe fn encode_interleaved<T: IntSample, const DITHER: bool>(
    lin: &[f32],
    dst: &mut [T],
    curve: Option<&Curve>,
    noise: &[f32],
) {
    // SAFETY: the caller's promise.
    unsafe { encode_with::<T, DITHER, false>(lin, dst, curve, noise) }
}

/// `encode_with` from planes, compiled for AVX-512 with VBMI (its byte permutes).
///
/// # Safety
/// As `encode`; the CPU has VBMI and T is u8.
#[target_feature(enable = "avx512f,avx512bw,avx512dq,avx512vl,avx512vbmi,popcnt")]
unsafe fn encode_planar<T: IntSample, const DITHER: bool>(
    lin: &[f32],
    dst: &mut [T],
    curve: Option<&Curve>,
    noise: &[f32],
) {
    // SAFETY: the caller's promise.
    unsafe { encode_with::<T, DITHER, true>(lin, dst, curve, noise) }
}

/// `encode`, with the dither (`DITHER`: `noise` as long as `lin`) or without, from interleaved
/// pixels or from planes (`PLANAR`, 8-bit codes: each plane's codes gathered as bytes, and the
/// three planes of 64 pixels interleaved back by two byte permutes a vector).
///
/// Without target features of its own, and always inlined: the two callers above compile it
/// for their features (VBMI only where `PLANAR` needs it).
///
/// # Safety
/// As `encode`; the CPU has the caller's features; with `PLANAR`, VBMI, and T is u8.
#[inline(always)]
unsafe fn encode_with<T: IntSample, const DITHER: bool, const PLANAR: bool>(
    lin: &[f32],
    dst: &mut [T],
    curve: Option<&Curve>,
    noise: &[f32],
) {
    // SAFETY: 64 bytes each (`INTERLEAVE`).
    let load = |b: &[u8; 64]| unsafe { _mm512_loadu_si512(b.as_ptr() as *const _) };
    let interleave: [(__m512i, __m512i, __mmask64); 3] =
        std::array::from_fn(|q| (load(&INTERLEAVE.0[q]), load(&INTERLEAVE.1[q]), INTERLEAVE.2[q]));
    let fine = T::MAX != 255;
    let registers = curve.map(|c| if fine { registers::<true>(&c.power) } else { registers::<false>(&c.power) });
    // The power's domain starts at 2^−63 for a pure power (two tables of octaves), at 2^−31
    // for curves with a toe (one table: their values below the toe, ≥ 2^−9, take the toe).
    let wide = curve.is_some_and(|c| c.toe == 0.0);
    let least = f32::from_bits(if wide { 127 - 63 } else { 127 - 31 } << 23);
    // Values below the toe take it, on their value clamped to [0, 1] (not to the power's
    // domain: 0 must give 0 whatever the dither); a pure power's "toe" is below 2·least, where
    // x itself stands for x^p (within 0.02 of a 16-bit code for p ≥ 0.35, `Curve::fits`).
    let toe = curve.map_or(0.0, |c| c.toe.max(2.0 * least));
    let step = Step { curve, registers, fine, wide, least, toe };
    if PLANAR {
        for group in (0..lin.len()).step_by(192) {
            // SAFETY: group + 192 ≤ lin.len() (a multiple of 192, asserted by `encode`).
            let planes = unsafe {
                [
                    bytes(step.codes::<T, DITHER>(lin, noise, group)),
                    bytes(step.codes::<T, DITHER>(lin, noise, group + 64)),
                    bytes(step.codes::<T, DITHER>(lin, noise, group + 128)),
                ]
            };
            for (q, (from_two, from_third, third)) in interleave.iter().enumerate() {
                let v = _mm512_mask_permutexvar_epi8(
                    _mm512_permutex2var_epi8(planes[0], *from_two, planes[1]),
                    *third,
                    *from_third,
                    planes[2],
                );
                // SAFETY: T is u8 (asserted by `encode`); group + 192 ≤ lin.len() ≤ dst.len().
                unsafe { _mm512_storeu_si512(dst.as_mut_ptr().add(group + 64 * q) as *mut _, v) };
            }
        }
    } else {
        for j in (0..lin.len()).step_by(STEP) {
            // SAFETY: j + STEP ≤ lin.len() (a multiple of STEP).
            let codes = unsafe { step.codes::<T, DITHER>(lin, noise, j) };
            for (k, c) in codes.iter().enumerate() {
                // SAFETY: dst.len() ≥ lin.len().
                unsafe { store(dst.as_mut_ptr().add(j + 16 * k), *c) };
            }
        }
    }
}

/// The byte permutes that interleave three planes of 64 codes into 192 bytes of RGB: output
/// byte o is byte o/3 of plane o mod 3. For each of the three output vectors: the index into
/// the first two planes (`vpermi2b`), the index into the third, and the bytes that take it.
static INTERLEAVE: ([[u8; 64]; 3], [[u8; 64]; 3], [u64; 3]) = {
    let (mut two, mut third, mut mask) = ([[0u8; 64]; 3], [[0u8; 64]; 3], [0u64; 3]);
    let mut o = 0;
    while o < 192 {
        let (q, i) = (o / 64, o % 64);
        two[q][i] = (64 * (o % 3) % 128 + o / 3) as u8;
        third[q][i] = (o / 3) as u8;
        if o % 3 == 2 {
            mask[q] |= 1 << i;
        }
        o += 1;
    }
    (two, third, mask)
};

/// The byte permutes of `decode_bytes`: for each channel c, byte i of its plane is the code of
/// pixel p(i) = 16k + 4L + j (i = 16L + 4k + j: the order that the unpacks into floats undo),
/// byte 3·p(i) + c of the 192. The index into the first two vectors, the index into the third,
/// and the bytes that take it.
static DEINTERLEAVE: ([[u8; 64]; 3], [[u8; 64]; 3], [u64; 3]) = {
    let (mut two, mut third, mut mask) = ([[0u8; 64]; 3], [[0u8; 64]; 3], [0u64; 3]);
    let mut c = 0;
    while c < 3 {
        let mut i = 0;
        while i < 64 {
            let (lane, k, j) = (i / 16, (i % 16) / 4, i % 4);
            let source = 3 * (16 * k + 4 * lane + j) + c;
            two[c][i] = (source % 128) as u8;
            third[c][i] = (source % 64) as u8;
            if source >= 128 {
                mask[c] |= 1 << i;
            }
            i += 1;
        }
        c += 1;
    }
    (two, third, mask)
};

/// Sixty-four codes (four vectors of 32-bit lanes) as bytes, in order. Always inlined into its
/// caller, which has AVX-512 F and BW.
#[inline(always)]
unsafe fn bytes(codes: [__m512i; 4]) -> __m512i {
    let b = codes.map(|c| _mm512_cvtusepi32_epi8(c));
    _mm512_inserti32x4::<3>(
        _mm512_inserti32x4::<2>(_mm512_inserti32x4::<1>(_mm512_castsi128_si512(b[0]), b[1]), b[2]),
        b[3],
    )
}

/// What `encode_with` computes for each 64 values, set up once.
struct Step<'a> {
    curve: Option<&'a Curve>,
    registers: Option<PowerRegisters>,
    fine: bool,
    wide: bool,
    least: f32,
    toe: f32,
}

impl Step<'_> {
    /// The codes (32-bit lanes, in [0, `T::MAX`] after the saturating narrowing) of the 64
    /// values of `lin` at `j`, with the offsets of `noise` (`DITHER`) or ½. Always inlined into
    /// its caller, which has AVX-512 F, BW, DQ and VL.
    ///
    /// # Safety
    /// j + 64 ≤ lin.len(), and ≤ noise.len() with the dither.
    #[inline(always)]
    unsafe fn codes<T: IntSample, const DITHER: bool>(&self, lin: &[f32], noise: &[f32], j: usize) -> [__m512i; 4] {
        let (one, max, half, least) =
            (_mm512_set1_ps(1.0), _mm512_set1_ps(T::MAX as f32), _mm512_set1_ps(0.5), _mm512_set1_ps(self.least));
        // max(·, 0) sends NaN (the second operand) and negatives to 0; max(·, least) then
        // puts the power's argument in its domain.
        let zero = _mm512_setzero_ps();
        let load = |k: usize| _mm512_min_ps(_mm512_max_ps(_mm512_loadu_ps(lin.as_ptr().add(j + 16 * k)), zero), one);
        let x = [load(0), load(1), load(2), load(3)];
        let e = match (self.curve, &self.registers) {
            (Some(c), Some(r)) => {
                // (Written out: a closure here was not inlined.)
                let u = [
                    _mm512_max_ps(x[0], least),
                    _mm512_max_ps(x[1], least),
                    _mm512_max_ps(x[2], least),
                    _mm512_max_ps(x[3], least),
                ];
                let mut e = match (self.fine, self.wide) {
                    (true, true) => power4::<true, true>(u, r),
                    (true, false) => power4::<true, false>(u, r),
                    (false, true) => power4::<false, true>(u, r),
                    (false, false) => power4::<false, false>(u, r),
                };
                for k in 0..4 {
                    let power = _mm512_fmsub_ps(_mm512_set1_ps(c.a), e[k], _mm512_set1_ps(c.a - 1.0));
                    let toe = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(x[k], _mm512_set1_ps(self.toe));
                    e[k] = _mm512_mask_mul_ps(power, toe, x[k], _mm512_set1_ps(c.slope));
                }
                e
            }
            _ => x,
        };
        let mut codes = [_mm512_setzero_si512(); 4];
        for k in 0..4 {
            let offset = if DITHER { _mm512_loadu_ps(noise.as_ptr().add(j + 16 * k)) } else { half };
            // e ∈ [0, 1 + ε] (x ∈ [0, 1], the power and the toe increasing from 0) and the
            // offset > 0 (the noise > −½): the code before truncation is ≥ 0 and at most max + 1,
            // which the unsigned saturating narrowing brings back to max.
            codes[k] = _mm512_cvttps_epu32(_mm512_fmadd_ps(e[k], max, offset));
        }
        codes
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rgb::color_space;
    use crate::rgb::gamut::Gamut;
    use crate::rgb::pipeline::Pipeline;

    #[test]
    fn the_power_is_within_a_hundredth_of_a_code() {
        // Against f64's powf, for the exponents of the curves the kernel takes (sRGB,
        // BT.709/2020, BT.1886, ROMM, Adobe RGB's 563/256, 2.2) both ways, on 2²² points of
        // (0, 1) and 2¹⁸ log-spaced points of the domain (from 2^−63, or 2^−31 in the narrow
        // form): the cubics within 0.01 of a 16-bit code, the quadratics of an 8-bit code.
        if !available() {
            return;
        }
        fn run(power: &Power, fine: bool, wide: bool, xs: &[f32]) -> Vec<f32> {
            // SAFETY: the CPU has the features (checked by the caller); 64 floats a step.
            unsafe {
                let r = if fine { registers::<true>(power) } else { registers::<false>(power) };
                let mut out = vec![0f32; xs.len()];
                for (x, o) in xs.chunks_exact(STEP).zip(out.chunks_exact_mut(STEP)) {
                    let v = std::array::from_fn(|q| _mm512_loadu_ps(x.as_ptr().add(16 * q)));
                    let y = match (fine, wide) {
                        (true, true) => power4::<true, true>(v, &r),
                        (true, false) => power4::<true, false>(v, &r),
                        (false, true) => power4::<false, true>(v, &r),
                        (false, false) => power4::<false, false>(v, &r),
                    };
                    for (q, y) in y.iter().enumerate() {
                        _mm512_storeu_ps(o.as_mut_ptr().add(16 * q), *y);
                    }
                }
                out
            }
        }
        let uniform: Vec<f32> = (0..1u32 << 22).map(|k| (k as f32 + 0.5) / (1u32 << 22) as f32).collect();
        for g in [2.4, 1.0 / 0.45, 1.8, 2.2, 563.0 / 256.0] {
            for p in [g, 1.0 / g] {
                let power = Power::new(p);
                for wide in [true, false] {
                    let low = if wide { -63.0 } else { -31.0 };
                    let mut xs: Vec<f32> =
                        (0..1u32 << 18).map(|k| (low * (1.0 - k as f64 / (1u32 << 18) as f64)).exp2() as f32).collect();
                    xs.extend(&uniform);
                    for (fine, codes) in [(true, 65535.0), (false, 255.0)] {
                        let out = run(&power, fine, wide, &xs);
                        let worst = xs
                            .iter()
                            .zip(&out)
                            .map(|(x, o)| (*o as f64 - (*x as f64).powf(p)).abs() * codes)
                            .fold(0.0, f64::max);
                        assert!(worst < 0.01, "x^{p}, fine {fine}, wide {wide}: {worst} of a code");
                    }
                }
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
                // Lane k: (a, b, edges[k]) and the channels turned about.
                let lanes: [[f32; 3]; 16] = std::array::from_fn(|k| [a, b, edges[k]]);
                for turn in 0..3 {
                    let channel = |c: usize| {
                        let v: [f32; 16] = std::array::from_fn(|k| lanes[k][(c + turn) % 3]);
                        // SAFETY: 16 floats.
                        unsafe { _mm512_loadu_ps(v.as_ptr()) }
                    };
                    // SAFETY: the CPU has the features (checked above).
                    let mask = unsafe { outside_unit(channel(0), channel(1), channel(2)) };
                    for (k, lane) in lanes.iter().enumerate() {
                        let expected = !lane.iter().all(|v| (0.0..=1.0).contains(v));
                        assert_eq!(mask & (1 << k) != 0, expected, "{lane:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn eight_bit_blocks_give_the_same_codes_planar_and_interleaved() {
        // The interleaved 8-bit path (AVX-512 CPUs without VBMI: the curve computed, float
        // permutes in the matrix) against the planar one, on every code in every channel and
        // random pixels, without dither: within a code of each other (the decodings differ by
        // the quadratics' ~1e-6), and the same clip count but for values at the edge.
        if !available() || !vbmi() {
            return;
        }
        let (srgb, p3) = (color_space("sRGB").unwrap(), color_space("Display P3").unwrap());
        let p = Pipeline::new(srgb.transfer, p3.xyz_to_rgb * srgb.rgb_to_xyz, Gamut::Keep, p3.transfer);
        let (dec, en) = (
            Curve::new(srgb.transfer.toe_power_form().unwrap(), true),
            Curve::new(p3.transfer.toe_power_form().unwrap(), false),
        );
        let table: Vec<f32> = (0..256).map(|c| srgb.transfer.decode(c as f64 / 255.0) as f32).collect();
        let dec = dec.with_bytes(&table);
        let m = p.matrix.0.map(|row| row.map(|v| v as f32));
        let mut codes: Vec<u8> = (0..=255u8).flat_map(|k| [k, 0, 0, 0, k, 0, 0, 0, k, k, k, k]).collect();
        codes.extend((0..3 * 64 * 20u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 24) as u8));
        codes.truncate(codes.len() / 192 * 192);
        let run = |planar: bool| {
            let (mut lin, mut out) = (vec![0f32; codes.len()], vec![0u8; codes.len()]);
            // SAFETY: the CPU has the features (checked above); the lengths are multiples of 192.
            let clipped = unsafe {
                decode(&codes, &mut lin, Some(&dec), planar);
                let clipped = mix(&mut lin, &m, None, planar);
                encode(&lin, &mut out, Some(&en), None, planar);
                clipped
            };
            (out, clipped)
        };
        let ((a, ca), (b, cb)) = (run(true), run(false));
        assert!(a.iter().zip(&b).all(|(x, y)| x.abs_diff(*y) <= 1));
        assert!(ca.abs_diff(cb) <= 2, "{ca} {cb}");
    }

    #[test]
    fn the_byte_planes_give_the_decoding_table_exactly() {
        // Every 8-bit code in every channel, in an order that mixes the permutes' halves and
        // lanes, decoded into planes: bit for bit the table's value of each pixel's channel, in
        // its plane (a table of distinct, arbitrary bits).
        if !available() || !vbmi() {
            return;
        }
        let table: [f32; 256] =
            std::array::from_fn(|c| f32::from_bits(0x3A00_0000 + (c as u32 * 0x0001_9D3B) % 0x0500_0000));
        let codes: Vec<u8> = (0..192 * 8u32).map(|i| ((i * 167 + i / 256) % 256) as u8).collect();
        let mut lin = vec![0f32; codes.len()];
        // SAFETY: the CPU has the features (checked above); 192 · 8 values.
        unsafe { decode_bytes(&codes, &mut lin, &BytePlanes::new(&table)) };
        for (group, (c, l)) in codes.chunks_exact(192).zip(lin.chunks_exact(192)).enumerate() {
            for p in 0..64 {
                for ch in 0..3 {
                    let (code, value) = (c[3 * p + ch], l[64 * ch + p]);
                    assert_eq!(
                        value.to_bits(),
                        table[code as usize].to_bits(),
                        "group {group}, pixel {p}, channel {ch}"
                    );
                }
            }
        }
    }
}
