//! Hostile input: the renderer's resource and domain limits. Every request
//! that would allocate without bound, run without end or write a
//! non-finite pixel is refused with an error naming the limit, before
//! anything is rendered or written.

use super::*;

/// The harness's Cornell box.
fn cornell() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("python-check/scenes/cornell-box.xml")
}

/// A closed cube of side 20 (diffuse reflectance `$rho`, normals inward)
/// with a point light of intensity `$intensity` inside, seen on a 4 × 4
/// film at 1 spp; the integrator's depths and the BSDF are parameters.
const CLOSED_BOX: &str = r#"<scene version="3.0.0">
    <default name="max_depth" value="-1"/>
    <default name="rr_depth" value="100000"/>
    <default name="intensity" value="1"/>
    <default name="rho" value="1"/>
    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <integer name="rr_depth" value="$rr_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="60"/>
        <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="4"/>
            <integer name="height" value="4"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="cube">
        <transform name="to_world"><scale value="10"/></transform>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><float name="reflectance" value="$rho"/></bsdf>
    </shape>
    <emitter type="point">
        <point name="position" value="0, 0, 0"/>
        <spectrum name="intensity" value="$intensity"/>
    </emitter>
</scene>
"#;

/// The line of `<spectrum name="intensity">` in [`CLOSED_BOX`].
const INTENSITY_LINE: &str = "line 26";

#[test]
fn render_refuses_a_16384_squared_film_beyond_its_memory_limit_before_allocating() {
    let dir = TempDir::new("render-limits-film");
    let out = dir.path().join("o.exr");
    let started = std::time::Instant::now();
    let err = assert_usage_error(&run(&[
        "render",
        cornell().to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "-D",
        "resx=16384",
        "-D",
        "resy=16384",
        "--spp",
        "1",
    ]));
    // Counted, not allocated: the film (32 B a pixel) and the developed
    // images (48 B) of 2^28 pixels are 20 GiB.
    assert!(err.contains("film 16384 × 16384"), "{err}");
    assert!(err.contains("needs 20 GiB"), "{err}");
    assert!(
        err.contains("the limit is 4 GiB (--max-film-memory"),
        "{err}"
    );
    assert!(started.elapsed().as_secs_f64() < 5.0, "it allocated first");
    assert!(!out.exists());
    // With spectral bins the bins count too: 47 f64 in the film, 47 f64
    // developed and 47 f32 written per pixel.
    let spectral = dir.path().join("s.exr");
    let err = assert_usage_error(&run(&[
        "render",
        cornell().to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "-D",
        "resx=4096",
        "-D",
        "resy=4096",
        "--spectral-exr",
        spectral.to_str().unwrap(),
    ]));
    assert!(err.contains("with 47 spectral bins"), "{err}");
}

#[test]
fn render_refuses_a_film_of_more_than_2_28_pixels_at_load_with_its_line() {
    let dir = TempDir::new("render-limits-pixels");
    let out = dir.path().join("o.exr");
    let err = assert_clean_failure(&run(&[
        "render",
        cornell().to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "-D",
        "resx=100000",
        "-D",
        "resy=100000",
    ]));
    assert!(err.contains("line 38"), "{err}");
    assert!(err.contains("at most 2^28 pixels"), "{err}");
}

#[test]
fn max_film_memory_bounds_even_a_small_film_and_takes_units() {
    let dir = TempDir::new("render-limits-memory");
    let scene = dir.file("box.xml", CLOSED_BOX);
    let out = dir.path().join("o.exr");
    let render = |limit: &str| {
        run(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "-D",
            "max_depth=3",
            "--max-film-memory",
            limit,
            "-q",
        ])
    };
    let err = assert_usage_error(&render("1KiB"));
    assert!(err.contains("the limit is 1 KiB"), "{err}");
    assert_success(&render("16MiB"));
    for bad in ["4XB", "-1", "GiB", "0"] {
        let err = assert_usage_error(&render(bad));
        assert!(err.contains("--max-film-memory"), "{bad}: {err}");
    }
}

#[test]
fn closed_white_box_with_unlimited_depth_and_huge_rr_depth_finishes_at_the_depth_cap() {
    let dir = TempDir::new("render-limits-depth");
    let scene = dir.file("box.xml", CLOSED_BOX);
    let out = dir.path().join("o.exr");
    let started = std::time::Instant::now();
    let o = run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--wavelengths",
        "4",
    ]);
    assert_success(&o);
    let err = stderr(&o);
    // The loader says the scene asks for more, the render that it cut.
    assert!(
        err.contains("rr_depth 100000 is beyond the renderer's cap of 1024"),
        "{err}"
    );
    assert!(
        err.contains("16 paths reached the cap of 1024 segments"),
        "{err}"
    );
    assert!(started.elapsed().as_secs_f64() < 30.0);
    assert!(out.exists());
    // A finite max_depth beyond the cap is warned of as well.
    let o = run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "-D",
        "max_depth=100000",
        "-D",
        "rr_depth=5",
        "-q",
    ]);
    assert_success(&o);
    assert!(stderr(&o).contains("max_depth 100000 is beyond the renderer's cap"));
}

#[test]
fn render_refuses_spp_beyond_2_20_and_more_than_2_32_paths() {
    let dir = TempDir::new("render-limits-spp");
    let out = dir.path().join("o.exr");
    let scene = cornell();
    let render = |extra: &[&str]| {
        let mut args = vec![
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        run(&args)
    };
    for spp in ["4294967295", "1048577"] {
        let err = assert_usage_error(&render(&["--spp", spp]));
        assert!(
            err.contains(&format!("--spp {spp}: expected 1 to 1048576")),
            "{err}"
        );
    }
    // 256 × 256 pixels at 2^20 spp is 2^36 paths.
    let err = assert_usage_error(&render(&["--spp", "1048576"]));
    assert!(err.contains("68719476736 paths"), "{err}");
    assert!(err.contains("at most 2^32"), "{err}");
    // The scene's own sample count has the same limit, with its line.
    let err = assert_clean_failure(&render(&["-D", "spp=4294967295"]));
    assert!(
        err.contains("line 36") && err.contains("1..=1048576"),
        "{err}"
    );
    assert!(!out.exists());
}

#[test]
fn render_refuses_threads_beyond_16_per_core_at_once() {
    let dir = TempDir::new("render-limits-threads");
    let out = dir.path().join("o.exr");
    for threads in ["100000", "5000", "0"] {
        let started = std::time::Instant::now();
        let err = assert_usage_error(&run(&[
            "render",
            cornell().to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--threads",
            threads,
        ]));
        assert!(
            err.contains(&format!("--threads {threads}: expected 1 to")),
            "{err}"
        );
        assert!(err.contains("16 × the"), "{err}");
        assert!(started.elapsed().as_secs_f64() < 5.0);
    }
}

#[test]
fn emitters_too_bright_for_a_32_bit_image_are_refused_with_their_line() {
    let dir = TempDir::new("render-limits-bright");
    let scene = dir.file("box.xml", CLOSED_BOX);
    let out = dir.path().join("o.exr");
    for intensity in ["1e300", "1e308", "2e30"] {
        let err = assert_clean_failure(&run(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "-D",
            &format!("intensity={intensity}"),
        ]));
        assert!(err.contains(INTENSITY_LINE), "{err}");
        assert!(err.contains(&format!("reaches {intensity}")), "{err}");
        assert!(err.contains("up to 1e30"), "{err}");
        assert!(!out.exists());
    }
    // A blackbody is checked at its peak: Planck's law at 1e28 K exceeds
    // 1e30 W·m⁻²·sr⁻¹·nm⁻¹ across 360–830 nm.
    let hot = CLOSED_BOX.replace(
        r#"<spectrum name="intensity" value="$intensity"/>"#,
        r#"<blackbody name="intensity" temperature="1e28"/>"#,
    );
    let scene = dir.file("hot.xml", &hot);
    let err = assert_clean_failure(&run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(
        err.contains(INTENSITY_LINE) && err.contains("up to 1e30"),
        "{err}"
    );
}

/// `CLOSED_BOX` with `from` replaced by `to`, rendered; the error.
fn closed_box_error(dir: &TempDir, from: &str, to: &str) -> String {
    assert!(CLOSED_BOX.contains(from), "{from}");
    let scene = dir.file("edited.xml", &CLOSED_BOX.replace(from, to));
    let out = dir.path().join("o.exr");
    let err = assert_clean_failure(&run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(!out.exists());
    err
}

#[test]
fn negative_emission_reflectance_and_indices_are_refused_with_element_attribute_and_line() {
    let dir = TempDir::new("render-limits-negative");
    let light = r#"<spectrum name="intensity" value="$intensity"/>"#;
    let bsdf = r#"<bsdf type="diffuse"><float name="reflectance" value="$rho"/></bsdf>"#;
    let cases: &[(&str, &str, &[&str])] = &[
        (
            light,
            r#"<spectrum name="intensity" value="-25"/>"#,
            &[
                INTENSITY_LINE,
                "\"intensity\" of <emitter type=\"point\"> is -25",
            ],
        ),
        (
            light,
            r#"<rgb name="intensity" value="1, -0.5, 1"/>"#,
            &[INTENSITY_LINE, "rgb 1, -0.5, 1"],
        ),
        (
            light,
            r#"<spectrum name="intensity" value="400:1, 500:-2, 600:1"/>"#,
            &[INTENSITY_LINE, "-2 at 500 nm"],
        ),
        (
            light,
            r#"<blackbody name="intensity" temperature="3000" scale="-1"/>"#,
            &[INTENSITY_LINE, "a blackbody scaled by -1"],
        ),
        (
            bsdf,
            r#"<bsdf type="diffuse"><float name="reflectance" value="-0.5"/></bsdf>"#,
            &[
                "line 22",
                "\"reflectance\" of <bsdf type=\"diffuse\"> is -0.5",
            ],
        ),
        (
            bsdf,
            r#"<bsdf type="conductor"><float name="eta" value="-1"/></bsdf>"#,
            &["line 22", "\"eta\"", "cannot be negative"],
        ),
        (
            bsdf,
            r#"<bsdf type="conductor"><float name="k" value="-3"/></bsdf>"#,
            &["line 22", "\"k\"", "cannot be negative"],
        ),
        (
            bsdf,
            r#"<bsdf type="dielectric"><spectrum name="int_ior" value="400:1.5, 700:-1.4"/></bsdf>"#,
            &["line 22", "\"int_ior\"", "-1.4 at 700 nm"],
        ),
        (
            bsdf,
            r#"<bsdf type="roughconductor"><float name="alpha" value="-0.1"/></bsdf>"#,
            &["line 22", "\"alpha\"", "positive roughness"],
        ),
        (
            bsdf,
            r#"<bsdf type="dielectric"><float name="ext_ior" value="-1"/></bsdf>"#,
            &["line 22", "\"ext_ior\"", "positive index"],
        ),
    ];
    for (from, to, wanted) in cases {
        let err = closed_box_error(&dir, from, to);
        for w in *wanted {
            assert!(err.contains(w), "{to}: {err} lacks {w}");
        }
    }
    // An area light's radiance too.
    let area = CLOSED_BOX.replace(
        "</bsdf>\n    </shape>",
        "</bsdf>\n        <emitter type=\"area\"><float name=\"radiance\" value=\"-1\"/></emitter>\n    </shape>",
    );
    let scene = dir.file("area.xml", &area);
    let out = dir.path().join("o.exr");
    let err = assert_clean_failure(&run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(
        err.contains("line 23") && err.contains("\"radiance\""),
        "{err}"
    );
}

#[test]
fn a_gaussian_filter_wider_than_16_pixels_is_refused_not_allocated() {
    let dir = TempDir::new("render-limits-filter");
    for stddev in ["1e6", "16.5"] {
        let err = closed_box_error(
            &dir,
            r#"<rfilter type="box"/>"#,
            &format!(
                r#"<rfilter type="gaussian"><float name="stddev" value="{stddev}"/></rfilter>"#
            ),
        );
        assert!(
            err.contains("line 16") && err.contains("(0, 16] pixels"),
            "{err}"
        );
    }
}

#[test]
fn a_light_spectrum_outside_360_to_830_nm_is_a_data_error_not_a_black_image() {
    // A `.spd` in metres, or λ:value pairs at 1e-300 nm, once rendered an
    // all-black image with exit 0.
    let dir = TempDir::new("spectrum-outside-range");
    dir.file("l.spd", "4e-7 1\n7e-7 1\n");
    for (label, value) in [
        ("file", r#"filename="l.spd""#),
        ("pairs", r#"value="1e-300:1, 2e-300:1""#),
    ] {
        let scene = CLOSED_BOX.replace(
            r#"<spectrum name="intensity" value="$intensity"/>"#,
            &format!(r#"<spectrum name="intensity" {value}/>"#),
        );
        let path = dir.file("s.xml", &scene);
        let out_path = dir.path().join("o.exr");
        let err = assert_data_error(&run(&[
            "render",
            path.to_str().unwrap(),
            "-o",
            out_path.to_str().unwrap(),
            "-q",
            "-D",
            "rr_depth=5",
        ]));
        assert!(
            err.contains("outside the rendered 360–830 nm"),
            "{label}: {err}"
        );
        assert!(!out_path.exists(), "{label}: nothing is written");
    }
}
