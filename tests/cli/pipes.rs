//! CSV in and out of the colour commands, as pipes use them: an optional
//! header line, `#` comments and blank lines, comma, tab or whitespace
//! separators, a byte-order mark; `--on-error stop|skip|nan`; `--header`
//! and `--digits` on the way out, so one command's output is the next one's
//! input.

use super::*;

/// Every command of this file that reads colours from stdin, with a line it
/// takes and the fields of that line.
const COMMANDS: &[(&[&str], &str)] = &[
    (&["convert", "--from", "srgb", "--to", "lab"], "0.8,0.2,0.1"),
    (&["delta-e"], "50,0,0,52,1,-1"),
    (
        &["adapt", "--from-white", "D65", "--to-white", "D50"],
        "0.2,0.3,0.4",
    ),
    (&["dominant-wavelength"], "0.5,0.3"),
    (&["cct"], "0.4,0.38"),
    (&["gamut", "inside", "srgb"], "0.3,0.5"),
    (&["gamut", "clip", "srgb"], "0.7,0.3"),
];

#[test]
fn a_first_line_of_names_is_a_header_and_one_with_a_number_is_an_error() {
    for (command, line) in COMMANDS {
        let plain = assert_success(&run_with_stdin(command, &format!("{line}\n")));
        let n = line.split(',').count();
        let header: Vec<String> = (1..=n).map(|i| format!("c{i}")).collect();
        let with_header = assert_success(&run_with_stdin(
            command,
            &format!("{}\n{line}\n", header.join(",")),
        ));
        assert_eq!(plain, with_header, "{command:?}");
        // A header with a number in it is data, and so an error naming it.
        let mut mixed = header.clone();
        mixed[n - 1] = "0.5".into();
        let err = assert_data_error(&run_with_stdin(
            command,
            &format!("{}\n{line}\n", mixed.join(",")),
        ));
        assert!(
            err.contains("<stdin> line 1, field 1: \"c1\" is not a finite number"),
            "{command:?}: {err}"
        );
    }
}

#[test]
fn comments_and_blank_lines_are_skipped_and_line_numbers_kept() {
    for (command, line) in COMMANDS {
        let plain = assert_success(&run_with_stdin(command, &format!("{line}\n{line}\n")));
        let commented = assert_success(&run_with_stdin(
            command,
            &format!("# measured 2024\n\n{line}\n   \n  # again\n{line}\n"),
        ));
        assert_eq!(plain, commented, "{command:?}");
        // An error after them names the line as a text editor counts it.
        let out = run_with_stdin(command, &format!("# note\n\n{line}\nnope\n"));
        let err = assert_clean_failure_allowing_output(&out);
        assert_eq!(out.status.code(), Some(1), "{command:?}: {err}");
        assert!(err.contains("<stdin> line 4"), "{command:?}: {err}");
    }
}

#[test]
fn fields_may_be_separated_by_commas_tabs_or_spaces() {
    for (command, line) in COMMANDS {
        let comma = assert_success(&run_with_stdin(command, &format!("{line}\n")));
        for sep in ["\t", " ", "  ", ", "] {
            let text = format!("{}\n", line.split(',').collect::<Vec<_>>().join(sep));
            assert_eq!(
                assert_success(&run_with_stdin(command, &text)),
                comma,
                "{command:?} with {sep:?}"
            );
        }
        // A tab-separated header is a header.
        let n = line.split(',').count();
        let header = vec!["name"; n].join("\t");
        let text = format!("{header}\n{}\n", line.replace(',', "\t"));
        assert_eq!(assert_success(&run_with_stdin(command, &text)), comma);
    }
}

#[test]
fn a_byte_order_mark_is_dropped_before_a_header_or_data() {
    for (command, line) in COMMANDS {
        let plain = assert_success(&run_with_stdin(command, &format!("{line}\n")));
        let n = line.split(',').count();
        let header = ["a", "b", "c", "d", "e", "f"][..n].join(",");
        for text in [
            format!("\u{feff}{line}\n"),
            format!("\u{feff}{header}\n{line}\n"),
        ] {
            assert_eq!(
                assert_success(&run_with_stdin(command, &text)),
                plain,
                "{command:?}: {text:?}"
            );
        }
    }
}

#[test]
fn on_error_stop_is_the_default_and_ends_at_the_first_bad_line() {
    for (command, line) in COMMANDS {
        let input = format!("{line}\nbad\n{line}\n");
        let out = run_with_stdin(command, &input);
        let mut stop = command.to_vec();
        stop.extend(["--on-error", "stop"]);
        let explicit = run_with_stdin(&stop, &input);
        assert_eq!(out.stdout, explicit.stdout);
        assert_eq!(out.stderr, explicit.stderr);
        let err = assert_clean_failure_allowing_output(&out);
        assert_eq!(out.status.code(), Some(1), "{command:?}: {err}");
        assert!(err.contains("<stdin> line 2"), "{command:?}: {err}");
        // Only the line before the bad one was answered.
        assert_eq!(stdout(&out).lines().count(), 1, "{command:?}");
    }
}

#[test]
fn on_error_skip_leaves_bad_lines_out_names_them_and_exits_1() {
    for (command, line) in COMMANDS {
        let good = assert_success(&run_with_stdin(command, &format!("{line}\n")));
        let mut args = command.to_vec();
        args.extend(["--on-error", "skip"]);
        let out = run_with_stdin(&args, &format!("{line}\nbad\n{line}\n1,2,x\n{line}\n"));
        assert_eq!(out.status.code(), Some(1), "{command:?}");
        assert_eq!(stdout(&out), good.repeat(3), "{command:?}");
        let err = stderr(&out);
        assert!(!err.contains("panicked"), "{err}");
        let warnings: Vec<&str> = err
            .lines()
            .filter(|l| l.starts_with("tristim: warning: "))
            .collect();
        assert_eq!(warnings.len(), 2, "{command:?}: {err}");
        assert!(warnings[0].contains("<stdin> line 2"), "{err}");
        assert!(warnings[0].ends_with("(skipped)"), "{err}");
        assert!(warnings[1].contains("<stdin> line 4"), "{err}");
        let last = err.lines().last().unwrap();
        assert_eq!(
            last,
            "tristim: error: 2 of 5 data lines had errors and were left out (<stdin> lines 2, 4)",
            "{command:?}"
        );
    }
}

#[test]
fn on_error_nan_keeps_one_output_line_per_input_line() {
    for (command, line) in COMMANDS {
        let good = assert_success(&run_with_stdin(command, &format!("{line}\n")));
        let mut args = command.to_vec();
        args.extend(["--on-error", "nan"]);
        let out = run_with_stdin(&args, &format!("{line}\nbad\n{line}\n"));
        assert_eq!(out.status.code(), Some(1), "{command:?}");
        let text = stdout(&out);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3, "{command:?}: {text}");
        assert_eq!(lines[0], good.trim_end());
        assert_eq!(lines[2], good.trim_end());
        // As many NaN fields as a good answer has fields.
        let fields = good.trim_end().split(',').count();
        assert_eq!(lines[1], vec!["NaN"; fields].join(","), "{command:?}");
        let err = stderr(&out);
        assert!(err.contains("(NaN printed)"), "{err}");
        assert!(
            err.ends_with(
                "tristim: error: 1 of 3 data lines had errors and were printed as NaN \
                 (<stdin> line 2)\n"
            ),
            "{command:?}: {err}"
        );
    }
}

#[test]
fn header_prints_the_column_names() {
    for (args, want) in [
        (&["convert", "--from", "srgb", "--to", "lab"][..], "L,a,b"),
        (&["convert", "--from", "srgb", "--to", "xyz"], "X,Y,Z"),
        (&["convert", "--from", "srgb", "--to", "xyy"], "x,y,Y"),
        (&["convert", "--from", "srgb", "--to", "lch"], "L,C,h"),
        (
            &["convert", "--from", "srgb", "--to", "uv1976"],
            "u_prime,v_prime,L",
        ),
        (&["convert", "--from", "srgb", "--to", "uv1960"], "u,v,Y"),
        (
            &["convert", "--from", "srgb", "--to", "display-p3"],
            "R,G,B",
        ),
        (&["convert", "--from", "srgb", "--to", "cmyk"], "C,M,Y,K"),
        (&["convert", "--from", "srgb", "--to", "hex"], "hex"),
        (&["delta-e"], "delta_E"),
        (
            &["adapt", "--from-white", "D65", "--to-white", "D50"],
            "X,Y,Z",
        ),
        (&["dominant-wavelength"], "wavelength_nm,x,y"),
        (&["cct"], "CCT,Duv"),
        (&["gamut", "inside", "srgb"], "position"),
        (&["gamut", "clip", "srgb"], "x,y"),
    ] {
        let values: &[&str] = match args[0] {
            "convert" | "adapt" => &["0.5", "0.4", "0.3"],
            "delta-e" => &["50", "0", "0", "52", "1", "-1"],
            _ => &["0.4", "0.38"],
        };
        let mut plain = args.to_vec();
        plain.extend(values);
        let without = assert_success(&run(&plain));
        let mut with = args.to_vec();
        with.push("--header");
        with.extend(values);
        assert_eq!(
            assert_success(&run(&with)),
            format!("{want}\n{without}"),
            "{args:?}"
        );
    }
    let area = assert_success(&run(&["gamut", "area", "--header", "srgb"]));
    assert!(area.starts_with("name,area_xy,area_uv\nsrgb,"), "{area}");
    let coverage = assert_success(&run(&["gamut", "coverage", "--header", "srgb", "rec2020"]));
    assert!(coverage.starts_with("coverage\n"), "{coverage}");
    // Without --header, no command prints one.
    assert!(!assert_success(&run(&["gamut", "area", "srgb"])).contains("area_xy"));
}

#[test]
fn output_with_a_header_pipes_into_the_next_command() {
    // sRGB → XYZ → CCT, and sRGB → Lab → sRGB, each step printing its header.
    let xyz = assert_success(&run_with_stdin(
        &["convert", "--from", "srgb", "--to", "xyz", "--header"],
        "R,G,B\n1,1,1\n1,0.9,0.8\n",
    ));
    assert!(xyz.starts_with("X,Y,Z\n"), "{xyz}");
    let cct = assert_success(&run_with_stdin(
        &["cct", "--input", "xyz", "--header"],
        &xyz,
    ));
    let lines: Vec<&str> = cct.lines().collect();
    assert_eq!(lines[0], "CCT,Duv");
    assert_eq!(lines.len(), 3);
    // sRGB white is D65: a CCT of about 6504 K.
    let t: f64 = lines[1].split(',').next().unwrap().parse().unwrap();
    assert!((t - 6504.0).abs() < 1.0, "{t}");
    let lab = assert_success(&run_with_stdin(
        &["convert", "--from", "srgb", "--to", "lab", "--header"],
        "0.8,0.2,0.1\n",
    ));
    let back = assert_success(&run_with_stdin(
        &["convert", "--from", "lab", "--to", "srgb"],
        &lab,
    ));
    for (v, want) in back.trim().split(',').zip([0.8, 0.2, 0.1]) {
        let v: f64 = v.parse().unwrap();
        assert!((v - want).abs() < 5e-4, "{back}");
    }
}

#[test]
fn digits_sets_significant_digits_and_the_default_round_trips() {
    let full = assert_success(&run(&["cct", "0.4", "0.38"]));
    let short = assert_success(&run(&["cct", "--digits", "4", "0.4", "0.38"]));
    // Each value rounded to 4 significant digits in decimal, then printed
    // in the shortest form that reads back (the library's format_f64).
    let want: Vec<String> = full
        .trim()
        .split(',')
        .map(|f| {
            let v: f64 = f.parse().unwrap();
            let rounded: f64 = format!("{v:.3e}").parse().unwrap();
            tristimulus::spectrum::io::format_f64(rounded)
        })
        .collect();
    assert_eq!(short.trim(), want.join(","), "from {full}");
    assert!(short.trim().len() < full.trim().len(), "{short} {full}");
    // The default is the shortest round-trip form: it parses back to the
    // library's number exactly (tests/cli/main.rs checks the values).
    for f in full.trim().split(',') {
        let v: f64 = f.parse().unwrap();
        assert_eq!(tristimulus::spectrum::io::format_f64(v), f);
    }
    for bad in ["0", "18", "x"] {
        let err = assert_usage_error(&run(&["cct", "--digits", bad, "0.4", "0.38"]));
        assert!(err.contains("--digits"), "{err}");
    }
}
