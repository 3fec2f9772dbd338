/*
 * rideq.h — the public interface of librideq.
 *
 * rideq compiles YAML descriptions of a vehicle, its loads, seats, occupants
 * and vibration-reduction devices into state-space models, couples them and
 * rates every seat per ISO 2631-1.  This is the only installed header: it
 * exposes opaque handles and plain C types, no libyaml or BLAS types.
 *
 * Conventions: functions are rq_<object>_<verb>; handles pair _new/_free and
 * _free(NULL) is a no-op.  Matrices are column-major with an explicit leading
 * dimension.  The library never exits.
 *
 * Errors.  A call that takes an rq_session reports through it, and only
 * through it: bad input becomes diagnostics on the session (readable one by
 * one with rq_session_diagnostic, or printed by
 * rq_session_print_diagnostics), and a failure has a status and a message,
 * rq_session_status and rq_session_errmsg (as sqlite3_errcode and
 * sqlite3_errmsg do for a connection).  A call with no session reports
 * through what it returns: its rq_status and, where it takes `char *err,
 * size_t errlen`, a message written there with snprintf semantics (errlen 0:
 * none).  The rq_atomic_* calls set errno.  Messages name the library's
 * limits and settings ("the limit 'dofs'"), never a command-line flag.
 */
#ifndef RIDEQ_H
#define RIDEQ_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* RQ_API marks the functions librideq.so exports; the library is built with
 * -fvisibility=hidden, so these are its whole dynamic interface. */
#if defined(RQ_BUILDING_LIBRARY) && defined(__GNUC__)
#define RQ_API __attribute__((visibility("default")))
#else
#define RQ_API
#endif

/* The version: RIDEQ_VERSION the string, RIDEQ_VERSION_NUMBER
 * major * 10000 + minor * 100 + patch, for compile-time checks; the
 * library's own at run time from rq_version() and rq_version_number(). */
#define RIDEQ_VERSION_MAJOR 0
#define RIDEQ_VERSION_MINOR 1
#define RIDEQ_VERSION_PATCH 0
#define RIDEQ_VERSION "0.1.0"
#define RIDEQ_VERSION_NUMBER (RIDEQ_VERSION_MAJOR * 10000 + RIDEQ_VERSION_MINOR * 100 + RIDEQ_VERSION_PATCH)

/* The range of the numbers rideq evaluates, beyond which a value is refused
 * with a message naming it rather than carried into arithmetic that would
 * overflow or lose every digit (docs/robustness.md, "Extreme values"):
 *   RQ_FREQ_MAX_HZ      frequencies (harmonics, frequency grids): 1 MHz, far
 *                       above the validity of any structural-dynamics model;
 *                       at 1e154 Hz the square of the angular frequency
 *                       overflows
 *   RQ_LOAD_MAX         the amplitude of a vibratory load, N or N m: the
 *                       squares and fourth powers of the accelerations
 *                       behind the ISO rating stay finite
 *   RQ_PHASE_MAX_DEG    |phase| of a load: reduced to one turn it keeps at
 *                       least ten digits
 *   RQ_EXPOSURE_MAX_S   the exposure of a rating: 1e9 s (32 years); ISO
 *                       2631-1 rates daily exposures */
#define RQ_FREQ_MAX_HZ 1e6
#define RQ_LOAD_MAX 1e12
#define RQ_PHASE_MAX_DEG 1e6
#define RQ_EXPOSURE_MAX_S 1e9

/* Status codes shared by every call that can fail. */
typedef enum rq_status {
    RQ_OK = 0,
    RQ_ERR_NUMERIC = 1, /* a computation cannot give trustworthy numbers */
    RQ_ERR_INPUT = 2,   /* bad input: diagnostics were reported */
    RQ_ERR_NOMEM = 3,
    RQ_ERR_IO = 4
} rq_status;

RQ_API const char *rq_version(void);
RQ_API int rq_version_number(void);
RQ_API const char *rq_status_string(rq_status st);
/* sizeof of the public struct named type ("rq_run_options", ...), 0 for a
 * name that is not one: lets a binding that mirrors the structs (the
 * Python package) check its layout against this library at load time. */
RQ_API size_t rq_abi_sizeof(const char *type);

/* The one process-wide setting rideq has, and no library call changes it
 * behind the caller's back: the number of threads the BLAS (OpenBLAS) uses
 * for its own parallelism.  Set it to n >= 1 (n < 1 leaves it) and get the
 * previous value (0 when the BLAS cannot tell).  rideq runs its frequency
 * loops, seating enumerations and sweep points on threads of its own; with
 * a multi-threaded BLAS inside them the cores are oversubscribed and the
 * dense factorisations split their work differently, which moves the last
 * digits of results with the machine's core count.  For results that are
 * the same bytes on every machine, call rq_blas_set_threads(1) once before
 * using rideq (the rideq command does, at start). */
RQ_API int rq_blas_set_threads(int n);

/* ---- writing outputs (runtime/jsonw.c, runtime/atomic.c) ---------------- */

/* The shortest decimal that reads back as the same double (strtod gives the
 * identical bits), "%.*g" style with the fewest significant digits from 1 to
 * 17: 0.55 as "0.55", not "0.55000000000000004"; 100 as "100" (an integer
 * part below 1e21 written out), 1.5e-05 and 1e+21 in exponent form (as
 * "%g" and ECMAScript write them); -0.0 as "-0".  The decimal
 * point is always '.', whatever the locale (the locale is neither read for
 * the result nor changed).  buf holds at least RQ_NUM_BUFSIZE bytes; returns
 * the length written (no NaN or infinity expected: they are written as
 * "nan", "inf", "-inf"). */
#define RQ_NUM_BUFSIZE 32
RQ_API int rq_num_format(char buf[RQ_NUM_BUFSIZE], double v);

/* A streaming JSON writer, the one every rideq output goes through: numbers
 * in their shortest round-trip form (rq_num_format), a non-finite
 * number never written (it becomes null and sets `nonfinite`, so the caller
 * can fail instead of printing NaN), two-space indentation, arrays of
 * numbers on one line.  Caller-allocated (like libyaml's emitter): init,
 * write, end; it owns nothing and borrows `out`. */
#define RQ_JSONW_MAX_DEPTH 64
typedef struct rq_jsonw {
    FILE *out;
    int depth;
    int count[RQ_JSONW_MAX_DEPTH];   /* items written at each level */
    int inline_[RQ_JSONW_MAX_DEPTH]; /* level is written on one line */
    int pending_key;                 /* a key was written, value expected */
    int nonfinite;                   /* a NaN/Inf was asked to be written */
} rq_jsonw;

RQ_API void rq_jsonw_init(rq_jsonw *w, FILE *out);
RQ_API void rq_jsonw_obj_begin(rq_jsonw *w);
RQ_API void rq_jsonw_obj_end(rq_jsonw *w);
/* inline_ != 0 writes the array on one line (for numbers). */
RQ_API void rq_jsonw_arr_begin(rq_jsonw *w, int inline_);
RQ_API void rq_jsonw_arr_end(rq_jsonw *w);
RQ_API void rq_jsonw_key(rq_jsonw *w, const char *key);
RQ_API void rq_jsonw_str(rq_jsonw *w, const char *s);
RQ_API void rq_jsonw_num(rq_jsonw *w, double v);
RQ_API void rq_jsonw_int(rq_jsonw *w, long long v);
RQ_API void rq_jsonw_bool(rq_jsonw *w, int v);
RQ_API void rq_jsonw_null(rq_jsonw *w);
/* Key + value. */
RQ_API void rq_jsonw_kstr(rq_jsonw *w, const char *key, const char *s);
RQ_API void rq_jsonw_knum(rq_jsonw *w, const char *key, double v);
RQ_API void rq_jsonw_kint(rq_jsonw *w, const char *key, long long v);
RQ_API void rq_jsonw_kbool(rq_jsonw *w, const char *key, int v);
/* An inline array of n doubles with stride inc. */
RQ_API void rq_jsonw_numarr(rq_jsonw *w, const double *v, size_t n, size_t inc);
/* Finish the document with a newline. */
RQ_API void rq_jsonw_end(rq_jsonw *w);

/* Write a file all-or-nothing: rq_atomic_open creates "<path>.tmp.<pid>"
 * in the same directory; rq_atomic_commit flushes, fsyncs and renames it
 * over path, so a reader (or an interrupted run) sees the previous file or
 * the complete new one.  The struct owns its stream and names until commit
 * or abort. */
typedef struct rq_atomic {
    FILE *f;
    char *path;
    char *tmp;
} rq_atomic;
/* The stream to write, or NULL (errno set). */
RQ_API FILE *rq_atomic_open(rq_atomic *a, const char *path);
/* 0 on success; on failure the temporary is removed and -1 returned. */
RQ_API int rq_atomic_commit(rq_atomic *a);
/* Drop the temporary (safe after a failed or no open). */
RQ_API void rq_atomic_abort(rq_atomic *a);

/* Refuse to write the output path `path` when it is empty, resolves to the
 * filesystem root, or is (the same inode as) one of the ninputs files in
 * inputs (the files a run read: rq_session_file).  A path that does not
 * exist yet is resolved through its parent directory.  RQ_OK, or
 * RQ_ERR_INPUT with a message in err naming the output, what it resolves
 * to and the input. */
RQ_API rq_status rq_output_check(const char *path, size_t ninputs, const char *const *inputs, char *err,
                                 size_t errlen);

/* The names a command writes in its result directory, NULL-terminated
 * (static): "run" (results.json, seats.csv, overall.csv, report.html,
 * results.partial.json, plots), "sweep" (also a population's files, the
 * manifest, points/) and "optimize"; NULL for another command. */
RQ_API const char *const *rq_output_names(const char *command);
/* rq_output_check of the directory dir and of every name command writes
 * in it (rq_output_names) against the inputs. */
RQ_API rq_status rq_outdir_check(const char *dir, const char *command, size_t ninputs, const char *const *inputs,
                                 char *err, size_t errlen);

/* A result directory written as one set (rideq run -o DIR): results,
 * CSV, report and plots are written into a staging directory
 * (DIR/.rideq-staging-PID) and made visible together by rq_outset_commit:
 * the files are renamed into DIR, the files the previous manifest listed
 * that the new set has not are removed (nothing else in DIR is), and
 * DIR/.rideq-manifest (one line per file: name and size) is moved in last.
 * While the files move no manifest is in DIR: a set is complete exactly
 * when the manifest names it.  rq_outset_begin creates DIR, takes a
 * non-blocking flock on DIR/.rideq-lock (NULL with errno EBUSY and a message
 * when another writer holds it; the file is removed when the lock is
 * released) and finishes or drops what a killed writer left.  rq_outset_dir is the staging directory to write into.  Commit and
 * abort free the handle and release the lock; on failure and on abort the
 * previous set stays as it was. */
typedef struct rq_outset rq_outset;
RQ_API rq_outset *rq_outset_begin(const char *dir, char *err, size_t errlen);
RQ_API const char *rq_outset_dir(const rq_outset *o);
RQ_API rq_status rq_outset_commit(rq_outset *o, char *err, size_t errlen);
RQ_API void rq_outset_abort(rq_outset *o);

/* ---- sessions and diagnostics ------------------------------------------ */

/* A session owns everything one compilation reads: syntax trees, interned
 * strings, diagnostics.  Not thread-safe; use one per thread. */
typedef struct rq_session rq_session;

typedef enum rq_limit {
    RQ_LIMIT_FILE_BYTES,   /* bytes of one input file */
    RQ_LIMIT_DEPTH,        /* nesting depth of YAML collections */
    RQ_LIMIT_NODES,        /* YAML nodes in one file */
    RQ_LIMIT_ALIAS_NODES,  /* nodes created by alias expansion */
    RQ_LIMIT_EXPR_DEPTH,   /* nesting of expressions and param references */
    RQ_LIMIT_STRING,       /* bytes of one scalar */
    RQ_LIMIT_ELEMENTS,     /* elements of one network */
    RQ_LIMIT_DOFS,         /* degrees of freedom of one network (dense lowering) */
    RQ_LIMIT_STATES,       /* states of one plant */
    RQ_LIMIT_MATRIX_ENTRIES, /* rows x columns of a matrix read from a file */
    RQ_LIMIT_CSV_ROWS,     /* data rows of a CSV file (rideq iso rate) */
    RQ_LIMIT_CSV_COLS,     /* columns of a CSV file */
    RQ_LIMIT_COUNT
} rq_limit;

/* The name of a limit in messages and settings: "file-bytes", "depth",
 * "nodes", "alias-nodes", "expr-depth", "string-bytes", "elements", "dofs",
 * "states", "matrix-entries", "csv-rows", "csv-cols" (static strings);
 * NULL for a value that is no limit. */
RQ_API const char *rq_limit_name(rq_limit which);

/* A new session with the default limits (docs/robustness.md), or NULL when
 * out of memory.  The caller owns it: free with rq_session_free, which
 * frees everything the session lent (diagnostic strings included). */
RQ_API rq_session *rq_session_new(void);
RQ_API void rq_session_free(rq_session *s);
/* Change a limit (value > 0).  RQ_ERR_INPUT for an unknown limit or a value
 * not positive, recorded as the session's status. */
RQ_API rq_status rq_session_set_limit(rq_session *s, rq_limit which, long long value);
/* A limit's value (0 for an unknown limit). */
RQ_API long long rq_session_limit(const rq_session *s, rq_limit which);
/* Errors beyond this many are counted but not kept (the setting
 * "max-errors", default 20; n < 1 counts as 1). */
/* The files the session has read (YAML documents and data files such as
 * matrices), in no particular order: rq_session_file(s, i) for i below
 * rq_session_file_count(s), borrowed until s is freed; NULL past the end.
 * Commands check their outputs against them (rq_output_check). */
RQ_API size_t rq_session_file_count(const rq_session *s);
RQ_API const char *rq_session_file(const rq_session *s, size_t i);
RQ_API void rq_session_set_max_errors(rq_session *s, int n);
/* Errors and warnings reported on s since it was made, kept or not (an
 * out-of-memory counts as one error); rq_session_clear_diagnostics keeps
 * them. */
RQ_API int rq_session_error_count(const rq_session *s);
RQ_API int rq_session_warning_count(const rq_session *s);

/* The status of the session, like sqlite3_errcode: RQ_ERR_NOMEM once it ran
 * out of memory (sticky: its diagnostics may be incomplete); else the
 * status of the last call on s that failed, RQ_ERR_INPUT when only errors
 * reported on s say so (a failing load, rq_session_report); RQ_OK when no
 * call failed since the session was made or last cleared.  A call that
 * succeeds leaves the status as it was. */
RQ_API rq_status rq_session_status(const rq_session *s);
/* The message that goes with rq_session_status, like sqlite3_errmsg: the
 * message of the first error diagnostic kept on s when the last failure
 * was reported as diagnostics, else that call's own message (e.g. "the
 * plant has no channel 'q'"), else the status's name ("out of memory",
 * "bad input"); "ok" when the status is RQ_OK.  Never NULL; the string is
 * borrowed from s, valid until the next call on s. */
RQ_API const char *rq_session_errmsg(const rq_session *s);

/* ---- did you mean ---- */
/* The candidate nearest to word by edit distance (Levenshtein), when it is
 * near enough to be a likely misspelling: one edit for words of up to 4
 * characters, two up to 8, three beyond; NULL when none is (or word is
 * NULL).  A candidate equal to word is skipped; NULL candidates are
 * allowed.  Returns one of cands (borrowed).  The compiler's "did you
 * mean" notes and the command line's use the same rule. */
RQ_API const char *rq_suggest(const char *word, const char *const *cands, size_t ncands);
/* For a path that names no file: the entry of its directory (the current
 * one when path has no '/') nearest to its last component by rq_suggest's
 * rule, written into buf as the path with that component replaced
 * ("examples/plant.yaml" for "examples/plnat.yaml").  Returns buf, or NULL
 * when no entry is near, the directory cannot be read or buf is too small
 * (buf then ""). */
RQ_API const char *rq_suggest_file(const char *path, char *buf, size_t size);

/* ---- diagnostics as data ---- */
/* Severity of a diagnostic.  Errors make the call that reported them fail;
 * warnings do not. */
typedef enum rq_severity { RQ_SEV_ERROR = 0, RQ_SEV_WARNING = 1 } rq_severity;

/* One diagnostic, as rq_session_diagnostic fills it.  Every string is
 * borrowed from the session: valid until the next call on s that adds or
 * clears diagnostics (any call that reads input, rq_session_report,
 * rq_session_clear_diagnostics) or frees s.  Copy what must outlive that. */
typedef struct rq_diagnostic {
    rq_severity severity;
    const char *file;       /* the path as given, or a label such as
                             * "--set PATH=VALUE"; NULL: no position at all */
    int line, column;       /* 1-based, columns in characters (UTF-8 code
                             * points); 0 when unknown */
    int end_line, end_column; /* end of the range [start, end) shown by the
                               * caret; 0 when unknown */
    const char *code;       /* stable id of the kind of error, e.g.
                             * "unknown-key", "too-many-dofs" (never NULL) */
    const char *message;    /* lower case, no trailing period, no position */
    const char *setting;    /* the limit (rq_limit_name) or request setting
                             * ("fs_hz") the message names, so a front end can
                             * say how to change it; NULL when none */
    size_t nnotes;          /* notes, rq_session_diagnostic_note */
} rq_diagnostic;

/* A note on a diagnostic: its context ("while reading seat 'CBN2L'", with
 * the position of what was being read) or a remark ("did you mean 'k'?",
 * no position).  Strings borrowed as for rq_diagnostic. */
typedef struct rq_diagnostic_note {
    const char *message;
    const char *file;       /* NULL when the note has no position */
    int line, column;       /* 1-based; 0 when unknown */
} rq_diagnostic_note;

/* Diagnostics kept on s, in the order they were reported (errors past the
 * max-errors cap are counted, not kept: rq_session_diagnostics_dropped). */
RQ_API size_t rq_session_diagnostic_count(const rq_session *s);
/* Fill *d with diagnostic i (0-based).  0 on success, -1 (d untouched)
 * when i >= rq_session_diagnostic_count(s). */
RQ_API int rq_session_diagnostic(const rq_session *s, size_t i, rq_diagnostic *d);
/* Fill *n with note k of diagnostic i, in the order they are printed (the
 * context first when there is one).  0 on success, -1 (n untouched) when i
 * or k is out of range. */
RQ_API int rq_session_diagnostic_note(const rq_session *s, size_t i, size_t k, rq_diagnostic_note *n);
/* Errors counted but not kept because of the max-errors cap. */
RQ_API int rq_session_diagnostics_dropped(const rq_session *s);
/* Render diagnostic i as rq_session_print_diagnostics prints it (its
 * position, severity and message, the source line with a caret, its
 * notes, each line ending in '\n'; color != 0 adds ANSI colours) into buf,
 * with snprintf's semantics: at most size - 1 bytes and a NUL (buf may be
 * NULL when size is 0); returns the length of the whole text, so a caller
 * whose buffer was too small can call again with that length + 1.  Returns
 * 0 (buf "" when size > 0) for an i out of range.  Not safe to call on one
 * session from two threads at once (it keeps a cache of line starts in s). */
RQ_API size_t rq_session_diagnostic_render(const rq_session *s, size_t i, char *buf, size_t size, int color);
/* Print every diagnostic GCC-style: "file:line:col: error: message", the
 * source line, a caret, then notes (each as rq_session_diagnostic_render
 * gives it), then a note when errors were dropped at the max-errors cap
 * and an error when the session ran out of memory.  color != 0 adds ANSI
 * colours. */
RQ_API void rq_session_print_diagnostics(const rq_session *s, FILE *out, int color);
/* Forget the diagnostics and the failure of the last failing call, so the
 * status is RQ_OK again unless the session ran out of memory; the error and
 * warning counts are kept.  Ends the life of every string lent by
 * rq_session_diagnostic and rq_session_errmsg. */
RQ_API void rq_session_clear_diagnostics(rq_session *s);
/* Report an error that has no source position (e.g. a missing file given on
 * the command line); message is printf-style.  The session's status becomes
 * RQ_ERR_INPUT. */
RQ_API void rq_session_report(rq_session *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Load, validate and resolve one file of any kind (the work of `rideq
 * check`).  Returns RQ_OK or RQ_ERR_INPUT with diagnostics on s. */
RQ_API rq_status rq_check_file(rq_session *s, const char *path);

/* ---- networks (compiler/elaborate.c, lower.c; runtime/network.c) ------ */
/*
 * A compiled `kind: network` (mass–spring–damper–inerter graph, 1-D or 3-D;
 * docs/networks.md).  Its DOFs are the node DOFs the elements act on; port
 * DOFs are prescribed by the host, the others are internal.  Sign
 * convention: a port force is the force the host applies to the network at
 * that port, so F_P = Z_PP(s) x_P with Z(s) = s^2 M + s C + K condensed to
 * the ports (apparent mass = F/a).  Complex arrays are interleaved (re, im)
 * pairs, the layout of C99 `double _Complex`; an n-by-m complex matrix with
 * leading dimension ld has element (i, j) at [2 (i + j ld)] and [+1].
 * A compiled network is immutable: every const function may be called from
 * several threads at once.
 */
typedef struct rq_network rq_network;

/* Quantities of network outputs. */
typedef enum rq_net_quantity {
    RQ_NET_DISPLACEMENT = 0,
    RQ_NET_VELOCITY = 1,
    RQ_NET_ACCELERATION = 2,
    RQ_NET_FORCE = 3
} rq_net_quantity;

/* A mode with the ports held fixed: a complex pole pair lambda, conj(lambda)
 * with im > 0; frequency_hz = |lambda| / 2 pi, damping_ratio = -re / |lambda|. */
typedef struct rq_net_mode {
    double frequency_hz, damping_ratio;
    double re, im;
} rq_net_mode;

/* The state-space form  x' = A x + B u,  y = C x + D u  (column-major views
 * owned by the network).  Inputs u are port displacements, port velocities,
 * then the port accelerations that some output or state needs (see
 * rq_network_input_port/order); outputs y are the port forces, then the
 * declared outputs. */
typedef struct rq_statespace_view {
    size_t nx, nu, ny;
    const double *A, *B, *C, *D;
    size_t lda, ldb, ldc, ldd;
} rq_statespace_view;

/* Load, validate and compile a network file.  On success *out is a new
 * network (free with rq_network_free) and warnings may be on s; otherwise
 * *out is NULL and the errors are on s (RQ_ERR_INPUT), or RQ_ERR_NOMEM. */
RQ_API rq_status rq_network_compile_file(rq_session *s, const char *path, rq_network **out);
RQ_API void rq_network_free(rq_network *net);

RQ_API const char *rq_network_name(const rq_network *net);
/* 1 for `space: 3d` networks (port labels are "node.dof"), else 0. */
RQ_API int rq_network_is_3d(const rq_network *net);

/* DOFs the network keeps: those some element acts on, and listed port DOFs
 * (a file's network numbers its port DOFs first; use the port accessors to
 * rely on it).  comp is "x" "y" "z" "rx" "ry" "rz"; the hidden node of a
 * Maxwell element is named "NAME.mid" (or "maxwell-N.mid"), which no file
 * can refer to, with comp its DOF or "axial". */
RQ_API size_t rq_network_dof_count(const rq_network *net);
RQ_API const char *rq_network_dof_node(const rq_network *net, size_t dof);
RQ_API const char *rq_network_dof_comp(const rq_network *net, size_t dof);
/* Index of a node's DOF, or -1 when the network does not keep it. */
RQ_API long rq_network_find_dof(const rq_network *net, const char *node, const char *comp);

/* Port DOFs, in the order of the file's `ports:` (then by component).
 * label is "node" for a 1-D network, "node.comp" for a 3-D one. */
RQ_API size_t rq_network_port_count(const rq_network *net);
RQ_API const char *rq_network_port_label(const rq_network *net, size_t port);
RQ_API const char *rq_network_port_node(const rq_network *net, size_t port);
RQ_API const char *rq_network_port_comp(const rq_network *net, size_t port);
RQ_API size_t rq_network_port_dof(const rq_network *net, size_t port);
/* Port index of a label ("seat", "hub.x"; a 3-D node name alone matches
 * when the node has exactly one port DOF), or -1. */
RQ_API long rq_network_find_port(const rq_network *net, const char *label);

/* Outputs: the port forces ("LABEL.force") first, then the declared ones. */
RQ_API size_t rq_network_output_count(const rq_network *net);
RQ_API const char *rq_network_output_name(const rq_network *net, size_t out);
RQ_API rq_net_quantity rq_network_output_quantity(const rq_network *net, size_t out);
/* The DOF the output measures (for a force: the port's DOF). */
RQ_API size_t rq_network_output_dof(const rq_network *net, size_t out);
RQ_API long rq_network_find_output(const rq_network *net, const char *name);
/* "displacement", "velocity", "acceleration", "force". */
RQ_API const char *rq_net_quantity_name(rq_net_quantity q);

/* State space (see rq_statespace_view) and its labels. */
RQ_API void rq_network_statespace(const rq_network *net, rq_statespace_view *ss);
RQ_API const char *rq_network_state_name(const rq_network *net, size_t state);
RQ_API const char *rq_network_input_name(const rq_network *net, size_t input);
/* Which port an input drives and whether it is its displacement (0),
 * velocity (1) or acceleration (2). */
RQ_API size_t rq_network_input_port(const rq_network *net, size_t input);
RQ_API int rq_network_input_order(const rq_network *net, size_t input);

/* Modes with the ports held fixed (eigenvalues of A), ascending in
 * frequency; real poles (ascending in magnitude); zero poles are left out of
 * both and rigid-body modes are counted (docs/networks.md: tolerances). */
RQ_API size_t rq_network_modes(const rq_network *net, const rq_net_mode **modes);
RQ_API size_t rq_network_real_poles(const rq_network *net, const double **poles);
RQ_API size_t rq_network_rigid_body_modes(const rq_network *net);
RQ_API size_t rq_network_zero_poles(const rq_network *net);

/* Dynamic stiffness at the ports at the complex frequency s:
 * Z_PP = Z_bb - Z_bi Z_ii^-1 Z_ib (np-by-np complex, leading dimension ldz
 * >= np).  rcond (may be NULL) receives the reciprocal condition estimate of
 * Z_ii(s).  RQ_ERR_NUMERIC when Z_ii(s) is singular (s is a pole of the
 * network with its ports fixed), RQ_ERR_NOMEM. */
RQ_API rq_status rq_network_dynstiff(const rq_network *net, double s_re, double s_im, double *Z,
                              size_t ldz, double *rcond);
/* Displacements of every DOF (x, complex, dof_count entries) and the values
 * of every output (y, complex, output_count entries; either may be NULL)
 * for complex port displacements xp (port_count entries) at s. */
RQ_API rq_status rq_network_response(const rq_network *net, double s_re, double s_im, const double *xp,
                              double *x, double *y);
/* Frequency response to a unit acceleration of port `drive` (the other
 * ports fixed) at nf frequencies (Hz, > 0): output i at frequency k is
 * re[i + k ld] + j im[i + k ld], ld >= output_count.  On RQ_ERR_NUMERIC,
 * *fail_index (may be NULL) is the frequency where Z_ii was singular. */
RQ_API rq_status rq_network_frf(const rq_network *net, size_t drive, size_t nf, const double *freq_hz,
                         double *re, double *im, size_t ld, size_t *fail_index);
/* How many digits the port forces of rq_network_frf keep: cond[k] is the
 * estimated relative condition number of the forces at all ports for a
 * unit acceleration of `drive` at freq_hz[k], with respect to rounding of
 * each entry of M, C and K,
 *     cond = || |Phi|^T (|s^2 M| + |s C| + |K|) |Phi_drive| ||
 *            / max(|| Z_c e_drive ||, || |Phi|^T |s^2 M| |Phi_drive| ||)
 * (Phi = [I; -Z_ii^-1 Z_ib] the port shapes, Z_c the condensed dynamic
 * stiffness, infinity norms over the ports; relative to the inertia forces
 * too, so that a force small by design, at an antiresonance, is not
 * flagged for being small): a first-order perturbation
 * bound of the Schur complement (Higham, "Accuracy and Stability of
 * Numerical Algorithms", 2002, ch. 7).  cond * DBL_EPSILON estimates the
 * relative error; above RQ_NETWORK_FRF_REL_MAX the forces are not to be
 * trusted (a stiffness so large that its rounding outweighs the inertia
 * forces: k = 1e15 N/m on a 36 kg mass below about 12 Hz).  Errors as
 * rq_network_frf. */
#define RQ_NETWORK_FRF_REL_MAX 1e-6
RQ_API rq_status rq_network_frf_cond(const rq_network *net, size_t drive, size_t nf, const double *freq_hz,
                                     double *cond, size_t *fail_index);

/* Write A, B, C, D with input/output names: "OUT.mat" (MATLAB v5: A B C D,
 * inputs outputs states as cell arrays of strings) or "OUT.mtx" (Matrix
 * Market: OUT_A.mtx ... OUT_D.mtx, names in % comments).  Each file is
 * written atomically.  RQ_ERR_INPUT for another extension, RQ_ERR_IO
 * (errno set) when writing fails. */
RQ_API rq_status rq_network_export(const rq_network *net, const char *path);

/* ---- ISO 2631 (runtime/iso2631.c) --------------------------------------- */
/* Frequency weightings, digital weighting filters and ride-quality metrics:
 * ISO 2631-1:1997 (Wk Wd Wf Wc We Wj; clauses 6-9, Annexes B-D),
 * ISO 2631-4:2001 (Wb), ISO 2631-2:2003 (Wm), ISO 5349-1:2001 (Wh), with the
 * filter parameters of ISO 8041-1:2017 Table 3.  docs/iso2631.md says what
 * each function implements and how accurate it is.  Units are SI: m/s^2
 * (rad/s^2 for rotations), s, Hz.  Complex acceleration amplitudes are peak
 * values: a(t) = Re sum_n A_n exp(j 2 pi f_n t). */

typedef enum rq_weighting {
    RQ_W_NONE = 0, /* identity: the data are already weighted */
    RQ_W_K,        /* z seat/floor/feet, recumbent vertical (ISO 2631-1) */
    RQ_W_D,        /* x, y seat/floor, backrest y, z, recumbent horizontal */
    RQ_W_F,        /* motion sickness, z */
    RQ_W_C,        /* backrest x */
    RQ_W_E,        /* rotational rx, ry, rz */
    RQ_W_J,        /* recumbent, vertical under the head */
    RQ_W_B,        /* rail vehicles, vertical (ISO 2631-4) */
    RQ_W_M,        /* vibration in buildings (ISO 2631-2) */
    RQ_W_H,        /* hand-arm vibration (ISO 5349-1) */
    RQ_W_COUNT
} rq_weighting;

/* "Wk", ..., "none"; NULL for an invalid value. */
RQ_API const char *rq_iso_weighting_name(rq_weighting w);
/* Parse "Wk", "wk", "k", "none" (case-insensitive).  Returns 0 on success,
 * -1 for an unknown name (*w untouched). */
RQ_API int rq_iso_weighting_parse(const char *name, rq_weighting *w);
/* The nominal frequency range of w (ISO 8041-1 Table 3): 0.5-80 Hz for Wk Wd
 * Wc We Wj Wb, 1-80 Hz Wm, 0.1-0.5 Hz Wf, 8-1000 Hz Wh; 0-inf for none. */
RQ_API void rq_iso_weighting_band(rq_weighting w, double *lo_hz, double *hi_hz);

/* Parameters of H(s) = Hh Hl Ht Hs (ISO 2631-1 Annex A, ISO 8041-1 Table 3);
 * an infinite frequency removes its factor (INFINITY). */
typedef struct rq_iso_params {
    double f1, q1, f2, q2, f3, f4, q4, f5, q5, f6, q6, k;
} rq_iso_params;
/* RQ_ERR_INPUT for RQ_W_NONE or an invalid value. */
RQ_API rq_status rq_iso_weighting_params(rq_weighting w, rq_iso_params *p);

/* Exact value of the analogue weighting H(j 2 pi f) (band_limiting_only !=
 * 0: of its band-limiting part Hh Hl).  f < 0 gives the complex conjugate.
 * RQ_ERR_INPUT (and zeros) when f is not finite. */
RQ_API rq_status rq_iso_weight(rq_weighting w, int band_limiting_only, double f_hz, double *re, double *im);
/* The same as modulus (the weighting factor) and phase in degrees on the
 * continuous branch: the sum of the phases of the stage polynomials, each
 * continuous for f > 0, so no unwrapping is needed; at f -> 0+ a weighting
 * with the high-pass band limit starts at +180 deg. */
RQ_API rq_status rq_iso_weight_polar(rq_weighting w, int band_limiting_only, double f_hz, double *factor,
                              double *phase_deg);

/* ISO 8041-1 tolerance on the weighting factor in the central band. */
#define RQ_ISO_TOL_PLUS 0.12
#define RQ_ISO_TOL_MINUS 0.11

/* A weighting as cascaded double-precision second-order sections for time
 * histories sampled at fs: each analogue stage is mapped by the bilinear
 * transform pre-warped at its own frequency (chosen per stage to minimise
 * the worst deviation over the nominal band) and run in the trapezoidal
 * state-variable form, which stays well conditioned when poles crowd z = 1
 * (Wf at kHz rates).  Accuracy: rq_iso_filter_accuracy, docs/iso2631.md. */
typedef struct rq_iso_filter rq_iso_filter;

/* RQ_ERR_INPUT when fs is not finite or fs/2 is not above the bottom of the
 * nominal band; RQ_ERR_NOMEM.  *out owns the filter: free with
 * rq_iso_filter_free. */
RQ_API rq_status rq_iso_filter_new(rq_weighting w, int band_limiting_only, double fs_hz, rq_iso_filter **out);
RQ_API void rq_iso_filter_free(rq_iso_filter *f);
/* Put the filter in the steady state for a constant input x0 (0: at rest). */
RQ_API void rq_iso_filter_reset(rq_iso_filter *f, double x0);
/* Filter n samples; y may equal x. */
RQ_API void rq_iso_filter_run(rq_iso_filter *f, const double *x, double *y, size_t n);
RQ_API double rq_iso_filter_fs(const rq_iso_filter *f);
/* Exact response of the digital filter at f (0 <= f < fs/2), as complex value
 * and as factor and continuous phase; RQ_ERR_INPUT outside that range. */
RQ_API rq_status rq_iso_filter_response(const rq_iso_filter *f, double f_hz, double *re, double *im);
RQ_API rq_status rq_iso_filter_response_polar(const rq_iso_filter *f, double f_hz, double *factor,
                                       double *phase_deg);
/* Second-order sections b0 b1 b2 a1 a2 (a0 = 1) of the same filter, five
 * doubles per stage, for use elsewhere; returns the number of stages (at most
 * 4) and writes min(that, max_stages). */
RQ_API size_t rq_iso_filter_sos(const rq_iso_filter *f, double *sos, size_t max_stages);

/* Accuracy of a digital filter against the analogue weighting over the
 * nominal band (clipped below fs/2), on a dense logarithmic grid. */
typedef struct rq_iso_accuracy {
    double band_lo_hz, band_hi_hz; /* the range checked */
    int band_truncated;            /* the nominal band reaches past 0.99 fs/2 */
    double max_deviation;          /* signed |Hd|/|Ha| - 1 of largest size */
    double at_hz;                  /* where it occurs */
    double max_phase_deg;          /* largest |arg Hd - arg Ha| in degrees */
    int within_tolerance;          /* -11 % <= deviation <= +12 % throughout */
} rq_iso_accuracy;
RQ_API void rq_iso_filter_accuracy(const rq_iso_filter *f, rq_iso_accuracy *acc);

/* Metrics of one weighted signal (ISO 2631-1 clause 6, clause 9). */
typedef struct rq_iso_metrics {
    unsigned long long samples; /* samples counted (after settling) */
    double duration_s;          /* T = samples / fs */
    double a_w;                 /* weighted r.m.s., 6.1 Eq. 1 */
    double mtvv;                /* max linear running r.m.s., window tau, 6.3.1 */
    double mtvv_exponential;    /* max exponential running r.m.s., 6.3.1 */
    double mtvv_time_s;         /* end of the window giving mtvv */
    double vdv;                 /* [int a^4 dt]^(1/4), 6.3.2 Eq. 5 */
    double msdv;                /* [int a^2 dt]^(1/2), 9.2 / Annex D (with Wf) */
    double peak;                /* max |a(t)| */
    double peak_time_s;
    double crest_factor;        /* peak / a_w (6.2.1); 0 when a_w = 0 */
    double mtvv_ratio;          /* mtvv / a_w (6.3.3); 0 when a_w = 0 */
    double vdv_ratio;           /* vdv / (a_w T^(1/4)) (6.3.3); 0 when a_w = 0 */
    int mtvv_trigger;           /* mtvv_ratio > 1.5 */
    int vdv_trigger;            /* vdv_ratio > 1.75 */
} rq_iso_metrics;

#define RQ_ISO_MTVV_RATIO_LIMIT 1.5
#define RQ_ISO_VDV_RATIO_LIMIT 1.75

typedef struct rq_iso_rater_opts {
    double tau_s;    /* running r.m.s. integration time (1 s) */
    double settle_s; /* filter output ignored for this long at the start (0) */
    int steady_start; /* start each filter in the steady state of the first
                       * sample, so a DC offset (gravity) gives no transient (1) */
} rq_iso_rater_opts;
RQ_API void rq_iso_rater_opts_default(rq_iso_rater_opts *o);

/* Streaming rater: n channels, each with its own weighting, constant memory
 * in the signal length (one tau-long ring buffer per channel). */
typedef struct rq_iso_rater rq_iso_rater;
/* w[nch] weightings; opts NULL for the defaults.  RQ_ERR_INPUT for nch == 0,
 * a bad fs, tau or settle time, or a weighting not representable at fs. */
RQ_API rq_status rq_iso_rater_new(size_t nch, const rq_weighting *w, double fs_hz,
                           const rq_iso_rater_opts *opts, rq_iso_rater **out);
RQ_API void rq_iso_rater_free(rq_iso_rater *r);
/* Feed nframes frames of nch interleaved samples (frame-major). */
RQ_API void rq_iso_rater_push(rq_iso_rater *r, const double *frames, size_t nframes);
/* Metrics so far of channel ch (zeros before any sample counted). */
RQ_API void rq_iso_rater_metrics(const rq_iso_rater *r, size_t ch, rq_iso_metrics *m);
/* The filter of channel ch (NULL for RQ_W_NONE), owned by the rater. */
RQ_API const rq_iso_filter *rq_iso_rater_filter(const rq_iso_rater *r, size_t ch);

/* Running r.m.s. history of an already weighted signal x[n] (6.3.1): linear
 * (exponential == 0, trailing window of tau, zero before the start) or
 * exponential (time constant tau).  The same recurrences as the rater. */
RQ_API rq_status rq_iso_running_rms(const double *x, size_t n, double fs_hz, double tau_s, int exponential,
                             double *out);

/* VDV estimated for an exposure of exposure_s from one measured over
 * measured_s: vdv (exposure/measured)^(1/4) (ISO 2631-1 6.3.2, repeated
 * exposure); 0 when either time is not positive. */
RQ_API double rq_iso_vdv_for_exposure(double vdv, double measured_s, double exposure_s);

/* ---- assessment: postures, k-factors, comfort, health, sickness ---- */
typedef enum rq_posture { RQ_POSTURE_SEATED, RQ_POSTURE_STANDING, RQ_POSTURE_RECUMBENT } rq_posture;
/* seat: the principal supporting surface (seat pan; the floor when standing;
 * under the pelvis when recumbent).  Seat rotation is axes rx ry rz at seat. */
typedef enum rq_location { RQ_LOC_SEAT, RQ_LOC_BACKREST, RQ_LOC_FEET, RQ_LOC_HEAD } rq_location;
typedef enum rq_purpose {
    RQ_PURPOSE_COMFORT, RQ_PURPOSE_HEALTH, RQ_PURPOSE_PERCEPTION, RQ_PURPOSE_SICKNESS
} rq_purpose;
/* Vehicle axes: z is vertical in every posture. */
typedef enum rq_axis { RQ_AXIS_X, RQ_AXIS_Y, RQ_AXIS_Z, RQ_AXIS_RX, RQ_AXIS_RY, RQ_AXIS_RZ, RQ_AXIS_COUNT } rq_axis;

RQ_API const char *rq_iso_posture_name(rq_posture p);
RQ_API const char *rq_iso_location_name(rq_location l);
RQ_API const char *rq_iso_purpose_name(rq_purpose p);
RQ_API const char *rq_iso_axis_name(rq_axis a);
/* Parse the names above ("seated", "seat", "comfort", "x", also "sickness"
 * and "motion-sickness"); 0 on success, -1 when unknown. */
RQ_API int rq_iso_posture_parse(const char *s, rq_posture *p);
RQ_API int rq_iso_location_parse(const char *s, rq_location *l);
RQ_API int rq_iso_purpose_parse(const char *s, rq_purpose *p);
RQ_API int rq_iso_axis_parse(const char *s, rq_axis *a);

/* Weighting and multiplying factor k for one axis (ISO 2631-1 7.2, 8.2, 8.3,
 * 9.2).  Returns RQ_OK, or RQ_ERR_INPUT when the standard gives no guidance
 * for that combination; *why (when not NULL) gets a static explanation in
 * either case (NULL when there is nothing to say).  k = 0 means the axis is
 * not part of that assessment (x, y for motion sickness). */
RQ_API rq_status rq_iso_axis_factor(rq_posture p, rq_location l, rq_purpose pu, rq_axis a, rq_weighting *w,
                             double *k, const char **why);

/* Comfort reactions of ISO 2631-1 Annex C.2.3 in the standard's wording.  The
 * ranges overlap; every class whose range holds a_v is reported, ranges
 * closed at both ends except "less than 0.315" and "greater than 2".  Writes
 * up to RQ_ISO_COMFORT_MAX labels (static strings), returns how many. */
#define RQ_ISO_COMFORT_MAX 6
RQ_API int rq_iso_comfort_classes(double a_v, const char **labels);
/* The k-th comfort reaction of Annex C.2.3 (k from 0, "not uncomfortable",
 * to RQ_ISO_COMFORT_MAX - 1): its a_v range in m/s^2 (lo = 0 for the
 * first, hi = INFINITY for the last; neighbouring ranges overlap, as in the
 * standard) and label (a static string); returns 0 for k out of range. */
RQ_API int rq_iso_comfort_band(int k, double *lo, double *hi, const char **label);

/* Health guidance caution zone (ISO 2631-1 Annex B).  Defaults: Eq. B.1
 * (a_w T^(1/2) constant) with 0.43 and 0.86 m/s^2 at 8 h and Eq. B.2
 * (VDV, a_w T^(1/4) constant) with 8.5 and 17 m/s^1.75, the bounds commonly
 * quoted from Figure B.1; configurable because the figure was not verified. */
typedef struct rq_iso_health_zone {
    double b1_lower, b1_upper; /* m/s^2 at ref_s */
    double b2_lower, b2_upper; /* m/s^1.75 */
    double ref_s;              /* 8 h */
} rq_iso_health_zone;
RQ_API void rq_iso_health_zone_default(rq_iso_health_zone *z);

typedef enum rq_health_position { RQ_HEALTH_BELOW, RQ_HEALTH_WITHIN, RQ_HEALTH_ABOVE } rq_health_position;
RQ_API const char *rq_iso_health_position_name(rq_health_position p); /* "below", "within", "above" */
typedef struct rq_iso_health {
    double exposure_s;
    double a_w;                      /* k a_w of the worst axis */
    double b1_lower, b1_upper;       /* zone at exposure_s by Eq. B.1 */
    rq_health_position b1;
    double vdv;                      /* k VDV of the worst axis at exposure_s */
    rq_health_position b2;
    int outside_range;               /* exposure outside 10 min - 24 h of Fig. B.1 */
} rq_iso_health;
/* a_w and vdv are the worst axis's k-weighted values. */
RQ_API rq_status rq_iso_health_assess(const rq_iso_health_zone *z, double a_w, double vdv, double exposure_s,
                               rq_iso_health *out);

/* Percentage of unadapted adults who may vomit, K_m MSDV_z (ISO 2631-1
 * Annex D, K_m = 1/3 for a mixed population of adults). */
#define RQ_ISO_KM (1.0 / 3.0)
RQ_API double rq_iso_sickness_percent(double msdv_z);
/* Median perception threshold: 0.015 m/s^2 peak, Wk (Annex C.3). */
#define RQ_ISO_PERCEPTION_PEAK 0.015

/* ---- harmonic form (for computed responses) ---- */
#define RQ_ISO_MAX_AXES 6
typedef struct rq_iso_harmonic_axis {
    rq_weighting weighting;
    double k;              /* multiplying factor for a_v and the vector metrics */
    const double *re, *im; /* unweighted peak amplitudes at the n frequencies */
} rq_iso_harmonic_axis;

typedef struct rq_iso_harmonic_metrics {
    double a_w, vdv, peak, crest_factor, mtvv, mtvv_exponential, mtvv_ratio, vdv_ratio;
    int mtvv_trigger, vdv_trigger;
} rq_iso_harmonic_metrics;

typedef struct rq_iso_harmonic_result {
    size_t naxes;
    rq_iso_harmonic_metrics axis[RQ_ISO_MAX_AXES]; /* weighted, k not applied */
    double a_v;            /* (sum k^2 a_w^2)^(1/2), Eq. 10 generalised */
    double vdv_total;      /* (sum (k VDV)^4)^(1/4) */
    double vdv_vector;     /* paper Eq. 11: [int |k a_w(t)|^4 dt]^(1/4) */
    double peak_vector;    /* max |k a_w(t)| */
    double crest_vector;   /* peak_vector / a_v */
    double exposure_s;
    int commensurate;      /* a common period exists (within 1e-9, <= 4096 harmonics) */
    double period_s;       /* that period (1/gcd of the frequencies); 0 when none */
    unsigned long harmonics; /* highest harmonic number of the fundamental */
    unsigned long samples_per_period;
    double window_s;       /* not commensurate: length of the window averaged */
} rq_iso_harmonic_result;

/* Rate a steady periodic response: a_w from the sum over harmonics
 * (exact), VDV, peak and crest factor from the synthesised time signal over
 * the common period (exact for VDV: the sampling rule is exact for
 * trigonometric polynomials of the degree of a^4; the peak is refined to
 * machine precision), MTVV in the steady state from the running-r.m.s.
 * operators applied to a^2 in closed form, tau_s the running r.m.s. time
 * (1 s in ISO 2631-1).  VDV is for exposure_s (> 0): (T <a^4>)^(1/4).
 * Keeps no state between calls.
 * Frequencies must be positive and finite (duplicates are
 * summed); at most RQ_ISO_MAX_AXES axes.  Not commensurate: averages over a
 * window of the exposure (at most 2^24 samples), result.commensurate = 0.
 * RQ_ERR_INPUT on bad arguments, RQ_ERR_NUMERIC when a result overflows
 * (amplitudes near the top of the double range), RQ_ERR_NOMEM. */
RQ_API rq_status rq_iso_rate_harmonic(size_t naxes, const rq_iso_harmonic_axis *axes, size_t nfreq,
                               const double *freq_hz, double exposure_s, double tau_s,
                               rq_iso_harmonic_result *out);

/* ---- rating measured data from CSV (compiler/iso_csv.c) ---- */
#define RQ_ISO_MAX_CHANNELS 6
#define RQ_ISO_MAX_WARNINGS 16
#define RQ_ISO_NAME_MAX 64
typedef struct rq_iso_rate_request {
    double fs_hz;             /* > 0, or 0: take it from the time column; given
                                 with a time column, the column must agree
                                 (1 %) unless ignore_time */
    const char *time_column;  /* NULL: "t", "time" or "time_s" */
    const char *axis_column[RQ_AXIS_COUNT]; /* column (name or 1-based number) per
                                               axis; all NULL: x, y, z, ax, ... */
    size_t noverrides;        /* weighting overrides: column or axis name */
    const char *override_column[RQ_ISO_MAX_CHANNELS];
    rq_weighting override_weighting[RQ_ISO_MAX_CHANNELS];
    rq_posture posture;
    rq_location location;
    rq_purpose purpose;
    double exposure_s;        /* 0: the measured duration */
    rq_iso_health_zone health;
    rq_iso_rater_opts rater;
    int allow_low_rate;       /* 1: a rate at which a digital weighting is outside
                                 the ISO 8041-1 tolerance is a warning, not an error */
    int ignore_time;          /* 1: with fs_hz given, a time column is not read */
    /* Called about every 2^16 rows with rows read and the fraction of the
     * file read (negative when unknown); NULL for none. */
    void (*progress)(void *ctx, unsigned long long rows, double fraction);
    void *progress_ctx;
    /* Applied in place to every block of nframes frames (nch interleaved
     * samples, channel ch on axis[ch]) before it is rated; NULL for none.
     * A floor record through a seat (issue 17) rates the seat surface this
     * way.  Returns nonzero to stop the rating (RQ_ERR_NUMERIC). */
    int (*filter)(void *ctx, double fs_hz, double *frames, size_t nframes, size_t nch, const rq_axis *axis);
    void *filter_ctx;
} rq_iso_rate_request;
RQ_API void rq_iso_rate_request_init(rq_iso_rate_request *r);

typedef struct rq_iso_channel_report {
    rq_axis axis;
    char column[RQ_ISO_NAME_MAX];
    rq_weighting weighting;
    int weighting_override;
    double k;
    rq_iso_metrics m;
    double vdv_exposure;      /* VDV scaled to the exposure */
    rq_iso_accuracy filter;   /* of the digital weighting (zeros for none) */
} rq_iso_channel_report;

typedef struct rq_iso_report {
    unsigned long long rows;
    double fs_hz;
    int fs_from_time;
    double duration_s;
    double exposure_s;
    rq_posture posture;
    rq_location location;
    rq_purpose purpose;
    size_t nchannels;
    rq_iso_channel_report ch[RQ_ISO_MAX_CHANNELS];
    double a_v;               /* point vibration total value (6.5, 8.2) */
    int ncomfort;             /* purpose comfort only; -1 otherwise */
    const char *comfort[RQ_ISO_COMFORT_MAX];
    int triggered;            /* some channel needs the additional methods */
    int has_health;
    rq_iso_health health;
    int has_sickness;         /* a z channel was given */
    double msdv_z, msdv_z_exposure, sickness_percent;
    int has_perception;
    double perception_peak;   /* k peak of the worst axis */
    int perceptible;
    int nwarnings;
    char warnings[RQ_ISO_MAX_WARNINGS][160];
} rq_iso_report;

/* Rate the CSV file at path ("-" for standard input): a header row, then one
 * row per sample.  Errors in the data are reported on s with their position
 * (line, column) and give RQ_ERR_INPUT; no value is ever taken as zero.
 * RQ_ERR_NUMERIC (reported on s) when the values are so large that a metric
 * overflows.  Streams: memory does not grow with the number of rows. */
RQ_API rq_status rq_iso_rate_csv(rq_session *s, const char *path, const rq_iso_rate_request *req,
                          rq_iso_report *rep);

/* ---- studies (compiler/study.c, plantc.c; runtime/couple.c, run.c) ---- */
/*
 * A study (kind: study) names a plant, its loads, a seat map and
 * configurations of devices; rideq couples every network to the plant on the
 * interface (paper Eq. 5) and rates each seat per ISO 2631-1 (docs/studies.md,
 * docs/theory.md).
 */
typedef struct rq_study rq_study;
typedef struct rq_results rq_results;

/* Load and elaborate a study with everything it refers to; errors on s. */
RQ_API rq_status rq_study_load(rq_session *s, const char *path, rq_study **out);
RQ_API void rq_study_free(rq_study *st);
RQ_API const char *rq_study_name(const rq_study *st);
RQ_API size_t rq_study_seat_count(const rq_study *st);
RQ_API const char *rq_study_seat_name(const rq_study *st, size_t seat);
RQ_API int rq_study_seat_is_crew(const rq_study *st, size_t seat);
RQ_API long rq_study_find_seat(const rq_study *st, const char *name);
RQ_API size_t rq_study_config_count(const rq_study *st);
RQ_API const char *rq_study_config_name(const rq_study *st, size_t conf);
RQ_API size_t rq_study_baseline(const rq_study *st);
RQ_API size_t rq_study_harmonic_count(const rq_study *st);
RQ_API double rq_study_harmonic_hz(const rq_study *st, size_t h);
/* evaluate: {overall: true} in the study file. */
RQ_API int rq_study_wants_overall(const rq_study *st);

/* Write a plant as a state space: OUT.mat (A B C D; MATLAB v5, or v7.3 when
 * v73) or OUT_A.mtx ... OUT_D.mtx (Matrix Market), and OUT.yaml, a plant
 * document that reads them back through the statespace route.  channels
 * (comma-separated, NULL for all) selects inputs and outputs.  Errors on s
 * (the plant) or in err (the export). */
RQ_API rq_status rq_plant_export(rq_session *s, const char *plant_path, const char *out_path, const char *channels, int v73,
                          char *err, size_t errlen);

/* Frequency responses of a plant or a study configuration (`rideq frf`):
 * a unit force at each plant input in drive[] ("all": every input).  Plant:
 * every output in its declared quantity.  Study: the acceleration at every
 * seat's rating point, "SEAT.x" ... "SEAT.z", with the devices of config
 * (NULL: the baseline) and every seat occupied, coupled as in rq_study_run.
 * Errors on s (input files) or in err. */
typedef struct rq_frf_table rq_frf_table;
RQ_API rq_status rq_model_frf(rq_session *s, const char *path, const char *config, size_t ndrive, const char *const *drive,
                       size_t nf, const double *f_hz, rq_frf_table **out, char *err, size_t errlen);
RQ_API size_t rq_frf_table_count(const rq_frf_table *t);
RQ_API size_t rq_frf_table_points(const rq_frf_table *t);
/* Entry i: arrays re, im of rq_frf_table_points values (borrowed). */
RQ_API void rq_frf_table_entry(const rq_frf_table *t, size_t i, const char **drive, const char **output,
                        const char **quantity, const double **re, const double **im);
RQ_API void rq_frf_table_free(rq_frf_table *t);
/* How a plant's responses were evaluated: "hessenberg" (a state space:
 * Hessenberg solves), "eigenvectors" (a state space in modal form: chosen
 * when it costs less for the number of frequencies and its eigenvector
 * matrix is well conditioned; RQ_FRF_PATH=hessenberg|eigenvectors in the
 * environment overrides the choice, the guard still applies), "modal" (a
 * modal plant), "dense" (second order, complex LU); NULL for a study. */
RQ_API const char *rq_frf_table_method(const rq_frf_table *t);
/* The `kind:` of a file (NULL after reporting errors on s). */
RQ_API const char *rq_document_kind(rq_session *s, const char *path);
/* 1 when the file's top-level mapping has key (0 also after errors on s). */
RQ_API int rq_document_has_key(rq_session *s, const char *path, const char *key);
/* Describe the document at path, of any kind, for `rideq info`: a plant's
 * form, states, inputs, outputs and ports; a network's ports, nodes,
 * params, outputs, states and modes; a seat map's seats; a loads file's
 * harmonics; a study's references, params, configurations with their
 * devices, and seats.  The document is loaded, validated and compiled as a
 * run would (errors on s, RQ_ERR_INPUT; nothing written).  Written to out
 * as text, or with json != 0 as one JSON document of the shape
 * schemas/info.schema.json.  RQ_ERR_NOMEM when out of memory. */
RQ_API rq_status rq_document_info(rq_session *s, const char *path, int json, FILE *out);

typedef struct rq_run_options {
    int monolithic;                 /* solve one monolithic system instead of the interface */
    int nthreads;                   /* 0: all cores */
    const unsigned char *occupied;  /* per seat 1/0; NULL: the study's evaluate.occupied, else
                                     * every seat occupied (crew always) */
    int keep_partial;               /* on a numerical failure of some configurations, still
                                     * return the others: RQ_ERR_NUMERIC with *out set and
                                     * rq_results_complete() == 0 (rq_results_write_partial) */
} rq_run_options;
RQ_API void rq_run_options_init(rq_run_options *o);

/* Evaluate every configuration.  RQ_ERR_NUMERIC with a message in err when
 * an interface system is singular (the message names the configuration and
 * frequency). */
RQ_API rq_status rq_study_run(const rq_study *st, const rq_run_options *o, rq_results **out, char *err, size_t errlen);
RQ_API void rq_results_free(rq_results *r);
/* 1 when every configuration was evaluated; 0 for a partial result (only
 * with keep_partial), whose failed configurations have no ratings. */
RQ_API int rq_results_complete(const rq_results *r);
/* The reason configuration conf failed, or NULL when it was evaluated. */
RQ_API const char *rq_results_failure(const rq_results *r, size_t conf);

typedef struct rq_seat_rating {
    int occupied;
    double a_w[3];        /* k-weighted r.m.s. per axis x, y, z (m/s^2) */
    double a_v;           /* point vibration total value (m/s^2) */
    int ncomfort;
    const char *comfort[6]; /* ISO 2631-1 C.2.3 classes a_v falls in */
    double vdv;           /* VDV of the vector magnitude for the exposure (m/s^1.75) */
    double vdv_rel;       /* vdv / baseline vdv, same seat and occupancy */
    double crest_factor;
} rq_seat_rating;
RQ_API void rq_results_seat(const rq_results *r, size_t conf, size_t seat, rq_seat_rating *out);
/* Complex peak acceleration at a seat's rating point (m/s^2), axis 0..2. */
RQ_API void rq_results_acc(const rq_results *r, size_t conf, size_t seat, size_t h, int axis, double *re, double *im);
/* Performance index (paper Eq. 16) of the occupancy used (with rating
 * rotor_speed: worst, the largest over the loads' rotor-speed band, and
 * rq_results_seat each seat at its worst speed; docs/studies.md). */
RQ_API double rq_results_pi(const rq_results *r, size_t conf);
/* Reciprocal condition estimate of the coupled system, smallest over harmonics. */
RQ_API double rq_results_rcond(const rq_results *r, size_t conf);

/* results.json and seats.csv in dir (created if needed), each written
 * atomically; RQ_ERR_IO with errno set on failure. */
RQ_API rq_status rq_results_write(const rq_results *r, const char *dir);
/* A partial result (rq_results_complete() == 0): only DIR/results.partial.json,
 * with "complete": false and the failures; the files of an earlier good run
 * are left as they are.  rq_results_write of a partial result does the same;
 * of a complete one it removes a stale results.partial.json. */
RQ_API rq_status rq_results_write_partial(const rq_results *r, const char *dir);
RQ_API void rq_results_print_table(const rq_results *r, FILE *out);
RQ_API void rq_results_print_json(const rq_results *r, FILE *out);

/* ---- floor-acceleration records (compiler/floorc.c, runtime/floor.c) ---- */
/*
 * A study whose `floor:` gives measured floor accelerations per seat (CSV,
 * x, y, z in m/s^2) instead of a plant and loads (docs/studies.md, "Floor-
 * acceleration records"): each seat and its occupant filter the record (an
 * exact first-order-hold discretisation of the network relative to its
 * floor), the seat surface is rated by the time-domain chain of `rideq iso
 * rate`, and the floor as measured beside it, per configuration (a
 * configuration may give its own seat map).  Streams: memory does not grow
 * with the records' length.
 */
typedef struct rq_floor_rating rq_floor_rating;
/* Load the study at path, read and rate every record; errors (positioned,
 * in the study or the records) on s. */
RQ_API rq_status rq_floor_study_run(rq_session *s, const char *path, rq_floor_rating **out);
RQ_API void rq_floor_rating_free(rq_floor_rating *r);
RQ_API void rq_floor_rating_print_table(const rq_floor_rating *r, FILE *out);
RQ_API void rq_floor_rating_print_json(const rq_floor_rating *r, FILE *out);
/* DIR/results.json (schemas/floor.output.schema.json), written atomically. */
RQ_API rq_status rq_floor_rating_write(const rq_floor_rating *r, const char *dir);

/* ---- batch (batch/batch.c, sweep.c, optimize.c; compiler/override.c) ---- */
/*
 * Sweeps, occupant populations and absorber tuning over a study
 * (docs/batch.md), sharded over many machines and merged (docs/cluster.md).
 * Every point is a full study evaluation in its own session; results are
 * kept per point under DIR/points/ by content hash, so a run that stops
 * resumes where it was and shards merge into the files one run writes.
 * Batch runs evaluate one point per thread; call rq_blas_set_threads(1)
 * first (the rideq command does), so that the BLAS does not oversubscribe
 * the cores and results do not depend on the core count.
 */

/* Override a parameter (or a numeric field) for the documents loaded next on
 * s.  path: study.P, loads.P, seatmap.P, plant.P (or a dotted field path
 * into those documents, e.g. plant.damping.modal), plant.network.P,
 * device.NAME.P (NAME may be a glob), occupant.P, seat.P, seat.SEAT.occupant.P,
 * seat.SEAT.seat.P.  RQ_ERR_INPUT for a malformed path (reported on s); a
 * path that names nothing is an error when the study loads. */
RQ_API rq_status rq_session_set_override(rq_session *s, const char *path, double value);
/* One command-line `--set PATH=VALUE` (rideq run): PATH as above, VALUE a
 * number or an expression over the params of the study at study_path (as
 * the file gives them) and the constants pi and g.  Errors are reported on s
 * with the argument as their position ("--set PATH=VALUE: error: ..."); a
 * path that names nothing is reported when the study loads.  *value (may be
 * NULL) gets the value.  RQ_ERR_INPUT, RQ_ERR_NOMEM. */
RQ_API rq_status rq_session_set_override_arg(rq_session *s, const char *study_path, const char *arg, double *value);
/* Report every override that no document took; returns how many. */
RQ_API int rq_session_check_overrides(rq_session *s);

typedef struct rq_batch rq_batch;

/* Load a study and elaborate its sweep:, population: and optimize:
 * sections (positioned errors on s).  *out is owned by the caller. */
RQ_API rq_status rq_batch_load(rq_session *s, const char *study_path, rq_batch **out);
RQ_API void rq_batch_free(rq_batch *b);
RQ_API int rq_batch_has_sweep(const rq_batch *b);      /* sweep: or population: */
RQ_API int rq_batch_has_optimize(const rq_batch *b);
RQ_API size_t rq_batch_point_count(const rq_batch *b);

typedef struct rq_batch_options {
    int nthreads;                   /* points evaluated at once; 0: all cores */
    unsigned shard_k, shard_n;      /* shard K of N (1-based): the points i with
                                       i % N == K - 1; N = 0: every point */
    /* Called after each point from one thread at a time (may be NULL). */
    void (*progress)(void *ctx, size_t done, size_t total);
    void *ctx;
    int no_report;                  /* 1: no report.html and plots/ (batch/sweep_report.c) */
} rq_batch_options;
RQ_API void rq_batch_options_init(rq_batch_options *o);

typedef struct rq_batch_report {
    size_t points;                  /* in the whole sweep */
    size_t selected;                /* in this shard */
    size_t computed, reused, failed;
    int complete;                   /* every point of the sweep is in dir */
    double seconds;
} rq_batch_report;

/* Evaluate the sweep (or population) into dir: points/HASH.json per point,
 * manifest.json, then sweep.csv and sweep.json (population.csv/.json for a
 * population) and, unless o->no_report, report.html with its figures in
 * plots/ (batch/sweep_report.c), over the points present.  Points already
 * in dir are not computed again.  RQ_ERR_IO / RQ_ERR_NOMEM with a message
 * in err; failed points are counted in rep->failed and do not stop the
 * others. */
RQ_API rq_status rq_sweep_run(const rq_batch *b, const char *dir, const rq_batch_options *o, rq_batch_report *rep,
                       char *err, size_t errlen);
/* Combine shard directories (same manifest) into out: the files a single
 * run writes, byte for byte, and their points.  RQ_ERR_INPUT when the
 * manifests differ. */
RQ_API rq_status rq_sweep_merge(size_t ndirs, const char *const *dirs, const char *out, rq_batch_report *rep, char *err,
                         size_t errlen);
/* The same with options: only o->no_report is read (o NULL: the report is
 * written, as by a single run). */
RQ_API rq_status rq_sweep_merge_with(size_t ndirs, const char *const *dirs, const char *out, const rq_batch_options *o,
                              rq_batch_report *rep, char *err, size_t errlen);

/* Evaluate many studies at once (`rideq batch`), jobs at a time (0: all
 * cores), each into outdir/NAME (NAME: the file name without .yaml): a study
 * with sweep: or population: runs it (one thread per study), any other
 * study writes results.json and seats.csv as `rideq run` does.  A study
 * that fails does not stop the others: status[i] gets its status and
 * message[i] (malloc'ed, free() it; NULL when ok) its diagnostics.  Returns
 * how many failed.  The outputs do not depend on jobs. */
RQ_API size_t rq_batch_run_studies(size_t n, const char *const *paths, const char *outdir, int jobs, rq_status *status,
                            char **message);

#define RQ_OPT_MAX_VARS 16
typedef struct rq_optimize_report {
    size_t nvar;
    double x[RQ_OPT_MAX_VARS];      /* the optimum */
    double f;                       /* objective there */
    int evaluations;                /* objective evaluations (each over every `over` point) */
    int points;                     /* study evaluations */
    const char *stop;               /* why NLopt stopped */
    double seconds;
} rq_optimize_report;
/* Minimise the optimize: objective over its variables with NLopt (BOBYQA
 * or COBYLA) and write dir/optimize.json, dir/optimize-history.csv and
 * (unless o->no_report) dir/report.html with its figures in plots/
 * (points are not cached: they are many and cheap).
 * RQ_ERR_NUMERIC when NLopt fails or the objective cannot be evaluated at
 * the start. */
RQ_API rq_status rq_optimize_run(const rq_batch *b, const char *dir, const rq_batch_options *o, rq_optimize_report *rep,
                          char *err, size_t errlen);

/* ---- overall rating (runtime/enumerate.c; docs/overall.md) ------------- */

typedef struct rq_overall rq_overall;

typedef enum rq_overall_method {
    RQ_OVERALL_AUTO,       /* exhaustive up to exhaustive_max passenger seats, else search */
    RQ_OVERALL_EXHAUSTIVE, /* every distribution (at most 40 passenger seats) */
    RQ_OVERALL_SEARCH      /* local search with restarts; not exhaustive */
} rq_overall_method;

typedef struct rq_overall_progress {
    const char *what;          /* "exhaustive" or "search" */
    double fraction;           /* of the work done, 0 … 1 */
    double distributions;      /* distributions evaluated so far */
    double elapsed_s;
} rq_overall_progress;

/* What an overall rating will cost, made before it starts
 * (runtime/enumerate_estimate.c; docs/overall.md): the work counted from
 * the cabin and priced by timing its parts on the prepared plan.  The
 * times depend on the machine; the method and the results do not. */
typedef struct rq_overall_estimate {
    rq_overall_method method;  /* chosen: EXHAUSTIVE or SEARCH, never AUTO */
    const char *reason;        /* why (static text): "auto" (by exhaustive_max) or "asked for" */
    size_t passengers;         /* N_s */
    size_t configurations;     /* rated */
    double distributions;      /* to evaluate, all configurations (search: expected) */
    double fresh_solves;       /* interface systems factored from scratch (search: expected) */
    double seconds;            /* expected wall clock on nthreads */
    double seconds_max;        /* search: every local search at its step cap; exhaustive: = seconds */
    double fresh_seconds;      /* measured: one fresh solve with every column */
    double part_seconds;       /* measured: one leaf (exhaustive) or one swap evaluation (search) */
    int nthreads;
} rq_overall_estimate;

typedef struct rq_overall_options {
    int nthreads;              /* 0: all cores; results do not depend on it */
    rq_overall_method method;
    size_t exhaustive_max;     /* AUTO: exhaustive up to this many passenger seats (30) */
    unsigned refactor_depth;   /* exhaustive: a fresh solve heads every block of
                                  2^refactor_depth distributions (14, 1 … 30) */
    unsigned restarts;         /* search: local searches per n_p and goal (16) */
    unsigned samples;          /* search: random distributions per n_p for mean/std (256) */
    unsigned long long seed;   /* search: random starts and samples */
    long conf;                 /* -1: every configuration; else only this one */
    /* Called about every 0.1 s from one thread at a time (may be NULL). */
    void (*progress)(void *ctx, const rq_overall_progress *p);
    /* Refuse (RQ_ERR_INPUT, the estimate in the message) a run whose
     * expected wall clock exceeds this many seconds (3600); 0: no limit. */
    double budget_s;
    /* Called once, from the calling thread, with the method chosen and its
     * estimate, before the work starts (or the run is refused) (may be NULL). */
    void (*chosen)(void *ctx, const rq_overall_estimate *e);
    /* Polled between blocks of work, from the worker threads at once (it
     * must be safe to call concurrently: read an atomic or a signal flag);
     * nonzero stops the run, which then returns RQ_OK with
     * rq_overall_interrupted() set (may be NULL). */
    int (*stop)(void *ctx);
    void *ctx;
    /* Tests: called for every distribution of an exhaustive run with the
     * passenger mask (bit i: i-th passenger seat in seat-map order) and its
     * PI, from several threads at once (may be NULL). */
    void (*visit)(void *ctx, size_t conf, unsigned long long mask, double pi);
} rq_overall_options;

RQ_API void rq_overall_options_init(rq_overall_options *o);

/* Rate every configuration (or o->conf) over the seating distributions.
 * *out owns the result (free with rq_overall_free).  RQ_ERR_NUMERIC with a
 * message in err when an interface system is singular for some distribution
 * (the message names the configuration, the frequency and the seats),
 * RQ_ERR_INPUT for an exhaustive run of more than 40 passenger seats or a
 * run whose estimate exceeds o->budget_s, RQ_ERR_NOMEM. */
RQ_API rq_status rq_overall_run(const rq_study *st, const rq_overall_options *o, rq_overall **out, char *err,
                         size_t errlen);
RQ_API void rq_overall_free(rq_overall *ov);

RQ_API int rq_overall_interrupted(const rq_overall *ov);
RQ_API int rq_overall_exhaustive(const rq_overall *ov);
RQ_API size_t rq_overall_passenger_count(const rq_overall *ov);  /* N_s */
RQ_API size_t rq_overall_crew_count(const rq_overall *ov);
RQ_API size_t rq_overall_config_count(const rq_overall *ov);     /* configurations rated */
/* Study index of the k-th configuration rated. */
RQ_API size_t rq_overall_config(const rq_overall *ov, size_t k);

typedef struct rq_overall_row {
    size_t n_p;
    unsigned long long distributions; /* evaluated (search: not necessarily distinct) */
    double total;                     /* C(N_s, n_p) */
    int exhaustive;                   /* min, max, mean, std over all of them */
    double pi_min, pi_max;            /* m/s^2 */
    double pi_mean, pi_std;           /* population std; search: over random samples */
    const unsigned char *seats_min;   /* per study seat: 1 seated (crew included) */
    const unsigned char *seats_max;
} rq_overall_row;
/* Row n_p (0 … N_s) of the k-th configuration rated. */
RQ_API void rq_overall_get_row(const rq_overall *ov, size_t k, size_t n_p, rq_overall_row *row);

typedef struct rq_overall_stats {
    double seconds;                   /* wall clock of the run */
    double distributions;             /* evaluated, all configurations */
    double ns_per_distribution;       /* (seconds - setup_seconds) / distributions */
    int nthreads;
    unsigned refactor_period;         /* exhaustive: distributions per fresh solve */
    unsigned long long fresh_solves;  /* interface systems factored from scratch */
    unsigned long long drift_checks;
    double max_drift;                 /* largest relative difference, updated vs fresh */
    double setup_seconds;             /* plant receptances and the plan */
} rq_overall_stats;
RQ_API void rq_overall_get_stats(const rq_overall *ov, rq_overall_stats *s);
/* The estimate made before the run (rq_overall_options.chosen). */
RQ_API void rq_overall_get_estimate(const rq_overall *ov, rq_overall_estimate *e);

/* Add the overall rating to a study's results: results.json gets the key
 * "overall", rq_results_write writes overall.csv too, the table prints the
 * per-n_p summary (runtime/emit.c).  Borrows ov: it must outlive r's use. */
RQ_API void rq_results_set_overall(rq_results *r, const rq_overall *ov);
/* Record the parameter overrides the run was loaded with (rideq run --set):
 * results.json gets "overrides": [{"path", "value"}], in this order.
 * Borrows paths and values: they must outlive r's use.  n = 0: none (the
 * key is left out). */
RQ_API void rq_results_set_overrides(rq_results *r, size_t n, const char *const *paths, const double *values);

/* ---- report (runtime/report.c) ---- */
/*
 * Pictures of a run for design reviews (docs/report.md): standalone SVG
 * figures in DIR/plots/ (weighting curves, frequency responses per seat,
 * VDV_rel and comfort per seat, and with the overall rating PI against the
 * number of passengers and seat maps) and DIR/report.html, which inlines
 * them with the tables and a model summary and needs no network and no
 * other file.
 */
struct rq_overall;
typedef struct rq_report_options {
    const struct rq_overall *overall; /* the overall rating (rq_overall_run) for the PI and
                                         seat-map figures; NULL: the one attached to the
                                         results (rq_results_set_overall), if any */
    size_t frf_points;                /* log-spaced frequencies of the responses (0: 400) */
    double frf_from_hz, frf_to_hz;    /* their range (0: whole decades around the harmonics) */
    int nthreads;                     /* plant response threads (0: all cores) */
} rq_report_options;
RQ_API void rq_report_options_init(rq_report_options *o);
/* Write the figures and report.html into dir (created if needed), each file
 * atomically.  Borrows r and o->overall (o may be NULL: defaults).  A
 * frequency response that cannot be computed (a grid frequency on an
 * undamped pole) is not an error: those figures are left out and the
 * report's warnings say why.  RQ_ERR_IO (errno set) when a file cannot be
 * written, RQ_ERR_NOMEM; the message is in err.  Its frequency responses
 * run on threads of their own: a single-threaded BLAS (rq_blas_set_threads)
 * keeps them fast. */
RQ_API rq_status rq_report_write(const rq_results *r, const rq_report_options *o, const char *dir, char *err,
                          size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
