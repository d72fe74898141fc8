//! The AVX2 kernel of the Jakob 2019 table lookup: `JakobTable::coefficients_into` eight
//! colours at a time, giving the same bits as `JakobTable::coefficients` (the same float32
//! operations in the same order, no fused multiply-adds; tested in `jakob.rs`).
//!
//! A lookup of random colours is bound by memory: each colour reads four rows of two table
//! nodes (24 bytes each, ≈ 5.3 cache lines in all) at random from the 9.4 MB (64³) table. The
//! front end and the cell location run eight lanes wide with gathers for the small axis
//! tables; the blend then loads each lane's four rows whole, and the next block is located
//! while the loads of this one are in flight.

use super::{front, sigmoid_polynomial, JakobTable, AXIS_INVERSE, AXIS_STEPS, Z_BUCKETS};
use std::arch::x86_64::*;

/// `sigmoid_polynomial_into` four wavelengths at a time: `sigmoid` with its selects as blends.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn sigmoid_polynomial_avx2(c: [f64; 3], wavelengths: &[f64], out: &mut [f64]) {
    let (c0, c1, c2) = (_mm256_set1_pd(c[0]), _mm256_set1_pd(c[1]), _mm256_set1_pd(c[2]));
    let (zero, half, one) = (_mm256_setzero_pd(), _mm256_set1_pd(0.5), _mm256_set1_pd(1.0));
    let (inf, neg_inf) = (_mm256_set1_pd(f64::INFINITY), _mm256_set1_pd(f64::NEG_INFINITY));
    let mut src = wavelengths.chunks_exact(4);
    let mut dst = out.chunks_exact_mut(4);
    for (l, o) in (&mut src).zip(&mut dst) {
        let l = _mm256_loadu_pd(l.as_ptr());
        let x = _mm256_add_pd(_mm256_mul_pd(_mm256_add_pd(_mm256_mul_pd(c0, l), c1), l), c2);
        let r = _mm256_sqrt_pd(_mm256_add_pd(one, _mm256_mul_pd(x, x)));
        let positive = _mm256_cmp_pd::<_CMP_GE_OQ>(x, zero);
        let num = _mm256_blendv_pd(one, x, positive);
        let den = _mm256_blendv_pd(_mm256_mul_pd(r, _mm256_sub_pd(r, x)), r, positive);
        let t = _mm256_div_pd(num, den);
        let s = _mm256_blendv_pd(_mm256_mul_pd(half, t), _mm256_add_pd(half, _mm256_mul_pd(half, t)), positive);
        let s = _mm256_blendv_pd(s, one, _mm256_cmp_pd::<_CMP_EQ_OQ>(x, inf));
        let s = _mm256_blendv_pd(s, zero, _mm256_cmp_pd::<_CMP_EQ_OQ>(x, neg_inf));
        _mm256_storeu_pd(o.as_mut_ptr(), s);
    }
    for (d, &l) in dst.into_remainder().iter_mut().zip(src.remainder()) {
        *d = sigmoid_polynomial(c, l);
    }
}

/// Eight colours located in the table: each cell's first index, the corner weights, and a bit
/// per colour answered directly by `front` instead.
#[derive(Clone, Copy)]
struct Located8 {
    base: __m256i,
    w: [__m256; 8],
    direct: i32,
}

/// The 8 × 8 transpose: out[j] lane k = rows[k] lane j.
#[target_feature(enable = "avx2")]
unsafe fn transpose8(rows: [__m256; 8]) -> [__m256; 8] {
    let [r0, r1, r2, r3, r4, r5, r6, r7] = rows;
    let (t0, t1) = (_mm256_unpacklo_ps(r0, r1), _mm256_unpackhi_ps(r0, r1));
    let (t2, t3) = (_mm256_unpacklo_ps(r2, r3), _mm256_unpackhi_ps(r2, r3));
    let (t4, t5) = (_mm256_unpacklo_ps(r4, r5), _mm256_unpackhi_ps(r4, r5));
    let (t6, t7) = (_mm256_unpacklo_ps(r6, r7), _mm256_unpackhi_ps(r6, r7));
    let u0 = _mm256_shuffle_ps::<0x44>(t0, t2);
    let u1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
    let u2 = _mm256_shuffle_ps::<0x44>(t1, t3);
    let u3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
    let u4 = _mm256_shuffle_ps::<0x44>(t4, t6);
    let u5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
    let u6 = _mm256_shuffle_ps::<0x44>(t5, t7);
    let u7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
    [
        _mm256_permute2f128_ps::<0x20>(u0, u4),
        _mm256_permute2f128_ps::<0x20>(u1, u5),
        _mm256_permute2f128_ps::<0x20>(u2, u6),
        _mm256_permute2f128_ps::<0x20>(u3, u7),
        _mm256_permute2f128_ps::<0x31>(u0, u4),
        _mm256_permute2f128_ps::<0x31>(u1, u5),
        _mm256_permute2f128_ps::<0x31>(u2, u6),
        _mm256_permute2f128_ps::<0x31>(u3, u7),
    ]
}

impl JakobTable {
    /// `coefficients_into` eight colours at a time.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn coefficients_avx2(&self, rgb: &[f64], out: &mut [f64]) {
        // Block b + 1 is located before block b is blended: the blend waits on table loads
        // (random colours land all over the table), and the next block's arithmetic fills
        // that wait.
        let mut src = rgb.chunks_exact(24);
        let mut dst = out.chunks_exact_mut(24);
        let mut pending = None;
        for (s, d) in (&mut src).zip(&mut dst) {
            let s: &[f64; 24] = s.try_into().expect("24");
            let loc = self.locate_avx2(s);
            if let Some((l, ps, pd)) = pending.take() {
                self.finish_avx2(&l, ps, pd);
            }
            pending = Some((loc, s, <&mut [f64; 24]>::try_from(d).expect("24")));
        }
        if let Some((l, ps, pd)) = pending.take() {
            self.finish_avx2(&l, ps, pd);
        }
        let (s, d) = (src.remainder(), dst.into_remainder());
        if !s.is_empty() {
            // The last few colours padded with black (answered directly, never looked up).
            let mut sp = [0.0; 24];
            let mut dp = [0.0; 24];
            sp[..s.len()].copy_from_slice(s);
            let loc = self.locate_avx2(&sp);
            self.finish_avx2(&loc, &sp, &mut dp);
            d.copy_from_slice(&dp[..s.len()]);
        }
    }

    /// `front` and `cell` for eight colours, lane-wise.
    #[target_feature(enable = "avx2")]
    unsafe fn locate_avx2(&self, src: &[f64; 24]) -> Located8 {
        // front(), lane-wise: the eight rows in float32 (non-finite → NaN, clamped to its range).
        let bound = _mm256_set1_pd(f32::MAX as f64);
        let neg_bound = _mm256_set1_pd(-f32::MAX as f64);
        let quarter = |i: usize| {
            let v = _mm256_loadu_pd(src.as_ptr().add(4 * i));
            let v = _mm256_add_pd(v, _mm256_sub_pd(v, v));
            _mm256_cvtpd_ps(_mm256_max_pd(neg_bound, _mm256_min_pd(bound, v)))
        };
        // Each 128-bit half holds four rows as r g b r | g b r g | b r g b.
        let a = _mm256_set_m128(quarter(3), quarter(0));
        let b = _mm256_set_m128(quarter(4), quarter(1));
        let c = _mm256_set_m128(quarter(5), quarter(2));
        let r = _mm256_permute_ps::<0x6C>(_mm256_blend_ps::<0x22>(_mm256_blend_ps::<0x44>(a, b), c));
        let g = _mm256_permute_ps::<0xB1>(_mm256_blend_ps::<0x44>(_mm256_blend_ps::<0x99>(a, b), c));
        let b = _mm256_permute_ps::<0xC6>(_mm256_blend_ps::<0x99>(_mm256_blend_ps::<0x22>(a, b), c));
        let zero = _mm256_setzero_ps();
        let one = _mm256_set1_ps(1.0);
        let half = _mm256_set1_ps(0.5);
        let nan = _mm256_or_ps(_mm256_cmp_ps::<_CMP_UNORD_Q>(r, g), _mm256_cmp_ps::<_CMP_UNORD_Q>(b, b));
        let grey = _mm256_and_ps(_mm256_cmp_ps::<_CMP_EQ_OQ>(r, g), _mm256_cmp_ps::<_CMP_EQ_OQ>(g, b));
        let is_r = _mm256_and_ps(_mm256_cmp_ps::<_CMP_GE_OQ>(r, g), _mm256_cmp_ps::<_CMP_GE_OQ>(r, b));
        let is_g = _mm256_andnot_ps(is_r, _mm256_cmp_ps::<_CMP_GE_OQ>(g, b));
        let m = _mm256_blendv_ps(_mm256_blendv_ps(b, g, is_g), r, is_r);
        let x = _mm256_blendv_ps(_mm256_blendv_ps(r, b, is_g), g, is_r);
        let y = _mm256_blendv_ps(_mm256_blendv_ps(g, r, is_g), b, is_r);
        let l = _mm256_blendv_epi8(
            _mm256_blendv_epi8(_mm256_set1_epi32(2), _mm256_set1_epi32(1), _mm256_castps_si256(is_g)),
            _mm256_setzero_si256(),
            _mm256_castps_si256(is_r),
        );
        let black = _mm256_cmp_ps::<_CMP_LT_OQ>(m, _mm256_set1_ps(f32::MIN_POSITIVE));
        // Rows answered directly get harmless stand-ins in their lanes.
        let direct_lanes = _mm256_or_ps(nan, _mm256_or_ps(grey, black));
        let z = _mm256_blendv_ps(_mm256_min_ps(m, one), half, direct_lanes);
        let ratio = |v: __m256| {
            let t = _mm256_min_ps(_mm256_max_ps(_mm256_div_ps(v, z), zero), one);
            _mm256_blendv_ps(t, half, direct_lanes)
        };
        let (x, y) = (ratio(x), ratio(y));
        let direct = _mm256_movemask_ps(direct_lanes);

        // cell(), lane-wise.
        let res = self.resolution as i32;
        let axis = AXIS_INVERSE.as_ptr();
        let steps = _mm256_set1_ps(AXIS_STEPS as f32);
        let axis_inv = |v: __m256| {
            let p = _mm256_mul_ps(v, steps);
            let i = _mm256_min_epi32(_mm256_cvttps_epi32(p), _mm256_set1_epi32(AXIS_STEPS as i32 - 1));
            let t0 = _mm256_i32gather_ps::<4>(axis, i);
            let t1 = _mm256_i32gather_ps::<4>(axis, _mm256_add_epi32(i, _mm256_set1_epi32(1)));
            _mm256_add_ps(t0, _mm256_mul_ps(_mm256_sub_ps(p, _mm256_cvtepi32_ps(i)), _mm256_sub_ps(t1, t0)))
        };
        let last = _mm256_set1_epi32(res - 2);
        let grid = _mm256_set1_ps((res - 1) as f32);
        let fx = _mm256_mul_ps(axis_inv(x), grid);
        let fy = _mm256_mul_ps(axis_inv(y), grid);
        let xi = _mm256_min_epi32(_mm256_cvttps_epi32(fx), last);
        let yi = _mm256_min_epi32(_mm256_cvttps_epi32(fy), last);
        let scale = self.scale.as_ptr();
        let bucket = _mm256_min_epi32(
            _mm256_cvttps_epi32(_mm256_mul_ps(z, _mm256_set1_ps(Z_BUCKETS as f32))),
            _mm256_set1_epi32(Z_BUCKETS as i32 - 1),
        );
        let mut zi = _mm256_i32gather_epi32::<4>(self.z_index.as_ptr(), bucket);
        loop {
            let below = _mm256_cmpgt_epi32(last, zi);
            let next = _mm256_i32gather_ps::<4>(scale, _mm256_add_epi32(zi, _mm256_set1_epi32(1)));
            let step = _mm256_and_si256(below, _mm256_castps_si256(_mm256_cmp_ps::<_CMP_LE_OQ>(next, z)));
            if _mm256_testz_si256(step, step) != 0 {
                break;
            }
            zi = _mm256_sub_epi32(zi, step);
        }
        let tx = _mm256_sub_ps(fx, _mm256_cvtepi32_ps(xi));
        let ty = _mm256_sub_ps(fy, _mm256_cvtepi32_ps(yi));
        let s0 = _mm256_i32gather_ps::<4>(scale, zi);
        let si = _mm256_i32gather_ps::<4>(self.scale_step_inv.as_ptr(), zi);
        let tz = _mm256_min_ps(_mm256_max_ps(_mm256_mul_ps(_mm256_sub_ps(z, s0), si), zero), one);
        let (ux, uy, uz) = (_mm256_sub_ps(one, tx), _mm256_sub_ps(one, ty), _mm256_sub_ps(one, tz));
        let m3 = |a: __m256, b: __m256, c: __m256| _mm256_mul_ps(_mm256_mul_ps(a, b), c);
        let w = [
            m3(ux, uy, uz),
            m3(tx, uy, uz),
            m3(ux, ty, uz),
            m3(tx, ty, uz),
            m3(ux, uy, tz),
            m3(tx, uy, tz),
            m3(ux, ty, tz),
            m3(tx, ty, tz),
        ];
        let r = _mm256_set1_epi32(res);
        let base = _mm256_mullo_epi32(
            _mm256_add_epi32(
                _mm256_mullo_epi32(
                    _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(l, r), zi), r), yi),
                    r,
                ),
                xi,
            ),
            _mm256_set1_epi32(3),
        );

        Located8 { base, w, direct }
    }

    /// blend() for eight located colours, and the directly answered ones from `front`.
    #[target_feature(enable = "avx2")]
    unsafe fn finish_avx2(&self, loc: &Located8, src: &[f64; 24], dst: &mut [f64; 24]) {
        // Lane j's eight weights side by side, to pair with its corners loaded as rows.
        let w = transpose8(loc.w);
        let mut bases = [0i32; 8];
        _mm256_storeu_si256(bases.as_mut_ptr() as *mut __m256i, loc.base);
        let data = self.data.as_ptr();
        let rows = self.corner_rows();
        let six = _mm256_setr_epi32(-1, -1, -1, -1, -1, -1, 0, 0);
        let three = _mm256_setr_epi64x(-1, -1, -1, 0);
        let pick = |k: i32| _mm256_setr_epi32(2 * k, 2 * k, 2 * k, 2 * k + 1, 2 * k + 1, 2 * k + 1, 0, 0);
        let picks = [pick(0), pick(1), pick(2), pick(3)];
        let fold = _mm256_setr_epi32(3, 4, 5, 0, 0, 0, 0, 0);
        for (j, (wj, b)) in w.iter().zip(bases).enumerate() {
            if loc.direct & (1 << j) != 0 {
                let c = match front([src[3 * j], src[3 * j + 1], src[3 * j + 2]]) {
                    Err(c) => c,
                    Ok(_) => unreachable!("a lane marked direct is answered by front()"),
                };
                dst[3 * j..3 * j + 3].copy_from_slice(&c);
                continue;
            }
            // SAFETY: a located cell's rows lie inside `data`, six floats each. A row is loaded
            // eight floats wide (the two past it are multiplied but never summed) unless that
            // would read past the table's end, where a masked load reads just the six.
            let wide = b as usize + rows[3] + 8 <= self.data.len();
            let row = |k: usize| {
                let p = data.add(b as usize + rows[k]);
                if wide {
                    _mm256_loadu_ps(p)
                } else {
                    _mm256_maskload_ps(p, six)
                }
            };
            let mut acc = _mm256_mul_ps(_mm256_permutevar8x32_ps(*wj, picks[0]), row(0));
            for (k, pick) in picks.iter().enumerate().skip(1) {
                acc = _mm256_add_ps(acc, _mm256_mul_ps(_mm256_permutevar8x32_ps(*wj, *pick), row(k)));
            }
            let sum = _mm256_add_ps(acc, _mm256_permutevar8x32_ps(acc, fold));
            let c = _mm256_cvtps_pd(_mm256_castps256_ps128(sum));
            // Four doubles out, the fourth landing on the next row's first (which the next lane
            // writes afterwards); the last row of the block takes a masked store.
            if j < 7 {
                _mm256_storeu_pd(dst.as_mut_ptr().add(3 * j), c);
            } else {
                _mm256_maskstore_pd(dst.as_mut_ptr().add(3 * j), three, c);
            }
        }
    }
}
