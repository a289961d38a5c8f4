//! The conventions of the spectrum, brdf, render and recover commands, and
//! the generated completions and manual page (issue 17), each run as a user
//! types it.

use super::*;

use tristimulus::models::rgb::RgbSpace;
use tristimulus::recovery::jakob2019::Fitter;

/// Parses CSV lines of numbers.
fn numbers(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| {
            l.split(',')
                .map(|f| f.parse().unwrap_or_else(|_| panic!("{f:?} in {l:?}")))
                .collect()
        })
        .collect()
}

// One range syntax, START:END:STEP; the documented comma forms still work.

#[test]
fn range_start_end_step_everywhere_and_the_documented_commas_are_aliases() {
    let colons = assert_success(&run(&[
        "spectrum",
        "blackbody",
        "--temperature",
        "6500",
        "--range",
        "380:780:5",
    ]));
    let commas = assert_success(&run(&[
        "spectrum",
        "blackbody",
        "--temperature",
        "6500",
        "--range",
        "380,780,5",
    ]));
    assert_eq!(colons, commas);
    assert_eq!(colons.lines().count(), 81);
    assert!(colons.starts_with("380,"), "{colons}");

    // resample: START:END:STEP alone, or START:END (or the older START,END)
    // with --interval: one grid.
    let one = assert_success(&run(&[
        "spectrum",
        "resample",
        "--range",
        "360:830:10",
        "A",
    ]));
    for args in [
        ["--range", "360:830", "--interval", "10"],
        ["--range", "360,830", "--interval", "10"],
        ["--range", "360:830:10", "--interval", "10"],
    ] {
        let mut full = vec!["spectrum", "resample"];
        full.extend(args);
        full.push("A");
        assert_eq!(assert_success(&run(&full)), one, "{args:?}");
    }
    assert_eq!(one.lines().count(), 48);
    // Two different steps, or none, are refused.
    let err = assert_usage_error(&run(&[
        "spectrum",
        "resample",
        "--range",
        "360:830:10",
        "--interval",
        "5",
        "A",
    ]));
    assert!(err.contains("differ"), "{err}");
    let err = assert_usage_error(&run(&["spectrum", "resample", "A"]));
    assert!(err.contains("--range START:END:STEP"), "{err}");

    // daylight, brdf albedo.
    let d = assert_success(&run(&[
        "spectrum",
        "daylight",
        "--cct",
        "6504",
        "--range",
        "380:780:5",
    ]));
    assert_eq!(d.lines().count(), 81);
    let a = assert_success(&run(&[
        "brdf",
        "albedo",
        "--model",
        "lambert",
        "--reflectance",
        "0.5",
        "--theta-deg",
        "0:90:30",
    ]));
    assert_eq!(a, "0,0.5\n30,0.5\n60,0.5\n90,0.5\n");

    // A malformed range names the flag and shows the syntax.
    for bad in ["360:830", "360,830:1", "360:830:1:1", "a:830:1"] {
        let err = assert_usage_error(&run(&[
            "spectrum",
            "blackbody",
            "--temperature",
            "5000",
            "--range",
            bad,
        ]));
        assert!(err.contains("--range") && err.contains(bad), "{bad}: {err}");
        assert!(
            err.contains("START:END:STEP") || err.contains("not a finite"),
            "{err}"
        );
    }
}

#[test]
fn render_spectral_range_is_start_end_step_and_spectral_bins_its_count_alias() {
    let dir = tempfile::tempdir().unwrap();
    let spectral = dir.path().join("s.exr");
    let s = spectral.to_str().unwrap();
    let channels = |flag: &str, value: &str| {
        let out = render_cornell_box(
            dir.path(),
            4,
            4,
            &[
                "--spp",
                "1",
                "--seed",
                "3",
                "-q",
                "--spectral-exr",
                s,
                flag,
                value,
            ],
        );
        assert_success(&out);
        read_exr_channels(&spectral).0
    };
    // Six 50 nm bins: by their width, and by their number.
    let by_step = channels("--spectral-range", "400:700:50");
    let by_count = channels("--spectral-bins", "400:700:6");
    assert!(
        by_step.contains_key("S0.425,000000nm"),
        "{:?}",
        by_step.keys()
    );
    assert_eq!(by_step, by_count);
    // A step that does not divide the range is refused before rendering.
    let err = assert_usage_error(&render_cornell_box(
        dir.path(),
        4,
        4,
        &["--spectral-exr", s, "--spectral-range", "400:700:70"],
    ));
    assert!(err.contains("--spectral-range 400:700:70"), "{err}");
    // --spectral-range --help says what each form means.
    let help = assert_success(&run(&["render", "--help"]));
    assert!(help.contains("--spectral-range <START:END:STEP>"), "{help}");
    assert!(help.contains("--spectral-bins <START:END:COUNT>"), "{help}");
}

// One name per meaning; the old names are aliases, shown in --help.

#[test]
fn spectrum_xyz_to_and_white_are_the_names_and_output_and_illuminant_aliases() {
    let base = ["spectrum", "xyz", "colorchecker-ohta/foliage"];
    let with = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        assert_success(&run(&args))
    };
    assert_eq!(with(&["--to", "lab"]), with(&["--output", "lab"]));
    assert_eq!(with(&["--white", "A"]), with(&["--illuminant", "A"]));
    assert_ne!(with(&["--white", "A"]), with(&[]));
    let help = assert_success(&run(&["spectrum", "xyz", "--help"]));
    assert!(help.contains("[alias: --output]"), "{help}");
    assert!(help.contains("[alias: --white]"), "{help}");
}

#[test]
fn brdf_kappa_alpha_u_v_and_exponent_u_v_with_the_old_names_as_aliases() {
    let albedo = |extra: &[&str]| {
        let mut args = vec!["brdf", "albedo", "--theta-deg", "40", "--phi-deg", "30"];
        args.extend_from_slice(extra);
        assert_success(&run(&args))
    };
    let conductor = ["--model", "ggx", "--fresnel", "conductor", "--eta", "0.2"];
    let kappa = albedo(&[&conductor[..], &["--kappa", "3.9"]].concat());
    assert_eq!(kappa, albedo(&[&conductor[..], &["--k", "3.9"]].concat()));
    assert_ne!(kappa, albedo(&conductor));

    let ggx = ["--model", "ggx"];
    let uv = albedo(&[&ggx[..], &["--alpha-u", "0.1", "--alpha-v", "0.5"]].concat());
    assert_eq!(
        uv,
        albedo(&[&ggx[..], &["--alpha", "0.1", "--alpha-y", "0.5"]].concat())
    );
    assert_ne!(uv, albedo(&[&ggx[..], &["--alpha", "0.1"]].concat()));

    let ash = ["--model", "ashikhmin-shirley"];
    let e = albedo(&[&ash[..], &["--exponent-u", "5", "--exponent-v", "80"]].concat());
    assert_eq!(
        e,
        albedo(&[&ash[..], &["--nu", "5", "--nv", "80"]].concat())
    );
    // --exponent sets both.
    assert_eq!(
        albedo(&[&ash[..], &["--exponent", "7"]].concat()),
        albedo(&[&ash[..], &["--nu", "7", "--nv", "7"]].concat())
    );

    let help = assert_success(&run(&["brdf", "albedo", "--help"]));
    for alias in ["[alias: --k]", "[alias: --alpha-y]", "[alias: --nu]"] {
        assert!(help.contains(alias), "{alias}: {help}");
    }
    // A misspelt option is an error with a suggestion.
    let err = assert_usage_error(&run(&[
        "brdf",
        "albedo",
        "--model",
        "ggx",
        "--theta-deg",
        "10",
        "--kapa",
        "1",
    ]));
    assert!(err.contains("--kappa"), "{err}");
}

// Pipes and files.

#[test]
fn spectrum_xyz_reads_a_pipe_and_an_illuminant_from_a_file_or_stdin() {
    let bb = assert_success(&run(&[
        "spectrum",
        "blackbody",
        "--temperature",
        "3000",
        "--range",
        "360:830:1",
    ]));
    let piped = assert_success(&run_with_stdin(
        &["spectrum", "xyz", "--emissive", "-"],
        &bb,
    ));
    let dir = TempDir::new("xyz-pipe");
    let file = dir.file("bb.csv", &bb);
    let from_file = assert_success(&run(&[
        "spectrum",
        "xyz",
        "--emissive",
        file.to_str().unwrap(),
    ]));
    assert_eq!(piped, from_file);
    // Absolute XYZ: K_m ∫ L ȳ dλ of a 3000 K blackbody in cd/m².
    let y = numbers(&piped)[0][1];
    assert!(y > 1e7 && y < 1e8, "{piped}");

    // A measured lamp as --illuminant: the same as the dataset it holds.
    let a = assert_success(&run(&["spectrum", "resample", "--interval", "5", "A"]));
    let lamp = dir.file("lamp.csv", &a);
    let sample = "colorchecker-ohta/foliage";
    let by_name = assert_success(&run(&["spectrum", "xyz", "--illuminant", "A", sample]));
    let by_file = assert_success(&run(&[
        "spectrum",
        "xyz",
        "--illuminant",
        lamp.to_str().unwrap(),
        sample,
    ]));
    let by_stdin = assert_success(&run_with_stdin(
        &["spectrum", "xyz", "--illuminant", "-", sample],
        &a,
    ));
    assert_eq!(by_name, by_file);
    assert_eq!(by_name, by_stdin);
    // stdin cannot be both inputs; an illuminant file holds one spectrum.
    let err = assert_usage_error(&run_with_stdin(
        &["spectrum", "xyz", "--illuminant", "-", "-"],
        &a,
    ));
    assert!(err.contains("both be stdin"), "{err}");
    let two = dir.file("two.csv", "nm,a,b\n400,1,1\n500,1,1\n600,1,1\n");
    let err = assert_data_error(&run(&[
        "spectrum",
        "xyz",
        "--illuminant",
        two.to_str().unwrap(),
        sample,
    ]));
    assert!(err.contains("2 spectra; an illuminant is one"), "{err}");
}

#[test]
fn spectrum_xyz_of_an_illuminant_dataset_without_emissive_warns() {
    let out = run(&["spectrum", "xyz", "D65"]);
    assert_success(&out);
    let err = stderr(&out);
    assert!(
        err.starts_with("tristim: warning: D65 is an illuminant") && err.contains("--emissive"),
        "{err}"
    );
    let out = run(&["spectrum", "xyz", "--emissive", "D65"]);
    assert_success(&out);
    assert_eq!(stderr(&out), "");
    let out = run(&["spectrum", "xyz", "colorchecker-ohta/foliage"]);
    assert_success(&out);
    assert_eq!(stderr(&out), "");
}

#[test]
fn clip_negative_sets_measurement_noise_to_zero_and_is_named_by_the_error() {
    let dir = TempDir::new("clip-negative");
    let noisy = dir.file(
        "noisy.csv",
        "nm,s\n380,0.5\n400,-0.01\n500,0.5\n600,0.5\n700,-0.002\n780,0.5\n",
    );
    let clean = dir.file(
        "clean.csv",
        "nm,s\n380,0.5\n400,0\n500,0.5\n600,0.5\n700,0\n780,0.5\n",
    );
    let xyz = |path: &Path, extra: &[&str]| {
        let mut args = vec!["spectrum", "xyz", "--method", "integration"];
        args.extend_from_slice(extra);
        args.push(path.to_str().unwrap());
        run(&args)
    };
    let err = assert_data_error(&xyz(&noisy, &[]));
    assert!(
        err.contains("value -0.01 at 400 nm is negative") && err.contains("--clip-negative"),
        "{err}"
    );
    // No Rust in what the user sees.
    assert!(!err.contains("map(") && !err.contains("::"), "{err}");
    let clipped = xyz(&noisy, &["--clip-negative"]);
    assert_eq!(assert_success(&clipped), assert_success(&xyz(&clean, &[])));
    assert!(
        stderr(&clipped).contains("--clip-negative set 2 negative values"),
        "{}",
        stderr(&clipped)
    );
}

#[test]
fn names_header_and_digits_shape_the_csv_the_spectrum_commands_print() {
    let patches = "colorchecker-ohta/foliage";
    let plain = assert_success(&run(&["spectrum", "xyz", patches]));
    assert_eq!(plain.lines().count(), 1);
    assert_eq!(numbers(&plain)[0].len(), 3);
    for (to, header) in [("xyz", "X,Y,Z"), ("xyy", "x,y,Y"), ("lab", "L,a,b")] {
        let text = assert_success(&run(&["spectrum", "xyz", "--to", to, "--header", patches]));
        assert_eq!(text.lines().next(), Some(header), "{text}");
    }
    let named = assert_success(&run(&["spectrum", "xyz", "--names", "--header", patches]));
    let lines: Vec<&str> = named.lines().collect();
    assert_eq!(lines[0], "spectrum,X,Y,Z");
    assert_eq!(lines[1], format!("foliage,{}", plain.trim()));

    // --digits N: N significant digits.
    let short = assert_success(&run(&["spectrum", "xyz", "--digits", "3", patches]));
    for (got, full) in numbers(&short)[0].iter().zip(&numbers(&plain)[0]) {
        assert_eq!(*got, format!("{full:.2e}").parse::<f64>().unwrap());
    }
    assert_usage_error(&run(&["spectrum", "xyz", "--digits", "0", patches]));
    assert_usage_error(&run(&["spectrum", "xyz", "--digits", "18", patches]));

    // The headers resample and photometry printed are there with --header
    // only, as everywhere.
    let resample = assert_success(&run(&["spectrum", "resample", "--interval", "5", "FL11"]));
    assert!(resample.starts_with("380,"), "{resample}");
    let resample = assert_success(&run(&[
        "spectrum",
        "resample",
        "--interval",
        "5",
        "--header",
        "FL11",
    ]));
    assert!(
        resample.starts_with("wavelength_nm,FL11\n380,"),
        "{resample}"
    );
    let photometry = assert_success(&run(&["spectrum", "photometry", "FL11"]));
    assert!(photometry.starts_with("FL11,"), "{photometry}");
    let photometry = assert_success(&run(&["spectrum", "photometry", "--header", "FL11"]));
    assert!(
        photometry.starts_with("spectrum,luminous_flux,luminous_efficiency,"),
        "{photometry}"
    );
    let bb = assert_success(&run(&[
        "spectrum",
        "blackbody",
        "--temperature",
        "5000",
        "--header",
    ]));
    assert!(
        bb.starts_with("wavelength_nm,blackbody_5000K\n360,"),
        "{bb}"
    );
    // A header that spectrum files take as one: the pipe keeps the name.
    let named = assert_success(&run_with_stdin(
        &["spectrum", "xyz", "--emissive", "--names", "-"],
        &bb,
    ));
    assert!(named.starts_with("blackbody_5000K,"), "{named}");
    // A dataset of one spectrum is named by its name (A's table column is
    // `value`), in xyz, photometry and radiometry luminous alike.
    let a = assert_success(&run(&["spectrum", "xyz", "--names", "A"]));
    assert!(a.starts_with("A,"), "{a}");
    let a = assert_success(&run(&["spectrum", "photometry", "A"]));
    assert!(a.starts_with("A,"), "{a}");
    let lum = assert_success(&run(&["radiometry", "luminous", "--header", "A"]));
    assert!(lum.starts_with("spectrum,luminous_flux_lm\nA,"), "{lum}");
    // radiometry luminous reads stdin too: the same number as from the file.
    let piped = assert_success(&run_with_stdin(
        &["radiometry", "luminous", "--quantity", "radiance", "-"],
        &bb,
    ));
    let dir = TempDir::new("luminous-pipe");
    let file = dir.file("bb.csv", &bb);
    let from_file = assert_success(&run(&[
        "radiometry",
        "luminous",
        "--quantity",
        "radiance",
        file.to_str().unwrap(),
    ]));
    assert_eq!(piped, from_file);
}

#[test]
fn recover_prints_the_librarys_coefficients_or_the_spectrum() {
    let text = assert_success(&run(&["recover", "--from", "srgb", "0.8", "0.2", "0.1"]));
    let got = numbers(&text);
    let srgb = RgbSpace::srgb();
    let want = Fitter::cie1931_d65()
        .unwrap()
        .fit_rgb(srgb.decode([0.8, 0.2, 0.1]), &srgb)
        .unwrap()
        .coefficients;
    assert_eq!(got, [vec![want.c0, want.c1, want.c2]]);

    let text = assert_success(&run(&[
        "recover",
        "--from",
        "srgb",
        "--range",
        "380:780:10",
        "--header",
        "0.8",
        "0.2",
        "0.1",
    ]));
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("wavelength_nm,colour_1"));
    let rows = numbers(&lines.collect::<Vec<_>>().join("\n"));
    assert_eq!(rows.len(), 41);
    for r in &rows {
        assert_eq!(r[1], want.eval(r[0]));
    }
    // One colour per stdin line, in order.
    let text = assert_success(&run_with_stdin(
        &["recover", "--from", "srgb"],
        "r,g,b\n0.8,0.2,0.1\n0.5,0.5,0.5\n",
    ));
    let got = numbers(&text);
    assert_eq!(got[0], [want.c0, want.c1, want.c2]);
    // A grey is a constant reflectance: c0 = c1 = 0.
    assert_eq!((got[1][0], got[1][1]), (0.0, 0.0));
    // A colour no reflectance has is an error naming it.
    let err = assert_usage_error(&run(&["recover", "--from", "srgb", "1.2", "0", "0"]));
    assert!(err.contains("1.2 is outside 0–1"), "{err}");
    let err = assert_data_error(&run_with_stdin(
        &["recover", "--from", "xyz"],
        "0.5,2,0.1\n",
    ));
    assert!(
        err.contains("<stdin> line 1") && err.contains("object-colour solid"),
        "{err}"
    );
}

// Generated from the clap definitions.

#[test]
fn completions_and_the_man_page_are_generated() {
    for (shell, marker) in [
        ("bash", "_tristim()"),
        ("zsh", "#compdef tristim"),
        ("fish", "complete -c tristim"),
    ] {
        let text = assert_success(&run(&["completions", shell]));
        assert!(
            text.contains(marker),
            "{shell}: {}",
            &text[..200.min(text.len())]
        );
        for word in ["spectrum", "recover", "clip-negative"] {
            assert!(text.contains(word), "{shell} lacks {word}");
        }
    }
    assert_usage_error(&run(&["completions", "tcsh"]));
    let page = assert_success(&run(&["man"]));
    assert!(page.contains(".TH tristim 1"), "{}", &page[..200]);
    assert!(page.contains("spectrum") && page.contains("recover"));
    let dir = TempDir::new("man");
    let pages = dir.path().join("man1");
    assert_success(&run(&["man", "--out-dir", pages.to_str().unwrap()]));
    let xyz = std::fs::read_to_string(pages.join("tristim-spectrum-xyz.1")).unwrap();
    assert!(xyz.contains("clip\\-negative"), "{xyz}");
    // Completions piped into a closed reader end quietly.
    let mut child = tristim()
        .args(["completions", "bash"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
}

// Help.

#[test]
fn help_is_current_and_every_example_in_it_runs() {
    let top = assert_success(&run(&["--help"]));
    let spectrum_line = top
        .lines()
        .find(|l| l.trim_start().starts_with("spectrum"))
        .unwrap();
    assert!(
        spectrum_line.contains("xyz") && spectrum_line.contains("photometry"),
        "{spectrum_line}"
    );
    let render = assert_success(&run(&["render", "--help"]));
    assert!(!render.contains("in progress"), "{render}");
    assert!(render.contains("roughconductor"), "{render}");
    let xyz = assert_success(&run(&["spectrum", "xyz", "--help"]));
    assert!(xyz.contains("A dataset name, a CSV file"), "{xyz}");

    let commands: &[&[&str]] = &[
        &["spectrum"],
        &["spectrum", "list"],
        &["spectrum", "show"],
        &["spectrum", "resample"],
        &["spectrum", "blackbody"],
        &["spectrum", "xyz"],
        &["spectrum", "photometry"],
        &["spectrum", "daylight"],
        &["brdf"],
        &["brdf", "albedo"],
        &["radiometry"],
        &["radiometry", "illuminance"],
        &["radiometry", "solid-angle"],
        &["radiometry", "disk"],
        &["radiometry", "sphere"],
        &["radiometry", "exitance"],
        &["radiometry", "luminous"],
        &["radiometry", "monochromatic"],
        &["recover"],
        &["render"],
        &["image", "convert"],
        &["completions"],
        &["man"],
    ];
    let mut ran = 0;
    for command in commands {
        let mut args = command.to_vec();
        args.push("--help");
        let help = assert_success(&run(&args));
        let examples: Vec<&str> = help
            .split("Examples:\n")
            .nth(1)
            .unwrap_or_else(|| panic!("{command:?} --help has no examples"))
            .lines()
            .map(str::trim)
            .filter(|l| l.starts_with("tristim "))
            .collect();
        assert!(
            (2..=3).contains(&examples.len()),
            "{command:?}: {examples:?}"
        );
        for example in examples {
            // Those that need files, a shell (`~`, quotes) or a pipe are
            // read, not run.
            if example.contains(['|', '>', '\\', '\'', '~'])
                || example.contains(".exr")
                || example.contains(".xml")
            {
                continue;
            }
            let words: Vec<&str> = example.split_whitespace().skip(1).collect();
            assert_success(&run(&words));
            ran += 1;
        }
    }
    assert!(ran >= 30, "only {ran} examples ran");
}

// Errors in CLI terms.

#[test]
fn errors_name_flags_and_files_not_rust_items() {
    for args in [
        &["spectrum", "xyz", "--illuminant", "cie1931-2", "D65"][..],
        &["spectrum", "xyz", "--illuminant", "d-series-basis", "D65"],
    ] {
        let err = assert_usage_error(&run(args));
        assert!(
            err.contains("--illuminant") && err.contains("3 columns"),
            "{err}"
        );
        assert!(
            !err.contains("::") && !err.contains("MultiSpectrum"),
            "{err}"
        );
    }
    let err = assert_data_error(&run_with_stdin(&["spectrum", "xyz", "-"], ""));
    assert!(err.contains("<stdin>: no data"), "{err}");
    // A misspelt option of the spectrum commands is an error with a
    // suggestion, not a value.
    let err = assert_usage_error(&run(&["spectrum", "xyz", "--illuminat", "A", "D65"]));
    assert!(err.contains("--illuminant"), "{err}");
}
