//! Small dense linear solves for the fitting code (n ≤ a few hundred): Gaussian elimination
//! with partial pivoting, and least squares by the pseudo-inverse (a one-sided Jacobi SVD) for
//! over- and under-determined fits. Mat3 covers the 3×3 cases. And the Levenberg–Marquardt loop
//! the colour fits share.

/// Solves `a · x = b` in place for an `n × n` row-major `a`; None when singular.
pub fn solve(mut a: Vec<f64>, mut b: Vec<f64>, n: usize) -> Option<Vec<f64>> {
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i * n + col].abs().total_cmp(&a[j * n + col].abs()))?;
        if a[pivot * n + col].abs() < 1e-300 || !a[pivot * n + col].is_finite() {
            return None;
        }
        if pivot != col {
            for k in 0..n {
                a.swap(col * n + k, pivot * n + k);
            }
            b.swap(col, pivot);
        }
        let d = a[col * n + col];
        for row in col + 1..n {
            let f = a[row * n + col] / d;
            if f != 0.0 {
                for k in col..n {
                    a[row * n + k] -= f * a[col * n + k];
                }
                b[row] -= f * b[col];
            }
        }
    }
    for col in (0..n).rev() {
        let s: f64 = (col + 1..n).map(|k| a[col * n + k] * b[k]).sum();
        b[col] = (b[col] - s) / a[col * n + col];
    }
    Some(b)
}

/// The minimal-norm least-squares solution X (`t × m`, row-major) of A·X = B for A `n × t` and
/// B `n × m` (row-major): X = A⁺·B with A⁺ the Moore–Penrose pseudo-inverse, singular values at
/// or below `rcond`·σ_max dropped (numpy's `pinv` drops those ≤ 1e-15·σ_max). The SVD is
/// one-sided Jacobi (Hestenes 1958; Demmel & Veselić 1992): A's columns are rotated in pairs
/// until every pair is orthogonal to machine precision, so the singular values come out with
/// high relative accuracy, for any shape (n < t included). None when A or B is not finite.
pub fn least_squares_pinv(a: &[f64], b: &[f64], n: usize, t: usize, m: usize, rcond: f64) -> Option<Vec<f64>> {
    assert!(a.len() == n * t && b.len() == n * m, "least_squares_pinv: A is n × t and B n × m");
    if !a.iter().chain(b).all(|v| v.is_finite()) {
        return None;
    }
    // Columns of A (to be rotated into U·Σ) and of V, each contiguous.
    let mut u: Vec<Vec<f64>> = (0..t).map(|j| (0..n).map(|i| a[i * t + j]).collect()).collect();
    let mut v: Vec<Vec<f64>> = (0..t).map(|j| (0..t).map(|i| if i == j { 1.0 } else { 0.0 }).collect()).collect();
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let rotate = |x: &mut Vec<Vec<f64>>, p: usize, q: usize, c: f64, s: f64| {
        let (lo, hi) = x.split_at_mut(q);
        for (xp, xq) in lo[p].iter_mut().zip(hi[0].iter_mut()) {
            let (a, b) = (*xp, *xq);
            *xp = c * a - s * b;
            *xq = s * a + c * b;
        }
    };
    for _sweep in 0..80 {
        let mut rotated = false;
        for p in 0..t {
            for q in p + 1..t {
                let alpha = dot(&u[p], &u[p]);
                let beta = dot(&u[q], &u[q]);
                let gamma = dot(&u[p], &u[q]);
                if gamma == 0.0 || gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt() {
                    continue;
                }
                // The rotation that makes columns p and q orthogonal (the smaller angle).
                let zeta = (beta - alpha) / (2.0 * gamma);
                let tan = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let c = 1.0 / (1.0 + tan * tan).sqrt();
                let s = c * tan;
                rotate(&mut u, p, q, c, s);
                rotate(&mut v, p, q, c, s);
                rotated = true;
            }
        }
        if !rotated {
            break;
        }
    }
    let sigma: Vec<f64> = u.iter().map(|c| dot(c, c).sqrt()).collect();
    let cutoff = rcond * sigma.iter().copied().fold(0.0, f64::max);
    let mut x = vec![0.0; t * m];
    for j in 0..t {
        if !(sigma[j] > cutoff) {
            continue;
        }
        // (U_jᵀ·B)/σ_j with U_j = u_j/σ_j.
        let s2 = sigma[j] * sigma[j];
        for col in 0..m {
            let coef = (0..n).map(|i| u[j][i] * b[i * m + col]).sum::<f64>() / s2;
            for (r, vr) in v[j].iter().enumerate() {
                x[r * m + col] += vr * coef;
            }
        }
    }
    Some(x)
}

/// Levenberg–Marquardt for N parameters against N residuals (the colour fits: three CIELAB
/// differences, two chromaticity differences). `residual(c)` gives the residuals and the error
/// to lower, `jacobian(c, r)` d(residual)/dc at `c` (given its residuals `r`), `solve(a, b)`
/// the system a·x = b. Each iteration solves (JᵀJ + μ·diag(JᵀJ)) Δ = Jᵀr, takes c − Δ when it
/// lowers the error (μ × 0.3) and otherwise raises μ tenfold, up to `tries` times; the fit
/// stops below `tolerance`, after `iterations`, or when no step helps. Returns the parameters
/// and their error.
pub fn levenberg_marquardt<const N: usize>(
    start: [f64; N],
    residual: impl Fn([f64; N]) -> ([f64; N], f64),
    jacobian: impl Fn([f64; N], &[f64; N]) -> [[f64; N]; N],
    solve: impl Fn([[f64; N]; N], [f64; N]) -> Option<[f64; N]>,
    (iterations, tolerance, tries): (usize, f64, usize),
) -> ([f64; N], f64) {
    let mut c = start;
    let (mut r, mut err) = residual(c);
    let mut mu = 1e-3;
    for _ in 0..iterations {
        if err < tolerance {
            break;
        }
        let j = jacobian(c, &r);
        let mut jtj = [[0.0; N]; N];
        let mut g = [0.0; N];
        for a in 0..N {
            for b in 0..N {
                jtj[a][b] = (0..N).map(|k| j[k][a] * j[k][b]).sum();
            }
            g[a] = (0..N).map(|k| j[k][a] * r[k]).sum();
        }
        let mut improved = false;
        for _ in 0..tries {
            let mut a = jtj;
            for k in 0..N {
                a[k][k] += mu * jtj[k][k].max(1e-12);
            }
            let Some(d) = solve(a, g) else {
                mu *= 10.0;
                continue;
            };
            let trial: [f64; N] = std::array::from_fn(|k| c[k] - d[k]);
            if !trial.iter().all(|v| v.is_finite()) {
                mu *= 10.0;
                continue;
            }
            let (tr, terr) = residual(trial);
            if terr < err {
                c = trial;
                r = tr;
                err = terr;
                mu = (mu * 0.3).max(1e-12);
                improved = true;
                break;
            }
            mu *= 10.0;
        }
        if !improved {
            break;
        }
    }
    (c, err)
}

#[cfg(test)]
mod tests {
    /// Least squares by the pseudo-inverse against independent constructions: an exactly
    /// solvable overdetermined system gives its solution; an underdetermined one the
    /// minimal-norm solution (orthogonal to the null space); a rank-deficient one (a repeated
    /// column) splits the weight equally, as the pseudo-inverse does.
    #[test]
    fn pseudo_inverse_least_squares() {
        // 6 × 3, X known: B = A·X exactly.
        let a: Vec<f64> = (0..18).map(|k| ((k * 7 + 3) % 11) as f64 / 5.0 - 1.0).collect();
        let x = [0.5, -1.0, 2.0, 0.25, 3.0, -0.75];
        let mut b = vec![0.0; 12];
        for i in 0..6 {
            for c in 0..2 {
                b[i * 2 + c] = (0..3).map(|k| a[i * 3 + k] * x[k * 2 + c]).sum::<f64>();
            }
        }
        let got = super::least_squares_pinv(&a, &b, 6, 3, 2, 1e-15).unwrap();
        for (g, e) in got.iter().zip(x) {
            assert!((g - e).abs() < 1e-13, "{got:?}");
        }
        // One equation, two unknowns: x + 2y = 5 → the minimal-norm (1, 2).
        let got = super::least_squares_pinv(&[1.0, 2.0], &[5.0], 1, 2, 1, 1e-15).unwrap();
        assert!((got[0] - 1.0).abs() < 1e-14 && (got[1] - 2.0).abs() < 1e-14, "{got:?}");
        // Two equal columns: x + y = 2 (twice) → (1, 1).
        let got = super::least_squares_pinv(&[1.0, 1.0, 1.0, 1.0], &[2.0, 2.0], 2, 2, 1, 1e-15).unwrap();
        assert!((got[0] - 1.0).abs() < 1e-14 && (got[1] - 1.0).abs() < 1e-14, "{got:?}");
        assert!(super::least_squares_pinv(&[f64::NAN, 1.0], &[1.0], 1, 2, 1, 1e-15).is_none());
    }

    #[test]
    fn solves_a_small_system() {
        let a = vec![2.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 4.0];
        let x = super::solve(a.clone(), vec![1.0, 2.0, 3.0], 3).unwrap();
        for r in 0..3 {
            let v: f64 = (0..3).map(|k| a[r * 3 + k] * x[k]).sum();
            assert!((v - [1.0, 2.0, 3.0][r]).abs() < 1e-14);
        }
        assert!(super::solve(vec![1.0, 2.0, 2.0, 4.0], vec![1.0, 1.0], 2).is_none());
    }
}
