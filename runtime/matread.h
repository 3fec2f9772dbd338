/*
 * matread.h — reading and writing plant matrices (not installed).
 *
 * The `statespace:` source of a `kind: plant` names files holding A, B, C, D
 * (or M, C, K): Matrix Market (.mtx), comma-separated values (.csv) or
 * MATLAB MAT-files (v5 and v7.3, through libmatio).  Every reader gives a
 * dense real matrix, column-major with leading dimension = rows, and on bad
 * input an error with the position in the file (1-based line and column when
 * the format has them, 0 otherwise) and a lower-case message without a
 * trailing period, ready for "file:line:col: error: message".
 *
 * Limits: a matrix larger than rq_matrix_max_entries() entries (default
 * RQ_MATRIX_MAX_ENTRIES) is refused before any storage is allocated, and a
 * non-finite entry (NaN, Inf, a literal that overflows) is an error.
 */
#ifndef RQ_MATREAD_H
#define RQ_MATREAD_H

#include <stddef.h>

#include "rideq.h"

/* The header text of every MAT-file rideq writes (no date: reproducible). */
#define RQ_MAT_HEADER "MATLAB 5.0 MAT-file, Created by: rideq " RIDEQ_VERSION

/* Default largest rows * cols a reader accepts (8e8 bytes of doubles). */
#define RQ_MATRIX_MAX_ENTRIES ((size_t)100000000)

typedef struct rq_matrix {
    size_t rows, cols;
    double *v; /* column-major, ld = rows; rq_malloc'ed; NULL when rows * cols == 0 */
} rq_matrix;

typedef struct rq_read_err {
    int line, col; /* 1-based position in the file when meaningful, 0 otherwise */
    char msg[256]; /* lower case, no trailing period */
    int over_limit; /* the error is the limit 'matrix-entries' exceeded */
} rq_read_err;

/* Process-wide limit for all readers (n >= 1; returns the previous value).
 * Set it before reading, e.g. from a command-line option. */
size_t rq_matrix_set_max_entries(size_t n);
size_t rq_matrix_max_entries(void);

/* All readers: on success RQ_OK and *out owns a new matrix (free with
 * rq_matrix_free); otherwise *out is empty ({0, 0, NULL}), err (may be NULL)
 * describes the problem, and the status is RQ_ERR_IO (the file cannot be
 * opened or read), RQ_ERR_INPUT (bad content) or RQ_ERR_NOMEM. */

/* Matrix Market: `array` (dense, column-major order) and `coordinate`
 * (1-based indices, duplicates summed); fields real and integer; symmetry
 * general, symmetric (lower triangle stored) and skew-symmetric (strictly
 * lower triangle).  `pattern`, `complex` and `hermitian` are refused. */
rq_status rq_matrix_read_mtx(const char *path, rq_matrix *out, rq_read_err *err);

/* CSV: numbers separated by commas (spaces around them allowed), one row per
 * line; blank lines and lines whose first non-blank character is '#' are
 * skipped.  A row with a different number of fields from the first, an
 * empty or non-numeric field and a non-finite value are positioned errors. */
rq_status rq_matrix_read_csv(const char *path, rq_matrix *out, rq_read_err *err);

/* MAT-file v5 or v7.3, variable var: a real 2-D numeric array (double;
 * single, integer and logical classes are converted; sparse is expanded).
 * A missing variable is an error that lists the variables present; complex,
 * char, cell and struct variables are refused. */
rq_status rq_matrix_read_mat(const char *path, const char *var, rq_matrix *out,
                             rq_read_err *err);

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

#endif
