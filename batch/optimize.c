/*
 * optimize.c — tune device (or any) parameters of a study within bounds
 * with NLopt's derivative-free local methods (docs/batch.md).
 *
 *   BOBYQA  M. J. D. Powell, "The BOBYQA algorithm for bound constrained
 *           optimization without derivatives", Cambridge NA Report
 *           NA2009/06 (2009): quadratic models from 2n + 1 interpolation
 *           points in a trust region.  The default.
 *   COBYLA  Powell (1994), linear approximations; for objectives that are
 *           not smooth (a max over points can have kinks at the optimum).
 *
 * The objective is a metric of the study (batch/sweep.h), optionally
 * aggregated (max or mean) over the points of `over:` (a rotor-speed range,
 * a frequency sweep): each objective evaluation evaluates those points in
 * parallel.  Points are not cached on disk (an optimisation evaluates
 * thousands of cheap points; writing each durably would cost more than
 * computing it).  Outputs: optimize.json (the
 * optimum, the evaluations used, the stop reason, the history),
 * optimize-history.csv and the report, written as one result set
 * (rq_outset_*: staged, made visible together, the directory locked).  Only this file includes <nlopt.h>.
 */
#include <errno.h>
#include <math.h>
#include <nlopt.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "atomic.h"
#include "jsonw.h"
#include "mem.h"
#include "sweep.h"

typedef struct optx {
    const rq_batch *b;
    const char *dir;
    const rq_batch_options *o;
    size_t np;            /* variables + over: parameters */
    rq_bparam *param;
    double *vals;         /* nover x np */
    double *fj;           /* per over point */
    int evals, points, failed, nfailed, first_failed;
    size_t fail_j;        /* the lowest failing over point of this evaluation */
    pthread_mutex_t mu;   /* failed, fail_j, msg while the points run */
    nlopt_opt opt;
    char msg[1024];
    size_t nhist, cap;
    double *hx, *hf;      /* history: nvar values, objective */
} optx;

static void eval_over(size_t j, void *ctx)
{
    optx *c = ctx;
    const double *v = c->vals + j * c->np;
    rq_pt_record rec;
    rq_point_eval(c->b, c->np, c->param, v, &rec);
    c->fj[j] = rq_metric_value(&c->b->objective, &rec);
    if (!rec.ok) {
        /* the lowest failing point names the failure, whatever the threads' order */
        pthread_mutex_lock(&c->mu);
        if (!c->failed || j < c->fail_j) {
            c->failed = 1;
            c->fail_j = j;
            snprintf(c->msg, sizeof c->msg, "%s", rec.message ? rec.message : "a point failed");
        }
        pthread_mutex_unlock(&c->mu);
    }
    rq_pt_record_clear(&rec);
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    optx *c = data;
    const rq_batch *b = c->b;
    (void)grad;
    size_t nover = b->nover ? b->nover : 1;
    for (size_t j = 0; j < nover; j++) {
        double *v = c->vals + j * c->np;
        for (unsigned k = 0; k < n; k++) v[k] = x[k];
        for (size_t k = 0; k < b->nover_params; k++) v[n + k] = b->over_values[j * b->nover_params + k];
    }
    c->failed = 0;
    rq_parallel_for(nover, c->o->nthreads, eval_over, c);
    c->points += (int)nover;
    double f = b->agg_mean ? 0 : -INFINITY;
    int bad = c->failed;
    for (size_t j = 0; j < nover; j++) {
        if (!isfinite(c->fj[j])) bad = 1;
        if (b->agg_mean) f += c->fj[j] / (double)nover;
        else f = c->fj[j] > f ? c->fj[j] : f;
    }
    c->evals++;
    if (c->nhist == c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 64;
        double *hx = rq_realloc(c->hx, cap * (n + 1) * sizeof *hx), *hf = rq_realloc(c->hf, cap * sizeof *hf);
        if (hx) c->hx = hx;
        if (hf) c->hf = hf;
        if (hx && hf) c->cap = cap;
    }
    if (c->nhist < c->cap) {
        memcpy(c->hx + c->nhist * n, x, n * sizeof *x);
        c->hf[c->nhist++] = f;
    }
    if (bad) {
        if (!c->failed) snprintf(c->msg, sizeof c->msg, "the objective '%s' is not a finite number", b->objective.name);
        if (c->evals == 1) c->first_failed = 1;
        c->nfailed++;
        if (c->first_failed) nlopt_force_stop(c->opt);
        return HUGE_VAL;
    }
    return b->maximize ? -f : f;
}

static int write_outputs(const optx *c, const char *dir, const double *x, double f, const char *stop)
{
    const rq_batch *b = c->b;
    size_t n = b->nvar;
    size_t len = strlen(dir) + 32;
    char *pj = rq_malloc(len), *pc = rq_malloc(len);
    int rc = -1;
    rq_atomic aj, ac;
    if (!pj || !pc) goto done;
    snprintf(pj, len, "%s/optimize.json", dir);
    snprintf(pc, len, "%s/optimize-history.csv", dir);
    FILE *fc = rq_atomic_open(&ac, pc);
    if (!fc) goto done;
    fprintf(fc, "evaluation");
    for (size_t k = 0; k < n; k++) fprintf(fc, ",%s", b->var[k].path);
    fprintf(fc, ",%s\n", b->objective.name);
    for (size_t i = 0; i < c->nhist; i++) {
        fprintf(fc, "%zu", i + 1);
        char num[RQ_NUM_BUFSIZE];
        for (size_t k = 0; k < n; k++) fprintf(fc, ",%s", (rq_num_format(num, c->hx[i * n + k]), num));
        if (isfinite(c->hf[i])) fprintf(fc, ",%s\n", (rq_num_format(num, c->hf[i]), num));
        else fprintf(fc, ",\n");
    }
    if (rq_atomic_commit(&ac) != 0) goto done;
    FILE *fj = rq_atomic_open(&aj, pj);
    if (!fj) goto done;
    rq_jsonw w;
    rq_jsonw_init(&w, fj);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "rideq", RIDEQ_VERSION);
    rq_jsonw_kstr(&w, "study", b->study_name);
    rq_jsonw_kstr(&w, "method", b->method == RQ_OPT_COBYLA ? "cobyla" : "bobyqa");
    rq_jsonw_key(&w, "objective");
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "metric", b->objective.name);
    rq_jsonw_kstr(&w, "goal", b->maximize ? "maximize" : "minimize");
    rq_jsonw_kstr(&w, "aggregate", b->agg_mean ? "mean" : "max");
    rq_jsonw_kint(&w, "over_points", (long long)(b->nover ? b->nover : 1));
    rq_jsonw_knum(&w, "value", f);
    rq_jsonw_obj_end(&w);
    rq_jsonw_key(&w, "variables");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < n; k++) {
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kstr(&w, "path", b->var[k].path);
        rq_jsonw_knum(&w, "from", b->lo[k]);
        rq_jsonw_knum(&w, "to", b->hi[k]);
        rq_jsonw_knum(&w, "start", b->x0[k]);
        rq_jsonw_knum(&w, "optimum", x[k]);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_jsonw_kint(&w, "evaluations", c->evals);
    rq_jsonw_kint(&w, "study_evaluations", c->points);
    rq_jsonw_kstr(&w, "stop", stop);
    rq_jsonw_key(&w, "history");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t i = 0; i < c->nhist; i++) {
        rq_jsonw_obj_begin(&w);
        rq_jsonw_key(&w, "x");
        rq_jsonw_numarr(&w, c->hx + i * n, n, 1);
        if (isfinite(c->hf[i])) rq_jsonw_knum(&w, "f", c->hf[i]);
        else {
            rq_jsonw_key(&w, "f");
            rq_jsonw_null(&w);
        }
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    rc = rq_atomic_commit(&aj);
done:
    rq_free(pj);
    rq_free(pc);
    return rc;
}

static const char *stop_reason(nlopt_result r)
{
    switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol_rel reached";
    case NLOPT_XTOL_REACHED: return "xtol_rel reached";
    case NLOPT_MAXEVAL_REACHED: return "max_evaluations reached";
    case NLOPT_MAXTIME_REACHED: return "time limit reached";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FORCED_STOP: return "stopped: an evaluation failed";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    default: return "failure";
    }
}

rq_status rq_optimize_run(const rq_batch *b, const char *dir, const rq_batch_options *o_in, rq_optimize_report *rep,
                          char *err, size_t errlen)
{
    rq_batch_options dflt;
    rq_batch_options_init(&dflt);
    const rq_batch_options *o = o_in ? o_in : &dflt;
    rq_optimize_report dummy;
    if (!rep) rep = &dummy;
    memset(rep, 0, sizeof *rep);
    if (errlen) err[0] = '\0';
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (!b->has_optimize) {
        snprintf(err, errlen, "the study has no optimize: section");
        return RQ_ERR_INPUT;
    }
    size_t n = b->nvar, nover = b->nover ? b->nover : 1;
    optx c;
    memset(&c, 0, sizeof c);
    c.b = b;
    c.dir = dir;
    c.o = o;
    c.np = n + b->nover_params;
    c.param = rq_calloc(c.np + 1, sizeof *c.param);
    c.vals = rq_calloc(nover * c.np + 1, sizeof *c.vals);
    c.fj = rq_calloc(nover + 1, sizeof *c.fj);
    pthread_mutex_init(&c.mu, NULL);
    double x[RQ_OPT_MAX_VARS];
    nlopt_opt opt = NULL;
    rq_status rc = RQ_ERR_NOMEM;
    rq_outset *set = NULL;
    if (!c.param || !c.vals || !c.fj) goto done;
    /* the directory's lock first: a second writer is refused before any work */
    if (!(set = rq_outset_begin(dir, err, errlen))) {
        rc = errno == ENOMEM ? RQ_ERR_NOMEM : RQ_ERR_IO;
        goto done;
    }
    const char *stage = rq_outset_dir(set);
    for (size_t k = 0; k < n; k++) c.param[k] = b->var[k];
    for (size_t k = 0; k < b->nover_params; k++) c.param[n + k] = b->over_param[k];
    opt = nlopt_create(b->method == RQ_OPT_COBYLA ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, (unsigned)n);
    if (!opt) goto done;
    nlopt_set_lower_bounds(opt, b->lo);
    nlopt_set_upper_bounds(opt, b->hi);
    nlopt_set_initial_step(opt, b->step);
    c.opt = opt;
    nlopt_set_min_objective(opt, objective, &c);
    nlopt_set_maxeval(opt, b->max_evals);
    nlopt_set_xtol_rel(opt, b->xtol_rel);
    nlopt_set_ftol_rel(opt, b->ftol_rel);
    memcpy(x, b->x0, n * sizeof *x);
    double f = HUGE_VAL;
    nlopt_result r = nlopt_optimize(opt, x, &f);
    /* a failure after the start: report the best point NLopt had */
    if (c.first_failed) {
        snprintf(err, errlen, "the objective cannot be evaluated at the start: %s", c.msg);
        rc = RQ_ERR_NUMERIC;
        goto done;
    }
    if (r < 0 && r != NLOPT_FORCED_STOP && r != NLOPT_ROUNDOFF_LIMITED) {
        snprintf(err, errlen, "NLopt failed: %s", stop_reason(r));
        rc = RQ_ERR_NUMERIC;
        goto done;
    }
    rep->nvar = n;
    memcpy(rep->x, x, n * sizeof *x);
    rep->f = b->maximize ? -f : f;
    rep->evaluations = c.evals;
    rep->points = c.points;
    rep->stop = stop_reason(r);
    if (write_outputs(&c, stage, x, rep->f, rep->stop) != 0) {
        snprintf(err, errlen, "%s: cannot write optimize.json: %s", dir, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    if (!o->no_report) {
        char rerr[512];
        rq_status rr = rq_optimize_report_write(b, c.nhist, c.hx, c.hf, x, rep->f, rep->stop, c.evals, stage,
                                                rerr, sizeof rerr);
        if (rr != RQ_OK) {
            snprintf(err, errlen, "%s: cannot write the report: %s", dir, rerr);
            rc = rr;
            goto done;
        }
    }
    rc = rq_outset_commit(set, err, errlen);
    set = NULL;
done:
    rq_outset_abort(set);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    rep->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    nlopt_destroy(opt);
    pthread_mutex_destroy(&c.mu);
    rq_free(c.param);
    rq_free(c.vals);
    rq_free(c.fj);
    rq_free(c.hx);
    rq_free(c.hf);
    return rc;
}
