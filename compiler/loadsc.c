/*
 * loadsc.c — random loads of a `kind: loads` file (issue 17): `psd:`, the
 * one-sided cross-spectral density matrix of the forces, into st->psd
 * (runtime/study.h); runtime/psd.c evaluates it.
 *
 *   psd:
 *     frequencies: [0.5, 20, 80]        # Hz, strictly increasing, > 0
 *     forces:                           # auto-spectra, N^2/Hz (N^2 m^2/Hz for moments)
 *       hub.z: 1.0e4                    # one value: constant over the frequencies
 *       hub.x: [1e3, 2e3, 1e3]          # or one value per frequency
 *     cross:                            # optional cross-spectra S_ab (S_ba = conj S_ab)
 *       - {between: [hub.x, hub.z], re: 500, im: [0, 10, 0]}
 *
 * Between the tabulated frequencies every entry is linear in f; outside
 * them the spectrum is zero.  Every value is checked where it is written:
 * finite, auto-spectra not negative, the matrix positive semidefinite at
 * every tabulated frequency (then it is between them too: a convex
 * combination of PSD matrices is PSD), names of plant inputs with a "did you
 * mean", each pair once.
 */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "front.h"
#include "matread.h"
#include "plant.h"
#include "study.h"
#include "studyc.h"

static int nomem(rq_session *s)
{
    s->oom = 1;
    return -1;
}

/* The values of v at the nf frequencies: a number or expression (the same at
 * every frequency) or a list of nf of them.  0, or -1 with errors. */
static int values(rq_session *s, const rq_doc *ld, const rq_node *v, size_t nf, double *out, const char *what)
{
    if (v->type == RQ_SEQ) {
        if (v->n != nf) {
            rq_error(s, v->span, "psd-length", "%s has %zu value%s for %zu frequencies", what, v->n,
                     v->n == 1 ? "" : "s", nf);
            return -1;
        }
        int bad = 0;
        for (size_t k = 0; k < nf; k++) {
            if (rq_eval(s, ld->scope, v->items[k], &out[k]) != 0) bad++;
            else if (!(fabs(out[k]) <= RQ_LOAD_MAX * RQ_LOAD_MAX)) {
                rq_error(s, v->items[k]->span, "range", "a spectral density of %.17g is beyond %g", out[k],
                         RQ_LOAD_MAX * RQ_LOAD_MAX);
                bad++;
            }
        }
        return bad ? -1 : 0;
    }
    double c;
    if (rq_eval(s, ld->scope, v, &c) != 0) return -1;
    if (!(fabs(c) <= RQ_LOAD_MAX * RQ_LOAD_MAX)) {
        rq_error(s, v->span, "range", "a spectral density of %.17g is beyond %g", c, RQ_LOAD_MAX * RQ_LOAD_MAX);
        return -1;
    }
    for (size_t k = 0; k < nf; k++) out[k] = c;
    return 0;
}

/* The span of value k of v (the list item, or v itself). */
static rq_span at(const rq_node *v, size_t k) { return v->type == RQ_SEQ ? v->items[k]->span : v->span; }

/* Input name -> index among the PSD's inputs (adding it), or -1 with an
 * error when the plant has no such input. */
static long input(rq_session *s, rq_rt_study *st, const rq_node *name, const char **names)
{
    rq_rt_psd *p = st->psd;
    long in = st->plant ? rq_plant_find_input(st->plant, name->text) : (long)p->nin;
    if (in < 0) {
        rq_diag *d = rq_error(s, name->span, "unknown-channel", "the plant has no input '%s'", name->text);
        const char **c = rq_salloc(s, (st->plant->m + 1) * sizeof *c);
        if (c) {
            for (size_t i = 0; i < st->plant->m; i++) c[i] = st->plant->in_name[i];
            rq_diag_suggest(s, d, name->text, c, st->plant->m);
        }
        return -1;
    }
    for (size_t i = 0; i < p->nin; i++)
        if (!strcmp(names[i], name->text)) return (long)i;
    return -2; /* not among the forces */
}

/* Is the Hermitian n x n matrix A (ld n) positive semidefinite?  A Cholesky
 * factorisation with a relative tolerance on the pivots (rounding of a
 * semidefinite matrix may leave a pivot of -1e-16 times the diagonal). */
static int is_psd(size_t n, const rq_cplx *A, rq_cplx *L)
{
    memcpy(L, A, n * n * sizeof *L);
    double big = 0;
    for (size_t i = 0; i < n; i++) big = fmax(big, creal(A[i + i * n]));
    double tol = 1e-12 * big;
    for (size_t j = 0; j < n; j++) {
        double d = creal(L[j + j * n]);
        for (size_t k = 0; k < j; k++) d -= creal(L[j + k * n] * conj(L[j + k * n]));
        if (d < -tol) return 0;
        if (d <= tol) {
            /* a zero pivot: the rest of the column must vanish too */
            for (size_t i = j + 1; i < n; i++) {
                rq_cplx v = L[i + j * n];
                for (size_t k = 0; k < j; k++) v -= L[i + k * n] * conj(L[j + k * n]);
                if (cabs(v) > tol) return 0;
                L[i + j * n] = 0;
            }
            L[j + j * n] = 0;
            continue;
        }
        double r = sqrt(d);
        L[j + j * n] = r;
        for (size_t i = j + 1; i < n; i++) {
            rq_cplx v = L[i + j * n];
            for (size_t k = 0; k < j; k++) v -= L[i + k * n] * conj(L[j + k * n]);
            L[i + j * n] = v / r;
        }
    }
    return 1;
}

int rq_loads_psd(rq_session *s, rq_rt_study *st, const rq_doc *ld, const rq_node *psd)
{
    const rq_node *fr = rq_map_get(psd, "frequencies"), *fo = rq_map_get(psd, "forces");
    const rq_node *cr = rq_map_get(psd, "cross");
    int bad = 0;
    rq_rt_psd *p = st->psd = rq_calloc(1, sizeof *p);
    if (!p) return nomem(s);
    p->rtol = 1e-6;
    size_t nf = fr->n, n = fo->n;
    p->f = rq_calloc(nf + 1, sizeof *p->f);
    p->in = rq_calloc(n + 1, sizeof *p->in);
    p->S = rq_calloc(nf * n * n + 1, sizeof *p->S);
    const char **names = rq_salloc(s, (n + 1) * sizeof *names);
    const rq_node **diag_at = rq_salloc(s, (n + 1) * sizeof *diag_at);
    double *v = rq_salloc(s, (2 * nf + 1) * sizeof *v);
    rq_cplx *L = rq_salloc(s, (n * n + 1) * sizeof *L);
    if (!p->f || !p->in || !p->S || !names || !v || !diag_at || !L) return nomem(s);
    p->nf = nf;
    for (size_t k = 0; k < nf; k++) {
        if (rq_eval(s, ld->scope, fr->items[k], &p->f[k]) != 0) {
            bad++;
            continue;
        }
        if (!(p->f[k] > 0) || !(p->f[k] <= RQ_FREQ_MAX_HZ)) {
            rq_error(s, fr->items[k]->span, "range", "a frequency of the spectrum must be in (0, %g] Hz, got %.17g",
                     RQ_FREQ_MAX_HZ, p->f[k]);
            bad++;
        } else if (k > 0 && !(p->f[k] > p->f[k - 1])) {
            rq_diag_note(s,
                         rq_error(s, fr->items[k]->span, "not-increasing",
                                  "the frequencies of the spectrum must increase: %.17g Hz follows %.17g Hz", p->f[k],
                                  p->f[k - 1]),
                         "list them in increasing order, each once");
            bad++;
        }
    }
    if (bad) return -1;
    size_t nin = 0;
    for (size_t i = 0; i < n; i++) {
        const rq_pair *fp = &fo->pairs[i];
        long in = st->plant ? rq_plant_find_input(st->plant, fp->key->text) : 0;
        if (in < 0) {
            (void)input(s, st, fp->key, names);
            bad++;
            continue;
        }
        if (values(s, ld, fp->val, nf, v, "the spectral density") != 0) {
            bad++;
            continue;
        }
        for (size_t k = 0; k < nf; k++)
            if (v[k] < 0) {
                rq_error(s, at(fp->val, k), "negative-psd",
                         "a power spectral density cannot be negative, got %.17g N^2/Hz at %.17g Hz", v[k], p->f[k]);
                bad++;
                break;
            }
        p->in[nin] = (size_t)in;
        names[nin] = fp->key->text;
        diag_at[nin] = fp->val;
        for (size_t k = 0; k < nf; k++) p->S[k * n * n + nin + nin * n] = v[k];
        nin++;
    }
    p->nin = nin;
    if (bad) return -1;
    /* the matrix is laid out for n inputs; nin == n here */
    for (size_t c = 0; cr && c < cr->n; c++) {
        const rq_node *e = cr->items[c];
        const rq_node *bt = rq_map_get(e, "between"), *re = rq_map_get(e, "re"), *im = rq_map_get(e, "im");
        long ij[2];
        for (int q = 0; q < 2; q++) {
            ij[q] = input(s, st, bt->items[q], names);
            if (ij[q] == -2) {
                rq_diag_note(s,
                             rq_error(s, bt->items[q]->span, "psd-cross",
                                      "'%s' has no auto-spectrum under 'forces:'", bt->items[q]->text),
                             "a cross-spectrum joins two forces that both have one");
            }
        }
        if (ij[0] < 0 || ij[1] < 0) {
            bad++;
            continue;
        }
        if (ij[0] == ij[1]) {
            rq_error(s, bt->span, "psd-cross", "a cross-spectrum joins two different forces, got '%s' twice",
                     bt->items[0]->text);
            bad++;
            continue;
        }
        for (size_t d = 0; d < c; d++) {
            const rq_node *b2 = rq_map_get(cr->items[d], "between");
            if ((!strcmp(b2->items[0]->text, bt->items[0]->text) && !strcmp(b2->items[1]->text, bt->items[1]->text)) ||
                (!strcmp(b2->items[0]->text, bt->items[1]->text) && !strcmp(b2->items[1]->text, bt->items[0]->text))) {
                rq_diag_note(s, rq_error(s, bt->span, "duplicate", "the cross-spectrum of '%s' and '%s' is given twice",
                                         bt->items[0]->text, bt->items[1]->text),
                             "give each pair once: S_ba is the conjugate of S_ab");
                bad++;
            }
        }
        for (size_t k = 0; k < 2 * nf; k++) v[k] = 0;
        if ((re && values(s, ld, re, nf, v, "re") != 0) || (im && values(s, ld, im, nf, v + nf, "im") != 0)) {
            bad++;
            continue;
        }
        size_t a = (size_t)ij[0], b = (size_t)ij[1];
        for (size_t k = 0; k < nf; k++) {
            rq_cplx sab = v[k] + I * v[nf + k];
            p->S[k * n * n + a + b * n] = sab;
            p->S[k * n * n + b + a * n] = conj(sab);
        }
    }
    if (bad) return -1;
    for (size_t k = 0; k < nf; k++)
        if (!is_psd(n, p->S + k * n * n, L)) {
            /* point at a cross-spectrum that breaks |S_ab|^2 <= S_aa S_bb, if one does */
            rq_span where = cr ? cr->span : fo->span;
            for (size_t c = 0; cr && c < cr->n; c++) {
                const rq_node *e = cr->items[c], *bt = rq_map_get(e, "between");
                const rq_node *re = rq_map_get(e, "re"), *im = rq_map_get(e, "im");
                size_t a = 0, b = 0;
                while (a < n && strcmp(names[a], bt->items[0]->text)) a++;
                while (b < n && strcmp(names[b], bt->items[1]->text)) b++;
                if (a == n || b == n) continue;
                const rq_cplx *Sk = p->S + k * n * n;
                double ab = cabs(Sk[a + b * n]);
                if (ab * ab > creal(Sk[a + a * n]) * creal(Sk[b + b * n]) * (1 + 1e-12)) {
                    where = re ? at(re, k) : im ? at(im, k) : e->span;
                    break;
                }
            }
            rq_diag *d = rq_error(s, where, "not-psd",
                                  "the cross-spectral matrix is not positive semidefinite at %.17g Hz", p->f[k]);
            rq_diag_note(s, d, "every |S_ab|^2 must be at most S_aa S_bb, and the whole matrix a covariance");
            return -1;
        }
    return 0;
}

/* ---- load time histories ---------------------------------------------------- */
/*
 *   time_history:
 *     file: hub.csv               # numbers only (CSV, '#' comments), or {mat: F.mat, variable: F}
 *     fs: 500                     # Hz; or time: 1 (the 1-based column of the time, uniform to 1 %)
 *     forces: {hub.z: 2, hub.x: 3}   # plant input: its 1-based column (N or N m)
 *     periodic: true              # the record is one period (steady state); default false: a transient
 *     pad: 30                     # transient: seconds of zeros appended so the response decays (default 30)
 *     settle: 0                   # seconds of output ignored at the start (default 0)
 *     histories: true             # also write DIR/histories.csv, the weighted histories
 */

#define TH_FS_MIN 160.0 /* twice the top of the ISO 2631-1 band (80 Hz): the weighting needs it */

static size_t th_mat_limit(const rq_session *s)
{
    long long v = rq_session_limit(s, RQ_LIMIT_MATRIX_ENTRIES);
    return v > 0 ? (size_t)v : 0;
}

/* A positive-or-zero seconds value of key k (default dflt). */
static int th_seconds(rq_session *s, const rq_doc *ld, const rq_node *th, const char *k, double dflt, double *out)
{
    const rq_node *n = rq_map_get(th, k);
    *out = dflt;
    if (!n) return 0;
    if (rq_eval(s, ld->scope, n, out) != 0) return -1;
    if (!(*out >= 0) || !(*out <= 1e6)) {
        rq_error(s, n->span, "range", "'%s' is a time in seconds from 0 to 1e6, got %.17g", k, *out);
        return -1;
    }
    return 0;
}

int rq_loads_time_history(rq_session *s, rq_rt_study *st, const rq_doc *ld, const rq_node *th)
{
    const rq_node *fn = rq_map_get(th, "file"), *fsn = rq_map_get(th, "fs"), *tn = rq_map_get(th, "time");
    const rq_node *fo = rq_map_get(th, "forces"), *pe = rq_map_get(th, "periodic");
    rq_rt_th *p = st->th = rq_calloc(1, sizeof *p);
    if (!p) return nomem(s);
    p->periodic = pe && pe->boolean;
    const rq_node *hi = rq_map_get(th, "histories");
    p->histories = hi && hi->boolean;
    if (th_seconds(s, ld, th, "pad", 30.0, &p->pad_s) != 0 || th_seconds(s, ld, th, "settle", 0.0, &p->settle_s) != 0)
        return -1;
    if ((fsn != NULL) == (tn != NULL)) {
        rq_error(s, th->span, "time-history", "give the sampling rate as either 'fs:' or 'time:' (a time column)");
        return -1;
    }
    /* the record */
    rq_matrix m = {0, 0, NULL};
    rq_read_err e = {0, 0, "", 0};
    const rq_node *pathn = fn->type == RQ_MAP ? rq_map_get(fn, "mat") : fn;
    const char *path = rq_path_join(s, ld->path, pathn->text);
    if (!path) return nomem(s);
    int rc;
    size_t len = strlen(path);
    if (fn->type == RQ_MAP)
        rc = rq_matrix_read_mat(path, rq_map_get(fn, "variable")->text, th_mat_limit(s),
                                rq_session_limit(s, RQ_LIMIT_FILE_BYTES), &m, &e);
    else if (len > 4 && !strcmp(path + len - 4, ".csv"))
        rc = rq_matrix_read_csv(path, th_mat_limit(s), rq_session_limit(s, RQ_LIMIT_FILE_BYTES), &m, &e);
    else {
        rq_error(s, fn->span, "file-kind", "a load time history is a .csv file or {mat: FILE.mat, variable: NAME}, got '%s'",
                 fn->text);
        return -1;
    }
    rq_data_file_add(s, path);
    if (rc != 0) {
        if (e.line > 0) {
            rq_span sp = {{path, e.line, e.col > 0 ? e.col : 1}, {path, e.line, (e.col > 0 ? e.col : 1) + 1}};
            rq_diag_context(s, rq_error(s, sp, "matrix", "%s", e.msg), fn->span, "while reading the load time history");
        } else {
            rq_error(s, fn->span, "matrix", "load time history: %s", e.msg);
        }
        rq_free(m.v);
        return -1;
    }
    int bad = 0;
    p->nt = m.rows;
    if (m.rows < 2) {
        rq_error(s, fn->span, "time-history", "a load time history needs at least 2 samples, got %zu", m.rows);
        bad++;
    }
    /* the rate: given, or from the time column (uniform to 1 %) */
    if (!bad && fsn) {
        if (rq_eval(s, ld->scope, fsn, &p->fs) != 0) bad++;
    } else if (!bad) {
        double tc = 0;
        if (rq_eval(s, ld->scope, tn, &tc) != 0) bad++;
        else if (!(tc >= 1) || !(tc <= (double)m.cols) || tc != floor(tc)) {
            rq_error(s, tn->span, "column", "the time column must be a column of the file, 1 to %zu, got %.17g", m.cols, tc);
            bad++;
        } else {
            const double *t = m.v + ((size_t)tc - 1) * m.rows;
            double dt = (t[m.rows - 1] - t[0]) / (double)(m.rows - 1);
            for (size_t k = 1; k < m.rows && !bad; k++)
                if (!(fabs(t[k] - t[k - 1] - dt) <= 0.01 * fabs(dt)) || !(dt > 0)) {
                    rq_error(s, tn->span, "time-history",
                             "the time column is not uniform: sample %zu is %.17g s after the one before, the mean "
                             "interval is %.17g s",
                             k + 1, t[k] - t[k - 1], dt);
                    bad++;
                }
            if (!bad) p->fs = 1 / dt;
        }
    }
    if (!bad && !(p->fs >= TH_FS_MIN && p->fs <= 1e7)) {
        rq_diag_note(s, rq_error(s, fsn ? fsn->span : tn->span, "sample-rate",
                                 "a sampling rate of %.6g Hz is too low for the ISO 2631-1 weighting", p->fs),
                     "the weighting's band reaches 80 Hz: sample at %g Hz or more", TH_FS_MIN);
        bad++;
    }
    size_t n = fo->n;
    p->in = rq_calloc(n + 1, sizeof *p->in);
    p->F = rq_calloc(n * m.rows + 1, sizeof *p->F);
    if (!p->in || !p->F) {
        rq_free(m.v);
        return nomem(s);
    }
    for (size_t i = 0; i < n && !bad; i++) {
        const rq_pair *fp = &fo->pairs[i];
        long in = st->plant ? rq_plant_find_input(st->plant, fp->key->text) : 0;
        if (in < 0) {
            rq_diag *d = rq_error(s, fp->key->span, "unknown-channel", "the plant has no input '%s'", fp->key->text);
            const char **c = rq_salloc(s, (st->plant->m + 1) * sizeof *c);
            if (c) {
                for (size_t k = 0; k < st->plant->m; k++) c[k] = st->plant->in_name[k];
                rq_diag_suggest(s, d, fp->key->text, c, st->plant->m);
            }
            bad++;
            continue;
        }
        double col = 0;
        if (rq_eval(s, ld->scope, fp->val, &col) != 0) {
            bad++;
            continue;
        }
        if (!(col >= 1) || !(col <= (double)m.cols) || col != floor(col)) {
            rq_error(s, fp->val->span, "column", "the file has %zu column%s; '%s' names column %.17g", m.cols,
                     m.cols == 1 ? "" : "s", fp->key->text, col);
            bad++;
            continue;
        }
        for (size_t k = 0; k < i; k++)
            if (fp->key->text && !strcmp(fo->pairs[k].key->text, fp->key->text)) bad++;
        const double *v = m.v + ((size_t)col - 1) * m.rows;
        for (size_t k = 0; k < m.rows; k++)
            if (!(fabs(v[k]) <= RQ_LOAD_MAX)) {
                rq_error(s, fp->val->span, "range", "sample %zu of '%s' is %.17g, beyond %g (N or N m)", k + 1,
                         fp->key->text, v[k], RQ_LOAD_MAX);
                bad++;
                break;
            }
        p->in[p->nin] = (size_t)in;
        memcpy(p->F + p->nin * m.rows, v, m.rows * sizeof *v);
        p->nin++;
    }
    rq_free(m.v);
    return bad ? -1 : 0;
}
