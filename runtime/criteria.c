/*
 * criteria.c — a rated point's per-harmonic levels against the study's
 * vibration criteria (issue 16, docs/criteria.md): per level the ratio
 * r = |a| / limit, pass when every r <= 1, the worst r and where, and the
 * exceedance index sqrt(sum of r^2 over the axes and harmonics limited).
 */
#include <math.h>

#include "criteria.h"

static const char *const class_name[RQ_CRIT_NCLASS] = {"crew", "passenger", "station"};

const char *rq_criteria_class_name(int c) { return c >= 0 && c < RQ_CRIT_NCLASS ? class_name[c] : "?"; }

double rq_criteria_limit(const rq_rt_study *st, int cls, size_t h, int a)
{
    if (!st->crit || cls < 0 || cls >= RQ_CRIT_NCLASS) return 0;
    return st->crit->limit[(size_t)a + 3 * (h + st->nh * (size_t)cls)];
}

void rq_criteria_eval(const rq_rt_study *st, int cls, const rq_cplx *acc, const int rated[3], rq_crit_result *out)
{
    out->nlimits = 0;
    out->pass = 1;
    out->worst = 0;
    out->worst_axis = 0;
    out->worst_h = 0;
    double sum = 0;
    for (size_t h = 0; h < st->nh; h++)
        for (int a = 0; a < 3; a++) {
            double L = rq_criteria_limit(st, cls, h, a);
            if (!(L > 0) || !rated[a]) continue;
            double r = cabs(acc[(size_t)a + 3 * h]) / L;
            if (out->nlimits == 0 || r > out->worst) {
                out->worst = r;
                out->worst_axis = a;
                out->worst_h = h;
            }
            out->nlimits++;
            sum += r * r;
            if (!(r <= 1)) out->pass = 0;
        }
    out->index = sqrt(sum);
}

int rq_seat_class(const rq_rt_study *st, size_t s) { return st->seat[s].crew ? RQ_CRIT_CREW : RQ_CRIT_PASSENGER; }
