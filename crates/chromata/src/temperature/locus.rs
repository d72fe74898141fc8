//! The Planckian locus in the CIE 1960 UCS (u, v) for an observer and summation grid, computed
//! from Planck's law (CIE 015:2018 constants) — never from an approximation.
//!
//! `PlanckianLocus` evaluates the locus and its first two temperature derivatives exactly, by
//! summing the analytic derivatives of Planck's law against the colour-matching functions.
//! `LocusTable` samples those exact values densely in ln T and joins them by quintic Hermite
//! interpolation (values, first and second derivatives at each node), whose error is far below
//! 1e-13 in uv; the CCT solver and the inverse run on it at a few hundred nanoseconds a point.
//! The table's nodes are computed as they are first needed (all at once, in parallel, for large
//! calls).

use crate::colorimetry::SpectralShape;
use crate::error::Result;
use crate::invalid;
use crate::spectral::interpolation::{Extrapolation, Interpolation};
use crate::spectral::observer::Observer;
use crate::spectral::planck::{C1, C2};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// A point of the locus: uv, its derivatives d/dT and d²/dT², and the unit normal pointing to
/// larger v ("above" the locus, positive Duv, as in ANSI C78.377).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocusPoint {
    /// The chromaticity u, v (CIE 1960 UCS).
    pub uv: [f64; 2],
    /// d(u, v)/dT.
    pub d1: [f64; 2],
    /// d²(u, v)/dT².
    pub d2: [f64; 2],
    /// The unit normal towards positive Duv.
    pub normal: [f64; 2],
}

/// The above-normal of a tangent (du, dv): u decreases with T along the locus, so (dv, −du)
/// has a positive v component.
#[inline]
pub fn above_normal(d: [f64; 2]) -> [f64; 2] {
    let len = d[0].hypot(d[1]);
    [d[1] / len, -d[0] / len]
}

/// The exact Planckian locus for one observer on one summation grid.
#[derive(Clone, Debug)]
pub struct PlanckianLocus {
    /// c2/λ for each grid wavelength, in K.
    a: Vec<f64>,
    /// c1/π · λ⁻⁵ · (x̄, ȳ, z̄) for each grid wavelength (the common Δλ is dropped: it cancels).
    w: Vec<[f64; 3]>,
}

impl PlanckianLocus {
    /// The locus of `observer`, Planck's law summed over `shape` (CMFs resampled by Sprague).
    pub fn new(observer: Observer, shape: SpectralShape) -> Result<Self> {
        let grid = shape.wavelengths()?;
        let cmfs = observer.cmfs().interpolate(&grid, Some(Interpolation::Sprague), Extrapolation::Zero)?;
        let (x, y, z) = (cmfs.row(0), cmfs.row(1), cmfs.row(2));
        let mut a = Vec::with_capacity(grid.len());
        let mut w = Vec::with_capacity(grid.len());
        for (i, &nm) in grid.iter().enumerate() {
            if nm <= 0.0 {
                return Err(invalid!("summation grid wavelengths must be positive, got {nm}"));
            }
            let lambda = nm * 1e-9;
            // Scaled by 1e-30 to keep the sums near 1 (λ⁻⁵ is ~1e32): the scale cancels in uv.
            let k = C1 / std::f64::consts::PI / lambda.powi(5) * 1e-30;
            a.push(C2 / lambda);
            w.push([k * x[i], k * y[i], k * z[i]]);
        }
        Ok(PlanckianLocus { a, w })
    }

    /// XYZ of the black body at `t` and its first and second derivatives in T.
    pub fn xyz_derivatives(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let mut s0 = [0.0; 3];
        let mut s1 = [0.0; 3];
        let mut s2 = [0.0; 3];
        for (a, w) in self.a.iter().zip(&self.w) {
            let x = a / t;
            // Planck factor p = 1/(e^x − 1) and g = e^x/(e^x − 1) = 1 + p, stable for all x.
            let p = 1.0 / x.exp_m1();
            let g = 1.0 + p;
            // dp/dT = p·g·x/T; d²p/dT² = p·g·(x/T²)·(x(2g − 1) − 2): summed without the
            // common 1/T and 1/T², which divide the sums once (two divisions a wavelength fewer:
            // a third of the time to build a locus table).
            let d1 = p * g * x;
            let d2 = d1 * (x * (2.0 * g - 1.0) - 2.0);
            for c in 0..3 {
                s0[c] += w[c] * p;
                s1[c] += w[c] * d1;
                s2[c] += w[c] * d2;
            }
        }
        (s0, s1.map(|v| v / t), s2.map(|v| v / (t * t)))
    }

    /// The locus point at temperature `t` (K), or None when T is not a positive finite number.
    pub fn point(&self, t: f64) -> Option<LocusPoint> {
        if !(t > 0.0 && t.is_finite()) {
            return None;
        }
        let (f, f1, f2) = self.xyz_derivatives(t);
        let den = |v: [f64; 3]| v[0] + 15.0 * v[1] + 3.0 * v[2];
        let (d, d1, d2) = (den(f), den(f1), den(f2));
        // u = 4X/D, v = 6Y/D and their derivatives by the quotient rule.
        let q = |k: f64, n: f64, n1: f64, n2: f64| -> (f64, f64, f64) {
            let r = n / d;
            let r1 = (n1 - r * d1) / d;
            let r2 = (n2 - 2.0 * r1 * d1 - r * d2) / d;
            (k * r, k * r1, k * r2)
        };
        let (u, u1, u2) = q(4.0, f[0], f1[0], f2[0]);
        let (v, v1, v2) = q(6.0, f[1], f1[1], f2[1]);
        if !(u.is_finite() && v.is_finite() && u1.is_finite() && v1.is_finite()) {
            return None;
        }
        Some(LocusPoint { uv: [u, v], d1: [u1, v1], d2: [u2, v2], normal: above_normal([u1, v1]) })
    }
}

/// Temperatures the table covers; the documented valid range of the exact method is
/// 1000 K–10⁶ K and the table reaches a little beyond it on both sides.
pub const TABLE_RANGE: (f64, f64) = (500.0, 2.0e6);
const TABLE_NODES: usize = 8192;

/// One quintic per interval and coordinate, in t ∈ [0, 1]: coefficients c0..c5; and the cubic
/// of the normal's angle.
#[derive(Clone, Copy, Debug)]
struct Segment {
    u: [f64; 6],
    v: [f64; 6],
    theta: [f64; 4],
}

#[inline]
fn horner(c: &[f64; 6], t: f64) -> (f64, f64, f64) {
    let p = ((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
    let d = (((5.0 * c[5] * t + 4.0 * c[4]) * t + 3.0 * c[3]) * t + 2.0 * c[2]) * t + c[1];
    let dd = ((20.0 * c[5] * t + 12.0 * c[4]) * t + 6.0 * c[3]) * t + 2.0 * c[2];
    (p, d, dd)
}

/// Quintic Hermite coefficients from value, scaled first and second derivative at both ends.
fn hermite(f0: f64, d0: f64, q0: f64, f1: f64, d1: f64, q1: f64) -> [f64; 6] {
    let df = f1 - f0;
    [
        f0,
        d0,
        0.5 * q0,
        10.0 * df - 6.0 * d0 - 4.0 * d1 - 0.5 * (3.0 * q0 - q1),
        -15.0 * df + 8.0 * d0 + 7.0 * d1 + 0.5 * (3.0 * q0 - 2.0 * q1),
        6.0 * df - 3.0 * d0 - 3.0 * d1 - 0.5 * (q0 - q1),
    ]
}

/// A node of the table: u, v, their first and second derivatives in s = ln T, the normal's
/// angle θ and dθ/ds.
type Node = [f64; 8];

/// The locus sampled in s = ln T with quintic Hermite segments.
///
/// The direction of the normal is tabulated on its own (its angle θ and dθ/ds from the exact
/// first and second derivatives, cubic Hermite): the derivative of the uv quintic inherits the
/// ~1e-17 absolute rounding of uv, which is a large relative error in the tiny tangent at high
/// temperatures; θ keeps offsets along the normal accurate to ~1e-14.
///
/// Nodes and segments are computed when first used, so that one colour's CCT costs the ~15
/// exact points its search visits (~0.2 ms), not the 8192 of the whole table (~50 ms on two
/// threads, once a process: most of a one-photo CLI run's CCT). A large call fills the whole
/// table in parallel first (`prefill`). Either way every node and segment holds the same
/// values.
#[derive(Debug)]
pub struct LocusTable {
    s0: f64,
    h: f64,
    locus: PlanckianLocus,
    nodes: Vec<OnceLock<Node>>,
    segments: Vec<OnceLock<Segment>>,
}

/// Evaluation of the table at one temperature: uv and its derivative with respect to t (the
/// position within the segment), for offsets along the normal.
pub struct TablePoint {
    /// The chromaticity u, v.
    pub uv: [f64; 2],
    /// d(u, v)/dt within the segment.
    pub tangent: [f64; 2],
    /// The unit normal towards larger v.
    pub normal: [f64; 2],
}

impl LocusTable {
    /// The interpolation table of a locus (nodes spaced evenly in ln T), computed as it is used.
    pub fn new(locus: &PlanckianLocus) -> Self {
        let (s0, s1) = (TABLE_RANGE.0.ln(), TABLE_RANGE.1.ln());
        let h = (s1 - s0) / (TABLE_NODES - 1) as f64;
        LocusTable {
            s0,
            h,
            locus: locus.clone(),
            nodes: (0..TABLE_NODES).map(|_| OnceLock::new()).collect(),
            segments: (1..TABLE_NODES).map(|_| OnceLock::new()).collect(),
        }
    }

    /// Computes every node, in parallel, and every segment: for calls with more colours than
    /// the table has nodes to visit one by one.
    pub fn prefill(&self) {
        if self.segments.last().is_some_and(|s| s.get().is_some()) {
            return;
        }
        crate::parallel::map_owned((0..TABLE_NODES).collect(), |i| {
            self.node(i);
        });
        for i in 0..self.segments.len() {
            self.segment(i);
        }
    }

    /// Calls of more rows than this fill the table first (each row visits ~15 nodes).
    pub const PREFILL_ROWS: usize = TABLE_NODES / 16;

    /// Node `i`, computed from the exact locus on first use.
    fn node(&self, i: usize) -> &Node {
        self.nodes[i].get_or_init(|| {
            let t = (self.s0 + self.h * i as f64).exp();
            let p = self.locus.point(t).expect("table temperatures are valid");
            // d/ds = T d/dT; d²/ds² = T² d²/dT² + T d/dT.
            let s = [
                p.uv[0],
                p.uv[1],
                t * p.d1[0],
                t * p.d1[1],
                t * t * p.d2[0] + t * p.d1[0],
                t * t * p.d2[1] + t * p.d1[1],
            ];
            // Normal angle θ = angle of the tangent − π/2, and dθ/ds = (u'v'' − v'u'')/(u'² + v'²).
            let n = above_normal([s[2], s[3]]);
            let dtheta = (s[2] * s[5] - s[3] * s[4]) / (s[2] * s[2] + s[3] * s[3]);
            [s[0], s[1], s[2], s[3], s[4], s[5], n[1].atan2(n[0]), dtheta]
        })
    }

    /// Segment `i` (between nodes i and i + 1), computed from its nodes on first use.
    fn segment(&self, i: usize) -> &Segment {
        self.segments[i].get_or_init(|| {
            let (a, b) = (self.node(i), self.node(i + 1));
            let h = self.h;
            let (f0, d0, f1, d1) = (a[6], h * a[7], b[6], h * b[7]);
            Segment {
                u: hermite(a[0], h * a[2], h * h * a[4], b[0], h * b[2], h * h * b[4]),
                v: hermite(a[1], h * a[3], h * h * a[5], b[1], h * b[3], h * h * b[5]),
                theta: [f0, d0, 3.0 * (f1 - f0) - 2.0 * d0 - d1, 2.0 * (f0 - f1) + d0 + d1],
            }
        })
    }

    /// The shared table for an observer and grid, created on first use (and filled as used).
    pub fn shared(observer: Observer, shape: SpectralShape) -> Result<Arc<LocusTable>> {
        type Key = (Observer, u64, u64, u64);
        static CACHE: OnceLock<Mutex<HashMap<Key, Arc<LocusTable>>>> = OnceLock::new();
        let key = (observer, shape.start.to_bits(), shape.end.to_bits(), shape.step.to_bits());
        let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
        if let Some(t) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
            return Ok(t.clone());
        }
        let table = Arc::new(LocusTable::new(&PlanckianLocus::new(observer, shape)?));
        // At most 64 observer/grid pairs kept (a table is about 0.3 MB once filled).
        crate::cache::insert_bounded(&mut cache.lock().unwrap_or_else(|e| e.into_inner()), 64, key, table.clone());
        Ok(table)
    }

    /// The shared table, filled first when `rows` colours will use it.
    pub fn shared_for(observer: Observer, shape: SpectralShape, rows: usize) -> Result<Arc<LocusTable>> {
        let table = Self::shared(observer, shape)?;
        if rows > Self::PREFILL_ROWS {
            table.prefill();
        }
        Ok(table)
    }

    /// uv on the locus at temperature `t` (with the tangent in segment units), or None outside
    /// the table's range.
    pub fn at(&self, t: f64) -> Option<TablePoint> {
        if !(t >= TABLE_RANGE.0 && t <= TABLE_RANGE.1) {
            return None;
        }
        let x = (t.ln() - self.s0) / self.h;
        let i = (x.floor() as usize).min(self.segments.len() - 1);
        let tt = x - i as f64;
        let seg = self.segment(i);
        let (u, du, _) = horner(&seg.u, tt);
        let (v, dv, _) = horner(&seg.v, tt);
        let c = &seg.theta;
        let theta = ((c[3] * tt + c[2]) * tt + c[1]) * tt + c[0];
        Some(TablePoint { uv: [u, v], tangent: [du, dv], normal: [theta.cos(), theta.sin()] })
    }

    /// The chromaticity at CCT `t` and signed distance `duv` along the locus normal.
    pub fn cct_to_uv(&self, t: f64, duv: f64) -> [f64; 2] {
        match self.at(t) {
            Some(p) if duv.is_finite() => [p.uv[0] + duv * p.normal[0], p.uv[1] + duv * p.normal[1]],
            _ => [f64::NAN; 2],
        }
    }

    /// The nearest point of the locus to `uv`: [CCT, Duv]. NaN when uv is not finite or its
    /// nearest point lies outside the table (below 500 K or above 2·10⁶ K).
    pub fn uv_to_cct(&self, uv: [f64; 2]) -> [f64; 2] {
        let [u, v] = uv;
        if !(u.is_finite() && v.is_finite()) {
            return [f64::NAN; 2];
        }
        // g(s) = (P(s) − q)·P'(s) vanishes at the nearest point and grows with s through it.
        let g = |k: usize| {
            let n = self.node(k);
            (n[0] - u) * n[2] + (n[1] - v) * n[3]
        };
        let last = self.nodes.len() - 1;
        if g(0) > 0.0 || g(last) < 0.0 {
            return [f64::NAN; 2];
        }
        let (mut lo, mut hi) = (0usize, last);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if g(mid) <= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let seg = self.segment(lo);
        let (g_lo, g_hi) = (g(lo), g(hi));
        let mut t = if g_hi > g_lo { -g_lo / (g_hi - g_lo) } else { 0.5 };
        let (mut a, mut b) = (0.0f64, 1.0f64);
        let mut dg = 1.0;
        for _ in 0..24 {
            let (pu, du, ddu) = horner(&seg.u, t);
            let (pv, dv, ddv) = horner(&seg.v, t);
            let gt = (pu - u) * du + (pv - v) * dv;
            dg = du * du + dv * dv + (pu - u) * ddu + (pv - v) * ddv;
            if gt < 0.0 {
                a = t;
            } else {
                b = t;
            }
            let mut next = t - gt / dg;
            if !(next > a && next < b) || !next.is_finite() {
                next = 0.5 * (a + b);
            }
            let step = (next - t).abs();
            t = next;
            // t is the position within a segment of width h ≈ 1e-3 in ln T: 1e-12 in t is a
            // relative 1e-15 in T.
            if step < 1e-12 || b - a < 1e-12 {
                break;
            }
        }
        // One last Newton step with the accurate tangent: the tangent of the uv quintic carries
        // uv's rounding, large relative to the tiny tangent at high temperatures, while the
        // normal's angle table is accurate to ~1e-14.
        let (pu, du, _) = horner(&seg.u, t);
        let (pv, dv, _) = horner(&seg.v, t);
        let th = &seg.theta;
        let angle = ((th[3] * t + th[2]) * t + th[1]) * t + th[0];
        let n = [angle.cos(), angle.sin()];
        let g_acc = ((pu - u) * -n[1] + (pv - v) * n[0]) * du.hypot(dv);
        if dg != 0.0 && dg.is_finite() {
            t -= g_acc / dg;
        }
        let cct = (self.s0 + self.h * (lo as f64 + t)).exp();
        [cct, (u - pu) * n[0] + (v - pv) * n[1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn locus() -> PlanckianLocus {
        PlanckianLocus::new(Observer::Cie1931_2, SpectralShape::default()).unwrap()
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let l = locus();
        for t in [1000.0, 2856.0, 6500.0, 25_000.0, 500_000.0] {
            let p = l.point(t).unwrap();
            let h = t * 1e-5;
            let (a, b) = (l.point(t - h).unwrap(), l.point(t + h).unwrap());
            for c in 0..2 {
                let fd = (b.uv[c] - a.uv[c]) / (2.0 * h);
                assert!((p.d1[c] - fd).abs() <= 1e-6 * p.d1[c].abs(), "{t} {c}: {} {fd}", p.d1[c]);
                let fd2 = (b.d1[c] - a.d1[c]) / (2.0 * h);
                assert!((p.d2[c] - fd2).abs() <= 1e-5 * p.d2[c].abs(), "{t} {c}: {} {fd2}", p.d2[c]);
            }
        }
    }

    #[test]
    fn table_matches_exact_locus_between_nodes() {
        let l = locus();
        let table = LocusTable::new(&l);
        let mut worst = 0.0f64;
        let n = 3000;
        for i in 0..n {
            let t =
                (TABLE_RANGE.0.ln() + (TABLE_RANGE.1.ln() - TABLE_RANGE.0.ln()) * (i as f64 + 0.37) / n as f64).exp();
            let exact = l.point(t).unwrap().uv;
            let p = table.at(t).unwrap().uv;
            worst = worst.max((p[0] - exact[0]).abs()).max((p[1] - exact[1]).abs());
        }
        assert!(worst < 1e-14, "worst table error {worst}");
    }

    #[test]
    fn table_normal_matches_exact_normal() {
        let l = locus();
        let table = LocusTable::new(&l);
        let mut worst = 0.0f64;
        for k in 0..4000 {
            let t = 1000.0 * 1000f64.powf((k as f64 + 0.29) / 4000.0);
            let e = l.point(t).unwrap().normal;
            let n = table.at(t).unwrap().normal;
            worst = worst.max((e[0] - n[0]).abs()).max((e[1] - n[1]).abs());
        }
        // Both sides carry rounding noise of a few 1e-13 above 10⁵ K (the analytic derivative
        // cancels there); an offset by |Duv| ≤ 0.05 moves by < 1e-13.
        assert!(worst < 1e-11, "worst normal error {worst}");
    }

    #[test]
    fn one_colour_fills_a_few_nodes_and_gives_the_filled_tables_bits() {
        let l = locus();
        let lazy = LocusTable::new(&l);
        let full = LocusTable::new(&l);
        full.prefill();
        let filled = |t: &LocusTable| t.nodes.iter().filter(|n| n.get().is_some()).count();
        assert_eq!(filled(&full), TABLE_NODES);
        // Illuminant A's uv (CIE 015:2018 Table 11.3: x 0.44757, y 0.40745).
        let uv = crate::colorimetry::chromaticity::xy_to_uv([0.44757, 0.40745]);
        let r = lazy.uv_to_cct(uv);
        assert!(filled(&lazy) <= 20, "{} nodes for one colour", filled(&lazy));
        assert_eq!(r.map(f64::to_bits), full.uv_to_cct(uv).map(f64::to_bits));
        assert!((r[0] - 2855.5).abs() < 1.0, "{r:?}");
        for k in 0..200 {
            let t = 1000.0 * 1000f64.powf((k as f64 + 0.5) / 200.0);
            let (a, b) = (lazy.cct_to_uv(t, 0.01), full.cct_to_uv(t, 0.01));
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{t}");
            let q = [a[0] + 1e-3, a[1] - 2e-3];
            assert_eq!(lazy.uv_to_cct(q).map(f64::to_bits), full.uv_to_cct(q).map(f64::to_bits), "{t}");
        }
    }
}
