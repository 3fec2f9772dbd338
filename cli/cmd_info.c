/*
 * cmd_info.c — `rideq info FILE...`: describe files of any kind (a plant's
 * channels and order, a network's ports, nodes, params and modes, a seat
 * map's seats, a loads file's harmonics, a study's configurations, devices
 * and seats), as text or, with --json, one JSON document per file
 * (schemas/info.schema.json; several files: an array).  The description is
 * the library's (rq_document_info).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] = "usage: rideq info [--json] [--set PATH=VALUE]... [--max-errors N] [--limit NAME=N]... FILE...";

static const rq_cli_help help = {
    usage,
    "Describe each FILE, whatever its kind, as a run would use it (the file is\n"
    "loaded, validated and compiled first; params are shown evaluated):\n"
    "  plant    form, states, inputs and outputs (channels) with their quantities,\n"
    "           and the ports (channels that are both) where devices and seats attach\n"
    "  network  ports, nodes, params, outputs, DOFs, states, and the modes with the\n"
    "           ports held fixed (count, lowest and highest frequency, rigid-body modes)\n"
    "  seatmap  the seat and occupant networks, the rating point, and every seat:\n"
    "           role, floor channel, position at [x, y] (the seat map picture)\n"
    "  loads    the harmonics: frequency and the channels they force\n"
    "  study    the plant, loads and seat map it references, its params and\n"
    "           baseline, every configuration with its devices (network file and the\n"
    "           plant channels each port attaches to), and the seats",
    "  --json       one JSON document per FILE (an array for several), of the shape\n"
    "               schemas/info.schema.json\n"
    "  -h, --help   this text\n",
    1,
    "  0  every file was described\n"
    "  2  a file does not load (its diagnostics are printed), or bad usage\n",
    "  rideq info examples/helicopter/plant.yaml\n"
    "  rideq info examples/helicopter/study.yaml --json\n",
};

int rq_cmd_info(int argc, char **argv)
{
    static const rq_cli_opt opts[] = {RQ_CLI_OPT_HELP, {"json", RQ_CLI_K_JSON, RQ_CLI_NOARG},
                                      {"set", RQ_CLI_K_SET, RQ_CLI_ARG}, RQ_CLI_OPT_LIMITS, {0}};
    int json = 0, nfiles = 0, status = 0, nset = 0;
    char **files = calloc((size_t)argc + 1, sizeof *files);
    const char **sets = calloc((size_t)argc + 1, sizeof *sets);
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, usage);
    if (!files || !sets) {
        free(files);
        free(sets);
        return 2;
    }
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        int used = rq_cli_limits_option(&lim, key, p.arg, usage);
        if (used < 0 || key == RQ_CLI_ERROR) {
            free(files);
            free(sets);
            return 2;
        }
        if (used) continue;
        if (key == 'h') {
            rq_cli_print_help(&help);
            free(files);
            free(sets);
            return 0;
        }
        if (key == RQ_CLI_K_JSON) json = 1;
        else if (key == RQ_CLI_K_SET) sets[nset++] = p.arg;
        else files[nfiles++] = (char *)p.arg;
    }
    if (!nfiles || (nset && nfiles > 1)) {
        free(files);
        free(sets);
        return rq_cli_usage_error(usage, nfiles ? "--set applies to one study" : "info needs a FILE");
    }
    if (json && nfiles > 1) printf("[\n");
    for (int i = 0; i < nfiles; i++) {
        rq_session *s = rq_session_new();
        if (!s) {
            fprintf(stderr, "rideq: out of memory\n");
            status = 2;
            break;
        }
        rq_cli_limits_apply(&lim, s);
        if (!json && i) printf("\n");
        if (json && i) printf(",\n");
        rq_status rc = RQ_OK;
        for (int k = 0; k < nset; k++) {
            double v;
            if (rq_session_set_override_arg(s, files[i], sets[k], &v) != RQ_OK) rc = RQ_ERR_INPUT;
        }
        if (rc == RQ_OK) rc = rq_document_info(s, files[i], json, stdout);
        if (rc == RQ_OK && nset && rq_session_check_overrides(s)) rc = RQ_ERR_INPUT;
        int st = rq_cli_finish(s);
        if (rc == RQ_ERR_NOMEM) fprintf(stderr, "rideq: out of memory\n");
        if (rc != RQ_OK) {
            if (json) printf("null\n"); /* the array keeps one entry per file */
            st = st ? st : rc == RQ_ERR_INPUT ? 2 : 1;
        }
        if (st > status) status = st;
        rq_session_free(s);
    }
    if (json && nfiles > 1) printf("]\n");
    free(files);
    free(sets);
    return status;
}
