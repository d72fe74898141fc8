//! # Camera raw colour
//!
//! The colour model of the Adobe DNG specification (1.6/1.7, chapter 6, "Mapping Camera Color
//! Space to CIE XYZ Space") as the Adobe DNG SDK's `dng_color_spec` implements it, on plain
//! data: a `CameraProfile` of one, two or three calibrations (ColorMatrix, CameraCalibration,
//! ForwardMatrix under a CalibrationIlluminant) and the AnalogBalance.
//!
//! - Interpolation (`ColorSpec::xyz_to_camera`): two calibrations are blended linearly in
//!   inverse colour temperature of the white (its DNG temperature, Robertson's method with the
//!   SDK's table), clamped to the nearer calibration outside their range; three (DNG 1.6) by the
//!   SDK's inverse-distance weights in (1500/T, tint/200). A profile whose second illuminant has
//!   no temperature (code 0 "unknown") or the same as the first is used single-illuminant, with
//!   the first calibration only, as the SDK does.
//! - `ColorSpec::neutral_to_xy`: the white of a camera neutral (AsShotNeutral) by the SDK's
//!   fixed-point iteration from D50: at most 30 passes, stopping when |Δx| + |Δy| < 1e-7, the
//!   last two estimates averaged if it has not converged. `xy_to_neutral` is the way back.
//! - `ColorSpec::camera_to_pcs`: camera → XYZ D50, through the ForwardMatrix when the profile has
//!   one (FM · diag(reference neutral)⁻¹ · (AB·CC)⁻¹), else the inverse of
//!   ColorMatrix · Bradford(D50 → white) scaled so that D50 just saturates the largest channel.
//! - `light_source`: the EXIF LightSource codes with the temperatures and whites the SDK gives
//!   them; `dng`: the DNG tags read from the file's TIFF structure.
//! - `correction`: colour correction matrices fitted from a chart's camera RGB to its reference
//!   colours (Cheung et al. 2004, Finlayson et al. 2015's root-polynomials, Vandermonde), as
//!   colour-science's `colour.characterisation` defines them.
//!
//! Two choices where the SDK is inconsistent, documented in docs/accuracy.md: the SDK
//! premultiplies AB·CC into ColorMatrix1/2 but not into ColorMatrix3, and normalises
//! ForwardMatrix1/2 but not ForwardMatrix3; chromata treats all three calibrations alike (the
//! same when AnalogBalance and CameraCalibration are identity and the forward matrices are
//! normalised, as camera profiles are written).
//!
//! ```
//! use chromata::camera::{light_source::LightSource, Calibration, CameraProfile};
//! use chromata::math::Mat3;
//! // A made-up camera whose colour matrices are the inverse of sRGB's RGB → XYZ.
//! let m = chromata::rgb::SRGB_XYZ_TO_RGB_IEC;
//! let cal = |light| Calibration { light, color_matrix: m, camera_calibration: Mat3::IDENTITY, forward_matrix: None };
//! let profile = CameraProfile::new(vec![cal(LightSource::Exif(17)), cal(LightSource::Exif(21))], [1.0; 3]).unwrap();
//! let spec = profile.color_spec();
//! let xy = spec.neutral_to_xy([0.5, 1.0, 0.8], 1e-7, 30).unwrap();
//! let back = spec.xy_to_neutral(xy);
//! assert!((back[0] / back[1] - 0.5).abs() < 1e-6);
//! ```

pub mod correction;
pub mod dng;
pub mod idt;
pub mod light_source;

use crate::colorimetry::chromaticity::{xy_to_xyz, xyz_to_xy};
use crate::error::Result;
use crate::invalid;
use crate::math::{Mat3, Vec3};
use crate::temperature::{xy_to_temperature_tint, RobertsonTable};
use light_source::{LightSource, PCS_WHITE_XY};

/// One calibration of a camera profile (DNG ColorMatrixN, CameraCalibrationN, ForwardMatrixN,
/// CalibrationIlluminantN).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Calibration {
    /// The calibration illuminant.
    pub light: LightSource,
    /// XYZ → reference camera space (ColorMatrix).
    pub color_matrix: Mat3,
    /// Reference → this individual camera (CameraCalibration; identity when absent).
    pub camera_calibration: Mat3,
    /// White-balanced camera → XYZ D50 (ForwardMatrix), when present.
    pub forward_matrix: Option<Mat3>,
}

/// A DNG camera profile: 1–3 calibrations and the AnalogBalance (three-channel cameras).
#[derive(Clone, Debug, PartialEq)]
pub struct CameraProfile {
    /// The calibrations, in the file's order.
    pub calibrations: Vec<Calibration>,
    /// The per-channel analog gains (AnalogBalance; 1, 1, 1 when absent).
    pub analog_balance: Vec3,
}

fn check_matrix(m: &Mat3, what: &str, invertible: bool) -> Result<()> {
    if !m.is_finite() {
        return Err(invalid!("{what} has a non-finite entry: {:?}", m.0));
    }
    if invertible && !(m.det().abs() > 1e-12) {
        return Err(invalid!("{what} is singular (determinant {:e}): {:?}", m.det(), m.0));
    }
    Ok(())
}

impl CameraProfile {
    /// A profile, checked: 1–3 calibrations, finite invertible matrices, forward matrices whose
    /// rows add up to non-zero values (so they can be normalised to D50), a positive finite
    /// analog balance; with three calibrations, forward matrices on all or none.
    pub fn new(calibrations: Vec<Calibration>, analog_balance: Vec3) -> Result<Self> {
        if calibrations.is_empty() || calibrations.len() > 3 {
            return Err(invalid!("a camera profile has 1–3 calibrations, got {}", calibrations.len()));
        }
        if !analog_balance.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(invalid!("AnalogBalance must be three finite positive gains, got {analog_balance:?}"));
        }
        for (i, c) in calibrations.iter().enumerate() {
            let n = i + 1;
            check_matrix(&c.color_matrix, &format!("ColorMatrix{n}"), true)?;
            check_matrix(&c.camera_calibration, &format!("CameraCalibration{n}"), true)?;
            if let Some(fm) = &c.forward_matrix {
                check_matrix(fm, &format!("ForwardMatrix{n}"), true)?;
                let sums = fm.mul_vec([1.0; 3]);
                if sums.iter().any(|s| !(s.abs() > 1e-12)) {
                    return Err(invalid!(
                        "ForwardMatrix{n} maps camera white (1, 1, 1) to {sums:?}, which cannot be normalised to D50"
                    ));
                }
            }
            if let LightSource::Other(xy) = c.light {
                if !(xy.iter().all(|v| v.is_finite() && *v > 0.0) && xy[0] + xy[1] < 1.0) {
                    return Err(invalid!("IlluminantData{n}: ({}, {}) is not a chromaticity", xy[0], xy[1]));
                }
            }
        }
        if calibrations.len() == 3 {
            let with = calibrations.iter().filter(|c| c.forward_matrix.is_some()).count();
            if with != 0 && with != 3 {
                return Err(invalid!("a triple-illuminant profile needs ForwardMatrix1, 2 and 3 or none, got {with}"));
            }
        }
        Ok(CameraProfile { calibrations, analog_balance })
    }

    /// The interpolation model for this profile (built once, used for every white).
    pub fn color_spec(&self) -> ColorSpec {
        ColorSpec::new(self)
    }
}

/// How a profile's calibrations are combined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    /// One calibration (or two the SDK cannot interpolate between).
    Single,
    /// Two, with their temperatures (K), first below second.
    Dual(f64, f64),
    /// Three (DNG 1.6), with their lights' whites.
    Triple([[f64; 2]; 3]),
}

/// A profile prepared for interpolation (the SDK's `dng_color_spec`).
#[derive(Clone, Debug, PartialEq)]
pub struct ColorSpec {
    /// How the calibrations are combined.
    pub model: Model,
    /// AB · CC · CM per calibration, in the model's order.
    xyz_to_camera: Vec<Mat3>,
    /// Forward matrices normalised so that FM · (1, 1, 1) = XYZ D50.
    forward: Vec<Option<Mat3>>,
    camera_calibration: Vec<Mat3>,
    analog_balance: Mat3,
}

/// The linearised Bradford matrix (Lam 1985), as the DNG SDK's MapWhiteMatrix uses it.
const BRADFORD: Mat3 = crate::adaptation::BRADFORD;

/// The SDK's white mapping: Bradford from `from` to `to`, each cone gain pinned to [0.1, 10]
/// and negative cone whites taken as 0.
fn map_white(from: [f64; 2], to: [f64; 2]) -> Mat3 {
    let w1 = BRADFORD.mul_vec(xy_to_xyz(from)).map(|v| v.max(0.0));
    let w2 = BRADFORD.mul_vec(xy_to_xyz(to)).map(|v| v.max(0.0));
    let gain = |k: usize| (if w1[k] > 0.0 { w2[k] / w1[k] } else { 10.0 }).clamp(0.1, 10.0);
    let inverse = BRADFORD.inverse().expect("the Bradford matrix is invertible");
    inverse * Mat3::diag([gain(0), gain(1), gain(2)]) * BRADFORD
}

fn max_entry(v: Vec3) -> f64 {
    v[0].max(v[1]).max(v[2])
}

/// FM scaled row by row so that it maps camera (1, 1, 1) to XYZ D50 (the SDK's
/// NormalizeForwardMatrix).
fn normalise_forward(fm: &Mat3) -> Mat3 {
    let sums = fm.mul_vec([1.0; 3]);
    let d50 = xy_to_xyz(PCS_WHITE_XY);
    Mat3::diag([d50[0] / sums[0], d50[1] / sums[1], d50[2] / sums[2]]) * *fm
}

impl ColorSpec {
    fn new(profile: &CameraProfile) -> Self {
        let ab = Mat3::diag(profile.analog_balance);
        let mut cals: Vec<Calibration> = profile.calibrations.clone();
        let model = match cals.len() {
            3 => Model::Triple([cals[0].light.white_xy(), cals[1].light.white_xy(), cals[2].light.white_xy()]),
            2 => {
                let (t1, t2) = (cals[0].light.temperature(), cals[1].light.temperature());
                if t1 > 0.0 && t2 > 0.0 && t1 != t2 {
                    if t1 > t2 {
                        cals.swap(0, 1);
                    }
                    Model::Dual(t1.min(t2), t1.max(t2))
                } else {
                    cals.truncate(1);
                    Model::Single
                }
            }
            _ => Model::Single,
        };
        ColorSpec {
            model,
            xyz_to_camera: cals.iter().map(|c| ab * c.camera_calibration * c.color_matrix).collect(),
            forward: cals.iter().map(|c| c.forward_matrix.as_ref().map(normalise_forward)).collect(),
            camera_calibration: cals.iter().map(|c| c.camera_calibration).collect(),
            analog_balance: ab,
        }
    }

    /// The calibrations' weights for a white (they add up to 1).
    pub fn weights(&self, white: [f64; 2]) -> [f64; 3] {
        match self.model {
            Model::Single => [1.0, 0.0, 0.0],
            Model::Dual(t1, t2) => {
                let t = xy_to_temperature_tint(white, RobertsonTable::Dng)[0];
                let g = if !(t > t1) {
                    1.0 // also for a white whose temperature cannot be computed
                } else if t >= t2 {
                    0.0
                } else {
                    (1.0 / t - 1.0 / t2) / (1.0 / t1 - 1.0 / t2)
                };
                [g, 1.0 - g, 0.0]
            }
            Model::Triple(lights) => triple_weights(white, lights),
        }
    }

    fn blend(mats: &[Mat3], w: [f64; 3]) -> Mat3 {
        if mats.len() == 1 || w[0] >= 1.0 {
            return mats[0];
        }
        if mats.len() == 2 && w[1] >= 1.0 {
            return mats[1];
        }
        let mut m = Mat3([[0.0; 3]; 3]);
        for (k, mk) in mats.iter().enumerate() {
            for i in 0..3 {
                for j in 0..3 {
                    m.0[i][j] += w[k] * mk.0[i][j];
                }
            }
        }
        m
    }

    /// XYZ → camera for a white: the interpolated AB · CC · CM.
    pub fn xyz_to_camera(&self, white: [f64; 2]) -> Mat3 {
        Self::blend(&self.xyz_to_camera, self.weights(white))
    }

    /// The interpolated (normalised) forward matrix for a white, if the profile has one.
    pub fn forward_matrix(&self, white: [f64; 2]) -> Option<Mat3> {
        let w = self.weights(white);
        let present: Vec<Mat3> = self.forward.iter().flatten().copied().collect();
        match (present.len(), self.forward.len()) {
            (0, _) => None,
            (n, m) if n == m => Some(Self::blend(&present, w)),
            _ => Some(present[0]), // a dual profile with one forward matrix uses it alone (SDK)
        }
    }

    fn calibration(&self, white: [f64; 2]) -> Mat3 {
        Self::blend(&self.camera_calibration, self.weights(white))
    }

    /// The camera neutral of a white: XYZ → camera applied to the white, largest entry 1.
    pub fn xy_to_neutral(&self, white: [f64; 2]) -> Vec3 {
        let n = self.xyz_to_camera(white).mul_vec(xy_to_xyz(white));
        let m = max_entry(n);
        n.map(|v| v / m)
    }

    /// The white of a camera neutral by the SDK's fixed-point iteration from D50 (stopping when
    /// |Δx| + |Δy| < `tolerance`, at most `max_passes` passes; the SDK: 1e-7 and 30). None for
    /// a neutral that is not finite and positive or a white that leaves the chromaticity plane.
    pub fn neutral_to_xy(&self, neutral: Vec3, tolerance: f64, max_passes: usize) -> Option<[f64; 2]> {
        if !neutral.iter().all(|v| v.is_finite() && *v > 0.0) {
            return None;
        }
        let mut last = PCS_WHITE_XY;
        for pass in 0..max_passes.max(1) {
            let inverse = self.xyz_to_camera(last).inverse()?;
            let mut next = xyz_to_xy(inverse.mul_vec(neutral));
            if !(next[0].is_finite() && next[1].is_finite()) {
                return None;
            }
            if (next[0] - last[0]).abs() + (next[1] - last[1]).abs() < tolerance {
                return Some(next);
            }
            if pass + 1 == max_passes.max(1) {
                // Most likely a two-value oscillation: take the average and stop.
                next = [(last[0] + next[0]) * 0.5, (last[1] + next[1]) * 0.5];
            }
            last = next;
        }
        Some(last)
    }

    /// The SDK's camera white for a white: the neutral with its largest entry 1 and every entry
    /// pinned to [0.001, 1].
    pub fn camera_white(&self, white: [f64; 2]) -> Vec3 {
        self.xy_to_neutral(white).map(|v| v.clamp(0.001, 1.0))
    }

    /// Camera → XYZ D50 for a white (the SDK's CameraToPCS). None if a matrix on the way is
    /// singular.
    pub fn camera_to_pcs(&self, white: [f64; 2]) -> Option<Mat3> {
        let camera_white = self.camera_white(white);
        if let Some(fm) = self.forward_matrix(white) {
            let to_reference = (self.analog_balance * self.calibration(white)).inverse()?;
            let reference_white = to_reference.mul_vec(camera_white);
            let d = Mat3::diag(reference_white.map(|v| 1.0 / v));
            let m = fm * d * to_reference;
            return m.is_finite().then_some(m);
        }
        let pcs_to_camera = self.xyz_to_camera(white) * map_white(PCS_WHITE_XY, white);
        let scale = max_entry(pcs_to_camera.mul_vec(xy_to_xyz(PCS_WHITE_XY)));
        if !(scale.is_finite() && scale > 0.0) {
            return None;
        }
        pcs_to_camera.scale(1.0 / scale).inverse()
    }
}

/// DNG 1.6 triple-illuminant weights (the SDK's CalculateTripleIlluminantWeights): inverse
/// squared distances in (tint / 200, min(1500 / T, 1)) from the white to each light, normalised,
/// smoothstepped, those under 0.02 suppressed, renormalised.
fn triple_weights(white: [f64; 2], lights: [[f64; 2]; 3]) -> [f64; 3] {
    let point = |xy: [f64; 2]| {
        let [t, tint] = xy_to_temperature_tint(xy, RobertsonTable::Dng);
        [tint / 200.0, (1500.0 / t).min(1.0)]
    };
    let p = point(white);
    let mut w = lights.map(|l| {
        let q = point(l);
        1.0 / ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + 1e-8)
    });
    let sum: f64 = w.iter().sum();
    const MIN_WEIGHT: f64 = 0.02;
    for v in w.iter_mut() {
        let s = *v / sum;
        let smooth = s * s * (3.0 - 2.0 * s);
        *v = ((smooth - MIN_WEIGHT) / (1.0 - MIN_WEIGHT)).clamp(0.0, 1.0);
    }
    let sum: f64 = w.iter().sum();
    let (w1, w2) = (w[0] / sum, w[1] / sum);
    [w1, w2, (1.0 - w1 - w2).max(0.0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: [[f64; 3]; 3]) -> Mat3 {
        Mat3(rows)
    }

    // The Canon EOS 5D Mark II colour matrices colour-hdri 0.2.6's tests use
    // (colour_hdri/models/tests/test_adobe_dng.py): ColorMatrix1 under A, ColorMatrix2 under D65.
    const CM1: [[f64; 3]; 3] = [[0.5309, -0.0229, -0.0336], [-0.6241, 1.3265, 0.3337], [-0.0817, 0.1215, 0.6664]];
    const CM2: [[f64; 3]; 3] = [[0.4716, 0.0603, -0.0830], [-0.7798, 1.5474, 0.2480], [-0.1496, 0.1937, 0.6651]];

    fn canon(light1: LightSource, light2: LightSource) -> CameraProfile {
        let cal = |light, cm| Calibration {
            light,
            color_matrix: m(cm),
            camera_calibration: Mat3::IDENTITY,
            forward_matrix: None,
        };
        CameraProfile::new(vec![cal(light1, CM1), cal(light2, CM2)], [1.0; 3]).unwrap()
    }

    #[test]
    fn interpolation_is_linear_in_inverse_temperature_and_clamped() {
        // Given in the other order, the calibrations are swapped so that the first is the warmer.
        let swapped = canon(LightSource::Exif(21), LightSource::Exif(17)).color_spec();
        assert_eq!(swapped.model, Model::Dual(2850.0, 6500.0));
        let warm = crate::temperature::temperature_tint_to_xy([2000.0, 0.0], RobertsonTable::Dng);
        assert_eq!(swapped.xyz_to_camera(warm), m(CM2));
        let spec = canon(LightSource::Exif(17), LightSource::Exif(21)).color_spec();
        // At and beyond the calibrations, the nearer matrix exactly.
        assert_eq!(spec.xyz_to_camera(warm), m(CM1));
        let cool = crate::temperature::temperature_tint_to_xy([9000.0, 0.0], RobertsonTable::Dng);
        assert_eq!(spec.xyz_to_camera(cool), m(CM2));
        // Between: g = (1/T − 1/T2) / (1/T1 − 1/T2).
        let xy = crate::temperature::temperature_tint_to_xy([4000.0, 0.0], RobertsonTable::Dng);
        let t = xy_to_temperature_tint(xy, RobertsonTable::Dng)[0];
        let g = (1.0 / t - 1.0 / 6500.0) / (1.0 / 2850.0 - 1.0 / 6500.0);
        assert!(spec.xyz_to_camera(xy).max_abs_diff(&m(CM1).lerp(&m(CM2), 1.0 - g)) < 1e-15);
    }

    #[test]
    fn unknown_second_illuminant_makes_a_single_illuminant_profile() {
        let spec = canon(LightSource::Exif(17), LightSource::Exif(0)).color_spec();
        assert_eq!(spec.model, Model::Single);
        assert_eq!(spec.xyz_to_camera([0.3127, 0.329]), m(CM1));
    }

    #[test]
    fn neutral_round_trip_and_the_pcs_white() {
        let spec = canon(LightSource::Exif(17), LightSource::Exif(21)).color_spec();
        for white in [[0.4476, 0.4074], [0.3457, 0.3585], [0.3127, 0.329], [0.29, 0.30]] {
            let n = spec.xy_to_neutral(white);
            let back = spec.neutral_to_xy(n, 1e-15, 100).unwrap();
            assert!((back[0] - white[0]).abs() + (back[1] - white[1]).abs() < 1e-12, "{white:?} {back:?}");
            // The camera white maps to the PCS white (D50) up to the camera-white scaling.
            let pcs = spec.camera_to_pcs(white).unwrap().mul_vec(spec.camera_white(white));
            let xy = xyz_to_xy(pcs);
            assert!((xy[0] - 0.3457).abs() < 1e-12 && (xy[1] - 0.3585).abs() < 1e-12, "{xy:?}");
        }
    }

    #[test]
    fn triple_weights_favour_the_nearest_light_and_add_up_to_one() {
        let lights = [[0.4476, 0.4074], [0.3457, 0.3585], [0.3127, 0.329]];
        let w = triple_weights([0.4476, 0.4074], lights);
        assert!(w[0] > 0.999 && (w.iter().sum::<f64>() - 1.0).abs() < 1e-15, "{w:?}");
        let w = triple_weights([0.40, 0.39], lights);
        assert!(w[0] > w[1] && w[1] > w[2] && (w.iter().sum::<f64>() - 1.0).abs() < 1e-15, "{w:?}");
    }

    #[test]
    fn bad_profiles_are_refused() {
        let cal = |cm: Mat3| Calibration {
            light: LightSource::Exif(21),
            color_matrix: cm,
            camera_calibration: Mat3::IDENTITY,
            forward_matrix: None,
        };
        assert!(CameraProfile::new(vec![], [1.0; 3]).is_err());
        assert!(CameraProfile::new(vec![cal(Mat3([[0.0; 3]; 3]))], [1.0; 3]).is_err());
        assert!(CameraProfile::new(vec![cal(Mat3([[f64::NAN; 3]; 3]))], [1.0; 3]).is_err());
        assert!(CameraProfile::new(vec![cal(m(CM1))], [1.0, 0.0, 1.0]).is_err());
        let mut c = cal(m(CM1));
        c.forward_matrix = Some(Mat3([[1.0, -1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]));
        assert!(CameraProfile::new(vec![c], [1.0; 3]).is_err());
    }
}
