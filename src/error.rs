//! The one error type of the library: bad input and methods that cannot answer.
//!
//! Messages are lowercase, name the culprit and where it is, and say what was
//! expected, e.g. `spectrum.csv line 12, column 1: wavelength 455 nm after
//! 460 nm; wavelengths must increase`.

use std::fmt;
use std::path::PathBuf;

/// Where in a text source (a file, stdin, a string) something went wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file name, `<stdin>`, or another name the caller gave the source.
    pub source_name: String,
    /// The 1-based line number.
    pub line: u64,
    /// The 1-based column (field) number, when the fault lies in one field.
    pub column: Option<usize>,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} line {}", self.source_name, self.line)?;
        if let Some(column) = self.column {
            write!(f, ", column {column}")?;
        }
        Ok(())
    }
}

/// Everything that can go wrong in tristimulus.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A malformed line or field in a CSV source.
    #[error("{location}: {message}")]
    Csv {
        /// Where the fault is.
        location: Location,
        /// What is wrong and what was expected.
        message: String,
    },
    /// A source that holds no data rows at all.
    #[error("{source_name}: no data rows; expected lines of `wavelength,value[,value...]`")]
    EmptyInput {
        /// The file name or `<stdin>`.
        source_name: String,
    },
    /// A file that could not be read or written.
    #[error("cannot {action} {}: {source}", path.display())]
    Io {
        /// `read` or `write`.
        action: &'static str,
        /// The path concerned.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// A dataset name that matches no dataset.
    #[error("unknown dataset {name:?}{hint}; `tristim spectrum list` lists the names")]
    UnknownDataset {
        /// The name asked for.
        name: String,
        /// A ` (did you mean ...?)` suggestion, or empty.
        hint: String,
    },
    /// A dataset of several columns asked for as a single spectrum, or the reverse.
    #[error("dataset {name:?} has {columns} columns; {message}")]
    DatasetShape {
        /// The dataset's name.
        name: String,
        /// How many spectra it holds.
        columns: usize,
        /// What to do instead.
        message: String,
    },
    /// A parameter that is NaN, infinite, or otherwise not allowed.
    #[error("invalid {what}: {message}")]
    InvalidArgument {
        /// The parameter, e.g. `temperature` or `wavelength`.
        what: &'static str,
        /// Its value and what was expected.
        message: String,
    },
    /// Sampled data unsuitable for a method (too few samples, irregular spacing).
    #[error("{method}: {message}")]
    UnsuitableData {
        /// The method, e.g. `Sprague interpolation`.
        method: &'static str,
        /// What is wrong with the data.
        message: String,
    },
    /// An input outside the domain on which a published method is defined.
    #[error("{what} {value} is outside the domain [{min}, {max}] of {method}")]
    OutOfDomain {
        /// The input, e.g. `CCT (K)`.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The least value the method accepts.
        min: f64,
        /// The greatest value the method accepts.
        max: f64,
        /// The method, with its source.
        method: &'static str,
    },
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub(crate) fn invalid(what: &'static str, message: impl Into<String>) -> Self {
        Error::InvalidArgument {
            what,
            message: message.into(),
        }
    }

    pub(crate) fn unsuitable(method: &'static str, message: impl Into<String>) -> Self {
        Error::UnsuitableData {
            method,
            message: message.into(),
        }
    }
}
