//! Argument conversion in one place: numpy arrays, lists and scalars in,
//! float64 numpy arrays out, with numpy's broadcasting of leading axes.
//!
//! Every function of the package takes its array arguments through
//! [`vectors`] (an array whose last axis holds `n` components, as
//! colour-science's `(..., 3)` and `(..., 2)`) or [`scalars`] (any shape),
//! and computes through [`map1`] / [`map2`] / [`map3`], which release the GIL
//! and split large arrays over rayon's threads. Nothing here holds state
//! between calls.

use numpy::{Element, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt, PyList, PyTuple};
use rayon::prelude::*;

/// Elements (vectors) per parallel task, and the least count worth splitting:
/// below it the cost of waking a second thread (about 5-10 µs) exceeds the work.
const CHUNK: usize = 8192;
const PARALLEL_FROM: usize = 32768;

/// An input array as contiguous f64: `lead` is its shape without the last
/// axis of `n` components (for [`scalars`], its whole shape and `n = 1`).
pub struct Vectors<'py> {
    data: Data<'py>,
    /// The leading shape (numpy's `shape[:-1]`).
    pub lead: Vec<usize>,
    /// Components per element.
    pub n: usize,
}

enum Data<'py> {
    Borrowed(numpy::PyReadonlyArrayDyn<'py, f64>),
    Owned(Vec<f64>),
}

impl Vectors<'_> {
    /// The values, element after element.
    pub fn as_slice(&self) -> &[f64] {
        match &self.data {
            // `vectors` only keeps a borrow when the array is C-contiguous.
            Data::Borrowed(a) => a.as_slice().unwrap_or(&[]),
            Data::Owned(v) => v,
        }
    }

    /// How many elements (vectors of `n`).
    pub fn count(&self) -> usize {
        self.lead.iter().product()
    }

    /// The one element of a single-element input (a white point, say).
    pub fn single(&self) -> Option<&[f64]> {
        (self.count() == 1).then(|| self.as_slice())
    }
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// A value that a numpy array of float64 can be read from, as contiguous
/// data: float64 arrays are borrowed when C-contiguous; float32 and other
/// numeric arrays, lists, tuples and scalars are converted.
fn contiguous<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<(Data<'py>, Vec<usize>)> {
    if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        let r = a.readonly();
        let shape = r.shape().to_vec();
        // `as_slice` also accepts Fortran order, which is not element after element.
        if r.is_c_contiguous() && r.as_slice().is_ok() {
            return Ok((Data::Borrowed(r), shape));
        }
        return Ok((Data::Owned(r.as_array().iter().copied().collect()), shape));
    }
    if let Ok(a) = obj.cast::<PyArrayDyn<f32>>() {
        let r = a.readonly();
        let shape = r.shape().to_vec();
        return Ok((
            Data::Owned(r.as_array().iter().map(|&v| v as f64).collect()),
            shape,
        ));
    }
    // A flat list or tuple of Python numbers: read directly, which saves
    // numpy's conversion (about 1 µs) on one colour per call.
    if let Ok(seq) = obj.cast::<PyList>() {
        if let Some(v) = flat_numbers(seq.iter()) {
            let n = v.len();
            return Ok((Data::Owned(v), vec![n]));
        }
    } else if let Ok(seq) = obj.cast::<PyTuple>() {
        if let Some(v) = flat_numbers(seq.iter()) {
            let n = v.len();
            return Ok((Data::Owned(v), vec![n]));
        }
    } else if obj.is_instance_of::<PyFloat>() || obj.is_instance_of::<PyInt>() {
        let v: f64 = obj.extract()?;
        return Ok((Data::Owned(vec![v]), vec![]));
    }
    let numpy = obj.py().import("numpy")?;
    let converted = numpy
        .call_method1("asarray", (obj, "float64"))
        .map_err(|e| {
            PyValueError::new_err(format!(
                "{name}: cannot be read as an array of numbers: {e}"
            ))
        })?;
    let a = converted.cast::<PyArrayDyn<f64>>().map_err(|_| {
        PyValueError::new_err(format!("{name}: cannot be read as an array of numbers"))
    })?;
    let r = a.readonly();
    let shape = r.shape().to_vec();
    Ok((Data::Owned(r.as_array().iter().copied().collect()), shape))
}

fn flat_numbers<'py>(items: impl Iterator<Item = Bound<'py, PyAny>>) -> Option<Vec<f64>> {
    let mut out = Vec::with_capacity(4);
    for item in items {
        if let Ok(f) = item.cast::<PyFloat>() {
            out.push(f.value());
        } else if item.is_instance_of::<PyInt>() {
            out.push(item.extract::<f64>().ok()?);
        } else {
            return None;
        }
    }
    Some(out)
}

/// `obj` as an array whose last axis holds `n` components (colour-science's
/// `(..., n)`); `name` is the argument's name, for messages.
pub fn vectors<'py>(obj: &Bound<'py, PyAny>, n: usize, name: &str) -> PyResult<Vectors<'py>> {
    let (data, mut shape) = contiguous(obj, name)?;
    match shape.last() {
        Some(&last) if last == n => {
            shape.pop();
            Ok(Vectors {
                data,
                lead: shape,
                n,
            })
        }
        _ => Err(PyValueError::new_err(format!(
            "{name}: expected an array whose last axis has {n} values, got shape {}",
            shape_text(&shape)
        ))),
    }
}

/// `obj` as an array of numbers of any shape (a scalar is shape `()`).
pub fn scalars<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Vectors<'py>> {
    let (data, shape) = contiguous(obj, name)?;
    Ok(Vectors {
        data,
        lead: shape,
        n: 1,
    })
}

/// numpy's broadcast of two leading shapes, or an error naming both.
pub fn broadcast(a: &[usize], b: &[usize], names: (&str, &str)) -> PyResult<Vec<usize>> {
    let len = a.len().max(b.len());
    let mut out = vec![0; len];
    for i in 0..len {
        let da = if i + a.len() >= len {
            a[i + a.len() - len]
        } else {
            1
        };
        let db = if i + b.len() >= len {
            b[i + b.len() - len]
        } else {
            1
        };
        out[i] = match (da, db) {
            (x, y) if x == y => x,
            (1, y) => y,
            (x, 1) => x,
            _ => {
                return Err(PyValueError::new_err(format!(
                    "{} of shape {} and {} of shape {} do not broadcast together",
                    names.0,
                    shape_text(a),
                    names.1,
                    shape_text(b)
                )));
            }
        };
    }
    Ok(out)
}

/// For each element of the broadcast shape `out`, the index of the element of
/// an input of leading shape `lead` that it reads.
fn source_index(lead: &[usize], out: &[usize]) -> impl Fn(usize) -> usize + Sync {
    let offset = out.len() - lead.len();
    // Strides of the input in elements, 0 along broadcast axes, per output axis.
    let mut strides = vec![0usize; out.len()];
    let mut stride = 1;
    for (i, &d) in lead.iter().enumerate().rev() {
        strides[i + offset] = if d == 1 { 0 } else { stride };
        stride *= d;
    }
    let out = out.to_vec();
    move |mut flat: usize| {
        let mut index = 0;
        for axis in (0..out.len()).rev() {
            index += (flat % out[axis]) * strides[axis];
            flat /= out[axis];
        }
        index
    }
}

/// `ValueError("function: message (at index [i, j])")` for a library error
/// at element `flat` (in C order) of an array of leading shape `lead`.
pub fn at_element(function: &str, lead: &[usize], flat: usize, e: &tristimulus::Error) -> PyErr {
    if lead.is_empty() {
        return crate::errors::invalid(function, e);
    }
    let mut index = vec![0; lead.len()];
    let mut rest = flat;
    for axis in (0..lead.len()).rev() {
        index[axis] = rest % lead[axis];
        rest /= lead[axis];
    }
    let text = index
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(", ");
    PyValueError::new_err(format!(
        "{function}: {} (at index [{text}])",
        tristimulus::error::shorten_long_numbers(&e.to_string())
    ))
}

/// The result type of the per-element kernels.
pub type Kernel = tristimulus::Result<()>;

/// Runs `kernel(i, out_chunk)` over `count` elements of `m` outputs each,
/// in parallel for large counts; returns the first error by index.
fn run(
    count: usize,
    m: usize,
    out: &mut [f64],
    kernel: &(dyn Fn(usize, &mut [f64]) -> Kernel + Sync),
) -> Result<(), (usize, tristimulus::Error)> {
    let body = |start: usize, chunk: &mut [f64]| -> Result<(), (usize, tristimulus::Error)> {
        if m == 0 {
            return Ok(());
        }
        for (k, o) in chunk.chunks_exact_mut(m).enumerate() {
            kernel(start + k, o).map_err(|e| (start + k, e))?;
        }
        Ok(())
    };
    if count >= PARALLEL_FROM && m > 0 {
        let errors: Vec<(usize, tristimulus::Error)> = out
            .par_chunks_mut(CHUNK * m)
            .enumerate()
            .filter_map(|(c, chunk)| body(c * CHUNK, chunk).err())
            .collect();
        match errors.into_iter().min_by_key(|(i, _)| *i) {
            Some(e) => Err(e),
            None => Ok(()),
        }
    } else {
        body(0, out)
    }
}

/// A new float64 array of shape `lead + [m]` (or `lead` when `m` is `None`),
/// filled by `fill` with the GIL released.
pub fn new_array<'py>(
    py: Python<'py>,
    lead: &[usize],
    m: Option<usize>,
    fill: impl FnOnce(&mut [f64]) -> PyResult<()> + Send,
) -> PyResult<Bound<'py, PyAny>> {
    let mut shape = lead.to_vec();
    if let Some(m) = m {
        shape.push(m);
    }
    // SAFETY: the array is new and C-contiguous, nothing else refers to it
    // until it is returned, and `fill` writes every element (the kernels
    // write all `m` outputs of each element, or the array is dropped on error).
    let array = unsafe { PyArrayDyn::<f64>::new(py, shape.as_slice(), false) };
    {
        let slice = unsafe { array.as_slice_mut() }
            .map_err(|e| PyValueError::new_err(format!("internal: {e}")))?;
        py.detach(|| fill(slice))?;
    }
    Ok(array.into_any())
}

/// Float output for a scalar result: a Python float for shape `()`,
/// otherwise the array (colour-science returns `numpy.float64` there).
fn finish<'py>(
    array: Bound<'py, PyAny>,
    lead: &[usize],
    m: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    if lead.is_empty() && m.is_none() {
        let v: f64 = array.call_method0("item")?.extract()?;
        return Ok(PyFloat::new(array.py(), v).into_any());
    }
    Ok(array)
}

/// `out[i] = kernel(a[i])` over every element of `a`: `m` outputs per element
/// (`None`: one, without a trailing axis).
pub fn map1<'py>(
    py: Python<'py>,
    function: &str,
    a: &Vectors<'py>,
    m: Option<usize>,
    kernel: impl Fn(&[f64], &mut [f64]) -> Kernel + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    let n = a.n;
    let data = a.as_slice();
    let count = a.count();
    let lead = a.lead.clone();
    let array = new_array(py, &lead, m, |out| {
        run(count, m.unwrap_or(1), out, &|i, o| {
            kernel(&data[i * n..(i + 1) * n], o)
        })
        .map_err(|(i, e)| at_element(function, &lead, i, &e))
    })?;
    finish(array, &a.lead, m)
}

/// One broadcast input of [`map_n`]: its data, components per element, and
/// the map from an output element to the input element it reads.
type Source<'a> = (&'a [f64], usize, Box<dyn Fn(usize) -> usize + Sync + 'a>);

/// `out[i] = kernel(&[a[i], b[i], ...])` over inputs broadcast together:
/// each input is `(vectors, argument name)`.
pub fn map_n<'py>(
    py: Python<'py>,
    function: &str,
    inputs: &[(&Vectors<'py>, &str)],
    m: Option<usize>,
    kernel: impl Fn(&[&[f64]], &mut [f64]) -> Kernel + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    let mut lead: Vec<usize> = Vec::new();
    let mut name = String::new();
    for (k, (v, n)) in inputs.iter().enumerate() {
        if k == 0 {
            lead = v.lead.clone();
            name = n.to_string();
        } else {
            lead = broadcast(&lead, &v.lead, (&name, n))?;
            name = format!("{name} and {n}");
        }
    }
    let sources: Vec<Source<'_>> = inputs
        .iter()
        .map(|(v, _)| {
            let index: Box<dyn Fn(usize) -> usize + Sync + '_> = if v.count() == 1 {
                Box::new(|_| 0)
            } else if v.lead == lead {
                Box::new(|i| i)
            } else {
                Box::new(source_index(&v.lead, &lead))
            };
            (v.as_slice(), v.n, index)
        })
        .collect();
    let count: usize = lead.iter().product();
    let array = new_array(py, &lead, m, |out| {
        run(count, m.unwrap_or(1), out, &|i, o| {
            let mut args: [&[f64]; 8] = [&[]; 8];
            for (k, (data, n, index)) in sources.iter().enumerate() {
                let j = index(i);
                args[k] = &data[j * n..(j + 1) * n];
            }
            kernel(&args[..sources.len()], o)
        })
        .map_err(|(i, e)| at_element(function, &lead, i, &e))
    })?;
    finish(array, &lead, m)
}

/// A float64 array from a vector of values and its shape.
pub fn from_vec<'py, T: Element>(
    py: Python<'py>,
    values: Vec<T>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    let array = numpy::PyArray1::from_vec(py, values);
    Ok(array.reshape(shape)?.into_any())
}

/// A flat slice of f64 seen as consecutive triples (for the library's bulk
/// kernels, which take `&[[f64; 3]]`).
pub fn as_triples(values: &[f64]) -> &[[f64; 3]] {
    assert!(values.len() % 3 == 0);
    // SAFETY: [f64; 3] has the size of three f64 and the alignment of one.
    unsafe { std::slice::from_raw_parts(values.as_ptr().cast(), values.len() / 3) }
}

/// The same for a mutable output slice.
pub fn as_triples_mut(values: &mut [f64]) -> &mut [[f64; 3]] {
    assert!(values.len() % 3 == 0);
    // SAFETY: as in `as_triples`; the borrow is exclusive.
    unsafe { std::slice::from_raw_parts_mut(values.as_mut_ptr().cast(), values.len() / 3) }
}
