//! Tristimulus values and chromaticity coordinates: CIE 1931 xy and xyY, CIE 1960 UCS uv,
//! CIE 1976 UCS u′v′ (CIE 015:2018 §7.3, §8.1). Pointwise; an undefined result (zero
//! tristimulus sum, a chromaticity whose denominator vanishes) is NaN.

/// XYZ → (x, y); black (X + Y + Z = 0) has no chromaticity: NaN.
#[inline]
pub fn xyz_to_xy([x, y, z]: [f64; 3]) -> [f64; 2] {
    let s = x + y + z;
    if s == 0.0 {
        return [f64::NAN; 2];
    }
    if s.is_infinite() && x.is_finite() && y.is_finite() && z.is_finite() {
        // The sum overflowed (components near f64::MAX): the ratios of the scaled values.
        return xyz_to_xy([x / 4.0, y / 4.0, z / 4.0]);
    }
    [x / s, y / s]
}

/// XYZ → (x, y, Y).
#[inline]
pub fn xyz_to_xyy(xyz: [f64; 3]) -> [f64; 3] {
    let [x, y] = xyz_to_xy(xyz);
    [x, y, xyz[1]]
}

/// (x, y, Y) → XYZ; y = 0 is NaN.
#[inline]
pub fn xyy_to_xyz([x, y, big_y]: [f64; 3]) -> [f64; 3] {
    if y == 0.0 {
        return [f64::NAN; 3];
    }
    [x * big_y / y, big_y, (1.0 - x - y) * big_y / y]
}

/// (x, y, Y) → (x, y): the chromaticity of an xyY triple.
#[inline]
pub fn xyy_to_xy([x, y, _]: [f64; 3]) -> [f64; 2] {
    [x, y]
}

/// (x, y) → (x, y, Y) with the given luminance.
#[inline]
pub fn xy_to_xyy([x, y]: [f64; 2], big_y: f64) -> [f64; 3] {
    [x, y, big_y]
}

/// The third chromaticity coordinate z = 1 − x − y (CIE 015:2018 eq. 7.3).
#[inline]
pub fn xy_to_z([x, y]: [f64; 2]) -> f64 {
    1.0 - x - y
}

/// (x, y) → XYZ with Y = 1.
#[inline]
pub fn xy_to_xyz([x, y]: [f64; 2]) -> [f64; 3] {
    xyy_to_xyz([x, y, 1.0])
}

#[inline]
fn ratio(num: f64, den: f64) -> f64 {
    if den == 0.0 {
        f64::NAN
    } else {
        num / den
    }
}

/// CIE 1931 xy → CIE 1960 UCS uv: u = 4x/(−2x + 12y + 3), v = 6y/(−2x + 12y + 3).
#[inline]
pub fn xy_to_uv([x, y]: [f64; 2]) -> [f64; 2] {
    let d = -2.0 * x + 12.0 * y + 3.0;
    [ratio(4.0 * x, d), ratio(6.0 * y, d)]
}

/// CIE 1960 uv → xy: x = 3u/(2u − 8v + 4), y = 2v/(2u − 8v + 4).
#[inline]
pub fn uv_to_xy([u, v]: [f64; 2]) -> [f64; 2] {
    let d = 2.0 * u - 8.0 * v + 4.0;
    [ratio(3.0 * u, d), ratio(2.0 * v, d)]
}

/// XYZ → CIE 1960 UCS UVW (MacAdam 1937; CIE 015:2018 §8.1): U = ⅔X, V = Y, W = (−X + 3Y + Z)/2.
#[inline]
pub fn xyz_to_ucs([x, y, z]: [f64; 3]) -> [f64; 3] {
    [2.0 / 3.0 * x, y, 0.5 * (-x + 3.0 * y + z)]
}

/// CIE 1960 UCS UVW → XYZ: X = 3U/2, Y = V, Z = 3U/2 − 3V + 2W.
#[inline]
pub fn ucs_to_xyz([u, v, w]: [f64; 3]) -> [f64; 3] {
    [1.5 * u, v, 1.5 * u - 3.0 * v + 2.0 * w]
}

/// CIE 1960 UCS UVW → uv: u = U/(U + V + W), v = V/(U + V + W) (NaN for a zero sum).
#[inline]
pub fn ucs_to_uv([u, v, w]: [f64; 3]) -> [f64; 2] {
    let d = u + v + w;
    [ratio(u, d), ratio(v, d)]
}

/// uv → CIE 1960 UCS UVW at V = `big_v`: U = V·u/v, W = −V·(u + v − 1)/v (NaN for v = 0).
#[inline]
pub fn uv_to_ucs([u, v]: [f64; 2], big_v: f64) -> [f64; 3] {
    [big_v * ratio(u, v), big_v, -big_v * ratio(u + v - 1.0, v)]
}

/// XYZ → CIE 1960 uvV: the chromaticity uv and the luminance V = Y.
#[inline]
pub fn xyz_to_uvv(xyz: [f64; 3]) -> [f64; 3] {
    let [u, v] = ucs_to_uv(xyz_to_ucs(xyz));
    [u, v, xyz[1]]
}

/// CIE 1960 uvV → XYZ, through UVW (`uv_to_ucs`, `ucs_to_xyz`).
#[inline]
pub fn uvv_to_xyz([u, v, big_v]: [f64; 3]) -> [f64; 3] {
    ucs_to_xyz(uv_to_ucs([u, v], big_v))
}

/// XYZ → CIE 1960 uv: u = 4X/(X + 15Y + 3Z), v = 6Y/(X + 15Y + 3Z).
#[inline]
pub fn xyz_to_uv([x, y, z]: [f64; 3]) -> [f64; 2] {
    let d = x + 15.0 * y + 3.0 * z;
    [ratio(4.0 * x, d), ratio(6.0 * y, d)]
}

/// xy → CIE 1976 u′v′: u′ = 4x/(−2x + 12y + 3), v′ = 9y/(−2x + 12y + 3).
#[inline]
pub fn xy_to_upvp([x, y]: [f64; 2]) -> [f64; 2] {
    let d = -2.0 * x + 12.0 * y + 3.0;
    [ratio(4.0 * x, d), ratio(9.0 * y, d)]
}

/// CIE 1976 u′v′ → xy: x = 9u′/(6u′ − 16v′ + 12), y = 4v′/(6u′ − 16v′ + 12).
#[inline]
pub fn upvp_to_xy([u, v]: [f64; 2]) -> [f64; 2] {
    let d = 6.0 * u - 16.0 * v + 12.0;
    [ratio(9.0 * u, d), ratio(4.0 * v, d)]
}

/// XYZ → u′v′: u′ = 4X/(X + 15Y + 3Z), v′ = 9Y/(X + 15Y + 3Z).
#[inline]
pub fn xyz_to_upvp([x, y, z]: [f64; 3]) -> [f64; 2] {
    let d = x + 15.0 * y + 3.0 * z;
    [ratio(4.0 * x, d), ratio(9.0 * y, d)]
}

/// CIE 1960 uv → CIE 1976 u′v′ (u′ = u, v′ = 1.5 v).
#[inline]
pub fn uv_to_upvp([u, v]: [f64; 2]) -> [f64; 2] {
    [u, 1.5 * v]
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn round_trips(x in 0.05f64..0.75, y in 0.05f64..0.8, big_y in 0.01f64..100.0) {
            let xy = [x, y];
            let back = uv_to_xy(xy_to_uv(xy));
            prop_assert!((back[0] - x).abs() < 1e-12 && (back[1] - y).abs() < 1e-12);
            let back = upvp_to_xy(xy_to_upvp(xy));
            prop_assert!((back[0] - x).abs() < 1e-12 && (back[1] - y).abs() < 1e-12);
            let xyz = xyy_to_xyz([x, y, big_y]);
            let xyy = xyz_to_xyy(xyz);
            prop_assert!((xyy[0] - x).abs() < 1e-12 && (xyy[1] - y).abs() < 1e-12);
            prop_assert!((xyy[2] - big_y).abs() < 1e-12 * big_y);
            // The uv of XYZ equals the uv of its xy.
            let a = xyz_to_uv(xyz);
            let b = xy_to_uv(xy);
            prop_assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12);
        }
    }

    #[test]
    fn undefined_is_nan() {
        assert!(xyz_to_xy([0.0, 0.0, 0.0])[0].is_nan());
        assert!(xyy_to_xyz([0.3, 0.0, 1.0])[1].is_nan());
        assert!(xy_to_uv([f64::NAN, 0.3])[0].is_nan());
    }

    #[test]
    fn d65_uv() {
        // CIE 015:2018 Table 10.1 lists D65 as (u', v') = (0.1978, 0.4683) for 2°.
        let upvp = xy_to_upvp([0.31272, 0.32903]);
        assert!((upvp[0] - 0.1978).abs() < 5e-5 && (upvp[1] - 0.4683).abs() < 5e-5, "{upvp:?}");
    }
}
