//! Transfer functions (the "CCTF" of a colour space): `encode` maps linear light to the
//! space's encoded values, `decode` back.
//!
//! Each is exact to its standard: IEC 61966-2-1 sRGB (with its piecewise threshold), ITU-R
//! BT.709 / BT.2020 OETFs, BT.1886 (black level 0, so a 2.4 power), SMPTE ST 2084 PQ, ITU-R BT.2100
//! HLG, ISO 22028-2 ROMM (ProPhoto), pure gammas (Adobe RGB 563/256, DCI-P3 2.6, CIE RGB 2.2),
//! ACEScct (Academy S-2016-001), ACEScc (S-2014-003), DaVinci Intermediate (Blackmagic), ARRI
//! LogC4 and LogC3 (EI 800), Sony S-Log, S-Log2, S-Log3, Panasonic V-Log, SMPTE 240M, ARIB
//! STD-B67, Blackmagic Film Generation 5, SMPTE ST 428-1 (`curves` has the log curves' coding
//! options, ACESproxy, the BT.2100 OOTFs, ITU-T H.273's logarithmic OETFs).
//!
//! The curves built on one power, logarithm or exponential (sRGB, BT.709, BT.2020, BT.1886,
//! gammas, PQ, HLG, ROMM, ACEScct, DaVinci Intermediate, ARRI LogC4, the S-Log3 and V-Log
//! decodings, and the four above from SMPTE 240M) evaluate it with `fastmath` (within ~1e-14
//! relative of libm's; see its notes), through one definition (`staged`) for a value and for a
//! slice, so that `encode_slice` / `decode_slice` run it vectorised and give the same bits as
//! `encode` / `decode` (`cctf_encoding("sRGB")` of 10⁵ values: ~0.85 ms with libm value by
//! value, ~0.2 ms now; docs/benchmarks.md).
//!
//! Negative values: the power-law curves (sRGB, BT.709, BT.2020, BT.1886, ROMM, gammas, PQ,
//! HLG) mirror them, f(−x) = −f(x), as extended-range sRGB and OpenColorIO's mirrored curves do;
//! the log curves continue their own linear toe, which their standards define for negatives.

use crate::error::Result;
use crate::fastmath;
use crate::invalid;

/// A transfer function (the encoding of linear light, "gamma"): `encode` is the OETF or inverse
/// EOTF of the space's standard, `decode` its inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Transfer {
    /// No encoding.
    Linear,
    /// IEC 61966-2-1 sRGB: linear below 0.0031308, 1.055·x^(1/2.4) − 0.055 above.
    Srgb,
    /// ITU-R BT.709-6 OETF: 4.5·x below 0.018, 1.099·x^0.45 − 0.099 above.
    Bt709,
    /// ITU-R BT.2020-2 OETF, with α = 1.099 and β = 0.018 (the rounded values it gives for 10 bits).
    Bt2020,
    /// ITU-R BT.1886 EOTF with a zero black level: a pure 2.4 power.
    Bt1886,
    /// A pure power: encode x^(1/g), decode y^g.
    Gamma(f64),
    /// SMPTE ST 2084 (PQ), linear 1 = 10 000 cd/m².
    Pq,
    /// ITU-R BT.2100 hybrid log-gamma OETF (scene light, no OOTF).
    Hlg,
    /// ROMM RGB (ISO 22028-2, ProPhoto): 16·x below 1/512, x^(1/1.8) above.
    Romm,
    /// ACEScct (Academy S-2016-001).
    AcesCct,
    /// DaVinci Intermediate (Blackmagic Design's DaVinci Wide Gamut document).
    DavinciIntermediate,
    /// ARRI LogC4 (ARRI's LogC4 specification).
    ArriLogC4,
    /// Sony S-Log3 (Sony's S-Log3 technical summary), normalised.
    SLog3,
    /// Panasonic V-Log (Panasonic's V-Log/V-Gamut reference manual).
    VLog,
    /// ACEScc (Academy S-2014-003).
    AcesCc,
    /// ARRI LogC3 (ALEXA Log C, SUP 3.x, EI 800).
    ArriLogC3,
    /// Sony S-Log (10-bit legal-range code values, reflection input).
    SLog,
    /// Sony S-Log2 (10-bit legal-range code values, reflection input).
    SLog2,
    /// SMPTE 240M (1999) OETF: 4·x below 0.0228, 1.1115·x^0.45 − 0.1115 above.
    Smpte240m,
    /// ARIB STD-B67 (hybrid log-gamma with r = 0.5), scene light E in [0, 12]: 0.5·√E up to
    /// E = 1, a·ln(E − b) + c above.
    AribStdB67,
    /// Blackmagic Film Generation 5 (Blackmagic Design's Generation 5 colour science
    /// whitepaper): a linear toe below 0.005, a logarithm above.
    BlackmagicFilmGen5,
    /// SMPTE ST 428-1 (ITU-T H.273 transfer 17): the DCDM X′Y′Z′ power 1/2.6 of
    /// 48·x/52.37, so linear 1 is 48 cd/m² (the cinema reference white).
    St428,
}

impl Transfer {
    /// The curves with a fixed name, in the order of `NAMES`.
    pub const NAMED: [Transfer; 21] = [
        Transfer::Linear,
        Transfer::Srgb,
        Transfer::Bt709,
        Transfer::Bt2020,
        Transfer::Bt1886,
        Transfer::Pq,
        Transfer::Hlg,
        Transfer::Romm,
        Transfer::AcesCct,
        Transfer::DavinciIntermediate,
        Transfer::ArriLogC4,
        Transfer::SLog3,
        Transfer::VLog,
        Transfer::AcesCc,
        Transfer::ArriLogC3,
        Transfer::SLog,
        Transfer::SLog2,
        Transfer::Smpte240m,
        Transfer::AribStdB67,
        Transfer::BlackmagicFilmGen5,
        Transfer::St428,
    ];

    /// The canonical names of `NAMED`, in its order.
    pub const NAMES: [&'static str; 21] = [
        "linear",
        "sRGB",
        "BT.709",
        "BT.2020",
        "BT.1886",
        "ST 2084",
        "HLG",
        "ROMM",
        "ACEScct",
        "DaVinci Intermediate",
        "ARRI LogC4",
        "S-Log3",
        "V-Log",
        "ACEScc",
        "ARRI LogC3",
        "S-Log",
        "S-Log2",
        "SMPTE 240M",
        "ARIB STD-B67",
        "Blackmagic Film Generation 5",
        "ST 428-1",
    ];

    /// A transfer function by name; `"gamma 2.2"`-style names give a pure power.
    pub fn from_name(name: &str) -> Result<Self> {
        use Transfer::*;
        let trimmed = name.trim();
        if trimmed.len() > 5 && trimmed.get(..5).is_some_and(|g| g.eq_ignore_ascii_case("gamma")) {
            // "gamma 2.2": the rest is one real number, g > 0 and finite.
            let number = trimmed[5..].trim();
            return match number.parse::<f64>() {
                Ok(g) if g > 0.0 && g.is_finite() => Ok(Gamma(g)),
                Ok(g) => {
                    Err(invalid!("transfer function {name:?}: the gamma must be a finite number above 0, got {g}"))
                }
                Err(_) => Err(invalid!(
                    "transfer function {name:?}: {number:?} is not a number; write a pure power as \"gamma 2.2\""
                )),
            };
        }
        crate::names::lookup(
            "transfer function",
            name,
            &[
                ("linear", Linear),
                ("sRGB", Srgb),
                ("IEC 61966-2-1", Srgb),
                ("BT.709", Bt709),
                ("Rec.709", Bt709),
                ("BT.2020", Bt2020),
                ("Rec.2020", Bt2020),
                ("BT.1886", Bt1886),
                ("ST 2084", Pq),
                ("PQ", Pq),
                ("HLG", Hlg),
                ("ROMM", Romm),
                ("ProPhoto", Romm),
                ("ACEScct", AcesCct),
                ("DaVinci Intermediate", DavinciIntermediate),
                ("ARRI LogC4", ArriLogC4),
                ("LogC4", ArriLogC4),
                ("S-Log3", SLog3),
                ("V-Log", VLog),
                ("ACEScc", AcesCc),
                ("ARRI LogC3", ArriLogC3),
                ("LogC3", ArriLogC3),
                ("ALEXA Log C", ArriLogC3),
                ("S-Log", SLog),
                ("S-Log2", SLog2),
                ("SMPTE 240M", Smpte240m),
                ("ARIB STD-B67", AribStdB67),
                ("Blackmagic Film Generation 5", BlackmagicFilmGen5),
                ("ST 428-1", St428),
                ("ITU-T H.273 ST.428-1", St428),
            ],
            &[&Self::NAMES[..], &["gamma <g>"]].concat(),
        )
    }

    /// The canonical name ("gamma 2.2" for a power).
    pub fn name(&self) -> String {
        match self {
            Transfer::Gamma(g) => format!("gamma {g}"),
            other => {
                let i = Self::NAMED.iter().position(|t| t == other).expect("every non-gamma transfer is listed");
                Self::NAMES[i].to_string()
            }
        }
    }

    /// Linear → encoded.
    pub fn encode(&self, x: f64) -> f64 {
        match *self {
            Transfer::Linear => x,
            // The curves written as stages (`staged`).
            Transfer::Srgb
            | Transfer::Bt709
            | Transfer::Bt2020
            | Transfer::Bt1886
            | Transfer::Gamma(_)
            | Transfer::Pq
            | Transfer::Hlg
            | Transfer::Romm
            | Transfer::AcesCct
            | Transfer::DavinciIntermediate
            | Transfer::ArriLogC4
            | Transfer::Smpte240m
            | Transfer::AribStdB67
            | Transfer::BlackmagicFilmGen5
            | Transfer::St428 => self.staged(true, Scalar(x)).unwrap_or(f64::NAN),
            Transfer::SLog3 => super::curves::CameraLog::SLog3.encode(x, Default::default()),
            Transfer::AcesCc => super::curves::acescc_encode(x),
            Transfer::ArriLogC3 => super::curves::logc3_encode(x),
            Transfer::SLog => super::curves::CameraLog::SLog.encode(x, Default::default()),
            Transfer::SLog2 => super::curves::CameraLog::SLog2.encode(x, Default::default()),
            Transfer::VLog => super::curves::CameraLog::VLog.encode(x, Default::default()),
        }
    }

    /// Encoded → linear.
    pub fn decode(&self, y: f64) -> f64 {
        match *self {
            Transfer::Linear => y,
            // The curves written as stages (`staged`). BT.709's (and BT.2020's) OETF branches
            // miss each other (4.5·0.018 = 0.081, but the power branch gives 0.081243 at 0.018);
            // the inverse switches where the power branch starts, so that decode(encode(x)) = x
            // everywhere (as colour-science does).
            Transfer::Srgb
            | Transfer::Bt709
            | Transfer::Bt2020
            | Transfer::Bt1886
            | Transfer::Gamma(_)
            | Transfer::Pq
            | Transfer::Hlg
            | Transfer::Romm
            | Transfer::AcesCct
            | Transfer::DavinciIntermediate
            | Transfer::ArriLogC4
            | Transfer::SLog3
            | Transfer::VLog
            | Transfer::Smpte240m
            | Transfer::AribStdB67
            | Transfer::BlackmagicFilmGen5
            | Transfer::St428 => self.staged(false, Scalar(y)).unwrap_or(f64::NAN),
            Transfer::AcesCc => super::curves::acescc_decode(y),
            Transfer::ArriLogC3 => super::curves::logc3_decode(y),
            Transfer::SLog => super::curves::CameraLog::SLog.decode(y, Default::default()),
            Transfer::SLog2 => super::curves::CameraLog::SLog2.decode(y, Default::default()),
        }
    }
}

impl Transfer {
    /// `encode` of every value of `x` into `out`, the same bits as `encode`: the curves built
    /// on a power, logarithm or exponential (`staged`) run them vectorised (`fastmath`, a block
    /// at a time), the others value by value.
    pub fn encode_slice(&self, x: &[f64], out: &mut [f64]) {
        if *self == Transfer::Linear {
            let n = x.len().min(out.len());
            out[..n].copy_from_slice(&x[..n]);
        } else if self.staged(true, Slice(x, &mut *out)).is_none() {
            for (o, &v) in out.iter_mut().zip(x) {
                *o = self.encode(v);
            }
        }
    }

    /// `decode` of every value of `y` into `out`, the same bits as `decode` (as `encode_slice`).
    pub fn decode_slice(&self, y: &[f64], out: &mut [f64]) {
        if *self == Transfer::Linear {
            let n = y.len().min(out.len());
            out[..n].copy_from_slice(&y[..n]);
        } else if self.staged(false, Slice(y, &mut *out)).is_none() {
            for (o, &v) in out.iter_mut().zip(y) {
                *o = self.decode(v);
            }
        }
    }

    /// The curve (its encoding, or its decoding) as three stages, run by `run` on one value or
    /// a slice: an argument of the input, one elementary function of it (`Stage`), and a
    /// finish of the input and that function's value, which picks the branch. One definition
    /// for the scalar and the vectorised paths, so both give the same bits. None for the
    /// curves not written this way (they run value by value).
    fn staged<R: Run>(&self, encode: bool, run: R) -> Option<R::Out> {
        use std::f64::consts::{LN_10, LN_2, LOG2_E};
        use Stage::{Exp, Ln, Pow};
        Some(match (*self, encode) {
            // IEC 61966-2-1.
            (Transfer::Srgb, true) => run.run(f64::abs, Pow(1.0 / 2.4), |x, p| {
                if x.abs() <= 0.0031308 {
                    12.92 * x
                } else {
                    with_sign(x, 1.055 * p - 0.055)
                }
            }),
            // (The divisions by constants as products by their reciprocals, within an ulp of
            // them: a division cost 0.135 ns a value against 0.089 for a product, AVX-512.)
            (Transfer::Srgb, false) => run.run(
                |y| (y.abs() + 0.055) * (1.0 / 1.055),
                Pow(2.4),
                |y, p| {
                    if y.abs() <= 0.04045 {
                        y * (1.0 / 12.92)
                    } else {
                        with_sign(y, p)
                    }
                },
            ),
            (Transfer::Bt709, _) => toe_power(run, encode, 0.018, 1.099),
            (Transfer::Bt2020, _) => toe_power(run, encode, BT2020_BETA, BT2020_ALPHA),
            (Transfer::Bt1886, true) => run.run(f64::abs, Pow(1.0 / 2.4), with_sign),
            (Transfer::Bt1886, false) => run.run(f64::abs, Pow(2.4), with_sign),
            (Transfer::Gamma(g), true) => run.run(f64::abs, Pow(1.0 / g), with_sign),
            (Transfer::Gamma(g), false) => run.run(f64::abs, Pow(g), with_sign),
            (Transfer::Pq, true) => run.run(f64::abs, Stage::PqEncode, with_sign),
            (Transfer::Pq, false) => run.run(f64::abs, Stage::PqDecode, with_sign),
            // ITU-R BT.2100-2 Table 5: √(3E) up to E = 1/12, a·ln(12E − b) + c above.
            (Transfer::Hlg, true) => {
                let c = hlg_c();
                run.run(
                    |x| 12.0 * x.abs() - HLG_B,
                    Ln,
                    move |x, l| {
                        if x.abs() <= 1.0 / 12.0 {
                            mirror(x, |e| (3.0 * e).sqrt())
                        } else {
                            with_sign(x, HLG_A * l + c)
                        }
                    },
                )
            }
            (Transfer::Hlg, false) => {
                let c = hlg_c();
                run.run(
                    move |y| (y.abs() - c) / HLG_A,
                    Exp,
                    |y, e| {
                        if y.abs() <= 0.5 {
                            mirror(y, |e| e * e / 3.0)
                        } else {
                            with_sign(y, (e + HLG_B) / 12.0)
                        }
                    },
                )
            }
            // ISO 22028-2: 16·x below 1/512, x^(1/1.8) above.
            (Transfer::Romm, true) => {
                run.run(f64::abs, Pow(1.0 / 1.8), |x, p| if x.abs() < 1.0 / 512.0 { 16.0 * x } else { with_sign(x, p) })
            }
            (Transfer::Romm, false) => {
                run.run(f64::abs, Pow(1.8), |y, p| if y.abs() < 16.0 / 512.0 { y / 16.0 } else { with_sign(y, p) })
            }
            // ACEScct (S-2016-001): a linear toe, then (log2 x + 9.72)/17.52; its inverse
            // 2^(17.52 y − 9.72) as e^(t·ln 2), with no cap (the Academy's CTL,
            // CSC.Academy.ACEScct_to_ACES, has none; the 65504 cap is ACEScc's), NaN kept.
            (Transfer::AcesCct, true) => run.run(
                |x| x,
                Ln,
                |x, l| {
                    if x <= 0.0078125 {
                        10.540_237_741_654_5 * x + 0.072_905_534_195_835_5
                    } else {
                        (l * LOG2_E + 9.72) / 17.52
                    }
                },
            ),
            (Transfer::AcesCct, false) => run.run(
                |y| (y * 17.52 - 9.72) * LN_2,
                Exp,
                |y, e| {
                    if y <= 0.155_251_141_552_511 {
                        (y - 0.072_905_534_195_835_5) / 10.540_237_741_654_5
                    } else {
                        e
                    }
                },
            ),
            // ARRI LogC4: ((log2(a·x + 64) − 6)/14)·b + c from t up, (x − t)/s below.
            (Transfer::ArriLogC4, true) => {
                let (a, b, c, s, t) = logc4_constants();
                run.run(
                    move |x| a * x + 64.0,
                    Ln,
                    move |x, l| {
                        if x >= t {
                            (l * LOG2_E - 6.0) / 14.0 * b + c
                        } else {
                            (x - t) / s
                        }
                    },
                )
            }
            (Transfer::ArriLogC4, false) => {
                let (a, b, c, s, t) = logc4_constants();
                run.run(
                    move |y| (14.0 * (y - c) / b + 6.0) * LN_2,
                    Exp,
                    move |y, e| {
                        if y >= 0.0 {
                            (e - 64.0) / a
                        } else {
                            y * s + t
                        }
                    },
                )
            }
            // S-Log3's inverse (Sony's technical summary): 10^((1023 y − 420)/261.5)·0.19 − 0.01
            // from code 171.2102946929 up, linear below.
            (Transfer::SLog3, false) => run.run(
                |y| (y * 1023.0 - 420.0) / 261.5 * LN_10,
                Exp,
                |y, e| {
                    if y >= 171.210_294_692_9 / 1023.0 {
                        e * (0.18 + 0.01) - 0.01
                    } else {
                        (y * 1023.0 - 95.0) * 0.011_25 / (171.210_294_692_9 - 95.0)
                    }
                },
            ),
            // V-Log's inverse: 10^((y − d)/c) − b from 0.181 up, (y − 0.125)/5.6 below.
            (Transfer::VLog, false) => run.run(
                |y| (y - VLOG_D) / VLOG_C * LN_10,
                Exp,
                |y, e| {
                    if y < 0.181 {
                        (y - 0.125) / 5.6
                    } else {
                        e - VLOG_B
                    }
                },
            ),
            // DaVinci Intermediate: a linear toe, then (log2(x + A) + B)·C; its inverse by 2^t as
            // e^(t·ln 2).
            (Transfer::DavinciIntermediate, true) => run.run(
                |x| x + DI_A,
                Ln,
                |x, l| {
                    if x <= DI_LIN_CUT {
                        x * DI_M
                    } else {
                        (l * std::f64::consts::LOG2_E + DI_B) * DI_C
                    }
                },
            ),
            (Transfer::DavinciIntermediate, false) => run.run(
                |y| (y / DI_C - DI_B) * std::f64::consts::LN_2,
                Exp,
                |y, e| {
                    if y <= DI_LOG_CUT {
                        y / DI_M
                    } else {
                        e - DI_A
                    }
                },
            ),
            (Transfer::Smpte240m, true) => run.run(|x| x, Pow(0.45), smpte240m_encode),
            (Transfer::Smpte240m, false) => run.run(smpte240m_decode_arg, Pow(1.0 / 0.45), smpte240m_decode),
            (Transfer::AribStdB67, true) => run.run(|x| x - ARIB_B, Ln, arib_encode),
            (Transfer::AribStdB67, false) => run.run(arib_decode_arg, Exp, arib_decode),
            (Transfer::BlackmagicFilmGen5, true) => run.run(|x| x + BMD5_B, Ln, bmd5_encode),
            (Transfer::BlackmagicFilmGen5, false) => run.run(bmd5_decode_arg, Exp, bmd5_decode),
            (Transfer::St428, true) => run.run(st428_encode_arg, Pow(1.0 / 2.6), with_sign),
            (Transfer::St428, false) => run.run(f64::abs, Pow(2.6), |y, p| with_sign(y, 52.37 / 48.0 * p)),
            _ => return None,
        })
    }
}

/// A curve of the form "a linear toe, then a shifted power" — encode: s·x below `toe`,
/// a·x^p − (a − 1) above; decode: y/s below `toe_decoded`, ((y + a − 1)/a)^(1/p) above — with
/// its constants: the form the integer kernels evaluate with a vectorised power
/// (`Transfer::toe_power_form`). For the pure powers a = 1 and there is no toe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToePower {
    /// The power branch's scale a (its offset is a − 1).
    pub a: f64,
    /// The encoding's exponent p.
    pub p: f64,
    /// The linear value below which the encoding is the toe (0: none).
    pub toe: f64,
    /// The toe's slope s.
    pub slope: f64,
    /// The encoded value below which the decoding is the toe (its own switch, since BT.709's
    /// branches miss each other; see `toe_power`).
    pub toe_decoded: f64,
}

impl Transfer {
    /// The curve's constants when it is a linear toe and a shifted power (sRGB, BT.709,
    /// BT.2020, BT.1886, the pure powers, ROMM), None for the others.
    pub fn toe_power_form(&self) -> Option<ToePower> {
        let pure = |g: f64| ToePower { a: 1.0, p: 1.0 / g, toe: 0.0, slope: 1.0, toe_decoded: 0.0 };
        let bt = |beta: f64, alpha: f64| ToePower {
            a: alpha,
            p: 0.45,
            toe: beta,
            slope: 4.5,
            toe_decoded: alpha * beta.powf(0.45) - (alpha - 1.0),
        };
        Some(match *self {
            Transfer::Srgb => ToePower { a: 1.055, p: 1.0 / 2.4, toe: 0.0031308, slope: 12.92, toe_decoded: 0.04045 },
            Transfer::Bt709 => bt(0.018, 1.099),
            Transfer::Bt2020 => bt(BT2020_BETA, BT2020_ALPHA),
            Transfer::Bt1886 => pure(2.4),
            Transfer::Gamma(g) => pure(g),
            Transfer::Romm => {
                ToePower { a: 1.0, p: 1.0 / 1.8, toe: 1.0 / 512.0, slope: 16.0, toe_decoded: 16.0 / 512.0 }
            }
            _ => return None,
        })
    }
}

/// BT.709 / BT.2020's OETF (4.5·x below β, α·x^0.45 − (α − 1) above) or its inverse, which
/// switches where the power branch starts.
fn toe_power<R: Run>(run: R, encode: bool, beta: f64, alpha: f64) -> R::Out {
    if encode {
        run.run(f64::abs, Stage::Pow(0.45), move |x, p| {
            if x.abs() < beta {
                4.5 * x
            } else {
                with_sign(x, alpha * p - (alpha - 1.0))
            }
        })
    } else {
        let switch = alpha * beta.powf(0.45) - (alpha - 1.0);
        run.run(
            move |y| (y.abs() + (alpha - 1.0)) * (1.0 / alpha),
            Stage::Pow(1.0 / 0.45),
            move |y, p| {
                if y.abs() < switch {
                    y * (1.0 / 4.5)
                } else {
                    with_sign(y, p)
                }
            },
        )
    }
}

/// The elementary function in the middle of a staged curve.
#[derive(Clone, Copy)]
enum Stage {
    /// a^p (`fastmath::powf_fixed`: p's shared table where it has one).
    Pow(f64),
    /// ln a.
    Ln,
    /// e^a.
    Exp,
    /// SMPTE ST 2084's encoding of |x|: ((c1 + c2·a^m1)/(1 + c3·a^m1))^m2.
    PqEncode,
    /// Its inverse: (max(a^(1/m2) − c1, 0)/(c2 − c3·a^(1/m2)))^(1/m1).
    PqDecode,
}

#[inline(always)]
fn pq_encode_ratio(p: f64) -> f64 {
    (PQ_C1 + PQ_C2 * p) / (1.0 + PQ_C3 * p)
}

#[inline(always)]
fn pq_decode_ratio(p: f64) -> f64 {
    (p - PQ_C1).max(0.0) / (PQ_C2 - PQ_C3 * p)
}

// The ratios between PQ's two powers, a block at a time, compiled for AVX2 (or AVX-512) where
// the CPU has it: a call through a function pointer per value was a third of a PQ decoding.
crate::fastmath::avx2_twin! {
    fn pq_encode_ratios(b: &mut [f64]) {
        for v in b.iter_mut() {
            *v = pq_encode_ratio(*v);
        }
    }
}

crate::fastmath::avx2_twin! {
    fn pq_decode_ratios(b: &mut [f64]) {
        for v in b.iter_mut() {
            *v = pq_decode_ratio(*v);
        }
    }
}

impl Stage {
    #[inline(always)]
    fn scalar(self, a: f64) -> f64 {
        match self {
            Stage::Pow(p) => fastmath::powf_fixed(a, p),
            Stage::Ln => fastmath::ln(a),
            Stage::Exp => fastmath::exp(a),
            Stage::PqEncode => fastmath::powf_fixed(pq_encode_ratio(fastmath::powf_fixed(a, PQ_M1)), PQ_M2),
            Stage::PqDecode => fastmath::powf_fixed(pq_decode_ratio(fastmath::powf_fixed(a, 1.0 / PQ_M2)), 1.0 / PQ_M1),
        }
    }

    /// PQ's stages on a block of values, their powers' tables looked up once (the same bits as
    /// `scalar`). The other stages run with their argument and finish (`Slice`).
    fn pq_slice(self) -> impl Fn(&mut [f64]) {
        use crate::fastmath::powf_fixed_kernel as power;
        let encode = matches!(self, Stage::PqEncode);
        let (first, second) =
            if encode { (power(PQ_M1), power(PQ_M2)) } else { (power(1.0 / PQ_M2), power(1.0 / PQ_M1)) };
        move |b: &mut [f64]| {
            first(b);
            if encode {
                pq_encode_ratios(b)
            } else {
                pq_decode_ratios(b)
            }
            second(b);
        }
    }
}

/// What runs a staged curve: on one value (`Scalar`) or on a slice into another (`Slice`).
trait Run {
    type Out;
    fn run(self, arg: impl Fn(f64) -> f64, stage: Stage, finish: impl Fn(f64, f64) -> f64) -> Self::Out;
}

struct Scalar(f64);

impl Run for Scalar {
    type Out = f64;
    #[inline(always)]
    fn run(self, arg: impl Fn(f64) -> f64, stage: Stage, finish: impl Fn(f64, f64) -> f64) -> f64 {
        finish(self.0, stage.scalar(arg(self.0)))
    }
}

struct Slice<'a>(&'a [f64], &'a mut [f64]);

impl Run for Slice<'_> {
    type Out = ();
    fn run(self, arg: impl Fn(f64) -> f64, stage: Stage, finish: impl Fn(f64, f64) -> f64) {
        match stage {
            Stage::Pow(p) => fastmath::map_power_staged(self.0, self.1, arg, p, finish),
            Stage::Ln => fastmath::map_ln(self.0, self.1, arg, finish),
            Stage::Exp => fastmath::map_exp(self.0, self.1, arg, finish),
            Stage::PqEncode | Stage::PqDecode => fastmath::map_staged(self.0, self.1, arg, stage.pq_slice(), finish),
        }
    }
}

// Each new curve as (the argument of its power, logarithm or exponential) and (the branch
// choice given that function's value), shared by the scalar and slice paths.

/// SMPTE 240M: 4·x below 0.0228, 1.1115·x^0.45 − 0.1115 above (`pow` = x^0.45).
#[inline(always)]
fn smpte240m_encode(x: f64, pow: f64) -> f64 {
    if x < 0.0228 {
        4.0 * x
    } else {
        1.1115 * pow - 0.1115
    }
}

#[inline(always)]
fn smpte240m_decode_arg(y: f64) -> f64 {
    (y + 0.1115) / 1.1115
}

/// The inverse; its branches miss each other (4·0.0228 = 0.0912 against 0.0912590), so it
/// switches where the power branch starts, as for BT.709 (`pow` = the argument^(1/0.45)).
#[inline(always)]
fn smpte240m_decode(y: f64, pow: f64) -> f64 {
    if y < SMPTE240M_SWITCH {
        y / 4.0
    } else {
        pow
    }
}

/// 1.1115·0.0228^0.45 − 0.1115, the encoded value where the power branch starts.
const SMPTE240M_SWITCH: f64 = 0.091_259_003_526_327_61;

/// ARIB STD-B67: 0.5·√E up to E = 1 (mirrored for negatives, colour-science's "mirror"
/// gamma), a·ln(E − b) + c above (`ln` = ln(E − b)).
#[inline(always)]
fn arib_encode(x: f64, ln: f64) -> f64 {
    if x <= 1.0 {
        mirror(x, |x| 0.5 * x.sqrt())
    } else {
        ARIB_A * ln + ARIB_C
    }
}

#[inline(always)]
fn arib_decode_arg(y: f64) -> f64 {
    (y - ARIB_C) / ARIB_A
}

/// The inverse, switching at the OETF's value at E = 1 by its square-root branch, 0.5 (the log
/// branch gives 0.5 there only to the constants' eight decimals); `exp` = e^((y − c)/a).
#[inline(always)]
fn arib_decode(y: f64, exp: f64) -> f64 {
    if y <= 0.5 {
        mirror(y, |y| (y / 0.5) * (y / 0.5))
    } else {
        exp + ARIB_B
    }
}

/// Blackmagic Film Generation 5: a linear toe below 0.005, A·ln(x + B) + C above.
#[inline(always)]
fn bmd5_encode(x: f64, ln: f64) -> f64 {
    if x < BMD5_LIN_CUT {
        BMD5_D * x + BMD5_E
    } else {
        BMD5_A * ln + BMD5_C
    }
}

#[inline(always)]
fn bmd5_decode_arg(y: f64) -> f64 {
    (y - BMD5_C) / BMD5_A
}

#[inline(always)]
fn bmd5_decode(y: f64, exp: f64) -> f64 {
    if y < BMD5_D * BMD5_LIN_CUT + BMD5_E {
        (y - BMD5_E) / BMD5_D
    } else {
        exp - BMD5_B
    }
}

/// ST 428-1's power argument, 48·|x|/52.37.
#[inline(always)]
fn st428_encode_arg(x: f64) -> f64 {
    x.abs() * 48.0 / 52.37
}

/// `magnitude` with the sign of `x` (negative x only: −0 and NaN keep it as it is), the mirror
/// of the odd curves.
#[inline(always)]
fn with_sign(x: f64, magnitude: f64) -> f64 {
    if x < 0.0 {
        -magnitude
    } else {
        magnitude
    }
}

#[inline]
fn mirror(x: f64, f: impl Fn(f64) -> f64) -> f64 {
    if x < 0.0 {
        -f(-x)
    } else {
        f(x)
    }
}

// ITU-R BT.2020-2 Table 4: α = 1.099, β = 0.018 for 10-bit systems (the values colour-science
// uses by default; for 12-bit systems the table gives 1.0993 and 0.0181).
const BT2020_ALPHA: f64 = 1.099;
const BT2020_BETA: f64 = 0.018;

// SMPTE ST 2084:2014 constants; linear 1.0 = 10000 cd/m².
const PQ_M1: f64 = 2610.0 / 16384.0;
const PQ_M2: f64 = 2523.0 / 4096.0 * 128.0;
const PQ_C1: f64 = 3424.0 / 4096.0;
const PQ_C2: f64 = 2413.0 / 4096.0 * 32.0;
const PQ_C3: f64 = 2392.0 / 4096.0 * 32.0;

// ITU-R BT.2100-2 Table 5: the HLG OETF on scene linear E ∈ [0, 1].
const HLG_A: f64 = 0.178_832_77;
const HLG_B: f64 = 1.0 - 4.0 * HLG_A;
fn hlg_c() -> f64 {
    0.5 - HLG_A * (4.0 * HLG_A).ln()
}

// Blackmagic DaVinci Wide Gamut / Intermediate whitepaper constants.
const DI_A: f64 = 0.0075;
const DI_B: f64 = 7.0;
const DI_C: f64 = 0.073_292_48;
const DI_M: f64 = 10.444_268_55;
const DI_LIN_CUT: f64 = 0.002_624_09;
const DI_LOG_CUT: f64 = 0.027_406_68;

// ARIB STD-B67 (2015) Table 1.
const ARIB_A: f64 = 0.178_832_77;
const ARIB_B: f64 = 0.284_668_92;
const ARIB_C: f64 = 0.559_910_73;

// Blackmagic Film Generation 5 (Blackmagic Generation 5 Color Science whitepaper, the
// constants as colour-science 0.4.7 quotes them).
const BMD5_A: f64 = 0.086_928_760_654_912_24;
const BMD5_B: f64 = 0.005_494_072_432_257_808;
const BMD5_C: f64 = 0.530_013_339_229_193_9;
const BMD5_D: f64 = 8.283_605_932_402_494;
const BMD5_E: f64 = 0.092_465_753_424_657_53;
const BMD5_LIN_CUT: f64 = 0.005;

// Panasonic V-Log/V-Gamut reference manual constants.
const VLOG_B: f64 = 0.008_73;
const VLOG_C: f64 = 0.241_514;
const VLOG_D: f64 = 0.598_206;

/// ARRI LogC4 specification (2022): a, b, c, s, t.
fn logc4_constants() -> (f64, f64, f64, f64, f64) {
    let a = (2f64.powi(18) - 16.0) / 117.45;
    let b = (1023.0 - 95.0) / 1023.0;
    let c = 95.0 / 1023.0;
    let s = (7.0 * std::f64::consts::LN_2 * 2f64.powf(7.0 - 14.0 * c / b)) / (a * b);
    let t = (2f64.powf(14.0 * (-c / b) + 6.0) - 64.0) / a;
    (a, b, c, s, t)
}

/// How a curve's caller scales its values around it, as colour-science's dispatchers do
/// (ST 2084 in cd/m², DCDM relative to 48 cd/m²): `curve(max(x, 0)/divisor)·scale`, fused
/// into the curve's pass so that no second array is made (the same bits as the separate
/// divisions and products).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveIo {
    /// Negative inputs taken as 0 (colour's ST 2084 EOTF); NaN stays NaN.
    pub clamp_negative: bool,
    /// Each input divided by this first.
    pub divisor: f64,
    /// Each output multiplied by this.
    pub scale: f64,
}

impl Default for CurveIo {
    fn default() -> Self {
        CurveIo { clamp_negative: false, divisor: 1.0, scale: 1.0 }
    }
}

impl CurveIo {
    /// `curve` (a slice kernel) of `x` into `out` with the inputs and outputs scaled, a block
    /// at a time in the first-level cache: a block's inputs prepared in a buffer on the stack
    /// where they change (none negative: the clamp leaves them as they are), its outputs
    /// scaled after the curve.
    pub fn apply(self, x: &[f64], out: &mut [f64], curve: impl Fn(&[f64], &mut [f64])) {
        const BLOCK: usize = 2048;
        // The buffer only where inputs may change: zeroing its 16 KiB on every call (once a
        // thread's task) was about 2 % of a 10⁵-value curve on two threads (`perf`: memset,
        // 8.0 → 5.6 % of the samples; the rest is `parallel::map_chunks` zeroing the output).
        let mut buffer =
            if self.clamp_negative || self.divisor != 1.0 { vec![0.0; BLOCK.min(x.len())] } else { Vec::new() };
        for (xs, os) in x.chunks(BLOCK).zip(out.chunks_mut(BLOCK)) {
            // (a fold, not `any`: the early exit kept the loop from being vectorised)
            let clamp = self.clamp_negative && xs.iter().fold(false, |seen, &v| seen | (v < 0.0));
            if clamp || self.divisor != 1.0 {
                let b = &mut buffer[..xs.len()];
                prepare_inputs(xs, b, clamp, self.divisor);
                curve(b, os);
            } else {
                curve(xs, os);
            }
            if self.scale != 1.0 {
                scale_in_place(os, self.scale);
            }
        }
    }
}

crate::fastmath::avx2_twin! {
    fn prepare_inputs(xs: &[f64], b: &mut [f64], clamp: bool, divisor: f64) {
        for (b, &v) in b.iter_mut().zip(xs) {
            let v = if clamp && v < 0.0 { 0.0 } else { v };
            *b = v / divisor;
        }
    }
}

crate::fastmath::avx2_twin! {
    fn scale_in_place(values: &mut [f64], k: f64) {
        for v in values.iter_mut() {
            *v *= k;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_io_gives_the_bits_of_the_separate_steps() {
        let x: Vec<f64> = (0..5000).map(|i| (i as f64 - 300.0) * 2.7).chain([f64::NAN, -0.0, 0.0]).collect();
        let io = CurveIo { clamp_negative: true, divisor: 10000.0, scale: 48.0 };
        let mut fused = vec![0.0; x.len()];
        io.apply(&x, &mut fused, |a, b| Transfer::Pq.encode_slice(a, b));
        for (k, &v) in x.iter().enumerate() {
            let clamped = if v < 0.0 { 0.0 } else { v };
            let want = Transfer::Pq.encode(clamped / 10000.0) * 48.0;
            assert!(want.to_bits() == fused[k].to_bits() || (want.is_nan() && fused[k].is_nan()), "{v}");
        }
    }

    #[test]
    fn every_curve_inverts() {
        for tf in Transfer::NAMED.into_iter().chain([Transfer::Gamma(2.2)]) {
            for i in 0..=2000 {
                let x = -0.5 + 2.0 * i as f64 / 2000.0;
                // V-Log's published cuts (0.01 ↔ 0.181) are rounded: the encoded value of
                // x just above 0.01 falls below 0.181 and decodes by the linear branch.
                if tf == Transfer::VLog && (0.01..0.0101).contains(&x) {
                    continue;
                }
                // ACEScc codes every negative value as the one code of 0 (S-2014-003).
                if tf == Transfer::AcesCc && x < 0.0 {
                    continue;
                }
                let back = tf.decode(tf.encode(x));
                assert!((back - x).abs() <= 1e-12 * x.abs().max(1.0), "{tf:?} at {x}: {back}");
            }
        }
    }

    #[test]
    fn published_points() {
        // IEC 61966-2-1: the two branches meet at 0.0031308 ↔ 0.04045.
        assert!((Transfer::Srgb.encode(0.0031308) - 0.04045).abs() < 1e-6);
        // ACEScct: 0.18 → 0.4135884 (S-2016-001 Table 1).
        assert!((Transfer::AcesCct.encode(0.18) - 0.413_588_402_492_442).abs() < 1e-12);
        // S-Log3: 18 % grey → 420/1023 (Sony technical summary).
        assert!((Transfer::SLog3.encode(0.18) - 420.0 / 1023.0).abs() < 1e-15);
        // V-Log: 18 % grey → 42.3 % (Panasonic V-Log/V-Gamut reference manual).
        assert!((Transfer::VLog.encode(0.18) - 0.423).abs() < 5e-4);
        // PQ: 10000 cd/m² → 1; 100 cd/m² → 0.508078.
        assert!((Transfer::Pq.encode(1.0) - 1.0).abs() < 1e-14);
        assert!((Transfer::Pq.encode(0.01) - 0.508_078_421_517_399).abs() < 1e-9);
        // HLG: E = 1/12 → 0.5; E = 1 → 1.
        assert!((Transfer::Hlg.encode(1.0 / 12.0) - 0.5).abs() < 1e-15);
        assert!((Transfer::Hlg.encode(1.0) - 1.0).abs() < 1e-7);
        // LogC4: 18 % grey → 0.2784 (ARRI LogC4 specification, to its 4 decimals).
        assert!((Transfer::ArriLogC4.encode(0.18) - 0.2784).abs() < 5e-5);
        // DaVinci Intermediate: 18 % grey → 0.336 (Blackmagic whitepaper).
        assert!((Transfer::DavinciIntermediate.encode(0.18) - 0.336).abs() < 5e-4);
        // SMPTE 240M: 1.1115·0.0228^0.45 − 0.1115 = 0.0912590 at the switch of SMPTE
        // 240M-1999 (the linear branch reaches 0.0912).
        assert!((Transfer::Smpte240m.encode(0.0228) - 0.091_259_003_526).abs() < 1e-11);
        // ARIB STD-B67: E = 1 → 0.5 by both branches (Table 1's constants), E = 12 → 1.0.
        assert!((Transfer::AribStdB67.encode(1.0) - 0.5).abs() < 1e-15);
        assert!((ARIB_A * (1.0f64 - ARIB_B).ln() + ARIB_C - 0.5).abs() < 1e-8);
        assert!((Transfer::AribStdB67.encode(12.0) - 1.0).abs() < 1e-7);
        // Blackmagic Film Generation 5: the toe and the logarithm meet at 0.005 (to 1e-6).
        let toe = BMD5_D * BMD5_LIN_CUT + BMD5_E;
        assert!((toe - (BMD5_A * (BMD5_LIN_CUT + BMD5_B).ln() + BMD5_C)).abs() < 1e-6);
        // ST 428-1: 52.37 cd/m² (X′ = 1) is 52.37/48 of the reference white; 48 cd/m² codes as
        // (48/52.37)^(1/2.6).
        assert!((Transfer::St428.decode(1.0) - 52.37 / 48.0).abs() < 1e-15);
        assert!((Transfer::St428.encode(1.0) - (48.0f64 / 52.37).powf(1.0 / 2.6)).abs() < 1e-15);
        // The toe-power constants give the curves themselves (either side of each switch).
        for t in
            [Transfer::Srgb, Transfer::Bt709, Transfer::Bt2020, Transfer::Bt1886, Transfer::Gamma(2.2), Transfer::Romm]
        {
            let c = t.toe_power_form().unwrap();
            for x in [0.0005, 0.001953125, 0.003, 0.0032, 0.017, 0.019, 0.2, 0.5, 1.0] {
                let e = if x < c.toe { c.slope * x } else { c.a * x.powf(c.p) - (c.a - 1.0) };
                assert!((e - t.encode(x)).abs() < 1e-15, "{t:?} encode {x}");
                let d = if x < c.toe_decoded { x / c.slope } else { ((x + c.a - 1.0) / c.a).powf(1.0 / c.p) };
                assert!((d - t.decode(x)).abs() < 1e-15, "{t:?} decode {x}");
            }
        }
        assert!(Transfer::Pq.toe_power_form().is_none());
        // (Python tests compare every curve with colour-science's implementation to 1e-12.)
    }

    #[test]
    fn slices_give_the_scalar_bits() {
        // Every curve's slice kernels against its scalar functions, bit for bit, over values
        // that cross every branch, with ±0, ±∞, NaN and a length that is not a multiple of the
        // vector or the block.
        let mut x: Vec<f64> = (0..3001).map(|i| -1.5 + 15.0 * i as f64 / 3000.0).collect();
        x.extend([0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 0.0228, SMPTE240M_SWITCH, 0.5, 1.0, 1e-300]);
        for tf in Transfer::NAMED {
            let (mut enc, mut dec) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            tf.encode_slice(&x, &mut enc);
            tf.decode_slice(&x, &mut dec);
            for (k, &v) in x.iter().enumerate() {
                assert_eq!(enc[k].to_bits(), tf.encode(v).to_bits(), "{tf:?} encode {v}");
                assert_eq!(dec[k].to_bits(), tf.decode(v).to_bits(), "{tf:?} decode {v}");
            }
        }
        // The SMPTE 240M switch is the power branch's value at 0.0228 (libm's power).
        assert_eq!(SMPTE240M_SWITCH, 1.1115 * 0.0228f64.powf(0.45) - 0.1115);
    }

    #[test]
    fn names() {
        assert_eq!(Transfer::from_name("srgb").unwrap(), Transfer::Srgb);
        assert_eq!(Transfer::from_name("Gamma 2.6").unwrap(), Transfer::Gamma(2.6));
        assert!(Transfer::from_name("gamma").is_err());
        assert_eq!(Transfer::from_name("gamma 1e-1").unwrap(), Transfer::Gamma(0.1));
        assert_eq!(Transfer::from_name("gamma2.4").unwrap(), Transfer::Gamma(2.4));
        for junk in ["gamma -2.2", "gamma 1/2.2", "gamma 0", "gamma inf", "gamma nan", "gamma 2.2x", "gammé 2"] {
            assert!(Transfer::from_name(junk).is_err(), "{junk}");
        }
        // ACEScct decodes without a cap (Academy CTL) and keeps NaN.
        assert!(Transfer::AcesCct.decode(f64::NAN).is_nan());
        assert!(Transfer::AcesCct.decode(1.6) > 65504.0);
        assert!(Transfer::from_name("Cineon").unwrap_err().to_string().contains("S-Log3"));
    }
}
