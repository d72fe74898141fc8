//! Small dense linear solves for the fitting code (n ≤ a few hundred): Gaussian elimination
//! with partial pivoting. Mat3 covers the 3×3 cases. And the Levenberg–Marquardt loop the
//! colour fits share.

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
