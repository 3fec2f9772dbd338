/*
 * enumerate_solve.c — the state of one seating distribution: its fresh
 * solve and its exact low-rank update (the overall rating's kernel), and
 * the rating of a distribution from its state.
 *
 * State.  For a distribution, X holds the coupled receptance from a unit
 * force at each passenger seat's channels (columns) to every output row (the
 * channels of every seat network, where the rating-point z follows, then the
 * floor sensors, where x and y are measured), r the response to the rotor
 * loads at the same rows.  A fresh solve assembles Z_PP and factors
 * I + H_PP Z_PP through the interface solve (runtime/interface.c).  Seating
 * (sign +1) or vacating (-1) seat s is the structural-modification form of
 * the Sherman–Morrison–Woodbury identity (Woodbury 1950; Sherman & Morrison
 * 1950):
 *     G   = (I + sign D_s P_ss)^-1 sign D_s          (k_s x k_s)
 *     X' = X - X[:, s] G X[s, :],   r' = r - X[:, s] G r[s],
 * P_ss = X[s, s], so one occupant costs O(rows x columns) instead of a new
 * factorisation of I + H Z, and it is exact: the occupant's feedback on the
 * whole cabin is kept.  An update whose capacitance matrix I + D P_ss loses
 * more than six digits to cancellation is replaced by a fresh solve.
 *
 * Rating (ISO 2631-1, as rq_rate_seat through rq_iso_rate_harmonic): per
 * axis a_w^2 = 1/2 sum_f |W(f) A(f)|^2 with equal frequencies merged, a_v^2
 * = sum_axes k^2 a_w^2; the plan folds the k |W| / sqrt(2) factors into the
 * output rows once, so a distribution's rating is a few dot products.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "enumerate_internal.h"
#include "interface.h"
#include "mem.h"

#define CANCEL_LIMIT 1e-6       /* |pivot| / scale of I + D P below this: fresh solve */

int rq_enum_sbuf_init(const plan *p, size_t col0, sbuf *b)
{
    size_t nc = p->mcols - col0, nr = p->nrows, nh = p->nh;
    b->mem = rq_malloc((2 * nh * nr * (nc + 1) + 1) * sizeof *b->mem);
    if (!b->mem) return -1;
    b->s.xs = nr * nc;
    b->s.col0 = col0;
    b->s.xr = b->mem;
    b->s.xi = b->mem + nh * nr * nc;
    b->s.rr = b->mem + 2 * nh * nr * nc;
    b->s.ri = b->s.rr + nh * nr;
    return 0;
}

void rq_enum_work_free(work *w)
{
    if (!w) return;
    rq_free(w->Z);
    rq_free(w->S);
    rq_free(w->Y);
    rq_free(w->ZY);
    rq_free(w->T);
    rq_free(w->g);
    rq_free(w->tmp);
    memset(w, 0, sizeof *w);
}

size_t rq_enum_kmax(const plan *p)
{
    size_t k = 1;
    for (size_t s = 0; s < p->npass; s++)
        if (p->ks[s] > k) k = p->ks[s];
    return k;
}

int rq_enum_work_init(const plan *p, work *w)
{
    size_t nP = p->nP, nc = p->mcols + 1, k = rq_enum_kmax(p);
    memset(w, 0, sizeof *w);
    w->Z = rq_malloc((nP * nP + 1) * sizeof *w->Z);
    w->S = rq_malloc((nP * nP + 1) * sizeof *w->S);
    w->Y = rq_malloc((nP * nc + 1) * sizeof *w->Y);
    w->ZY = rq_malloc((nP * nc + 1) * sizeof *w->ZY);
    w->T = rq_malloc((p->nS * nc + 1) * sizeof *w->T);
    w->g = rq_malloc((k * (k + nc) + 2 * k * k + 1) * sizeof *w->g);
    w->tmp = rq_malloc((4 * k + 1) * sizeof *w->tmp);
    if (!w->Z || !w->S || !w->Y || !w->ZY || !w->T || !w->g || !w->tmp) {
        rq_enum_work_free(w);
        return -1;
    }
    return 0;
}

static void seat_list(const plan *p, const unsigned char *occ, char *buf, size_t n)
{
    size_t off = 0;
    buf[0] = '\0';
    for (size_t s = 0; s < p->npass && off + 1 < n; s++)
        if (occ[s]) {
            int w = snprintf(buf + off, n - off, "%s%s", off ? "," : "", p->st->seat[p->pass[s]].name);
            if (w < 0) break;
            off += (size_t)w;
        }
    if (!off) snprintf(buf, n, "(none)");
}

/* Name the seated passengers after the message of a refused interface
 * system (the same text as one snprintf of the whole, truncation too). */
static void with_passengers(const plan *p, const unsigned char *occ, char *err, size_t errlen)
{
    char seats[256];
    if (!errlen) return;
    seat_list(p, occ, seats, sizeof seats);
    size_t n = strlen(err);
    snprintf(err + n, errlen - n, " with passengers in %s", seats);
}

/* The state of occupancy occ (per passenger seat) from scratch, columns
 * col0 … mcols-1: Z_PP assembled, I + H_PP Z_PP factored (zgetrf), then
 * u for the loads and for unit forces at the columns' channels. */
rq_status rq_enum_fresh(const plan *p, size_t conf, const unsigned char *occ, size_t col0, work *w, const state *out,
                       char *err, size_t errlen)
{
    size_t nP = p->nP, nS = p->nS, nr = nP + nS, nc = p->mcols - col0 + 1, NR = p->nrows;
    w->fresh++;
    for (size_t h = 0; h < p->nh; h++) {
        const rq_cplx *G = p->ifc->G + h * nr * (nP + p->nL);
        memcpy(w->Z, p->Z0[conf] + h * nP * nP, nP * nP * sizeof *w->Z);
        for (size_t s = 0; s < p->npass; s++) {
            size_t k = p->ks[s], c0 = p->cstart[s];
            if (!occ[s] || !k) continue;
            const rq_cplx *D = p->dz[s] + h * k * k;
            for (size_t b = 0; b < k; b++)
                for (size_t a = 0; a < k; a++) w->Z[p->colP[c0 + a] + p->colP[c0 + b] * nP] += D[a + b * k];
        }
        rq_zlu lu;
        rq_status rc = rq_interface_factor(p->st, p->ifc, conf, h, w->Z, w->S, &lu, err, errlen);
        if (rc != RQ_OK) {
            rq_zlu_free(&lu);
            if (rc == RQ_ERR_NUMERIC) with_passengers(p, occ, err, errlen);
            return rc;
        }
        for (size_t j = 0; j + 1 < nc; j++) memcpy(w->Y + j * nP, G + p->colP[col0 + j] * nr, nP * sizeof *w->Y);
        memcpy(w->Y + (nc - 1) * nP, p->u0 + h * nP, nP * sizeof *w->Y);
        rq_la_err le = rq_zlu_solve(&lu, nc, w->Y, nP);
        rq_zlu_free(&lu);
        if (le != RQ_LA_OK) return le == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
        /* sensors: y_S = H_SL f + H_SP (g - Z u) */
        rq_la_zgemm('N', 'N', nP, nc, nP, 1.0, w->Z, nP, w->Y, nP, 0.0, w->ZY, nP);
        if (nS) rq_la_zgemm('N', 'N', nS, nc, nP, 1.0, G + nP, nr, w->ZY, nP, 0.0, w->T, nS);
        for (size_t j = 0; j < nc; j++) {
            double *xr, *xi;
            if (j + 1 < nc) {
                xr = col_r(p, out, h, col0 + j);
                xi = col_i(p, out, h, col0 + j);
            } else {
                xr = out->rr + h * NR;
                xi = out->ri + h * NR;
            }
            const rq_cplx *y = w->Y + j * nP;
            for (size_t i = 0; i < p->nchan; i++) {
                xr[i] = creal(y[p->rowP[i]]);
                xi[i] = cimag(y[p->rowP[i]]);
            }
            for (size_t q = 0; q < nS; q++) {
                rq_cplx v = (j + 1 < nc ? G[nP + q + p->colP[col0 + j] * nr] : p->y0[h * nS + q]) - w->T[q + j * nS];
                xr[p->nchan + q] = creal(v);
                xi[p->nchan + q] = cimag(v);
            }
            for (size_t i = p->nchan + nS; i < NR; i++) xr[i] = xi[i] = 0.0;
        }
    }
    return RQ_OK;
}

/* G = (I + sign D P)^-1 sign D for seat s at harmonic h, P = X[rows, cols]
 * of the seat (k x k, from the columns pr/pi with row stride 1 and column
 * stride ld).  Gaussian elimination with partial pivoting; -1 when a pivot
 * is below CANCEL_LIMIT of the matrix's scale (cancellation). */
int rq_enum_gamma(const plan *p, size_t s, int sign, size_t h, const double *const *pr, const double *const *pi,
                    rq_cplx *Gm, rq_cplx *M)
{
    size_t k = p->ks[s], c0 = p->cstart[s];
    const rq_cplx *D = p->dz[s] + h * k * k;
    if (k == 1) {
        /* the common vertical seat: scalars, no hypot */
        size_t row = p->colrow[c0];
        double dr = sign * creal(D[0]), di = sign * cimag(D[0]), pr0 = pr[0][row], pi0 = pi[0][row];
        double er = dr * pr0 - di * pi0, ei = dr * pi0 + di * pr0; /* sign D P */
        double mr = 1.0 + er, mi = ei, m2 = mr * mr + mi * mi, e2 = er * er + ei * ei;
        double sc2 = e2 > 1.0 ? e2 : 1.0;
        if (!(m2 > CANCEL_LIMIT * CANCEL_LIMIT * sc2)) return -1;
        Gm[0] = CMPLX((dr * mr + di * mi) / m2, (di * mr - dr * mi) / m2);
        (void)M;
        return 0;
    }
    double sc = 1.0;
    for (size_t b = 0; b < k; b++)
        for (size_t a = 0; a < k; a++) {
            rq_cplx acc = 0;
            for (size_t e = 0; e < k; e++) {
                size_t row = p->colrow[c0 + e];
                acc += D[a + e * k] * CMPLX(pr[b][row], pi[b][row]);
            }
            acc *= sign;
            sc = fmax(sc, cabs(acc));
            M[a + b * k] = (a == b ? 1.0 : 0.0) + acc;
            Gm[a + b * k] = sign * D[a + b * k];
        }
    for (size_t c = 0; c < k; c++) {
        size_t piv = c;
        for (size_t i = c + 1; i < k; i++)
            if (cabs(M[i + c * k]) > cabs(M[piv + c * k])) piv = i;
        if (!(cabs(M[piv + c * k]) > CANCEL_LIMIT * sc)) return -1;
        if (piv != c)
            for (size_t j = 0; j < k; j++) {
                rq_cplx t = M[c + j * k];
                M[c + j * k] = M[piv + j * k];
                M[piv + j * k] = t;
                t = Gm[c + j * k];
                Gm[c + j * k] = Gm[piv + j * k];
                Gm[piv + j * k] = t;
            }
        for (size_t i = c + 1; i < k; i++) {
            rq_cplx l = M[i + c * k] / M[c + c * k];
            for (size_t j = c; j < k; j++) M[i + j * k] -= l * M[c + j * k];
            for (size_t j = 0; j < k; j++) Gm[i + j * k] -= l * Gm[c + j * k];
        }
    }
    for (size_t c = k; c-- > 0;)
        for (size_t j = 0; j < k; j++) {
            rq_cplx acc = Gm[c + j * k];
            for (size_t e = c + 1; e < k; e++) acc -= M[c + e * k] * Gm[e + j * k];
            Gm[c + j * k] = acc / M[c + c * k];
        }
    return 0;
}

/* out = in - x c over n rows (n a multiple of 4), out not overlapping in
 * or x: the hot loop of the enumeration, unrolled so that the compiler's
 * basic-block vectoriser pairs the lanes. */
static void axpy1(size_t n, const double *restrict xr, const double *restrict xi, double cr, double ci,
                  const double *restrict inr, const double *restrict ini, double *restrict outr,
                  double *restrict outi)
{
    for (size_t i = 0; i < n; i += 4) {
        double a0 = xr[i], a1 = xr[i + 1], a2 = xr[i + 2], a3 = xr[i + 3];
        double b0 = xi[i], b1 = xi[i + 1], b2 = xi[i + 2], b3 = xi[i + 3];
        outr[i] = inr[i] - (a0 * cr - b0 * ci);
        outr[i + 1] = inr[i + 1] - (a1 * cr - b1 * ci);
        outr[i + 2] = inr[i + 2] - (a2 * cr - b2 * ci);
        outr[i + 3] = inr[i + 3] - (a3 * cr - b3 * ci);
        outi[i] = ini[i] - (a0 * ci + b0 * cr);
        outi[i + 1] = ini[i + 1] - (a1 * ci + b1 * cr);
        outi[i + 2] = ini[i + 2] - (a2 * ci + b2 * cr);
        outi[i + 3] = ini[i + 3] - (a3 * ci + b3 * cr);
    }
}

/* out = in - sum_a x_a coef_a over n rows; out may be in (element by
 * element), never one of the x_a. */
void rq_enum_axpy(size_t n, size_t k, const double *const *xr, const double *const *xi, const rq_cplx *coef,
                   const double *inr, const double *ini, double *outr, double *outi, int distinct)
{
    if (k == 1) {
        if (distinct) {
            axpy1(n, xr[0], xi[0], creal(coef[0]), cimag(coef[0]), inr, ini, outr, outi);
            return;
        }
        const double *ar = xr[0], *ai = xi[0];
        double cr = creal(coef[0]), ci = cimag(coef[0]);
        for (size_t i = 0; i < n; i++) {
            double vr = ar[i], vi = ai[i], pr = inr[i], pi = ini[i];
            outr[i] = pr - (vr * cr - vi * ci);
            outi[i] = pi - (vr * ci + vi * cr);
        }
        return;
    }
    for (size_t i = 0; i < n; i++) {
        double sr = inr[i], si = ini[i];
        for (size_t a = 0; a < k; a++) {
            double vr = xr[a][i], vi = xi[a][i], cr = creal(coef[a]), ci = cimag(coef[a]);
            sr -= vr * cr - vi * ci;
            si -= vr * ci + vi * cr;
        }
        outr[i] = sr;
        outi[i] = si;
    }
}

/* Seat (sign +1) or vacate (-1) passenger seat s: out gets columns
 * [keep0, mcols) and r.  out may be in (in place, keep0 <= cstart[s]: the
 * seat's own columns then become X[:, s] (I - G P_ss)); otherwise out must
 * not overlap in and keep0 >= cstart[s + 1].  Returns -1 (nothing written
 * when out != in) when the capacitance matrix is too ill-conditioned. */
/* The seat's own columns after the update, X[:, s] (I - G P_ss), row by
 * row (they may be the columns being read: t holds a row, 2 k values); R
 * is k x k scratch. */
static void keep_own(const plan *p, const double *const *Xr, const double *const *Xi, size_t s, size_t h,
                     const rq_cplx *Gm, rq_cplx *R, const state *out, double *t)
{
    size_t k = p->ks[s], c0 = p->cstart[s], nr = p->nrows;
    for (size_t b = 0; b < k; b++)
        for (size_t a = 0; a < k; a++) {
            rq_cplx acc = a == b ? 1.0 : 0.0;
            for (size_t e = 0; e < k; e++)
                acc -= Gm[a + e * k] * CMPLX(Xr[b][p->colrow[c0 + e]], Xi[b][p->colrow[c0 + e]]);
            R[a + b * k] = acc;
        }
    for (size_t i = 0; i < nr; i++) {
        for (size_t b = 0; b < k; b++) {
            rq_cplx acc = 0;
            for (size_t a = 0; a < k; a++) acc += CMPLX(Xr[a][i], Xi[a][i]) * R[a + b * k];
            t[2 * b] = creal(acc);
            t[2 * b + 1] = cimag(acc);
        }
        for (size_t b = 0; b < k; b++) {
            col_r(p, out, h, c0 + b)[i] = t[2 * b];
            col_i(p, out, h, c0 + b)[i] = t[2 * b + 1];
        }
    }
}

int rq_enum_update(const plan *p, const state *in, size_t s, int sign, size_t keep0, const state *out, work *w)
{
    size_t k = p->ks[s], c0 = p->cstart[s], nr = p->nrows;
    const double *Xr[KMAX], *Xi[KMAX];
    rq_cplx *Gm = w->g, *M = w->g + k * k, *coef = w->g + 2 * k * k;
    for (size_t h = 0; h < p->nh; h++) {
        for (size_t a = 0; a < k; a++) {
            Xr[a] = col_r(p, in, h, c0 + a);
            Xi[a] = col_i(p, in, h, c0 + a);
        }
        if (rq_enum_gamma(p, s, sign, h, Xr, Xi, Gm, M) != 0) return -1;
        /* columns other than the seat's own */
        for (size_t j = keep0; j < p->mcols; j++) {
            if (j >= c0 && j < c0 + k) continue;
            const double *jr = col_r(p, in, h, j), *ji = col_i(p, in, h, j);
            rq_enum_gcoef(p, c0, k, Gm, jr, ji, coef);
            rq_enum_axpy(nr, k, Xr, Xi, coef, jr, ji, col_r(p, out, h, j), col_i(p, out, h, j), out != in);
        }
        /* the response */
        const double *rr = in->rr + h * nr, *ri = in->ri + h * nr;
        rq_enum_gcoef(p, c0, k, Gm, rr, ri, coef);
        rq_enum_axpy(nr, k, Xr, Xi, coef, rr, ri, out->rr + h * nr, out->ri + h * nr, out != in);
        if (keep0 <= c0) keep_own(p, Xr, Xi, s, h, Gm, M, out, w->tmp);
    }
    return 0;
}

/* a_v^2 of a seat in one state from the responses r (rr, ri). */
double rq_enum_seat_av2(const plan *p, const rseat *q, int occupied, const double *rr, const double *ri)
{
    const zcoef *z = &q->z[occupied];
    size_t nr = p->nrows;
    double sum = 0;
    if (p->ng == p->nh) {
        /* distinct frequencies: sum of squares per harmonic */
        for (size_t h = 0; h < p->nh; h++) {
            const double *Rr = rr + h * nr, *Ri = ri + h * nr;
            const double *cr = z->cr + h * z->n, *ci = z->ci + h * z->n;
            double zr = 0, zi = 0;
            for (size_t k = 0; k < z->n; k++) {
                double vr = Rr[z->row[k]], vi = Ri[z->row[k]];
                zr += cr[k] * vr - ci[k] * vi;
                zi += cr[k] * vi + ci[k] * vr;
            }
            double xr = Rr[q->sxr], xi = Ri[q->sxr], yr = Rr[q->syr], yi = Ri[q->syr];
            sum += zr * zr + zi * zi + q->w2[2 * h] * (xr * xr + xi * xi) + q->w2[2 * h + 1] * (yr * yr + yi * yi);
        }
        return sum;
    }
    for (size_t g = 0; g < p->ng; g++) {
        double zr = 0, zi = 0, xr = 0, xi = 0, yr = 0, yi = 0;
        for (size_t t = p->gstart[g]; t < p->gstart[g + 1]; t++) {
            size_t h = p->glist[t];
            const double *Rr = rr + h * nr, *Ri = ri + h * nr;
            const double *cr = z->cr + h * z->n, *ci = z->ci + h * z->n;
            for (size_t k = 0; k < z->n; k++) {
                double vr = Rr[z->row[k]], vi = Ri[z->row[k]];
                zr += cr[k] * vr - ci[k] * vi;
                zi += cr[k] * vi + ci[k] * vr;
            }
            if (q->sx >= 0) {
                xr += p->wx[h] * Rr[q->sx];
                xi += p->wx[h] * Ri[q->sx];
            }
            if (q->sy >= 0) {
                yr += p->wy[h] * Rr[q->sy];
                yi += p->wy[h] * Ri[q->sy];
            }
        }
        sum += zr * zr + zi * zi + xr * xr + xi * xi + yr * yr + yi * yi;
    }
    return sum;
}

/* PI (Eq. 16) of occupancy occ (per passenger seat) from its responses. */
double rq_enum_rate_pi(const plan *p, const state *S, const unsigned char *occ)
{
    double sum = 0;
    size_t n = p->ncrew;
    for (size_t c = 0; c < p->ncrew; c++) sum += rq_enum_seat_av2(p, &p->rs[p->crew[c]], 1, S->rr, S->ri);
    for (size_t s = 0; s < p->npass; s++)
        if (occ[s]) {
            sum += rq_enum_seat_av2(p, &p->rs[p->pass[s]], 1, S->rr, S->ri);
            n++;
        }
    return n ? sqrt(sum) / (double)n : 0.0;
}

/* Relative difference of two states' responses (largest over rows and
 * harmonics, against the largest response of b). */
double rq_enum_resp_diff(const plan *p, const state *a, const state *b)
{
    double num = 0, den = 0;
    for (size_t i = 0; i < p->nh * p->nrows; i++) {
        num = fmax(num, hypot(a->rr[i] - b->rr[i], a->ri[i] - b->ri[i]));
        den = fmax(den, hypot(b->rr[i], b->ri[i]));
    }
    return den > 0 ? num / den : num;
}

/* Apply a change to the full state in place; a fresh solve when the
 * update is ill-conditioned.  occ is the occupancy after the change. */
rq_status rq_enum_change(const plan *p, size_t conf, state *S, size_t s, int sign, const unsigned char *occ, work *w,
                        char *err, size_t errlen)
{
    if (!p->ks[s]) return RQ_OK;
    if (rq_enum_update(p, S, s, sign, 0, S, w) == 0) return RQ_OK;
    w->fallbacks++;
    return rq_enum_fresh(p, conf, occ, 0, w, S, err, errlen);
}
