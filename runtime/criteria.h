/*
 * criteria.h — a rated point's levels against the study's vibration
 * criteria (runtime/criteria.c; issue 16, docs/criteria.md; not installed).
 */
#ifndef RQ_CRITERIA_H
#define RQ_CRITERIA_H

#include "study.h"

typedef struct rq_crit_result {
    size_t nlimits;   /* levels with a limit (0: the point is not rated) */
    int pass;         /* every ratio <= 1 */
    double worst;     /* the largest ratio, its axis and harmonic */
    int worst_axis;
    size_t worst_h;
    double index;     /* exceedance index: sqrt(sum of ratio^2 over axes and harmonics) */
} rq_crit_result;

/* The limit (m/s^2 peak; 0: none) of class cls at harmonic h, axis a. */
double rq_criteria_limit(const rq_rt_study *st, int cls, size_t h, int a);
/* The ratios |a| / limit of one point of class cls (acc: 3 * nh complex
 * peaks; rated: the point's axes) summed up in out. */
void rq_criteria_eval(const rq_rt_study *st, int cls, const rq_cplx *acc, const int rated[3], rq_crit_result *out);
/* The class of seat s (crew or passenger). */
int rq_seat_class(const rq_rt_study *st, size_t s);

#endif
