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

int rq_cmd_merge(int argc, char **argv)
{
    const char *out = NULL;
    const char *dirs[4096];
    size_t n = 0;
    int quiet = 0, no_report = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (rq_cli_is_help(a)) {
            printf("%s\n\nMerge the output directories of the shards of a sweep into OUT: the sweep.csv,\n"
                   "sweep.json (population.*), report.html and plots/ a single run writes, byte for byte.\n"
                   "OUT may be one of the shard directories.  --no-report: no report.html and plots/.\n",
                   usage);
            return 0;
        }
        if (!strcmp(a, "-o") || !strncmp(a, "-o=", 3)) {
            if (!(out = rq_cli_optval(argc, argv, &i, "-o", usage))) return 2;
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            quiet = 1;
        } else if (!strcmp(a, "--no-report")) {
            no_report = 1;
        } else if (a[0] == '-') {
            return rq_cli_usage_error(usage, "unknown option '%s'", a);
        } else if (n < sizeof dirs / sizeof dirs[0]) {
            dirs[n++] = a;
        } else {
            return rq_cli_usage_error(usage, "more than %zu directories", sizeof dirs / sizeof dirs[0]);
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
