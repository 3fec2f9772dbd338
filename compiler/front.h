/*
 * front.h — internal interface of the rideq front end (not installed).
 *
 * The front end turns YAML files into checked, resolved documents:
 *   load.c      libyaml events -> syntax tree (rq_node) with file:line:col
 *   diag.c      diagnostics: accumulate, render GCC-style with a caret
 *   validate.c  syntax tree against the embedded JSON Schemas (schemas/)
 *   resolve.c   params, expressions, `use:` includes -> rq_doc
 *   session.c   the compilation context that owns all of the above
 * Everything allocated here lives in the session's arena and is freed with
 * the session, so callers never free syntax-tree or diagnostic memory.
 */
#ifndef RQ_FRONT_H
#define RQ_FRONT_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include "rideq.h"
#include "mem.h"

/* ---- positions ------------------------------------------------------- */

/* A 1-based source position; file is the path as the user gave it. */
typedef struct rq_pos {
    const char *file;
    int line, col;
} rq_pos;

/* A source range [start, end); end may equal start for a point. */
typedef struct rq_span {
    rq_pos start, end;
} rq_span;

extern const rq_span rq_nospan; /* file == NULL: a diagnostic without position */

/* ---- diagnostics (diag.c) --------------------------------------------- */

/* rq_severity is public (rideq.h): rq_diagnostic carries it. */
#define RQ_DIAG_MAX_NOTES 4

typedef struct rq_diag {
    rq_severity severity;
    const char *code;      /* short stable id, e.g. "unknown-key" */
    rq_span span;
    rq_span ctx;           /* optional context ("while reading ...") */
    const char *ctx_msg;   /* NULL when no context */
    const char *msg;
    const char *notes[RQ_DIAG_MAX_NOTES];
    int nnotes;
    const char *setting;   /* the limit or setting the message names (static), or NULL */
} rq_diag;

/* Report an error/warning at span; printf-style message, lower case, no
 * trailing period.  Returns the diagnostic (NULL once the cap is reached or
 * on out-of-memory) so that notes can be attached. */
rq_diag *rq_error(rq_session *s, rq_span span, const char *code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
rq_diag *rq_warning(rq_session *s, rq_span span, const char *code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
rq_diag *rq_verror(rq_session *s, rq_severity sev, rq_span span, const char *code,
                   const char *fmt, va_list ap) __attribute__((format(printf, 5, 0)));
/* Attach a note / a context span to d (no-op when d is NULL). */
void rq_diag_note(rq_session *s, rq_diag *d, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void rq_diag_context(rq_session *s, rq_diag *d, rq_span ctx, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* Say which limit (rq_limit_name) or request setting ("fs_hz") d is about,
 * so that a front end can add how to change it (the CLI: its flag); the
 * message itself names the limit or setting, never a flag.  setting must be
 * a static string.  No-op when d is NULL. */
void rq_diag_setting(rq_diag *d, const char *setting);
void rq_diag_limit(rq_diag *d, rq_limit which);
/* Add "did you mean 'x'?" when a candidate is close to word (edit distance). */
void rq_diag_suggest(rq_session *s, rq_diag *d, const char *word,
                     const char *const *cands, size_t ncands);
/* Closest candidate to word, or NULL when none is close enough. */
/* A note "did you mean 'dir/name'?" on d when path names no file and its
 * directory holds a near name (rq_suggest_file); nothing otherwise. */
void rq_diag_suggest_file(rq_session *s, rq_diag *d, const char *path);

/* ---- syntax tree (load.c) ---------------------------------------------- */

typedef enum {
    RQ_NULL, RQ_BOOL, RQ_INT, RQ_FLOAT, RQ_STR, RQ_MAP, RQ_SEQ
} rq_type;

typedef struct rq_node rq_node;
typedef struct rq_pair {
    rq_node *key; /* always a scalar (RQ_STR after typing unless numeric) */
    rq_node *val;
} rq_pair;

/* One YAML node, typed by the YAML 1.2 core schema.  Quoted and block
 * scalars are always strings.  RQ_FLOAT/RQ_INT carry the value in num (and
 * ival for integers that fit); non-finite floats (.inf, .nan) are RQ_FLOAT
 * with finite == 0 so that callers needing a finite number can refuse them. */
struct rq_node {
    rq_type type;
    rq_span span;
    const char *text; /* scalar text after YAML unescaping (NUL-terminated) */
    size_t len;       /* bytes in text (strings may hold NUL) */
    int quoted;       /* scalar was quoted or a block scalar */
    int finite;       /* for RQ_FLOAT/RQ_INT: value is finite */
    int boolean;      /* RQ_BOOL */
    long long ival;   /* RQ_INT (when it fits) */
    double num;       /* RQ_INT, RQ_FLOAT */
    size_t n;         /* items in a sequence / pairs in a mapping */
    rq_node **items;  /* RQ_SEQ */
    rq_pair *pairs;   /* RQ_MAP, in source order */
};

/* Load one YAML file (or an in-memory buffer named `name`) into a tree.
 * Exactly one document is accepted.  Returns NULL after reporting errors. */
rq_node *rq_load_file(rq_session *s, const char *path);
rq_node *rq_load_buffer(rq_session *s, const char *name, const char *text, size_t len);

/* Mapping lookup; NULL when absent or when map is not a mapping. */
rq_node *rq_map_get(const rq_node *map, const char *key);
const rq_pair *rq_map_pair(const rq_node *map, const char *key);
/* "a mapping", "a sequence", "a string", "a number", ... for messages. */
const char *rq_type_phrase(const rq_node *n);
/* 1 when n is a string scalar equal to str. */
int rq_node_is(const rq_node *n, const char *str);

/* ---- schemas (validate.c) ---------------------------------------------- */

/* Validate node against the embedded schema `file` (e.g.
 * "network.schema.json"), optionally at a JSON pointer fragment ("#/$defs/x").
 * Reports positioned errors; returns the number of errors found. */
int rq_validate(rq_session *s, const rq_node *node, const char *schema_ref);

/* ---- params, expressions, documents (resolve.c) ------------------------- */

typedef struct rq_scope rq_scope;

/* A loaded, validated document with its parameter scope.  root is the
 * mapping that holds the body: for a file that says `use: other.yaml`, it is
 * other.yaml's root, and scope holds other.yaml's params with this file's
 * overrides applied.  path is the file whose body root belongs to. */
typedef struct rq_doc {
    const char *path;
    const char *kind;
    const char *name;   /* `name:` or the file's base name */
    const rq_node *root;
    rq_scope *scope;
} rq_doc;

/* Load, validate and resolve a document.  expect_kind (NULL for any) is
 * checked against `kind:`.  overrides (a mapping or NULL) replaces params of
 * the loaded file; its expressions are evaluated in caller (NULL: constants
 * only).  from is the span of the reference, for include-cycle messages.
 * Relative paths are resolved against the directory of from.start.file when
 * given.  Returns NULL after reporting errors. */
rq_doc *rq_doc_load(rq_session *s, const char *path, const char *expect_kind,
                    const rq_node *overrides, rq_scope *caller, rq_span from);

/* A scope from a `params:` mapping (NULL: empty); expressions are evaluated
 * in the scope itself.  owner names the file for messages. */
rq_scope *rq_scope_from_map(rq_session *s, const rq_node *params, const char *owner);

/* Evaluate a numeric field: a number, or an expression string over scope's
 * params and the constants pi and g.  Reports a positioned error and returns
 * -1 on failure (unknown name, cycle, division by zero, non-finite result). */
int rq_eval(rq_session *s, rq_scope *scope, const rq_node *n, double *out);
/* Evaluate a free-standing expression text (e.g. from the command line). */
int rq_eval_text(rq_session *s, rq_scope *scope, const char *text, rq_span span, double *out);
/* Value of a parameter by name (evaluating it if needed); -1 when unknown. */
int rq_scope_get(rq_session *s, rq_scope *scope, const char *name, double *out);
/* Warn about params never used by an expression or a lookup. */
void rq_scope_warn_unused(rq_session *s, rq_scope *scope);
/* Evaluate every param once (so errors in unused params surface). */
int rq_scope_eval_all(rq_session *s, rq_scope *scope);

/* Path of `rel` relative to the directory of `base` (arena string). */
const char *rq_path_join(rq_session *s, const char *base, const char *rel);

/* ---- parameter overrides (override.c; docs/batch.md) ---------------------- */

/* Replace param `name` of sc by value (a number node owned by the arena);
 * -1 when sc has no such param.  names[] gets up to max param names (for
 * "did you mean"); returns how many. */
int rq_scope_set(rq_scope *sc, const char *name, const rq_node *value);
size_t rq_scope_names(const rq_scope *sc, const char **names, size_t max);
/* Exchange param name's value node and the scope it is evaluated in (NULL:
 * sc) with *value and *vscope, which get the previous ones; every param of
 * sc is evaluated afresh afterwards (the loads at each rotor speed of a
 * band, compiler/study.c).  -1 when sc has no such param. */
int rq_scope_exchange(rq_scope *sc, const char *name, const rq_node **value, rq_scope **vscope);

/* Add an override PATH=value to s (see docs/batch.md for the paths); origin
 * is where it was asked for (a sweep entry; rq_nospan from the command
 * line).  probe != 0 changes nothing but records the value the document
 * has, for rq_override_probed.  Returns an id >= 0, or -1 after reporting a
 * malformed path. */
long rq_override_add(rq_session *s, const char *path, double value, rq_span origin, int probe);
/* Probed value of override id; -1 when it was never applied. */
int rq_override_probed(const rq_session *s, long id, double *out);
/* The overrides of s that change a value (not probes: the command line's
 * --set), in the order they were added: up to max paths (borrowed from s)
 * and values; returns how many there are.  A batch carries them to the
 * sessions of its points (batch/batch.c). */
size_t rq_override_list(const rq_session *s, const char **paths, double *values, size_t max);
/* The hook rq_doc_load calls on every document it returns: applies the
 * overrides aimed at documents loaded from `from` (rq_nospan: the top-level
 * file).  Returns the number of errors reported. */
int rq_override_apply(rq_session *s, rq_doc *doc, rq_span from);

/* ---- per-kind checks ----------------------------------------------------- */

/* Deeper checks `rideq check` runs after a document of that kind resolved
 * (elaboration: undeclared nodes, floating parts, ...).  Each returns the
 * number of errors it reported.  Implemented by the kind's own module. */
int rq_kind_check_network(rq_session *s, const rq_doc *doc);
/* plant and study documents (study.c); loads and seat maps are checked
 * against a plant only inside a study. */
int rq_kind_check_study(rq_session *s, const rq_doc *doc);

/* ---- session (session.c) ---------------------------------------------- */

/* Defaults for rq_session limits; documented in docs/robustness.md. */
#define RQ_DEFAULT_MAX_FILE_BYTES   (64LL << 20)
#define RQ_DEFAULT_MAX_DEPTH        64
#define RQ_DEFAULT_MAX_NODES        2000000LL
#define RQ_DEFAULT_MAX_ALIAS_NODES  100000LL
#define RQ_DEFAULT_MAX_EXPR_DEPTH   100
#define RQ_DEFAULT_MAX_STRING       65536LL
#define RQ_DEFAULT_MAX_ELEMENTS     200000LL
#define RQ_DEFAULT_MAX_DOFS         2048LL
#define RQ_DEFAULT_MAX_STATES       20000LL
#define RQ_DEFAULT_MAX_CSV_ROWS     1000000000LL
#define RQ_DEFAULT_MAX_CSV_COLS     4096LL
#define RQ_DEFAULT_MAX_INCLUDE      32
#define RQ_DEFAULT_MAX_ERRORS       20

typedef struct rq_source {
    const char *path;
    const char *text;
    size_t len;
    struct rq_source *next;
} rq_source;
/* Note a data file (a matrix file) the session read; its bytes enter the
 * content hash of sweeps (batch/batch.c), so that a changed file is not
 * served from an earlier run. */
void rq_data_file_add(rq_session *s, const char *path);

struct rq_session {
    rq_arena *arena;
    rq_diag **diags;
    int ndiags, capdiags;
    int nerrors, nwarnings;
    int max_errors;
    int dropped;          /* diagnostics dropped past the cap */
    int oom;              /* sticky out-of-memory flag */
    long long limit[RQ_LIMIT_COUNT];
    rq_source *sources;
    rq_source *data; /* data files read (matrices): path only, for the batch content hash */
    const char *include_stack[RQ_DEFAULT_MAX_INCLUDE + 1]; /* canonical paths */
    const char *include_path[RQ_DEFAULT_MAX_INCLUDE + 1];  /* as shown to the user */
    rq_span include_from[RQ_DEFAULT_MAX_INCLUDE + 1];
    int include_depth;
    void *schema_cache;   /* validate.c: parsed schema files */
    struct rq_ovr_table *ovr; /* batch.c: parameter overrides (NULL: none) */
    /* rq_session_status / rq_session_errmsg (session.c) */
    rq_status status;     /* of the last failing call recorded by rq_session_fail */
    char *failmsg;        /* its own message (malloc'ed), NULL: see the diagnostics */
    int fail_nerrors;     /* nerrors when it was recorded */
    int cleared_nerrors;  /* nerrors at the last rq_session_clear_diagnostics */
    struct line_cache *lines; /* diag.c: line starts of sources being rendered */
};

/* Record that a public call on s failed with status st and, when msg is
 * not NULL or empty, with that message of its own (copied); a call whose
 * errors are diagnostics on s passes NULL.  Returns st, so that a call can
 * end with `return rq_session_fail(s, rc, err);`; st == RQ_OK records
 * nothing. */
rq_status rq_session_fail(rq_session *s, rq_status st, const char *msg);
/* Free what diag.c keeps for rendering (the line cache); rq_session_free. */
void rq_diag_cache_free(rq_session *s);

/* Arena helpers bound to the session; they set s->oom on failure. */
void *rq_salloc(rq_session *s, size_t n);
char *rq_sstrdup(rq_session *s, const char *str);
char *rq_sstrndup(rq_session *s, const char *str, size_t n);
char *rq_sprintf(rq_session *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Remember a file's text for caret rendering (text owned by the arena). */
void rq_source_add(rq_session *s, const char *path, const char *text, size_t len);
const rq_source *rq_source_find(const rq_session *s, const char *path);

#endif
