//! Writes the stability map: `docs/stability.md` and the case list
//! `docs/stability/cases.json` that `python-check/stability_cs.py` reads.
//!
//! ```text
//! cargo run --release --example stability_map -- --write docs/stability.md
//! python-check/.venv/bin/python python-check/stability_cs.py
//! cargo run --release --example stability_map -- --write docs/stability.md
//! ```
//!
//! Without `--write` it prints the document. The logic is in
//! `examples/support/stability.rs`, which `tests/stability_map.rs` shares.

#[path = "support/stability.rs"]
mod stability;

use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let (cases, doc) = stability::generate(root);
    match args.as_slice() {
        [] => print!("{doc}"),
        [flag, out] if flag == "--write" => {
            let dir = root.join("docs/stability");
            std::fs::create_dir_all(&dir).expect("docs/stability");
            std::fs::write(dir.join("cases.json"), stability::cases_json(&cases))
                .expect("docs/stability/cases.json");
            std::fs::write(out, &doc).unwrap_or_else(|e| panic!("cannot write {out}: {e}"));
            eprintln!(
                "wrote {out} ({} cases) and docs/stability/cases.json",
                cases.len()
            );
        }
        _ => {
            eprintln!("usage: stability_map [--write docs/stability.md]");
            std::process::exit(2);
        }
    }
}
