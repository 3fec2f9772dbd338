/*
 * plant_param.h — parametric plants: state-space models given on a grid of
 * operating points and interpolated element-wise (not installed).
 *
 * plant_param.c elaborates `source: {parametric: ...}` (docs/studies.md);
 * plantc.c lends it the statespace reader.  The interpolation is linear in
 * the models, so it is computed as weights over the grid points of each
 * scheduling variable (rq_interp_weights) and the plant at the operating
 * point is sum_ij w1_i w2_j (A, B, C, D)_ij.
 */
#ifndef RQ_PLANT_PARAM_H
#define RQ_PLANT_PARAM_H

#include <stddef.h>

#include "front.h"
#include "matread.h"
#include "plant.h"

typedef enum { RQ_INTERP_LINEAR, RQ_INTERP_CUBIC } rq_interp;

/* Fewest grid values per variable the method needs: 2 (linear), 4 (cubic:
 * the two not-a-knot conditions need two interior knots). */
size_t rq_interp_min_points(rq_interp method);

/* Weights w[0..n-1] such that the interpolant through (x[i], y[i]) at xq is
 * sum_i w[i] y[i], for any data y.  x strictly increasing, n >=
 * rq_interp_min_points(method), x[0] <= xq <= x[n-1].  Linear: the two
 * neighbours.  Cubic: the not-a-knot cubic spline (de Boor, A Practical
 * Guide to Splines, 1978, ch. IV; MATLAB's spline, SciPy's CubicSpline
 * default), exact for cubic polynomials.  When xq equals a knot x[j], w is
 * exactly e_j.  Returns 0, or -1 when out of memory or the arguments are
 * outside the contract. */
int rq_interp_weights(rq_interp method, size_t n, const double *x, double xq, double *w);

/* The statespace reader of plantc.c: A, B, C, D of a `statespace:` mapping
 * into m[0..3] (new rq_matrix each, D possibly empty), errors on s; the
 * node to point at for matrix `which`; the shape checks against each other
 * and nin inputs, nout outputs; the channel names of doc into p. */
int rq_plant_ss_read(rq_session *s, const rq_doc *doc, const rq_node *src, rq_matrix m[4]);
const rq_node *rq_plant_ss_where(const rq_node *src, const char *which);
int rq_plant_ss_check(rq_session *s, const rq_node *src, const rq_matrix m[4], size_t nin, size_t nout);
int rq_plant_ss_channels(rq_session *s, const rq_doc *doc, rq_plant *p);

/* Fill p (form RQ_PLANT_SS) from the `parametric:` mapping src of doc.
 * Returns 0, or -1 after reporting a positioned error (or setting s->oom). */
int rq_plant_source_parametric(rq_session *s, const rq_doc *doc, const rq_node *src, rq_plant *p);

#endif
