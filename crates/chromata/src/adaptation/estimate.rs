//! Estimating the scene light of an 8/16-bit image from its statistics — the RGB of the light
//! in the image's linear space — without converting the image to floating point: one pass over
//! the codes builds per-channel histograms (grey world, shades of grey) or tracks the brightest
//! unclipped codes (white patch), and only the 256 or 65,536 code values are decoded.
//!
//! - Grey world: the mean is grey (Buchsbaum, J. Franklin Inst. 310(1), 1980).
//! - White patch: the per-channel maximum over pixels with no channel at 0.999 or above (Land's
//!   retinex "max-RGB"), or over all pixels if every one is clipped.
//! - Shades of grey: the Minkowski p-norm mean (Finlayson & Trezzi, CIC 2004).

use crate::rgb::pipeline::IntSample;

/// How the light is estimated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Estimator {
    /// The mean.
    GrayWorld,
    /// The maximum over unclipped pixels.
    WhitePatch,
    /// The p-norm mean, p > 0.
    ShadesOfGray(f64),
}

/// The light's linear RGB estimated from `codes` (`channels` per pixel, the first three colour),
/// where `decode[c]` is code `c`'s linear value (`T::MAX + 1` entries). NaN for an empty image.
pub fn estimate_rgb<T: IntSample>(codes: &[T], channels: usize, decode: &[f64], estimator: Estimator) -> [f64; 3] {
    assert!(
        channels >= 3 && decode.len() == T::MAX as usize + 1,
        "estimate_rgb: channels ≥ 3 and a decode table of every code"
    );
    let pixels = codes.len() / channels;
    if pixels == 0 {
        return [f64::NAN; 3];
    }
    // One task per thread (each builds its own histogram: 768 KiB for 16-bit codes), with at
    // most 2³¹ pixels each so that the counts fit in u32.
    let tasks = crate::parallel::num_threads().max(pixels.div_ceil(1 << 31)).min(pixels);
    let per = pixels.div_ceil(tasks) * channels;
    let parts: Vec<&[T]> = codes[..pixels * channels].chunks(per).collect();
    match estimator {
        Estimator::WhitePatch => {
            // The first code whose linear value reaches 0.999 (codes at or above it are clipped).
            let limit = decode.iter().position(|&v| v >= 0.999).unwrap_or(decode.len()) as u32;
            let scans = crate::parallel::map_owned(parts, |part| {
                let (mut unclipped, mut all, mut any) = ([0u32; 3], [0u32; 3], false);
                for p in part.chunks_exact(channels) {
                    let c = [p[0].to_u32(), p[1].to_u32(), p[2].to_u32()];
                    let clipped = c.iter().any(|&v| v >= limit);
                    for k in 0..3 {
                        all[k] = all[k].max(c[k]);
                        if !clipped {
                            unclipped[k] = unclipped[k].max(c[k]);
                        }
                    }
                    any |= !clipped;
                }
                (unclipped, all, any)
            });
            let any = scans.iter().any(|s| s.2);
            let mut best = [0u32; 3];
            for (unclipped, all, ok) in &scans {
                let pick = if any {
                    if *ok {
                        unclipped
                    } else {
                        continue;
                    }
                } else {
                    all
                };
                for k in 0..3 {
                    best[k] = best[k].max(pick[k]);
                }
            }
            best.map(|c| decode[c as usize])
        }
        Estimator::GrayWorld | Estimator::ShadesOfGray(_) => {
            let size = T::MAX as usize + 1;
            let hists = crate::parallel::map_owned(parts, |part| {
                let (mut r, mut g, mut b) = (vec![0u32; size], vec![0u32; size], vec![0u32; size]);
                for p in part.chunks_exact(channels) {
                    r[p[0].to_u32() as usize] += 1;
                    g[p[1].to_u32() as usize] += 1;
                    b[p[2].to_u32() as usize] += 1;
                }
                [r, g, b]
            });
            let mut total = vec![0u64; 3 * size];
            for h in hists {
                for (k, channel) in h.iter().enumerate() {
                    total[k * size..(k + 1) * size].iter_mut().zip(channel).for_each(|(t, &v)| *t += v as u64);
                }
            }
            let weight = |v: f64| match estimator {
                Estimator::ShadesOfGray(p) => v.abs().powf(p),
                _ => v,
            };
            let weighted: Vec<f64> = decode.iter().map(|&v| weight(v)).collect();
            let mut out = [0.0; 3];
            for (k, o) in out.iter_mut().enumerate() {
                let sum: f64 = total[k * size..(k + 1) * size].iter().zip(&weighted).map(|(&n, &w)| n as f64 * w).sum();
                let mean = sum / pixels as f64;
                *o = match estimator {
                    Estimator::ShadesOfGray(p) => mean.powf(1.0 / p),
                    _ => mean,
                };
            }
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct(codes: &[u16], decode: &[f64], e: Estimator) -> [f64; 3] {
        // The definitions on the decoded pixels, straightforwardly.
        let px: Vec<[f64; 3]> = codes
            .chunks_exact(3)
            .map(|p| [decode[p[0] as usize], decode[p[1] as usize], decode[p[2] as usize]])
            .collect();
        let n = px.len() as f64;
        match e {
            Estimator::GrayWorld => [0, 1, 2].map(|k| px.iter().map(|p| p[k]).sum::<f64>() / n),
            Estimator::ShadesOfGray(q) => {
                [0, 1, 2].map(|k| (px.iter().map(|p| p[k].abs().powf(q)).sum::<f64>() / n).powf(1.0 / q))
            }
            Estimator::WhitePatch => {
                let ok: Vec<&[f64; 3]> = px.iter().filter(|p| p.iter().all(|&v| v < 0.999)).collect();
                let set: Vec<&[f64; 3]> = if ok.is_empty() { px.iter().collect() } else { ok };
                [0, 1, 2].map(|k| set.iter().map(|p| p[k]).fold(f64::MIN, f64::max))
            }
        }
    }

    #[test]
    fn histogram_statistics_equal_the_definitions() {
        let decode: Vec<f64> = (0..=65535).map(|c| (c as f64 / 65535.0).powf(2.2)).collect();
        // More pixels than one task takes, with clipped ones (65535) mixed in.
        let codes: Vec<u16> = (0..3 * 200_003usize)
            .map(|i: usize| if i % 97 == 0 { 65535 } else { ((i * 7919 + 11) % 65536) as u16 })
            .collect();
        for e in [Estimator::GrayWorld, Estimator::WhitePatch, Estimator::ShadesOfGray(6.0)] {
            let got = estimate_rgb(&codes, 3, &decode, e);
            let want = direct(&codes, &decode, e);
            for k in 0..3 {
                assert!((got[k] - want[k]).abs() <= 1e-12 * want[k].abs().max(1.0), "{e:?}: {got:?} vs {want:?}");
            }
        }
        // Every pixel clipped: white patch falls back to all of them.
        let white = vec![65535u16; 30];
        assert_eq!(estimate_rgb(&white, 3, &decode, Estimator::WhitePatch), [1.0; 3]);
        assert!(estimate_rgb::<u16>(&[], 3, &decode, Estimator::GrayWorld)[0].is_nan());
    }
}
