/*
 * bench_stability.c — the closed-loop pole check of active devices
 * (runtime/stability.c, docs/theory.md "Closed-loop stability") against the
 * plant's own poles, on the seeded benchmark plants of bench/gen_plant.py
 * (n = 500, 1000, 2000 states; BENCH=smoke: 200) with the example
 * helicopter's ten occupied seats and a 2 x 2 non-collocated controller of
 * 5 states.  Reported: CPU and wall seconds of rq_closed_loop_poles (the
 * closed-loop matrix, N = n + seats' + controller's states, and its
 * eigenvalues by dgeev) and of rq_plant_poles (the plant alone), and N.
 * Output: CSV "metric,value,unit".
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "results.h"
#include "stability.h"
#include "study.h"

static double now(clockid_t c)
{
    struct timespec t;
    clock_gettime(c, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
    const char *b = getenv("BENCH");
    int smoke = b && !strcmp(b, "smoke");
    size_t sizes[3] = {500, 1000, 2000}, nsz = smoke ? 1 : 3;
    if (smoke) sizes[0] = 200;
    char dir[] = "/tmp/rq-bench-stab-XXXXXX", cwd[512];
    if (!mkdtemp(dir) || !getcwd(cwd, sizeof cwd)) return 1;
    printf("metric,value,unit\n");
    for (size_t k = 0; k < nsz; k++) {
        size_t n = sizes[k];
        char cmd[1024], path[600];
        snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/bench/gen_plant.py --n %zu --out %s --no-mtx >/dev/null", cwd,
                 n, dir);
        if (system(cmd) != 0) return 1;
        snprintf(path, sizeof path, "%s/s%zu.yaml", dir, n);
        FILE *f = fopen(path, "w");
        if (!f) return 1;
        fprintf(f,
                "rideq: 1\nkind: study\nplant: plant-n%zu.yaml\nloads: %s/examples/helicopter/loads.yaml\n"
                "seatmap: %s/examples/helicopter/seats.yaml\nconfigurations:\n  baseline: {}\n  vfb:\n    devices:\n"
                "      - name: vfb\n        sensors: [{channel: CBN1R.z, quantity: velocity}, "
                "{channel: CBN2L.z, quantity: acceleration}]\n"
                "        actuators: [strut_fl_bot, strut_ar_bot]\n        transfer:\n"
                "          num: [[[500], [0, 2]], [[300, 0], [5]]]\n"
                "          den: [[[1, 60], [1, 20, 40000]], [[1, 100], [1, 20]]]\nbaseline: baseline\n",
                n, cwd, cwd);
        fclose(f);
        rq_session *s = rq_session_new();
        rq_study *st = NULL;
        if (rq_study_load(s, path, &st) != RQ_OK) {
            rq_session_print_diagnostics(s, stderr, 0);
            return 1;
        }
        rq_session_free(s);
        unsigned char occ[64];
        memset(occ, 1, sizeof occ);
        rq_stability sb;
        char err[512];
        double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
        if (rq_closed_loop_poles(st, 1, occ, &sb, err, sizeof err) != RQ_OK) {
            fprintf(stderr, "%s\n", err);
            return 1;
        }
        double w1 = now(CLOCK_MONOTONIC), c1 = now(CLOCK_PROCESS_CPUTIME_ID);
        rq_status ps;
        rq_cplx *p = malloc(n * sizeof *p);
        size_t np = rq_plant_poles(st->plant, p, n, &ps);
        double w2 = now(CLOCK_MONOTONIC), c2 = now(CLOCK_PROCESS_CPUTIME_ID);
        free(p);
        printf("closed_loop_states_n%zu,%zu,states\n", n, sb.n);
        printf("closed_loop_wall_n%zu,%.3f,s\nclosed_loop_cpu_n%zu,%.3f,s\n", n, w1 - w0, n, c1 - c0);
        printf("plant_poles_wall_n%zu,%.3f,s\nplant_poles_cpu_n%zu,%.3f,s\n", n, w2 - w1, n, c2 - c1);
        printf("closed_loop_min_damping_n%zu,%.6g,1\nplant_poles_n%zu,%zu,poles\n", n, sb.min_zeta, n, np);
        fflush(stdout);
        rq_study_free(st);
        snprintf(cmd, sizeof cmd, "rm -f %s/plant-n%zu.* %s", dir, n, path);
        if (system(cmd) != 0) return 1;
    }
    rmdir(dir);
    return 0;
}
