/*
 * network.h — a compiled (lowered) network as the runtime evaluates it
 * (not installed).
 *
 * compiler/lower.c builds it from an assembled M, C, K (partition,
 * condensation, state space, modes); runtime/network.c owns its
 * evaluation: the accessors of rideq.h, the dynamic stiffness at the ports
 * and the response of every DOF and output, the frequency response, export
 * and free.  The layout is plain data so the compiler can fill it and the
 * runtime can read it without either calling the other's code back.
 * Matrices are column-major; n-by-n ones have ld n.
 */
#ifndef RQ_NETWORK_H
#define RQ_NETWORK_H

#include <stddef.h>

#include "la.h"
#include "rideq.h"

/* The physical quantity of an output; the values are the power of s that
 * maps a displacement to it (force is special: a row of Z). */
typedef enum rq_quantity { RQ_Q_DISP, RQ_Q_VEL, RQ_Q_ACC, RQ_Q_FORCE } rq_quantity;
extern const char *const rq_quantity_names[4]; /* "displacement" ... "force" */

/* Every array is owned by the network and freed by rq_network_free;
 * strings are NUL-terminated copies. */
struct rq_network {
    char *name;
    int is3d;
    size_t n;
    double *M, *C, *K;
    char **dof_node, **dof_comp;
    unsigned char *port;
    size_t nb, ni;
    size_t *bidx, *iidx;
    char **port_label;
    /* outputs: nb port forces, then declared */
    size_t ny;
    char **out_name;
    rq_quantity *out_q;
    size_t *out_dof;
    /* state space */
    size_t nx, nu;
    double *A, *B, *Cy, *Dy;
    char **state_name, **input_name;
    size_t *in_port;
    int *in_order;
    /* modes */
    rq_net_mode *modes;
    size_t nmodes;
    double *real;
    size_t nreal, nrigid, nzero;
};

/* The assembled M, C, K of a compiled network (n-by-n, ld n, borrowed);
 * returns n.  The compiler composes seats with occupants and takes a
 * network as a structural plant through it. */
size_t rq_net_matrices(const rq_network *net, const double **M, const double **C, const double **K);

/* Free an array of n owned strings and the array (NULL is a no-op). */
void rq_network_free_strv(char **v, size_t n);

#endif
