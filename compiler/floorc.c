/*
 * floorc.c — a study driven by measured floor accelerations (issue 17;
 * docs/studies.md, "Floor-acceleration records").
 *
 *   rideq: 1
 *   kind: study
 *   seatmap: seats.yaml
 *   floor:
 *     fs: 1000                                  # optional: else the time column
 *     settle: 5                                 # optional: seconds of output ignored at the start
 *     records:
 *       - {seat: CKPT1, file: ckpt1.csv}        # columns x, y, z (m/s^2)
 *       - {seat: CBN1R, file: cbn1r.csv, columns: {z: az}}
 *   configurations:                             # optional; each may change the seat map
 *     baseline: {}
 *     soft: {seatmap: seats-soft.yaml}
 *   rating: {purpose: comfort, exposure: 3600}
 *
 * No plant: each record drives its seat's floor port directly.  The seat and
 * its occupant (the occupied network when the seat map gives an occupant)
 * filter the z record (runtime/floor.c: exact first-order hold of the
 * network in coordinates relative to the floor); x and y pass through (the
 * seat models are vertical and rigid in the plane, docs/studies.md).  The
 * seat surface is then rated by the time-domain chain of `rideq iso rate`
 * (compiler/iso_csv.c, the same reader with the seat filter applied to
 * each block), and the floor as measured beside it.  Both stream: memory
 * does not depend on the record's length.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic.h"
#include "floor.h"
#include "front.h"
#include "jsonw.h"
#include "network.h"
#include "studyc.h"

typedef struct fl_conf {
    const char *name;
    rq_rt_study *st;            /* seats only (no plant) */
} fl_conf;

typedef struct fl_record {
    const char *seat, *file;
    rq_iso_report floor;        /* as measured */
    rq_iso_report *seat_rep;    /* per configuration */
} fl_record;

struct rq_floor_rating {
    char *study;
    rq_purpose purpose;
    double exposure_s;
    size_t nconf, nrec;
    fl_conf *conf;
    fl_record *rec;
    char **names;               /* owned copies of the configuration, seat and file names */
    size_t nnames;
};

static const char *keep(rq_floor_rating *r, const char *s)
{
    char *c = rq_strdup(s);
    if (!c) return NULL;
    char **n = rq_realloc(r->names, (r->nnames + 1) * sizeof *n);
    if (!n) {
        rq_free(c);
        return NULL;
    }
    r->names = n;
    r->names[r->nnames++] = c;
    return c;
}

void rq_floor_rating_free(rq_floor_rating *r)
{
    if (!r) return;
    for (size_t c = 0; c < r->nconf; c++) rq_rt_study_free(r->conf[c].st);
    for (size_t k = 0; k < r->nrec; k++) rq_free(r->rec[k].seat_rep);
    for (size_t k = 0; k < r->nnames; k++) rq_free(r->names[k]);
    rq_free(r->names);
    rq_free(r->conf);
    rq_free(r->rec);
    rq_free(r->study);
    rq_free(r);
}

/* The seat filter as a filter of the CSV rater (rq_iso_rate_request.filter):
 * made at the first block, when the rate is known; every z channel gets the
 * filtered first z channel (they read the same column). */
typedef struct fctx {
    rq_session *s;
    rq_span at;
    const rq_rt_seatnet *sn;
    const char *seat;
    rq_floor_filter *f;
    int failed;
} fctx;

static int seat_filter(void *vp, double fs, double *frames, size_t nfr, size_t nch, const rq_axis *axis)
{
    fctx *F = vp;
    if (F->failed) return 1;
    if (!F->f) {
        char err[256] = "";
        if (rq_floor_filter_new(F->sn->at.net, 0, (size_t)F->sn->rate_out, fs, &F->f, err, sizeof err) != RQ_OK) {
            rq_error(F->s, F->at, "floor-seat", "seat '%s': %s", F->seat, err);
            F->failed = 1;
            return 1;
        }
    }
    long z0 = -1;
    for (size_t ch = 0; ch < nch; ch++)
        if (axis[ch] == RQ_AXIS_Z) {
            z0 = (long)ch;
            break;
        }
    if (z0 < 0) return 0;
    rq_floor_filter_run(F->f, frames + z0, nfr, nch);
    for (size_t ch = (size_t)z0 + 1; ch < nch; ch++)
        if (axis[ch] == RQ_AXIS_Z)
            for (size_t k = 0; k < nfr; k++) frames[k * nch + ch] = frames[k * nch + (size_t)z0];
    return 0;
}

/* The rating request of record rn (its columns, the study's rate and
 * rating); axes not rated by the seat map are left out. */
static void request(const rq_node *fl, const rq_node *rn, const rq_rt_seat *seat, const rq_rt_rating *rt,
                    double fs, double settle, rq_iso_rate_request *req)
{
    rq_iso_rate_request_init(req);
    req->fs_hz = fs;
    const rq_node *tn = rq_map_get(fl, "time");
    if (tn) req->time_column = tn->text;
    const rq_node *cols = rq_map_get(rn, "columns");
    static const char *const dflt[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; a++) {
        const rq_node *c = cols ? rq_map_get(cols, dflt[a]) : NULL;
        req->axis_column[a] = seat->rate_axis[a] ? (c ? c->text : dflt[a]) : NULL;
    }
    req->posture = rt->posture;
    req->location = rt->location;
    req->purpose = rt->purpose;
    req->exposure_s = rt->exposure_s;
    req->rater.settle_s = settle;
}

rq_status rq_floor_study_run(rq_session *s, const char *path, rq_floor_rating **out)
{
    *out = NULL;
    rq_doc *doc = rq_doc_load(s, path, "study", NULL, NULL, rq_nospan);
    if (!doc) return rq_session_fail(s, s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT, NULL);
    const rq_node *root = doc->root, *fl = rq_map_get(root, "floor");
    rq_status rc = RQ_ERR_INPUT;
    rq_floor_rating *R = rq_calloc(1, sizeof *R);
    if (!R) return rq_session_fail(s, RQ_ERR_NOMEM, NULL);
    R->study = rq_strdup(doc->name ? doc->name : path);
    if (!fl) {
        rq_error(s, root->span, "missing-key", "a study of floor records needs 'floor:'");
        goto fail;
    }
    for (const char *k[] = {"plant", "loads", "stations", "criteria", "sweep", "population", "optimize"}, **p = k;
         p < k + 7; p++) {
        const rq_pair *pr = rq_map_pair(root, *p);
        if (pr)
            rq_diag_note(s, rq_error(s, pr->key->span, "floor-study", "a study of floor records has no '%s:'", *p),
                         "the records drive the seats directly; the plant and its loads are not used");
    }
    rq_rt_rating rt = {RQ_POSTURE_SEATED, RQ_LOC_SEAT, RQ_PURPOSE_COMFORT, 0};
    const rq_node *r = rq_map_get(root, "rating");
    const rq_node *pu = rq_map_get(r, "purpose"), *ex = rq_map_get(r, "exposure");
    if (pu) rq_iso_purpose_parse(pu->text, &rt.purpose);
    if (ex && rq_eval(s, doc->scope, ex, &rt.exposure_s) != 0) goto fail;
    if (ex && (!(rt.exposure_s > 0) || !(rt.exposure_s <= RQ_EXPOSURE_MAX_S))) {
        rq_error(s, ex->span, "range", "exposure must be a positive time in seconds up to %g, got %.17g",
                 RQ_EXPOSURE_MAX_S, rt.exposure_s);
        goto fail;
    }
    double fs = 0;
    const rq_node *fsn = rq_map_get(fl, "fs");
    if (fsn) {
        if (rq_eval(s, doc->scope, fsn, &fs) != 0) goto fail;
        if (!(fs > 0) || !(fs <= 1e7)) {
            rq_error(s, fsn->span, "range", "the sampling rate must be positive, up to 1e7 Hz, got %.17g", fs);
            goto fail;
        }
    }
    double settle = 0;
    const rq_node *stn = rq_map_get(fl, "settle");
    if (stn) {
        if (rq_eval(s, doc->scope, stn, &settle) != 0) goto fail;
        if (!(settle >= 0) || !(settle <= RQ_EXPOSURE_MAX_S)) {
            rq_error(s, stn->span, "range", "the settle time must be a time in seconds, 0 or more, got %.17g", settle);
            goto fail;
        }
    }
    /* configurations: each a seat map (the study's unless it gives one) */
    const rq_node *confs = rq_map_get(root, "configurations"), *smn = rq_map_get(root, "seatmap");
    R->nconf = confs ? confs->n : 1;
    R->conf = rq_calloc(R->nconf, sizeof *R->conf);
    if (!R->conf) goto nomem;
    for (size_t c = 0; c < R->nconf; c++) {
        const rq_node *cn = confs ? confs->pairs[c].val : NULL;
        R->conf[c].name = keep(R, confs ? confs->pairs[c].key->text : "baseline");
        if (!R->conf[c].name) goto nomem;
        const rq_pair *dv = cn ? rq_map_pair(cn, "devices") : NULL, *cp = cn ? rq_map_pair(cn, "compose") : NULL;
        if (dv || cp) {
            rq_diag_note(s,
                         rq_error(s, (dv ? dv : cp)->key->span, "floor-study",
                                  "configuration '%s': devices need a plant; floor records drive the seats only",
                                  R->conf[c].name),
                         "give the configuration its own 'seatmap:' to compare seats or cushions");
            continue;
        }
        const rq_node *own = cn ? rq_map_get(cn, "seatmap") : NULL, *use = own ? own : smn;
        rq_doc *sm = rq_doc_load(s, use->text, "seatmap", NULL, NULL, use->span);
        if (!sm) continue;
        if (!(R->conf[c].st = rq_calloc(1, sizeof *R->conf[c].st))) goto nomem;
        const rq_node *rating = rq_map_get(sm->root, "rating");
        const rq_node *post = rq_map_get(rating, "posture"), *loc = rq_map_get(rating, "location");
        if (c == 0) {
            if (post) rq_iso_posture_parse(post->text, &rt.posture);
            if (loc) rq_iso_location_parse(loc->text, &rt.location);
        }
        rq_study_seats(s, R->conf[c].st, sm);
        rq_scope_warn_unused(s, sm->scope);
    }
    if (rq_session_error_count(s)) goto fail;
    R->purpose = rt.purpose;
    R->exposure_s = rt.exposure_s;
    const rq_node *recs = rq_map_get(fl, "records");
    R->rec = rq_calloc(recs->n, sizeof *R->rec);
    if (!R->rec) goto nomem;
    for (size_t k = 0; k < recs->n; k++) {
        const rq_node *rn = recs->items[k], *sn = rq_map_get(rn, "seat"), *fn = rq_map_get(rn, "file");
        fl_record *rec = &R->rec[R->nrec];
        rec->seat = keep(R, sn->text);
        const char *file = rq_path_join(s, doc->path, fn->text);
        rec->file = file ? keep(R, fn->text) : NULL;
        rec->seat_rep = rq_calloc(R->nconf, sizeof *rec->seat_rep);
        if (!rec->seat || !rec->file || !rec->seat_rep) goto nomem;
        R->nrec++;
        for (size_t j = 0; j < k; j++)
            if (!strcmp(R->rec[j].seat, sn->text)) {
                rq_error(s, sn->span, "duplicate", "seat '%s' has two records", sn->text);
                goto fail;
            }
        /* the seat in every configuration */
        const rq_rt_seat *seat0 = NULL;
        for (size_t c = 0; c < R->nconf; c++) {
            const rq_rt_study *st = R->conf[c].st;
            size_t i = 0;
            while (i < st->nseats && strcmp(st->seat[i].name, sn->text)) i++;
            if (i == st->nseats) {
                rq_diag *d = rq_error(s, sn->span, "unknown-seat", "the seat map of configuration '%s' has no seat '%s'",
                                      R->conf[c].name, sn->text);
                const char **cand = rq_salloc(s, (st->nseats + 1) * sizeof *cand);
                if (cand) {
                    for (size_t j = 0; j < st->nseats; j++) cand[j] = st->seat[j].name;
                    rq_diag_suggest(s, d, sn->text, cand, st->nseats);
                }
                goto fail;
            }
            const rq_rt_seat *seat = &st->seat[i];
            if (!seat0) seat0 = seat;
            rq_iso_rate_request req;
            request(fl, rn, seat, &rt, fs, settle, &req);
            fctx F = {s, fn->span, seat->has_occupant ? &seat->occupied : &seat->empty, seat->name, NULL, 0};
            req.filter = seat_filter;
            req.filter_ctx = &F;
            rc = rq_iso_rate_csv(s, file, &req, &rec->seat_rep[c]);
            rq_floor_filter_free(F.f);
            if (rc != RQ_OK) goto fail;
        }
        rq_iso_rate_request req;
        request(fl, rn, seat0, &rt, fs, settle, &req);
        if ((rc = rq_iso_rate_csv(s, file, &req, &rec->floor)) != RQ_OK) goto fail;
    }
    rq_scope_warn_unused(s, doc->scope);
    *out = R;
    return rq_session_fail(s, RQ_OK, NULL);
nomem:
    s->oom = 1;
    rc = RQ_ERR_NOMEM;
fail:
    rq_floor_rating_free(R);
    if (rc == RQ_OK) rc = RQ_ERR_INPUT;
    return rq_session_fail(s, s->oom ? RQ_ERR_NOMEM : rc, NULL);
}

/* ---- outputs ---------------------------------------------------------------- */

/* The sickness channel `iso rate` adds on z (Wf beside the axis's own). */
static int extra_wf(const rq_iso_report *rep, size_t ch)
{
    if (rep->ch[ch].weighting != RQ_W_F) return 0;
    for (size_t j = 0; j < ch; j++)
        if (rep->ch[j].axis == rep->ch[ch].axis) return 1;
    return 0;
}

static void json_report(rq_jsonw *w, const rq_iso_report *rep)
{
    rq_jsonw_obj_begin(w);
    rq_jsonw_knum(w, "fs_hz", rep->fs_hz);
    rq_jsonw_knum(w, "duration_s", rep->duration_s);
    rq_jsonw_knum(w, "a_v", rep->a_v);
    if (rep->ncomfort >= 0) {
        rq_jsonw_key(w, "comfort");
        rq_jsonw_arr_begin(w, 1);
        for (int i = 0; i < rep->ncomfort; i++) rq_jsonw_str(w, rep->comfort[i]);
        rq_jsonw_arr_end(w);
    }
    rq_jsonw_key(w, "axes");
    rq_jsonw_obj_begin(w);
    for (size_t ch = 0; ch < rep->nchannels; ch++) {
        const rq_iso_channel_report *c = &rep->ch[ch];
        if (extra_wf(rep, ch)) continue;
        char k[2] = {(char)('x' + (int)c->axis), 0};
        rq_jsonw_key(w, k);
        rq_jsonw_obj_begin(w);
        rq_jsonw_kstr(w, "weighting", rq_iso_weighting_name(c->weighting));
        rq_jsonw_knum(w, "k", c->k);
        rq_jsonw_knum(w, "a_w", c->k * c->m.a_w);
        rq_jsonw_knum(w, "vdv", c->k * c->m.vdv);
        rq_jsonw_knum(w, "vdv_exposure", c->k * c->vdv_exposure);
        rq_jsonw_knum(w, "mtvv", c->k * c->m.mtvv);
        rq_jsonw_knum(w, "crest_factor", c->m.crest_factor);
        rq_jsonw_knum(w, "mtvv_ratio", c->m.mtvv_ratio);
        rq_jsonw_knum(w, "vdv_ratio", c->m.vdv_ratio);
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
    rq_jsonw_obj_end(w);
}

static int write_json(const rq_floor_rating *R, FILE *f)
{
    rq_jsonw w;
    rq_jsonw_init(&w, f);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "rideq", rq_version());
    rq_jsonw_kstr(&w, "study", R->study);
    rq_jsonw_kstr(&w, "excitation", "floor records");
    rq_jsonw_kstr(&w, "purpose", rq_iso_purpose_name(R->purpose));
    rq_jsonw_key(&w, "configurations");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t c = 0; c < R->nconf; c++) rq_jsonw_str(&w, R->conf[c].name);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "records");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < R->nrec; k++) {
        const fl_record *rec = &R->rec[k];
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kstr(&w, "seat", rec->seat);
        rq_jsonw_kstr(&w, "file", rec->file);
        rq_jsonw_key(&w, "floor");
        json_report(&w, &rec->floor);
        rq_jsonw_key(&w, "seat_surface");
        rq_jsonw_obj_begin(&w);
        for (size_t c = 0; c < R->nconf; c++) {
            rq_jsonw_key(&w, R->conf[c].name);
            json_report(&w, &rec->seat_rep[c]);
        }
        rq_jsonw_obj_end(&w);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    return w.nonfinite ? -1 : 0;
}

void rq_floor_rating_print_json(const rq_floor_rating *R, FILE *out) { write_json(R, out); }

static double axis_aw(const rq_iso_report *rep, int a)
{
    for (size_t ch = 0; ch < rep->nchannels; ch++)
        if ((int)rep->ch[ch].axis == a && !extra_wf(rep, ch)) return rep->ch[ch].k * rep->ch[ch].m.a_w;
    return 0;
}

static double vector_vdv(const rq_iso_report *rep)
{
    double s = 0;
    for (size_t ch = 0; ch < rep->nchannels; ch++) {
        if (extra_wf(rep, ch)) continue;
        double v = rep->ch[ch].k * rep->ch[ch].vdv_exposure;
        s += v * v * v * v;
    }
    return pow(s, 0.25);
}

static void row(FILE *out, const char *what, const rq_iso_report *rep)
{
    char comfort[256] = "";
    size_t off = 0;
    for (int i = 0; i < rep->ncomfort && off < sizeof comfort; i++)
        off += (size_t)snprintf(comfort + off, sizeof comfort - off, "%s%s", i ? ", " : "", rep->comfort[i]);
    fprintf(out, "  %-14s %9.4f %9.4f %9.4f %9.4f %9.4f  %s\n", what, axis_aw(rep, 0), axis_aw(rep, 1), axis_aw(rep, 2),
            rep->a_v, vector_vdv(rep), comfort);
}

void rq_floor_rating_print_table(const rq_floor_rating *R, FILE *out)
{
    fprintf(out, "study %s: %zu floor record%s, %s, %zu configuration%s\n", R->study, R->nrec, R->nrec == 1 ? "" : "s",
            rq_iso_purpose_name(R->purpose), R->nconf, R->nconf == 1 ? "" : "s");
    for (size_t k = 0; k < R->nrec; k++) {
        const fl_record *rec = &R->rec[k];
        fprintf(out, "\n%s  (%s: %.6g s at %.6g Hz)\n", rec->seat, rec->file, rec->floor.duration_s, rec->floor.fs_hz);
        fprintf(out, "  %-14s %9s %9s %9s %9s %9s  %s\n", "rated", "a_w,x", "a_w,y", "a_w,z", "a_v", "VDV", "comfort");
        row(out, "floor", &rec->floor);
        for (size_t c = 0; c < R->nconf; c++) row(out, R->conf[c].name, &rec->seat_rep[c]);
    }
}

rq_status rq_floor_rating_write(const rq_floor_rating *R, const char *dir)
{
    if (rq_mkdir_p(dir) != 0) return RQ_ERR_IO;
    size_t n = strlen(dir) + 32;
    char *path = rq_malloc(n);
    if (!path) return RQ_ERR_NOMEM;
    rq_atomic a;
    memset(&a, 0, sizeof a);
    snprintf(path, n, "%s/results.json", dir);
    FILE *f = rq_atomic_open(&a, path);
    rq_status rc = RQ_ERR_IO;
    if (f) {
        if (write_json(R, f) != 0) {
            rq_atomic_abort(&a);
            rc = RQ_ERR_NUMERIC;
        } else if (rq_atomic_commit(&a) == 0) {
            rc = RQ_OK;
        }
    }
    rq_free(path);
    return rc;
}
