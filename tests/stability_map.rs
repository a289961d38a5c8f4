//! docs/stability.md is what the code does: this regenerates the stability
//! map in memory, by the same code as `examples/stability_map.rs`
//! (`examples/support/stability.rs`), and fails where it departs from the
//! committed document, printing the first differing lines and the commands
//! that regenerate it.
//!
//! Values are compared as printed: rounded to 12 significant digits (see
//! `examples/support/stability.rs`), which absorbs the last-ulp differences
//! between the library's SIMD and scalar paths, so the document is the same
//! on every CPU.

#[path = "../examples/support/stability.rs"]
mod stability;

use std::path::Path;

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
            if x != y {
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
        panic!(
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
