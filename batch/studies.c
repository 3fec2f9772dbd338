/*
 * studies.c — many studies in one call (`rideq batch`): each study in a
 * session of its own, on the shared pool, its results in a directory named
 * after it, written as one result set (rq_outset_*) and refused when it
 * would write over a file the study read; a study with sweep: or
 * population: runs as a sweep, one with optimize: as an optimisation.  A
 * study that fails does not stop the others.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic.h"
#include "front.h"
#include "mem.h"
#include "sweep.h"

/* ---- many studies ------------------------------------------------------------------------ */

typedef struct many {
    const char *const *paths;
    const char *outdir;
    rq_status *status;
    char **message;
} many;

static char *study_dir(const char *outdir, const char *path)
{
    const char *slash = strrchr(path, '/'), *base = slash ? slash + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t nb = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    size_t n = strlen(outdir) + nb + 2;
    char *p = rq_malloc(n);
    if (p) snprintf(p, n, "%s/%.*s", outdir, (int)nb, base);
    return p;
}

static char *diag_text(rq_session *s)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return NULL;
    rq_session_print_diagnostics(s, f, 0);
    fclose(f);
    return buf;
}

/* Refuse (RQ_ERR_INPUT, the message in err) a result directory that
 * would write over a file the study read. */
static rq_status check_dir(rq_session *s, const char *dir, const char *command, char *err, size_t errlen)
{
    size_t n = rq_session_file_count(s);
    const char **in = rq_malloc_array(n + 1, sizeof *in);
    if (!in) return RQ_ERR_NOMEM;
    for (size_t k = 0; k < n; k++) in[k] = rq_session_file(s, k);
    rq_status rc = rq_outdir_check(dir, command, n, in, err, errlen);
    rq_free(in);
    return rc;
}

/* A plain study, its results written as one set into dir (as `rideq run
 * --no-report` does). */
static rq_status plain_study(rq_session *s, const char *path, const char *dir, char *err, size_t errlen)
{
    rq_study *st = NULL;
    rq_results *r = NULL;
    rq_outset *set = NULL;
    rq_status rc = rq_study_load(s, path, &st);
    if (rc == RQ_OK) rc = check_dir(s, dir, "run", err, errlen);
    if (rc == RQ_OK) {
        rq_run_options ro;
        rq_run_options_init(&ro);
        ro.nthreads = 1;
        rc = rq_study_run(st, &ro, &r, err, errlen);
    }
    if (rc == RQ_OK && !(set = rq_outset_begin(dir, err, errlen))) rc = errno == ENOMEM ? RQ_ERR_NOMEM : RQ_ERR_IO;
    if (rc == RQ_OK && (rc = rq_results_write(r, rq_outset_dir(set))) != RQ_OK)
        snprintf(err, errlen, "%s: cannot write the results: %s", dir, strerror(errno));
    if (rc == RQ_OK) {
        rc = rq_outset_commit(set, err, errlen);
        set = NULL;
    }
    rq_outset_abort(set);
    rq_results_free(r);
    rq_study_free(st);
    return rc;
}

/* A study with sweep:, population: or optimize: (the last when optimize). */
static rq_status batch_study(rq_session *s, const char *path, const char *dir, int optimize, char *err,
                             size_t errlen)
{
    rq_batch *b = NULL;
    rq_status rc = rq_batch_load(s, path, &b);
    if (rc == RQ_OK) rc = check_dir(s, dir, optimize ? "optimize" : "sweep", err, errlen);
    if (rc == RQ_OK) {
        rq_batch_options o;
        rq_batch_options_init(&o);
        o.nthreads = 1;
        if (optimize) {
            rq_optimize_report rep;
            rc = rq_optimize_run(b, dir, &o, &rep, err, errlen);
        } else {
            rq_batch_report rep;
            rc = rq_sweep_run(b, dir, &o, &rep, err, errlen);
            if (rc == RQ_OK && rep.failed) {
                snprintf(err, errlen, "%zu of %zu points failed (see %s/sweep.json)", rep.failed, rep.points, dir);
                rc = RQ_ERR_NUMERIC;
            }
        }
    }
    rq_batch_free(b);
    return rc;
}

static void run_study(size_t i, void *ctx)
{
    many *m = ctx;
    const char *path = m->paths[i];
    char err[1024] = "";
    char *dir = study_dir(m->outdir, path);
    rq_session *s = rq_session_new();
    rq_status rc = RQ_ERR_NOMEM;
    if (!dir || !s) goto done;
    const rq_node *raw = rq_load_file(s, path);
    if (!raw) {
        rc = RQ_ERR_INPUT;
        goto done;
    }
    if (rq_map_get(raw, "sweep") || rq_map_get(raw, "population"))
        rc = batch_study(s, path, dir, 0, err, sizeof err);
    else if (rq_map_get(raw, "optimize"))
        rc = batch_study(s, path, dir, 1, err, sizeof err);
    else
        rc = plain_study(s, path, dir, err, sizeof err);
done:
    m->status[i] = rc;
    m->message[i] = NULL;
    if (rc != RQ_OK) {
        char *d = s ? diag_text(s) : NULL;
        size_t n = (d ? strlen(d) : 0) + strlen(err) + strlen(path) + 32;
        char *msg = malloc(n);
        if (msg) snprintf(msg, n, "%s%s%s%s", d ? d : "", err[0] ? path : "", err[0] ? ": " : "", err);
        free(d);
        m->message[i] = msg;
    }
    rq_session_free(s);
    rq_free(dir);
}

size_t rq_batch_run_studies(size_t n, const char *const *paths, const char *outdir, int jobs, rq_status *status,
                            char **message)
{
    many m = {paths, outdir, status, message};
    if (rq_mkdir_p(outdir) != 0) {
        for (size_t i = 0; i < n; i++) {
            status[i] = RQ_ERR_IO;
            message[i] = NULL;
        }
        return n;
    }
    rq_parallel_for(n, jobs, run_study, &m);
    size_t failed = 0;
    for (size_t i = 0; i < n; i++) failed += status[i] != RQ_OK;
    return failed;
}

