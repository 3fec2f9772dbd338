/*
 * cmd_run.c — `rideq run STUDY`: evaluate every configuration of a study,
 * print the per-seat table (or JSON) and write results.json + seats.csv;
 * with --overall (or evaluate: {overall: true} in the study) also the
 * overall rating over every seating distribution (paper Eq. 14-16,
 * docs/overall.md) and overall.csv.
 *
 * Long enumerations show their progress on a terminal (rate, ETA) and stay
 * quiet otherwise.  Ctrl-C during the overall rating stops it cleanly: no
 * result file is written or replaced, and the exit status is 130.
 */
#include <errno.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "rideq.h"

static const char usage[] =
    "usage: rideq run STUDY... [-o DIR] [--json] [--monolithic] [--occupied SEAT,...] [--jobs N] [--no-report]\n"
    "                 [--set PATH=VALUE]... [--overall[=auto|exhaustive|search]] [--restarts N] [--samples N]\n"
    "                 [--seed N] [--overall-budget SECONDS] [--max-errors N] [--limit NAME=N]...";

static int parse_occupied(const rq_study *st, const char *list, unsigned char *occ)
{
    memset(occ, 0, rq_study_seat_count(st));
    char *copy = strdup(list), *save = NULL;
    if (!copy) return -1;
    int bad = 0;
    for (char *tok = strtok_r(copy, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        long s = rq_study_find_seat(st, tok);
        if (s < 0) {
            size_t n = rq_study_seat_count(st);
            const char **names = calloc(n + 1, sizeof *names);
            for (size_t k = 0; names && k < n; k++) names[k] = rq_study_seat_name(st, k);
            fprintf(stderr, "rideq run: --occupied: the study has no seat '%s'\n", tok);
            const char *best = names ? rq_suggest(tok, names, n) : NULL;
            if (best) fprintf(stderr, "rideq run: did you mean '%s'?\n", best);
            free(names);
            bad = 1;
            continue;
        }
        occ[s] = 1;
    }
    free(copy);
    return bad ? -1 : 0;
}

/* ---- Ctrl-C and progress -------------------------------------------------- */

static atomic_int interrupted; /* lock-free: may be set from the handler */

static void on_sigint(int sig)
{
    (void)sig;
    atomic_store(&interrupted, 1);
}

static int stop_requested(void *ctx)
{
    (void)ctx;
    return atomic_load(&interrupted);
}

/* SA_RESETHAND: a second Ctrl-C kills the process the usual way.  An
 * ignored SIGINT (a background job of a non-interactive shell) stays
 * ignored.  Returns 1 when the handler was installed. */
static int catch_sigint(struct sigaction *old)
{
    if (sigaction(SIGINT, NULL, old) != 0 || old->sa_handler == SIG_IGN) return 0;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = (int)SA_RESETHAND;
    return sigaction(SIGINT, &sa, NULL) == 0;
}

static void hms(double s, char *buf, size_t n)
{
    if (!(s >= 0) || s > 360000 * 3) {
        snprintf(buf, n, "--:--");
        return;
    }
    unsigned long t = (unsigned long)(s + 0.5);
    if (t >= 3600) snprintf(buf, n, "%lu:%02lu:%02lu", t / 3600, t / 60 % 60, t % 60);
    else snprintf(buf, n, "%lu:%02lu", t / 60, t % 60);
}

static void show_progress(void *ctx, const rq_overall_progress *p)
{
    (void)ctx;
    char eta[32];
    double rate = p->elapsed_s > 0 ? p->distributions / p->elapsed_s : 0;
    hms(p->fraction > 0 ? p->elapsed_s * (1 - p->fraction) / p->fraction : -1, eta, sizeof eta);
    fprintf(stderr, "\roverall rating (%s): %5.1f %%  %.4g M distributions  %.3g M/s  ETA %s   ", p->what,
            100 * p->fraction, p->distributions / 1e6, rate / 1e6, eta);
    fflush(stderr);
}

/* A duration to read: "0.42 s", "12:05", "3:02:10", "41 days", "2.1e+03 years". */
static void duration(double s, char *buf, size_t n)
{
    if (s < 60) snprintf(buf, n, "%.2g s", s);
    else if (s < 86400 * 3) hms(s, buf, n);
    else if (s < 3.15576e7 * 3) snprintf(buf, n, "%.0f days", s / 86400);
    else snprintf(buf, n, "%.2g years", s / 3.15576e7);
}

/* The method of the overall rating and its estimate, on stderr before the
 * work starts: on a terminal, or when it takes 10 s or more. */
typedef struct choice_ctx {
    int tty;
    size_t exhaustive_max;
} choice_ctx;

static void show_choice(void *ctx, const rq_overall_estimate *e)
{
    const choice_ctx *c = ctx;
    if (!c->tty && e->seconds < 10) return;
    char t[32], tmax[32];
    duration(e->seconds, t, sizeof t);
    duration(e->seconds_max, tmax, sizeof tmax);
    int ex = e->method == RQ_OVERALL_EXHAUSTIVE;
    fprintf(stderr, "overall rating: %s", ex ? "exhaustive" : "search, not exhaustive");
    if (!strcmp(e->reason, "auto"))
        fprintf(stderr, " (auto: %zu passenger seat%s, %s %zu)", e->passengers, e->passengers == 1 ? "" : "s",
                ex ? "at most" : "more than", c->exhaustive_max);
    else fprintf(stderr, " (%s)", e->reason);
    fprintf(stderr, ", %zu configuration%s: %.4g distributions, about %s", e->configurations,
            e->configurations == 1 ? "" : "s", e->distributions, t);
    if (e->seconds_max > 1.5 * e->seconds) fprintf(stderr, " (at most %s)", tmax);
    fprintf(stderr, " on %d thread%s\n", e->nthreads, e->nthreads == 1 ? "" : "s");
}

static int parse_count(const char *opt, const char *v, double max, unsigned long long *out)
{
    double d;
    if (rq_cli_parse_double(v, &d) || d < 0 || d > max || d != (double)(unsigned long long)d) {
        rq_cli_usage_error(usage, "%s needs a count, got '%s'", opt, v);
        return -1;
    }
    *out = (unsigned long long)d;
    return 0;
}

/* ---- the command ------------------------------------------------------------ */

/* The default output directory: `results` next to the study file (malloc'd;
 * NULL when out of memory). */
static char *default_outdir(const char *file)
{
    const char *slash = strrchr(file, '/');
    size_t n = slash ? (size_t)(slash - file) : 0;
    char *d = malloc(n + 16);
    if (d) snprintf(d, n + 16, "%.*s%sresults", (int)n, file, n ? "/" : "");
    return d;
}

/* Some configurations could not be evaluated (a numerical failure): say
 * which and why, and keep the others in DIR/results.partial.json without
 * touching the results of an earlier good run (the caller holds DIR's
 * lock). */
static void partial_result(rq_results *r, const rq_study *st, const char *file, const char *outdir, size_t nset,
                           char **set_path, const double *set_value)
{
    size_t nconf = rq_study_config_count(st), nfail = 0;
    for (size_t c = 0; c < nconf; c++) {
        const char *why = rq_results_failure(r, c);
        if (!why) continue;
        fprintf(stderr, "%s: error: configuration '%s': %s\n", file, rq_study_config_name(st, c), why);
        nfail++;
    }
    rq_results_set_overrides(r, nset, (const char *const *)set_path, set_value);
    if (rq_results_write_partial(r, outdir) == RQ_OK)
        fprintf(stderr, "rideq: %zu of %zu configurations evaluated: partial results in %s/results.partial.json "
                        "(no results.json, seats.csv or report written)\n",
                nconf - nfail, nconf, outdir);
    else
        fprintf(stderr, "rideq: error: cannot write the partial results to '%s': %s\n", outdir, strerror(errno));
}

/* A study of floor-acceleration records (`floor:`, issue 17): rated without
 * a plant; results.json in DIR, the table (or JSON) on stdout. */
static int run_floor(const char *file, const char *outdir, int json, const rq_cli_limits *lim)
{
    rq_session *s = rq_session_new();
    if (!s) return 2;
    rq_cli_limits_apply(lim, s);
    rq_floor_rating *fr = NULL;
    rq_floor_study_run(s, file, &fr);
    int status = rq_cli_finish(s);
    if (fr) status = 0; /* warnings only */
    char *dflt = NULL, err[512];
    if (fr && !outdir) outdir = dflt = default_outdir(file);
    if (fr && (!outdir || rq_cli_check_outdir(s, outdir, "run") != 0)) status = 2;
    rq_session_free(s);
    rq_outset *set = NULL;
    if (fr && !status && !(set = rq_outset_begin(outdir, err, sizeof err))) {
        fprintf(stderr, "rideq: error: %s\n", err);
        status = 1;
    }
    if (fr && !status) {
        if (json) rq_floor_rating_print_json(fr, stdout);
        else rq_floor_rating_print_table(fr, stdout);
        rq_status wr = rq_floor_rating_write(fr, rq_outset_dir(set));
        if (wr != RQ_OK) {
            fprintf(stderr, "rideq: error: cannot write results to '%s': %s\n", outdir,
                    wr == RQ_ERR_NUMERIC ? "a non-finite number in the results" : strerror(errno));
            status = 1;
        } else {
            rq_outset *done = set;
            set = NULL;
            if (rq_outset_commit(done, err, sizeof err) != RQ_OK) {
                fprintf(stderr, "rideq: error: %s\n", err);
                status = 1;
            } else if (!json) {
                printf("\nwrote %s/results.json\n", outdir);
            }
        }
    }
    rq_outset_abort(set);
    rq_floor_rating_free(fr);
    free(dflt);
    return fr || status ? status : 2;
}

int rq_cmd_run(int argc, char **argv)
{
    const char *file = NULL, *outdir = NULL, *occupied = NULL;
    int json = 0, mono = 0, nthreads = 0, overall = 0, no_report = 0, nfiles = 0;
    int nset = 0;
    const char *sets[256];
    rq_overall_options oo;
    rq_overall_options_init(&oo);
    enum { K_MONO = RQ_CLI_KEY, K_NOREPORT, K_OVERALL, K_OCCUPIED, K_RESTARTS, K_SAMPLES, K_SEED, K_BUDGET };
    static const rq_cli_opt opts[] = {
        RQ_CLI_OPT_HELP, {"output", 'o', RQ_CLI_ARG}, {"json", RQ_CLI_K_JSON, RQ_CLI_NOARG},
        {"monolithic", K_MONO, RQ_CLI_NOARG}, {"no-report", K_NOREPORT, RQ_CLI_NOARG}, {"set", RQ_CLI_K_SET, RQ_CLI_ARG},
        {"overall", K_OVERALL, RQ_CLI_OPTARG}, {"occupied", K_OCCUPIED, RQ_CLI_ARG}, RQ_CLI_OPT_JOBS,
        {"restarts", K_RESTARTS, RQ_CLI_ARG}, {"samples", K_SAMPLES, RQ_CLI_ARG}, {"seed", K_SEED, RQ_CLI_ARG},
        {"overall-budget", K_BUDGET, RQ_CLI_ARG}, RQ_CLI_OPT_LIMITS, {0}};
    static const rq_cli_help help = {
        usage,
        "Evaluate every configuration of STUDY: couple devices, seats and occupants\n"
        "to the plant on the interface (paper Eq. 5), rate every seat per ISO 2631-1,\n"
        "print the per-seat table and write DIR/results.json, DIR/seats.csv and\n"
        "DIR/report.html with DIR/plots/ (DIR defaults to 'results' next to the\n"
        "study file).\n\n"
        "On a terminal the overall rating shows its progress; Ctrl-C stops it without\n"
        "writing or replacing any result file (exit status 130).\n\n"
        "A study with sweep: or population: runs as `rideq sweep`, one with optimize:\n"
        "as `rideq optimize`; several STUDY files run as `rideq batch` (docs/batch.md).",
        "  -o, --output DIR    output directory\n"
        "  --json              print results.json on stdout instead of the table\n"
        "  --monolithic        solve one monolithic system per harmonic (check path;\n"
        "                      the overall rating always uses the interface)\n"
        "  --occupied A,B,...  seat only these passengers (crew always seated); with\n"
        "                      the seat sets of the overall rating it re-checks them\n"
        "  -j, --jobs N        threads (0: all cores); results do not depend on it\n"
        "                      (--threads N is the same option)\n"
        "  --no-report         do not write DIR/report.html and DIR/plots/ (docs/report.md)\n"
        "  --set PATH=VALUE    override a parameter for this run (repeatable), with the paths\n"
        "                      of sweeps: study.P, loads.P, seatmap.P, plant.P, plant.network.P,\n"
        "                      device.NAME.P (NAME may be a glob), occupant.P, seat.P,\n"
        "                      seat.SEAT.occupant.P, seat.SEAT.seat.P, or a numeric field\n"
        "                      (plant.damping.modal); VALUE a number or an expression over\n"
        "                      the study's params; results.json records them (docs/batch.md)\n"
        "  --overall[=METHOD]  also the overall rating (paper Eq. 14-16, docs/overall.md):\n"
        "                      PI min/max, mean and spread over the seating distributions\n"
        "                      of every passenger count, and DIR/overall.csv; METHOD auto\n"
        "                      (exhaustive up to 30 passenger seats), exhaustive, or\n"
        "                      search (local search with restarts: not exhaustive).  Also\n"
        "                      on with evaluate: {overall: true} in the study\n"
        "  --restarts N        search: local searches per passenger count and goal (16)\n"
        "  --samples N         search: random distributions per count for mean/std (256)\n"
        "  --seed N            search: seed of the random starts and samples\n"
        "  --overall-budget S  refuse an overall rating estimated to take longer than S\n"
        "                      seconds (3600; 0: no limit); the method chosen and its\n"
        "                      estimate are printed before it starts (on a terminal, or\n"
        "                      when it is 10 s or more)\n"
        "  -h, --help          this text\n",
        1,
        "  0    success\n"
        "  1    a configuration could not be evaluated (partial results written), or a\n"
        "       write failure\n"
        "  2    bad input or usage, or an overall rating over its budget\n"
        "  130  interrupted (Ctrl-C) during the overall rating; nothing written\n",
        "  rideq run examples/helicopter/study.yaml -o results\n"
        "  rideq run examples/helicopter/study.yaml --set study.m_msa=20 --json\n"
        "  rideq run examples/helicopter/study.yaml --overall --occupied CBN1R,CBN2L\n",
    };
    static const char *const methods[] = {"auto", "exhaustive", "search"};
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, usage);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        const char *v = p.arg;
        int used = rq_cli_limits_option(&lim, key, v, usage);
        if (used < 0 || key == RQ_CLI_ERROR) return 2;
        if (used) continue;
        unsigned long long n;
        switch (key) {
        case 'h': rq_cli_print_help(&help); return 0;
        case 'o': outdir = v; break;
        case RQ_CLI_K_JSON: json = 1; break;
        case K_MONO: mono = 1; break;
        case K_NOREPORT: no_report = 1; break;
        case RQ_CLI_K_SET:
            if (nset == (int)(sizeof sets / sizeof sets[0]))
                return rq_cli_usage_error(usage, "more than %zu --set options", sizeof sets / sizeof sets[0]);
            sets[nset++] = v;
            break;
        case K_OVERALL:
            overall = 1;
            if (!v) break;
            if (!strcmp(v, "auto")) oo.method = RQ_OVERALL_AUTO;
            else if (!strcmp(v, "exhaustive")) oo.method = RQ_OVERALL_EXHAUSTIVE;
            else if (!strcmp(v, "search")) oo.method = RQ_OVERALL_SEARCH;
            else return rq_cli_bad_value(&p, "unknown --overall method", v, methods, 3);
            break;
        case K_OCCUPIED: occupied = v; break;
        case 'j':
            if ((nthreads = rq_cli_jobs(&p, v)) < 0) return 2;
            break;
        case K_RESTARTS:
        case K_SAMPLES:
        case K_SEED:
            if (parse_count(p.spelled, v, key == K_SEED ? 9007199254740992.0 : 1e6, &n) != 0) return 2;
            if (key == K_RESTARTS) oo.restarts = (unsigned)(n ? n : 1);
            else if (key == K_SAMPLES) oo.samples = (unsigned)(n ? n : 1);
            else oo.seed = n;
            break;
        case K_BUDGET: {
            double d;
            if (rq_cli_parse_double(v, &d) || !(d >= 0) || d > 1e12)
                return rq_cli_usage_error(usage, "--overall-budget needs seconds (0: no limit), got '%s'", v);
            oo.budget_s = d;
            break;
        }
        default:
            if (!file) file = v;
            nfiles++;
        }
    }
    if (!file) return rq_cli_usage_error(usage, "run needs a STUDY file");
    /* several studies, or a study that is a sweep, a population or a tuning:
     * the batch commands, with the same arguments */
    if (nfiles > 1 && nset)
        return rq_cli_usage_error(usage, "--set applies to one study; run the others without it");
    if (nfiles > 1) return rq_cmd_batch(argc, argv);
    {
        rq_session *ks = rq_session_new();
        int sweep = ks && (rq_document_has_key(ks, file, "sweep") || rq_document_has_key(ks, file, "population"));
        int opt = ks && rq_document_has_key(ks, file, "optimize");
        int floor = ks && rq_document_has_key(ks, file, "floor");
        rq_session_free(ks);
        if (floor && !sweep && !opt) {
            if (nset) return rq_cli_usage_error(usage, "--set does not apply to a study of floor records");
            return run_floor(file, outdir, json, &lim);
        }
        if ((sweep || opt) && nset)
            return rq_cli_usage_error(usage, "--set applies to a single evaluation; %s is a %s: put the parameter in "
                                             "its %s section or in the study", file, sweep ? "sweep" : "tuning",
                                      sweep ? "sweep:" : "optimize:");
        if (sweep) return rq_cmd_sweep(argc, argv);
        if (opt) return rq_cmd_optimize(argc, argv);
    }
    rq_session *s = rq_session_new();
    if (!s) return 2;
    rq_cli_limits_apply(&lim, s);
    rq_study *st = NULL;
    /* --set: every argument checked and evaluated before the study loads
     * (which applies them); the paths and values are kept for results.json */
    char **set_path = calloc((size_t)nset + 1, sizeof *set_path);
    double *set_value = calloc((size_t)nset + 1, sizeof *set_value);
    int set_bad = !set_path || !set_value;
    for (int k = 0; set_path && set_value && k < nset; k++) { /* every bad one is reported */
        const char *eq = strchr(sets[k], '=');
        set_path[k] = strndup(sets[k], eq ? (size_t)(eq - sets[k]) : 0);
        if (!set_path[k] || rq_session_set_override_arg(s, file, sets[k], &set_value[k]) != RQ_OK) set_bad = 1;
    }
    if (!set_bad) {
        rq_study_load(s, file, &st);
        if (st && nset && rq_session_check_overrides(s)) {
            rq_study_free(st);
            st = NULL;
        }
    }
    int status = rq_cli_finish(s);
    if (st) status = 0; /* warnings only */
    char *dflt = NULL;
    /* the output directory is checked against the files the study read and
     * locked before the (possibly long) run, so that a second writer into
     * it is refused at once instead of after its work */
    if (st && !outdir) outdir = dflt = default_outdir(file);
    if (st && (!outdir || rq_cli_check_outdir(s, outdir, "run") != 0)) status = 2;
    rq_session_free(s);
    unsigned char *occ = NULL;
    if (st && !status && occupied) {
        occ = malloc(rq_study_seat_count(st) + 1);
        if (!occ || parse_occupied(st, occupied, occ) != 0) status = 2;
    }
    rq_outset *set = NULL;
    char err[512];
    if (st && !status && !(set = rq_outset_begin(outdir, err, sizeof err))) {
        fprintf(stderr, "rideq: error: %s\n", err);
        status = 1;
    }
    if (!st || status) {
        free(occ);
        rq_outset_abort(set);
        rq_study_free(st);
        for (int k = 0; set_path && k < nset; k++) free(set_path[k]);
        free(set_path);
        free(set_value);
        free(dflt);
        return status ? status : 2;
    }
    if (rq_study_wants_overall(st)) overall = 1;
    struct sigaction old_int;
    int caught = overall && catch_sigint(&old_int);
    rq_run_options o;
    rq_run_options_init(&o);
    o.monolithic = mono;
    o.keep_partial = 1;
    o.nthreads = nthreads;
    o.occupied = occ;
    rq_results *r = NULL;
    rq_overall *ov = NULL;
    int exit_status = 0;
    rq_status rc = rq_study_run(st, &o, &r, err, sizeof err);
    free(occ);
    if (rc == RQ_ERR_NUMERIC && r) {
        partial_result(r, st, file, outdir, (size_t)nset, set_path, set_value);
        exit_status = 1;
        goto done;
    }
    if (rc != RQ_OK) {
        fprintf(stderr, "%s: error: %s\n", file, err[0] ? err : rq_status_string(rc));
        exit_status = rc == RQ_ERR_NUMERIC ? 1 : 2;
        goto done;
    }
    if (overall && !atomic_load(&interrupted)) {
        int tty = isatty(STDERR_FILENO);
        oo.nthreads = nthreads;
        oo.progress = tty ? show_progress : NULL;
        oo.stop = stop_requested;
        choice_ctx cc = {tty, oo.exhaustive_max};
        oo.chosen = show_choice;
        oo.ctx = &cc;
        rc = rq_overall_run(st, &oo, &ov, err, sizeof err);
        if (tty) fprintf(stderr, "\r%100s\r", "");
        if (rc != RQ_OK) {
            fprintf(stderr, "%s: error: %s\n", file, err[0] ? err : rq_status_string(rc));
            exit_status = rc == RQ_ERR_NUMERIC ? 1 : 2;
            goto done;
        }
        if (tty && !rq_overall_interrupted(ov)) {
            rq_overall_stats t;
            rq_overall_get_stats(ov, &t);
            fprintf(stderr, "overall rating: %.0f distributions in %.3g s (%.0f ns each, %d thread%s)\n",
                    t.distributions, t.seconds, t.ns_per_distribution, t.nthreads, t.nthreads == 1 ? "" : "s");
        }
    }
    if (atomic_load(&interrupted) || (ov && rq_overall_interrupted(ov))) {
        fprintf(stderr, "rideq: interrupted: no results written\n");
        exit_status = 130;
        goto done;
    }
    if (ov) rq_results_set_overall(r, ov);
    rq_results_set_overrides(r, (size_t)nset, (const char *const *)set_path, set_value);
    if (json) rq_results_print_json(r, stdout);
    else rq_results_print_table(r, stdout);
    {
        const char *stage = rq_outset_dir(set);
        rq_status wr = rq_results_write(r, stage);
        if (wr != RQ_OK) {
            fprintf(stderr, "rideq: error: cannot write results to '%s': %s\n", outdir,
                    wr == RQ_ERR_NUMERIC ? "a non-finite number in the results" : strerror(errno));
            exit_status = 1;
        } else {
            int report_ok = 0;
            if (!no_report) {
                char rerr[512] = "";
                rq_report_options ro;
                rq_report_options_init(&ro);
                ro.nthreads = nthreads;
                if (rq_report_write(r, &ro, stage, rerr, sizeof rerr) != RQ_OK) {
                    fprintf(stderr, "rideq: error: cannot write the report to '%s': %s\n", outdir, rerr);
                    exit_status = 1;
                } else {
                    report_ok = 1;
                }
            }
            /* all of the set or none of it: a failed report leaves the
             * previous set as it was */
            if (!exit_status) {
                rq_outset *done = set;
                set = NULL;
                if (rq_outset_commit(done, err, sizeof err) != RQ_OK) {
                    fprintf(stderr, "rideq: error: %s\n", err);
                    exit_status = 1;
                } else {
                    /* a partial result of an earlier failed run no longer applies */
                    size_t n = strlen(outdir) + 32;
                    char *pp = malloc(n);
                    if (pp) snprintf(pp, n, "%s/results.partial.json", outdir);
                    if (pp) remove(pp);
                    free(pp);
                }
            }
            if (!json && !exit_status) {
                printf("\nwrote %s/results.json, %s/seats.csv", outdir, outdir);
                if (ov) printf(", %s/overall.csv", outdir);
                if (report_ok) printf(", %s/report.html", outdir);
                printf("\n");
            }
        }
    }
done:
    rq_outset_abort(set);
    if (caught) sigaction(SIGINT, &old_int, NULL);
    for (int k = 0; k < nset; k++) free(set_path[k]);
    free(set_path);
    free(set_value);
    free(dflt);
    rq_results_free(r);
    rq_overall_free(ov);
    rq_study_free(st);
    return exit_status;
}
