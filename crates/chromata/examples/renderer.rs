//! A spectral renderer's use of chromata: turn RGB albedos (textures) into reflectance spectra
//! once, as three Jakob & Hanika (2019) coefficients each, then evaluate them at the few "hero"
//! wavelengths each light path samples. Run with `cargo run --release --example renderer`.

use chromata::rgb::color_space;
use chromata::upsampling::jakob::{sigmoid_polynomial, JakobTable};

fn main() -> chromata::Result<()> {
    // Build the table once per colour space (a renderer would build it at start-up or load a
    // saved one with JakobTable::read). 64 nodes per axis is the usual size; 16 keeps this quick.
    let srgb = color_space("sRGB")?;
    let table = JakobTable::build(&srgb, 16)?;

    // Texels: linear sRGB albedos.
    let albedos = [[0.8, 0.2, 0.1], [0.18, 0.18, 0.18], [0.1, 0.5, 0.9]];
    let coefficients: Vec<[f64; 3]> = albedos.iter().map(|&rgb| table.coefficients(rgb)).collect();

    // One path's hero wavelengths: a random start in the visible range and three more spread
    // evenly around it (Wilkie et al. 2014), here fixed for the example.
    let hero = [450.0, 532.5, 615.0, 697.5];
    for (rgb, c) in albedos.iter().zip(&coefficients) {
        let reflectance: Vec<f64> = hero.iter().map(|&w| sigmoid_polynomial(*c, w)).collect();
        assert!(reflectance.iter().all(|&r| (0.0..=1.0).contains(&r)), "a reflectance stays in [0, 1]");
        println!("albedo {rgb:?} → reflectance at {hero:?} nm: {reflectance:.3?}");
    }
    Ok(())
}
