/*
 * elements.c — element matrices of the network compiler and their stamping
 * into the assembled M, C, K (see net.h).
 *
 * Every lumped element (spring, damper, inerter, and the parts of Kelvin,
 * Maxwell and axial struts) is a rank-one stamp v w w^T: w maps the DOFs to
 * the element's extension, so the same code serves 1-D elements (w = +1,
 * -1), inclined struts (w = +n, -n with n the unit vector from a to b) and
 * the hidden node of a Maxwell element.  The beam is the 3-D
 * Euler–Bernoulli element of Przemieniecki, "Theory of Matrix Structural
 * Analysis" (1968), ch. 5 and 11, with the consistent mass matrix.
 */
#include "net.h"

#include <math.h>
#include <string.h>

const char *const rq_dof_comp_names[RQ_DOF_NCOMP] = {"x", "y", "z", "rx", "ry", "rz"};

int rq_dof_comp_index(const char *name)
{
    for (int i = 0; i < RQ_DOF_NCOMP; i++)
        if (strcmp(name, rq_dof_comp_names[i]) == 0) return i;
    return -1;
}

void rq_stamp_rank1(double *X, size_t ld, const long *idx, const double *w, size_t nw, double v)
{
    for (size_t a = 0; a < nw; a++) {
        if (idx[a] < 0 || w[a] == 0.0) continue;
        for (size_t b = 0; b < nw; b++) {
            if (idx[b] < 0 || w[b] == 0.0) continue;
            RQ_IJ(X, ld, idx[a], idx[b]) += v * w[a] * w[b];
        }
    }
}

void rq_stamp_pair2(double *X, size_t ld, const long ia[2], const long ib[2], const double E[4])
{
    long idx[4] = {ia[0], ia[1], ib[0], ib[1]};
    for (int r = 0; r < 4; r++) {
        if (idx[r] < 0) continue;
        for (int c = 0; c < 4; c++) {
            if (idx[c] < 0) continue;
            double e = E[(r % 2) + 2 * (c % 2)];
            double sign = (r < 2) == (c < 2) ? 1.0 : -1.0;
            RQ_IJ(X, ld, idx[r], idx[c]) += sign * e;
        }
    }
}

void rq_stamp_block(double *X, size_t ld, const long *idx, size_t m, const double *E)
{
    for (size_t r = 0; r < m; r++) {
        if (idx[r] < 0) continue;
        for (size_t c = 0; c < m; c++) {
            if (idx[c] < 0) continue;
            RQ_IJ(X, ld, idx[r], idx[c]) += RQ_IJ(E, m, r, c);
        }
    }
}

/* ---- beam -------------------------------------------------------------------- */

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static int normalize3(double *v, double ref)
{
    double n = sqrt(dot3(v, v));
    if (!(n > 1e-9 * ref)) return -1;
    for (int i = 0; i < 3; i++) v[i] /= n;
    return 0;
}

/* Symmetric set of a local 12x12 matrix. */
static void sset(double *A, int i, int j, double v)
{
    A[i + 12 * j] = v;
    A[j + 12 * i] = v;
}

rq_beam_err rq_beam_matrices(const double xa[3], const double xb[3], const double *orient,
                             const rq_beam_props *p, double K[144], double M[144])
{
    double ex[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
    double L = sqrt(dot3(ex, ex));
    double scale = fabs(xa[0]) + fabs(xa[1]) + fabs(xa[2]) + fabs(xb[0]) + fabs(xb[1]) + fabs(xb[2]);
    if (!(L > 1e-12 * scale) || L == 0.0) return RQ_BEAM_ZERO_LENGTH;
    for (int i = 0; i < 3; i++) ex[i] /= L;

    double ey[3], ez[3];
    if (orient) {
        double v = sqrt(dot3(orient, orient));
        double d = dot3(orient, ex);
        for (int i = 0; i < 3; i++) ey[i] = orient[i] - d * ex[i];
        if (normalize3(ey, v) != 0) return RQ_BEAM_ORIENT_PARALLEL;
        cross3(ex, ey, ez);
    } else {
        static const double Z[3] = {0, 0, 1}, Y[3] = {0, 1, 0};
        double d = dot3(Z, ex);
        for (int i = 0; i < 3; i++) ez[i] = Z[i] - d * ex[i];
        if (normalize3(ez, 1.0) == 0 && fabs(d) < 1.0 - 1e-9) {
            cross3(ez, ex, ey);
        } else { /* vertical beam: local y is global Y */
            d = dot3(Y, ex);
            for (int i = 0; i < 3; i++) ey[i] = Y[i] - d * ex[i];
            if (normalize3(ey, 1.0) != 0) return RQ_BEAM_ORIENT_PARALLEL;
            cross3(ex, ey, ez);
        }
    }

    double Kl[144], Ml[144];
    memset(Kl, 0, sizeof Kl);
    memset(Ml, 0, sizeof Ml);
    double L2 = L * L, L3 = L2 * L;
    /* axial and torsion */
    double a = p->EA / L, t = p->GJ / L;
    sset(Kl, 0, 0, a), sset(Kl, 6, 6, a), sset(Kl, 0, 6, -a);
    sset(Kl, 3, 3, t), sset(Kl, 9, 9, t), sset(Kl, 3, 9, -t);
    /* bending in the local x-y plane (v, theta_z = dv/dx), EIz */
    double z12 = 12 * p->EIz / L3, z6 = 6 * p->EIz / L2, z4 = 4 * p->EIz / L, z2 = 2 * p->EIz / L;
    sset(Kl, 1, 1, z12), sset(Kl, 1, 5, z6), sset(Kl, 1, 7, -z12), sset(Kl, 1, 11, z6);
    sset(Kl, 5, 5, z4), sset(Kl, 5, 7, -z6), sset(Kl, 5, 11, z2);
    sset(Kl, 7, 7, z12), sset(Kl, 7, 11, -z6), sset(Kl, 11, 11, z4);
    /* bending in the local x-z plane (w, theta_y = -dw/dx), EIy */
    double y12 = 12 * p->EIy / L3, y6 = 6 * p->EIy / L2, y4 = 4 * p->EIy / L, y2 = 2 * p->EIy / L;
    sset(Kl, 2, 2, y12), sset(Kl, 2, 4, -y6), sset(Kl, 2, 8, -y12), sset(Kl, 2, 10, -y6);
    sset(Kl, 4, 4, y4), sset(Kl, 4, 8, y6), sset(Kl, 4, 10, y2);
    sset(Kl, 8, 8, y12), sset(Kl, 8, 10, y6), sset(Kl, 10, 10, y4);

    double m = p->mass_per_length * L, Ip = p->polar_inertia * L, c = m / 420.0;
    sset(Ml, 0, 0, m / 3), sset(Ml, 6, 6, m / 3), sset(Ml, 0, 6, m / 6);
    sset(Ml, 3, 3, Ip / 3), sset(Ml, 9, 9, Ip / 3), sset(Ml, 3, 9, Ip / 6);
    sset(Ml, 1, 1, 156 * c), sset(Ml, 1, 5, 22 * L * c), sset(Ml, 1, 7, 54 * c);
    sset(Ml, 1, 11, -13 * L * c), sset(Ml, 5, 5, 4 * L2 * c), sset(Ml, 5, 7, 13 * L * c);
    sset(Ml, 5, 11, -3 * L2 * c), sset(Ml, 7, 7, 156 * c), sset(Ml, 7, 11, -22 * L * c);
    sset(Ml, 11, 11, 4 * L2 * c);
    sset(Ml, 2, 2, 156 * c), sset(Ml, 2, 4, -22 * L * c), sset(Ml, 2, 8, 54 * c);
    sset(Ml, 2, 10, 13 * L * c), sset(Ml, 4, 4, 4 * L2 * c), sset(Ml, 4, 8, -13 * L * c);
    sset(Ml, 4, 10, -3 * L2 * c), sset(Ml, 8, 8, 156 * c), sset(Ml, 8, 10, 22 * L * c);
    sset(Ml, 10, 10, 4 * L2 * c);

    /* T = diag(R, R, R, R), R's rows the local axes in global components:
     * local = T global, so K_global = T^T K_local T. */
    double R[9];
    for (int j = 0; j < 3; j++) {
        R[0 + 3 * j] = ex[j];
        R[1 + 3 * j] = ey[j];
        R[2 + 3 * j] = ez[j];
    }
    double T[144];
    memset(T, 0, sizeof T);
    for (int b = 0; b < 4; b++)
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) T[(3 * b + i) + 12 * (3 * b + j)] = R[i + 3 * j];
    double W[144];
    rq_la_gemm('N', 'N', 12, 12, 12, 1.0, Kl, 12, T, 12, 0.0, W, 12);
    rq_la_gemm('T', 'N', 12, 12, 12, 1.0, T, 12, W, 12, 0.0, K, 12);
    rq_la_gemm('N', 'N', 12, 12, 12, 1.0, Ml, 12, T, 12, 0.0, W, 12);
    rq_la_gemm('T', 'N', 12, 12, 12, 1.0, T, 12, W, 12, 0.0, M, 12);
    /* Symmetrise against rounding so the mass stays exactly symmetric. */
    for (int i = 0; i < 12; i++)
        for (int j = 0; j < i; j++) {
            double k = 0.5 * (K[i + 12 * j] + K[j + 12 * i]);
            double mm = 0.5 * (M[i + 12 * j] + M[j + 12 * i]);
            K[i + 12 * j] = K[j + 12 * i] = k;
            M[i + 12 * j] = M[j + 12 * i] = mm;
        }
    return RQ_BEAM_OK;
}
