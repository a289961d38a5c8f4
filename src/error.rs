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
            message: shorten_long_numbers(&message.into()),
        }
    }

    pub(crate) fn unsuitable(method: &'static str, message: impl Into<String>) -> Self {
        Error::UnsuitableData {
            method,
            message: shorten_long_numbers(&message.into()),
        }
    }
}

/// Digits in a number beyond which [`shorten_long_numbers`] rewrites it: more
/// than a `u64` has (20), so counts and sizes are left alone, while Rust's
/// plain `{}` of an f64 beyond about 1e21 or below about 1e-21 (which never
/// uses an exponent: 1e308 is 309 digits) is caught.
const LONG_NUMBER_DIGITS: usize = 21;

/// `text` with every decimal number of more than 21 digits written in the
/// shortest form that parses back to the same `f64`, in exponent notation
/// (`1e308`, `1e-300`): what Rust's `{}` gives for an f64 beyond about
/// ±1e21 or below ±1e-21 is exact but unreadable in a message. Numbers are
/// rewritten only where the rewrite parses to the same value, so no message
/// changes meaning.
///
/// ```
/// use tristimulus::error::shorten_long_numbers;
/// let text = format!("x = {} and y = {}, 12 samples", 1e300, -2.5e-30);
/// assert_eq!(shorten_long_numbers(&text), "x = 1e300 and y = -2.5e-30, 12 samples");
/// ```
pub fn shorten_long_numbers(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        let starts_number = bytes[i].is_ascii_digit()
            && (i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'.'));
        if !starts_number {
            // Copy one whole character.
            let width = text[i..].chars().next().map_or(1, char::len_utf8);
            out.push_str(&text[i..i + width]);
            i += width;
            continue;
        }
        let mut j = i;
        while j < bytes.len() && bytes[j].is_ascii_digit() {
            j += 1;
        }
        if j + 1 < bytes.len() && bytes[j] == b'.' && bytes[j + 1].is_ascii_digit() {
            j += 1;
            while j < bytes.len() && bytes[j].is_ascii_digit() {
                j += 1;
            }
        }
        let token = &text[i..j];
        let digits = token.bytes().filter(u8::is_ascii_digit).count();
        let followed_by_word =
            j < bytes.len() && (bytes[j].is_ascii_alphabetic() || bytes[j] == b'_');
        match token.parse::<f64>() {
            Ok(v) if digits > LONG_NUMBER_DIGITS && !followed_by_word && v.is_finite() => {
                out.push_str(&format!("{v:e}"));
            }
            _ => out.push_str(token),
        }
        i = j;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_are_shortened_and_nothing_else_changes() {
        for v in [1e300, 1.7976931348623157e308, 1e-300, 5e-324, 123456.789e20] {
            let text = format!("value {v} nm; ({v}, {})", -v);
            let want = format!("value {v:e} nm; ({v:e}, {:e})", -v);
            assert_eq!(shorten_long_numbers(&text), want, "{v:e}");
        }
        // Counts, sizes, ordinary numbers, identifiers and non-ASCII text
        // are left as they are.
        for text in [
            "21474836480 bytes, 18446744073709551615 paths",
            "0.30685281944005405 ± 2.05e-15 at 360–830 nm",
            "FL3.15, x1000000000000000000000000y, λ 555 nm",
            "1000000000000000000000000_nm",
        ] {
            assert_eq!(shorten_long_numbers(text), text);
        }
    }
}
