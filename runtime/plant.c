/*
 * plant.c — channels, receptances and the dynamic matrix of a plant; see
 * plant.h.  Receptances go through runtime/frf.c (Laub's Hessenberg method
 * for state space, a complex LU per frequency for MCK, a modal sum for
 * modal plants); this file selects the channels and converts quantities.
 */
#include "plant.h"

#include <math.h>
#include <string.h>

#include "frf.h"
#include "la_hess.h"
#include "mem.h"
#include "sparse.h"

static void free_names(char **v, size_t n)
{
    if (!v) return;
    for (size_t i = 0; i < n; i++) rq_free(v[i]);
    rq_free(v);
}

void rq_plant_free(rq_plant *p)
{
    if (!p) return;
    rq_free(p->name);
    rq_free(p->A);
    rq_free(p->B);
    rq_free(p->C);
    rq_free(p->D);
    rq_free(p->M);
    rq_free(p->Cv);
    rq_free(p->K);
    rq_free(p->V);
    rq_free(p->Rf);
    rq_free(p->Gs);
    free_names(p->in_name, p->m);
    free_names(p->out_name, p->p);
    rq_free(p->out_order);
    free_names(p->node_name, p->nnodes);
    rq_free(p->node_xyz);
    rq_sparse_free(p->sp);
    rq_free(p);
}

long rq_plant_find_input(const rq_plant *p, const char *name)
{
    for (size_t i = 0; i < p->m; i++)
        if (strcmp(p->in_name[i], name) == 0) return (long)i;
    return -1;
}

long rq_plant_find_output(const rq_plant *p, const char *name)
{
    for (size_t i = 0; i < p->p; i++)
        if (strcmp(p->out_name[i], name) == 0) return (long)i;
    return -1;
}

long rq_plant_find_port(const rq_plant *p, const char *name, size_t *out)
{
    long i = rq_plant_find_input(p, name), o = rq_plant_find_output(p, name);
    if (i < 0 || o < 0) return -1;
    if (out) *out = (size_t)o;
    return i;
}

size_t rq_plant_unknowns(const rq_plant *p) { return p->n + (p->form == RQ_PLANT_MODAL && p->Rf ? p->m : 0); }

/* (j omega)^order */
static rq_cplx jw_pow(double omega, int order)
{
    rq_cplx r = 1;
    for (int k = 0; k < order; k++) r *= I * omega;
    return r;
}

static rq_status receptance(const rq_plant *p, size_t nrows, const size_t *rows, size_t ncols,
                            const size_t *cols, size_t nw, const double *omega, rq_cplx *G,
                            size_t ld, int nthreads, double *rcond_min, size_t *bad,
                            struct rq_frf_plan **keep, int auto_path, const char **path);

rq_status rq_plant_receptance(const rq_plant *p, size_t nrows, const size_t *rows, size_t ncols,
                              const size_t *cols, size_t nw, const double *omega, rq_cplx *G,
                              size_t ld, int nthreads, double *rcond_min, size_t *bad,
                              struct rq_frf_plan **keep)
{
    return receptance(p, nrows, rows, ncols, cols, nw, omega, G, ld, nthreads, rcond_min, bad, keep,
                      0, NULL);
}

rq_status rq_plant_receptance_auto(const rq_plant *p, size_t nrows, const size_t *rows, size_t ncols,
                                   const size_t *cols, size_t nw, const double *omega, rq_cplx *G,
                                   size_t ld, int nthreads, double *rcond_min, size_t *bad,
                                   const char **path)
{
    return receptance(p, nrows, rows, ncols, cols, nw, omega, G, ld, nthreads, rcond_min, bad, NULL,
                      1, path);
}

static rq_status receptance(const rq_plant *p, size_t nrows, const size_t *rows, size_t ncols,
                            const size_t *cols, size_t nw, const double *omega, rq_cplx *G,
                            size_t ld, int nthreads, double *rcond_min, size_t *bad,
                            struct rq_frf_plan **keep, int auto_path, const char **path)
{
    if (keep) *keep = NULL;
    rq_status st = RQ_OK;
    rq_frf_plan *plan = NULL;
    size_t n = p->n;
    double *Bs = NULL, *Cs = NULL, *Ds = NULL;
    if (nrows == 0 || ncols == 0 || nw == 0) return RQ_OK;
    if (p->form == RQ_PLANT_SPARSE) /* a sparse LU per frequency: no plan to keep */
        return rq_sparse_receptance(p->sp, nrows, rows, ncols, cols, nw, omega, G, ld, nthreads, rcond_min, bad);
    if (p->form == RQ_PLANT_SS) {
        Bs = rq_malloc(n * ncols * sizeof *Bs);
        Cs = rq_malloc(nrows * n * sizeof *Cs);
        Ds = rq_malloc(nrows * ncols * sizeof *Ds);
        if (!Bs || !Cs || !Ds) {
            st = RQ_ERR_NOMEM;
            goto done;
        }
        for (size_t j = 0; j < ncols; j++) memcpy(Bs + j * n, p->B + cols[j] * n, n * sizeof *Bs);
        for (size_t k = 0; k < n; k++)
            for (size_t i = 0; i < nrows; i++) Cs[i + k * nrows] = p->C[rows[i] + k * p->p];
        for (size_t j = 0; j < ncols; j++)
            for (size_t i = 0; i < nrows; i++) Ds[i + j * nrows] = p->D ? p->D[rows[i] + cols[j] * p->p] : 0.0;
        unsigned fl = auto_path ? rq_frf_path_flags(n, ncols, nrows, nw) : 0;
        st = rq_frf_plan_ss(n, ncols, nrows, p->A, n, Bs, n, Cs, nrows, Ds, nrows, fl, &plan);
    } else {
        /* V^T q at the rows, V f at the columns */
        Bs = rq_malloc(n * ncols * sizeof *Bs);
        Cs = rq_malloc(nrows * n * sizeof *Cs);
        if (!Bs || !Cs) {
            st = RQ_ERR_NOMEM;
            goto done;
        }
        for (size_t j = 0; j < ncols; j++) memcpy(Bs + j * n, p->V + cols[j] * n, n * sizeof *Bs);
        for (size_t k = 0; k < n; k++)
            for (size_t i = 0; i < nrows; i++) Cs[i + k * nrows] = p->V[k + rows[i] * n];
        if (p->form == RQ_PLANT_MCK) {
            st = rq_frf_plan_mck(n, ncols, nrows, p->M, p->Cv, p->K, n, Bs, n, Cs, nrows, 0, &plan);
        } else {
            double *f = rq_malloc(n * sizeof *f), *z = rq_malloc(n * sizeof *z), *mu = rq_malloc(n * sizeof *mu);
            double *phin = rq_malloc(ncols * n * sizeof *phin);
            if (!f || !z || !mu || !phin) {
                st = RQ_ERR_NOMEM;
            } else {
                for (size_t k = 0; k < n; k++) {
                    double mk = p->M[k + k * n], kk = p->K[k + k * n], ck = p->Cv[k + k * n];
                    double wk = sqrt(kk / mk);
                    mu[k] = mk;
                    f[k] = wk / (2 * M_PI);
                    z[k] = wk > 0 ? ck / (2 * mk * wk) : 0.0;
                }
                for (size_t k = 0; k < n; k++)
                    for (size_t j = 0; j < ncols; j++) phin[j + k * ncols] = Bs[k + j * n];
                st = rq_frf_plan_modal(n, ncols, nrows, f, z, mu, phin, ncols, Cs, nrows, 0, &plan);
            }
            rq_free(f);
            rq_free(z);
            rq_free(mu);
            rq_free(phin);
        }
    }
    if (st != RQ_OK) goto done;
    if (path) *path = rq_frf_plan_path(plan);
    double *rc = rq_malloc(nw * sizeof *rc);
    if (!rc) {
        st = RQ_ERR_NOMEM;
        goto done;
    }
    /* The frequencies run on threads of their own (the BLAS should run
     * single-threaded: rq_blas_set_threads in rideq.h says why). */
    /* a failed evaluation may stop before it writes every estimate: the
     * ones it did not reach stay NaN and are skipped (valgrind saw them read
     * uninitialised for a load at 1e308 Hz) */
    for (size_t k = 0; k < nw; k++) rc[k] = NAN;
    st = rq_frf_eval_many(plan, nw, omega, G, ld, nthreads, rc);
    int first = 1;
    for (size_t k = 0; k < nw; k++) {
        if (isnan(rc[k])) continue;
        if (rcond_min && (first || rc[k] < *rcond_min)) *rcond_min = rc[k];
        first = 0;
        if (st != RQ_OK && bad && rc[k] < RQ_FRF_RCOND_MIN) *bad = k;
    }
    if (first && rcond_min) *rcond_min = 0.0; /* nothing evaluated */
    rq_free(rc);
    if (st != RQ_OK) goto done;
    if (p->form == RQ_PLANT_MODAL && p->Rf) /* the residual flexibility: frequency independent */
        for (size_t k = 0; k < nw; k++) {
            rq_cplx *Gk = G + k * ld * ncols;
            for (size_t j = 0; j < ncols; j++)
                for (size_t i = 0; i < nrows; i++) Gk[i + j * ld] += p->Rf[rows[i] + cols[j] * p->m];
        }
    if (p->form == RQ_PLANT_SS)
        for (size_t k = 0; k < nw; k++) {
            rq_cplx *Gk = G + k * ld * ncols;
            for (size_t i = 0; i < nrows; i++) {
                int order = p->out_order ? p->out_order[rows[i]] : 0;
                if (order == 0) continue;
                rq_cplx div = jw_pow(omega[k], order);
                for (size_t j = 0; j < ncols; j++) Gk[i + j * ld] /= div;
            }
        }
done:
    if (keep && st == RQ_OK) *keep = plan;
    else rq_frf_plan_free(plan);
    rq_free(Bs);
    rq_free(Cs);
    rq_free(Ds);
    return st;
}

void rq_plant_dynamic(const rq_plant *p, double omega, size_t nrows, const size_t *rows, size_t ncols,
                      const size_t *cols, rq_cplx *E, rq_cplx *Bin, rq_cplx *Cout)
{
    size_t n = p->n;
    rq_cplx s = I * omega;
    if (p->form == RQ_PLANT_SS) {
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) E[i + j * n] = (i == j ? s : 0) - p->A[i + j * n];
        for (size_t j = 0; j < ncols; j++)
            for (size_t i = 0; i < n; i++) Bin[i + j * n] = p->B[i + cols[j] * n];
        for (size_t k = 0; k < n; k++)
            for (size_t i = 0; i < nrows; i++) {
                int order = p->out_order ? p->out_order[rows[i]] : 0;
                Cout[i + k * nrows] = p->C[rows[i] + k * p->p] / jw_pow(omega, order);
            }
        return;
    }
    size_t N = rq_plant_unknowns(p); /* n, or n + channels: z = [q; r], r = R f */
    for (size_t j = 0; j < N; j++)
        for (size_t i = 0; i < N; i++)
            E[i + j * N] = i < n && j < n ? s * s * p->M[i + j * n] + s * p->Cv[i + j * n] + p->K[i + j * n]
                           : i == j   ? 1.0
                                      : 0.0;
    for (size_t j = 0; j < ncols; j++)
        for (size_t i = 0; i < N; i++) Bin[i + j * N] = i < n ? p->V[i + cols[j] * n] : p->Rf[(i - n) + cols[j] * p->m];
    for (size_t k = 0; k < N; k++)
        for (size_t i = 0; i < nrows; i++)
            Cout[i + k * nrows] = k < n ? p->V[k + rows[i] * n] : k - n == rows[i] ? 1.0 : 0.0;
}

size_t rq_plant_poles(const rq_plant *p, rq_cplx *poles, size_t max, rq_status *st)
{
    /* a plan for one channel pair has the plant's full dynamics */
    size_t r = 0, c = 0, count = 0, np = 0;
    double *re = NULL, *im = NULL;
    rq_frf_plan *plan = NULL;
    size_t n = p->n;
    if (p->form == RQ_PLANT_SPARSE) { /* poles of 10^5 DOFs are not computed: none listed */
        *st = RQ_OK;
        return 0;
    }
    double *Bs = rq_calloc(n + 1, sizeof *Bs), *Cs = rq_calloc(n + 1, sizeof *Cs), D = 0;
    *st = RQ_ERR_NOMEM;
    if (!Bs || !Cs) goto done;
    if (p->form == RQ_PLANT_SS) {
        memcpy(Bs, p->B + c * n, n * sizeof *Bs);
        for (size_t k = 0; k < n; k++) Cs[k] = p->C[r + k * p->p];
        *st = rq_frf_plan_ss(n, 1, 1, p->A, n, Bs, n, Cs, 1, &D, 1, 0, &plan);
    } else {
        memcpy(Bs, p->V, n * sizeof *Bs);
        memcpy(Cs, p->V, n * sizeof *Cs);
        *st = rq_frf_plan_mck(n, 1, 1, p->M, p->Cv, p->K, n, Bs, n, Cs, 1, 0, &plan);
    }
    if (*st != RQ_OK) goto done;
    *st = rq_frf_plan_poles(plan, &np, &re, &im);
    for (size_t k = 0; *st == RQ_OK && k < np && count < max; k++) poles[count++] = re[k] + I * im[k];
done:
    rq_frf_plan_free(plan);
    rq_free(re);
    rq_free(im);
    rq_free(Bs);
    rq_free(Cs);
    return count;
}

rq_status rq_plant_state_space(const rq_plant *p, size_t nin, const size_t *in, size_t nout, const size_t *out,
                               size_t *nx, double **Ap, double **Bp, double **Cp, double **Dp)
{
    if (p->form == RQ_PLANT_SPARSE) { /* no dense state space of a sparse plant */
        *Ap = *Bp = *Cp = *Dp = NULL;
        return RQ_ERR_INPUT;
    }
    size_t n = p->n, N = p->form == RQ_PLANT_SS ? n : 2 * n;
    double *A = rq_calloc(N * N + 1, sizeof *A), *B = rq_calloc(N * nin + 1, sizeof *B);
    double *C = rq_calloc(nout * N + 1, sizeof *C), *D = rq_calloc(nout * nin + 1, sizeof *D);
    rq_status rc = RQ_ERR_NOMEM;
    *Ap = *Bp = *Cp = *Dp = NULL;
    if (!A || !B || !C || !D) goto fail;
    if (p->form == RQ_PLANT_SS) {
        memcpy(A, p->A, n * n * sizeof *A);
        for (size_t j = 0; j < nin; j++) memcpy(B + j * n, p->B + in[j] * n, n * sizeof *B);
        for (size_t k = 0; k < n; k++)
            for (size_t i = 0; i < nout; i++) C[i + k * nout] = p->C[out[i] + k * p->p];
        for (size_t j = 0; j < nin; j++)
            for (size_t i = 0; i < nout; i++) D[i + j * nout] = p->D ? p->D[out[i] + in[j] * p->p] : 0.0;
    } else {
        /* x = [q; q'],  A = [0 I; -M^-1 K, -M^-1 C],  B = [0; M^-1 V_in],
         * y = V_out^T q (displacement) */
        double *R = rq_malloc((n * (2 * n + nin) + 1) * sizeof *R);
        rq_lu lu = {0};
        if (!R) goto fail;
        memcpy(R, p->K, n * n * sizeof *R);
        memcpy(R + n * n, p->Cv, n * n * sizeof *R);
        for (size_t j = 0; j < nin; j++) memcpy(R + 2 * n * n + j * n, p->V + in[j] * n, n * sizeof *R);
        rq_la_err le = rq_lu_factor(&lu, n, p->M, n);
        if (le == RQ_LA_OK && !(lu.rcond > RQ_LA_RCOND_MIN)) le = RQ_LA_SINGULAR;
        if (le == RQ_LA_OK) le = rq_lu_solve(&lu, 0, 2 * n + nin, R, n);
        rq_lu_free(&lu);
        if (le != RQ_LA_OK) {
            rq_free(R);
            rc = le == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC; /* a massless DOF */
            goto fail;
        }
        for (size_t i = 0; i < n; i++) A[i + (n + i) * N] = 1.0;
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) {
                A[n + i + j * N] = -R[i + j * n];
                A[n + i + (n + j) * N] = -R[n * n + i + j * n];
            }
        for (size_t j = 0; j < nin; j++)
            for (size_t i = 0; i < n; i++) B[n + i + j * N] = R[2 * n * n + i + j * n];
        for (size_t k = 0; k < n; k++)
            for (size_t i = 0; i < nout; i++) C[i + k * nout] = p->V[k + out[i] * n];
        if (p->form == RQ_PLANT_MODAL && p->Rf) /* the residual flexibility: a feedthrough of displacements */
            for (size_t j = 0; j < nin; j++)
                for (size_t i = 0; i < nout; i++) D[i + j * nout] = p->Rf[out[i] + in[j] * p->m];
        rq_free(R);
    }
    *nx = N;
    *Ap = A;
    *Bp = B;
    *Cp = C;
    *Dp = D;
    return RQ_OK;
fail:
    rq_free(A);
    rq_free(B);
    rq_free(C);
    rq_free(D);
    return rc;
}

/* ---- the truncation check of a modal plant -------------------------------------- */

double rq_plant_static_share(const rq_plant *p, size_t c)
{
    if (p->form != RQ_PLANT_MODAL || !p->Gs || c >= p->m) return NAN;
    double sum = 0;
    for (size_t k = 0; k < p->n; k++) {
        double kk = p->K[k + k * p->n], v = p->V[k + c * p->n];
        if (kk > 0) sum += v * v / kk; /* phi^2 / (mu w^2); rigid-body modes (K = 0) have none */
    }
    return p->Gs[c] > 0 ? sum / p->Gs[c] : 1.0;
}

double rq_plant_highest_mode_hz(const rq_plant *p)
{
    double fm = 0;
    for (size_t k = 0; p->form == RQ_PLANT_MODAL && k < p->n; k++)
        fm = fmax(fm, sqrt(p->K[k + k * p->n] / p->M[k + k * p->n]) / (2 * M_PI));
    return fm;
}

void rq_plant_truncation(const rq_plant *p, double f_harm_hz, rq_plant_trunc *t)
{
    memset(t, 0, sizeof *t);
    if (!p || p->form != RQ_PLANT_MODAL || p->n == 0) return;
    t->modal = 1;
    t->f_top_hz = rq_plant_highest_mode_hz(p);
    t->f_harm_hz = f_harm_hz;
    t->freq_warn = f_harm_hz > RQ_MODAL_FREQ_FRACTION * t->f_top_hz;
    t->has_share = p->Gs != NULL;
    t->residual = p->Rf != NULL;
    t->worst_share = NAN;
    for (size_t c = 0; t->has_share && c < p->m; c++) {
        double sh = rq_plant_static_share(p, c);
        if (!(sh >= t->worst_share)) t->worst_share = sh, t->worst = c;
        if (!t->residual && sh < RQ_MODAL_SHARE_MIN) t->nlow++;
    }
}
