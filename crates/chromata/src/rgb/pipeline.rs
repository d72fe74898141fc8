//! Compiled colour transforms: decode → one fused 3×3 matrix → gamut mapping → encode, built
//! once and applied to any number of pixels in one multi-threaded pass, as OpenColorIO and lcms2
//! do.
//!
//! float64 data runs through the exact transfer functions. float32 data (images) runs through
//! per-transfer lookup tables indexed by the float's exponent and top mantissa bits (512
//! segments per octave over 2⁻²⁴…2⁶, a quadratic through each segment's ends and middle):
//! error ≲ 1e-8 on the smooth parts, below float32's own resolution; +0 has its own entry;
//! values outside that range, negatives of curves that are not odd and non-finite values take
//! the exact function. 8- and 16-bit outputs use a chord per segment instead (`CodeLut`).

use crate::math::Mat3;
use crate::rgb::gamut::Gamut;
use crate::rgb::transfer::Transfer;
use std::sync::OnceLock;

const LUT_LOW_EXP: i32 = -24;
const LUT_HIGH_EXP: i32 = 6;
const LUT_SHIFT: u32 = 14; // 23 − 9 mantissa bits kept: 512 segments per octave

/// A fast float32 evaluation of one transfer direction.
#[derive(Clone, Debug)]
pub struct FloatLut {
    /// Per segment [c0, c1, c2, 0]: f(t) ≈ c0 + t·(c1 + t·c2) for t ∈ [0, 1) across the
    /// segment; c0 is NaN where the segment must use the exact function. One 16-byte row a
    /// segment, so that a lane's three coefficients are one load.
    coeffs: Vec<[f32; 4]>,
    /// f(+0): photographs are full of black pixels, which would otherwise each take the exact
    /// function (and make their whole vector of eight take it).
    zero: f32,
    transfer: Transfer,
    encode: bool,
    /// f(−x) = −f(x) for this curve (the power laws), so negatives use the table too.
    mirror: bool,
}

const LUT_LO: u32 = ((LUT_LOW_EXP + 127) as u32) << (23 - LUT_SHIFT);

impl FloatLut {
    fn exact(&self, x: f32) -> f32 {
        let x = x as f64;
        (if self.encode { self.transfer.encode(x) } else { self.transfer.decode(x) }) as f32
    }

    /// The table of one transfer curve: its encoding when `encode`, else its decoding.
    pub fn new(transfer: Transfer, encode: bool) -> Self {
        let f = |x: f64| if encode { transfer.encode(x) } else { transfer.decode(x) };
        let mut coeffs = Vec::new();
        for (x0, x1) in segment_ends() {
            let (a, m, b) = (f(x0), f(0.5 * (x0 + x1)), f(x1));
            // The parabola through t = 0, ½, 1.
            let q2 = 2.0 * (a + b - 2.0 * m);
            let q1 = b - a - q2;
            // Where the curve has a kink or a jump inside the segment (the branch points of the
            // piecewise standards; BT.709's branches even miss each other by 2e-4), the parabola
            // is off: mark the segment to use the exact function.
            let off = [0.125, 0.375, 0.625, 0.875].iter().any(|&t: &f64| {
                let p = a + t * (q1 + t * q2);
                (p - f(x0 + t * (x1 - x0))).abs() > 2e-8 * p.abs().max(1.0)
            });
            coeffs.push([if off { f32::NAN } else { a as f32 }, q1 as f32, q2 as f32, 0.0]);
        }
        FloatLut { coeffs, zero: f(0.0) as f32, transfer, encode, mirror: FloatLut::is_odd(transfer) }
    }

    /// Whether f(−x) = −f(x) for the curve (the power laws), so negatives use the tables too.
    fn is_odd(transfer: Transfer) -> bool {
        matches!(
            transfer,
            Transfer::Srgb
                | Transfer::Bt709
                | Transfer::Bt2020
                | Transfer::Bt1886
                | Transfer::Gamma(_)
                | Transfer::Pq
                | Transfer::Hlg
                | Transfer::Romm
        )
    }

    /// The curve at `x`: a table segment's parabola, or the exact function where the table
    /// cannot hold it (outside its range, NaN, ∞).
    #[inline(always)]
    pub fn eval(&self, x: f32) -> f32 {
        segment_eval(self, x)
    }

    /// Evaluates every element of `src` into `dst`.
    pub fn eval_slice(&self, src: &[f32], dst: &mut [f32]) {
        segment_eval_slice(self, src, dst)
    }
}

impl SegmentTable for FloatLut {
    fn segments(&self) -> usize {
        self.coeffs.len()
    }
    fn mirror(&self) -> bool {
        self.mirror
    }
    fn zero(&self) -> f32 {
        self.zero
    }
    fn exact(&self, x: f32) -> f32 {
        FloatLut::exact(self, x)
    }
    #[inline(always)]
    fn at(&self, seg: usize, t: f32) -> Option<f32> {
        let [a, c1, c2, _] = self.coeffs[seg];
        (!a.is_nan()).then_some(a + t * (c1 + t * c2))
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    unsafe fn at8(
        &self,
        seg: std::arch::x86_64::__m256i,
        t: std::arch::x86_64::__m256,
    ) -> Option<std::arch::x86_64::__m256> {
        use std::arch::x86_64::*;
        let rows = self.coeffs.as_ptr() as *const f32;
        // SAFETY (caller): every index is a segment of the table; the CPU has AVX2 and FMA.
        unsafe {
            // Each lane's row by one 16-byte load (lanes k and k + 4 in one register), then a
            // 4×4 transpose within the halves: 8 loads, 4 inserts and 7 shuffles instead of
            // three 32-bit gathers, which are slow on Zen 3 (the float32 sRGB → Rec.2020 kernel
            // went from 3.8–4.2 to 2.26–2.42 ns a value).
            let s = segment_indices(seg);
            let row = |k: usize| {
                _mm256_insertf128_ps::<1>(
                    _mm256_castps128_ps256(_mm_loadu_ps(rows.add(4 * s[k] as usize))),
                    _mm_loadu_ps(rows.add(4 * s[k + 4] as usize)),
                )
            };
            let (r0, r1, r2, r3) = (row(0), row(1), row(2), row(3));
            // (c0, c0′, c1, c1′) and (c2, c2′, 0, 0) of lanes 0 and 1, and of 2 and 3.
            let (lo01, hi01) = (_mm256_unpacklo_ps(r0, r1), _mm256_unpackhi_ps(r0, r1));
            let (lo23, hi23) = (_mm256_unpacklo_ps(r2, r3), _mm256_unpackhi_ps(r2, r3));
            let c0 = _mm256_shuffle_ps::<0b01_00_01_00>(lo01, lo23);
            if _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_UNORD_Q>(c0, c0)) != 0 {
                return None;
            }
            let c1 = _mm256_shuffle_ps::<0b11_10_11_10>(lo01, lo23);
            let c2 = _mm256_shuffle_ps::<0b01_00_01_00>(hi01, hi23);
            Some(_mm256_fmadd_ps(t, _mm256_fmadd_ps(t, c2, c1), c0))
        }
    }
}

/// The eight segment indices of a vector, for scalar loads of the table rows they name (on Zen 3
/// faster than a gather instruction; see `FloatLut` and `CodeLut`'s `at8`).
///
/// # Safety
/// The CPU has AVX (the callers run inside the AVX2 table lookup).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn segment_indices(seg: std::arch::x86_64::__m256i) -> [u32; 8] {
    let mut s = [0u32; 8];
    // SAFETY: a 32-byte unaligned store into the 32-byte array; AVX by the caller's promise.
    unsafe { std::arch::x86_64::_mm256_storeu_si256(s.as_mut_ptr() as *mut std::arch::x86_64::__m256i, seg) };
    s
}

/// A curve tabulated on the segments of the float's exponent and top mantissa bits (512 an
/// octave over 2⁻²⁴…2⁶), with +0 apart: `FloatLut` and `CodeLut`, which differ only in what
/// a segment holds. The lookup around it — the mirror for odd curves, +0, the exact function
/// outside the tables and on marked segments, eight lanes at a time with AVX2 — is shared.
trait SegmentTable {
    /// How many segments the table has (from `LUT_LO`).
    fn segments(&self) -> usize;
    /// f(−x) = −f(x): negatives look up |x|.
    fn mirror(&self) -> bool;
    /// f(+0).
    fn zero(&self) -> f32;
    /// The exact function.
    fn exact(&self, x: f32) -> f32;
    /// The value at position t ∈ [0, 1) of segment `seg`, or None where it is marked for the
    /// exact function.
    fn at(&self, seg: usize, t: f32) -> Option<f32>;
    /// `at` of eight lanes, None if any lane's segment is marked.
    ///
    /// # Safety
    /// Every index is below `segments()`; the CPU has AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    unsafe fn at8(
        &self,
        seg: std::arch::x86_64::__m256i,
        t: std::arch::x86_64::__m256,
    ) -> Option<std::arch::x86_64::__m256>;
}

/// The start and end of every segment of the tables, in order.
fn segment_ends() -> impl Iterator<Item = (f64, f64)> {
    let hi = ((LUT_HIGH_EXP + 127) as u32) << (23 - LUT_SHIFT);
    (LUT_LO..hi).map(|k| (f32::from_bits(k << LUT_SHIFT) as f64, f32::from_bits((k + 1) << LUT_SHIFT) as f64))
}

#[inline(always)]
fn segment_eval(l: &impl SegmentTable, x: f32) -> f32 {
    if l.mirror() && x < 0.0 {
        return -segment_eval_positive(l, -x);
    }
    segment_eval_positive(l, x)
}

#[inline(always)]
fn segment_eval_positive(l: &impl SegmentTable, x: f32) -> f32 {
    let bits = x.to_bits();
    // +0 only: −0 takes the exact function (its sign as the curve gives it).
    if bits == 0 {
        return l.zero();
    }
    let seg = (bits >> LUT_SHIFT).wrapping_sub(LUT_LO) as usize;
    // Negative floats have the sign bit set and land far outside; NaN and ∞ too.
    if seg < l.segments() {
        let t = (bits & ((1 << LUT_SHIFT) - 1)) as f32 * (1.0 / (1u32 << LUT_SHIFT) as f32);
        if let Some(y) = l.at(seg, t) {
            return y;
        }
    }
    l.exact(x)
}

fn segment_eval_slice(l: &impl SegmentTable, src: &[f32], dst: &mut [f32]) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU supports the features the function is compiled for.
            unsafe { segment_eval_slice_avx2(l, src, dst) };
            return;
        }
    }
    for (d, &x) in dst.iter_mut().zip(src) {
        *d = segment_eval(l, x);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn segment_eval_slice_avx2(l: &impl SegmentTable, src: &[f32], dst: &mut [f32]) {
    use std::arch::x86_64::*;
    let n = src.len().min(dst.len());
    let lo = _mm256_set1_epi32(LUT_LO as i32);
    let len = _mm256_set1_epi32(l.segments() as i32);
    let minus_one = _mm256_set1_epi32(-1);
    let mant = _mm256_set1_epi32((1 << LUT_SHIFT) - 1);
    let scale = _mm256_set1_ps(1.0 / (1u32 << LUT_SHIFT) as f32);
    let sign_mask = _mm256_set1_epi32(i32::MIN);
    let abs_mask = _mm256_set1_epi32(i32::MAX);
    let (zero_bits, zero_value) = (_mm256_setzero_si256(), _mm256_set1_ps(l.zero()));
    let mirror = l.mirror();
    let mut i = 0;
    while i + 8 <= n {
        // SAFETY: i + 8 ≤ n ≤ both lengths.
        let x = unsafe { _mm256_loadu_ps(src.as_ptr().add(i)) };
        let raw = _mm256_castps_si256(x);
        // Mirrored curves look up |x| and restore the sign; others send negatives to the
        // exact path (their sign bit lands them outside the table).
        let bits = if mirror { _mm256_and_si256(raw, abs_mask) } else { raw };
        let sign = _mm256_and_si256(raw, sign_mask);
        // +0 takes segment 0 for the lookup and f(0) after it (−0, rare, the exact function).
        let zero = _mm256_cmpeq_epi32(raw, zero_bits);
        let seg = _mm256_andnot_si256(zero, _mm256_sub_epi32(_mm256_srli_epi32::<{ LUT_SHIFT as i32 }>(bits), lo));
        let inside = _mm256_and_si256(_mm256_cmpgt_epi32(seg, minus_one), _mm256_cmpgt_epi32(len, seg));
        if _mm256_movemask_epi8(inside) == -1 {
            let t = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_and_si256(bits, mant)), scale);
            // SAFETY: every index is a segment (checked just above); the CPU has AVX2 and FMA.
            if let Some(y) = unsafe { l.at8(seg, t) } {
                let y = _mm256_blendv_ps(y, zero_value, _mm256_castsi256_ps(zero));
                let y = if mirror { _mm256_castsi256_ps(_mm256_or_si256(_mm256_castps_si256(y), sign)) } else { y };
                // SAFETY: as the load.
                unsafe { _mm256_storeu_ps(dst.as_mut_ptr().add(i), y) };
                i += 8;
                continue;
            }
        }
        for k in i..i + 8 {
            dst[k] = segment_eval(l, src[k]);
        }
        i += 8;
    }
    for k in i..n {
        dst[k] = segment_eval(l, src[k]);
    }
}

/// The encoding for integer outputs (8- and 16-bit codes): on `FloatLut`'s segments, the
/// curve's value at each segment's start and its rise across the segment, interpolated
/// linearly. The two values of a segment sit side by side, so one 64-bit gather lane fetches
/// both, where the quadratic `FloatLut` needs three 32-bit gathers a vector: half the encode's
/// time in the integer kernels. The straight line is within `CODE_LUT_TOLERANCE` (1/15 of half
/// a 16-bit code) of the exact curve on every segment it serves (checked at 15 points of each
/// segment when the table is built; the curves are smooth within a segment, so their largest
/// deviation from the chord is at most a few % above the largest of those samples), and a
/// segment that cannot meet it (a kink or jump of a piecewise standard inside it) is marked NaN
/// and takes the exact function, as do values outside 2⁻²⁴…2⁶ other than +0, NaN and ∞
/// (120 KiB of table).
#[derive(Clone, Debug)]
pub struct CodeLut {
    /// Per segment: f(x₀) (NaN where the exact function is used) and f(x₁) − f(x₀).
    pairs: Vec<[f32; 2]>,
    /// f(0).
    zero: f32,
    transfer: Transfer,
    /// f(−x) = −f(x) for this curve, as in `FloatLut`.
    mirror: bool,
}

/// How far the chord of a `CodeLut` segment may stray from the exact curve.
const CODE_LUT_TOLERANCE: f64 = 5e-7;

impl CodeLut {
    /// The encoding table of `transfer` for integer outputs.
    pub fn new(transfer: Transfer) -> Self {
        let f = |x: f64| transfer.encode(x);
        let pairs = segment_ends()
            .map(|(x0, x1)| {
                let (a, b) = (f(x0), f(x1));
                let off = (1..16).any(|j| {
                    let t = j as f64 / 16.0;
                    (a + t * (b - a) - f(x0 + t * (x1 - x0))).abs() > CODE_LUT_TOLERANCE
                });
                if off {
                    [f32::NAN, 0.0]
                } else {
                    [a as f32, (b - a) as f32]
                }
            })
            .collect();
        CodeLut { pairs, zero: f(0.0) as f32, transfer, mirror: FloatLut::is_odd(transfer) }
    }

    /// The encoded value of `x`: the segment's chord, or the exact function.
    #[inline(always)]
    pub fn eval(&self, x: f32) -> f32 {
        segment_eval(self, x)
    }

    /// Evaluates every element of `src` into `dst` (the same values as `eval`).
    pub fn eval_slice(&self, src: &[f32], dst: &mut [f32]) {
        segment_eval_slice(self, src, dst)
    }
}

impl SegmentTable for CodeLut {
    fn segments(&self) -> usize {
        self.pairs.len()
    }
    fn mirror(&self) -> bool {
        self.mirror
    }
    fn zero(&self) -> f32 {
        self.zero
    }
    fn exact(&self, x: f32) -> f32 {
        self.transfer.encode(x as f64) as f32
    }
    #[inline(always)]
    fn at(&self, seg: usize, t: f32) -> Option<f32> {
        let [a, rise] = self.pairs[seg];
        // Multiply, then add (not fused): the vector kernel's operations exactly.
        (!a.is_nan()).then_some(a + t * rise)
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    unsafe fn at8(
        &self,
        seg: std::arch::x86_64::__m256i,
        t: std::arch::x86_64::__m256,
    ) -> Option<std::arch::x86_64::__m256> {
        use std::arch::x86_64::*;
        let pairs = self.pairs.as_ptr() as *const f64;
        // SAFETY (caller): every index is a segment of the table; the CPU has AVX2.
        unsafe {
            // Eight scalar 64-bit loads, not two gather instructions, which are slow on Zen 3:
            // the encode (`eval_slice`, one thread, in cache) went from 1.03–1.17 to 0.79–1.13
            // ns a value (most runs 0.79–0.92), the same bits. Segments 0, 1, 4, 5 to the first
            // vector and 2, 3, 6, 7 to the second, so that the two shuffles give the eight
            // starts and the eight rises in order.
            let s = segment_indices(seg);
            let at = |k: usize| *pairs.add(s[k] as usize);
            let first = _mm256_castpd_ps(_mm256_setr_pd(at(0), at(1), at(4), at(5)));
            let second = _mm256_castpd_ps(_mm256_setr_pd(at(2), at(3), at(6), at(7)));
            let start = _mm256_shuffle_ps::<0b10_00_10_00>(first, second);
            if _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_UNORD_Q>(start, start)) != 0 {
                return None;
            }
            let rise = _mm256_shuffle_ps::<0b11_01_11_01>(first, second);
            Some(_mm256_add_ps(start, _mm256_mul_ps(t, rise)))
        }
    }
}

/// A compiled RGB → RGB (or XYZ) transform.
#[derive(Debug)]
pub struct Pipeline {
    /// The source space's transfer function, decoded first.
    pub decode: Transfer,
    /// Linear source → linear target (adaptation included).
    pub matrix: Mat3,
    /// Gamut mapping of the linear result.
    pub gamut: Gamut,
    /// The target's transfer function, encoded last.
    pub encode: Transfer,
    /// The matrix is the identity: skipped, so that one channel's NaN or ∞ stays its own.
    identity: bool,
    /// Highlight preservation, when asked for (`preserving_highlights`).
    highlights: Option<HighlightBlend>,
    /// Which kernels may convert 8/16-bit images (`with_table_kernels`, `without_avx512`).
    kernels: IntKernels,
    fast: OnceLock<(Option<FloatLut>, [[f32; 3]; 3], Option<FloatLut>)>,
    /// The encoding for integer outputs (None for linear), built on first use.
    code_encode: OnceLock<Option<CodeLut>>,
    /// Decoded value of every 8- and 16-bit code, built on first use.
    decode_u8: OnceLock<Vec<f32>>,
    decode_u16: OnceLock<Vec<f32>>,
    /// The curves of the AVX-512 integer kernel, built on first use (None: it does not apply).
    #[cfg(target_arch = "x86_64")]
    wide: OnceLock<KernelCurves<super::int_avx512::Curve>>,
    /// The curves of the AVX2 integer kernel, likewise.
    #[cfg(target_arch = "x86_64")]
    avx2: OnceLock<KernelCurves<super::int_avx2::Curve>>,
}

/// The decoding and encoding curves of an arithmetic integer kernel (None inside: linear
/// codes), or None where the kernel does not apply.
type KernelCurves<C> = Option<(Option<C>, Option<C>)>;

/// Which kernels may convert a pipeline's 8/16-bit images: the fastest the CPU and the curves
/// allow (AVX-512 arithmetic, then AVX2 arithmetic, then the tables), the AVX2 arithmetic or
/// the tables, or the tables alone.
#[derive(Clone, Copy, Debug, PartialEq)]
enum IntKernels {
    Fastest,
    #[cfg_attr(not(test), allow(dead_code))]
    NoAvx512,
    Tables,
}

impl Clone for Pipeline {
    fn clone(&self) -> Self {
        let p = Pipeline::new(self.decode, self.matrix, self.gamut, self.encode);
        Pipeline { highlights: self.highlights, kernels: self.kernels, ..p }
    }
}

/// Highlight preservation for display-referred images, whose clipped whites and near-clip
/// highlights carry no colour the adaptation could correct (a white background under a warm
/// light is recorded white, and adapting it turns it cyan). Above a knee in the *darkest* linear
/// input channel `m` — a colour is near white, and so near the clip level in every channel,
/// only when its darkest channel is — the result is blended from the adapted colour `o = M·rgb`
/// back to the input `rgb`:
///
/// `out = o + w·(rgb − o)`, with `w = 0` for `m ≤ k`, `w = 1` for `m ≥ 1`, and in between
/// `w = max(s(t), min(1, 4t)·c)`, `t = (m − k)/(1 − k)`, `s(t) = t²(3 − 2t)`,
/// `c = max over channels with o > 1 of (o − 1)/(o − rgb)` (the least blend that brings `o` back
/// into range), and the knee `k = 0.8` (linear; sRGB code 231 of 255).
///
/// So: below the knee the result is the plain adaptation (colour-science's, clipping included),
/// which keeps bright but unclipped neutrals such as a white card under a warm light (whose
/// brightest channel is near the clip level) adapted; a white stays white; the blend is
/// continuous; it never creates a clipped pixel (a mix of two in-range colours is in range), and
/// above the ramp it removes the clipping the plain adaptation would cause.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HighlightBlend {
    /// The knee k, in linear light.
    pub knee: f32,
}

impl HighlightBlend {
    /// The knee of `HighlightBlend`: 0.8 in linear light.
    pub const KNEE: f32 = 0.8;

    /// The weight w of the input colour, for darkest input channel `m`, input `rgb` and
    /// adapted colour `o`. Written without data-dependent branches (selects only): highlight
    /// pixels come in no predictable order.
    #[inline]
    pub fn weight(&self, m: f32, rgb: [f32; 3], o: [f32; 3]) -> f32 {
        let t = ((m - self.knee) / (1.0 - self.knee)).clamp(0.0, 1.0);
        let smooth = t * t * (3.0 - 2.0 * t);
        let least = |k: usize| {
            let q = (o[k] - 1.0) / (o[k] - rgb[k]);
            if o[k] > 1.0 {
                q
            } else {
                0.0
            }
        };
        let least = least(0).max(least(1)).max(least(2));
        let w = smooth.max((4.0 * t).min(1.0) * least).clamp(0.0, 1.0);
        if m >= 1.0 {
            1.0
        } else {
            w
        }
    }

    /// The weight of the input colour for input `rgb` and adapted colour `o`: 0 below the knee.
    #[inline]
    pub fn weight_for(&self, rgb: [f32; 3], o: [f32; 3]) -> f32 {
        let m = rgb[0].min(rgb[1]).min(rgb[2]);
        if m > self.knee {
            self.weight(m, rgb, o)
        } else {
            0.0
        }
    }

    /// `apply` on the lanes set in `lanes` (bit l: lane l) of N pixels held as planes: `rgb`
    /// the inputs, `o` the adapted colours, blended in place. The arithmetic kernels' few
    /// pixels above the knee, one by one, as the table path computes them.
    pub fn apply_lanes<const N: usize>(&self, lanes: u32, rgb: &[[f32; N]; 3], o: &mut [[f32; N]; 3]) {
        for l in (0..N).filter(|&l| lanes & (1 << l) != 0) {
            let out = self.apply([rgb[0][l], rgb[1][l], rgb[2][l]], [o[0][l], o[1][l], o[2][l]]);
            (o[0][l], o[1][l], o[2][l]) = (out[0], out[1], out[2]);
        }
    }

    /// Blends the adapted colour `o` towards the input `rgb` (linear light).
    #[inline]
    pub fn apply(&self, rgb: [f32; 3], o: [f32; 3]) -> [f32; 3] {
        let w = self.weight_for(rgb, o);
        if w == 0.0 {
            return o;
        }
        [o[0] + w * (rgb[0] - o[0]), o[1] + w * (rgb[1] - o[1]), o[2] + w * (rgb[2] - o[2])]
    }
}

const PIXELS_PER_TASK: usize = 1 << 14;

impl Pipeline {
    /// A transform: decode, matrix, gamut mapping, encode.
    pub fn new(decode: Transfer, matrix: Mat3, gamut: Gamut, encode: Transfer) -> Self {
        Pipeline {
            decode,
            matrix,
            gamut,
            encode,
            identity: matrix.0 == [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            highlights: None,
            kernels: IntKernels::Fastest,
            fast: OnceLock::new(),
            code_encode: OnceLock::new(),
            decode_u8: OnceLock::new(),
            decode_u16: OnceLock::new(),
            #[cfg(target_arch = "x86_64")]
            wide: OnceLock::new(),
            #[cfg(target_arch = "x86_64")]
            avx2: OnceLock::new(),
        }
    }

    /// The same transform with highlight preservation (see `HighlightBlend`) after the matrix.
    pub fn preserving_highlights(mut self) -> Self {
        self.highlights = Some(HighlightBlend { knee: HighlightBlend::KNEE });
        self
    }

    /// The same transform with 8- and 16-bit images converted by the lookup tables on every
    /// CPU: the same codes on every machine. (Where the CPU has AVX-512 or AVX2 they otherwise
    /// run the arithmetic kernel of `int_avx512` or `int_avx2`, 1.3–3× faster, whose codes
    /// differ from the tables' by at most one where either rounds the other way.)
    pub fn with_table_kernels(mut self) -> Self {
        self.kernels = IntKernels::Tables;
        self
    }

    /// The same transform with 8- and 16-bit images converted by the AVX2 kernel (`int_avx2`)
    /// even where the CPU has AVX-512, as on a CPU without it: for the tests of that kernel.
    #[cfg(test)]
    pub(crate) fn without_avx512(mut self) -> Self {
        self.kernels = IntKernels::NoAvx512;
        self
    }

    /// The highlight blend, when preservation is on.
    pub fn highlights(&self) -> Option<HighlightBlend> {
        self.highlights
    }

    /// One pixel, exactly (float64; the highlight blend in float32).
    #[inline]
    pub fn apply_pixel(&self, rgb: [f64; 3]) -> [f64; 3] {
        let lin = rgb.map(|v| self.decode.decode(v));
        self.mix(lin).map(|v| self.encode.encode(v))
    }

    /// A linear pixel through the matrix, the highlight blend and the gamut mapping: what lies
    /// between the two curves.
    #[inline]
    fn mix(&self, lin: [f64; 3]) -> [f64; 3] {
        let mut mixed = if self.identity { lin } else { self.matrix.mul_vec(lin) };
        if let Some(h) = self.highlights {
            // The weight in float32 (it only shapes a blend); the blend itself in float64.
            let w = h.weight_for(lin.map(|v| v as f32), mixed.map(|v| v as f32)) as f64;
            if w != 0.0 {
                mixed = [0, 1, 2].map(|k| mixed[k] + w * (lin[k] - mixed[k]));
            }
        }
        self.gamut.apply(mixed)
    }

    /// `apply_pixel` of every pixel of `src` into `dst` (the same length), a block at a time
    /// through `lin`: the curves through their slice kernels (`Transfer::decode_slice` /
    /// `encode_slice`, the same bits as per value), so that powers and logarithms run
    /// vectorised. `src` and `dst` may be the same memory (`None` for `src`: `dst` is read).
    fn apply_blocks_f64(&self, src: Option<&[f64]>, dst: &mut [f64]) {
        let mut lin = [0.0f64; 3 * BLOCK];
        for (k, d) in dst.chunks_mut(3 * BLOCK).enumerate() {
            let l = &mut lin[..d.len()];
            match src {
                Some(s) => self.decode.decode_slice(&s[k * 3 * BLOCK..][..d.len()], l),
                None => self.decode.decode_slice(d, l),
            }
            for px in l.chunks_exact_mut(3) {
                px.copy_from_slice(&self.mix([px[0], px[1], px[2]]));
            }
            self.encode.encode_slice(l, d);
        }
    }

    /// float64 pixels `(n, 3)` row-major into `dst`.
    pub fn apply_f64(&self, src: &[f64], dst: &mut [f64]) {
        // A bare matrix (linear in and out, no highlight blend, no gamut mapping) is the common
        // case of XYZ work: a tight loop the compiler keeps in registers.
        let plain = self.decode == Transfer::Linear
            && self.encode == Transfer::Linear
            && self.highlights.is_none()
            && self.gamut == Gamut::Keep;
        let m = self.matrix.0;
        let run = |s: &[f64], d: &mut [f64]| {
            if plain && self.identity {
                d.copy_from_slice(s);
                return;
            }
            if plain {
                for (a, b) in s.chunks_exact(3).zip(d.chunks_exact_mut(3)) {
                    let (x, y, z) = (a[0], a[1], a[2]);
                    b[0] = m[0][0] * x + m[0][1] * y + m[0][2] * z;
                    b[1] = m[1][0] * x + m[1][1] * y + m[1][2] * z;
                    b[2] = m[2][0] * x + m[2][1] * y + m[2][2] * z;
                }
                return;
            }
            self.apply_blocks_f64(Some(s), d);
        };
        if src.len() < 3 * PIXELS_PER_TASK {
            run(src, dst);
        } else {
            let parts: Vec<_> = src.chunks(3 * PIXELS_PER_TASK).zip(dst.chunks_mut(3 * PIXELS_PER_TASK)).collect();
            crate::parallel::map_owned(parts, |(s, d)| run(s, d));
        }
    }

    /// `apply_f64` over its own input: each pixel is read before it is written.
    pub fn apply_f64_in_place(&self, data: &mut [f64]) {
        let run = |d: &mut [f64]| self.apply_blocks_f64(None, d);
        if data.len() < 3 * PIXELS_PER_TASK {
            run(data);
        } else {
            crate::parallel::map_owned(data.chunks_mut(3 * PIXELS_PER_TASK).collect(), run);
        }
    }

    /// `apply_f32` over its own input (no second image and none of its page faults): each
    /// block is decoded (or copied) into a buffer before the block is overwritten. The same
    /// results as `apply_f32`.
    pub fn apply_f32_in_place(&self, data: &mut [f32]) {
        let (dec, _, _) = self.fast();
        let run = |d: &mut [f32]| {
            let mut buf = [0.0f32; 3 * BLOCK];
            for block in d.chunks_mut(3 * BLOCK) {
                let lin = &mut buf[..block.len()];
                match dec {
                    Some(l) => l.eval_slice(block, lin),
                    None => lin.copy_from_slice(block),
                }
                self.linear_block(lin, block, false);
            }
        };
        if data.len() < 3 * PIXELS_PER_TASK {
            run(data);
        } else {
            crate::parallel::map_owned(data.chunks_mut(3 * PIXELS_PER_TASK).collect(), run);
        }
    }

    fn fast(&self) -> &(Option<FloatLut>, [[f32; 3]; 3], Option<FloatLut>) {
        self.fast.get_or_init(|| {
            let lut = |t: Transfer, enc: bool| {
                if t == Transfer::Linear {
                    None
                } else {
                    Some(FloatLut::new(t, enc))
                }
            };
            let m = self.matrix.0.map(|row| row.map(|v| v as f32));
            (lut(self.decode, false), m, lut(self.encode, true))
        })
    }

    /// float32 pixels `(n, 3)` row-major into `dst`, in one pass (blocks of pixels that stay in
    /// cache: decode the block, matrix, gamut, encode).
    pub fn apply_f32(&self, src: &[f32], dst: &mut [f32]) {
        let (dec, _, _) = self.fast();
        let run = |s: &[f32], d: &mut [f32]| {
            let mut buf = [0.0f32; 3 * BLOCK];
            for (sb, db) in s.chunks(3 * BLOCK).zip(d.chunks_mut(3 * BLOCK)) {
                let lin = &mut buf[..sb.len()];
                match dec {
                    Some(l) => l.eval_slice(sb, lin),
                    None => lin.copy_from_slice(sb),
                }
                self.linear_block(lin, db, false);
            }
        };
        if src.len() < 3 * PIXELS_PER_TASK {
            run(src, dst);
        } else {
            let parts: Vec<_> = src.chunks(3 * PIXELS_PER_TASK).zip(dst.chunks_mut(3 * PIXELS_PER_TASK)).collect();
            crate::parallel::map_owned(parts, |(s, d)| run(s, d));
        }
    }

    /// RGB codes → decoded by `inv` → matrix → encoding, into `out` (interleaved), computed on
    /// three planes (`scratch` holds them) so that every loop vectorises; the same values as
    /// `linear_block` (the same float32 operations in the same order).
    fn planar_block<T: IntSample>(&self, codes: &[T], inv: f32, scratch: &mut [f32], out: &mut [f32]) {
        let (_, m, enc) = self.fast();
        let n = codes.len() / 3;
        let (r, rest) = scratch.split_at_mut(n);
        let (g, b) = rest.split_at_mut(n);
        for (p, c) in codes.chunks_exact(3).enumerate() {
            r[p] = c[0].to_u32() as f32 * inv;
            g[p] = c[1].to_u32() as f32 * inv;
            b[p] = c[2].to_u32() as f32 * inv;
        }
        let (o0, rest) = out.split_at_mut(n);
        let (o1, o2) = rest.split_at_mut(n);
        for p in 0..n {
            let (x, y, z) = (r[p], g[p], b[p]);
            o0[p] = m[0][0] * x + m[0][1] * y + m[0][2] * z;
            o1[p] = m[1][0] * x + m[1][1] * y + m[1][2] * z;
            o2[p] = m[2][0] * x + m[2][1] * y + m[2][2] * z;
        }
        if let (Some(_), Some(l)) = (enc, self.code_encode()) {
            l.eval_slice(o0, r);
            l.eval_slice(o1, g);
            l.eval_slice(o2, b);
        } else {
            r.copy_from_slice(o0);
            g.copy_from_slice(o1);
            b.copy_from_slice(o2);
        }
        for p in 0..n {
            out[3 * p] = r[p];
            out[3 * p + 1] = g[p];
            out[3 * p + 2] = b[p];
        }
    }

    /// A block of linear pixels (RGB interleaved) through the matrix (with highlight
    /// preservation), gamut mapping and the encoding, into `out`; `lin` is overwritten. `codes`:
    /// the result is to be quantised to 8 or 16 bits, so the encoding is the integer outputs'
    /// table (`CodeLut`).
    fn linear_block(&self, lin: &mut [f32], out: &mut [f32], codes: bool) {
        let (_, m, enc) = self.fast();
        let (gamut, identity, highlights) = (self.gamut, self.identity, self.highlights);
        // Separate loops per case keep the plain matrix loop branch-free (vectorisable).
        // An identity matrix is skipped, so one channel's NaN or ∞ stays its own.
        match (identity, highlights) {
            (true, _) => {}
            (false, None) => mix_pixels(lin, m),
            (false, Some(h)) => {
                // The plain matrix loop (which vectorises) over the block, then the blend for
                // the few pixels above the knee, from a copy of the inputs: the same values as
                // blending pixel by pixel, without a branch inside the matrix loop.
                let mut inputs = [0.0f32; 3 * BLOCK];
                let inputs = &mut inputs[..lin.len()];
                inputs.copy_from_slice(lin);
                mix_pixels(lin, m);
                for (p, i) in lin.chunks_exact_mut(3).zip(inputs.chunks_exact(3)) {
                    if i[0].min(i[1]).min(i[2]) > h.knee {
                        p.copy_from_slice(&h.apply([i[0], i[1], i[2]], [p[0], p[1], p[2]]));
                    }
                }
            }
        }
        if gamut != Gamut::Keep {
            for p in lin.chunks_exact_mut(3) {
                let o = gamut.apply([p[0] as f64, p[1] as f64, p[2] as f64]);
                p.copy_from_slice(&o.map(|v| v as f32));
            }
        }
        match (codes, enc) {
            (true, Some(_)) => self.code_encode().expect("an encoding curve has a code table").eval_slice(lin, out),
            (false, Some(l)) => l.eval_slice(lin, out),
            (_, None) => out.copy_from_slice(lin),
        }
    }

    /// The encoding table for integer outputs, None for a linear target.
    fn code_encode(&self) -> Option<&CodeLut> {
        self.code_encode.get_or_init(|| (self.encode != Transfer::Linear).then(|| CodeLut::new(self.encode))).as_ref()
    }
}

crate::fastmath::avx2_twin! {
    /// The 3×3 matrix `m` on interleaved RGB pixels, in place: a plain loop, which LLVM
    /// vectorises with shuffles; compiled for AVX2 where the CPU has it (eight lanes, not four;
    /// no fused multiply-adds, so the same roundings).
    fn mix_pixels(lin: &mut [f32], m: &[[f32; 3]; 3]) {
        for p in lin.chunks_exact_mut(3) {
            let (r, g, b) = (p[0], p[1], p[2]);
            p[0] = m[0][0] * r + m[0][1] * g + m[0][2] * b;
            p[1] = m[1][0] * r + m[1][1] * g + m[1][2] * b;
            p[2] = m[2][0] * r + m[2][1] * g + m[2][2] * b;
        }
    }
}

/// Integer samples for the fused integer path.
pub trait IntSample: Copy + Send + Sync {
    /// The largest code (255, 65535).
    const MAX: u32;
    /// The pipeline's cache of decoded codes for this sample type.
    fn decode_table(p: &Pipeline) -> &OnceLock<Vec<f32>>;
    /// The code as an integer.
    fn to_u32(self) -> u32;
    /// A code from an integer (at most `MAX`).
    fn from_u32(v: u32) -> Self;
}

impl IntSample for u8 {
    const MAX: u32 = 255;
    fn decode_table(p: &Pipeline) -> &OnceLock<Vec<f32>> {
        &p.decode_u8
    }
    fn to_u32(self) -> u32 {
        self as u32
    }
    fn from_u32(v: u32) -> Self {
        v as u8
    }
}

impl IntSample for u16 {
    const MAX: u32 = 65535;
    fn decode_table(p: &Pipeline) -> &OnceLock<Vec<f32>> {
        &p.decode_u16
    }
    fn to_u32(self) -> u32 {
        self as u32
    }
    fn from_u32(v: u32) -> Self {
        v as u16
    }
}

/// A 32-bit integer hash (Wellons' "lowbias32": two multiply–xorshift rounds, full avalanche).
#[inline(always)]
const fn lowbias32(mut x: u32) -> u32 {
    x ^= x >> 16;
    x = x.wrapping_mul(0x7feb_352d);
    x ^= x >> 15;
    x = x.wrapping_mul(0x846c_a68b);
    x ^ (x >> 16)
}

/// How many values the dither's noise pool holds: a block's 3 × `BLOCK` samples read a window
/// of it that starts at one of `NOISE_POOL - 3 × BLOCK` = 1024 offsets.
const NOISE_POOL: usize = 4096;

/// The dither's noise: every (j + ½)/4096 − ½, j = 0…4095, exactly once (uniform on [−½, ½)
/// with 12-bit resolution), in an order scrambled by a bijection of the 12-bit integers
/// (xorshifts and odd multiplies modulo 2¹², each invertible). 16 KiB that stay in the L1/L2
/// cache, read in order: the per-sample hash it replaces cost 0.2–0.25 ns of the 2.2 ns a value
/// of the 16-bit kernel (in cache, one thread).
static NOISE: [f32; NOISE_POOL] = noise_pool(0.0);

/// `NOISE` + ½ (exactly: each is a multiple of 2⁻¹³ in [0, 1)), the AVX-512 kernel's rounding
/// offsets, so that it adds the noise and the ½ of rounding to nearest in one operation.
#[cfg(target_arch = "x86_64")]
static NOISE_PLUS_HALF: [f32; NOISE_POOL] = noise_pool(0.5);

/// The pool of `NOISE`, plus `shift`.
const fn noise_pool(shift: f32) -> [f32; NOISE_POOL] {
    let mut pool = [0.0f32; NOISE_POOL];
    let mut i = 0;
    while i < NOISE_POOL {
        let mut x = i as u32;
        x ^= x >> 6;
        x = x.wrapping_mul(0x6a5) & 0xfff;
        x ^= x >> 5;
        x = x.wrapping_mul(0xb93) & 0xfff;
        x ^= x >> 6;
        pool[i] = (x as f32 + 0.5) * (1.0 / NOISE_POOL as f32) - 0.5 + shift;
        i += 1;
    }
    pool
}

/// The dither of the block of `BLOCK` pixels that starts at pixel `first` (a multiple of
/// `BLOCK`): `noise[3p + k]` is added to channel k of the block's pixel p. A window of the pool
/// chosen by a hash of the block's index and the seed, so the dither is reproducible and the
/// same for any thread count and for the scalar and vector paths; neighbouring blocks take
/// unrelated windows.
fn block_noise(first: u64, seed: u64) -> &'static [f32] {
    let start = noise_window(first, seed);
    &NOISE[start..start + 3 * BLOCK]
}

/// `block_noise` + ½ (the same window of `NOISE_PLUS_HALF`).
#[cfg(target_arch = "x86_64")]
fn block_offsets(first: u64, seed: u64) -> &'static [f32] {
    let start = noise_window(first, seed);
    &NOISE_PLUS_HALF[start..start + 3 * BLOCK]
}

/// Where the window of `block_noise` starts in the pool.
fn noise_window(first: u64, seed: u64) -> usize {
    debug_assert_eq!(first % BLOCK as u64, 0);
    let block = first / BLOCK as u64;
    let key =
        lowbias32((seed as u32) ^ lowbias32(((seed >> 32) as u32) ^ ((block >> 32) as u32).wrapping_mul(0x9e37_79b9)));
    lowbias32((block as u32) ^ key) as usize % (NOISE_POOL - 3 * BLOCK)
}

/// AVX2 kernels for RGB (3-channel) blocks of the integer path by tables (also where the
/// arithmetic kernel `rgb::int_avx2` runs, for 8-bit decoding): the decode-table lookup, and
/// the quantisation with the clip count and the dither eight values at a time. They compute
/// exactly what the scalar loops in `int_run` do (the same float operations).
#[cfg(target_arch = "x86_64")]
mod table_avx2 {
    use super::IntSample;
    use std::arch::x86_64::*;

    /// `lin[j] = table[codes[j]]` for every value, by scalar loads in a loop compiled for AVX2:
    /// on Zen 3 as fast as `vgatherdps` for random 16-bit codes (whose 256 KiB table misses the
    /// L1 cache either way), and the whole kernel 7 % faster where the table stays in L1 (codes
    /// below 256: 1.80–1.97 against 1.95–2.19 ns a value, in cache, one thread). The same loop
    /// with bounds checks, outside this function, was 10 % slower than the gather.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn decode<T: IntSample>(codes: &[T], table: &[f32], lin: &mut [f32]) {
        debug_assert!(table.len() > T::MAX as usize);
        let n = codes.len().min(lin.len());
        for (l, c) in lin[..n].iter_mut().zip(&codes[..n]) {
            // SAFETY: T is u8 or u16 (the sealed IntSample); every code ≤ MAX indexes the table
            // of MAX + 1 entries.
            *l = unsafe { *table.get_unchecked(c.to_u32() as usize) };
        }
    }

    /// Quantises encoded RGB values `enc` (3 per pixel) into `dst`:
    /// clamp(v·max + noise[j], 0, max) + ½, truncated (NaN → 0), for value j, with the block's
    /// dither `noise` (`block_noise`) when given.
    ///
    /// Returns how many pixels had a value outside [0, 1] or NaN.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn quantise<T: IntSample>(enc: &[f32], dst: &mut [T], noise: Option<&[f32]>) -> usize {
        let n = enc.len().min(dst.len());
        if let Some(noise) = noise {
            assert!(noise.len() >= n);
        }
        let max = T::MAX as f32;
        let (vmax, zero, one, half) =
            (_mm256_set1_ps(max), _mm256_setzero_ps(), _mm256_set1_ps(1.0), _mm256_set1_ps(0.5));
        let mut clipped = 0usize;
        let mut j = 0;
        while j + 24 <= n {
            let mut mask = 0u32;
            let mut codes = [_mm256_setzero_si256(); 3];
            for v in 0..3 {
                let x = _mm256_loadu_ps(enc.as_ptr().add(j + 8 * v));
                // Outside [0, 1] or NaN: not (0 ≤ x ≤ 1), with ordered compares false on NaN.
                let inside = _mm256_and_ps(_mm256_cmp_ps::<_CMP_GE_OQ>(x, zero), _mm256_cmp_ps::<_CMP_LE_OQ>(x, one));
                mask |= ((!_mm256_movemask_ps(inside)) as u32 & 0xff) << (8 * v);
                let mut y = _mm256_mul_ps(x, vmax);
                if let Some(noise) = noise {
                    // SAFETY: j + 24 ≤ n ≤ noise.len() (asserted above).
                    y = _mm256_add_ps(y, _mm256_loadu_ps(noise.as_ptr().add(j + 8 * v)));
                }
                // max(y, 0) gives 0 for NaN (the second operand), as the scalar clamp + cast.
                let y = _mm256_add_ps(_mm256_min_ps(_mm256_max_ps(y, zero), vmax), half);
                codes[v] = _mm256_cvttps_epi32(y);
            }
            // A pixel is clipped if any of its three bits is set.
            let any = (mask | (mask >> 1) | (mask >> 2)) & 0o11111111;
            clipped += any.count_ones() as usize;
            // SAFETY: j + 24 ≤ n ≤ dst.len(); T is u8 or u16 (the sealed IntSample).
            store_codes::<T>(codes, dst.as_mut_ptr().add(j));
            j += 24;
        }
        // The tail, value by value.
        let inside = |v: f32| (0.0..=1.0).contains(&v);
        let mut p = j;
        while p + 3 <= n {
            if !(inside(enc[p]) && inside(enc[p + 1]) && inside(enc[p + 2])) {
                clipped += 1;
            }
            for k in 0..3 {
                let d = noise.map_or(0.0, |noise| noise[p + k]);
                dst[p + k] = T::from_u32(((enc[p + k] * max + d).clamp(0.0, max) + 0.5) as u32);
            }
            p += 3;
        }
        clipped
    }

    /// Stores 24 codes (three vectors of eight, each in [0, `T::MAX`]) as `T` at `dst`, in
    /// order: unsigned saturating packs (exact, as every code is in range) and a lane
    /// permute, where a store per value would cost as much as the rest of the quantisation.
    ///
    /// # Safety
    /// `dst` is valid for 24 writes of `T`; `T` is u8 or u16; the CPU has AVX2.
    #[target_feature(enable = "avx2,fma")]
    unsafe fn store_codes<T: IntSample>(codes: [__m256i; 3], dst: *mut T) {
        // packus works within 128-bit lanes: packing a with b gives a0–3 b0–3 | a4–7 b4–7.
        let ab = _mm256_packus_epi32(codes[0], codes[1]);
        let cc = _mm256_packus_epi32(codes[2], codes[2]);
        if T::MAX == 65535 {
            let ab = _mm256_permute4x64_epi64::<0b11_01_10_00>(ab);
            let c = _mm256_castsi256_si128(_mm256_permute4x64_epi64::<0b11_01_10_00>(cc));
            _mm256_storeu_si256(dst as *mut __m256i, ab);
            _mm_storeu_si128(dst.add(16) as *mut __m128i, c);
        } else {
            // Bytes as 32-bit groups: a0–3 b0–3 c0–3 c0–3 | a4–7 b4–7 c4–7 c4–7.
            let bytes = _mm256_packus_epi16(ab, cc);
            let ordered = _mm256_permutevar8x32_epi32(bytes, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
            _mm_storeu_si128(dst as *mut __m128i, _mm256_castsi256_si128(ordered));
            _mm_storel_epi64(dst.add(16) as *mut __m128i, _mm256_extracti128_si256::<1>(ordered));
        }
    }
}

impl Pipeline {
    /// 8/16-bit images `(n, channels)` in blocks of pixels: decoded by a table over every code
    /// (a multiply for linear codes), then the float32 block path (matrix, highlights, gamut,
    /// the encoding's vectorised table), then quantised with rectangular dither (±½ LSB, so the
    /// error stays within 1 LSB) or plain rounding. Channels beyond the first three (alpha) are
    /// copied untouched. Returns how many pixels had an encoded channel outside [0, 1] (or NaN)
    /// before quantisation, i.e. were clipped.
    pub fn apply_int<T: IntSample>(
        &self,
        src: &[T],
        dst: &mut [T],
        channels: usize,
        dither_seed: Option<u64>,
    ) -> usize {
        let per = PIXELS_PER_TASK * channels;
        if src.len() < per {
            self.int_run(0, Some(src), dst, channels, dither_seed)
        } else {
            let parts: Vec<_> = src.chunks(per).zip(dst.chunks_mut(per)).enumerate().collect();
            crate::parallel::map_owned(parts, |(k, (s, d))| {
                self.int_run(k * PIXELS_PER_TASK, Some(s), d, channels, dither_seed)
            })
            .into_iter()
            .sum()
        }
    }

    /// `apply_int` writing over its input (no second image in memory, and none of the page
    /// faults a fresh output costs): each block of codes is decoded before it is overwritten,
    /// with no copy aside. The same results as `apply_int`.
    pub fn apply_int_in_place<T: IntSample>(&self, data: &mut [T], channels: usize, dither_seed: Option<u64>) -> usize {
        let per = PIXELS_PER_TASK * channels;
        if data.len() < per {
            self.int_run(0, None, data, channels, dither_seed)
        } else {
            let parts: Vec<_> = data.chunks_mut(per).enumerate().collect();
            crate::parallel::map_owned(parts, |(k, d)| {
                self.int_run(k * PIXELS_PER_TASK, None, d, channels, dither_seed)
            })
            .into_iter()
            .sum()
        }
    }

    /// The integer path on one run of pixels whose first is pixel `offset` of the image (for
    /// the dither's sequence): from `s` into `d`, or in place in `d` when `s` is None (each
    /// block is read whole, into the float buffers, before it is written).
    fn int_run<T: IntSample>(
        &self,
        offset: usize,
        s: Option<&[T]>,
        d: &mut [T],
        channels: usize,
        dither_seed: Option<u64>,
    ) -> usize {
        let max = T::MAX as f32;
        let decode = self.code_decoding::<T>();
        // Linear codes need no table: a multiply instead of three lookups into a table that,
        // for 16-bit codes, is 256 KiB and does not stay in the L1 cache.
        let linear = self.decode == Transfer::Linear;
        let inv = 1.0 / max;
        #[cfg(target_arch = "x86_64")]
        let simd = std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
        #[cfg(not(target_arch = "x86_64"))]
        let simd = false;
        #[cfg(target_arch = "x86_64")]
        let arithmetic = self.arithmetic::<T>(channels);
        let mut clipped = 0;
        // (The arithmetic kernels need no second buffer: none is zeroed for them.)
        #[cfg(target_arch = "x86_64")]
        let mut enc = if arithmetic.is_some() { Vec::new() } else { vec![0.0f32; 3 * BLOCK] };
        #[cfg(not(target_arch = "x86_64"))]
        let mut enc = vec![0.0f32; 3 * BLOCK];
        let mut lin = [0.0f32; 3 * BLOCK];
        // The run's codes as an address range, for prefetching blocks ahead (never dereferenced).
        #[cfg(target_arch = "x86_64")]
        let source_run = match s {
            Some(s) => (s.as_ptr() as usize, std::mem::size_of_val(s)),
            None => (d.as_ptr() as usize, std::mem::size_of_val(d)),
        };
        for (block, db) in d.chunks_mut(channels * BLOCK).enumerate() {
            let source = match s {
                Some(s) => match s.chunks(channels * BLOCK).nth(block) {
                    Some(sb) => Some(sb),
                    None => break,
                },
                None => None,
            };
            // The codes to convert: the source's block, or this block itself (read only before
            // the quantisation below writes it).
            let sb: &[T] = match source {
                Some(sb) => sb,
                None => &*db,
            };
            let n = sb.len() / channels;
            #[cfg(target_arch = "x86_64")]
            if let Some(kernel) = arithmetic {
                prefetch_codes::<T>(source_run, (block + PREFETCH_BLOCKS) * channels * BLOCK, channels * BLOCK);
                let noise = dither_seed.map(|seed| block_offsets((offset + block * BLOCK) as u64, seed));
                let (m, pixels) = (&self.fast().1, kernel.pixels());
                // SAFETY: `arithmetic` checked the CPU; the buffers hold the block's 3n values
                // (3·BLOCK, BLOCK a multiple of each kernel's pixels) and the noise 3·BLOCK.
                unsafe {
                    if n.is_multiple_of(pixels) {
                        kernel.decode(sb, &mut lin[..3 * n]);
                        clipped += kernel.mix(&mut lin[..3 * n], m, self.highlights);
                        kernel.encode(&lin[..3 * n], db, noise);
                    } else {
                        // The run's last block, padded with black (never clipped) to whole
                        // vectors, so that every pixel takes this kernel whatever the split of
                        // the image into runs or tiles (the same codes for any split).
                        let padded = 3 * n.next_multiple_of(pixels);
                        let mut codes = [T::from_u32(0); 3 * BLOCK];
                        codes[..3 * n].copy_from_slice(sb);
                        kernel.decode(&codes[..padded], &mut lin[..padded]);
                        clipped += kernel.mix(&mut lin[..padded], m, self.highlights);
                        kernel.encode(&lin[..padded], &mut codes[..padded], noise);
                        db.copy_from_slice(&codes[..3 * n]);
                    }
                }
                continue;
            }
            let (lin, enc) = (&mut lin[..3 * n], &mut enc[..3 * n]);
            // Decode and the linear part. RGB with linear codes runs as flat loops, which
            // vectorise; with no highlight blend or gamut mapping, on planes.
            if channels == 3 && linear && self.highlights.is_none() && self.gamut == Gamut::Keep && !self.identity {
                self.planar_block(sb, inv, lin, enc);
            } else {
                if channels == 3 && linear {
                    for (l, &c) in lin.iter_mut().zip(sb) {
                        *l = c.to_u32() as f32 * inv;
                    }
                } else if channels == 3 && simd {
                    // SAFETY: the CPU has AVX2 and FMA (checked once below).
                    #[cfg(target_arch = "x86_64")]
                    unsafe {
                        table_avx2::decode(sb, decode, lin)
                    };
                } else {
                    for (q, a) in lin.chunks_exact_mut(3).zip(sb.chunks_exact(channels)) {
                        for k in 0..3 {
                            let c = a[k].to_u32();
                            q[k] = if linear { c as f32 * inv } else { decode[c as usize] };
                        }
                    }
                }
                self.linear_block(lin, enc, true);
            }
            if channels == 3 && simd {
                // SAFETY: as above.
                #[cfg(target_arch = "x86_64")]
                {
                    let noise = dither_seed.map(|seed| block_noise((offset + block * BLOCK) as u64, seed));
                    clipped += unsafe { table_avx2::quantise(enc, db, noise) };
                }
                continue;
            }
            let inside = |v: &f32| (0.0..=1.0).contains(v);
            clipped += enc.chunks_exact(3).filter(|o| !o.iter().all(inside)).count();
            // Quantise. Round half up by truncating v + ½ once v is clamped to [0, max]: the
            // float → integer cast is one instruction (f32::round is a libm call without SSE4.1)
            // and sends NaN to 0.
            let quantise = |v: f32| T::from_u32((v.clamp(0.0, max) + 0.5) as u32);
            match dither_seed {
                None if channels == 3 => {
                    for (b, &o) in db.iter_mut().zip(enc.iter()) {
                        *b = quantise(o * max);
                    }
                }
                _ => {
                    let noise = dither_seed.map(|seed| block_noise((offset + block * BLOCK) as u64, seed));
                    for (p, (o, b)) in enc.chunks_exact(3).zip(db.chunks_exact_mut(channels)).enumerate() {
                        for k in 0..3 {
                            let d = noise.map_or(0.0, |noise| noise[3 * p + k]);
                            b[k] = quantise(o[k] * max + d);
                        }
                    }
                    // Channels beyond the third (alpha) are the source's (in place, already there).
                    if let Some(sb) = source {
                        for (a, b) in sb.chunks_exact(channels).zip(db.chunks_exact_mut(channels)) {
                            b[3..].copy_from_slice(&a[3..]);
                        }
                    }
                }
            }
        }
        clipped
    }

    /// The decoded value of every `T` code, built on first use.
    fn code_decoding<T: IntSample>(&self) -> &[f32] {
        T::decode_table(self)
            .get_or_init(|| (0..=T::MAX).map(|c| self.decode.decode(c as f64 / T::MAX as f64) as f32).collect())
    }

    /// Which kernel converts 8/16-bit images with `channels` channels on this CPU:
    /// "AVX-512 arithmetic" (`int_avx512`), "AVX2 arithmetic" (`int_avx2`) or "tables" (the
    /// lookup tables, on every CPU the same codes). Reports record it: they can differ by a code.
    pub fn integer_kernel(&self, channels: usize) -> &'static str {
        #[cfg(target_arch = "x86_64")]
        if let Some(kernel) = self.arithmetic::<u16>(channels) {
            return kernel.name();
        }
        let _ = channels;
        "tables"
    }

    /// The arithmetic kernel for `T` images with `channels` channels: AVX-512 where the CPU
    /// and the curves allow it (`wide_curves`), else AVX2 (`avx2_curves`), else None (the
    /// tables).
    #[cfg(target_arch = "x86_64")]
    fn arithmetic<T: IntSample>(&self, channels: usize) -> Option<Arithmetic<'_>> {
        if let Some((decode, encode)) = self.wide_curves(channels) {
            let planar = super::int_avx512::planar::<T>(decode.as_ref());
            return Some(Arithmetic::Avx512 { decode: decode.as_ref(), encode: encode.as_ref(), planar });
        }
        self.avx2_curves(channels).map(|(decode, encode)| Arithmetic::Avx2 {
            decode: decode.as_ref(),
            encode: encode.as_ref(),
            // 8-bit codes through a curve by the exact decoding of the 256 codes, from the
            // L1 cache: 20 % faster than computing it on Zen 3 (16-bit codes: 10 % slower,
            // their 256 KiB table misses the L1 cache).
            table: (T::MAX == 255 && decode.is_some()).then(|| self.code_decoding::<T>()),
        })
    }

    /// The curves of the AVX2 integer kernel (`int_avx2`: None inside for linear codes), or
    /// None where it does not apply: a CPU without AVX2 and FMA, not RGB, gamut mapping, or a
    /// curve that is not a linear toe and a shifted power whose quartics fit (`Curve::fits`).
    #[cfg(target_arch = "x86_64")]
    fn avx2_curves(
        &self,
        channels: usize,
    ) -> Option<&(Option<super::int_avx2::Curve>, Option<super::int_avx2::Curve>)> {
        use super::int_avx2::{available, Curve};
        if channels != 3 || self.gamut != Gamut::Keep || self.kernels == IntKernels::Tables || !available() {
            return None;
        }
        self.avx2
            .get_or_init(|| self.kernel_curves(|c, decoding| Some(Curve::new(c, decoding)).filter(Curve::fits)))
            .as_ref()
    }

    /// An arithmetic kernel's decoding and encoding curves, each None for linear codes, made
    /// by `make` from the curve's toe-power form (`make` None: the kernel cannot take it);
    /// None when either curve has no such form or `make` refuses it.
    #[cfg(target_arch = "x86_64")]
    fn kernel_curves<C>(&self, make: impl Fn(super::transfer::ToePower, bool) -> Option<C>) -> KernelCurves<C> {
        let curve = |t: Transfer, decoding: bool| match t {
            Transfer::Linear => Some(None),
            t => t.toe_power_form().and_then(|c| make(c, decoding)).map(Some),
        };
        Some((curve(self.decode, true)?, curve(self.encode, false)?))
    }

    /// The curves of the AVX-512 integer kernel (`int_avx512`: None inside for linear codes),
    /// or None where it does not apply: another CPU, not RGB, gamut mapping, or a curve that is
    /// not a linear toe and a shifted power whose power the kernel's polynomials fit
    /// (`Curve::fits`: exponents up to 3.3 at least, not from 3.5).
    #[cfg(target_arch = "x86_64")]
    fn wide_curves(
        &self,
        channels: usize,
    ) -> Option<&(Option<super::int_avx512::Curve>, Option<super::int_avx512::Curve>)> {
        use super::int_avx512::{available, Curve};
        if channels != 3 || self.gamut != Gamut::Keep || self.kernels != IntKernels::Fastest || !available() {
            return None;
        }
        // The curves' tables, built once; the decoding curve carries the 8-bit codes' exact
        // decoding as byte planes.
        self.wide
            .get_or_init(|| {
                let (decoding, encoding) =
                    self.kernel_curves(|c, decoding| Some(Curve::new(c, decoding)).filter(Curve::fits))?;
                Some((decoding.map(|c| c.with_bytes(self.code_decoding::<u8>())), encoding))
            })
            .as_ref()
    }

    /// float32 images with `channels` ≥ 3: colour channels converted, the rest copied.
    pub fn apply_f32_channels(&self, src: &[f32], dst: &mut [f32], channels: usize) {
        if channels == 3 {
            return self.apply_f32(src, dst);
        }
        let rgb: Vec<f32> = src.chunks_exact(channels).flat_map(|p| [p[0], p[1], p[2]]).collect();
        let mut out = vec![0.0f32; rgb.len()];
        self.apply_f32(&rgb, &mut out);
        for ((d, s), o) in dst.chunks_exact_mut(channels).zip(src.chunks_exact(channels)).zip(out.chunks_exact(3)) {
            d[..3].copy_from_slice(o);
            d[3..].copy_from_slice(&s[3..]);
        }
    }
}

/// Pixels per cache block in the float32 path.
const BLOCK: usize = 1024;

/// How many blocks ahead the arithmetic integer kernels prefetch their codes. A block's
/// arithmetic takes long enough that the stream prefetcher falls behind: the next block's loads
/// stalled on memory (`perf annotate`: a third of `decode`'s samples). One block ahead into L1
/// (3–6 KiB for 8- and 16-bit RGB) took 24 MP in place 3–9 % (16-bit) and up to 13 % (8-bit)
/// faster in an alternated A/B on Zen 5, fresh outputs about the same (docs/benchmarks.md,
/// sixteenth session); two blocks, or into L2, no better.
#[cfg(target_arch = "x86_64")]
const PREFETCH_BLOCKS: usize = 1;

/// Asks the caches for the samples `start .. start + len` of a run of `T` codes (`run`: its
/// address and length in bytes), the part of them inside it: the kernels compute long enough
/// on a block that the hardware's stream prefetcher stops running ahead of the reads.
#[cfg(target_arch = "x86_64")]
fn prefetch_codes<T>(run: (usize, usize), start: usize, len: usize) {
    use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
    let size = std::mem::size_of::<T>();
    let end = ((start + len) * size).min(run.1);
    for byte in (start * size..end).step_by(64) {
        // SAFETY: a prefetch is a hint, never a load: it does not fault, whatever the address
        // (this one lies inside the run anyway).
        unsafe { _mm_prefetch::<_MM_HINT_T0>((run.0 + byte) as *const i8) };
    }
}

// The arithmetic kernels take whole blocks without padding.
#[cfg(target_arch = "x86_64")]
const _: () = assert!(BLOCK.is_multiple_of(super::int_avx512::PIXELS) && BLOCK.is_multiple_of(super::int_avx2::PIXELS));

/// An arithmetic integer kernel with its curves (`Pipeline::arithmetic`): the three stages of
/// a block, each on whole multiples of `pixels()` pixels.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
enum Arithmetic<'a> {
    /// `int_avx512`, interleaved or `planar` (8-bit codes with VBMI).
    Avx512 { decode: Option<&'a super::int_avx512::Curve>, encode: Option<&'a super::int_avx512::Curve>, planar: bool },
    /// `int_avx2`, with the codes decoded by the table of every code (`table`, 8-bit codes) or
    /// by the curve.
    Avx2 {
        decode: Option<&'a super::int_avx2::Curve>,
        encode: Option<&'a super::int_avx2::Curve>,
        table: Option<&'a [f32]>,
    },
}

#[cfg(target_arch = "x86_64")]
impl Arithmetic<'_> {
    /// The kernel's name, as `Pipeline::integer_kernel` reports it.
    fn name(self) -> &'static str {
        match self {
            Arithmetic::Avx512 { .. } => "AVX-512 arithmetic",
            Arithmetic::Avx2 { .. } => "AVX2 arithmetic",
        }
    }

    /// The multiple of pixels each stage takes.
    fn pixels(self) -> usize {
        match self {
            Arithmetic::Avx512 { .. } => super::int_avx512::PIXELS,
            Arithmetic::Avx2 { .. } => super::int_avx2::PIXELS,
        }
    }

    /// The codes decoded into `lin`.
    ///
    /// # Safety
    /// The CPU has the kernel's features (as `Pipeline::arithmetic` checked); `codes.len()` is
    /// a multiple of 3·`pixels()`, `lin` as long.
    unsafe fn decode<T: IntSample>(self, codes: &[T], lin: &mut [f32]) {
        // SAFETY: the caller's promise.
        unsafe {
            match self {
                Arithmetic::Avx512 { decode, planar, .. } => super::int_avx512::decode(codes, lin, decode, planar),
                Arithmetic::Avx2 { table: Some(table), .. } => table_avx2::decode(codes, table, lin),
                Arithmetic::Avx2 { decode, .. } => super::int_avx2::decode(codes, lin, decode),
            }
        }
    }

    /// The matrix and the highlight blend on `lin`, in place; the count of pixels outside.
    ///
    /// # Safety
    /// As `decode`, on what it wrote.
    unsafe fn mix(self, lin: &mut [f32], m: &[[f32; 3]; 3], highlights: Option<HighlightBlend>) -> usize {
        // SAFETY: the caller's promise.
        unsafe {
            match self {
                Arithmetic::Avx512 { planar, .. } => super::int_avx512::mix(lin, m, highlights, planar),
                Arithmetic::Avx2 { .. } => super::int_avx2::mix(lin, m, highlights),
            }
        }
    }

    /// `lin` encoded and quantised into `dst`, with the offsets `noise` (dither + ½) or ½.
    ///
    /// # Safety
    /// As `decode`; `dst` and `noise` at least as long as `lin`.
    unsafe fn encode<T: IntSample>(self, lin: &[f32], dst: &mut [T], noise: Option<&[f32]>) {
        // SAFETY: the caller's promise.
        unsafe {
            match self {
                Arithmetic::Avx512 { encode, planar, .. } => super::int_avx512::encode(lin, dst, encode, noise, planar),
                Arithmetic::Avx2 { encode, .. } => super::int_avx2::encode(lin, dst, encode, noise),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float64_blocks_give_the_per_pixel_bits() {
        // apply_f64 and apply_f64_in_place run the curves through their slice kernels a block
        // at a time: the same bits as apply_pixel, for vectorised curves (sRGB, PQ, a log) and
        // value-by-value ones, with highlights and gamut mapping, negatives, NaN and a length
        // spanning several blocks and tasks.
        let m = Mat3([[1.2, -0.1, 0.0], [0.0, 0.9, 0.1], [0.05, 0.0, 1.1]]);
        let pipes = [
            Pipeline::new(Transfer::Srgb, m, Gamut::Keep, Transfer::Srgb),
            Pipeline::new(Transfer::Srgb, m, Gamut::Keep, Transfer::Srgb).preserving_highlights(),
            Pipeline::new(Transfer::Pq, m, Gamut::Clip, Transfer::Bt709),
            Pipeline::new(Transfer::Linear, m, Gamut::Keep, Transfer::from_name("ACEScct").unwrap()),
            Pipeline::new(Transfer::from_name("S-Log3").unwrap(), m, Gamut::Keep, Transfer::Linear),
        ];
        let n = PIXELS_PER_TASK + 3 * BLOCK + 7;
        let src: Vec<f64> = (0..3 * n)
            .map(|i| match i % 101 {
                0 => f64::NAN,
                1 => -0.25,
                _ => ((i as f64) * 0.618_033_988_75).fract() * 1.3 - 0.05,
            })
            .collect();
        for p in &pipes {
            let expected: Vec<f64> = src.chunks_exact(3).flat_map(|a| p.apply_pixel([a[0], a[1], a[2]])).collect();
            let mut out = vec![0.0; src.len()];
            p.apply_f64(&src, &mut out);
            let mut inplace = src.clone();
            p.apply_f64_in_place(&mut inplace);
            for (k, ((&e, &o), &q)) in expected.iter().zip(&out).zip(&inplace).enumerate() {
                assert!(e.to_bits() == o.to_bits() || (e.is_nan() && o.is_nan()), "{k}: {e} {o}");
                assert!(e.to_bits() == q.to_bits() || (e.is_nan() && q.is_nan()), "{k}: {e} {q}");
            }
        }
    }

    #[test]
    fn rgb_fast_path_matches_the_general_path() {
        // (The table kernels: RGB on an AVX-512 CPU otherwise takes the arithmetic kernel, whose
        // own tests are in `int_avx512`.)
        let p = Pipeline::new(
            Transfer::Linear,
            Mat3([[1.2, -0.1, 0.0], [0.0, 0.9, 0.1], [0.05, 0.0, 1.1]]),
            Gamut::Keep,
            Transfer::Srgb,
        )
        .with_table_kernels();
        let n = PIXELS_PER_TASK + 333;
        let rgba: Vec<u16> = (0..4 * n).map(|i| ((i * 7919 + 13) % 65536) as u16).collect();
        let rgb: Vec<u16> = rgba.chunks_exact(4).flat_map(|q| [q[0], q[1], q[2]]).collect();
        for seed in [None, Some(9)] {
            let (mut a, mut b) = (vec![0u16; rgba.len()], vec![0u16; rgb.len()]);
            let ca = p.apply_int(&rgba, &mut a, 4, seed);
            let cb = p.apply_int(&rgb, &mut b, 3, seed);
            assert_eq!(ca, cb);
            let a3: Vec<u16> = a.chunks_exact(4).flat_map(|q| [q[0], q[1], q[2]]).collect();
            assert_eq!(a3, b);
        }
    }

    #[test]
    fn vector_rgb_kernel_matches_the_scalar_path() {
        // RGB runs the AVX2 decode/quantise (where the CPU has it), RGBA the scalar loops: the
        // same codes, clip counts and dither, for 8- and 16-bit codes, with values pushed out of
        // range by the gains (clipped) and an image length that is not a multiple of the vector.
        fn check<T: IntSample + PartialEq + std::fmt::Debug + Default>(codes: impl Fn(usize) -> T) {
            let p = Pipeline::new(
                Transfer::Srgb,
                Mat3([[1.6, -0.1, 0.0], [0.0, 0.9, 0.1], [-0.2, 0.0, 1.3]]),
                Gamut::Keep,
                Transfer::Bt2020,
            )
            .with_table_kernels();
            let n = PIXELS_PER_TASK + 1021;
            let rgba: Vec<T> = (0..4 * n).map(&codes).collect();
            let rgb: Vec<T> = rgba.chunks_exact(4).flat_map(|q| [q[0], q[1], q[2]]).collect();
            for seed in [None, Some(0x5EED), Some(u64::MAX)] {
                let (mut a, mut b) = (vec![T::default(); rgba.len()], vec![T::default(); rgb.len()]);
                let ca = p.apply_int(&rgba, &mut a, 4, seed);
                let cb = p.apply_int(&rgb, &mut b, 3, seed);
                assert!(ca > 0, "some pixels are clipped");
                assert_eq!(ca, cb);
                let a3: Vec<T> = a.chunks_exact(4).flat_map(|q| [q[0], q[1], q[2]]).collect();
                assert_eq!(a3, b, "seed {seed:?}");
            }
        }
        check(|i| ((i * 7919 + 13) % 65536) as u16);
        check(|i| ((i * 31 + 7) % 256) as u8);
    }

    #[test]
    fn dither_is_uniform_in_half_an_lsb() {
        // The pool holds each (j + ½)/4096 − ½ exactly once.
        let mut seen = vec![false; NOISE_POOL];
        for &d in NOISE.iter() {
            let j = (d + 0.5) * NOISE_POOL as f32 - 0.5;
            assert!(j == j.round() && (0.0..NOISE_POOL as f32).contains(&j), "{d}");
            assert!(!std::mem::replace(&mut seen[j as usize], true), "{d} twice");
        }
        // Scrambled: neighbours in the pool are not neighbours in value (the lag-1
        // correlation of a uniform sequence in order would be ~1).
        let corr: f64 = NOISE.windows(2).map(|w| w[0] as f64 * w[1] as f64).sum::<f64>() / (NOISE_POOL as f64 / 12.0);
        assert!(corr.abs() < 0.1, "lag-1 correlation {corr}");
        // The blocks of an image (and of two seeds) read windows spread over the pool: over
        // 4096 blocks, every sixteenth of the pool's offsets is used 1/16 of the time to 15 %,
        // and the mean of all their samples is within 1e-3 of 0.
        for seed in [0x5EED, u64::MAX] {
            let mut buckets = [0usize; 16];
            let mut sum = 0.0f64;
            for block in 0..4096u64 {
                let w = block_noise(block * BLOCK as u64, seed);
                let start = (w.as_ptr() as usize - NOISE.as_ptr() as usize) / 4;
                buckets[start * 16 / (NOISE_POOL - 3 * BLOCK)] += 1;
                sum += w.iter().map(|&d| d as f64).sum::<f64>();
                assert!(w.iter().all(|&d| (-0.5..0.5).contains(&d)));
            }
            assert!(buckets.iter().all(|&b| (b as f64 / 256.0 - 1.0).abs() < 0.15), "{buckets:?}");
            assert!((sum / (4096.0 * 3.0 * BLOCK as f64)).abs() < 1e-3);
        }
        // Another seed, another dither; a block far beyond 2³² pixels has a window too.
        assert_ne!(block_noise(0, 1).as_ptr(), block_noise(0, 2).as_ptr());
        assert_eq!(block_noise(((1u64 << 33) + 5) * BLOCK as u64, 7).len(), 3 * BLOCK);
    }

    #[test]
    fn float_in_place_gives_the_out_of_place_result() {
        let p = Pipeline::new(
            Transfer::Srgb,
            Mat3([[1.2, -0.1, 0.0], [0.0, 0.9, 0.1], [0.05, 0.0, 1.1]]),
            Gamut::Keep,
            Transfer::Bt2020,
        );
        let n = 2 * PIXELS_PER_TASK + 517;
        let src32: Vec<f32> = (0..3 * n).map(|i| ((i * 7919) % 10007) as f32 / 9000.0 - 0.05).collect();
        let mut out32 = vec![0.0f32; src32.len()];
        p.apply_f32(&src32, &mut out32);
        let mut data32 = src32.clone();
        p.apply_f32_in_place(&mut data32);
        assert_eq!(data32, out32);
        let src64: Vec<f64> = src32.iter().map(|&v| v as f64).collect();
        let mut out64 = vec![0.0f64; src64.len()];
        p.apply_f64(&src64, &mut out64);
        let mut data64 = src64.clone();
        p.apply_f64_in_place(&mut data64);
        assert_eq!(data64, out64);
    }

    #[test]
    fn in_place_gives_the_out_of_place_result() {
        let p = Pipeline::new(
            Transfer::Srgb,
            Mat3([[1.2, -0.1, 0.0], [0.0, 0.9, 0.1], [0.05, 0.0, 1.1]]),
            Gamut::Keep,
            Transfer::Srgb,
        );
        let n = 3 * PIXELS_PER_TASK + 777;
        // RGBA (the scalar loops, alpha kept) and RGB (the vector decode and quantise), with
        // and without dither, 8- and 16-bit.
        for channels in [4, 3] {
            for seed in [Some(3), None] {
                let src: Vec<u16> = (0..channels * n).map(|i| ((i * 7919) % 65536) as u16).collect();
                let mut out = vec![0u16; src.len()];
                let clipped = p.apply_int(&src, &mut out, channels, seed);
                let mut data = src.clone();
                assert_eq!(p.apply_int_in_place(&mut data, channels, seed), clipped);
                assert_eq!(data, out, "{channels} channels, seed {seed:?}");
                let src8: Vec<u8> = src.iter().map(|&v| (v >> 8) as u8).collect();
                let mut out8 = vec![0u8; src8.len()];
                let clipped8 = p.apply_int(&src8, &mut out8, channels, seed);
                let mut data8 = src8.clone();
                assert_eq!(p.apply_int_in_place(&mut data8, channels, seed), clipped8);
                assert_eq!(data8, out8, "8-bit, {channels} channels, seed {seed:?}");
            }
        }
    }

    #[test]
    fn preserved_highlights_keep_white_and_create_no_clipping() {
        // sRGB linear, CAT16 from 3200 K Planckian to D65: the blue channel is amplified ~1.7×.
        let cs = crate::rgb::color_space("sRGB").unwrap();
        let source = crate::colorimetry::chromaticity::xy_to_xyz([0.4234, 0.3990]);
        let cat = crate::adaptation::Cat::from_name("CAT16").unwrap();
        let cat = crate::adaptation::matrix_chromatic_adaptation(source, cs.white_xyz(), cat, (1.0, 1.0)).unwrap();
        let m = cs.xyz_to_rgb * cat * cs.rgb_to_xyz;
        let p = Pipeline::new(Transfer::Srgb, m, Gamut::Keep, Transfer::Srgb).preserving_highlights();
        let h = p.highlights().unwrap();
        // White stays white, exactly.
        let mut out = [0u16; 3];
        p.apply_int(&[65535u16, 65535, 65535], &mut out, 3, None);
        assert_eq!(out, [65535; 3]);
        // Below the knee: the plain adaptation.
        let plain = Pipeline::new(Transfer::Srgb, m, Gamut::Keep, Transfer::Srgb);
        let dark = [0.3, 0.25, 0.9];
        assert_eq!(p.apply_pixel(dark), plain.apply_pixel(dark));
        // On a grid of in-range inputs: no new clipping where the plain result is in range, and
        // none at all past the ramp (t ≥ ¼).
        let n = 40;
        let mut worst = 0.0f64;
        for i in 0..=n {
            for j in 0..=n {
                for k in 0..=n {
                    let lin = [i, j, k].map(|v| v as f32 / n as f32);
                    let o = [0, 1, 2].map(|r| (0..3).map(|c| m.0[r][c] as f32 * lin[c]).sum::<f32>());
                    let darkest = lin[0].min(lin[1]).min(lin[2]);
                    let plain_in_range = o.iter().all(|&v| v <= 1.0);
                    if plain_in_range || darkest >= h.knee + 0.25 * (1.0 - h.knee) {
                        worst = worst.max(h.apply(lin, o).iter().fold(0.0f32, |a, &v| a.max(v)) as f64);
                    }
                }
            }
        }
        assert!(worst <= 1.0 + 1e-6, "{worst}");
    }

    #[test]
    fn float_lut_matches_exact_transfer() {
        for t in
            [Transfer::Srgb, Transfer::Pq, Transfer::AcesCct, Transfer::ArriLogC4, Transfer::Gamma(2.6), Transfer::Hlg]
        {
            for encode in [false, true] {
                let lut = FloatLut::new(t, encode);
                let mut worst = 0.0f64;
                for i in 0..400_000 {
                    let x = (i as f32 / 400_000.0) * 1.2 - 0.1;
                    let exact = if encode { t.encode(x as f64) } else { t.decode(x as f64) };
                    let got = lut.eval(x) as f64;
                    worst = worst.max((got - exact).abs() / exact.abs().max(1.0));
                }
                // Float32 itself resolves 6e-8 near 1; the interpolation adds a few 1e-8 (at
                // most where a piecewise curve's slope jumps inside one segment).
                assert!(worst < 2e-7, "{t:?} encode={encode}: {worst:e}");
            }
        }
    }

    #[test]
    fn code_lut_is_within_a_fifteenth_of_half_a_16_bit_code_and_its_vector_kernel_is_its_scalar() {
        for t in [
            Transfer::Srgb,
            Transfer::Bt709,
            Transfer::Bt2020,
            Transfer::Gamma(563.0 / 256.0),
            Transfer::Romm,
            Transfer::Pq,
            Transfer::Hlg,
            Transfer::AcesCct,
            Transfer::ArriLogC4,
        ] {
            let lut = CodeLut::new(t);
            // Every 16-bit code's neighbourhood of linear values, negatives, the kinks, specials.
            let mut x: Vec<f32> = (0..1_200_001).map(|i| i as f32 / 1_000_000.0 - 0.1).collect();
            x.extend([f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e-30, 1e9, 0.003_130_8, 0.018, -0.0, 0.0]);
            // The dark end, down to and below the table's 2⁻²⁴, and zeros inside vectors.
            x.extend((0..4000).map(|i| if i % 7 == 0 { 0.0 } else { 2f32.powf(-26.0 + i as f32 / 200.0) }));
            let mut fast = vec![0.0f32; x.len()];
            lut.eval_slice(&x, &mut fast);
            let mut worst = 0.0f64;
            for (&v, &y) in x.iter().zip(&fast) {
                let s = lut.eval(v);
                assert!(s.to_bits() == y.to_bits() || (s.is_nan() && y.is_nan()), "{t:?} at {v}: {s} vs {y}");
                let exact = t.encode(v as f64);
                if exact.is_finite() && exact.abs() <= 1.5 {
                    worst = worst.max((y as f64 - exact).abs());
                }
            }
            // The chord's tolerance plus float32's rounding of the result and of the table:
            // under a tenth of half a 16-bit code (7.6e-7).
            assert!(worst < CODE_LUT_TOLERANCE + 2e-7, "{t:?}: {worst:e}");
        }
    }

    #[test]
    fn vector_and_scalar_lut_paths_agree() {
        for (t, encode) in
            [(Transfer::Srgb, false), (Transfer::Srgb, true), (Transfer::Pq, true), (Transfer::AcesCct, true)]
        {
            let lut = FloatLut::new(t, encode);
            // Include values that take the exact fallback (negatives, tiny, huge, NaN, kinks),
            // and the dark end down to the table's 2⁻²⁴ with zeros among them.
            let mut src: Vec<f32> = (0..10_000).map(|i| i as f32 / 9000.0 - 0.05).collect();
            src.extend([f32::NAN, f32::INFINITY, 1e-30, 1e9, 0.04045, -0.0, 0.0]);
            src.extend((0..4000).map(|i| if i % 7 == 0 { 0.0 } else { 2f32.powf(-26.0 + i as f32 / 200.0) }));
            let mut fast = vec![0.0f32; src.len()];
            lut.eval_slice(&src, &mut fast);
            for (x, y) in src.iter().zip(&fast) {
                let s = lut.eval(*x);
                assert!(
                    (s.is_nan() && y.is_nan()) || s == *y || (s - y).abs() <= 1e-7 * s.abs().max(1.0),
                    "{t:?} {encode} at {x}: {s} vs {y}"
                );
                let exact = if encode { t.encode(*x as f64) } else { t.decode(*x as f64) };
                if exact.is_finite() && exact.abs() < 2.0 {
                    assert!(
                        (s as f64 - exact).abs() <= 2e-7 * exact.abs().max(1.0),
                        "{t:?} {encode} at {x}: {s} vs {exact}"
                    );
                }
            }
        }
    }

    #[test]
    fn f32_and_f64_paths_agree() {
        let p = Pipeline::new(
            Transfer::Srgb,
            Mat3([[0.6, 0.3, 0.1], [0.1, 0.8, 0.1], [0.0, 0.1, 0.9]]),
            Gamut::Keep,
            Transfer::Srgb,
        );
        let src64: Vec<f64> = (0..30_000).map(|i| ((i * 7919) % 10007) as f64 / 10007.0).collect();
        let src32: Vec<f32> = src64.iter().map(|&v| v as f32).collect();
        let mut d64 = vec![0.0; src64.len()];
        let mut d32 = vec![0.0f32; src32.len()];
        p.apply_f64(&src64, &mut d64);
        p.apply_f32(&src32, &mut d32);
        let worst = d64.iter().zip(&d32).map(|(a, b)| (a - *b as f64).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-6, "{worst:e}");
    }
}
