/*
 * bench_iso.c — throughput and memory of ISO 2631 rating of measured data.
 *
 * Rates one hour of 3-axis data at 1 kHz (10.8 M samples) with the
 * configuration `rideq iso rate` uses for a seated comfort rating (Wd, Wd,
 * Wk and Wf on z for the sickness dose), generated on the fly in blocks so
 * the data never sit in memory; reports samples per second (input samples,
 * one core) and the peak resident set after a 6-minute and after the
 * 1-hour run, which must be equal if memory does not grow with length.
 * Then the CSV path end to end (parsing included) on a generated file.
 * BENCH=smoke runs 1 minute and a small file.  Output: CSV
 * metric,value,unit on stdout.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "rideq.h"

#define BLOCK 4096

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long peak_rss_kib(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

static unsigned long long rng = 88172645463325252ull;
static double noise(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * (1.0 / 9007199254740992.0) - 0.5;
}

/* frames of x, y, z at fs starting at frame i0 */
static void gen(double *buf, size_t i0, size_t m, double fs)
{
    for (size_t j = 0; j < m; j++) {
        double t = (double)(i0 + j) / fs;
        buf[3 * j] = 0.05 * sin(2 * M_PI * 25 * t) + 0.02 * noise();
        buf[3 * j + 1] = 0.03 * sin(2 * M_PI * 5 * t + 1) + 0.02 * noise();
        buf[3 * j + 2] = 9.81 + 0.2 * sin(2 * M_PI * 25 * t) + 0.05 * sin(2 * M_PI * 4 * t) + 0.03 * noise();
    }
}

/* Rate seconds of data; returns the time spent in the rater. */
static double run(double seconds, double fs, size_t nch, double *aw_z)
{
    static const rq_weighting w[4] = {RQ_W_D, RQ_W_D, RQ_W_K, RQ_W_F};
    static double in[3 * BLOCK], fr[4 * BLOCK];
    rq_iso_rater *r;
    if (rq_iso_rater_new(nch, w, fs, NULL, &r) != RQ_OK) {
        fprintf(stderr, "bench_iso: cannot make the rater\n");
        exit(1);
    }
    size_t n = (size_t)(seconds * fs);
    double spent = 0;
    for (size_t i = 0; i < n; i += BLOCK) {
        size_t m = n - i < BLOCK ? n - i : BLOCK;
        gen(in, i, m, fs);
        const double *src = in;
        if (nch == 4) {
            for (size_t j = 0; j < m; j++) {
                fr[4 * j] = in[3 * j];
                fr[4 * j + 1] = in[3 * j + 1];
                fr[4 * j + 2] = fr[4 * j + 3] = in[3 * j + 2];
            }
            src = fr;
        }
        double t0 = now();
        rq_iso_rater_push(r, src, m);
        spent += now() - t0;
    }
    rq_iso_metrics m;
    rq_iso_rater_metrics(r, 2, &m);
    *aw_z = m.a_w;
    rq_iso_rater_free(r);
    return spent;
}

int main(void)
{
    /* as the rideq command does at start (rideq.h, rq_blas_set_threads) */
    rq_blas_set_threads(1);
    const char *mode = getenv("BENCH");
    int smoke = mode && strcmp(mode, "smoke") == 0;
    double fs = 1000, hour = smoke ? 60 : 3600, part = hour / 10;
    double aw;
    printf("metric,value,unit\n");
    printf("mode,%s,\n", smoke ? "smoke" : "full");

    double t = run(part, fs, 3, &aw); /* warm-up: the allocator's first pages */
    t = run(part, fs, 3, &aw);
    long rss_short = peak_rss_kib();
    printf("rss_after_%.0f_s,%ld,KiB\n", part, rss_short);
    t = run(hour, fs, 3, &aw);
    long rss_long = peak_rss_kib();
    double samples = 3 * hour * fs;
    printf("rate_3ch_samples_per_s,%.4g,samples/s\n", samples / t);
    printf("rate_3ch_seconds,%.4g,s\n", t);
    printf("rss_after_%.0f_s,%ld,KiB\n", hour, rss_long);
    printf("rss_growth,%ld,KiB (%.0f s vs %.0f s of data)\n", rss_long - rss_short, hour, part);
    t = run(hour, fs, 4, &aw);
    printf("rate_cli_set_samples_per_s,%.4g,samples/s (3 axes + Wf on z)\n", samples / t);
    printf("check_a_w_z,%.6g,m/s^2\n", aw);

    /* CSV end to end: a generated file in the temporary directory */
    const char *tmp = getenv("TMPDIR");
    char path[512];
    snprintf(path, sizeof path, "%s/rq_bench_iso_XXXXXX", tmp && *tmp ? tmp : "/tmp");
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) {
        fprintf(stderr, "bench_iso: cannot write a temporary file\n");
        return 1;
    }
    size_t rows = (size_t)((smoke ? 10 : 600) * fs);
    fprintf(f, "t,x,y,z\n");
    static double in[3 * BLOCK];
    for (size_t i = 0; i < rows; i += BLOCK) {
        size_t m = rows - i < BLOCK ? rows - i : BLOCK;
        gen(in, i, m, fs);
        for (size_t j = 0; j < m; j++)
            fprintf(f, "%.3f,%.9g,%.9g,%.9g\n", (double)(i + j) / fs, in[3 * j], in[3 * j + 1], in[3 * j + 2]);
    }
    fclose(f);
    rq_iso_rate_request req;
    rq_iso_rate_request_init(&req);
    rq_iso_report *rep = calloc(1, sizeof *rep);
    rq_session *s = rq_session_new();
    double t0 = now();
    rq_status st = rq_iso_rate_csv(s, path, &req, rep);
    double tc = now() - t0;
    unlink(path);
    if (st != RQ_OK) {
        rq_session_print_diagnostics(s, stderr, 0);
        return 1;
    }
    printf("csv_rows_per_s,%.4g,rows/s (parse and rate %zu rows of t x y z)\n", (double)rows / tc, rows);
    printf("rss_final,%ld,KiB\n", peak_rss_kib());
    rq_session_free(s);
    free(rep);
    return 0;
}
