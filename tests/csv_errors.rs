//! CSV input: every fault `parse_csv` and `read_csv` reject, pinned by the
//! exact message (source, line, column, what is wrong), and the forms they
//! accept (optional header, comments, blank lines, padding, CRLF).

use std::path::PathBuf;

use tristimulus::Error;
use tristimulus::spectrum::Spectrum;
use tristimulus::spectrum::io::{parse_csv, read_csv};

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
    // On the first line a non-numeric first cell makes a header; after it,
    // the same cell is a fault.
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
