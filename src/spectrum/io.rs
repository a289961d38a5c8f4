//! Reading and writing spectra as CSV.
//!
//! The format: the first column is the wavelength in nm, each further column
//! one spectrum. A header line (no cell of it a number, see [`is_header_row`])
//! is optional; lines starting with `#` are comments; blank lines are
//! skipped; cells may be padded with spaces. Files are read with
//! [`read_text_file`] (regular files only, size capped). Every fault is reported with the source name, line and
//! column:
//!
//! ```text
//! spectrum.csv line 12, column 1: wavelength 455 nm after 460 nm; wavelengths must increase
//! ```

use std::io::Write;
use std::path::Path;

use super::{MultiSpectrum, Spectrum};
use crate::error::{Error, Location, Result};

/// Parses CSV text holding one or more spectra; `source_name` names the
/// source in error messages (a file name, `<stdin>`).
///
/// Columns without a header are labelled `s1`, `s2`, ...
///
/// ```
/// use tristimulus::spectrum::io::parse_csv;
/// let s = parse_csv("nm,a,b\n400,0.1,0.2\n410,0.3,0.4\n", "inline")?;
/// assert_eq!(s.labels(), ["a", "b"]);
/// let err = parse_csv("400,0.1\n390,0.2\n", "bad.csv").unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "bad.csv line 2, column 1: wavelength 390 nm after 400 nm; wavelengths must increase"
/// );
/// # Ok::<(), tristimulus::Error>(())
/// ```
pub fn parse_csv(text: &str, source_name: &str) -> Result<MultiSpectrum> {
    let at = |line: u64, column: Option<usize>| Location {
        source_name: source_name.to_string(),
        line,
        column,
    };
    let fail = |line: u64, column: Option<usize>, message: String| Error::Csv {
        location: at(line, column),
        message,
    };
    // Line endings are made `\n` first (a lone `\r` ends a line too), so
    // that lines can be counted from byte offsets; the csv crate's own count
    // lags after `\r\n` (rust-csv issue #395) and blank lines.
    let text: std::borrow::Cow<str> = if text.contains('\r') {
        text.replace("\r\n", "\n").replace('\r', "\n").into()
    } else {
        text.into()
    };
    let newlines: Vec<usize> = text
        .bytes()
        .enumerate()
        .filter_map(|(i, b)| (b == b'\n').then_some(i))
        .collect();
    // The line a record starts on, from the byte offset the csv crate
    // reports, which can point at blank or comment lines skipped before it.
    let line_of = |mut byte: usize| {
        let bytes = text.as_bytes();
        while byte < bytes.len() {
            match bytes[byte] {
                b'\n' => byte += 1,
                b'#' => match text[byte..].find('\n') {
                    Some(end) => byte += end + 1,
                    None => break,
                },
                _ => break,
            }
        }
        newlines.partition_point(|&n| n < byte) as u64 + 1
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());

    let mut labels: Option<Vec<String>> = None;
    let mut width: Option<(usize, u64)> = None;
    let mut wavelengths: Vec<f64> = Vec::new();
    let mut wavelength_lines: Vec<u64> = Vec::new();
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut first_record = true;

    // One record reused for every line.
    let mut record = csv::StringRecord::new();
    loop {
        let more = reader.read_record(&mut record).map_err(|e| {
            let line = e
                .position()
                .map(|p| line_of(p.byte() as usize))
                .unwrap_or(0);
            fail(line, None, format!("unreadable CSV: {e}"))
        })?;
        if !more {
            break;
        }
        // The record's line from its byte offset: the csv crate's own line
        // count skips blank lines.
        let line = record
            .position()
            .map(|p| line_of(p.byte() as usize))
            .unwrap_or(0);
        // Blank lines, and comments indented with spaces, carry no data.
        if record.iter().all(|c| c.trim().is_empty())
            || record
                .get(0)
                .is_some_and(|c| c.trim_start().starts_with('#'))
        {
            continue;
        }
        if first_record {
            first_record = false;
            if is_header_row(record.iter()) {
                if record.len() < 2 {
                    return Err(fail(
                        line,
                        None,
                        "header has one column; expected wavelength and at least one value column"
                            .into(),
                    ));
                }
                labels = Some(
                    record
                        .iter()
                        .skip(1)
                        .map(|c| c.trim().to_string())
                        .collect(),
                );
                width = Some((record.len(), line));
                continue;
            }
            // Not a header, as some field is a number or no name: a first
            // cell that is not a number is a mistyped wavelength (`4OO,0.9`),
            // not a label.
            if let Some(cell) = record.get(0).map(str::trim).filter(|c| !is_number(c)) {
                let why = match record.iter().enumerate().find(|(_, c)| is_number(c)) {
                    Some((k, c)) => format!("column {} ({}) is a number", k + 1, c.trim()),
                    None => {
                        let (k, c) = record
                            .iter()
                            .enumerate()
                            .find(|(_, c)| !is_name(c))
                            .unwrap_or((0, cell));
                        format!("column {} ({:?}) is no name", k + 1, c.trim())
                    }
                };
                return Err(fail(
                    line,
                    Some(1),
                    format!(
                        "wavelength {cell:?} is not a number, and the line is no header \
                         since {why}; a header names every column"
                    ),
                ));
            }
        }
        match width {
            None => width = Some((record.len(), line)),
            Some((expected, since)) if record.len() != expected => {
                return Err(fail(
                    line,
                    None,
                    format!(
                        "{} field{}, expected {expected} as on line {since}",
                        record.len(),
                        if record.len() == 1 { "" } else { "s" }
                    ),
                ));
            }
            Some(_) => {}
        }
        if record.len() < 2 {
            return Err(fail(
                line,
                None,
                "one field; expected `wavelength,value[,value...]`".into(),
            ));
        }
        if columns.is_empty() {
            columns = vec![Vec::new(); record.len() - 1];
        }
        for (j, cell) in record.iter().enumerate() {
            let cell = cell.trim();
            let column = Some(j + 1);
            let what = if j == 0 { "wavelength" } else { "value" };
            let v: f64 = cell
                .parse()
                .map_err(|_| fail(line, column, format!("{what} {cell:?} is not a number")))?;
            if !v.is_finite() {
                return Err(fail(line, column, format!("{what} {cell} is not finite")));
            }
            if j == 0 {
                if v <= 0.0 {
                    return Err(fail(
                        line,
                        column,
                        format!("wavelength {cell} nm is not positive"),
                    ));
                }
                if let Some(&last) = wavelengths.last() {
                    if v == last {
                        let first_line = wavelength_lines[wavelength_lines.len() - 1];
                        return Err(fail(
                            line,
                            column,
                            format!(
                                "wavelength {v} nm repeats line {first_line}; each wavelength must appear once"
                            ),
                        ));
                    }
                    if v < last {
                        return Err(fail(
                            line,
                            column,
                            format!("wavelength {v} nm after {last} nm; wavelengths must increase"),
                        ));
                    }
                }
                wavelengths.push(v);
                wavelength_lines.push(line);
            } else {
                columns[j - 1].push(v);
            }
        }
    }
    if wavelengths.is_empty() {
        return Err(Error::EmptyInput {
            source_name: source_name.to_string(),
        });
    }
    let labels = labels.unwrap_or_else(|| (1..=columns.len()).map(|j| format!("s{j}")).collect());
    MultiSpectrum::new(wavelengths, columns, labels)
}

/// Whether a CSV row is a header: every field is a name, that is, holds a
/// letter and does not parse as a number (`wavelength_nm,D65`,
/// `"L*","a*","b*"`, `nm,3000K`). A row with a number in it is data, so that
/// a mistyped first row (`4OO,0.9`) is an error rather than a header that
/// silently drops a sample; and so is a row with a field of no letters at
/// all, or a hexadecimal number (`0x1p-1`), so that numbers written in a
/// form this reader does not take (`0,5;0,2`, tabs between values,
/// fullwidth commas, Arabic digits) are an error rather than a header.
/// [`parse_csv`] and the `tristim` commands that read CSV lines on stdin
/// recognise a header by this rule.
///
/// ```
/// use tristimulus::spectrum::io::is_header_row;
/// assert!(is_header_row(["nm", "D65"]));
/// assert!(is_header_row(["\"L*\"", " a*", "b*"]));
/// assert!(is_header_row(["nm", "3000K"]));
/// assert!(!is_header_row(["4OO", "0.9"]));
/// assert!(!is_header_row(["0.5;0.2;0.1"]));
/// assert!(!is_header_row(["\u{661}.\u{662}"]));
/// assert!(!is_header_row(["0x1p-1", "0x1p-2"]));
/// ```
pub fn is_header_row<'a>(fields: impl IntoIterator<Item = &'a str>) -> bool {
    fields.into_iter().all(|f| !is_number(f) && is_name(f))
}

/// Whether a header cell is a name: it holds a letter (not a digit of
/// another script) and is not a hexadecimal number (`0x...`) or a colour
/// (`#ff00zz`, well formed or not).
fn is_name(cell: &str) -> bool {
    let cell = cell.trim().trim_start_matches(['"', '\'']);
    if cell.starts_with('#') {
        return false;
    }
    let hexadecimal = cell
        .strip_prefix(['-', '+'])
        .unwrap_or(cell)
        .to_ascii_lowercase()
        .starts_with("0x");
    !hexadecimal && cell.chars().any(|c| c.is_alphabetic() && !c.is_numeric())
}

/// Whether a cell (spaces around it ignored) parses as a number, finite or not.
fn is_number(cell: &str) -> bool {
    cell.trim().parse::<f64>().is_ok()
}

/// Reads spectra from a CSV file; see [`parse_csv`] for the format. The file
/// is read with [`read_text_file`]: a regular file of at most
/// [`MAX_TEXT_FILE_BYTES`], UTF-8.
pub fn read_csv(path: impl AsRef<Path>) -> Result<MultiSpectrum> {
    let (text, name) = read_text(path.as_ref())?;
    parse_csv(&text, &name)
}

/// A file's text and its name for error messages.
fn read_text(path: &Path) -> Result<(String, String)> {
    Ok((read_text_file(path)?, path.display().to_string()))
}

/// The largest text file the library reads (a spectrum CSV or `.spd`, a
/// Mitsuba scene, an OBJ mesh): 256 MiB. The largest of these in practice is
/// a mesh, and an OBJ of 256 MiB holds some five million triangles; a file
/// beyond that is taken for a mistake (a log, an image, a disk dump) rather
/// than read whole into memory.
pub const MAX_TEXT_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Reads a text file whole, as the library reads every text input: only a
/// regular file (a directory, FIFO, socket or device such as `/dev/zero` is
/// refused before anything is read, so none can block or stream without
/// end), at most [`MAX_TEXT_FILE_BYTES`] (checked on the size the file
/// claims and again while reading, for a file that grows), UTF-8 (the error
/// names the first line that is not), with a leading UTF-8 byte-order mark
/// dropped.
///
/// # Errors
/// [`Error::Io`] naming the path: the file cannot be opened or read, is not
/// a regular file, is larger than the limit, or is not UTF-8.
///
/// ```
/// use tristimulus::spectrum::io::read_text_file;
/// let err = read_text_file("/dev/zero").unwrap_err();
/// assert_eq!(err.to_string(), "cannot read /dev/zero: not a regular file");
/// ```
pub fn read_text_file(path: impl AsRef<Path>) -> Result<String> {
    read_text_file_within(path.as_ref(), MAX_TEXT_FILE_BYTES)
}

/// [`read_text_file`] with the size limit `limit` (bytes).
fn read_text_file_within(path: &Path, limit: u64) -> Result<String> {
    use std::io::Read;
    let fail = |source: std::io::Error| Error::Io {
        action: "read",
        path: path.to_path_buf(),
        source,
    };
    let refuse =
        |kind: std::io::ErrorKind, message: String| fail(std::io::Error::new(kind, message));
    let not_regular = || {
        refuse(
            std::io::ErrorKind::InvalidInput,
            "not a regular file".to_string(),
        )
    };
    let too_large = |what: String| {
        refuse(
            std::io::ErrorKind::InvalidData,
            format!(
                "{what}, more than the limit of {} for a text input",
                byte_size(limit)
            ),
        )
    };
    // Checked before opening: opening a FIFO blocks until a writer comes.
    if !std::fs::metadata(path).map_err(fail)?.is_file() {
        return Err(not_regular());
    }
    let file = std::fs::File::open(path).map_err(fail)?;
    // Checked again on the handle: the path may have been replaced since.
    let meta = file.metadata().map_err(fail)?;
    if !meta.is_file() {
        return Err(not_regular());
    }
    if meta.len() > limit {
        return Err(too_large(format!("{} bytes", meta.len())));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1).read_to_end(&mut bytes).map_err(fail)?;
    if bytes.len() as u64 > limit {
        return Err(too_large("it grew while read".to_string()));
    }
    let mut text = String::from_utf8(bytes).map_err(|e| {
        let valid = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let line = bytes[..valid].iter().filter(|&&b| b == b'\n').count() + 1;
        refuse(
            std::io::ErrorKind::InvalidData,
            format!(
                "line {line} is not UTF-8 (byte 0x{:02x} at offset {valid}); save the file as UTF-8",
                bytes[valid]
            ),
        )
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// `bytes` in the largest binary unit that divides it (`256 MiB`), else in bytes.
fn byte_size(bytes: u64) -> String {
    for (unit, size) in [("GiB", 1u64 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)] {
        if bytes >= size && bytes % size == 0 {
            return format!("{} {unit}", bytes / size);
        }
    }
    format!("{bytes} bytes")
}

impl Spectrum {
    /// Reads a two-column CSV file (wavelength, value); errors when it holds
    /// more than one spectrum.
    pub fn from_csv(path: impl AsRef<Path>) -> Result<Spectrum> {
        let path = path.as_ref();
        let multi = read_csv(path)?;
        if multi.n_columns() != 1 {
            return Err(Error::DatasetShape {
                name: path.display().to_string(),
                columns: multi.n_columns(),
                message: "one spectrum was asked for".into(),
            });
        }
        multi.column(0)
    }
}

/// Parses a two-column whitespace-separated spectrum, the `.spd` format of
/// Mitsuba and pbrt: one "wavelength value" pair per line, wavelengths in nm
/// increasing, `#` starting a comment (anywhere on a line), blank lines
/// skipped. `source_name` names the source in error messages.
///
/// ```
/// use tristimulus::spectrum::io::parse_spd;
/// let s = parse_spd("# Au\n400 1.6\n500 0.97 # note\n", "Au.eta.spd")?;
/// assert_eq!(s.wavelengths(), [400.0, 500.0]);
/// let err = parse_spd("400 1.6\n500\n", "bad.spd").unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "bad.spd line 2: expected \"wavelength value\", found 1 field"
/// );
/// # Ok::<(), tristimulus::Error>(())
/// ```
pub fn parse_spd(text: &str, source_name: &str) -> Result<Spectrum> {
    let fail = |line: usize, column: Option<usize>, message: String| Error::Csv {
        location: Location {
            source_name: source_name.to_string(),
            line: line as u64,
            column,
        },
        message,
    };
    let (mut wavelengths, mut values) = (Vec::new(), Vec::new());
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("");
        let fields: Vec<&str> = line.split_whitespace().collect();
        if fields.is_empty() {
            continue;
        }
        if fields.len() != 2 {
            let n = fields.len();
            return Err(fail(
                i + 1,
                None,
                format!(
                    "expected \"wavelength value\", found {n} field{}",
                    if n == 1 { "" } else { "s" }
                ),
            ));
        }
        let mut pair = [0.0; 2];
        for (k, f) in fields.iter().enumerate() {
            pair[k] = match f.parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    return Err(fail(
                        i + 1,
                        Some(k + 1),
                        format!("{f:?} is not a finite number"),
                    ));
                }
            };
        }
        if let Some(&last) = wavelengths.last() {
            if pair[0] <= last {
                return Err(fail(
                    i + 1,
                    Some(1),
                    format!(
                        "wavelength {} nm after {last} nm; wavelengths must increase",
                        pair[0]
                    ),
                ));
            }
        }
        wavelengths.push(pair[0]);
        values.push(pair[1]);
    }
    if wavelengths.len() < 2 {
        return Err(Error::Csv {
            location: Location {
                source_name: source_name.to_string(),
                line: text.lines().count() as u64,
                column: None,
            },
            message: format!(
                "{} wavelength{} read; a spectrum needs at least 2",
                wavelengths.len(),
                if wavelengths.len() == 1 { "" } else { "s" }
            ),
        });
    }
    Spectrum::new(wavelengths, values)
}

/// Reads a `.spd` file; see [`parse_spd`] for the format.
pub fn read_spd(path: impl AsRef<Path>) -> Result<Spectrum> {
    let (text, name) = read_text(path.as_ref())?;
    parse_spd(&text, &name)
}

/// Formats `v` in the shortest form that parses back to the same `f64`,
/// switching to exponent notation for very small or large magnitudes.
pub fn format_f64(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Writes spectra as CSV: a header `wavelength_nm,<labels>`, then one line
/// per wavelength, numbers in shortest round-trip form.
pub fn write_csv(out: &mut impl Write, spectra: &MultiSpectrum) -> std::io::Result<()> {
    write!(out, "wavelength_nm")?;
    for label in spectra.labels() {
        write!(out, ",{}", csv_cell(label))?;
    }
    writeln!(out)?;
    for (i, w) in spectra.wavelengths().iter().enumerate() {
        write!(out, "{}", format_f64(*w))?;
        for j in 0..spectra.n_columns() {
            let v = spectra.values(j).map_or(f64::NAN, |c| c[i]);
            write!(out, ",{}", format_f64(v))?;
        }
        writeln!(out)?;
    }
    Ok(())
}

/// A label quoted when it holds a comma, quote or newline.
fn csv_cell(label: &str) -> String {
    if label.contains([',', '"', '\n']) {
        format!("\"{}\"", label.replace('"', "\"\""))
    } else {
        label.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_of_exactly_the_limit_is_read_and_one_byte_more_is_refused() {
        let dir = std::env::temp_dir().join(format!("tristim-io-{}-limit", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("ten.txt");
        std::fs::write(&path, "0123456789").unwrap();
        assert_eq!(read_text_file_within(&path, 10).unwrap(), "0123456789");
        let err = read_text_file_within(&path, 9).unwrap_err().to_string();
        assert!(
            err.ends_with("10 bytes, more than the limit of 9 bytes for a text input"),
            "{err}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn byte_sizes_are_named_in_the_largest_unit_that_divides_them() {
        assert_eq!(byte_size(MAX_TEXT_FILE_BYTES), "256 MiB");
        assert_eq!(byte_size(1 << 30), "1 GiB");
        assert_eq!(byte_size(1000), "1000 bytes");
    }
}
