//! Reading input: `NAME|FILE` arguments, small argument forms, the one
//! bounded reader of stdin lines every stdin command goes through (with its
//! `--on-error` policy), and the CSV output options (`--header`,
//! `--digits`) of the commands that print numbers.

use std::fmt;
use std::io::{BufRead, Read};

use tristimulus::models::hex;
use tristimulus::spectrum::io::{format_f64, is_header_row, read_csv};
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

    /// The next line as text, or `None` at the end of input (the record
    /// reader takes bytes, to report a line that is not UTF-8 as a bad line).
    ///
    /// # Errors
    /// As [`Lines::next_bytes`], and a data error naming the line and column
    /// of the first byte that is not UTF-8.
    #[cfg(test)]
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

/// What a command does with a stdin line it cannot use (`--on-error`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum OnError {
    /// Stop at the first bad line with its error (exit 1).
    #[default]
    Stop,
    /// Leave the line out, say so on stderr, go on, and exit 1 at the end.
    Skip,
    /// Print a line of NaN in its place (so output lines stay aligned with
    /// input lines), say so on stderr, go on, and exit 1 at the end.
    Nan,
}

/// The stdin options every command reading CSV lines takes.
#[derive(Debug, Clone, clap::Args)]
pub struct InputArgs {
    /// What to do with a bad stdin line: stop (the default: the error,
    /// exit 1), skip (leave it out) or nan (print NaN in its place). With
    /// skip and nan each bad line is reported on stderr and the command
    /// exits 1 after the last line.
    #[arg(
        long,
        value_enum,
        default_value_t = OnError::Stop,
        value_name = "stop|skip|nan",
        hide_possible_values = true
    )]
    pub on_error: OnError,
}

/// How the stdin lines of one command are read: what a bad line does, and
/// what stands in for it under `--on-error nan`.
pub struct Records<'a> {
    /// `--from hex`: a line `#rrggbb` is a colour, not a comment.
    pub hex_input: bool,
    /// `--on-error`.
    pub on_error: OnError,
    /// The line printed for a bad line under `--on-error nan`: as many
    /// fields as a good line's answer (`NaN,NaN,NaN`).
    pub nan_line: &'a str,
}

/// `n` fields of NaN, comma-separated.
pub fn nan_fields(n: usize) -> String {
    vec!["NaN"; n].join(",")
}

/// How many bad lines the warnings of `--on-error skip|nan` name one by
/// one; the final error counts them all.
const NAMED_BAD_LINES: usize = 20;

/// The fields of one CSV line: split at commas if it has one, else at tabs
/// if it has one, else at runs of whitespace.
pub fn split_fields(text: &str) -> Vec<&str> {
    if text.contains(',') {
        text.split(',').collect()
    } else if text.contains('\t') {
        text.split('\t').collect()
    } else {
        text.split_whitespace().collect()
    }
}

/// Calls `f` with the fields of each data line of stdin, as the CLI
/// contract has it: a UTF-8 byte-order mark is dropped, blank lines and `#`
/// comments are skipped, fields are separated by commas, tabs or whitespace
/// ([`split_fields`]), and the first other line is a header (skipped too)
/// when no field of it is a number and every field is a name
/// ([`is_header_row`], the rule spectrum files follow); a first line with a
/// number in it is data, and an error if it is not a colour.
/// A line `#rrggbb` is data, not a comment (nor a header), for every
/// command: for `--from hex` a colour, for the others an error naming it.
///
/// A data error of a line (its text, or what `f` makes of it) ends the run
/// under [`OnError::Stop`]; under `Skip` and `Nan` it is reported on stderr
/// (a warning naming the line), the line is left out or `nan_line` printed
/// in its place, and after the last line a data error counts them. Errors
/// of the stream itself (a failed read, a line over [`MAX_LINE_BYTES`]) and
/// of writing always end the run.
pub fn for_each_record<W: std::io::Write>(
    input: impl BufRead,
    records: &Records<'_>,
    out: &mut W,
    mut f: impl FnMut(At, &[&str], &mut W) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let mut lines = Lines::new(input, MAX_LINE_BYTES);
    let mut first = true;
    let mut data_lines = 0u64;
    let mut bad: Vec<u64> = Vec::new();
    let mut bad_count = 0u64;
    while let Some((line, bytes)) = lines.next_bytes()? {
        let at = At::Stdin(line);
        let result = match std::str::from_utf8(bytes) {
            Err(e) => {
                data_lines += 1;
                first = false;
                Err(at.error(not_utf8(bytes, &e)))
            }
            Ok(text) => {
                let trimmed = text.trim();
                if trimmed.is_empty() || is_comment(trimmed, records.hex_input) {
                    continue;
                }
                let fields = split_fields(text);
                // A hex colour is never a header field: `#rrggbb` always, and
                // `rrggbb` or `rgb` for --from hex.
                let hex_field = |f: &&str| {
                    hex::parse(f).is_ok() && (records.hex_input || f.trim().starts_with('#'))
                };
                if std::mem::take(&mut first)
                    && is_header_row(fields.iter().copied())
                    && !fields.iter().any(hex_field)
                {
                    continue;
                }
                data_lines += 1;
                f(at, &fields, out)
            }
        };
        match result {
            Ok(()) => {}
            Err(CliError::Data(message)) if records.on_error != OnError::Stop => {
                bad_count += 1;
                if bad.len() < NAMED_BAD_LINES {
                    bad.push(line);
                    let what = match records.on_error {
                        OnError::Skip => "skipped",
                        _ => "NaN printed",
                    };
                    eprintln!("tristim: warning: {message} ({what})");
                }
                if records.on_error == OnError::Nan {
                    writeln!(out, "{}", records.nan_line)?;
                }
            }
            Err(e) => return Err(e),
        }
    }
    if bad_count == 0 {
        return Ok(());
    }
    let mut which = bad
        .iter()
        .map(u64::to_string)
        .collect::<Vec<_>>()
        .join(", ");
    if bad_count > bad.len() as u64 {
        which.push_str(", ...");
    }
    let done = match records.on_error {
        OnError::Skip => "left out",
        _ => "printed as NaN",
    };
    let s = if bad_count == 1 { "" } else { "s" };
    Err(CliError::Data(format!(
        "{bad_count} of {data_lines} data lines had errors and were {done} (<stdin> line{s} \
         {which})"
    )))
}

/// Refuses to wait silently for a terminal: when no values were given as
/// arguments and stdin is a terminal, a usage error with the command's
/// usage (`command` is its name after `tristim`, `A` its arguments).
pub fn stdin_not_a_terminal<A: clap::Args>(command: &str) -> Result<(), CliError> {
    stdin_not_a_terminal_for(command, || A::augment_args(clap::Command::new("tristim")))
}

/// [`stdin_not_a_terminal`] for the clap command `make` builds.
pub fn stdin_not_a_terminal_for(
    command: &str,
    make: impl FnOnce() -> clap::Command,
) -> Result<(), CliError> {
    use std::io::IsTerminal;
    if !std::io::stdin().is_terminal() {
        return Ok(());
    }
    let mut cmd = make().bin_name(format!("tristim {command}"));
    Err(CliError::Usage(format!(
        "no values given and stdin is a terminal: give the values as arguments, or pipe \
         CSV lines to stdin (`tristim {command} --help` has examples)\n\n{}",
        cmd.render_usage()
    )))
}

/// The command line with every negative number clap would take for an
/// option rewritten in a form it takes for a value: `-1e-5` and `-.5`
/// (which clap reads as the short options `-1`, `-e`, ... ) become
/// `-0.00001` and `-0.5`, the same f64 in Rust's shortest round-trip
/// decimal form. Other arguments are passed on as they are. Only a whole
/// argument that parses as a finite number is rewritten, so no option or
/// file name is touched.
pub fn arguments() -> Vec<std::ffi::OsString> {
    std::env::args_os().map(negative_number_as_value).collect()
}

fn negative_number_as_value(arg: std::ffi::OsString) -> std::ffi::OsString {
    let Some(text) = arg.to_str() else {
        return arg;
    };
    let Some(rest) = text.strip_prefix('-') else {
        return arg;
    };
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && !rest.starts_with('-') && !clap_takes_as_number(rest) => {
            format!("{v}").into()
        }
        _ => arg,
    }
}

/// Whether clap (clap_lex's `is_negative_number`) takes `-{rest}` for a
/// number: digits, at most one `.` after the first, at most one `e`/`E`
/// after the first and not last, and nothing else.
fn clap_takes_as_number(rest: &str) -> bool {
    let mut dot = false;
    let mut e = None;
    for (i, c) in rest.bytes().enumerate() {
        match c {
            b'0'..=b'9' => {}
            b'.' if !dot && e.is_none() && i > 0 => dot = true,
            b'e' | b'E' if e.is_none() && i > 0 => e = Some(i),
            _ => return false,
        }
    }
    !rest.is_empty() && e != Some(rest.len() - 1)
}

/// The CSV output options of the commands that print numbers.
#[derive(Debug, Clone, clap::Args)]
pub struct OutputArgs {
    /// Print a first line of column names (such as L,a,b or CCT,Duv).
    #[arg(long)]
    pub header: bool,
    /// Round numbers to N significant digits (1 to 17) [default: the
    /// shortest form that reads back as the same number].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(1..=17))]
    pub digits: Option<u8>,
    /// Not an output format of tristim: refused with a message saying what
    /// the output is (hidden from --help).
    #[arg(long, hide = true)]
    pub json: bool,
}

impl OutputArgs {
    /// Writes the header line `columns` if `--header` was given. Every
    /// command with these options calls it before its output.
    ///
    /// # Errors
    /// A usage error for `--json`, and write errors.
    pub fn write_header(
        &self,
        out: &mut impl std::io::Write,
        columns: &[&str],
    ) -> Result<(), CliError> {
        if self.json {
            return Err(CliError::Usage(format!(
                "--json: there is no JSON output; tristim prints CSV, one line per colour \
                 ({}), and --header adds that line of column names",
                columns.join(",")
            )));
        }
        if self.header {
            writeln!(out, "{}", columns.join(","))?;
        }
        Ok(())
    }

    /// `v` as `--digits` says: by default in the shortest form that
    /// parses back to the same f64 ([`format_f64`]: exponent notation below
    /// 1e-5 and from 1e16).
    pub fn number(&self, v: f64) -> String {
        match self.digits {
            None => format_f64(v),
            Some(n) => significant(v, usize::from(n)),
        }
    }

    /// Writes `values` as one CSV line.
    pub fn write_row(&self, out: &mut impl std::io::Write, values: &[f64]) -> std::io::Result<()> {
        let line = values
            .iter()
            .map(|&v| self.number(v))
            .collect::<Vec<_>>()
            .join(",");
        writeln!(out, "{line}")
    }
}

/// `v` rounded to `digits` significant digits (in decimal), then printed
/// in its shortest round-trip form ([`format_f64`]): 0.5 to 3 digits is
/// `0.5`, 123456 to 2 is `120000`. Zero, NaN and infinities as they are.
pub fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return format_f64(v);
    }
    let rounded: f64 = format!("{:.*e}", digits.max(1) - 1, v).parse().unwrap_or(v);
    format_f64(rounded)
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
    use std::io::Write;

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
        let records = Records {
            hex_input,
            on_error: OnError::Stop,
            nan_line: "NaN",
        };
        for_each_record(
            input.as_bytes(),
            &records,
            &mut Vec::new(),
            |at, fields, _| {
                let At::Stdin(line) = at else { unreachable!() };
                got.push((line, fields.iter().map(|f| f.trim().to_string()).collect()));
                Ok(())
            },
        )
        .unwrap();
        got
    }

    #[test]
    fn fields_are_separated_by_commas_tabs_or_whitespace() {
        let got = records("1,2, 3\n4\t5\t6\n 7  8 9 \n", false);
        let fields: Vec<Vec<String>> = got.into_iter().map(|(_, f)| f).collect();
        assert_eq!(fields, [["1", "2", "3"], ["4", "5", "6"], ["7", "8", "9"]]);
        // A header in any of the three forms is skipped.
        for header in ["L,a,b", "L\ta\tb", "L a b"] {
            assert_eq!(records(&format!("{header}\n1,2,3\n"), false).len(), 1);
        }
    }

    /// Runs the reader over `input` under `on_error`, `f` refusing lines
    /// whose first field is `bad`; returns what it wrote and its result.
    fn with_policy(input: &[u8], on_error: OnError) -> (String, Result<(), String>) {
        let records = Records {
            hex_input: false,
            on_error,
            nan_line: "NaN,NaN",
        };
        let mut out = Vec::new();
        let result = for_each_record(input, &records, &mut out, |at, fields, out| {
            if fields[0].trim() == "bad" {
                return Err(at.error("bad line"));
            }
            writeln!(out, "{}", fields.join(","))?;
            Ok(())
        });
        (
            String::from_utf8(out).unwrap(),
            result.map_err(|e| e.to_string()),
        )
    }

    #[test]
    fn on_error_stop_skip_and_nan() {
        let input = b"x,y\n1,2\nbad,0\n3,4\nbad,1\n";
        let (out, result) = with_policy(input, OnError::Stop);
        assert_eq!(out, "1,2\n");
        assert_eq!(result, Err("<stdin> line 3: bad line".to_string()));
        let (out, result) = with_policy(input, OnError::Skip);
        assert_eq!(out, "1,2\n3,4\n");
        assert_eq!(
            result,
            Err("2 of 4 data lines had errors and were left out (<stdin> lines 3, 5)".to_string())
        );
        let (out, result) = with_policy(input, OnError::Nan);
        assert_eq!(out, "1,2\nNaN,NaN\n3,4\nNaN,NaN\n");
        assert!(result.unwrap_err().contains("printed as NaN"));
        // A line that is not UTF-8 is a bad line like any other.
        let (out, result) = with_policy(b"1,2\n\xff\n", OnError::Skip);
        assert_eq!(out, "1,2\n");
        assert_eq!(
            result,
            Err("1 of 2 data lines had errors and were left out (<stdin> line 2)".to_string())
        );
    }

    #[test]
    fn negative_numbers_clap_would_take_for_options_are_rewritten_exactly() {
        let rewrite = |a: &str| negative_number_as_value(a.into()).into_string().unwrap();
        for (arg, want) in [("-1e-5", "-0.00001"), ("-.5", "-0.5"), ("-2E+3", "-2000")] {
            assert_eq!(rewrite(arg), want);
            assert_eq!(
                want.parse::<f64>().unwrap().to_bits(),
                arg.parse::<f64>().unwrap().to_bits()
            );
        }
        for arg in [
            "-20", "-0.5", "-1e5", "--white", "-o", "-", "--", "-inf", "-nan", "1e-5",
        ] {
            assert_eq!(rewrite(arg), arg);
        }
    }

    #[test]
    fn significant_digits_round_in_decimal_and_print_the_shortest_form() {
        for (v, n, want) in [
            (6504.38, 4, "6504"),
            (6504.38, 2, "6500"),
            (0.5, 3, "0.5"),
            (0.000012345, 3, "0.0000123"),
            (0.0000012345, 3, "1.23e-6"),
            (-53.2408, 4, "-53.24"),
            (0.0, 3, "0"),
            (f64::NAN, 3, "NaN"),
            (99.96, 3, "100"),
            (0.1 + 0.2, 17, "0.30000000000000004"),
        ] {
            assert_eq!(significant(v, n), want, "{v} to {n} digits");
        }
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
