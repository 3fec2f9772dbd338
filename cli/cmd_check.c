/*
 * cmd_check.c — `rideq check FILE...`: load, validate and resolve each file;
 * print diagnostics, nothing when clean.  A study with batch sections
 * (sweep:, population:, optimize:) is then loaded as `sweep` and `optimize`
 * load it (rq_batch_load), so that check passes exactly what they accept:
 * steps, grid sizes and sample counts included.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
    "usage: rideq check [--max-errors N] [--limit NAME=N]... FILE...";

/* The batch validation of a clean study that has batch sections, in a
 * session of its own: it loads the study again, so only its errors are
 * printed (the warnings were the check's).  Returns 2 on an error, else 0;
 * silent on a study that has no batch sections or passes. */
static int check_batch(rq_session *s, const rq_cli_limits *lim, const char *path)
{
    const char *kind = rq_document_kind(s, path);
    if (!kind || strcmp(kind, "study") != 0) return 0;
    if (!rq_document_has_key(s, path, "sweep") && !rq_document_has_key(s, path, "population") &&
        !rq_document_has_key(s, path, "optimize"))
        return 0;
    rq_session *bs = rq_session_new();
    if (!bs) {
        fprintf(stderr, "rideq: out of memory\n");
        return 2;
    }
    rq_cli_limits_apply(lim, bs);
    rq_batch *b = NULL;
    int status = 0;
    if (rq_batch_load(bs, path, &b) == RQ_OK) rq_batch_free(b);
    else status = 2;
    int color = rq_cli_color();
    for (size_t i = 0; i < rq_session_diagnostic_count(bs); i++) {
        rq_diagnostic d;
        if (rq_session_diagnostic(bs, i, &d) != 0 || d.severity != RQ_SEV_ERROR) continue;
        size_t n = rq_session_diagnostic_render(bs, i, NULL, 0, color);
        char *text = malloc(n + 1);
        if (!text) {
            fprintf(stderr, "rideq: out of memory\n");
            break;
        }
        rq_session_diagnostic_render(bs, i, text, n + 1, color);
        fputs(text, stderr);
        free(text);
    }
    if (status && rq_session_error_count(bs) == 0) fprintf(stderr, "rideq: %s\n", rq_session_errmsg(bs));
    rq_session_free(bs);
    return status;
}

int rq_cmd_check(int argc, char **argv)
{
    int nfiles = 0;
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    for (int i = 1; i < argc; i++) {
        if (rq_cli_is_help(argv[i])) {
            printf("%s\n\nValidate each FILE against its kind's schema and resolve params,\n"
                   "expressions and `use:` includes (and, for networks, elaborate them).\n"
                   "Prints diagnostics to stderr and nothing when every file is clean.\n"
                   "Exit status 0 when clean (warnings allowed), 2 on any error.\n\n%s",
                   usage, rq_cli_limits_help);
            return 0;
        }
        int used = rq_cli_limits_option(&lim, argc, argv, &i, usage);
        if (used < 0) return 2;
        if (used) continue;
        if (argv[i][0] == '-' && argv[i][1] != '\0')
            return rq_cli_usage_error(usage, "unknown option '%s'", argv[i]);
        argv[nfiles++ + 1] = argv[i]; /* compact the file list in place */
    }
    if (nfiles == 0) return rq_cli_usage_error(usage, "check needs at least one FILE");
    int status = 0;
    for (int i = 1; i <= nfiles; i++) {
        rq_session *s = rq_session_new();
        if (!s) {
            fprintf(stderr, "rideq: out of memory\n");
            return 2;
        }
        rq_cli_limits_apply(&lim, s);
        int clean = rq_check_file(s, argv[i]) == RQ_OK;
        int st = rq_cli_finish(s);
        if (clean && st == 0) st = check_batch(s, &lim, argv[i]);
        if (st > status) status = st;
        rq_session_free(s);
    }
    return status;
}
