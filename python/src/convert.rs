//! numpy in and out: float64 vectors and matrices from any array-like, results as read-only
//! attributes holding numpy arrays, errors as `ValueError` with the CLI's message.

use crate::kernel::{Field, Outputs};
use numpy::{PyArrayDescrMethods, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyAttributeError, PyMemoryError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::{Mutex, OnceLock};

pub fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

pub fn memory_error(message: impl Into<String>) -> PyErr {
    PyMemoryError::new_err(message.into())
}

/// `obj` as a float64 numpy array, under the package's one dtype rule: float64 as it is;
/// other floats and integers converted; bool, complex, object, strings and anything else
/// refused with `TypeError` (a bool is not a joint value). Sequences go through
/// `numpy.asarray` first, so a list obeys the rule its array would.
pub fn float64_array<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyUntypedArray>> {
    let py = obj.py();
    let array = match obj.cast::<PyUntypedArray>() {
        Ok(a) => a.clone(),
        Err(_) => {
            let asarray = py.import("numpy")?.getattr("asarray")?;
            let a = asarray.call1((obj,)).map_err(|e| {
                if e.is_instance_of::<PyMemoryError>(py) {
                    e
                } else {
                    value_error(format!("{what}: not an array of numbers ({e})"))
                }
            })?;
            a.cast_into::<PyUntypedArray>().map_err(|_| PyTypeError::new_err(format!("{what}: not an array")))?
        }
    };
    let dtype = array.dtype();
    if !matches!(dtype.kind(), b'f' | b'i' | b'u') {
        return Err(PyTypeError::new_err(format!(
            "{what}: expected real numbers (float or integer), found an array of dtype {dtype}"
        )));
    }
    if dtype.is_equiv_to(&numpy::dtype::<f64>(py)) {
        return Ok(array);
    }
    array.call_method1("astype", ("float64",))?.cast_into::<PyUntypedArray>().map_err(Into::into)
}

/// Runs `f` on the values of a float64 vector (a numpy array read in place, or anything
/// [`vector`] takes), with the GIL held.
pub fn with_vector<R>(obj: &Bound<'_, PyAny>, what: &str, f: impl FnOnce(&[f64]) -> R) -> PyResult<R> {
    if let Ok(a) = obj.cast::<numpy::PyArray1<f64>>() {
        // SAFETY: the GIL is held for the whole of `f`, and `f` is Rust code that never calls
        // back into Python: nothing can write to the array meanwhile.
        if let Ok(slice) = unsafe { a.as_slice() } {
            return Ok(f(slice));
        }
    }
    Ok(f(&vector(obj, what)?))
}

/// A vector of numbers ([`float64_array`]'s rule), one-dimensional.
pub fn vector(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let array = float64_array(obj, what)?;
    if array.ndim() != 1 {
        return Err(value_error(format!("{what}: expected a one-dimensional array, found shape {:?}", array.shape())));
    }
    let a = array.cast::<numpy::PyArray1<f64>>().map_err(|e| value_error(format!("{what}: {e}")))?.readonly();
    copied(a.as_array().iter().copied(), a.len(), what)
}

/// `len` values into a new vector, or `MemoryError` when they do not fit in memory.
fn copied(values: impl Iterator<Item = f64>, len: usize, what: &str) -> PyResult<Vec<f64>> {
    let mut out = Vec::new();
    out.try_reserve_exact(len).map_err(|_| {
        memory_error(format!("{what}: {len} values ({:.1} GB) do not fit in memory", len as f64 * 8e-9))
    })?;
    out.extend(values);
    Ok(out)
}

/// `(rows, count)`: a matrix of numbers ([`float64_array`]'s rule) of `cols` columns, rows
/// stored one after the other. `MemoryError` where the copy does not fit in memory.
pub fn rows(obj: &Bound<'_, PyAny>, cols: usize, what: &str) -> PyResult<(Vec<f64>, usize)> {
    let array = float64_array(obj, what)?;
    let shape = array.shape().to_vec();
    if shape.len() != 2 || shape[1] != cols {
        return Err(value_error(format!("{what}: expected shape (N, {cols}), found {shape:?}")));
    }
    let a = array.cast::<numpy::PyArray2<f64>>().map_err(|e| value_error(format!("{what}: {e}")))?.readonly();
    let len = shape[0].checked_mul(cols).ok_or_else(|| memory_error(format!("{what}: too many values")))?;
    let data = match a.as_slice() {
        Ok(s) => copied(s.iter().copied(), len, what)?,
        Err(_) => copied(a.as_array().iter().copied(), len, what)?,
    };
    Ok((data, shape[0]))
}

/// One buffer as a numpy array of `shape`, numpy-owned (allocated by numpy and filled by a copy:
/// cheaper than handing numpy the Rust buffer behind a capsule, measured 0.25 against 0.7 µs).
pub fn array<'py>(py: Python<'py>, buffer: &[f64], shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    // SAFETY: the array is created uninitialised and every element is written before it is
    // handed to Python.
    let a = unsafe { numpy::PyArray::<f64, numpy::ndarray::IxDyn>::new(py, shape, false) };
    unsafe { a.as_slice_mut() }.map_err(|e| value_error(format!("internal: {e}")))?.copy_from_slice(buffer);
    Ok(a.into_any())
}

/// A buffer moved into numpy as an array of `shape` (no copy; numpy frees it through Rust).
pub fn owned_array<'py>(py: Python<'py>, buffer: Vec<f64>, shape: Vec<usize>) -> PyResult<Bound<'py, PyAny>> {
    let a = numpy::ndarray::ArrayD::from_shape_vec(numpy::ndarray::IxDyn(&shape), buffer)
        .map_err(|e| value_error(format!("internal: {e}")))?;
    Ok(numpy::IntoPyArray::into_pyarray(a, py).into_any())
}

/// A result: its fields are attributes holding numpy arrays (`s.M1`, `s.Jr`, ...), each made
/// from the Rust buffer on first access (so an evaluation costs the kinematics, not fourteen
/// array allocations) and the same array object afterwards.
#[pyclass(module = "cdts", name = "Result", frozen)]
pub struct Evaluation {
    fields: Vec<Field>,
    count: Option<usize>,
    storage: Storage,
    arrays: Vec<OnceLock<Py<PyAny>>>,
}

/// One configuration's fields in one buffer (copied into small numpy arrays on access), or a
/// batch's, one buffer per field (moved into numpy without a copy).
enum Storage {
    Packed(Vec<f64>),
    Fields(Mutex<Vec<Option<Vec<f64>>>>),
}

impl Evaluation {
    /// The outputs of one configuration, or of `count` (a leading axis).
    pub fn new(outputs: Outputs, count: Option<usize>) -> Self {
        let arrays = outputs.fields.iter().map(|_| OnceLock::new()).collect();
        let storage = match outputs.packed {
            true => Storage::Packed(outputs.buffers.into_iter().next().unwrap_or_default()),
            false => Storage::Fields(Mutex::new(outputs.buffers.into_iter().map(Some).collect())),
        };
        Evaluation { fields: outputs.fields, count, storage, arrays }
    }

    fn names(&self) -> Vec<&'static str> {
        self.fields.iter().map(|f| f.name).collect()
    }

    /// The batch size (`None` for one configuration) and the fields.
    pub fn layout(&self) -> (Option<usize>, &[Field]) {
        (self.count, &self.fields)
    }

    /// Every field as a numpy array (made now where not yet).
    pub fn all<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        (0..self.fields.len()).map(|i| self.get(py, i)).collect()
    }

    fn get<'py>(&self, py: Python<'py>, index: usize) -> PyResult<Bound<'py, PyAny>> {
        if let Some(a) = self.arrays[index].get() {
            return Ok(a.bind(py).clone());
        }
        let mut shape: Vec<usize> = self.count.into_iter().collect();
        shape.extend(self.fields[index].shape());
        let made = match &self.storage {
            Storage::Packed(data) => {
                let start: usize = self.fields[..index].iter().map(Field::len).sum();
                Some(array(py, &data[start..start + self.fields[index].len()], &shape)?)
            }
            // A batch's buffer is large: it moves into numpy (copying it would touch fresh pages).
            Storage::Fields(buffers) => match buffers.lock().ok().and_then(|mut b| b[index].take()) {
                Some(buffer) => Some(owned_array(py, buffer, shape)?),
                None => None,
            },
        };
        if let Some(made) = made {
            let _ = self.arrays[index].set(made.unbind());
        }
        self.arrays[index]
            .get()
            .map(|a| a.bind(py).clone())
            .ok_or_else(|| value_error("internal: a field was taken twice"))
    }
}

impl Evaluation {
    fn field<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        match self.fields.iter().position(|f| f.name == name) {
            Some(i) => self.get(py, i),
            None => Err(PyAttributeError::new_err(format!("no field {name:?} (fields: {})", self.names().join(", ")))),
        }
    }
}

/// One getter per field name (a getter is a slot lookup; `__getattr__` would run only after a
/// failed lookup, which costs more than the array), with the mapping methods, in one block.
macro_rules! evaluation_methods {
    ($($name:ident),*) => {
        #[pymethods]
        impl Evaluation {
            $(
                #[getter]
                #[allow(non_snake_case)]
                fn $name<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                    self.field(py, stringify!($name))
                }
            )*

            /// A field by name (`s["Mr"]`).
            fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
                self.field(py, name).map_err(|e| pyo3::exceptions::PyKeyError::new_err(e.to_string()))
            }

            /// The field names.
            fn keys(&self) -> Vec<&'static str> {
                self.names()
            }

            /// The fields as a dict of numpy arrays.
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
                let dict = PyDict::new(py);
                for (i, f) in self.fields.iter().enumerate() {
                    dict.set_item(f.name, self.get(py, i)?)?;
                }
                Ok(dict)
            }

            fn __repr__(&self) -> String {
                format!("cdts.Result({})", self.names().join(", "))
            }
        }
    };
}
evaluation_methods!(
    M1,
    M2,
    Mr,
    Ma,
    J1,
    J2,
    Jr,
    Ja,
    T1,
    T2,
    Tr,
    Ta,
    pointpair,
    pointpair_jacobian,
    J1_dot,
    J2_dot,
    Jr_dot,
    Ja_dot,
    pointpair_jacobian_dot,
    Jr_twist,
    Ja_twist
);
