//! # RGB colour spaces
//!
//! Spaces from primaries and a white point (here), their transfer functions (`transfer`: IEC
//! 61966-2-1, ITU-R BT.709/2020/2100/1886, SMPTE ST 2084, ISO 22028-2, the camera logs), compiled
//! decode → matrix → gamut → encode transforms (`pipeline`) and gamut mapping of out-of-range
//! colours (`gamut`), and Monte-Carlo volumes (`volume`). Standards: SMPTE RP 177-1993 (the normalized primary matrix).
//!
//! RGB colour spaces from primaries and a white point.
//!
//! The normalized primary matrix (SMPTE RP 177-1993): K holds the primaries' xyz as columns,
//! W = (x_w/y_w, 1, z_w/y_w), V = K⁻¹W, G = diag(V), and M = K·G maps linear RGB to XYZ with
//! RGB = (1, 1, 1) at the white (Y = 1). The published rounded matrices are kept beside the
//! derived ones as named constants; the colour spaces use the derived ones.
//!
//! ```
//! use chromata::rgb::color_space;
//! // sRGB's white (1, 1, 1) maps to its white point's XYZ (Y = 1).
//! let srgb = color_space("sRGB").unwrap();
//! let white = srgb.rgb_to_xyz.mul_vec([1.0, 1.0, 1.0]);
//! let expected = srgb.white_xyz();
//! assert!((0..3).all(|k| (white[k] - expected[k]).abs() < 1e-12));
//! ```

pub mod curves;
pub mod gamut;
#[cfg(target_arch = "x86_64")]
mod int_avx2;
#[cfg(target_arch = "x86_64")]
mod int_avx512;
#[cfg(all(test, target_arch = "x86_64"))]
mod int_tests;
pub mod pipeline;
pub mod transfer;
pub mod volume;

use crate::error::Result;
use crate::invalid;
use crate::math::Mat3;
use crate::rgb::transfer::Transfer;

/// The 3×3 RGB → XYZ matrix of primaries (rows: red, green, blue xy) and a white given as XYZ.
/// Singular or non-finite primaries are an error.
pub fn normalized_primary_matrix(primaries: [[f64; 2]; 3], white_xyz: [f64; 3]) -> Result<Mat3> {
    let col = |xy: [f64; 2]| -> Result<[f64; 3]> {
        if !(xy[0].is_finite() && xy[1].is_finite()) {
            return Err(invalid!("primary chromaticity {xy:?} must be finite"));
        }
        Ok([xy[0], xy[1], 1.0 - xy[0] - xy[1]])
    };
    if !white_xyz.iter().all(|v| v.is_finite()) || white_xyz[1] <= 0.0 {
        return Err(invalid!("the white point must be finite with Y > 0, got XYZ {white_xyz:?}"));
    }
    let k = Mat3::from_cols(col(primaries[0])?, col(primaries[1])?, col(primaries[2])?);
    let k_inv = k.inverse().ok_or_else(|| {
        invalid!("the primaries {primaries:?} are collinear (singular matrix); they cannot span a colour space")
    })?;
    let w = [white_xyz[0] / white_xyz[1], 1.0, white_xyz[2] / white_xyz[1]];
    let v = k_inv.mul_vec(w);
    Ok(k * Mat3::diag(v))
}

/// The primaries (rows: red, green, blue xy) and white xy of an RGB → XYZ matrix: the
/// chromaticities of its columns and of its row sums (the inverse of
/// `normalized_primary_matrix`, as colour-science's `primaries_whitepoint`). A column without a
/// chromaticity (summing to 0, non-finite) gives NaN for that point.
pub fn primaries_whitepoint(m: &Mat3) -> ([[f64; 2]; 3], [f64; 2]) {
    let xy = |v: [f64; 3]| -> [f64; 2] {
        let s = v[0] + v[1] + v[2];
        if s == 0.0 || !s.is_finite() {
            return [f64::NAN; 2];
        }
        [v[0] / s, v[1] / s]
    };
    let col = |j: usize| [m.0[0][j], m.0[1][j], m.0[2][j]];
    let white = m.mul_vec([1.0; 3]);
    ([xy(col(0)), xy(col(1)), xy(col(2))], xy(white))
}

/// The luminance Y of linear RGB: the middle row of the space's RGB → XYZ matrix (`y_row`,
/// from `normalized_primary_matrix`) applied to it.
#[inline]
pub fn luminance(rgb: [f64; 3], y_row: [f64; 3]) -> f64 {
    y_row[0] * rgb[0] + y_row[1] * rgb[1] + y_row[2] * rgb[2]
}

/// White point xy → XYZ with Y = 1.
pub fn xy_white(xy: [f64; 2]) -> [f64; 3] {
    crate::colorimetry::chromaticity::xy_to_xyz(xy)
}

/// An RGB colour space: primaries, white point, transfer function, and its derived matrices.
#[derive(Clone, Debug, PartialEq)]
pub struct ColorSpace {
    /// The space's name.
    pub name: String,
    /// The chromaticities x, y of the red, green and blue primaries.
    pub primaries: [[f64; 2]; 3],
    /// The white point's chromaticity.
    pub white: [f64; 2],
    /// The transfer function of encoded values.
    pub transfer: Transfer,
    /// Linear RGB → XYZ (the normalised primary matrix, white at Y = 1).
    pub rgb_to_xyz: Mat3,
    /// XYZ → linear RGB, the inverse.
    pub xyz_to_rgb: Mat3,
}

impl ColorSpace {
    /// A space from its primaries and white (SMPTE RP 177 normalised primary matrix); singular
    /// primaries are an error.
    pub fn new(name: &str, primaries: [[f64; 2]; 3], white: [f64; 2], transfer: Transfer) -> Result<Self> {
        let rgb_to_xyz = normalized_primary_matrix(primaries, xy_white(white))?;
        let xyz_to_rgb = rgb_to_xyz.inverse().ok_or_else(|| invalid!("the primaries are singular"))?;
        Ok(ColorSpace { name: name.to_string(), primaries, white, transfer, rgb_to_xyz, xyz_to_rgb })
    }

    /// The white point as XYZ with Y = 1.
    pub fn white_xyz(&self) -> [f64; 3] {
        xy_white(self.white)
    }
}

/// White points used by the built-in spaces (each space's own document gives them to 4–5
/// decimals; these are those values, not CIE 015's 5-decimal ones).
pub const D65: [f64; 2] = [0.3127, 0.3290];
/// D50 as ICC profiles and ROMM RGB give it.
pub const D50: [f64; 2] = [0.3457, 0.3585];
/// The ACES white (SMPTE ST 2065-1), close to D60.
pub const ACES_WHITE: [f64; 2] = [0.32168, 0.33767];
/// The DCI-P3 projector white (SMPTE RP 431-2).
pub const DCI_WHITE: [f64; 2] = [0.314, 0.351];
/// The equal-energy white E.
pub const E_WHITE: [f64; 2] = [1.0 / 3.0, 1.0 / 3.0];

const BT709: [[f64; 2]; 3] = [[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]];
const P3: [[f64; 2]; 3] = [[0.680, 0.320], [0.265, 0.690], [0.150, 0.060]];
const BT2020: [[f64; 2]; 3] = [[0.708, 0.292], [0.170, 0.797], [0.131, 0.046]];
const AP0: [[f64; 2]; 3] = [[0.7347, 0.2653], [0.0, 1.0], [0.0001, -0.0770]];
const AP1: [[f64; 2]; 3] = [[0.713, 0.293], [0.165, 0.830], [0.128, 0.044]];

/// The built-in spaces: (name, aliases, primaries, white, transfer). Sources:
/// sRGB — IEC 61966-2-1:1999; Display P3 — Apple (SMPTE EG 432-1 primaries, D65, sRGB curve);
/// DCI-P3 — SMPTE RP 431-2 (gamma 2.6); Rec.709 — ITU-R BT.709-6 (its OETF); Rec.2020 —
/// ITU-R BT.2020-2; Rec.2100 PQ / HLG — ITU-R BT.2100-2 (ST 2084 on 1 = 10000 cd/m², HLG OETF);
/// Adobe RGB (1998) — Adobe (gamma 563/256); ProPhoto RGB — ISO 22028-2 ROMM; ACES2065-1 —
/// SMPTE ST 2065-1 (AP0); ACEScg, ACEScct — Academy S-2014-004, S-2016-001 (AP1); DaVinci Wide
/// Gamut — Blackmagic whitepaper; ARRI Wide Gamut 4 — ARRI LogC4 specification; S-Gamut3 —
/// Sony; V-Gamut — Panasonic; CIE RGB — CIE 1931 (Wright–Guild) primaries, white E, gamma 2.2
/// as colour-science defines it; XYZ — CIE XYZ itself (white E).
#[allow(clippy::type_complexity)]
const BUILT_IN: &[(&str, &[&str], [[f64; 2]; 3], [f64; 2], Transfer)] = &[
    ("sRGB", &["IEC 61966-2-1"], BT709, D65, Transfer::Srgb),
    ("Display P3", &["P3-D65"], P3, D65, Transfer::Srgb),
    ("DCI-P3", &["P3-DCI"], P3, DCI_WHITE, Transfer::Gamma(2.6)),
    ("Rec.709", &["BT.709", "ITU-R BT.709"], BT709, D65, Transfer::Bt709),
    ("Rec.2020", &["BT.2020", "ITU-R BT.2020"], BT2020, D65, Transfer::Bt2020),
    ("Rec.2100 PQ", &["BT.2100 PQ", "ITU-R BT.2100 PQ"], BT2020, D65, Transfer::Pq),
    ("Rec.2100 HLG", &["BT.2100 HLG", "ITU-R BT.2100 HLG"], BT2020, D65, Transfer::Hlg),
    (
        "Adobe RGB (1998)",
        &["Adobe RGB"],
        [[0.64, 0.33], [0.21, 0.71], [0.15, 0.06]],
        D65,
        Transfer::Gamma(563.0 / 256.0),
    ),
    ("ProPhoto RGB", &["ROMM RGB"], [[0.7347, 0.2653], [0.1596, 0.8404], [0.0366, 0.0001]], D50, Transfer::Romm),
    ("ACES2065-1", &["AP0", "ACES"], AP0, ACES_WHITE, Transfer::Linear),
    ("ACEScg", &["AP1"], AP1, ACES_WHITE, Transfer::Linear),
    ("ACEScct", &[], AP1, ACES_WHITE, Transfer::AcesCct),
    (
        "DaVinci Wide Gamut",
        &["DWG"],
        [[0.8000, 0.3130], [0.1682, 0.9877], [0.0790, -0.1155]],
        D65,
        Transfer::DavinciIntermediate,
    ),
    ("ARRI Wide Gamut 4", &["AWG4"], [[0.7347, 0.2653], [0.1424, 0.8576], [0.0991, -0.0308]], D65, Transfer::ArriLogC4),
    ("S-Gamut3", &[], [[0.730, 0.280], [0.140, 0.855], [0.100, -0.050]], D65, Transfer::SLog3),
    ("V-Gamut", &[], [[0.730, 0.280], [0.165, 0.840], [0.100, -0.030]], D65, Transfer::VLog),
    (
        "CIE RGB",
        &[],
        [
            [0.734_742_840_005_998, 0.265_257_159_994_002],
            [0.273_779_033_824_958, 0.717_477_700_256_116],
            [0.166_555_629_580_28, 0.008_910_726_182_545],
        ],
        E_WHITE,
        Transfer::Gamma(2.2),
    ),
    ("XYZ", &["CIE XYZ"], [[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]], E_WHITE, Transfer::Linear),
];

/// The names `color_space` accepts.
pub fn names() -> Vec<&'static str> {
    BUILT_IN.iter().map(|e| e.0).collect()
}

/// A built-in colour space by name (case- and punctuation-insensitive; aliases such as
/// "BT.709" or "AP1" accepted).
pub fn color_space(name: &str) -> Result<ColorSpace> {
    let entries: Vec<(&str, usize)> = BUILT_IN
        .iter()
        .enumerate()
        .flat_map(|(i, e)| std::iter::once((e.0, i)).chain(e.1.iter().map(move |a| (*a, i))))
        .collect();
    let i = crate::names::lookup("colour space", name, &entries, &names())?;
    let (n, _, p, w, t) = BUILT_IN[i];
    ColorSpace::new(n, p, w, t)
}

/// IEC 61966-2-1:1999 §5.2: the sRGB matrices as published, rounded to 4 decimals.
pub const SRGB_RGB_TO_XYZ_IEC: Mat3 =
    Mat3([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]);
/// IEC 61966-2-1:1999 §5.2: the inverse sRGB matrix as published, rounded to 4 decimals.
pub const SRGB_XYZ_TO_RGB_IEC: Mat3 =
    Mat3([[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]]);
/// SMPTE ST 2065-1:2012 §4.2: AP0 to XYZ and back, 10 decimals.
pub const AP0_TO_XYZ_ST2065: Mat3 = Mat3([
    [0.952_552_395_9, 0.0, 0.000_093_678_6],
    [0.343_966_449_8, 0.728_166_096_6, -0.072_132_546_4],
    [0.0, 0.0, 1.008_825_184_4],
]);
/// SMPTE ST 2065-1:2012 §4.2: XYZ to AP0, 10 decimals.
pub const XYZ_TO_AP0_ST2065: Mat3 = Mat3([
    [1.049_811_017_5, 0.0, -0.000_097_484_5],
    [-0.495_903_023_1, 1.373_313_045_8, 0.098_240_036_1],
    [0.0, 0.0, 0.991_252_018_2],
]);
/// Academy S-2014-004: AP1 to XYZ, 10 decimals.
pub const AP1_TO_XYZ_S2014: Mat3 = Mat3([
    [0.662_454_181_1, 0.134_004_206_5, 0.156_187_687_0],
    [0.272_228_716_8, 0.674_081_765_8, 0.053_689_517_4],
    [-0.005_574_649_5, 0.004_060_733_5, 1.010_339_100_3],
]);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn npm_matches_published_matrices() {
        let srgb = color_space("sRGB").unwrap();
        assert!(srgb.rgb_to_xyz.max_abs_diff(&SRGB_RGB_TO_XYZ_IEC) < 5e-5);
        let ap0 = color_space("ACES2065-1").unwrap();
        assert!(ap0.rgb_to_xyz.max_abs_diff(&AP0_TO_XYZ_ST2065) < 1e-10, "{:?}", ap0.rgb_to_xyz);
        assert!(ap0.xyz_to_rgb.max_abs_diff(&XYZ_TO_AP0_ST2065) < 1e-10);
        let ap1 = color_space("ap1").unwrap();
        assert!(ap1.rgb_to_xyz.max_abs_diff(&AP1_TO_XYZ_S2014) < 1e-10);
    }

    #[test]
    fn white_maps_to_rgb_one_and_names_resolve() {
        for n in names() {
            let cs = color_space(n).unwrap();
            let rgb = cs.xyz_to_rgb.mul_vec(cs.white_xyz());
            assert!(rgb.iter().all(|v| (v - 1.0).abs() < 1e-12), "{n}: {rgb:?}");
        }
        assert_eq!(color_space("bt.709").unwrap().name, "Rec.709");
        assert!(color_space("sRGB2").unwrap_err().to_string().contains("ACEScg"));
    }

    #[test]
    fn singular_primaries_are_refused() {
        let err = normalized_primary_matrix([[0.1, 0.1], [0.2, 0.2], [0.3, 0.3]], [0.95, 1.0, 1.09]).unwrap_err();
        assert!(err.to_string().contains("collinear"));
    }
}
