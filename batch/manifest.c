/*
 * manifest.c — a batch's manifest.json (the study's name, configurations,
 * seats, parameters, columns and the points with their hashes) and the
 * output files assembled from it and the point files: sweep.csv,
 * sweep.json, population.csv, population.json and the report.  Every output
 * is assembled from these files by the same code, so a resumed, merged or
 * single run writes the same bytes.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"
#include "front.h"
#include "jsonw.h"
#include "mem.h"
#include "sweep.h"

/* ---- the manifest and the assembled outputs -------------------------------------------- */

static const char *kind_name(rq_batch_kind k)
{
    return k == RQ_SWEEP_GRID ? "grid" : k == RQ_SWEEP_LIST ? "list" : k == RQ_SWEEP_LHS ? "lhs" : "population";
}

int rq_manifest_write(const rq_batch *b, const char *dir, char (*hash)[33])
{
    char *path = rq_path_cat(dir, "manifest.json");
    if (!path) return -1;
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    rq_free(path);
    if (!f) return -1;
    rq_jsonw w;
    rq_jsonw_init(&w, f);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kint(&w, "rideq_manifest", 1);
    rq_jsonw_kstr(&w, "rideq", RIDEQ_VERSION);
    rq_jsonw_kstr(&w, "study", b->study_name);
    rq_jsonw_kstr(&w, "kind", kind_name(b->kind));
    rq_jsonw_kstr(&w, "base_hash", b->base_hash);
    rq_jsonw_kbool(&w, "overall", b->overall);
    if (b->nfixed) { /* --set: in the base hash too */
        rq_jsonw_key(&w, "overrides");
        rq_jsonw_obj_begin(&w);
        for (size_t k = 0; k < b->nfixed; k++) rq_jsonw_knum(&w, b->fixed_path[k], b->fixed_value[k]);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_key(&w, "shape");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t k = 0; k < b->ndims && k < 16; k++) rq_jsonw_int(&w, (long long)b->shape[k]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "configurations");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t c = 0; c < b->nconf; c++) rq_jsonw_str(&w, b->conf_name[c]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "seats");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t s = 0; s < b->nseats; s++) rq_jsonw_str(&w, b->seat_name[s]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "crew");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t s = 0; s < b->nseats; s++) rq_jsonw_int(&w, b->crew[s]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "parameters");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->nparams; k++) rq_jsonw_str(&w, b->param[k].path);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "columns");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->ncols; k++) rq_jsonw_str(&w, b->col[k].name);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "percentiles");
    rq_jsonw_numarr(&w, b->pct, b->kind == RQ_SWEEP_POPULATION ? b->npct : 0, 1);
    rq_jsonw_key(&w, "points");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t i = 0; i < b->npoints; i++) {
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kstr(&w, "hash", hash[i]);
        rq_jsonw_key(&w, "values");
        rq_jsonw_numarr(&w, b->values + i * b->nparams, b->nparams, 1);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    return rq_atomic_commit(&a);
}

void rq_manifest_clear(rq_manifest *m)
{
    rq_batch_clear(&m->b);
    rq_free(m->hash);
    memset(m, 0, sizeof *m);
}

static char **str_list(const rq_node *n, size_t *count)
{
    *count = 0;
    if (!n || n->type != RQ_SEQ) return NULL;
    char **v = rq_calloc(n->n + 1, sizeof *v);
    if (!v) return NULL;
    for (size_t i = 0; i < n->n; i++) {
        if (n->items[i]->type != RQ_STR || !(v[i] = rq_strdup(n->items[i]->text))) {
            for (size_t j = 0; j < i; j++) rq_free(v[j]);
            rq_free(v);
            return NULL;
        }
    }
    *count = n->n;
    return v;
}

int rq_manifest_read(const char *dir, rq_manifest *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    char *path = rq_path_cat(dir, "manifest.json");
    rq_session *s = rq_session_new();
    int rc = -1;
    if (!path || !s) goto done;
    const rq_node *root = access(path, R_OK) == 0 ? rq_load_file(s, path) : NULL;
    if (!root || root->type != RQ_MAP || !rq_map_get(root, "rideq_manifest")) {
        snprintf(err, errlen, "%s: not a sweep directory (no readable manifest.json)", dir);
        goto done;
    }
    rq_batch *b = &m->b;
    const rq_node *kind = rq_map_get(root, "kind"), *study = rq_map_get(root, "study"), *bh = rq_map_get(root, "base_hash");
    const rq_node *ov = rq_map_get(root, "overall");
    b->study_name = rq_strdup(study ? study->text : "");
    b->kind = !kind                                ? RQ_SWEEP_GRID
              : !strcmp(kind->text, "list")        ? RQ_SWEEP_LIST
              : !strcmp(kind->text, "lhs")         ? RQ_SWEEP_LHS
              : !strcmp(kind->text, "population")  ? RQ_SWEEP_POPULATION
                                                   : RQ_SWEEP_GRID;
    snprintf(b->base_hash, sizeof b->base_hash, "%s", bh && bh->type == RQ_STR ? bh->text : "");
    b->overall = ov && ov->boolean;
    const rq_node *shape = rq_map_get(root, "shape");
    for (size_t k = 0; shape && shape->type == RQ_SEQ && k < shape->n && k < 16; k++)
        b->shape[b->ndims++] = (size_t)rq_node_number(shape->items[k]);
    b->conf_name = str_list(rq_map_get(root, "configurations"), &b->nconf);
    b->seat_name = str_list(rq_map_get(root, "seats"), &b->nseats);
    const rq_node *crew = rq_map_get(root, "crew");
    b->crew = rq_calloc(b->nseats + 1, 1);
    for (size_t i = 0; b->crew && crew && crew->type == RQ_SEQ && i < crew->n && i < b->nseats; i++)
        b->crew[i] = rq_node_number(crew->items[i]) != 0;
    size_t np = 0, nc = 0;
    char **pp = str_list(rq_map_get(root, "parameters"), &np);
    char **cc = str_list(rq_map_get(root, "columns"), &nc);
    b->param = rq_calloc(np + 1, sizeof *b->param);
    b->col = rq_calloc(nc + 1, sizeof *b->col);
    if (!b->study_name || !b->conf_name || !b->seat_name || !b->crew || !b->param || !b->col) {
        for (size_t i = 0; pp && i < np; i++) rq_free(pp[i]);
        for (size_t i = 0; cc && i < nc; i++) rq_free(cc[i]);
        rq_free(pp);
        rq_free(cc);
        snprintf(err, errlen, "%s: malformed manifest.json", dir);
        goto done;
    }
    for (size_t i = 0; i < np; i++) b->param[b->nparams++].path = pp[i];
    rq_free(pp);
    int bad = 0;
    for (size_t i = 0; i < nc; i++) {
        char e2[256];
        if (!bad && rq_metric_parse(b, cc[i], &b->col[b->ncols], e2, sizeof e2) == 0) b->ncols++;
        else bad = 1;
        rq_free(cc[i]);
    }
    rq_free(cc);
    const rq_node *pct = rq_map_get(root, "percentiles");
    for (size_t k = 0; pct && pct->type == RQ_SEQ && k < pct->n && k < 16; k++) b->pct[b->npct++] = rq_node_number(pct->items[k]);
    const rq_node *pts = rq_map_get(root, "points");
    if (bad || !pts || pts->type != RQ_SEQ) {
        snprintf(err, errlen, "%s: malformed manifest.json", dir);
        goto done;
    }
    b->npoints = pts->n;
    b->values = rq_malloc((b->npoints * b->nparams + 1) * sizeof *b->values);
    m->hash = rq_calloc(b->npoints + 1, sizeof *m->hash);
    if (!b->values || !m->hash) goto done;
    for (size_t i = 0; i < pts->n; i++) {
        const rq_node *h = rq_map_get(pts->items[i], "hash"), *v = rq_map_get(pts->items[i], "values");
        if (!h || h->type != RQ_STR || strlen(h->text) != 32 || !v || v->type != RQ_SEQ || v->n != b->nparams) {
            snprintf(err, errlen, "%s: malformed manifest.json (point %zu)", dir, i);
            goto done;
        }
        memcpy(m->hash[i], h->text, 33);
        for (size_t k = 0; k < b->nparams; k++) b->values[i * b->nparams + k] = rq_node_number(v->items[k]);
    }
    rc = 0;
done:
    if (rc != 0 && !err[0]) snprintf(err, errlen, "%s: cannot read manifest.json", dir);
    rq_session_free(s);
    rq_free(path);
    return rc;
}

static void csv_num(FILE *f, double v)
{
    char b[RQ_NUM_BUFSIZE];
    if (isfinite(v)) {
        rq_num_format(b, v);
        fprintf(f, ",%s", b);
    } else {
        fputc(',', f);
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static void pct_key(char *buf, size_t n, double p)
{
    snprintf(buf, n, "p%g", p);
}

/* population.csv and population.json: percentiles over the samples that
 * succeeded, of PI per configuration and a_v per seat (occupied seats). */
static int write_population(const rq_manifest *m, const rq_pt_record *rec, const char *dir)
{
    const rq_batch *b = &m->b;
    size_t n = b->npoints, nok = 0;
    double *v = rq_malloc((n + 1) * sizeof *v);
    char *pcsv = rq_path_cat(dir, "population.csv"), *pjson = rq_path_cat(dir, "population.json");
    rq_atomic ac, aj;
    FILE *fc = NULL, *fj = NULL;
    int rc = -1;
    if (!v || !pcsv || !pjson) goto done;
    for (size_t i = 0; i < n; i++) nok += rec[i].ok ? 1u : 0u;
    fc = rq_atomic_open(&ac, pcsv);
    if (!fc) goto done;
    fj = rq_atomic_open(&aj, pjson);
    if (!fj) {
        rq_atomic_abort(&ac);
        goto done;
    }
    fprintf(fc, "configuration,seat,metric,samples,mean");
    for (size_t k = 0; k < b->npct; k++) fprintf(fc, ",p%g", b->pct[k]);
    fputc('\n', fc);
    rq_jsonw w;
    rq_jsonw_init(&w, fj);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "rideq", RIDEQ_VERSION);
    rq_jsonw_kstr(&w, "study", b->study_name);
    rq_jsonw_kint(&w, "samples", (long long)n);
    rq_jsonw_kint(&w, "ok", (long long)nok);
    rq_jsonw_key(&w, "percentiles");
    rq_jsonw_numarr(&w, b->pct, b->npct, 1);
    rq_jsonw_key(&w, "configurations");
    rq_jsonw_obj_begin(&w);
    for (size_t c = 0; c < b->nconf; c++) {
        rq_jsonw_key(&w, b->conf_name[c]);
        rq_jsonw_obj_begin(&w);
        for (long seat = -1; seat < (long)b->nseats; seat++) {
            size_t k = 0;
            for (size_t i = 0; i < n; i++) {
                if (!rec[i].ok) continue;
                const rq_pt_conf *pc = &rec[i].conf[c];
                if (seat < 0) v[k++] = pc->pi;
                else if (pc->seat[(size_t)seat * RQ_PT_NSEAT + RQ_PT_OCC] != 0)
                    v[k++] = pc->seat[(size_t)seat * RQ_PT_NSEAT + RQ_PT_AV];
            }
            if (seat == 0) {
                rq_jsonw_key(&w, "seats");
                rq_jsonw_obj_begin(&w);
            }
            qsort(v, k, sizeof *v, cmp_double);
            double mean = 0;
            for (size_t i = 0; i < k; i++) mean += v[i];
            mean = k ? mean / (double)k : NAN;
            fprintf(fc, "%s,%s,%s,%zu", b->conf_name[c], seat < 0 ? "" : b->seat_name[seat], seat < 0 ? "pi" : "a_v", k);
            csv_num(fc, mean);
            rq_jsonw_key(&w, seat < 0 ? "pi" : b->seat_name[seat]);
            rq_jsonw_obj_begin(&w);
            rq_jsonw_kint(&w, "samples", (long long)k);
            if (k) rq_jsonw_knum(&w, "mean", mean);
            for (size_t q = 0; q < b->npct; q++) {
                double x = rq_percentile(v, k, b->pct[q]);
                char key[32];
                pct_key(key, sizeof key, b->pct[q]);
                csv_num(fc, x);
                if (k) rq_jsonw_knum(&w, key, x);
            }
            rq_jsonw_obj_end(&w);
            fputc('\n', fc);
        }
        if (b->nseats) rq_jsonw_obj_end(&w);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_obj_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    rc = 0;
    if (rq_atomic_commit(&ac) != 0) rc = -1;
    if (w.nonfinite) {
        rq_atomic_abort(&aj);
        rc = -1;
    } else if (rq_atomic_commit(&aj) != 0) {
        rc = -1;
    }
done:
    rq_free(v);
    rq_free(pcsv);
    rq_free(pjson);
    return rc;
}

/* sweep.csv and sweep.json (population.*, and unless report is 0 report.html
 * and plots/) in into, from the manifest there and dir's point files. */
int rq_batch_assemble(const char *dir, const char *into, int report, rq_batch_report *rep, char *err,
                      size_t errlen)
{
    rq_manifest m;
    if (rq_manifest_read(into, &m, err, errlen) != 0) {
        rq_manifest_clear(&m);
        return -1;
    }
    const rq_batch *b = &m.b;
    rq_pt_record *rec = rq_calloc(b->npoints + 1, sizeof *rec);
    char *have = rq_calloc(b->npoints + 1, 1);
    char *pcsv = rq_path_cat(into, "sweep.csv"), *pjson = rq_path_cat(into, "sweep.json");
    int rc = -1;
    rq_atomic ac, aj;
    FILE *fc = NULL, *fj = NULL;
    if (!rec || !have || !pcsv || !pjson) goto done;
    size_t present = 0, failed = 0;
    for (size_t i = 0; i < b->npoints; i++) {
        if (rq_point_load(dir, m.hash[i], b, &rec[i]) == 0) {
            have[i] = 1;
            present++;
            failed += rec[i].ok ? 0u : 1u;
        }
    }
    if (rep) {
        rep->points = b->npoints;
        rep->complete = present == b->npoints;
        rep->failed = failed;
    }
    fc = rq_atomic_open(&ac, pcsv);
    if (!fc) goto io;
    fj = rq_atomic_open(&aj, pjson);
    if (!fj) {
        rq_atomic_abort(&ac);
        goto io;
    }
    fprintf(fc, "point");
    for (size_t k = 0; k < b->nparams; k++) fprintf(fc, ",%s", b->param[k].path);
    fprintf(fc, ",status");
    for (size_t k = 0; k < b->ncols; k++) fprintf(fc, ",%s", b->col[k].name);
    fputc('\n', fc);
    rq_jsonw w;
    rq_jsonw_init(&w, fj);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "rideq", RIDEQ_VERSION);
    rq_jsonw_kstr(&w, "study", b->study_name);
    rq_jsonw_kstr(&w, "kind", kind_name(b->kind));
    rq_jsonw_kstr(&w, "base_hash", b->base_hash);
    rq_jsonw_kint(&w, "points", (long long)b->npoints);
    rq_jsonw_kint(&w, "present", (long long)present);
    rq_jsonw_kint(&w, "failed", (long long)failed);
    rq_jsonw_kbool(&w, "complete", present == b->npoints);
    rq_jsonw_key(&w, "shape");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t k = 0; k < b->ndims; k++) rq_jsonw_int(&w, (long long)b->shape[k]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "parameters");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->nparams; k++) rq_jsonw_str(&w, b->param[k].path);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "columns");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->ncols; k++) rq_jsonw_str(&w, b->col[k].name);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "rows");
    rq_jsonw_arr_begin(&w, 0);
    double *vals = rq_malloc((b->ncols + 1) * sizeof *vals);
    if (!vals) {
        rq_atomic_abort(&ac);
        rq_atomic_abort(&aj);
        goto done;
    }
    for (size_t i = 0; i < b->npoints; i++) {
        if (!have[i]) continue;
        fprintf(fc, "%zu", i);
        for (size_t k = 0; k < b->nparams; k++) csv_num(fc, b->values[i * b->nparams + k]);
        fprintf(fc, ",%s", rec[i].ok ? "ok" : "error");
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kint(&w, "point", (long long)i);
        rq_jsonw_kstr(&w, "hash", m.hash[i]);
        rq_jsonw_key(&w, "values");
        rq_jsonw_numarr(&w, b->values + i * b->nparams, b->nparams, 1);
        rq_jsonw_kstr(&w, "status", rec[i].ok ? "ok" : "error");
        if (rec[i].ok) {
            for (size_t k = 0; k < b->ncols; k++) {
                vals[k] = rq_metric_value(&b->col[k], &rec[i]);
                csv_num(fc, vals[k]);
            }
            rq_jsonw_key(&w, "results");
            rq_jsonw_arr_begin(&w, 1);
            for (size_t k = 0; k < b->ncols; k++) {
                if (isfinite(vals[k])) rq_jsonw_num(&w, vals[k]);
                else rq_jsonw_null(&w);
            }
            rq_jsonw_arr_end(&w);
        } else {
            for (size_t k = 0; k < b->ncols; k++) fputc(',', fc);
            rq_jsonw_kstr(&w, "message", rec[i].message ? rec[i].message : "");
        }
        rq_jsonw_obj_end(&w);
        fputc('\n', fc);
    }
    rq_free(vals);
    rq_jsonw_arr_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    if (rq_atomic_commit(&ac) != 0) {
        rq_atomic_abort(&aj);
        goto io;
    }
    if (rq_atomic_commit(&aj) != 0) goto io;
    if (b->kind == RQ_SWEEP_POPULATION && present == b->npoints && write_population(&m, rec, into) != 0) goto io;
    if (report) {
        char rerr[512];
        if (rq_sweep_report_write(b, rec, have, into, rerr, sizeof rerr) != RQ_OK) {
            snprintf(err, errlen, "%s: cannot write the report: %s", dir, rerr);
            goto done;
        }
    }
    rc = 0;
    goto done;
io:
    snprintf(err, errlen, "%s: cannot write the sweep files: %s", dir, strerror(errno));
done:
    for (size_t i = 0; rec && i < b->npoints; i++) rq_pt_record_clear(&rec[i]);
    rq_free(rec);
    rq_free(have);
    rq_free(pcsv);
    rq_free(pjson);
    rq_manifest_clear(&m);
    return rc;
}

