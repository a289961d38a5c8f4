//! `tristim`: the command-line face of the tristimulus library.
//!
//! A thin layer over the library's public API: argument parsing, reading
//! files or stdin, formatting output. Errors go to stderr as
//! `tristim: error: ...`; the exit code is 2 for a usage error (an unknown or
//! malformed option, a flag value outside its domain) and 1 for bad data (the
//! content of a file or of stdin, or a failed read or write). A closed pipe on
//! stdout (as in `tristim ... | head`) ends the program quietly with success.

mod adapt;
mod brdf;
mod chromaticity;
mod convert;
mod image;
mod input;
mod output;
mod plot;
mod radiometry;
mod render;
mod spectrum;

use std::io::{self, Write};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Colorimetry and radiometry from the command line.
#[derive(Debug, Parser)]
#[command(name = "tristim", version, about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Spectral distributions: list, show, resample, blackbody, daylight.
    #[command(subcommand)]
    Spectrum(spectrum::SpectrumCommand),
    /// Convert colours between spaces: one from the arguments, or one per
    /// CSV line from stdin.
    Convert(convert::ConvertArgs),
    /// Gamuts in xy: area, coverage of one by another, inside, clip.
    #[command(subcommand)]
    Gamut(plot::GamutCommand),
    /// Diagrams: `tristim plot chromaticity -o FILE.svg|png`.
    #[command(subcommand)]
    Plot(plot::PlotCommand),
    /// Dominant (or complementary) wavelength of colours x,y (arguments or
    /// stdin lines): prints `wavelength,x,y` (negative wavelength:
    /// complementary).
    DominantWavelength(chromaticity::DominantArgs),
    /// Correlated colour temperature of colours x,y (arguments or stdin
    /// lines): prints `CCT,Duv`.
    Cct(chromaticity::CctArgs),
    /// Chromatic adaptation of XYZ from one white to another:
    /// `tristim adapt --from-white D65 --to-white D50 X Y Z`.
    Adapt(adapt::AdaptArgs),
    /// Colour difference of Lab pairs: one from the arguments, or six values
    /// per stdin line.
    DeltaE(convert::DeltaEArgs),
    /// OpenEXR images: convert whole images between RGB spaces and XYZ.
    #[command(subcommand)]
    Image(image::ImageCommand),
    /// BRDF models: `tristim brdf albedo --model M --theta-deg T`.
    #[command(subcommand)]
    Brdf(brdf::BrdfCommand),
    /// Closed-form radiometry and photometry: point-source illuminance,
    /// solid angles, disk and sphere sources, exitance, luminous values.
    #[command(subcommand)]
    Radiometry(radiometry::RadiometryCommand),
    /// Render a Mitsuba 3 scene with the spectral path tracer (in progress:
    /// diffuse surfaces and area lights): `tristim render SCENE.xml -o OUT.exr`.
    Render(render::RenderArgs),
}

/// An error of the CLI: the library's, an I/O failure, or a usage mistake.
#[derive(Debug)]
pub enum CliError {
    /// From the library.
    Library(tristimulus::Error),
    /// Writing output or reading input failed.
    Io(io::Error),
    /// Arguments that parse but make no sense together, or a flag's value
    /// outside its domain: exit 2.
    Usage(String),
    /// Bad data in a file or on stdin (named in the message): exit 1.
    Data(String),
}

impl CliError {
    /// The process's exit code for this error: 2 for usage, 1 for data.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Data(_) | CliError::Io(_) => 1,
            // The library's errors about the content of a file it read (a
            // CSV or .spd spectrum, a scene, a mesh) or about reading it are
            // data; the rest concern the values the command passed, which
            // come from its options.
            CliError::Library(e) => match e {
                tristimulus::Error::Csv { .. }
                | tristimulus::Error::EmptyInput { .. }
                | tristimulus::Error::Io { .. }
                | tristimulus::Error::InvalidArgument {
                    what: "scene file" | "Wavefront OBJ",
                    ..
                } => 1,
                _ => 2,
            },
        }
    }
}

impl std::fmt::Display for CliError {
    /// The message, with numbers of more than 21 digits (Rust's `{}` of a
    /// huge or tiny f64) in exponent form.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let text = self.text();
        write!(f, "{}", tristimulus::error::shorten_long_numbers(&text))
    }
}

impl CliError {
    fn text(&self) -> String {
        match self {
            CliError::Library(e) => {
                // The chain of causes, each once: a message that already
                // quotes its cause (as the I/O errors do) is not repeated.
                let mut text = e.to_string();
                let mut source = std::error::Error::source(e);
                while let Some(s) = source {
                    let cause = s.to_string();
                    if !text.contains(&cause) {
                        text = format!("{text}: {cause}");
                    }
                    source = s.source();
                }
                text
            }
            CliError::Io(e) => e.to_string(),
            CliError::Usage(m) | CliError::Data(m) => m.clone(),
        }
    }
}

impl From<tristimulus::Error> for CliError {
    fn from(e: tristimulus::Error) -> Self {
        CliError::Library(e)
    }
}

impl From<io::Error> for CliError {
    fn from(e: io::Error) -> Self {
        CliError::Io(e)
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse_from(input::arguments()) {
        Ok(cli) => cli,
        Err(e) => return clap_exit(e),
    };
    let stdout = io::stdout();
    let mut out = io::BufWriter::new(stdout.lock());
    let result = match cli.command {
        Command::Spectrum(command) => spectrum::run(command, &mut out),
        Command::Convert(args) => convert::run_convert(args, io::stdin().lock(), &mut out),
        Command::Adapt(args) => adapt::run(args, io::stdin().lock(), &mut out),
        Command::DeltaE(args) => convert::run_delta_e(args, io::stdin().lock(), &mut out),
        Command::DominantWavelength(args) => {
            chromaticity::run_dominant(args, io::stdin().lock(), &mut out)
        }
        Command::Cct(args) => chromaticity::run_cct(args, io::stdin().lock(), &mut out),
        Command::Plot(command) => plot::run(command),
        Command::Gamut(command) => plot::run_gamut(command, io::stdin().lock(), &mut out),
        Command::Image(command) => image::run(command),
        Command::Brdf(command) => brdf::run(command, &mut out),
        Command::Radiometry(command) => radiometry::run(command, &mut out),
        Command::Render(args) => render::run(args),
    };
    let result = result.and_then(|()| out.flush().map_err(CliError::Io));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Io(e)) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tristim: error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// Prints clap's help or version (exit 0) or its usage error under the one
/// prefix, `tristim: error: ...` (exit 2). A command group given without its
/// subcommand (`tristim`, `tristim spectrum`) is a usage error whose message
/// is the group's help.
fn clap_exit(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            ExitCode::SUCCESS
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            eprint!("tristim: error: a subcommand is required\n\n{}", e.render());
            ExitCode::from(2)
        }
        _ => {
            let text = e.render().to_string();
            let text = text.strip_prefix("error: ").unwrap_or(&text);
            eprint!("tristim: error: {text}");
            ExitCode::from(2)
        }
    }
}
