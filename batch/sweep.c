/*
 * sweep.c — run the points of a batch and merge shards (docs/batch.md,
 * docs/cluster.md).
 *
 * Points run in parallel on the shared pool, one session each
 * (batch/point.c); every finished point is written at once to
 * DIR/points/HASH.json, HASH being the SHA-256 of the study's content (every
 * file it reads, its batch sections left out), the paths and the values; a
 * run that finds the file does not compute the point again.  That is what
 * makes an interrupted sweep resume, and what lets shards of a sweep
 * (--shard K/N: the points i with i mod N = K - 1) run anywhere and be
 * merged: the output files are always assembled from DIR/manifest.json and
 * the point files (batch/manifest.c), so a merged directory holds the same
 * bytes as a single run.
 *
 * DIR is locked for the run and its assembled files (manifest.json, the
 * tables, the report) are staged and made visible as one set
 * (rq_outset_*, runtime/atomic.c); the point files are not part of the set:
 * each is complete on its own and named by its content.
 */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "atomic.h"
#include "front.h"
#include "mem.h"
#include "pool.h"
#include "sweep.h"

/* ---- threads ------------------------------------------------------------------------ */

typedef struct pfor {
    void (*fn)(size_t, void *);
    void *ctx;
} pfor;

static int pfor_task(size_t i, size_t worker, void *ctx)
{
    pfor *p = ctx;
    (void)worker;
    p->fn(i, p->ctx);
    return 0;
}

void rq_parallel_for(size_t n, int nthreads, void (*fn)(size_t i, void *ctx), void *ctx)
{
    pfor p = {fn, ctx};
    rq_pool_run(n, rq_pool_workers(nthreads, n), pfor_task, &p);
}

/* ---- running a sweep ----------------------------------------------------------------- */

typedef struct sweep_run {
    const rq_batch *b;
    const char *dir;
    char (*hash)[33];
    size_t *todo;
    const rq_batch_options *o;
    pthread_mutex_t lock;
    size_t done, total;
    atomic_size_t failed;
    atomic_int io_error;
} sweep_run;

static void run_point(size_t t, void *ctx)
{
    sweep_run *r = ctx;
    size_t i = r->todo[t];
    rq_pt_record rec;
    rq_point_eval(r->b, r->b->nparams, r->b->param, r->b->values + i * r->b->nparams, &rec);
    if (!rec.ok) atomic_fetch_add(&r->failed, 1);
    if (rq_point_save(r->dir, r->hash[i], &rec) != 0) atomic_store(&r->io_error, errno ? errno : EIO);
    rq_pt_record_clear(&rec);
    if (r->o->progress) {
        pthread_mutex_lock(&r->lock);
        r->done++;
        r->o->progress(r->o->ctx, r->done, r->total);
        pthread_mutex_unlock(&r->lock);
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

rq_status rq_sweep_run(const rq_batch *b, const char *dir, const rq_batch_options *o_in, rq_batch_report *rep,
                       char *err, size_t errlen)
{
    rq_batch_options dflt;
    if (!o_in) rq_batch_options_init(&dflt);
    const rq_batch_options *o = o_in ? o_in : &dflt;
    rq_batch_report dummy;
    if (!rep) rep = &dummy;
    memset(rep, 0, sizeof *rep);
    if (errlen) err[0] = '\0';
    double t0 = now_s();
    if (!b->has_sweep) {
        snprintf(err, errlen, "the study has no sweep: or population:");
        return RQ_ERR_INPUT;
    }
    if (o->shard_n && (o->shard_k < 1 || o->shard_k > o->shard_n)) {
        snprintf(err, errlen, "shard %u/%u: K must be between 1 and N", o->shard_k, o->shard_n);
        return RQ_ERR_INPUT;
    }
    rq_outset *set = rq_outset_begin(dir, err, errlen);
    if (!set) return errno == ENOMEM ? RQ_ERR_NOMEM : RQ_ERR_IO;
    char *pdir = rq_path_cat(dir, "points");
    sweep_run r;
    memset(&r, 0, sizeof r);
    r.hash = rq_calloc(b->npoints + 1, sizeof *r.hash);
    r.todo = rq_calloc(b->npoints + 1, sizeof *r.todo);
    rq_status rc = RQ_ERR_NOMEM;
    if (!pdir || !r.hash || !r.todo) goto done;
    if (rq_mkdir_p(pdir) != 0) {
        snprintf(err, errlen, "%s: cannot create the directory: %s", pdir, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    for (size_t i = 0; i < b->npoints; i++) rq_point_hash(b, b->nparams, b->param, b->values + i * b->nparams, r.hash[i]);
    if (rq_manifest_write(b, rq_outset_dir(set), r.hash) != 0) {
        snprintf(err, errlen, "%s: cannot write manifest.json: %s", dir, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    size_t ntodo = 0;
    for (size_t i = 0; i < b->npoints; i++) {
        if (o->shard_n && i % o->shard_n != o->shard_k - 1) continue;
        rep->selected++;
        char *pp = rq_point_path(dir, r.hash[i]);
        rq_pt_record rec;
        int have = pp && rq_point_load(dir, r.hash[i], b, &rec) == 0;
        rq_free(pp);
        if (have) {
            rep->reused++;
            rq_pt_record_clear(&rec);
        } else {
            r.todo[ntodo++] = i;
        }
    }
    r.b = b;
    r.dir = dir;
    r.o = o;
    r.total = ntodo;
    atomic_init(&r.failed, 0);
    atomic_init(&r.io_error, 0);
    pthread_mutex_init(&r.lock, NULL);
    rq_parallel_for(ntodo, o->nthreads, run_point, &r);
    pthread_mutex_destroy(&r.lock);
    rep->computed = ntodo;
    if (atomic_load(&r.io_error)) {
        snprintf(err, errlen, "%s: cannot write a point file: %s", pdir, strerror(atomic_load(&r.io_error)));
        rc = RQ_ERR_IO;
        goto done;
    }
    size_t selected = rep->selected, reused = rep->reused, computed = rep->computed;
    if (rq_batch_assemble(dir, rq_outset_dir(set), !o->no_report, rep, err, errlen) != 0) {
        rc = RQ_ERR_IO;
        goto done;
    }
    rep->selected = selected;
    rep->reused = reused;
    rep->computed = computed;
    rc = rq_outset_commit(set, err, errlen);
    set = NULL;
done:
    rq_outset_abort(set);
    rep->seconds = now_s() - t0;
    rq_free(pdir);
    rq_free(r.hash);
    rq_free(r.todo);
    return rc;
}

/* ---- merging shards ------------------------------------------------------------------- */

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = rq_malloc(cap);
    while (buf) {
        size_t k = fread(buf + n, 1, cap - n, f);
        n += k;
        if (n < cap) break;
        char *nb = rq_realloc(buf, cap * 2);
        if (!nb) {
            rq_free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    if (ferror(f)) {
        rq_free(buf);
        buf = NULL;
    }
    fclose(f);
    *len = n;
    return buf;
}

static int write_bytes(const char *path, const char *data, size_t len)
{
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    if (!f) return -1;
    if (fwrite(data, 1, len, f) != len) {
        rq_atomic_abort(&a);
        return -1;
    }
    return rq_atomic_commit(&a);
}

rq_status rq_sweep_merge(size_t ndirs, const char *const *dirs, const char *out, rq_batch_report *rep, char *err,
                         size_t errlen)
{
    return rq_sweep_merge_with(ndirs, dirs, out, NULL, rep, err, errlen);
}

rq_status rq_sweep_merge_with(size_t ndirs, const char *const *dirs, const char *out, const rq_batch_options *o,
                              rq_batch_report *rep, char *err, size_t errlen)
{
    rq_batch_report dummy;
    if (!rep) rep = &dummy;
    memset(rep, 0, sizeof *rep);
    if (errlen) err[0] = '\0';
    double t0 = now_s();
    if (!ndirs) {
        snprintf(err, errlen, "no shard directories given");
        return RQ_ERR_INPUT;
    }
    size_t mlen = 0;
    char **texts = rq_calloc(ndirs + 1, sizeof *texts);
    char *opoints = rq_path_cat(out, "points");
    rq_manifest m;
    memset(&m, 0, sizeof m);
    rq_outset *set = NULL;
    rq_status rc = RQ_ERR_NOMEM;
    if (!texts || !opoints) goto done;
    for (size_t d = 0; d < ndirs; d++) {
        char *mp = rq_path_cat(dirs[d], "manifest.json");
        size_t len = 0;
        texts[d] = mp ? slurp(mp, &len) : NULL;
        rq_free(mp);
        if (!texts[d]) {
            snprintf(err, errlen, "%s: not a sweep directory (no readable manifest.json)", dirs[d]);
            rc = RQ_ERR_INPUT;
            goto done;
        }
        if (d == 0) mlen = len;
        else if (len != mlen || memcmp(texts[d], texts[0], len) != 0) {
            snprintf(err, errlen, "%s and %s are not shards of the same sweep (their manifests differ)", dirs[0], dirs[d]);
            rc = RQ_ERR_INPUT;
            goto done;
        }
    }
    if (rq_manifest_read(dirs[0], &m, err, errlen) != 0) {
        rc = RQ_ERR_INPUT;
        goto done;
    }
    if (!(set = rq_outset_begin(out, err, errlen))) {
        rc = errno == ENOMEM ? RQ_ERR_NOMEM : RQ_ERR_IO;
        goto done;
    }
    if (rq_mkdir_p(opoints) != 0) {
        snprintf(err, errlen, "%s: cannot create the directory: %s", opoints, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    char *om = rq_path_cat(rq_outset_dir(set), "manifest.json");
    if (!om || write_bytes(om, texts[0], mlen) != 0) {
        rq_free(om);
        snprintf(err, errlen, "%s: cannot write manifest.json: %s", out, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    rq_free(om);
    for (size_t i = 0; i < m.b.npoints; i++) {
        char *dst = rq_point_path(out, m.hash[i]);
        if (!dst) goto done;
        int found = 0;
        for (size_t d = 0; d < ndirs && !found; d++) {
            rq_pt_record rec;
            if (rq_point_load(dirs[d], m.hash[i], &m.b, &rec) != 0) continue;
            rq_pt_record_clear(&rec);
            found = 1;
            char *src = rq_point_path(dirs[d], m.hash[i]);
            if (src && strcmp(src, dst) != 0) {
                struct stat a, bst;
                if (stat(src, &a) != 0 || stat(dst, &bst) != 0 || a.st_ino != bst.st_ino || a.st_dev != bst.st_dev) {
                    size_t len;
                    char *data = slurp(src, &len);
                    if (!data || write_bytes(dst, data, len) != 0) {
                        rq_free(data);
                        rq_free(src);
                        rq_free(dst);
                        snprintf(err, errlen, "%s: cannot copy a point file: %s", out, strerror(errno));
                        rc = RQ_ERR_IO;
                        goto done;
                    }
                    rq_free(data);
                }
            }
            rq_free(src);
        }
        rq_free(dst);
        rep->selected++;
        if (found) rep->reused++;
    }
    if (rq_batch_assemble(out, rq_outset_dir(set), !(o && o->no_report), rep, err, errlen) != 0) {
        rc = RQ_ERR_IO;
        goto done;
    }
    rc = rq_outset_commit(set, err, errlen);
    set = NULL;
done:
    rq_outset_abort(set);
    rep->seconds = now_s() - t0;
    for (size_t d = 0; texts && d < ndirs; d++) rq_free(texts[d]);
    rq_free(texts);
    rq_free(opoints);
    rq_manifest_clear(&m);
    return rc;
}

