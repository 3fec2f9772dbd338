/*
 * matrix.h — dense real matrices as files: the type the readers fill
 * (compiler/matread.h) and the writers (runtime/matrix.c) (not installed).
 */
#ifndef RQ_MATRIX_H
#define RQ_MATRIX_H

#include <stddef.h>

#include "rideq.h"

/* The header text of every MAT-file rideq writes (no date: reproducible). */
#define RQ_MAT_HEADER "MATLAB 5.0 MAT-file, Created by: rideq " RIDEQ_VERSION

typedef struct rq_matrix {
    size_t rows, cols;
    double *v; /* column-major, ld = rows; rq_malloc'ed; NULL when rows * cols == 0 */
} rq_matrix;

/* Dense `array real general`, numbers in the shortest form that reads back
 * bit for bit (rq_num_format), comment lines (may be NULL; split at
 * newlines) after the header; written atomically (runtime/atomic.h).  RQ_OK or RQ_ERR_IO (errno set). */
rq_status rq_matrix_write_mtx(const char *path, const rq_matrix *m, const char *comment);

/* nvars double matrices named names[k] in one MAT-file, v7.3 (HDF5) when v73
 * is non-zero else v5, uncompressed; written under a temporary name and
 * renamed into place.  RQ_OK, RQ_ERR_INPUT (a bad variable name) or
 * RQ_ERR_IO. */
rq_status rq_matrix_write_mat(const char *path, size_t nvars, const char *const *names,
                              const rq_matrix *mats, int v73);

/* One variable a MAT-file must hold after it was written: v (leading
 * dimension ld) is compared bit for bit; v == NULL checks only that the
 * variable reads back with these dimensions (a cell array of names). */
typedef struct rq_mat_expect {
    const char *name;
    size_t rows, cols, ld;
    const double *v;
} rq_mat_expect;

/* Put the MAT-file written at tmp in place as path: re-open it and read
 * every expected variable back (each there with its dimensions and bytes),
 * flush it to disk, rename it over path.  libmatio's writers do not report
 * every failed write (a full disk leaves a truncated v5 file whose
 * Mat_VarWrite and Mat_Close returned 0), so the file is checked before it
 * replaces a good one.  0, or -1 with errno (EIO for a file that does not
 * read back) and tmp removed. */
int rq_mat_publish(const char *tmp, const char *path, size_t n, const rq_mat_expect *want);

void rq_matrix_free(rq_matrix *m); /* frees m->v and empties *m; NULL is a no-op */

/* matio reports through one global logger; rq_mat_quiet installs ours once
 * (it keeps the message instead of printing it) and rq_mat_last_message is
 * the calling thread's last one (writable, to clear it).  Every rideq use of
 * libmatio calls rq_mat_quiet first. */
void rq_mat_quiet(void);
char *rq_mat_last_message(void);

#endif
