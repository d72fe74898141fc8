//! Camera log curves with their coding options, ACESproxy, the gamma function's negative-number
//! handling and the ITU-R BT.2100 reference OOTFs.
//!
//! - Sony S-Log, S-Log2 (Sony "S-Log White Paper" and "S-Log2 Technical Summary"), S-Log3
//!   (Sony "Technical Summary for S-Gamut3.Cine/S-Log3"), Panasonic V-Log (V-Log/V-Gamut
//!   Reference Manual), each with the options of the documents as colour-science names them:
//!   `bit_depth`, normalised code value (legal range for S-Log/S-Log2, as the formula gives it
//!   for S-Log3/V-Log) or full range, and input in reflection (the curves' own) or in scene
//!   linear (× 0.9 for S-Log3/V-Log, ÷ 0.9 for S-Log's reflection input).
//! - ACEScc (Academy S-2014-003) and ACESproxy (S-2013-001) 10- and 12-bit codes.
//! - ARRI LogC3 (ALEXA Log C): every exposure index, firmware (SUP 2.x/3.x) and method of ARRI's
//!   "ALEXA Log C Curve – Usage in VFX" (2017) tables; the named transfer is EI 800, SUP 3.x.
//! - ITU-R BT.1886's EOTF with a display's black and white luminances (Annex 1).
//! - The DICOM Grayscale Standard Display Function (PS3.14).
//! - ITU-T H.273's logarithmic OETFs (transfer characteristics 9 and 10, "Log" and "Log Sqrt").
//! - The BT.2100 reference OOTFs: PQ (G1886(G709(59.5208 E)) × 100) and HLG
//!   (F_D = (L_W − L_B) Y_S^(γ−1) E + L_B of BT.2100-1, L_B = 0 in BT.2100-2,
//!   γ = 1.2 + 0.42 log10(L_W / 1000)), and their inverses.

use crate::error::Result;
use crate::fastmath;
use crate::invalid;
use std::f64::consts::{LOG10_E, LOG2_E};

/// Code-value range conversions (colour-science's `full_to_legal` / `legal_to_full`):
/// legal is [16, 235] × 2^(bits − 8) of the 2^bits − 1 full range.
#[inline]
pub fn full_to_legal(y: f64, bits: u32) -> f64 {
    CodeRange::new(bits).to_legal(y)
}

/// Legal-range normalised code value → full range.
#[inline]
pub fn legal_to_full(y: f64, bits: u32) -> f64 {
    CodeRange::new(bits).to_full(y)
}

/// The full and legal code ranges of a bit depth, made once for converting many values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CodeRange {
    /// 2^bits − 1.
    max: f64,
    /// Legal black and white, 16 and 235 × 2^(bits − 8).
    black: f64,
    white: f64,
}

impl CodeRange {
    /// The ranges at `bits`.
    pub fn new(bits: u32) -> Self {
        let (black, white) = legal_range(bits);
        CodeRange { max: (2u64.pow(bits) - 1) as f64, black, white }
    }

    /// A full-range normalised code value as legal range.
    #[inline]
    pub fn to_legal(&self, y: f64) -> f64 {
        ((self.white - self.black) * y + self.black) / self.max
    }

    /// A legal-range normalised code value as full range.
    #[inline]
    pub fn to_full(&self, y: f64) -> f64 {
        (y * self.max - self.black) / (self.white - self.black)
    }
}

fn legal_range(bits: u32) -> (f64, f64) {
    let k = 2f64.powi(bits as i32 - 8);
    (16.0 * k, 235.0 * k)
}

/// A camera log curve with coding options.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraLog {
    /// Sony S-Log.
    SLog,
    /// Sony S-Log2 (S-Log on 155/219 of the input).
    SLog2,
    /// Sony S-Log3.
    SLog3,
    /// Panasonic V-Log.
    VLog,
}

/// The coding options of `CameraLog`: colour-science's defaults are (10, true, true).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogCoding {
    /// Code-value bit depth (8–16).
    pub bit_depth: u32,
    /// Normalised code values (the documents' own form) rather than the other range.
    pub normalised_code_value: bool,
    /// Linear values in reflection (as the curves are written) rather than scene linear.
    pub reflection: bool,
}

impl Default for LogCoding {
    fn default() -> Self {
        LogCoding { bit_depth: 10, normalised_code_value: true, reflection: true }
    }
}

impl LogCoding {
    /// Checks the bit depth.
    pub fn validate(self) -> Result<Self> {
        if (8..=16).contains(&self.bit_depth) {
            Ok(self)
        } else {
            Err(invalid!("bit_depth must be 8–16, got {}", self.bit_depth))
        }
    }
}

const SLOG_LIN: f64 = 0.030_001_222_851_889_303;

fn slog_core(x: f64) -> f64 {
    slog_core_with_ln(x, fastmath::ln(x + 0.037_584))
}

/// S-Log's formula from x and ln(x + 0.037584).
#[inline]
fn slog_core_with_ln(x: f64, ln_arg: f64) -> f64 {
    if x >= 0.0 {
        0.432_699 * (ln_arg * LOG10_E) + 0.616_596 + 0.03
    } else {
        5.0 * x + SLOG_LIN
    }
}

fn slog_core_inv(y: f64, threshold: f64) -> f64 {
    if y >= threshold {
        10f64.powf((y - 0.616_596 - 0.03) / 0.432_699) - 0.037_584
    } else {
        (y - SLOG_LIN) / 5.0
    }
}

const SLOG3_CUT_CODE: f64 = 171.210_294_692_9;
const VLOG_B: f64 = 0.008_73;
const VLOG_C: f64 = 0.241_514;
const VLOG_D: f64 = 0.598_206;

/// A camera log encoding with its coding options folded into constants: built once, applied to
/// one value (`encode`) or to slices with the logarithms vectorised (`encode_slice`, the same
/// bits).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogEncoder {
    curve: CameraLog,
    /// Linear input → the formula's input (S-Log2's 155/219, reflection's ÷ 0.9 or × 0.9).
    in_scale: f64,
    /// The formula's code value → the requested range: y·out_scale + out_offset.
    out_scale: f64,
    out_offset: f64,
}

const SLOG3_SLOPE: f64 = (SLOG3_CUT_CODE - 95.0) / 0.011_25;

impl LogEncoder {
    /// The encoder of a curve with coding options.
    pub fn new(curve: CameraLog, o: LogCoding) -> LogEncoder {
        let reflection_in = if o.reflection { 1.0 / 0.9 } else { 1.0 };
        let in_scale = match curve {
            CameraLog::SLog => reflection_in,
            CameraLog::SLog2 => 155.0 / 219.0 * reflection_in,
            CameraLog::SLog3 | CameraLog::VLog => {
                if o.reflection {
                    1.0
                } else {
                    0.9
                }
            }
        };
        let mv = (2u64.pow(o.bit_depth) - 1) as f64;
        let (b, w) = legal_range(o.bit_depth);
        let (out_scale, out_offset) = match (curve, o.normalised_code_value) {
            // S-Log and S-Log2 give full-range values; normalised code values are legal range.
            (CameraLog::SLog | CameraLog::SLog2, true) => ((w - b) / mv, b / mv),
            // S-Log3 and V-Log give legal-range values; the other range is full.
            (CameraLog::SLog3 | CameraLog::VLog, false) => (mv / (w - b), -b / (w - b)),
            _ => (1.0, 0.0),
        };
        LogEncoder { curve, in_scale, out_scale, out_offset }
    }

    /// The argument of the formula's logarithm for a linear value (`curve` is `self.curve`,
    /// passed apart so that the slice kernels name it as a constant), or 1 where `encoded`
    /// takes the linear segment (the same conditions) and the logarithm is unused: a positive
    /// argument there keeps the vector logarithm off its per-lane fallback, which the
    /// non-positive arguments of values below the join took (a quarter of the steps of
    /// the benchmark's values in [−0.05, 1.2]).
    #[inline(always)]
    fn log_argument(&self, curve: CameraLog, x: f64) -> f64 {
        let x = x * self.in_scale;
        match curve {
            CameraLog::SLog | CameraLog::SLog2 => {
                if x >= 0.0 {
                    x + 0.037_584
                } else {
                    1.0
                }
            }
            CameraLog::SLog3 => {
                if x >= 0.011_25 {
                    (x + 0.01) * (1.0 / 0.19)
                } else {
                    1.0
                }
            }
            CameraLog::VLog => {
                if x < 0.01 {
                    1.0
                } else {
                    x + VLOG_B
                }
            }
        }
    }

    /// The encoded value of a linear value from the natural log of its argument.
    #[inline(always)]
    fn encoded(&self, curve: CameraLog, x: f64, ln_arg: f64) -> f64 {
        let x = x * self.in_scale;
        let y = match curve {
            CameraLog::SLog | CameraLog::SLog2 => slog_core_with_ln(x, ln_arg),
            CameraLog::SLog3 => {
                let code = if x >= 0.011_25 { 420.0 + ln_arg * (LOG10_E * 261.5) } else { x * SLOG3_SLOPE + 95.0 };
                code * (1.0 / 1023.0)
            }
            CameraLog::VLog => {
                if x < 0.01 {
                    5.6 * x + 0.125
                } else {
                    VLOG_C * (ln_arg * LOG10_E) + VLOG_D
                }
            }
        };
        y * self.out_scale + self.out_offset
    }

    /// Linear → encoded.
    #[inline]
    pub fn encode(&self, x: f64) -> f64 {
        self.encoded(self.curve, x, fastmath::ln(self.log_argument(self.curve, x)))
    }

    /// `encode` of every value of `x` into `out`, the logarithms vectorised (the same bits).
    pub fn encode_slice(&self, x: &[f64], out: &mut [f64]) {
        let e = *self;
        // One arm per curve, each naming its curve as a constant, so that each loop is compiled
        // (and vectorised) for its curve alone, without a per-value branch on the curve.
        macro_rules! kernel {
            ($curve:expr) => {
                fastmath::map_ln(x, out, |v| e.log_argument($curve, v), |v, l| e.encoded($curve, v, l))
            };
        }
        match self.curve {
            CameraLog::SLog => kernel!(CameraLog::SLog),
            CameraLog::SLog2 => kernel!(CameraLog::SLog2),
            CameraLog::SLog3 => kernel!(CameraLog::SLog3),
            CameraLog::VLog => kernel!(CameraLog::VLog),
        }
    }
}

impl CameraLog {
    /// Linear → encoded (builds the `LogEncoder` each call; build it once for many values).
    pub fn encode(self, x: f64, o: LogCoding) -> f64 {
        LogEncoder::new(self, o).encode(x)
    }

    /// Encoded → linear.
    pub fn decode(self, y: f64, o: LogCoding) -> f64 {
        match self {
            CameraLog::SLog | CameraLog::SLog2 => {
                let v = if o.normalised_code_value { legal_to_full(y, o.bit_depth) } else { y };
                // The log branch from the code of linear 0 up (as Sony's and colour-science's).
                let x = slog_core_inv(v, slog_core(0.0));
                let x = if o.reflection { x * 0.9 } else { x };
                if self == CameraLog::SLog2 {
                    x * 219.0 / 155.0
                } else {
                    x
                }
            }
            CameraLog::SLog3 | CameraLog::VLog => {
                let y = if o.normalised_code_value { y } else { full_to_legal(y, o.bit_depth) };
                let x = if self == CameraLog::SLog3 {
                    if y >= SLOG3_CUT_CODE / 1023.0 {
                        10f64.powf((y * 1023.0 - 420.0) / 261.5) * 0.19 - 0.01
                    } else {
                        (y * 1023.0 - 95.0) * 0.011_25 / (SLOG3_CUT_CODE - 95.0)
                    }
                } else if y < 0.181 {
                    (y - 0.125) / 5.6
                } else {
                    10f64.powf((y - VLOG_D) / VLOG_C) - VLOG_B
                };
                if o.reflection {
                    x
                } else {
                    x / 0.9
                }
            }
        }
    }
}

/// ACEScc (S-2014-003) encode.
#[inline]
pub fn acescc_encode(x: f64) -> f64 {
    acescc_encoded(x, fastmath::ln(acescc_log_argument(x)))
}

/// The argument of ACEScc's logarithm: x, or 2⁻¹⁶ + x/2 below 2⁻¹⁵.
#[inline]
fn acescc_log_argument(x: f64) -> f64 {
    if x >= 2f64.powi(-15) {
        x
    } else {
        2f64.powi(-16) + 0.5 * x
    }
}

/// ACEScc from x and the natural log of its argument.
#[inline]
fn acescc_encoded(x: f64, ln_arg: f64) -> f64 {
    if x >= 0.0 {
        (ln_arg * LOG2_E + 9.72) / 17.52
    } else if x < 0.0 {
        (-16.0 + 9.72) / 17.52
    } else {
        f64::NAN
    }
}

/// `acescc_encode` of every value of `x` into `out`, the logarithms vectorised (the same bits).
pub fn acescc_encode_slice(x: &[f64], out: &mut [f64]) {
    // The logarithm's argument 1 where `acescc_encoded` does not use it (x < 0), as in
    // `LogEncoder::log_argument`.
    fastmath::map_ln(x, out, |v| if v >= 0.0 { acescc_log_argument(v) } else { 1.0 }, acescc_encoded);
}

/// ACEScc decode (capped at 65504, the largest half float, as S-2014-003).
#[inline]
pub fn acescc_decode(y: f64) -> f64 {
    if y >= (65504f64.log2() + 9.72) / 17.52 {
        65504.0
    } else if y < (9.72 - 15.0) / 17.52 {
        (2f64.powf(y * 17.52 - 9.72) - 2f64.powi(-16)) * 2.0
    } else {
        2f64.powf(y * 17.52 - 9.72)
    }
}

/// ACESproxy's constants by bit depth: (CV_min, CV_max, steps per stop, mid CV offset).
fn acesproxy_constants(bits: u32) -> Result<(f64, f64, f64, f64)> {
    match bits {
        10 => Ok((64.0, 940.0, 50.0, 425.0)),
        12 => Ok((256.0, 3760.0, 200.0, 1700.0)),
        _ => Err(invalid!("ACESproxy is defined for 10 and 12 bits, got {bits}")),
    }
}

/// ACESproxy (S-2013-001) encode: the integer code value (as f64).
pub fn acesproxy_encode(x: f64, bits: u32) -> Result<f64> {
    let (lo, hi, steps, mid) = acesproxy_constants(bits)?;
    Ok(if x > 2f64.powf(-9.72) {
        ((x.log2() + 2.5) * steps + mid).round().clamp(lo, hi)
    } else if x.is_nan() {
        f64::NAN
    } else {
        lo
    })
}

/// ACESproxy decode of a code value.
pub fn acesproxy_decode(code: f64, bits: u32) -> Result<f64> {
    let (_, _, steps, mid) = acesproxy_constants(bits)?;
    Ok(2f64.powf((code - mid) / steps - 2.5))
}

/// ARRI LogC3 (SUP 3.x, EI 800, linear scene exposure factor): cut, a, b, c, d, e, f.
const LOGC3: [f64; 7] = [0.010_591, 5.555_556, 0.052_272, 0.247_190, 0.385_537, 5.367_655, 0.092_809];

/// ARRI LogC3 encode (EI 800, SUP 3.x, linear scene exposure factor).
#[inline]
pub fn logc3_encode(x: f64) -> f64 {
    logc3_encode_with(x, &LOGC3)
}

/// ARRI LogC3 decode (EI 800, SUP 3.x, linear scene exposure factor).
#[inline]
pub fn logc3_decode(t: f64) -> f64 {
    logc3_decode_with(t, &LOGC3)
}

/// ARRI LogC3 encode with a curve's constants (cut, a, b, c, d, e, f).
#[inline]
pub fn logc3_encode_with(x: f64, k: &[f64; 7]) -> f64 {
    logc3_encoded(x, fastmath::ln(k[1] * x + k[2]), k)
}

/// LogC3's formula from x and ln(a·x + b).
#[inline]
fn logc3_encoded(x: f64, ln_arg: f64, k: &[f64; 7]) -> f64 {
    let [cut, _, _, c, d, e, f] = *k;
    if x > cut {
        c * (ln_arg * LOG10_E) + d
    } else {
        e * x + f
    }
}

/// `logc3_encode_with` of every value of `x` into `out`, the logarithms vectorised (the same
/// bits).
pub fn logc3_encode_slice(x: &[f64], out: &mut [f64], k: &[f64; 7]) {
    // The logarithm's argument 1 on the linear segment, as in `LogEncoder::log_argument`.
    fastmath::map_ln(x, out, |v| if v > k[0] { k[1] * v + k[2] } else { 1.0 }, |v, l| logc3_encoded(v, l, k));
}

/// ARRI LogC3 decode with a curve's constants.
#[inline]
pub fn logc3_decode_with(t: f64, k: &[f64; 7]) -> f64 {
    let [cut, a, b, c, d, e, f] = *k;
    if t > e * cut + f {
        (10f64.powf((t - d) / c) - b) / a
    } else {
        (t - f) / e
    }
}

/// The LogC3 curve constants of ARRI's "ALEXA Log C Curve – Usage in VFX" tables for a firmware
/// ("SUP 3.x" or "SUP 2.x"), a method ("Linear Scene Exposure Factor" or "Normalised Sensor
/// Signal") and an exposure index (160–1600; data/transfer/arri_logc3.csv, via colour-science).
pub fn logc3_constants(firmware: &str, method: &str, ei: u32) -> Result<[f64; 7]> {
    static TABLE: std::sync::OnceLock<Vec<[f64; 10]>> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        crate::spectral::csv::embedded_rows::<10>(include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/data/transfer/arri_logc3.csv"
        )))
    });
    let fw = crate::names::lookup(
        "LogC3 firmware",
        firmware,
        &[("SUP 3.x", 3.0), ("SUP 2.x", 2.0)],
        &["SUP 3.x", "SUP 2.x"],
    )?;
    let m = crate::names::lookup(
        "LogC3 method",
        method,
        &[("Linear Scene Exposure Factor", 0.0), ("Normalised Sensor Signal", 1.0)],
        &["Linear Scene Exposure Factor", "Normalised Sensor Signal"],
    )?;
    table
        .iter()
        .find(|r| r[0] == fw && r[1] == m && r[2] == f64::from(ei))
        .map(|r| [r[3], r[4], r[5], r[6], r[7], r[8], r[9]])
        .ok_or_else(|| invalid!("LogC3 has no curve for EI {ei}; the exposure indices are 160, 200, 250, 320, 400, 500, 640, 800, 1000, 1280, 1600"))
}

/// What a power does to negative numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NegativeNumbers {
    /// As the power itself: NaN for a non-integer exponent.
    Indeterminate,
    /// sign(a)·|a|^p (0 at a = 0).
    Mirror,
    /// a itself where a ≤ 0.
    Preserve,
    /// 0 where a ≤ 0.
    Clamp,
}

impl NegativeNumbers {
    /// By name.
    pub fn from_name(name: &str) -> Result<Self> {
        use NegativeNumbers::*;
        crate::names::lookup(
            "negative number handling",
            name,
            &[("Indeterminate", Indeterminate), ("Mirror", Mirror), ("Preserve", Preserve), ("Clamp", Clamp)],
            &["Indeterminate", "Mirror", "Preserve", "Clamp"],
        )
    }
}

/// a^p with the given negative handling.
#[inline]
pub fn gamma_function(a: f64, p: f64, negative: NegativeNumbers) -> f64 {
    match negative {
        NegativeNumbers::Indeterminate => fastmath::powf(a, p),
        NegativeNumbers::Mirror => mirror_signed(a, fastmath::powf(a.abs(), p)),
        NegativeNumbers::Preserve => keep_non_positive(a, fastmath::powf(a, p), a),
        NegativeNumbers::Clamp => keep_non_positive(a, fastmath::powf(a, p), 0.0),
    }
}

/// sign(a)·|a|^p from |a|^p, with sign(0) = 0: 0 even for p < 0 (as colour-science's spow).
#[inline]
fn mirror_signed(a: f64, abs_power: f64) -> f64 {
    if a == 0.0 {
        0.0
    } else {
        a.signum() * abs_power
    }
}

/// a^p, or `low` where a ≤ 0.
#[inline]
fn keep_non_positive(a: f64, power: f64, low: f64) -> f64 {
    if a <= 0.0 {
        low
    } else {
        power
    }
}

fastmath::lanes_fn! {
    /// `gamma_function` of every value of `a` with one exponent into `out`, in registers four
    /// lanes at a time (the same bits).
    pub fn gamma_function_slice(a: &[f64], p: f64, negative: NegativeNumbers, out: &mut [f64]) {
        let scalar = |v| gamma_function(v, p, negative);
        match negative {
            NegativeNumbers::Indeterminate => fastmath::powf_slice(a, p, out),
            // |a|^p with a's sign: a = 0 (whose |a| is not a normal number) is left to `scalar`.
            NegativeNumbers::Mirror => fastmath::map_lanes_staged(a, out, |x| x.abs().ln_times(p), |x, t| {
                let (power, ok) = t.exp();
                (power.copysign(x), ok)
            }, scalar),
            // The power of a ≤ 0 is not used: it is taken of 1 instead (no slow special cases).
            NegativeNumbers::Preserve | NegativeNumbers::Clamp => fastmath::map_lanes_staged(a, out, |x| {
                x.le(x.splat(0.0)).select(x.splat(1.0), x).ln_times(p)
            }, |x, t| {
                let (power, ok) = t.exp();
                let kept = if negative == NegativeNumbers::Preserve { x } else { x.splat(0.0) };
                (x.le(x.splat(0.0)).select(kept, power), ok)
            }, scalar),
        }
    }
}

/// max(v, 0) that keeps NaN (f64::max would turn it into 0).
#[inline(always)]
fn non_negative(v: f64) -> f64 {
    if v < 0.0 {
        0.0
    } else {
        v
    }
}

/// BT.709's OETF of x from x^0.45 (the power computed by the caller).
#[inline(always)]
fn bt709_of(x: f64, power_045: f64) -> f64 {
    if x < 0.018 {
        4.5 * x
    } else {
        1.099 * power_045 - 0.099
    }
}

/// BT.2100 PQ reference OOTF: scene linear E (0–1) → display light F_D in cd/m². Its two
/// powers, 0.45 and 2.4, are constants of the model, so they go through their tables
/// (`fastmath::powf_fixed`) as the transfer curves' do: 6–25 % faster than e^(p·ln x) at 10⁵
/// values and as accurate here (2.3·10⁻¹⁵ against 2.1·10⁻¹⁵ at worst, relative to a long
/// double evaluation of 10⁵ values in [0, 1.2]; 2026-12-25).
#[inline]
pub fn ootf_pq(e: f64) -> f64 {
    100.0 * fastmath::powf_fixed(pq_display_code(e), 2.4)
}

/// BT.709's OETF with negatives clipped, the first half of `ootf_pq`, of x = 59.5208·E.
#[inline(always)]
fn pq_display_code(e: f64) -> f64 {
    let x = 59.5208 * e;
    non_negative(bt709_of(x, fastmath::powf_fixed(x, 0.45)))
}

/// `ootf_pq` of every value into `out` (the same bits): the first power with the BT.709
/// arithmetic, then the second in place (`fastmath::map_power_staged_in_place`).
pub fn ootf_pq_slice(e: &[f64], out: &mut [f64]) {
    fastmath::map_power_staged(e, out, |e| 59.5208 * e, 0.45, |e, p| non_negative(bt709_of(59.5208 * e, p)));
    fastmath::map_power_staged_in_place(out, |v| v, 2.4, |_, p| 100.0 * p);
}

/// The inverse of `ootf_pq` (its powers 1/2.4 and 1/0.45 through their tables likewise).
#[inline]
pub fn ootf_pq_inverse(f_d: f64) -> f64 {
    let v = fastmath::powf_fixed(non_negative(f_d / 100.0), 1.0 / 2.4);
    pq_inverse_of(v, fastmath::powf_fixed((v + 0.099) / 1.099, 1.0 / 0.45))
}

/// The scene value of BT.1886-decoded v, from ((v + 0.099)/1.099)^(1/0.45).
#[inline(always)]
fn pq_inverse_of(v: f64, power: f64) -> f64 {
    let x = if v < pq_inverse_join() { v / 4.5 } else { power };
    x / 59.5208
}

/// BT.709's encoded value at its linear segment's end, 1.099·0.018^0.45 − 0.099.
#[inline(always)]
fn pq_inverse_join() -> f64 {
    1.099 * 0.018f64.powf(0.45) - 0.099
}

/// `ootf_pq_inverse` of every value into `out` (the same bits), its two powers one after the
/// other as `ootf_pq_slice`.
pub fn ootf_pq_inverse_slice(f_d: &[f64], out: &mut [f64]) {
    fastmath::map_power_staged(f_d, out, |f| non_negative(f / 100.0), 1.0 / 2.4, |_, p| p);
    fastmath::map_power_staged_in_place(out, |v| (v + 0.099) / 1.099, 1.0 / 0.45, pq_inverse_of);
}

/// BT.2100 HLG system gamma at nominal peak luminance L_W (cd/m²).
#[inline]
pub fn hlg_gamma(l_w: f64) -> f64 {
    1.2 + 0.42 * (l_w / 1000.0).log10()
}

/// BT.2100 luminance weights of its HLG OOTF (BT.2020 primaries).
pub const HLG_WEIGHTS: [f64; 3] = [0.2627, 0.6780, 0.0593];

/// BT.2100 HLG reference OOTF on scene RGB (0–1) → display RGB in cd/m²:
/// F_D = (L_W − L_B) Y_S^(γ−1) E + L_B (BT.2100-1; BT.2100-2 is L_B = 0).
#[inline]
pub fn ootf_hlg(rgb: [f64; 3], l_w: f64, l_b: f64, gamma: f64) -> [f64; 3] {
    hlg_scaled(rgb, (l_w - l_b) * fastmath::powf(hlg_luminance(rgb).abs(), gamma - 1.0), l_b)
}

#[inline(always)]
fn hlg_luminance(rgb: [f64; 3]) -> f64 {
    HLG_WEIGHTS[0] * rgb[0] + HLG_WEIGHTS[1] * rgb[1] + HLG_WEIGHTS[2] * rgb[2]
}

#[inline(always)]
fn hlg_scaled(rgb: [f64; 3], k: f64, l_b: f64) -> [f64; 3] {
    rgb.map(|v| k * v + l_b)
}

/// Rows of three (flat) through `row(rgb, power)` with power = |luminance(rgb)|^p or of
/// `base(rgb)`, the powers vectorised.
fn hlg_rows(
    rgb: &[f64],
    p: f64,
    out: &mut [f64],
    base: impl Fn([f64; 3]) -> f64,
    row: impl Fn([f64; 3], f64) -> [f64; 3],
) {
    let bases: Vec<f64> = rgb.chunks_exact(3).map(|c| base([c[0], c[1], c[2]])).collect();
    let mut powers = vec![0.0; bases.len()];
    fastmath::powf_slice(&bases, p, &mut powers);
    for ((o, c), k) in out.chunks_exact_mut(3).zip(rgb.chunks_exact(3)).zip(powers) {
        o.copy_from_slice(&row([c[0], c[1], c[2]], k));
    }
}

/// `ootf_hlg` of rows of three (flat) into `out`, the powers vectorised (the same bits).
pub fn ootf_hlg_slice(rgb: &[f64], l_w: f64, l_b: f64, gamma: f64, out: &mut [f64]) {
    hlg_rows(rgb, gamma - 1.0, out, |c| hlg_luminance(c).abs(), |c, pw| hlg_scaled(c, (l_w - l_b) * pw, l_b));
}

/// The inverse of `ootf_hlg`.
#[inline]
pub fn ootf_hlg_inverse(rgb: [f64; 3], l_w: f64, l_b: f64, gamma: f64) -> [f64; 3] {
    let p = (1.0 - gamma) / gamma;
    hlg_inverse_row(rgb, fastmath::powf(hlg_inverse_base(rgb, l_w, l_b), p), l_w, l_b)
}

#[inline(always)]
fn hlg_inverse_base(rgb: [f64; 3], l_w: f64, l_b: f64) -> f64 {
    ((hlg_luminance(rgb) - l_b) / (l_w - l_b)).abs()
}

#[inline(always)]
fn hlg_inverse_row(rgb: [f64; 3], power: f64, l_w: f64, l_b: f64) -> [f64; 3] {
    if hlg_luminance(rgb) == l_b {
        return [0.0; 3];
    }
    let k = power / (l_w - l_b);
    rgb.map(|v| k * (v - l_b))
}

/// `ootf_hlg_inverse` of rows of three (flat) into `out`, the powers vectorised (the same bits).
pub fn ootf_hlg_inverse_slice(rgb: &[f64], l_w: f64, l_b: f64, gamma: f64, out: &mut [f64]) {
    let p = (1.0 - gamma) / gamma;
    hlg_rows(rgb, p, out, |c| hlg_inverse_base(c, l_w, l_b), |c, pw| hlg_inverse_row(c, pw, l_w, l_b));
}

/// The DICOM Grayscale Standard Display Function (DICOM PS3.14, §7): display luminance
/// (cd/m²) of JND index j = 1…1023 by the standard's Eq. 7-1, a rational function of ln j, L =
/// 10^((a + c·x + e·x² + g·x³ + m·x⁴)/(1 + b·x + d·x² + f·x³ + h·x⁴ + k·x⁵)), x = ln j; and its
/// inverse by Eq. 7-2, j = A + B·y + C·y² + … + I·y⁸, y = log10 L (the two are each other's
/// inverse only to the fit's precision, ~0.001 JND). Coefficients of PS3.14 Tables 7-1 and 7-2.
pub mod dicom_gsdf {
    const NUM: [f64; 5] = [-1.301_187_7, 8.024_263_6e-2, 1.364_669_9e-1, -2.546_840_4e-2, 1.363_533_4e-3];
    const DEN: [f64; 6] = [1.0, -2.584_019_1e-2, -1.032_022_9e-1, 2.874_562_0e-2, -3.197_897_7e-3, 1.299_263_4e-4];
    const INV: [f64; 9] = [
        71.498_068,
        94.593_053,
        41.912_053,
        9.824_700_4,
        0.281_754_07,
        -1.187_845_5,
        -0.180_143_49,
        0.147_108_99,
        -0.017_046_845,
    ];

    fn horner(c: &[f64], x: f64) -> f64 {
        c.iter().rev().fold(0.0, |acc, &k| acc * x + k)
    }

    use crate::fastmath;
    use std::f64::consts::{LN_10, LOG10_E};

    /// Luminance (cd/m²) of JND index `j` (1…1023; others as the formula gives, NaN below 0):
    /// 10^r as e^(r·ln 10), both through `fastmath` so that `luminance_slice` gives these bits.
    pub fn luminance(j: f64) -> f64 {
        fastmath::exp(exponent(fastmath::ln(j)))
    }

    /// r(x)·ln 10, the exponent of e for x = ln j.
    #[inline(always)]
    fn exponent(x: f64) -> f64 {
        LN_10 * (horner(&NUM, x) / horner(&DEN, x))
    }

    /// JND index of luminance `l` (cd/m², 0.05…3990 the standard's range).
    pub fn jnd_index(l: f64) -> f64 {
        index_of(fastmath::ln(l))
    }

    #[inline(always)]
    fn index_of(ln_l: f64) -> f64 {
        horner(&INV, ln_l * LOG10_E)
    }

    /// `luminance(j·scale)` of every value into `out` (the same bits), the logarithms and the
    /// exponentials vectorised.
    pub fn luminance_slice(j: &[f64], scale: f64, out: &mut [f64]) {
        fastmath::map_ln(j, out, |v| v * scale, |_, x| exponent(x));
        fastmath::exp_in_place(out);
    }

    /// `jnd_index(l) / scale` of every value into `out` (the same bits), the logarithms
    /// vectorised.
    pub fn jnd_index_slice(l: &[f64], scale: f64, out: &mut [f64]) {
        fastmath::map_ln(l, out, |v| v, |_, x| index_of(x) / scale);
    }
}

/// The ITU-R BT.1886 EOTF with its display's black and white luminances (Annex 1):
/// L = a·max(V + b, 0)^2.4 with a = (L_W^(1/2.4) − L_B^(1/2.4))^2.4 and
/// b = L_B^(1/2.4)/(L_W^(1/2.4) − L_B^(1/2.4)); the inverse V = (L/a)^(1/2.4) − b, the power
/// mirrored for negative L (as colour-science's `eotf_inverse_BT1886`). NaN stays NaN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bt1886 {
    a: f64,
    b: f64,
}

impl Bt1886 {
    /// The EOTF of a display with black `l_b` and white `l_w` (cd/m², or relative): finite,
    /// 0 ≤ l_b < l_w.
    pub fn new(l_b: f64, l_w: f64) -> Result<Self> {
        if !(l_b.is_finite() && l_w.is_finite() && 0.0 <= l_b && l_b < l_w) {
            return Err(invalid!("BT.1886 needs finite luminances with 0 ≤ L_B < L_W, got L_B = {l_b}, L_W = {l_w}"));
        }
        let g = 1.0 / 2.4;
        let n = l_w.powf(g) - l_b.powf(g);
        Ok(Bt1886 { a: n.powf(2.4), b: l_b.powf(g) / n })
    }

    /// V → L.
    pub fn eotf(self, v: f64) -> f64 {
        self.eotf_with(v, fastmath::powf_fixed(self.eotf_arg(v), 2.4))
    }

    #[inline(always)]
    fn eotf_arg(self, v: f64) -> f64 {
        // max(V + b, 0), NaN kept (f64::max would make it 0).
        let s = v + self.b;
        if s > 0.0 || s.is_nan() {
            s
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn eotf_with(self, _v: f64, pow: f64) -> f64 {
        self.a * pow
    }

    /// L → V.
    pub fn eotf_inverse(self, l: f64) -> f64 {
        self.inverse_with(l, fastmath::powf_fixed((l / self.a).abs(), 1.0 / 2.4))
    }

    #[inline(always)]
    fn inverse_with(self, l: f64, pow: f64) -> f64 {
        (if l < 0.0 { -pow } else { pow }) - self.b
    }

    /// `eotf` of every value (the powers vectorised; the same bits).
    pub fn eotf_slice(self, v: &[f64], out: &mut [f64]) {
        fastmath::map_power_staged(v, out, |v| self.eotf_arg(v), 2.4, |v, p| self.eotf_with(v, p))
    }

    /// `eotf_inverse` of every value (the same bits).
    pub fn eotf_inverse_slice(self, l: &[f64], out: &mut [f64]) {
        fastmath::map_power_staged(l, out, |l| (l / self.a).abs(), 1.0 / 2.4, |l, p| self.inverse_with(l, p))
    }
}

/// The logarithmic OETFs of ITU-T H.273 (transfer characteristics 9 and 10): V = 1 +
/// log10(L)/2 over a 100:1 range (L ≥ 0.01), or 1 + log10(L)/2.5 over 100·√10:1 (L ≥
/// √10/1000), and 0 below; NaN stays NaN.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum H273Log {
    /// "Log": 100:1.
    Log,
    /// "Log Sqrt": 100·√10:1.
    LogSqrt,
}

impl H273Log {
    /// "ITU-T H.273 Log" / "H.273 Log" and the "Log Sqrt" pair, any case and punctuation.
    pub fn from_name(name: &str) -> Option<Self> {
        match crate::names::canonical(name).trim_start_matches("itut") {
            "h273log" => Some(H273Log::Log),
            "h273logsqrt" => Some(H273Log::LogSqrt),
            _ => None,
        }
    }

    /// (the lowest coded L, the decades per unit of V).
    fn constants(self) -> (f64, f64) {
        match self {
            H273Log::Log => (0.01, 2.0),
            H273Log::LogSqrt => (10f64.sqrt() / 1000.0, 2.5),
        }
    }

    /// Linear L → V (log10 as `fastmath::ln` × log10 e, so that `encode_slice` gives the same
    /// bits).
    pub fn encode(self, l: f64) -> f64 {
        self.encode_with(l, fastmath::ln(l))
    }

    #[inline(always)]
    fn encode_with(self, l: f64, ln: f64) -> f64 {
        let (cut, k) = self.constants();
        if l >= cut {
            1.0 + ln * LOG10_E / k
        } else if l.is_nan() {
            l
        } else {
            0.0
        }
    }

    /// V → L: 10^((V − 1)·k) from V = 0 (the code of the lowest L) up, 0 below (the OETF is
    /// not invertible there).
    pub fn decode(self, v: f64) -> f64 {
        self.decode_with(v, fastmath::exp(self.decode_arg(v)))
    }

    #[inline(always)]
    fn decode_arg(self, v: f64) -> f64 {
        (v - 1.0) * self.constants().1 * std::f64::consts::LN_10
    }

    #[inline(always)]
    fn decode_with(self, v: f64, exp: f64) -> f64 {
        if v >= 0.0 {
            exp
        } else if v.is_nan() {
            v
        } else {
            0.0
        }
    }

    /// `encode` of every value (the logarithms vectorised; the same bits).
    pub fn encode_slice(self, l: &[f64], out: &mut [f64]) {
        fastmath::map_ln(l, out, |l| l, |l, ln| self.encode_with(l, ln))
    }

    /// `decode` of every value (the exponentials vectorised; the same bits).
    pub fn decode_slice(self, v: &[f64], out: &mut [f64]) {
        fastmath::map_exp(v, out, |v| self.decode_arg(v), |v, e| self.decode_with(v, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Linear values over every segment, with negatives, zero, NaN and infinities.
    fn awkward() -> Vec<f64> {
        let mut v: Vec<f64> = (0..4001).map(|i| (i as f64 / 400.0 - 1.0).powi(3) * 4.0).collect();
        v.extend([0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e-300, 0.011_25, 0.010_591, 2f64.powi(-15)]);
        v
    }

    fn same_bits(a: &[f64], b: &[f64], what: &str) {
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()), "{what} #{i}: {x} vs {y}");
        }
    }

    #[test]
    fn vectorised_gamma_function_is_the_per_value_function() {
        let x = awkward();
        let mut out = vec![0.0; x.len()];
        for negative in
            [NegativeNumbers::Indeterminate, NegativeNumbers::Mirror, NegativeNumbers::Preserve, NegativeNumbers::Clamp]
        {
            for p in [2.2, 1.0 / 2.4, -1.0, 0.0, 3.0] {
                gamma_function_slice(&x, p, negative, &mut out);
                let one: Vec<f64> = x.iter().map(|&v| gamma_function(v, p, negative)).collect();
                same_bits(&out, &one, &format!("{negative:?} {p}"));
            }
        }
        // colour-science's own vectors (colour/models/rgb/transfer_functions/tests/test_gamma.py).
        assert!((gamma_function(0.18, 2.2, NegativeNumbers::Indeterminate) - 0.0229932049927).abs() < 1e-12);
        assert!((gamma_function(-0.18, 2.2, NegativeNumbers::Mirror) + 0.0229932049927).abs() < 1e-12);
        assert_eq!(gamma_function(-0.18, 2.2, NegativeNumbers::Preserve), -0.18);
        assert_eq!(gamma_function(-0.18, 2.2, NegativeNumbers::Clamp), 0.0);
        assert!(gamma_function(-0.18, 2.2, NegativeNumbers::Indeterminate).is_nan());
        assert_eq!(gamma_function(-2.0, 2.0, NegativeNumbers::Indeterminate), 4.0);
    }

    #[test]
    fn vectorised_ootfs_are_the_per_value_functions() {
        let x = awkward();
        let mut out = vec![0.0; x.len()];
        ootf_pq_slice(&x, &mut out);
        same_bits(&out, &x.iter().map(|&v| ootf_pq(v)).collect::<Vec<_>>(), "PQ");
        let f: Vec<f64> = x.iter().map(|v| v * 1000.0).collect();
        ootf_pq_inverse_slice(&f, &mut out);
        same_bits(&out, &f.iter().map(|&v| ootf_pq_inverse(v)).collect::<Vec<_>>(), "PQ inverse");
        assert!(ootf_pq(f64::NAN).is_nan() && ootf_pq_inverse(f64::NAN).is_nan());
        // colour-science 0.4.7's vectors (colour/models/rgb/transfer_functions/tests/test_itur_bt_2100.py).
        assert!((ootf_pq(0.1) - 779.988360834085370).abs() < 1e-9);
        assert!((ootf_pq_inverse(779.988360834085370) - 0.1).abs() < 1e-12);
        let rows = &x[..x.len() / 3 * 3];
        let mut out = vec![0.0; rows.len()];
        for (l_w, l_b, gamma) in [(1000.0, 0.0, 1.2), (1000.0, 0.01, 1.2), (4000.0, 0.005, hlg_gamma(4000.0))] {
            ootf_hlg_slice(rows, l_w, l_b, gamma, &mut out);
            let one: Vec<f64> = rows.chunks(3).flat_map(|c| ootf_hlg([c[0], c[1], c[2]], l_w, l_b, gamma)).collect();
            same_bits(&out, &one, "HLG");
            ootf_hlg_inverse_slice(rows, l_w, l_b, gamma, &mut out);
            let one: Vec<f64> =
                rows.chunks(3).flat_map(|c| ootf_hlg_inverse([c[0], c[1], c[2]], l_w, l_b, gamma)).collect();
            same_bits(&out, &one, "HLG inverse");
        }
    }

    #[test]
    fn vectorised_log_encodings_are_the_per_value_functions() {
        let x = awkward();
        let mut out = vec![0.0; x.len()];
        for curve in [CameraLog::SLog, CameraLog::SLog2, CameraLog::SLog3, CameraLog::VLog] {
            for (bit_depth, normalised_code_value, reflection) in
                [(10, true, true), (12, false, false), (8, true, false)]
            {
                let o = LogCoding { bit_depth, normalised_code_value, reflection };
                LogEncoder::new(curve, o).encode_slice(&x, &mut out);
                let one: Vec<f64> = x.iter().map(|&v| curve.encode(v, o)).collect();
                same_bits(&out, &one, &format!("{curve:?} {o:?}"));
            }
        }
        logc3_encode_slice(&x, &mut out, &LOGC3);
        same_bits(&out, &x.iter().map(|&v| logc3_encode(v)).collect::<Vec<_>>(), "LogC3");
        acescc_encode_slice(&x, &mut out);
        same_bits(&out, &x.iter().map(|&v| acescc_encode(v)).collect::<Vec<_>>(), "ACEScc");
        // And the documents' anchor values: 18 % grey → S-Log3 code 420 (Sony), ACEScc of 1.
        assert!((CameraLog::SLog3.encode(0.18, LogCoding::default()) * 1023.0 - 420.0).abs() < 1e-12);
        assert!((acescc_encode(1.0) - 9.72 / 17.52).abs() < 1e-15);
    }

    #[test]
    fn published_points_and_round_trips() {
        // ACEScc: 0.18 → 0.4135884 (S-2014-003: ACEScc and ACEScct agree above their toe).
        assert!((acescc_encode(0.18) - 0.413_588_402_492_442).abs() < 1e-12);
        // ACESproxy 10-bit: 0.18 → code 426 (S-2013-001 Table: 18 % grey).
        assert_eq!(acesproxy_encode(0.18, 10).unwrap(), 426.0);
        // LogC3 EI 800: 18 % grey → 0.391007 (ARRI: 400 of 1023 10-bit codes).
        assert!((logc3_encode(0.18) * 1023.0 - 400.0).abs() < 0.5);
        // S-Log3 non-normalised round trip; S-Log's 18 % reflection → 37.6 % IRE ≈ 0.376 full range.
        for curve in [CameraLog::SLog, CameraLog::SLog2, CameraLog::SLog3, CameraLog::VLog] {
            for o in
                [LogCoding::default(), LogCoding { bit_depth: 12, normalised_code_value: false, reflection: false }]
            {
                for i in 0..200 {
                    let x = -0.05 + i as f64 * 0.01;
                    let back = curve.decode(curve.encode(x, o), o);
                    assert!((back - x).abs() < 1e-12, "{curve:?} {o:?} {x}: {back}");
                }
            }
        }
        for i in 0..100 {
            let e = i as f64 / 99.0;
            assert!((ootf_pq_inverse(ootf_pq(e)) - e).abs() < 1e-12);
            let rgb = [e, 0.5 * e, 0.25];
            let back = ootf_hlg_inverse(ootf_hlg(rgb, 1000.0, 0.01, 1.2), 1000.0, 0.01, 1.2);
            assert!((0..3).all(|k| (back[k] - rgb[k]).abs() < 1e-12));
        }
        // BT.2100: E = 1 → F_D = 10000 cd/m² … the PQ OOTF's reference white: 59.5208·E with E = 1
        // gives G709 = 1.099·59.5208^0.45 − 0.099 and F_D = 100·that^2.4.
        assert!((ootf_pq(1.0) - 100.0 * (1.099 * 59.5208f64.powf(0.45) - 0.099).powf(2.4)).abs() < 1e-9);
    }

    #[test]
    fn dicom_gsdf_published_points() {
        // DICOM PS3.14 Annex B (the GSDF table): j = 1 → 0.0500 cd/m², j = 512 → 130.0662,
        // j = 1023 → 3993.4040.
        for (j, l) in [(1.0, 0.0500), (512.0, 130.0662), (1023.0, 3993.4040)] {
            assert!((dicom_gsdf::luminance(j) - l).abs() < 5e-5 * l.max(1.0), "{j}");
            assert!((dicom_gsdf::jnd_index(l) - j).abs() < 0.2, "{l}");
        }
        assert!(dicom_gsdf::luminance(-1.0).is_nan() && dicom_gsdf::jnd_index(f64::NAN).is_nan());
        // The slices give the scalar bits (NaN, zero, negatives, the range and past it).
        let js: Vec<f64> =
            (0..5000).map(|i| i as f64 * 0.2621 - 3.0).chain([f64::NAN, 0.0, -0.0, f64::INFINITY]).collect();
        for scale in [1.0, 1023.0] {
            let mut out = vec![0.0; js.len()];
            dicom_gsdf::luminance_slice(&js, scale, &mut out);
            let mut back = vec![0.0; js.len()];
            dicom_gsdf::jnd_index_slice(&out, scale, &mut back);
            for (k, &j) in js.iter().enumerate() {
                let (l, b) =
                    (dicom_gsdf::luminance(j * scale), dicom_gsdf::jnd_index(dicom_gsdf::luminance(j * scale)) / scale);
                assert!(l.to_bits() == out[k].to_bits() || (l.is_nan() && out[k].is_nan()), "{j}: {l} {}", out[k]);
                assert!(b.to_bits() == back[k].to_bits() || (b.is_nan() && back[k].is_nan()), "{j}: {b} {}", back[k]);
            }
        }
    }

    #[test]
    fn bt1886_with_a_black_level() {
        // BT.1886 Annex 1 with L_B = 0, L_W = 1: a pure 2.4 power; with a black level, V = 0
        // gives L_B and V = 1 gives L_W.
        let pure = Bt1886::new(0.0, 1.0).unwrap();
        assert!((pure.eotf(0.5) - 0.5f64.powf(2.4)).abs() < 1e-15);
        let d = Bt1886::new(0.1, 100.0).unwrap();
        assert!((d.eotf(0.0) - 0.1).abs() < 1e-13 && (d.eotf(1.0) - 100.0).abs() < 1e-12);
        assert_eq!(d.eotf(-1.0), 0.0);
        assert!(d.eotf(f64::NAN).is_nan() && d.eotf_inverse(f64::NAN).is_nan());
        for x in [0.0, 0.01, 0.18, 0.5, 1.0] {
            assert!((d.eotf_inverse(d.eotf(x)) - x).abs() < 1e-13);
        }
        assert!(
            Bt1886::new(1.0, 1.0).is_err() && Bt1886::new(-0.1, 1.0).is_err() && Bt1886::new(0.0, f64::NAN).is_err()
        );
        let x: Vec<f64> =
            (0..1001).map(|i| -0.3 + 1.6 * i as f64 / 1000.0).chain([f64::NAN, f64::INFINITY, -0.0]).collect();
        let (mut e, mut i) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        d.eotf_slice(&x, &mut e);
        d.eotf_inverse_slice(&x, &mut i);
        for (k, &v) in x.iter().enumerate() {
            assert_eq!(e[k].to_bits(), d.eotf(v).to_bits(), "{v}");
            assert_eq!(i[k].to_bits(), d.eotf_inverse(v).to_bits(), "{v}");
        }
    }

    #[test]
    fn h273_log_curves() {
        // ITU-T H.273 (2016) Table 3, characteristics 9 and 10: 1 + log10(L)/2 for 1 ≥ L ≥ 0.01,
        // 1 + log10(L)/2.5 for 1 ≥ L ≥ √10/1000, 0 below.
        assert_eq!(H273Log::from_name("ITU-T H.273 Log Sqrt"), Some(H273Log::LogSqrt));
        assert_eq!(H273Log::from_name("h273 log"), Some(H273Log::Log));
        assert_eq!(H273Log::from_name("log"), None);
        assert_eq!(H273Log::Log.encode(1.0), 1.0);
        assert!((H273Log::Log.encode(0.1) - 0.5).abs() < 1e-15);
        assert_eq!(H273Log::Log.encode(0.01), 0.0);
        assert_eq!(H273Log::Log.encode(0.009), 0.0);
        assert!((H273Log::LogSqrt.encode(10f64.sqrt() / 1000.0)).abs() < 1e-15);
        assert!((H273Log::LogSqrt.encode(0.1) - 0.6).abs() < 1e-15);
        for curve in [H273Log::Log, H273Log::LogSqrt] {
            assert!(curve.encode(f64::NAN).is_nan() && curve.decode(f64::NAN).is_nan());
            assert_eq!(curve.decode(-0.1), 0.0);
            for x in [0.02, 0.18, 0.5, 1.0, 4.0] {
                assert!((curve.decode(curve.encode(x)) - x).abs() < 1e-14 * x);
            }
            // The slice kernels give the scalar bits.
            let x: Vec<f64> =
                (0..1001).map(|i| -0.2 + 1.5 * i as f64 / 1000.0).chain([f64::NAN, f64::INFINITY]).collect();
            let (mut e, mut d) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            curve.encode_slice(&x, &mut e);
            curve.decode_slice(&x, &mut d);
            for (k, &v) in x.iter().enumerate() {
                assert_eq!(e[k].to_bits(), curve.encode(v).to_bits(), "{v}");
                assert_eq!(d[k].to_bits(), curve.decode(v).to_bits(), "{v}");
            }
        }
    }
}
