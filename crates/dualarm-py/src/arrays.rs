//! Small fixed-size vectors in and out of Python: numpy arrays (float64,
//! read without a copy) or any sequence of numbers.

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// `N` finite numbers from `obj` (a float64 numpy array or a sequence); the
/// error names the argument `name`.
pub fn fixed<const N: usize>(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; N]> {
    let mut out = [0.0; N];
    if let Ok(a) = obj.extract::<PyReadonlyArray1<'_, f64>>() {
        if a.len() != N {
            return Err(pyo3::exceptions::PyValueError::new_err(format!("{name}: expected {N} values, got {}", a.len())));
        }
        match a.as_slice() {
            Ok(s) => out.copy_from_slice(s),
            Err(_) => {
                for (k, v) in a.as_array().iter().enumerate() {
                    out[k] = *v;
                }
            }
        }
    } else {
        let v: Vec<f64> =
            obj.extract().map_err(|_| pyo3::exceptions::PyTypeError::new_err(format!("{name}: expected {N} numbers (a sequence or a float64 array)")))?;
        if v.len() != N {
            return Err(pyo3::exceptions::PyValueError::new_err(format!("{name}: expected {N} values, got {}", v.len())));
        }
        out.copy_from_slice(&v);
    }
    if let Some(k) = out.iter().position(|v| !v.is_finite()) {
        return Err(pyo3::exceptions::PyValueError::new_err(format!("{name}[{k}] = {}: expected a finite number", out[k])));
    }
    Ok(out)
}

/// A new 1-D float64 array holding `v`.
pub fn array<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// Writes `v` into the float64 array `out` (of `v.len()` values), or a new array when None.
pub fn write_out<'py>(py: Python<'py>, v: &[f64], out: Option<Bound<'py, PyAny>>) -> PyResult<Bound<'py, PyArray1<f64>>> {
    match out {
        None => Ok(array(py, v)),
        Some(any) => {
            let a = any.cast_into::<PyArray1<f64>>().map_err(|e| {
                let got = e.into_inner();
                let dtype = got.getattr("dtype").map(|d| d.to_string()).unwrap_or_else(|_| got.get_type().to_string());
                pyo3::exceptions::PyValueError::new_err(format!("out: expected a 1-D float64 numpy array of {} values (got {dtype})", v.len()))
            })?;
            {
                let mut w = a.try_readwrite().map_err(|e| pyo3::exceptions::PyValueError::new_err(format!("out: {e}")))?;
                let s = w.as_slice_mut().map_err(|_| pyo3::exceptions::PyValueError::new_err("out: expected a contiguous float64 array"))?;
                if s.len() != v.len() {
                    return Err(pyo3::exceptions::PyValueError::new_err(format!("out: expected {} values, got {}", v.len(), s.len())));
                }
                s.copy_from_slice(v);
            }
            Ok(a)
        }
    }
}
