/*
 * lower.c — lowering a network: M, C, K at the ports -> state space and modes
 * (docs/networks.md "Compilation").  The result is the plain data of
 * runtime/network.h, which the runtime evaluates (runtime/network.c).
 *
 * Input is an rq_net_spec (elaborate.c, or a unit test).  With b the port
 * DOFs and i the internal ones:
 *
 *  1. Internal coordinates.  M_ii is split, per connected block, into its
 *     range (massive coordinates m) and null space; the null space is split
 *     by C into damped coordinates d and spring-only coordinates s.  Blocks
 *     that are positive definite keep the node DOFs as coordinates; only a
 *     singular block (two massless nodes joined by an inerter, a chain of
 *     massless dampers) is rotated by its eigenvectors.  So q = P^T x_i with
 *     P orthogonal, usually a permutation.
 *  2. Condensation.  The s coordinates carry no inertia or damping, so
 *     K_ss q_s + K_s* (q_m, q_d, x_b) = 0 gives them statically (Guyan
 *     condensation, exact here because nothing else acts on them).  K_ss
 *     singular means a massless part held by nothing: an error.
 *  3. State space.  x = [q_m; v_m; q_d], u = [x_b; v_b; a_b]:
 *       q_d' = -C_dd^-1 (K'_dm q_m + C_dm v_m + K'_dd q_d + K'_db x_b + C_db v_b)
 *       v_m' = -M_mm^-1 (K'_mm q_m + C_mm v_m + K'_md q_d + C_md q_d'
 *                        + K'_mb x_b + C_mb v_b + M_mb a_b)
 *     with K' the Schur complement after condensing s.  Displacement,
 *     velocity and acceleration of every DOF are then linear maps of [x; u];
 *     port forces follow from the original rows of M, C, K at the ports, and
 *     declared outputs are rows of those maps.  Acceleration inputs that no
 *     row uses are dropped.
 *  4. Modes: eigenvalues of A (dgeev); rigid-body modes: null space of the
 *     condensed static stiffness (Jacobi-scaled SVD).
 *
 * The frequency-domain path (runtime/network.c) never forms the state
 * space; the unit tests check that both agree.
 */
#include "net.h"

#include <errno.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"

#define RQ_PI 3.14159265358979323846


/* ---- small helpers ------------------------------------------------------------ */

/* Allocation count of at least one element. */
static size_t one(size_t k) { return k ? k : 1; }

static char *xprintf2(const char *a, const char *sep, const char *b)
{
    size_t na = strlen(a), ns = strlen(sep), nb = strlen(b);
    char *d = rq_malloc(na + ns + nb + 1);
    if (!d) return NULL;
    memcpy(d, a, na);
    memcpy(d + na, sep, ns);
    memcpy(d + na + ns, b, nb + 1);
    return d;
}

/* A pool of temporaries freed together (one `fail:` path for lowering). */
typedef struct pool {
    void **p;
    size_t n, cap;
    int oom;
} pool;

static void *pany(pool *pl, size_t bytes)
{
    if (pl->oom) return NULL;
    if (pl->n == pl->cap) {
        size_t cap = pl->cap ? 2 * pl->cap : 64;
        void **np = rq_realloc(pl->p, cap * sizeof *np);
        if (!np) {
            pl->oom = 1;
            return NULL;
        }
        pl->p = np;
        pl->cap = cap;
    }
    void *v = rq_calloc(1, bytes ? bytes : 1);
    if (!v) pl->oom = 1;
    else pl->p[pl->n++] = v;
    return v;
}

static double *pz(pool *pl, size_t r, size_t c)
{
    if (c && r > ((size_t)-1) / sizeof(double) / c) {
        pl->oom = 1;
        return NULL;
    }
    return pany(pl, r * c * sizeof(double));
}

/* Free one temporary early (the lowering of a large network holds a few n²
 * matrices at a time, not all of them); NULL is a no-op. */
static void pdrop(pool *pl, void *v)
{
    if (!v) return;
    for (size_t i = pl->n; i-- > 0;)
        if (pl->p[i] == v) {
            rq_free(v);
            pl->p[i] = pl->p[--pl->n];
            return;
        }
}

/* Hand a temporary over to the caller, who then frees it. */
static void *pdetach(pool *pl, void *v)
{
    for (size_t i = pl->n; i-- > 0;)
        if (pl->p[i] == v) {
            pl->p[i] = pl->p[--pl->n];
            return v;
        }
    return NULL;
}

static void pool_free(pool *pl)
{
    for (size_t i = 0; i < pl->n; i++) rq_free(pl->p[i]);
    rq_free(pl->p);
    memset(pl, 0, sizeof *pl);
}

/* Sub-matrix X[ri, ci] (ld of X is ldx) into a new r-by-c matrix. */
static double *sub(pool *pl, const double *X, size_t ldx, const size_t *ri, size_t nr,
                   const size_t *ci, size_t nc)
{
    double *S = pz(pl, nr, nc);
    if (!S) return NULL;
    for (size_t j = 0; j < nc; j++)
        for (size_t i = 0; i < nr; i++) RQ_IJ(S, nr, i, j) = RQ_IJ(X, ldx, ri[i], ci[j]);
    return S;
}

static double maxabs(const double *X, size_t r, size_t c, size_t ld)
{
    double m = 0.0;
    for (size_t j = 0; j < c; j++)
        for (size_t i = 0; i < r; i++) {
            double v = fabs(RQ_IJ(X, ld, i, j));
            if (v > m) m = v;
        }
    return m;
}

/* ---- step 1: split a symmetric PSD matrix into range and null space ------------------ */

static size_t uf_find(size_t *parent, size_t i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

/*
 * S (n-by-n symmetric PSD, ld n) -> orthogonal P (n-by-n) whose first *npos
 * columns span range(S), the rest null(S).  Entries |S_jk| <= tol count as
 * zero when finding blocks; eigenvalues <= RQ_NET_MASS_REL * (the block's
 * largest) count as zero (dsyev).  A definite block keeps unit vectors (the
 * DOFs themselves); a singular one is rotated by its eigenvectors.
 * Returns RQ_LOWER_MASS when S has a clearly negative eigenvalue (the caller
 * maps it to its own reason) and *bad receives a DOF of that block.
 */
static rq_lower_why split_psd(pool *pl, const double *S, size_t n, double tol, double *P,
                              size_t *npos, size_t *bad, rq_la_err *la)
{
    *npos = 0;
    if (n == 0) return RQ_LOWER_OK;
    size_t *parent = pany(pl, n * sizeof *parent);
    size_t *members = pany(pl, n * sizeof *members);
    double *posv = pz(pl, n, n), *nullv = pz(pl, n, n);
    if (pl->oom) return RQ_LOWER_NOMEM;
    for (size_t i = 0; i < n; i++) parent[i] = i;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < j; i++)
            if (fabs(RQ_IJ(S, n, i, j)) > tol || fabs(RQ_IJ(S, n, j, i)) > tol) {
                size_t a = uf_find(parent, i), b = uf_find(parent, j);
                if (a != b) parent[a < b ? b : a] = a < b ? a : b;
            }
    size_t np = 0, nn = 0;
    for (size_t root = 0; root < n; root++) {
        if (uf_find(parent, root) != root) continue;
        size_t c = 0;
        for (size_t i = root; i < n; i++)
            if (uf_find(parent, i) == root) members[c++] = i;
        if (c == 1) {
            double *col = RQ_IJ(S, n, root, root) > tol ? &RQ_IJ(posv, n, 0, np++)
                                                          : &RQ_IJ(nullv, n, 0, nn++);
            if (RQ_IJ(S, n, root, root) < -tol) {
                *bad = root;
                return RQ_LOWER_MASS;
            }
            col[root] = 1.0;
            continue;
        }
        double *B = sub(pl, S, n, members, c, members, c);
        double *w = pz(pl, c, 1);
        if (pl->oom) return RQ_LOWER_NOMEM;
        rq_la_err e = rq_la_syev(c, B, c, w);
        if (e != RQ_LA_OK) {
            *la = e;
            return e == RQ_LA_NOMEM ? RQ_LOWER_NOMEM : RQ_LOWER_NUMERIC;
        }
        double wmax = fabs(w[c - 1]) > fabs(w[0]) ? fabs(w[c - 1]) : fabs(w[0]);
        if (w[0] < -1e-9 * wmax) {
            *bad = members[0];
            return RQ_LOWER_MASS;
        }
        if (w[0] > RQ_NET_MASS_REL * wmax) { /* definite: keep the DOFs themselves */
            for (size_t k = 0; k < c; k++) RQ_IJ(posv, n, members[k], np++) = 1.0;
            continue;
        }
        for (size_t k = 0; k < c; k++) {
            int pos = w[k] > RQ_NET_MASS_REL * wmax;
            size_t col = pos ? np++ : nn++;
            double *dst = pos ? posv : nullv;
            for (size_t r = 0; r < c; r++) RQ_IJ(dst, n, members[r], col) = RQ_IJ(B, c, r, k);
        }
    }
    memcpy(P, posv, np * n * sizeof *P);
    memcpy(P + np * n, nullv, nn * n * sizeof *P);
    pdrop(pl, posv);
    pdrop(pl, nullv);
    *npos = np;
    return RQ_LOWER_OK;
}

/* ---- step 3 helpers: rows over w = [x; u] --------------------------------------------- */

/*
 * d/dt of the row r = [r_x | r_u] over w: [r_x A | r_x B + shift(r_u)], with
 * shift moving displacement-input weights to velocity inputs and velocity to
 * acceleration.  Returns -1 when r uses an acceleration input (a jerk would
 * be needed), which the construction never produces.
 */
static int deriv_row(const double *r, size_t ldr, size_t nx, size_t nb, const double *A,
                     const double *B, double *out, size_t ldo)
{
    size_t nu = 3 * nb;
    for (size_t k = 0; k < nb; k++)
        if (RQ_IJ(r, ldr, 0, nx + 2 * nb + k) != 0.0) return -1;
    for (size_t j = 0; j < nx; j++) {
        double v = 0.0;
        for (size_t k = 0; k < nx; k++) v += RQ_IJ(r, ldr, 0, k) * RQ_IJ(A, nx, k, j);
        RQ_IJ(out, ldo, 0, j) = v;
    }
    for (size_t j = 0; j < nu; j++) {
        double v = 0.0;
        for (size_t k = 0; k < nx; k++) v += RQ_IJ(r, ldr, 0, k) * RQ_IJ(B, nx, k, j);
        if (j >= nb) v += RQ_IJ(r, ldr, 0, nx + j - nb);
        RQ_IJ(out, ldo, 0, nx + j) = v;
    }
    return 0;
}

/* Solve with an LU, mapping failure to a reason. */
static rq_lower_why lu_or(rq_lu *lu, size_t n, const double *A, rq_la_err *la, double minrc)
{
    rq_la_err e = rq_lu_factor(lu, n, A, n);
    *la = e;
    if (e == RQ_LA_NOMEM) return RQ_LOWER_NOMEM;
    if (e == RQ_LA_BADARG) return RQ_LOWER_NUMERIC;
    if (e == RQ_LA_SINGULAR || lu->rcond < minrc) return RQ_LOWER_UNHELD;
    return RQ_LOWER_OK;
}

/* Pick the DOFs (internal indices via Q, n-by-k) where the null vector of
 * the k-by-k matrix S is large; for "not held" messages. */
static void blame(pool *pl, const double *S, size_t k, const double *Q, size_t n,
                  const size_t *iidx, rq_lower_fail *fail)
{
    fail->ndofs = 0;
    if (k == 0) return;
    double *G = pz(pl, k, k), *w = pz(pl, k, 1), *x = pz(pl, n, 1);
    if (pl->oom) return;
    rq_la_gemm('T', 'N', k, k, k, 1.0, S, k, S, k, 0.0, G, k);
    if (rq_la_syev(k, G, k, w) != RQ_LA_OK) return;
    rq_la_gemm('N', 'N', n, 1, k, 1.0, Q, n, G, k, 0.0, x, n); /* first eigvec: smallest */
    double mx = maxabs(x, n, 1, n);
    for (int pass = 0; pass < RQ_LOWER_MAX_DOFS; pass++) {
        size_t best = n;
        double bv = 0.3 * mx;
        for (size_t i = 0; i < n; i++)
            if (fabs(x[i]) >= bv && fabs(x[i]) > 0.0) {
                bv = fabs(x[i]);
                best = i;
            }
        if (best == n) break;
        fail->dofs[fail->ndofs++] = iidx[best];
        x[best] = 0.0;
    }
}

/* ---- lowering ------------------------------------------------------------------------ */

/* The lowering of one network, phase by phase (the file comment's steps).
 * Every temporary lives in the pool and is freed at once; a phase returns
 * RQ_LOWER_OK or why it failed (la and fail say more). */
typedef struct lw {
    rq_network *net;
    rq_lower_fail *fail;
    pool pl;
    rq_la_err la;
    rq_lu Lm, Ld, Ls;       /* M_mm, C_dd, K_ss */
    size_t n, nb, ni;       /* DOFs, ports, internal */
    size_t nm, nd, ns, nr;  /* massive, damped, spring-only coordinates; nr = nm + nd */
    size_t nx, nu, nw, ny;  /* states, inputs (x_b, v_b, a_b), nx + nu, outputs */
    double *Mii, *Cii, *Kii, *P;         /* internal blocks; q = P^T x_i (ni-by-ni) */
    size_t *perm;                        /* P a permutation: column k is e_perm[k]; else NULL */
    double *Mqq, *Cqq, *Kqq, *Mqb, *Cqb, *Kqb; /* P^T X_ii P and P^T X_ib */
    double *Rq, *Rb, *Krr, *Krb;         /* condensation of s; K' over (m, d) */
    double *A, *B, *Dx, *Du, *Vx, *Vu;   /* state space; q_d' and v_m' rows */
    double *Gq[3], *Gi[3], *Gb[3];       /* displacement/velocity/acceleration maps */
    double *Y;                           /* outputs over [x; u] (ny-by-nw) */
} lw;

static rq_lower_why solve_why(rq_la_err la) { return la == RQ_LA_NOMEM ? RQ_LOWER_NOMEM : RQ_LOWER_NUMERIC; }

/* The permutation that P (n-by-n) is, column k = e_perm[k], or NULL when
 * it is not one (a rotated singular block).  Products with a permutation
 * are then gathers: the same numbers as the gemms, without their O(n³). */
static size_t *find_perm(pool *pl, const double *P, size_t n)
{
    size_t *perm = pany(pl, one(n) * sizeof *perm);
    unsigned char *seen = pany(pl, one(n));
    if (!perm || !seen) return NULL;
    for (size_t k = 0; k < n; k++) {
        size_t hit = n;
        for (size_t i = 0; i < n; i++) {
            double v = RQ_IJ(P, n, i, k);
            if (v == 0.0) continue;
            if (v != 1.0 || hit != n || seen[i]) {
                hit = n + 1;
                break;
            }
            hit = i;
        }
        if (hit >= n) {
            pdrop(pl, perm);
            pdrop(pl, seen);
            return NULL;
        }
        perm[k] = hit;
        seen[hit] = 1;
    }
    pdrop(pl, seen);
    return perm;
}

/* Step 1: the coordinates q = P^T x_i: massive (range of M_ii), damped
 * (range of C on the null space of M), spring-only (the rest). */
static rq_lower_why coordinates(lw *w)
{
    const size_t n = w->n, ni = w->ni;
    const size_t *alli = w->net->iidx;
    pool *pl = &w->pl;
    w->Mii = sub(pl, w->net->M, n, alli, ni, alli, ni);
    w->Cii = sub(pl, w->net->C, n, alli, ni, alli, ni);
    w->Kii = sub(pl, w->net->K, n, alli, ni, alli, ni);
    double *P1 = pz(pl, ni, ni), *P = w->P = pz(pl, ni, ni);
    if (pl->oom) return RQ_LOWER_NOMEM;
    size_t nm = 0, nd = 0, bad = 0;
    rq_lower_why why = split_psd(pl, w->Mii, ni, RQ_NET_MASS_REL * maxabs(w->net->M, n, n, n), P1, &nm, &bad, &w->la);
    if (why == RQ_LOWER_MASS) {
        w->fail->ndofs = 1;
        w->fail->dofs[0] = alli[bad];
    }
    if (why) return why;
    size_t nN = ni - nm;
    double *QN = P1 + nm * ni; /* ni-by-nN */
    double *T = pz(pl, ni, nN), *CN = pz(pl, nN, nN), *P2 = pz(pl, nN, nN);
    if (pl->oom) return RQ_LOWER_NOMEM;
    rq_la_gemm('N', 'N', ni, nN, ni, 1.0, w->Cii, ni, QN, ni, 0.0, T, ni);
    rq_la_gemm('T', 'N', nN, nN, ni, 1.0, QN, ni, T, ni, 0.0, CN, nN);
    why = split_psd(pl, CN, nN, RQ_NET_MASS_REL * maxabs(w->net->C, n, n, n), P2, &nd, &bad, &w->la);
    if (why == RQ_LOWER_MASS) {
        why = RQ_LOWER_DAMPING;
        w->fail->ndofs = 0;
    }
    if (why) return why;
    memcpy(P, P1, nm * ni * sizeof *P);
    rq_la_gemm('N', 'N', ni, nN, nN, 1.0, QN, ni, P2, nN, 0.0, P + nm * ni, ni);
    pdrop(pl, P1);
    pdrop(pl, T);
    pdrop(pl, CN);
    pdrop(pl, P2);
    w->perm = find_perm(pl, P, ni);
    if (pl->oom) return RQ_LOWER_NOMEM;
    w->nm = nm;
    w->nd = nd;
    w->ns = nN - nd;
    w->nr = nm + nd;
    w->nx = 2 * nm + nd;
    w->nu = 3 * w->nb;
    w->nw = w->nx + w->nu;
    return RQ_LOWER_OK;
}

/* The blocks in the q coordinates: Xqq = P^T X_ii P, Xqb = P^T X_ib. */
static rq_lower_why transform(lw *w)
{
    const size_t n = w->n, nb = w->nb, ni = w->ni;
    const size_t *allb = w->net->bidx, *alli = w->net->iidx;
    pool *pl = &w->pl;
    const double *P = w->P;
    double *Mqq = w->Mqq = pz(pl, ni, ni), *Cqq = w->Cqq = pz(pl, ni, ni), *Kqq = w->Kqq = pz(pl, ni, ni);
    double *Mqb = w->Mqb = pz(pl, ni, nb), *Cqb = w->Cqb = pz(pl, ni, nb), *Kqb = w->Kqb = pz(pl, ni, nb);
    double *T = w->perm ? NULL : pz(pl, ni, ni);
    double *Mib = sub(pl, w->net->M, n, alli, ni, allb, nb);
    double *Cib = sub(pl, w->net->C, n, alli, ni, allb, nb);
    double *Kib = sub(pl, w->net->K, n, alli, ni, allb, nb);
    if (pl->oom) return RQ_LOWER_NOMEM;
    const double *Xii[3] = {w->Mii, w->Cii, w->Kii}, *Xib[3] = {Mib, Cib, Kib};
    double *Xqq[3] = {Mqq, Cqq, Kqq}, *Xqb[3] = {Mqb, Cqb, Kqb};
    const size_t *perm = w->perm;
    for (int k = 0; k < 3; k++) {
        if (perm) { /* (P^T X P)_ij = X_perm[i],perm[j] */
            for (size_t j = 0; j < ni; j++)
                for (size_t i = 0; i < ni; i++) RQ_IJ(Xqq[k], ni, i, j) = RQ_IJ(Xii[k], ni, perm[i], perm[j]);
            for (size_t j = 0; j < nb; j++)
                for (size_t i = 0; i < ni; i++) RQ_IJ(Xqb[k], ni, i, j) = RQ_IJ(Xib[k], ni, perm[i], j);
        } else {
            rq_la_gemm('N', 'N', ni, ni, ni, 1.0, Xii[k], ni, P, ni, 0.0, T, ni);
            rq_la_gemm('T', 'N', ni, ni, ni, 1.0, P, ni, T, ni, 0.0, Xqq[k], ni);
            rq_la_gemm('T', 'N', ni, nb, ni, 1.0, P, ni, Xib[k], ni, 0.0, Xqb[k], ni);
        }
    }
    pdrop(pl, T);
    pdrop(pl, Mib);
    pdrop(pl, Cib);
    pdrop(pl, Kib);
    pdrop(pl, w->Mii);
    pdrop(pl, w->Cii);
    pdrop(pl, w->Kii);
    w->Mii = w->Cii = w->Kii = NULL;
    return RQ_LOWER_OK;
}

/* Step 2: condense s.  Rq = -K_ss^-1 K_s,(m,d), Rb = -K_ss^-1 K_sb, then
 * K' over rows r = (m, d): Krr = Kqq[r,r] + Kqq[r,s] Rq, Krb = Kqb[r,:] +
 * Kqq[r,s] Rb. */
static rq_lower_why condense(lw *w)
{
    const size_t nb = w->nb, ni = w->ni, ns = w->ns, nr = w->nr;
    pool *pl = &w->pl;
    const double *Kqq = w->Kqq, *Kqb = w->Kqb;
    double *Rq = w->Rq = pz(pl, ns, nr), *Rb = w->Rb = pz(pl, ns, nb);
    double *Kss = pz(pl, ns, ns);
    if (pl->oom) return RQ_LOWER_NOMEM;
    for (size_t j = 0; j < ns; j++)
        for (size_t i = 0; i < ns; i++) RQ_IJ(Kss, ns, i, j) = RQ_IJ(Kqq, ni, nr + i, nr + j);
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < ns; i++) RQ_IJ(Rq, ns, i, j) = -RQ_IJ(Kqq, ni, nr + i, j);
    for (size_t j = 0; j < nb; j++)
        for (size_t i = 0; i < ns; i++) RQ_IJ(Rb, ns, i, j) = -RQ_IJ(Kqb, ni, nr + i, j);
    if (ns) {
        rq_lower_why why = lu_or(&w->Ls, ns, Kss, &w->la, RQ_LA_RCOND_MIN);
        if (why == RQ_LOWER_UNHELD) blame(pl, Kss, ns, w->P + nr * ni, ni, w->net->iidx, w->fail);
        if (why) return why;
        if ((w->la = rq_lu_solve(&w->Ls, 0, nr, Rq, ns)) || (w->la = rq_lu_solve(&w->Ls, 0, nb, Rb, ns)))
            return solve_why(w->la);
    }
    double *Krr = w->Krr = pz(pl, nr, nr), *Krb = w->Krb = pz(pl, nr, nb);
    if (pl->oom) return RQ_LOWER_NOMEM;
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < nr; i++) RQ_IJ(Krr, nr, i, j) = RQ_IJ(Kqq, ni, i, j);
    for (size_t j = 0; j < nb; j++)
        for (size_t i = 0; i < nr; i++) RQ_IJ(Krb, nr, i, j) = RQ_IJ(Kqb, ni, i, j);
    if (ns) {
        rq_la_gemm('N', 'N', nr, nr, ns, 1.0, Kqq + nr * ni, ni, Rq, ns, 1.0, Krr, nr);
        rq_la_gemm('N', 'N', nr, nb, ns, 1.0, Kqq + nr * ni, ni, Rb, ns, 1.0, Krb, nr);
    }
    pdrop(pl, Kss);
    pdrop(pl, w->Kqq);
    w->Kqq = NULL;
    return RQ_LOWER_OK;
}

/* Step 3a: the damped rows q_d' = -C_dd^-1 (...) as Dx x + Du u. */
static rq_lower_why damped_rows(lw *w)
{
    const size_t nb = w->nb, ni = w->ni, nm = w->nm, nd = w->nd, nr = w->nr, nx = w->nx, nu = w->nu;
    const double *Krr = w->Krr, *Krb = w->Krb, *Cqq = w->Cqq, *Cqb = w->Cqb;
    double *Dx = w->Dx, *Du = w->Du;
    double *Cdd = pz(&w->pl, nd, nd);
    if (w->pl.oom) return RQ_LOWER_NOMEM;
    for (size_t j = 0; j < nd; j++)
        for (size_t i = 0; i < nd; i++) RQ_IJ(Cdd, nd, i, j) = RQ_IJ(Cqq, ni, nm + i, nm + j);
    rq_lower_why why = lu_or(&w->Ld, nd, Cdd, &w->la, RQ_LA_RCOND_MIN);
    pdrop(&w->pl, Cdd);
    if (why == RQ_LOWER_UNHELD) why = RQ_LOWER_DAMPING;
    if (why) return why;
    for (size_t i = 0; i < nd; i++) {
        size_t q = nm + i;
        for (size_t j = 0; j < nm; j++) {
            RQ_IJ(Dx, nd, i, j) = -RQ_IJ(Krr, nr, q, j);
            RQ_IJ(Dx, nd, i, nm + j) = -RQ_IJ(Cqq, ni, q, j);
        }
        for (size_t j = 0; j < nd; j++) RQ_IJ(Dx, nd, i, 2 * nm + j) = -RQ_IJ(Krr, nr, q, nm + j);
        for (size_t j = 0; j < nb; j++) {
            RQ_IJ(Du, nd, i, j) = -RQ_IJ(Krb, nr, q, j);
            RQ_IJ(Du, nd, i, nb + j) = -RQ_IJ(Cqb, ni, q, j);
        }
    }
    if ((w->la = rq_lu_solve(&w->Ld, 0, nx, Dx, nd)) || (w->la = rq_lu_solve(&w->Ld, 0, nu, Du, nd)))
        return solve_why(w->la);
    return RQ_LOWER_OK;
}

/* Step 3b: the massive rows v_m' = -M_mm^-1 (...) as Vx x + Vu u. */
static rq_lower_why massive_rows(lw *w)
{
    const size_t nb = w->nb, ni = w->ni, nm = w->nm, nd = w->nd, nr = w->nr, nx = w->nx, nu = w->nu;
    const double *Krr = w->Krr, *Krb = w->Krb, *Cqq = w->Cqq, *Cqb = w->Cqb, *Mqq = w->Mqq, *Mqb = w->Mqb;
    double *Vx = w->Vx, *Vu = w->Vu;
    double *Mmm = pz(&w->pl, nm, nm);
    if (w->pl.oom) return RQ_LOWER_NOMEM;
    for (size_t j = 0; j < nm; j++)
        for (size_t i = 0; i < nm; i++) RQ_IJ(Mmm, nm, i, j) = RQ_IJ(Mqq, ni, i, j);
    rq_lower_why why = lu_or(&w->Lm, nm, Mmm, &w->la, RQ_LA_RCOND_MIN);
    pdrop(&w->pl, Mmm);
    pdrop(&w->pl, w->Mqq);
    w->Mqq = NULL;
    if (why == RQ_LOWER_UNHELD) why = RQ_LOWER_MASS;
    if (why) return why;
    for (size_t i = 0; i < nm; i++) {
        for (size_t j = 0; j < nm; j++) {
            RQ_IJ(Vx, nm, i, j) = -RQ_IJ(Krr, nr, i, j);
            RQ_IJ(Vx, nm, i, nm + j) = -RQ_IJ(Cqq, ni, i, j);
        }
        for (size_t j = 0; j < nd; j++) RQ_IJ(Vx, nm, i, 2 * nm + j) = -RQ_IJ(Krr, nr, i, nm + j);
        for (size_t j = 0; j < nb; j++) {
            RQ_IJ(Vu, nm, i, j) = -RQ_IJ(Krb, nr, i, j);
            RQ_IJ(Vu, nm, i, nb + j) = -RQ_IJ(Cqb, ni, i, j);
            RQ_IJ(Vu, nm, i, 2 * nb + j) = -RQ_IJ(Mqb, ni, i, j);
        }
    }
    if (nd) { /* - C_md q_d' */
        rq_la_gemm('N', 'N', nm, nx, nd, -1.0, Cqq + nm * ni, ni, w->Dx, nd, 1.0, Vx, nm);
        rq_la_gemm('N', 'N', nm, nu, nd, -1.0, Cqq + nm * ni, ni, w->Du, nd, 1.0, Vu, nm);
    }
    if ((w->la = rq_lu_solve(&w->Lm, 0, nx, Vx, nm)) || (w->la = rq_lu_solve(&w->Lm, 0, nu, Vu, nm)))
        return solve_why(w->la);
    return RQ_LOWER_OK;
}

/* Step 3: x = [q_m; v_m; q_d], u = [x_b; v_b; a_b]; A and B from the rows. */
static rq_lower_why state_space(lw *w)
{
    const size_t nm = w->nm, nd = w->nd, nx = w->nx, nu = w->nu;
    pool *pl = &w->pl;
    double *A = w->A = pz(pl, nx, nx), *B = w->B = pz(pl, nx, nu);
    w->Dx = pz(pl, nd, nx);
    w->Du = pz(pl, nd, nu);
    w->Vx = pz(pl, nm, nx);
    w->Vu = pz(pl, nm, nu);
    if (pl->oom) return RQ_LOWER_NOMEM;
    rq_lower_why why;
    if (nd && (why = damped_rows(w)) != RQ_LOWER_OK) return why;
    if (nm && (why = massive_rows(w)) != RQ_LOWER_OK) return why;
    const double *Vx = w->Vx, *Vu = w->Vu, *Dx = w->Dx, *Du = w->Du;
    for (size_t i = 0; i < nm; i++) RQ_IJ(A, nx, i, nm + i) = 1.0;
    for (size_t j = 0; j < nx; j++) {
        for (size_t i = 0; i < nm; i++) RQ_IJ(A, nx, nm + i, j) = RQ_IJ(Vx, nm, i, j);
        for (size_t i = 0; i < nd; i++) RQ_IJ(A, nx, 2 * nm + i, j) = RQ_IJ(Dx, nd, i, j);
    }
    for (size_t j = 0; j < nu; j++) {
        for (size_t i = 0; i < nm; i++) RQ_IJ(B, nx, nm + i, j) = RQ_IJ(Vu, nm, i, j);
        for (size_t i = 0; i < nd; i++) RQ_IJ(B, nx, 2 * nm + i, j) = RQ_IJ(Du, nd, i, j);
    }
    return RQ_LOWER_OK;
}

/* Displacement, velocity and acceleration of every DOF as maps of [x; u]:
 * Gq[r] for the q coordinates (ni-by-nw), Gb[r] for the ports, Gi[r] for
 * the internal DOFs (P Gq; with P a permutation, Gq itself read through
 * perm: row perm^-1[k] is internal DOF k). */
static rq_lower_why kinematics(lw *w)
{
    const size_t nb = w->nb, ni = w->ni, nm = w->nm, nd = w->nd, ns = w->ns, nr = w->nr;
    const size_t nx = w->nx, nu = w->nu, nw = w->nw;
    pool *pl = &w->pl;
    double **Gq = w->Gq, **Gb = w->Gb;
    for (int r = 0; r < 3; r++) {
        Gq[r] = pz(pl, ni, nw);
        Gb[r] = pz(pl, nb, nw);
    }
    if (pl->oom) return RQ_LOWER_NOMEM;
    for (size_t k = 0; k < nb; k++)
        for (int r = 0; r < 3; r++) RQ_IJ(Gb[r], nb, k, nx + (size_t)r * nb + k) = 1.0;
    for (size_t k = 0; k < nm; k++) {
        RQ_IJ(Gq[0], ni, k, k) = 1.0;
        RQ_IJ(Gq[1], ni, k, nm + k) = 1.0;
        for (size_t j = 0; j < nx; j++) RQ_IJ(Gq[2], ni, k, j) = RQ_IJ(w->Vx, nm, k, j);
        for (size_t j = 0; j < nu; j++) RQ_IJ(Gq[2], ni, k, nx + j) = RQ_IJ(w->Vu, nm, k, j);
    }
    for (size_t k = 0; k < nd; k++) {
        size_t q = nm + k;
        RQ_IJ(Gq[0], ni, q, 2 * nm + k) = 1.0;
        for (size_t j = 0; j < nx; j++) RQ_IJ(Gq[1], ni, q, j) = RQ_IJ(w->Dx, nd, k, j);
        for (size_t j = 0; j < nu; j++) RQ_IJ(Gq[1], ni, q, nx + j) = RQ_IJ(w->Du, nd, k, j);
        if (deriv_row(&RQ_IJ(Gq[1], ni, q, 0), ni, nx, nb, w->A, w->B, &RQ_IJ(Gq[2], ni, q, 0), ni))
            return RQ_LOWER_NUMERIC;
    }
    if (ns)
        for (int r = 0; r < 3; r++) {
            /* q_s = Rq q_(m,d) + Rb x_b, order by order */
            rq_la_gemm('N', 'N', ns, nw, nr, 1.0, w->Rq, ns, Gq[r], ni, 0.0, Gq[r] + nr, ni);
            rq_la_gemm('N', 'N', ns, nw, nb, 1.0, w->Rb, ns, Gb[r], nb, 1.0, Gq[r] + nr, ni);
        }
    pdrop(pl, w->Vx);
    pdrop(pl, w->Dx);
    w->Vx = w->Dx = NULL;
    for (int r = 0; r < 3; r++) {
        if (w->perm) {
            w->Gi[r] = Gq[r];
            continue;
        }
        w->Gi[r] = pz(pl, ni, nw);
        if (pl->oom) return RQ_LOWER_NOMEM;
        rq_la_gemm('N', 'N', ni, nw, ni, 1.0, w->P, ni, Gq[r], ni, 0.0, w->Gi[r], ni);
        pdrop(pl, Gq[r]);
        Gq[r] = NULL;
    }
    return RQ_LOWER_OK;
}

/* The map of order r of every DOF, Gx (n-by-nw): port rows from Gb[r],
 * internal rows from Gi[r]. */
static void dof_map(const lw *w, int r, double *Gx)
{
    const size_t n = w->n, nb = w->nb, ni = w->ni, nw = w->nw;
    const size_t *allb = w->net->bidx, *alli = w->net->iidx, *perm = w->perm;
    for (size_t j = 0; j < nw; j++) {
        for (size_t k = 0; k < nb; k++) RQ_IJ(Gx, n, allb[k], j) = RQ_IJ(w->Gb[r], nb, k, j);
        for (size_t k = 0; k < ni; k++) RQ_IJ(Gx, n, alli[perm ? perm[k] : k], j) = RQ_IJ(w->Gi[r], ni, k, j);
    }
}

/* The port forces F_b = M_b: acc + C_b: vel + K_b: disp and the declared
 * outputs as rows of the maps: Y (ny-by-nw). */
static rq_lower_why outputs(lw *w)
{
    const rq_network *net = w->net;
    const size_t n = w->n, nb = w->nb, nw = w->nw, ny = w->ny;
    const size_t *allb = net->bidx;
    pool *pl = &w->pl;
    double *F = pz(pl, nb, nw);
    double *Xb = pz(pl, nb, n);
    double *Y = w->Y = pz(pl, ny, nw);
    double *Gx = pz(pl, n, nw); /* one order at a time */
    if (pl->oom) return RQ_LOWER_NOMEM;
    const double *Xall[3] = {net->K, net->C, net->M};
    for (int r = 0; r < 3; r++) {
        dof_map(w, r, Gx);
        for (size_t j = 0; j < n; j++)
            for (size_t k = 0; k < nb; k++) RQ_IJ(Xb, nb, k, j) = RQ_IJ(Xall[r], n, allb[k], j);
        rq_la_gemm('N', 'N', nb, nw, n, 1.0, Xb, nb, Gx, n, 1.0, F, nb);
        for (size_t o = 0; o < ny; o++)
            if (net->out_q[o] != RQ_Q_FORCE && (int)net->out_q[o] == r)
                for (size_t j = 0; j < nw; j++) RQ_IJ(Y, ny, o, j) = RQ_IJ(Gx, n, net->out_dof[o], j);
    }
    pdrop(pl, Gx);
    for (size_t o = 0; o < ny; o++) {
        size_t d = net->out_dof[o];
        if (net->out_q[o] == RQ_Q_FORCE) {
            size_t k = 0;
            while (k < nb && allb[k] != d) k++;
            for (size_t j = 0; j < nw; j++) RQ_IJ(Y, ny, o, j) = RQ_IJ(F, nb, k, j);
        }
    }
    return RQ_LOWER_OK;
}

/* Copy the state space into the network, keeping the displacement and
 * velocity inputs and the acceleration inputs some row uses. */
static rq_lower_why commit(lw *w)
{
    rq_network *net = w->net;
    const size_t nb = w->nb, nx = w->nx, nu = w->nu, ny = w->ny;
    const double *B = w->B, *Y = w->Y;
    unsigned char *keep = pany(&w->pl, nu);
    if (w->pl.oom) return RQ_LOWER_NOMEM;
    size_t nuk = 0;
    for (size_t j = 0; j < nu; j++) {
        keep[j] = j < 2 * nb;
        for (size_t i = 0; i < nx && !keep[j]; i++) keep[j] = RQ_IJ(B, nx, i, j) != 0.0;
        for (size_t o = 0; o < ny && !keep[j]; o++) keep[j] = RQ_IJ(Y, ny, o, nx + j) != 0.0;
        nuk += keep[j];
    }
    net->nx = nx;
    net->nu = nuk;
    net->A = pdetach(&w->pl, w->A); /* the state matrix is the network's */
    w->A = NULL;
    net->B = rq_calloc(one(nx * nuk), sizeof(double));
    net->Cy = rq_calloc(one(ny * nx), sizeof(double));
    net->Dy = rq_calloc(one(ny * nuk), sizeof(double));
    net->input_name = rq_calloc(nuk ? nuk : 1, sizeof(char *));
    net->in_port = rq_calloc(nuk ? nuk : 1, sizeof(size_t));
    net->in_order = rq_calloc(nuk ? nuk : 1, sizeof(int));
    net->state_name = rq_calloc(nx ? nx : 1, sizeof(char *));
    if (!net->A || !net->B || !net->Cy || !net->Dy || !net->input_name || !net->in_port || !net->in_order ||
        !net->state_name)
        return RQ_LOWER_NOMEM;
    for (size_t j = 0; j < nx; j++)
        for (size_t o = 0; o < ny; o++) RQ_IJ(net->Cy, ny, o, j) = RQ_IJ(Y, ny, o, j);
    static const char *const order_name[3] = {"displacement", "velocity", "acceleration"};
    for (size_t j = 0, c = 0; j < nu; j++) {
        if (!keep[j]) continue;
        for (size_t i = 0; i < nx; i++) RQ_IJ(net->B, nx, i, c) = RQ_IJ(B, nx, i, j);
        for (size_t o = 0; o < ny; o++) RQ_IJ(net->Dy, ny, o, c) = RQ_IJ(Y, ny, o, nx + j);
        net->in_port[c] = j % nb;
        net->in_order[c] = (int)(j / nb);
        net->input_name[c] = xprintf2(net->port_label[j % nb], ".", order_name[j / nb]);
        if (!net->input_name[c]) return RQ_LOWER_NOMEM;
        c++;
    }
    return RQ_LOWER_OK;
}

/* State names: a coordinate that is one DOF is named after it, the others
 * q1, q2, ...; massive ones have a displacement and a velocity state. */
static rq_lower_why state_names(lw *w)
{
    rq_network *net = w->net;
    const size_t ni = w->ni, nm = w->nm, nr = w->nr;
    const size_t *alli = net->iidx;
    for (size_t k = 0; k < nr; k++) {
        long dof = -1;
        int count = 0;
        for (size_t i = 0; i < ni; i++)
            if (RQ_IJ(w->P, ni, i, k) != 0.0) {
                count++;
                if (fabs(RQ_IJ(w->P, ni, i, k)) == 1.0) dof = (long)alli[i];
            }
        char base[64];
        const char *bname;
        char *owned = NULL;
        if (count == 1 && dof >= 0) {
            owned = xprintf2(net->dof_node[dof], *net->dof_comp[dof] ? "." : "", net->dof_comp[dof]);
            if (!owned) return RQ_LOWER_NOMEM;
            bname = owned;
        } else {
            snprintf(base, sizeof base, "q%zu", k + 1);
            bname = base;
        }
        int ok;
        if (k < nm) {
            net->state_name[k] = xprintf2(bname, ".", "displacement");
            net->state_name[nm + k] = xprintf2(bname, ".", "velocity");
            ok = net->state_name[k] && net->state_name[nm + k];
        } else {
            net->state_name[nm + k] = xprintf2(bname, ".", "displacement");
            ok = net->state_name[nm + k] != NULL;
        }
        rq_free(owned);
        if (!ok) return RQ_LOWER_NOMEM;
    }
    return RQ_LOWER_OK;
}

/* |S - S^T| small against |S|: a condensed stiffness without circulatory
 * terms (the condensation leaves rounding in the symmetry). */
static int is_symmetric(const double *S, size_t n)
{
    double tol = 1e-13 * maxabs(S, n, n, n);
    for (size_t j = 0; j < n; j++)
        for (size_t i = j + 1; i < n; i++)
            if (fabs(RQ_IJ(S, n, i, j) - RQ_IJ(S, n, j, i)) > tol) return 0;
    return 1;
}

/* Unit null vectors of the scaled S (n-by-n, destroyed), mapped back by the
 * scaling sc, into *N (n-by-g): the singular values <= RQ_NET_NULL_SV_REL
 * of the largest, by the SVD (any S). */
static rq_lower_why null_svd(lw *w, double *S, const double *sc, double *sv, double **Np, size_t *gp)
{
    const size_t nr = w->nr;
    pool *pl = &w->pl;
    double *Vt = pz(pl, nr, nr), *N = *Np = pz(pl, nr, nr);
    if (pl->oom) return RQ_LOWER_NOMEM;
    if ((w->la = rq_la_svd(nr, nr, S, nr, sv, Vt)) != RQ_LA_OK) return solve_why(w->la);
    size_t g = 0;
    for (size_t k = 0; k < nr; k++) {
        if (sv[k] > RQ_NET_NULL_SV_REL * sv[0] && sv[0] > 0.0) continue;
        double nrm = 0.0;
        for (size_t i = 0; i < nr; i++) {
            double v = sc[i] * RQ_IJ(Vt, nr, k, i);
            RQ_IJ(N, nr, i, g) = v;
            nrm += v * v;
        }
        nrm = sqrt(nrm);
        for (size_t i = 0; i < nr; i++) RQ_IJ(N, nr, i, g) /= nrm;
        g++;
    }
    *gp = g;
    return RQ_LOWER_OK;
}

/* The same for a symmetric S, whose singular values are the magnitudes of
 * its eigenvalues: all eigenvalues first (dsyevr without vectors), then
 * the vectors of only the near-zero ones, which are consecutive in
 * ascending order.  Several times cheaper than the SVD's n-by-n Vt, and
 * the same count g; the null basis may differ by a rotation, which the
 * rank of N^T C N does not see. */
static rq_lower_why null_sym(lw *w, double *S, const double *sc, double **Np, size_t *gp)
{
    const size_t nr = w->nr;
    pool *pl = &w->pl;
    double *S2 = pz(pl, nr, nr), *ev = pz(pl, nr, 1);
    if (pl->oom) return RQ_LOWER_NOMEM;
    memcpy(S2, S, nr * nr * sizeof *S2);
    if ((w->la = rq_la_syevr(nr, S2, nr, 0, 0, ev, NULL, 0)) != RQ_LA_OK) return solve_why(w->la);
    double big = fabs(ev[0]) > fabs(ev[nr - 1]) ? fabs(ev[0]) : fabs(ev[nr - 1]);
    size_t lo = nr, hi = 0;
    for (size_t k = 0; k < nr; k++)
        if (!(fabs(ev[k]) > RQ_NET_NULL_SV_REL * big && big > 0.0)) {
            if (lo == nr) lo = k;
            hi = k;
        }
    pdrop(pl, S2);
    *gp = 0;
    if (lo == nr) return RQ_LOWER_OK;
    size_t g = hi - lo + 1;
    double *N = *Np = pz(pl, nr, g);
    if (pl->oom) return RQ_LOWER_NOMEM;
    if ((w->la = rq_la_syevr(nr, S, nr, lo, hi, ev, N, nr)) != RQ_LA_OK) return solve_why(w->la);
    for (size_t k = 0; k < g; k++) {
        double nrm = 0.0;
        for (size_t i = 0; i < nr; i++) {
            RQ_IJ(N, nr, i, k) *= sc[i];
            nrm += RQ_IJ(N, nr, i, k) * RQ_IJ(N, nr, i, k);
        }
        nrm = sqrt(nrm);
        for (size_t i = 0; i < nr; i++) RQ_IJ(N, nr, i, k) /= nrm;
    }
    *gp = g;
    return RQ_LOWER_OK;
}

/* Step 4: rigid-body modes = nullity g of the condensed static stiffness
 * Krr (Jacobi-scaled so that translations and rotations compare).  Each
 * null vector phi gives one zero pole when damped (phi' C phi > 0: a
 * massless drift or a mass on a damper only) and two when not (a free
 * rigid body: a Jordan pair), so A has 2g - rank(N' C N) zero poles. */
static rq_lower_why rigid_modes(lw *w)
{
    rq_network *net = w->net;
    const size_t ni = w->ni, nr = w->nr;
    pool *pl = &w->pl;
    net->nrigid = 0;
    net->nzero = 0;
    if (!nr) return RQ_LOWER_OK;
    const double *Krr = w->Krr;
    double *S = pz(pl, nr, nr), *sv = pz(pl, nr, 1), *sc = pz(pl, nr, 1);
    if (pl->oom) return RQ_LOWER_NOMEM;
    for (size_t i = 0; i < nr; i++) {
        double d = fabs(RQ_IJ(Krr, nr, i, i));
        sc[i] = d > 0.0 ? 1.0 / sqrt(d) : 1.0;
    }
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < nr; i++) RQ_IJ(S, nr, i, j) = sc[i] * RQ_IJ(Krr, nr, i, j) * sc[j];
    size_t g = 0;
    double *N = NULL;
    rq_lower_why why = is_symmetric(S, nr) ? null_sym(w, S, sc, &N, &g) : null_svd(w, S, sc, sv, &N, &g);
    if (why) return why;
    net->nrigid = g;
    size_t rank = 0;
    if (g) {
        double *Crr = pz(pl, nr, nr), *W = pz(pl, nr, g), *G = pz(pl, g, g), *ev = pz(pl, g, 1);
        if (pl->oom) return RQ_LOWER_NOMEM;
        for (size_t j = 0; j < nr; j++)
            for (size_t i = 0; i < nr; i++) RQ_IJ(Crr, nr, i, j) = RQ_IJ(w->Cqq, ni, i, j);
        rq_la_gemm('N', 'N', nr, g, nr, 1.0, Crr, nr, N, nr, 0.0, W, nr);
        rq_la_gemm('T', 'N', g, g, nr, 1.0, N, nr, W, nr, 0.0, G, g);
        if ((w->la = rq_la_syev(g, G, g, ev)) != RQ_LA_OK) return solve_why(w->la);
        double cref = maxabs(Crr, nr, nr, nr);
        for (size_t k = 0; k < g; k++) rank += ev[k] > RQ_NET_MASS_REL * cref;
    }
    net->nzero = 2 * g - rank;
    if (net->nzero > w->nx) net->nzero = w->nx;
    return RQ_LOWER_OK;
}

static rq_lower_why lower(rq_network *net, rq_lower_fail *fail)
{
    static rq_lower_why (*const phase[])(lw *) = {coordinates, transform,   condense,    state_space, kinematics,
                                                  outputs,     commit,      state_names, rigid_modes};
    lw w;
    memset(&w, 0, sizeof w);
    w.net = net;
    w.fail = fail;
    w.n = net->n;
    w.nb = net->nb;
    w.ni = net->ni;
    w.ny = net->ny;
    rq_lower_why why = RQ_LOWER_OK;
    for (size_t k = 0; k < sizeof phase / sizeof phase[0] && why == RQ_LOWER_OK; k++)
        why = phase[k](&w);
    rq_lu_free(&w.Lm);
    rq_lu_free(&w.Ld);
    rq_lu_free(&w.Ls);
    pool_free(&w.pl);
    fail->why = why;
    fail->la = w.la;
    return why;
}

/* ---- modes ------------------------------------------------------------------------------- */

static int cmp_mode(const void *a, const void *b)
{
    const rq_net_mode *x = a, *y = b;
    return (x->frequency_hz > y->frequency_hz) - (x->frequency_hz < y->frequency_hz);
}

static int cmp_absd(const void *a, const void *b)
{
    double x = fabs(*(const double *)a), y = fabs(*(const double *)b);
    return (x > y) - (x < y);
}

static rq_lower_why compute_modes(rq_network *net, rq_la_err *la)
{
    size_t nx = net->nx;
    net->modes = rq_calloc(nx ? nx : 1, sizeof *net->modes);
    net->real = rq_calloc(nx ? nx : 1, sizeof *net->real);
    double *wr = rq_calloc(nx ? nx : 1, sizeof *wr), *wi = rq_calloc(nx ? nx : 1, sizeof *wi);
    rq_lower_why why = RQ_LOWER_OK;
    if (!net->modes || !net->real || !wr || !wi) {
        why = RQ_LOWER_NOMEM;
        goto out;
    }
    *la = rq_la_eig(nx, net->A, nx, wr, wi);
    if (*la) {
        why = *la == RQ_LA_NOMEM ? RQ_LOWER_NOMEM : RQ_LOWER_NUMERIC;
        goto out;
    }
    /* the nzero poles of least magnitude are the structural zeros (step 4) */
    size_t *ord = rq_malloc((nx ? nx : 1) * sizeof *ord);
    if (!ord) {
        why = RQ_LOWER_NOMEM;
        goto out;
    }
    for (size_t k = 0; k < nx; k++) ord[k] = k;
    for (size_t a = 1; a < nx; a++) /* insertion sort by |lambda|: nx is small */
        for (size_t b = a; b > 0 && hypot(wr[ord[b]], wi[ord[b]]) < hypot(wr[ord[b - 1]], wi[ord[b - 1]]); b--) {
            size_t tmp = ord[b];
            ord[b] = ord[b - 1];
            ord[b - 1] = tmp;
        }
    /* real parts below rounding of the largest pole are zero (no "-1e-17"
     * damping for an undamped mode) */
    double amax = nx ? hypot(wr[ord[nx - 1]], wi[ord[nx - 1]]) : 0.0;
    for (size_t k = 0; k < nx; k++)
        if (wi[k] != 0.0 && fabs(wr[k]) <= 1e-12 * amax) wr[k] = 0.0;
    for (size_t r = 0; r < nx; r++) {
        size_t k = ord[r];
        double a = hypot(wr[k], wi[k]);
        if (r < net->nzero) continue;
        if (a == 0.0) { /* an exact zero the structure did not predict */
            net->nzero++;
            continue;
        }
        if (wi[k] > 0.0) {
            rq_net_mode *m = &net->modes[net->nmodes++];
            m->re = wr[k];
            m->im = wi[k];
            m->frequency_hz = a / (2.0 * RQ_PI);
            m->damping_ratio = -wr[k] / a + 0.0; /* no "-0" for undamped modes */
        } else if (wi[k] == 0.0) {
            net->real[net->nreal++] = wr[k];
        }
    }
    rq_free(ord);
    qsort(net->modes, net->nmodes, sizeof *net->modes, cmp_mode);
    qsort(net->real, net->nreal, sizeof *net->real, cmp_absd);
out:
    rq_free(wr);
    rq_free(wi);
    return why;
}

/* ---- construction ------------------------------------------------------------------------ */

rq_status rq_net_build(const rq_net_spec *sp, rq_network **out, rq_lower_fail *failp)
{
    rq_lower_fail dummy;
    rq_lower_fail *fail = failp ? failp : &dummy;
    memset(fail, 0, sizeof *fail);
    *out = NULL;
    const size_t n = sp->n;
    rq_network *net = rq_calloc(1, sizeof *net);
    if (!net) goto nomem;
    net->is3d = sp->label_comp != 0;
    net->n = n;
    net->name = rq_strdup(sp->name ? sp->name : "network");
    size_t nn = one(n * n);
    net->M = rq_malloc(nn * sizeof(double));
    net->C = rq_malloc(nn * sizeof(double));
    net->K = rq_malloc(nn * sizeof(double));
    net->dof_node = rq_calloc(n ? n : 1, sizeof(char *));
    net->dof_comp = rq_calloc(n ? n : 1, sizeof(char *));
    net->port = rq_calloc(n ? n : 1, 1);
    net->bidx = rq_calloc(n ? n : 1, sizeof(size_t));
    net->iidx = rq_calloc(n ? n : 1, sizeof(size_t));
    if (!net->name || !net->M || !net->C || !net->K || !net->dof_node || !net->dof_comp ||
        !net->port || !net->bidx || !net->iidx)
        goto nomem;
    memcpy(net->M, sp->M, n * n * sizeof(double));
    memcpy(net->C, sp->C, n * n * sizeof(double));
    memcpy(net->K, sp->K, n * n * sizeof(double));
    for (size_t j = 0; j < n; j++) {
        net->dof_node[j] = rq_strdup(sp->dof_node[j]);
        net->dof_comp[j] = rq_strdup(sp->dof_comp[j]);
        if (!net->dof_node[j] || !net->dof_comp[j]) goto nomem;
        net->port[j] = sp->port[j] != 0;
        if (net->port[j]) net->bidx[net->nb++] = j;
        else net->iidx[net->ni++] = j;
    }
    net->port_label = rq_calloc(net->nb ? net->nb : 1, sizeof(char *));
    if (!net->port_label) goto nomem;
    for (size_t k = 0; k < net->nb; k++) {
        size_t d = net->bidx[k];
        net->port_label[k] = net->is3d ? xprintf2(net->dof_node[d], ".", net->dof_comp[d])
                                       : rq_strdup(net->dof_node[d]);
        if (!net->port_label[k]) goto nomem;
    }
    net->ny = net->nb + sp->nout;
    net->out_name = rq_calloc(net->ny ? net->ny : 1, sizeof(char *));
    net->out_q = rq_calloc(net->ny ? net->ny : 1, sizeof(rq_quantity));
    net->out_dof = rq_calloc(net->ny ? net->ny : 1, sizeof(size_t));
    if (!net->out_name || !net->out_q || !net->out_dof) goto nomem;
    for (size_t k = 0; k < net->nb; k++) {
        net->out_name[k] = xprintf2(net->port_label[k], ".", "force");
        net->out_q[k] = RQ_Q_FORCE;
        net->out_dof[k] = net->bidx[k];
        if (!net->out_name[k]) goto nomem;
    }
    for (size_t o = 0; o < sp->nout; o++) {
        size_t k = net->nb + o;
        net->out_name[k] = rq_strdup(sp->out[o].name);
        net->out_q[k] = sp->out[o].quantity;
        net->out_dof[k] = sp->out[o].dof;
        if (!net->out_name[k]) goto nomem;
        if (sp->out[o].dof >= n || (sp->out[o].quantity == RQ_Q_FORCE && !net->port[sp->out[o].dof])) {
            rq_network_free(net);
            fail->why = RQ_LOWER_NUMERIC;
            fail->la = RQ_LA_BADARG;
            return RQ_ERR_INPUT;
        }
    }
    rq_lower_why why = lower(net, fail);
    if (why == RQ_LOWER_OK) why = compute_modes(net, &fail->la);
    fail->why = why;
    if (why == RQ_LOWER_OK) {
        *out = net;
        return RQ_OK;
    }
    rq_network_free(net);
    return why == RQ_LOWER_NOMEM ? RQ_ERR_NOMEM : why == RQ_LOWER_NUMERIC ? RQ_ERR_NUMERIC
                                                                           : RQ_ERR_INPUT;
nomem:
    rq_network_free(net);
    fail->why = RQ_LOWER_NOMEM;
    return RQ_ERR_NOMEM;
}
