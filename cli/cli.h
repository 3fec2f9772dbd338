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
int rq_cmd_compile(int argc, char **argv);
int rq_cmd_frf(int argc, char **argv);
int rq_cmd_iso(int argc, char **argv);
int rq_cmd_run(int argc, char **argv);
int rq_cmd_export(int argc, char **argv);
int rq_cmd_sweep(int argc, char **argv);    /* cmd_sweep.c */
int rq_cmd_optimize(int argc, char **argv); /* cmd_sweep.c */
int rq_cmd_merge(int argc, char **argv);    /* cmd_merge.c */
int rq_cmd_batch(int argc, char **argv);    /* cmd_sweep.c */

/* Print "rideq CMD: message" and the usage line to stderr; returns 2. */
int rq_cli_usage_error(const char *usage, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* 1 when arg equals opt, or (for "--opt=value" forms) starts with "opt=". */
int rq_cli_is_help(const char *arg);
/* Fetch the value of option argv[*i] ("--x V" or "--x=V"); NULL and a usage
 * error printed when missing. */
const char *rq_cli_optval(int argc, char **argv, int *i, const char *opt, const char *usage);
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
/* If argv[*i] is a limit option, consume it: 1; not one: 0; bad: -1 (usage
 * error printed). */
int rq_cli_limits_option(rq_cli_limits *l, int argc, char **argv, int *i, const char *usage);
void rq_cli_limits_apply(const rq_cli_limits *l, rq_session *s);

/* Use colour on stderr (a terminal and NO_COLOR unset). */
int rq_cli_color(void);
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
