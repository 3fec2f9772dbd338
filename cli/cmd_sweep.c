/*
 * cmd_sweep.c — `rideq sweep STUDY`: evaluate a study's sweep: (grid, list or
 * Latin hypercube) or population: into DIR (docs/batch.md), resuming from the
 * points already there; `--shard K/N` evaluates one deterministic slice for a
 * cluster job array (docs/cluster.md).  `rideq optimize STUDY` (below) runs a
 * study's optimize: section.
 *
 * Exit status: 0 every point ok, 1 some point failed (the others are still
 * written), 2 bad input or usage.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

static const char usage[] = "usage: rideq sweep STUDY [-o DIR] [--jobs N] [--shard K/N] [--no-report] [--quiet]";
static const char ousage[] = "usage: rideq optimize STUDY [-o DIR] [--jobs N] [--no-report] [--quiet]";

/* DIR default: <study dir>/results/<study file name without .yaml> */
static char *default_dir(const char *study)
{
    const char *slash = strrchr(study, '/'), *base = slash ? slash + 1 : study;
    const char *dot = strrchr(base, '.');
    size_t nb = dot ? (size_t)(dot - base) : strlen(base);
    size_t nd = slash ? (size_t)(slash - study) + 1 : 0;
    char *p = malloc(nd + nb + 16);
    if (p) snprintf(p, nd + nb + 16, "%.*sresults/%.*s", (int)nd, study, (int)nb, base);
    return p;
}

static void progress(void *ctx, size_t done, size_t total)
{
    (void)ctx;
    fprintf(stderr, "\r%zu/%zu points", done, total);
    if (done == total) fputc('\n', stderr);
}

static int parse_common(int argc, char **argv, int i, const char *use, const char **out, int *jobs, int *quiet,
                        int *no_report, unsigned *k, unsigned *n, int allow_shard)
{
    const char *a = argv[i];
    if (!strcmp(a, "-o") || !strncmp(a, "-o=", 3) || !strcmp(a, "--output") || !strncmp(a, "--output=", 9)) {
        return (*out = rq_cli_optval(argc, argv, &i, a[1] == 'o' ? "-o" : "--output", use)) ? i : -1;
    }
    if (!strcmp(a, "--jobs") || !strncmp(a, "--jobs=", 7) || !strcmp(a, "-j")) {
        const char *v = rq_cli_optval(argc, argv, &i, a[1] == 'j' ? "-j" : "--jobs", use);
        double d;
        if (!v) return -1;
        if (rq_cli_parse_double(v, &d) != 0 || d < 0 || d > 64 || d != (int)d) {
            rq_cli_usage_error(use, "--jobs needs a whole number from 0 (all cores) to 64, got '%s'", v);
            return -1;
        }
        *jobs = (int)d;
        return i;
    }
    if (allow_shard && (!strcmp(a, "--shard") || !strncmp(a, "--shard=", 8))) {
        const char *v = rq_cli_optval(argc, argv, &i, "--shard", use);
        char tail;
        if (!v) return -1;
        if (sscanf(v, "%u/%u%c", k, n, &tail) != 2 || *n == 0 || *k < 1 || *k > *n) {
            rq_cli_usage_error(use, "--shard needs K/N with 1 <= K <= N, got '%s'", v);
            return -1;
        }
        return i;
    }
    if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
        *quiet = 1;
        return i;
    }
    if (no_report && !strcmp(a, "--no-report")) {
        *no_report = 1;
        return i;
    }
    return -2;
}

/* Load the batch study, its diagnostics printed; NULL with *code the exit
 * status (1 when no session or name could be made, else the diagnostics'
 * or 2).  The output directory is out, or when NULL the default (*dflt,
 * malloc'ed; freed on failure); it is refused when it is empty, the root,
 * or holds an output named like a file the study read. */
static rq_batch *load_batch(const char *study, const char *out, char **dflt, int *code)
{
    rq_session *s = rq_session_new();
    rq_batch *b = NULL;
    const char *dir = out ? out : (*dflt = default_dir(study));
    if (!s || !dir) {
        rq_session_free(s);
        free(*dflt);
        *dflt = NULL;
        *code = 1;
        return NULL;
    }
    rq_status st = rq_batch_load(s, study, &b);
    int rc = rq_cli_finish(s);
    if (st == RQ_OK && rq_cli_check_outdir(s, dir, rq_batch_has_optimize(b) ? "optimize" : "sweep") != 0) {
        rq_batch_free(b);
        b = NULL;
        st = RQ_ERR_INPUT;
        rc = 2;
    }
    rq_session_free(s);
    if (st != RQ_OK) {
        free(*dflt);
        *dflt = NULL;
        *code = rc ? rc : 2;
        return NULL;
    }
    return b;
}

int rq_cmd_sweep(int argc, char **argv)
{
    const char *study = NULL, *out = NULL;
    int jobs = 0, quiet = 0, no_report = 0;
    unsigned k = 0, n = 0;
    for (int i = 1; i < argc; i++) {
        if (rq_cli_is_help(argv[i])) {
            printf("%s\n\nEvaluate the sweep: or population: of a study, one full study evaluation per point.\n"
                   "Writes DIR/sweep.csv, DIR/sweep.json (and population.csv/.json), one file per point in\n"
                   "DIR/points/ (a second run computes only the points missing), DIR/manifest.json, and\n"
                   "DIR/report.html with DIR/plots/*.svg (heat maps of a 2-D grid, lines of a 1-D sweep,\n"
                   "scatter of other points, percentiles of a population; docs/batch.md).\n"
                   "  -o DIR        output directory (default: results/NAME beside the study)\n"
                   "  --jobs N      points evaluated at once (default: all cores)\n"
                   "  --shard K/N   only the points i with i mod N = K-1 (merge with 'rideq merge')\n"
                   "  --no-report   do not write report.html and plots/\n"
                   "  --quiet       no progress or summary\n",
                   usage);
            return 0;
        }
        int r = parse_common(argc, argv, i, usage, &out, &jobs, &quiet, &no_report, &k, &n, 1);
        if (r == -1) return 2;
        if (r >= 0) {
            i = r;
            continue;
        }
        if (argv[i][0] == '-') return rq_cli_usage_error(usage, "unknown option '%s'", argv[i]);
        if (study) return rq_cli_usage_error(usage, "one study at a time");
        study = argv[i];
    }
    if (!study) return rq_cli_usage_error(usage, "no study given");
    int rc;
    char *dflt = NULL;
    rq_batch *b = load_batch(study, out, &dflt, &rc);
    if (!b) return rc;
    const char *dir = out ? out : dflt;
    if (!rq_batch_has_sweep(b)) {
        fprintf(stderr, "rideq sweep: %s has no sweep: or population: section (optimize: runs with 'rideq optimize')\n",
                study);
        rq_batch_free(b);
        free(dflt);
        return 2;
    }
    rq_batch_options o;
    rq_batch_options_init(&o);
    o.nthreads = jobs;
    o.shard_k = k;
    o.shard_n = n;
    o.no_report = no_report;
    if (!quiet && isatty(2)) o.progress = progress;
    rq_batch_report rep;
    char err[1024];
    rq_status st = rq_sweep_run(b, dir, &o, &rep, err, sizeof err);
    if (st != RQ_OK) {
        fprintf(stderr, "rideq sweep: %s\n", err);
        rc = st == RQ_ERR_INPUT ? 2 : 1;
    } else {
        if (!quiet)
            printf("%s: %zu of %zu points (%zu computed, %zu reused, %zu failed) in %.3g s -> %s/sweep.csv%s\n", study,
                   rep.selected, rep.points, rep.computed, rep.reused, rep.failed, rep.seconds, dir,
                   rep.complete ? "" : " (partial: merge the shards)");
        rc = rep.failed ? 1 : 0;
        if (rep.failed) fprintf(stderr, "rideq sweep: %zu point(s) failed; their messages are in %s/sweep.json\n",
                                rep.failed, dir);
    }
    free(dflt);
    rq_batch_free(b);
    return rc;
}

int rq_cmd_optimize(int argc, char **argv)
{
    const char *study = NULL, *out = NULL;
    int jobs = 0, quiet = 0, no_report = 0;
    unsigned k = 0, n = 0;
    for (int i = 1; i < argc; i++) {
        if (rq_cli_is_help(argv[i])) {
            printf("%s\n\nMinimise the optimize: objective of a study within the bounds of its variables with\n"
                   "NLopt (BOBYQA by default).  Writes DIR/optimize.json, DIR/optimize-history.csv and\n"
                   "DIR/report.html with DIR/plots/ (the objective and the variables at every evaluation).\n"
                   "  -o DIR        output directory (default: results/NAME beside the study)\n"
                   "  --jobs N      points of over: evaluated at once (default: all cores)\n"
                   "  --no-report   do not write report.html and plots/\n"
                   "  --quiet       no summary\n",
                   ousage);
            return 0;
        }
        int r = parse_common(argc, argv, i, ousage, &out, &jobs, &quiet, &no_report, &k, &n, 0);
        if (r == -1) return 2;
        if (r >= 0) {
            i = r;
            continue;
        }
        if (argv[i][0] == '-') return rq_cli_usage_error(ousage, "unknown option '%s'", argv[i]);
        if (study) return rq_cli_usage_error(ousage, "one study at a time");
        study = argv[i];
    }
    if (!study) return rq_cli_usage_error(ousage, "no study given");
    int rc;
    char *dflt = NULL;
    rq_batch *b = load_batch(study, out, &dflt, &rc);
    if (!b) return rc;
    const char *dir = out ? out : dflt;
    if (!rq_batch_has_optimize(b)) {
        fprintf(stderr, "rideq optimize: %s has no optimize: section\n", study);
        rq_batch_free(b);
        free(dflt);
        return 2;
    }
    rq_batch_options o;
    rq_batch_options_init(&o);
    o.nthreads = jobs;
    o.no_report = no_report;
    rq_optimize_report rep;
    char err[1024];
    rq_status st = rq_optimize_run(b, dir, &o, &rep, err, sizeof err);
    if (st != RQ_OK) {
        fprintf(stderr, "rideq optimize: %s\n", err);
        rc = st == RQ_ERR_INPUT ? 2 : 1;
    } else {
        if (!quiet) {
            printf("%s: objective %.17g after %d evaluations (%d study evaluations), %s, %.3g s\n", study, rep.f,
                   rep.evaluations, rep.points, rep.stop, rep.seconds);
            printf("optimum written to %s/optimize.json\n", dir);
        }
        rc = 0;
    }
    free(dflt);
    rq_batch_free(b);
    return rc;
}

/* `rideq batch STUDY... -o DIR [--jobs N]`: many studies at once. */
static const char busage[] = "usage: rideq batch STUDY... -o DIR [--jobs N] [--quiet]";

int rq_cmd_batch(int argc, char **argv)
{
    const char *out = NULL;
    int jobs = 0, quiet = 0;
    unsigned k = 0, n = 0;
    const char **paths = calloc((size_t)argc + 1, sizeof *paths);
    size_t np = 0;
    if (!paths) return 1;
    for (int i = 1; i < argc; i++) {
        if (rq_cli_is_help(argv[i])) {
            printf("%s\n\nEvaluate many studies at once, --jobs N at a time (default: all cores), each into\n"
                   "DIR/NAME (NAME: the file name without .yaml): a study with sweep: or population: runs\n"
                   "it, one with optimize: optimizes, any other writes results.json and seats.csv like\n"
                   "'rideq run --no-report'; each DIR/NAME is written as one set, locked while it is\n"
                   "written, and never over a file the study read.  A study that fails\n"
                   "is reported and does not stop the others; the exit status is 0 when all succeeded,\n"
                   "1 when some failed (their count is printed), 2 for usage errors.\n",
                   busage);
            free(paths);
            return 0;
        }
        int r = parse_common(argc, argv, i, busage, &out, &jobs, &quiet, NULL, &k, &n, 0);
        if (r == -1) {
            free(paths);
            return 2;
        }
        if (r >= 0) {
            i = r;
            continue;
        }
        if (argv[i][0] == '-') {
            free(paths);
            return rq_cli_usage_error(busage, "unknown option '%s'", argv[i]);
        }
        paths[np++] = argv[i];
    }
    if (!np || !out) {
        free(paths);
        return rq_cli_usage_error(busage, np ? "name the output directory with -o DIR" : "no study given");
    }
    if (rq_cli_check_output(NULL, out) != 0) { /* empty or the root; each study's DIR/NAME is checked by its run */
        free(paths);
        return 2;
    }
    for (size_t i = 0; i < np; i++) /* DIR/NAME must be unique (NAME: the file name up to its last dot) */
        for (size_t j = 0; j < i; j++) {
            const char *a = strrchr(paths[i], '/'), *b = strrchr(paths[j], '/');
            a = a ? a + 1 : paths[i];
            b = b ? b + 1 : paths[j];
            const char *da = strrchr(a, '.'), *db = strrchr(b, '.');
            size_t na = da && da != a ? (size_t)(da - a) : strlen(a), nb = db && db != b ? (size_t)(db - b) : strlen(b);
            if (na == nb && !strncmp(a, b, na)) {
                fprintf(stderr, "rideq batch: %s and %s would both write %s/%.*s; rename one\n", paths[j], paths[i],
                        out, (int)na, a);
                free(paths);
                return 2;
            }
        }
    rq_status *st = calloc(np, sizeof *st);
    char **msg = calloc(np, sizeof *msg);
    if (!st || !msg) {
        free(paths);
        free(st);
        free(msg);
        return 1;
    }
    size_t failed = rq_batch_run_studies(np, paths, out, jobs, st, msg);
    for (size_t i = 0; i < np; i++) {
        if (st[i] != RQ_OK) fprintf(stderr, "%s%sFAILED %s (%s)\n", msg[i] ? msg[i] : "",
                                    msg[i] && msg[i][0] && msg[i][strlen(msg[i]) - 1] != '\n' ? "\n" : "", paths[i],
                                    rq_status_string(st[i]));
        else if (!quiet) printf("ok     %s\n", paths[i]);
        free(msg[i]);
    }
    if (!quiet || failed) printf("%zu of %zu studies failed\n", failed, np);
    free(paths);
    free(st);
    free(msg);
    return failed ? 1 : 0;
}
