/*
 * net.h — internal interface of the network compiler (not installed).
 *
 *   elaborate.c  syntax tree of a `kind: network` document -> DOF graph,
 *                assembled M, C, K (rq_net_spec), structural diagnostics
 *   elements.c   element matrices and stamping (1-D, axial, beam, rotating)
 *   lower.c      rq_net_spec -> rq_network: partition, condensation, state
 *                space, modes, dynamic stiffness at the ports
 *
 * elements.c and lower.c do not depend on the front end (no rq_session), so
 * the numerics are tested by building rq_net_spec directly in C.  All
 * matrices are column-major with the leading dimension stated.
 */
#ifndef RQ_NET_H
#define RQ_NET_H

#include <stddef.h>

#include "la.h"
#include "network.h"
#include "rideq.h"

/* ---- DOFs ------------------------------------------------------------------ */

/* Components of a node's DOFs in a 3-D network, in this order. */
enum { RQ_DOF_X, RQ_DOF_Y, RQ_DOF_Z, RQ_DOF_RX, RQ_DOF_RY, RQ_DOF_RZ, RQ_DOF_NCOMP };
extern const char *const rq_dof_comp_names[RQ_DOF_NCOMP]; /* "x" ... "rz" */
/* Index of a component name, or -1. */
int rq_dof_comp_index(const char *name);

/* ---- element matrices and stamping (elements.c) ------------------------------- */

/* X += v * w w^T restricted to the DOFs idx[0..nw) (entries with idx < 0 are
 * fixed and skipped).  This is every two-terminal 1-D element: w holds +g_a
 * and -g_b, the directions in which the element sees its two ends, so that
 * w^T x is the element's extension. */
void rq_stamp_rank1(double *X, size_t ld, const long *idx, const double *w, size_t nw, double v);

/* X += [[E, -E], [-E, E]] over the DOF pairs (ia[0..1], ib[0..1]), E a 2x2
 * column-major block (not necessarily symmetric: rotating-frame circulatory
 * stiffness).  Negative indices are fixed DOFs. */
void rq_stamp_pair2(double *X, size_t ld, const long ia[2], const long ib[2], const double E[4]);

/* X += E (an m-by-m block, column-major, ld m) over the DOFs idx[0..m). */
void rq_stamp_block(double *X, size_t ld, const long *idx, size_t m, const double *E);

/* Properties of a 3-D Euler–Bernoulli beam (SI). */
typedef struct rq_beam_props {
    double EA, EIy, EIz, GJ;
    double mass_per_length;  /* rho A, kg/m */
    double polar_inertia;    /* rho (Iy + Iz), kg m^2/m: torsional inertia (0: none) */
} rq_beam_props;

typedef enum {
    RQ_BEAM_OK = 0,
    RQ_BEAM_ZERO_LENGTH,     /* the two ends coincide */
    RQ_BEAM_ORIENT_PARALLEL  /* the orientation vector is along the beam */
} rq_beam_err;

/* 12x12 global stiffness K and consistent mass M (column-major, ld 12) of a
 * beam from xa to xb, DOFs (x y z rx ry rz) of end a then end b.  orient
 * (NULL for the default) gives the local y direction; its part normal to
 * the beam is used.  Default: local z is the part of global Z normal to the
 * beam (global Y for a vertical beam is local y).  Przemieniecki (1968)
 * stiffness; consistent mass with axial, torsional (polar_inertia) and
 * translational bending inertia, without the rotary inertia of the
 * cross-section (Euler–Bernoulli). */
rq_beam_err rq_beam_matrices(const double xa[3], const double xb[3], const double *orient,
                             const rq_beam_props *p, double K[144], double M[144]);

/* ---- the assembled network (input of lower.c) --------------------------------------- */


/* A declared output: quantity of DOF dof (for RQ_Q_FORCE, dof is a port
 * DOF and the output is the force the host applies there). */
typedef struct rq_net_outspec {
    const char *name;
    rq_quantity quantity;
    size_t dof;
} rq_net_outspec;

/* Everything lower.c needs; all pointers are borrowed (rq_net_build copies
 * what it keeps).  n DOFs; M, C, K n-by-n with ld n (K may be unsymmetric:
 * circulatory terms; M and C must be symmetric).  port[j] != 0 for DOFs
 * whose motion the host prescribes.  dof_node/dof_comp name each DOF
 * (node name, component); label_comp != 0 writes port labels "node.comp"
 * (3-D) instead of "node" (1-D).  dof_hidden[j] != 0 for internal DOFs of
 * elements (Maxwell), which have no user-visible name. */
typedef struct rq_net_spec {
    const char *name;
    size_t n;
    const double *M, *C, *K;
    const unsigned char *port;
    const char *const *dof_node;
    const char *const *dof_comp;
    const unsigned char *dof_hidden; /* may be NULL */
    int label_comp;
    size_t nout;
    const rq_net_outspec *out;
} rq_net_spec;

/* Why lowering failed (besides out of memory). */
typedef enum rq_lower_why {
    RQ_LOWER_OK = 0,
    RQ_LOWER_NOMEM,
    RQ_LOWER_UNHELD,     /* massless DOFs with only springs have a singular stiffness */
    RQ_LOWER_MASS,       /* the mass matrix is not positive semidefinite */
    RQ_LOWER_DAMPING,    /* the damping matrix is not positive semidefinite */
    RQ_LOWER_NUMERIC     /* LAPACK failed (no convergence, non-finite values) */
} rq_lower_why;

#define RQ_LOWER_MAX_DOFS 8
typedef struct rq_lower_fail {
    rq_lower_why why;
    rq_la_err la;
    size_t ndofs;                   /* DOFs involved (largest components first) */
    size_t dofs[RQ_LOWER_MAX_DOFS];
} rq_lower_fail;

/* Lower spec into a compiled network (partition, condensation, state space,
 * modes).  On success *out owns copies of everything it needs; on failure
 * *out is NULL and fail (may be NULL) says why. */
rq_status rq_net_build(const rq_net_spec *spec, rq_network **out, rq_lower_fail *fail);

/* Elaborate and lower a resolved network document (elaborate.c); NULL after
 * reporting errors on s.  Used by `rideq check`, rq_network_compile_file
 * and, later, by studies that instantiate devices with their own params. */
struct rq_doc;
rq_network *rq_net_compile_doc(rq_session *s, const struct rq_doc *doc);

/* Tolerances (see docs/networks.md, "Modes"). */
#define RQ_NET_NULL_SV_REL   1e-12  /* scaled static stiffness: null singular values */
#define RQ_NET_MASS_REL      1e-12  /* eigenvalues of mass/damping blocks treated as zero */


#endif
