//! Reading input: `NAME|FILE` arguments, small argument forms, and the one
//! bounded reader of stdin lines every stdin command goes through.

use std::fmt;
use std::io::{BufRead, Read};

use tristimulus::models::hex;
use tristimulus::spectrum::io::{is_header_row, read_csv};
use tristimulus::spectrum::{MultiSpectrum, SpectralShape};

use crate::CliError;

/// Spectra from a CSV file if `arg` names one, else the built-in dataset of
/// that name. A path that exists is read as a file (the library refuses one
/// that is not a regular file, such as `/dev/zero`, by name), except a
/// directory that shares its name with a dataset.
pub fn spectra(arg: &str) -> Result<(String, MultiSpectrum), CliError> {
    if is_file_argument(arg) {
        let spectra = read_csv(arg)?;
        // One sample is no spectrum: every method would take it for a flat
        // one (constant extrapolation) or fail with its own complaint.
        if let [w] = spectra.wavelengths() {
            return Err(CliError::Data(format!(
                "{arg}: one sample (at {} nm); a spectrum needs at least two wavelengths",
                tristimulus::spectrum::io::format_f64(*w)
            )));
        }
        return Ok((arg.to_string(), spectra));
    }
    match MultiSpectrum::named(arg) {
        Ok(s) => Ok((arg.to_string(), s)),
        Err(e) if looks_like_path(arg) => Err(CliError::Usage(format!(
            "no file {arg:?} (and no dataset of that name: {e})"
        ))),
        Err(e) => Err(e.into()),
    }
}

/// Whether a `NAME|FILE` argument names a file: see [`spectra`]. A
/// symbolic link that leads nowhere (dangling, or a loop) names a file too,
/// which the reader then refuses as such.
pub fn is_file_argument(arg: &str) -> bool {
    match std::fs::metadata(arg) {
        Ok(m) => !m.is_dir() || MultiSpectrum::named(arg).is_err(),
        Err(_) => std::fs::symlink_metadata(arg).is_ok_and(|m| m.file_type().is_symlink()),
    }
}

/// Maps a library error about the spectra of `source` to the CLI's: bad
/// data (exit 1) when `source` is a file, whose content is at fault; as the
/// library classes it when it is a built-in dataset (which fails only with
/// the options chosen).
pub fn from_source(source: &str) -> impl Fn(tristimulus::Error) -> CliError + '_ {
    move |e| {
        if is_file_argument(source) {
            CliError::Data(format!("{source}: {e}"))
        } else {
            CliError::Library(e)
        }
    }
}

fn looks_like_path(arg: &str) -> bool {
    arg.contains(std::path::MAIN_SEPARATOR) || arg.ends_with(".csv") || arg.ends_with(".txt")
}

/// Attributes a library error to the flag whose value caused it: a usage
/// error `{flag} {value}: {error}`.
pub fn flag(name: &str, value: impl fmt::Display) -> impl FnOnce(tristimulus::Error) -> CliError {
    let prefix = format!("{name} {value}");
    move |e| CliError::Usage(format!("{prefix}: {e}"))
}

/// Parses `START,END,STEP` (nm) into a shape.
pub fn shape(arg: &str, what: &str) -> Result<SpectralShape, CliError> {
    let parts = numbers(arg, what)?;
    match parts[..] {
        [start, end, step] => SpectralShape::new(start, end, step)
            .map_err(|e| CliError::Usage(format!("{what} {arg:?}: {e}"))),
        _ => Err(CliError::Usage(format!(
            "{what} {arg:?}: expected START,END,STEP in nm, e.g. 360,830,1"
        ))),
    }
}

/// Parses comma-separated numbers, naming `what` on failure.
pub fn numbers(arg: &str, what: &str) -> Result<Vec<f64>, CliError> {
    arg.split(',')
        .map(|p| {
            let p = p.trim();
            p.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    CliError::Usage(format!("{what} {arg:?}: {p:?} is not a finite number"))
                })
        })
        .collect()
}

/// Where a value came from, for its errors: the command's arguments (a
/// usage error, exit 2) or a line of stdin (a data error, exit 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum At {
    /// The values given as arguments.
    Arguments,
    /// The 1-based line of stdin.
    Stdin(u64),
}

impl fmt::Display for At {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            At::Arguments => write!(f, "arguments"),
            At::Stdin(line) => write!(f, "<stdin> line {line}"),
        }
    }
}

impl At {
    /// `{self}: {message}`, of the kind the source calls for.
    pub fn error(self, message: impl fmt::Display) -> CliError {
        self.error_text(format!("{self}: {message}"))
    }

    /// `{self}, field {field}: {message}` (`field` 1-based).
    pub fn field_error(self, field: usize, message: impl fmt::Display) -> CliError {
        self.error_text(format!("{self}, field {field}: {message}"))
    }

    fn error_text(self, text: String) -> CliError {
        match self {
            At::Arguments => CliError::Usage(text),
            At::Stdin(_) => CliError::Data(text),
        }
    }
}

/// The longest stdin line the line commands take, in bytes (newline
/// excluded): 64 KiB. Their lines hold a few numbers (six at most, for
/// `delta-e`), some tens of bytes; the limit bounds the memory a line can
/// take, so that input without newlines (`< /dev/zero`) ends in an error
/// after 64 KiB instead of growing a buffer until allocation fails.
pub const MAX_LINE_BYTES: usize = 64 * 1024;

/// Stdin read a line at a time with a cap on the line's length: the one
/// reader of every command that reads stdin. It numbers the lines from 1,
/// drops the line ending (`\n` or `\r\n`) and a UTF-8 byte-order mark at the
/// start of the stream, and never holds more than `max` bytes of a line.
pub struct Lines<R> {
    input: R,
    max: usize,
    line: u64,
    buffer: Vec<u8>,
}

impl<R: BufRead> Lines<R> {
    /// Lines of `input` of at most `max` bytes each.
    pub fn new(input: R, max: usize) -> Self {
        Lines {
            input,
            max,
            line: 0,
            buffer: Vec::new(),
        }
    }

    /// The next line's number and bytes, or `None` at the end of input.
    ///
    /// # Errors
    /// A data error naming the line when reading fails or the line is longer
    /// than the limit (nothing past the limit is read).
    pub fn next_bytes(&mut self) -> Result<Option<(u64, &[u8])>, CliError> {
        self.buffer.clear();
        let at = At::Stdin(self.line + 1);
        // Two bytes past the limit tell a line of exactly `max` bytes and
        // its `\r\n` from a longer one.
        let limit = self.max as u64 + 2;
        let n = (&mut self.input)
            .take(limit)
            .read_until(b'\n', &mut self.buffer)
            .map_err(|e| at.error(format!("cannot read: {e}")))?;
        if n == 0 {
            return Ok(None);
        }
        self.line += 1;
        if self.buffer.last() == Some(&b'\n') {
            self.buffer.pop();
        }
        if self.buffer.last() == Some(&b'\r') {
            self.buffer.pop();
        }
        if self.buffer.len() > self.max {
            return Err(at.error(format!(
                "the line is longer than {}, the limit for a line; is this the right input?",
                byte_size(self.max)
            )));
        }
        let mut bytes = &self.buffer[..];
        if self.line == 1 {
            bytes = bytes.strip_prefix("\u{feff}".as_bytes()).unwrap_or(bytes);
        }
        Ok(Some((self.line, bytes)))
    }

    /// The next line as text, or `None` at the end of input.
    ///
    /// # Errors
    /// As [`Lines::next_bytes`], and a data error naming the line and column
    /// of the first byte that is not UTF-8.
    pub fn next_line(&mut self) -> Result<Option<(u64, &str)>, CliError> {
        match self.next_bytes()? {
            None => Ok(None),
            Some((line, bytes)) => match std::str::from_utf8(bytes) {
                Ok(text) => Ok(Some((line, text))),
                Err(e) => Err(At::Stdin(line).error(not_utf8(bytes, &e))),
            },
        }
    }
}

/// `bytes` as `65536 bytes (64 KiB)`, or `16777216 bytes (16 MiB)`.
fn byte_size(bytes: usize) -> String {
    for (unit, size) in [("MiB", 1 << 20), ("KiB", 1 << 10)] {
        if bytes >= size && bytes % size == 0 {
            return format!("{bytes} bytes ({} {unit})", bytes / size);
        }
    }
    format!("{bytes} bytes")
}

/// What a line that is not UTF-8 gets: the offending byte and its column.
pub fn not_utf8(bytes: &[u8], e: &std::str::Utf8Error) -> String {
    let at = e.valid_up_to();
    format!(
        "not UTF-8 (byte 0x{:02x} at byte {} of the line); give UTF-8 text",
        bytes[at],
        at + 1
    )
}

/// Calls `f` with the comma-separated fields of each data line of stdin, as
/// the CLI contract has it: blank lines and `#` comments are skipped, and
/// the first other line is a header (skipped too) when every field of it is
/// a name ([`is_header_row`], the rule spectrum files follow).
/// A line `#rrggbb` is data, not a comment (nor a header), for every
/// command: for `--from hex` a colour, for the others an error naming it.
pub fn for_each_record(
    input: impl BufRead,
    hex_input: bool,
    mut f: impl FnMut(At, &[&str]) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let mut lines = Lines::new(input, MAX_LINE_BYTES);
    let mut first = true;
    while let Some((line, text)) = lines.next_line()? {
        let trimmed = text.trim();
        if trimmed.is_empty() || is_comment(trimmed, hex_input) {
            continue;
        }
        let fields: Vec<&str> = text.split(',').collect();
        // A hex colour is never a header field: `#rrggbb` always, and
        // `rrggbb` or `rgb` for --from hex.
        let hex_field =
            |f: &&str| hex::parse(f).is_ok() && (hex_input || f.trim().starts_with('#'));
        if std::mem::take(&mut first)
            && is_header_row(fields.iter().copied())
            && !fields.iter().any(hex_field)
        {
            continue;
        }
        f(At::Stdin(line), &fields)?;
    }
    Ok(())
}

/// A `#` comment: for `--from hex` a line of `#` then a space, `#` or
/// nothing; for the other commands a line starting with `#` that is not a
/// hex colour (`#fff` and `#ff8000` are an error naming them there, never
/// silently skipped).
fn is_comment(trimmed: &str, hex_input: bool) -> bool {
    let first = trimmed.split(',').next().unwrap_or(trimmed);
    let Some(rest) = trimmed.strip_prefix('#') else {
        return false;
    };
    // For --from hex, a comment is `#` then a space, another `#` or
    // nothing: `#` then anything else is a colour, well formed or not (a
    // malformed one, `#ggg`, is an error, not a comment).
    if hex_input {
        return rest.is_empty() || rest.starts_with(|c: char| c.is_whitespace() || c == '#');
    }
    hex::parse(first).is_err()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines_of(input: &[u8], max: usize) -> Vec<Result<(u64, String), String>> {
        let mut lines = Lines::new(input, max);
        let mut got = Vec::new();
        loop {
            match lines.next_line() {
                Ok(Some((n, t))) => got.push(Ok((n, t.to_string()))),
                Ok(None) => return got,
                Err(e) => {
                    got.push(Err(e.to_string()));
                    return got;
                }
            }
        }
    }

    #[test]
    fn a_line_of_exactly_the_limit_is_read_and_one_byte_more_is_refused() {
        let got = lines_of(b"abcd\nabcde\n", 4);
        assert_eq!(got[0], Ok((1, "abcd".to_string())));
        let err = got[1].as_ref().unwrap_err();
        assert!(
            err.starts_with("<stdin> line 2: the line is longer than 4 bytes"),
            "{err}"
        );
        // The limit does not count the line ending, \n or \r\n.
        assert_eq!(
            lines_of(b"abcd\r\nab", 4),
            [Ok((1, "abcd".to_string())), Ok((2, "ab".to_string()))]
        );
    }

    #[test]
    fn a_byte_order_mark_is_dropped_at_the_start_only() {
        let got = lines_of("\u{feff}1,2\n\u{feff}3\n".as_bytes(), 64);
        assert_eq!(got[0], Ok((1, "1,2".to_string())));
        assert_eq!(got[1], Ok((2, "\u{feff}3".to_string())));
    }

    #[test]
    fn a_line_that_is_not_utf8_is_named_with_its_byte() {
        let got = lines_of(b"1,2\n1,\xff\n", 64);
        assert_eq!(
            got[1],
            Err(
                "<stdin> line 2: not UTF-8 (byte 0xff at byte 3 of the line); give UTF-8 text"
                    .to_string()
            )
        );
    }

    fn records(input: &str, hex_input: bool) -> Vec<(u64, Vec<String>)> {
        let mut got = Vec::new();
        for_each_record(input.as_bytes(), hex_input, |at, fields| {
            let At::Stdin(line) = at else { unreachable!() };
            got.push((line, fields.iter().map(|f| f.to_string()).collect()));
            Ok(())
        })
        .unwrap();
        got
    }

    #[test]
    fn a_header_is_a_first_line_without_a_number_and_comments_are_skipped() {
        let got = records(
            "# a comment\nx,y\n\n0.3,0.3\n  # indented\n0.4,0.4\n",
            false,
        );
        assert_eq!(got.len(), 2, "{got:?}");
        assert_eq!(got[0].0, 4);
        assert_eq!(got[1].0, 6);
        // A mistyped first row is data (and then an error), not a header.
        let got = records("4OO,0.9\n", false);
        assert_eq!(got, [(1, vec!["4OO".to_string(), "0.9".to_string()])]);
        // Only the first line can be a header.
        let got = records("0.3,0.3\nx,y\n", false);
        assert_eq!(got.len(), 2);
    }

    #[test]
    fn hex_colours_are_data_not_comments_or_headers() {
        let got = records("hex\n#ff8000\n# a note\nfff\n", true);
        let fields: Vec<&str> = got.iter().map(|(_, f)| f[0].as_str()).collect();
        assert_eq!(fields, ["#ff8000", "fff"]);
        // A first line that is a hex colour without `#` is not a header.
        assert_eq!(records("abc\n", true).len(), 1);
        // For a numeric command a hex colour is passed on (to be refused),
        // on the first line too.
        assert_eq!(records("#ff8000\n", false).len(), 1);
        assert_eq!(records("x,y\n#ff8000\n", false).len(), 1);
        assert_eq!(records("#ff8000,#000\n", true).len(), 1);
    }
}
