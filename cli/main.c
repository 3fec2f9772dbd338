/*
 * main.c — the rideq command: dispatch to subcommands.
 *
 * Exit status: 0 ok, 1 a run that cannot produce trustworthy numbers,
 * 2 bad input or usage.  Diagnostics go to stderr, results to stdout.
 */
#include <stdio.h>
#include <string.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli.h"

static const char usage[] = "usage: rideq [--help] [--version] COMMAND [ARGS...]";

static const struct {
    const char *name;
    int (*fn)(int, char **);
    const char *what;
} commands[] = {
    {"check", rq_cmd_check, "validate files; print diagnostics, nothing when clean"},
    {"compile", rq_cmd_compile, "compile a network to state space; summary and modes"},
    {"frf", rq_cmd_frf, "frequency response of a network"},
    {"export", rq_cmd_export, "write a plant as a state space (MAT-file or Matrix Market)"},
    {"run", rq_cmd_run, "evaluate a study: couple devices and occupants, rate every seat"},
    {"iso", rq_cmd_iso, "ISO 2631 weightings; rate measured acceleration data"},
    {"sweep", rq_cmd_sweep, "evaluate a study's sweep or population (resumable, shardable)"},
    {"optimize", rq_cmd_optimize, "tune parameters to minimise a result (NLopt BOBYQA/COBYLA)"},
    {"merge", rq_cmd_merge, "merge the shard directories of a sweep"},
    {"batch", rq_cmd_batch, "evaluate many studies in parallel; failures do not stop the others"},
};

static void help(FILE *out)
{
    fprintf(out, "%s\n\nrideq %s: helicopter ride quality per ISO 2631-1.\n\ncommands:\n", usage,
            rq_version());
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(out, "  %-9s %s\n", commands[i].name, commands[i].what);
    fprintf(out, "\n'rideq COMMAND --help' describes one command.\n"
                 "Exit status: 0 ok, 1 numerical or run failure, 2 bad input or usage.\n");
}

/* The process is the command's, so the command (not the library) sets what
 * is process-wide: the BLAS on one thread, so that results are the same
 * bytes on every core count (rq_blas_set_threads in rideq.h), and glibc's
 * heap kept: every sweep point builds and frees a session arena and its
 * matrices, and with the defaults each free handed memory back to the
 * kernel (the heap top above 128 KiB, every block above the mmap threshold)
 * and the next point faulted it in again — half of a small point's time
 * went to brk, munmap and page faults.  Setting the trim threshold freezes
 * glibc's otherwise adaptive mmap threshold at 128 KiB, so that one is set
 * too (32 MiB, glibc's largest default: bigger blocks are rare). */
static void configure_process(void)
{
    rq_blas_set_threads(1);
#if defined(M_TRIM_THRESHOLD) && defined(M_MMAP_THRESHOLD)
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

int main(int argc, char **argv)
{
    configure_process();
    if (argc < 2) {
        fprintf(stderr, "rideq: no command given\n%s\n", usage);
        return 2;
    }
    const char *cmd = argv[1];
    if (rq_cli_is_help(cmd)) {
        help(stdout);
        return 0;
    }
    if (strcmp(cmd, "--version") == 0 || strcmp(cmd, "-V") == 0) {
        printf("rideq %s\n", rq_version());
        return 0;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(cmd, commands[i].name) == 0) return commands[i].fn(argc - 1, argv + 1);
    if (cmd[0] == '-') fprintf(stderr, "rideq: unknown option '%s'\n%s\n", cmd, usage);
    else fprintf(stderr, "rideq: unknown command '%s'\n%s\n", cmd, usage);
    return 2;
}
