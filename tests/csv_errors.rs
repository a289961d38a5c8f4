//! CSV input: every fault `parse_csv` and `read_csv` reject, pinned by the
//! exact message (source, line, column, what is wrong), and the forms they
//! accept (optional header, comments, blank lines, padding, CRLF).

use std::path::PathBuf;

use tristimulus::Error;
use tristimulus::spectrum::Spectrum;
use tristimulus::spectrum::io::{MAX_TEXT_FILE_BYTES, parse_csv, read_csv, read_spd};

/// The Display text of the error `parse_csv` gives for `text` read as `bad.csv`.
fn fault(text: &str) -> String {
    match parse_csv(text, "bad.csv") {
        Ok(spectra) => panic!(
            "expected an error for {text:?}, got {} samples",
            spectra.wavelengths().len()
        ),
        Err(e) => e.to_string(),
    }
}

/// The line and column of a `Error::Csv`.
fn location(text: &str) -> (u64, Option<usize>) {
    match parse_csv(text, "bad.csv") {
        Err(Error::Csv { location, .. }) => {
            assert_eq!(location.source_name, "bad.csv");
            (location.line, location.column)
        }
        other => panic!("expected a CSV error for {text:?}, got {other:?}"),
    }
}

/// A file under the system temporary directory, removed when dropped.
struct TempFile(PathBuf);

impl TempFile {
    fn new(name: &str, contents: &str) -> TempFile {
        let path = std::env::temp_dir().join(format!("tristim-csv-{}-{name}", std::process::id()));
        std::fs::write(&path, contents).expect("write temporary CSV");
        TempFile(path)
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

// Faults in single cells: named by line and column.

#[test]
fn non_numeric_value_cell_names_line_and_column() {
    assert_eq!(
        fault("400,0.1\n410,abc\n"),
        "bad.csv line 2, column 2: value \"abc\" is not a number"
    );
}

#[test]
fn non_numeric_wavelength_cell_after_the_first_line_names_column_1() {
    // After the first line a non-numeric cell is a fault whatever the others
    // hold (on the first line a row of no numbers at all is a header).
    assert_eq!(
        fault("400,0.1\nabc,0.2\n"),
        "bad.csv line 2, column 1: wavelength \"abc\" is not a number"
    );
}

#[test]
fn empty_value_cell_is_not_a_number() {
    assert_eq!(
        fault("400,0.1\n410,\n"),
        "bad.csv line 2, column 2: value \"\" is not a number"
    );
}

#[test]
fn nan_value_cell_is_not_finite() {
    assert_eq!(
        fault("400,0.1\n410,NaN\n"),
        "bad.csv line 2, column 2: value NaN is not finite"
    );
}

#[test]
fn nan_wavelength_on_the_first_line_is_not_taken_for_a_header() {
    // `nan` parses as a number, so the line is data, and the cell is rejected.
    assert_eq!(
        fault("nan,1\n410,1\n"),
        "bad.csv line 1, column 1: wavelength nan is not finite"
    );
}

#[test]
fn inf_value_cell_is_not_finite() {
    assert_eq!(
        fault("400,0.1\n410,inf\n"),
        "bad.csv line 2, column 2: value inf is not finite"
    );
    assert_eq!(
        fault("400,0.1\n410,-inf\n"),
        "bad.csv line 2, column 2: value -inf is not finite"
    );
}

#[test]
fn inf_wavelength_is_not_finite() {
    assert_eq!(
        fault("400,0.1\ninf,0.2\n"),
        "bad.csv line 2, column 1: wavelength inf is not finite"
    );
}

#[test]
fn negative_wavelength_is_not_positive() {
    assert_eq!(
        fault("-400,0.1\n"),
        "bad.csv line 1, column 1: wavelength -400 nm is not positive"
    );
}

#[test]
fn zero_wavelength_is_not_positive() {
    assert_eq!(
        fault("0,0.1\n10,0.2\n"),
        "bad.csv line 1, column 1: wavelength 0 nm is not positive"
    );
}

// Faults in the order of wavelengths.

#[test]
fn decreasing_wavelength_names_both_wavelengths() {
    assert_eq!(
        fault("400,0.1\n390,0.2\n"),
        "bad.csv line 2, column 1: wavelength 390 nm after 400 nm; wavelengths must increase"
    );
}

#[test]
fn duplicated_wavelength_names_the_earlier_line() {
    assert_eq!(
        fault("400,0.1\n410,0.2\n410,0.3\n"),
        "bad.csv line 3, column 1: wavelength 410 nm repeats line 2; each wavelength must appear once"
    );
}

// Faults in the shape of rows.

#[test]
fn row_with_too_many_fields_names_the_line_setting_the_width() {
    assert_eq!(
        fault("400,0.1\n410,0.2,0.3\n"),
        "bad.csv line 2: 3 fields, expected 2 as on line 1"
    );
}

#[test]
fn row_with_too_few_fields_names_the_line_setting_the_width() {
    assert_eq!(
        fault("400,0.1,0.2\n410,0.3\n"),
        "bad.csv line 2: 2 fields, expected 3 as on line 1"
    );
}

#[test]
fn row_narrower_than_the_header_is_ragged() {
    assert_eq!(
        fault("nm,a,b\n400,0.1\n"),
        "bad.csv line 2: 2 fields, expected 3 as on line 1"
    );
}

#[test]
fn single_column_file_has_one_field() {
    assert_eq!(
        fault("400\n410\n"),
        "bad.csv line 1: one field; expected `wavelength,value[,value...]`"
    );
}

#[test]
fn header_with_one_column_is_rejected() {
    assert_eq!(
        fault("wavelength\n400\n"),
        "bad.csv line 1: header has one column; expected wavelength and at least one value column"
    );
}

// Sources without data.

const NO_DATA: &str = "bad.csv: no data rows; expected lines of `wavelength,value[,value...]`";

#[test]
fn empty_file_has_no_data_rows() {
    assert_eq!(fault(""), NO_DATA);
}

#[test]
fn file_of_only_comments_and_blank_lines_has_no_data_rows() {
    assert_eq!(fault("# provenance\n\n# more\n   \n\n"), NO_DATA);
}

#[test]
fn file_of_only_a_header_has_no_data_rows() {
    assert_eq!(fault("wavelength_nm,value\n"), NO_DATA);
    assert_eq!(fault("# comment\nnm,a,b\n\n"), NO_DATA);
}

// Files.

#[test]
fn read_csv_of_missing_file_is_an_io_error_naming_the_path() {
    let path = std::env::temp_dir().join(format!(
        "tristim-csv-{}-does-not-exist.csv",
        std::process::id()
    ));
    let err = read_csv(&path).unwrap_err();
    assert!(
        matches!(&err, Error::Io { action: "read", path: p, .. } if *p == path),
        "{err:?}"
    );
    let message = err.to_string();
    let expected = format!("cannot read {}: ", path.display());
    assert!(message.starts_with(&expected), "{message}");
}

#[test]
fn read_csv_names_the_file_in_cell_faults() {
    let file = TempFile::new("decreasing.csv", "# comment\n400,0.1\n390,0.2\n");
    let message = read_csv(&file.0).unwrap_err().to_string();
    assert_eq!(
        message,
        format!(
            "{} line 3, column 1: wavelength 390 nm after 400 nm; wavelengths must increase",
            file.0.display()
        )
    );
}

#[test]
fn from_csv_rejects_a_file_of_two_spectra() {
    let file = TempFile::new("two.csv", "nm,a,b\n400,1,2\n410,3,4\n");
    let err = Spectrum::from_csv(&file.0).unwrap_err();
    assert!(
        matches!(err, Error::DatasetShape { columns: 2, .. }),
        "{err:?}"
    );
}

// Line numbers.

#[test]
fn line_numbers_count_comments_and_blank_lines_before_the_fault() {
    let text = "# title: test\n# source: none\n\nnm,value\n400,1\n\n# interlude\n410,2\n405,3\n";
    assert_eq!(location(text), (9, Some(1)));
    assert_eq!(
        fault(text),
        "bad.csv line 9, column 1: wavelength 405 nm after 410 nm; wavelengths must increase"
    );
}

#[test]
fn crlf_line_endings_keep_line_numbers() {
    // The csv crate's record positions lag behind with `\r\n` terminators
    // (BurntSushi/rust-csv issue #395, open), so `parse_csv` must not take
    // its line numbers from them unchecked.
    assert_eq!(location("400,1\r\n390,1\r\n"), (2, Some(1)));
    assert_eq!(location("nm,a\r\n400,1\r\n\r\n410,x\r\n"), (4, Some(2)));
}

// What is accepted.

#[test]
fn header_is_optional_and_unlabelled_columns_are_s1_s2() {
    let s = parse_csv("400,0.1,0.2\n410,0.3,0.4\n", "inline").unwrap();
    assert_eq!(s.labels(), ["s1", "s2"]);
    assert_eq!(s.wavelengths(), [400.0, 410.0]);
    assert_eq!(s.values(0).unwrap(), [0.1, 0.3]);
    assert_eq!(s.values(1).unwrap(), [0.2, 0.4]);
}

#[test]
fn comments_and_blank_lines_are_skipped() {
    let s = parse_csv("# a comment\n\n400,1\n# between\n\n410,2\n\n", "inline").unwrap();
    assert_eq!(s.wavelengths(), [400.0, 410.0]);
    assert_eq!(s.values(0).unwrap(), [1.0, 2.0]);
}

#[test]
fn spaces_around_cells_are_trimmed() {
    let s = parse_csv(" nm , a , b \n 400 , 1 ,\t2 \n410,  3,4  \n", "inline").unwrap();
    assert_eq!(s.labels(), ["a", "b"]);
    assert_eq!(s.wavelengths(), [400.0, 410.0]);
    assert_eq!(s.values(0).unwrap(), [1.0, 3.0]);
    assert_eq!(s.values(1).unwrap(), [2.0, 4.0]);
}

#[test]
fn multi_column_file_takes_labels_from_the_header() {
    let s = parse_csv(
        "wavelength_nm,x_bar,y_bar,z_bar\n380,0.0014,0.0000,0.0065\n385,0.0022,0.0001,0.0105\n",
        "cmfs.csv",
    )
    .unwrap();
    assert_eq!(s.labels(), ["x_bar", "y_bar", "z_bar"]);
    assert_eq!(s.n_columns(), 3);
    assert_eq!(s.values(2).unwrap(), [0.0065, 0.0105]);
    assert_eq!(s.column_by_label("y_bar").unwrap().values(), [0.0, 0.0001]);
}

#[test]
fn crlf_line_endings_parse_like_lf() {
    let lf = parse_csv("nm,a\n400,1\n410,2\n", "lf").unwrap();
    let crlf = parse_csv("nm,a\r\n400,1\r\n410,2\r\n", "crlf").unwrap();
    assert_eq!(lf, crlf);
}

#[test]
fn quoted_header_labels_may_hold_commas() {
    let s = parse_csv("nm,\"dark, skin\",b\n400,1,2\n", "inline").unwrap();
    assert_eq!(s.labels(), ["dark, skin", "b"]);
}

#[test]
fn exponent_notation_is_read() {
    let s = parse_csv("4e2,1e-300\n4.1E2,2.5e+10\n", "inline").unwrap();
    assert_eq!(s.wavelengths(), [400.0, 410.0]);
    assert_eq!(s.values(0).unwrap(), [1e-300, 2.5e10]);
}

// The header rule: a header has no numeric field.

#[test]
fn mistyped_first_row_is_an_error_naming_line_1_not_a_header() {
    // `4OO` (letters O) for 400: the row is data, as 0.9 is a number, and
    // the 400 nm sample is not silently dropped.
    assert_eq!(
        fault("4OO,0.9\n410,0.8\n"),
        "bad.csv line 1, column 1: wavelength \"4OO\" is not a number, and the line is no \
         header since column 2 (0.9) is a number; a header names every column"
    );
    // After comments the first row is still the one checked, by its line.
    assert_eq!(location("# note\n\n4OO,0.9\n"), (3, Some(1)));
}

#[test]
fn first_row_without_any_number_is_a_header() {
    let s = parse_csv("nm,4OO\n400,0.9\n410,0.8\n", "ok.csv").unwrap();
    assert_eq!(s.labels(), ["4OO"]);
    assert_eq!(s.wavelengths(), [400.0, 410.0]);
}

// Files: only regular files, of bounded size, in UTF-8.

/// A fresh directory under the system temporary directory, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let path = std::env::temp_dir().join(format!("tristim-csv-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&path);
        std::fs::create_dir_all(&path).expect("create temporary directory");
        TempDir(path)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn read_csv_of_a_device_is_refused_as_not_a_regular_file_before_reading() {
    // /dev/zero would stream zeros without end; nothing of it is read.
    let start = std::time::Instant::now();
    let err = read_csv("/dev/zero").unwrap_err();
    assert_eq!(err.to_string(), "cannot read /dev/zero: not a regular file");
    assert!(matches!(err, Error::Io { action: "read", .. }), "{err:?}");
    assert!(start.elapsed() < std::time::Duration::from_secs(5));
}

#[test]
fn read_csv_of_a_directory_or_fifo_is_refused_without_blocking() {
    let dir = TempDir::new("special");
    let err = read_csv(&dir.0).unwrap_err().to_string();
    assert_eq!(
        err,
        format!("cannot read {}: not a regular file", dir.0.display())
    );
    // A FIFO with no writer: opening it would block; it is refused first.
    let fifo = dir.0.join("pipe.csv");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let err = read_spd(&fifo).unwrap_err().to_string();
        assert_eq!(
            err,
            format!("cannot read {}: not a regular file", fifo.display())
        );
    }
}

#[test]
fn read_csv_of_a_file_over_the_size_limit_is_refused_naming_the_limit() {
    let dir = TempDir::new("large");
    let path = dir.0.join("huge.csv");
    // Sparse: a claimed size one byte over the limit costs no disk.
    let file = std::fs::File::create(&path).unwrap();
    file.set_len(MAX_TEXT_FILE_BYTES + 1).unwrap();
    drop(file);
    let err = read_csv(&path).unwrap_err().to_string();
    assert_eq!(
        err,
        format!(
            "cannot read {}: {} bytes, more than the limit of 256 MiB for a text input",
            path.display(),
            MAX_TEXT_FILE_BYTES + 1
        )
    );
}

#[test]
fn read_csv_of_a_file_that_is_not_utf8_names_the_line() {
    let dir = TempDir::new("latin1");
    let path = dir.0.join("latin1.csv");
    // 0xb5 (µ in Latin-1) at byte offset 9 + 8 + 8 = 25 of the file.
    std::fs::write(&path, b"nm,value\n400,0.1\n410,0.2 \xb5W\n").unwrap();
    let err = read_csv(&path).unwrap_err().to_string();
    assert_eq!(
        err,
        format!(
            "cannot read {}: line 3 is not UTF-8 (byte 0xb5 at offset 25); save the file as UTF-8",
            path.display()
        )
    );
}

#[test]
fn read_spd_drops_a_byte_order_mark_as_read_csv_does() {
    let dir = TempDir::new("bom");
    let spd = dir.0.join("bom.spd");
    std::fs::write(&spd, "\u{feff}400 1.5\n500 1.6\n").unwrap();
    assert_eq!(read_spd(&spd).unwrap().wavelengths(), [400.0, 500.0]);
    let csv = dir.0.join("bom.csv");
    std::fs::write(&csv, "\u{feff}nm,a\n400,1\n").unwrap();
    assert_eq!(read_csv(&csv).unwrap().labels(), ["a"]);
}
