/*
 * cmd_frf.c — `rideq frf FILE --drive PORT ...`: frequency response of a
 * network to a unit acceleration of one port (the others held fixed),
 * computed from the exact dynamic stiffness (not the state space).  Every
 * output is reported per unit drive acceleration: accelerations are
 * transmissibilities, port forces are apparent masses (kg).  The --json
 * shape is schemas/frf.output.schema.json.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
    "usage: rideq frf FILE --drive PORT|INPUT[,...] [--output NAME]... [--config NAME] [--set PATH=VALUE]...\n"
    "                 (--freq F1,F2,... | --from A --to B --points N [--log]) [--json | --csv]\n"
    "                 [--max-errors N] [--limit NAME=N]...";

static const rq_cli_help help = {
    usage,
    "Drive PORT of a network with a unit acceleration (the other ports held\n"
    "fixed) and report each output at each frequency (Hz, > 0): accelerations\n"
    "per unit drive acceleration (transmissibility), velocities in s,\n"
    "displacements in s^2, port forces in kg (PORT.force = apparent mass).\n"
    "Default outputs: all (port forces first, then the declared ones).\n\n"
    "For a plant (kind: plant): a unit force at each INPUT (comma-separated,\n"
    "or 'all'), every output in its quantity per newton.  For a study: the\n"
    "acceleration at every seat's rating point (SEAT.x, SEAT.y, SEAT.z) per\n"
    "newton at INPUT, with the devices of --config (default: the baseline)\n"
    "and every seat occupied, coupled as in `rideq run`.  `rideq info FILE`\n"
    "lists the ports, inputs, outputs and configurations.",
    "  --drive PORT       port label: a node name (1-D) or node.dof (3-D); for\n"
    "                     a plant or study, plant inputs (comma-separated or all)\n"
    "  --output NAME      an output to report (repeatable)\n"
    "  --config NAME      the study configuration (default: its baseline)\n"
    "  --set PATH=VALUE   override a study parameter, as `rideq run --set`\n"
    "  --freq LIST        comma-separated frequencies\n"
    "  --from A --to B --points N [--log]   a linear or logarithmic grid\n"
    "  --json | --csv     machine-readable output (default: a table of\n"
    "                     magnitude and phase; --json:\n"
    "                     schemas/frf.output.schema.json)\n"
    "  -h, --help         this text\n",
    1,
    "  0  success\n"
    "  1  a numerical failure (a frequency on an undamped mode)\n"
    "  2  bad input or usage (an unknown port, output or configuration)\n",
    "  rideq frf examples/seats/paper-seat-occupied.yaml --drive floor --from 0.5 --to 80 --points 50 --log\n"
    "  rideq frf examples/helicopter/study.yaml --drive hub.z --config msa --freq 24.75\n",
};

/* The names of the network's ports or outputs, for "did you mean"; NULL
 * when out of memory. */
static const char **net_names(const rq_network *net, int ports, size_t *n)
{
    *n = ports ? rq_network_port_count(net) : rq_network_output_count(net);
    const char **v = calloc(*n + 1, sizeof *v);
    for (size_t i = 0; v && i < *n; i++) v[i] = ports ? rq_network_port_label(net, i) : rq_network_output_name(net, i);
    return v;
}

/* "FILE has no port 'x'" with every port and the nearest one; 2 */
static int no_such(const rq_cli_parser *p, const rq_network *net, const char *file, int ports, const char *word)
{
    size_t n;
    const char **names = net_names(net, ports, &n);
    char what[512];
    snprintf(what, sizeof what, "%s has no %s", file, ports ? "port" : "output");
    rq_cli_bad_value(p, what, word, names, names ? n : 0);
    free(names);
    return 2;
}

static const char *unit_of(rq_net_quantity q)
{
    switch (q) {
    case RQ_NET_DISPLACEMENT: return "s^2";
    case RQ_NET_VELOCITY: return "s";
    case RQ_NET_ACCELERATION: return "1";
    case RQ_NET_FORCE: return "kg";
    }
    return "";
}

static const char *model_unit(const char *q)
{
    return !strcmp(q, "displacement") ? "m/N" : !strcmp(q, "velocity") ? "m/(N s)" : "m/(N s^2)";
}

/* Plant or study: unit forces at plant inputs (compiler/modelfrf.c). */

/* Port forces whose estimated relative error (rq_network_frf_cond) is
 * beyond RQ_NETWORK_FRF_REL_MAX at some frequency: said, with the
 * frequencies, and 1 (exit 1: no numbers printed rather than wrong ones). */
static int untrusted_forces(const char *file, const rq_network *net, size_t drive, const size_t *sel, size_t nsel,
                            size_t nf, const double *f)
{
    int forces = 0;
    for (size_t k = 0; k < nsel; k++) forces |= rq_network_output_quantity(net, sel[k]) == RQ_NET_FORCE;
    if (!forces) return 0;
    double *cond = malloc((nf ? nf : 1) * sizeof *cond);
    if (!cond || rq_network_frf_cond(net, drive, nf, f, cond, NULL) != RQ_OK) {
        free(cond);
        fprintf(stderr, "rideq: %s: cannot estimate the condition of the port forces\n", file);
        return 1;
    }
    size_t bad = 0, worst = 0;
    double lo = 0, hi = 0;
    for (size_t k = 0; k < nf; k++) {
        if (!(cond[k] * DBL_EPSILON > RQ_NETWORK_FRF_REL_MAX)) continue;
        if (!bad++) lo = hi = f[k];
        if (f[k] < lo) lo = f[k];
        if (f[k] > hi) hi = f[k];
        if (cond[k] > cond[worst] || !(cond[worst] * DBL_EPSILON > RQ_NETWORK_FRF_REL_MAX)) worst = k;
    }
    if (bad) {
        fprintf(stderr,
                "rideq: %s: the port forces are ill-conditioned at %zu of %zu frequencies (%g to %g Hz): estimated "
                "condition %.2g at %g Hz, so an estimated relative error of %.2g, more than %g\n",
                file, bad, nf, lo, hi, cond[worst], f[worst], cond[worst] * DBL_EPSILON, RQ_NETWORK_FRF_REL_MAX);
        fprintf(stderr, "note: a stiffness too large for the masses it moves ('rideq check %s' names it); the "
                        "accelerations alone (--output) are not affected\n", file);
    }
    free(cond);
    return bad != 0;
}
static int model_frf(const rq_cli_parser *p, const rq_cli_limits *lim, const char **sets, int nset, const char *file, const char *config, const char *drive,
                     const double *f, size_t nf, int json, int csv, const char **names, size_t nnames)
{
    char *copy = strdup(drive), *save = NULL;
    const char *drives[256];
    size_t nd = 0;
    if (!copy) return 1;
    for (char *t = strtok_r(copy, ",", &save); t && nd < 256; t = strtok_r(NULL, ",", &save)) drives[nd++] = t;
    rq_session *s = rq_session_new();
    if (s) rq_cli_limits_apply(lim, s);
    rq_frf_table *t = NULL;
    char err[512] = "";
    int set_bad = 0;
    for (int k = 0; s && k < nset; k++) {
        double v;
        if (rq_session_set_override_arg(s, file, sets[k], &v) != RQ_OK) set_bad = 1;
    }
    rq_status st = !s ? RQ_ERR_NOMEM
                   : set_bad ? RQ_ERR_INPUT
                             : rq_model_frf(s, file, config, nd, drives, nf, f, &t, err, sizeof err);
    if (st == RQ_OK && nset && rq_session_check_overrides(s)) st = RQ_ERR_INPUT;
    int dst = s ? rq_cli_finish(s) : 0;
    rq_session_free(s);
    int rc = 0;
    if (st != RQ_OK) {
        if (err[0]) fprintf(stderr, "rideq: %s: %s\n", file, err);
        free(copy);
        return dst ? dst : st == RQ_ERR_INPUT ? 2 : 1;
    }
    size_t n = rq_frf_table_count(t);
    unsigned char *keep = calloc(n + 1, 1);
    for (size_t i = 0; keep && i < n; i++) {
        const char *d, *o, *q;
        const double *re, *im;
        rq_frf_table_entry(t, i, &d, &o, &q, &re, &im);
        keep[i] = nnames == 0;
        for (size_t k = 0; k < nnames; k++) keep[i] |= !strcmp(names[k], o);
    }
    for (size_t k = 0; keep && k < nnames; k++) {
        int found = 0;
        for (size_t i = 0; i < n && !found; i++) {
            const char *d, *o, *q;
            const double *re, *im;
            rq_frf_table_entry(t, i, &d, &o, &q, &re, &im);
            found = !strcmp(names[k], o);
        }
        if (!found) {
            const char **outs = calloc(n + 1, sizeof *outs);
            size_t no = 0;
            for (size_t i = 0; outs && i < n; i++) {
                const char *d, *o, *q;
                const double *re, *im;
                rq_frf_table_entry(t, i, &d, &o, &q, &re, &im);
                if (!no || strcmp(outs[no - 1], o)) outs[no++] = o;
            }
            char what[512];
            snprintf(what, sizeof what, "%s has no output", file);
            rq_cli_bad_value(p, what, names[k], outs, no);
            free(outs);
            rc = 2;
        }
    }
    if (!keep) rc = 1;
    if (rc == 0 && json) {
        rq_jsonw w;
        rq_jsonw_init(&w, stdout);
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kstr(&w, "model", file);
        if (config) rq_jsonw_kstr(&w, "configuration", config);
        if (rq_frf_table_method(t)) rq_jsonw_kstr(&w, "method", rq_frf_table_method(t));
        rq_jsonw_key(&w, "frequency_hz");
        rq_jsonw_numarr(&w, f, nf, 1);
        rq_jsonw_key(&w, "responses");
        rq_jsonw_arr_begin(&w, 0);
        for (size_t i = 0; i < n; i++) {
            if (!keep[i]) continue;
            const char *d, *o, *q;
            const double *re, *im;
            rq_frf_table_entry(t, i, &d, &o, &q, &re, &im);
            rq_jsonw_obj_begin(&w);
            rq_jsonw_kstr(&w, "drive", d);
            rq_jsonw_kstr(&w, "per", "force");
            rq_jsonw_kstr(&w, "output", o);
            rq_jsonw_kstr(&w, "quantity", q);
            rq_jsonw_kstr(&w, "unit", model_unit(q));
            rq_jsonw_key(&w, "re");
            rq_jsonw_numarr(&w, re, nf, 1);
            rq_jsonw_key(&w, "im");
            rq_jsonw_numarr(&w, im, nf, 1);
            rq_jsonw_obj_end(&w);
        }
        rq_jsonw_arr_end(&w);
        rq_jsonw_obj_end(&w);
        rq_jsonw_end(&w);
        if (w.nonfinite) rc = 1;
    } else if (rc == 0) {
        if (!csv)
            printf("# %s: response per newton at the drive; %s%s%s\n", file, "|value| and phase (deg)",
                   rq_frf_table_method(t) ? "; method: " : "", rq_frf_table_method(t) ? rq_frf_table_method(t) : "");
        printf(csv ? "frequency_hz" : "%14s", csv ? "" : "frequency_Hz");
        for (size_t i = 0; i < n; i++) {
            if (!keep[i]) continue;
            const char *d, *o, *q;
            const double *re, *im;
            rq_frf_table_entry(t, i, &d, &o, &q, &re, &im);
            if (csv) printf(",%s/%s.re,%s/%s.im", o, d, o, d);
            else {
                char head[160];
                snprintf(head, sizeof head, "|%s/%s|", o, d);
                printf(" %22s %9s", head, "phase");
            }
        }
        printf("\n");
        for (size_t k = 0; k < nf; k++) {
            char num[RQ_NUM_BUFSIZE], num2[RQ_NUM_BUFSIZE];
            if (csv) printf("%s", (rq_num_format(num, f[k]), num));
            else printf("%14.6g", f[k]);
            for (size_t i = 0; i < n; i++) {
                if (!keep[i]) continue;
                const char *d, *o, *q;
                const double *re, *im;
                rq_frf_table_entry(t, i, &d, &o, &q, &re, &im);
                if (csv) printf(",%s,%s", (rq_num_format(num, re[k]), num), (rq_num_format(num2, im[k]), num2));
                else printf(" %22.6g %9.2f", hypot(re[k], im[k]), atan2(im[k], re[k]) * 180.0 / 3.14159265358979323846);
            }
            printf("\n");
        }
    }
    free(keep);
    free(copy);
    rq_frf_table_free(t);
    return rc;
}

int rq_cmd_frf(int argc, char **argv)
{
    const char *file = NULL, *drive = NULL, *freq = NULL, *from = NULL, *to = NULL, *points = NULL;
    const char *config = NULL;
    const char **names = calloc((size_t)argc + 1, sizeof *names);
    size_t nnames = 0;
    int json = 0, csv = 0, logg = 0, rc = 2;
    double *f = NULL, *re = NULL, *im = NULL;
    size_t *sel = NULL, nf = 0;
    rq_network *net = NULL;
    if (!names) {
        fprintf(stderr, "rideq: out of memory\n");
        return 1;
    }
    enum { K_DRIVE = RQ_CLI_KEY, K_OUTPUT, K_FREQ, K_FROM, K_TO, K_POINTS, K_LOG, K_CONFIG, K_CSV };
    static const rq_cli_opt opts[] = {
        RQ_CLI_OPT_HELP, {"drive", K_DRIVE, RQ_CLI_ARG}, {"output", K_OUTPUT, RQ_CLI_ARG}, {"freq", K_FREQ, RQ_CLI_ARG},
        {"from", K_FROM, RQ_CLI_ARG}, {"to", K_TO, RQ_CLI_ARG}, {"points", K_POINTS, RQ_CLI_ARG},
        {"log", K_LOG, RQ_CLI_NOARG}, {"config", K_CONFIG, RQ_CLI_ARG}, {"json", RQ_CLI_K_JSON, RQ_CLI_NOARG},
        {"csv", K_CSV, RQ_CLI_NOARG}, {"set", RQ_CLI_K_SET, RQ_CLI_ARG}, RQ_CLI_OPT_LIMITS, {0}};
    const char **sets = calloc((size_t)argc + 1, sizeof *sets);
    int nset = 0;
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, usage);
    if (!sets) goto out;
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        int used = rq_cli_limits_option(&lim, key, p.arg, usage);
        if (used < 0 || key == RQ_CLI_ERROR) goto out;
        if (used) continue;
        switch (key) {
        case 'h':
            rq_cli_print_help(&help);
            rc = 0;
            goto out;
        case RQ_CLI_K_JSON: json = 1; break;
        case K_CSV: csv = 1; break;
        case K_LOG: logg = 1; break;
        case K_DRIVE: drive = p.arg; break;
        case K_FREQ: freq = p.arg; break;
        case K_FROM: from = p.arg; break;
        case K_TO: to = p.arg; break;
        case K_POINTS: points = p.arg; break;
        case K_CONFIG: config = p.arg; break;
        case RQ_CLI_K_SET: sets[nset++] = p.arg; break;
        case K_OUTPUT: names[nnames++] = p.arg; break;
        default:
            if (file) {
                rq_cli_usage_error(usage, "frf takes one FILE");
                goto out;
            }
            file = p.arg;
        }
    }
    if (!file) {
        rq_cli_usage_error(usage, "frf needs a FILE");
        goto out;
    }
    if (!drive) {
        rq_cli_usage_error(usage, "frf needs --drive PORT");
        goto out;
    }
    if (json && csv) {
        rq_cli_usage_error(usage, "--json and --csv exclude each other");
        goto out;
    }
    if (freq && (from || to || points)) {
        rq_cli_usage_error(usage, "give either --freq or --from/--to/--points");
        goto out;
    }
    if (!freq && !(from && to && points)) {
        rq_cli_usage_error(usage, "frf needs --freq LIST or --from A --to B --points N");
        goto out;
    }
    char gerr[300];
    if (rq_cli_freq_grid(freq, from, to, points, logg, &f, &nf, gerr, sizeof gerr) != 0) {
        rq_cli_usage_error(usage, "%s", gerr);
        goto out;
    }
    for (size_t k = 0; k < nf; k++)
        if (!(f[k] > 0.0)) {
            rq_cli_usage_error(usage, "frequencies must be positive, got %g", f[k]);
            goto out;
        } else if (!(f[k] <= RQ_FREQ_MAX_HZ)) {
            rq_cli_usage_error(usage, "a frequency of %g Hz is beyond %g Hz, the highest frequency rideq evaluates",
                               f[k], RQ_FREQ_MAX_HZ);
            goto out;
        }

    rq_session *s = rq_session_new();
    if (!s) {
        fprintf(stderr, "rideq: out of memory\n");
        rc = 1;
        goto out;
    }
    rq_cli_limits_apply(&lim, s);
    const char *kind = rq_document_kind(s, file);
    if (kind && (!strcmp(kind, "plant") || !strcmp(kind, "study"))) {
        rq_session_free(s);
        rc = model_frf(&p, &lim, sets, nset, file, config, drive, f, nf, json, csv, names, nnames);
        goto out;
    }
    if (config || nset) {
        rq_session_free(s);
        rq_cli_usage_error(usage, "%s applies to a study", config ? "--config" : "--set");
        goto out;
    }
    rq_status st = rq_network_compile_file(s, file, &net);
    int dst = rq_cli_finish(s);
    rq_session_free(s);
    if (st == RQ_ERR_NOMEM) {
        fprintf(stderr, "rideq: out of memory\n");
        rc = 1;
        goto out;
    }
    if (st != RQ_OK) {
        rc = dst ? dst : 2;
        goto out;
    }
    long port = rq_network_find_port(net, drive);
    if (port < 0) {
        no_such(&p, net, file, 1, drive);
        goto out;
    }
    size_t ny = rq_network_output_count(net);
    sel = calloc(ny + nnames + 1, sizeof *sel);
    re = calloc(ny * nf + 1, sizeof *re);
    im = calloc(ny * nf + 1, sizeof *im);
    if (!sel || !re || !im) {
        fprintf(stderr, "rideq: out of memory\n");
        rc = 1;
        goto out;
    }
    size_t nsel = 0;
    if (nnames == 0)
        for (size_t o = 0; o < ny; o++) sel[nsel++] = o;
    for (size_t k = 0; k < nnames; k++) {
        long o = rq_network_find_output(net, names[k]);
        if (o < 0) {
            no_such(&p, net, file, 0, names[k]);
            goto out;
        }
        sel[nsel++] = (size_t)o;
    }
    size_t bad = 0;
    st = rq_network_frf(net, (size_t)port, nf, f, re, im, ny, &bad);
    if (st != RQ_OK) {
        if (st == RQ_ERR_NUMERIC)
            fprintf(stderr,
                    "rideq: %s: the internal dynamics are singular at %g Hz (an undamped mode of the "
                    "network with its ports fixed)\n",
                    file, f[bad]);
        else fprintf(stderr, "rideq: %s: %s\n", file, rq_status_string(st));
        rc = 1;
        goto out;
    }
    if (untrusted_forces(file, net, (size_t)port, sel, nsel, nf, f)) {
        rc = 1;
        goto out;
    }
    const char *dlabel = rq_network_port_label(net, (size_t)port);
    if (json) {
        rq_jsonw w;
        rq_jsonw_init(&w, stdout);
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kstr(&w, "network", rq_network_name(net));
        rq_jsonw_key(&w, "frequency_hz");
        rq_jsonw_numarr(&w, f, nf, 1);
        rq_jsonw_key(&w, "responses");
        rq_jsonw_arr_begin(&w, 0);
        for (size_t k = 0; k < nsel; k++) {
            size_t o = sel[k];
            rq_net_quantity q = rq_network_output_quantity(net, o);
            rq_jsonw_obj_begin(&w);
            rq_jsonw_kstr(&w, "drive", dlabel);
            rq_jsonw_kstr(&w, "per", "acceleration");
            rq_jsonw_kstr(&w, "output", rq_network_output_name(net, o));
            rq_jsonw_kstr(&w, "quantity", rq_net_quantity_name(q));
            rq_jsonw_kstr(&w, "unit", unit_of(q));
            rq_jsonw_key(&w, "re");
            rq_jsonw_numarr(&w, re + o, nf, ny);
            rq_jsonw_key(&w, "im");
            rq_jsonw_numarr(&w, im + o, nf, ny);
            rq_jsonw_obj_end(&w);
        }
        rq_jsonw_arr_end(&w);
        rq_jsonw_obj_end(&w);
        rq_jsonw_end(&w);
        if (w.nonfinite) {
            fprintf(stderr, "rideq: %s: non-finite response values\n", file);
            rc = 1;
            goto out;
        }
    } else if (csv) {
        printf("frequency_hz");
        for (size_t k = 0; k < nsel; k++)
            printf(",%s.re,%s.im", rq_network_output_name(net, sel[k]), rq_network_output_name(net, sel[k]));
        printf("\n");
        for (size_t j = 0; j < nf; j++) {
            printf("%.17g", f[j]);
            for (size_t k = 0; k < nsel; k++) printf(",%.17g,%.17g", re[sel[k] + j * ny], im[sel[k] + j * ny]);
            printf("\n");
        }
    } else {
        printf("# %s: response per unit acceleration of port %s; |value| and phase (deg)\n",
               rq_network_name(net), dlabel);
        printf("%14s", "frequency_Hz");
        for (size_t k = 0; k < nsel; k++) {
            const char *nm = rq_network_output_name(net, sel[k]);
            char head[96];
            snprintf(head, sizeof head, "|%s| [%s]", nm, unit_of(rq_network_output_quantity(net, sel[k])));
            printf(" %18s %9s", head, "phase");
        }
        printf("\n");
        for (size_t j = 0; j < nf; j++) {
            printf("%14.6g", f[j]);
            for (size_t k = 0; k < nsel; k++) {
                double x = re[sel[k] + j * ny], y = im[sel[k] + j * ny];
                printf(" %18.6g %9.2f", hypot(x, y), atan2(y, x) * 180.0 / 3.14159265358979323846);
            }
            printf("\n");
        }
    }
    rc = 0;
out:
    rq_network_free(net);
    free(sets);
    free(names);
    free(f);
    free(re);
    free(im);
    free(sel);
    return rc;
}
