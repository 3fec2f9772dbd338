/*
 * cmd_export.c — `rideq export PLANT -o OUT.mat|OUT.mtx`: a plant as a
 * state space (A, B, C, D) plus OUT.mat.yaml (OUT.mtx.yaml), a plant file
 * that reads it back, named after the whole output so that it is never the
 * input plant file (the library refuses an output that is a file it read).
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] = "usage: rideq export PLANT -o OUT.mat|OUT.mtx [--channels A,B,...] [--v73]\n"
                            "                    [--max-errors N] [--limit NAME=N]...";

static const rq_cli_help help = {
    usage,
    "Write PLANT (kind: plant) as a state space x' = A x + B f, y = C x + D f:\n"
    "OUT.mat (MATLAB v5; --v73 for v7.3) or OUT_A.mtx ... OUT_D.mtx (Matrix\n"
    "Market, 17 significant digits), and OUT.mat.yaml (OUT.mtx.yaml), a plant\n"
    "document with the channel names that reads the matrices back (source:\n"
    "statespace).  An output that is a file the plant was read from is refused.\n"
    "A structural plant M q'' + C q' + K q = f becomes x = [q; q'] with\n"
    "displacement outputs.  `rideq info PLANT` lists the channels.",
    "  -o, --output OUT     OUT.mat or OUT.mtx\n"
    "  --channels A,B,...   keep only the listed channels\n"
    "  --v73                a MATLAB v7.3 (HDF5) file\n"
    "  -h, --help           this text\n",
    1,
    NULL,
    "  rideq export examples/helicopter/plant.yaml -o examples/helicopter/statespace/plant.mat\n",
};

int rq_cmd_export(int argc, char **argv)
{
    static const rq_cli_opt opts[] = {RQ_CLI_OPT_HELP, {"output", 'o', RQ_CLI_ARG}, {"channels", RQ_CLI_KEY, RQ_CLI_ARG},
                                      {"v73", RQ_CLI_KEY + 1, RQ_CLI_NOARG}, RQ_CLI_OPT_LIMITS, {0}};
    const char *file = NULL, *out = NULL, *channels = NULL;
    int v73 = 0;
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, usage);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        int used = rq_cli_limits_option(&lim, key, p.arg, usage);
        if (used < 0 || key == RQ_CLI_ERROR) return 2;
        if (used) continue;
        switch (key) {
        case 'h': rq_cli_print_help(&help); return 0;
        case 'o': out = p.arg; break;
        case RQ_CLI_KEY: channels = p.arg; break;
        case RQ_CLI_KEY + 1: v73 = 1; break;
        default:
            if (file) return rq_cli_usage_error(usage, "export takes one PLANT file");
            file = p.arg;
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
