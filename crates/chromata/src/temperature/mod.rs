//! # Colour temperature
//!
//! The Planckian locus from Planck's law (`locus`), CCT and Duv both ways (here), the classic
//! methods and the DNG temperature/tint convention. Standards: CIE 015:2018 §9.5, ANSI C78.377
//! (sign of Duv), Adobe DNG 1.6 (temperature/tint).
//!
//! Correlated colour temperature (CCT) and Duv, both directions.
//!
//! The CCT of a chromaticity is the temperature of the black body whose chromaticity is nearest
//! in the CIE 1960 UCS (u, v) (CIE 015:2018 §9.5); Duv is that distance, positive above the
//! locus (larger v) per ANSI C78.377.
//!
//! - `Exact`: the true nearest point of the Planckian locus for the chosen observer and grid
//!   (see `locus`): quintic-Hermite table of the exact locus in ln T, bracketing search, then
//!   safeguarded Newton on the distance. Inverse: the locus point plus Duv along its normal.
//! - `Ohno2013`: Y. Ohno, "Practical use and calculation of CCT and Duv", LEUKOS 10(1), 2014:
//!   a 1 % Planckian table, triangular solution for |Duv| < 0.002 and parabolic otherwise
//!   (T × 0.99991 correction); optionally the cascade of ever finer tables.
//! - `Robertson1968`: A. R. Robertson, JOSA 58(11), 1968: the 31 isotemperature lines.
//! - `McCamy1992` (Color Res. Appl. 17(2)) and `Hernandez1999` (Hernández-Andrés et al.,
//!   Appl. Opt. 38(27)): closed forms xy → CCT.
//! - `Krystek1985` (Color Res. Appl. 10(1)) and `Kang2002` (J. Korean Phys. Soc. 41(6)): closed
//!   forms CCT → chromaticity.
//! - `CieDaylight`: the CIE daylight locus (CIE 015:2018 §3.1.3), both directions.
//!
//! For the closed forms, Duv is the signed distance to the exact locus point at their CCT, and
//! a Duv given to the CCT → chromaticity forms offsets along the exact locus normal there.
//!
//! ```
//! use chromata::temperature::{cct_to_uv, uv_to_cct, CctMethod, CctOptions};
//! // CIE illuminant A is a black body at 2856 K: its CCT comes back, with Duv 0.
//! let options = CctOptions::default();
//! let uv = cct_to_uv(&[2856.0, 0.0], CctMethod::Exact, &options).unwrap();
//! let cct = uv_to_cct(&uv, CctMethod::Exact, &options).unwrap();
//! assert!((cct[0] - 2856.0).abs() < 1e-6 && cct[1].abs() < 1e-9);
//! ```

pub mod inverse;
pub mod locus;

use crate::colorimetry::chromaticity::{uv_to_xy, xy_to_uv};
use crate::colorimetry::SpectralShape;
use crate::error::Result;
use crate::invalid;
use crate::parallel::map_rows;
use crate::spectral::illuminant::daylight_xy;
use crate::spectral::observer::Observer;
use crate::temperature::locus::{LocusTable, PlanckianLocus};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// A method of computing correlated colour temperature and Duv from a chromaticity, or a
/// chromaticity from CCT: chromata's exact method or one of the published approximations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CctMethod {
    /// Exact: the nearest point of the Planckian locus in CIE 1960 UCS, to machine precision.
    Exact,
    /// Ohno 2013 (LEUKOS 10(1)): a 1 % table with its triangular and parabolic solutions.
    Ohno2013,
    /// Robertson 1968 (JOSA 58(11)): interpolation between 31 isotemperature lines.
    Robertson1968,
    /// McCamy 1992: a cubic in (x − 0.3320)/(y − 0.1858); CCT → xy by its numerical inverse.
    McCamy1992,
    /// Hernández-Andrés, Lee & Romero 1999: exponentials fitted to daylight; CCT → xy by its
    /// numerical inverse.
    Hernandez1999,
    /// Krystek 1985: a rational approximation of the locus in u, v; uv → CCT by the nearest point.
    Krystek1985,
    /// Kang et al. 2002: cubic fits of the locus in x, y; xy → CCT by the nearest point.
    Kang2002,
    /// The CIE D-series daylight locus (CIE 015:2018 eq. 4.7–4.8); CCT → xy.
    CieDaylight,
}

impl CctMethod {
    /// The canonical names, in the order of the variants.
    pub const NAMES: [&'static str; 8] = [
        "exact",
        "Ohno 2013",
        "Robertson 1968",
        "McCamy 1992",
        "Hernandez 1999",
        "Krystek 1985",
        "Kang 2002",
        "CIE D series",
    ];

    /// The method of a name (canonical or alias); unknown names are an error with suggestions.
    pub fn from_name(name: &str) -> Result<Self> {
        use CctMethod::*;
        crate::names::lookup(
            "CCT method",
            name,
            &[
                ("exact", Exact),
                // colour-science's name for the Planckian locus computed from Planck's law.
                ("Planck 1900", Exact),
                ("Ohno 2013", Ohno2013),
                ("Ohno 2014", Ohno2013),
                ("Robertson 1968", Robertson1968),
                ("McCamy 1992", McCamy1992),
                ("Hernandez 1999", Hernandez1999),
                ("Hernández 1999", Hernandez1999),
                ("Krystek 1985", Krystek1985),
                ("Kang 2002", Kang2002),
                ("CIE D series", CieDaylight),
                // colour-science's name for the same method.
                ("CIE Illuminant D Series", CieDaylight),
                ("CIE D", CieDaylight),
                ("daylight", CieDaylight),
            ],
            &Self::NAMES,
        )
    }

    /// The canonical name.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// Which value Robertson's table holds at 325 mired: the corrected 0.24792 (Wyszecki & Stiles'
/// table as printed had 0.24702, a typo that the Adobe DNG SDK keeps).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RobertsonTable {
    /// The corrected table (0.24792 at 325 mired), chromata's default.
    Corrected,
    /// The table as the Adobe DNG SDK has it (0.24702), for DNG parity.
    Dng,
}

impl RobertsonTable {
    /// The table of a name: "Robertson" (or "corrected") or "DNG".
    pub fn from_name(name: &str) -> Result<Self> {
        crate::names::lookup(
            "Robertson table",
            name,
            &[
                ("Robertson", RobertsonTable::Corrected),
                ("corrected", RobertsonTable::Corrected),
                ("DNG", RobertsonTable::Dng),
            ],
            &["Robertson", "DNG"],
        )
    }
}

/// Ohno 2013 parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OhnoOptions {
    /// Table range in kelvin and the geometric step (1.01: the published 1 % table).
    pub start: f64,
    /// Last table entry in kelvin.
    pub end: f64,
    /// Ratio between neighbouring entries.
    pub spacing: f64,
    /// Cascade: after the 1 % table, this many passes of a 10-point table spanning the two
    /// neighbours of the nearest entry (0: the plain published method with its correction).
    pub cascade: usize,
}

impl Default for OhnoOptions {
    fn default() -> Self {
        OhnoOptions { start: 1000.0, end: 100_000.0, spacing: 1.01, cascade: 0 }
    }
}

/// What a CCT computation depends on besides the method: the observer and the wavelength
/// sampling of the Planckian locus, Robertson's table variant and Ohno's table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CctOptions {
    /// The observer whose chromaticities the locus is in.
    pub observer: Observer,
    /// The sampling over which Planck's law is integrated for the locus.
    pub shape: SpectralShape,
    /// Robertson's table variant.
    pub robertson: RobertsonTable,
    /// Ohno 2013's table.
    pub ohno: OhnoOptions,
}

impl Default for CctOptions {
    fn default() -> Self {
        CctOptions {
            observer: Observer::Cie1931_2,
            shape: SpectralShape::default(),
            robertson: RobertsonTable::Corrected,
            ohno: OhnoOptions::default(),
        }
    }
}

/// Robertson's isotemperature lines: reciprocal megakelvin, u, v, slope t (Wyszecki & Stiles,
/// *Color Science*, 2nd ed., Table 1(3.11), from Robertson 1968).
pub const ROBERTSON_1968: [[f64; 4]; 31] = [
    [0.0, 0.18006, 0.26352, -0.24341],
    [10.0, 0.18066, 0.26589, -0.25479],
    [20.0, 0.18133, 0.26846, -0.26876],
    [30.0, 0.18208, 0.27119, -0.28539],
    [40.0, 0.18293, 0.27407, -0.30470],
    [50.0, 0.18388, 0.27709, -0.32675],
    [60.0, 0.18494, 0.28021, -0.35156],
    [70.0, 0.18611, 0.28342, -0.37915],
    [80.0, 0.18740, 0.28668, -0.40955],
    [90.0, 0.18880, 0.28997, -0.44278],
    [100.0, 0.19032, 0.29326, -0.47888],
    [125.0, 0.19462, 0.30141, -0.58204],
    [150.0, 0.19962, 0.30921, -0.70471],
    [175.0, 0.20525, 0.31647, -0.84901],
    [200.0, 0.21142, 0.32312, -1.0182],
    [225.0, 0.21807, 0.32909, -1.2168],
    [250.0, 0.22511, 0.33439, -1.4512],
    [275.0, 0.23247, 0.33904, -1.7298],
    [300.0, 0.24010, 0.34308, -2.0637],
    [325.0, 0.24792, 0.34655, -2.4681],
    [350.0, 0.25591, 0.34951, -2.9641],
    [375.0, 0.26400, 0.35200, -3.5814],
    [400.0, 0.27218, 0.35407, -4.3633],
    [425.0, 0.28039, 0.35577, -5.3762],
    [450.0, 0.28863, 0.35714, -6.7262],
    [475.0, 0.29685, 0.35823, -8.5955],
    [500.0, 0.30505, 0.35907, -11.324],
    [525.0, 0.31320, 0.35968, -15.628],
    [550.0, 0.32129, 0.36011, -23.325],
    [575.0, 0.32931, 0.36038, -40.770],
    [600.0, 0.33724, 0.36051, -116.45],
];

/// The Robertson table in use, with each line's unit direction (1, t)/|(1, t)|.
struct Isotherms {
    r: [f64; 31],
    u: [f64; 31],
    v: [f64; 31],
    du: [f64; 31],
    dv: [f64; 31],
}

fn isotherms(table: RobertsonTable) -> Isotherms {
    let mut it = Isotherms { r: [0.0; 31], u: [0.0; 31], v: [0.0; 31], du: [0.0; 31], dv: [0.0; 31] };
    for (i, row) in ROBERTSON_1968.iter().enumerate() {
        let len = 1.0f64.hypot(row[3]);
        it.r[i] = row[0];
        it.u[i] = row[1];
        it.v[i] = row[2];
        it.du[i] = 1.0 / len;
        it.dv[i] = row[3] / len;
    }
    if table == RobertsonTable::Dng {
        it.u[19] = 0.24702;
    }
    it
}

/// Robertson 1968, uv → [CCT, Duv] (Duv positive above the locus).
pub fn robertson_uv_to_cct(uv: [f64; 2], table: RobertsonTable) -> [f64; 2] {
    let [u, v] = uv;
    if !(u.is_finite() && v.is_finite()) {
        return [f64::NAN; 2];
    }
    let it = isotherms(table);
    // Signed distance to each line; the first that is not positive brackets the point.
    let dist = |i: usize| -(u - it.u[i]) * it.dv[i] + (v - it.v[i]) * it.du[i];
    let i = (1..31).find(|&i| dist(i) <= 0.0).unwrap_or(30);
    let current = -dist(i).min(0.0);
    let f = if i == 1 { 0.0 } else { current / (dist(i - 1) + current) };
    let cct = 1e6 / (it.r[i - 1] * f + it.r[i] * (1.0 - f));
    let ui = it.u[i - 1] * f + it.u[i] * (1.0 - f);
    let vi = it.v[i - 1] * f + it.v[i] * (1.0 - f);
    let mut du = it.du[i] * (1.0 - f) + it.du[i - 1] * f;
    let mut dv = it.dv[i] * (1.0 - f) + it.dv[i - 1] * f;
    let len = du.hypot(dv);
    du /= len;
    dv /= len;
    [cct, -((u - ui) * du + (v - vi) * dv)]
}

/// Robertson 1968, [CCT, Duv] → uv, interpolating between isotherms.
pub fn robertson_cct_to_uv(cct: f64, duv: f64, table: RobertsonTable) -> [f64; 2] {
    if !(cct > 0.0 && duv.is_finite()) {
        return [f64::NAN; 2];
    }
    let it = isotherms(table);
    let r = 1e6 / cct;
    let i = (0..30).find(|&i| r < it.r[i + 1]).unwrap_or(29);
    let f = (it.r[i + 1] - r) / (it.r[i + 1] - it.r[i]);
    let u = it.u[i] * f + it.u[i + 1] * (1.0 - f);
    let v = it.v[i] * f + it.v[i + 1] * (1.0 - f);
    let mut du = it.du[i] * f + it.du[i + 1] * (1.0 - f);
    let mut dv = it.dv[i] * f + it.dv[i + 1] * (1.0 - f);
    let len = du.hypot(dv);
    du /= len;
    dv /= len;
    [u - du * duv, v - dv * duv]
}

/// The Adobe DNG convention: temperature (Robertson, DNG table by default) and tint, with
/// tint = −3000 × the offset along the isotherm = 3000 × Robertson's Duv.
pub const DNG_TINT_SCALE: f64 = -3000.0;

/// DNG temperature (K) and tint of a chromaticity (the Adobe convention, Robertson's method).
pub fn xy_to_temperature_tint(xy: [f64; 2], table: RobertsonTable) -> [f64; 2] {
    let [t, duv] = robertson_uv_to_cct(xy_to_uv(xy), table);
    [t, -DNG_TINT_SCALE * duv]
}

/// The chromaticity of a DNG temperature (K) and tint (inverse of `xy_to_temperature_tint`).
pub fn temperature_tint_to_xy(tt: [f64; 2], table: RobertsonTable) -> [f64; 2] {
    uv_to_xy(robertson_cct_to_uv(tt[0], tt[1] / -DNG_TINT_SCALE, table))
}

/// Micro reciprocal degrees: 10⁶ / T (mired of a CCT, and CCT of a mired value: the map is its
/// own inverse).
#[inline]
pub fn mired(value: f64) -> f64 {
    1e6 / value
}

/// The CIE daylight locus y_D = −3.000 x_D² + 2.870 x_D − 0.275 (CIE 015:2018 eq. 4.8).
#[inline]
pub fn daylight_locus_y(x: f64) -> f64 {
    -3.000 * x * x + 2.870 * x - 0.275
}

/// McCamy 1992: CCT = −449 n³ + 3525 n² − 6823.3 n + 5520.33, n = (x − 0.3320)/(y − 0.1858).
pub fn mccamy_1992(xy: [f64; 2]) -> f64 {
    let n = (xy[0] - 0.3320) / (xy[1] - 0.1858);
    -449.0 * n.powi(3) + 3525.0 * n * n - 6823.3 * n + 5520.33
}

/// Hernández-Andrés, Lee & Romero 1999: CCT = A0 + Σ Ai exp(−n/ti), n = (x − xe)/(y − ye), with
/// the 3000–50000 K constants, or the 50000–8·10⁵ K ones when the first gives more than 50000 K.
pub fn hernandez_1999(xy: [f64; 2]) -> f64 {
    let eval = |xe: f64, ye: f64, a: [f64; 4], t: [f64; 3]| {
        let n = (xy[0] - xe) / (xy[1] - ye);
        a[0] + a[1] * (-n / t[0]).exp() + a[2] * (-n / t[1]).exp() + a[3] * (-n / t[2]).exp()
    };
    let low = eval(0.3366, 0.1735, [-949.86315, 6253.80338, 28.70599, 0.00004], [0.92159, 0.20039, 0.07125]);
    if low > 50_000.0 {
        // The high range has two exponential terms (A3 = 0).
        eval(0.3356, 0.1691, [36284.48953, 0.00228, 5.4535e-36, 0.0], [0.07861, 0.01543, 1.0])
    } else {
        low
    }
}

/// Krystek 1985: rational approximations of the locus in uv, 1000–15000 K.
pub fn krystek_1985(t: f64) -> [f64; 2] {
    if !(1000.0..=15000.0).contains(&t) {
        return [f64::NAN; 2];
    }
    let u =
        (0.860117757 + 1.54118254e-4 * t + 1.28641212e-7 * t * t) / (1.0 + 8.42420235e-4 * t + 7.08145163e-7 * t * t);
    let v =
        (0.317398726 + 4.22806245e-5 * t + 4.20481691e-8 * t * t) / (1.0 - 2.89741816e-5 * t + 1.61456053e-7 * t * t);
    [u, v]
}

/// Kang et al. 2002: cubic splines of the locus in xy, 1667–25000 K.
pub fn kang_2002(t: f64) -> [f64; 2] {
    if !(1667.0..=25000.0).contains(&t) {
        return [f64::NAN; 2];
    }
    let x = if t <= 4000.0 {
        -0.2661239e9 / t.powi(3) - 0.2343589e6 / (t * t) + 0.8776956e3 / t + 0.179910
    } else {
        -3.0258469e9 / t.powi(3) + 2.1070379e6 / (t * t) + 0.2226347e3 / t + 0.240390
    };
    let y = if t <= 2222.0 {
        -1.1063814 * x.powi(3) - 1.34811020 * x * x + 2.18555832 * x - 0.20219683
    } else if t <= 4000.0 {
        -0.9549476 * x.powi(3) - 1.37418593 * x * x + 2.09137015 * x - 0.16748867
    } else {
        3.0817580 * x.powi(3) - 5.87338670 * x * x + 3.75112997 * x - 0.37001483
    };
    [x, y]
}

/// The CCT of the point of the CIE daylight locus nearest to `xy` (in xy), or NaN when that
/// point lies outside 4000–25000 K.
pub fn cie_daylight_xy_to_cct(xy: [f64; 2]) -> f64 {
    if !(xy[0].is_finite() && xy[1].is_finite()) {
        return f64::NAN;
    }
    // The locus is the parabola y = −3x² + 2.87x − 0.275; nearest point by Newton on
    // (x − x0) + (p(x) − y0)·p'(x) = 0.
    let p = daylight_locus_y;
    let dp = |x: f64| -6.0 * x + 2.870;
    let mut x = xy[0];
    for _ in 0..50 {
        let f = (x - xy[0]) + (p(x) - xy[1]) * dp(x);
        let df = 1.0 + dp(x) * dp(x) + (p(x) - xy[1]) * -6.0;
        let step = f / df;
        x -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    // x_D decreases with T on each branch: bisect in mired between the range ends.
    let xd = |t: f64| daylight_xy(t).map_or(f64::NAN, |v| v[0]);
    let (t_lo, t_hi) = (4000.0, 25000.0);
    // An end of the range itself, as given to 8–9 decimals (colour-science's 25000 K test point
    // lies 4e-10 beyond it), is that end; further beyond is outside the locus.
    const END: f64 = 1e-9;
    let (x_lo, x_hi) = (xd(t_hi), xd(t_lo));
    if !(x <= x_hi + END && x >= x_lo - END) {
        return f64::NAN;
    }
    let x = x.clamp(x_lo, x_hi);
    let (mut a, mut b) = (1e6 / t_hi, 1e6 / t_lo);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if xd(1e6 / m) < x {
            a = m;
        } else {
            b = m;
        }
        if b - a < 1e-13 {
            break;
        }
    }
    1e6 / (0.5 * (a + b))
}

/// Ohno 2013's 1 % table for the given locus: (T, u, v), computed from the exact locus.
fn ohno_table(observer: Observer, shape: SpectralShape, o: &OhnoOptions) -> Result<Arc<Vec<[f64; 3]>>> {
    type Key = (Observer, [u64; 6]);
    static CACHE: OnceLock<Mutex<HashMap<Key, Arc<Vec<[f64; 3]>>>>> = OnceLock::new();
    if !(o.start > 0.0 && o.end > o.start * o.spacing && o.spacing > 1.0 && o.end.is_finite()) {
        return Err(invalid!(
            "Ohno 2013 needs 0 < start, spacing > 1 and end > start·spacing; got start={}, end={}, spacing={}",
            o.start,
            o.end,
            o.spacing
        ));
    }
    let count = ((o.end / o.start).ln() / o.spacing.ln()).floor() as usize + 2;
    if count > 1_000_000 {
        return Err(invalid!("an Ohno table of {count} entries is too large; use a larger spacing"));
    }
    let key = (observer, [shape.start, shape.end, shape.step, o.start, o.end, o.spacing].map(f64::to_bits));
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(t) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
        return Ok(t.clone());
    }
    let locus = PlanckianLocus::new(observer, shape)?;
    let mut temps: Vec<f64> = (0..).map(|i| o.start * o.spacing.powi(i)).take_while(|&t| t < o.end).collect();
    temps.push(o.end);
    let table: Vec<[f64; 3]> = temps
        .iter()
        .map(|&t| {
            let p = locus.point(t).expect("positive temperature");
            [t, p.uv[0], p.uv[1]]
        })
        .collect();
    let table = Arc::new(table);
    // At most 16 option sets kept (the default table has about 600 entries; the largest
    // allowed, 10⁶, is 24 MB).
    crate::cache::insert_bounded(&mut cache.lock().unwrap_or_else(|e| e.into_inner()), 16, key, table.clone());
    Ok(table)
}

/// Ohno's triangular and parabolic solutions around entry `i` of `table` (Ohno 2014, eqs. 4–12).
fn ohno_solve(table: &[[f64; 3]], uv: [f64; 2], correct: bool) -> ([f64; 2], usize) {
    let dist = |e: &[f64; 3]| (e[1] - uv[0]).hypot(e[2] - uv[1]);
    let mut i = 0;
    let mut best = f64::INFINITY;
    for (k, e) in table.iter().enumerate() {
        let d = dist(e);
        if d < best {
            best = d;
            i = k;
        }
    }
    let i = i.clamp(1, table.len() - 2);
    let (p, m, n) = (table[i - 1], table[i], table[i + 1]);
    let (dp, dm, dn) = (dist(&p), dist(&m), dist(&n));
    let l = (n[1] - p[1]).hypot(n[2] - p[2]);
    let x = (dp * dp - dn * dn + l * l) / (2.0 * l);
    let t_tri = p[0] + (n[0] - p[0]) * x / l;
    let v_x = p[2] + (n[2] - p[2]) * x / l;
    let sign = if uv[1] - v_x >= 0.0 { 1.0 } else { -1.0 };
    let duv_tri = (dp * dp - x * x).max(0.0).sqrt() * sign;
    if duv_tri.abs() < 0.002 {
        return ([t_tri, duv_tri], i);
    }
    // The parabola through (T, d) at the three entries (Ohno's eqs. 9–12), written in the
    // offset τ = T − T_i so that it stays well conditioned on the cascade's fine tables.
    let (hp, hn) = (p[0] - m[0], n[0] - m[0]);
    let sp = (dp - dm) / hp;
    let sn = (dn - dm) / hn;
    let a = (sn - sp) / (hn - hp);
    let b = sp - a * hp;
    let tau = -b / (2.0 * a);
    let t_par = m[0] + tau;
    let duv = (dm + tau * (b + a * tau)) * sign;
    // Ohno's correction of the parabolic solution's systematic error on a 1 % table.
    ([if correct { t_par * 0.99991 } else { t_par }, duv], i)
}

fn ohno_uv_to_cct(uv: [f64; 2], table: &[[f64; 3]], o: &OhnoOptions, locus: &LocusTable) -> [f64; 2] {
    if !(uv[0].is_finite() && uv[1].is_finite()) {
        return [f64::NAN; 2];
    }
    let (first, i) = ohno_solve(table, uv, o.cascade == 0 && (o.spacing - 1.01).abs() < 1e-12);
    if o.cascade == 0 {
        return first;
    }
    let (mut lo, mut hi) = (table[i - 1][0], table[i + 1][0]);
    let mut result = first;
    for pass in 0..o.cascade {
        let sub: Vec<[f64; 3]> = (0..10)
            .filter_map(|k| {
                let t = lo + (hi - lo) * k as f64 / 9.0;
                locus.at(t).map(|p| [t, p.uv[0], p.uv[1]])
            })
            .collect();
        if sub.len() < 3 {
            break;
        }
        let (r, j) = ohno_solve(&sub, uv, false);
        result = r;
        if pass + 1 < o.cascade {
            lo = sub[j - 1][0];
            hi = sub[j + 1][0];
        }
    }
    result
}

/// Signed distance from `uv` to the locus point at `t`: the Duv of a closed-form CCT.
fn duv_at(locus: &LocusTable, uv: [f64; 2], t: f64) -> f64 {
    match locus.at(t) {
        Some(p) => {
            let d = (uv[0] - p.uv[0]).hypot(uv[1] - p.uv[1]);
            if uv[1] >= p.uv[1] {
                d
            } else {
                -d
            }
        }
        None => f64::NAN,
    }
}

/// Offset a point along the exact locus normal at `t`.
fn offset(locus: &LocusTable, uv: [f64; 2], t: f64, duv: f64) -> [f64; 2] {
    if duv == 0.0 {
        return uv;
    }
    match locus.at(t) {
        Some(p) => [uv[0] + duv * p.normal[0], uv[1] + duv * p.normal[1]],
        None => [f64::NAN; 2],
    }
}

/// A closed-form approximation on its own (no Duv, no locus): colour-science's per-method
/// functions that return CCT alone or a chromaticity alone.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formula {
    /// McCamy 1992: xy → CCT.
    McCamy1992Cct,
    /// Hernández-Andrés 1999: xy → CCT.
    Hernandez1999Cct,
    /// The CIE daylight locus: xy → the CCT of its nearest point.
    DaylightCct,
    /// Kang 2002: CCT → xy.
    Kang2002Xy,
    /// Krystek 1985: CCT → uv.
    Krystek1985Uv,
    /// The CIE daylight locus: CCT → xy.
    DaylightXy,
}

impl Formula {
    /// Values per input row.
    pub fn input_width(self) -> usize {
        match self {
            Formula::McCamy1992Cct | Formula::Hernandez1999Cct | Formula::DaylightCct => 2,
            _ => 1,
        }
    }

    /// The formula on rows of `input_width()` values (xy or CCT): CCT or a chromaticity per row,
    /// the dispatchers' values without their Duv (NaN where they give NaN).
    pub fn rows(self, values: &[f64]) -> Vec<f64> {
        let cct = |t: f64| if t.is_finite() && t > 0.0 { t } else { f64::NAN };
        match self {
            Formula::McCamy1992Cct => map_rows::<2, 1, _>(values, |xy| [cct(mccamy_1992(xy))]),
            Formula::Hernandez1999Cct => map_rows::<2, 1, _>(values, |xy| [cct(hernandez_1999(xy))]),
            Formula::DaylightCct => map_rows::<2, 1, _>(values, |xy| [cct(cie_daylight_xy_to_cct(xy))]),
            Formula::Kang2002Xy => map_rows::<1, 2, _>(values, |[t]| kang_2002(t)),
            Formula::Krystek1985Uv => map_rows::<1, 2, _>(values, |[t]| krystek_1985(t)),
            Formula::DaylightXy => map_rows::<1, 2, _>(values, |[t]| daylight_xy(t).unwrap_or([f64::NAN; 2])),
        }
    }
}

/// uv rows `(n, 2)` → [CCT, Duv] rows. Per-element problems give NaN.
pub fn uv_to_cct(uv: &[f64], method: CctMethod, options: &CctOptions) -> Result<Vec<f64>> {
    let locus = LocusTable::shared_for(options.observer, options.shape, uv.len() / 2)?;
    Ok(match method {
        CctMethod::Exact => map_rows::<2, 2, _>(uv, |q| locus.uv_to_cct(q)),
        CctMethod::Ohno2013 => {
            let table = ohno_table(options.observer, options.shape, &options.ohno)?;
            map_rows::<2, 2, _>(uv, |q| ohno_uv_to_cct(q, &table, &options.ohno, &locus))
        }
        CctMethod::Robertson1968 => map_rows::<2, 2, _>(uv, |q| robertson_uv_to_cct(q, options.robertson)),
        CctMethod::McCamy1992 | CctMethod::Hernandez1999 | CctMethod::CieDaylight => map_rows::<2, 2, _>(uv, |q| {
            let xy = uv_to_xy(q);
            let t = match method {
                CctMethod::McCamy1992 => mccamy_1992(xy),
                CctMethod::Hernandez1999 => hernandez_1999(xy),
                _ => cie_daylight_xy_to_cct(xy),
            };
            if t.is_finite() && t > 0.0 {
                [t, duv_at(&locus, q, t)]
            } else {
                [f64::NAN; 2]
            }
        }),
        CctMethod::Krystek1985 | CctMethod::Kang2002 => map_rows::<2, 2, _>(uv, |q| {
            let t = match method {
                CctMethod::Krystek1985 => inverse::krystek_1985_inverse(q),
                _ => inverse::kang_2002_inverse(uv_to_xy(q)),
            };
            if t.is_finite() {
                [t, duv_at(&locus, q, t)]
            } else {
                [f64::NAN; 2]
            }
        }),
    })
}

/// [CCT, Duv] rows → uv rows. Per-element problems (T ≤ 0, outside a method's range) give NaN.
pub fn cct_to_uv(cct_duv: &[f64], method: CctMethod, options: &CctOptions) -> Result<Vec<f64>> {
    let locus = LocusTable::shared_for(options.observer, options.shape, cct_duv.len() / 2)?;
    Ok(match method {
        CctMethod::Exact | CctMethod::Ohno2013 => map_rows::<2, 2, _>(cct_duv, |[t, d]| locus.cct_to_uv(t, d)),
        CctMethod::Robertson1968 => map_rows::<2, 2, _>(cct_duv, |[t, d]| robertson_cct_to_uv(t, d, options.robertson)),
        CctMethod::Krystek1985 => map_rows::<2, 2, _>(cct_duv, |[t, d]| offset(&locus, krystek_1985(t), t, d)),
        CctMethod::Kang2002 => map_rows::<2, 2, _>(cct_duv, |[t, d]| offset(&locus, xy_to_uv(kang_2002(t)), t, d)),
        CctMethod::CieDaylight => map_rows::<2, 2, _>(cct_duv, |[t, d]| match daylight_xy(t) {
            Some(xy) => offset(&locus, xy_to_uv(xy), t, d),
            None => [f64::NAN; 2],
        }),
        CctMethod::McCamy1992 => {
            map_rows::<2, 2, _>(cct_duv, |[t, d]| inverse::invert_xy_formula(mccamy_1992, &locus, t, d))
        }
        CctMethod::Hernandez1999 => {
            map_rows::<2, 2, _>(cct_duv, |[t, d]| inverse::invert_xy_formula(hernandez_1999, &locus, t, d))
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_daylight_locus_ends_are_on_it() {
        // colour-science's test points (colour/temperature/tests/test_cie_d.py): the locus at 4000
        // and 25000 K as 9–15-decimal xy; a point clearly beyond an end is outside.
        let t = |x: f64, y: f64| cie_daylight_xy_to_cct([x, y]);
        assert!((t(0.382343625000000, 0.383766261015578) - 4000.0).abs() < 1e-7);
        assert!((t(0.305357431486880, 0.321646345474552) - 7000.0).abs() < 1e-7);
        assert!((t(0.24985367, 0.254799464210944) - 25000.0).abs() < 1e-7);
        assert!(t(0.2490, 0.2535).is_nan() && t(0.39, 0.39).is_nan());
    }

    #[test]
    fn colour_science_method_names_are_accepted() {
        // colour-science 0.4.7's CCT_METHODS keys, as its users write them.
        assert_eq!(CctMethod::from_name("CIE Illuminant D Series"), Ok(CctMethod::CieDaylight));
        assert_eq!(CctMethod::from_name("Planck 1900"), Ok(CctMethod::Exact));
        assert_eq!(CctMethod::from_name("McCamy 1992"), Ok(CctMethod::McCamy1992));
        assert_eq!(CctMethod::from_name("Ohno 2013"), Ok(CctMethod::Ohno2013));
        assert_eq!(CctMethod::from_name("Robertson 1968"), Ok(CctMethod::Robertson1968));
        assert_eq!(CctMethod::from_name("Hernandez 1999"), Ok(CctMethod::Hernandez1999));
        assert_eq!(CctMethod::from_name("Krystek 1985"), Ok(CctMethod::Krystek1985));
        assert_eq!(CctMethod::from_name("Kang 2002"), Ok(CctMethod::Kang2002));
    }

    #[test]
    fn reference_values_exact() {
        // Values stated in the project's CCT issue for CIE 1931 2°, 1 nm, 360–830 nm.
        let opts = CctOptions::default();
        let cases = [
            ([0.3127, 0.3290], 6504.34, Some(0.003207)),
            ([0.31272, 0.32903], 6503.03, None),
            ([0.44758, 0.40745], 2855.53, None),
            ([1.0 / 3.0, 1.0 / 3.0], 5455.49, Some(-0.004423)),
        ];
        for (xy, t, duv) in cases {
            let r = uv_to_cct(&xy_to_uv(xy), CctMethod::Exact, &opts).unwrap();
            assert!((r[0] - t).abs() < 0.006, "{xy:?}: {} vs {t}", r[0]);
            if let Some(d) = duv {
                assert!((r[1] - d).abs() < 6e-7, "{xy:?}: {} vs {d}", r[1]);
            }
        }
    }

    #[test]
    fn exact_inverts_truth_points() {
        // Truth built from the exact (summed) locus: uv(T) + Duv·n(T).
        let opts = CctOptions::default();
        let locus = PlanckianLocus::new(opts.observer, opts.shape).unwrap();
        for k in 0..60 {
            let t = 1000.0 * 100f64.powf(k as f64 / 59.0);
            for duv in [-0.05, -0.01, 0.0, 0.003, 0.05] {
                let p = locus.point(t).unwrap();
                let q = [p.uv[0] + duv * p.normal[0], p.uv[1] + duv * p.normal[1]];
                let r = uv_to_cct(&q, CctMethod::Exact, &opts).unwrap();
                assert!((r[0] - t).abs() <= 1e-4, "T {t} duv {duv}: {}", r[0]);
                assert!((r[1] - duv).abs() <= 1e-9, "T {t} duv {duv}: {}", r[1]);
                let back = cct_to_uv(&[t, duv], CctMethod::Exact, &opts).unwrap();
                assert!((back[0] - q[0]).abs() < 1e-12 && (back[1] - q[1]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn dng_temperature_tint_of_d55_and_d65() {
        // Values stated in the project's CCT issue (Adobe DNG convention, DNG table): D55 at its
        // CIE 015 white point, D65 at the DNG SDK's own D65 constant (0.3127, 0.3290).
        let d55 = xy_to_temperature_tint([0.33243, 0.34744], RobertsonTable::Dng);
        let d65 = xy_to_temperature_tint([0.3127, 0.3290], RobertsonTable::Dng);
        assert!((d55[0] - 5501.0).abs() < 1.0 && (d55[1] - 10.0).abs() < 0.1, "{d55:?}");
        assert!((d65[0] - 6504.0).abs() < 1.0 && (d65[1] - 9.8).abs() < 0.1, "{d65:?}");
        let back = temperature_tint_to_xy(d65, RobertsonTable::Dng);
        // Robertson's two directions interpolate differently (by distance to the isotherms one
        // way, linearly in mired the other), so the round trip is close, not exact.
        assert!((back[0] - 0.3127).abs() < 1e-6 && (back[1] - 0.3290).abs() < 1e-6, "{back:?}");
    }
}
