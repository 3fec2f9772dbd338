/*
 * matrix.c — dense matrices out: Matrix Market and MAT-file writers, and
 * the quiet matio logger the MAT-file reader (compiler/matread.c) shares.
 * Every file is written under a temporary name, flushed to disk and renamed
 * into place (runtime/atomic.h), so a reader sees the old file or the whole
 * new one.
 */
#include "matrix.h"
#include "atomic.h"
#include "mem.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <matio.h>

void rq_matrix_free(rq_matrix *m)
{
    if (!m) return;
    rq_free(m->v);
    m->v = NULL;
    m->rows = m->cols = 0;
}

/* matio reports through a global logger; keep its last message per thread
 * (for our error text) instead of letting it print. */
static _Thread_local char mat_msg[160];
static pthread_once_t mat_once = PTHREAD_ONCE_INIT;

static void mat_log(int level, char *message)
{
    (void)level;
    snprintf(mat_msg, sizeof mat_msg, "%s", message ? message : "");
}

static void mat_init(void) { Mat_LogInitFunc("rideq", mat_log); }

void rq_mat_quiet(void) { pthread_once(&mat_once, mat_init); }

char *rq_mat_last_message(void) { return mat_msg; }

rq_status rq_matrix_write_mtx(const char *path, const rq_matrix *m, const char *comment)
{
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    if (!f) return RQ_ERR_IO;
    fprintf(f, "%%%%MatrixMarket matrix array real general\n");
    for (const char *c = comment; c && *c;) {
        const char *nl = strchr(c, '\n');
        size_t k = nl ? (size_t)(nl - c) : strlen(c);
        fprintf(f, "%%%.*s\n", (int)k, c);
        c += k + (nl ? 1 : 0);
    }
    fprintf(f, "%zu %zu\n", m->rows, m->cols);
    for (size_t k = 0; k < m->rows * m->cols; k++) {
        char b[RQ_NUM_BUFSIZE];
        rq_num_format(b, m->v[k]);
        fprintf(f, "%s\n", b);
    }
    return rq_atomic_commit(&a) == 0 ? RQ_OK : RQ_ERR_IO;
}

/* A MATLAB identifier: a letter, then letters, digits and '_', at most 63. */
static int mat_name_ok(const char *s)
{
    if (!s || !isalpha((unsigned char)s[0])) return 0;
    size_t k = 1;
    for (; s[k]; k++)
        if (!isalnum((unsigned char)s[k]) && s[k] != '_') return 0;
    return k <= 63;
}

static int var_matches(mat_t *mat, const rq_mat_expect *w)
{
    matvar_t *v = Mat_VarRead(mat, w->name);
    int ok = v && v->rank == 2 && v->dims[0] == w->rows && v->dims[1] == w->cols;
    if (ok && w->v) {
        ok = v->class_type == MAT_C_DOUBLE && v->isComplex == 0 && (w->rows * w->cols == 0 || v->data);
        for (size_t j = 0; ok && j < w->cols; j++)
            ok = memcmp((const double *)v->data + j * w->rows, w->v + j * w->ld, w->rows * sizeof(double)) == 0;
    }
    Mat_VarFree(v);
    return ok;
}

int rq_mat_publish(const char *tmp, const char *path, size_t n, const rq_mat_expect *want)
{
    rq_mat_quiet();
    mat_t *mat = Mat_Open(tmp, MAT_ACC_RDONLY);
    int ok = mat != NULL, e = EIO;
    for (size_t k = 0; ok && k < n; k++) ok = var_matches(mat, &want[k]);
    if (mat) Mat_Close(mat);
    if (ok) { /* flush to disk before the rename makes it visible */
        int fd = open(tmp, O_RDONLY);
        if (fd < 0 || fsync(fd) != 0) ok = 0, e = errno;
        if (fd >= 0) close(fd);
    }
    if (ok && rename(tmp, path) != 0) ok = 0, e = errno;
    if (ok) return 0;
    remove(tmp);
    errno = e;
    return -1;
}

rq_status rq_matrix_write_mat(const char *path, size_t nvars, const char *const *names,
                              const rq_matrix *mats, int v73)
{
    for (size_t k = 0; k < nvars; k++)
        if (!mat_name_ok(names[k])) return RQ_ERR_INPUT;
    rq_mat_quiet();
    char *tmp = rq_tmp_path(path);
    if (!tmp) return RQ_ERR_NOMEM;
    remove(tmp);
    /* a fixed header text: libmatio's default carries the time of day, so
     * the same matrices would give different bytes on every run */
    mat_t *mat = Mat_CreateVer(tmp, RQ_MAT_HEADER, v73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
    if (!mat) {
        rq_free(tmp);
        return RQ_ERR_IO;
    }
    int ok = 1;
    double dummy = 0.0;
    for (size_t k = 0; k < nvars && ok; k++) {
        size_t dims[2] = {mats[k].rows, mats[k].cols};
        void *data = mats[k].v ? (void *)mats[k].v : &dummy;
        matvar_t *mv = Mat_VarCreate(names[k], MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data,
                                     MAT_F_DONT_COPY_DATA);
        if (!mv) {
            ok = 0;
            break;
        }
        if (Mat_VarWrite(mat, mv, MAT_COMPRESSION_NONE) != 0) ok = 0;
        Mat_VarFree(mv);
    }
    if (Mat_Close(mat) != 0) ok = 0;
    rq_mat_expect *want = ok ? rq_malloc((nvars + 1) * sizeof *want) : NULL;
    if (ok && !want) ok = 0;
    for (size_t k = 0; ok && k < nvars; k++)
        want[k] = (rq_mat_expect){names[k], mats[k].rows, mats[k].cols, mats[k].rows, mats[k].v};
    if (ok) ok = rq_mat_publish(tmp, path, nvars, want) == 0; /* removes tmp when it fails */
    else remove(tmp);
    rq_free(want);
    rq_free(tmp);
    return ok ? RQ_OK : RQ_ERR_IO;
}
