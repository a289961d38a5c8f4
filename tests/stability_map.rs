//! docs/stability.md is what the code does: this regenerates the stability
//! map in memory, by the same code as `examples/stability_map.rs`
//! (`examples/support/stability.rs`), and fails where it departs from the
//! committed document, printing the first differing lines and the commands
//! that regenerate it.
//!
//! Values are printed rounded to 12 significant digits (see
//! `examples/support/stability.rs`), which absorbs the last-ulp differences
//! between the library's SIMD and scalar paths (about 1e-15 relative), so
//! the document is the same on every CPU. A value that lies within such a
//! difference of a 12-digit rounding boundary could still print one unit
//! apart in the 12th digit, so a line that differs passes if its text is
//! the same and every number in it is within [`VALUE_REL_TOLERANCE`].

#[path = "../examples/support/stability.rs"]
mod stability;

use std::path::Path;

/// Two printings of one value may differ by one unit in the 12th
/// significant digit (see the module docs): 1e-11 relative, with margin.
const VALUE_REL_TOLERANCE: f64 = 1e-10;

/// `line` split into its text and its numbers (runs that parse as f64).
fn split_numbers(line: &str) -> (String, Vec<f64>) {
    let mut text = String::new();
    let mut numbers = Vec::new();
    let mut token = String::new();
    let flush = |token: &mut String, text: &mut String, numbers: &mut Vec<f64>| {
        if !token.is_empty() {
            match token.parse::<f64>() {
                Ok(v) if token.chars().any(|c| c.is_ascii_digit()) => {
                    numbers.push(v);
                    text.push('#');
                }
                _ => text.push_str(token),
            }
            token.clear();
        }
    };
    for c in line.chars() {
        if c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e') {
            token.push(c);
        } else {
            flush(&mut token, &mut text, &mut numbers);
            text.push(c);
        }
    }
    flush(&mut token, &mut text, &mut numbers);
    (text, numbers)
}

/// Whether two lines say the same up to [`VALUE_REL_TOLERANCE`] in their numbers.
fn same_within_tolerance(a: &str, b: &str) -> bool {
    let ((ta, na), (tb, nb)) = (split_numbers(a), split_numbers(b));
    ta == tb
        && na.len() == nb.len()
        && na
            .iter()
            .zip(&nb)
            .all(|(x, y)| x == y || (x - y).abs() <= VALUE_REL_TOLERANCE * x.abs().max(y.abs()))
}

#[test]
fn lines_differing_in_the_twelfth_digit_are_the_same() {
    assert!(same_within_tolerance(
        "| a | `1` | 6504.31167504, 0.00320687055259 | x |",
        "| a | `1` | 6504.31167505, 0.00320687055259 | x |"
    ));
    assert!(!same_within_tolerance(
        "| a | `1` | 6504.31167504 | x |",
        "| a | `1` | 6504.31167604 | x |"
    ));
    assert!(!same_within_tolerance("error: foo 1", "error: bar 1"));
}

fn regenerate_hint() -> String {
    format!(
        "regenerate with:\n    {}\n    {}\n    {}",
        stability::REGENERATE,
        stability::REGENERATE_CS,
        stability::REGENERATE
    )
}

#[test]
fn stability_map_matches_the_code() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let (cases, doc) = stability::generate(root);
    let committed = std::fs::read_to_string(root.join("docs/stability.md"))
        .unwrap_or_else(|e| panic!("docs/stability.md: {e}; {}", regenerate_hint()));
    if committed != doc {
        let mut report = String::new();
        let (a, b): (Vec<&str>, Vec<&str>) = (committed.lines().collect(), doc.lines().collect());
        let mut shown = 0;
        for i in 0..a.len().max(b.len()) {
            let (x, y) = (a.get(i).copied(), b.get(i).copied());
            let same = match (x, y) {
                (Some(x), Some(y)) => same_within_tolerance(x, y),
                _ => false,
            };
            if !same {
                report.push_str(&format!(
                    "line {}:\n  committed: {}\n  the code:  {}\n",
                    i + 1,
                    x.unwrap_or("(end of file)"),
                    y.unwrap_or("(end of file)")
                ));
                shown += 1;
                if shown == 8 {
                    break;
                }
            }
        }
        assert!(
            report.is_empty(),
            "docs/stability.md departs from what the code returns ({} cases):\n{report}{}",
            cases.len(),
            regenerate_hint()
        );
    }
}

#[test]
fn stability_cases_json_is_the_case_table() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cases = stability::cases();
    let committed = std::fs::read_to_string(root.join("docs/stability/cases.json"))
        .unwrap_or_else(|e| panic!("docs/stability/cases.json: {e}; {}", regenerate_hint()));
    assert!(
        committed == stability::cases_json(&cases),
        "docs/stability/cases.json is not the case table in examples/support/stability.rs; {}",
        regenerate_hint()
    );
}

#[test]
fn stability_map_has_colour_science_for_every_case() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let json = std::fs::read_to_string(root.join("docs/stability/colour_science.json"))
        .unwrap_or_else(|e| {
            panic!(
                "docs/stability/colour_science.json: {e}; {}",
                regenerate_hint()
            )
        });
    let (version, answers) = stability::read_colour_science(&json);
    assert_eq!(version, "0.4.7", "the map is against colour-science 0.4.7");
    let missing: Vec<String> = stability::cases()
        .iter()
        .map(|c| c.key())
        .filter(|k| !answers.contains_key(k))
        .take(5)
        .collect();
    assert!(
        missing.is_empty(),
        "colour-science's answer is not recorded for {missing:?} (and maybe more); {}",
        regenerate_hint()
    );
}
