//! Vector kernels written as plain arithmetic on four lanes: a curve whose scalar formula
//! chains powers with a little arithmetic (the BT.2100 PQ OOTF, the gamma function's negative
//! handling, the power itself) runs with its arithmetic in registers, rather than through
//! separate passes over memory for its glue (`map_powf`'s former design, which spent a fifth of
//! a gamma call moving values between passes).
//!
//! A [`Lanes`] value exists only inside [`map_lanes_staged`] on a CPU with AVX2 and FMA, so
//! every operation on it has its instructions available: the type is the proof. The arithmetic
//! operators round as the scalar ones do (never fused), and [`Lanes::ln_times`] then
//! [`Lanes::exp`] are the vector kernels whose first lanes are the scalar `fastmath::powf`'s
//! halves: a kernel written with its scalar formula's operations, in the same order, gives the
//! scalar formula's bits (each user tests this against its scalar function).

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;

/// Four f64 lanes of an AVX2 register (see the module's notes).
#[derive(Clone, Copy)]
pub struct Lanes(#[cfg(target_arch = "x86_64")] __m256d, #[cfg(not(target_arch = "x86_64"))] std::convert::Infallible);

/// A lane-wise condition (all bits set where it holds), from a comparison of [`Lanes`].
#[derive(Clone, Copy)]
pub struct Mask(#[cfg(target_arch = "x86_64")] __m256d, #[cfg(not(target_arch = "x86_64"))] std::convert::Infallible);

#[cfg(target_arch = "x86_64")]
macro_rules! lanes_op {
    ($trait:ident, $method:ident, $intrinsic:ident) => {
        impl std::ops::$trait for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, other: Lanes) -> Lanes {
                // SAFETY: a Lanes exists only where the CPU has AVX2 and FMA (module notes).
                Lanes(unsafe { $intrinsic(self.0, other.0) })
            }
        }
    };
}

#[cfg(target_arch = "x86_64")]
lanes_op!(Add, add, _mm256_add_pd);
#[cfg(target_arch = "x86_64")]
lanes_op!(Sub, sub, _mm256_sub_pd);
#[cfg(target_arch = "x86_64")]
lanes_op!(Mul, mul, _mm256_mul_pd);
#[cfg(target_arch = "x86_64")]
lanes_op!(Div, div, _mm256_div_pd);

#[cfg(target_arch = "x86_64")]
impl Lanes {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(self, v: f64) -> Lanes {
        // SAFETY: as for the operators.
        Lanes(unsafe { _mm256_set1_pd(v) })
    }

    /// Where `self < other` (false where either is NaN).
    #[inline(always)]
    pub fn lt(self, other: Lanes) -> Mask {
        // SAFETY: as for the operators.
        Mask(unsafe { _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, other.0) })
    }

    /// The first part of `fastmath::cbrt(self)` (its estimate and two Halley steps), and where
    /// the root is the kernel's: |self| within its fast range. `cbrt_finish` completes it.
    #[inline(always)]
    pub fn cbrt_start(self) -> (Lanes, Mask) {
        // SAFETY: as for the operators (the kernel needs AVX2 and FMA).
        unsafe {
            let a = _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0);
            let fast = _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_GE_OQ>(a, _mm256_set1_pd(super::FAST_MIN)),
                _mm256_cmp_pd::<_CMP_LT_OQ>(a, _mm256_set1_pd(super::FAST_MAX)),
            );
            (Lanes(super::avx2::cbrt4_start(self.0)), Mask(fast))
        }
    }

    /// `fastmath::cbrt(self)` from `cbrt_start`'s first part `t` (marked everywhere: the range
    /// was `cbrt_start`'s to mark).
    #[inline(always)]
    pub fn cbrt_finish(self, t: Lanes) -> (Lanes, Mask) {
        // SAFETY: as for the operators (the kernel needs AVX2 and FMA).
        unsafe {
            let everywhere = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
            (Lanes(super::avx2::cbrt4_finish(self.0, t.0)), Mask(everywhere))
        }
    }

    /// Where `self <= other` (false where either is NaN).
    #[inline(always)]
    pub fn le(self, other: Lanes) -> Mask {
        // SAFETY: as for the operators.
        Mask(unsafe { _mm256_cmp_pd::<_CMP_LE_OQ>(self.0, other.0) })
    }

    /// |self|.
    #[inline(always)]
    pub fn abs(self) -> Lanes {
        // SAFETY: as for the operators.
        Lanes(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }

    /// The magnitude of `self` with the sign of `sign` (`f64::copysign`).
    #[inline(always)]
    pub fn copysign(self, sign: Lanes) -> Lanes {
        // SAFETY: as for the operators.
        unsafe {
            let bit = _mm256_set1_pd(-0.0);
            Lanes(_mm256_or_pd(_mm256_andnot_pd(bit, self.0), _mm256_and_pd(bit, sign.0)))
        }
    }

    /// p·ln(self), the first half of `powf`, and where it is the kernel's value: `self` normal,
    /// positive and finite.
    #[inline(always)]
    pub fn ln_times(self, p: f64) -> (Lanes, Mask) {
        // SAFETY: as for the operators (the kernel needs AVX2 and FMA).
        unsafe {
            let normal = _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_GE_OQ>(self.0, _mm256_set1_pd(f64::MIN_POSITIVE)),
                _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, _mm256_set1_pd(f64::INFINITY)),
            );
            (Lanes(_mm256_mul_pd(_mm256_set1_pd(p), super::avx2::ln4(self.0))), Mask(normal))
        }
    }

    /// e^self, the second half of `powf` (`fastmath::exp`), and where it is the kernel's value:
    /// |self| within the exponential's own range.
    #[inline(always)]
    pub fn exp(self) -> (Lanes, Mask) {
        // SAFETY: as for the operators (the kernel needs AVX2 and FMA).
        unsafe {
            let in_range = _mm256_cmp_pd::<_CMP_LE_OQ>(
                _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0),
                _mm256_set1_pd(super::EXP_LIMIT),
            );
            (Lanes(super::avx2::exp4(self.0)), Mask(in_range))
        }
    }
}

#[cfg(target_arch = "x86_64")]
impl Mask {
    /// `if_true` where the condition holds, else `if_false`.
    #[inline(always)]
    pub fn select(self, if_true: Lanes, if_false: Lanes) -> Lanes {
        // SAFETY: as for the operators.
        Lanes(unsafe { _mm256_blendv_pd(if_false.0, if_true.0, self.0) })
    }

    /// Where both hold.
    #[inline(always)]
    pub fn and(self, other: Mask) -> Mask {
        // SAFETY: as for the operators.
        Mask(unsafe { _mm256_and_pd(self.0, other.0) })
    }

    /// Whether the condition holds in every lane.
    #[inline(always)]
    fn all(self) -> bool {
        // SAFETY: as for the operators.
        unsafe { _mm256_movemask_pd(self.0) == 0b1111 }
    }
}

/// Defines a function whose body calls [`map_lanes_staged`]: the body compiled for AVX-512
/// where the CPU has it (on eight lanes, `fastmath::wide`), for AVX2 and FMA where it has
/// those, else as written (where the maps run the scalar formula). The kernel's
/// operations on [`Lanes`] become vector instructions only in a closure written inside such a
/// function (closures take their function's target features; written elsewhere, every
/// operation is a call: ten times slower). Arguments are plain names with their types; no return
/// value.
macro_rules! lanes_fn {
    ($(#[$meta:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $body:block) => {
        $(#[$meta])*
        $vis fn $name($($arg: $ty),*) {
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            fn vector($($arg: $ty),*) $body
            // The same body on eight lanes: the staged maps (bare or through `fastmath::`)
            // are the AVX-512 ones here, and so the closures' lanes (`fastmath::wide`).
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f,avx2,fma")]
            fn vector512($($arg: $ty),*) {
                #[allow(unused_imports)]
                use $crate::fastmath::wide::{self as fastmath, map_lanes_staged, map_lanes_staged_in_place};
                $body
            }
            #[cfg(target_arch = "x86_64")]
            if $crate::fastmath::wide::available() {
                // SAFETY: the CPU has AVX-512F, AVX2 and FMA (`available` checked them).
                unsafe { vector512($($arg),*) };
                return;
            }
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                // SAFETY: the CPU has AVX2 and FMA (checked just above).
                unsafe { vector($($arg),*) };
                return;
            }
            $body
        }
    };
}
pub(crate) use lanes_fn;

/// Values per block of `map_lanes_staged`: its intermediates (4 KiB) stay in the first-level
/// cache, and the block's steps of eight fit the 64 bits that mark those to recompute.
pub(crate) const STAGE_BLOCK: usize = 512;
// (two vectors of four a step: 64 steps a block, one bit each in `redo`)
const _: () = assert!(STAGE_BLOCK / 8 <= u64::BITS as usize);

/// `out[i] = scalar(x[i])`, where `first` then `second` compute the same four lanes at a time,
/// each marking the lanes it has the value for: block by block, `first` of every step of eight
/// values into a buffer, then `second` of each step's values and their intermediates. A step
/// with any lane unmarked in either stage is recomputed by `scalar`, as are the last values of
/// a block and every value on CPUs without AVX2 and FMA. `out` may be `x` (see
/// `map_lanes_staged_in_place`). Called from a function defined by `lanes_fn!` (crate-internal).
///
/// Two passes rather than one: a chain as long as a logarithm then an exponential fills the
/// out-of-order window with one step, so the next step's work cannot overlap it. Split, each
/// pass's steps are independent and short: the power a^p runs at 2.4 ns a value against 3.0
/// in one pass (one thread, in cache), the PQ OOTF's chain of two powers at 5.6 against 9.0.
pub fn map_lanes_staged(
    x: &[f64],
    out: &mut [f64],
    first: impl Fn(Lanes) -> (Lanes, Mask),
    second: impl Fn(Lanes, Lanes) -> (Lanes, Mask),
    scalar: impl Fn(f64) -> f64,
) {
    let n = out.len().min(x.len());
    #[cfg(target_arch = "x86_64")]
    if super::vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above); both slices hold n values and
        // do not overlap (a shared and an exclusive borrow).
        unsafe { staged_avx2(x.as_ptr(), out.as_mut_ptr(), n, first, second, scalar) };
        return;
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (&first, &second);
    for (o, &v) in out[..n].iter_mut().zip(x) {
        *o = scalar(v);
    }
}

/// `map_lanes_staged` with `values` as both input and output.
pub fn map_lanes_staged_in_place(
    values: &mut [f64],
    first: impl Fn(Lanes) -> (Lanes, Mask),
    second: impl Fn(Lanes, Lanes) -> (Lanes, Mask),
    scalar: impl Fn(f64) -> f64,
) {
    #[cfg(target_arch = "x86_64")]
    if super::vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above); the slice holds its length
        // (one pointer for reading and writing, derived once).
        let p = values.as_mut_ptr();
        unsafe { staged_avx2(p, p, values.len(), first, second, scalar) };
        return;
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (&first, &second);
    for v in values {
        *v = scalar(*v);
    }
}

/// The vector loop of the staged maps on four lanes (`staged_loop` compiled for AVX2 and FMA).
///
/// # Safety
/// The CPU has AVX2 and FMA; `src` is readable and `dst` writable for n values; the two are
/// either the same pointer or do not overlap.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn staged_avx2(
    src: *const f64,
    dst: *mut f64,
    n: usize,
    first: impl Fn(Lanes) -> (Lanes, Mask),
    second: impl Fn(Lanes, Lanes) -> (Lanes, Mask),
    scalar: impl Fn(f64) -> f64,
) {
    // SAFETY: the caller's promises.
    unsafe { staged_loop(src, dst, n, first, second, scalar) }
}

/// A vector of lanes the staged maps run on (`Lanes` here, `wide::Lanes` on eight lanes).
#[cfg(target_arch = "x86_64")]
pub(crate) trait StagedLanes: Copy {
    /// Its condition type.
    type Mask: Copy;
    /// Values a vector.
    const LANES: usize;
    /// `LANES` values from `p` (unaligned).
    ///
    /// # Safety
    /// `p` is readable for `LANES` values, and the CPU has the vector's instructions.
    unsafe fn load(p: *const f64) -> Self;
    /// The lanes into `p` (unaligned).
    ///
    /// # Safety
    /// `p` is writable for `LANES` values, and the CPU has the vector's instructions.
    unsafe fn store(self, p: *mut f64);
    /// Whether both conditions hold in every lane.
    fn both(a: Self::Mask, b: Self::Mask) -> bool;
}

#[cfg(target_arch = "x86_64")]
impl StagedLanes for Lanes {
    type Mask = Mask;
    const LANES: usize = 4;
    #[inline(always)]
    unsafe fn load(p: *const f64) -> Self {
        // SAFETY: the caller's promise.
        Lanes(unsafe { _mm256_loadu_pd(p) })
    }
    #[inline(always)]
    unsafe fn store(self, p: *mut f64) {
        // SAFETY: the caller's promise.
        unsafe { _mm256_storeu_pd(p, self.0) }
    }
    #[inline(always)]
    fn both(a: Mask, b: Mask) -> bool {
        a.and(b).all()
    }
}

/// The vector loop of the staged maps: `dst[i] = scalar(src[i])` for i < n, two vectors a
/// step. The second pass reads each step's values before it writes them, so `dst` may be `src`.
/// Inlined into a function compiled for the vector's instructions (`staged_avx2`,
/// `wide::staged`).
///
/// # Safety
/// The CPU has `V`'s instructions; `src` is readable and `dst` writable for n values; the two
/// are either the same pointer or do not overlap.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn staged_loop<V: StagedLanes>(
    src: *const f64,
    dst: *mut f64,
    n: usize,
    first: impl Fn(V) -> (V, V::Mask),
    second: impl Fn(V, V) -> (V, V::Mask),
    scalar: impl Fn(f64) -> f64,
) {
    let lanes = V::LANES;
    let step = 2 * lanes;
    // Not zeroed (a 4 KiB memset a call, 9 % of a 512-value power): the second pass reads only
    // the values the first pass has just written.
    let mut between = std::mem::MaybeUninit::<[f64; STAGE_BLOCK]>::uninit();
    let t = between.as_mut_ptr() as *mut f64;
    let mut start = 0;
    while start < n {
        let len = STAGE_BLOCK.min(n - start);
        let steps = len / step;
        // SAFETY (both passes): every index is below start + len ≤ n, or below len ≤ the
        // buffer's length; unaligned loads and stores.
        unsafe {
            let (src, dst) = (src.add(start), dst.add(start));
            // Bit k: step k has a lane `first` does not handle.
            let mut redo: u64 = 0;
            for k in 0..steps {
                let i = step * k;
                let ((t0, ok0), (t1, ok1)) = (first(V::load(src.add(i))), first(V::load(src.add(i + lanes))));
                t0.store(t.add(i));
                t1.store(t.add(i + lanes));
                if !V::both(ok0, ok1) {
                    redo |= 1 << k;
                }
            }
            for k in 0..steps {
                let i = step * k;
                let (x0, x1) = (V::load(src.add(i)), V::load(src.add(i + lanes)));
                let (t0, t1) = (V::load(t.add(i)), V::load(t.add(i + lanes)));
                let ((r0, ok0), (r1, ok1)) = (second(x0, t0), second(x1, t1));
                if redo & (1 << k) == 0 && V::both(ok0, ok1) {
                    r0.store(dst.add(i));
                    r1.store(dst.add(i + lanes));
                } else {
                    // The step's values, read before any is written (at most 16).
                    let mut values = [0.0f64; 16];
                    for (j, v) in values[..step].iter_mut().enumerate() {
                        *v = *src.add(i + j);
                    }
                    for (j, &v) in values[..step].iter().enumerate() {
                        *dst.add(i + j) = scalar(v);
                    }
                }
            }
            for i in step * steps..len {
                *dst.add(i) = scalar(*src.add(i));
            }
        }
        start += len;
    }
}

#[cfg(not(target_arch = "x86_64"))]
impl Lanes {
    pub fn splat(self, _: f64) -> Lanes {
        match self.0 {}
    }
    pub fn lt(self, _: Lanes) -> Mask {
        match self.0 {}
    }
    pub fn le(self, _: Lanes) -> Mask {
        match self.0 {}
    }
    pub fn abs(self) -> Lanes {
        match self.0 {}
    }
    pub fn copysign(self, _: Lanes) -> Lanes {
        match self.0 {}
    }
    pub fn ln_times(self, _: f64) -> (Lanes, Mask) {
        match self.0 {}
    }
    pub fn cbrt_start(self) -> (Lanes, Mask) {
        match self.0 {}
    }
    pub fn cbrt_finish(self, _: Lanes) -> (Lanes, Mask) {
        match self.0 {}
    }
    pub fn exp(self) -> (Lanes, Mask) {
        match self.0 {}
    }
}

#[cfg(not(target_arch = "x86_64"))]
impl Mask {
    pub fn select(self, _: Lanes, _: Lanes) -> Lanes {
        match self.0 {}
    }
    pub fn and(self, _: Mask) -> Mask {
        match self.0 {}
    }
}

#[cfg(not(target_arch = "x86_64"))]
macro_rules! lanes_op_uninhabited {
    ($trait:ident, $method:ident) => {
        impl std::ops::$trait for Lanes {
            type Output = Lanes;
            fn $method(self, _: Lanes) -> Lanes {
                match self.0 {}
            }
        }
    };
}
#[cfg(not(target_arch = "x86_64"))]
lanes_op_uninhabited!(Add, add);
#[cfg(not(target_arch = "x86_64"))]
lanes_op_uninhabited!(Sub, sub);
#[cfg(not(target_arch = "x86_64"))]
lanes_op_uninhabited!(Mul, mul);
#[cfg(not(target_arch = "x86_64"))]
lanes_op_uninhabited!(Div, div);
