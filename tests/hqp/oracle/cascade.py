"""The cascade of QPs (Kanoun et al.): an independent oracle for lexicographic least squares with inequalities.

Level k (the simple-bound level 0 included, its rows being e_j^T x) is solved as

    min_{x, w}  ||w_k||^2
    s.t.        lb_k <= A_k x - w_k <= ub_k                            (this level, slacks w_k free)
                A_j x = A_j x*_j             for equality rows of levels j < k and rows violated at x*_j
                lb_j + min(w*_j, 0) <= A_j x <= ub_j + max(w*_j, 0)    for the other inequality rows of j < k

where x*_j is the cascade's solution of level j and w*_j = A_j x*_j - clamp(A_j x*_j, lb_j, ub_j). Because the
optimal violation vector of a level is unique, both forms describe exactly the optimal set of the higher levels
(the "strict" form for violated rows, a x = bound + w*, avoids feasible sets without interior).

Numerical form:
  * equality rows of higher levels are eliminated: x = x_p + B y, B an orthonormal basis (SVD, relative rank
    tolerance 1e-9) of their null space restricted to the row space of all rows of levels <= k; the other
    directions enter no row of levels <= k and stay as they are (lower levels choose them); rows whose
    projection on B is rounding noise are constant and dropped;
  * equality rows of level k enter the objective directly, inequality rows get slacks, every inequality of the
    QP is scaled to a unit-norm row, a side with |bound| >= INFINITE_BOUND (1e9) is absent;
  * cvxopt.solvers.qp with abstol = reltol = feastol = 1e-12 (then 1e-10, 1e-9; then damping 1e-8 and
    constraints widened by 1e-9 if cvxopt fails outright), with a Tikhonov term 1e-10 ||y||^2 that keeps the
    iterates bounded on unbounded optimal faces (slack-free directions only);
  * polish: the interior-point solution alone is not accurate enough (an error d in a level's value moves its
    optimal violations by ~sqrt(d), which shifts every lower level), so each level is made exact: the active
    set is read off the IPM point, the equality-constrained least squares on it is solved exactly with numpy,
    and the active set is corrected like a primal active-set method until the point is primal feasible and
    KKT stationary with correctly signed multipliers (checked by NNLS). A level that passes is "certified";
    otherwise the IPM point is kept and the level is reported as not certified;
  * a level without inequalities is solved exactly by least squares;
  * the level's value is ||A_k x - clamp(A_k x, lb_k, ub_k)||^2 at its solution, and the final x must give
    every level's value again (else the levels from the first mismatch on are reported as not certified).
"""
import numpy as np

INFINITE_BOUND = 1e9
RANK_TOL = 1e-9
IPM_REGULARIZATION = 1e-10
PINNED_VIOLATION = 1e-9  # |v| above this (relative): the row is violated at the optimum
LSTSQ_RCOND = RANK_TOL  # the same rank decision for solves and null spaces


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


def _lstsq(A, b):
    """Minimum-norm least squares that ignores singular values below LSTSQ_RCOND * max(1, sigma_max): the
    threshold is absolute for O(1) data, so a block made only of rounding noise is treated as zero."""
    if A.shape[0] == 0 or A.shape[1] == 0:
        return np.zeros(A.shape[1])
    U, s, Vt = np.linalg.svd(A, full_matrices=False)
    keep = s > LSTSQ_RCOND * max(1.0, s[0])
    return Vt[keep].T @ ((U[:, keep].T @ b) / s[keep])


def _qp(P, q, G, h):
    """cvxopt.solvers.qp on min 1/2 z'Pz + q'z s.t. G z <= h. Returns (z, tolerance reached or None).
    When cvxopt fails outright (e.g. 'domain error' on a feasible set without interior), it is retried with
    more damping and then with the constraints widened by 1e-9 (relative): the polish afterwards checks the
    result against the exact constraints, so only the starting point is affected."""
    import cvxopt
    from cvxopt import solvers
    attempts = [(tol, 0.0, 0.0) for tol in (1e-12, 1e-10, 1e-9)] + [(1e-10, 1e-8, 0.0), (1e-10, 1e-8, 1e-9)]
    last, keep = None, None
    for tol, damping, widen in attempts:
        solvers.options.update(dict(show_progress=False, abstol=tol, reltol=tol, feastol=tol, maxiters=300))
        try:
            sol = solvers.qp(cvxopt.matrix(P + damping * np.eye(P.shape[0])), cvxopt.matrix(q), cvxopt.matrix(G),
                             cvxopt.matrix(h + widen * (1.0 + np.abs(h))))
        except (ValueError, ArithmeticError) as e:
            last = str(e)
            continue
        z = np.array(sol['x']).ravel()
        if sol['status'] == 'optimal':
            return z, tol
        last = sol['status']
        if keep is None:
            keep = z
    if keep is not None:
        return keep, None
    raise RuntimeError('cvxopt failed: %s' % last)


def _nnls_residual(K, g):
    """min_{nu >= 0} ||K^T nu + g|| (Lawson-Hanson active set): the stationarity residual with
    sign-constrained multipliers."""
    E, f = K.T, -g          # min ||E nu - f||, nu >= 0
    a = E.shape[1]
    nu = np.zeros(a)
    passive = np.zeros(a, dtype=bool)
    for _ in range(3 * a + 10):
        w = E.T @ (f - E @ nu)
        cand = ~passive & (w > 1e-12 * (1.0 + np.abs(w).max()))
        if not np.any(cand):
            break
        passive[np.argmax(np.where(cand, w, -np.inf))] = True
        while True:
            z = np.zeros(a)
            z[passive] = _lstsq(E[:, passive], f)
            if np.all(z[passive] > 0):
                nu = z
                break
            neg = passive & (z <= 0)
            alpha = np.min(nu[neg] / (nu[neg] - z[neg]))
            nu = nu + alpha * (z - nu)
            passive &= nu > 1e-15
            nu[~passive] = 0.0
    return np.linalg.norm(E @ nu - f)


def _near(s, bound, delta):
    return np.isfinite(bound) & (np.abs(s - bound) <= delta * (1.0 + np.abs(np.where(np.isfinite(bound), bound, 0.0))))


def _polish(y_ipm, Gh, loh, hih, Ce, de, Ci, lci, uci, delta, max_rounds=60):
    """Makes the IPM point exact and checks its optimality.

    Starting from the active set of the IPM point (rows within delta of a bound), solves the equality-
    constrained least squares exactly (numpy), then corrects the active set like a primal active-set method:
    violated constraints of higher levels become active, level rows move to the side their residual is on,
    and an active constraint whose multiplier has the wrong sign is released. Returns (y, certified):
    certified = primal feasible and KKT stationary with correctly signed multipliers (checked by NNLS)."""
    r = y_ipm.size
    tol = 1e-9
    scale = lambda b: tol * (1.0 + np.abs(np.where(np.isfinite(b), b, 0.0)))
    sh, si = Gh @ y_ipm, Ci @ y_ipm
    up = _near(sh, hih, delta) | (np.isfinite(hih) & (sh > hih))
    lo = (_near(sh, loh, delta) | (np.isfinite(loh) & (sh < loh))) & ~up
    U = (si >= uci) | _near(si, uci, delta)
    L = ((si <= lci) | _near(si, lci, delta)) & ~U
    y = y_ipm
    for _ in range(max_rounds):
        M = np.vstack([Gh[up], Gh[lo]])
        m = np.concatenate([hih[up], loh[lo]])
        signs = np.concatenate([np.ones(int(up.sum())), -np.ones(int(lo.sum()))])
        C = np.vstack([Ce, Ci[U], Ci[L]])
        d = np.concatenate([de, uci[U], lci[L]])
        # the smallest correction of the IPM point: where the level leaves y free, the IPM's choice is kept
        if M.shape[0]:
            y0 = y_ipm + _lstsq(M, m - M @ y_ipm)
            Z = _null_basis(M, r)
        else:
            y0, Z = y_ipm.copy(), np.eye(r)
        u = _lstsq(C @ Z, d - C @ y0)
        y = y0 + Z @ u
        if np.linalg.norm(y - y_ipm) > 1e6 * (1.0 + np.linalg.norm(y_ipm)):
            return y_ipm, False  # the correction ran off along a flat direction: keep the IPM point
        sh, si = Gh @ y, Ci @ y
        # primal: violated higher-level constraints join the active set
        add_up = ~up & ~lo & (sh > hih + scale(hih))
        add_lo = ~up & ~lo & (sh < loh - scale(loh))
        if np.any(add_up | add_lo):
            up |= add_up
            lo |= add_lo
            continue
        # level rows follow their residual
        newU = (U & (si >= uci - scale(uci))) | (si > uci + scale(uci))
        newL = ((L & (si <= lci + scale(lci))) | (si < lci - scale(lci))) & ~newU
        if np.any(newU != U) or np.any(newL != L):
            U, L = newU, newL
            continue
        # dual: stationarity 2 C^T (C y - d) + M^T mu = 0 with mu >= 0 (upper) / <= 0 (lower)
        g = 2.0 * C.T @ (C @ y - d) if C.shape[0] else np.zeros(r)
        gtol = 1e-8 * (1.0 + np.linalg.norm(g) + np.linalg.norm(d))
        if M.shape[0] == 0:
            return y, bool(np.linalg.norm(g) <= gtol)  # no active constraint: all Gh rows checked above
        if _nnls_residual(M * signs[:, None], g) <= gtol:
            feasible = not (np.any(sh > hih + scale(hih)) or np.any(sh < loh - scale(loh)))
            return y, feasible
        mu = -_lstsq(M.T, g)
        wrong = mu * signs
        k = int(np.argmin(wrong))
        if wrong[k] >= 0.0:
            return y, False  # no single constraint to release: give up
        idx_up, idx_lo = np.nonzero(up)[0], np.nonzero(lo)[0]
        if k < idx_up.size:
            up[idx_up[k]] = False
        else:
            lo[idx_lo[k - idx_up.size]] = False
    return y, False


def solve(h):
    """Runs the cascade on hierarchy h (see lexls_dat.read).
    Returns dict(norms, x, tolerances, certified): per level the norm, the cvxopt tolerance that converged
    (0 for exact least squares) and whether the level's solution was polished into a KKT-certified one."""
    n = h['n']
    eq_rows = np.zeros((0, n))        # equality rows of higher levels (a x = a x*)
    ineq_a, ineq_lo, ineq_hi = np.zeros((0, n)), np.zeros(0), np.zeros(0)   # relaxed rows of higher levels
    all_rows = np.zeros((0, n))
    x = np.zeros(n)
    norms, tols, certified = [], [], []
    inf = lambda b, sign: np.where(sign * b >= INFINITE_BOUND, sign * np.inf, b)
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
        # the level in y-space (x = xp + B y); bounds beyond INFINITE_BOUND become infinite
        Gh = ineq_a @ B
        seen = np.linalg.norm(Gh, axis=1) > RANK_TOL * np.maximum(1.0, np.linalg.norm(ineq_a, axis=1))
        Gh = Gh[seen]   # rows constant on the feasible set are satisfied at xp and dropped
        loh = inf(ineq_lo[seen], -1) - ineq_a[seen] @ xp
        hih = inf(ineq_hi[seen], 1) - ineq_a[seen] @ xp
        # a row whose projection on the free directions is rounding noise is constant here
        AB = A @ B
        AB[np.linalg.norm(AB, axis=1) <= RANK_TOL * np.maximum(1.0, np.linalg.norm(A, axis=1))] = 0.0
        Ce, de = AB[is_eq], lb[is_eq] - A[is_eq] @ xp
        Ci = AB[~is_eq]
        lci = inf(lb[~is_eq], -1) - A[~is_eq] @ xp
        uci = inf(ub[~is_eq], 1) - A[~is_eq] @ xp
        mi = Ci.shape[0]
        G_rows, h_rows = [], []

        def add(coef_y, coef_w, rhs):
            scale = np.sqrt(coef_y @ coef_y + coef_w @ coef_w)
            if scale > 0.0:
                G_rows.append(np.concatenate([coef_y, coef_w]) / scale)
                h_rows.append(rhs / scale)

        zero = np.zeros(mi)
        for j in range(Gh.shape[0]):
            if np.isfinite(hih[j]):
                add(Gh[j], zero, hih[j])
            if np.isfinite(loh[j]):
                add(-Gh[j], zero, -loh[j])
        for i in range(mi):
            e = np.zeros(mi)
            e[i] = 1.0
            if np.isfinite(uci[i]):
                add(Ci[i], -e, uci[i])
            if np.isfinite(lci[i]):
                add(-Ci[i], e, -lci[i])
        if not G_rows or r == 0:
            # pure least squares over y (no inequality can bind, or nothing to choose)
            y = _lstsq(Ce, de)
            tol, ok = 0.0, True
        else:
            P = np.zeros((r + mi, r + mi))
            # a tiny Tikhonov term on y keeps the interior-point iterates bounded when the optimal face is
            # unbounded; the polish below solves the unregularised problem exactly
            P[:r, :r] = 2.0 * Ce.T @ Ce + IPM_REGULARIZATION * np.eye(r)
            P[r:, r:] = 2.0 * np.eye(mi)
            q = np.zeros(r + mi)
            q[:r] = -2.0 * Ce.T @ de
            z, tol = _qp(P, q, np.array(G_rows), np.array(h_rows))
            y, ok = z[:r], False
            for delta in (1e-9, 1e-7, 1e-5, 1e-3):
                y_pol, ok = _polish(z[:r], Gh, loh, hih, Ce, de, Ci, lci, uci, delta)
                if ok:
                    y = y_pol
                    break
        x = xp + B @ y
        tols.append(tol)
        certified.append(bool(ok))
        res = A @ x
        v = res - np.clip(res, lb, ub)
        norms.append(float(v @ v))
        # constraints for the lower levels
        # violated inequality rows keep their exact value (strict form a x = bound + v); the others a box
        pinned = is_eq | (np.abs(v) > PINNED_VIOLATION * (1.0 + np.abs(np.clip(res, lb, ub))))
        eq_rows = np.vstack([eq_rows, A[pinned]])
        ineq_a = np.vstack([ineq_a, A[~pinned]])
        ineq_lo = np.concatenate([ineq_lo, lb[~pinned] + np.minimum(v[~pinned], 0.0)])
        ineq_hi = np.concatenate([ineq_hi, ub[~pinned] + np.maximum(v[~pinned], 0.0)])
    # the last x must still achieve every level's optimum: otherwise a constraint was lost on the way
    final = []
    for level in h['levels']:
        res = level['A'] @ x
        v = res - np.clip(res, level['lb'], level['ub'])
        final.append(float(v @ v))
    k = lex_compare(final, norms)
    if k is not None:
        certified = [c and j < k for j, c in enumerate(certified)]
    return dict(norms=norms, x=x, tolerances=tols, certified=certified)


def lex_compare(a, b, tol=1e-8):
    """First level k where |a_k - b_k| > tol * (1 + max(|a_k|, |b_k|)); None when all agree."""
    for k, (u, v) in enumerate(zip(a, b)):
        if abs(u - v) > tol * (1.0 + max(abs(u), abs(v))):
            return k
    return None
