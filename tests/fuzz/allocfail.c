/*
 * allocfail.c — the allocation-failure sweep (SQLite's "fail the N-th
 * malloc" loop) over whole files, built with AddressSanitizer by `make
 * fuzz-build` and run by tests/fuzz/run.sh.
 *
 * For each FILE the compile path runs once to count its allocations (every
 * one goes through runtime/mem.c), then once per N = 1, 2, ... with the N-th
 * allocation failing (rq_alloc_fail_at).  Each run must end with the status
 * of the clean run or with RQ_ERR_NOMEM reported on the session ("out of
 * memory"), never a crash; LeakSanitizer checks at exit that no run leaked
 * (so a leak on any unwinding path fails the sweep).  The compile path of a
 * file is chosen by its kind:
 *
 *   network  rq_check_file, then rq_network_compile_file
 *   study    rq_check_file, then rq_study_load (and rq_study_run with --run,
 *            keeping partial results)
 *   other    rq_check_file
 *
 * usage: allocfail [--run] [--budget N] FILE...
 *   --budget N  at most about N runs per file: every N from 1 to N/2, then
 *               N/2 more spread evenly over the rest (default 0: every N;
 *               a study has tens of thousands of allocations)
 *   --show N    fail allocation N only and print the diagnostics (debugging)
 * Prints one line per file: allocations, runs, how many ended in NOMEM.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"
#include "rideq.h"

enum { K_OTHER, K_NETWORK, K_STUDY };

static int file_kind(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return K_OTHER;
    char line[512];
    int kind = K_OTHER;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "kind:", 5) != 0) continue;
        if (strstr(line, "network")) kind = K_NETWORK;
        else if (strstr(line, "study")) kind = K_STUDY;
        break;
    }
    fclose(f);
    return kind;
}

static int do_run;
static char err_text[256];
static FILE *diag_out; /* --show: where diagnostics go (default /dev/null) */

/* One pass over the compile path of path; returns the worst status. */
static rq_status pass(const char *path, int kind)
{
    FILE *null = diag_out ? diag_out : fopen("/dev/null", "w");
    err_text[0] = '\0';
    rq_session *s = rq_session_new();
    if (!s) {
        if (null && null != diag_out) fclose(null);
        return RQ_ERR_NOMEM;
    }
    rq_status st = rq_check_file(s, path);
    if (null) rq_session_print_diagnostics(s, null, 0);
    if (st == RQ_ERR_NOMEM && rq_session_error_count(s) == 0) {
        fprintf(stderr, "allocfail: %s: RQ_ERR_NOMEM from rq_check_file without a diagnostic\n", path);
        abort();
    }
    rq_session_free(s);
    if (st != RQ_OK || kind == K_OTHER) {
        if (null && null != diag_out) fclose(null);
        return st;
    }
    s = rq_session_new();
    if (!s) {
        if (null && null != diag_out) fclose(null);
        return RQ_ERR_NOMEM;
    }
    if (kind == K_NETWORK) {
        rq_network *net = NULL;
        st = rq_network_compile_file(s, path, &net);
        if ((st == RQ_OK) != (net != NULL)) {
            fprintf(stderr, "allocfail: %s: status %d with network %p\n", path, (int)st, (void *)net);
            abort();
        }
        rq_network_free(net);
    } else {
        rq_study *study = NULL;
        st = rq_study_load(s, path, &study);
        if (st == RQ_OK && do_run) {
            rq_run_options o;
            rq_run_options_init(&o);
            o.nthreads = 1;     /* the failure counter is process-global */
            o.keep_partial = 1; /* and the partial-result path of a failing configuration */
            rq_results *res = NULL;
            st = rq_study_run(study, &o, &res, err_text, sizeof err_text);
            rq_results_free(res);
        }
        rq_study_free(study);
    }
    if (null) rq_session_print_diagnostics(s, null, 0);
    rq_session_free(s);
    if (null && null != diag_out) fclose(null);
    if (diag_out && st != RQ_OK && err_text[0]) fprintf(diag_out, "run: %s\n", err_text);
    return st;
}

int main(int argc, char **argv)
{
    long budget = 0, show = 0;
    int bad = 0, nfiles = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--run")) {
            do_run = 1;
            continue;
        }
        if (!strcmp(argv[i], "--show") && i + 1 < argc) {
            show = atol(argv[++i]);
            continue;
        }
        if (!strcmp(argv[i], "--budget") && i + 1 < argc) {
            budget = atol(argv[++i]);
            if (budget < 2) budget = 0;
            continue;
        }
        const char *path = argv[i];
        int kind = file_kind(path);
        if (show > 0) {
            diag_out = stdout;
            rq_alloc_fail_at(show);
            rq_status st = pass(path, kind);
            printf("allocfail %s: failing allocation %ld: %s (%ld allocations)\n", path, show,
                   rq_status_string(st), rq_alloc_count());
            rq_alloc_fail_at(0);
            diag_out = NULL;
            nfiles++;
            continue;
        }
        rq_alloc_fail_at(0);
        rq_status clean = pass(path, kind);
        long total = rq_alloc_count();
        long runs = 0, nomem = 0, same = 0;
        long head = budget && total > budget ? budget / 2 : total;
        double step = budget && total > budget ? (double)(total - head) / (double)(budget - head) : 1.0;
        for (long k = 1;; k++) {
            long n = k <= head ? k : head + (long)((double)(k - head) * step);
            if (n > total) break;
            rq_alloc_fail_at(n);
            rq_status st = pass(path, kind);
            rq_alloc_fail_at(0);
            runs++;
            if (st == RQ_ERR_NOMEM) nomem++;
            else if (st == clean) same++;
            else {
                fprintf(stderr, "allocfail: %s: failing allocation %ld of %ld gave status %d (%s), "
                                "clean run %d (%s)\n",
                        path, n, total, (int)st, rq_status_string(st), (int)clean, rq_status_string(clean));
                bad++;
            }
        }
        printf("allocfail %-50s %6ld allocations, %6ld runs: %ld out of memory, %ld unaffected (clean: %s)\n",
               path, total, runs, nomem, same, rq_status_string(clean));
        fflush(stdout);
        nfiles++;
    }
    if (nfiles == 0) {
        fprintf(stderr, "usage: allocfail [--run] [--stride K] FILE...\n");
        return 2;
    }
    return bad ? 1 : 0;
}
