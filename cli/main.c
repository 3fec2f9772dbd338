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

static const char usage[] = "usage: rideq [--help] [--version] COMMAND [ARGS...]\n"
                            "       rideq help [COMMAND]";

static const struct {
    const char *name;
    int (*fn)(int, char **);
    const char *what;
} commands[] = {
    {"check", rq_cmd_check, "validate files; print diagnostics (text or --json), nothing when clean"},
    {"info", rq_cmd_info, "describe a file of any kind: channels, ports, params, seats, devices"},
    {"compile", rq_cmd_compile, "compile a network to state space; summary and modes"},
    {"frf", rq_cmd_frf, "frequency response of a network, a plant or a study configuration"},
    {"export", rq_cmd_export, "write a plant as a state space (MAT-file or Matrix Market)"},
    {"run", rq_cmd_run, "evaluate a study: couple devices and occupants, rate every seat"},
    {"iso", rq_cmd_iso, "ISO 2631 weightings; rate measured acceleration data"},
    {"sweep", rq_cmd_sweep, "evaluate a study's sweep or population (resumable, shardable)"},
    {"optimize", rq_cmd_optimize, "tune parameters to minimise a result (NLopt BOBYQA/COBYLA)"},
    {"merge", rq_cmd_merge, "merge the shard directories of a sweep"},
    {"batch", rq_cmd_batch, "evaluate many studies in parallel; failures do not stop the others"},
    {"help", NULL, "describe rideq or one command (rideq help COMMAND)"},
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

static void help(FILE *out)
{
    fprintf(out, "%s\n\nrideq %s: helicopter ride quality per ISO 2631-1.\n\ncommands:\n", usage,
            rq_version());
    for (size_t i = 0; i < NCOMMANDS; i++) fprintf(out, "  %-9s %s\n", commands[i].name, commands[i].what);
    fprintf(out, "\noptions:\n"
                 "  -h, --help     this text\n"
                 "  -V, --version  the version\n"
                 "\nOptions of every command follow GNU conventions: --name=VALUE or --name VALUE,\n"
                 "any unambiguous prefix of a long name (--js for --json), and -- before operands\n"
                 "that start with '-'.  'rideq help COMMAND' (or 'rideq COMMAND --help')\n"
                 "describes one command.\n"
                 "\nexit status:\n%s"
                 "\nexamples:\n"
                 "  rideq check examples/helicopter/study.yaml\n"
                 "  rideq info examples/helicopter/plant.yaml\n"
                 "  rideq run examples/helicopter/study.yaml -o results\n",
            rq_cli_exit_status_help);
}

static long find_command(const char *name)
{
    for (size_t i = 0; i < NCOMMANDS; i++)
        if (strcmp(name, commands[i].name) == 0) return (long)i;
    return -1;
}

/* "unknown command" with the nearest command name; returns 2 */
static int unknown_command(const char *cmd)
{
    const char *names[NCOMMANDS];
    for (size_t i = 0; i < NCOMMANDS; i++) names[i] = commands[i].name;
    fprintf(stderr, "rideq: unknown command '%s'\n", cmd);
    const char *best = rq_suggest(cmd, names, NCOMMANDS);
    if (best) fprintf(stderr, "rideq: did you mean '%s'?\n", best);
    fprintf(stderr, "%s\n('rideq help' lists the commands)\n", usage);
    return 2;
}

/* `rideq help [COMMAND [SUBCOMMAND]]`: the command's own --help */
static int help_command(int argc, char **argv)
{
    if (argc < 2) {
        help(stdout);
        return 0;
    }
    long c = find_command(argv[1]);
    if (c < 0) return unknown_command(argv[1]);
    if (!commands[c].fn) {
        help(stdout);
        return 0;
    }
    char hflag[] = "--help";
    char *args[4] = {argv[1], NULL, NULL, NULL};
    int n = 1;
    if (argc > 2) args[n++] = argv[2]; /* iso rate */
    args[n++] = hflag;
    return commands[c].fn(n, args);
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
        fprintf(stderr, "rideq: no command given\n%s\n('rideq help' lists the commands)\n", usage);
        return 2;
    }
    const char *cmd = argv[1];
    if (cmd[0] == '-' && cmd[1]) {
        static const rq_cli_opt opts[] = {RQ_CLI_OPT_HELP, {"version", 'V', RQ_CLI_NOARG}, {0}};
        rq_cli_parser p;
        char *args[3] = {"rideq", argv[1], NULL};
        rq_cli_parser_init(&p, 2, args, opts, usage);
        switch (rq_cli_next(&p)) {
        case 'h': help(stdout); return 0;
        case 'V': printf("rideq %s\n", rq_version()); return 0;
        default: return 2;
        }
    }
    long c = find_command(cmd);
    if (c < 0) return unknown_command(cmd);
    if (!commands[c].fn) return help_command(argc - 1, argv + 1);
    return commands[c].fn(argc - 1, argv + 1);
}
