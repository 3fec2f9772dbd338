/*
 * nastran.h — reading NASTRAN output: OUTPUT4 matrices and punch (.pch)
 * eigenvectors (not installed; docs/studies.md "NASTRAN modal data").
 *
 * OUTPUT4 (the DMAP module OUTPUT4, MSC/NX Nastran DMAP Programmer's
 * Guide): a file of one or more matrices, each a header (columns, rows,
 * form, type, an 8-character name) and column records ending with the
 * column NCOL+1.  Both of its encodings are read:
 *   - formatted (ASCII): the header line "4I8, A8, the Fortran format of
 *     the numbers" (e.g. 1P,3E23.16; D exponents accepted), column header
 *     lines 3I8 (ICOL, IROW, NW) and the numbers in fixed-width fields;
 *   - binary: Fortran unformatted sequential records (a 4-byte length
 *     before and after each), 4-byte integers, either byte order (found
 *     from the first record's length, 24);
 * each in the dense column form (IROW > 0: NW words from row IROW on) and
 * the two sparse "string" forms of IROW = 0: non-BIGMAT (a string header
 * word IS = IROW + 65536 (L + 1)) and BIGMAT (header rows negative, a
 * string header of two words L + 1, IROW); types 1 to 4 (real and complex,
 * single and double precision).  Binary files with 8-byte integers (the
 * 64-bit builds' default) are refused with a message.
 *
 * Punch (DISPLACEMENT(PUNCH) of SOL 103): $EIGENVECTOR blocks, one per
 * mode, each "$EIGENVALUE = lambda MODE = n" then for every point a line
 * of the grid id (cols 1-10), its type (G grid, S scalar point) and T1 T2
 * T3 (cols 19-72, three 18-character fields), and for a grid a "-CONT-"
 * line with R1 R2 R3; columns 73-80 (the line number) are ignored.
 *
 * Errors: rq_read_err as the matrix readers (matread.h): a text file's
 * 1-based line and column; for a binary file line 0 and the record number
 * and byte offset in the message.  The readers share no state.
 */
#ifndef RQ_NASTRAN_H
#define RQ_NASTRAN_H

#include <stddef.h>

#include "matread.h"
#include "matrix.h"

/* One OUTPUT4 matrix as triplets, column by column in increasing order
 * (0-based), exact zeros of dense columns left out.  im is NULL for a real
 * matrix.  The entries are those written: a symmetric matrix (form 6) is
 * not mirrored, so a caller that needs both triangles (a sparse M, K)
 * checks what it got. */
typedef struct rq_op4 {
    char name[9];       /* upper case, blanks removed */
    size_t rows, cols;
    int form, type;     /* NASTRAN form (1 square, 2 rectangular, 6 symmetric, ...) and type 1-4 */
    int binary, bigmat; /* how it was written (for messages) */
    size_t nnz;
    size_t *ri, *ci;
    double *re, *im;
} rq_op4;

/* Reads matrix `name` (case-insensitive; NULL: the first) of OUTPUT4 file
 * path.  limit: the largest number of stored entries (the session's
 * matrix-entries limit, 0 the default); max_bytes the file-bytes limit.
 * A missing name is an error listing the matrices present.  On success
 * *out owns its arrays (rq_op4_free). */
rq_status rq_op4_read(const char *path, const char *name, size_t limit, long long max_bytes, rq_op4 *out,
                      rq_read_err *err);

/* The real matrix as dense column-major (rows x cols within limit); a
 * complex matrix is refused (message in err, position 0). */
rq_status rq_op4_dense(const rq_op4 *m, size_t limit, rq_matrix *out, rq_read_err *err);

void rq_op4_free(rq_op4 *m);

/* Real eigenvectors of a punch file: ndof rows (points and components) by
 * nmodes columns. */
typedef struct rq_pch_modes {
    size_t ndof, nmodes;
    long *grid;     /* ndof: the point id of each row */
    int *comp;      /* ndof: component 1-6 (T1..R3) for a grid, 0 for a scalar point */
    int *mode;      /* nmodes: the mode number of each column */
    double *lambda; /* nmodes: eigenvalue (rad/s)^2 */
    double *phi;    /* ndof x nmodes, column-major */
    int subcase;    /* the subcase read (0: the file has no $SUBCASE line) */
} rq_pch_modes;

/* Reads the real eigenvectors of subcase `subcase` (0: the first with
 * eigenvectors) of punch file path.  Every mode must list the same points
 * in the same order. */
rq_status rq_pch_read_modes(const char *path, int subcase, size_t limit, long long max_bytes, rq_pch_modes *out,
                            rq_read_err *err);

void rq_pch_free(rq_pch_modes *m);

/* "T1".."R3" or "1".."6" -> 1..6; 0 if neither. */
int rq_nastran_component(const char *s);

#endif
