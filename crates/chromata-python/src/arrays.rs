//! NumPy arrays in and out. An input is used in place when it is C-contiguous; any other layout
//! (Fortran order, strided views) is first copied into C order — rust-numpy's `as_slice` would
//! accept a Fortran array and silently scramble a `(..., 3)` layout.

use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;
use std::borrow::Cow;

/// An input array's data in C order, with its shape.
pub struct Input<'a, T: Clone = f64> {
    data: Cow<'a, [T]>,
    shape: Vec<usize>,
}

impl<T: Clone> Input<'_, T> {
    pub fn data(&self) -> &[T] {
        &self.data
    }
    pub fn shape(&self) -> &[usize] {
        &self.shape
    }
    /// The leading shape (all but the last axis).
    pub fn lead(&self) -> &[usize] {
        &self.shape[..self.shape.len().saturating_sub(1)]
    }
}

/// An error unless two inputs have one shape (the Python side broadcasts them).
pub fn same_shape(a: &Input<'_, f64>, b: &Input<'_, f64>, what: &str) -> PyResult<()> {
    if a.shape() == b.shape() {
        Ok(())
    } else {
        Err(pyo3::exceptions::PyValueError::new_err(format!(
            "{what} must have the same shape, got {:?} and {:?}",
            a.shape(),
            b.shape()
        )))
    }
}

/// A spectrum as the Python side passes it: (wavelengths, values flattened, interpolation name).
pub type SpectrumParts = (Vec<f64>, Vec<f64>, String);

/// A core Spectrum with batch shape `shape` (`[]` for one) from its parts.
pub fn spectrum(
    wavelengths: Vec<f64>,
    values: Vec<f64>,
    shape: Vec<usize>,
    interpolation: &str,
) -> PyResult<chromata::Spectrum> {
    let method = chromata::spectral::interpolation::Interpolation::from_name(interpolation).map_err(to_py_err)?;
    Ok(chromata::Spectrum::new(wavelengths, values, shape).map_err(to_py_err)?.with_interpolation(method))
}

/// One spectrum from its parts, when given (an illuminant, a luminous efficiency function).
pub fn single_spectrum(parts: Option<SpectrumParts>) -> PyResult<Option<chromata::Spectrum>> {
    parts.map(|(w, v, m)| spectrum(w, v, vec![], &m)).transpose()
}

/// Borrows (C-contiguous) or copies (any other layout) an array, checking that its last axis has
/// `last` elements when given.
pub fn input<'a, T: numpy::Element + Copy>(
    a: &'a PyReadonlyArrayDyn<'_, T>,
    last: Option<usize>,
    what: &str,
) -> PyResult<Input<'a, T>> {
    let shape = a.shape().to_vec();
    if let Some(k) = last {
        if shape.last() != Some(&k) {
            return Err(PyValueError::new_err(format!(
                "{what} must have shape (..., {k}) with the components on the last axis, got shape {}",
                shape_str(&shape)
            )));
        }
    }
    let data = if a.is_c_contiguous() {
        Cow::Borrowed(a.as_slice().map_err(|e| PyValueError::new_err(e.to_string()))?)
    } else {
        Cow::Owned(c_order(a.as_array()))
    };
    Ok(Input { data, shape })
}

/// A view's elements in C order. Iterating a view of dynamic dimension costs about 15 ns an
/// element (a (10⁵, 2) column slice: 3.0 ms); the view with its dimension fixed, up to four
/// axes, iterates at memory speed.
fn c_order<T: Copy>(view: numpy::ndarray::ArrayViewD<'_, T>) -> Vec<T> {
    use numpy::ndarray::{Ix1, Ix2, Ix3, Ix4};
    fn fixed<T: Copy, D: numpy::ndarray::Dimension>(view: &numpy::ndarray::ArrayViewD<'_, T>) -> Option<Vec<T>> {
        Some(view.view().into_dimensionality::<D>().ok()?.iter().copied().collect())
    }
    let copied = match view.ndim() {
        1 => fixed::<T, Ix1>(&view),
        2 => fixed::<T, Ix2>(&view),
        3 => fixed::<T, Ix3>(&view),
        4 => fixed::<T, Ix4>(&view),
        _ => None,
    };
    copied.unwrap_or_else(|| view.iter().copied().collect())
}

fn shape_str(shape: &[usize]) -> String {
    match shape.len() {
        1 => format!("({},)", shape[0]),
        _ => format!("({})", shape.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", ")),
    }
}

/// A new array of shape `lead + [last]` (or `lead` when `last` is None) from `data`.
pub fn output<'py, T: numpy::Element>(
    py: Python<'py>,
    data: Vec<T>,
    lead: &[usize],
    last: Option<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let mut shape = lead.to_vec();
    if let Some(k) = last {
        shape.push(k);
    }
    PyArray1::from_vec(py, data).reshape(shape)
}

/// An enum of NumPy arrays of a few element types, extracted by looking at the array's dtype
/// once — not by trying each variant in turn, which (as `#[derive(FromPyObject)]` does) builds
/// and formats an error per failed variant: microseconds on every small call.
macro_rules! dtype_enum {
    ($(#[$doc:meta])* $vis:vis enum $name:ident<$py:lifetime> as $array:ident { $($variant:ident($t:ty)),+ $(,)? } else $expected:literal) => {
        $(#[$doc])*
        $vis enum $name<$py> {
            $($variant(numpy::$array<$py, $t>),)+
        }

        impl<'a, $py> pyo3::conversion::FromPyObject<'a, $py> for $name<$py> {
            type Error = pyo3::PyErr;

            fn extract(obj: pyo3::Borrowed<'a, $py, pyo3::PyAny>) -> pyo3::PyResult<Self> {
                use numpy::{PyArrayDescrMethods, PyUntypedArray, PyUntypedArrayMethods};
                let py = obj.py();
                if let Ok(array) = obj.cast::<PyUntypedArray>() {
                    let dtype = array.dtype();
                    $(
                        if dtype.is_equiv_to(&numpy::dtype::<$t>(py)) {
                            return Ok($name::$variant(obj.extract()?));
                        }
                    )+
                }
                Err(pyo3::exceptions::PyTypeError::new_err(concat!("expected a NumPy array of ", $expected)))
            }
        }
    };
}
pub(crate) use dtype_enum;

dtype_enum! {
    /// A float32 or float64 array from Python (the Python layer converts other dtypes).
    pub enum FloatArray<'py> as PyReadonlyArrayDyn { F32(f32), F64(f64) } else "float32 or float64"
}

/// The core's errors as Python exceptions: the operating system's refusals as the matching
/// OSError subclass (FileNotFoundError, FileExistsError, PermissionError, …), everything else as
/// ValueError with the core's message.
pub fn to_py_err(e: chromata::Error) -> PyErr {
    use pyo3::exceptions::{PyFileExistsError, PyIsADirectoryError, PyPermissionError};
    use std::io::ErrorKind;
    let msg = e.to_string();
    match &e {
        chromata::Error::Io { kind, .. } => match kind {
            ErrorKind::NotFound => PyFileNotFoundError::new_err(msg),
            ErrorKind::AlreadyExists => PyFileExistsError::new_err(msg),
            ErrorKind::PermissionDenied => PyPermissionError::new_err(msg),
            ErrorKind::IsADirectory => PyIsADirectoryError::new_err(msg),
            _ => PyOSError::new_err(msg),
        },
        chromata::Error::OutOfMemory { .. } => pyo3::exceptions::PyMemoryError::new_err(msg),
        _ => PyValueError::new_err(msg),
    }
}
