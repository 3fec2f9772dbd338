/*
 * cmd_compile.c — `rideq compile FILE [--json] [-o OUT]`: compile a network
 * to state space; print states, ports, outputs and the modes with the ports
 * held fixed.  The --json shape is schemas/compile.output.schema.json; -o
 * writes OUT.json (the same document), OUT.mat or OUT_{A,B,C,D}.mtx.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] = "usage: rideq compile FILE [--json] [-o OUT.json|OUT.mat|OUT.mtx] [--max-errors N] [--limit NAME=N]...";

static const rq_cli_help help = {
    usage,
    "Compile a `kind: network` file: assemble M, C, K, condense massless\n"
    "spring-only nodes, and form the state space x' = A x + B u, y = C x + D u\n"
    "(inputs: port displacements, velocities and the accelerations needed;\n"
    "outputs: port forces, then the declared outputs).  Prints the modes with\n"
    "the ports held fixed: frequency |lambda|/2pi and damping -Re(lambda)/|lambda|.\n"
    "For any other kind of file (plant, study, seat map, loads) see `rideq info`.",
    "  --json        print the summary and matrices as JSON\n"
    "                (schemas/compile.output.schema.json)\n"
    "  -o, --output OUT\n"
    "                also write the matrices: OUT.json (the --json document),\n"
    "                OUT.mat (MATLAB: A B C D inputs outputs states),\n"
    "                OUT.mtx (Matrix Market: OUT_A.mtx OUT_B.mtx OUT_C.mtx OUT_D.mtx)\n"
    "  -h, --help    this text\n",
    1,
    "  0  success\n"
    "  1  a numerical or write failure\n"
    "  2  bad input or usage\n",
    "  rideq compile examples/seats/paper-seat.yaml\n"
    "  rideq compile examples/absorbers/den-hartog-absorber.yaml --json\n",
};

static void json_matrix(rq_jsonw *w, const char *key, const double *a, size_t rows, size_t cols,
                        size_t ld)
{
    rq_jsonw_key(w, key);
    rq_jsonw_arr_begin(w, rows == 0);
    for (size_t i = 0; i < rows; i++) rq_jsonw_numarr(w, a + i, cols, ld);
    rq_jsonw_arr_end(w);
}

static void json_strings(rq_jsonw *w, const char *key, const rq_network *net, size_t n,
                         const char *(*get)(const rq_network *, size_t))
{
    rq_jsonw_key(w, key);
    rq_jsonw_arr_begin(w, 1);
    for (size_t i = 0; i < n; i++) rq_jsonw_str(w, get(net, i));
    rq_jsonw_arr_end(w);
}

/* The compile document; returns 0, or -1 when a number was not finite. */
static int write_json(FILE *out, const rq_network *net)
{
    rq_jsonw w;
    rq_jsonw_init(&w, out);
    rq_statespace_view ss;
    rq_network_statespace(net, &ss);
    const rq_net_mode *modes;
    const double *real;
    size_t nm = rq_network_modes(net, &modes), nr = rq_network_real_poles(net, &real);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "name", rq_network_name(net));
    rq_jsonw_kint(&w, "states", (long long)ss.nx);
    json_strings(&w, "ports", net, rq_network_port_count(net), rq_network_port_label);
    rq_jsonw_key(&w, "modes");
    rq_jsonw_arr_begin(&w, nm == 0);
    for (size_t i = 0; i < nm; i++) {
        rq_jsonw_obj_begin(&w);
        rq_jsonw_knum(&w, "frequency_hz", modes[i].frequency_hz);
        rq_jsonw_knum(&w, "damping_ratio", modes[i].damping_ratio);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "real_poles");
    rq_jsonw_numarr(&w, real, nr, 1);
    rq_jsonw_kint(&w, "rigid_body_modes", (long long)rq_network_rigid_body_modes(net));
    rq_jsonw_kint(&w, "zero_poles", (long long)rq_network_zero_poles(net));
    rq_jsonw_key(&w, "statespace");
    rq_jsonw_obj_begin(&w);
    json_strings(&w, "inputs", net, ss.nu, rq_network_input_name);
    json_strings(&w, "outputs", net, ss.ny, rq_network_output_name);
    json_strings(&w, "state_names", net, ss.nx, rq_network_state_name);
    json_matrix(&w, "A", ss.A, ss.nx, ss.nx, ss.lda);
    json_matrix(&w, "B", ss.B, ss.nx, ss.nu, ss.ldb);
    json_matrix(&w, "C", ss.C, ss.ny, ss.nx, ss.ldc);
    json_matrix(&w, "D", ss.D, ss.ny, ss.nu, ss.ldd);
    rq_jsonw_obj_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    return w.nonfinite ? -1 : 0;
}

static void write_text(FILE *out, const rq_network *net)
{
    rq_statespace_view ss;
    rq_network_statespace(net, &ss);
    size_t np = rq_network_port_count(net);
    fprintf(out, "network %s: %zu state%s, %zu port DOF%s, %zu output%s\n", rq_network_name(net), ss.nx,
            ss.nx == 1 ? "" : "s", np, np == 1 ? "" : "s", ss.ny, ss.ny == 1 ? "" : "s");
    fprintf(out, "ports:  ");
    for (size_t i = 0; i < np; i++) fprintf(out, " %s", rq_network_port_label(net, i));
    fprintf(out, "%s\ninputs: ", np ? "" : " (none: free or grounded network)");
    for (size_t i = 0; i < ss.nu; i++) fprintf(out, " %s", rq_network_input_name(net, i));
    if (ss.nu == 0) fprintf(out, " (none)");
    fprintf(out, "\noutputs:");
    for (size_t i = 0; i < ss.ny; i++)
        fprintf(out, " %s (%s)", rq_network_output_name(net, i),
                rq_net_quantity_name(rq_network_output_quantity(net, i)));
    const rq_net_mode *modes;
    const double *real;
    size_t nm = rq_network_modes(net, &modes), nr = rq_network_real_poles(net, &real);
    fprintf(out, "\nmodes with the ports held fixed:%s\n", nm ? "" : " none");
    if (nm) fprintf(out, "  %4s %14s %12s\n", "#", "frequency_Hz", "damping");
    for (size_t i = 0; i < nm; i++)
        fprintf(out, "  %4zu %14.6g %12.6g\n", i + 1, modes[i].frequency_hz, modes[i].damping_ratio);
    if (nr) {
        fprintf(out, "real poles (1/s):");
        for (size_t i = 0; i < nr; i++) fprintf(out, " %.6g", real[i]);
        fprintf(out, "\n");
    }
    fprintf(out, "rigid-body modes: %zu\n", rq_network_rigid_body_modes(net));
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n > m && strcmp(s + n - m, suffix) == 0;
}

/* -o OUT (and OUT_A.mtx ... OUT_D.mtx for .mtx) must not be a file the
 * network was read from: 0, or 2 with the message printed. */
static int check_outputs(const rq_session *s, const char *outpath)
{
    if (!ends_with(outpath, ".mtx")) return rq_cli_check_output(s, outpath);
    size_t n = strlen(outpath) + 8;
    char *p = malloc(n);
    int rc = p ? rq_cli_check_output(s, outpath) : 2;
    for (int k = 0; k < 4 && rc == 0; k++) {
        snprintf(p, n, "%.*s_%c.mtx", (int)(strlen(outpath) - 4), outpath, "ABCD"[k]);
        rc = rq_cli_check_output(s, p);
    }
    free(p);
    return rc;
}

int rq_cmd_compile(int argc, char **argv)
{
    const char *file = NULL, *outpath = NULL;
    int json = 0;
    static const rq_cli_opt opts[] = {RQ_CLI_OPT_HELP, {"json", RQ_CLI_K_JSON, RQ_CLI_NOARG},
                                      {"output", 'o', RQ_CLI_ARG}, RQ_CLI_OPT_LIMITS, {0}};
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, usage);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        int used = rq_cli_limits_option(&lim, key, p.arg, usage);
        if (used < 0 || key == RQ_CLI_ERROR) return 2;
        if (used) continue;
        switch (key) {
        case 'h': rq_cli_print_help(&help); return 0;
        case RQ_CLI_K_JSON: json = 1; break;
        case 'o': outpath = p.arg; break;
        default:
            if (file) return rq_cli_usage_error(usage, "compile takes one FILE");
            file = p.arg;
        }
    }
    if (!file) return rq_cli_usage_error(usage, "compile needs a FILE");
    if (outpath && !ends_with(outpath, ".json") && !ends_with(outpath, ".mat") && !ends_with(outpath, ".mtx"))
        return rq_cli_usage_error(usage, "-o needs a name ending in .json, .mat or .mtx, got '%s'", outpath);

    rq_session *s = rq_session_new();
    if (!s) {
        fprintf(stderr, "rideq: out of memory\n");
        return 1;
    }
    rq_cli_limits_apply(&lim, s);
    rq_network *net = NULL;
    rq_status st = rq_network_compile_file(s, file, &net);
    int status = rq_cli_finish(s);
    rq_diagnostic d;
    if (st != RQ_OK && rq_session_diagnostic(s, 0, &d) == 0 && !strcmp(d.code, "wrong-kind"))
        fprintf(stderr, "rideq compile: compile takes a network; 'rideq info %s' describes any kind%s\n", file,
                strstr(d.message, "'plant'") ? ", 'rideq export' writes a plant's state space" : "");
    if (st == RQ_OK && outpath && check_outputs(s, outpath) != 0) {
        rq_session_free(s);
        rq_network_free(net);
        return 2;
    }
    rq_session_free(s);
    if (st == RQ_ERR_NOMEM) {
        fprintf(stderr, "rideq: out of memory\n");
        return 1;
    }
    if (st != RQ_OK) return status ? status : 2;

    int rc = 0;
    if (json) {
        if (write_json(stdout, net) != 0) {
            fprintf(stderr, "rideq: %s: the compiled matrices contain non-finite numbers\n", file);
            rc = 1;
        }
    } else {
        write_text(stdout, net);
    }
    if (rc == 0 && outpath) {
        if (ends_with(outpath, ".json")) {
            rq_atomic a;
            FILE *f = rq_atomic_open(&a, outpath);
            if (!f) {
                fprintf(stderr, "rideq: cannot write '%s': %s\n", outpath, strerror(errno));
                rc = 1;
            } else if (write_json(f, net) != 0) {
                rq_atomic_abort(&a);
                rc = 1;
            } else if (rq_atomic_commit(&a) != 0) {
                fprintf(stderr, "rideq: cannot write '%s': %s\n", outpath, strerror(errno));
                rc = 1;
            }
        } else {
            rq_status es = rq_network_export(net, outpath);
            if (es != RQ_OK) {
                fprintf(stderr, "rideq: cannot write '%s': %s\n", outpath,
                        es == RQ_ERR_IO ? strerror(errno) : rq_status_string(es));
                rc = 1;
            }
        }
    }
    rq_network_free(net);
    return rc;
}
