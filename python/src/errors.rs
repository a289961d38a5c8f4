//! One error mapping: a library error becomes `ValueError` with the library's
//! message, prefixed by the Python function's name.

use pyo3::PyErr;
use pyo3::exceptions::PyValueError;

/// `ValueError("function: message")` for a library error.
pub fn value_error(function: &str, e: tristimulus::Error) -> PyErr {
    PyValueError::new_err(format!("{function}: {e}"))
}

/// `ValueError("function: message")` for a message of the bindings' own.
pub fn invalid(function: &str, message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{function}: {message}"))
}

/// Maps a library result into a Python one.
pub trait OrValueError<T> {
    /// The value, or `ValueError` naming `function`.
    fn or_value_error(self, function: &str) -> Result<T, PyErr>;
}

impl<T> OrValueError<T> for tristimulus::Result<T> {
    fn or_value_error(self, function: &str) -> Result<T, PyErr> {
        self.map_err(|e| value_error(function, e))
    }
}
