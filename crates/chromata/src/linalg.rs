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

/// The least-squares solution of A·X = B (shapes as `least_squares_pinv`) by Householder QR
/// with column pivoting (Businger & Golub 1965), when A has at least as many rows as columns
/// and its pivoted R is far from rank deficient: every |r_jj| above 1e-7 of |r_00|. Then A has
/// full column rank with σ_min far above any pseudo-inverse cut-off, so A⁺·B is this unique
/// least-squares solution and the SVD is not needed (a tenth of its cost on a chart's 24 × 10);
/// otherwise None, and the caller takes the SVD.
fn well_conditioned_least_squares(a: &[f64], b: &[f64], n: usize, t: usize, m: usize) -> Option<Vec<f64>> {
    if n < t || t == 0 {
        return None;
    }
    // Columns, each contiguous (the reflections run down columns): A's, then B's.
    let mut cols: Vec<Vec<f64>> = (0..t).map(|j| (0..n).map(|i| a[i * t + j]).collect()).collect();
    let mut rhs: Vec<Vec<f64>> = (0..m).map(|j| (0..n).map(|i| b[i * m + j]).collect()).collect();
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let mut perm: Vec<usize> = (0..t).collect();
    let mut diag = vec![0.0; t];
    let mut v = vec![0.0; n];
    for k in 0..t {
        // The pivot: the remaining column of largest norm below row k.
        let (p, best) =
            (k..t)
                .map(|j| (j, dot(&cols[j][k..], &cols[j][k..])))
                .fold((k, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        cols.swap(k, p);
        perm.swap(k, p);
        let norm = best.sqrt();
        if !(norm > 0.0) {
            return None;
        }
        // The reflection I − 2vvᵀ/vᵀv taking column k below the diagonal to (α, 0, …).
        let alpha = if cols[k][k] > 0.0 { -norm } else { norm };
        let v = &mut v[k..];
        v.copy_from_slice(&cols[k][k..]);
        v[0] -= alpha;
        let vv = dot(v, v);
        diag[k] = alpha;
        if diag[k].abs() <= 1e-7 * diag[0].abs() {
            return None;
        }
        if vv > 0.0 {
            for col in cols[k + 1..].iter_mut().chain(rhs.iter_mut()) {
                let x = &mut col[k..];
                let f = 2.0 * dot(v, x) / vv;
                for (xi, vi) in x.iter_mut().zip(v.iter()) {
                    *xi -= f * vi;
                }
            }
        }
    }
    // R·Y = (QᵀB) on the first t rows (R's row r, column c is cols[c][r]), back to A's column
    // order: X[perm[j]] = Y[j].
    let mut x = vec![0.0; t * m];
    let mut y = vec![0.0; t];
    for (j, q) in rhs.iter().enumerate() {
        for row in (0..t).rev() {
            let s: f64 = (row + 1..t).map(|c| cols[c][row] * y[c]).sum();
            y[row] = (q[row] - s) / diag[row];
        }
        for (jj, &col) in perm.iter().enumerate() {
            x[col * m + j] = y[jj];
        }
    }
    Some(x)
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
    if let Some(x) = well_conditioned_least_squares(a, b, n, t, m) {
        return Some(x);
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

/// What `minimise_by_differences` lowers over the residual vector r(x).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Loss {
    /// Σ rₖ² (least squares).
    SumOfSquares,
    /// Σᵢ ‖rᵢ‖ over consecutive groups of this many residuals (a sum of distances, e.g. one
    /// colour difference per patch).
    SumOfNorms(usize),
}

/// Minimises `loss` over r(x) (`residuals(x, r)` fills r) from `start`, by damped Gauss–Newton
/// steps with a central-difference Jacobian J (the residuals must be smooth). Least squares:
/// Levenberg–Marquardt on JᵀJ. A sum of norms: the Newton model of the norms,
/// Σ Jᵢᵀ(I − r̂ᵢr̂ᵢᵀ)Jᵢ/‖rᵢ‖, damped by the diagonal of Σ JᵢᵀJᵢ/‖rᵢ‖ (the majoriser iteratively
/// reweighted least squares steps on, so a large damping is a safe step). A step is taken when
/// it lowers the loss (the damping × 0.3), else the damping rises tenfold (up to 12 times); the
/// fit ends when a step moves no parameter by more than 1e-12 of itself or lowers the loss by
/// no more than 1e-15 of it, when no step helps, or after `iterations`. Returns x and the loss there.
pub fn minimise_by_differences(
    start: &[f64],
    residuals: impl Fn(&[f64], &mut Vec<f64>),
    loss: Loss,
    iterations: usize,
) -> (Vec<f64>, f64) {
    let p = start.len();
    let value = |r: &[f64]| match loss {
        Loss::SumOfSquares => r.iter().map(|v| v * v).sum::<f64>(),
        Loss::SumOfNorms(g) => r.chunks(g).map(|c| c.iter().map(|v| v * v).sum::<f64>().sqrt()).sum(),
    };
    let mut x = start.to_vec();
    let (mut r, mut trial_r, mut plus) = (Vec::new(), Vec::new(), Vec::new());
    residuals(&x, &mut r);
    let mut cost = value(&r);
    let mut mu = 1e-3;
    // The Jacobian, one row per residual, p columns.
    let mut jac = vec![0.0; r.len() * p];
    let (mut xp, mut xm) = (x.clone(), x.clone());
    let group = match loss {
        Loss::SumOfSquares => 1,
        Loss::SumOfNorms(g) => g,
    };
    let (mut model, mut damp, mut grad, mut jr) = (vec![0.0; p * p], vec![0.0; p], vec![0.0; p], vec![0.0; p]);
    for _ in 0..iterations {
        for k in 0..p {
            let h = 1e-7 * x[k].abs().max(1.0);
            xp.copy_from_slice(&x);
            xm.copy_from_slice(&x);
            xp[k] += h;
            xm[k] -= h;
            residuals(&xp, &mut plus);
            residuals(&xm, &mut trial_r);
            for (i, (a, b)) in plus.iter().zip(&trial_r).enumerate() {
                jac[i * p + k] = (a - b) / (2.0 * h);
            }
        }
        // model: the Hessian the step solves with; damp: the diagonal the damping scales.
        model.fill(0.0);
        damp.fill(0.0);
        grad.fill(0.0);
        for (gi, rg) in r.chunks(group).enumerate() {
            let rows = &jac[gi * group * p..(gi * group + rg.len()) * p];
            let weight = match loss {
                Loss::SumOfSquares => 1.0,
                Loss::SumOfNorms(_) => {
                    let n = rg.iter().map(|v| v * v).sum::<f64>().sqrt();
                    if n < 1e-150 {
                        // A group fitted exactly (a black patch): its norm has no gradient to
                        // follow there and no curvature to model; it adds to the loss only
                        // where a step moves it.
                        continue;
                    }
                    1.0 / n
                }
            };
            // Jᵢᵀrᵢ, and w·JᵢᵀJᵢ into the upper triangle.
            jr.fill(0.0);
            for (row, rv) in rows.chunks_exact(p).zip(rg) {
                for a in 0..p {
                    jr[a] += row[a] * rv;
                    let wa = weight * row[a];
                    damp[a] += wa * row[a];
                    for b in a..p {
                        model[a * p + b] += wa * row[b];
                    }
                }
            }
            for a in 0..p {
                grad[a] += weight * jr[a];
                if let Loss::SumOfNorms(_) = loss {
                    // The norm's curvature: −(Jᵢᵀr̂ᵢ)(Jᵢᵀr̂ᵢ)ᵀ/‖rᵢ‖ = −w³·(Jᵢᵀrᵢ)(Jᵢᵀrᵢ)ᵀ.
                    let wa = weight * weight * weight * jr[a];
                    for b in a..p {
                        model[a * p + b] -= wa * jr[b];
                    }
                }
            }
        }
        // (damp: the diagonal of Σ w·JᵢᵀJᵢ, before the curvature.) The lower triangle.
        for a in 0..p {
            for b in 0..a {
                model[a * p + b] = model[b * p + a];
            }
        }
        let mut stepped = false;
        for _ in 0..12 {
            let mut a = model.clone();
            for k in 0..p {
                a[k * p + k] += mu * damp[k].max(1e-12);
            }
            let Some(d) = solve(a, grad.clone(), p) else {
                mu *= 10.0;
                continue;
            };
            let trial: Vec<f64> = x.iter().zip(&d).map(|(xk, dk)| xk - dk).collect();
            residuals(&trial, &mut trial_r);
            let trial_cost = value(&trial_r);
            if trial_cost.is_finite() && trial_cost <= cost {
                // Converged: the step is below 1e-12 of the parameters, or the loss fell by no
                // more than its rounding (the last steps then only trade rounding errors).
                let small = d.iter().zip(&x).all(|(dk, xk)| dk.abs() <= 1e-12 * xk.abs().max(1.0))
                    || cost - trial_cost <= 1e-15 * cost;
                x = trial;
                std::mem::swap(&mut r, &mut trial_r);
                cost = trial_cost;
                mu = (mu * 0.3).max(1e-12);
                stepped = true;
                if small {
                    return (x, cost);
                }
                break;
            }
            mu *= 10.0;
        }
        if !stepped {
            break;
        }
    }
    (x, cost)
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

    /// `minimise_by_differences` against independent constructions: the geometric median (the
    /// point of least summed distance) of the corners of a convex quadrilateral is where its
    /// diagonals cross (a classical property: any other point is farther from each pair of
    /// opposite corners, by the triangle inequality); least squares on a line through exact
    /// points recovers the line.
    #[test]
    fn minimises_sums_of_norms_and_squares() {
        use super::{minimise_by_differences, Loss};
        let corners = [[0.0, 0.0], [4.0, 0.5], [5.0, 3.0], [0.5, 4.0]];
        let residuals = |x: &[f64], out: &mut Vec<f64>| {
            out.clear();
            for c in corners {
                out.extend([x[0] - c[0], x[1] - c[1]]);
            }
        };
        // The diagonals (0,0)–(5,3) and (4,0.5)–(0.5,4): t·(5,3) = (4,0.5) + s·(−3.5,3.5).
        let (a, b) = ([5.0, 3.0], [4.0, 0.5]);
        let d = [-3.5, 3.5];
        let t = (b[0] * d[1] - b[1] * d[0]) / (a[0] * d[1] - a[1] * d[0]);
        let crossing = [t * a[0], t * a[1]];
        let (x, _) = minimise_by_differences(&[1.0, 1.0], residuals, Loss::SumOfNorms(2), 500);
        // Within ~√ε of a smooth minimum the loss is flat to its rounding, so steps can be
        // judged no closer than that: 1e-8 here (measured 2e-9).
        assert!((x[0] - crossing[0]).abs() < 1e-8 && (x[1] - crossing[1]).abs() < 1e-8, "{x:?} {crossing:?}");
        // y = 0.25 + 1.5·x through five points, fitted from (0, 0).
        let points: Vec<[f64; 2]> = (0..5).map(|i| [i as f64, 0.25 + 1.5 * i as f64]).collect();
        let line = |x: &[f64], out: &mut Vec<f64>| {
            out.clear();
            out.extend(points.iter().map(|p| x[0] + x[1] * p[0] - p[1]));
        };
        let (x, cost) = minimise_by_differences(&[0.0, 0.0], line, Loss::SumOfSquares, 100);
        assert!((x[0] - 0.25).abs() < 1e-10 && (x[1] - 1.5).abs() < 1e-10 && cost < 1e-18, "{x:?} {cost}");
    }

    /// The QR path against an independent construction, the normal equations AᵀA·x = Aᵀb solved
    /// by elimination, on a well-conditioned overdetermined system whose b is not in A's range;
    /// and a nearly rank-deficient A (a column within 1e-9 of another) goes to the SVD instead.
    #[test]
    fn qr_least_squares_agrees_with_the_normal_equations() {
        let (n, t) = (24, 7);
        let a: Vec<f64> = (0..n * t)
            .map(|k| (((k * 37 + 11) % 101) as f64 / 50.0 - 1.0) + if k % (t + 1) == 0 { 2.0 } else { 0.0 })
            .collect();
        let b: Vec<f64> = (0..n).map(|i| ((i * 13 % 17) as f64).sin()).collect();
        let x = super::well_conditioned_least_squares(&a, &b, n, t, 1).expect("well conditioned");
        let ata: Vec<f64> = (0..t * t).map(|k| (0..n).map(|i| a[i * t + k / t] * a[i * t + k % t]).sum()).collect();
        let atb: Vec<f64> = (0..t).map(|j| (0..n).map(|i| a[i * t + j] * b[i]).sum()).collect();
        let y = super::solve(ata, atb, t).unwrap();
        for (p, q) in x.iter().zip(&y) {
            assert!((p - q).abs() < 1e-12, "{x:?} {y:?}");
        }
        let mut near = a.clone();
        for i in 0..n {
            near[i * t + 1] = near[i * t] * (1.0 + 1e-9);
        }
        assert!(super::well_conditioned_least_squares(&near, &b, n, t, 1).is_none());
        assert!(super::least_squares_pinv(&near, &b, n, t, 1, 1e-15).is_some());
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
