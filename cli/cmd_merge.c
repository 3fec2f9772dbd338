/*
 * cmd_merge.c — `rideq merge DIR... -o OUT`: combine the directories of the
 * shards of one sweep (`rideq sweep --shard K/N`) into OUT: the same
 * sweep.csv, sweep.json (population.csv/.json), report.html and plots/ a
 * single run writes, byte for byte, and the point files (docs/cluster.md).
 *
 * Exit status: 0 complete, 1 points are missing or failed, 2 bad input.
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] = "usage: rideq merge DIR... -o OUT [--no-report] [--quiet]";

static const rq_cli_help help = {
    usage,
    "Merge the output directories of the shards of a sweep (`rideq sweep --shard K/N`)\n"
    "into OUT: the sweep.csv, sweep.json (population.*), report.html and plots/ a\n"
    "single run writes, byte for byte, and the point files.  OUT may be one of the\n"
    "shard directories (docs/cluster.md).",
    "  -o, --output OUT   the merged directory\n"
    "  --no-report        no report.html and plots/\n"
    "  -q, --quiet        no summary line\n"
    "  -h, --help         this text\n",
    0,
    "  0  every point of the sweep is present and ok\n"
    "  1  points are missing (a shard not run) or failed\n"
    "  2  bad input (shards of different sweeps) or usage\n",
    "  rideq merge results/shard-1 results/shard-2 -o results/all\n",
};

int rq_cmd_merge(int argc, char **argv)
{
    static const rq_cli_opt opts[] = {RQ_CLI_OPT_HELP, {"output", 'o', RQ_CLI_ARG}, {"quiet", 'q', RQ_CLI_NOARG},
                                      {"no-report", RQ_CLI_KEY, RQ_CLI_NOARG}, {0}};
    const char *out = NULL;
    const char *dirs[4096];
    size_t n = 0;
    int quiet = 0, no_report = 0;
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, usage);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        switch (key) {
        case RQ_CLI_ERROR: return 2;
        case 'h': rq_cli_print_help(&help); return 0;
        case 'o': out = p.arg; break;
        case 'q': quiet = 1; break;
        case RQ_CLI_KEY: no_report = 1; break;
        default:
            if (n == sizeof dirs / sizeof dirs[0])
                return rq_cli_usage_error(usage, "more than %zu directories", sizeof dirs / sizeof dirs[0]);
            dirs[n++] = p.arg;
        }
    }
    if (!n) return rq_cli_usage_error(usage, "no shard directories given");
    if (!out) return rq_cli_usage_error(usage, "name the output directory with -o OUT");
    if (rq_cli_check_output(NULL, out) != 0) return 2; /* empty or the root */
    rq_batch_report rep;
    char err[1024];
    rq_batch_options o;
    rq_batch_options_init(&o);
    o.no_report = no_report;
    rq_status st = rq_sweep_merge_with(n, dirs, out, &o, &rep, err, sizeof err);
    if (st != RQ_OK) {
        fprintf(stderr, "rideq merge: %s\n", err);
        return st == RQ_ERR_INPUT ? 2 : 1;
    }
    if (!quiet) printf("merged %zu director%s: %zu of %zu points, %zu failed -> %s/sweep.csv\n", n, n == 1 ? "y" : "ies",
                       rep.reused, rep.points, rep.failed, out);
    if (!rep.complete) {
        fprintf(stderr, "rideq merge: %zu of %zu points are missing; run the shards that produce them\n",
                rep.points - rep.reused, rep.points);
        return 1;
    }
    return rep.failed ? 1 : 0;
}
