//! Which colours can exist: the object colour solid of an observer under an illuminant (the
//! Rösch–MacAdam solid: every reflectance 0–1, CIE 015:2018 §9.4), the MacAdam (1935) limits of
//! optimal colours under illuminants A, C and D65 as tabulated, and Pointer's (1980) gamut of
//! real surface colours.
//!
//! The object colour solid is a zonotope: the set of Σ t_i g_i, t_i ∈ [0, 1], with g_i the
//! observer's colour-matching vector times the illuminant at each wavelength (normalised so the
//! perfect reflector has Y = 1). It is exactly the intersection of the slabs
//! |n·(XYZ − c)| ≤ ½ Σ_k |n·g_k| for n = g_i × g_j over all pairs (its facets are spanned by
//! pairs of generators), c = ½ Σ g_k. This tests membership exactly, where colour-science
//! triangulates the band-pass colours (the solid's vertices) and tests the triangulation.
//! The grid is colour-science's 5 nm over 360–780 nm.
//!
//! The MacAdam and Pointer sets are tabulated points; as colour-science, a colour is within
//! them when it is within their convex hull. The hulls' facet planes are data
//! (`data/reachability/`, written by `scripts/reachability_data.py` with qhull from the
//! published points, provenance in `data/PROVENANCE.md`).

use super::SpectralShape;
use crate::error::Result;
use crate::invalid;
use crate::spectral::interpolation::{Extrapolation, Resampler};
use crate::spectral::observer::Observer;
use crate::spectral::spectrum::Spectrum;
use std::sync::OnceLock;

/// A convex polytope given by its facet planes n·p ≤ d (n unit length).
#[derive(Debug, Clone)]
pub struct ConvexPolytope {
    /// The planes eight at a time, by component (the last block padded with copies of the
    /// last plane, which change no decision): a block's eight tests run as one vector.
    blocks: Vec<PlaneBlock>,
}

/// Eight planes n·p ≤ d, component by component.
#[derive(Debug, Clone, Copy)]
struct PlaneBlock {
    nx: [f64; 8],
    ny: [f64; 8],
    nz: [f64; 8],
    d: [f64; 8],
}

impl ConvexPolytope {
    fn parse(text: &str) -> Self {
        Self::from_planes(&crate::spectral::csv::embedded_rows::<4>(text))
    }

    fn from_planes(planes: &[[f64; 4]]) -> Self {
        let blocks = planes
            .chunks(8)
            .map(|c| {
                let plane = |k: usize| c[k.min(c.len() - 1)];
                PlaneBlock {
                    nx: std::array::from_fn(|k| plane(k)[0]),
                    ny: std::array::from_fn(|k| plane(k)[1]),
                    nz: std::array::from_fn(|k| plane(k)[2]),
                    d: std::array::from_fn(|k| plane(k)[3]),
                }
            })
            .collect();
        ConvexPolytope { blocks }
    }

    /// The convex hull of `points` (`hull::convex_hull_planes`: an error for non-finite points
    /// or points that span no volume).
    pub fn hull_of(points: &[[f64; 3]]) -> Result<Self> {
        Ok(Self::from_planes(&super::hull::convex_hull_planes(points)?))
    }

    /// The facet planes (n, d), in order.
    fn planes(&self) -> impl Iterator<Item = [f64; 4]> + '_ {
        self.blocks.iter().flat_map(|b| (0..8).map(move |k| [b.nx[k], b.ny[k], b.nz[k], b.d[k]]))
    }

    /// Whether `p` lies within the polytope, allowing `tol` (in the units of p) outside a facet.
    /// NaN is outside. (n·p is summed as n₀p₀ + n₁p₁ + n₂p₂, never fused: the same decisions
    /// whether the eight run as lanes or one at a time.)
    #[inline(always)]
    pub fn contains(&self, p: [f64; 3], tol: f64) -> bool {
        self.blocks.iter().all(|b| {
            (0..8).fold(true, |inside, k| inside & (b.nx[k] * p[0] + b.ny[k] * p[1] + b.nz[k] * p[2] <= b.d[k] + tol))
        })
    }

    /// `contains` of every point of `points` (rows of three) into `out`, compiled for
    /// AVX2/AVX-512 where the CPU has them (a block of planes a vector).
    pub fn contains_rows(&self, points: &[f64], tol: f64, out: &mut [bool]) {
        polytope_rows(self, points, tol, out)
    }
}

crate::fastmath::avx2_twin! {
    fn polytope_rows(polytope: &ConvexPolytope, points: &[f64], tol: f64, out: &mut [bool]) {
        for (p, o) in points.chunks_exact(3).zip(out.iter_mut()) {
            *o = polytope.contains([p[0], p[1], p[2]], tol);
        }
    }
}

/// The volume of a mesh of points (colour-science's `is_within_mesh_volume`): their convex hull,
/// with a tolerance relative to the mesh's size, as colour's barycentric tolerance is relative
/// to its simplices'. Two shortcuts before the facets: a point outside the points' bounding box
/// is outside, and one inside the largest ball about the points' mean that the facets leave
/// room for is inside.
#[derive(Debug, Clone)]
pub struct MeshVolume {
    hull: ConvexPolytope,
    extent: f64,
    lo: [f64; 3],
    hi: [f64; 3],
    centre: [f64; 3],
    inner_squared: f64,
}

impl MeshVolume {
    /// The volume of `mesh` (an error for non-finite points or points that span no volume).
    pub fn new(mesh: &[[f64; 3]]) -> Result<Self> {
        let hull = ConvexPolytope::hull_of(mesh)?;
        let (lo, hi, extent) = super::hull::bounds(mesh);
        let centre: [f64; 3] = std::array::from_fn(|k| mesh.iter().map(|p| p[k] / mesh.len() as f64).sum());
        // The mean of the points is inside their hull; its distance to the nearest facet, less
        // a margin for rounding, is a ball inside.
        let inner = hull
            .planes()
            .map(|n| n[3] - (n[0] * centre[0] + n[1] * centre[1] + n[2] * centre[2]))
            .fold(f64::INFINITY, f64::min);
        let inner = (inner - 1e-9 * extent).max(0.0);
        Ok(MeshVolume { hull, extent, lo, hi, centre, inner_squared: inner * inner })
    }

    /// Whether `p` lies within the volume, allowing `tolerance` × the mesh's largest extent
    /// outside a facet. NaN is outside.
    #[inline(always)]
    pub fn contains(&self, p: [f64; 3], tolerance: f64) -> bool {
        let t = tolerance * self.extent;
        if !(0..3).all(|k| p[k] >= self.lo[k] - t && p[k] <= self.hi[k] + t) {
            return false;
        }
        let r2: f64 = (0..3).map(|k| (p[k] - self.centre[k]) * (p[k] - self.centre[k])).sum();
        r2 < self.inner_squared || self.hull.contains(p, t)
    }

    /// `contains` of every point of `points` (rows of three) into `out`, compiled for
    /// AVX2/AVX-512 where the CPU has them (as `ConvexPolytope::contains_rows`).
    pub fn contains_rows(&self, points: &[f64], tolerance: f64, out: &mut [bool]) {
        mesh_rows(self, points, tolerance, out)
    }
}

crate::fastmath::avx2_twin! {
    fn mesh_rows(mesh: &MeshVolume, points: &[f64], tolerance: f64, out: &mut [bool]) {
        for (p, o) in points.chunks_exact(3).zip(out.iter_mut()) {
            *o = mesh.contains([p[0], p[1], p[2]], tolerance);
        }
    }
}

/// Pointer's gamut (Pointer 1980), XYZ relative to illuminant C with Y = 1.
pub fn pointer_gamut() -> &'static ConvexPolytope {
    static CELL: OnceLock<ConvexPolytope> = OnceLock::new();
    CELL.get_or_init(|| {
        ConvexPolytope::parse(include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/data/reachability/pointer_gamut_hull.csv"
        )))
    })
}

/// The MacAdam limits (optimal colour stimuli, MacAdam 1935) under "A", "C" or "D65", XYZ with
/// the perfect white's Y = 1.
pub fn macadam_limits(illuminant: &str) -> Result<&'static ConvexPolytope> {
    static CELLS: [OnceLock<ConvexPolytope>; 3] = [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    let i = crate::names::lookup(
        "MacAdam limits illuminant",
        illuminant,
        &[("A", 0usize), ("C", 1), ("D65", 2)],
        &["A", "C", "D65"],
    )?;
    Ok(CELLS[i].get_or_init(|| {
        ConvexPolytope::parse(match i {
            0 => include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reachability/macadam_A_hull.csv")),
            1 => include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reachability/macadam_C_hull.csv")),
            _ => include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reachability/macadam_D65_hull.csv")),
        })
    }))
}

/// The tabulated optimal colour stimuli (MacAdam 1935 and later tabulations, as colour-science
/// ships them) under "A" (220), "C" (197) or "D65" (240): xyY with Y in percent, in the
/// table's order (colour-science's `OPTIMAL_COLOUR_STIMULI_ILLUMINANTS`; `macadam_limits` is
/// their convex hull).
pub fn optimal_colour_stimuli(illuminant: &str) -> Result<Vec<[f64; 3]>> {
    let i = crate::names::lookup(
        "optimal colour stimuli illuminant",
        illuminant,
        &[("A", 0usize), ("C", 1), ("D65", 2)],
        &["A", "C", "D65"],
    )?;
    let text = match i {
        0 => include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reachability/macadam_A_xyY.csv")),
        1 => include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reachability/macadam_C_xyY.csv")),
        _ => include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reachability/macadam_D65_xyY.csv")),
    };
    Ok(text
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut v = l.split(',').map(|f| f.trim().parse::<f64>().expect("embedded table is well formed"));
            [0, 1, 2].map(|_| v.next().expect("embedded table has three columns"))
        })
        .collect())
}

/// The object colour solid as a zonotope (see the module comment).
#[derive(Debug, Clone)]
pub struct ObjectColourSolid {
    /// Per slab: the normal n, n·c and ½ Σ |n·g|.
    slabs: Vec<([f64; 3], f64, f64)>,
}

impl ObjectColourSolid {
    /// The solid of the generators `g` (XYZ of a unit reflectance band at each wavelength).
    pub fn from_generators(g: &[[f64; 3]]) -> Self {
        let c = g.iter().fold([0.0; 3], |a, v| [a[0] + 0.5 * v[0], a[1] + 0.5 * v[1], a[2] + 0.5 * v[2]]);
        let mut slabs = Vec::with_capacity(g.len() * g.len().saturating_sub(1) / 2);
        for i in 0..g.len() {
            for j in i + 1..g.len() {
                let (a, b) = (g[i], g[j]);
                let n = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                if !(len > 0.0) || !len.is_finite() {
                    continue;
                }
                let n = n.map(|v| v / len);
                let half = 0.5 * g.iter().map(|v| (n[0] * v[0] + n[1] * v[1] + n[2] * v[2]).abs()).sum::<f64>();
                slabs.push((n, n[0] * c[0] + n[1] * c[1] + n[2] * c[2], half));
            }
        }
        ObjectColourSolid { slabs }
    }

    /// The solid of `observer` under `illuminant` (None: equal energy) on 360–780 nm at 5 nm,
    /// scaled so that the perfect reflector has Y = 1.
    pub fn new(observer: Observer, illuminant: Option<&Spectrum>) -> Result<Self> {
        Ok(Self::from_generators(&generators(observer, illuminant, SOLID_GRID)?))
    }

    /// Whether `xyz` is a colour some reflectance (0–1) shows under the illuminant, allowing `tol`
    /// outside. NaN is outside.
    #[inline]
    pub fn contains(&self, xyz: [f64; 3], tol: f64) -> bool {
        self.slabs.iter().all(|(n, nc, half)| (n[0] * xyz[0] + n[1] * xyz[1] + n[2] * xyz[2] - nc).abs() <= half + tol)
    }
}

/// colour-science's grid for the object colour solid (its `SPECTRAL_SHAPE_OUTER_SURFACE_XYZ`).
pub const SOLID_GRID: SpectralShape = SpectralShape { start: 360.0, end: 780.0, step: 5.0 };

/// The solid's generators on `shape`: per wavelength, the XYZ of a unit reflectance there, the
/// observer's colour-matching vector (Sprague from its table, zero outside) times the
/// illuminant (None: equal energy; resampled by its own interpolation, end values held),
/// normalised so that the perfect reflector has Y = 1.
pub fn generators(observer: Observer, illuminant: Option<&Spectrum>, shape: SpectralShape) -> Result<Vec<[f64; 3]>> {
    let t = observer.table();
    let n = t.wavelengths.len();
    let w = shape.wavelengths()?;
    let cmf: Vec<Vec<f64>> = (0..3)
        .map(|k| {
            Resampler::new(
                &t.wavelengths,
                &w,
                crate::spectral::interpolation::Interpolation::Sprague,
                Extrapolation::Zero,
            )
            .map(|r| r.apply(&t.values[k * n..(k + 1) * n]))
        })
        .collect::<Result<_>>()?;
    let s = super::illuminant_on(illuminant, &w)?;
    let k: f64 = (0..w.len()).map(|i| s[i] * cmf[1][i]).sum();
    if !(k > 0.0) || !k.is_finite() {
        return Err(invalid!("the illuminant has no luminance (Σ S ȳ = {k}); it lights no colours"));
    }
    Ok((0..w.len()).map(|i| [cmf[0][i] * s[i] / k, cmf[1][i] * s[i] / k, cmf[2][i] * s[i] / k]).collect())
}

/// The order of the band-pass ("pulse wave") reflectances whose colours are the surface of the
/// solid (colour-science's `generate_pulse_waves` orders, by Mansencal 2018 after Lindbloom).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PulseOrder {
    /// Every start wavelength for width 1, then width 2, …
    Bins,
    /// Per start wavelength, the pulses of growing width centred on it.
    PulseWaveWidth,
}

impl PulseOrder {
    /// The order of a name: "Bins" or "Pulse Wave Width".
    pub fn from_name(name: &str) -> Result<Self> {
        crate::names::lookup(
            "pulse order",
            name,
            &[("Bins", PulseOrder::Bins), ("Pulse Wave Width", PulseOrder::PulseWaveWidth)],
            &["Bins", "Pulse Wave Width"],
        )
    }
}

/// The most pulse waves `pulse_waves` lists (2²⁴; 4096 bins give 16 773 122).
pub const MAX_PULSES: usize = 1 << 24;

/// The pulse waves on `bins` wavelengths as (first bin, width), cyclic: black (width 0), every
/// band of width 1 … bins − 1 starting at every bin in `order` (with `filter_jagged`, every
/// other one of them, as colour-science, for smoother lines in the "Pulse Wave Width" order),
/// and white (width `bins`). An error beyond `MAX_PULSES` or when memory runs out.
pub fn pulse_waves(bins: usize, order: PulseOrder, filter_jagged: bool) -> Result<Vec<(usize, usize)>> {
    let count = pulse_count(bins, filter_jagged)?;
    let mut out = Vec::new();
    out.try_reserve_exact(count).map_err(|_| invalid!("out of memory for {count} pulse waves"))?;
    visit_pulses(bins, order, filter_jagged, |start, width| out.push((start, width)));
    Ok(out)
}

/// How many pulse waves `bins` bins give, black and white included; an error for no bins or
/// beyond `MAX_PULSES`.
fn pulse_count(bins: usize, filter_jagged: bool) -> Result<usize> {
    if bins == 0 {
        return Err(invalid!("pulse waves need at least one bin"));
    }
    let bands = bins.checked_mul(bins - 1).filter(|&m| m + 2 <= MAX_PULSES).ok_or_else(|| {
        invalid!("{bins} bins give more than {MAX_PULSES} pulse waves; use a coarser grid (colour-science's is 5 nm)")
    })?;
    Ok(if filter_jagged { bands.div_ceil(2) } else { bands } + 2)
}

/// Calls `visit(first bin, width)` for each pulse wave in `pulse_waves`' order, so that its
/// users build what they need without the list itself.
fn visit_pulses(bins: usize, order: PulseOrder, filter_jagged: bool, mut visit: impl FnMut(usize, usize)) {
    visit(0, 0);
    {
        let mut k = 0usize;
        let mut band = |start: usize, width: usize| {
            if !filter_jagged || k % 2 == 0 {
                visit(start, width);
            }
            k += 1;
        };
        match order {
            PulseOrder::Bins => {
                for width in 1..bins {
                    for start in 0..bins {
                        band(start, width);
                    }
                }
            }
            PulseOrder::PulseWaveWidth => {
                for centre in 0..bins {
                    for j in 0..bins - 1 {
                        band((centre + bins - (j / 2) % bins) % bins, j + 1);
                    }
                }
            }
        }
    }
    visit(0, bins);
}

/// The most values `pulse_wave_rows` writes (2²⁶, 512 MiB of f64; 406 bins).
pub const MAX_PULSE_VALUES: usize = 1 << 26;

/// `pulse_waves` as reflectances: one row of `bins` zeros and ones per wave, row-major
/// (colour-science's `generate_pulse_waves`). An error beyond `MAX_PULSE_VALUES`.
pub fn pulse_wave_rows(bins: usize, order: PulseOrder, filter_jagged: bool) -> Result<Vec<f64>> {
    let rows = bins.checked_mul(bins.saturating_sub(1)).map(|m| (m / if filter_jagged { 2 } else { 1 }) + 3);
    if rows.and_then(|m| m.checked_mul(bins)).is_none_or(|v| v > MAX_PULSE_VALUES) {
        return Err(invalid!(
            "{bins} bins give more than {MAX_PULSE_VALUES} pulse-wave values; XYZ_outer_surface computes their colours without them"
        ));
    }
    let count = pulse_count(bins, filter_jagged)?;
    let mut out = Vec::new();
    out.try_reserve_exact(count * bins).map_err(|_| invalid!("out of memory for {count} pulse waves"))?;
    visit_pulses(bins, order, filter_jagged, |start, width| {
        out.extend((0..bins).map(|i| if (i + bins - start) % bins < width { 1.0 } else { 0.0 }))
    });
    Ok(out)
}

/// The colours of the pulse waves (`pulse_waves`) under the generators `g`: the vertices of
/// the solid's surface (colour-science's `XYZ_outer_surface`). Each band is a difference of
/// cyclic prefix sums, so a point costs O(1) rather than a sum over the bins.
pub fn outer_surface(g: &[[f64; 3]], order: PulseOrder, filter_jagged: bool) -> Result<Vec<[f64; 3]>> {
    let n = g.len();
    let count = pulse_count(n, filter_jagged)?;
    let mut prefix = Vec::with_capacity(n + 1);
    prefix.push([0.0f64; 3]);
    for v in g {
        let p = prefix[prefix.len() - 1];
        prefix.push([p[0] + v[0], p[1] + v[1], p[2] + v[2]]);
    }
    let sum = |a: usize, b: usize| -> [f64; 3] { [0, 1, 2].map(|c| prefix[b][c] - prefix[a][c]) };
    let mut out = Vec::new();
    out.try_reserve_exact(count).map_err(|_| invalid!("out of memory for {count} surface points"))?;
    visit_pulses(n, order, filter_jagged, |start, width| {
        out.push(if start + width <= n {
            sum(start, start + width)
        } else {
            let (a, b) = (sum(start, n), sum(0, start + width - n));
            [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
        })
    });
    Ok(out)
}

/// The solid of a CIE observer under equal energy, built once.
pub fn visible_spectrum(observer: Observer) -> &'static ObjectColourSolid {
    static CELLS: [OnceLock<ObjectColourSolid>; 4] =
        [OnceLock::new(), OnceLock::new(), OnceLock::new(), OnceLock::new()];
    CELLS[observer as usize]
        .get_or_init(|| ObjectColourSolid::new(observer, None).expect("the CIE observers light every colour"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outer_surface_points_are_the_band_sums_and_lie_on_the_solid() {
        // Independent construction: each point summed directly over its bins; every point is
        // within the solid, and nearly all on its boundary (outside when pushed 2e-6 further
        // from the solid's centre): a band is optimal only where the spectral locus is convex,
        // and the sampled 1931 locus has small concavities, whose bands are just inside. Black
        // and the perfect reflector first and last.
        let g = generators(Observer::Cie1931_2, None, SpectralShape { start: 360.0, end: 780.0, step: 20.0 }).unwrap();
        let n = g.len();
        let solid = ObjectColourSolid::from_generators(&g);
        let c = g.iter().fold([0.0; 3], |a, v| [a[0] + 0.5 * v[0], a[1] + 0.5 * v[1], a[2] + 0.5 * v[2]]);
        for order in [PulseOrder::Bins, PulseOrder::PulseWaveWidth] {
            let waves = pulse_waves(n, order, false).unwrap();
            assert_eq!(waves.len(), n * n - n + 2);
            let pts = outer_surface(&g, order, false).unwrap();
            let mut on_surface = 0usize;
            for (&(start, width), p) in waves.iter().zip(&pts) {
                let mut direct = [0.0; 3];
                for t in 0..width {
                    for ch in 0..3 {
                        direct[ch] += g[(start + t) % n][ch];
                    }
                }
                for ch in 0..3 {
                    assert!((p[ch] - direct[ch]).abs() < 1e-14, "{order:?} {start}+{width}");
                }
                assert!(solid.contains(*p, 1e-12));
                let out = [0, 1, 2].map(|ch| p[ch] + 2e-6 * (p[ch] - c[ch]));
                on_surface += usize::from(!solid.contains(out, 0.0));
            }
            eprintln!("{order:?}: {on_surface} of {} on the surface", pts.len());
            assert!(on_surface as f64 >= 0.95 * pts.len() as f64, "{order:?}: {on_surface} of {}", pts.len());
            assert_eq!(pts[0], [0.0; 3]);
            assert!((pts[pts.len() - 1][1] - 1.0).abs() < 1e-14);
            assert_eq!(outer_surface(&g, order, true).unwrap().len(), (n * n - n + 1) / 2 + 2);
        }
        // colour-science's generate_pulse_waves(5, "Pulse Wave Width") rows 1-4 (its docstring):
        // [1 0 0 0 0], [1 1 0 0 0], [1 1 0 0 1], [1 1 1 0 1].
        let w = pulse_waves(5, PulseOrder::PulseWaveWidth, false).unwrap();
        assert_eq!(&w[1..5], &[(0, 1), (0, 2), (4, 3), (4, 4)]);
        // Rows as colour's docstring prints them: its row 2 of the "Bins" order is [0 1 0 0 0],
        // row 10 [1 0 0 0 1] and of "Pulse Wave Width" row 4 [1 1 1 0 1].
        let rows = pulse_wave_rows(5, PulseOrder::Bins, false).unwrap();
        assert_eq!(rows.len(), 22 * 5);
        assert_eq!(&rows[10..15], &[0.0, 1.0, 0.0, 0.0, 0.0]);
        assert_eq!(&rows[50..55], &[1.0, 0.0, 0.0, 0.0, 1.0]);
        let rows = pulse_wave_rows(5, PulseOrder::PulseWaveWidth, false).unwrap();
        assert_eq!(&rows[20..25], &[1.0, 1.0, 1.0, 0.0, 1.0]);
        assert!(pulse_wave_rows(500, PulseOrder::Bins, false).is_err());
        assert!(pulse_waves(5000, PulseOrder::Bins, false).is_err());
        assert!(pulse_waves(0, PulseOrder::Bins, false).is_err());
    }

    #[test]
    fn whites_blacks_and_monochromatic_light() {
        let solid = visible_spectrum(Observer::Cie1931_2);
        // Black and the perfect reflector (Y = 1 under E: X = Σx̄/Σȳ) are on the solid; a grey
        // is inside, a white brighter than the perfect reflector is not.
        assert!(solid.contains([0.0; 3], 1e-12));
        assert!(solid.contains([0.5, 0.5, 0.5], 0.0));
        assert!(!solid.contains([1.2, 1.2, 1.2], 0.0));
        // A saturated colour (sRGB's primaries' chromaticity at high Y) is outside.
        assert!(!solid.contains([0.64 / 0.33 * 0.9, 0.9, 0.03 / 0.33 * 0.9], 0.0));
        assert!(!solid.contains([f64::NAN, 0.5, 0.5], 0.0));
        let pointer = pointer_gamut();
        assert!(pointer.contains([0.3, 0.3, 0.35], 0.0));
        assert!(!pointer.contains([0.0, 1.0, 0.0], 0.0));
        assert!(macadam_limits("a").is_ok() && macadam_limits("F2").is_err());
        // The tabulated stimuli are the hull's points: each inside it (to 1e-9), on its surface.
        for (name, count) in [("A", 220), ("C", 197), ("D65", 240)] {
            let points = optimal_colour_stimuli(name).unwrap();
            assert_eq!(points.len(), count);
            let hull = macadam_limits(name).unwrap();
            for [x, y, big_y] in points {
                let xyz = [x * big_y / 100.0 / y, big_y / 100.0, (1.0 - x - y) * big_y / 100.0 / y];
                assert!(hull.contains(xyz, 1e-9), "{name}: {x} {y} {big_y}");
            }
        }
    }
}
