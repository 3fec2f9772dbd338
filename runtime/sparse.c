/*
 * sparse.c — the channel receptance of a sparse structural plant by a
 * complex sparse LU per frequency; see sparse.h.  The only file that
 * includes SuiteSparse.
 *
 * Why UMFPACK: Z = K (1 + j eta) + j w C - w^2 M is complex symmetric, not
 * Hermitian, and indefinite above the first mode, so CHOLMOD's LL^T / LDL^T
 * (real, or complex Hermitian) does not apply; UMFPACK factors general
 * complex matrices with threshold partial pivoting (stable where a
 * pivot-free LDL^T of an indefinite matrix is not), its symmetric strategy
 * orders A + A^T with AMD and prefers diagonal pivots (the right choice for
 * a structural matrix), the analysis is of the pattern only and is reused
 * for every frequency, and its frontal kernels are BLAS-3 (OpenBLAS).  It is
 * in Debian (libsuitesparse-dev, SuiteSparse 5.x, GPL-2+ for UMFPACK: the
 * library links it dynamically; AMD, COLAMD and SuiteSparse_config are
 * BSD-3).  Its zl interface takes 64-bit indices (SuiteSparse_long), so the
 * order is limited by memory only, and packed complex arrays with the
 * layout of C99 double _Complex (Az = NULL).
 *
 * No iterative refinement (UMFPACK_IRSTEP 0): on the example airframe and
 * the test lattice it changes no bit of the receptance while making each
 * solve 4-5 times dearer; the condition estimate per frequency guards the
 * result.
 */
#include "sparse.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include <suitesparse/umfpack.h>

#include "mem.h"
#include "pool.h"

struct rq_sparse {
    size_t n, nnz;
    SuiteSparse_long *ap, *ai; /* CSC of the union pattern */
    double *M, *C, *K;         /* values on it (C NULL when none) */
    double eta;
    unsigned char *comp; /* component of each row (1..6), NULL when not known */
    size_t nchan;
    size_t *vp, *vi;
    double *vv;
    void *symbolic;
    rq_sparse_info info;
};

void rq_sparse_free(rq_sparse *sp)
{
    if (!sp) return;
    if (sp->symbolic) umfpack_zl_free_symbolic(&sp->symbolic);
    rq_free(sp->ap);
    rq_free(sp->ai);
    rq_free(sp->M);
    rq_free(sp->C);
    rq_free(sp->K);
    rq_free(sp->vp);
    rq_free(sp->vi);
    rq_free(sp->vv);
    rq_free(sp->comp);
    rq_free(sp);
}

rq_status rq_sparse_set_components(rq_sparse *sp, const int *comp)
{
    rq_free(sp->comp);
    sp->comp = rq_malloc(sp->n + 1);
    if (!sp->comp) return RQ_ERR_NOMEM;
    for (size_t i = 0; i < sp->n; i++) sp->comp[i] = (unsigned char)comp[i];
    return RQ_OK;
}

double rq_sparse_mass_z(const rq_sparse *sp)
{
    if (!sp->comp) return -1;
    double m = 0;
    for (size_t j = 0; j < sp->n; j++) {
        if (sp->comp[j] != 3) continue;
        for (size_t e = (size_t)sp->ap[j]; e < (size_t)sp->ap[j + 1]; e++)
            if (sp->comp[sp->ai[e]] == 3) m += sp->M[e];
    }
    return m;
}

void rq_sparse_get_info(const rq_sparse *sp, rq_sparse_info *info) { *info = sp->info; }

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The union pattern of the triplet sets, rows sorted and unique per column:
 * a counting sort by column, then by row within each column through a
 * marker array. */
static rq_status build_pattern(rq_sparse *sp, const rq_triplets *const T[3])
{
    size_t n = sp->n, tot = 0;
    for (int k = 0; k < 3; k++) tot += T[k] ? T[k]->nnz : 0;
    size_t *cnt = rq_calloc(n + 1, sizeof *cnt), *rowsof = rq_malloc((tot + 1) * sizeof *rowsof);
    long *mark = rq_malloc((n + 1) * sizeof *mark);
    rq_status rc = RQ_ERR_NOMEM;
    if (!cnt || !rowsof || !mark) goto done;
    for (int k = 0; k < 3; k++)
        for (size_t e = 0; T[k] && e < T[k]->nnz; e++) cnt[T[k]->j[e] + 1]++;
    for (size_t j = 0; j < n; j++) cnt[j + 1] += cnt[j];
    /* rows of every entry, bucketed by column */
    size_t *pos = rq_malloc((n + 1) * sizeof *pos);
    if (!pos) goto done;
    memcpy(pos, cnt, (n + 1) * sizeof *pos);
    for (int k = 0; k < 3; k++)
        for (size_t e = 0; T[k] && e < T[k]->nnz; e++) rowsof[pos[T[k]->j[e]]++] = T[k]->i[e];
    rq_free(pos);
    /* unique rows per column: count, then fill sorted (a row marker and a
     * per-column sort of the few entries) */
    for (size_t i = 0; i < n; i++) mark[i] = -1;
    sp->ap = rq_malloc((n + 1) * sizeof *sp->ap);
    if (!sp->ap) goto done;
    size_t nz = 0;
    sp->ap[0] = 0;
    for (size_t j = 0; j < n; j++) {
        for (size_t e = cnt[j]; e < cnt[j + 1]; e++)
            if (mark[rowsof[e]] != (long)j) {
                mark[rowsof[e]] = (long)j;
                rowsof[cnt[j] + (nz - (size_t)sp->ap[j])] = rowsof[e]; /* compact in place: the write never passes the read */
                nz++;
            }
        sp->ap[j + 1] = (SuiteSparse_long)nz;
        /* the unique rows of column j sit at rowsof[cnt[j] ..]; insertion sort (a column has tens of entries) */
        size_t *r = rowsof + cnt[j], m = nz - (size_t)sp->ap[j];
        for (size_t a = 1; a < m; a++) {
            size_t v = r[a], b = a;
            while (b > 0 && r[b - 1] > v) r[b] = r[b - 1], b--;
            r[b] = v;
        }
    }
    sp->nnz = nz;
    sp->ai = rq_malloc((nz + 1) * sizeof *sp->ai);
    if (!sp->ai) goto done;
    for (size_t j = 0; j < n; j++)
        for (size_t e = (size_t)sp->ap[j]; e < (size_t)sp->ap[j + 1]; e++)
            sp->ai[e] = (SuiteSparse_long)rowsof[cnt[j] + (e - (size_t)sp->ap[j])];
    rc = RQ_OK;
done:
    rq_free(cnt);
    rq_free(rowsof);
    rq_free(mark);
    return rc;
}

/* Scatter triplets T (duplicates summed) onto the pattern: values v. */
static rq_status scatter(const rq_sparse *sp, const rq_triplets *T, double **vout)
{
    double *v = rq_calloc(sp->nnz + 1, sizeof *v);
    if (!v) return RQ_ERR_NOMEM;
    for (size_t e = 0; e < T->nnz; e++) {
        size_t j = T->j[e];
        SuiteSparse_long lo = sp->ap[j], hi = sp->ap[j + 1] - 1, want = (SuiteSparse_long)T->i[e];
        while (lo < hi) { /* binary search of the row in column j */
            SuiteSparse_long mid = lo + (hi - lo) / 2;
            if (sp->ai[mid] < want) lo = mid + 1;
            else hi = mid;
        }
        v[lo] += T->v[e];
    }
    *vout = v;
    return RQ_OK;
}

rq_status rq_sparse_new(size_t n, const rq_triplets *M, const rq_triplets *C, const rq_triplets *K, double eta,
                        size_t nchan, const size_t *vp, const size_t *vi, const double *vv, rq_sparse **out,
                        char *err, size_t errlen)
{
    *out = NULL;
    if (errlen) err[0] = '\0';
    rq_sparse *sp = rq_calloc(1, sizeof *sp);
    if (!sp) return RQ_ERR_NOMEM;
    sp->n = n;
    sp->eta = eta;
    const rq_triplets *T[3] = {M, C && C->nnz ? C : NULL, K};
    double t0 = now();
    rq_status rc = build_pattern(sp, T);
    if (rc == RQ_OK) rc = scatter(sp, M, &sp->M);
    if (rc == RQ_OK) rc = scatter(sp, K, &sp->K);
    if (rc == RQ_OK && T[1]) rc = scatter(sp, C, &sp->C);
    if (rc != RQ_OK) goto fail;
    rc = RQ_ERR_NOMEM;
    sp->nchan = nchan;
    sp->vp = rq_malloc((nchan + 1) * sizeof *sp->vp);
    sp->vi = rq_malloc((vp[nchan] + 1) * sizeof *sp->vi);
    sp->vv = rq_malloc((vp[nchan] + 1) * sizeof *sp->vv);
    if (!sp->vp || !sp->vi || !sp->vv) goto fail;
    memcpy(sp->vp, vp, (nchan + 1) * sizeof *vp);
    memcpy(sp->vi, vi, vp[nchan] * sizeof *vi);
    memcpy(sp->vv, vv, vp[nchan] * sizeof *vv);
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    umfpack_zl_defaults(control);
    control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    /* the pattern only (values NULL): the analysis then holds for every frequency */
    int s = (int)umfpack_zl_symbolic((SuiteSparse_long)n, (SuiteSparse_long)n, sp->ap, sp->ai, NULL, NULL, &sp->symbolic,
                                     control, info);
    if (s != UMFPACK_OK) {
        rc = s == UMFPACK_ERROR_out_of_memory ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
        snprintf(err, errlen, "the sparse analysis (UMFPACK symbolic) failed with status %d", s);
        goto fail;
    }
    sp->info.n = n;
    sp->info.nnz = sp->nnz;
    sp->info.t_symbolic = now() - t0;
    *out = sp;
    return RQ_OK;
fail:
    rq_sparse_free(sp);
    return rc;
}

/* One worker's numeric factorisation and its solves. */
typedef struct fact {
    const rq_sparse *sp;
    rq_cplx *z;            /* Z's values on the pattern (packed complex) */
    void *numeric;
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    SuiteSparse_long *wi;
    double *w;
    rq_cplx *b, *x;
} fact;

static int solve(fact *f, int sys, const rq_cplx *b, rq_cplx *x)
{
    const rq_sparse *sp = f->sp;
    return (int)umfpack_zl_wsolve(sys, sp->ap, sp->ai, (const double *)f->z, NULL, (double *)x, NULL, (const double *)b,
                                  NULL, f->numeric, f->control, f->info, f->wi, f->w);
}

static double norm1(const rq_cplx *x, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) s += cabs(x[i]);
    return s;
}

/* Higham's estimate of ||Z^-1||_1 (LAPACK zlacn2, reverse communication
 * unrolled): at most 5 iterations of A^-1 and A^-H solves, and the
 * alternating vector as a safeguard.  Negative when a solve failed. */
static double inv_norm1(fact *f)
{
    size_t n = f->sp->n, j = 0, jlast;
    rq_cplx *x = f->b, *y = f->x;
    for (size_t i = 0; i < n; i++) x[i] = 1.0 / (double)n;
    if (solve(f, UMFPACK_A, x, y) != UMFPACK_OK) return -1;
    double est = norm1(y, n);
    if (n == 1) return est;
    for (int iter = 0; iter < 5; iter++) {
        for (size_t i = 0; i < n; i++) {
            double a = cabs(y[i]);
            x[i] = a > 0 ? y[i] / a : 1.0;
        }
        if (solve(f, UMFPACK_At, x, y) != UMFPACK_OK) return -1; /* A^H (UMFPACK_At is the conjugate transpose) */
        jlast = j;
        double big = -1;
        for (size_t i = 0; i < n; i++)
            if (cabs(y[i]) > big) big = cabs(y[i]), j = i;
        if (iter > 0 && cabs(y[jlast]) >= big) break;
        memset(x, 0, n * sizeof *x);
        x[j] = 1.0;
        if (solve(f, UMFPACK_A, x, y) != UMFPACK_OK) return -1;
        double old = est;
        est = norm1(y, n);
        if (est <= old) {
            est = old;
            break;
        }
    }
    for (size_t i = 0; i < n; i++) x[i] = (i % 2 ? -1.0 : 1.0) * (1.0 + (double)i / (double)(n - 1));
    if (solve(f, UMFPACK_A, x, y) != UMFPACK_OK) return -1;
    double alt = 2.0 * norm1(y, n) / (3.0 * (double)n);
    return alt > est ? alt : est;
}

/* The frequencies as pool tasks: each worker its own factorisation. */
typedef struct job {
    const rq_sparse *sp;
    size_t nrows, ncols;
    const size_t *rows, *cols;
    const double *omega;
    rq_cplx *G;
    size_t ld;
    fact *f;          /* per worker */
    double *rcond;    /* per frequency */
    rq_status *st;    /* per frequency */
} job;

static void fact_free(fact *f)
{
    if (f->numeric) umfpack_zl_free_numeric(&f->numeric);
    rq_free(f->z);
    rq_free(f->wi);
    rq_free(f->w);
    rq_free(f->b);
    rq_free(f->x);
    memset(f, 0, sizeof *f);
}

static rq_status fact_init(fact *f, const rq_sparse *sp)
{
    size_t n = sp->n;
    memset(f, 0, sizeof *f);
    f->sp = sp;
    umfpack_zl_defaults(f->control);
    f->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    /* no iterative refinement: on the example airframe it changes no bit of
     * the receptance and makes each solve 4-5 times dearer; the condition
     * estimate guards the result instead */
    f->control[UMFPACK_IRSTEP] = 0;
    f->z = rq_malloc((sp->nnz + 1) * sizeof *f->z);
    f->wi = rq_malloc((n + 1) * sizeof *f->wi);
    f->w = rq_malloc((10 * n + 1) * sizeof *f->w);
    f->b = rq_malloc((n + 1) * sizeof *f->b);
    f->x = rq_malloc((n + 1) * sizeof *f->x);
    return f->z && f->wi && f->w && f->b && f->x ? RQ_OK : RQ_ERR_NOMEM;
}

/* Frequency k on worker f: factor Z(omega_k), estimate its condition,
 * solve the channel columns. */
static rq_status one_frequency(const job *jb, fact *f, size_t k, double *rcond_out)
{
    const rq_sparse *sp = jb->sp;
    size_t n = sp->n;
    double w = jb->omega[k];
    rq_cplx kf = 1.0 + I * sp->eta;
    double znorm = 0;
    *rcond_out = 0;
    for (size_t j = 0; j < n; j++) {
        double cs = 0;
        for (size_t e = (size_t)sp->ap[j]; e < (size_t)sp->ap[j + 1]; e++) {
            f->z[e] = sp->K[e] * kf - w * w * sp->M[e] + (sp->C ? I * w * sp->C[e] : 0.0);
            cs += cabs(f->z[e]);
        }
        if (cs > znorm) znorm = cs;
    }
    int s = (int)umfpack_zl_numeric(sp->ap, sp->ai, (const double *)f->z, NULL, sp->symbolic, &f->numeric, f->control,
                                    f->info);
    rq_status rc = RQ_ERR_NUMERIC;
    if (s == UMFPACK_ERROR_out_of_memory) {
        rc = RQ_ERR_NOMEM;
        goto done;
    }
    if (s != UMFPACK_OK) goto done; /* exactly singular (UMFPACK_WARNING_singular_matrix) */
    double inv = inv_norm1(f);
    if (inv < 0) {
        rc = RQ_ERR_NOMEM; /* a solve with existing factors fails only for lack of memory */
        goto done;
    }
    double rcond = inv > 0 && znorm > 0 ? 1.0 / (znorm * inv) : 0.0;
    *rcond_out = rcond;
    if (!(rcond >= RQ_LA_RCOND_MIN)) goto done;
    rq_cplx *Gk = jb->G + k * jb->ld * jb->ncols;
    for (size_t j = 0; j < jb->ncols; j++) {
        memset(f->b, 0, n * sizeof *f->b);
        size_t c = jb->cols[j];
        for (size_t e = sp->vp[c]; e < sp->vp[c + 1]; e++) f->b[sp->vi[e]] += sp->vv[e];
        if (solve(f, UMFPACK_A, f->b, f->x) != UMFPACK_OK) {
            rc = RQ_ERR_NOMEM;
            goto done;
        }
        for (size_t i = 0; i < jb->nrows; i++) {
            size_t r = jb->rows[i];
            rq_cplx g = 0;
            for (size_t e = sp->vp[r]; e < sp->vp[r + 1]; e++) g += sp->vv[e] * f->x[sp->vi[e]];
            if (!isfinite(creal(g)) || !isfinite(cimag(g))) goto done;
            Gk[i + j * jb->ld] = g;
        }
    }
    rc = RQ_OK;
done:
    if (f->numeric) umfpack_zl_free_numeric(&f->numeric);
    f->numeric = NULL;
    return rc;
}

static int task(size_t k, size_t worker, void *ctx)
{
    job *jb = ctx;
    fact *f = &jb->f[worker];
    if (!f->sp && fact_init(f, jb->sp) != RQ_OK) {
        jb->st[k] = RQ_ERR_NOMEM;
        return 1;
    }
    jb->st[k] = one_frequency(jb, f, k, &jb->rcond[k]);
    return jb->st[k] == RQ_ERR_NOMEM;
}

rq_status rq_sparse_receptance(const rq_sparse *sp, size_t nrows, const size_t *rows, size_t ncols, const size_t *cols,
                               size_t nw, const double *omega, rq_cplx *G, size_t ld, int nthreads, double *rcond_min,
                               size_t *bad)
{
    if (nw == 0) return RQ_OK;
    size_t nwk = rq_pool_workers(nthreads, nw);
    job jb = {sp, nrows, ncols, rows, cols, omega, G, ld, NULL, NULL, NULL};
    jb.f = rq_calloc(nwk, sizeof *jb.f);
    jb.rcond = rq_malloc(nw * sizeof *jb.rcond);
    jb.st = rq_malloc(nw * sizeof *jb.st);
    rq_status rc = RQ_ERR_NOMEM;
    if (!jb.f || !jb.rcond || !jb.st) goto done;
    for (size_t k = 0; k < nw; k++) jb.st[k] = RQ_ERR_NOMEM, jb.rcond[k] = NAN; /* not reached */
    rq_pool_run(nw, nwk, task, &jb);
    /* reduced in frequency order: the same answer on any thread count */
    rc = RQ_OK;
    int first = 1;
    for (size_t k = 0; k < nw; k++) {
        if (jb.st[k] == RQ_ERR_NOMEM) {
            rc = RQ_ERR_NOMEM;
            break;
        }
        if (rcond_min && (first || jb.rcond[k] < *rcond_min)) *rcond_min = jb.rcond[k];
        first = 0;
        if (jb.st[k] != RQ_OK) {
            if (bad) *bad = k;
            rc = jb.st[k];
            break;
        }
    }
done:
    for (size_t w = 0; jb.f && w < nwk; w++) fact_free(&jb.f[w]);
    rq_free(jb.f);
    rq_free(jb.rcond);
    rq_free(jb.st);
    return rc;
}
