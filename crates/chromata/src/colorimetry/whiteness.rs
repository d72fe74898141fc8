//! Whiteness and yellowness indices of surface colours — colour-science's `whiteness_*` and
//! `yellowness_*`, on its reference scale (XYZ, Y and L*a*b* in 0–100):
//!
//! - Berger (1959): WI = 0.333·Y + 125·Z/Z₀ − 125·X/X₀;
//! - Taube (1960): WI = 400·Z/Z₀ − 3·Y;
//! - Stensby (1968): WI = L* − 3·b* + 3·a*;
//! - ASTM E313 whiteness: WI = 3.388·Z − 3·Y;
//! - Ganz (1979): W = Y − 1868.322·x − 3695.690·y + 1809.441, T = −1001.223·x + 748.366·y +
//!   68.261;
//! - CIE 015:2004 §9.1 (CIE 2004): W = Y + 800·(x_n − x) + 1700·(y_n − y),
//!   T = 1000·(x_n − x) − 650·(y_n − y) for the 2° observer, 900·(x_n − x) − … for 10°, with Y
//!   the sample's luminance factor;
//! - ASTM D1925 yellowness: YI = 100·(1.28·X − 1.06·Z)/Y;
//! - ASTM E313 yellowness: YI = 100·(C_X·X − C_Z·Z)/Y with its coefficients per observer and
//!   illuminant (C, D65), and its "alternative" YI = 100·(1 − 0.847·Z/Y).
//!
//! Every function is per element: NaN in, NaN out; Y = 0 gives ±∞ or NaN (colour-science's
//! default division mode gives 0 there).

use crate::error::Result;
use crate::invalid;
use crate::spectral::observer::Observer;

/// Berger (1959) whiteness of XYZ against the white XYZ₀.
pub fn berger_1959(xyz: [f64; 3], white: [f64; 3]) -> f64 {
    0.333 * xyz[1] + 125.0 * (xyz[2] / white[2]) - 125.0 * (xyz[0] / white[0])
}

/// Taube (1960) whiteness of XYZ against the white XYZ₀.
pub fn taube_1960(xyz: [f64; 3], white: [f64; 3]) -> f64 {
    400.0 * (xyz[2] / white[2]) - 3.0 * xyz[1]
}

/// Stensby (1968) whiteness of L*a*b*.
pub fn stensby_1968(lab: [f64; 3]) -> f64 {
    lab[0] - 3.0 * lab[2] + 3.0 * lab[1]
}

/// ASTM E313 whiteness of XYZ.
pub fn astm_e313_whiteness(xyz: [f64; 3]) -> f64 {
    3.388 * xyz[2] - 3.0 * xyz[1]
}

/// Ganz (1979) whiteness W and tint T of chromaticity xy and luminance factor Y.
pub fn ganz_1979(xy: [f64; 2], y_lum: f64) -> [f64; 2] {
    let [x, y] = xy;
    [y_lum - 1868.322 * x - 3695.690 * y + 1809.441, -1001.223 * x + 748.366 * y + 68.261]
}

/// CIE 015:2004 whiteness W and tint T of chromaticity xy and luminance factor Y against the
/// white's chromaticity xy_n, for the 2° (`ten_degree` false) or 10° observer.
pub fn cie_2004(xy: [f64; 2], y_lum: f64, xy_n: [f64; 2], ten_degree: bool) -> [f64; 2] {
    let (dx, dy) = (xy_n[0] - xy[0], xy_n[1] - xy[1]);
    [y_lum + 800.0 * dx + 1700.0 * dy, (if ten_degree { 900.0 } else { 1000.0 }) * dx - 650.0 * dy]
}

/// ASTM D1925 yellowness of XYZ.
pub fn astm_d1925_yellowness(xyz: [f64; 3]) -> f64 {
    100.0 * (1.28 * xyz[0] - 1.06 * xyz[2]) / xyz[1]
}

/// ASTM E313's alternative yellowness of XYZ.
pub fn astm_e313_alternative_yellowness(xyz: [f64; 3]) -> f64 {
    100.0 * (1.0 - 0.847 * xyz[2] / xyz[1])
}

/// ASTM E313 yellowness of XYZ with coefficients (C_X, C_Z).
pub fn astm_e313_yellowness(xyz: [f64; 3], c: [f64; 2]) -> f64 {
    100.0 * (c[0] * xyz[0] - c[1] * xyz[2]) / xyz[1]
}

/// ASTM E313-15's yellowness coefficients (C_X, C_Z) for an observer (CIE 1931 2° or 1964
/// 10°) and illuminant ("C" or "D65").
pub fn astm_e313_coefficients(observer: Observer, illuminant: &str) -> Result<[f64; 2]> {
    let ill = crate::names::lookup("ASTM E313 illuminant", illuminant, &[("C", 0usize), ("D65", 1)], &["C", "D65"])?;
    match observer {
        Observer::Cie1931_2 => Ok([[1.2769, 1.0592], [1.2985, 1.1335]][ill]),
        Observer::Cie1964_10 => Ok([[1.2871, 1.0781], [1.3013, 1.1498]][ill]),
        other => {
            Err(invalid!("ASTM E313 gives coefficients for the CIE 1931 2° and 1964 10° observers, not {other:?}"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_perfect_white_and_the_standards_examples() {
        // CIE 015:2004: the perfect reflecting diffuser (x = x_n, Y = 100) has W = 100, T = 0.
        assert_eq!(cie_2004([0.3138, 0.3310], 100.0, [0.3138, 0.3310], true), [100.0, 0.0]);
        // Berger and Taube give the white's own indices: 0.333·100 and 400 − 300.
        let w = [94.811, 100.0, 107.304];
        assert!((berger_1959(w, w) - 33.3).abs() < 1e-12 && (taube_1960(w, w) - 100.0).abs() < 1e-12);
        // ASTM E313 yellowness of the white under its own coefficients' illuminant, D65 2°
        // (X, Z = 95.047, 108.883): 100·(1.2985·95.047 − 1.1335·108.883)/100 ≈ 0.0.
        let c = astm_e313_coefficients(Observer::Cie1931_2, "D65").unwrap();
        assert!(astm_e313_yellowness([95.047, 100.0, 108.883], c).abs() < 0.05);
        assert!(astm_d1925_yellowness([1.0, 0.0, 1.0]).is_infinite());
        assert!(astm_e313_coefficients(Observer::Cie2015_2, "C").is_err());
    }
}
