//! White points and colour temperature from spectra: what a lighting tool or an image pipeline
//! asks first. Run with `cargo run --example white_point`.

use chromata::colorimetry::chromaticity::{xy_to_uv, xyz_to_xy};
use chromata::colorimetry::{sd_to_xyz, Scale, SpectralShape};
use chromata::spectral::illuminant::illuminant;
use chromata::spectral::planck;
use chromata::temperature::{uv_to_cct, CctMethod, CctOptions};
use chromata::Observer;

fn main() -> chromata::Result<()> {
    let options = CctOptions::default();
    for name in ["A", "D50", "D65", "FL2", "LED-B3"] {
        // The CIE's tabulated spectrum, summed against the 1931 observer on CIE 015's 1 nm grid.
        let sd = illuminant(name)?;
        let xyz = sd_to_xyz(&sd, Observer::Cie1931_2, None, SpectralShape::default(), Scale::Relative)?;
        let xy = xyz_to_xy([xyz[0], xyz[1], xyz[2]]);
        let cct = uv_to_cct(&xy_to_uv(xy), CctMethod::Exact, &options)?;
        println!("{name:>7}: xy ({:.5}, {:.5})  CCT {:7.1} K  Duv {:+.5}", xy[0], xy[1], cct[0], cct[1]);
    }
    // Planck's law itself: a black body at 3200 K, W·sr⁻¹·m⁻²·nm⁻¹ at 560 nm.
    println!("black body 3200 K at 560 nm: {:.4e}", planck::spectral_radiance(560.0, 3200.0));
    Ok(())
}
