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

static const char usage[] = "usage: rideq sweep STUDY [-o DIR] [--jobs N] [--shard K/N] [--no-report] [--quiet]\n"
                            "                   [--set PATH=VALUE]... [--max-errors N] [--limit NAME=N]...";
static const char ousage[] = "usage: rideq optimize STUDY [-o DIR] [--jobs N] [--no-report] [--quiet]\n"
                             "                      [--set PATH=VALUE]... [--max-errors N] [--limit NAME=N]...";

enum { K_SHARD = RQ_CLI_KEY, K_NOREPORT };
static const rq_cli_opt sweep_opts[] = {
    RQ_CLI_OPT_HELP, {"output", 'o', RQ_CLI_ARG}, RQ_CLI_OPT_JOBS, {"shard", K_SHARD, RQ_CLI_ARG},
    {"no-report", K_NOREPORT, RQ_CLI_NOARG}, {"quiet", 'q', RQ_CLI_NOARG}, {"set", RQ_CLI_K_SET, RQ_CLI_ARG},
    RQ_CLI_OPT_LIMITS, {0}};
static const rq_cli_opt optimize_opts[] = {
    RQ_CLI_OPT_HELP, {"output", 'o', RQ_CLI_ARG}, RQ_CLI_OPT_JOBS, {"no-report", K_NOREPORT, RQ_CLI_NOARG},
    {"quiet", 'q', RQ_CLI_NOARG}, {"set", RQ_CLI_K_SET, RQ_CLI_ARG}, RQ_CLI_OPT_LIMITS, {0}};
static const rq_cli_opt batch_opts[] = {
    RQ_CLI_OPT_HELP, {"output", 'o', RQ_CLI_ARG}, RQ_CLI_OPT_JOBS, {"quiet", 'q', RQ_CLI_NOARG}, {0}};

static const rq_cli_help sweep_help = {
    usage,
    "Evaluate the sweep: or population: of a study, one full study evaluation per point.\n"
    "Writes DIR/sweep.csv, DIR/sweep.json (and population.csv/.json), one file per point in\n"
    "DIR/points/ (a second run computes only the points missing), DIR/manifest.json, and\n"
    "DIR/report.html with DIR/plots/*.svg (heat maps of a 2-D grid, lines of a 1-D sweep,\n"
    "scatter of other points, percentiles of a population; docs/batch.md).",
    "  -o, --output DIR  output directory (default: results/NAME beside the study)\n"
    "  -j, --jobs N      points evaluated at once (default 0: all cores; --threads N is\n"
    "                    the same option)\n"
    "  --shard K/N       only the points i with i mod N = K-1 (merge with 'rideq merge')\n"
    "  --set PATH=VALUE  a parameter that is not swept, for every point (as `rideq run\n"
    "                    --set`; manifest.json records it, and a run with other values\n"
    "                    computes its points anew)\n"
    "  --no-report       do not write report.html and plots/\n"
    "  -q, --quiet       no progress or summary\n"
    "  -h, --help        this text\n",
    1,
    "  0  every point evaluated\n"
    "  1  some point failed (the others are still written; messages in sweep.json)\n"
    "  2  bad input or usage\n",
    "  rideq sweep examples/helicopter/sweep-msa.yaml -o results/sweep --jobs 2\n"
    "  rideq sweep examples/helicopter/sweep-msa.yaml -o results/shard-1 --shard 1/2\n",
};

static const rq_cli_help optimize_help = {
    ousage,
    "Minimise the optimize: objective of a study within the bounds of its variables with\n"
    "NLopt (BOBYQA by default).  Writes DIR/optimize.json, DIR/optimize-history.csv and\n"
    "DIR/report.html with DIR/plots/ (the objective and the variables at every evaluation).",
    "  -o, --output DIR  output directory (default: results/NAME beside the study)\n"
    "  -j, --jobs N      points of over: evaluated at once (default 0: all cores;\n"
    "                    --threads N is the same option)\n"
    "  --set PATH=VALUE  a parameter that is not tuned, for every evaluation\n"
    "  --no-report       do not write report.html and plots/\n"
    "  -q, --quiet       no summary\n"
    "  -h, --help        this text\n",
    1,
    "  0  the optimizer stopped normally (optimize.json written)\n"
    "  1  a numerical or write failure\n"
    "  2  bad input or usage\n",
    "  rideq optimize examples/helicopter/optimize-msa.yaml -o results/opt\n",
};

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

/* The options sweep, optimize and batch share; 1 when key was one of
 * them, 0 when not, -1 after a usage error. */
static int common_option(const rq_cli_parser *p, int key, const char **out, int *jobs, int *quiet, int *no_report)
{
    switch (key) {
    case 'o': *out = p->arg; return 1;
    case 'j': return (*jobs = rq_cli_jobs(p, p->arg)) < 0 ? -1 : 1;
    case 'q': *quiet = 1; return 1;
    case K_NOREPORT: *no_report = 1; return 1;
    default: return 0;
    }
}

static int parse_shard(const rq_cli_parser *p, unsigned *k, unsigned *n)
{
    char tail;
    if (sscanf(p->arg, "%u/%u%c", k, n, &tail) != 2 || *n == 0 || *k < 1 || *k > *n) {
        rq_cli_usage_error(p->usage, "--shard needs K/N with 1 <= K <= N, got '%s'", p->arg);
        return -1;
    }
    return 0;
}

/* Load the batch study, its diagnostics printed; NULL with *code the exit
 * status (1 when no session or name could be made, else the diagnostics'
 * or 2).  The output directory is out, or when NULL the default (*dflt,
 * malloc'ed; freed on failure); it is refused when it is empty, the root,
 * or holds an output named like a file the study read. */
static rq_batch *load_batch(const rq_cli_limits *lim, const char **sets, int nset, const char *study, const char *out,
                            char **dflt, int *code)
{
    rq_session *s = rq_session_new();
    if (s) rq_cli_limits_apply(lim, s);
    int set_bad = 0;
    for (int k = 0; s && k < nset; k++) { /* every bad one is reported */
        double v;
        if (rq_session_set_override_arg(s, study, sets[k], &v) != RQ_OK) set_bad = 1;
    }
    if (set_bad) {
        *code = rq_cli_finish(s);
        if (!*code) *code = 2;
        rq_session_free(s);
        return NULL;
    }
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
    const char *sets[256];
    int nset = 0;
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, sweep_opts, usage);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        int used = rq_cli_limits_option(&lim, key, p.arg, usage);
        if (!used) used = common_option(&p, key, &out, &jobs, &quiet, &no_report);
        if (used < 0 || key == RQ_CLI_ERROR) return 2;
        if (used) continue;
        switch (key) {
        case 'h': rq_cli_print_help(&sweep_help); return 0;
        case K_SHARD:
            if (parse_shard(&p, &k, &n)) return 2;
            break;
        case RQ_CLI_K_SET:
            if (nset == 256) return rq_cli_usage_error(p.usage, "more than 256 --set options");
            sets[nset++] = p.arg;
            break;
        default:
            if (study) return rq_cli_usage_error(usage, "one study at a time");
            study = p.arg;
        }
    }
    if (!study) return rq_cli_usage_error(usage, "no study given");
    int rc;
    char *dflt = NULL;
    rq_batch *b = load_batch(&lim, sets, nset, study, out, &dflt, &rc);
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
    const char *sets[256];
    int nset = 0;
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, optimize_opts, ousage);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        int used = rq_cli_limits_option(&lim, key, p.arg, ousage);
        if (!used) used = common_option(&p, key, &out, &jobs, &quiet, &no_report);
        if (used < 0 || key == RQ_CLI_ERROR) return 2;
        if (used) continue;
        switch (key) {
        case 'h': rq_cli_print_help(&optimize_help); return 0;
        case RQ_CLI_K_SET:
            if (nset == 256) return rq_cli_usage_error(p.usage, "more than 256 --set options");
            sets[nset++] = p.arg;
            break;
        default:
            if (study) return rq_cli_usage_error(ousage, "one study at a time");
            study = p.arg;
        }
    }
    if (!study) return rq_cli_usage_error(ousage, "no study given");
    int rc;
    char *dflt = NULL;
    rq_batch *b = load_batch(&lim, sets, nset, study, out, &dflt, &rc);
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

static const rq_cli_help batch_help = {
    busage,
    "Evaluate many studies at once, --jobs N at a time (default: all cores), each into\n"
    "DIR/NAME (NAME: the file name up to its last dot): a study with sweep: or\n"
    "population: runs it, one with optimize: optimizes, any other writes results.json\n"
    "and seats.csv like 'rideq run --no-report'.  Each DIR/NAME is written as one set,\n"
    "locked while it is written, and never over a file its study read.  A study that\n"
    "fails is reported and does not stop the others.",
    "  -o, --output DIR  the directory of the studies' directories\n"
    "  -j, --jobs N      studies evaluated at once (default 0: all cores; --threads N\n"
    "                    is the same option)\n"
    "  -q, --quiet       no line per study\n"
    "  -h, --help        this text\n",
    0,
    "  0  every study succeeded\n"
    "  1  some failed (their count is printed)\n"
    "  2  bad usage\n",
    "  rideq batch examples/helicopter/study.yaml examples/large-cabin/study.yaml -o results/batch\n",
};

int rq_cmd_batch(int argc, char **argv)
{
    const char *out = NULL;
    int jobs = 0, quiet = 0;
    const char **paths = calloc((size_t)argc + 1, sizeof *paths);
    size_t np = 0;
    if (!paths) return 1;
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, batch_opts, busage);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        int nr = 0;
        int used = common_option(&p, key, &out, &jobs, &quiet, &nr);
        if (used < 0 || key == RQ_CLI_ERROR) {
            free(paths);
            return 2;
        }
        if (used) continue;
        if (key == 'h') {
            rq_cli_print_help(&batch_help);
            free(paths);
            return 0;
        }
        paths[np++] = p.arg;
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
