/*
 * point.c — one point of a batch: its content hash, its evaluation (a fresh
 * session holding the point's overrides, rq_study_load, rq_study_run and,
 * when the study asks, rq_overall_run), and its record kept on disk as
 * DIR/points/HASH.json (written atomically, read back on resume and merge).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"
#include "enumerate.h"
#include "front.h"
#include "jsonw.h"
#include "mem.h"
#include "sweep.h"

void rq_point_hash(const rq_batch *b, size_t n, const rq_bparam *param, const double *values, char hash[33])
{
    rq_sha256 c;
    char hex[65], buf[64];
    rq_sha256_init(&c);
    rq_sha256_update(&c, "rideq-point-1\n", 14);
    rq_sha256_update(&c, b->base_hash, 64);
    if (b->overall) rq_sha256_update(&c, "\noverall", 8);
    for (size_t k = 0; k < n; k++) {
        rq_sha256_update(&c, "\n", 1);
        rq_sha256_update(&c, param[k].path, strlen(param[k].path));
        int len = snprintf(buf, sizeof buf, "=%.17g", values[k]);
        rq_sha256_update(&c, buf, (size_t)len);
    }
    rq_sha256_hex(&c, hex);
    memcpy(hash, hex, 32);
    hash[32] = '\0';
}

void rq_pt_record_clear(rq_pt_record *r)
{
    for (size_t c = 0; r->conf && c < r->nconf; c++) rq_free(r->conf[c].seat);
    rq_free(r->conf);
    rq_free(r->message);
    memset(r, 0, sizeof *r);
}

static int record_alloc(rq_pt_record *r, size_t nconf, size_t nseats)
{
    r->nconf = nconf;
    r->nseats = nseats;
    r->conf = rq_calloc(nconf + 1, sizeof *r->conf);
    if (!r->conf) return -1;
    for (size_t c = 0; c < nconf; c++) {
        r->conf[c].seat = rq_calloc(nseats * RQ_PT_NSEAT + 1, sizeof *r->conf[c].seat);
        if (!r->conf[c].seat) return -1;
    }
    return 0;
}

/* ---- one point ------------------------------------------------------------------ */

static void fail_msg(rq_pt_record *rec, const char *text)
{
    rec->ok = 0;
    rq_free(rec->message);
    rec->message = rq_strdup(text && *text ? text : "the point could not be evaluated");
}

static void fail_diag(rq_pt_record *rec, rq_session *s)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (f) {
        rq_session_print_diagnostics(s, f, 0);
        fclose(f);
    }
    if (buf && len > 4000) buf[4000] = '\0';
    while (buf && len && (buf[len - 1] == '\n') && len < 4000) buf[--len] = '\0';
    fail_msg(rec, buf);
    free(buf);
}

rq_status rq_point_eval(const rq_batch *b, size_t n, const rq_bparam *param, const double *values,
                        rq_pt_record *rec)
{
    memset(rec, 0, sizeof *rec);
    char err[512] = "";
    rq_session *s = rq_session_new();
    rq_study *st = NULL;
    rq_results *res = NULL;
    rq_overall *ov = NULL;
    rq_status rc = RQ_ERR_NOMEM;
    if (!s) return RQ_ERR_NOMEM;
    /* what the batch's own session was given: limits and --set */
    for (int k = 0; k < RQ_LIMIT_COUNT; k++) rq_session_set_limit(s, (rq_limit)k, b->limit[k]);
    if (b->max_errors > 0) rq_session_set_max_errors(s, b->max_errors);
    for (size_t k = 0; k < b->nfixed; k++) {
        const char *label = "--set";
        rq_span sp = {{label, 0, 0}, {label, 0, 0}};
        if (rq_override_add(s, b->fixed_path[k], b->fixed_value[k], sp, 0) < 0) goto diag;
    }
    for (size_t k = 0; k < n; k++) {
        rq_span sp = {{param[k].file, param[k].line, param[k].col},
                      {param[k].file, param[k].line, param[k].col + (int)strlen(param[k].path)}};
        if (rq_override_add(s, param[k].path, values[k], sp, 0) < 0) goto diag;
    }
    rc = rq_study_load(s, b->study_path, &st);
    if (rc == RQ_OK && rq_session_check_overrides(s)) rc = RQ_ERR_INPUT;
    if (rc != RQ_OK) goto diag;
    if (rq_study_config_count(st) != b->nconf || rq_study_seat_count(st) != b->nseats) {
        fail_msg(rec, "the point changed the study's configurations or seats");
        rc = RQ_ERR_INPUT;
        goto done;
    }
    rq_run_options ro;
    rq_run_options_init(&ro);
    ro.nthreads = 1;
    if ((rc = rq_study_run(st, &ro, &res, err, sizeof err)) != RQ_OK) {
        fail_msg(rec, err);
        goto done;
    }
    if (record_alloc(rec, b->nconf, b->nseats) != 0) {
        rc = RQ_ERR_NOMEM;
        fail_msg(rec, "out of memory");
        goto done;
    }
    size_t nh = rq_study_harmonic_count(st);
    for (size_t c = 0; c < b->nconf; c++) {
        rq_pt_conf *pc = &rec->conf[c];
        pc->pi = rq_results_pi(res, c);
        pc->rcond = rq_results_rcond(res, c);
        for (size_t i = 0; i < b->nseats; i++) {
            rq_seat_rating sr;
            rq_results_seat(res, c, i, &sr);
            double *v = pc->seat + i * RQ_PT_NSEAT;
            v[RQ_PT_OCC] = sr.occupied ? (rq_study_seat_is_crew(st, i) ? 2 : 1) : 0;
            v[RQ_PT_AV] = sr.a_v;
            v[RQ_PT_VDV] = sr.vdv;
            v[RQ_PT_VDVREL] = sr.vdv_rel;
            for (int a = 0; a < 3; a++) {
                v[RQ_PT_AW + a] = sr.a_w[a];
                double sa = 0, sd = 0;
                for (size_t h = 0; h < nh; h++) {
                    double re, im, w = 2 * M_PI * rq_study_harmonic_hz(st, h);
                    rq_results_acc(res, c, i, h, a, &re, &im);
                    double m2 = re * re + im * im;
                    sa += m2 / 2;
                    sd += m2 / (2 * w * w * w * w);
                }
                v[RQ_PT_ACC + a] = sqrt(sa);
                v[RQ_PT_DISP + a] = sqrt(sd);
            }
        }
    }
    if (b->overall) {
        rq_overall_options oo;
        rq_overall_options_init(&oo);
        oo.nthreads = 1;
        if ((rc = rq_overall_run(st, &oo, &ov, err, sizeof err)) != RQ_OK) {
            fail_msg(rec, err);
            goto done;
        }
        size_t np = rq_overall_passenger_count(ov);
        for (size_t k = 0; k < rq_overall_config_count(ov); k++) {
            size_t c = rq_overall_config(ov, k);
            if (c >= b->nconf) continue;
            rq_pt_conf *pc = &rec->conf[c];
            double mx = -INFINITY, mn = INFINITY, mean = 0;
            for (size_t p = 0; p <= np; p++) {
                rq_overall_row row;
                rq_overall_get_row(ov, k, p, &row);
                mx = row.pi_max > mx ? row.pi_max : mx;
                if (p > 0 || np == 0) mn = row.pi_min < mn ? row.pi_min : mn;
                mean += row.pi_mean;
            }
            pc->has_overall = 1;
            pc->ov[0] = mx;
            pc->ov[1] = mn;
            pc->ov[2] = mean / (double)(np + 1);
        }
    }
    rec->ok = 1;
    rc = RQ_OK;
    goto done;
diag:
    fail_diag(rec, s);
done:
    if (!rec->ok && !rec->message) fail_msg(rec, NULL);
    rq_overall_free(ov);
    rq_results_free(res);
    rq_study_free(st);
    rq_session_free(s);
    return rc;
}

/* ---- files ------------------------------------------------------------------------ */

char *rq_path_cat(const char *a, const char *b)
{
    size_t n = strlen(a) + strlen(b) + 2;
    char *p = rq_malloc(n);
    if (p) snprintf(p, n, "%s/%s", a, b);
    return p;
}

char *rq_point_path(const char *dir, const char *hash)
{
    size_t n = strlen(dir) + strlen(hash) + 16;
    char *p = rq_malloc(n);
    if (p) snprintf(p, n, "%s/points/%s.json", dir, hash);
    return p;
}

int rq_point_save(const char *dir, const char *hash, const rq_pt_record *rec)
{
    char *path = rq_point_path(dir, hash);
    if (!path) return -1;
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    rq_free(path);
    if (!f) return -1;
    rq_jsonw w;
    rq_jsonw_init(&w, f);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kint(&w, "rideq_point", 1);
    rq_jsonw_kstr(&w, "hash", hash);
    rq_jsonw_kstr(&w, "status", rec->ok ? "ok" : "error");
    if (!rec->ok) {
        rq_jsonw_kstr(&w, "message", rec->message ? rec->message : "");
    } else {
        rq_jsonw_key(&w, "configurations");
        rq_jsonw_arr_begin(&w, 0);
        for (size_t c = 0; c < rec->nconf; c++) {
            const rq_pt_conf *pc = &rec->conf[c];
            rq_jsonw_obj_begin(&w);
            rq_jsonw_knum(&w, "pi", pc->pi);
            rq_jsonw_knum(&w, "rcond", pc->rcond);
            if (pc->has_overall) {
                rq_jsonw_key(&w, "overall");
                rq_jsonw_numarr(&w, pc->ov, 3, 1);
            }
            rq_jsonw_key(&w, "seats");
            rq_jsonw_arr_begin(&w, 0);
            for (size_t s = 0; s < rec->nseats; s++) rq_jsonw_numarr(&w, pc->seat + s * RQ_PT_NSEAT, RQ_PT_NSEAT, 1);
            rq_jsonw_arr_end(&w);
            rq_jsonw_obj_end(&w);
        }
        rq_jsonw_arr_end(&w);
    }
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    if (w.nonfinite) {
        rq_atomic_abort(&a);
        return -1;
    }
    return rq_atomic_commit(&a);
}

double rq_node_number(const rq_node *n)
{
    return n && (n->type == RQ_INT || n->type == RQ_FLOAT) ? n->num : NAN;
}

int rq_point_load(const char *dir, const char *hash, const rq_batch *b, rq_pt_record *rec)
{
    memset(rec, 0, sizeof *rec);
    char *path = rq_point_path(dir, hash);
    if (!path) return -1;
    int rc = -1;
    rq_session *s = NULL;
    if (access(path, R_OK) != 0) goto done;
    s = rq_session_new();
    if (!s) goto done;
    const rq_node *root = rq_load_file(s, path);
    if (!root || root->type != RQ_MAP) goto done;
    const rq_node *h = rq_map_get(root, "hash"), *st = rq_map_get(root, "status");
    if (!h || h->type != RQ_STR || strcmp(h->text, hash) != 0 || !st || st->type != RQ_STR) goto done;
    if (strcmp(st->text, "ok") != 0) {
        const rq_node *m = rq_map_get(root, "message");
        fail_msg(rec, m && m->type == RQ_STR ? m->text : NULL);
        rc = 0;
        goto done;
    }
    const rq_node *confs = rq_map_get(root, "configurations");
    if (!confs || confs->type != RQ_SEQ || confs->n != b->nconf || record_alloc(rec, b->nconf, b->nseats) != 0) goto bad;
    for (size_t c = 0; c < b->nconf; c++) {
        const rq_node *cn = confs->items[c], *seats = rq_map_get(cn, "seats"), *ov = rq_map_get(cn, "overall");
        rq_pt_conf *pc = &rec->conf[c];
        pc->pi = rq_node_number(rq_map_get(cn, "pi"));
        pc->rcond = rq_node_number(rq_map_get(cn, "rcond"));
        if (ov && ov->type == RQ_SEQ && ov->n == 3) {
            pc->has_overall = 1;
            for (int k = 0; k < 3; k++) pc->ov[k] = rq_node_number(ov->items[k]);
        }
        if (!seats || seats->type != RQ_SEQ || seats->n != b->nseats) goto bad;
        for (size_t i = 0; i < b->nseats; i++) {
            const rq_node *row = seats->items[i];
            if (row->type != RQ_SEQ || row->n != RQ_PT_NSEAT) goto bad;
            for (size_t k = 0; k < RQ_PT_NSEAT; k++) pc->seat[i * RQ_PT_NSEAT + k] = rq_node_number(row->items[k]);
        }
    }
    rec->ok = 1;
    rc = 0;
    goto done;
bad:
    rq_pt_record_clear(rec);
done:
    rq_session_free(s);
    rq_free(path);
    return rc;
}

