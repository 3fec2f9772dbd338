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

/* Dense `array real general` with %.17g (reads back bit for bit), comment
 * lines (may be NULL; split at newlines) after the header; written atomically
 * (runtime/atomic.h).  RQ_OK or RQ_ERR_IO (errno set). */
rq_status rq_matrix_write_mtx(const char *path, const rq_matrix *m, const char *comment);

/* nvars double matrices named names[k] in one MAT-file, v7.3 (HDF5) when v73
 * is non-zero else v5, uncompressed; written under a temporary name and
 * renamed into place.  RQ_OK, RQ_ERR_INPUT (a bad variable name) or
 * RQ_ERR_IO. */
rq_status rq_matrix_write_mat(const char *path, size_t nvars, const char *const *names,
                              const rq_matrix *mats, int v73);

void rq_matrix_free(rq_matrix *m); /* frees m->v and empties *m; NULL is a no-op */

/* matio reports through one global logger; rq_mat_quiet installs ours once
 * (it keeps the message instead of printing it) and rq_mat_last_message is
 * the calling thread's last one (writable, to clear it).  Every rideq use of
 * libmatio calls rq_mat_quiet first. */
void rq_mat_quiet(void);
char *rq_mat_last_message(void);

#endif
