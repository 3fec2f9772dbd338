/*
 * plantc.c — elaborate a `kind: plant` document into a runtime plant.
 *
 * Sources (docs/studies.md):
 *   network: FILE     a network (usually a 3-D stick model, no ports): the
 *                     structural form M q'' + C q' + K q = V f; every node
 *                     DOF is a channel "node.comp" (force or moment in,
 *                     displacement out), plus `channels:` along a direction
 *   statespace:       A, B, C, D from Matrix Market, CSV, inline rows or a
 *                     MAT-file; `inputs:` name the columns of B, `outputs:`
 *                     the rows of C with their quantity
 *   modal:            natural frequencies, damping ratios, modal masses and
 *                     mode shapes at the channels listed in `inputs:`
 *   parametric:       state-space models on a grid of operating points,
 *                     interpolated to the plant's point (plant_param.c)
 * `damping: {modal: zeta}` adds modal damping to network and modal plants.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic.h"

#include "front.h"
#include "la_hess.h"
#include "matread.h"
#include "nastran.h"
#include "net.h"
#include "plant.h"
#include "plant_param.h"
#include "plant_sparse.h"
#include "studyc.h"

/* A matrix field: file name (by extension) or inline rows. */
/* The session's matrix-entries limit, for the readers. */
static size_t mat_limit(const rq_session *s)
{
    long long v = rq_session_limit(s, RQ_LIMIT_MATRIX_ENTRIES);
    return v > 0 ? (size_t)v : 0;
}

/* The session's file-bytes limit, for the readers. */
static long long file_limit(const rq_session *s) { return rq_session_limit(s, RQ_LIMIT_FILE_BYTES); }

/* The limit a reader's error names, if any. */
static void read_limit(rq_diag *d, const rq_read_err *e)
{
    if (e->over_limit) rq_diag_limit(d, e->over_limit == 2 ? RQ_LIMIT_FILE_BYTES : RQ_LIMIT_MATRIX_ENTRIES);
}

static int read_matrix(rq_session *s, const rq_doc *doc, const rq_node *n, const char *what, rq_matrix *m)
{
    memset(m, 0, sizeof *m);
    if (n->type == RQ_SEQ) {
        size_t rows = n->n, cols = rows ? n->items[0]->n : 0;
        for (size_t i = 0; i < rows; i++)
            if (n->items[i]->n != cols) {
                rq_error(s, n->items[i]->span, "ragged", "%s: row %zu has %zu entries, row 1 has %zu", what, i + 1,
                         n->items[i]->n, cols);
                return -1;
            }
        m->rows = rows;
        m->cols = cols;
        m->v = rq_calloc(rows * cols + 1, sizeof *m->v);
        if (!m->v) return -1;
        for (size_t i = 0; i < rows; i++)
            for (size_t j = 0; j < cols; j++)
                if (rq_eval(s, doc->scope, n->items[i]->items[j], &m->v[i + j * rows]) != 0) return -1;
        return 0;
    }
    const char *path = rq_path_join(s, doc->path, n->text);
    if (!path) return -1;
    rq_read_err e = {0, 0, "", 0};
    size_t len = strlen(path);
    int rc;
    if (len > 4 && !strcmp(path + len - 4, ".mtx")) rc = rq_matrix_read_mtx(path, mat_limit(s), file_limit(s), m, &e);
    else if (len > 4 && !strcmp(path + len - 4, ".csv")) rc = rq_matrix_read_csv(path, mat_limit(s), file_limit(s), m, &e);
    else {
        rq_error(s, n->span, "file-kind", "%s: expected a .mtx or .csv file (or a MAT-file through 'mat:'), got '%s'",
                 what, n->text);
        return -1;
    }
    rq_data_file_add(s, path);
    if (rc != 0) {
        if (e.line > 0) {
            rq_span sp = {{path, e.line, e.col > 0 ? e.col : 1}, {path, e.line, (e.col > 0 ? e.col : 1) + 1}};
            rq_diag *d = rq_error(s, sp, "matrix", "%s", e.msg);
            rq_diag_context(s, d, n->span, "while reading matrix %s", what);
            read_limit(d, &e);
        } else {
            rq_diag *d = rq_error(s, n->span, "matrix", "%s: %s", what, e.msg);
            read_limit(d, &e);
        }
        return -1;
    }
    return 0;
}

static int names_from(rq_session *s, const rq_node *list, char ***names, int **order, size_t *n)
{
    *n = list ? list->n : 0;
    *names = rq_calloc(*n + 1, sizeof **names);
    if (order) *order = rq_calloc(*n + 1, sizeof **order);
    if (!*names || (order && !*order)) return -1;
    for (size_t i = 0; i < *n; i++) {
        const rq_node *it = list->items[i];
        const rq_node *nm = it->type == RQ_MAP ? rq_map_get(it, "name") : it;
        (*names)[i] = rq_strdup(nm->text);
        if (!(*names)[i]) return -1;
        if (order && it->type == RQ_MAP) {
            const rq_node *q = rq_map_get(it, "quantity");
            (*order)[i] = !q ? 0 : rq_node_is(q, "velocity") ? 1 : rq_node_is(q, "acceleration") ? 2 : 0;
        }
    }
    (void)s;
    return 0;
}

static int check_dims(rq_session *s, const rq_node *at, const char *what, const rq_matrix *m, size_t rows,
                      size_t cols)
{
    if (m->rows == rows && m->cols == cols) return 0;
    rq_error(s, at->span, "dimension", "%s is %zu x %zu, expected %zu x %zu", what, m->rows, m->cols, rows, cols);
    return -1;
}

/* A, B, C, D of a `statespace:` mapping (inline rows, .mtx/.csv files or a
 * MAT-file), unchecked against each other; D may come back empty (zero). */
int rq_plant_ss_read(rq_session *s, const rq_doc *doc, const rq_node *src, rq_matrix m[4])
{
    static const char *const names[4] = {"A", "B", "C", "D"};
    memset(m, 0, 4 * sizeof *m);
    const rq_node *mat = rq_map_get(src, "mat");
    if (mat) {
        const rq_node *vars = rq_map_get(src, "variables");
        const char *path = rq_path_join(s, doc->path, mat->text);
        if (!path) return -1;
        rq_data_file_add(s, path);
        for (int k = 0; k < 4; k++) {
            const rq_node *vn = rq_map_get(vars, names[k]);
            rq_read_err e = {0, 0, "", 0};
            if (rq_matrix_read_mat(path, vn ? vn->text : names[k], mat_limit(s), file_limit(s), &m[k], &e) != 0) {
                if (k == 3 && !vn && strstr(e.msg, "no variable")) continue; /* D optional */
                rq_diag *d = rq_error(s, (vn ? vn : mat)->span, "matrix", "%s", e.msg);
                read_limit(d, &e);
                return -1;
            }
        }
        return 0;
    }
    for (int k = 0; k < 4; k++) {
        const rq_node *mn = rq_map_get(src, names[k]);
        if (!mn) {
            if (k == 3) continue;
            rq_error(s, src->span, "missing-key", "statespace source needs matrix %s (or 'mat:')", names[k]);
            return -1;
        }
        if (read_matrix(s, doc, mn, names[k], &m[k]) != 0) return -1;
    }
    return 0;
}

/* Where to point at for a problem with matrix `which` of a statespace
 * mapping: the matrix's own field, else the MAT-file, else the mapping. */
const rq_node *rq_plant_ss_where(const rq_node *src, const char *which)
{
    const rq_node *n = rq_map_get(src, which);
    if (n) return n;
    n = rq_map_get(src, "mat");
    return n ? n : src;
}

/* Shapes of A, B, C, D against each other and the channel lists (m inputs,
 * q outputs). */
int rq_plant_ss_check(rq_session *s, const rq_node *src, const rq_matrix m[4], size_t nin, size_t nout)
{
    size_t n = m[0].rows;
    if (m[0].rows != m[0].cols) {
        rq_error(s, rq_plant_ss_where(src, "A")->span, "dimension", "A must be square, got %zu x %zu", m[0].rows,
                 m[0].cols);
        return -1;
    }
    long long maxn = rq_session_limit(s, RQ_LIMIT_STATES);
    if ((long long)n > maxn) {
        rq_diag *d = rq_error(s, rq_plant_ss_where(src, "A")->span, "too-many-states",
                              "the plant has %zu states, more than the limit of %lld (the limit 'states')", n, maxn);
        rq_diag_limit(d, RQ_LIMIT_STATES);
        return -1;
    }
    if (check_dims(s, rq_plant_ss_where(src, "B"), "B", &m[1], n, nin) ||
        check_dims(s, rq_plant_ss_where(src, "C"), "C", &m[2], nout, n))
        return -1;
    if (m[3].v && check_dims(s, rq_plant_ss_where(src, "D"), "D", &m[3], nout, nin)) return -1;
    return 0;
}

/* Channel names and output quantities of a state-space plant. */
int rq_plant_ss_channels(rq_session *s, const rq_doc *doc, rq_plant *p)
{
    const rq_node *inputs = rq_map_get(doc->root, "inputs"), *outputs = rq_map_get(doc->root, "outputs");
    if (names_from(s, inputs, &p->in_name, NULL, &p->m) || names_from(s, outputs, &p->out_name, &p->out_order, &p->p)) {
        s->oom = 1;
        return -1;
    }
    return 0;
}

static int source_statespace(rq_session *s, const rq_doc *doc, const rq_node *src, rq_plant *p)
{
    const rq_node *inputs = rq_map_get(doc->root, "inputs"), *outputs = rq_map_get(doc->root, "outputs");
    rq_matrix m[4];
    int rc = -1;
    if (!inputs || !outputs) {
        rq_error(s, src->span, "missing-key", "a statespace plant needs 'inputs:' and 'outputs:' naming B's columns and C's rows");
        return -1;
    }
    if (rq_plant_ss_read(s, doc, src, m) != 0 || rq_plant_ss_check(s, src, m, inputs->n, outputs->n) != 0) goto done;
    p->form = RQ_PLANT_SS;
    p->n = m[0].rows;
    p->A = m[0].v, m[0].v = NULL;
    p->B = m[1].v, m[1].v = NULL;
    p->C = m[2].v, m[2].v = NULL;
    p->D = m[3].v, m[3].v = NULL;
    if (rq_plant_ss_channels(s, doc, p) != 0) goto done;
    rc = 0;
done:
    for (int k = 0; k < 4; k++) rq_matrix_free(&m[k]);
    return rc;
}

/* Superimposed modal damping on M, C, K: C += M Phi diag(2 zeta w) Phi^T M
 * with mass-normalised modes (M must be positive definite). */
static int add_modal_damping(rq_session *s, rq_plant *p, double zeta, rq_span sp)
{
    size_t n = p->n;
    int rc = -1;
    double *V = rq_malloc(n * n * sizeof *V), *w = rq_malloc(n * sizeof *w);
    double *Mh = rq_malloc(n * n * sizeof *Mh), *T = rq_malloc(n * n * sizeof *T), *Kt = rq_malloc(n * n * sizeof *Kt);
    if (!V || !w || !Mh || !T || !Kt) goto done;
    memcpy(V, p->M, n * n * sizeof *V);
    if (rq_la_syev(n, V, n, w) != RQ_LA_OK || w[0] <= 1e-12 * w[n - 1]) {
        rq_error(s, sp, "modal-damping", "modal damping needs a positive definite mass matrix (a massless DOF?)");
        goto done;
    }
    /* Mh = M^-1/2 = V diag(w^-1/2) V^T */
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) T[i + j * n] = V[i + j * n] / sqrt(w[j]);
    rq_la_gemm('N', 'T', n, n, n, 1.0, T, n, V, n, 0.0, Mh, n);
    rq_la_gemm('N', 'N', n, n, n, 1.0, Mh, n, p->K, n, 0.0, T, n);
    rq_la_gemm('N', 'N', n, n, n, 1.0, T, n, Mh, n, 0.0, Kt, n);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < j; i++) Kt[i + j * n] = Kt[j + i * n] = 0.5 * (Kt[i + j * n] + Kt[j + i * n]);
    if (rq_la_syev(n, Kt, n, w) != RQ_LA_OK) goto done;
    /* Phi = Mh U;  M Phi = M^1/2 U = M Mh U */
    rq_la_gemm('N', 'N', n, n, n, 1.0, Mh, n, Kt, n, 0.0, V, n);   /* V = Phi */
    rq_la_gemm('N', 'N', n, n, n, 1.0, p->M, n, V, n, 0.0, T, n); /* T = M Phi */
    memcpy(Mh, T, n * n * sizeof *Mh);
    /* Rigid-body modes have w = 0 exactly; numerically they come out as
     * +-1e-9 w_max or so, in a basis that is arbitrary within the null
     * space.  Below 1e-8 w_max (a frequency 1e-4 of the highest) a mode is
     * taken as rigid and gets no damping, so the result does not depend on
     * that basis. */
    double wmax = w[n - 1] > 0 ? w[n - 1] : 0.0;
    for (size_t j = 0; j < n; j++) {
        double wk = w[j] > 1e-8 * wmax ? sqrt(w[j]) : 0.0;
        for (size_t i = 0; i < n; i++) Mh[i + j * n] *= 2 * zeta * wk;
    }
    rq_la_gemm('N', 'T', n, n, n, 1.0, Mh, n, T, n, 1.0, p->Cv, n);
    rc = 0;
done:
    rq_free(V);
    rq_free(w);
    rq_free(Mh);
    rq_free(T);
    rq_free(Kt);
    return rc;
}

static int source_network(rq_session *s, const rq_doc *doc, const rq_node *src, rq_plant *p)
{
    const rq_node *file = rq_map_get(src, "network");
    rq_doc *nd = rq_doc_load(s, file->text, "network", NULL, NULL, file->span);
    rq_network *net = NULL;
    if (!nd || !(net = rq_net_compile_doc(s, nd))) return -1;
    int rc = -1;
    if (rq_network_port_count(net) > 0) {
        rq_error(s, file->span, "plant-ports", "a plant network must be free (no ports); '%s' has %zu", rq_network_name(net),
                 rq_network_port_count(net));
        goto done;
    }
    const double *M, *C, *K;
    size_t n = rq_net_matrices(net, &M, &C, &K);
    const rq_node *chans = rq_map_get(doc->root, "channels");
    size_t nextra = chans ? chans->n : 0, nch = n + nextra;
    p->form = RQ_PLANT_MCK;
    p->n = n;
    p->M = rq_malloc(n * n * sizeof *p->M);
    p->Cv = rq_malloc(n * n * sizeof *p->Cv);
    p->K = rq_malloc(n * n * sizeof *p->K);
    p->V = rq_calloc(n * nch + 1, sizeof *p->V);
    p->in_name = rq_calloc(nch + 1, sizeof *p->in_name);
    p->out_name = rq_calloc(nch + 1, sizeof *p->out_name);
    p->out_order = rq_calloc(nch + 1, sizeof *p->out_order);
    if (!p->M || !p->Cv || !p->K || !p->V || !p->in_name || !p->out_name || !p->out_order) {
        s->oom = 1;
        goto done;
    }
    memcpy(p->M, M, n * n * sizeof *M);
    memcpy(p->Cv, C, n * n * sizeof *C);
    memcpy(p->K, K, n * n * sizeof *K);
    p->m = p->p = nch;
    for (size_t i = 0; i < n; i++) {
        p->V[i + i * n] = 1.0;
        char *nm = rq_sprintf(s, "%s.%s", rq_network_dof_node(net, i), rq_network_dof_comp(net, i));
        if (!nm || !(p->in_name[i] = rq_strdup(nm)) || !(p->out_name[i] = rq_strdup(nm))) {
            s->oom = 1;
            goto done;
        }
    }
    for (size_t k = 0; k < nextra; k++) {
        const rq_pair *cp = &chans->pairs[k];
        const rq_node *node = rq_map_get(cp->val, "node"), *dir = rq_map_get(cp->val, "direction");
        const rq_node *rot = rq_map_get(cp->val, "rotation");
        int rotational = rot && rot->boolean;
        double d[3], norm = 0;
        for (int a = 0; a < 3; a++) {
            if (rq_eval(s, doc->scope, dir->items[a], &d[a]) != 0) goto done;
            norm += d[a] * d[a];
        }
        if (!(norm > 0)) {
            rq_error(s, dir->span, "range", "channel '%s': the direction must not be zero", cp->key->text);
            goto done;
        }
        for (size_t j = 0; j < n + k; j++)
            if (!strcmp(p->in_name[j], cp->key->text)) {
                rq_error(s, cp->key->span, "duplicate", "channel '%s' already exists", cp->key->text);
                goto done;
            }
        norm = sqrt(norm);
        int found = 0;
        for (int a = 0; a < 3; a++) {
            long dof = rq_network_find_dof(net, node->text, rq_dof_comp_names[a + (rotational ? 3 : 0)]);
            if (dof < 0) {
                if (d[a] == 0) continue;
                rq_error(s, node->span, "unknown-node", "channel '%s': node '%s' has no DOF %s in the plant network",
                         cp->key->text, node->text, rq_dof_comp_names[a + (rotational ? 3 : 0)]);
                goto done;
            }
            found = 1;
            p->V[(size_t)dof + (n + k) * n] = d[a] / norm;
        }
        if (!found) {
            rq_error(s, node->span, "unknown-node", "channel '%s': no DOF of node '%s' in the plant network", cp->key->text,
                     node->text);
            goto done;
        }
        if (!(p->in_name[n + k] = rq_strdup(cp->key->text)) || !(p->out_name[n + k] = rq_strdup(cp->key->text))) goto done;
    }
    rc = 0;
done:
    rq_network_free(net);
    return rc;
}

static int list_or_scalar(rq_session *s, const rq_doc *doc, const rq_node *n, size_t count, double dflt, double *out,
                          const char *what)
{
    if (!n) {
        for (size_t i = 0; i < count; i++) out[i] = dflt;
        return 0;
    }
    if (n->type == RQ_SEQ) {
        if (n->n != count) {
            rq_error(s, n->span, "dimension", "%s has %zu entries, expected one per mode (%zu)", what, n->n, count);
            return -1;
        }
        for (size_t i = 0; i < count; i++)
            if (rq_eval(s, doc->scope, n->items[i], &out[i]) != 0) return -1;
        return 0;
    }
    double v;
    if (rq_eval(s, doc->scope, n, &v) != 0) return -1;
    for (size_t i = 0; i < count; i++) out[i] = v;
    return 0;
}

/* A matrix field that may also be a MAT-file variable: {mat: FILE,
 * variable: NAME}; otherwise as read_matrix. */
static int read_matrix_field(rq_session *s, const rq_doc *doc, const rq_node *n, const char *what, rq_matrix *m)
{
    if (n->type != RQ_MAP) return read_matrix(s, doc, n, what, m);
    memset(m, 0, sizeof *m);
    const rq_node *mat = rq_map_get(n, "mat"), *var = rq_map_get(n, "variable");
    const char *path = rq_path_join(s, doc->path, mat->text);
    if (!path) return -1;
    rq_data_file_add(s, path);
    rq_read_err e = {0, 0, "", 0};
    if (rq_matrix_read_mat(path, var->text, mat_limit(s), file_limit(s), m, &e) != 0) {
        rq_diag *d = rq_error(s, var->span, "matrix", "%s: %s", what, e.msg);
        read_limit(d, &e);
        return -1;
    }
    return 0;
}

/* The residual flexibility of a modal plant (docs/theory.md, "Residual
 * flexibility"): `residual:` given, or computed from `static:`, the
 * channels' static flexibility G, as R = G - S with S = sum over the
 * retained elastic modes (f > 0) of phi phi^T / (mu w^2); rigid-body modes
 * (f = 0) are not in S, so G must be the elastic flexibility.  Both are
 * nch x nch, symmetric to 1e-9 of their largest entry (then symmetrised)
 * and R positive semidefinite to 1e-9 of the static flexibility's largest
 * eigenvalue.  With `residual: false` the static flexibility only feeds the
 * truncation check.  Warns (on `static:`) when a channel's share of its
 * static flexibility captured by the retained modes, S_ii / G_ii, is below
 * RQ_MODAL_SHARE_MIN and no residual is applied.  p->Rf is set when a
 * residual applies. */
static int modal_residual(rq_session *s, const rq_doc *doc, const rq_node *src, const rq_node *inputs, rq_plant *p,
                          const double *f, const double *mu)
{
    const rq_node *rn = rq_map_get(src, "residual"), *gn = rq_map_get(src, "static");
    int off = rn && rn->type == RQ_BOOL && !rn->boolean;
    if (rn && rn->type == RQ_BOOL && rn->boolean) {
        rq_diag *d = rq_error(s, rn->span, "residual", "'residual: true' names no flexibility");
        rq_diag_note(s, d, "give the residual flexibility as a matrix, or 'static:' for rideq to compute it");
        return -1;
    }
    if (!rn && !gn) return 0;
    if (rn && !off && gn) {
        rq_diag *d = rq_error(s, rn->span, "residual", "give 'residual:' or 'static:', not both");
        rq_diag_context(s, d, gn->span, "the static flexibility is given here");
        rq_diag_note(s, d, "'static:' alone makes rideq compute the residual; 'residual: false' with it only checks the truncation");
        return -1;
    }
    if (off && !gn) {
        rq_error(s, rn->span, "residual", "'residual: false' needs 'static:' (without either, no residual is applied)");
        return -1;
    }
    const rq_node *at = gn ? gn : rn;
    const char *what = gn ? "the static flexibility" : "the residual flexibility";
    size_t nch = inputs->n, nm = p->n;
    rq_matrix X = {0};
    int rc = -1;
    double *S = NULL, *W = NULL, *ev = NULL;
    if (read_matrix_field(s, doc, at, gn ? "static" : "residual", &X) != 0) goto done;
    if (X.rows != nch || X.cols != nch) {
        rq_error(s, at->span, "dimension", "%s is %zu x %zu, expected %zu x %zu (one row and column per channel of 'inputs:')",
                 what, X.rows, X.cols, nch, nch);
        goto done;
    }
    double big = 0;
    for (size_t k = 0; k < nch * nch; k++) big = fmax(big, fabs(X.v[k]));
    for (size_t j = 0; j < nch; j++)
        for (size_t i = j + 1; i < nch; i++) {
            double a = X.v[i + j * nch], b = X.v[j + i * nch];
            if (fabs(a - b) > 1e-9 * big) {
                rq_diag *d = rq_error(s, at->span, "not-symmetric",
                                      "%s is not symmetric: entry (%zu, %zu) is %.9g, entry (%zu, %zu) is %.9g", what,
                                      i + 1, j + 1, a, j + 1, i + 1, b);
                rq_diag_note(s, d, "a flexibility of collocated channels is symmetric (Maxwell-Betti); rows and columns are the channels of 'inputs:' in order");
                goto done;
            }
            X.v[i + j * nch] = X.v[j + i * nch] = 0.5 * (a + b);
        }
    /* S: the retained elastic modes' static flexibility */
    S = rq_calloc(nch * nch + 1, sizeof *S);
    W = rq_calloc(nch * nch + 1, sizeof *W);
    ev = rq_calloc(nch + 1, sizeof *ev);
    if (!S || !W || !ev) {
        s->oom = 1;
        goto done;
    }
    for (size_t k = 0; k < nm; k++) {
        if (!(f[k] > 0)) continue; /* a rigid-body mode has no static flexibility */
        double w = 2 * M_PI * f[k], c = 1.0 / (mu[k] * w * w);
        for (size_t j = 0; j < nch; j++)
            for (size_t i = j; i < nch; i++) S[i + j * nch] += c * p->V[k + i * nm] * p->V[k + j * nm];
    }
    for (size_t j = 0; j < nch; j++) /* exactly symmetric, as R then is */
        for (size_t i = j + 1; i < nch; i++) S[j + i * nch] = S[i + j * nch];
    /* G (static) = X or S + X; R = G - S or X */
    for (size_t k = 0; k < nch * nch; k++) W[k] = gn ? X.v[k] : S[k] + X.v[k];
    if (rq_la_syev(nch, W, nch, ev) != RQ_LA_OK) {
        s->oom = 1;
        goto done;
    }
    double gmax = ev[nch - 1];
    for (size_t k = 0; k < nch * nch; k++) W[k] = gn ? X.v[k] - S[k] : X.v[k];
    double *R = W;
    double *Rc = rq_malloc((nch * nch + 1) * sizeof *Rc);
    if (!Rc) {
        s->oom = 1;
        goto done;
    }
    memcpy(Rc, R, nch * nch * sizeof *Rc);
    rq_la_err le = rq_la_syev(nch, Rc, nch, ev);
    rq_free(Rc);
    if (le != RQ_LA_OK) {
        s->oom = 1;
        goto done;
    }
    if (!(gmax > 0) || ev[0] < -1e-9 * gmax) {
        rq_diag *d;
        if (gn)
            d = rq_error(s, at->span, "residual",
                         "the retained modes are more flexible than the static flexibility given: the residual G - S has the "
                         "eigenvalue %.6g, the static flexibility's largest is %.6g",
                         ev[0], gmax);
        else
            d = rq_error(s, at->span, "residual",
                         "the residual flexibility is not positive semidefinite: its eigenvalue %.6g (the static "
                         "flexibility's largest is %.6g)",
                         ev[0], gmax);
        rq_diag_note(s, d, "the flexibility of omitted modes is positive semidefinite; check that the modes (frequencies, "
                           "masses, shapes) and the matrix are of one model, in m/N (rad/N m)");
        goto done;
    }
    /* the truncation check: each channel's captured share S_ii / G_ii */
    p->Gs = rq_malloc((nch + 1) * sizeof *p->Gs);
    if (!p->Gs) {
        s->oom = 1;
        goto done;
    }
    for (size_t i = 0; i < nch; i++) p->Gs[i] = gn ? X.v[i + i * nch] : S[i + i * nch] + X.v[i + i * nch];
    if (off) {
        size_t worst = 0, nlow = 0;
        double wshare = 2;
        for (size_t i = 0; i < nch; i++) {
            double g = X.v[i + i * nch], share = g > 0 ? S[i + i * nch] / g : 1.0;
            if (share < RQ_MODAL_SHARE_MIN) nlow++;
            if (share < wshare) wshare = share, worst = i;
        }
        if (nlow) {
            size_t nel = 0;
            for (size_t k = 0; k < nm; k++) nel += f[k] > 0;
            rq_diag *d = rq_warning(s, gn->span, "truncation",
                                    "the %zu retained elastic mode%s capture%s only %.3g %% of the static flexibility at "
                                    "channel '%s' (%zu of %zu channels below %g %%), and no residual is applied",
                                    nel, nel == 1 ? "" : "s", nel == 1 ? "s" : "", 100 * wshare, p->in_name[worst],
                                    nlow, nch, 100 * RQ_MODAL_SHARE_MIN);
            rq_diag_note(s, d, "remove 'residual: false' to add the residual flexibility G - S, or retain more modes");
        }
        rc = 0;
        goto done;
    }
    p->Rf = R;
    W = NULL;
    rc = 0;
done:
    rq_matrix_free(&X);
    rq_free(S);
    rq_free(W);
    rq_free(ev);
    return rc;
}

/* ---- NASTRAN modal data (docs/studies.md, "NASTRAN modal data") ------------------- */

/* The error of a NASTRAN reader: at the data file's line and column when
 * it has them (with the YAML field as context), else at the field. */
void rq_nastran_error(rq_session *s, const char *path, const rq_node *at, const char *what, const rq_read_err *e)
{
    rq_diag *d;
    if (e->line > 0) {
        rq_span sp = {{path, e->line, e->col > 0 ? e->col : 1}, {path, e->line, (e->col > 0 ? e->col : 1) + 1}};
        d = rq_error(s, sp, "nastran", "%s", e->msg);
        rq_diag_context(s, d, at->span, "while reading %s", what);
    } else {
        d = rq_error(s, at->span, "nastran", "%s: %s", what, e->msg);
    }
    read_limit(d, e);
}

/* A diagonal of an OUTPUT4 matrix for the nm modes: a vector (nm x 1 or
 * 1 x nm) or a square nm x nm matrix whose off-diagonal entries are zero
 * to 1e-9 of the largest diagonal one (KHH, MHH of mass-orthogonal modes). */
static int op4_diagonal(rq_session *s, const char *path, const rq_node *at, const char *what, size_t nm, double *out)
{
    rq_op4 m;
    rq_read_err e = {0, 0, "", 0};
    rq_status st = rq_op4_read(path, at->text, mat_limit(s), file_limit(s), &m, &e);
    if (st != RQ_OK) {
        if (st == RQ_ERR_NOMEM) s->oom = 1;
        else rq_nastran_error(s, path, at, what, &e);
        return -1;
    }
    int rc = -1;
    if (m.type >= 3) {
        rq_error(s, at->span, "nastran", "%s: matrix '%s' is complex (type %d); rideq needs it real", what, m.name, m.type);
        goto done;
    }
    int vec = (m.rows == nm && m.cols == 1) || (m.rows == 1 && m.cols == nm);
    if (!vec && !(m.rows == nm && m.cols == nm)) {
        rq_diag *d = rq_error(s, at->span, "dimension", "%s: matrix '%s' is %zu x %zu, expected %zu x 1, 1 x %zu or %zu x %zu (one per mode of the shapes)",
                              what, m.name, m.rows, m.cols, nm, nm, nm, nm);
        rq_diag_note(s, d, "the shapes matrix has %zu columns (modes)", nm);
        goto done;
    }
    for (size_t k = 0; k < nm; k++) out[k] = 0;
    double big = 0;
    for (size_t k = 0; k < m.nnz; k++)
        if (vec || m.ri[k] == m.ci[k]) big = fmax(big, fabs(m.re[k]));
    for (size_t k = 0; k < m.nnz; k++) {
        if (vec) out[m.rows == 1 ? m.ci[k] : m.ri[k]] = m.re[k];
        else if (m.ri[k] == m.ci[k]) out[m.ri[k]] = m.re[k];
        else if (fabs(m.re[k]) > 1e-9 * big) {
            rq_diag *d = rq_error(s, at->span, "not-diagonal", "%s: matrix '%s' is not diagonal: entry (%zu, %zu) is %.9g",
                                  what, m.name, m.ri[k] + 1, m.ci[k] + 1, m.re[k]);
            rq_diag_note(s, d, "generalized mass and stiffness of orthogonal modes are diagonal (to 1e-9 of the largest entry)");
            goto done;
        }
    }
    rc = 0;
done:
    rq_op4_free(&m);
    return rc;
}

/* Which modes (0-based) of the nall in the file: `modes: N` the first N,
 * `modes: [..]` those (1-based numbers: OUTPUT4 columns, punch MODE ids),
 * none: all.  ids: the file's mode numbers (NULL: 1..nall). */
static int nastran_modes(rq_session *s, const rq_node *mn, size_t nall, const int *ids, size_t **sel, size_t *nsel)
{
    *nsel = !mn ? nall : mn->type == RQ_SEQ ? mn->n : (size_t)(mn->num > 0 ? mn->num : 0);
    *sel = rq_malloc((*nsel + 1) * sizeof **sel);
    if (!*sel) {
        s->oom = 1;
        return -1;
    }
    if (mn && mn->type != RQ_SEQ && *nsel > nall) {
        rq_error(s, mn->span, "nastran-mode", "%zu modes asked for, the file has %zu", *nsel, nall);
        return -1;
    }
    for (size_t k = 0; k < *nsel; k++) {
        if (!mn || mn->type != RQ_SEQ) {
            (*sel)[k] = k;
            continue;
        }
        long want = (long)mn->items[k]->num;
        size_t j = 0;
        while (j < nall && (ids ? ids[j] : (int)j + 1) != want) j++;
        if (j == nall) {
            if (ids)
                rq_error(s, mn->items[k]->span, "nastran-mode", "no mode %ld in the file (its %zu modes are numbered %d to %d)",
                         want, nall, ids[0], ids[nall - 1]);
            else
                rq_error(s, mn->items[k]->span, "nastran-mode", "no mode %ld in the file (it has %zu)", want, nall);
            return -1;
        }
        for (size_t i = 0; i < k; i++)
            if ((*sel)[i] == j) {
                rq_error(s, mn->items[k]->span, "duplicate", "mode %ld is listed twice", want);
                return -1;
            }
        (*sel)[k] = j;
    }
    return 0;
}

/* The channels of a NASTRAN modal plant: inputs are {grid, component,
 * name}; the row of each in the data (grid[], comp[] of nrow rows). */
static int nastran_channels(rq_session *s, const rq_node *inputs, const long *grid, const int *comp, size_t nrow,
                            const char *where, char **names, size_t *rows)
{
    for (size_t c = 0; c < inputs->n; c++) {
        const rq_node *it = inputs->items[c];
        if (it->type != RQ_MAP) {
            rq_diag *d = rq_error(s, it->span, "nastran-channel", "a NASTRAN modal plant's inputs name a grid and component");
            rq_diag_note(s, d, "write - {name: %s, grid: 1203, component: T3}", it->text ? it->text : "NAME");
            return -1;
        }
        const rq_node *g = rq_map_get(it, "grid"), *cn = rq_map_get(it, "component"), *nn = rq_map_get(it, "name");
        long gid = (long)g->num;
        int cc = 0;
        if (cn) {
            char buf[16];
            snprintf(buf, sizeof buf, "%s", cn->text ? cn->text : "");
            cc = rq_nastran_component(buf);
        }
        size_t r = 0, any = 0, scalar = 0;
        for (; r < nrow; r++) {
            if (grid[r] != gid) continue;
            any = 1;
            scalar = comp[r] == 0;
            if (comp[r] == cc) break;
        }
        if (!any) {
            rq_diag *d = rq_error(s, g->span, "nastran-grid", "no point %ld in %s", gid, where);
            size_t k = 0, shown = 0;
            char list[200] = "";
            for (; k < nrow && shown < 8; k++)
                if (!k || grid[k] != grid[k - 1]) {
                    size_t l = strlen(list);
                    snprintf(list + l, sizeof list - l, "%s%ld", shown ? ", " : "", grid[k]);
                    shown++;
                }
            rq_diag_note(s, d, "its points: %s%s", list, k < nrow ? ", ..." : "");
            return -1;
        }
        if (r == nrow) {
            if (!cn) rq_error(s, it->span, "nastran-component", "grid %ld needs a component (T1, T2, T3, R1, R2, R3)", gid);
            else if (scalar) rq_error(s, cn->span, "nastran-component", "point %ld is a scalar point: it has no component %s", gid, cn->text);
            else rq_error(s, cn->span, "nastran-component", "point %ld has no component %s in %s", gid, cn->text, where);
            return -1;
        }
        static const char *const cname[7] = {"", "T1", "T2", "T3", "R1", "R2", "R3"};
        names[c] = nn ? rq_strdup(nn->text) : NULL;
        if (!nn) {
            char buf[48];
            snprintf(buf, sizeof buf, cc ? "G%ld.%s" : "S%ld", gid, cname[cc]);
            names[c] = rq_strdup(buf);
        }
        if (!names[c]) {
            s->oom = 1;
            return -1;
        }
        for (size_t k = 0; k < c; k++)
            if (!strcmp(names[k], names[c])) {
                rq_error(s, (nn ? nn : it)->span, "duplicate", "channel '%s' already exists", names[c]);
                return -1;
            }
        rows[c] = r;
    }
    return 0;
}

/* Frequencies (Hz, nm x 1), mode shapes at the channels (nch x nm),
 * modal masses (NULL: from 'masses:') and channel names of a `nastran:`
 * modal source.  Eigenvalues are w^2 in (rad/s)^2; an eigenvalue within
 * 1e-8 of the largest in magnitude is a rigid-body mode (f = 0). */
static int modal_nastran(rq_session *s, const rq_doc *doc, const rq_node *src, const rq_node *inputs, rq_matrix *F,
                         rq_matrix *S, double **mu, char ***names)
{
    const rq_node *nas = rq_map_get(src, "nastran");
    const rq_node *op4 = rq_map_get(nas, "op4"), *pch = rq_map_get(nas, "punch");
    const rq_node *shn = rq_map_get(nas, "shapes"), *evn = rq_map_get(nas, "eigenvalues"),
                  *kn = rq_map_get(nas, "stiffness"), *mn = rq_map_get(nas, "masses"), *gn = rq_map_get(nas, "grids");
    const rq_node *mo = rq_map_get(nas, "modes"), *sub = rq_map_get(nas, "subcase");
    int rc = -1;
    size_t nch = inputs->n, nall = 0, nm = 0, nrow = 0, *sel = NULL, *rows = NULL;
    long *grid = NULL;
    int *comp = NULL;
    double *lam = NULL, *mass = NULL;
    rq_matrix X = {0};
    rq_pch_modes pm = {0};
    rq_op4 sh = {0};
    for (const char *const *k = (const char *const[]){"frequencies", "shapes", NULL}; *k; k++)
        if (rq_map_get(src, *k)) {
            rq_diag *d = rq_error(s, rq_map_get(src, *k)->span, "nastran", "'%s:' and 'nastran:' both give the modes", *k);
            rq_diag_context(s, d, nas->span, "the NASTRAN modal data");
            return -1;
        }
    if (!op4 == !pch) {
        rq_error(s, nas->span, "nastran", "'nastran:' needs one data file: 'op4:' (OUTPUT4 matrices) or 'punch:' (a .pch file)");
        return -1;
    }
    const rq_node *fnode = op4 ? op4 : pch;
    const char *path = rq_path_join(s, doc->path, fnode->text);
    if (!path) return -1;
    rq_data_file_add(s, path);
    *names = rq_calloc(nch + 1, sizeof **names);
    rows = rq_calloc(nch + 1, sizeof *rows);
    if (!*names || !rows) goto oom;
    if (pch) {
        const rq_node *bad[] = {shn, evn, kn, mn, gn};
        for (size_t k = 0; k < sizeof bad / sizeof *bad; k++)
            if (bad[k]) {
                rq_diag *d = rq_error(s, bad[k]->span, "nastran", "a punch file gives the points, eigenvalues and shapes itself");
                rq_diag_note(s, d, "'shapes:', 'eigenvalues:', 'stiffness:', 'masses:' and 'grids:' are for 'op4:'; a "
                                   "punch file's modes are taken as mass-normalised unless the modal 'masses:' say otherwise");
                goto done;
            }
        rq_read_err e = {0, 0, "", 0};
        rq_status st = rq_pch_read_modes(path, sub ? (int)sub->num : 0, mat_limit(s), file_limit(s), &pm, &e);
        if (st == RQ_ERR_NOMEM) goto oom;
        if (st != RQ_OK) {
            rq_nastran_error(s, path, fnode, "the punch file", &e);
            goto done;
        }
        nall = pm.nmodes;
        nrow = pm.ndof;
        if (nastran_modes(s, mo, nall, pm.mode, &sel, &nm) ||
            nastran_channels(s, inputs, pm.grid, pm.comp, nrow, "the punch file", *names, rows))
            goto done;
        lam = rq_malloc((nm + 1) * sizeof *lam);
        if (!lam) goto oom;
        for (size_t k = 0; k < nm; k++) lam[k] = pm.lambda[sel[k]];
        S->rows = nch;
        S->cols = nm;
        if (!(S->v = rq_malloc((nch * nm + 1) * sizeof *S->v))) goto oom;
        for (size_t k = 0; k < nm; k++)
            for (size_t c = 0; c < nch; c++) S->v[c + k * nch] = pm.phi[rows[c] + sel[k] * pm.ndof];
    } else {
        if (sub) {
            rq_error(s, sub->span, "nastran", "'subcase:' is for a punch file; an OUTPUT4 file holds the matrices its DMAP wrote");
            goto done;
        }
        if (!shn || !gn || !evn == !kn) {
            rq_diag *d = rq_error(s, nas->span, "nastran",
                                  "an OUTPUT4 modal source needs 'shapes:', 'grids:' and one of 'eigenvalues:' or 'stiffness:'");
            rq_diag_note(s, d, "shapes: the eigenvector matrix (PHG) with one row per DOF of 'grids:'; eigenvalues: w^2 "
                               "(a vector or a diagonal matrix); stiffness: the generalized stiffness KHH");
            goto done;
        }
        rq_read_err e = {0, 0, "", 0};
        rq_status st = rq_op4_read(path, shn->text, mat_limit(s), file_limit(s), &sh, &e);
        if (st == RQ_ERR_NOMEM) goto oom;
        if (st != RQ_OK) {
            rq_nastran_error(s, path, st == RQ_ERR_IO ? fnode : shn, st == RQ_ERR_IO ? "the OUTPUT4 file" : "the mode shapes", &e);
            goto done;
        }
        if (sh.type >= 3) {
            rq_error(s, shn->span, "nastran", "the mode shapes: matrix '%s' is complex (type %d); rideq reads real modes", sh.name,
                     sh.type);
            goto done;
        }
        /* the rows: 6 per grid, 1 per scalar point, in the order of grids: */
        for (size_t k = 0; k < gn->n; k++) nrow += gn->items[k]->type == RQ_MAP ? 1 : 6;
        if (nrow != sh.rows) {
            rq_diag *d = rq_error(s, gn->span, "dimension", "'grids:' give %zu rows (6 per grid, 1 per scalar point), matrix '%s' has %zu",
                                  nrow, sh.name, sh.rows);
            rq_diag_note(s, d, "list the points in the order of the matrix's rows (the g-set order: by internal sequence)");
            goto done;
        }
        grid = rq_malloc((nrow + 1) * sizeof *grid);
        comp = rq_malloc((nrow + 1) * sizeof *comp);
        if (!grid || !comp) goto oom;
        for (size_t k = 0, r = 0; k < gn->n; k++) {
            const rq_node *it = gn->items[k];
            int sp = it->type == RQ_MAP;
            long id = (long)(sp ? rq_map_get(it, "spoint")->num : it->num);
            for (size_t j = 0; j < k; j++) {
                const rq_node *o = gn->items[j];
                if ((long)(o->type == RQ_MAP ? rq_map_get(o, "spoint")->num : o->num) == id) {
                    rq_error(s, it->span, "duplicate", "point %ld is listed twice", id);
                    goto done;
                }
            }
            for (int c = 0; c < (sp ? 1 : 6); c++, r++) grid[r] = id, comp[r] = sp ? 0 : c + 1;
        }
        nall = sh.cols;
        if (nastran_modes(s, mo, nall, NULL, &sel, &nm) ||
            nastran_channels(s, inputs, grid, comp, nrow, "'grids:'", *names, rows))
            goto done;
        double *all = rq_malloc((nall + 1) * sizeof *all), *mall = rq_malloc((nall + 1) * sizeof *mall);
        lam = rq_malloc((nm + 1) * sizeof *lam);
        if (mn) mass = rq_malloc((nm + 1) * sizeof *mass);
        if (!all || !mall || !lam || (mn && !mass)) {
            rq_free(all);
            rq_free(mall);
            goto oom;
        }
        int bad = op4_diagonal(s, path, evn ? evn : kn, evn ? "the eigenvalues" : "the generalized stiffness", nall, all) ||
                  (mn && op4_diagonal(s, path, mn, "the generalized masses", nall, mall));
        for (size_t k = 0; !bad && k < nm; k++) {
            double mk = mn ? mall[sel[k]] : 1.0;
            if (mn && !(mk > 0)) {
                rq_error(s, mn->span, "range", "the generalized mass of mode %zu is %.9g: it must be positive", sel[k] + 1, mk);
                bad = 1;
            }
            lam[k] = evn ? all[sel[k]] : all[sel[k]] / mk;
            if (mn) mass[k] = mk;
        }
        rq_free(all);
        rq_free(mall);
        if (bad) goto done;
        if (rq_op4_dense(&sh, mat_limit(s), &X, &e) != RQ_OK) {
            rq_nastran_error(s, path, shn, "the mode shapes", &e);
            goto done;
        }
        S->rows = nch;
        S->cols = nm;
        if (!(S->v = rq_malloc((nch * nm + 1) * sizeof *S->v))) goto oom;
        for (size_t k = 0; k < nm; k++)
            for (size_t c = 0; c < nch; c++) S->v[c + k * nch] = X.v[rows[c] + sel[k] * X.rows];
    }
    /* eigenvalues -> frequencies */
    double lmax = 0;
    for (size_t k = 0; k < nm; k++) lmax = fmax(lmax, fabs(lam[k]));
    F->rows = nm;
    F->cols = 1;
    if (!(F->v = rq_malloc((nm + 1) * sizeof *F->v))) goto oom;
    for (size_t k = 0; k < nm; k++) {
        if (fabs(lam[k]) <= 1e-8 * lmax) F->v[k] = 0.0; /* rigid-body mode */
        else if (lam[k] < 0) {
            rq_diag *d = rq_error(s, (evn ? evn : kn ? kn : fnode)->span, "range",
                                  "mode %d has the negative eigenvalue %.9g (rad/s)^2", pch ? pm.mode[sel[k]] : (int)sel[k] + 1,
                                  lam[k]);
            rq_diag_note(s, d, "eigenvalues below 1e-8 of the largest in magnitude are taken as rigid-body modes (0 Hz)");
            goto done;
        } else F->v[k] = sqrt(lam[k]) / (2 * M_PI);
    }
    *mu = mass;
    mass = NULL;
    rc = 0;
    goto done;
oom:
    s->oom = 1;
done:
    rq_free(sel);
    rq_free(rows);
    rq_free(grid);
    rq_free(comp);
    rq_free(lam);
    rq_free(mass);
    rq_matrix_free(&X);
    rq_pch_free(&pm);
    rq_op4_free(&sh);
    return rc;
}

static int source_modal(rq_session *s, const rq_doc *doc, const rq_node *src, rq_plant *p)
{
    const rq_node *inputs = rq_map_get(doc->root, "inputs");
    const rq_node *fn = rq_map_get(src, "frequencies"), *sh = rq_map_get(src, "shapes");
    rq_matrix F = {0}, S = {0};
    int rc = -1;
    double *f = NULL, *z = NULL, *mu = NULL, *nmu = NULL;
    char **nnames = NULL;
    if (!inputs) {
        rq_error(s, src->span, "missing-key", "a modal plant needs 'inputs:' naming the rows of its mode shapes");
        return -1;
    }
    const rq_node *nas = rq_map_get(src, "nastran");
    if (nas) {
        if (modal_nastran(s, doc, src, inputs, &F, &S, &nmu, &nnames) != 0) goto done;
        fn = nas;
    } else if (!fn || !sh) {
        rq_error(s, src->span, "missing-key", "a modal source needs 'frequencies:' and 'shapes:', or 'nastran:'");
        goto done;
    } else if (fn->type == RQ_SEQ) {
        F.rows = fn->n;
        F.cols = 1;
        F.v = rq_malloc((fn->n + 1) * sizeof *F.v);
        if (!F.v) {
            s->oom = 1;
            goto done;
        }
        for (size_t i = 0; i < fn->n; i++)
            if (rq_eval(s, doc->scope, fn->items[i], &F.v[i]) != 0) goto done;
    } else if (read_matrix(s, doc, fn, "frequencies", &F) != 0) {
        goto done;
    }
    size_t nm = F.rows * F.cols;
    /* a modal plant is 2 nm states once coupled */
    long long maxn = rq_session_limit(s, RQ_LIMIT_STATES);
    if ((long long)nm > maxn / 2) {
        rq_diag *d = rq_error(s, fn->span, "too-many-states",
                              "%zu modes make %zu states, more than the limit of %lld (the limit 'states')", nm,
                              2 * nm, maxn);
        rq_diag_limit(d, RQ_LIMIT_STATES);
        goto done;
    }
    if (!nas && read_matrix(s, doc, sh, "shapes", &S) != 0) goto done;
    if (!nas && check_dims(s, sh, "the mode-shape matrix", &S, inputs->n, nm)) goto done;
    f = rq_malloc((nm + 1) * sizeof *f);
    z = rq_malloc((nm + 1) * sizeof *z);
    mu = rq_malloc((nm + 1) * sizeof *mu);
    if (!f || !z || !mu) {
        s->oom = 1;
        goto done;
    }
    for (size_t k = 0; k < nm; k++) {
        f[k] = F.v[k];
        if (!(f[k] >= 0)) {
            rq_error(s, fn->span, "range", "natural frequency %zu is negative (%.17g Hz)", k + 1, f[k]);
            goto done;
        }
    }
    if (list_or_scalar(s, doc, rq_map_get(src, "damping"), nm, 0.0, z, "damping") ||
        list_or_scalar(s, doc, rq_map_get(src, "masses"), nm, 1.0, mu, "masses"))
        goto done;
    if (nmu) {
        if (rq_map_get(src, "masses")) {
            rq_diag *d = rq_error(s, rq_map_get(src, "masses")->span, "nastran", "the modal masses are given twice");
            rq_diag_context(s, d, rq_map_get(nas, "masses")->span, "the generalized masses of the OUTPUT4 file");
            goto done;
        }
        memcpy(mu, nmu, nm * sizeof *mu);
    }
    for (size_t k = 0; k < nm; k++)
        if (!(mu[k] > 0) || !(z[k] >= 0)) {
            rq_error(s, src->span, "range", "mode %zu: modal mass must be positive and damping not negative", k + 1);
            goto done;
        }
    p->form = RQ_PLANT_MODAL;
    p->n = nm;
    p->M = rq_calloc(nm * nm + 1, sizeof *p->M);
    p->Cv = rq_calloc(nm * nm + 1, sizeof *p->Cv);
    p->K = rq_calloc(nm * nm + 1, sizeof *p->K);
    p->V = rq_malloc((nm * inputs->n + 1) * sizeof *p->V);
    if (!p->M || !p->Cv || !p->K || !p->V) {
        s->oom = 1;
        goto done;
    }
    for (size_t k = 0; k < nm; k++) {
        double w = 2 * M_PI * f[k];
        p->M[k + k * nm] = mu[k];
        p->Cv[k + k * nm] = 2 * z[k] * w * mu[k];
        p->K[k + k * nm] = w * w * mu[k];
        for (size_t c = 0; c < inputs->n; c++) p->V[k + c * nm] = S.v[c + k * S.rows];
    }
    if (nnames) {
        p->m = p->p = inputs->n;
        p->in_name = rq_calloc(p->m + 1, sizeof *p->in_name);
        p->out_name = rq_calloc(p->m + 1, sizeof *p->out_name);
        p->out_order = rq_calloc(p->m + 1, sizeof *p->out_order);
        if (!p->in_name || !p->out_name || !p->out_order) {
            s->oom = 1;
            goto done;
        }
        for (size_t c = 0; c < p->m; c++)
            if (!(p->in_name[c] = rq_strdup(nnames[c])) || !(p->out_name[c] = rq_strdup(nnames[c]))) {
                s->oom = 1;
                goto done;
            }
    } else if (names_from(s, inputs, &p->in_name, NULL, &p->m) ||
               names_from(s, inputs, &p->out_name, &p->out_order, &p->p)) {
        s->oom = 1;
        goto done;
    }
    if (modal_residual(s, doc, src, inputs, p, f, mu) != 0) goto done;
    rc = 0;
done:
    rq_matrix_free(&F);
    rq_matrix_free(&S);
    rq_free(f);
    rq_free(z);
    rq_free(mu);
    rq_free(nmu);
    for (size_t c = 0; nnames && c < inputs->n; c++) rq_free(nnames[c]);
    rq_free(nnames);
    return rc;
}

rq_status rq_plant_load(rq_session *s, const char *path, rq_span from, rq_plant **out)
{
    return rq_plant_load_doc(s, path, from, out, NULL);
}

rq_status rq_plant_load_doc(rq_session *s, const char *path, rq_span from, rq_plant **out, const rq_doc **docp)
{
    *out = NULL;
    if (docp) *docp = NULL;
    rq_doc *doc = rq_doc_load(s, path, "plant", NULL, NULL, from);
    if (!doc) return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    if (docp) *docp = doc;
    return rq_plant_from_doc(s, doc, out);
}

void rq_plant_check_truncation(rq_session *s, const rq_doc *doc, const rq_rt_study *st, rq_span loads_at)
{
    const rq_plant *p = st->plant;
    if (!doc || !p || p->form != RQ_PLANT_MODAL || p->n == 0) return;
    double fh = 0, fm = 0;
    size_t top = 0;
    for (size_t h = 0; h < st->nh; h++) fh = fmax(fh, st->h[h].f_hz);
    for (size_t h = 0; h < st->band.n * st->nh; h++) fh = fmax(fh, st->band.h[h].f_hz);
    for (size_t k = 0; k < p->n; k++) {
        double f = sqrt(p->K[k + k * p->n] / p->M[k + k * p->n]) / (2 * M_PI);
        if (f > fm) fm = f, top = k;
    }
    if (!(fh > RQ_MODAL_FREQ_FRACTION * fm)) return;
    const rq_node *mod = rq_map_get(rq_map_get(doc->root, "source"), "modal");
    const rq_node *fn = rq_map_get(mod, "frequencies");
    if (!fn) fn = rq_map_get(mod, "nastran");
    if (!fn) return;
    rq_diag *d = rq_warning(s, fn->span, "truncation",
                            "the study evaluates harmonics up to %.6g Hz, %.3g of the highest retained mode (mode %zu, "
                            "%.6g Hz), above the %g up to which the %zu retained modes%s are trusted",
                            fh, fh / fm, top + 1, fm, RQ_MODAL_FREQ_FRACTION, p->n,
                            p->Rf ? " and the residual flexibility" : "");
    rq_diag_context(s, d, loads_at, "the harmonics are those of these loads");
    rq_diag_note(s, d, "retain the modes up to at least %.6g Hz (the highest harmonic / %g); modes left out near the "
                       "harmonics respond dynamically, which no static correction captures",
                 fh / RQ_MODAL_FREQ_FRACTION, RQ_MODAL_FREQ_FRACTION);
}


rq_status rq_plant_from_doc(rq_session *s, const rq_doc *doc, rq_plant **out)
{
    *out = NULL;
    rq_plant *p = rq_calloc(1, sizeof *p);
    if (!p) return RQ_ERR_NOMEM;
    p->name = rq_strdup(doc->name);
    const rq_node *src = rq_map_get(doc->root, "source");
    int rc;
    const rq_node *ins = rq_map_get(doc->root, "inputs");
    for (size_t k = 0; ins && k < ins->n; k++)
        if (ins->items[k]->type == RQ_MAP && !rq_map_get(rq_map_get(src, "modal"), "nastran")) {
            rq_diag *d = rq_error(s, ins->items[k]->span, "channel", "an input as {grid, component} needs NASTRAN modal data");
            rq_diag_note(s, d, "give the channel's name; grid and component name the channels of a 'modal: {nastran: ...}' source");
            rq_plant_free(p);
            return RQ_ERR_INPUT;
        }
    if (rq_map_get(src, "network")) rc = source_network(s, doc, src, p);
    else if (rq_map_get(src, "statespace")) rc = source_statespace(s, doc, rq_map_get(src, "statespace"), p);
    else if (rq_map_get(src, "parametric")) rc = rq_plant_source_parametric(s, doc, rq_map_get(src, "parametric"), p);
    else if (rq_map_get(src, "sparse")) rc = rq_plant_source_sparse(s, doc, rq_map_get(src, "sparse"), p);
    else rc = source_modal(s, doc, rq_map_get(src, "modal"), p);
    const rq_node *damp = rq_map_get(doc->root, "damping");
    if (rc == 0 && damp) {
        const rq_node *mz = rq_map_get(damp, "modal");
        double zeta;
        if (mz && rq_eval(s, doc->scope, mz, &zeta) == 0) {
            if (!(zeta >= 0 && zeta < 1)) {
                rq_error(s, mz->span, "range", "modal damping ratio must be in [0, 1), got %.17g", zeta);
                rc = -1;
            } else if (p->form == RQ_PLANT_SPARSE) {
                rq_diag *d = rq_error(s, damp->span, "modal-damping", "modal damping of a sparse plant is not supported");
                rq_diag_note(s, d, "give its damping as 'C:' (viscous) or 'loss_factor:' (structural) in 'sparse:'");
                rc = -1;
            } else if (p->form == RQ_PLANT_SS) {
                rq_error(s, damp->span, "modal-damping", "superimposed modal damping applies to network and modal plants");
                rc = -1;
            } else if (p->form == RQ_PLANT_MODAL) {
                for (size_t k = 0; k < p->n; k++)
                    p->Cv[k + k * p->n] += 2 * zeta * sqrt(p->K[k + k * p->n] * p->M[k + k * p->n]);
            } else if (add_modal_damping(s, p, zeta, mz->span) != 0) {
                rc = -1;
            }
        } else if (mz) {
            rc = -1;
        }
    }
    if (rc == 0) rq_scope_warn_unused(s, doc->scope);
    /* a source that failed without saying why ran out of memory */
    if (rc != 0 && !rq_session_error_count(s)) s->oom = 1;
    if (rc != 0 || rq_session_error_count(s)) {
        rq_plant_free(p);
        return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    }
    *out = p;
    return RQ_OK;
}

/* ---- export ------------------------------------------------------------------ */

static int write_plant_yaml(const char *path, const rq_plant *p, const char *from, const char *stem_base, int mtx,
                            size_t nin, const size_t *in, size_t nout, const size_t *out)
{
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    if (!f) return -1;
    fprintf(f, "rideq: 1\nkind: plant\nname: %s-statespace\ndoc: >\n", p->name);
    fprintf(f, "  Written by rideq %s (rideq export) from %s: %s, %zu inputs, %zu outputs.\n", rq_version(), from,
            p->form == RQ_PLANT_SS ? "a state space" : "the structural form as x = [q; dq/dt]", nin, nout);
    fprintf(f, "  Matrices in full precision; regenerate rather than edit.\nsource:\n  statespace:\n");
    if (mtx)
        fprintf(f, "    A: %s_A.mtx\n    B: %s_B.mtx\n    C: %s_C.mtx\n    D: %s_D.mtx\n", stem_base, stem_base, stem_base,
                stem_base);
    else
        fprintf(f, "    mat: %s.mat\n", stem_base);
    fprintf(f, "inputs:\n");
    for (size_t j = 0; j < nin; j++) fprintf(f, "  - %s\n", p->in_name[in[j]]);
    fprintf(f, "outputs:\n");
    static const char *const q[3] = {"displacement", "velocity", "acceleration"};
    for (size_t i = 0; i < nout; i++)
        fprintf(f, "  - {name: %s, quantity: %s}\n", p->out_name[out[i]],
                q[p->form == RQ_PLANT_SS && p->out_order ? p->out_order[out[i]] : 0]);
    return rq_atomic_commit(&a);
}

static rq_status plant_export(rq_session *s, const char *plant_path, const char *out_path, const char *channels,
                              int v73, char *err, size_t errlen);

/* Every file the export would write, checked against the files the plant
 * was read from (rq_output_check) before any is written. */
static rq_status check_outputs(rq_session *s, const char *stem, int mtx, const char *out_path, const char *ypath,
                               char *err, size_t errlen)
{
    size_t n = rq_session_file_count(s);
    const char **in = rq_malloc((n + 1) * sizeof *in);
    if (!in) return RQ_ERR_NOMEM;
    for (size_t k = 0; k < n; k++) in[k] = rq_session_file(s, k);
    rq_status rc = rq_output_check(ypath, n, in, err, errlen);
    for (int k = 0; k < 4 && rc == RQ_OK; k++) {
        char *p = mtx ? rq_sprintf(s, "%s_%c.mtx", stem, "ABCD"[k]) : NULL;
        if (mtx && !p) rc = RQ_ERR_NOMEM;
        else if (mtx || k == 0) rc = rq_output_check(mtx ? p : out_path, n, in, err, errlen);
    }
    rq_free(in);
    return rc;
}

/* The export's failures, in err, are the session's too (rq_session_errmsg). */
rq_status rq_plant_export(rq_session *s, const char *plant_path, const char *out_path, const char *channels, int v73,
                          char *err, size_t errlen)
{
    if (errlen) err[0] = '\0';
    rq_status rc = plant_export(s, plant_path, out_path, channels, v73, err, errlen);
    return rq_session_fail(s, rc, errlen ? err : NULL);
}

static rq_status plant_export(rq_session *s, const char *plant_path, const char *out_path, const char *channels,
                              int v73, char *err, size_t errlen)
{
    rq_plant *p = NULL;
    rq_status rc = rq_plant_load(s, plant_path, rq_nospan, &p);
    if (rc != RQ_OK) return rc;
    size_t len = strlen(out_path);
    int mtx = len > 4 && !strcmp(out_path + len - 4, ".mtx");
    if (!mtx && !(len > 4 && !strcmp(out_path + len - 4, ".mat"))) {
        snprintf(err, errlen, "the output must end in .mat or .mtx, got '%s'", out_path);
        rq_plant_free(p);
        return RQ_ERR_INPUT;
    }
    size_t *in = rq_malloc((p->m + 1) * sizeof *in), *out = rq_malloc((p->p + 1) * sizeof *out);
    size_t nin = 0, nout = 0;
    double *A = NULL, *B = NULL, *C = NULL, *D = NULL;
    /* the companion plant file is OUT.mat.yaml (OUT.mtx.yaml): OUT.yaml would
     * be the input itself in `export plant.yaml -o plant.mat` */
    char *stem = rq_sstrndup(s, out_path, len - 4), *ypath = rq_sprintf(s, "%s.yaml", out_path);
    rc = RQ_ERR_NOMEM;
    if (!in || !out || !stem || !ypath) goto done;
    if (channels) {
        char *copy = rq_sstrdup(s, channels), *save = NULL;
        if (!copy) goto done;
        for (char *t = strtok_r(copy, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
            long i = rq_plant_find_input(p, t), o = rq_plant_find_output(p, t);
            if (i < 0 && o < 0) {
                snprintf(err, errlen, "the plant has no channel '%s'", t);
                rc = RQ_ERR_INPUT;
                goto done;
            }
            if (i >= 0 && nin < p->m) in[nin++] = (size_t)i;
            if (o >= 0 && nout < p->p) out[nout++] = (size_t)o;
        }
    } else {
        for (size_t i = 0; i < p->m; i++) in[nin++] = i;
        for (size_t i = 0; i < p->p; i++) out[nout++] = i;
    }
    size_t nx;
    rc = rq_plant_state_space(p, nin, in, nout, out, &nx, &A, &B, &C, &D);
    if (rc != RQ_OK) {
        snprintf(err, errlen, rc == RQ_ERR_NUMERIC ? "the plant's mass matrix is singular: no state space"
                                                   : "out of memory");
        goto done;
    }
    rq_matrix mats[4] = {{nx, nx, A}, {nx, nin, B}, {nout, nx, C}, {nout, nin, D}};
    const char *names[4] = {"A", "B", "C", "D"};
    rc = check_outputs(s, stem, mtx, out_path, ypath, err, errlen);
    if (rc != RQ_OK) goto done;
    if (mtx) {
        for (int k = 0; k < 4 && rc == RQ_OK; k++) {
            char *mp = rq_sprintf(s, "%s_%s.mtx", stem, names[k]);
            char *comment = rq_sprintf(s, "rideq %s: plant %s, matrix %s", rq_version(), p->name, names[k]);
            rc = mp && comment ? rq_matrix_write_mtx(mp, &mats[k], comment) : RQ_ERR_NOMEM;
        }
    } else {
        rc = rq_matrix_write_mat(out_path, 4, names, mats, v73);
    }
    if (rc == RQ_OK) {
        const char *slash = strrchr(stem, '/');
        if (write_plant_yaml(ypath, p, plant_path, slash ? slash + 1 : stem, mtx, nin, in, nout, out) != 0)
            rc = RQ_ERR_IO;
    }
    if (rc == RQ_ERR_IO) snprintf(err, errlen, "cannot write '%s': %s", out_path, strerror(errno));
done:
    rq_free(in);
    rq_free(out);
    rq_free(A);
    rq_free(B);
    rq_free(C);
    rq_free(D);
    rq_plant_free(p);
    return rc;
}
