//! Hostile input: streams. Stdin without newlines, over-long lines, bytes
//! that are not UTF-8, byte-order marks, headers and comments; files that are
//! devices, FIFOs or directories; and errors that name the line, field or
//! flag at fault with the exit code of its kind (1 data, 2 usage).

use std::fs::File;
use std::time::{Duration, Instant};

use super::*;

/// Every command that reads CSV lines from stdin, as a user types it.
const STDIN_COMMANDS: &[&[&str]] = &[
    &["convert", "--from", "srgb", "--to", "lab"],
    &["delta-e"],
    &["dominant-wavelength"],
    &["cct"],
    &["gamut", "inside", "srgb"],
    &["gamut", "clip", "srgb"],
];

/// A good line for each of [`STDIN_COMMANDS`].
fn good_line(command: &[&str]) -> &'static str {
    match command[0] {
        "convert" => "0.5,0.25,0.125",
        "delta-e" => "50,1,0,50,0,0",
        _ => "0.3,0.4",
    }
}

/// Runs `tristim args... < /dev/zero` and returns its output, failing the
/// test if it runs for more than `limit` (then it is killed).
fn run_on_dev_zero(args: &[&str], limit: Duration) -> Output {
    let zero = File::open("/dev/zero").expect("open /dev/zero for reading");
    let mut child = tristim()
        .args(args)
        .stdin(zero)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn tristim");
    let start = Instant::now();
    while child.try_wait().expect("poll tristim").is_none() {
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("tristim {args:?} < /dev/zero ran past {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().expect("collect tristim's output")
}

/// Generous for reading 64 KiB and stopping; reading
/// /dev/zero until allocation fails took minutes.
const DEV_ZERO_LIMIT: Duration = Duration::from_secs(20);

#[test]
fn stdin_of_dev_zero_stops_at_the_line_limit_for_every_stdin_command() {
    for command in STDIN_COMMANDS {
        let err = assert_data_error(&run_on_dev_zero(command, DEV_ZERO_LIMIT));
        assert_eq!(
            err.trim_end(),
            "tristim: error: <stdin> line 1: the line is longer than 65536 bytes (64 KiB), \
             the limit for a line; is this the right input?",
            "{command:?}"
        );
    }
}

#[test]
fn a_stdin_line_over_the_limit_is_an_error_naming_its_line_and_one_at_it_is_read() {
    // 65536 bytes of padding after the numbers: at the limit, read; one more
    // byte, refused (and line 1's answer is written first).
    let at_limit = format!("0.3,0.4{}\n", " ".repeat(65536 - 7));
    let over = format!("0.3,0.4{}\n", " ".repeat(65536 - 6));
    let out = assert_success(&run_with_stdin(&["gamut", "inside", "srgb"], &at_limit));
    assert_eq!(out, "inside\n");
    let out = run_with_stdin(&["gamut", "inside", "srgb"], &format!("0.3,0.4\n{over}"));
    let err = assert_clean_failure_allowing_output(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(stdout(&out), "inside\n");
    assert!(
        err.starts_with("tristim: error: <stdin> line 2: the line is longer than 65536 bytes"),
        "{err}"
    );
}

#[test]
fn stdin_that_is_not_utf8_is_an_error_naming_line_and_byte() {
    for command in STDIN_COMMANDS {
        let input = format!("{}\n", good_line(command));
        let mut bytes = input.into_bytes();
        bytes.extend_from_slice(b"0.3,\xff\n");
        let out = run_with_bytes(command, &bytes);
        let err = assert_clean_failure_allowing_output(&out);
        assert_eq!(out.status.code(), Some(1), "{command:?}: {err}");
        assert!(
            err.contains("<stdin> line 2: not UTF-8 (byte 0xff at byte 5 of the line)"),
            "{command:?}: {err}"
        );
    }
}

#[test]
fn a_byte_order_mark_at_the_start_of_stdin_is_dropped() {
    for command in STDIN_COMMANDS {
        let plain = format!("{}\n", good_line(command));
        let expected = assert_success(&run_with_stdin(command, &plain));
        let with_bom = assert_success(&run_with_stdin(command, &format!("\u{feff}{plain}")));
        assert_eq!(with_bom, expected, "{command:?}");
    }
}

#[test]
fn stdin_may_carry_a_header_line_and_comments_as_the_cli_contract_says() {
    for command in STDIN_COMMANDS {
        let line = good_line(command);
        let expected = assert_success(&run_with_stdin(command, &format!("{line}\n{line}\n")));
        let header = match command[0] {
            "convert" => "r,g,b",
            "delta-e" => "L1,a1,b1,L2,a2,b2",
            _ => "x,y",
        };
        let input = format!("# measured 2024-05-01\n{header}\n\n{line}\n  # again\n{line}\n");
        assert_eq!(
            assert_success(&run_with_stdin(command, &input)),
            expected,
            "{command:?}"
        );
    }
    // With --from hex, `#rrggbb` is a colour and `# ...` a comment.
    let out = assert_success(&run_with_stdin(
        &["convert", "--from", "hex", "--to", "srgb"],
        "hex\n# primaries\n#ff0000\n00ff00\n",
    ));
    assert_eq!(out, "1,0,0\n0,1,0\n");
}

#[test]
fn a_mistyped_first_stdin_row_is_an_error_naming_line_1_not_a_header() {
    // `4OO` with letters O: line 1 holds a number (0.4), so it is data.
    let err = assert_data_error(&run_with_stdin(&["cct"], "4OO,0.4\n0.3,0.3\n"));
    assert_eq!(
        err.trim_end(),
        "tristim: error: <stdin> line 1, field 1: \"4OO\" is not a finite number"
    );
    // Only the first line can be a header.
    let out = run_with_stdin(&["cct"], "0.3,0.3\nx,y\n");
    let err = assert_clean_failure_allowing_output(&out);
    assert!(err.contains("<stdin> line 2, field 1"), "{err}");
}

#[test]
fn a_hex_colour_on_stdin_of_a_numeric_command_is_an_error_not_a_comment() {
    let err = assert_data_error(&run_with_stdin(
        &["convert", "--from", "srgb", "--to", "lab"],
        "#ff8000\n",
    ));
    assert!(
        err.contains("<stdin> line 1: expected 3 values, got 1 (a hex colour: `tristim convert --from hex` reads those)"),
        "{err}"
    );
}

#[test]
fn dominant_wavelength_of_a_huge_coordinate_names_the_line_and_field_not_the_white() {
    let err = assert_data_error(&run_with_stdin(&["dominant-wavelength"], "1e308,0.4\n"));
    assert_eq!(
        err.trim_end(),
        "tristim: error: <stdin> line 1, field 1: x = 1e308 is beyond ±1e150, the range of \
         chromaticity coordinates taken (real colours have 0 ≤ x, y ≤ 1)"
    );
    for command in [&["cct"][..], &["gamut", "clip", "srgb"]] {
        let err = assert_data_error(&run_with_stdin(command, "0.3,-1e200\n"));
        assert!(err.contains("<stdin> line 1, field 2: y = -1e200"), "{err}");
    }
    // At the limit the answer is the one of a nearer point on the same ray
    // from the white: the red end of the locus.
    let out = assert_success(&run_with_stdin(&["dominant-wavelength"], "1e150,0.329\n"));
    let near = assert_success(&run_with_stdin(&["dominant-wavelength"], "10,0.329\n"));
    assert_eq!(out, near);
}

#[test]
fn every_stdin_command_names_the_line_whose_data_fails_and_exits_1() {
    for command in STDIN_COMMANDS {
        let input = format!("{}\n{}\n1,abc\n", good_line(command), good_line(command));
        let out = run_with_stdin(command, &input);
        let err = assert_clean_failure_allowing_output(&out);
        assert_eq!(out.status.code(), Some(1), "{command:?}: {err}");
        assert_eq!(stdout(&out).lines().count(), 2, "{command:?}");
        assert!(
            err.starts_with("tristim: error: <stdin> line 3"),
            "{command:?}: {err}"
        );
    }
    // A line the method cannot answer is the line's fault too, with its
    // values: the white itself, a colour difference that overflows.
    let err = assert_data_error(&run_with_stdin(&["dominant-wavelength"], "0.3127,0.329\n"));
    assert!(err.contains("<stdin> line 1: (0.3127, 0.329): "), "{err}");
    let err = assert_data_error(&run_with_stdin(&["delta-e"], "50,1e200,0,50,0,0\n"));
    assert!(
        err.contains("<stdin> line 1: the colour difference"),
        "{err}"
    );
}

#[test]
fn the_same_faults_given_as_arguments_or_flags_are_usage_errors() {
    let err = assert_usage_error(&run(&[
        "convert", "--from", "srgb", "--to", "lab", "1", "abc", "0",
    ]));
    assert!(err.contains("arguments, field 2: \"abc\""), "{err}");
    let err = assert_usage_error(&run(&["delta-e", "50", "1e200", "0", "50", "0", "0"]));
    assert!(err.contains("arguments: the colour difference"), "{err}");
}

#[test]
fn convert_with_an_illuminant_of_no_positive_xyz_names_the_flag() {
    for (white, what) in [
        ("0,0.33", "x = 0 is not positive"),
        ("0.5,0.6", "x + y = 1.1 is not below 1"),
        ("0.3,-1", "y = -1 is not positive"),
    ] {
        let err = assert_usage_error(&run(&[
            "convert",
            "--from",
            "srgb",
            "--to",
            "lab",
            "--illuminant",
            white,
            "1",
            "0",
            "0",
        ]));
        assert!(
            err.contains(&format!("--illuminant \"{white}\": {what}"))
                && !err.contains("arguments"),
            "{white}: {err}"
        );
    }
}

#[test]
fn a_white_outside_the_locus_or_gamut_is_the_white_flags_error() {
    let err = assert_usage_error(&run_with_stdin(
        &["dominant-wavelength", "--white", "0.6,0.1"],
        "0.3,0.3\n",
    ));
    // (0.6, 0.1) has positive XYZ but lies below the line of purples.
    assert!(err.contains("--white \"0.6,0.1\": "), "{err}");
    // Refused before any line is read, so on empty input too.
    let err = assert_usage_error(&run(&["gamut", "clip", "srgb", "--white", "0.1,0.1"]));
    assert!(
        err.contains("--white \"0.1,0.1\": (0.1, 0.1) is not inside the srgb gamut"),
        "{err}"
    );
}

#[test]
fn blackbody_temperature_whose_radiance_overflows_names_the_flag() {
    let err = assert_usage_error(&run(&["spectrum", "blackbody", "--temperature", "1e308"]));
    assert_eq!(
        err.trim_end(),
        "tristim: error: --temperature 1e308: the spectral radiance overflows at 360 nm (it \
         exceeds the largest f64, 1.7976931348623157e308 W·sr⁻¹·m⁻²·nm⁻¹); give a lower \
         temperature"
    );
}

#[test]
fn spectrum_commands_on_a_device_say_not_a_regular_file() {
    for args in [
        &["spectrum", "show", "/dev/zero"][..],
        &["spectrum", "xyz", "/dev/zero"],
        &["spectrum", "resample", "--interval", "5", "/dev/zero"],
        &["spectrum", "photometry", "/dev/zero"],
    ] {
        let err = assert_data_error(&run(args));
        assert_eq!(
            err.trim_end(),
            "tristim: error: cannot read /dev/zero: not a regular file",
            "{args:?}"
        );
    }
}

#[test]
fn spectrum_show_of_a_fifo_or_directory_is_refused_without_blocking() {
    let dir = TempDir::new("streams-fifo");
    let fifo = dir.path().join("pipe.csv");
    let made = Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    // No writer ever opens the FIFO: opening it for reading would block.
    let start = Instant::now();
    let err = assert_data_error(&run(&["spectrum", "show", fifo.to_str().unwrap()]));
    assert!(err.contains("pipe.csv: not a regular file"), "{err}");
    assert!(start.elapsed() < Duration::from_secs(10));
    let sub = dir.path().join("spectra.csv");
    std::fs::create_dir(&sub).unwrap();
    let err = assert_data_error(&run(&["spectrum", "show", sub.to_str().unwrap()]));
    assert!(err.contains("spectra.csv: not a regular file"), "{err}");
}

#[test]
fn render_of_a_device_scene_is_refused_before_reading() {
    let dir = TempDir::new("streams-render");
    let out = dir.path().join("x.exr");
    let start = Instant::now();
    for scene in ["/dev/zero", "/dev/urandom"] {
        let err = assert_data_error(&run(&["render", scene, "-o", out.to_str().unwrap()]));
        assert_eq!(
            err.trim_end(),
            format!("tristim: error: cannot read {scene}: not a regular file")
        );
    }
    assert!(start.elapsed() < Duration::from_secs(10));
    assert!(!out.exists());
}

/// A one-shape scene with a light, whose shape or light spectrum is `inner`.
fn scene_with(inner: &str) -> String {
    format!(
        r#"<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    {inner}
</scene>"#
    )
}

#[test]
fn render_refuses_a_mesh_or_spectrum_file_that_is_a_device_or_fifo() {
    let dir = TempDir::new("streams-scene-inputs");
    let fifo = dir.path().join("mesh.obj");
    let made = Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let out = dir.path().join("x.exr");
    let cases = [
        (
            scene_with(&format!(
                r#"<shape type="obj"><string name="filename" value="{}"/><emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>"#,
                fifo.display()
            )),
            format!("cannot read {}: not a regular file", fifo.display()),
        ),
        (
            scene_with(
                r#"<shape type="sphere"><emitter type="area"><spectrum name="radiance" filename="/dev/zero"/></emitter></shape>"#,
            ),
            "cannot read /dev/zero: not a regular file".to_string(),
        ),
    ];
    for (i, (xml, expected)) in cases.iter().enumerate() {
        let scene = dir.file(&format!("scene{i}.xml"), xml);
        let start = Instant::now();
        let err = assert_data_error(&run(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]));
        assert!(err.contains(expected.as_str()), "{xml}: {err}");
        assert!(start.elapsed() < Duration::from_secs(10));
    }
}

#[test]
fn a_command_group_without_its_subcommand_is_a_usage_error_with_the_groups_help() {
    for args in [&[][..], &["spectrum"], &["gamut"], &["radiometry"]] {
        let err = assert_usage_error(&run(args));
        assert!(
            err.starts_with("tristim: error: a subcommand is required"),
            "{args:?}: {err}"
        );
        assert!(err.contains("Usage:"), "{args:?}: {err}");
    }
}

#[test]
fn numbers_in_forms_not_taken_are_an_error_not_a_header_that_empties_the_output() {
    // Each of these once passed for a header line: exit 0, nothing printed.
    for body in [
        // (Tab-separated fields are data: see tests/cli/pipes.rs.)
        "0,5;0,2;0,1\n",
        "0.5，0.2，0.1\n",
        "\u{660}.\u{665},\u{660}.\u{662},\u{660}.\u{661}\n",
        "0x1p-1,0x1p-2,0x1p-3\n",
        "\0\0\0\n",
        "'0.5','0.2','0.1'\n",
    ] {
        let err = assert_data_error(&run_with_stdin(
            &["convert", "--from", "srgb", "--to", "lab"],
            body,
        ));
        assert!(err.contains("<stdin> line 1"), "{body:?}: {err}");
    }
    // A header of names, quoted or not, is still a header.
    let out = assert_success(&run_with_stdin(
        &["convert", "--from", "srgb", "--to", "lab"],
        "\"R\",\"G\",\"B\"\n1,1,1\n",
    ));
    assert_eq!(out.lines().count(), 1, "{out}");
}

#[test]
fn a_dangling_or_looping_symlink_as_a_spectrum_file_is_a_data_error_naming_it() {
    let dir = TempDir::new("spectrum-links");
    let dangling = dir.path().join("d.csv");
    let looping = dir.path().join("l.csv");
    std::os::unix::fs::symlink(dir.path().join("missing.csv"), &dangling).unwrap();
    std::os::unix::fs::symlink(&looping, &looping).unwrap();
    for link in [&dangling, &looping] {
        let p = link.to_str().unwrap();
        for args in [
            vec!["spectrum", "show", p],
            vec!["spectrum", "xyz", p],
            vec!["spectrum", "photometry", p],
            vec!["radiometry", "luminous", p],
        ] {
            let err = assert_data_error(&run(&args));
            assert!(
                err.contains(p) && !err.contains("dataset"),
                "{args:?}: {err}"
            );
        }
    }
}

#[test]
fn a_one_sample_spectrum_file_is_refused_not_taken_for_a_flat_spectrum() {
    // Once 76.07,0,0 from spectrum xyz --output lab, and `v,-0` from
    // radiometry luminous.
    let dir = TempDir::new("one-sample");
    let one = dir.file("one.csv", "wavelength,s0\n555,0.5\n");
    let p = one.to_str().unwrap();
    for args in [
        vec![
            "spectrum",
            "xyz",
            p,
            "--method",
            "integration",
            "--output",
            "lab",
        ],
        vec!["spectrum", "photometry", p],
        vec!["radiometry", "luminous", p],
        vec!["spectrum", "resample", p, "--interval", "1"],
    ] {
        let err = assert_data_error(&run(&args));
        assert!(err.contains("one sample (at 555 nm)"), "{args:?}: {err}");
    }
}

#[test]
fn a_spectrum_files_content_that_a_method_refuses_is_a_data_error() {
    let dir = TempDir::new("file-content");
    let metres: String = (0..=80)
        .map(|i| format!("{},0.5\n", (380.0 + 5.0 * i as f64) * 1e-9))
        .collect();
    let metres = dir.file("m.csv", &format!("wavelength,s0\n{metres}"));
    let irregular = dir.file(
        "i.csv",
        "wavelength,s0\n380,0.5\n381,0.5\n390,0.5\n420,0.5\n",
    );
    let (m, i) = (metres.to_str().unwrap(), irregular.to_str().unwrap());
    for args in [
        vec![
            "spectrum",
            "resample",
            m,
            "--interval",
            "1",
            "--range",
            "360,830",
        ],
        vec![
            "spectrum",
            "xyz",
            m,
            "--method",
            "integration",
            "--output",
            "lab",
        ],
        vec![
            "spectrum",
            "resample",
            i,
            "--interval",
            "1",
            "--method",
            "sprague",
        ],
    ] {
        let err = assert_data_error(&run(&args));
        assert!(err.contains(args[2]), "{args:?}: {err}");
    }
}

#[test]
fn spectrum_show_of_values_whose_area_overflows_says_so_not_inf() {
    let dir = TempDir::new("huge-area");
    let body: String = (0..10)
        .map(|i| format!("{},1e308\n", 380 + 5 * i))
        .collect();
    let f = dir.file("h.csv", &format!("wavelength,s0\n{body}"));
    let out = assert_success(&run(&["spectrum", "show", f.to_str().unwrap()]));
    assert!(
        out.contains("area beyond 1.7976931348623157e308 (overflows f64)"),
        "{out}"
    );
    assert!(!out.contains("inf"), "{out}");
}

#[test]
fn a_malformed_hex_colour_on_stdin_is_an_error_not_a_comment() {
    // `#8\0...` once passed for a comment under --from hex: exit 0, nothing.
    for body in ["#8\u{0}0664d\n", "#ff00zz\n", "#12\n", "#ggg\n"] {
        let err = assert_data_error(&run_with_stdin(
            &["convert", "--from", "hex", "--to", "srgb"],
            body,
        ));
        assert!(
            err.contains("<stdin> line 1") && err.contains("hex"),
            "{body:?}: {err}"
        );
    }
    // A comment is still one.
    let out = assert_success(&run_with_stdin(
        &["convert", "--from", "hex", "--to", "srgb"],
        "# my palette\n#ff0000\n",
    ));
    assert_eq!(out.trim(), "1,0,0");
}

#[test]
fn huge_and_tiny_numbers_in_errors_are_in_exponent_form_not_300_digits() {
    let dir = TempDir::new("long-numbers");
    let f = dir.file("w.csv", "wavelength,s0\n1e300,0.5\n2e300,0.5\n3e300,0.5\n");
    let err = assert_data_error(&run(&[
        "spectrum",
        "resample",
        f.to_str().unwrap(),
        "--interval",
        "5",
    ]));
    assert!(err.contains("1e300–3e300 nm"), "{err}");
    assert!(!err.contains("0000000000000000000000"), "{err}");
}
