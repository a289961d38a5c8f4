//! Reference data compiled into the library: CIE colour-matching functions,
//! luminous efficiency functions, illuminants, the D-series basis and the
//! ColorChecker reflectances. Data and names only; no algorithms.
//!
//! The tables are generated at build time from `data/*.csv` (see
//! `data/README.md` for each file's publication and how it was produced);
//! their values are colour-science 0.4.7's, bit for bit.
//!
//! Look a dataset up by name with [`find`]; names are matched ignoring case,
//! and spaces, underscores and hyphens are interchangeable. colour-science's
//! own keys (`"CIE 1931 2 Degree Standard Observer"`, `"FL11"`) work as
//! aliases, as do the short forms `F1`–`F12`.
//!
//! ```
//! use tristimulus::datasets;
//! let d65 = datasets::find("d65")?;
//! assert_eq!(d65.name(), "D65");
//! assert_eq!(d65.wavelengths().len(), 97); // 300–780 nm at 5 nm
//! assert!(datasets::find("F11")?.title().contains("fluorescent"));
//! # Ok::<(), tristimulus::Error>(())
//! ```

use std::sync::OnceLock;

use crate::error::{Error, Result};
use crate::spectrum::{Extrapolator, Interpolator};

/// What a dataset holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum DatasetKind {
    /// XYZ colour-matching functions x̄, ȳ, z̄ of a standard observer.
    CmfsXyz,
    /// RGB colour-matching functions r̄, ḡ, b̄ of a colour-matching experiment.
    CmfsRgb,
    /// A luminous efficiency function (V(λ), V′(λ)).
    LuminousEfficiency,
    /// Relative spectral power of an illuminant.
    Illuminant,
    /// Basis functions (the D-series S0, S1, S2).
    Basis,
    /// Spectral reflectance factors (0–1).
    Reflectance,
}

impl DatasetKind {
    /// A short lowercase name: `cmfs-xyz`, `cmfs-rgb`, `lef`, `illuminant`, `basis`, `reflectance`.
    pub fn name(self) -> &'static str {
        match self {
            DatasetKind::CmfsXyz => "cmfs-xyz",
            DatasetKind::CmfsRgb => "cmfs-rgb",
            DatasetKind::LuminousEfficiency => "lef",
            DatasetKind::Illuminant => "illuminant",
            DatasetKind::Basis => "basis",
            DatasetKind::Reflectance => "reflectance",
        }
    }
}

/// One generated table: a `data/*.csv` file.
#[derive(Debug)]
pub(crate) struct Table {
    file: &'static str,
    name: &'static str,
    aliases: &'static [&'static str],
    title: &'static str,
    publication: &'static str,
    source: &'static str,
    kind: DatasetKind,
    interpolator: Interpolator,
    extrapolator: Extrapolator,
    columns: &'static [&'static str],
    column_aliases: &'static [&'static [&'static str]],
    columns_are_datasets: bool,
    column_prefix: &'static str,
    wavelengths: &'static [f64],
    values: &'static [&'static [f64]],
}

include!(concat!(env!("OUT_DIR"), "/datasets.rs"));

/// A named dataset: a whole table, or one column of a table whose columns
/// are datasets of their own (`FL11` of the FL table).
#[derive(Debug)]
pub struct Dataset {
    name: String,
    aliases: Vec<String>,
    table: &'static Table,
    column: Option<usize>,
}

impl Dataset {
    /// The canonical name (`D65`, `cie1931-2`, `colorchecker-ohta/dark skin`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Other names that find it (colour-science's keys, short forms).
    pub fn aliases(&self) -> &[String] {
        &self.aliases
    }

    /// A one-line description.
    pub fn title(&self) -> &'static str {
        self.table.title
    }

    /// The publication the values come from.
    pub fn publication(&self) -> &'static str {
        self.table.publication
    }

    /// Where the values were taken from, and how (colour-science's dataset).
    pub fn source(&self) -> &'static str {
        self.table.source
    }

    /// The `data/` file holding it.
    pub fn file(&self) -> &'static str {
        self.table.file
    }

    /// What it holds.
    pub fn kind(&self) -> DatasetKind {
        self.table.kind
    }

    /// The interpolator colour-science gives it (linear for illuminants,
    /// CIE 167 otherwise).
    pub fn interpolator(&self) -> Interpolator {
        self.table.interpolator
    }

    /// The extrapolator colour-science gives it (constant).
    pub fn extrapolator(&self) -> Extrapolator {
        self.table.extrapolator
    }

    /// The wavelengths, nm.
    pub fn wavelengths(&self) -> &'static [f64] {
        self.table.wavelengths
    }

    /// The column labels (one for a single spectrum).
    pub fn columns(&self) -> &'static [&'static str] {
        match self.column {
            Some(j) => std::slice::from_ref(&self.table.columns[j]),
            None => self.table.columns,
        }
    }

    /// The values of column `j` of [`Dataset::columns`].
    ///
    /// # Panics
    /// When `j` is not below `columns().len()`.
    pub fn values(&self, j: usize) -> &'static [f64] {
        match self.column {
            Some(c) => {
                assert_eq!(j, 0, "dataset {} has one column", self.name);
                self.table.values[c]
            }
            None => self.table.values[j],
        }
    }
}

/// Every dataset, tables first in file order, then the columns that are
/// datasets of their own.
pub fn all() -> &'static [Dataset] {
    static ALL: OnceLock<Vec<Dataset>> = OnceLock::new();
    ALL.get_or_init(|| {
        let mut out = Vec::new();
        for table in TABLES {
            out.push(Dataset {
                name: table.name.to_string(),
                aliases: table.aliases.iter().map(|s| s.to_string()).collect(),
                table,
                column: None,
            });
        }
        for table in TABLES.iter().filter(|t| t.columns_are_datasets) {
            for (j, column) in table.columns.iter().enumerate() {
                out.push(Dataset {
                    name: format!("{}{column}", table.column_prefix),
                    aliases: table.column_aliases[j]
                        .iter()
                        .map(|s| s.to_string())
                        .collect(),
                    table,
                    column: Some(j),
                });
            }
        }
        out
    })
}

/// The form names are compared in: lowercase, with ` ` and `_` as `-`.
fn normalise_name(name: &str) -> String {
    name.trim()
        .chars()
        .map(|c| match c {
            ' ' | '_' => '-',
            c => c.to_ascii_lowercase(),
        })
        .collect()
}

/// The dataset named `name` (or one of its aliases), ignoring case and
/// treating spaces, underscores and hyphens alike.
///
/// Errors with the closest names as a hint when nothing matches.
pub fn find(name: &str) -> Result<&'static Dataset> {
    let wanted = normalise_name(name);
    let matches = |d: &Dataset| {
        normalise_name(&d.name) == wanted || d.aliases.iter().any(|a| normalise_name(a) == wanted)
    };
    if let Some(d) = all().iter().find(|d| matches(d)) {
        return Ok(d);
    }
    let mut near: Vec<&str> = all()
        .iter()
        .map(|d| d.name.as_str())
        .filter(|n| {
            let n = normalise_name(n);
            n.contains(&wanted) || (wanted.len() >= 2 && wanted.contains(&n))
        })
        .take(5)
        .collect();
    if near.is_empty() {
        near = all()
            .iter()
            .map(|d| d.name.as_str())
            .filter(|n| normalise_name(n).starts_with(wanted.chars().next().unwrap_or(' ')))
            .take(5)
            .collect();
    }
    let hint = if near.is_empty() {
        String::new()
    } else {
        format!(" (did you mean {}?)", near.join(", "))
    };
    Err(Error::UnknownDataset {
        name: name.to_string(),
        hint,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_issue_dataset_is_present() {
        for name in [
            "cie1931-2",
            "cie1964-10",
            "cie2015-2",
            "cie2015-10",
            "wright-guild1931-2",
            "stiles-burch1955-2",
            "stiles-burch1959-10",
            "cie1924-photopic",
            "cie1951-scotopic",
            "A",
            "C",
            "D50",
            "D55",
            "D65",
            "D75",
            "E",
            "S0",
            "S1",
            "S2",
            "FL1",
            "F12",
            "FL3.1",
            "FL3.15",
            "LED-B1",
            "LED-B5",
            "colorchecker-ohta",
            "colorchecker-ohta/dark skin",
        ] {
            assert!(find(name).is_ok(), "{name}");
        }
    }

    #[test]
    fn names_are_unique_after_normalisation() {
        let mut seen = std::collections::HashSet::new();
        for d in all() {
            for n in std::iter::once(&d.name).chain(&d.aliases) {
                assert!(seen.insert(normalise_name(n)), "duplicate name {n}");
            }
        }
    }

    #[test]
    fn colour_science_keys_are_aliases() {
        assert_eq!(
            find("CIE 1931 2 Degree Standard Observer").unwrap().name(),
            "cie1931-2"
        );
        assert_eq!(find("f11").unwrap().name(), "FL11");
    }

    #[test]
    fn unknown_name_suggests_neighbours() {
        let message = find("D66").unwrap_err().to_string();
        assert!(message.contains("unknown dataset \"D66\""), "{message}");
        assert!(message.contains("did you mean"), "{message}");
    }
}
