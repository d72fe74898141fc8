//! Tests of the arithmetic integer kernels (`int_avx512`, `int_avx2`) through the pipeline:
//! each runs on every test where the CPU has its features (the AVX2 kernel on an AVX-512 CPU
//! by `Pipeline::without_avx512`), against the exact float64 pipeline and the tables.

use super::gamut::Gamut;
use super::int_avx2::Curve as Avx2;
use super::int_avx512::Curve as Wide;
use super::pipeline::{IntSample, Pipeline};
use super::{color_space, transfer::Transfer};

const WIDE: &str = "AVX-512 arithmetic";
const AVX2: &str = "AVX2 arithmetic";

/// The edges of the clip count's bit test (each kernel's `outside_unit`): ±0, 1 and its
/// neighbours, the smallest subnormals, ±∞, NaN of both signs, values inside and outside.
pub(super) const EDGES: [f32; 16] = [
    0.0,
    -0.0,
    1.0,
    f32::from_bits(1.0f32.to_bits() + 1),
    f32::from_bits(1.0f32.to_bits() - 1),
    f32::from_bits(1),
    -f32::from_bits(1),
    0.5,
    -0.5,
    2.0,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
    -f32::NAN,
    f32::MIN_POSITIVE,
    -1.0,
];

/// How a test builds the pipeline that takes a kernel.
type Build = fn(Pipeline) -> Pipeline;

/// The arithmetic kernels this CPU runs, each with how to build a pipeline that takes it: the
/// AVX-512 kernel where the CPU has it, and the AVX2 kernel where it has AVX2 (on an AVX-512
/// CPU, by `without_avx512`).
fn kernels() -> Vec<(&'static str, Build)> {
    let mut kernels: Vec<(&'static str, Build)> = Vec::new();
    if super::int_avx512::available() {
        kernels.push((WIDE, |p| p));
    }
    if super::int_avx2::available() {
        kernels.push((AVX2, |p| p.without_avx512()));
    }
    kernels
}

#[test]
fn large_exponents_go_to_the_tables_and_the_rest_stay_within_half_a_code() {
    // A gamma is any positive number ("gamma 1e-1" parses): the segment polynomials bend less
    // well as the exponent grows, so each kernel takes a pure power only where they fit
    // (`Curve::fits`), and is then within ½ code + 0.02 of the float64 pipeline; where the
    // AVX-512 cubics miss, the AVX2 quartics may still fit.
    let toe_power = |g: f64| Transfer::Gamma(g).toe_power_form().unwrap();
    let wide = |g: f64| (Wide::new(toe_power(g), true).fits(), Wide::new(toe_power(g), false).fits());
    let avx2 = |g: f64| (Avx2::new(toe_power(g), true).fits(), Avx2::new(toe_power(g), false).fits());
    // Decoding takes x^g, encoding x^(1/g). The cubics: both fit for gammas in [1/3.3, 2.85].
    for g in [1.0 / 3.3, 0.5, 1.0, 1.8, 2.2, 2.4, 2.6, 2.85] {
        assert_eq!(wide(g), (true, true), "gamma {g}");
        assert_eq!(avx2(g), (true, true), "gamma {g}");
    }
    for g in [3.0, 3.3] {
        assert_eq!(wide(g), (true, false), "gamma {g}");
        assert_eq!(avx2(g), (true, false), "gamma {g}");
    }
    for g in [3.5, 4.0, 5.0, 10.0] {
        assert_eq!(wide(g), (false, false), "gamma {g}");
        assert_eq!(wide(1.0 / g), (true, false), "gamma 1/{g}");
    }
    // The quartics: decoding up to 4.5, encoding up to 3.5 (x^4 is exact, x^4.5 just fits);
    // a pure power's encoding x^(1/g) needs 1/g ≥ 0.35 in either kernel.
    for g in [3.5, 4.0, 4.5] {
        assert_eq!(avx2(g), (true, false), "gamma {g}");
        assert_eq!(avx2(1.0 / g), (true, true), "gamma 1/{g}");
    }
    for g in [5.0, 10.0] {
        assert_eq!(avx2(g), (false, false), "gamma {g}");
        assert_eq!(avx2(1.0 / g), (true, false), "gamma 1/{g}");
    }
    let m = crate::math::Mat3([[0.9, 0.1, 0.0], [0.05, 0.9, 0.05], [0.0, 0.1, 0.9]]);
    for (from, to) in [(0.1, 2.8), (3.3, 0.1), (5.0, 2.2), (2.2, 10.0), (2.2, 2.6), (0.4, 0.5), (4.0, 1.0 / 3.5)] {
        for (name, build) in kernels() {
            let p = build(Pipeline::new(Transfer::Gamma(from), m, Gamut::Keep, Transfer::Gamma(to)));
            let kernel = p.integer_kernel(3);
            // The AVX-512 kernel where its cubics fit, else the AVX2 kernel where its
            // quartics do, else the tables.
            let expected = match (wide(from).0 && wide(to).1, avx2(from).0 && avx2(to).1) {
                (true, _) if name == WIDE => WIDE,
                (_, true) => AVX2,
                _ => "tables",
            };
            assert_eq!(kernel, expected, "{from} → {to} ({name})");
            let (w8, w16) = (worst::<u8>(&p, 1), worst::<u16>(&p, 7));
            // (The tables, for the steep curves they take, are within a code: issue 16's bar.)
            let bound = if kernel == "tables" { 1.0 } else { 0.52 };
            assert!(w8 <= bound && w16 <= bound, "{from} → {to} ({kernel}): {w8} {w16} codes");
        }
    }
    fn worst<T: IntSample + Into<u32> + Default + Copy>(p: &Pipeline, step: usize) -> f64 {
        let top = T::MAX;
        let codes: Vec<T> =
            (0..=top).step_by(step).flat_map(|k| [k, 0, 0, k, k, k, 0, k, top]).map(T::from_u32).collect();
        let mut out = vec![T::default(); codes.len()];
        p.apply_int(&codes, &mut out, 3, None);
        let mut worst = 0f64;
        for (c, o) in codes.chunks_exact(3).zip(out.chunks_exact(3)) {
            let e = p.apply_pixel(std::array::from_fn(|k| c[k].into() as f64 / top as f64));
            for k in 0..3 {
                worst = worst.max((o[k].into() as f64 - e[k].clamp(0.0, 1.0) * top as f64).abs());
            }
        }
        worst
    }
}

#[test]
fn black_stays_black_and_white_stays_white_whatever_the_dither() {
    // Black and white pixels through every curve form the kernel takes (toes, pure powers,
    // linear), 8- and 16-bit, dithered by three seeds: exactly 0 and exactly max.
    let curves = [
        Transfer::Srgb,
        Transfer::Bt709,
        Transfer::Bt2020,
        Transfer::Bt1886,
        Transfer::Romm,
        Transfer::Gamma(2.2),
        Transfer::Gamma(2.6),
        Transfer::Gamma(563.0 / 256.0),
        Transfer::Linear,
    ];
    let identity = crate::math::Mat3([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let near = crate::math::Mat3([[1.0, 1e-9, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    fn run<T: IntSample + Into<u32> + Copy + Default>(p: &Pipeline) {
        let n = 3 * 64 * 80;
        for (code, expected) in [(0u32, 0u32), (T::MAX, T::MAX)] {
            let src = vec![T::from_u32(code); n];
            for seed in [Some(1), Some(2), Some(0x5EED)] {
                let mut out = vec![T::default(); n];
                p.apply_int(&src, &mut out, 3, seed);
                assert!(
                    out.iter().all(|v| (*v).into() == expected),
                    "{:?} → {:?}, {}: {code}",
                    p.decode,
                    p.encode,
                    T::MAX
                );
            }
        }
    }
    for (name, build) in kernels() {
        for from in curves {
            for to in curves {
                for m in [identity, near] {
                    let p = build(Pipeline::new(from, m, Gamut::Keep, to));
                    assert_eq!(p.integer_kernel(3), name, "{from:?} → {to:?}");
                    run::<u8>(&p);
                    run::<u16>(&p);
                }
            }
        }
    }
}

#[test]
fn the_codes_of_every_channel_are_within_half_a_code_of_the_exact_pipeline() {
    // Issue 16's bar on the arithmetic kernel: sRGB to each space and each space to sRGB,
    // every code of each channel alone and as a grey (and with the other channels at their
    // maximum), against the float64 pipeline on code/max: rounded, within ½ code + 0.02
    // (the power's error and float32's); dithered, within 1 code + 0.02; the same clip count
    // as the float64 pipeline's.
    fn check<T: IntSample + Into<u32> + Default + Copy>(p: &Pipeline, label: &str, step: usize) {
        let top = T::MAX;
        let mut codes = Vec::new();
        for k in (0..=top).step_by(step) {
            for pixel in [[k, 0, 0], [0, k, 0], [0, 0, k], [k, k, k]] {
                codes.extend(pixel.map(T::from_u32));
            }
        }
        run(p, label, codes, [0.52, 1.02]);
        // Saturated colours, whose channels cancel in the matrix to near 0, where the
        // encodings are steepest: float32's rounding of the sum shows (the tables' kernel,
        // with the same matrix arithmetic, measured 0.535 codes rounded, this one 0.558).
        let mut codes = Vec::new();
        for k in (0..=top).step_by(step) {
            for pixel in [[k, top, top], [top, k, top], [top, top, k], [top, k, 0]] {
                codes.extend(pixel.map(T::from_u32));
            }
        }
        run(p, label, codes, [0.6, 1.1]);
    }
    fn run<T: IntSample + Into<u32> + Default + Copy>(p: &Pipeline, label: &str, codes: Vec<T>, bounds: [f64; 2]) {
        let top = T::MAX;
        let exact: Vec<[f64; 3]> = codes
            .chunks_exact(3)
            .map(|c| p.apply_pixel(std::array::from_fn(|k| c[k].into() as f64 / top as f64)))
            .collect();
        // The clip count: every pixel clearly outside [0, 1], and perhaps those within
        // float32's rounding of it.
        let outside =
            |margin: f64| exact.iter().filter(|o| !o.iter().all(|v| (-margin..=1.0 + margin).contains(v))).count();
        let (fewest, most) = (outside(1e-6), outside(-1e-6));
        for (seed, bound) in [(None, bounds[0]), (Some(0x5EED), bounds[1])] {
            let mut out = vec![T::default(); codes.len()];
            let clipped = p.apply_int(&codes, &mut out, 3, seed);
            let mut worst = 0.0f64;
            for ((o, e), c) in out.chunks_exact(3).zip(&exact).zip(codes.chunks_exact(3)) {
                for k in 0..3 {
                    let d = (o[k].into() as f64 - e[k].clamp(0.0, 1.0) * top as f64).abs();
                    assert!(
                        d <= bound,
                        "{label}, {top}, seed {seed:?}: {:?} gave {:?}, exact {:?}",
                        c.iter().map(|&v| v.into()).collect::<Vec<u32>>(),
                        o.iter().map(|&v| v.into()).collect::<Vec<u32>>(),
                        e.map(|v| v * top as f64)
                    );
                    worst = worst.max(d);
                }
            }
            assert!(worst <= bound, "{label} {top} seed {seed:?}: {worst} codes");
            assert!((fewest..=most).contains(&clipped), "{label}: {clipped} clipped, not {fewest}–{most}");
        }
    }
    let srgb = color_space("sRGB").unwrap();
    for (kernel, build) in kernels() {
        for name in ["sRGB", "Rec.709", "Rec.2020", "Display P3", "Adobe RGB (1998)", "ProPhoto RGB"] {
            let other = color_space(name).unwrap();
            for (from, to) in [(&srgb, &other), (&other, &srgb)] {
                let p = build(Pipeline::new(from.transfer, to.xyz_to_rgb * from.rgb_to_xyz, Gamut::Keep, to.transfer));
                assert_eq!(p.integer_kernel(3), kernel);
                let label = format!("{} → {} ({kernel})", from.name, to.name);
                check::<u8>(&p, &label, 1);
                // Every 16-bit code for sRGB → Rec.2020, every 13th for the others in a debug
                // build (the Python tests take every code of all of them through RGB_to_RGB).
                let every = to.name == "Rec.2020" || !cfg!(debug_assertions);
                check::<u16>(&p, &label, if every { 1 } else { 13 });
            }
        }
        // Linear codes either side.
        let p = build(Pipeline::new(Transfer::Linear, srgb.xyz_to_rgb * srgb.rgb_to_xyz, Gamut::Keep, Transfer::Srgb));
        check::<u16>(&p, &format!("linear → sRGB ({kernel})"), 3);
        let p = build(Pipeline::new(Transfer::Srgb, srgb.rgb_to_xyz, Gamut::Keep, Transfer::Linear));
        check::<u16>(&p, &format!("sRGB → linear XYZ ({kernel})"), 3);
    }
}

#[test]
fn the_arithmetic_kernel_is_within_a_code_of_the_tables_and_the_same_for_any_split() {
    // The same image by the tables (`with_table_kernels`) and by each kernel, with highlight
    // preservation, in place and not,
    // and in two runs of different lengths (the thread split): within 1 code of the tables;
    // the same codes in place and for any split.
    let m = crate::math::Mat3([[1.6, -0.1, 0.0], [0.0, 0.9, 0.1], [-0.2, 0.0, 1.3]]);
    for ((kernel, build), highlights) in kernels().into_iter().flat_map(|k| [(k, false), (k, true)]) {
        let mut p = build(Pipeline::new(Transfer::Srgb, m, Gamut::Keep, Transfer::Bt2020));
        assert_eq!(p.integer_kernel(3), kernel);
        if highlights {
            p = p.preserving_highlights();
        }
        let tables = p.clone().with_table_kernels();
        let src: Vec<u16> = (0..3 * (40_000 + 17)).map(|i| ((i * 7919 + 13) % 65536) as u16).collect();
        same_codes_for_any_split(&p, &tables, &src);
        // The same for 8-bit codes (planar on CPUs with VBMI).
        let src8: Vec<u8> = src.iter().map(|&v| (v >> 8) as u8).collect();
        same_codes_for_any_split(&p, &tables, &src8);
    }
}

/// `p` on `src` against `tables` on it: within 1 code (and 2 clip counts) of the tables, the
/// same codes in place, and the same for a run that ends inside a block (as an image cut into
/// tiles), highlights included.
fn same_codes_for_any_split<T: IntSample + PartialEq + std::fmt::Debug>(p: &Pipeline, tables: &Pipeline, src: &[T]) {
    let n = src.len();
    let (mut a, mut b) = (vec![T::from_u32(0); n], vec![T::from_u32(0); n]);
    let (ca, cb) = (p.apply_int(src, &mut a, 3, Some(3)), tables.apply_int(src, &mut b, 3, Some(3)));
    assert!(a.iter().zip(&b).all(|(x, y)| x.to_u32().abs_diff(y.to_u32()) <= 1));
    assert!(ca.abs_diff(cb) <= 2, "{ca} {cb}");
    let mut inplace = src.to_vec();
    p.apply_int_in_place(&mut inplace, 3, Some(3));
    assert_eq!(inplace, a);
    let part = 3 * (1024 * 5 + 37);
    let mut c = vec![T::from_u32(0); part];
    p.apply_int(&src[..part], &mut c, 3, Some(3));
    assert_eq!(c, a[..part]);
}
