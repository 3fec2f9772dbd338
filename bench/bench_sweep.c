/*
 * bench_sweep.c — throughput of a sweep on the example helicopter.
 *
 * examples/helicopter/sweep-msa.yaml (5 tuning masses x 9 tuning
 * frequencies = 45 points, each a full study evaluation: plant, seats,
 * four configurations, ISO ratings) evaluated from scratch into a fresh
 * directory with 1 and with 2 threads; reports points per second (wall
 * clock) and CPU seconds per point, and checks that both runs wrote the
 * same sweep.csv.  BENCH=smoke evaluates the first 6 points only.  Output:
 * CSV metric,value,unit on stdout.
 */
#include <stdio.h>
#ifdef __GLIBC__
#include <malloc.h> /* after a libc header: __GLIBC__ comes from <features.h> */
#endif
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "rideq.h"
#include "sweep.h"

static double cpu_s(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
           1e-6 * (double)ru.ru_stime.tv_usec;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *buf = malloc(1 << 22);
    size_t n = buf ? fread(buf, 1, (1 << 22) - 1, f) : 0;
    fclose(f);
    if (buf) buf[n] = '\0';
    return buf;
}

int main(void)
{
    /* what the rideq command does at start (cli/main.c): the BLAS on one
     * thread and glibc's heap trim threshold raised, so that the points'
     * session arenas are not handed back to the kernel after every point */
    rq_blas_set_threads(1);
#if defined(M_TRIM_THRESHOLD) && defined(M_MMAP_THRESHOLD)
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
    const char *mode = getenv("BENCH");
    int smoke = mode && !strcmp(mode, "smoke");
    rq_session *s = rq_session_new();
    rq_batch *b = NULL;
    if (rq_batch_load(s, "examples/helicopter/sweep-msa.yaml", &b) != RQ_OK) {
        rq_session_print_diagnostics(s, stderr, 0);
        return 1;
    }
    rq_session_free(s);
    if (smoke && b->npoints > 6) b->npoints = 6;
    char tmpl[] = "/tmp/rideq-bench-sweep-XXXXXX";
    if (!mkdtemp(tmpl)) return 1;
    printf("metric,value,unit\nmode,%s,\npoints,%zu,\n", smoke ? "smoke" : "full", b->npoints);
    char *csv[2] = {NULL, NULL};
    for (int t = 1; t <= 2; t++) {
        char dir[128], cmd[160];
        snprintf(dir, sizeof dir, "%s/t%d", tmpl, t);
        rq_batch_options o;
        rq_batch_options_init(&o);
        o.nthreads = t;
        rq_batch_report rep;
        char err[512];
        double c0 = cpu_s();
        if (rq_sweep_run(b, dir, &o, &rep, err, sizeof err) != RQ_OK || rep.failed || rep.computed != b->npoints) {
            fprintf(stderr, "bench_sweep: %s\n", err);
            return 1;
        }
        double cpu = cpu_s() - c0;
        printf("points_per_s_%d_thread%s,%.4g,points/s\n", t, t > 1 ? "s" : "", (double)rep.computed / rep.seconds);
        printf("seconds_%d_thread%s,%.4g,s\n", t, t > 1 ? "s" : "", rep.seconds);
        printf("cpu_s_per_point_%d_thread%s,%.4g,s\n", t, t > 1 ? "s" : "", cpu / (double)rep.computed);
        snprintf(cmd, sizeof cmd, "%s/sweep.csv", dir);
        csv[t - 1] = slurp(cmd);
    }
    int same = csv[0] && csv[1] && !strcmp(csv[0], csv[1]);
    printf("same_csv_1_and_2_threads,%d,\n", same);
    printf("online_cpus,%ld,\n", sysconf(_SC_NPROCESSORS_ONLN));
    char cmd[160];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpl);
    if (system(cmd) != 0) fprintf(stderr, "bench_sweep: could not remove %s\n", tmpl);
    free(csv[0]);
    free(csv[1]);
    rq_batch_free(b);
    return same ? 0 : 1;
}
