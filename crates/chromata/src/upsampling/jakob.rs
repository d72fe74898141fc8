//! W. Jakob & J. Hanika, "A Low-Dimensional Function Space for Efficient Spectral Upsampling",
//! Computer Graphics Forum 38(2), 2019: a reflectance is the sigmoid of a quadratic polynomial,
//! S(λ) = σ(c0·λ² + c1·λ + c2) with σ(x) = ½ + x / (2√(1 + x²)), bounded in (0, 1) and smooth.
//! Coefficients are fitted by Levenberg–Marquardt on the CIELAB difference (in a normalised
//! wavelength u ∈ [0, 1] over 360–830 nm for conditioning; public coefficients are in nm) and
//! tabulated on a 3 × res³ grid: for each largest channel, the other two as fractions of it (on
//! an axis denser near 0 and 1), and the largest on a smoothstep-spaced brightness axis. Greys have the exact closed form
//! c = (0, 0, σ⁻¹(v)). The table is built by continuation along the brightness axis, each
//! (channel, x, y) chain independently, so the bytes do not depend on the thread count.

use super::ForwardModel;
use crate::error::{Error, Result};
use crate::invalid;
use crate::math::Mat3;
use crate::rgb::ColorSpace;

#[cfg(target_arch = "x86_64")]
#[path = "jakob_avx2.rs"]
mod avx2;

/// The wavelength normalisation of the fit: u = (λ − 360)/(830 − 360).
pub const LAMBDA_MIN: f64 = 360.0;
/// The wavelength at which u = 1.
pub const LAMBDA_MAX: f64 = 830.0;

/// σ(x) = ½ + x / (2√(1 + x²)). Written with selects rather than branches (one square root
/// and one division either way) so that loops over wavelengths vectorise.
#[inline]
pub fn sigmoid(x: f64) -> f64 {
    let r = (1.0 + x * x).sqrt();
    let positive = x >= 0.0;
    // For x < 0, ½(1 + x/r) = ½/(r(r − x)) without the cancellation.
    let t = if positive { x } else { 1.0 } / if positive { r } else { r * (r - x) };
    let s = if positive { 0.5 + 0.5 * t } else { 0.5 * t };
    if x == f64::INFINITY {
        1.0
    } else if x == f64::NEG_INFINITY {
        0.0
    } else {
        s
    }
}

/// σ(x) and σ'(x) = ½(1 + x²)^(−3/2) together (one square root).
#[inline]
fn sigmoid_and_derivative(x: f64) -> (f64, f64) {
    let r2 = 1.0 + x * x;
    let r = r2.sqrt();
    let s = if x >= 0.0 { 0.5 + 0.5 * x / r } else { 0.5 / (r * (r - x)) };
    (s, 0.5 / (r2 * r))
}

/// The sigmoid polynomial at `wavelength` nm for coefficients in nm.
#[inline]
pub fn sigmoid_polynomial(c: [f64; 3], wavelength: f64) -> f64 {
    sigmoid((c[0] * wavelength + c[1]) * wavelength + c[2])
}

/// `sigmoid_polynomial` at every wavelength into `out` (same length); four at a time with AVX2
/// where the CPU has it, with the same bits.
pub fn sigmoid_polynomial_into(c: [f64; 3], wavelengths: &[f64], out: &mut [f64]) {
    assert_eq!(wavelengths.len(), out.len(), "sigmoid_polynomial_into: one value per wavelength");
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        unsafe { avx2::sigmoid_polynomial_avx2(c, wavelengths, out) };
        return;
    }
    for (d, &l) in out.iter_mut().zip(wavelengths) {
        *d = sigmoid_polynomial(c, l);
    }
}

/// σ⁻¹(v) = (v − ½)/√(v(1 − v)): the constant spectrum v (±∞ at 1 and 0).
pub fn sigmoid_inverse(v: f64) -> f64 {
    if v >= 1.0 {
        f64::INFINITY
    } else if v <= 0.0 {
        f64::NEG_INFINITY
    } else {
        (v - 0.5) / (v * (1.0 - v)).sqrt()
    }
}

/// The wavelength range a fit normalises over, u = (λ − lo)/(hi − lo) ∈ [0, 1]: the table's
/// 360–830 nm (`Span::TABLE`), or a caller's grid (colour-science's dimensionless coefficients
/// are on the CMFs' own range). The same spectrum has different coefficients on each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    /// The wavelength at u = 0, in nm.
    pub lo: f64,
    /// The wavelength at u = 1, in nm.
    pub hi: f64,
}

impl Span {
    /// The span of the coefficient tables, 360–830 nm.
    pub const TABLE: Span = Span { lo: LAMBDA_MIN, hi: LAMBDA_MAX };

    /// The span of a grid: its first and last wavelengths.
    pub fn of(wavelengths: &[f64]) -> Span {
        Span { lo: wavelengths[0], hi: wavelengths[wavelengths.len() - 1] }
    }

    /// u of a wavelength.
    #[inline]
    pub fn u(self, wavelength: f64) -> f64 {
        (wavelength - self.lo) / (self.hi - self.lo)
    }

    /// Coefficients in this span's u → in nm (colour-science's `dimensionalise_coefficients`).
    pub fn to_nm(self, c: [f64; 3]) -> [f64; 3] {
        let (d, l0) = (self.hi - self.lo, self.lo);
        [c[0] / (d * d), c[1] / d - 2.0 * c[0] * l0 / (d * d), c[0] * l0 * l0 / (d * d) - c[1] * l0 / d + c[2]]
    }

    /// Coefficients in nm → in this span's u.
    pub fn from_nm(self, c: [f64; 3]) -> [f64; 3] {
        let (d, l0) = (self.hi - self.lo, self.lo);
        // p(λ) = c0 λ² + c1 λ + c2 with λ = l0 + d u.
        [c[0] * d * d, (2.0 * c[0] * l0 + c[1]) * d, c[0] * l0 * l0 + c[1] * l0 + c[2]]
    }
}

/// Coefficients in the table's normalised u → in nm.
pub fn to_nm(c: [f64; 3]) -> [f64; 3] {
    Span::TABLE.to_nm(c)
}

/// Coefficients in nm → in the table's normalised u.
pub fn from_nm(c: [f64; 3]) -> [f64; 3] {
    Span::TABLE.from_nm(c)
}

/// The fitting problem for one colour space on the model's grid.
pub struct Fitter<'a> {
    model: &'a ForwardModel,
    u: Vec<f64>,
    /// d(Lab)/d(XYZ) needs XYZ; keep M (RGB → XYZ).
    m: Mat3,
}

/// Jacobian of CIELAB with respect to XYZ at `xyz` for white `w`.
fn lab_jacobian(xyz: [f64; 3], w: [f64; 3]) -> Mat3 {
    let eps = 216.0 / 24389.0;
    let kappa = 24389.0 / 27.0;
    let df = |t: f64| if t > eps { 1.0 / (3.0 * t.cbrt().powi(2)) } else { kappa / 116.0 };
    let dx = df(xyz[0] / w[0]) / w[0];
    let dy = df(xyz[1] / w[1]) / w[1];
    let dz = df(xyz[2] / w[2]) / w[2];
    Mat3([[0.0, 116.0 * dy, 0.0], [500.0 * dx, -500.0 * dy, 0.0], [0.0, 200.0 * dy, -200.0 * dz]])
}

impl<'a> Fitter<'a> {
    /// The problem of a forward model, coefficients on the table's span (360–830 nm).
    pub fn new(model: &'a ForwardModel) -> Self {
        Self::on_span(model, Span::TABLE)
    }

    /// The problem of a forward model, coefficients on `span`.
    pub fn on_span(model: &'a ForwardModel, span: Span) -> Self {
        let u = model.wavelengths.iter().map(|&l| span.u(l)).collect();
        Fitter { model, u, m: model.rgb_to_xyz }
    }

    /// RGB of coefficients (u-domain).
    fn rgb(&self, c: [f64; 3]) -> [f64; 3] {
        let mut rgb = [0.0; 3];
        for (w, &u) in self.model.weights.iter().zip(&self.u) {
            let s = sigmoid((c[0] * u + c[1]) * u + c[2]);
            for ch in 0..3 {
                rgb[ch] += w[ch] * s;
            }
        }
        rgb
    }

    /// RGB of coefficients (u-domain) and its Jacobian d(RGB)/dc.
    fn eval(&self, c: [f64; 3]) -> ([f64; 3], Mat3) {
        let mut rgb = [0.0; 3];
        let mut j = [[0.0; 3]; 3];
        for (w, &u) in self.model.weights.iter().zip(&self.u) {
            let x = (c[0] * u + c[1]) * u + c[2];
            let (s, ds) = sigmoid_and_derivative(x);
            let basis = [u * u, u, 1.0];
            for ch in 0..3 {
                rgb[ch] += w[ch] * s;
                for k in 0..3 {
                    j[ch][k] += w[ch] * ds * basis[k];
                }
            }
        }
        (rgb, Mat3(j))
    }

    /// Levenberg–Marquardt on the Lab residual from `start` (u-domain). Returns the
    /// coefficients and the final ΔE (Euclidean in Lab).
    pub fn fit(&self, target_rgb: [f64; 3], start: [f64; 3], iterations: usize) -> ([f64; 3], f64) {
        self.fit_to(target_rgb, start, iterations, 1e-10)
    }

    /// `fit` stopping once the Lab error is below `tolerance`.
    pub fn fit_to(&self, target_rgb: [f64; 3], start: [f64; 3], iterations: usize, tolerance: f64) -> ([f64; 3], f64) {
        let target = self.model.lab(target_rgb);
        let residual = |c: [f64; 3]| {
            let lab = self.model.lab(self.rgb(c));
            let r = [lab[0] - target[0], lab[1] - target[1], lab[2] - target[2]];
            (r, (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt())
        };
        let jacobian = |c: [f64; 3], _: &[f64; 3]| {
            let (rgb, jr) = self.eval(c);
            (lab_jacobian(self.m.mul_vec(rgb), self.model.white) * self.m * jr).0
        };
        let solve = |a: [[f64; 3]; 3], b: [f64; 3]| Some(Mat3(a).inverse()?.mul_vec(b));
        crate::linalg::levenberg_marquardt(start, residual, jacobian, solve, (iterations, tolerance, 12))
    }
}

/// Node position along the two chroma axes (a channel as a fraction of the largest) for
/// t ∈ [0, 1]: half linear, half smoothstep, denser near 0 and 1 where the coefficients change
/// fastest (measured on the sRGB 33³ grid: RMS ΔE2000 0.0118 → 0.0104 against a uniform axis).
#[inline]
fn axis(t: f64) -> f64 {
    0.5 * t + 0.5 * smoothstep(t)
}

/// Steps of the table behind `axis_inverse`.
const AXIS_STEPS: usize = 4096;

/// The inverse of `axis` (monotonic, derivative ≥ ½) by a 4096-step float32 table, linearly
/// interpolated: error ~1e-7 in t, far below what moves a colour. x ∈ [0, 1].
#[inline]
fn axis_inverse(table: &[f32], x: f32) -> f32 {
    let p = x * AXIS_STEPS as f32;
    let i = (p as usize).min(AXIS_STEPS - 1);
    table[i] + (p - i as f32) * (table[i + 1] - table[i])
}

static AXIS_INVERSE: std::sync::LazyLock<Vec<f32>> = std::sync::LazyLock::new(|| {
    (0..=AXIS_STEPS)
        .map(|i| {
            let x = i as f64 / AXIS_STEPS as f64;
            let mut t = x;
            for _ in 0..60 {
                let f = 0.5 * t + 0.5 * smoothstep(t) - x;
                t -= f / (0.5 + 3.0 * t * (1.0 - t));
            }
            t.clamp(0.0, 1.0) as f32
        })
        .collect()
});

/// smoothstep(x) = 3x² − 2x³.
fn smoothstep(x: f64) -> f64 {
    x * x * (3.0 - 2.0 * x)
}

/// A Jakob–Hanika coefficient table for one colour space.
#[derive(Clone, Debug)]
pub struct JakobTable {
    /// The space the table's RGB values are in.
    pub space: ColorSpace,
    /// Nodes per axis.
    pub resolution: usize,
    /// The brightness axis: smoothstep(smoothstep(k/(res − 1))).
    pub scale: Vec<f32>,
    /// Coefficients in nm, index ((l·res + k)·res + j)·res + i, three each.
    pub data: Vec<f32>,
    /// For each of `Z_BUCKETS` brightness buckets, the last segment starting at or below it.
    z_index: Vec<i32>,
    /// 1/(scale[k + 1] − scale[k]) per segment.
    scale_step_inv: Vec<f32>,
}

const Z_BUCKETS: usize = 4096;

fn step_inv(scale: &[f32]) -> Vec<f32> {
    scale.windows(2).map(|w| (1.0 / (w[1] as f64 - w[0] as f64)) as f32).collect()
}

fn z_index(scale: &[f32]) -> Vec<i32> {
    let res = scale.len();
    (0..Z_BUCKETS)
        .map(|b| {
            let z = b as f64 / Z_BUCKETS as f64;
            let k = scale.partition_point(|&s| (s as f64) <= z).max(1) - 1;
            k.min(res - 2) as i32
        })
        .collect()
}

/// A component in float32, the precision of the lookup: non-finite → NaN, beyond float32's
/// range → ±f32::MAX (so a huge but finite component clamps like any other above 1).
#[inline]
#[allow(clippy::eq_op)] // c − c is 0 for finite c and NaN otherwise: the AVX2 path's test too.
fn lookup_component(c: f64) -> f32 {
    (c + (c - c)).clamp(-f32::MAX as f64, f32::MAX as f64) as f32
}

/// The front end of a lookup, on the components in float32: `Err` with the answer for
/// non-finite input, greys (the closed form, from the float64 value) and black (largest
/// component below float32's smallest normal); otherwise the largest channel (first in r, g, b
/// on ties), the brightness (clamped to 1) and the other two channels, in cyclic order, as
/// fractions of it (clamped to [0, 1]).
#[inline]
fn front(rgb: [f64; 3]) -> std::result::Result<(usize, f32, f32, f32), [f64; 3]> {
    let v = rgb.map(lookup_component);
    let [r, g, b] = v;
    if r.is_nan() || g.is_nan() || b.is_nan() {
        return Err([f64::NAN; 3]);
    }
    if r == g && g == b {
        return Err([0.0, 0.0, sigmoid_inverse(rgb[0])]);
    }
    let l = if r >= g && r >= b {
        0
    } else if g >= b {
        1
    } else {
        2
    };
    if v[l] < f32::MIN_POSITIVE {
        return Err([0.0, 0.0, f64::NEG_INFINITY]);
    }
    let z = v[l].min(1.0);
    let ratio = |c: f32| (c / z).clamp(0.0, 1.0);
    Ok((l, z, ratio(v[(l + 1) % 3]), ratio(v[(l + 2) % 3])))
}

const MAGIC: &[u8; 16] = b"CHROMATA-JAKOB19";
const VERSION: u32 = 1;

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ *b as u64).wrapping_mul(0x0100_0000_01b3))
}

impl JakobTable {
    /// Builds the table (multi-threaded; identical bytes for any thread count).
    pub fn build(space: &ColorSpace, resolution: usize) -> Result<Self> {
        Self::build_with_progress(space, resolution, &|_, _| {})
    }

    /// `build`, calling `progress(done, total)` from the worker threads as each of the
    /// `total = 3·resolution²` continuation chains finishes (for a progress bar; the calls
    /// arrive in no particular order of `done` across threads, each `done` once).
    pub fn build_with_progress(
        space: &ColorSpace,
        resolution: usize,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Self> {
        if !(3..=256).contains(&resolution) {
            return Err(invalid!("the table resolution must be between 3 and 256, got {resolution}"));
        }
        let model = ForwardModel::new(space, &super::default_wavelengths(), None)?;
        let fitter = Fitter::new(&model);
        let res = resolution;
        let scale: Vec<f64> = (0..res).map(|k| smoothstep(smoothstep(k as f64 / (res - 1) as f64))).collect();
        let start_k = res / 5;
        // One chain per (l, j, i): continuation along k from start_k up, then down.
        let chains: Vec<(usize, usize, usize)> =
            (0..3).flat_map(|l| (0..res).flat_map(move |j| (0..res).map(move |i| (l, j, i)))).collect();
        let total = chains.len();
        let finished = std::sync::atomic::AtomicUsize::new(0);
        let solved: Vec<Vec<[f64; 3]>> = crate::parallel::map_owned(chains.clone(), |(l, j, i)| {
            let x = axis(i as f64 / (res - 1) as f64);
            let y = axis(j as f64 / (res - 1) as f64);
            let mut out = vec![[0.0; 3]; res];
            let target = |k: usize| {
                let z = scale[k];
                let mut rgb = [0.0; 3];
                rgb[l] = z;
                rgb[(l + 1) % 3] = x * z;
                rgb[(l + 2) % 3] = y * z;
                rgb
            };
            let mut c = [0.0; 3];
            for k in start_k..res {
                c = fitter.fit_to(target(k), c, 40, 1e-7).0;
                out[k] = c;
            }
            c = out[start_k];
            for k in (1..start_k).rev() {
                c = fitter.fit_to(target(k), c, 40, 1e-7).0;
                out[k] = c;
            }
            // Brightness 0 is black: no sigmoid reaches it; reuse the darkest fit.
            out[0] = out[1];
            progress(finished.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, total);
            out
        });
        let mut data = vec![0.0f32; 3 * res * res * res * 3];
        for (&(l, j, i), chain) in chains.iter().zip(&solved) {
            for (k, c) in chain.iter().enumerate() {
                let nm = to_nm(*c);
                let idx = (((l * res + k) * res + j) * res + i) * 3;
                for q in 0..3 {
                    data[idx + q] = nm[q] as f32;
                }
            }
        }
        let scale: Vec<f32> = scale.iter().map(|&v| v as f32).collect();
        Ok(JakobTable {
            space: space.clone(),
            resolution: res,
            z_index: z_index(&scale),
            scale_step_inv: step_inv(&scale),
            scale,
            data,
        })
    }

    /// Coefficients (nm) for linear RGB by trilinear lookup; greys by their closed form.
    /// Components outside a reflectance's range are clamped into the table: the brightness to
    /// 1, the other two channels as fractions of it to [0, 1].
    pub fn coefficients(&self, rgb: [f64; 3]) -> [f64; 3] {
        match front(rgb) {
            Err(c) => c,
            Ok((l, z, x, y)) => {
                let (base, w) = self.cell(l, z, x, y);
                self.blend(base, &w)
            }
        }
    }

    /// `coefficients` for every row of `rgb` (rows of 3) into `out` (rows of 3); eight colours
    /// at a time with AVX2 where the CPU has it, giving the same bits as `coefficients` (the
    /// same float operations in the same order, no fused multiply-adds).
    pub fn coefficients_into(&self, rgb: &[f64], out: &mut [f64]) {
        assert_eq!(rgb.len(), out.len(), "coefficients_into: rows of 3 in, rows of 3 out");
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above).
            unsafe { self.coefficients_avx2(rgb, out) };
            return;
        }
        for (src, dst) in rgb.chunks_exact(3).zip(out.chunks_exact_mut(3)) {
            dst.copy_from_slice(&self.coefficients([src[0], src[1], src[2]]));
        }
    }

    /// The cell a colour falls in — its first corner's index into `data` and the eight
    /// trilinear weights — from the front end's largest channel `l`, brightness `z` and the
    /// other two channels as fractions `x`, `y` of it.
    #[inline]
    fn cell(&self, l: usize, z: f32, x: f32, y: f32) -> (usize, [f32; 8]) {
        let res = self.resolution;
        let scale = (res - 1) as f32;
        let fx = axis_inverse(&AXIS_INVERSE, x) * scale;
        let fy = axis_inverse(&AXIS_INVERSE, y) * scale;
        let xi = (fx as usize).min(res - 2);
        let yi = (fy as usize).min(res - 2);
        let zi = self.brightness_index(z);
        let tx = fx - xi as f32;
        let ty = fy - yi as f32;
        let tz = ((z - self.scale[zi]) * self.scale_step_inv[zi]).clamp(0.0, 1.0);
        let (ux, uy, uz) = (1.0 - tx, 1.0 - ty, 1.0 - tz);
        let w = [
            ux * uy * uz,
            tx * uy * uz,
            ux * ty * uz,
            tx * ty * uz,
            ux * uy * tz,
            tx * uy * tz,
            ux * ty * tz,
            tx * ty * tz,
        ];
        ((((l * res + zi) * res + yi) * res + xi) * 3, w)
    }

    /// The offsets of a cell's four rows of two corners (x neighbours adjacent) from its
    /// first: the y and z strides. Weights 2k and 2k + 1 belong to row k.
    #[inline]
    fn corner_rows(&self) -> [usize; 4] {
        let res = self.resolution;
        let (sy, sz) = (res * 3, res * res * 3);
        [0, sy, sz, sz + sy]
    }

    /// The weighted sum of a cell's corners, in float32 like the table: the left corners of the
    /// four rows and the right ones summed apart, then together (the order the AVX2 path
    /// keeps, so both give the same bits).
    #[inline]
    fn blend(&self, base: usize, w: &[f32; 8]) -> [f64; 3] {
        let rows = self.corner_rows();
        let row = |k: usize| &self.data[base + rows[k]..base + rows[k] + 6];
        let mut acc = [0.0f32; 6];
        for (q, a) in acc.iter_mut().enumerate() {
            let side = q / 3;
            *a = w[side] * row(0)[q];
            for k in 1..4 {
                *a += w[2 * k + side] * row(k)[q];
            }
        }
        [(acc[0] + acc[3]) as f64, (acc[1] + acc[4]) as f64, (acc[2] + acc[5]) as f64]
    }

    /// The segment k of the brightness axis with scale[k] ≤ z < scale[k + 1] (clamped to the
    /// table): a guess from a 4096-bucket index of the axis, then a step or two.
    #[inline]
    fn brightness_index(&self, z: f32) -> usize {
        let res = self.resolution;
        let bucket = ((z * Z_BUCKETS as f32) as usize).min(Z_BUCKETS - 1);
        let mut k = self.z_index[bucket] as usize;
        while k < res - 2 && self.scale[k + 1] <= z {
            k += 1;
        }
        k
    }

    /// The versioned, checksummed binary form.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(64 + self.data.len() * 4);
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&VERSION.to_le_bytes());
        b.extend_from_slice(&(self.resolution as u32).to_le_bytes());
        let name = self.space.name.as_bytes();
        b.extend_from_slice(&(name.len() as u32).to_le_bytes());
        b.extend_from_slice(name);
        for v in self.space.primaries.iter().flatten().chain(self.space.white.iter()) {
            b.extend_from_slice(&v.to_le_bytes());
        }
        let tname = self.space.transfer.name();
        b.extend_from_slice(&(tname.len() as u32).to_le_bytes());
        b.extend_from_slice(tname.as_bytes());
        for v in self.scale.iter().chain(&self.data) {
            b.extend_from_slice(&v.to_le_bytes());
        }
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Largest table file `read` accepts: a 256³ table (the largest resolution) and its header.
    pub const MAX_FILE_BYTES: u64 = 16 + 4 * (256 + 9 * 256 * 256 * 256) + (1 << 16);

    /// Reads a table file written by `save`, checking its size before reading it.
    pub fn read(path: &std::path::Path) -> Result<Self> {
        use std::io::Read;
        let file = crate::files::open_regular_file(path)?;
        let len = file.metadata().map_err(|e| Error::io(path, &e))?.len();
        if len > Self::MAX_FILE_BYTES {
            return Err(Error::file(path, format!("{len} bytes is larger than any Jakob 2019 table")));
        }
        let mut bytes = Vec::new();
        bytes.try_reserve_exact(len as usize).map_err(|_| Error::file(path, "out of memory"))?;
        file.take(Self::MAX_FILE_BYTES).read_to_end(&mut bytes).map_err(|e| Error::io(path, &e))?;
        Self::from_bytes(&bytes, &path.display().to_string())
    }

    #[cfg(feature = "fs")]
    /// Writes the table to `path` atomically (never over an existing file unless `overwrite`).
    pub fn save(&self, path: &std::path::Path, overwrite: bool) -> Result<()> {
        crate::files::write_bytes(path, &self.to_bytes(), overwrite, "pass overwrite=True")
    }

    /// Parses a table from `to_bytes`'s form, checking its version, size and checksum; errors
    /// name `origin`.
    pub fn from_bytes(bytes: &[u8], origin: &str) -> Result<Self> {
        let bad = |problem: &str| Error::File { path: origin.to_string(), problem: problem.to_string() };
        if bytes.len() < 16 + 8 || &bytes[..16] != MAGIC {
            return Err(bad("not a chromata Jakob 2019 table (wrong magic bytes)"));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return Err(bad("checksum mismatch: the file is corrupt or truncated"));
        }
        let mut pos = 16;
        let mut take = |n: usize| -> Result<&[u8]> {
            if pos + n > body.len() {
                return Err(bad("truncated header"));
            }
            let s = &body[pos..pos + n];
            pos += n;
            Ok(s)
        };
        let u32_at = |s: &[u8]| u32::from_le_bytes(s.try_into().expect("4 bytes"));
        let version = u32_at(take(4)?);
        if version != VERSION {
            return Err(bad(&format!("table format version {version}; this chromata reads version {VERSION}")));
        }
        let res = u32_at(take(4)?) as usize;
        if !(3..=256).contains(&res) {
            return Err(bad(&format!("resolution {res} is out of range")));
        }
        let name_len = u32_at(take(4)?) as usize;
        let name = String::from_utf8(take(name_len)?.to_vec()).map_err(|_| bad("space name is not UTF-8"))?;
        let mut f = [0.0f64; 8];
        for v in f.iter_mut() {
            *v = f64::from_le_bytes(take(8)?.try_into().expect("8 bytes"));
        }
        let tlen = u32_at(take(4)?) as usize;
        let tname = String::from_utf8(take(tlen)?.to_vec()).map_err(|_| bad("transfer name is not UTF-8"))?;
        let transfer = crate::rgb::transfer::Transfer::from_name(&tname).map_err(|e| bad(&e.to_string()))?;
        let space = ColorSpace::new(&name, [[f[0], f[1]], [f[2], f[3]], [f[4], f[5]]], [f[6], f[7]], transfer)?;
        let count = res + 3 * res * res * res * 3;
        let rest = take(count * 4)?;
        let floats: Vec<f32> =
            rest.chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().expect("4 bytes"))).collect();
        if pos != body.len() {
            return Err(bad("unexpected bytes after the table"));
        }
        let scale = floats[..res].to_vec();
        Ok(JakobTable {
            space,
            resolution: res,
            z_index: z_index(&scale),
            scale_step_inv: step_inv(&scale),
            scale,
            data: floats[res..].to_vec(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn published_sigmoid_values() {
        // Values stated in the project's spectral-upsampling issue for c = (−9e−5, 8.5e−2, −20).
        let expected = [
            0.3143046, 0.4133320, 0.4880034, 0.5279562, 0.5319346, 0.5, 0.4326202, 0.3373544, 0.2353056, 0.1507665,
            0.0931332, 0.0577434, 0.0367011, 0.0240879, 0.0163316, 0.0114118,
        ];
        for (k, e) in expected.iter().enumerate() {
            let l = 400.0 + 20.0 * k as f64;
            let v = sigmoid_polynomial([-9e-5, 8.5e-2, -20.0], l);
            assert!((v - e).abs() < 1e-6, "{l}: {v} vs {e}");
        }
    }

    #[test]
    fn sigmoid_polynomial_into_gives_the_bits_of_the_single_one() {
        let wl: Vec<f64> = (0..95).map(|k| 360.0 + 5.0 * k as f64).collect();
        let cases = [
            [-9e-5, 8.5e-2, -20.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, f64::INFINITY],
            [0.0, 0.0, f64::NEG_INFINITY],
            [f64::NAN, 0.0, 0.0],
            [1e-3, -1.0, 200.0],
            [-1e-2, 12.0, -3000.0],
            [1e200, 0.0, 0.0],
        ];
        for c in cases {
            for n in [95, 7, 4, 1, 0] {
                let mut out = vec![0.0; n];
                sigmoid_polynomial_into(c, &wl[..n], &mut out);
                for (v, &l) in out.iter().zip(&wl) {
                    let want = sigmoid_polynomial(c, l);
                    assert!(v.to_bits() == want.to_bits() || (v.is_nan() && want.is_nan()), "{c:?} {l}: {v} vs {want}");
                }
            }
        }
    }

    #[test]
    fn nm_conversion_round_trips_and_greys_are_exact() {
        let c = [1.5, -2.0, 0.7];
        let back = from_nm(to_nm(c));
        assert!((0..3).all(|k| (back[k] - c[k]).abs() < 1e-9));
        for v in [0.0, 0.01, 0.18, 0.5, 0.99, 1.0] {
            assert_eq!(sigmoid(sigmoid_inverse(v)), v);
        }
    }

    #[test]
    fn batched_lookup_gives_the_bits_of_the_single_one() {
        // The AVX2 kernel (where the CPU has it) against `coefficients`, colour by colour, on
        // random colours and every special case, in lengths that leave a partial block.
        let cs = crate::rgb::color_space("sRGB").unwrap();
        let table = JakobTable::build(&cs, 6).unwrap();
        let mut seed: u64 = 7;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut rgb: Vec<f64> = (0..3 * 997).map(|_| next() * 1.2 - 0.1).collect();
        let special = [
            [f64::NAN, 0.5, 0.5],
            [0.2, f64::INFINITY, 0.1],
            [0.2, 0.3, f64::NEG_INFINITY],
            [1e300, 0.5, 0.2],
            [-1e300, 0.5, 0.2],
            [0.0, 0.0, 0.0],
            [0.18, 0.18, 0.18],
            [0.5, 0.5 + 1e-12, 0.5],
            [1e-310, 0.0, 0.0],
            [1e-30, 1e-31, 0.0],
            [-0.0, 0.3, 0.3],
            [0.4, 0.4, 0.1],
            [0.1, 0.4, 0.4],
            [0.4, 0.1, 0.4],
            [-0.2, -0.1, -0.3],
            [2.0, 3.0, 0.5],
            [1.0, 1.0, 0.969],
        ];
        for (k, c) in special.iter().enumerate() {
            rgb[3 * 5 * k..3 * 5 * k + 3].copy_from_slice(c);
        }
        for len in [rgb.len(), 3 * 8, 3 * 13, 3, 0] {
            let mut out = vec![0.0; len];
            table.coefficients_into(&rgb[..len], &mut out);
            for (src, got) in rgb[..len].chunks(3).zip(out.chunks(3)) {
                let want = table.coefficients([src[0], src[1], src[2]]);
                for q in 0..3 {
                    assert!(
                        want[q].to_bits() == got[q].to_bits() || (want[q].is_nan() && got[q].is_nan()),
                        "{src:?}: {got:?} vs {want:?}"
                    );
                }
            }
        }
        // The special cases answer as documented.
        let c = |v: [f64; 3]| table.coefficients(v);
        assert!(c([f64::NAN, 0.5, 0.5]).iter().all(|v| v.is_nan()));
        assert!(c([0.2, f64::INFINITY, 0.1]).iter().all(|v| v.is_nan()));
        assert_eq!(c([0.18, 0.18, 0.18]), [0.0, 0.0, sigmoid_inverse(0.18)]);
        assert_eq!(c([0.0, 0.0, 0.0]), [0.0, 0.0, f64::NEG_INFINITY]);
        // Below float32's range a colour is black, answered as the grey it is there.
        assert_eq!(c([1e-310, 0.0, 0.0]), [0.0, 0.0, sigmoid_inverse(1e-310)]);
        // A huge component clamps like 1 (and the others as fractions of 1).
        assert_eq!(c([1e300, 0.5, 0.2]), c([1.0, 0.5, 0.2]));
        assert!(c([1e-30, 1e-31, 0.0]).iter().all(|v| v.is_finite()));
    }

    #[test]
    fn fitter_reproduces_a_colour() {
        let cs = crate::rgb::color_space("sRGB").unwrap();
        let model = ForwardModel::new(&cs, &super::super::default_wavelengths(), None).unwrap();
        let f = Fitter::new(&model);
        let (c, err) = f.fit([0.8, 0.2, 0.1], [0.0; 3], 100);
        assert!(err < 1e-8, "{err} {c:?}");
    }
}
