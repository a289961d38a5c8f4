//! CSV on stdout, the same in every command that prints it: no header
//! unless `--header`, numbers in the shortest form that parses back to the
//! same f64 unless `--digits N` rounds them to N significant digits.

use std::io::Write;

use clap::Args;
use tristimulus::spectrum::io::format_f64;

use crate::CliError;

/// The most significant digits an f64 needs to round-trip.
const MAX_DIGITS: u8 = 17;

/// `--header` and `--digits`, flattened into each command that prints CSV.
#[derive(Debug, Clone, Copy, Default, Args)]
pub struct CsvOptions {
    /// Print a header line of column names first.
    #[arg(long)]
    pub header: bool,
    /// Round numbers to N significant digits (1 to 17) [default: the
    /// shortest form that reads back as the same number].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(1..=MAX_DIGITS as i64))]
    pub digits: Option<u8>,
}

impl CsvOptions {
    /// `v` as the options print it.
    pub fn number(&self, v: f64) -> String {
        match self.digits {
            Some(n) if v.is_finite() && v != 0.0 => {
                // Rounded in decimal, then printed in its shortest form
                // (so 0.5 to 3 digits is `0.5`, not `0.500`).
                let rounded: f64 = format!("{:.*e}", usize::from(n - 1), v)
                    .parse()
                    .unwrap_or(v);
                format_f64(rounded)
            }
            _ => format_f64(v),
        }
    }

    /// Writes the header line `columns` joined by commas, if `--header`.
    pub fn write_header(&self, out: &mut impl Write, columns: &[&str]) -> Result<(), CliError> {
        if self.header {
            let cells: Vec<String> = columns.iter().map(|c| cell(c)).collect();
            writeln!(out, "{}", cells.join(","))?;
        }
        Ok(())
    }

    /// Writes one line: the `label` (if any) then the numbers.
    pub fn write_row(
        &self,
        out: &mut impl Write,
        label: Option<&str>,
        values: &[f64],
    ) -> Result<(), CliError> {
        let cells: Vec<String> = label
            .map(cell)
            .into_iter()
            .chain(values.iter().map(|v| self.number(*v)))
            .collect();
        writeln!(out, "{}", cells.join(","))?;
        Ok(())
    }
}

/// A CSV cell: quoted when it holds a comma, quote or line break.
pub fn cell(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digits_round_to_significant_figures_and_print_the_shortest_form() {
        let d = |n| CsvOptions {
            header: false,
            digits: Some(n),
        };
        assert_eq!(d(3).number(0.123456789), "0.123");
        assert_eq!(d(3).number(0.5), "0.5");
        assert_eq!(d(2).number(123456.0), "120000");
        assert_eq!(d(4).number(1.23456e-9), "1.235e-9");
        assert_eq!(d(3).number(0.0), "0");
        assert_eq!(d(3).number(f64::INFINITY), "inf");
        // Without --digits, the shortest round-trip form.
        assert_eq!(
            CsvOptions::default().number(0.1 + 0.2),
            "0.30000000000000004"
        );
        assert_eq!(d(17).number(0.1 + 0.2), "0.30000000000000004");
    }

    #[test]
    fn labels_with_commas_are_quoted() {
        assert_eq!(cell("white 9.5 (.05 D)"), "white 9.5 (.05 D)");
        assert_eq!(cell("a,b"), "\"a,b\"");
        assert_eq!(cell("say \"x\""), "\"say \"\"x\"\"\"");
    }
}
