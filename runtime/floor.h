/*
 * floor.h — a seat driven by a measured floor acceleration
 * (runtime/floor.c, issue 17; not installed).
 */
#ifndef RQ_FLOOR_H
#define RQ_FLOOR_H

#include <stddef.h>

#include "rideq.h"

typedef struct rq_floor_filter rq_floor_filter;

/* The discrete filter (first-order hold, exact) from the acceleration of
 * port `port` of net to its output `out` (an acceleration) at fs_hz.
 * RQ_ERR_INPUT when the output sees the floor's displacement or velocity,
 * RQ_ERR_NUMERIC when the network with its port held is singular; a
 * message in err. */
rq_status rq_floor_filter_new(const rq_network *net, size_t port, size_t out, double fs_hz, rq_floor_filter **res,
                              char *err, size_t errlen);
void rq_floor_filter_free(rq_floor_filter *f);
/* Filter nframes samples v[k * stride] in place (floor acceleration in,
 * rating-point acceleration out); state carries over between calls. */
void rq_floor_filter_run(rq_floor_filter *f, double *v, size_t nframes, size_t stride);

#endif
