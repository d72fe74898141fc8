//! What to do with colours outside the target's [0, 1] RGB cube after a conversion (in linear
//! light, before encoding).
//!
//! - `Keep`: nothing (the default: values outside [0, 1] are data, not errors).
//! - `Clip`: clamp each channel to [0, 1] (changes hue and saturation).
//! - `ClipPreserveHue`: move the colour straight towards the achromatic colour of the same
//!   luminance (clamped to [0, 1]) just far enough to enter the cube: hue is kept, saturation
//!   reduced.
//! - `Compress`: the ACES Reference Gamut Compression (ACES 1.3, Academy "RGC" LMT): distances
//!   from the achromatic axis beyond a threshold are compressed smoothly towards a limit; colours
//!   inside the thresholds are untouched. Published parameters: thresholds (0.815, 0.803, 0.880),
//!   limits (1.147, 1.264, 1.312) for the cyan, magenta and yellow directions, power 1.2.

use crate::error::Result;

/// Parameters of distance-based gamut compression (ACES 1.3 Reference Gamut Compression).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Compression {
    /// Distances from the achromatic axis beyond which compression starts, per channel direction.
    pub threshold: [f64; 3],
    /// The distances that are compressed onto the gamut boundary (1.0).
    pub limit: [f64; 3],
    /// The curve's exponent.
    pub power: f64,
}

impl Compression {
    /// The ACES 1.3 Reference Gamut Compression parameters.
    pub const ACES_RGC: Compression =
        Compression { threshold: [0.815, 0.803, 0.880], limit: [1.147, 1.264, 1.312], power: 1.2 };

    fn scale(&self, i: usize) -> f64 {
        let (t, l, p) = (self.threshold[i], self.limit[i], self.power);
        (l - t) / (((1.0 - t) / (l - t)).powf(-p) - 1.0).powf(1.0 / p)
    }

    fn compress(&self, d: f64, i: usize) -> f64 {
        let t = self.threshold[i];
        if !(d >= t) {
            return d;
        }
        let s = self.scale(i);
        let x = (d - t) / s;
        t + s * x / (1.0 + x.powf(self.power)).powf(1.0 / self.power)
    }
}

/// What to do with linear values outside [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gamut {
    /// Nothing: values pass through.
    Keep,
    /// Each channel clamped to [0, 1] on its own (NaN stays NaN).
    Clip,
    /// With the target's luminance weights (the Y row of its RGB → XYZ matrix).
    ClipPreserveHue([f64; 3]),
    /// Distance-based compression towards the achromatic axis.
    Compress(Compression),
}

impl Gamut {
    /// The canonical names of the mapping modes ("none" also names `Keep`).
    pub const NAMES: [&'static str; 3] = ["clip", "clip-preserve-hue", "compress"];

    /// A mode by name; `luminance` is the target's Y row, used by "clip-preserve-hue".
    pub fn from_name(name: &str, luminance: [f64; 3]) -> Result<Self> {
        let mode = crate::names::lookup(
            "gamut mapping",
            name,
            &[("clip", 0), ("clip-preserve-hue", 1), ("compress", 2), ("ACES RGC", 2), ("none", 3), ("keep", 3)],
            &Self::NAMES,
        )?;
        Ok(match mode {
            0 => Gamut::Clip,
            1 => Gamut::ClipPreserveHue(luminance),
            2 => Gamut::Compress(Compression::ACES_RGC),
            _ => Gamut::Keep,
        })
    }

    /// The mapping of one linear colour.
    #[inline]
    pub fn apply(&self, rgb: [f64; 3]) -> [f64; 3] {
        match self {
            Gamut::Keep => rgb,
            Gamut::Clip => rgb.map(|v| if v.is_nan() { v } else { v.clamp(0.0, 1.0) }),
            Gamut::ClipPreserveHue(w) => {
                if !out_of_gamut(rgb, 0.0) || rgb.iter().any(|v| !v.is_finite()) {
                    return rgb;
                }
                let a = (w[0] * rgb[0] + w[1] * rgb[1] + w[2] * rgb[2]).clamp(0.0, 1.0);
                let mut s: f64 = 1.0;
                for &c in &rgb {
                    if c > 1.0 {
                        s = s.min((1.0 - a) / (c - a));
                    } else if c < 0.0 {
                        s = s.min(a / (a - c));
                    }
                }
                rgb.map(|c| (a + s * (c - a)).clamp(0.0, 1.0))
            }
            Gamut::Compress(p) => {
                let ach = rgb[0].max(rgb[1]).max(rgb[2]);
                if ach == 0.0 || !ach.is_finite() {
                    return rgb;
                }
                let mut out = rgb;
                for i in 0..3 {
                    let d = (ach - rgb[i]) / ach.abs();
                    if d >= p.threshold[i] {
                        out[i] = ach - p.compress(d, i) * ach.abs();
                    }
                }
                out
            }
        }
    }
}

/// True when any channel is not within [−tolerance, 1 + tolerance]: below, above, or NaN (a NaN
/// channel is no colour of the space, as colour-science's reachability tests count it).
#[inline]
pub fn out_of_gamut(rgb: [f64; 3], tolerance: f64) -> bool {
    rgb.iter().any(|&v| !(v >= -tolerance && v <= 1.0 + tolerance))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn out_of_gamut_counts_nan_as_outside() {
        assert!(!out_of_gamut([0.0, 0.5, 1.0], 0.0));
        assert!(out_of_gamut([f64::NAN, 0.5, 0.5], 0.0) && out_of_gamut([0.5, 0.5, f64::INFINITY], 1.0));
        assert!(!out_of_gamut([-0.01, 0.5, 1.01], 0.01 + 1e-12) && out_of_gamut([-0.02, 0.5, 0.5], 0.01));
    }

    #[test]
    fn modes() {
        let w = [0.2126, 0.7152, 0.0722];
        assert_eq!(Gamut::Clip.apply([1.2, -0.1, 0.5]), [1.0, 0.0, 0.5]);
        let inside = [0.2, 0.5, 0.9];
        for g in [Gamut::Clip, Gamut::ClipPreserveHue(w), Gamut::Compress(Compression::ACES_RGC)] {
            assert_eq!(g.apply(inside), inside);
        }
        let out = Gamut::ClipPreserveHue(w).apply([1.3, 0.2, -0.2]);
        assert!(out.iter().all(|v| (0.0..=1.0).contains(v)), "{out:?}");
        // Hue kept: the result is on the line from the achromatic point through the colour.
        let a = w[0] * 1.3 + w[1] * 0.2 + w[2] * -0.2;
        let k = (out[0] - a) / (1.3 - a);
        assert!(((out[1] - a) - k * (0.2 - a)).abs() < 1e-12 && ((out[2] - a) - k * (-0.2 - a)).abs() < 1e-12);
        // RGC: distance at the limit maps to 1 (the gamut boundary).
        let p = Compression::ACES_RGC;
        assert!((p.compress(p.limit[0], 0) - 1.0).abs() < 1e-12);
        let c = Gamut::Compress(p).apply([1.0, 0.5, -0.1]);
        assert!(c[2] >= 0.0 && c[2] < 0.1 && c[0] == 1.0, "{c:?}");
    }
}
