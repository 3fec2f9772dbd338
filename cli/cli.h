/*
 * cli.h — shared pieces of the rideq command-line tool.
 *
 * Each subcommand is one function taking its own argv (argv[0] is the
 * subcommand name) and returning the process exit status: 0 ok, 1 a run that
 * could not produce trustworthy numbers, 2 bad input or usage.  Commands use
 * only the public header rideq.h plus these helpers.
 */
#ifndef RQ_CLI_H
#define RQ_CLI_H

#include <stddef.h>

#include "rideq.h"

int rq_cmd_check(int argc, char **argv);
int rq_cmd_info(int argc, char **argv);     /* cmd_info.c */
int rq_cmd_compile(int argc, char **argv);
int rq_cmd_frf(int argc, char **argv);
int rq_cmd_iso(int argc, char **argv);
int rq_cmd_run(int argc, char **argv);
int rq_cmd_export(int argc, char **argv);
int rq_cmd_sweep(int argc, char **argv);    /* cmd_sweep.c */
int rq_cmd_optimize(int argc, char **argv); /* cmd_sweep.c */
int rq_cmd_merge(int argc, char **argv);    /* cmd_merge.c */
int rq_cmd_batch(int argc, char **argv);    /* cmd_sweep.c */

/* Print "rideq: message" and the usage line to stderr; returns 2. */
int rq_cli_usage_error(const char *usage, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* ---- options (opt.c): GNU getopt_long's conventions ----------------------
 * A command lists its options in a table ended by {0}; rq_cli_next returns
 * the key of the next option (its value, if any, in p->arg), RQ_CLI_OPERAND
 * for an operand (in p->arg), RQ_CLI_END after the last argument, or
 * RQ_CLI_ERROR once it has printed a message (unknown option with a "did you
 * mean", ambiguous prefix, missing or unwanted value) and the usage: the
 * command then returns 2.  Keys: a character for an option that also has
 * the short form -c, else a number from RQ_CLI_KEY up; several names with
 * one key are aliases. */
enum { RQ_CLI_NOARG = 0, RQ_CLI_ARG = 1, RQ_CLI_OPTARG = 2 /* only as --name=VALUE */ };
enum { RQ_CLI_END = -1, RQ_CLI_ERROR = -2, RQ_CLI_OPERAND = 0, RQ_CLI_KEY = 256 };
/* keys every command shares */
enum { RQ_CLI_K_LIMIT = 200, RQ_CLI_K_MAX_ERRORS, RQ_CLI_K_SET, RQ_CLI_K_JSON, RQ_CLI_K_JOBS_LONG };
typedef struct rq_cli_opt {
    const char *name; /* long name without "--" (NULL: short only) */
    int key;
    int arg;          /* RQ_CLI_NOARG, RQ_CLI_ARG, RQ_CLI_OPTARG */
} rq_cli_opt;
#define RQ_CLI_OPT_HELP {"help", 'h', RQ_CLI_NOARG}
#define RQ_CLI_OPT_LIMITS {"limit", RQ_CLI_K_LIMIT, RQ_CLI_ARG}, {"max-errors", RQ_CLI_K_MAX_ERRORS, RQ_CLI_ARG}
/* --jobs N (-j N) and its alias --threads N: one name for parallelism */
#define RQ_CLI_OPT_JOBS {"jobs", 'j', RQ_CLI_ARG}, {"threads", 'j', RQ_CLI_ARG}
typedef struct rq_cli_parser {
    int argc;
    char **argv;           /* argv[0]: the command's name, for messages */
    int i;                 /* next argument */
    const rq_cli_opt *opts;
    const char *usage;
    const char *arg;       /* the value of the option, or the operand */
    const char *name;      /* the long name of the option returned */
    char spelled[72];      /* "--name" or "-c", for messages */
    const char *cluster;   /* the rest of a bundle of short flags */
    int operands_only;     /* after "--" */
    char who[48];          /* "rideq CMD", the start of messages */
} rq_cli_parser;
void rq_cli_parser_init(rq_cli_parser *p, int argc, char **argv, const rq_cli_opt *opts, const char *usage);
int rq_cli_next(rq_cli_parser *p);
int rq_cli_short(rq_cli_parser *p, const char *cluster); /* internal to rq_cli_next */
/* A value that is not one of cands: "rideq CMD: WHAT 'VALUE' (one of A,
 * B)" and "did you mean 'B'?" when one is near; returns 2. */
int rq_cli_bad_value(const rq_cli_parser *p, const char *what, const char *value, const char *const *cands,
                     size_t ncands);
/* Every command's help has these sections, in this order. */
typedef struct rq_cli_help {
    const char *usage;
    const char *description; /* what the command does, in paragraphs */
    const char *options;     /* "  --x  ...\n" lines */
    int limits;              /* 1: the input limits (rq_cli_limits_help) too */
    const char *exit_status; /* NULL: rq_cli_exit_status_help */
    const char *examples;    /* "  rideq ...\n" lines */
} rq_cli_help;
void rq_cli_print_help(const rq_cli_help *h);
extern const char rq_cli_exit_status_help[];
/* A --jobs value: a whole number 0 (all cores) to 1024; -1 after a usage
 * error. */
int rq_cli_jobs(const rq_cli_parser *p, const char *v);

/* Parse a finite double / a comma-separated list of finite doubles.
 * Return 0 on success, -1 (nothing printed) on failure.  The list is
 * malloc'ed; the caller frees it with free(). */
int rq_cli_parse_double(const char *text, double *out);
int rq_cli_parse_list(const char *text, double **out, size_t *n);
/* Frequencies from --freq or --from/--to/--points [--log] (the three all
 * given); -1 with a message in err that names the value and what is wrong
 * with it ("--freq item 2 'x' is not a number"). */
int rq_cli_freq_grid(const char *list, const char *from, const char *to, const char *points,
                     int log, double **out, size_t *n, char *err, size_t errlen);
/* Input limits given on the command line (--max-errors N, --limit NAME=N
 * with NAME one of file-bytes, depth, nodes, alias-nodes, expr-depth,
 * string-bytes). */
typedef struct rq_cli_limits {
    int max_errors;
    long long value[RQ_LIMIT_COUNT]; /* 0: keep the default */
} rq_cli_limits;
extern const char rq_cli_limits_help[];
void rq_cli_limits_init(rq_cli_limits *l);
/* If key is a limit option (RQ_CLI_OPT_LIMITS), apply its value: 1; not
 * one: 0; a bad value: -1 (message and usage printed). */
int rq_cli_limits_option(rq_cli_limits *l, int key, const char *value, const char *usage);
void rq_cli_limits_apply(const rq_cli_limits *l, rq_session *s);

/* Use colour on stderr (a terminal and NO_COLOR unset). */
int rq_cli_color(void);
/* The note ("note: raise it with --limit NAME=N\n") that says which flag
 * changes the setting a diagnostic names (rq_diagnostic.setting), or "". */
void rq_cli_flag_note(const char *setting, char *out, size_t size);
/* Print diagnostics of s to stderr and return the exit status for it. */
int rq_cli_finish(rq_session *s);

/* Before writing: refuse (message on stderr, returns 2) an output path
 * that is empty, the filesystem root, or a file s has read (rq_output_check
 * over rq_session_file); 0 when it may be written. */
int rq_cli_check_output(const rq_session *s, const char *path);
/* The same for an output directory and each name command ("run", "sweep",
 * "optimize") writes there (rq_outdir_check). */
int rq_cli_check_outdir(const rq_session *s, const char *dir, const char *command);

#endif
