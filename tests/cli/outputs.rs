//! Hostile input: outputs (issue 15, sections 1, 2's EXR sizes and 4's
//! blame for corrupt EXRs). Every command that writes a file renames only
//! over a regular file or nothing, writes through links, FIFOs and
//! character devices, refuses an output that is one of its inputs or names
//! the wrong format, removes its temporary files when interrupted, and
//! checks an EXR's claims before believing them.

#[allow(unused_imports)]
use super::*;

use std::fs;
use std::os::unix::fs::{FileTypeExt, PermissionsExt, symlink};
use std::os::unix::process::ExitStatusExt;
use std::process::Child;
use std::time::{Duration, Instant};

/// How long a reader of a FIFO waits for the writer to finish after the
/// command exited: the command has written everything by then, so this is
/// only the reader's own scheduling.
const DRAIN_WAIT: Duration = Duration::from_secs(10);

/// SIGINT's number on Linux and the BSDs.
const SIGINT: i32 = 2;

/// A one-layer uncompressed half-float R, G, B OpenEXR file of `width` ×
/// `height` pixels, made byte by byte as the OpenEXR file layout describes
/// it (magic, version, header attributes, offset table, chunks), so that
/// its offset table can lie: with `shared_chunk`, every scan line's offset
/// points at the first line's chunk (the crafted file of issue 15), and
/// only that chunk is in the file. `extra` attributes (name, type, value)
/// are added to the header.
fn crafted_exr(
    width: u32,
    height: u32,
    shared_chunk: bool,
    extra: &[(&str, &str, &[u8])],
) -> Vec<u8> {
    fn attribute(out: &mut Vec<u8>, name: &str, kind: &str, value: &[u8]) {
        out.extend_from_slice(name.as_bytes());
        out.push(0);
        out.extend_from_slice(kind.as_bytes());
        out.push(0);
        out.extend_from_slice(&(value.len() as i32).to_le_bytes());
        out.extend_from_slice(value);
    }
    let i32s = |v: &[i32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    let mut out = vec![0x76, 0x2f, 0x31, 0x01];
    out.extend_from_slice(&2u32.to_le_bytes());
    let mut channels = Vec::new();
    for name in ["B", "G", "R"] {
        channels.extend_from_slice(name.as_bytes());
        channels.push(0);
        channels.extend_from_slice(&1i32.to_le_bytes()); // HALF
        channels.extend_from_slice(&[0, 0, 0, 0]); // pLinear, reserved
        channels.extend_from_slice(&i32s(&[1, 1])); // sampling
    }
    channels.push(0);
    let window = i32s(&[0, 0, width as i32 - 1, height as i32 - 1]);
    attribute(&mut out, "channels", "chlist", &channels);
    attribute(&mut out, "compression", "compression", &[0]);
    attribute(&mut out, "dataWindow", "box2i", &window);
    attribute(&mut out, "displayWindow", "box2i", &window);
    attribute(&mut out, "lineOrder", "lineOrder", &[0]);
    attribute(&mut out, "pixelAspectRatio", "float", &1f32.to_le_bytes());
    attribute(&mut out, "screenWindowCenter", "v2f", &[0; 8]);
    attribute(&mut out, "screenWindowWidth", "float", &1f32.to_le_bytes());
    for (name, kind, value) in extra {
        attribute(&mut out, name, kind, value);
    }
    out.push(0);
    // One scan line per chunk without compression: y, size, B, G, R.
    let line_bytes = width as usize * 3 * 2;
    let chunk_bytes = 8 + line_bytes;
    let table_end = out.len() + height as usize * 8;
    for y in 0..height as usize {
        let at = if shared_chunk { 0 } else { y * chunk_bytes };
        out.extend_from_slice(&((table_end + at) as u64).to_le_bytes());
    }
    let chunks = if shared_chunk { 1 } else { height };
    for y in 0..chunks {
        out.extend_from_slice(&(y as i32).to_le_bytes());
        out.extend_from_slice(&(line_bytes as i32).to_le_bytes());
        // Half 0.5 is 0x3800 in every sample.
        for _ in 0..width * 3 {
            out.extend_from_slice(&0x3800u16.to_le_bytes());
        }
    }
    out
}

/// A small valid EXR of 4 × 4 pixels.
fn small_exr(dir: &Path, name: &str) -> PathBuf {
    let path = dir.join(name);
    fs::write(&path, crafted_exr(4, 4, false, &[])).unwrap();
    path
}

/// `tristim image convert IN OUT --from srgb --to rec2020 extra...`.
fn convert(input: &Path, output: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "image",
        "convert",
        input.to_str().unwrap(),
        output.to_str().unwrap(),
        "--from",
        "srgb",
        "--to",
        "rec2020",
    ];
    args.extend_from_slice(extra);
    run(&args)
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn mkfifo(path: &Path) {
    let status = Command::new("mkfifo").arg(path).status().expect("mkfifo");
    assert!(status.success(), "mkfifo {}", path.display());
}

fn is_fifo(path: &Path) -> bool {
    fs::symlink_metadata(path)
        .map(|m| m.file_type().is_fifo())
        .unwrap_or(false)
}

/// A `cat FIFO` child that reads what the command writes into `fifo`, and
/// a thread collecting what it reads (so that a large output does not fill
/// the pipe while the test waits for the command).
struct Drain {
    reader: Child,
    collected: std::thread::JoinHandle<Vec<u8>>,
}

fn drain(fifo: &Path) -> Drain {
    let mut reader = Command::new("cat")
        .arg(fifo)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn cat");
    let mut stdout = reader.stdout.take().unwrap();
    let collected = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut stdout, &mut bytes).unwrap();
        bytes
    });
    Drain { reader, collected }
}

/// What the reader got, once the writer has closed the FIFO; a reader
/// that is still waiting (the writer never opened the FIFO) is killed and
/// the test fails.
fn drained(mut d: Drain) -> Vec<u8> {
    let start = Instant::now();
    while d.reader.try_wait().unwrap().is_none() {
        if start.elapsed() > DRAIN_WAIT {
            d.reader.kill().unwrap();
            d.reader.wait().unwrap();
            panic!("nothing closed the FIFO: the command never wrote to it");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    d.collected.join().unwrap()
}

/// A scene in `dir` that loads an OBJ mesh (`tri.obj`) and a spectrum
/// file (`light.spd`), rendered at 4 × 4 pixels with 1 sample.
fn scene_with_files(dir: &Path) -> PathBuf {
    fs::write(
        dir.join("tri.obj"),
        "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n",
    )
    .unwrap();
    fs::write(dir.join("light.spd"), "400 1\n700 1\n").unwrap();
    let scene = dir.join("scene.xml");
    fs::write(
        &scene,
        r#"<scene version="3.0.0">
    <sensor type="perspective">
        <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
        <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film>
    </sensor>
    <shape type="obj"><string name="filename" value="tri.obj"/></shape>
    <shape type="rectangle">
        <transform name="to_world"><translate x="0" y="0" z="-1"/></transform>
        <emitter type="area"><spectrum name="radiance" filename="light.spd"/></emitter>
    </shape>
</scene>
"#,
    )
    .unwrap();
    scene
}

/// `tristim render SCENE --quiet extra...`.
fn render(scene: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["render", scene.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    run(&args)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

// Section 1: special files as outputs.

#[test]
fn image_convert_into_a_fifo_writes_through_it_and_leaves_it_a_fifo() {
    // mkfifo f.exr; tristim image convert box.exr f.exr --from srgb --to rec2020
    let dir = tempfile::tempdir().unwrap();
    let input = small_exr(dir.path(), "box.exr");
    let fifo = dir.path().join("f.exr");
    mkfifo(&fifo);
    let reader = drain(&fifo);
    let out = convert(&input, &fifo, &[]);
    let bytes = drained(reader);
    assert_success(&out);
    assert!(is_fifo(&fifo), "f.exr is no longer a FIFO");
    assert_eq!(&bytes[..4], [0x76, 0x2f, 0x31, 0x01], "an OpenEXR file");
    let copy = dir.path().join("copy.exr");
    fs::write(&copy, &bytes).unwrap();
    let (channels, _) = read_exr_channels(&copy);
    assert_eq!(channels["R"].len(), 16);
    assert_eq!(names(dir.path()), ["box.exr", "copy.exr", "f.exr"]);
}

#[test]
fn image_convert_through_a_symlink_writes_its_target_and_keeps_the_link() {
    // ln -s target.exr l.exr; tristim image convert box.exr l.exr ...
    let dir = tempfile::tempdir().unwrap();
    let input = small_exr(dir.path(), "box.exr");
    let sub = dir.path().join("sub");
    fs::create_dir(&sub).unwrap();
    let target = sub.join("target.exr");
    fs::write(&target, "old contents").unwrap();
    let link = dir.path().join("l.exr");
    symlink(&target, &link).unwrap();
    assert_success(&convert(&input, &link, &[]));
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(fs::read_link(&link).unwrap(), target);
    let (channels, _) = read_exr_channels(&target);
    assert_eq!(channels["G"].len(), 16);
    // The temporary file was made beside the target and renamed there.
    assert_eq!(names(&sub), ["target.exr"]);
    assert_eq!(names(dir.path()), ["box.exr", "l.exr", "sub"]);
}

#[test]
fn a_symlink_to_nothing_as_output_is_refused_and_left_alone() {
    // ln -s nowhere.exr d.exr; tristim image convert box.exr d.exr ...
    let dir = tempfile::tempdir().unwrap();
    let input = small_exr(dir.path(), "box.exr");
    let link = dir.path().join("d.exr");
    symlink("nowhere.exr", &link).unwrap();
    let err = assert_usage_error(&convert(&input, &link, &[]));
    assert!(
        err.contains("d.exr") && err.contains("symbolic link to nowhere.exr"),
        "{err}"
    );
    assert_eq!(fs::read_link(&link).unwrap(), Path::new("nowhere.exr"));
    assert_eq!(names(dir.path()), ["box.exr", "d.exr"]);
}

#[test]
fn render_writes_through_a_fifo_and_a_symlink_and_replaces_neither() {
    // tristim render scene.xml -o f.exr --preview l.png, f.exr a FIFO and
    // l.png a link to shot.png
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_with_files(dir.path());
    let fifo = dir.path().join("f.exr");
    mkfifo(&fifo);
    let shot = dir.path().join("shot.png");
    fs::write(&shot, "old").unwrap();
    let link = dir.path().join("l.png");
    symlink(&shot, &link).unwrap();
    let reader = drain(&fifo);
    let out = render(&scene, &["-o", s(&fifo), "--preview", s(&link)]);
    let bytes = drained(reader);
    assert_success(&out);
    assert!(is_fifo(&fifo));
    assert_eq!(&bytes[..4], [0x76, 0x2f, 0x31, 0x01]);
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(&fs::read(&shot).unwrap()[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn plot_writes_through_a_fifo_and_a_symlink() {
    // tristim plot chromaticity -o f.svg (a FIFO), then -o l.svg (a link)
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("f.svg");
    mkfifo(&fifo);
    let reader = drain(&fifo);
    let out = run(&["plot", "chromaticity", "-o", s(&fifo)]);
    let bytes = drained(reader);
    assert_success(&out);
    assert!(is_fifo(&fifo));
    assert!(
        bytes.starts_with(b"<svg"),
        "{:?}",
        &bytes[..16.min(bytes.len())]
    );
    let target = dir.path().join("d.svg");
    let link = dir.path().join("l.svg");
    symlink(&target, &link).unwrap();
    fs::write(&target, "old").unwrap();
    assert_success(&run(&["plot", "chromaticity", "-o", s(&link)]));
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(fs::read_to_string(&target).unwrap().starts_with("<svg"));
    assert_eq!(names(dir.path()), ["d.svg", "f.svg", "l.svg"]);
}

#[test]
fn a_directory_as_output_is_refused_by_every_writer() {
    let dir = tempfile::tempdir().unwrap();
    let input = small_exr(dir.path(), "box.exr");
    let scene = scene_with_files(dir.path());
    let folder = dir.path().join("folder.exr");
    fs::create_dir(&folder).unwrap();
    let png = dir.path().join("folder.png");
    fs::create_dir(&png).unwrap();
    let svg = dir.path().join("folder.svg");
    fs::create_dir(&svg).unwrap();
    let x = dir.path().join("x.exr");
    let before = names(dir.path());
    for out in [
        convert(&input, &folder, &[]),
        render(&scene, &["-o", s(&folder)]),
        render(&scene, &["-o", s(&x), "--spectral-exr", s(&folder)]),
        render(&scene, &["-o", s(&x), "--preview", s(&png)]),
        run(&["plot", "chromaticity", "-o", s(&svg)]),
    ] {
        let err = assert_usage_error(&out);
        assert!(err.contains("is a directory"), "{err}");
    }
    assert_eq!(names(dir.path()), before);
    assert!(names(&folder).is_empty());
}

#[test]
fn a_replaced_output_keeps_its_permissions() {
    let dir = tempfile::tempdir().unwrap();
    let input = small_exr(dir.path(), "box.exr");
    let output = dir.path().join("out.exr");
    fs::write(&output, "old").unwrap();
    fs::set_permissions(&output, fs::Permissions::from_mode(0o600)).unwrap();
    assert_success(&convert(&input, &output, &[]));
    let mode = fs::metadata(&output).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600);
    assert_eq!(read_exr_channels(&output).0["B"].len(), 16);
}

// Section 1: an output that is an input.

#[test]
fn image_convert_refuses_its_input_as_output_under_any_name() {
    // tristim image convert box.exr box.exr; ... box.exr link.exr;
    // ... box.exr hard.exr (a hard link)
    let dir = tempfile::tempdir().unwrap();
    let input = small_exr(dir.path(), "box.exr");
    let original = fs::read(&input).unwrap();
    let link = dir.path().join("link.exr");
    symlink(&input, &link).unwrap();
    let hard = dir.path().join("hard.exr");
    fs::hard_link(&input, &hard).unwrap();
    let relative = dir.path().join("sub/../box.exr");
    fs::create_dir(dir.path().join("sub")).unwrap();
    for output in [&input, &link, &hard, &relative] {
        let err = assert_usage_error(&convert(&input, output, &[]));
        assert!(
            err.contains("is the same file as IN") && err.contains("box.exr"),
            "{err}"
        );
    }
    assert_eq!(fs::read(&input).unwrap(), original);
    assert_eq!(
        names(dir.path()),
        ["box.exr", "hard.exr", "link.exr", "sub"]
    );
}

#[test]
fn render_refuses_to_write_over_its_scene_or_a_file_the_scene_loads() {
    // tristim render s.xml -o s.xml, and -o naming the OBJ mesh or the
    // <spectrum filename> (through names that end as the outputs must)
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_with_files(dir.path());
    let before: Vec<Vec<u8>> = ["scene.xml", "tri.obj", "light.spd"]
        .iter()
        .map(|n| fs::read(dir.path().join(n)).unwrap())
        .collect();
    let alias = |name: &str, of: &str, hard: bool| {
        let p = dir.path().join(name);
        if hard {
            fs::hard_link(dir.path().join(of), &p).unwrap();
        } else {
            symlink(dir.path().join(of), &p).unwrap();
        }
        p
    };
    let scene_exr = alias("scene.exr", "scene.xml", true);
    let mesh_exr = alias("mesh.exr", "tri.obj", false);
    let light_png = alias("light.png", "light.spd", true);
    let light_exr = alias("light.exr", "light.spd", false);
    let x = dir.path().join("x.exr");
    for (args, culprit) in [
        (vec!["-o", s(&scene_exr)], "the scene"),
        (vec!["-o", s(&mesh_exr)], "tri.obj, which the scene loads"),
        (
            vec!["-o", s(&x), "--spectral-exr", s(&light_exr)],
            "light.spd, which the scene loads",
        ),
        (
            vec!["-o", s(&x), "--preview", s(&light_png)],
            "light.spd, which the scene loads",
        ),
    ] {
        let err = assert_usage_error(&render(&scene, &args));
        assert!(
            err.contains("is the same file as") && err.contains(culprit),
            "{args:?}: {err}"
        );
    }
    // `-o s.xml` itself is refused for its extension before the scene is read.
    let err = assert_usage_error(&render(&scene, &["-o", s(&scene)]));
    assert!(err.contains("FILE.exr"), "{err}");
    let after: Vec<Vec<u8>> = ["scene.xml", "tri.obj", "light.spd"]
        .iter()
        .map(|n| fs::read(dir.path().join(n)).unwrap())
        .collect();
    assert_eq!(after, before);
    assert!(!x.exists());
}

#[test]
fn two_outputs_that_are_one_file_through_a_link_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_with_files(dir.path());
    let out = dir.path().join("out.exr");
    fs::write(&out, "old").unwrap();
    let link = dir.path().join("same.exr");
    symlink(&out, &link).unwrap();
    let err = assert_usage_error(&render(
        &scene,
        &["-o", s(&out), "--spectral-exr", s(&link)],
    ));
    assert!(err.contains("named for two outputs"), "{err}");
    assert_eq!(fs::read_to_string(&out).unwrap(), "old");
}

// Section 1: extensions.

#[test]
fn every_output_must_end_in_the_extension_of_what_is_written() {
    // tristim render s.xml -o out.png wrote an EXR named out.png
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_with_files(dir.path());
    let input = small_exr(dir.path(), "box.exr");
    let p = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    let (png, spectral_png, preview_exr) = (p("out.png"), p("s.png"), p("p.exr"));
    for (out, want) in [
        (render(&scene, &["-o", &png]), "--preview FILE.png"),
        (
            render(
                &scene,
                &["-o", &p("o.exr"), "--spectral-exr", &spectral_png],
            ),
            "--spectral-exr",
        ),
        (
            render(&scene, &["-o", &p("o.exr"), "--preview", &preview_exr]),
            "FILE.png",
        ),
        (convert(&input, Path::new(&png), &[]), "FILE.exr"),
        (
            run(&["plot", "chromaticity", "-o", &p("d.jpg")]),
            ".svg or .png",
        ),
    ] {
        let err = assert_usage_error(&out);
        assert!(err.contains(want), "{err}");
    }
    assert_eq!(
        names(dir.path()),
        ["box.exr", "light.spd", "scene.xml", "tri.obj"]
    );
}

// Section 1: interruptions.

/// Sends SIGINT to `child`.
fn interrupt(child: &Child) {
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
}

/// Waits until a file whose name contains `.tmp-` appears in `dir` or
/// `child` exits; whether one appeared.
fn wait_for_temporary_file(dir: &Path, child: &mut Child, limit: Duration) -> bool {
    let start = Instant::now();
    while start.elapsed() < limit {
        if names(dir).iter().any(|n| n.contains(".tmp-")) {
            return true;
        }
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        std::thread::sleep(Duration::from_micros(200));
    }
    false
}

#[test]
fn an_interrupted_image_convert_leaves_no_temporary_file() {
    // tristim image convert big.exr out.exr ..., then Ctrl-C while it
    // writes out.exr. The image grows until the write lasts long enough
    // to be caught.
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path().join("work");
    fs::create_dir(&work).unwrap();
    let input = dir.path().join("big.exr");
    for side in [1024u32, 2048, 4096] {
        fs::write(&input, crafted_exr(side, side, false, &[])).unwrap();
        let output = work.join("out.exr");
        let mut child = tristim()
            .args(["image", "convert", s(&input), s(&output)])
            .args(["--from", "srgb", "--to", "rec2020"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        if !wait_for_temporary_file(&work, &mut child, Duration::from_secs(60)) {
            // Finished (or failed) before it could be caught: try larger.
            let status = child.wait().unwrap();
            assert!(status.success(), "{status:?}");
            fs::remove_file(&output).unwrap();
            continue;
        }
        interrupt(&child);
        let status = child.wait().unwrap();
        if status.success() {
            // The rename won the race against the signal.
            fs::remove_file(&output).unwrap();
            continue;
        }
        assert_eq!(status.signal(), Some(SIGINT), "{status:?}");
        assert_eq!(names(&work), Vec::<String>::new(), "{side}²");
        return;
    }
    panic!("image convert was never caught writing its temporary file");
}

#[test]
fn render_interrupted_while_writing_removes_its_temporary_files() {
    // tristim render s.xml -o f.exr --preview p.png, f.exr a FIFO nobody
    // reads: the render is complete, p.png's temporary file is written and
    // the command waits to open f.exr. Ctrl-C there removes the temporary
    // file, leaves f.exr a FIFO, and makes no p.png.
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_with_files(dir.path());
    let work = dir.path().join("work");
    fs::create_dir(&work).unwrap();
    let fifo = work.join("f.exr");
    mkfifo(&fifo);
    let preview = work.join("p.png");
    let mut child = tristim()
        .args(["render", s(&scene), "--quiet", "-o", s(&fifo)])
        .args(["--preview", s(&preview)])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    assert!(
        wait_for_temporary_file(&work, &mut child, Duration::from_secs(60)),
        "the preview's temporary file never appeared"
    );
    // It stays: the command is blocked opening the FIFO.
    std::thread::sleep(Duration::from_millis(200));
    assert!(child.try_wait().unwrap().is_none());
    interrupt(&child);
    let status = child.wait().unwrap();
    assert_eq!(status.signal(), Some(SIGINT), "{status:?}");
    assert_eq!(names(&work), ["f.exr"]);
    assert!(is_fifo(&fifo));
}

// Section 2: EXR inputs are not trusted for their claimed size.

#[test]
fn a_valid_crafted_exr_converts_and_max_pixels_is_exact() {
    // The crafting of the tests below is sound: unlied, it converts.
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in.exr");
    fs::write(&input, crafted_exr(4, 2, false, &[])).unwrap();
    let output = dir.path().join("out.exr");
    assert_success(&convert(&input, &output, &["--max-pixels", "8"]));
    let (channels, _) = read_exr_channels(&output);
    assert_eq!(channels["R"].len(), 8);
    let err = assert_data_error(&convert(&input, &output, &["--max-pixels", "7"]));
    assert!(
        err.contains("--max-pixels 7") && err.contains("in.exr"),
        "{err}"
    );
    let err = assert_usage_error(&convert(&input, &output, &["--max-pixels", "0"]));
    assert!(err.contains("--max-pixels"), "{err}");
}

#[test]
fn an_exr_claiming_16384_squared_pixels_from_one_shared_chunk_is_refused_at_once() {
    // A ~230 KB file claiming 16384² pixels, every scan line's offset at
    // one chunk: before, 37 s, 3.2 GB of memory and a 3.2 GB output.
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("liar.exr");
    let bytes = crafted_exr(16384, 16384, true, &[]);
    assert!(bytes.len() < 300_000, "{} bytes", bytes.len());
    fs::write(&input, &bytes).unwrap();
    let output = dir.path().join("out.exr");
    let start = Instant::now();
    let err = assert_data_error(&convert(&input, &output, &[]));
    assert!(
        err.contains("liar.exr") && err.contains("offset table") && err.contains("two chunks"),
        "{err}"
    );
    // Reading the header and the table only (a render of it took 37 s).
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
    assert_eq!(names(dir.path()), ["liar.exr"]);
}

#[test]
fn an_exr_claiming_65536_squared_pixels_is_refused_before_reading_and_the_cap_can_be_raised() {
    // Its header alone claims 2^32 pixels: before, the exr crate aborted
    // allocating them.
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("huge.exr");
    let mut bytes = crafted_exr(65536, 65536, true, &[]);
    bytes.truncate(4096); // the header and the start of the offset table
    fs::write(&input, &bytes).unwrap();
    let output = dir.path().join("out.exr");
    let err = assert_data_error(&convert(&input, &output, &[]));
    assert!(
        err.contains("huge.exr")
            && err.contains("65536 × 65536")
            && err.contains("--max-pixels 268435456")
            && err.contains("GiB"),
        "{err}"
    );
    // With the cap raised, the file is still read no further than its
    // (truncated) offset table.
    let err = assert_data_error(&convert(&input, &output, &["--max-pixels", "4294967296"]));
    assert!(
        err.contains("huge.exr") && err.contains("offset table"),
        "{err}"
    );
    assert_eq!(names(dir.path()), ["huge.exr"]);
}

#[test]
fn an_exr_with_overlapping_or_outlying_chunks_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("bad.exr");
    let output = dir.path().join("out.exr");
    let good = crafted_exr(4, 4, false, &[]);
    // The offset table is the 32 bytes before the first chunk (4 lines of
    // 8 + 24 bytes each, 128 bytes in all, at the end of the file).
    let table = good.len() - 4 * 32 - 32;
    let patch = |k: usize, value: u64| {
        let mut b = good.clone();
        b[table + 8 * k..table + 8 * k + 8].copy_from_slice(&value.to_le_bytes());
        b
    };
    let first = u64::from_le_bytes(good[table..table + 8].try_into().unwrap());
    for (bytes, why) in [
        (patch(1, first + 4), "overlap"),
        (patch(3, good.len() as u64 + 100), "beyond the file"),
        (patch(0, 10), "inside the header"),
    ] {
        fs::write(&input, bytes).unwrap();
        let err = assert_data_error(&convert(&input, &output, &[]));
        assert!(err.contains("bad.exr") && err.contains(why), "{why}: {err}");
    }
    assert_eq!(names(dir.path()), ["bad.exr"]);
}

#[test]
fn a_fifo_as_exr_input_is_refused_as_not_a_regular_file() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("in.exr");
    mkfifo(&fifo);
    let err = assert_data_error(&convert(&fifo, &dir.path().join("out.exr"), &[]));
    assert!(
        err.contains("in.exr") && err.contains("not a regular file"),
        "{err}"
    );
}

// Section 4: reading errors name the input, writing errors the output.

#[test]
fn an_exr_header_the_writer_would_refuse_is_blamed_on_the_input() {
    // A custom attribute named lineOrder (a reserved name) was reported as
    // "cannot write o.exr: ... lineOrder is reserved".
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("fuzzed.exr");
    fs::write(
        &input,
        crafted_exr(4, 4, false, &[("lineOrder", "string", b"abc")]),
    )
    .unwrap();
    let output = dir.path().join("o.exr");
    let err = assert_data_error(&convert(&input, &output, &[]));
    assert!(
        err.contains("fuzzed.exr") && err.contains("lineOrder") && !err.contains("o.exr:"),
        "{err}"
    );
    assert!(!err.contains("cannot write"), "{err}");
    assert_eq!(names(dir.path()), ["fuzzed.exr"]);
}

#[test]
fn unreadable_exr_inputs_are_data_errors_naming_the_input() {
    let dir = tempfile::tempdir().unwrap();
    let output = dir.path().join("out.exr");
    let text = dir.path().join("notes.exr");
    fs::write(&text, "R,G,B\n").unwrap();
    let good = crafted_exr(4, 4, false, &[]);
    let cut = dir.path().join("cut.exr");
    fs::write(&cut, &good[..good.len() - 10]).unwrap();
    let missing = dir.path().join("missing.exr");
    for input in [&text, &cut, &missing] {
        let err = assert_data_error(&convert(input, &output, &[]));
        let name = input.file_name().unwrap().to_str().unwrap();
        assert!(err.contains(name) && !err.contains("out.exr"), "{err}");
    }
    assert!(!output.exists());
}
