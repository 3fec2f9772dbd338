/*
 * modelfrf.c — frequency responses of a plant or of a coupled study
 * configuration to a unit force at plant inputs (`rideq frf PLANT|STUDY`).
 *
 * A plant: every output in its declared quantity per unit force at the
 * drive (receptance, mobility or accelerance; runtime/frf.c).  A study: the
 * acceleration at every seat's rating point (x, y, z) per unit force, with
 * the configuration's devices and the seats (occupied unless told
 * otherwise) coupled on the interface exactly as `rideq run` does — the
 * frequencies simply take the place of the harmonics.
 */
#include <math.h>
#include <string.h>

#include "frf.h"
#include "la_hess.h"
#include "front.h"
#include "mem.h"
#include "studyc.h"

struct rq_frf_table {
    size_t nf, n;
    char **drive, **output;
    const char **quantity;
    double *re, *im; /* n x nf, entry-major */
    const char *method; /* a plant's evaluation path (rq_frf_plan_path), NULL for a study */
};

const char *rq_frf_table_method(const rq_frf_table *t) { return t->method; }

void rq_frf_table_free(rq_frf_table *t)
{
    if (!t) return;
    for (size_t i = 0; i < t->n; i++) {
        rq_free(t->drive ? t->drive[i] : NULL);
        rq_free(t->output ? t->output[i] : NULL);
    }
    rq_free(t->drive);
    rq_free(t->output);
    rq_free(t->quantity);
    rq_free(t->re);
    rq_free(t->im);
    rq_free(t);
}

size_t rq_frf_table_count(const rq_frf_table *t) { return t->n; }
size_t rq_frf_table_points(const rq_frf_table *t) { return t->nf; }

void rq_frf_table_entry(const rq_frf_table *t, size_t i, const char **drive, const char **output,
                        const char **quantity, const double **re, const double **im)
{
    *drive = t->drive[i];
    *output = t->output[i];
    *quantity = t->quantity[i];
    *re = t->re + i * t->nf;
    *im = t->im + i * t->nf;
}

static rq_frf_table *table_new(size_t n, size_t nf)
{
    rq_frf_table *t = rq_calloc(1, sizeof *t);
    if (!t) return NULL;
    t->nf = nf;
    t->drive = rq_calloc(n + 1, sizeof *t->drive);
    t->output = rq_calloc(n + 1, sizeof *t->output);
    t->quantity = rq_calloc(n + 1, sizeof *t->quantity);
    t->re = rq_calloc(n * nf + 1, sizeof *t->re);
    t->im = rq_calloc(n * nf + 1, sizeof *t->im);
    if (!t->drive || !t->output || !t->quantity || !t->re || !t->im) {
        rq_frf_table_free(t);
        return NULL;
    }
    return t;
}

const char *rq_document_kind(rq_session *s, const char *path)
{
    rq_node *root = rq_load_file(s, path);
    const rq_node *k = rq_map_get(root, "kind");
    return k && k->type == RQ_STR ? k->text : NULL;
}

int rq_document_has_key(rq_session *s, const char *path, const char *key)
{
    rq_node *root = rq_load_file(s, path);
    return rq_map_get(root, key) != NULL;
}

/* Input indices of the drives ("all": every input); -1 and err on failure. */
static long drives_of(const rq_plant *p, size_t nd, const char *const *drive, size_t *idx, char *err, size_t errlen)
{
    size_t n = 0;
    for (size_t k = 0; k < nd; k++) {
        if (!strcmp(drive[k], "all")) {
            for (size_t i = 0; i < p->m; i++) idx[n++] = i;
            continue;
        }
        long i = rq_plant_find_input(p, drive[k]);
        if (i < 0) {
            const char *best = rq_suggest(drive[k], (const char *const *)p->in_name, p->m);
            snprintf(err, errlen, "the plant has no input '%s'%s%s%s", drive[k], best ? " (did you mean '" : "",
                     best ? best : "", best ? "'?)" : "");
            return -1;
        }
        idx[n++] = (size_t)i;
    }
    return (long)n;
}

static const char *const qname[3] = {"displacement", "velocity", "acceleration"};

static rq_status model_frf(rq_session *s, const char *path, const char *config, size_t ndrive,
                           const char *const *drive, size_t nf, const double *f_hz, rq_frf_table **out, char *err,
                           size_t errlen);

rq_status rq_model_frf(rq_session *s, const char *path, const char *config, size_t ndrive, const char *const *drive,
                       size_t nf, const double *f_hz, rq_frf_table **out, char *err, size_t errlen)
{
    rq_status rc = model_frf(s, path, config, ndrive, drive, nf, f_hz, out, err, errlen);
    return rq_session_fail(s, rc, errlen ? err : NULL); /* err's message is the session's too */
}

static rq_status model_frf(rq_session *s, const char *path, const char *config, size_t ndrive,
                           const char *const *drive, size_t nf, const double *f_hz, rq_frf_table **out, char *err,
                           size_t errlen)
{
    *out = NULL;
    if (errlen) err[0] = '\0';
    rq_doc *doc = rq_doc_load(s, path, NULL, NULL, NULL, rq_nospan);
    if (!doc) return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    rq_status rc = RQ_ERR_NOMEM;
    rq_plant *plant = NULL;
    rq_rt_study *st = NULL;
    size_t *din = NULL, *rows = NULL;
    double *w = NULL;
    rq_cplx *G = NULL;
    rq_rt_harmonic *h = NULL;
    rq_interface *ifc = NULL;
    unsigned char *occ = NULL;
    rq_frf_table *t = NULL;
    if (!strcmp(doc->kind, "plant")) {
        if ((rc = rq_plant_from_doc(s, doc, &plant)) != RQ_OK) goto done;
    } else if (!strcmp(doc->kind, "study")) {
        if ((rc = rq_study_elaborate(s, doc, &st)) != RQ_OK) goto done;
        plant = st->plant;
    } else {
        snprintf(err, errlen, "frf of a '%s' document: expected a network, plant or study", doc->kind);
        rc = RQ_ERR_INPUT;
        goto done;
    }
    rc = RQ_ERR_NOMEM;
    size_t maxd = ndrive * (plant->m + 1);
    din = rq_malloc((maxd + 1) * sizeof *din);
    w = rq_malloc((nf + 1) * sizeof *w);
    if (!din || !w) goto done;
    long nd = drives_of(plant, ndrive, drive, din, err, errlen);
    if (nd < 0) {
        rc = RQ_ERR_INPUT;
        goto done;
    }
    for (size_t k = 0; k < nf; k++)
        if (!(f_hz[k] > 0) || !(f_hz[k] <= RQ_FREQ_MAX_HZ)) {
            snprintf(err, errlen, "a frequency of %.17g Hz is outside (0, %g] Hz, the frequencies rideq evaluates",
                     f_hz[k], RQ_FREQ_MAX_HZ);
            rc = RQ_ERR_INPUT;
            goto done;
        }
    for (size_t k = 0; k < nf; k++) w[k] = 2 * M_PI * f_hz[k];
    if (!st) {
        /* the plant alone: every output per unit force at each drive */
        size_t p = plant->p, nds = (size_t)nd;
        rows = rq_malloc((p + 1) * sizeof *rows);
        G = rq_malloc((p * nds * nf + 1) * sizeof *G);
        t = table_new(p * nds, nf);
        if (!rows || !G || !t) goto done;
        for (size_t i = 0; i < p; i++) rows[i] = i;
        size_t bad = 0;
        rc = rq_plant_receptance_auto(plant, p, rows, nds, din, nf, w, G, p, 0, NULL, &bad, &t->method);
        if (rc != RQ_OK) {
            if (rc == RQ_ERR_NUMERIC) snprintf(err, errlen, "%.6g Hz is a pole of the plant", f_hz[bad]);
            goto done;
        }
        rc = RQ_ERR_NOMEM;
        for (size_t j = 0; j < nds; j++)
            for (size_t i = 0; i < p; i++) {
                size_t e = i + j * p;
                int order = plant->out_order ? plant->out_order[i] : 0;
                if (!(t->drive[e] = rq_strdup(plant->in_name[din[j]])) || !(t->output[e] = rq_strdup(plant->out_name[i])))
                    goto done;
                t->quantity[e] = qname[order];
                for (size_t k = 0; k < nf; k++) {
                    rq_cplx g = G[i + j * p + k * p * nds];
                    for (int q = 0; q < order; q++) g *= I * w[k]; /* receptance -> declared quantity */
                    t->re[e * nf + k] = creal(g);
                    t->im[e * nf + k] = cimag(g);
                }
                t->n++;
            }
    } else {
        /* a study configuration: the frequencies become unit harmonics */
        long conf = config ? -1 : (long)st->baseline;
        for (size_t c = 0; config && c < st->nconf; c++)
            if (!strcmp(st->conf[c].name, config)) conf = (long)c;
        if (conf < 0) {
            const char **names = rq_calloc(st->nconf + 1, sizeof *names);
            for (size_t c = 0; names && c < st->nconf; c++) names[c] = st->conf[c].name;
            const char *best = names ? rq_suggest(config, names, st->nconf) : NULL;
            snprintf(err, errlen, "the study has no configuration '%s'%s%s%s", config, best ? " (did you mean '" : "",
                     best ? best : "", best ? "'?)" : "");
            rq_free(names);
            rc = RQ_ERR_INPUT;
            goto done;
        }
        size_t nds = (size_t)nd, ns = st->nseats;
        h = rq_calloc(nf + 1, sizeof *h);
        occ = rq_malloc(ns + 1);
        t = table_new(3 * ns * nds, nf);
        rq_cplx *acc = rq_malloc((3 * ns * nf + 1) * sizeof *acc);
        rq_cplx one = 1.0;
        if (!h || !occ || !t || !acc) {
            rq_free(acc);
            goto done;
        }
        memset(occ, 1, ns);
        size_t save_nh = st->nh;
        rq_rt_harmonic *save_h = st->h;
        for (size_t j = 0; j < nds; j++) {
            for (size_t k = 0; k < nf; k++) {
                h[k].f_hz = f_hz[k];
                h[k].nf = 1;
                h[k].in = &din[j];
                h[k].amp = &one;
            }
            st->h = h;
            st->nh = nf;
            rc = rq_interface_new(st, 0, &ifc, err, errlen);
            rq_eval_out eo = {acc, 1, 0, NULL, NULL};
            if (rc == RQ_OK) rc = rq_eval_coupled(st, ifc, (size_t)conf, occ, &eo, err, errlen);
            rq_interface_free(ifc);
            ifc = NULL;
            st->h = save_h;
            st->nh = save_nh;
            if (rc != RQ_OK) {
                rq_free(acc);
                goto done;
            }
            rc = RQ_ERR_NOMEM;
            for (size_t si = 0; si < ns; si++)
                for (int a = 0; a < 3; a++) {
                    size_t e = t->n;
                    char *nm = rq_sprintf(s, "%s.%c", st->seat[si].name, 'x' + a);
                    if (!nm || !(t->drive[e] = rq_strdup(plant->in_name[din[j]])) || !(t->output[e] = rq_strdup(nm))) {
                        rq_free(acc);
                        goto done;
                    }
                    t->quantity[e] = qname[2];
                    for (size_t k = 0; k < nf; k++) {
                        rq_cplx v = acc[(size_t)a + 3 * (k + si * nf)];
                        t->re[e * nf + k] = creal(v);
                        t->im[e * nf + k] = cimag(v);
                    }
                    t->n++;
                }
        }
        rq_free(acc);
    }
    *out = t;
    t = NULL;
    rc = RQ_OK;
done:
    rq_frf_table_free(t);
    rq_free(din);
    rq_free(rows);
    rq_free(w);
    rq_free(G);
    rq_free(h);
    rq_free(occ);
    if (st) rq_rt_study_free(st);
    else rq_plant_free(plant);
    return rc;
}
