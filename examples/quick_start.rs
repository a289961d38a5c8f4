// The README's library example, shown there as it is here:
// a measured reflectance → CIE XYZ → CIELAB → a colour difference.
// Run it with `cargo run --example quick_start`. tests/cli/docs.rs checks that
// the README's copy is this file and that it prints what the README shows.
use tristimulus::colorimetry::{Method, Normalisation, Observer, sd_to_xyz};
use tristimulus::difference::ciede2000::delta_e_2000;
use tristimulus::models::lab::xyz_to_lab;
use tristimulus::spectrum::{MultiSpectrum, Spectrum};

fn main() -> Result<(), tristimulus::Error> {
    // The ColorChecker's 24 reflectances (380–780 nm at 5 nm), seen by the
    // CIE 1931 2° observer under D65; Y = 1 for the perfect diffuser.
    let checker = MultiSpectrum::named("colorchecker-ohta")?;
    let observer = Observer::cie1931_2();
    let d65 = Spectrum::named("D65")?;
    let xyz_of = |s: &Spectrum| {
        let perfect = Normalisation::PerfectDiffuser;
        sd_to_xyz(s, &observer, Some(&d65), Method::AstmE308, perfect)
    };

    let dark_skin = checker.column_by_label("dark skin")?;
    let xyz = xyz_of(&dark_skin)?;
    println!("XYZ {:.6} {:.6} {:.6}", xyz.x, xyz.y, xyz.z);

    // CIELAB relative to the perfect diffuser under the same light.
    let white = xyz_of(&dark_skin.map(|_| 1.0)?)?;
    let lab = xyz_to_lab(xyz, white);
    println!("Lab {:.4} {:.4} {:.4}", lab.l, lab.a, lab.b);

    let light_skin = checker.column_by_label("light skin")?;
    let other = xyz_to_lab(xyz_of(&light_skin)?, white);
    println!("ΔE00 to light skin {:.4}", delta_e_2000(lab, other));
    Ok(())
}
