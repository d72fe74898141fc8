//! Vector kernels written as plain arithmetic on four lanes: a curve whose scalar formula
//! chains powers with a little arithmetic (the BT.2100 PQ OOTF, the gamma function's negative
//! handling) runs entirely in registers, rather than block by block through memory with its
//! glue in separate passes (`map_powf`'s design, which spent a fifth of a gamma call moving
//! values between passes).
//!
//! A [`Lanes`] value exists only inside [`map_lanes`] on a CPU with AVX2 and FMA, so every
//! operation on it has its instructions available: the type is the proof. The arithmetic
//! operators round as the scalar ones do (never fused), and [`Lanes::powf`] is the vector
//! kernel whose first lane is the scalar `fastmath::powf`: a kernel written with its scalar
//! formula's operations, in the same order, gives the scalar formula's bits (each user tests
//! this against its scalar function).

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

    /// `fastmath::powf(self, p)` lane by lane, and where it is the kernel's value: `self`
    /// normal, positive and finite, and |p·ln self| within the exponential's range. Elsewhere
    /// the value is not `powf`'s and the caller recomputes it.
    #[inline(always)]
    pub fn powf(self, p: f64) -> (Lanes, Mask) {
        // SAFETY: as for the operators (the kernels need AVX2 and FMA).
        unsafe {
            let t = _mm256_mul_pd(_mm256_set1_pd(p), super::avx2::ln4(self.0));
            let normal = _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_GE_OQ>(self.0, _mm256_set1_pd(f64::MIN_POSITIVE)),
                _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, _mm256_set1_pd(f64::INFINITY)),
            );
            let in_range = _mm256_cmp_pd::<_CMP_LE_OQ>(
                _mm256_andnot_pd(_mm256_set1_pd(-0.0), t),
                _mm256_set1_pd(super::EXP_LIMIT),
            );
            (Lanes(super::avx2::exp4(t)), Mask(_mm256_and_pd(normal, in_range)))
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

/// Defines a function whose body calls [`map_lanes`]: the body compiled for AVX2 and FMA where the
/// CPU has them, else as written (where `map_lanes` runs the scalar formula). The kernel's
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

/// `out[i] = scalar(x[i])`, where `kernel` computes the same four lanes at a time and marks the
/// lanes it has the value for: eight values a step through `kernel` where the CPU has AVX2 and
/// FMA, a step with any unmarked lane recomputed by `scalar`, as are the last values and every
/// value on other CPUs. Called from a function defined by [`lanes_fn!`].
pub fn map_lanes(x: &[f64], out: &mut [f64], kernel: impl Fn(Lanes) -> (Lanes, Mask), scalar: impl Fn(f64) -> f64) {
    let n = out.len().min(x.len());
    #[cfg(target_arch = "x86_64")]
    if super::vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above); both slices hold n values and
        // do not overlap (a shared and an exclusive borrow).
        unsafe { lanes_avx2(x.as_ptr(), out.as_mut_ptr(), n, kernel, scalar) };
        return;
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = &kernel;
    for (o, &v) in out[..n].iter_mut().zip(x) {
        *o = scalar(v);
    }
}

/// `map_lanes` with `values` as both input and output.
pub fn map_lanes_in_place(values: &mut [f64], kernel: impl Fn(Lanes) -> (Lanes, Mask), scalar: impl Fn(f64) -> f64) {
    #[cfg(target_arch = "x86_64")]
    if super::vector_kernels() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above); the slice holds its length
        // (one pointer for reading and writing, derived once).
        let p = values.as_mut_ptr();
        unsafe { lanes_avx2(p, p, values.len(), kernel, scalar) };
        return;
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = &kernel;
    for v in values {
        *v = scalar(*v);
    }
}

/// The vector loop of both maps: `dst[i] = scalar(src[i])` for i < n, through `kernel` eight at
/// a time. Each step reads its eight values before it writes any, so `dst` may be `src`.
///
/// # Safety
/// The CPU has AVX2 and FMA; `src` is readable and `dst` writable for n values; the two are
/// either the same pointer or do not overlap.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn lanes_avx2(
    src: *const f64,
    dst: *mut f64,
    n: usize,
    kernel: impl Fn(Lanes) -> (Lanes, Mask),
    scalar: impl Fn(f64) -> f64,
) {
    let mut i = 0;
    // Two vectors a step: their chains overlap in the out-of-order core.
    while i + 8 <= n {
        // SAFETY: i + 8 ≤ n (unaligned loads and stores; the caller's bounds).
        unsafe {
            let (x0, x1) = (Lanes(_mm256_loadu_pd(src.add(i))), Lanes(_mm256_loadu_pd(src.add(i + 4))));
            let ((r0, ok0), (r1, ok1)) = (kernel(x0), kernel(x1));
            if ok0.and(ok1).all() {
                _mm256_storeu_pd(dst.add(i), r0.0);
                _mm256_storeu_pd(dst.add(i + 4), r1.0);
            } else {
                // The step's values, read before any is written.
                let values: [f64; 8] = std::array::from_fn(|k| *src.add(i + k));
                for (k, v) in values.into_iter().enumerate() {
                    *dst.add(i + k) = scalar(v);
                }
            }
        }
        i += 8;
    }
    for k in i..n {
        // SAFETY: k < n; the value is read before it is written.
        unsafe { *dst.add(k) = scalar(*src.add(k)) };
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
    pub fn powf(self, _: f64) -> (Lanes, Mask) {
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
