//! Monte-Carlo volume of an RGB colour space (colour-science's `volume.rgb`): how many CIELAB
//! samples fall inside the space's cube, counted in one pass: L*a*b* → XYZ (CIE 015:2018
//! §8.2.1, `colorimetry::lab::lab_to_xyz`), → linear RGB by one matrix (the adaptation to the
//! space's white folded in), inside when every channel is in [0, 1] (a NaN channel is outside,
//! as colour-science counts). No XYZ or RGB array is made: colour's 10⁶-sample count spends
//! most of its time on those and on the comparisons' boolean arrays.

use crate::colorimetry::lab::lab_to_xyz;
use crate::math::Mat3;

/// Colour samples of three components: rows of three (`(n, 3)`), or three planes of n (a
/// sampler that draws one axis after another, as colour-science's, needs no interleaving).
#[derive(Clone, Copy, Debug)]
pub enum Samples<'a> {
    /// n rows of three values, one after another.
    Rows(&'a [f64]),
    /// The first, second and third components of every sample (of equal length).
    Planes([&'a [f64]; 3]),
}

impl Samples<'_> {
    /// How many samples (whole rows; the shortest plane).
    pub fn len(&self) -> usize {
        match self {
            Samples::Rows(r) => r.len() / 3,
            Samples::Planes(p) => p.iter().map(|p| p.len()).min().unwrap_or(0),
        }
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// How many L*a*b* samples (relative to `white`, XYZ) land inside the RGB cube under
/// `xyz_to_rgb`: the same decisions as `lab_to_xyz`, then `Pipeline::apply_f64`'s linear
/// matrix (`Mat3::mul_vec`, the same sums in the same order), then 0 ≤ each ≤ 1. Threads
/// share large inputs.
pub fn count_lab_in_rgb_cube(lab: Samples<'_>, white: [f64; 3], xyz_to_rgb: &Mat3) -> usize {
    count_inside(lab, Some(white), xyz_to_rgb)
}

/// How many XYZ samples land inside the RGB cube under `xyz_to_rgb` (as
/// `count_lab_in_rgb_cube`, for samples drawn in XYZ).
pub fn count_xyz_in_rgb_cube(xyz: Samples<'_>, xyz_to_rgb: &Mat3) -> usize {
    count_inside(xyz, None, xyz_to_rgb)
}

/// The samples (L*a*b* relative to `lab_white` if given, else XYZ) whose RGB has every channel
/// in [0, 1], a task of up to 2¹⁴ samples a thread.
fn count_inside(samples: Samples<'_>, lab_white: Option<[f64; 3]>, m: &Mat3) -> usize {
    const PER_TASK: usize = 1 << 14;
    let n = samples.len();
    let count = |range: std::ops::Range<usize>| -> usize {
        let mut inside = 0;
        match samples {
            Samples::Rows(rows) => count_rows(&rows[3 * range.start..3 * range.end], lab_white, m, &mut inside),
            Samples::Planes([x, y, z]) => {
                count_planes(&x[range.clone()], &y[range.clone()], &z[range], lab_white, m, &mut inside)
            }
        }
        inside
    };
    if n <= PER_TASK {
        return count(0..n);
    }
    let tasks: Vec<_> = (0..n).step_by(PER_TASK).map(|s| s..(s + PER_TASK).min(n)).collect();
    crate::parallel::map_owned(tasks, count).into_iter().sum()
}

/// 1 if every channel of the sample's RGB is in [0, 1] (NaN is not), else 0: the channels'
/// tests combined without short-circuits, so that no branch depends on a sample.
#[inline(always)]
fn inside(v: [f64; 3], lab_white: Option<[f64; 3]>, m: &Mat3) -> usize {
    let xyz = match lab_white {
        Some(white) => lab_to_xyz(v, white),
        None => v,
    };
    let [r, g, b] = m.mul_vec(xyz);
    let unit = 0.0..=1.0;
    (unit.contains(&r) & unit.contains(&g) & unit.contains(&b)) as usize
}

// The loops compiled for AVX2/AVX-512 where the CPU has them (the same bits: plain
// arithmetic, never fused), so that the samples run as vector lanes; scalar, the L*a*b*
// branches' divisions were 14 ns a sample.
crate::fastmath::avx2_twin! {
    fn count_planes(x: &[f64], y: &[f64], z: &[f64], lab_white: Option<[f64; 3]>, m: &Mat3, count: &mut usize) {
        let mut c = 0;
        for ((&x, &y), &z) in x.iter().zip(y).zip(z) {
            c += inside([x, y, z], lab_white, m);
        }
        *count += c;
    }
}

crate::fastmath::avx2_twin! {
    fn count_rows(rows: &[f64], lab_white: Option<[f64; 3]>, m: &Mat3, count: &mut usize) {
        let mut c = 0;
        for r in rows.chunks_exact(3) {
            c += inside([r[0], r[1], r[2]], lab_white, m);
        }
        *count += c;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_what_the_separate_steps_decide_including_nan_and_the_faces() {
        // sRGB's XYZ → RGB (IEC 61966-2-1's rounded matrix is enough here) against D65's XYZ
        // (ASTM E308's 2° white, Y = 1).
        let m = Mat3([[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]]);
        let white = [0.95047, 1.0, 1.08883];
        let mut s: u64 = 0x2545_F491_4F6C_DD1D;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut lab: Vec<f64> =
            (0..200_000).flat_map(|_| [100.0 * next(), 256.0 * next() - 128.0, 256.0 * next() - 128.0]).collect();
        // A near-white grey (channels just below 1: with the rounded matrix L* = 100 is just
        // above), black (0), a NaN and an infinite row.
        lab.extend([99.9, 0.0, 0.0, 0.0, 0.0, 0.0, f64::NAN, 0.0, 0.0, 50.0, f64::INFINITY, 0.0]);
        // The steps one at a time: XYZ, then RGB, then the comparisons.
        let inside = |r: &[f64]| {
            let xyz = lab_to_xyz([r[0], r[1], r[2]], white);
            let rgb = [0, 1, 2].map(|k| m.0[k][0] * xyz[0] + m.0[k][1] * xyz[1] + m.0[k][2] * xyz[2]);
            rgb.iter().all(|&v| v >= 0.0 && v <= 1.0)
        };
        let expected = lab.chunks_exact(3).filter(|r| inside(r)).count();
        // (Over the threads' split: 200 004 rows are 13 tasks.)
        assert_eq!(count_lab_in_rgb_cube(Samples::Rows(&lab), white, &m), expected);
        let tail = &lab[lab.len() - 12..];
        assert_eq!(tail.chunks_exact(3).map(|r| inside(r) as usize).collect::<Vec<_>>(), [1, 1, 0, 0]);
        assert_eq!(count_lab_in_rgb_cube(Samples::Rows(tail), white, &m), 2);
        assert_eq!(count_lab_in_rgb_cube(Samples::Rows(&[]), white, &m), 0);
        // The XYZ form on those rows' XYZ.
        let xyz: Vec<f64> = lab.chunks_exact(3).flat_map(|r| lab_to_xyz([r[0], r[1], r[2]], white)).collect();
        assert_eq!(count_xyz_in_rgb_cube(Samples::Rows(&xyz), &m), expected);
        // Planes: the same samples one component after another.
        let planes: Vec<Vec<f64>> = (0..3).map(|k| lab.iter().skip(k).step_by(3).copied().collect()).collect();
        let planes = Samples::Planes([&planes[0], &planes[1], &planes[2]]);
        assert_eq!(planes.len(), lab.len() / 3);
        assert_eq!(count_lab_in_rgb_cube(planes, white, &m), expected);
    }
}
