//! Image files with their metadata, ICC profiles (`chromata::image`).
//! Conversion only: arrays in, the GIL released, the core called, arrays out.

use crate::arrays::{input, output, to_py_err};
use crate::detach;
use pyo3::prelude::*;

/// (samples, kind, (H, W, C), info) of an image file; kind is "u8", "u16", "f16" (bits as
/// uint16) or "f32".
#[pyfunction]
fn read_image<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
) -> PyResult<(Bound<'py, PyAny>, &'static str, Bound<'py, pyo3::types::PyDict>)> {
    use chromata::image::Pixels;
    let img = detach(py, || chromata::image::read_image(&path)).map_err(to_py_err)?;
    let shape = [img.height, img.width, img.channels];
    let (arr, kind): (Bound<'py, PyAny>, &str) = match img.pixels {
        Pixels::U8(v) => (output(py, v, &shape, None)?.into_any(), "u8"),
        Pixels::U16(v) => (output(py, v, &shape, None)?.into_any(), "u16"),
        Pixels::F16(v) => (output(py, v, &shape, None)?.into_any(), "f16"),
        Pixels::F32(v) => (output(py, v, &shape, None)?.into_any(), "f32"),
    };
    let info = pyo3::types::PyDict::new(py);
    info.set_item("format", img.format.name())?;
    info.set_item("icc_profile", img.meta.icc_profile.map(|b| pyo3::types::PyBytes::new(py, &b).unbind()))?;
    info.set_item("chromaticities", img.meta.chromaticities)?;
    info.set_item("adopted_neutral", img.meta.adopted_neutral)?;
    info.set_item("exif", img.meta.exif.map(|b| pyo3::types::PyBytes::new(py, &b).unbind()))?;
    info.set_item("xmp", img.meta.xmp.map(|b| pyo3::types::PyBytes::new(py, &b).unbind()))?;
    info.set_item("dpi", img.meta.dpi)?;
    info.set_item("gamma", img.meta.gamma)?;
    info.set_item("srgb_intent", img.meta.srgb_intent)?;
    Ok((arr, kind, info))
}

crate::arrays::dtype_enum! {
    /// A uint8, uint16 or float32 image.
    enum AnyImage<'py> as PyReadonlyArrayDyn { U8(u8), U16(u16), F32(f32) } else "uint8, uint16 or float32"
}

/// What a file records besides its samples, from Python (the keys of `read_image`'s info).
#[derive(FromPyObject, Default)]
#[pyo3(from_item_all)]
struct PyMetadata {
    icc_profile: Option<Vec<u8>>,
    chromaticities: Option<[[f64; 2]; 4]>,
    adopted_neutral: Option<[f64; 2]>,
    exif: Option<Vec<u8>>,
    xmp: Option<Vec<u8>>,
    dpi: Option<[f64; 2]>,
    gamma: Option<f64>,
    srgb_intent: Option<u8>,
}

/// Writes `(H, W, C)` samples; `half=True` stores uint16 bit patterns as half floats (EXR).
#[pyfunction]
#[pyo3(signature = (path, samples, half, meta, overwrite))]
fn write_image(
    py: Python<'_>,
    path: std::path::PathBuf,
    samples: AnyImage<'_>,
    half: bool,
    meta: PyMetadata,
    overwrite: bool,
) -> PyResult<()> {
    use chromata::image::{Metadata, Samples};
    let PyMetadata { icc_profile, chromaticities, adopted_neutral, exif, xmp, dpi, gamma, srgb_intent } = meta;
    let meta = Metadata { icc_profile, chromaticities, adopted_neutral, exif, xmp, dpi, gamma, srgb_intent };
    let dims = |shape: &[usize]| -> PyResult<(usize, usize, usize)> {
        match shape {
            [h, w] => Ok((*h, *w, 1)),
            [h, w, c] => Ok((*h, *w, *c)),
            _ => Err(pyo3::exceptions::PyValueError::new_err(format!(
                "an image must be (H, W) or (H, W, C), got shape {shape:?}"
            ))),
        }
    };
    // The samples are borrowed (C-contiguous arrays) and encoded straight into the file.
    macro_rules! write {
        ($a:expr, $wrap:expr) => {{
            let i = input(&$a, None, "image")?;
            let (h, w, c) = dims(i.shape())?;
            let samples = $wrap(i.data());
            detach(py, || chromata::image::write_samples(&path, w, h, c, samples, &meta, overwrite)).map_err(to_py_err)
        }};
    }
    match samples {
        AnyImage::U8(a) => write!(a, Samples::U8),
        AnyImage::U16(a) => {
            if half {
                write!(a, Samples::F16)
            } else {
                write!(a, Samples::U16)
            }
        }
        AnyImage::F32(a) => write!(a, Samples::F32),
    }
}

/// The standard ICC profile of a built-in space, or None.
#[pyfunction]
fn icc_profile_for<'py>(py: Python<'py>, space: &str) -> PyResult<Option<Bound<'py, pyo3::types::PyBytes>>> {
    Ok(chromata::image::icc::profile_for(space).map_err(to_py_err)?.map(|b| pyo3::types::PyBytes::new(py, &b)))
}

/// The built-in space an ICC profile describes, or None.
#[pyfunction]
fn icc_identify(icc: &[u8]) -> PyResult<Option<&'static str>> {
    chromata::image::icc::identify(icc).map_err(to_py_err)
}

/// Adds this domain's functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(icc_profile_for, m)?)?;
    m.add_function(wrap_pyfunction!(icc_identify, m)?)?;
    m.add_function(wrap_pyfunction!(read_image, m)?)?;
    m.add_function(wrap_pyfunction!(write_image, m)?)?;
    Ok(())
}
