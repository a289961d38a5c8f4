//! The documentation cannot go stale: README.md's quick start prints what it
//! shows, its Rust example is examples/quick_start.rs and prints what it
//! shows, and docs/cli.md is the `--help` of every command.
//!
//! `TRISTIM_WRITE_DOCS=1 cargo test --test cli docs::` rewrites docs/cli.md
//! from the binary instead of failing on a difference.

use std::cell::RefCell;
use std::fmt::Write as _;

use super::*;

fn repository() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(relative: &str) -> String {
    std::fs::read_to_string(repository().join(relative))
        .unwrap_or_else(|e| panic!("reading {relative}: {e}"))
}

/// The text of README.md's `## heading` section, up to the next `## `.
fn readme_section(readme: &str, heading: &str) -> String {
    let start = readme
        .find(&format!("\n## {heading}\n"))
        .unwrap_or_else(|| panic!("README.md has no `## {heading}` section"));
    let body = &readme[start + 1..];
    let end = body[3..].find("\n## ").map_or(body.len(), |i| i + 4);
    body[..end].to_string()
}

/// The fenced blocks of `language` in `text`, each as its lines.
fn fenced_blocks(text: &str, language: &str) -> Vec<Vec<String>> {
    let mut blocks = Vec::new();
    let mut current: Option<Vec<String>> = None;
    for line in text.lines() {
        match current.as_mut() {
            None if line == format!("```{language}") => current = Some(Vec::new()),
            Some(_) if line == "```" => blocks.push(current.take().unwrap()),
            Some(block) => block.push(line.to_string()),
            None => {}
        }
    }
    assert!(current.is_none(), "an unclosed ```{language} block");
    blocks
}

/// One quick-start command and the lines the README shows it printing.
struct Example {
    command: String,
    shown: Vec<String>,
}

/// The `$ command` lines of the README's quick start and the output under each.
fn quick_start_examples(readme: &str) -> Vec<Example> {
    let section = readme_section(readme, "Quick start");
    let mut examples: Vec<Example> = Vec::new();
    for block in fenced_blocks(&section, "console") {
        for line in block {
            if let Some(command) = line.strip_prefix("$ ") {
                examples.push(Example {
                    command: command.to_string(),
                    shown: Vec::new(),
                });
            } else {
                let example = examples
                    .last_mut()
                    .unwrap_or_else(|| panic!("output {line:?} before any `$ ` command"));
                example.shown.push(line);
            }
        }
    }
    examples
}

/// Whether a printed line is the one shown. Only the render's wall-clock
/// time may differ: `tristim: rendered in 1.583 s` matches any time.
fn line_matches(shown: &str, printed: &str) -> bool {
    const TIMED: (&str, &str) = ("tristim: rendered in ", " s");
    match (
        shown
            .strip_prefix(TIMED.0)
            .and_then(|s| s.strip_suffix(TIMED.1)),
        printed
            .strip_prefix(TIMED.0)
            .and_then(|s| s.strip_suffix(TIMED.1)),
    ) {
        (Some(_), Some(seconds)) => seconds.parse::<f64>().is_ok_and(|s| s >= 0.0),
        _ => shown == printed,
    }
}

/// Each quick-start command, run by `sh` from the repository's root with the
/// tested `tristim` first on PATH, stderr merged into stdout as a terminal
/// shows them. The README writes its files under /tmp/; the test writes
/// them into a directory of its own instead, and checks they were written.
#[test]
fn readme_quick_start_prints_what_the_readme_shows() {
    let readme = read("README.md");
    let examples = quick_start_examples(&readme);
    assert!(
        examples.len() >= 5,
        "the quick start has {} commands",
        examples.len()
    );
    let bin = Path::new(env!("CARGO_BIN_EXE_tristim")).parent().unwrap();
    let path = match std::env::var_os("PATH") {
        Some(p) => std::env::join_paths(
            std::iter::once(bin.to_path_buf()).chain(std::env::split_paths(&p)),
        )
        .unwrap(),
        None => bin.as_os_str().to_owned(),
    };
    let dir = TempDir::new("readme");
    let private = format!("{}/", dir.path().display());
    for example in &examples {
        assert!(
            example.command.starts_with("tristim ") || example.command.contains("| tristim "),
            "a quick-start command that does not run tristim: {}",
            example.command
        );
        let command = example.command.replace("/tmp/", &private);
        let out = Command::new("sh")
            .arg("-c")
            .arg(format!("exec 2>&1\n{command}"))
            .current_dir(repository())
            .env("PATH", &path)
            .stdin(Stdio::null())
            .output()
            .expect("run sh");
        let printed = String::from_utf8(out.stdout).expect("UTF-8 output");
        assert!(
            out.status.success(),
            "`{}` exited {:?}:\n{printed}",
            example.command,
            out.status.code()
        );
        let printed: Vec<&str> = printed.lines().collect();
        let same = printed.len() == example.shown.len()
            && example
                .shown
                .iter()
                .zip(&printed)
                .all(|(s, p)| line_matches(s, p));
        assert!(
            same,
            "`{}` printed\n{}\nwhere README.md shows\n{}",
            example.command,
            printed.join("\n"),
            example.shown.join("\n")
        );
        for word in example.command.split_whitespace() {
            if let Some(name) = word.trim_matches('"').strip_prefix("/tmp/") {
                assert!(
                    dir.path().join(name).is_file(),
                    "`{}` did not write /tmp/{name}",
                    example.command
                );
            }
        }
    }
}

#[test]
fn line_matching_allows_only_the_render_time_to_differ() {
    assert!(line_matches("a,b", "a,b"));
    assert!(!line_matches("a,b", "a,c"));
    assert!(line_matches(
        "tristim: rendered in 1.583 s",
        "tristim: rendered in 12.5 s"
    ));
    assert!(!line_matches(
        "tristim: rendered in 1.583 s",
        "tristim: rendered in soon s"
    ));
    assert!(!line_matches("tristim: rendered in 1.583 s", "1.583"));
}

thread_local! {
    static EXAMPLE_OUTPUT: RefCell<String> = const { RefCell::new(String::new()) };
}

/// examples/quick_start.rs compiled into this test, its `println!` writing
/// into [`EXAMPLE_OUTPUT`] (a `macro_rules!` in scope shadows std's).
mod quick_start {
    macro_rules! println {
        ($($arg:tt)*) => {
            super::EXAMPLE_OUTPUT.with(|out| {
                let mut out = out.borrow_mut();
                std::fmt::Write::write_fmt(&mut *out, format_args!($($arg)*)).unwrap();
                out.push('\n');
            })
        };
    }

    include!("../../examples/quick_start.rs");

    /// What the example prints.
    pub(super) fn output() -> String {
        main().expect("examples/quick_start.rs succeeds");
        super::EXAMPLE_OUTPUT.with(|out| out.take())
    }
}

/// README.md's Rust example is examples/quick_start.rs from its first `use`
/// (so it compiles, under `cargo test`'s build of the examples), and the
/// output shown after it is what the example prints.
#[test]
fn readme_rust_example_is_the_quick_start_example_and_prints_what_it_shows() {
    let readme = read("README.md");
    let section = readme_section(&readme, "From Rust");
    let code = fenced_blocks(&section, "rust");
    let shown = fenced_blocks(&section, "text");
    assert_eq!(
        (code.len(), shown.len()),
        (1, 1),
        "the From Rust section has one rust block and one text block"
    );
    let source = read("examples/quick_start.rs");
    let from_use = &source[source.find("\nuse ").expect("a use line") + 1..];
    let example: Vec<&str> = from_use.lines().collect();
    assert_eq!(
        code[0], example,
        "README.md's Rust example differs from examples/quick_start.rs (from its first `use`)"
    );
    let printed = quick_start::output();
    assert_eq!(
        printed.lines().collect::<Vec<_>>(),
        shown[0],
        "examples/quick_start.rs prints otherwise than README.md shows"
    );
}

/// The line of docs/cli.md after which everything is generated.
const GENERATED_MARKER: &str = "<!-- Everything below is generated by tests/cli/docs.rs from `tristim ... --help`; \
     do not edit it. Regenerate: TRISTIM_WRITE_DOCS=1 cargo test --test cli docs:: -->";

/// The subcommands listed under `Commands:` in a help text (without `help`).
fn subcommands(help: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut inside = false;
    for line in help.lines() {
        if line == "Commands:" {
            inside = true;
        } else if inside {
            if line.trim().is_empty() {
                break;
            }
            // A description wrapped onto its own line is indented further.
            let Some(entry) = line.strip_prefix("  ") else {
                continue;
            };
            let name = entry.split_whitespace().next().unwrap_or_default();
            if !entry.starts_with(' ') && name != "help" {
                names.push(name.to_string());
            }
        }
    }
    names
}

/// `tristim <path> --help` for `path` and every subcommand under it, depth
/// first in the order the help lists them.
fn help_tree(path: &mut Vec<String>, pages: &mut Vec<(String, String)>) {
    let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
    args.push("--help");
    let help = assert_success(&run(&args));
    let children = subcommands(&help);
    let name = std::iter::once("tristim")
        .chain(path.iter().map(String::as_str))
        .collect::<Vec<_>>()
        .join(" ");
    pages.push((name, help));
    for child in children {
        path.push(child);
        help_tree(path, pages);
        path.pop();
    }
}

/// GitHub's anchor for a heading of plain words.
fn anchor(heading: &str) -> String {
    heading.replace(' ', "-").to_lowercase()
}

/// The generated part of docs/cli.md: an index, then each command's help.
fn cli_reference() -> String {
    let mut pages = Vec::new();
    help_tree(&mut Vec::new(), &mut pages);
    let mut text = String::from("\n## Index\n\n");
    for (name, _) in &pages {
        let depth = name.matches(' ').count();
        let indent = "  ".repeat(depth.saturating_sub(1));
        writeln!(text, "{indent}- [{name}](#{})", anchor(name)).unwrap();
    }
    for (name, help) in &pages {
        write!(text, "\n## {name}\n\n```text\n{}\n```\n", help.trim_end()).unwrap();
    }
    text
}

#[test]
fn docs_cli_md_is_the_help_of_every_command() {
    let file = repository().join("docs/cli.md");
    let current = read("docs/cli.md");
    let (head, _) = current
        .split_once(GENERATED_MARKER)
        .unwrap_or_else(|| panic!("docs/cli.md lacks its marker line {GENERATED_MARKER}"));
    let fresh = format!("{head}{GENERATED_MARKER}\n{}", cli_reference());
    if std::env::var_os("TRISTIM_WRITE_DOCS").is_some_and(|v| v == "1") {
        if fresh != current {
            std::fs::write(&file, &fresh).expect("write docs/cli.md");
        }
        return;
    }
    if fresh != current {
        let (n, (was, now)) = current
            .lines()
            .zip(fresh.lines())
            .enumerate()
            .find(|(_, (a, b))| a != b)
            .unwrap_or((
                current.lines().count().min(fresh.lines().count()),
                ("(end of file)", "(end of file)"),
            ));
        panic!(
            "docs/cli.md is not the binary's help (first difference at line {}:\n  file:   {was}\n  binary: {now}\n); \
             regenerate it: TRISTIM_WRITE_DOCS=1 cargo test --test cli docs::",
            n + 1
        );
    }
}

#[test]
fn subcommands_are_read_from_the_commands_section_only() {
    let help = "About\n\nUsage: tristim <COMMAND>\n\nCommands:\n  spectrum  Spectra\n  \
                render    Render a scene, with a description\n            wrapped here\n  \
                help      Print this message\n\nOptions:\n  -h, --help  Print help\n";
    assert_eq!(subcommands(help), ["spectrum", "render"]);
    assert!(subcommands("Usage: tristim cct [OPTIONS]\n\nOptions:\n  -h\n").is_empty());
}
