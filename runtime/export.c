/*
 * export.c — Matrix Market and MAT-file writers; see export.h.
 *
 * Matrix Market: "%%MatrixMarket matrix array real general", the header
 * line "rows cols", then the entries column by column in the shortest form
 * that round-trips (rq_num_format), so that every double reads back (Boisvert, Pozo, Remington, "The Matrix Market
 * Exchange Formats", NIST 1996).  MAT-files: libmatio, version 5 format,
 * uncompressed, readable by MATLAB, Octave and scipy.io.loadmat.
 */
#include "export.h"
#include "atomic.h"
#include "matrix.h"
#include "mem.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <matio.h>

static void names_comment(FILE *f, const char *what, const char *const *names, size_t n)
{
    if (!names || n == 0) return;
    fprintf(f, "%% %s:", what);
    for (size_t i = 0; i < n; i++) fprintf(f, " %s", names[i]);
    fputc('\n', f);
}

static int write_one_mtx(const char *path, const rq_export_matrix *m, const char *title)
{
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    if (!f) return -1;
    fprintf(f, "%%%%MatrixMarket matrix array real general\n");
    fprintf(f, "%% rideq %s: matrix %s (%zu x %zu), column-major\n", title ? title : "", m->name,
            m->rows, m->cols);
    names_comment(f, "rows", m->row_names, m->rows);
    names_comment(f, "columns", m->col_names, m->cols);
    fprintf(f, "%zu %zu\n", m->rows, m->cols);
    for (size_t j = 0; j < m->cols; j++)
        for (size_t i = 0; i < m->rows; i++) {
            char b[RQ_NUM_BUFSIZE];
            rq_num_format(b, m->v[i + j * m->ld]);
            fprintf(f, "%s\n", b);
        }
    return rq_atomic_commit(&a);
}

int rq_export_mtx(const char *path, const rq_export_matrix *m, size_t nm, const char *title)
{
    size_t len = strlen(path);
    size_t stem = len > 4 && strcmp(path + len - 4, ".mtx") == 0 ? len - 4 : len;
    for (size_t k = 0; k < nm; k++) {
        size_t cap = stem + strlen(m[k].name) + 8;
        char *p = rq_malloc(cap);
        if (!p) {
            errno = ENOMEM;
            return -1;
        }
        snprintf(p, cap, "%.*s_%s.mtx", (int)stem, path, m[k].name);
        int rc = write_one_mtx(p, &m[k], title);
        int e = errno;
        rq_free(p);
        if (rc != 0) {
            errno = e;
            return -1;
        }
    }
    return 0;
}

/* A copy of m with ld = rows (matio wants contiguous data). */
static double *dense_copy(const rq_export_matrix *m)
{
    size_t k = m->rows * m->cols;
    double *d = rq_malloc((k ? k : 1) * sizeof *d);
    if (!d) return NULL;
    for (size_t j = 0; j < m->cols; j++)
        for (size_t i = 0; i < m->rows; i++) d[i + j * m->rows] = m->v[i + j * m->ld];
    return d;
}

static int write_vars(mat_t *mat, const rq_export_matrix *m, size_t nm,
                      const rq_export_names *names, size_t nn)
{
    for (size_t k = 0; k < nm; k++) {
        size_t dims[2] = {m[k].rows, m[k].cols};
        double *d = dense_copy(&m[k]);
        if (!d) return -1;
        matvar_t *v = Mat_VarCreate(m[k].name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, d, 0);
        int rc = v ? Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) : -1;
        Mat_VarFree(v);
        rq_free(d);
        if (rc != 0) return -1;
    }
    for (size_t k = 0; k < nn; k++) {
        size_t dims[2] = {names[k].n, 1};
        matvar_t *cell = Mat_VarCreate(names[k].name, MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
        if (!cell) return -1;
        for (size_t i = 0; i < names[k].n; i++) {
            const char *s = names[k].v[i];
            size_t cd[2] = {1, strlen(s)};
            matvar_t *c = Mat_VarCreate(NULL, MAT_C_CHAR, MAT_T_UINT8, 2, cd, (void *)(size_t)s, 0);
            if (!c) {
                Mat_VarFree(cell);
                return -1;
            }
            /* returns the previous cell at i (none here); the cell owns c */
            Mat_VarSetCell(cell, (int)i, c);
        }
        int rc = Mat_VarWrite(mat, cell, MAT_COMPRESSION_NONE);
        Mat_VarFree(cell);
        if (rc != 0) return -1;
    }
    return 0;
}

/* The file written at tmp into place as path, once it reads back: the
 * matrices bit for bit, the name lists by their dimensions (rq_mat_publish;
 * tmp is removed when it fails). */
static int publish(const char *tmp, const char *path, const rq_export_matrix *m, size_t nm,
                   const rq_export_names *names, size_t nn)
{
    rq_mat_expect *want = rq_malloc_array(nm + nn + 1, sizeof *want);
    if (!want) {
        remove(tmp);
        errno = ENOMEM;
        return -1;
    }
    for (size_t k = 0; k < nm; k++) want[k] = (rq_mat_expect){m[k].name, m[k].rows, m[k].cols, m[k].ld, m[k].v};
    for (size_t k = 0; k < nn; k++) want[nm + k] = (rq_mat_expect){names[k].name, names[k].n, 1, 0, NULL};
    int rc = rq_mat_publish(tmp, path, nm + nn, want);
    rq_free(want);
    return rc;
}

int rq_export_mat(const char *path, const rq_export_matrix *m, size_t nm,
                  const rq_export_names *names, size_t nn)
{
    char *tmp = rq_tmp_path(path);
    if (!tmp) return -1;
    remove(tmp);
    errno = 0;
    mat_t *mat = Mat_CreateVer(tmp, RQ_MAT_HEADER, MAT_FT_MAT5); /* no date: reproducible bytes */
    int rc = -1, e = EIO;
    if (mat) {
        rc = write_vars(mat, m, nm, names, nn);
        e = errno ? errno : EIO;
        if (Mat_Close(mat) != 0) rc = -1;
    } else if (errno) {
        e = errno;
    }
    if (rc == 0) {
        rc = publish(tmp, path, m, nm, names, nn);
        e = errno;
    } else {
        remove(tmp);
    }
    rq_free(tmp);
    if (rc != 0) errno = e;
    return rc;
}
