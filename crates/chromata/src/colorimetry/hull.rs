//! The convex hull of points in 3-space as facet planes, by quickhull (Barber, Dobkin &
//! Huhdanpaa 1996, "The quickhull algorithm for convex hulls", ACM TOMS 22(4)): a tetrahedron
//! of extreme points, then, for each facet with points outside it, the farthest of them joins
//! the hull — the facets it sees are replaced by a cone of new facets from the horizon to it —
//! until no point is outside any facet by more than a tolerance (1e-12 of the points' extent).
//! Points within that tolerance of a facet are taken as on it, so coplanar and repeated points
//! cost nothing and make no slivers of their own. Which facets a new point sees is decided by
//! Shewchuk's exact orientation predicate (`robust::orient3d`), so that the seen facets always
//! form one disk whose rim is a single loop, however thin the hull: with rounded plane
//! distances a nearly flat hull could see a ring of facets around one it does not, and the
//! new facets would not close.
//!
//! `solid::ConvexPolytope::hull_of` makes a polytope of it, so that points can be tested
//! against a mesh's volume (colour-science's `is_within_mesh_volume`: its Delaunay
//! triangulation of the same points covers exactly their hull).

use crate::error::Result;
use crate::invalid;
use std::collections::HashMap;

type P3 = [f64; 3];

/// The multiply-rotate hash of rustc's `FxHasher`, for the facet map's keys: vertex indices
/// the algorithm itself assigns, not data an attacker picks, so SipHash's resistance to
/// collision flooding buys nothing here, and its cost was about 40 % of a 576-point hull's
/// time (`perf`, 2026-12-25).
#[derive(Default, Clone, Copy)]
struct IndexHasher(u64);

impl IndexHasher {
    fn add(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
}

impl std::hash::Hasher for IndexHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.add(b as u64);
        }
    }
    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

/// Directed edge (u → v) → the facet it bounds.
type EdgeMap = HashMap<(usize, usize), usize, std::hash::BuildHasherDefault<IndexHasher>>;

fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: P3, b: P3) -> P3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// A facet: its corners counter-clockwise seen from outside, its plane n·x = d (n unit, outward),
/// and the points outside it not yet on the hull.
struct Face {
    v: [usize; 3],
    n: P3,
    d: f64,
    outside: Vec<usize>,
    alive: bool,
    /// Too thin for a plane (see `make`).
    sliver: bool,
}

/// The facet planes `[nx, ny, nz, d]` (n unit length, pointing out: inside is n·x ≤ d) of the
/// convex hull of `points`. An error when a point is not finite, or when the points span no
/// volume (fewer than four, or all on a plane, a line or a point, within the tolerance).
pub fn convex_hull_planes(points: &[P3]) -> Result<Vec<[f64; 4]>> {
    if let Some(i) = points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
        return Err(invalid!("mesh point {i} is not finite: {:?}", points[i]));
    }
    if points.len() < 4 {
        return Err(invalid!("a mesh needs at least 4 points to span a volume, got {}", points.len()));
    }
    // The hull is built on the points moved into the unit box (so that products neither
    // overflow nor underflow at any scale), its planes moved back: n·(x − lo)/s ≤ d is
    // n·x ≤ d·s + n·lo.
    let (lo, _, scale) = bounds(points);
    if !(scale > 0.0 && scale.is_finite()) {
        return Err(no_volume());
    }
    let unit: Vec<P3> =
        points.iter().map(|p| std::array::from_fn(|k| (p[k] / 2.0 - lo[k] / 2.0) / (scale / 2.0))).collect();
    let planes = unit_hull_planes(&unit)?;
    Ok(planes.into_iter().map(|[a, b, c, d]| [a, b, c, d * scale + a * lo[0] + b * lo[1] + c * lo[2]]).collect())
}

/// The bounding box (lo, hi) of points and its largest side (each half taken before the
/// subtraction: hi − lo may overflow where both are finite).
pub fn bounds(points: &[P3]) -> (P3, P3, f64) {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let side = (0..3).map(|k| hi[k] / 2.0 - lo[k] / 2.0).fold(0.0, f64::max) * 2.0;
    (lo, hi, side)
}

fn no_volume() -> crate::error::Error {
    invalid!("the mesh's points span no volume (they lie on a plane, a line or a point)")
}

/// `convex_hull_planes` of points in the unit box (its largest side exactly 1, so the
/// tolerance is 1e-12 as it stands).
fn unit_hull_planes(points: &[P3]) -> Result<Vec<[f64; 4]>> {
    let eps = 1e-12;
    let flat = no_volume;
    // The initial tetrahedron: the farthest pair of the axis extremes, the point farthest from
    // their line, then the point farthest from their plane.
    let mut extremes = Vec::with_capacity(6);
    for k in 0..3 {
        let by = |a: &&P3, b: &&P3| a[k].total_cmp(&b[k]);
        let imin = (0..points.len()).min_by(|&a, &b| by(&&points[a], &&points[b])).expect("points are not empty");
        let imax = (0..points.len()).max_by(|&a, &b| by(&&points[a], &&points[b])).expect("points are not empty");
        extremes.extend([imin, imax]);
    }
    let (mut i0, mut i1, mut best) = (0, 0, -1.0);
    for &a in &extremes {
        for &b in &extremes {
            let d = dot(sub(points[a], points[b]), sub(points[a], points[b]));
            if d > best {
                (i0, i1, best) = (a, b, d);
            }
        }
    }
    if best.sqrt() <= eps {
        return Err(flat());
    }
    let axis = sub(points[i1], points[i0]);
    let from_line = |p: P3| {
        let c = cross(axis, sub(p, points[i0]));
        dot(c, c)
    };
    let i2 = (0..points.len())
        .max_by(|&a, &b| from_line(points[a]).total_cmp(&from_line(points[b])))
        .expect("points are not empty");
    if from_line(points[i2]).sqrt() / axis.iter().map(|v| v * v).sum::<f64>().sqrt() <= eps {
        return Err(flat());
    }
    let base = cross(axis, sub(points[i2], points[i0]));
    let base_len = dot(base, base).sqrt();
    let from_plane = |p: P3| dot(base, sub(p, points[i0])) / base_len;
    let i3 = (0..points.len())
        .max_by(|&a, &b| from_plane(points[a]).abs().total_cmp(&from_plane(points[b]).abs()))
        .expect("points are not empty");
    if from_plane(points[i3]).abs() <= eps {
        return Err(flat());
    }
    let simplex = [i0, i1, i2, i3];
    // A point strictly inside every facet: the tetrahedron's centroid.
    let inside: P3 = std::array::from_fn(|k| simplex.iter().map(|&i| points[i][k]).sum::<f64>() / 4.0);

    let mut faces: Vec<Face> = Vec::new();
    // Directed edge (u → v) of a live facet, counter-clockwise from outside → that facet.
    let mut edges = EdgeMap::default();
    let make = |faces: &mut Vec<Face>, edges: &mut EdgeMap, mut v: [usize; 3]| -> usize {
        let mut n = cross(sub(points[v[1]], points[v[0]]), sub(points[v[2]], points[v[0]]));
        let len = dot(n, n).sqrt();
        // A sliver — the apex within rounding of the line of a horizon edge it sees by a margin
        // only the exact predicate resolves — has no plane to speak of: it keeps its place in
        // the surface (its edges), takes no points and gives no facet plane (its neighbours'
        // planes bound the hull there).
        let sliver = !(len > 1e-14);
        n = if sliver { [0.0; 3] } else { n.map(|c| c / len) };
        let mut d = dot(n, points[v[0]]);
        if !sliver && dot(n, inside) > d {
            v.swap(0, 1);
            n = n.map(|c| -c);
            d = -d;
        }
        let id = faces.len();
        for k in 0..3 {
            edges.insert((v[k], v[(k + 1) % 3]), id);
        }
        faces.push(Face { v, n, d, outside: Vec::new(), alive: true, sliver });
        id
    };
    for skip in 0..4 {
        let v: Vec<usize> = (0..4).filter(|&k| k != skip).map(|k| simplex[k]).collect();
        make(&mut faces, &mut edges, [v[0], v[1], v[2]]);
    }
    // Each other point goes to the first facet it is outside of (or is inside the simplex).
    let dist = |f: &Face, p: usize| dot(f.n, points[p]) - f.d;
    for p in 0..points.len() {
        if simplex.contains(&p) {
            continue;
        }
        if let Some(f) = (0..4).find(|&f| dist(&faces[f], p) > eps) {
            faces[f].outside.push(p);
        }
    }
    let mut pending: Vec<usize> = (0..4).filter(|&f| !faces[f].outside.is_empty()).collect();
    // Per facet, the last step that reached it in the search (`reached`) and that found it
    // visible (`shown`): membership in a step's sets without building them.
    let (mut reached, mut shown): (Vec<usize>, Vec<usize>) = (Vec::new(), Vec::new());
    let mut step = 0;
    while let Some(f) = pending.pop() {
        if !faces[f].alive || faces[f].outside.is_empty() {
            continue;
        }
        let apex = *faces[f]
            .outside
            .iter()
            .max_by(|&&a, &&b| dist(&faces[f], a).total_cmp(&dist(&faces[f], b)))
            .expect("not empty");
        // The facets the apex sees (exactly: it lies strictly on their outer side), connected
        // to f across their edges.
        let sees = |g: &Face| {
            let c = |i: usize| robust::Coord3D { x: points[i][0], y: points[i][1], z: points[i][2] };
            robust::orient3d(c(g.v[0]), c(g.v[1]), c(g.v[2]), c(apex)) < 0.0
        };
        step += 1;
        reached.resize(faces.len(), 0);
        shown.resize(faces.len(), 0);
        let mut visible = vec![f];
        (reached[f], shown[f]) = (step, step);
        let mut k = 0;
        while k < visible.len() {
            let g = visible[k];
            k += 1;
            let v = faces[g].v;
            for e in 0..3 {
                if let Some(&h) = edges.get(&(v[(e + 1) % 3], v[e])) {
                    if reached[h] != step {
                        reached[h] = step;
                        if sees(&faces[h]) {
                            shown[h] = step;
                            visible.push(h);
                        }
                    }
                }
            }
        }
        // The horizon: edges of visible facets whose other facet is not visible.
        let mut horizon = Vec::new();
        for &g in &visible {
            let v = faces[g].v;
            for e in 0..3 {
                let (a, b) = (v[e], v[(e + 1) % 3]);
                match edges.get(&(b, a)) {
                    Some(&h) if shown[h] != step => horizon.push((a, b)),
                    Some(_) => {}
                    None => {
                        return Err(invalid!(
                            "the mesh's hull could not be built (an open edge): its points are too nearly degenerate"
                        ))
                    }
                }
            }
        }
        let mut orphans = Vec::new();
        for &g in &visible {
            faces[g].alive = false;
            orphans.append(&mut faces[g].outside);
            let v = faces[g].v;
            for e in 0..3 {
                edges.remove(&(v[e], v[(e + 1) % 3]));
            }
        }
        let new: Vec<usize> = horizon.iter().map(|&(a, b)| make(&mut faces, &mut edges, [a, b, apex])).collect();
        for p in orphans {
            if p == apex {
                continue;
            }
            if let Some(&g) = new.iter().find(|&&g| dist(&faces[g], p) > eps) {
                faces[g].outside.push(p);
            }
        }
        pending.extend(new.iter().copied().filter(|&g| !faces[g].outside.is_empty()));
    }
    Ok(faces.iter().filter(|f| f.alive && !f.sliver).map(|f| [f.n[0], f.n[1], f.n[2], f.d]).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Independent constructions: the hull of a cube's corners with points inside and on its
    /// faces is the cube's six planes (however many triangles); a regular octahedron's hull
    /// has its 8 facets; flat, short and non-finite meshes are errors.
    #[test]
    fn hulls_of_known_solids() {
        let mut cube: Vec<P3> =
            (0..8).map(|k| [(k & 1) as f64, ((k >> 1) & 1) as f64, ((k >> 2) & 1) as f64]).collect();
        cube.extend([[0.5, 0.5, 0.5], [0.5, 0.5, 1.0], [0.0, 0.3, 0.7], [0.2, 0.2, 0.2], [1.0, 1.0, 1.0]]);
        let planes = convex_hull_planes(&cube).unwrap();
        assert!(planes.len() >= 6 && planes.len() <= 12, "{}", planes.len());
        for p in &planes {
            // Each plane is one of the cube's: an axis normal with d = 0 (−n) or 1.
            let axis = p[..3].iter().filter(|v| v.abs() > 1e-12).count();
            assert_eq!(axis, 1, "{p:?}");
            assert!((p[3] - if p[..3].iter().sum::<f64>() > 0.0 { 1.0 } else { 0.0 }).abs() < 1e-12, "{p:?}");
        }
        let octa: Vec<P3> = vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        let planes = convex_hull_planes(&octa).unwrap();
        assert_eq!(planes.len(), 8);
        for p in planes {
            assert!((p[3] - 1.0 / 3f64.sqrt()).abs() < 1e-12, "{p:?}");
        }
        assert!(convex_hull_planes(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0], [0.3, 0.2, 0.0]])
            .is_err());
        assert!(convex_hull_planes(&cube[..3]).is_err());
        assert!(convex_hull_planes(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, f64::NAN]]).is_err());
        // Any scale: the octahedron shrunk to 1e-300 and grown to 1e300, moved off the origin.
        for s in [1e-300, 1e300] {
            let moved: Vec<P3> = octa.iter().map(|p| p.map(|v| v * s + s)).collect();
            let planes = convex_hull_planes(&moved).unwrap();
            assert_eq!(planes.len(), 8);
            let contains =
                |x: P3| planes.iter().all(|p| p[0] * x[0] + p[1] * x[1] + p[2] * x[2] <= p[3] * (1.0 + 1e-12));
            assert!(contains([s * 1.2, s * 1.2, s * 1.2]) && !contains([s * 1.9, s * 1.9, s * 1.1]));
        }
    }
}
