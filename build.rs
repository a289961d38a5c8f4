//! Turns `data/*.csv` into constant tables (`$OUT_DIR/datasets.rs`).
//!
//! The CSV files are the single source of truth for reference data; they are
//! written by `python-check/generate_data.py` from colour-science's datasets.
//! Each file starts with `# key: value` provenance lines, then a header row
//! (`wavelength_nm,<column>,...`), then one row per wavelength. Numbers are
//! parsed with `str::parse::<f64>` and written back with `{:?}` (shortest
//! round-trip), so the generated constants are the exact binary64 values of
//! the files. Nothing is parsed at run time and nothing is fetched.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::path::Path;

struct Table {
    file: String,
    meta: BTreeMap<String, String>,
    column_aliases: BTreeMap<String, Vec<String>>,
    columns: Vec<String>,
    wavelengths: Vec<f64>,
    values: Vec<Vec<f64>>,
}

fn parse(file: &str, text: &str) -> Table {
    let mut meta = BTreeMap::new();
    let mut column_aliases = BTreeMap::new();
    let mut columns: Option<Vec<String>> = None;
    let mut wavelengths = Vec::new();
    let mut values: Vec<Vec<f64>> = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let line_no = index + 1;
        if let Some(rest) = line.strip_prefix('#') {
            let (key, value) = rest
                .split_once(':')
                .unwrap_or_else(|| panic!("data/{file} line {line_no}: expected '# key: value'"));
            let (key, value) = (key.trim().to_string(), value.trim().to_string());
            if key == "column-aliases" {
                let mut parts = value.split(';').map(|s| s.trim().to_string());
                let column = parts.next().unwrap_or_default();
                column_aliases.insert(column, parts.filter(|s| !s.is_empty()).collect());
            } else {
                meta.insert(key, value);
            }
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        match &columns {
            None => {
                assert_eq!(
                    cells[0], "wavelength_nm",
                    "data/{file} line {line_no}: header"
                );
                columns = Some(cells[1..].iter().map(|s| s.to_string()).collect());
                values = vec![Vec::new(); cells.len() - 1];
            }
            Some(names) => {
                assert_eq!(
                    cells.len(),
                    names.len() + 1,
                    "data/{file} line {line_no}: ragged row"
                );
                let number = |cell: &str, column: usize| -> f64 {
                    let v: f64 = cell.parse().unwrap_or_else(|_| {
                        panic!("data/{file} line {line_no} column {column}: not a number: {cell:?}")
                    });
                    assert!(
                        v.is_finite(),
                        "data/{file} line {line_no} column {column}: not finite"
                    );
                    v
                };
                let w = number(cells[0], 1);
                if let Some(&last) = wavelengths.last() {
                    assert!(
                        w > last,
                        "data/{file} line {line_no}: wavelengths must increase"
                    );
                }
                wavelengths.push(w);
                for (j, cell) in cells[1..].iter().enumerate() {
                    values[j].push(number(cell, j + 2));
                }
            }
        }
    }
    Table {
        file: file.to_string(),
        meta,
        column_aliases,
        columns: columns.unwrap_or_else(|| panic!("data/{file}: no header row")),
        wavelengths,
        values,
    }
}

fn floats(out: &mut String, name: &str, values: &[f64]) {
    write!(out, "static {name}: [f64; {}] = [", values.len()).unwrap();
    for v in values {
        // `{:?}` prints the shortest string that parses back to `v`.
        write!(out, "{v:?},").unwrap();
    }
    out.push_str("];\n");
}

fn strs(values: &[String]) -> String {
    let items: Vec<String> = values.iter().map(|s| format!("{s:?}")).collect();
    format!("&[{}]", items.join(", "))
}

fn variant(table: &Table, key: &str, options: &[(&str, &str)]) -> String {
    let value = table
        .meta
        .get(key)
        .unwrap_or_else(|| panic!("data/{}: missing '# {key}:'", table.file));
    options
        .iter()
        .find(|(k, _)| k == value)
        .map(|(_, v)| v.to_string())
        .unwrap_or_else(|| panic!("data/{}: unknown {key} {value:?}", table.file))
}

/// Rows `name,observer,x,y` after `#` lines and the header.
fn chromaticities(file: &str, text: &str, out: &mut String) {
    let mut header_seen = false;
    for (index, line) in text.lines().enumerate() {
        if line.starts_with('#') {
            continue;
        }
        if !header_seen {
            assert_eq!(line, "illuminant,observer,x,y", "data/{file}: header");
            header_seen = true;
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 4, "data/{file} line {}: 4 cells", index + 1);
        let number = |s: &str| -> f64 {
            s.parse()
                .unwrap_or_else(|_| panic!("data/{file} line {}: {s:?}", index + 1))
        };
        writeln!(
            out,
            "    ({:?}, {:?}, {:?}, {:?}),",
            cells[0],
            cells[1],
            number(cells[2]),
            number(cells[3])
        )
        .unwrap();
    }
}

fn main() {
    println!("cargo:rerun-if-changed=data");
    let mut files: Vec<_> = fs::read_dir("data")
        .expect("data/ directory")
        .map(|e| e.expect("data/ entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "csv"))
        .collect();
    files.sort();
    // Tables of chromaticities (not spectra) have their own layout.
    let (chromaticity_files, files): (Vec<_>, Vec<_>) = files.into_iter().partition(|p| {
        p.file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with("chromaticities-"))
    });

    let mut out = String::from(
        "// @generated by build.rs from data/*.csv; do not edit. Regenerate the CSV\n\
         // files with `python-check/generate_data.py`.\n\n",
    );
    let mut entries = String::new();
    for (t, path) in files.iter().enumerate() {
        println!("cargo:rerun-if-changed={}", path.display());
        let file = path.file_name().unwrap().to_string_lossy().to_string();
        let table = parse(
            &file,
            &fs::read_to_string(path).expect("readable data file"),
        );
        floats(&mut out, &format!("W{t}"), &table.wavelengths);
        for (c, column) in table.values.iter().enumerate() {
            floats(&mut out, &format!("V{t}_{c}"), column);
        }
        let meta = |key: &str| table.meta.get(key).cloned().unwrap_or_default();
        let aliases: Vec<String> = meta("aliases")
            .split(';')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect();
        let prefix = table.meta.get("columns-are-datasets").cloned();
        let column_aliases: Vec<String> = table
            .columns
            .iter()
            .map(|c| {
                strs(
                    table
                        .column_aliases
                        .get(c)
                        .map(Vec::as_slice)
                        .unwrap_or(&[]),
                )
            })
            .collect();
        let column_refs: Vec<String> = (0..table.values.len())
            .map(|c| format!("&V{t}_{c}"))
            .collect();
        let kind = variant(
            &table,
            "kind",
            &[
                ("cmfs-xyz", "DatasetKind::CmfsXyz"),
                ("cmfs-rgb", "DatasetKind::CmfsRgb"),
                ("lef", "DatasetKind::LuminousEfficiency"),
                ("illuminant", "DatasetKind::Illuminant"),
                ("basis", "DatasetKind::Basis"),
                ("reflectance", "DatasetKind::Reflectance"),
            ],
        );
        let interpolator = variant(
            &table,
            "interpolator",
            &[
                ("linear", "Interpolator::Linear"),
                ("sprague", "Interpolator::Cie167"),
                ("cubic", "Interpolator::CubicSpline"),
            ],
        );
        let extrapolator = variant(
            &table,
            "extrapolator",
            &[
                ("constant", "Extrapolator::Constant"),
                ("linear", "Extrapolator::Linear"),
            ],
        );
        writeln!(
            entries,
            "    Table {{ file: {file:?}, name: {name:?}, aliases: {aliases}, title: {title:?}, \
             publication: {publication:?}, source: {source:?}, kind: {kind}, \
             interpolator: {interpolator}, extrapolator: {extrapolator}, \
             columns: {columns}, column_aliases: &[{column_aliases}], \
             columns_are_datasets: {cad}, column_prefix: {prefix:?}, \
             wavelengths: &W{t}, values: &[{values}] }},",
            name = meta("name"),
            aliases = strs(&aliases),
            title = meta("title"),
            publication = meta("publication"),
            source = meta("source"),
            columns = strs(&table.columns),
            column_aliases = column_aliases.join(", "),
            cad = prefix.is_some(),
            prefix = prefix.as_deref().filter(|p| *p != "-").unwrap_or(""),
            values = column_refs.join(", "),
        )
        .unwrap();
    }
    writeln!(
        out,
        "\npub(crate) static TABLES: &[Table] = &[\n{entries}];"
    )
    .unwrap();
    let mut rows = String::new();
    for path in &chromaticity_files {
        println!("cargo:rerun-if-changed={}", path.display());
        let file = path.file_name().unwrap().to_string_lossy().to_string();
        chromaticities(
            &file,
            &fs::read_to_string(path).expect("readable data file"),
            &mut rows,
        );
    }
    writeln!(
        out,
        "\n/// (illuminant, observer, x, y) rows of data/chromaticities-*.csv.\n\
         pub(crate) static CHROMATICITIES: &[(&str, &str, f64, f64)] = &[\n{rows}];"
    )
    .unwrap();
    let dest = Path::new(&std::env::var("OUT_DIR").unwrap()).join("datasets.rs");
    fs::write(dest, out).expect("write generated datasets");
}
