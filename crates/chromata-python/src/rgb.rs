//! RGB colour spaces, transfer functions, compiled transforms and gamut checks (`chromata::rgb`).
//! Conversion only: arrays in, the GIL released, the core called, arrays out.

use crate::arrays::{input, output, to_py_err, FloatArray};
use crate::{detach, Out};
use chromata::math::Mat3;
use chromata::parallel::{map_chunks, map_row_pairs};
use chromata::rgb;
use chromata::rgb::gamut::Gamut;
use chromata::rgb::pipeline::Pipeline;
use chromata::rgb::transfer::Transfer;
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::prelude::*;

#[pyfunction]
fn color_space_names() -> Vec<&'static str> {
    rgb::names()
}

type SpaceTuple = (String, [[f64; 2]; 3], [f64; 2], String, [[f64; 3]; 3], [[f64; 3]; 3]);

fn space_tuple(cs: rgb::ColorSpace) -> SpaceTuple {
    (cs.name, cs.primaries, cs.white, cs.transfer.name(), cs.rgb_to_xyz.0, cs.xyz_to_rgb.0)
}

/// (name, primaries, white xy, transfer name, RGB→XYZ, XYZ→RGB) of a built-in space.
#[pyfunction]
fn color_space(name: &str) -> PyResult<SpaceTuple> {
    Ok(space_tuple(rgb::color_space(name).map_err(to_py_err)?))
}

/// The same for a user's primaries, white (xy) and transfer function.
#[pyfunction]
fn make_color_space(name: &str, primaries: [[f64; 2]; 3], white: [f64; 2], transfer: &str) -> PyResult<SpaceTuple> {
    let t = Transfer::from_name(transfer).map_err(to_py_err)?;
    Ok(space_tuple(rgb::ColorSpace::new(name, primaries, white, t).map_err(to_py_err)?))
}

#[pyfunction]
fn normalized_primary_matrix(primaries: [[f64; 2]; 3], white_xyz: [f64; 3]) -> PyResult<[[f64; 3]; 3]> {
    Ok(rgb::normalized_primary_matrix(primaries, white_xyz).map_err(to_py_err)?.0)
}

/// Canonical transfer function name, or ValueError listing them.
#[pyfunction]
fn transfer_name(name: &str) -> PyResult<String> {
    Ok(Transfer::from_name(name).map_err(to_py_err)?.name())
}

#[pyfunction]
fn transfer_names() -> Vec<&'static str> {
    Transfer::NAMES.to_vec()
}

/// A transfer function or camera log curve on any array: `name` a transfer name, or one of the
/// coded curves "S-Log", "S-Log2", "S-Log3", "V-Log" with their coding options, or "ACESproxy"
/// (codes of `bit_depth` bits).
#[pyfunction]
#[pyo3(signature = (values, name, encode, bit_depth=10, normalised_code_value=true, reflection=true, logc3=None, io=(false, 1.0, 1.0)))]
#[allow(clippy::too_many_arguments)]
fn curve<'py>(
    py: Python<'py>,
    values: PyReadonlyArrayDyn<'py, f64>,
    name: &str,
    encode: bool,
    bit_depth: u32,
    normalised_code_value: bool,
    reflection: bool,
    logc3: Option<(u32, String, String)>,
    io: (bool, f64, f64),
) -> Out<'py> {
    use chromata::rgb::curves::{self, CameraLog, LogCoding};
    let a = input(&values, None, "values")?;
    let coding = LogCoding { bit_depth, normalised_code_value, reflection }.validate().map_err(to_py_err)?;
    let canonical = chromata::names::canonical(name);
    let camera = match canonical.as_str() {
        "slog" => Some(CameraLog::SLog),
        "slog2" => Some(CameraLog::SLog2),
        "slog3" => Some(CameraLog::SLog3),
        "vlog" => Some(CameraLog::VLog),
        _ => None,
    };
    // The logarithmic encodings are slice kernels (vectorised logarithms, the same bits as the
    // per-value functions); everything else runs value by value.
    type Kernel = Box<dyn Fn(&[f64], &mut [f64]) + Send + Sync>;
    fn per_value(f: impl Fn(f64) -> f64 + Send + Sync + 'static) -> Kernel {
        Box::new(move |x, out| {
            for (o, &v) in out.iter_mut().zip(x) {
                *o = f(v);
            }
        })
    }
    let kernel: Kernel = match (logc3, camera) {
        (Some((ei, firmware, method)), _) => {
            let k = curves::logc3_constants(&firmware, &method, ei).map_err(to_py_err)?;
            if encode {
                Box::new(move |x, out| curves::logc3_encode_slice(x, out, &k))
            } else {
                per_value(move |y| curves::logc3_decode_with(y, &k))
            }
        }
        (None, Some(c)) => {
            if encode {
                let e = curves::LogEncoder::new(c, coding);
                Box::new(move |x, out| e.encode_slice(x, out))
            } else {
                per_value(move |y| c.decode(y, coding))
            }
        }
        (None, None) if encode && canonical == "acescc" => Box::new(curves::acescc_encode_slice),
        (None, None) if canonical == "acesproxy" => {
            curves::acesproxy_encode(0.18, bit_depth).map_err(to_py_err)?;
            if encode {
                per_value(move |x| curves::acesproxy_encode(x, bit_depth).unwrap_or(f64::NAN))
            } else {
                per_value(move |y| curves::acesproxy_decode(y, bit_depth).unwrap_or(f64::NAN))
            }
        }
        (None, None) if curves::H273Log::from_name(name).is_some() => {
            let c = curves::H273Log::from_name(name).expect("matched just above");
            if encode {
                Box::new(move |x, out| c.encode_slice(x, out))
            } else {
                Box::new(move |y, out| c.decode_slice(y, out))
            }
        }
        (None, None) => {
            let t = Transfer::from_name(name).map_err(to_py_err)?;
            if encode {
                Box::new(move |x, out| t.encode_slice(x, out))
            } else {
                Box::new(move |y, out| t.decode_slice(y, out))
            }
        }
    };
    let io = chromata::rgb::transfer::CurveIo { clamp_negative: io.0, divisor: io.1, scale: io.2 };
    let out = detach(py, || map_chunks(a.data(), 1, 1, |src, dst| io.apply(src, dst, &kernel)));
    output(py, out, a.shape(), None)
}

/// The BT.1886 EOTF (or its inverse) of a display with black `l_b` and white `l_w`.
#[pyfunction]
fn bt1886<'py>(py: Python<'py>, values: PyReadonlyArrayDyn<'py, f64>, l_b: f64, l_w: f64, inverse: bool) -> Out<'py> {
    let curve = chromata::rgb::curves::Bt1886::new(l_b, l_w).map_err(to_py_err)?;
    let a = input(&values, None, "values")?;
    let out = detach(py, || {
        map_chunks(a.data(), 1, 1, |src, dst| {
            if inverse {
                curve.eotf_inverse_slice(src, dst)
            } else {
                curve.eotf_slice(src, dst)
            }
        })
    });
    output(py, out, a.shape(), None)
}

/// The DICOM GSDF: luminance of JND index `values`·`scale`, or (inverse) the JND index of
/// luminance `values`, ÷ `scale`.
#[pyfunction]
fn dicom_gsdf<'py>(py: Python<'py>, values: PyReadonlyArrayDyn<'py, f64>, inverse: bool, scale: f64) -> Out<'py> {
    use chromata::rgb::curves::dicom_gsdf::{jnd_index_slice, luminance_slice};
    let a = input(&values, None, "values")?;
    let out = detach(py, || {
        map_chunks(a.data(), 1, 1, |src, dst| {
            if inverse {
                jnd_index_slice(src, scale, dst)
            } else {
                luminance_slice(src, scale, dst)
            }
        })
    });
    output(py, out, a.shape(), None)
}

/// a^p elementwise with a negative-number handling; `p` of the shape of `a`, or one exponent.
#[pyfunction]
fn gamma_function<'py>(
    py: Python<'py>,
    a: PyReadonlyArrayDyn<'py, f64>,
    p: PyReadonlyArrayDyn<'py, f64>,
    negative: &str,
) -> Out<'py> {
    let neg = chromata::rgb::curves::NegativeNumbers::from_name(negative).map_err(to_py_err)?;
    let (a, p) = (input(&a, None, "a")?, input(&p, None, "exponent")?);
    if p.data().len() == 1 && a.data().len() != 1 {
        // One exponent for every value: the vectorised kernel.
        let e = p.data()[0];
        let out = detach(py, || {
            map_chunks(a.data(), 1, 1, |src, dst| chromata::rgb::curves::gamma_function_slice(src, e, neg, dst))
        });
        return output(py, out, a.shape(), None);
    }
    crate::arrays::same_shape(&a, &p, "a and exponent")?;
    let out = detach(py, || {
        map_row_pairs::<1, 1, _>(a.data(), p.data(), |[x], [e]| [chromata::rgb::curves::gamma_function(x, e, neg)])
    });
    output(py, out, a.shape(), None)
}

/// The BT.2100 reference OOTFs: "PQ" elementwise, "HLG" on RGB rows `(..., 3)`.
#[pyfunction]
#[pyo3(signature = (values, kind, inverse, l_w, gamma, l_b=0.0))]
fn ootf<'py>(
    py: Python<'py>,
    values: PyReadonlyArrayDyn<'py, f64>,
    kind: &str,
    inverse: bool,
    l_w: f64,
    gamma: f64,
    l_b: f64,
) -> Out<'py> {
    use chromata::rgb::curves;
    if kind == "PQ" {
        let a = input(&values, None, "E")?;
        let f = if inverse { curves::ootf_pq_inverse_slice } else { curves::ootf_pq_slice };
        let out = detach(py, || map_chunks(a.data(), 1, 1, f));
        return output(py, out, a.shape(), None);
    }
    let a = input(&values, Some(3), "RGB")?;
    let f = if inverse { curves::ootf_hlg_inverse_slice } else { curves::ootf_hlg_slice };
    let out = detach(py, || map_chunks(a.data(), 3, 3, |src, dst| f(src, l_w, l_b, gamma, dst)));
    output(py, out, a.lead(), Some(3))
}

/// Primaries and white xy of an RGB → XYZ matrix.
#[pyfunction]
fn primaries_whitepoint(m: [[f64; 3]; 3]) -> ([[f64; 2]; 3], [f64; 2]) {
    rgb::primaries_whitepoint(&Mat3(m))
}

/// How many samples land inside the RGB cube under `xyz_to_rgb`: `samples` one array of rows
/// `(..., 3)`, or three arrays of the samples' components (planes of equal length); XYZ, or
/// L*a*b* relative to `lab_white` (XYZ) when given.
#[pyfunction]
#[pyo3(signature = (samples, xyz_to_rgb, lab_white=None))]
fn count_in_rgb_cube(
    py: Python<'_>,
    samples: Vec<PyReadonlyArrayDyn<'_, f64>>,
    xyz_to_rgb: [[f64; 3]; 3],
    lab_white: Option<[f64; 3]>,
) -> PyResult<usize> {
    use chromata::rgb::volume::{count_lab_in_rgb_cube, count_xyz_in_rgb_cube, Samples};
    let arrays = match samples.len() {
        1 => vec![input(&samples[0], Some(3), "samples")?],
        3 => samples.iter().map(|a| input(a, None, "samples")).collect::<PyResult<Vec<_>>>()?,
        k => {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "samples must be one array of rows or three planes, got {k} arrays"
            )))
        }
    };
    let samples = match arrays.as_slice() {
        [rows] => Samples::Rows(rows.data()),
        [x, y, z] if x.data().len() == y.data().len() && y.data().len() == z.data().len() => {
            Samples::Planes([x.data(), y.data(), z.data()])
        }
        _ => {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "the three planes of samples must have the same length",
            ))
        }
    };
    let m = Mat3(xyz_to_rgb);
    Ok(detach(py, || match lab_white {
        Some(white) => count_lab_in_rgb_cube(samples, white, &m),
        None => count_xyz_in_rgb_cube(samples, &m),
    }))
}

/// Y of linear RGB `(..., 3)` by the luminance row of a space's matrix: `(...)`.
#[pyfunction]
fn rgb_luminance<'py>(py: Python<'py>, rgb: PyReadonlyArrayDyn<'py, f64>, y_row: [f64; 3]) -> Out<'py> {
    let a = input(&rgb, Some(3), "RGB")?;
    let out = detach(py, || chromata::parallel::map_rows::<3, 1, _>(a.data(), |v| [rgb::luminance(v, y_row)]));
    output(py, out, a.lead(), None)
}

/// Normalised code values between full and legal range (either way), elementwise.
#[pyfunction]
fn code_value_range<'py>(
    py: Python<'py>,
    values: PyReadonlyArrayDyn<'py, f64>,
    bit_depth: u32,
    to_legal: bool,
) -> Out<'py> {
    if !(1..=32).contains(&bit_depth) {
        return Err(pyo3::exceptions::PyValueError::new_err(format!("bit_depth must be 1–32, got {bit_depth}")));
    }
    let a = input(&values, None, "CV")?;
    let r = rgb::curves::CodeRange::new(bit_depth);
    let out = detach(py, || {
        if to_legal {
            chromata::parallel::map_rows::<1, 1, _>(a.data(), |[v]| [r.to_legal(v)])
        } else {
            chromata::parallel::map_rows::<1, 1, _>(a.data(), |[v]| [r.to_full(v)])
        }
    });
    output(py, out, a.shape(), None)
}

/// The published rounded matrices kept beside the derived ones.
#[pyfunction]
fn published_matrices() -> Vec<(&'static str, [[f64; 3]; 3])> {
    vec![
        ("sRGB RGB_to_XYZ IEC 61966-2-1", rgb::SRGB_RGB_TO_XYZ_IEC.0),
        ("sRGB XYZ_to_RGB IEC 61966-2-1", rgb::SRGB_XYZ_TO_RGB_IEC.0),
        ("AP0 RGB_to_XYZ SMPTE ST 2065-1", rgb::AP0_TO_XYZ_ST2065.0),
        ("AP0 XYZ_to_RGB SMPTE ST 2065-1", rgb::XYZ_TO_AP0_ST2065.0),
        ("AP1 RGB_to_XYZ Academy S-2014-004", rgb::AP1_TO_XYZ_S2014.0),
    ]
}

/// A compiled transform: decode → matrix → gamut → encode.
#[pyclass(name = "Pipeline", module = "chromata._core", frozen)]
struct PyPipeline {
    inner: Pipeline,
}

#[pymethods]
impl PyPipeline {
    #[new]
    #[pyo3(signature = (decode, matrix, encode, gamut=None, luminance=[0.2126, 0.7152, 0.0722], highlights="clip"))]
    fn new(
        decode: &str,
        matrix: [[f64; 3]; 3],
        encode: &str,
        gamut: Option<&str>,
        luminance: [f64; 3],
        highlights: &str,
    ) -> PyResult<Self> {
        let decode = Transfer::from_name(decode).map_err(to_py_err)?;
        let encode = Transfer::from_name(encode).map_err(to_py_err)?;
        let gamut = match gamut {
            Some(g) => Gamut::from_name(g, luminance).map_err(to_py_err)?,
            None => Gamut::Keep,
        };
        if !matrix.iter().flatten().all(|v| v.is_finite()) {
            return Err(pyo3::exceptions::PyValueError::new_err("the transform matrix must be finite"));
        }
        let inner = Pipeline::new(decode, Mat3(matrix), gamut, encode);
        let inner = match highlights {
            "clip" => inner,
            "preserve" => inner.preserving_highlights(),
            other => {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "unknown highlight mode {other:?}; known: clip, preserve"
                )))
            }
        };
        Ok(PyPipeline { inner })
    }

    /// Applies the transform to `(..., 3)` float32 (→ float32) or float64 (→ float64) data.
    fn apply<'py>(&self, py: Python<'py>, rgb: FloatArray<'py>) -> PyResult<Bound<'py, PyAny>> {
        match rgb {
            FloatArray::F32(a) => {
                let a = input(&a, Some(3), "RGB")?;
                let out = unsafe { PyArrayDyn::<f32>::new(py, a.shape(), false) };
                {
                    let dst = unsafe { out.as_slice_mut() }
                        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
                    detach(py, || self.inner.apply_f32(a.data(), dst));
                }
                Ok(out.into_any())
            }
            FloatArray::F64(a) => {
                let a = input(&a, Some(3), "RGB")?;
                let out = unsafe { PyArrayDyn::<f64>::new(py, a.shape(), false) };
                {
                    let dst = unsafe { out.as_slice_mut() }
                        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
                    detach(py, || self.inner.apply_f64(a.data(), dst));
                }
                Ok(out.into_any())
            }
        }
    }

    #[getter]
    fn matrix(&self) -> [[f64; 3]; 3] {
        self.inner.matrix.0
    }

    /// The kernel that converts 8/16-bit images of `channels` channels here: "AVX-512
    /// arithmetic", "AVX2 arithmetic" or "tables".
    #[pyo3(signature = (channels=3))]
    fn integer_kernel(&self, channels: usize) -> &'static str {
        self.inner.integer_kernel(channels)
    }

    /// An image `(H, W, C)`, C ≥ 3 (extra channels such as alpha are copied): uint8 / uint16 in
    /// one fused integer pass (dithered when `dither_seed` is given), float32 as float32. With
    /// `count=True`, returns `(image, clipped)`: how many pixels of an integer image had a channel
    /// outside [0, 1] before quantisation (None for float32, which is not clipped).
    #[pyo3(signature = (image, dither_seed=None, count=false))]
    fn apply_image<'py>(
        &self,
        py: Python<'py>,
        image: ImageArray<'py>,
        dither_seed: Option<u64>,
        count: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        fn channels(shape: &[usize]) -> PyResult<usize> {
            match shape.last() {
                Some(&c) if c >= 3 => Ok(c),
                _ => Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "an image must have shape (..., C) with C ≥ 3 colour(+alpha) channels, got {shape:?}"
                ))),
            }
        }
        macro_rules! run {
            ($a:expr, $t:ty, $body:expr) => {{
                let a = input(&$a, None, "image")?;
                let c = channels(a.shape())?;
                let out = unsafe { PyArrayDyn::<$t>::new(py, a.shape(), false) };
                let clipped = {
                    let dst = unsafe { out.as_slice_mut() }
                        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
                    let f = $body;
                    detach(py, || f(a.data(), dst, c))
                };
                if count {
                    Ok((out, clipped).into_pyobject(py)?.into_any())
                } else {
                    Ok(out.into_any())
                }
            }};
        }
        match image {
            ImageArray::U8(a) => {
                run!(a, u8, |s: &[u8], d: &mut [u8], c| Some(self.inner.apply_int(s, d, c, dither_seed)))
            }
            ImageArray::U16(a) => {
                run!(a, u16, |s: &[u16], d: &mut [u16], c| Some(self.inner.apply_int(s, d, c, dither_seed)))
            }
            ImageArray::F32(a) => run!(a, f32, |s: &[f32], d: &mut [f32], c| {
                self.inner.apply_f32_channels(s, d, c);
                None::<usize>
            }),
        }
    }

    /// An 8/16-bit image `(H, W, C)`, C ≥ 3, converted where it is (a C-contiguous, writable
    /// array); returns how many pixels were clipped.
    #[pyo3(signature = (image, dither_seed=None))]
    fn apply_image_in_place(
        &self,
        py: Python<'_>,
        image: IntImageMut<'_>,
        dither_seed: Option<u64>,
    ) -> PyResult<usize> {
        macro_rules! run {
            ($a:expr) => {{
                let mut a = $a;
                let shape = a.as_array().shape().to_vec();
                let c = match shape.last() {
                    Some(&c) if c >= 3 => c,
                    _ => {
                        return Err(pyo3::exceptions::PyValueError::new_err(format!(
                            "an image must have shape (..., C) with C ≥ 3 colour(+alpha) channels, got {shape:?}"
                        )))
                    }
                };
                let data = a.as_slice_mut().map_err(|_| {
                    pyo3::exceptions::PyValueError::new_err("converting in place needs a C-contiguous array")
                })?;
                Ok(detach(py, || self.inner.apply_int_in_place(data, c, dither_seed)))
            }};
        }
        match image {
            IntImageMut::U8(a) => run!(a),
            IntImageMut::U16(a) => run!(a),
        }
    }

    /// `(..., 3)` data converted where it is (a C-contiguous, writable float32, float64, uint8
    /// or uint16 array; integer codes rounded, not dithered).
    fn apply_in_place(&self, py: Python<'_>, data: AnyMut<'_>) -> PyResult<()> {
        macro_rules! slice {
            ($a:expr) => {{
                if $a.as_array().shape().last() != Some(&3) {
                    return Err(pyo3::exceptions::PyValueError::new_err("RGB must have shape (..., 3)"));
                }
                $a.as_slice_mut().map_err(|_| {
                    pyo3::exceptions::PyValueError::new_err("converting in place needs a C-contiguous array")
                })?
            }};
        }
        match data {
            AnyMut::F32(mut a) => {
                let d = slice!(a);
                detach(py, || self.inner.apply_f32_in_place(d));
            }
            AnyMut::F64(mut a) => {
                let d = slice!(a);
                detach(py, || self.inner.apply_f64_in_place(d));
            }
            AnyMut::U8(mut a) => {
                let d = slice!(a);
                detach(py, || self.inner.apply_int_in_place(d, 3, None));
            }
            AnyMut::U16(mut a) => {
                let d = slice!(a);
                detach(py, || self.inner.apply_int_in_place(d, 3, None));
            }
        }
        Ok(())
    }

    /// `(..., 3)` data converted into `out` (the same shape and type, C-contiguous, writable,
    /// not overlapping the input).
    fn apply_into(&self, py: Python<'_>, rgb: AnyIn<'_>, out: AnyMut<'_>) -> PyResult<()> {
        macro_rules! run {
            ($a:expr, $b:expr, $f:expr) => {{
                let a = input(&$a, Some(3), "RGB")?;
                let mut b = $b;
                if b.as_array().shape() != a.shape() {
                    return Err(pyo3::exceptions::PyValueError::new_err(format!(
                        "out has shape {:?}, the input {:?}",
                        b.as_array().shape(),
                        a.shape()
                    )));
                }
                let d = b
                    .as_slice_mut()
                    .map_err(|_| pyo3::exceptions::PyValueError::new_err("out must be a C-contiguous array"))?;
                let f = $f;
                detach(py, || f(a.data(), d));
            }};
        }
        match (rgb, out) {
            (AnyIn::F32(a), AnyMut::F32(b)) => run!(a, b, |s: &[f32], d: &mut [f32]| self.inner.apply_f32(s, d)),
            (AnyIn::F64(a), AnyMut::F64(b)) => run!(a, b, |s: &[f64], d: &mut [f64]| self.inner.apply_f64(s, d)),
            (AnyIn::U8(a), AnyMut::U8(b)) => run!(a, b, |s: &[u8], d: &mut [u8]| {
                self.inner.apply_int(s, d, 3, None);
            }),
            (AnyIn::U16(a), AnyMut::U16(b)) => run!(a, b, |s: &[u16], d: &mut [u16]| {
                self.inner.apply_int(s, d, 3, None);
            }),
            _ => return Err(pyo3::exceptions::PyTypeError::new_err("out must have the input's dtype")),
        }
        Ok(())
    }
}

crate::arrays::dtype_enum! {
    /// A writable float32, float64, uint8 or uint16 array.
    pub(crate) enum AnyMut<'py> as PyReadwriteArrayDyn { F32(f32), F64(f64), U8(u8), U16(u16) } else "float32, float64, uint8 or uint16"
}

crate::arrays::dtype_enum! {
    /// A float32, float64, uint8 or uint16 array.
    pub(crate) enum AnyIn<'py> as PyReadonlyArrayDyn { F32(f32), F64(f64), U8(u8), U16(u16) } else "float32, float64, uint8 or uint16"
}

crate::arrays::dtype_enum! {
    /// A writable uint8 or uint16 image.
    pub(crate) enum IntImageMut<'py> as PyReadwriteArrayDyn { U8(u8), U16(u16) } else "uint8 or uint16"
}

crate::arrays::dtype_enum! {
    /// A uint8, uint16 or float32 image.
    pub(crate) enum ImageArray<'py> as PyReadonlyArrayDyn { U8(u8), U16(u16), F32(f32) } else "uint8, uint16 or float32"
}

/// Boolean mask `(...)`: any channel outside [−tolerance, 1 + tolerance].
#[pyfunction]
fn out_of_gamut<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArrayDyn<'py, f64>,
    tolerance: f64,
) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
    let a = input(&rgb, Some(3), "RGB")?;
    let out: Vec<bool> = detach(py, || {
        a.data().chunks_exact(3).map(|c| chromata::rgb::gamut::out_of_gamut([c[0], c[1], c[2]], tolerance)).collect()
    });
    output(py, out, a.lead(), None)
}

pub(crate) fn space_from(t: (String, [[f64; 2]; 3], [f64; 2], String)) -> PyResult<rgb::ColorSpace> {
    let transfer = Transfer::from_name(&t.3).map_err(to_py_err)?;
    rgb::ColorSpace::new(&t.0, t.1, t.2, transfer).map_err(to_py_err)
}

pub(crate) type SpaceArg = (String, [[f64; 2]; 3], [f64; 2], String);

/// Adds this domain's functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(color_space_names, m)?)?;
    m.add_function(wrap_pyfunction!(rgb_luminance, m)?)?;
    m.add_function(wrap_pyfunction!(code_value_range, m)?)?;
    m.add_function(wrap_pyfunction!(color_space, m)?)?;
    m.add_function(wrap_pyfunction!(make_color_space, m)?)?;
    m.add_function(wrap_pyfunction!(normalized_primary_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(transfer_name, m)?)?;
    m.add_function(wrap_pyfunction!(transfer_names, m)?)?;
    m.add_function(wrap_pyfunction!(curve, m)?)?;
    m.add_function(wrap_pyfunction!(count_in_rgb_cube, m)?)?;
    m.add_function(wrap_pyfunction!(gamma_function, m)?)?;
    m.add_function(wrap_pyfunction!(bt1886, m)?)?;
    m.add_function(wrap_pyfunction!(dicom_gsdf, m)?)?;
    m.add_function(wrap_pyfunction!(ootf, m)?)?;
    m.add_function(wrap_pyfunction!(primaries_whitepoint, m)?)?;
    m.add_function(wrap_pyfunction!(published_matrices, m)?)?;
    m.add_function(wrap_pyfunction!(out_of_gamut, m)?)?;
    m.add_class::<PyPipeline>()?;
    Ok(())
}
