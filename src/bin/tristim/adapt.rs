//! `tristim adapt`: XYZ seen under one white, adapted to the corresponding
//! colour under another (von Kries, full adaptation), one colour from the
//! arguments or one per stdin line.

use std::io::{BufRead, Write};

use clap::Args;
use tristimulus::adaptation::{Cat, adapt};
use tristimulus::xyz::Xyz;

use crate::CliError;
use crate::convert::{argument_fields, parse_fields, white_from};
use crate::input::{
    At, InputArgs, OutputArgs, Records, for_each_record, nan_fields, stdin_not_a_terminal,
};

/// `tristim adapt` arguments.
#[derive(Debug, Args)]
#[command(
    after_help = "Full (D = 1) von Kries adaptation in the cone space of --method, as \
colour-science's chromatic_adaptation(XYZ, XYZ_w, XYZ_wr, method=\"Von Kries\", \
transform=...). XYZ may be on any scale (Y = 1 or 100): the adaptation is linear.\n\n\
Examples:\n  \
tristim adapt --from-white D65 --to-white D50 --method bradford 0.9505 1 1.089\n  \
tristim adapt --from-white A --to-white 0.3127,0.329 --header 0.5 0.4 0.2\n  \
printf 'X,Y,Z\\n0.2,0.3,0.4\\n' | tristim adapt --from-white D50 --to-white D65"
)]
pub struct AdaptArgs {
    /// The white the colours are seen under: an illuminant name (D65, D50,
    /// A, ...) or x,y.
    #[arg(long, value_name = "NAME|x,y")]
    from_white: String,
    /// The white to adapt them to.
    #[arg(long, value_name = "NAME|x,y")]
    to_white: String,
    /// The chromatic adaptation transform: cat02 (the default, as
    /// colour-science), cat16, bradford, von-kries, xyz-scaling, sharp,
    /// fairchild, cmccat97, cmccat2000, ...; colour-science's names ("Von
    /// Kries", "XYZ Scaling") too. --adaptation is another name for it, as
    /// in `convert`.
    #[arg(long, visible_alias = "adaptation", default_value = "cat02")]
    method: String,
    /// The observer whose illuminant chromaticities the white names mean.
    #[arg(long, default_value = "cie1931-2")]
    observer: String,
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    output: OutputArgs,
    /// One colour, X Y Z; negative numbers are values (write `--` before a first value such as -2,5,3). With none, colours
    /// are read from stdin, one CSV line each.
    #[arg(allow_negative_numbers = true)]
    values: Vec<String>,
}

/// Runs `tristim adapt`.
pub fn run(args: AdaptArgs, input: impl BufRead, out: &mut impl Write) -> Result<(), CliError> {
    let a = args;
    let cat = Cat::from_name(&a.method).map_err(crate::input::flag("--method", &a.method))?;
    let src = white_from("--from-white", &a.from_white, &a.observer)?.to_xyz();
    let dst = white_from("--to-white", &a.to_white, &a.observer)?.to_xyz();
    let output = &a.output;
    let one = |out: &mut dyn Write, v: &[f64], at: At| -> Result<(), CliError> {
        let r = adapt(Xyz::new(v[0], v[1], v[2]), src, dst, cat);
        let r = [r.x, r.y, r.z];
        if let Some(bad) = r.iter().find(|v| !v.is_finite()) {
            return Err(at.error(format!(
                "the adapted colour has a non-finite value ({bad}); the values are too large"
            )));
        }
        let line = r.map(|v| output.number(v)).join(",");
        writeln!(out, "{line}")?;
        Ok(())
    };
    if a.values.is_empty() {
        stdin_not_a_terminal::<AdaptArgs>("adapt")?;
    }
    output.write_header(out, &["X", "Y", "Z"])?;
    if !a.values.is_empty() {
        let fields = argument_fields(&a.values);
        let v = parse_fields(&fields, false, 3, At::Arguments)?;
        return one(out, &v, At::Arguments);
    }
    let nan_line = nan_fields(3);
    let records = Records {
        hex_input: false,
        on_error: a.input.on_error,
        nan_line: &nan_line,
    };
    for_each_record(input, &records, out, |at, fields, out| {
        let v = parse_fields(fields, false, 3, at)?;
        one(out, &v, at)
    })
}
