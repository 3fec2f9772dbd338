/*
 * matread.h — reading plant matrices (not installed; the writers are
 * runtime/matrix.h).
 *
 * The `statespace:` source of a `kind: plant` names files holding A, B, C, D
 * (or M, C, K): Matrix Market (.mtx), comma-separated values (.csv) or
 * MATLAB MAT-files (v5 and v7.3, through libmatio).  Every reader gives a
 * dense real matrix, column-major with leading dimension = rows, and on bad
 * input an error with the position in the file (1-based line and column when
 * the format has them, 0 otherwise) and a lower-case message without a
 * trailing period, ready for "file:line:col: error: message".
 *
 * Limits: a matrix larger than the caller's `limit` entries (the session's
 * matrix-entries limit; 0 means RQ_MATRIX_MAX_ENTRIES) is refused before
 * any storage is allocated (for a MAT-file, from the variable's header,
 * before a compressed variable is inflated), a file larger than
 * `max_bytes` (the session's file-bytes limit; 0 means
 * RQ_READ_MAX_BYTES) or a text line longer than RQ_READ_MAX_LINE bytes is
 * refused, and a non-finite entry (NaN, Inf, a literal that overflows) or a
 * NUL byte is an error.  Only regular files are read: a FIFO, a device or a
 * directory is refused without blocking (rq_file_open).  The readers share
 * no state: sessions with different limits read in parallel.
 */
#ifndef RQ_MATREAD_H
#define RQ_MATREAD_H

#include <stddef.h>
#include <stdio.h>

#include "matrix.h"

/* Default largest rows * cols a reader accepts (8e8 bytes of doubles). */
#define RQ_MATRIX_MAX_ENTRIES ((size_t)100000000)
/* Default largest file a reader accepts (the session's default file-bytes). */
#define RQ_READ_MAX_BYTES (64LL << 20)
/* Longest line of a text matrix file, in bytes. */
#define RQ_READ_MAX_LINE ((size_t)16 << 20)

typedef struct rq_read_err {
    int line, col; /* 1-based position in the file when meaningful, 0 otherwise */
    char msg[256]; /* lower case, no trailing period */
    int over_limit; /* a limit exceeded: 1 'matrix-entries', 2 'file-bytes' */
} rq_read_err;

/* All readers: on success RQ_OK and *out owns a new matrix (free with
 * rq_matrix_free); otherwise *out is empty ({0, 0, NULL}), err (may be NULL)
 * describes the problem, and the status is RQ_ERR_IO (the file cannot be
 * opened or read), RQ_ERR_INPUT (bad content) or RQ_ERR_NOMEM. */

/* Matrix Market: `array` (dense, column-major order) and `coordinate`
 * (1-based indices, duplicates summed); fields real and integer; symmetry
 * general, symmetric (lower triangle stored) and skew-symmetric (strictly
 * lower triangle).  `pattern`, `complex` and `hermitian` are refused. */
rq_status rq_matrix_read_mtx(const char *path, size_t limit, long long max_bytes, rq_matrix *out,
                             rq_read_err *err);

/* CSV: numbers separated by commas (spaces around them allowed), one row per
 * line; blank lines and lines whose first non-blank character is '#' are
 * skipped.  A row with a different number of fields from the first, an
 * empty or non-numeric field and a non-finite value are positioned errors. */
rq_status rq_matrix_read_csv(const char *path, size_t limit, long long max_bytes, rq_matrix *out,
                             rq_read_err *err);

/* MAT-file v5 or v7.3, variable var: a real 2-D numeric array (double;
 * single, integer and logical classes are converted; sparse is expanded).
 * A missing variable is an error that lists the variables present; complex,
 * char, cell and struct variables are refused. */
rq_status rq_matrix_read_mat(const char *path, const char *var, size_t limit, long long max_bytes,
                             rq_matrix *out, rq_read_err *err);

/* Opens path for reading the way every reader of the compiler does: the
 * open is non-blocking (a FIFO without a writer cannot hang it), the opened
 * descriptor is checked with fstat (no window between a check and the open)
 * and must be a regular file of at most max_bytes bytes (0: no size check);
 * the descriptor is then made blocking again.  On success RQ_OK and *f owns
 * the stream (fclose it).  Otherwise *f is NULL, msg (cap bytes) holds a
 * lower-case message such as "expected a regular file, got a FIFO", *over
 * (may be NULL) says whether the size limit was the reason, and the status
 * is RQ_ERR_IO (cannot open) or RQ_ERR_INPUT (not a regular file, too large). */
rq_status rq_file_open(const char *path, long long max_bytes, FILE **f, char *msg, size_t cap, int *over);

#endif
