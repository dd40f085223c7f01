"""The cascade of QPs (Kanoun et al.): an independent oracle for lexicographic least squares with inequalities.

Level k (bounds level 0 included, its rows being e_j^T x) is solved as

    min_{x, w}  ||w_k||^2
    s.t.        lb_k <= A_k x - w_k <= ub_k                     (this level, slack w_k free)
                A_j x = A_j x*_j                                (equality rows of higher levels j < k)
                lb_j + min(w*_j, 0) <= A_j x <= ub_j + max(w*_j, 0)   (inequality rows of higher levels)

where x*_j is the cascade's solution of level j and w*_j = A_j x*_j - clamp(A_j x*_j, lb_j, ub_j) its
violations. Because the optimal violation vector of a level is unique, these constraints describe exactly
the optimal set of the higher levels; the relaxed box contains x*_j, so every QP is feasible.

Numerical form, so that cvxopt's interior-point QP is well posed and accurate:
  * equality rows of higher levels are eliminated: x = x_p + B y, B an orthonormal basis (SVD) of the
    nullspace of those rows restricted to the row space of all rows of levels <= k; the remaining directions
    do not enter any row of levels <= k and stay at 0 (they are chosen by lower levels);
  * equality rows of level k enter the objective directly (||A_e x - b_e||^2), inequality rows get slacks;
  * a side with |bound| >= INFINITE_BOUND (1e9) is treated as absent;
  * every inequality is scaled to a unit-norm row;
  * no regularisation is used: after the elimination the KKT system is nonsingular (each direction of y is
    seen by some row), which is what cvxopt requires;
  * tolerances abstol = reltol = feastol = 1e-12 (relaxed to 1e-10, then 1e-9, if cvxopt does not converge);
  * a level without inequalities is solved exactly by least squares (numpy lstsq);
  * polishing: the level's value is recomputed from x as ||A_k x - clamp(A_k x, lb, ub)||^2.
"""
import numpy as np

INFINITE_BOUND = 1e9
RANK_TOL = 1e-9


def _range_basis(M, tol=RANK_TOL):
    """Orthonormal basis (columns) of the row space of M."""
    if M.shape[0] == 0:
        return np.zeros((M.shape[1], 0))
    _, s, vt = np.linalg.svd(M, full_matrices=False)
    if s.size == 0:
        return np.zeros((M.shape[1], 0))
    r = int(np.sum(s > tol * max(1.0, s[0])))
    return vt[:r].T


def _null_basis(M, n, tol=RANK_TOL):
    if M.shape[0] == 0:
        return np.eye(n)
    _, s, vt = np.linalg.svd(M, full_matrices=True)
    r = int(np.sum(s > tol * max(1.0, s[0]))) if s.size else 0
    return vt[r:].T


def _qp(P, q, G, h):
    import cvxopt
    from cvxopt import solvers
    last = None
    for tol in (1e-12, 1e-10, 1e-9):
        solvers.options.update(dict(show_progress=False, abstol=tol, reltol=tol, feastol=tol, maxiters=300))
        try:
            sol = solvers.qp(cvxopt.matrix(P), cvxopt.matrix(q), cvxopt.matrix(G), cvxopt.matrix(h))
        except (ValueError, ArithmeticError) as e:
            last = str(e)
            continue
        z = np.array(sol['x']).ravel()
        if sol['status'] == 'optimal':
            return z, tol
        last = sol['status']
        keep = z
    if last is not None and 'keep' in locals():
        return keep, None
    raise RuntimeError('cvxopt failed: %s' % last)


def solve(h):
    """Runs the cascade on hierarchy h (see lexls_dat.read). Returns dict(norms, x, tolerances)."""
    n = h['n']
    eq_rows = np.zeros((0, n))        # equality rows of higher levels (a x = a x*)
    ineq = []                          # (a, lo, hi) of higher levels, relaxed
    all_rows = np.zeros((0, n))
    x = np.zeros(n)
    norms, tols = [], []
    for level in h['levels']:
        A, lb, ub = level['A'], level['lb'], level['ub']
        is_eq = lb == ub
        free = (lb <= -INFINITE_BOUND) & (ub >= INFINITE_BOUND)   # rows that constrain nothing
        all_rows = np.vstack([all_rows, A[~free]])
        N = _null_basis(eq_rows, n)
        V = _range_basis(all_rows @ N) if N.shape[1] else np.zeros((0, 0))
        B = N @ V if N.shape[1] else np.zeros((n, 0))
        r = B.shape[1]
        xp = x.copy()
        Ae, be = A[is_eq], lb[is_eq]
        Ai, li, ui = A[~is_eq], lb[~is_eq], ub[~is_eq]
        mi = Ai.shape[0]
        # inequality constraints on z = [y; w]
        G_rows, h_rows = [], []

        def add(coef_y, coef_w, rhs):
            scale = np.sqrt(coef_y @ coef_y + coef_w @ coef_w)
            if scale == 0.0:
                return
            G_rows.append(np.concatenate([coef_y, coef_w]) / scale)
            h_rows.append(rhs / scale)

        for (a, lo, hi) in ineq:
            ab = a @ B
            ax = a @ xp
            if np.linalg.norm(ab) <= RANK_TOL * max(1.0, np.linalg.norm(a)):
                continue  # constant on the feasible set (satisfied at xp)
            if hi < INFINITE_BOUND:
                add(ab, np.zeros(mi), hi - ax)
            if lo > -INFINITE_BOUND:
                add(-ab, np.zeros(mi), -(lo - ax))
        for i in range(mi):
            ab = Ai[i] @ B
            ax = Ai[i] @ xp
            e = np.zeros(mi)
            e[i] = 1.0
            if ui[i] < INFINITE_BOUND:
                add(ab, -e, ui[i] - ax)
            if li[i] > -INFINITE_BOUND:
                add(-ab, e, -(li[i] - ax))
        AeB = Ae @ B
        re = be - Ae @ xp
        if not G_rows or r + mi == 0:
            # pure least squares over y (inequality rows never bind; slacks are 0)
            y = np.linalg.lstsq(AeB, re, rcond=None)[0] if r else np.zeros(0)
            tol = 0.0
        else:
            P = np.zeros((r + mi, r + mi))
            P[:r, :r] = 2.0 * AeB.T @ AeB
            P[r:, r:] = 2.0 * np.eye(mi)
            q = np.zeros(r + mi)
            q[:r] = -2.0 * AeB.T @ re
            z, tol = _qp(P, q, np.array(G_rows), np.array(h_rows))
            y = z[:r]
        x = xp + B @ y
        tols.append(tol)
        res = A @ x
        v = res - np.clip(res, lb, ub)
        norms.append(float(v @ v))
        # constraints for the lower levels
        eq_rows = np.vstack([eq_rows, A[is_eq]])
        for i in np.nonzero(~is_eq)[0]:
            ineq.append((A[i], lb[i] + min(v[i], 0.0), ub[i] + max(v[i], 0.0)))
    return dict(norms=norms, x=x, tolerances=tols)


def lex_compare(a, b, tol=1e-8):
    """First level k where |a_k - b_k| > tol * (1 + max(|a_k|, |b_k|)); None when all agree."""
    for k, (u, v) in enumerate(zip(a, b)):
        if abs(u - v) > tol * (1.0 + max(abs(u), abs(v))):
            return k
    return None
