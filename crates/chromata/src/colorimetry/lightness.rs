//! Lightness from luminance factor and back, each on its own paper's scale (as colour-science's
//! functions of these names):
//!
//! - Glasser et al. (1958): L = 25.29·Y^⅓ − 18.38, Y in percent.
//! - Wyszecki (1963): W* = 25·Y^⅓ − 17, Y in percent (meant for 1 % < Y < 98 %).
//! - CIE 1976 (CIE 015:2018 eq. 8.1–8.2): L* = 116·f(Y/Y_n) − 16, f(t) = t^⅓ above (24/116)³,
//!   else (841/108)·t + 16/116; and its inverse.
//! - Fairchild & Wyble (2010) hdr-CIELAB lightness: L = 100·Y^ε/(Y^ε + 0.184^ε) + 0.02 (Y
//!   relative, 1 for the diffuse white; ε = 1.836) and its inverse.
//! - Fairchild & Chen (2011): L = M·Y^ε/(Y^ε + 2^ε) + 0.02, M = 247 (hdr-CIELAB) or 246
//!   (hdr-IPT), ε = 0.474, and its inverse.
//! - Abebe et al. (2017): a Michaelis–Menten form L = 1.448·s/(0.813·s + 0.635), s =
//!   (Y/Y_n)^0.582 (Y_n ≤ 100 cd/m²; above: 1.68, 0.096, 1.584, exponent 0.293) or Stevens' power
//!   law 1.226·(Y/Y_n)^0.266 − 0.226 (above: 1.127, 0.23, 0.127); L relative (0–1), and the
//!   inverses. The constants as colour-science 0.4.7 gives them (the paper was not available
//!   here to check them against).
//! - Munsell value V (0–10) to luminance factor Y (percent): Newhall, Nickerson & Judd (1943)
//!   and ASTM D1535-08's fifth-order polynomials.
//!
//! Powers of negative numbers keep the sign (colour-science's `spow`), so that the functions
//! are odd where their formula is a power law; NaN gives NaN.

use crate::fastmath;

use fastmath::spow;

/// The signed real cube root.
#[inline]
fn cbrt(x: f64) -> f64 {
    fastmath::cbrt(x)
}

/// Glasser et al. (1958) lightness of Y (percent).
pub fn glasser_1958(y: f64) -> f64 {
    25.29 * cbrt(y) - 18.38
}

/// Wyszecki (1963) lightness W* of Y (percent).
pub fn wyszecki_1963(y: f64) -> f64 {
    25.0 * cbrt(y) - 17.0
}

/// CIE 1976's f(Y/Y_n).
pub fn cie_1976_f(y_yn: f64) -> f64 {
    if y_yn > (24.0f64 / 116.0).powi(3) {
        cbrt(y_yn)
    } else {
        841.0 / 108.0 * y_yn + 16.0 / 116.0
    }
}

/// CIE 1976's inverse of f: Y/Y_n from f.
pub fn cie_1976_f_inverse(f: f64) -> f64 {
    if f > 24.0 / 116.0 {
        f * f * f
    } else {
        (f - 16.0 / 116.0) * (108.0 / 841.0)
    }
}

/// CIE 1976 L* of Y relative to Y_n.
pub fn cie_1976(y: f64, y_n: f64) -> f64 {
    116.0 * cie_1976_f(y / y_n) - 16.0
}

/// Y (on Y_n's scale) of CIE 1976 L*.
pub fn cie_1976_inverse(l: f64, y_n: f64) -> f64 {
    y_n * cie_1976_f_inverse((l + 16.0) / 116.0)
}

/// v = V_max·S/(K_m + S) (Michaelis & Menten 1913).
#[inline]
fn michaelis_menten(s: f64, v_max: f64, k_m: f64) -> f64 {
    v_max * s / (k_m + s)
}

/// S of v = V_max·S/(K_m + S).
#[inline]
fn michaelis_menten_inverse(v: f64, v_max: f64, k_m: f64) -> f64 {
    v * k_m / (v_max - v)
}

/// Fairchild & Wyble (2010) lightness of relative Y with exponent ε.
pub fn fairchild_2010(y: f64, epsilon: f64) -> f64 {
    michaelis_menten(spow(y, epsilon), 100.0, spow(0.184, epsilon)) + 0.02
}

/// Relative Y of a Fairchild & Wyble (2010) lightness.
pub fn fairchild_2010_inverse(l: f64, epsilon: f64) -> f64 {
    fastmath::powf(michaelis_menten_inverse(l - 0.02, 100.0, spow(0.184, epsilon)), 1.0 / epsilon)
}

/// Fairchild & Chen (2011) lightness of relative Y: `maximum` 247 (hdr-CIELAB) or 246 (hdr-IPT).
pub fn fairchild_2011(y: f64, epsilon: f64, maximum: f64) -> f64 {
    michaelis_menten(spow(y, epsilon), maximum, spow(2.0, epsilon)) + 0.02
}

/// Relative Y of a Fairchild & Chen (2011) lightness.
pub fn fairchild_2011_inverse(l: f64, epsilon: f64, maximum: f64) -> f64 {
    fastmath::powf(michaelis_menten_inverse(l - 0.02, maximum, spow(2.0, epsilon)), 1.0 / epsilon)
}

/// Abebe et al. (2017) relative lightness of Y with adapting luminance Y_n (cd/m²), by the
/// Michaelis–Menten form or (`stevens`) Stevens' power law.
pub fn abebe_2017(y: f64, y_n: f64, stevens: bool) -> f64 {
    let t = y / y_n;
    let low = y_n <= 100.0;
    match (stevens, low) {
        (true, true) => 1.226 * fastmath::spow_fixed(t, 0.266) - 0.226,
        (true, false) => 1.127 * fastmath::spow_fixed(t, 0.23) - 0.127,
        (false, true) => {
            let s = fastmath::spow_fixed(t, 0.582);
            1.448 * s / (0.813 * s + 0.635)
        }
        (false, false) => {
            let s = fastmath::spow_fixed(t, 0.293);
            1.68 * s / (0.096 * s + 1.584)
        }
    }
}

/// Y (on Y_n's scale) of an Abebe et al. (2017) relative lightness.
pub fn abebe_2017_inverse(l: f64, y_n: f64, stevens: bool) -> f64 {
    let low = y_n <= 100.0;
    let t = match (stevens, low) {
        (true, true) => fastmath::spow_fixed((l + 0.226) / 1.226, 1.0 / 0.266),
        (true, false) => fastmath::spow_fixed((l + 0.127) / 1.127, 1.0 / 0.23),
        (false, true) => fastmath::spow_fixed(l * 0.635 / (1.448 - 0.813 * l), 1.0 / 0.582),
        (false, false) => fastmath::spow_fixed(l * 1.584 / (1.68 - 0.096 * l), 1.0 / 0.293),
    };
    t * y_n
}

/// Luminance factor Y (percent) of Munsell value V by Newhall, Nickerson & Judd (1943).
pub fn newhall_1943(v: f64) -> f64 {
    1.2219 * v - 0.23111 * (v * v) + 0.23951 * v.powi(3) - 0.021009 * v.powi(4) + 0.0008404 * v.powi(5)
}

/// Luminance factor Y (percent) of Munsell value V by ASTM D1535-08.
pub fn astm_d1535(v: f64) -> f64 {
    1.1914 * v - 0.22533 * v.powi(2) + 0.23352 * v.powi(3) - 0.020484 * v.powi(4) + 0.00081939 * v.powi(5)
}

/// `out[i] = f(x[i])`.
#[inline(always)]
fn per_value(x: &[f64], out: &mut [f64], f: impl Fn(f64) -> f64) {
    for (o, &v) in out.iter_mut().zip(x) {
        *o = f(v);
    }
}

/// `out[i] = finish(spow(arg(x[i]), p))` with the powers vectorised (`fastmath::map_staged`,
/// |arg| through the kernel and the sign put back: the scalar `spow`'s operations).
#[inline(always)]
fn spow_staged(x: &[f64], out: &mut [f64], p: f64, arg: impl Fn(f64) -> f64, finish: impl Fn(f64) -> f64) {
    signed_power_staged(x, out, p, false, arg, finish)
}

/// `spow_staged` through p's table (`fastmath::spow_fixed`'s bits), for a model's constant
/// exponents.
#[inline(always)]
fn spow_fixed_staged(x: &[f64], out: &mut [f64], p: f64, arg: impl Fn(f64) -> f64, finish: impl Fn(f64) -> f64) {
    signed_power_staged(x, out, p, true, arg, finish)
}

/// |arg| to the power p (through p's table if `fixed`), the sign put back, then `finish`.
#[inline(always)]
fn signed_power_staged(
    x: &[f64],
    out: &mut [f64],
    p: f64,
    fixed: bool,
    arg: impl Fn(f64) -> f64,
    finish: impl Fn(f64) -> f64,
) {
    let magnitude = |v: f64| arg(v).abs();
    let signed = |v: f64, r: f64| finish(if arg(v) < 0.0 { -r } else { r });
    if fixed {
        fastmath::map_power_staged(x, out, magnitude, p, signed)
    } else {
        fastmath::map_staged(x, out, magnitude, |b: &mut [f64]| fastmath::powf_in_place(b, p), signed)
    }
}

/// One of this module's functions with its parameters, for evaluating many values at once
/// (`eval_slice`, vectorised: the same bits as `eval`, value by value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    /// `glasser_1958`.
    Glasser1958,
    /// `wyszecki_1963`.
    Wyszecki1963,
    /// `cie_1976_f` of Y/Y_n.
    Cie1976F {
        /// The reference luminance Y_n (Y's scale; Abebe: the adapting luminance, cd/m²).
        y_n: f64,
    },
    /// Y_n·`cie_1976_f_inverse`.
    Cie1976FInverse {
        /// The reference luminance Y_n (Y's scale; Abebe: the adapting luminance, cd/m²).
        y_n: f64,
    },
    /// `cie_1976`.
    Cie1976 {
        /// The reference luminance Y_n (Y's scale; Abebe: the adapting luminance, cd/m²).
        y_n: f64,
    },
    /// `cie_1976_inverse`.
    Cie1976Inverse {
        /// The reference luminance Y_n (Y's scale; Abebe: the adapting luminance, cd/m²).
        y_n: f64,
    },
    /// `fairchild_2010`.
    Fairchild2010 {
        /// The exponent ε.
        epsilon: f64,
    },
    /// `fairchild_2010_inverse`.
    Fairchild2010Inverse {
        /// The exponent ε.
        epsilon: f64,
    },
    /// `fairchild_2011`.
    Fairchild2011 {
        /// The exponent ε.
        epsilon: f64,
        /// The maximum perception M (247 hdr-CIELAB, 246 hdr-IPT).
        maximum: f64,
    },
    /// `fairchild_2011_inverse`.
    Fairchild2011Inverse {
        /// The exponent ε.
        epsilon: f64,
        /// The maximum perception M (247 hdr-CIELAB, 246 hdr-IPT).
        maximum: f64,
    },
    /// `abebe_2017`.
    Abebe2017 {
        /// The reference luminance Y_n (Y's scale; Abebe: the adapting luminance, cd/m²).
        y_n: f64,
        /// Stevens' power law instead of the Michaelis–Menten form.
        stevens: bool,
    },
    /// `abebe_2017_inverse`.
    Abebe2017Inverse {
        /// The reference luminance Y_n (Y's scale; Abebe: the adapting luminance, cd/m²).
        y_n: f64,
        /// Stevens' power law instead of the Michaelis–Menten form.
        stevens: bool,
    },
    /// `newhall_1943`.
    Newhall1943,
    /// `astm_d1535`.
    AstmD1535,
}

impl Model {
    /// The model of `name` ("CIE 1976", "CIE 1976 inverse", "CIE 1976 f", "CIE 1976 f inverse",
    /// "Glasser 1958", "Wyszecki 1963", "Fairchild 2010", "Fairchild 2011", "Abebe 2017", each
    /// also with " inverse", "Newhall 1943", "ASTM D1535") with its parameter `a` (Y_n or ε),
    /// `b` (Fairchild 2011's maximum) and `flag` (Abebe 2017's Stevens form).
    pub fn from_name(name: &str, a: f64, b: f64, flag: bool) -> crate::error::Result<Self> {
        use Model::*;
        Ok(match name {
            "Glasser 1958" => Glasser1958,
            "Wyszecki 1963" => Wyszecki1963,
            "CIE 1976 f" => Cie1976F { y_n: a },
            "CIE 1976 f inverse" => Cie1976FInverse { y_n: a },
            "CIE 1976" => Cie1976 { y_n: a },
            "CIE 1976 inverse" => Cie1976Inverse { y_n: a },
            "Fairchild 2010" => Fairchild2010 { epsilon: a },
            "Fairchild 2010 inverse" => Fairchild2010Inverse { epsilon: a },
            "Fairchild 2011" => Fairchild2011 { epsilon: a, maximum: b },
            "Fairchild 2011 inverse" => Fairchild2011Inverse { epsilon: a, maximum: b },
            "Abebe 2017" => Abebe2017 { y_n: a, stevens: flag },
            "Abebe 2017 inverse" => Abebe2017Inverse { y_n: a, stevens: flag },
            "Newhall 1943" => Newhall1943,
            "ASTM D1535" => AstmD1535,
            other => return Err(crate::invalid!("unknown lightness model {other:?}")),
        })
    }

    /// The same model with its parameter `a` replaced (per-value parameters).
    pub fn with_parameter(self, a: f64) -> Self {
        use Model::*;
        match self {
            Cie1976F { .. } => Cie1976F { y_n: a },
            Cie1976FInverse { .. } => Cie1976FInverse { y_n: a },
            Cie1976 { .. } => Cie1976 { y_n: a },
            Cie1976Inverse { .. } => Cie1976Inverse { y_n: a },
            Fairchild2010 { .. } => Fairchild2010 { epsilon: a },
            Fairchild2010Inverse { .. } => Fairchild2010Inverse { epsilon: a },
            Fairchild2011 { maximum, .. } => Fairchild2011 { epsilon: a, maximum },
            Fairchild2011Inverse { maximum, .. } => Fairchild2011Inverse { epsilon: a, maximum },
            Abebe2017 { stevens, .. } => Abebe2017 { y_n: a, stevens },
            Abebe2017Inverse { stevens, .. } => Abebe2017Inverse { y_n: a, stevens },
            other => other,
        }
    }

    /// The model at one value.
    pub fn eval(self, v: f64) -> f64 {
        use Model::*;
        match self {
            Glasser1958 => glasser_1958(v),
            Wyszecki1963 => wyszecki_1963(v),
            Cie1976F { y_n } => cie_1976_f(v / y_n),
            Cie1976FInverse { y_n } => y_n * cie_1976_f_inverse(v),
            Cie1976 { y_n } => cie_1976(v, y_n),
            Cie1976Inverse { y_n } => cie_1976_inverse(v, y_n),
            Fairchild2010 { epsilon } => fairchild_2010(v, epsilon),
            Fairchild2010Inverse { epsilon } => fairchild_2010_inverse(v, epsilon),
            Fairchild2011 { epsilon, maximum } => fairchild_2011(v, epsilon, maximum),
            Fairchild2011Inverse { epsilon, maximum } => fairchild_2011_inverse(v, epsilon, maximum),
            Abebe2017 { y_n, stevens } => abebe_2017(v, y_n, stevens),
            Abebe2017Inverse { y_n, stevens } => abebe_2017_inverse(v, y_n, stevens),
            Newhall1943 => newhall_1943(v),
            AstmD1535 => astm_d1535(v),
        }
    }

    /// `eval` of every value of `x` into `out`, the cube roots and powers vectorised
    /// (`fastmath`'s slice kernels: the same bits as the scalar functions).
    pub fn eval_slice(self, x: &[f64], out: &mut [f64]) {
        use Model::*;
        match self {
            Glasser1958 => fastmath::map_staged(x, out, |v| v, fastmath::cbrt_in_place, |_, r| 25.29 * r - 18.38),
            Wyszecki1963 => fastmath::map_staged(x, out, |v| v, fastmath::cbrt_in_place, |_, r| 25.0 * r - 17.0),
            Cie1976F { y_n } | Cie1976 { y_n } => {
                let l = matches!(self, Cie1976 { .. });
                let k = (24.0f64 / 116.0).powi(3);
                fastmath::map_staged(
                    x,
                    out,
                    |v| v / y_n,
                    fastmath::cbrt_in_place,
                    |v, r| {
                        let t = v / y_n;
                        let f = if t > k { r } else { 841.0 / 108.0 * t + 16.0 / 116.0 };
                        if l {
                            116.0 * f - 16.0
                        } else {
                            f
                        }
                    },
                )
            }
            Fairchild2010 { epsilon } => {
                let k = spow(0.184, epsilon);
                spow_staged(x, out, epsilon, |v| v, |s| michaelis_menten(s, 100.0, k) + 0.02)
            }
            Fairchild2011 { epsilon, maximum } => {
                let k = spow(2.0, epsilon);
                spow_staged(x, out, epsilon, |v| v, |s| michaelis_menten(s, maximum, k) + 0.02)
            }
            Fairchild2010Inverse { epsilon } => {
                let k = spow(0.184, epsilon);
                fastmath::map_staged(
                    x,
                    out,
                    |l| michaelis_menten_inverse(l - 0.02, 100.0, k),
                    |b| fastmath::powf_in_place(b, 1.0 / epsilon),
                    |_, r| r,
                )
            }
            Fairchild2011Inverse { epsilon, maximum } => {
                let k = spow(2.0, epsilon);
                fastmath::map_staged(
                    x,
                    out,
                    |l| michaelis_menten_inverse(l - 0.02, maximum, k),
                    |b| fastmath::powf_in_place(b, 1.0 / epsilon),
                    |_, r| r,
                )
            }
            Abebe2017 { y_n, stevens } => match (stevens, y_n <= 100.0) {
                (true, true) => spow_fixed_staged(x, out, 0.266, |v| v / y_n, |s| 1.226 * s - 0.226),
                (true, false) => spow_fixed_staged(x, out, 0.23, |v| v / y_n, |s| 1.127 * s - 0.127),
                (false, true) => spow_fixed_staged(x, out, 0.582, |v| v / y_n, |s| 1.448 * s / (0.813 * s + 0.635)),
                (false, false) => spow_fixed_staged(x, out, 0.293, |v| v / y_n, |s| 1.68 * s / (0.096 * s + 1.584)),
            },
            Abebe2017Inverse { y_n, stevens } => match (stevens, y_n <= 100.0) {
                (true, true) => spow_fixed_staged(x, out, 1.0 / 0.266, |l| (l + 0.226) / 1.226, |t| t * y_n),
                (true, false) => spow_fixed_staged(x, out, 1.0 / 0.23, |l| (l + 0.127) / 1.127, |t| t * y_n),
                (false, true) => {
                    spow_fixed_staged(x, out, 1.0 / 0.582, |l| l * 0.635 / (1.448 - 0.813 * l), |t| t * y_n)
                }
                (false, false) => {
                    spow_fixed_staged(x, out, 1.0 / 0.293, |l| l * 1.584 / (1.68 - 0.096 * l), |t| t * y_n)
                }
            },
            // Plain arithmetic, one loop per model so that each vectorises.
            Cie1976FInverse { y_n } => per_value(x, out, |v| y_n * cie_1976_f_inverse(v)),
            Cie1976Inverse { y_n } => per_value(x, out, |v| cie_1976_inverse(v, y_n)),
            Newhall1943 => per_value(x, out, newhall_1943),
            AstmD1535 => per_value(x, out, astm_d1535),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slices_give_the_scalar_bits() {
        let x: Vec<f64> = (0..4000).map(|i| (i as f64 - 300.0) * 0.031).chain([0.0, -0.0, f64::NAN, 1e-300]).collect();
        let names = [
            "Glasser 1958",
            "Wyszecki 1963",
            "CIE 1976 f",
            "CIE 1976 f inverse",
            "CIE 1976",
            "CIE 1976 inverse",
            "Fairchild 2010",
            "Fairchild 2010 inverse",
            "Fairchild 2011",
            "Fairchild 2011 inverse",
            "Abebe 2017",
            "Abebe 2017 inverse",
            "Newhall 1943",
            "ASTM D1535",
        ];
        for name in names {
            for (a, flag) in
                [(100.0, false), (100.0, true), (1000.0, false), (1000.0, true), (1.836, false), (0.474, false)]
            {
                let m = Model::from_name(name, a, 247.0, flag).unwrap();
                let mut out = vec![0.0; x.len()];
                m.eval_slice(&x, &mut out);
                for (k, (&v, &o)) in x.iter().zip(&out).enumerate() {
                    let e = m.eval(v);
                    assert!(
                        e.to_bits() == o.to_bits() || (e.is_nan() && o.is_nan()),
                        "{name} a={a} {flag} at {k} ({v}): {e} vs {o}"
                    );
                }
            }
        }
    }

    #[test]
    fn published_points_and_inverses() {
        // CIE 1976: Y = 18 % gives L* = 49.496 (116·0.18^⅓ − 16); Y_n itself gives 100.
        assert!((cie_1976(18.0, 100.0) - (116.0 * 0.18f64.cbrt() - 16.0)).abs() < 1e-12);
        assert!((cie_1976(100.0, 100.0) - 100.0).abs() < 1e-12);
        // The polynomials at V = 10, by hand: ASTM D1535 puts the ideal white there (11.914 −
        // 22.533 + 233.52 − 204.84 + 81.939 = 100.000); Newhall 1943's MgO-relative scale gives
        // 12.219 − 23.111 + 239.51 − 210.09 + 84.04 = 102.568.
        assert!((astm_d1535(10.0) - 100.0).abs() < 1e-9);
        assert!((newhall_1943(10.0) - 102.568).abs() < 1e-9);
        for y in [0.001, 0.05, 0.18, 0.9, 1.0, 4.0] {
            assert!((cie_1976_inverse(cie_1976(y, 1.0), 1.0) - y).abs() < 1e-13 * y.max(1.0));
            assert!((fairchild_2010_inverse(fairchild_2010(y, 1.836), 1.836) - y).abs() < 1e-11 * y.max(1.0));
            assert!(
                (fairchild_2011_inverse(fairchild_2011(y, 0.474, 247.0), 0.474, 247.0) - y).abs() < 1e-10 * y.max(1.0)
            );
            for yn in [50.0, 500.0] {
                for stevens in [false, true] {
                    let l = abebe_2017(y * yn, yn, stevens);
                    assert!((abebe_2017_inverse(l, yn, stevens) - y * yn).abs() < 1e-9 * yn, "{y} {yn} {stevens}");
                }
            }
        }
        // Fairchild 2010 at the diffuse white (Y = 1): 100/(1 + 0.184^1.836) + 0.02.
        assert!((fairchild_2010(1.0, 1.836) - (100.0 / (1.0 + 0.184f64.powf(1.836)) + 0.02)).abs() < 1e-12);
    }
}
