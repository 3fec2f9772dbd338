/*
 * studies.c — many studies in one call (`rideq batch`): each study in a
 * session of its own, on the shared pool, its results in a directory named
 * after it; a study that fails does not stop the others.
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
    if (rq_map_get(raw, "sweep") || rq_map_get(raw, "population")) {
        rq_batch *b = NULL;
        if ((rc = rq_batch_load(s, path, &b)) == RQ_OK) {
            rq_batch_options o;
            rq_batch_options_init(&o);
            o.nthreads = 1;
            rq_batch_report rep;
            rc = rq_sweep_run(b, dir, &o, &rep, err, sizeof err);
            if (rc == RQ_OK && rep.failed) {
                snprintf(err, sizeof err, "%zu of %zu points failed (see %s/sweep.json)", rep.failed, rep.points, dir);
                rc = RQ_ERR_NUMERIC;
            }
        }
        rq_batch_free(b);
    } else {
        rq_study *st = NULL;
        rq_results *r = NULL;
        if ((rc = rq_study_load(s, path, &st)) == RQ_OK) {
            rq_run_options ro;
            rq_run_options_init(&ro);
            ro.nthreads = 1;
            rc = rq_study_run(st, &ro, &r, err, sizeof err);
            if (rc == RQ_OK && rq_mkdir_p(dir) != 0) rc = RQ_ERR_IO;
            if (rc == RQ_OK && (rc = rq_results_write(r, dir)) != RQ_OK)
                snprintf(err, sizeof err, "%s: cannot write the results: %s", dir, strerror(errno));
            else if (rc == RQ_ERR_IO && !err[0])
                snprintf(err, sizeof err, "%s: cannot create the directory: %s", dir, strerror(errno));
        }
        rq_results_free(r);
        rq_study_free(st);
    }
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

