/*
 * network.c — evaluating a compiled network (runtime/network.h): the
 * accessors of rideq.h, the dynamic stiffness at the ports, the response of
 * every DOF and output to port motion, the frequency response per unit port
 * acceleration, export of the state space, and free.
 *
 * The frequency-domain path never forms the state space: it factors
 * Z_ii(s) = s^2 M_ii + s C_ii + K_ii and returns Z_bb - Z_bi Z_ii^-1 Z_ib,
 * exact for massless nodes too (docs/networks.md "Compilation").
 */
#include "network.h"

#include <complex.h>
#include <errno.h>
#include <math.h>
#include <string.h>

#include "export.h"
#include "mem.h"

#define RQ_PI 3.14159265358979323846

const char *const rq_quantity_names[4] = {"displacement", "velocity", "acceleration", "force"};

/* Allocation count of at least one element. */
static size_t one(size_t k) { return k ? k : 1; }

void rq_network_free_strv(char **v, size_t n)
{
    if (!v) return;
    for (size_t i = 0; i < n; i++) rq_free(v[i]);
    rq_free(v);
}

void rq_network_free(rq_network *net)
{
    if (!net) return;
    rq_free(net->name);
    rq_free(net->M);
    rq_free(net->C);
    rq_free(net->K);
    rq_network_free_strv(net->dof_node, net->n);
    rq_network_free_strv(net->dof_comp, net->n);
    rq_free(net->port);
    rq_network_free_strv(net->port_label, net->nb);
    rq_free(net->bidx);
    rq_free(net->iidx);
    rq_network_free_strv(net->out_name, net->ny);
    rq_free(net->out_q);
    rq_free(net->out_dof);
    rq_free(net->A);
    rq_free(net->B);
    rq_free(net->Cy);
    rq_free(net->Dy);
    rq_network_free_strv(net->state_name, net->nx);
    rq_network_free_strv(net->input_name, net->nu);
    rq_free(net->in_port);
    rq_free(net->in_order);
    rq_free(net->modes);
    rq_free(net->real);
    rq_free(net);
}

/* ---- accessors ----------------------------------------------------------------------------- */

const char *rq_network_name(const rq_network *net) { return net->name; }
int rq_network_is_3d(const rq_network *net) { return net->is3d; }
size_t rq_network_dof_count(const rq_network *net) { return net->n; }
const char *rq_network_dof_node(const rq_network *net, size_t dof) { return dof < net->n ? net->dof_node[dof] : NULL; }
const char *rq_network_dof_comp(const rq_network *net, size_t dof) { return dof < net->n ? net->dof_comp[dof] : NULL; }

long rq_network_find_dof(const rq_network *net, const char *node, const char *comp)
{
    for (size_t j = 0; j < net->n; j++)
        if (strcmp(net->dof_node[j], node) == 0 && strcmp(net->dof_comp[j], comp) == 0) return (long)j;
    return -1;
}

size_t rq_network_port_count(const rq_network *net) { return net->nb; }
const char *rq_network_port_label(const rq_network *net, size_t p) { return p < net->nb ? net->port_label[p] : NULL; }
const char *rq_network_port_node(const rq_network *net, size_t p) { return p < net->nb ? net->dof_node[net->bidx[p]] : NULL; }
const char *rq_network_port_comp(const rq_network *net, size_t p) { return p < net->nb ? net->dof_comp[net->bidx[p]] : NULL; }
size_t rq_network_port_dof(const rq_network *net, size_t p) { return p < net->nb ? net->bidx[p] : (size_t)-1; }

long rq_network_find_port(const rq_network *net, const char *label)
{
    long hit = -1;
    int nhits = 0;
    for (size_t k = 0; k < net->nb; k++) {
        if (strcmp(net->port_label[k], label) == 0) return (long)k;
        if (strcmp(net->dof_node[net->bidx[k]], label) == 0) {
            hit = (long)k;
            nhits++;
        }
    }
    return nhits == 1 ? hit : -1;
}

size_t rq_network_output_count(const rq_network *net) { return net->ny; }
const char *rq_network_output_name(const rq_network *net, size_t o) { return o < net->ny ? net->out_name[o] : NULL; }
rq_net_quantity rq_network_output_quantity(const rq_network *net, size_t o) { return (rq_net_quantity)net->out_q[o]; }
size_t rq_network_output_dof(const rq_network *net, size_t o) { return net->out_dof[o]; }

long rq_network_find_output(const rq_network *net, const char *name)
{
    for (size_t o = 0; o < net->ny; o++)
        if (strcmp(net->out_name[o], name) == 0) return (long)o;
    return -1;
}

const char *rq_net_quantity_name(rq_net_quantity q)
{
    return (unsigned)q < 4 ? rq_quantity_names[q] : "unknown";
}

void rq_network_statespace(const rq_network *net, rq_statespace_view *ss)
{
    ss->nx = net->nx;
    ss->nu = net->nu;
    ss->ny = net->ny;
    ss->A = net->A;
    ss->B = net->B;
    ss->C = net->Cy;
    ss->D = net->Dy;
    ss->lda = ss->ldb = net->nx ? net->nx : 1;
    ss->ldc = ss->ldd = net->ny ? net->ny : 1;
}

const char *rq_network_state_name(const rq_network *net, size_t i) { return i < net->nx ? net->state_name[i] : NULL; }
const char *rq_network_input_name(const rq_network *net, size_t i) { return i < net->nu ? net->input_name[i] : NULL; }
size_t rq_network_input_port(const rq_network *net, size_t i) { return net->in_port[i]; }
int rq_network_input_order(const rq_network *net, size_t i) { return net->in_order[i]; }

size_t rq_network_modes(const rq_network *net, const rq_net_mode **modes)
{
    if (modes) *modes = net->modes;
    return net->nmodes;
}

size_t rq_network_real_poles(const rq_network *net, const double **poles)
{
    if (poles) *poles = net->real;
    return net->nreal;
}

size_t rq_network_rigid_body_modes(const rq_network *net) { return net->nrigid; }
size_t rq_network_zero_poles(const rq_network *net) { return net->nzero; }

/* ---- frequency domain ---------------------------------------------------------------------- */

/*
 * Z_PP(s) into Z (nb-by-nb, ld ldz) and, when T is given, the internal
 * motions per unit port motion T = -Z_ii^-1 Z_ib (ni-by-nb, ld ni).
 */
static rq_status zsolve(const rq_network *net, rq_cplx s, rq_cplx *Z, size_t ldz, rq_cplx *T,
                        double *rcond)
{
    const size_t n = net->n, nb = net->nb, ni = net->ni;
    rq_cplx s2 = s * s;
    rq_cplx *Zii = rq_malloc(one(ni * ni) * sizeof *Zii);
    rq_cplx *Zib = rq_malloc(one(ni * nb) * sizeof *Zib);
    rq_cplx *Zbi = rq_malloc(one(ni * nb) * sizeof *Zbi);
    rq_zlu lu = {0};
    rq_status st = RQ_OK;
    if (!Zii || !Zib || !Zbi) {
        st = RQ_ERR_NOMEM;
        goto out;
    }
#define ZE(a, b) (s2 * RQ_IJ(net->M, n, a, b) + s * RQ_IJ(net->C, n, a, b) + RQ_IJ(net->K, n, a, b))
    for (size_t j = 0; j < ni; j++)
        for (size_t i = 0; i < ni; i++) RQ_IJ(Zii, ni, i, j) = ZE(net->iidx[i], net->iidx[j]);
    for (size_t j = 0; j < nb; j++)
        for (size_t i = 0; i < ni; i++) {
            RQ_IJ(Zib, ni, i, j) = ZE(net->iidx[i], net->bidx[j]);
            RQ_IJ(Zbi, nb, j, i) = ZE(net->bidx[j], net->iidx[i]);
        }
    for (size_t j = 0; j < nb; j++)
        for (size_t i = 0; i < nb; i++) RQ_IJ(Z, ldz, i, j) = ZE(net->bidx[i], net->bidx[j]);
#undef ZE
    rq_la_err e = rq_zlu_factor(&lu, ni, Zii, ni);
    if (rcond) *rcond = lu.rcond;
    if (e == RQ_LA_NOMEM) {
        st = RQ_ERR_NOMEM;
        goto out;
    }
    if (e != RQ_LA_OK || lu.rcond < RQ_LA_RCOND_MIN) {
        st = RQ_ERR_NUMERIC;
        goto out;
    }
    e = rq_zlu_solve(&lu, nb, Zib, ni); /* Zib := Z_ii^-1 Z_ib */
    if (e) {
        st = e == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
        goto out;
    }
    rq_la_zgemm('N', 'N', nb, nb, ni, -1.0, Zbi, nb, Zib, ni, 1.0, Z, ldz);
    if (T)
        for (size_t k = 0; k < ni * nb; k++) T[k] = -Zib[k];
out:
    rq_zlu_free(&lu);
    rq_free(Zii);
    rq_free(Zib);
    rq_free(Zbi);
    return st;
}

rq_status rq_network_dynstiff(const rq_network *net, double s_re, double s_im, double *Z,
                              size_t ldz, double *rcond)
{
    if (ldz < net->nb) ldz = net->nb;
    return zsolve(net, s_re + I * s_im, (rq_cplx *)(void *)Z, ldz, NULL, rcond);
}

static rq_cplx ipow(rq_cplx s, int k)
{
    rq_cplx r = 1.0;
    if (k >= 0)
        while (k-- > 0) r *= s;
    else
        while (k++ < 0) r /= s;
    return r;
}

rq_status rq_network_response(const rq_network *net, double s_re, double s_im, const double *xp,
                              double *x, double *y)
{
    const size_t nb = net->nb, ni = net->ni;
    rq_cplx s = s_re + I * s_im;
    const rq_cplx *xb = (const rq_cplx *)(const void *)xp;
    rq_cplx *Z = rq_malloc(one(nb * nb) * sizeof *Z);
    rq_cplx *T = rq_malloc(one(ni * nb) * sizeof *T);
    rq_cplx *xa = rq_calloc(net->n ? net->n : 1, sizeof *xa);
    rq_status st = RQ_ERR_NOMEM;
    if (!Z || !T || !xa) goto out;
    st = zsolve(net, s, Z, nb, T, NULL);
    if (st) goto out;
    for (size_t k = 0; k < nb; k++) xa[net->bidx[k]] = xb[k];
    for (size_t i = 0; i < ni; i++) {
        rq_cplx v = 0.0;
        for (size_t k = 0; k < nb; k++) v += RQ_IJ(T, ni, i, k) * xb[k];
        xa[net->iidx[i]] = v;
    }
    if (x) memcpy(x, xa, net->n * sizeof *xa);
    if (y) {
        rq_cplx *yc = (rq_cplx *)(void *)y;
        for (size_t o = 0; o < net->ny; o++) {
            if (net->out_q[o] == RQ_Q_FORCE) {
                size_t p = 0;
                while (net->bidx[p] != net->out_dof[o]) p++;
                rq_cplx v = 0.0;
                for (size_t k = 0; k < nb; k++) v += RQ_IJ(Z, nb, p, k) * xb[k];
                yc[o] = v;
            } else {
                yc[o] = xa[net->out_dof[o]] * ipow(s, (int)net->out_q[o]);
            }
        }
    }
out:
    rq_free(Z);
    rq_free(T);
    rq_free(xa);
    return st;
}

rq_status rq_network_frf(const rq_network *net, size_t drive, size_t nf, const double *freq_hz,
                         double *re, double *im, size_t ld, size_t *fail_index)
{
    const size_t nb = net->nb, ni = net->ni;
    if (drive >= nb || ld < net->ny) return RQ_ERR_INPUT;
    rq_cplx *Z = rq_malloc(one(nb * nb) * sizeof *Z);
    rq_cplx *T = rq_malloc(one(ni * nb) * sizeof *T);
    size_t *ipos = rq_malloc((net->n ? net->n : 1) * sizeof *ipos);
    rq_status st = RQ_ERR_NOMEM;
    if (!Z || !T || !ipos) goto out;
    for (size_t j = 0; j < net->n; j++) ipos[j] = (size_t)-1;
    for (size_t i = 0; i < ni; i++) ipos[net->iidx[i]] = i;
    st = RQ_OK;
    for (size_t f = 0; f < nf; f++) {
        if (!(freq_hz[f] > 0.0) || !(freq_hz[f] <= RQ_FREQ_MAX_HZ)) {
            st = RQ_ERR_INPUT;
            if (fail_index) *fail_index = f;
            goto out;
        }
        rq_cplx s = I * (2.0 * RQ_PI * freq_hz[f]);
        st = zsolve(net, s, Z, nb, T, NULL);
        if (st) {
            if (fail_index) *fail_index = f;
            goto out;
        }
        /* port motion e_drive / s^2 (unit acceleration) */
        for (size_t o = 0; o < net->ny; o++) {
            size_t d = net->out_dof[o];
            rq_cplx v;
            if (net->out_q[o] == RQ_Q_FORCE) {
                size_t p = 0;
                while (net->bidx[p] != d) p++;
                v = RQ_IJ(Z, nb, p, drive) / (s * s);
            } else {
                rq_cplx base = ipos[d] != (size_t)-1 ? RQ_IJ(T, ni, ipos[d], drive)
                                                     : (d == net->bidx[drive] ? 1.0 : 0.0);
                v = base * ipow(s, (int)net->out_q[o] - 2);
            }
            re[o + f * ld] = creal(v);
            im[o + f * ld] = cimag(v);
        }
    }
out:
    rq_free(Z);
    rq_free(T);
    rq_free(ipos);
    return st;
}

/* Estimated condition of the port forces (rideq.h): the first-order change
 * of Z_c = Z_bb - Z_bi Z_ii^-1 Z_ib under Z -> Z + dZ is Phi^T dZ Phi with
 * Phi = [I; T], T = -Z_ii^-1 Z_ib (Psi^T dZ Phi for an unsymmetric K, which
 * |Phi| on both sides approximates), and |dZ| <= u (|s^2 M| + |s C| + |K|)
 * entrywise for rounding u of the entries.  The scale it is relative to is
 * the larger of the forces and the inertia forces |Phi|^T |s^2 M| |Phi|, so
 * that a force that is small by design (an antiresonance, an isolator)
 * is not called ill-conditioned for being small. */
rq_status rq_network_frf_cond(const rq_network *net, size_t drive, size_t nf, const double *freq_hz,
                              double *cond, size_t *fail_index)
{
    const size_t n = net->n, nb = net->nb, ni = net->ni;
    if (drive >= nb) return RQ_ERR_INPUT;
    rq_cplx *Z = rq_malloc(one(nb * nb) * sizeof *Z);
    rq_cplx *T = rq_malloc(one(ni * nb) * sizeof *T);
    double *phi = rq_malloc(one(n) * sizeof *phi), *w = rq_malloc(one(n) * sizeof *w);
    rq_status st = RQ_ERR_NOMEM;
    if (!Z || !T || !phi || !w) goto out;
    st = RQ_OK;
    for (size_t f = 0; f < nf; f++) {
        if (!(freq_hz[f] > 0.0) || !(freq_hz[f] <= RQ_FREQ_MAX_HZ)) {
            st = RQ_ERR_INPUT;
            if (fail_index) *fail_index = f;
            goto out;
        }
        double om = 2.0 * RQ_PI * freq_hz[f];
        st = zsolve(net, I * om, Z, nb, T, NULL);
        if (st) {
            if (fail_index) *fail_index = f;
            goto out;
        }
        /* |Phi e_drive| over all DOFs, then w = (|s^2 M| + |s C| + |K|) |Phi e_drive| */
        for (size_t j = 0; j < n; j++) phi[j] = 0.0;
        phi[net->bidx[drive]] = 1.0;
        for (size_t i = 0; i < ni; i++) phi[net->iidx[i]] = cabs(RQ_IJ(T, ni, i, drive));
        double num = 0.0, den = 0.0;
        for (int pass = 0; pass < 2; pass++) { /* |Z| |Phi e|, then the inertia part |s^2 M| |Phi e| */
            for (size_t a = 0; a < n; a++) {
                double v = 0.0;
                for (size_t b = 0; b < n; b++)
                    v += (om * om * fabs(RQ_IJ(net->M, n, a, b)) +
                          (pass ? 0.0 : om * fabs(RQ_IJ(net->C, n, a, b)) + fabs(RQ_IJ(net->K, n, a, b)))) *
                         phi[b];
                w[a] = v;
            }
            for (size_t p = 0; p < nb; p++) {
                double v = w[net->bidx[p]]; /* row p of |Phi|^T: e_p at the ports, |T_p| inside */
                for (size_t i = 0; i < ni; i++) v += cabs(RQ_IJ(T, ni, i, p)) * w[net->iidx[i]];
                if (pass == 0 && v > num) num = v;
                if (pass == 1 && v > den) den = v;
            }
        }
        for (size_t p = 0; p < nb; p++)
            if (cabs(RQ_IJ(Z, nb, p, drive)) > den) den = cabs(RQ_IJ(Z, nb, p, drive));
        cond[f] = den > 0.0 ? num / den : num > 0.0 ? INFINITY : 1.0;
    }
out:
    rq_free(Z);
    rq_free(T);
    rq_free(phi);
    rq_free(w);
    return st;
}

/* ---- export -------------------------------------------------------------------------------- */

rq_status rq_network_export(const rq_network *net, const char *path)
{
    size_t len = strlen(path);
    const char *const *xs = (const char *const *)net->state_name;
    const char *const *us = (const char *const *)net->input_name;
    const char *const *ys = (const char *const *)net->out_name;
    size_t ldx = net->nx ? net->nx : 1, ldy = net->ny ? net->ny : 1;
    rq_export_matrix mats[4] = {
        {"A", net->A, net->nx, net->nx, ldx, xs, xs},
        {"B", net->B, net->nx, net->nu, ldx, xs, us},
        {"C", net->Cy, net->ny, net->nx, ldy, ys, xs},
        {"D", net->Dy, net->ny, net->nu, ldy, ys, us},
    };
    rq_export_names names[3] = {
        {"inputs", us, net->nu},
        {"outputs", ys, net->ny},
        {"states", xs, net->nx},
    };
    int rc;
    errno = 0;
    if (len > 4 && strcmp(path + len - 4, ".mat") == 0)
        rc = rq_export_mat(path, mats, 4, names, 3);
    else if (len > 4 && strcmp(path + len - 4, ".mtx") == 0)
        rc = rq_export_mtx(path, mats, 4, net->name);
    else
        return RQ_ERR_INPUT;
    if (rc == 0) return RQ_OK;
    return errno == ENOMEM ? RQ_ERR_NOMEM : RQ_ERR_IO;
}

size_t rq_net_matrices(const rq_network *net, const double **M, const double **C, const double **K)
{
    *M = net->M;
    *C = net->C;
    *K = net->K;
    return net->n;
}
