//! ICC profiles for image files (via the pure-Rust `moxcms` crate): the standard profiles of the
//! common spaces to embed when writing, and identification of an embedded profile as one of the
//! built-in spaces — by its colorants (the primaries Bradford-adapted to the D50 PCS, as ICC v4
//! requires) and its tone curves — or as unknown, never a guess.

use crate::adaptation::{matrix_chromatic_adaptation, Cat, BRADFORD};
use crate::error::Result;
use crate::invalid;
use crate::rgb::{color_space, names, ColorSpace};
use moxcms::{ColorProfile, ToneReprCurve};

/// The ICC PCS white (D50, ICC.1:2010 §7.2.16).
const PCS_D50: [f64; 3] = [0.9642, 1.0, 0.8249];

/// A standard ICC profile for a built-in space, when there is one.
pub fn profile_for(space: &str) -> Result<Option<Vec<u8>>> {
    let cs = color_space(space)?;
    let profile = match cs.name.as_str() {
        "sRGB" => ColorProfile::new_srgb(),
        "Display P3" => ColorProfile::new_display_p3(),
        "DCI-P3" => ColorProfile::new_dci_p3(),
        "Rec.2020" => ColorProfile::new_bt2020(),
        "Rec.2100 PQ" => ColorProfile::new_bt2020_pq(),
        "Rec.2100 HLG" => ColorProfile::new_bt2020_hlg(),
        "Adobe RGB (1998)" => ColorProfile::new_adobe_rgb(),
        "ProPhoto RGB" => ColorProfile::new_pro_photo_rgb(),
        "ACES2065-1" => ColorProfile::new_aces_aces_2065_1_linear(),
        "ACEScg" => ColorProfile::new_aces_cg_linear(),
        _ => return Ok(None),
    };
    profile.encode().map(Some).map_err(|e| invalid!("cannot encode the ICC profile for {space}: {e:?}"))
}

/// Evaluates an ICC tone curve (lut or parametric, ICC.1:2010 §10.18) at x ∈ [0, 1].
fn eval_curve(curve: &ToneReprCurve, x: f64) -> Option<f64> {
    match curve {
        ToneReprCurve::Lut(v) if v.is_empty() => Some(x),
        ToneReprCurve::Lut(v) if v.len() == 1 => Some(x.powf(v[0] as f64 / 256.0)),
        ToneReprCurve::Lut(v) => {
            let p = x * (v.len() - 1) as f64;
            let i = (p as usize).min(v.len() - 2);
            let t = p - i as f64;
            Some((v[i] as f64 * (1.0 - t) + v[i + 1] as f64 * t) / 65535.0)
        }
        ToneReprCurve::Parametric(p) => {
            let g = *p.first()? as f64;
            let q = |k: usize| p.get(k).map(|v| *v as f64).unwrap_or(0.0);
            let (a, b, c, d, e, f) = (q(1), q(2), q(3), q(4), q(5), q(6));
            Some(match p.len() {
                1 => x.powf(g),
                3 => {
                    if x >= -b / a {
                        (a * x + b).powf(g)
                    } else {
                        0.0
                    }
                }
                4 => {
                    if x >= -b / a {
                        (a * x + b).powf(g) + c
                    } else {
                        c
                    }
                }
                5 => {
                    if x >= d {
                        (a * x + b).powf(g)
                    } else {
                        c * x
                    }
                }
                7 => {
                    if x >= d {
                        (a * x + b).powf(g) + e
                    } else {
                        c * x + f
                    }
                }
                _ => return None,
            })
        }
    }
}

fn colorants_d50(cs: &ColorSpace) -> Result<[[f64; 3]; 3]> {
    let adapt = matrix_chromatic_adaptation(cs.white_xyz(), PCS_D50, Cat::Matrix(BRADFORD), (1.0, 1.0))?;
    let m = adapt * cs.rgb_to_xyz;
    Ok([0, 1, 2].map(|c| [m.0[0][c], m.0[1][c], m.0[2][c]]))
}

/// The built-in space an ICC profile describes, or None when it matches none (within 2e-3 in
/// its colorants and 3e-3 in its tone curves at ten points).
pub fn identify(icc: &[u8]) -> Result<Option<&'static str>> {
    // The ICC parser meets untrusted bytes: a panic inside it is an error, not an abort.
    crate::image::guard::guarded(std::path::Path::new("the embedded ICC profile"), "ICC", || identify_unguarded(icc))
}

fn identify_unguarded(icc: &[u8]) -> Result<Option<&'static str>> {
    let p =
        ColorProfile::new_from_slice(icc).map_err(|e| invalid!("the embedded ICC profile cannot be read: {e:?}"))?;
    let col = [p.red_colorant, p.green_colorant, p.blue_colorant].map(|v| [v.x, v.y, v.z]);
    let curves = [&p.red_trc, &p.green_trc, &p.blue_trc];
    for name in names() {
        let cs = color_space(name)?;
        let ours = colorants_d50(&cs)?;
        let close = (0..3).all(|k| (0..3).all(|q| (ours[k][q] - col[k][q]).abs() < 2e-3));
        if !close {
            continue;
        }
        let curves_match = curves.iter().all(|c| match c {
            Some(curve) => (1..=10).all(|i| {
                let x = i as f64 / 10.0;
                eval_curve(curve, x).is_some_and(|y| (y - cs.transfer.decode(x)).abs() < 3e-3)
            }),
            None => false,
        });
        if curves_match {
            return Ok(Some(name));
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_profiles_identify_as_their_spaces() {
        for name in ["sRGB", "Display P3", "Rec.2020", "Adobe RGB (1998)", "ProPhoto RGB", "ACEScg"] {
            let icc = profile_for(name).unwrap().unwrap();
            assert_eq!(identify(&icc).unwrap(), Some(name), "{name}");
        }
        assert!(profile_for("V-Gamut").unwrap().is_none());
        assert!(identify(b"not a profile").is_err());
    }
}
