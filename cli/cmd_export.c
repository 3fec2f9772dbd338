/*
 * cmd_export.c — `rideq export PLANT -o OUT.mat|OUT.mtx`: a plant as a
 * state space (A, B, C, D) plus OUT.mat.yaml (OUT.mtx.yaml), a plant file
 * that reads it back, named after the whole output so that it is never the
 * input plant file (the library refuses an output that is a file it read).
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] = "usage: rideq export PLANT -o OUT.mat|OUT.mtx [--channels A,B,...] [--v73] [--limit NAME=N]...";

int rq_cmd_export(int argc, char **argv)
{
    const char *file = NULL, *out = NULL, *channels = NULL;
    int v73 = 0;
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int used = rq_cli_limits_option(&lim, argc, argv, &i, usage);
        if (used < 0) return 2;
        if (used) continue;
        if (rq_cli_is_help(a)) {
            printf("%s\n\nWrite PLANT (kind: plant) as a state space x' = A x + B f, y = C x + D f:\n"
                   "OUT.mat (MATLAB v5; --v73 for v7.3) or OUT_A.mtx ... OUT_D.mtx (Matrix\n"
                   "Market, 17 significant digits), and OUT.mat.yaml (OUT.mtx.yaml), a plant\n"
                   "document with the channel names that reads the matrices back (source:\n"
                   "statespace).  An output that is a file the plant was read from is refused.\n"
                   "A structural plant M q'' + C q' + K q = f becomes x = [q; q'] with\n"
                   "displacement outputs.  --channels keeps only the listed channels.\n\n%s",
                   usage, rq_cli_limits_help);
            return 0;
        }
        if (!strcmp(a, "-o") || !strncmp(a, "-o=", 3)) {
            if (!(out = rq_cli_optval(argc, argv, &i, "-o", usage))) return 2;
        } else if (!strncmp(a, "--channels", 10) && (a[10] == 0 || a[10] == '=')) {
            if (!(channels = rq_cli_optval(argc, argv, &i, "--channels", usage))) return 2;
        } else if (!strcmp(a, "--v73")) {
            v73 = 1;
        } else if (a[0] == '-' && a[1]) {
            return rq_cli_usage_error(usage, "unknown option '%s'", a);
        } else if (file) {
            return rq_cli_usage_error(usage, "export takes one PLANT file");
        } else {
            file = a;
        }
    }
    if (!file || !out) return rq_cli_usage_error(usage, "export needs a PLANT file and -o OUT");
    rq_session *s = rq_session_new();
    if (!s) return 2;
    rq_cli_limits_apply(&lim, s);
    char err[512] = "";
    rq_status rc = rq_plant_export(s, file, out, channels, v73, err, sizeof err);
    int st = rq_cli_finish(s);
    rq_session_free(s);
    if (rc == RQ_OK) return 0;
    if (err[0]) fprintf(stderr, "rideq: error: %s\n", err);
    return st ? st : rc == RQ_ERR_INPUT ? 2 : 1;
}
