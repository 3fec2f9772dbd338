/*
 * cmd_iso.c — `rideq iso weights|rate`: ISO 2631 frequency weightings, and
 * ratings of measured acceleration histories from CSV files.
 *
 * Thin over the library (rideq.h): weights evaluates rq_iso_weight /
 * rq_iso_filter_response on a frequency grid; rate fills an
 * rq_iso_rate_request from the options and prints the rq_iso_report.  The
 * --json shapes are described by schemas/iso-weights.output.schema.json and
 * schemas/iso-rate.output.schema.json.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"

static const char usage_weights[] =
    "usage: rideq iso weights --weighting W [--band-limiting]\n"
    "                         (--freq F1,F2,... | --from F --to F --points N [--log])\n"
    "                         [--digital --fs FS] [--json | --csv]";
static const char usage_rate[] =
    "usage: rideq iso rate FILE.csv [--fs FS | --time COLUMN] [--axis x=COLUMN]...\n"
    "                      [--weighting COLUMN=W]... [--posture seated|standing|recumbent]\n"
    "                      [--location seat|backrest|feet|head]\n"
    "                      [--purpose comfort|health|perception|sickness] [--exposure T]\n"
    "                      [--tau S] [--settle S] [--health-b1 LO,HI] [--health-b2 LO,HI] [--json]\n"
    "                      [--allow-low-rate] [--ignore-time] [--limit csv-rows=N] [--limit csv-cols=N]";
static const char usage_iso[] = "usage: rideq iso weights|rate [OPTIONS]  ('rideq iso weights --help')";

/* ---- helpers ------------------------------------------------------------ */

/* "7200", "7200s", "120min", "2h", "1.5 h" -> seconds; -1 when invalid. */
static int parse_duration(const char *text, double *out)
{
    char *end;
    double v = strtod(text, &end);
    if (end == text || !isfinite(v) || v <= 0) return -1;
    while (*end == ' ') end++;
    double mul = 1.0;
    if (*end == '\0' || strcmp(end, "s") == 0) mul = 1.0;
    else if (strcmp(end, "min") == 0 || strcmp(end, "m") == 0) mul = 60.0;
    else if (strcmp(end, "h") == 0) mul = 3600.0;
    else return -1;
    *out = v * mul;
    return isfinite(*out) ? 0 : -1;
}

static int parse_pair(const char *text, double *lo, double *hi)
{
    double *v = NULL;
    size_t n = 0;
    if (rq_cli_parse_list(text, &v, &n) || n != 2 || !(v[0] > 0) || !(v[1] >= v[0])) {
        free(v);
        return -1;
    }
    *lo = v[0];
    *hi = v[1];
    free(v);
    return 0;
}

static const char *const weightings[] = {"Wk", "Wd", "Wf", "Wc", "We", "Wj", "Wb", "Wm", "Wh", "none"};
static const char *const postures[] = {"seated", "standing", "recumbent"};
static const char *const locations[] = {"seat", "backrest", "feet", "head"};
static const char *const purposes[] = {"comfort", "health", "perception", "sickness"};
static const char *const axes[] = {"x", "y", "z", "rx", "ry", "rz"};
#define N_(a) (sizeof a / sizeof a[0])

static const char *weighting_names(void)
{
    return "Wk, Wd, Wf, Wc, We, Wj, Wb, Wm, Wh or none";
}

/* ---- weights ------------------------------------------------------------ */

static int cmd_weights(int argc, char **argv)
{
    const char *u = usage_weights;
    const char *wname = NULL, *freq = NULL, *from = NULL, *to = NULL, *points = NULL, *fs_text = NULL;
    int bl = 0, logsp = 0, digital = 0, json = 0, csv = 0;
    enum { K_BL = RQ_CLI_KEY, K_LOG, K_DIGITAL, K_CSV, K_W, K_FREQ, K_FROM, K_TO, K_POINTS, K_FS };
    static const rq_cli_opt opts[] = {
        RQ_CLI_OPT_HELP, {"band-limiting", K_BL, RQ_CLI_NOARG}, {"log", K_LOG, RQ_CLI_NOARG},
        {"digital", K_DIGITAL, RQ_CLI_NOARG}, {"json", RQ_CLI_K_JSON, RQ_CLI_NOARG}, {"csv", K_CSV, RQ_CLI_NOARG},
        {"weighting", K_W, RQ_CLI_ARG}, {"freq", K_FREQ, RQ_CLI_ARG}, {"from", K_FROM, RQ_CLI_ARG},
        {"to", K_TO, RQ_CLI_ARG}, {"points", K_POINTS, RQ_CLI_ARG}, {"fs", K_FS, RQ_CLI_ARG}, {0}};
    static const rq_cli_help help = {
        usage_weights,
        "The frequency weighting W (Wk, Wd, Wf, Wc, We, Wj, Wb, Wm, Wh or none) at the\n"
        "given frequencies: the factor |H(j 2 pi f)| and the phase in degrees\n"
        "(continuous branch).  --digital --fs FS gives the digital filter used for\n"
        "time histories at that rate instead, and reports its worst deviation from\n"
        "the analogue weighting over the nominal band.",
        "  --weighting W      the weighting (ISO 2631-1 Table 3 and 4, ISO 2631-4 Wb)\n"
        "  --band-limiting    the band-limiting part Hh Hl alone\n"
        "  --freq LIST        comma-separated frequencies (Hz)\n"
        "  --from A --to B --points N [--log]   a linear or logarithmic grid\n"
        "  --digital --fs FS  the digital filter at sampling rate FS\n"
        "  --json | --csv     machine-readable output (frequency_hz,factor,phase_deg;\n"
        "                     --json: schemas/iso-weights.output.schema.json)\n"
        "  -h, --help         this text\n",
        0,
        NULL,
        "  rideq iso weights --weighting Wk --freq 1,4,8,16\n"
        "  rideq iso weights --weighting Wd --from 0.1 --to 100 --points 31 --log --csv\n",
    };
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, u);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        switch (key) {
        case RQ_CLI_ERROR: return 2;
        case 'h': rq_cli_print_help(&help); return 0;
        case K_BL: bl = 1; break;
        case K_LOG: logsp = 1; break;
        case K_DIGITAL: digital = 1; break;
        case RQ_CLI_K_JSON: json = 1; break;
        case K_CSV: csv = 1; break;
        case K_W: wname = p.arg; break;
        case K_FREQ: freq = p.arg; break;
        case K_FROM: from = p.arg; break;
        case K_TO: to = p.arg; break;
        case K_POINTS: points = p.arg; break;
        case K_FS: fs_text = p.arg; break;
        default: return rq_cli_usage_error(u, "weights takes no operand, got '%s'", p.arg);
        }
    }
    if (!wname) return rq_cli_usage_error(u, "--weighting is required (%s)", weighting_names());
    rq_weighting w;
    if (rq_iso_weighting_parse(wname, &w)) return rq_cli_bad_value(&p, "unknown weighting", wname, weightings, N_(weightings));
    if (json && csv) return rq_cli_usage_error(u, "--json and --csv exclude each other");
    if (freq && (from || to || points)) return rq_cli_usage_error(u, "give --freq or --from/--to/--points, not both");
    if (!freq && !(from && to && points))
        return rq_cli_usage_error(u, "give --freq F1,F2,... or --from, --to and --points");
    if (digital && !fs_text) return rq_cli_usage_error(u, "--digital needs --fs");
    if (fs_text && !digital) return rq_cli_usage_error(u, "--fs is for --digital");
    double fs = 0;
    if (fs_text && (rq_cli_parse_double(fs_text, &fs) || !(fs > 0)))
        return rq_cli_usage_error(u, "--fs needs a positive number, got '%s'", fs_text);
    if (digital && w == RQ_W_NONE) return rq_cli_usage_error(u, "weighting 'none' has no digital filter");
    double *f = NULL;
    size_t n = 0;
    char gerr[300];
    if (rq_cli_freq_grid(freq, from, to, points, logsp, &f, &n, gerr, sizeof gerr))
        return rq_cli_usage_error(u, "%s", gerr);
    for (size_t i = 0; i < n; i++)
        if (f[i] < 0 || (digital && !(f[i] < fs / 2))) {
            int r = rq_cli_usage_error(u, digital ? "frequency %.17g Hz is not in [0, fs/2)" : "frequency %.17g Hz is negative",
                                       f[i]);
            free(f);
            return r;
        }
    double *fac = malloc((n ? n : 1) * sizeof *fac), *ph = malloc((n ? n : 1) * sizeof *ph);
    if (!fac || !ph) {
        free(f);
        free(fac);
        free(ph);
        fprintf(stderr, "rideq: out of memory\n");
        return 1;
    }
    rq_iso_filter *flt = NULL;
    rq_iso_accuracy acc;
    memset(&acc, 0, sizeof acc);
    if (digital) {
        rq_status st = rq_iso_filter_new(w, bl, fs, &flt);
        if (st != RQ_OK) {
            free(f);
            free(fac);
            free(ph);
            if (st == RQ_ERR_NOMEM) {
                fprintf(stderr, "rideq: out of memory\n");
                return 1;
            }
            return rq_cli_usage_error(u, "--fs %.17g Hz is too low for %s (fs/2 must exceed the bottom of its band)",
                                      fs, rq_iso_weighting_name(w));
        }
        rq_iso_filter_accuracy(flt, &acc);
    }
    for (size_t i = 0; i < n; i++) {
        if (digital) rq_iso_filter_response_polar(flt, f[i], &fac[i], &ph[i]);
        else rq_iso_weight_polar(w, bl, f[i], &fac[i], &ph[i]);
    }
    const char *name = rq_iso_weighting_name(w);
    char note[400] = "";
    if (digital) {
        snprintf(note, sizeof note,
                 "digital %s%s at fs = %.6g Hz: worst deviation %+.4g %% at %.5g Hz over %.5g-%.5g Hz%s; "
                 "%s the ISO 8041-1 tolerance (+12 %%/-11 %%)",
                 name, bl ? " band-limiting" : "", fs, 100 * acc.max_deviation, acc.at_hz, acc.band_lo_hz,
                 acc.band_hi_hz, acc.band_truncated ? " (nominal band cut at fs/2)" : "",
                 acc.within_tolerance ? "within" : "OUTSIDE");
        if (!acc.within_tolerance) fprintf(stderr, "rideq: warning: %s\n", note);
    }
    int status = 0;
    if (json) {
        rq_jsonw jw;
        rq_jsonw_init(&jw, stdout);
        rq_jsonw_obj_begin(&jw);
        rq_jsonw_kstr(&jw, "weighting", name);
        rq_jsonw_kbool(&jw, "band_limiting", bl);
        rq_jsonw_key(&jw, "frequency_hz");
        rq_jsonw_numarr(&jw, f, n, 1);
        rq_jsonw_key(&jw, "factor");
        rq_jsonw_numarr(&jw, fac, n, 1);
        rq_jsonw_key(&jw, "phase_deg");
        rq_jsonw_numarr(&jw, ph, n, 1);
        if (digital) {
            rq_jsonw_key(&jw, "digital");
            rq_jsonw_obj_begin(&jw);
            rq_jsonw_knum(&jw, "fs_hz", fs);
            rq_jsonw_key(&jw, "band_hz");
            double band[2] = {acc.band_lo_hz, acc.band_hi_hz};
            rq_jsonw_numarr(&jw, band, 2, 1);
            rq_jsonw_kbool(&jw, "band_truncated", acc.band_truncated);
            rq_jsonw_knum(&jw, "max_deviation", acc.max_deviation);
            rq_jsonw_knum(&jw, "at_hz", acc.at_hz);
            rq_jsonw_knum(&jw, "max_phase_deg", acc.max_phase_deg);
            rq_jsonw_kbool(&jw, "within_tolerance", acc.within_tolerance);
            double sos[20];
            size_t ns = rq_iso_filter_sos(flt, sos, 4);
            rq_jsonw_key(&jw, "sos");
            rq_jsonw_arr_begin(&jw, 0);
            for (size_t k = 0; k < ns; k++) rq_jsonw_numarr(&jw, sos + 5 * k, 5, 1);
            rq_jsonw_arr_end(&jw);
            rq_jsonw_obj_end(&jw);
        }
        rq_jsonw_obj_end(&jw);
        rq_jsonw_end(&jw);
        if (jw.nonfinite) status = 1;
    } else if (csv) {
        if (digital) fprintf(stderr, "rideq: %s\n", note);
        printf("frequency_hz,factor,phase_deg\n");
        for (size_t i = 0; i < n; i++) {
            char a[RQ_NUM_BUFSIZE], b[RQ_NUM_BUFSIZE], c[RQ_NUM_BUFSIZE];
            rq_num_format(a, f[i]);
            rq_num_format(b, fac[i]);
            rq_num_format(c, ph[i]);
            printf("%s,%s,%s\n", a, b, c);
        }
    } else {
        printf("# %s%s, %s\n", name, bl ? " (band-limiting part)" : "", digital ? note : "analogue H(j 2 pi f)");
        printf("%-24s %-24s %s\n", "frequency_hz", "factor", "phase_deg");
        for (size_t i = 0; i < n; i++) printf("%-24.17g %-24.17g %.17g\n", f[i], fac[i], ph[i]);
    }
    if (status) fprintf(stderr, "rideq: a non-finite number was computed\n");
    rq_iso_filter_free(flt);
    free(f);
    free(fac);
    free(ph);
    return status;
}

/* ---- rate --------------------------------------------------------------- */

typedef struct progress {
    int on;
    double last;
    int shown;
} progress;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void on_progress(void *ctx, unsigned long long rows, double fraction)
{
    progress *p = ctx;
    if (!p->on) return;
    double t = now_s();
    if (fraction < 1.0 && t - p->last < 0.25) return;
    p->last = t;
    if (fraction >= 1.0 && !p->shown) return;
    p->shown = 1;
    if (fraction >= 0) fprintf(stderr, "\rrideq: %.2f M rows (%3.0f %%)  ", (double)rows / 1e6, 100 * fraction);
    else fprintf(stderr, "\rrideq: %.2f M rows  ", (double)rows / 1e6);
    if (fraction >= 1.0) fputs("\r\033[K", stderr);
    fflush(stderr);
}

static void json_ratio(rq_jsonw *jw, const char *key, double v, int defined)
{
    rq_jsonw_key(jw, key);
    if (defined) rq_jsonw_num(jw, v);
    else rq_jsonw_null(jw);
}

static void print_json(const char *path, const rq_iso_rate_request *req, const rq_iso_report *rep, int *nonfinite)
{
    rq_jsonw jw;
    rq_jsonw_init(&jw, stdout);
    rq_jsonw_obj_begin(&jw);
    rq_jsonw_kstr(&jw, "file", path);
    rq_jsonw_kint(&jw, "rows", (long long)rep->rows);
    rq_jsonw_knum(&jw, "fs_hz", rep->fs_hz);
    rq_jsonw_kstr(&jw, "fs_source", rep->fs_from_time ? "time column" : "option");
    rq_jsonw_knum(&jw, "duration_s", rep->duration_s);
    rq_jsonw_knum(&jw, "exposure_s", rep->exposure_s);
    rq_jsonw_knum(&jw, "tau_s", req->rater.tau_s);
    rq_jsonw_knum(&jw, "settle_s", req->rater.settle_s);
    rq_jsonw_kstr(&jw, "posture", rq_iso_posture_name(rep->posture));
    rq_jsonw_kstr(&jw, "location", rq_iso_location_name(rep->location));
    rq_jsonw_kstr(&jw, "purpose", rq_iso_purpose_name(rep->purpose));
    rq_jsonw_key(&jw, "channels");
    rq_jsonw_arr_begin(&jw, 0);
    for (size_t i = 0; i < rep->nchannels; i++) {
        const rq_iso_channel_report *ch = &rep->ch[i];
        const rq_iso_metrics *m = &ch->m;
        int def = m->a_w > 0;
        rq_jsonw_obj_begin(&jw);
        rq_jsonw_kstr(&jw, "axis", rq_iso_axis_name(ch->axis));
        rq_jsonw_kstr(&jw, "column", ch->column);
        rq_jsonw_kstr(&jw, "weighting", rq_iso_weighting_name(ch->weighting));
        rq_jsonw_kbool(&jw, "weighting_override", ch->weighting_override);
        rq_jsonw_knum(&jw, "k", ch->k);
        rq_jsonw_knum(&jw, "a_w", m->a_w);
        rq_jsonw_knum(&jw, "mtvv", m->mtvv);
        rq_jsonw_knum(&jw, "mtvv_time_s", m->mtvv_time_s);
        rq_jsonw_knum(&jw, "mtvv_exponential", m->mtvv_exponential);
        rq_jsonw_knum(&jw, "vdv", m->vdv);
        rq_jsonw_knum(&jw, "vdv_exposure", ch->vdv_exposure);
        rq_jsonw_knum(&jw, "msdv", m->msdv);
        rq_jsonw_knum(&jw, "peak", m->peak);
        rq_jsonw_knum(&jw, "peak_time_s", m->peak_time_s);
        json_ratio(&jw, "crest_factor", m->crest_factor, def);
        rq_jsonw_key(&jw, "filter");
        if (ch->weighting == RQ_W_NONE) {
            rq_jsonw_null(&jw);
        } else {
            const rq_iso_accuracy *a = &ch->filter;
            rq_jsonw_obj_begin(&jw);
            double band[2] = {a->band_lo_hz, a->band_hi_hz};
            rq_jsonw_key(&jw, "band_hz");
            rq_jsonw_numarr(&jw, band, 2, 1);
            rq_jsonw_kbool(&jw, "band_truncated", a->band_truncated);
            rq_jsonw_knum(&jw, "max_deviation", a->max_deviation);
            rq_jsonw_knum(&jw, "at_hz", a->at_hz);
            rq_jsonw_knum(&jw, "max_phase_deg", a->max_phase_deg);
            rq_jsonw_kbool(&jw, "within_tolerance", a->within_tolerance);
            rq_jsonw_obj_end(&jw);
        }
        rq_jsonw_obj_end(&jw);
    }
    rq_jsonw_arr_end(&jw);
    rq_jsonw_knum(&jw, "a_v", rep->a_v);
    rq_jsonw_key(&jw, "comfort");
    if (rep->ncomfort >= 0) {
        rq_jsonw_arr_begin(&jw, 1);
        for (int i = 0; i < rep->ncomfort; i++) rq_jsonw_str(&jw, rep->comfort[i]);
        rq_jsonw_arr_end(&jw);
    } else {
        rq_jsonw_null(&jw);
    }
    rq_jsonw_key(&jw, "triggers");
    rq_jsonw_obj_begin(&jw);
    rq_jsonw_knum(&jw, "mtvv_ratio_limit", RQ_ISO_MTVV_RATIO_LIMIT);
    rq_jsonw_knum(&jw, "vdv_ratio_limit", RQ_ISO_VDV_RATIO_LIMIT);
    rq_jsonw_kbool(&jw, "additional_methods", rep->triggered);
    rq_jsonw_key(&jw, "channels");
    rq_jsonw_arr_begin(&jw, 0);
    for (size_t i = 0; i < rep->nchannels; i++) {
        const rq_iso_metrics *m = &rep->ch[i].m;
        int def = m->a_w > 0;
        rq_jsonw_obj_begin(&jw);
        rq_jsonw_kstr(&jw, "axis", rq_iso_axis_name(rep->ch[i].axis));
        json_ratio(&jw, "mtvv_ratio", m->mtvv_ratio, def);
        json_ratio(&jw, "vdv_ratio", m->vdv_ratio, def);
        rq_jsonw_kbool(&jw, "mtvv", m->mtvv_trigger);
        rq_jsonw_kbool(&jw, "vdv", m->vdv_trigger);
        rq_jsonw_obj_end(&jw);
    }
    rq_jsonw_arr_end(&jw);
    rq_jsonw_obj_end(&jw);
    rq_jsonw_key(&jw, "health");
    if (rep->has_health) {
        const rq_iso_health *h = &rep->health;
        rq_jsonw_obj_begin(&jw);
        rq_jsonw_knum(&jw, "exposure_s", h->exposure_s);
        rq_jsonw_knum(&jw, "a_w", h->a_w);
        rq_jsonw_key(&jw, "b1_zone");
        double z1[2] = {h->b1_lower, h->b1_upper};
        rq_jsonw_numarr(&jw, z1, 2, 1);
        rq_jsonw_kstr(&jw, "b1", rq_iso_health_position_name(h->b1));
        rq_jsonw_knum(&jw, "vdv", h->vdv);
        rq_jsonw_key(&jw, "b2_zone");
        double z2[2] = {req->health.b2_lower, req->health.b2_upper};
        rq_jsonw_numarr(&jw, z2, 2, 1);
        rq_jsonw_kstr(&jw, "b2", rq_iso_health_position_name(h->b2));
        rq_jsonw_kstr(&jw, "source", "ISO 2631-1:1997 Annex B, Eq. B.1 and B.2; default bounds as commonly "
                                     "quoted from Figure B.1 (0.43-0.86 m/s^2 at 8 h, 8.5-17 m/s^1.75)");
        rq_jsonw_obj_end(&jw);
    } else {
        rq_jsonw_null(&jw);
    }
    rq_jsonw_key(&jw, "motion_sickness");
    if (rep->has_sickness) {
        rq_jsonw_obj_begin(&jw);
        rq_jsonw_kstr(&jw, "weighting", "Wf");
        rq_jsonw_knum(&jw, "msdv", rep->msdv_z);
        rq_jsonw_knum(&jw, "msdv_exposure", rep->msdv_z_exposure);
        rq_jsonw_knum(&jw, "k_m", RQ_ISO_KM);
        rq_jsonw_knum(&jw, "percent_vomiting", rep->sickness_percent);
        rq_jsonw_obj_end(&jw);
    } else {
        rq_jsonw_null(&jw);
    }
    rq_jsonw_key(&jw, "perception");
    if (rep->has_perception) {
        rq_jsonw_obj_begin(&jw);
        rq_jsonw_knum(&jw, "peak", rep->perception_peak);
        rq_jsonw_knum(&jw, "threshold_peak", RQ_ISO_PERCEPTION_PEAK);
        rq_jsonw_kbool(&jw, "perceptible", rep->perceptible);
        rq_jsonw_obj_end(&jw);
    } else {
        rq_jsonw_null(&jw);
    }
    rq_jsonw_key(&jw, "warnings");
    rq_jsonw_arr_begin(&jw, 0);
    for (int i = 0; i < rep->nwarnings; i++) rq_jsonw_str(&jw, rep->warnings[i]);
    rq_jsonw_arr_end(&jw);
    rq_jsonw_obj_end(&jw);
    rq_jsonw_end(&jw);
    *nonfinite = jw.nonfinite;
}

static void print_text(const char *path, const rq_iso_report *rep)
{
    printf("%s: %llu rows at %.6g Hz (%s), %.6g s; exposure %.6g s; %s, %s, %s\n", path, rep->rows, rep->fs_hz,
           rep->fs_from_time ? "from the time column" : "--fs", rep->duration_s, rep->exposure_s,
           rq_iso_posture_name(rep->posture), rq_iso_location_name(rep->location),
           rq_iso_purpose_name(rep->purpose));
    printf("%-4s %-12s %-4s %-5s %-11s %-11s %-11s %-11s %-11s %-11s %-7s %s\n", "axis", "column", "W", "k", "a_w",
           "MTVV", "MTVV(exp)", "VDV", "MSDV", "peak", "crest", "filter dev.");
    for (size_t i = 0; i < rep->nchannels; i++) {
        const rq_iso_channel_report *ch = &rep->ch[i];
        const rq_iso_metrics *m = &ch->m;
        char dev[32] = "-";
        if (ch->weighting != RQ_W_NONE) snprintf(dev, sizeof dev, "%+.3g %%", 100 * ch->filter.max_deviation);
        printf("%-4s %-12.12s %-4s %-5.3g %-11.5g %-11.5g %-11.5g %-11.5g %-11.5g %-11.5g %-7.4g %s\n",
               rq_iso_axis_name(ch->axis), ch->column, rq_iso_weighting_name(ch->weighting), ch->k, m->a_w, m->mtvv,
               m->mtvv_exponential, m->vdv, m->msdv, m->peak, m->crest_factor, dev);
    }
    printf("a_v = %.6g m/s^2", rep->a_v);
    if (rep->ncomfort >= 0) {
        printf(":");
        for (int i = 0; i < rep->ncomfort; i++) printf("%s %s", i ? " /" : "", rep->comfort[i]);
    }
    printf("\n");
    if (rep->has_health)
        printf("health (Annex B): k a_w %.5g m/s^2 is %s the B.1 zone %.4g-%.4g; k VDV %.5g m/s^1.75 is %s the B.2 zone\n",
               rep->health.a_w, rq_iso_health_position_name(rep->health.b1), rep->health.b1_lower,
               rep->health.b1_upper, rep->health.vdv, rq_iso_health_position_name(rep->health.b2));
    if (rep->has_sickness)
        printf("motion sickness (Wf, z): MSDV %.5g m/s^1.5 (%.5g over the exposure), %.3g %% may vomit\n", rep->msdv_z,
               rep->msdv_z_exposure, rep->sickness_percent);
    if (rep->has_perception)
        printf("perception: k peak %.5g m/s^2, %s (median threshold %.3g m/s^2 peak)\n", rep->perception_peak,
               rep->perceptible ? "perceptible" : "below the median threshold", RQ_ISO_PERCEPTION_PEAK);
    for (int i = 0; i < rep->nwarnings; i++) fprintf(stderr, "rideq: warning: %s\n", rep->warnings[i]);
}

static int cmd_rate(int argc, char **argv)
{
    const char *u = usage_rate;
    rq_iso_rate_request req;
    rq_iso_rate_request_init(&req);
    const char *path = NULL;
    int json = 0;
    const char *fs_text = NULL;
    rq_cli_limits lim;
    rq_cli_limits_init(&lim);
    enum { K_ALLOW = RQ_CLI_KEY, K_IGNORE, K_FS, K_TIME, K_AXIS, K_W, K_POSTURE, K_LOCATION, K_PURPOSE, K_EXPOSURE,
           K_TAU, K_SETTLE, K_B1, K_B2 };
    static const rq_cli_opt opts[] = {
        RQ_CLI_OPT_HELP, {"json", RQ_CLI_K_JSON, RQ_CLI_NOARG}, {"allow-low-rate", K_ALLOW, RQ_CLI_NOARG},
        {"ignore-time", K_IGNORE, RQ_CLI_NOARG}, {"fs", K_FS, RQ_CLI_ARG}, {"time", K_TIME, RQ_CLI_ARG},
        {"axis", K_AXIS, RQ_CLI_ARG}, {"weighting", K_W, RQ_CLI_ARG}, {"posture", K_POSTURE, RQ_CLI_ARG},
        {"location", K_LOCATION, RQ_CLI_ARG}, {"purpose", K_PURPOSE, RQ_CLI_ARG}, {"exposure", K_EXPOSURE, RQ_CLI_ARG},
        {"tau", K_TAU, RQ_CLI_ARG}, {"settle", K_SETTLE, RQ_CLI_ARG}, {"health-b1", K_B1, RQ_CLI_ARG},
        {"health-b2", K_B2, RQ_CLI_ARG}, RQ_CLI_OPT_LIMITS, {0}};
    static const rq_cli_help help = {
        usage_rate,
        "Rate a measured acceleration history (CSV with a header row) per ISO 2631-1:\n"
        "per axis a_w, MTVV (linear and exponential running r.m.s.), VDV, MSDV, peak and\n"
        "crest factor, then the point vibration total value a_v with the k-factors of the\n"
        "posture, location and purpose, the comfort reactions (Annex C), the health\n"
        "guidance zone (Annex B) or the motion-sickness dose (Annex D).\n"
        "Axes default to columns named x, y, z (or ax, ay, az, ...); the rate to --fs or a\n"
        "column named t, time or time_s.  FILE '-' reads standard input.\n"
        "A rate at which a digital weighting is outside the ISO 8041-1 tolerance is an\n"
        "error; --allow-low-rate rates the data anyway (with a warning on stderr).\n"
        "With --fs and a time column, each time step must match 1/FS within 1 %;\n"
        "--ignore-time leaves the time column out.",
        "  --fs FS               sampling rate (Hz)\n"
        "  --time COLUMN         the time column (s) that gives the rate\n"
        "  --axis AXIS=COLUMN    the column of an axis (x, y, z, rx, ry, rz); repeatable\n"
        "  --weighting COLUMN=W  the weighting of a column instead of the axis's own\n"
        "  --posture P           seated, standing or recumbent (seated)\n"
        "  --location L          seat, backrest, feet or head (seat)\n"
        "  --purpose P           comfort, health, perception or sickness (comfort)\n"
        "  --exposure T          the exposure: s, min or h (2h)\n"
        "  --tau S               the running r.m.s. time (1 s)\n"
        "  --settle S            ignore the first S seconds of filter output\n"
        "  --health-b1 LO,HI     caution-zone bounds of Eq. B.1 (0.43,0.86 m/s^2 at 8 h)\n"
        "  --health-b2 LO,HI     caution-zone bounds of Eq. B.2 (8.5,17 m/s^1.75)\n"
        "  --allow-low-rate      rate data sampled too slowly for the weighting\n"
        "  --ignore-time         leave the time column out\n"
        "  --json                one JSON document (schemas/iso-rate.output.schema.json)\n"
        "  -h, --help            this text\n",
        1,
        "  0  success (warnings may have been printed)\n"
        "  1  a numerical failure\n"
        "  2  bad input (a malformed CSV, a rate too low for the weighting) or usage\n",
        "  rideq iso rate measured.csv --fs 1000 --axis z=az --purpose comfort\n",
    };
    rq_cli_parser p;
    rq_cli_parser_init(&p, argc, argv, opts, u);
    for (int key; (key = rq_cli_next(&p)) != RQ_CLI_END;) {
        const char *v = p.arg;
        int used = rq_cli_limits_option(&lim, key, v, u);
        if (used < 0 || key == RQ_CLI_ERROR) return 2;
        if (used) continue;
        switch (key) {
        case 'h': rq_cli_print_help(&help); return 0;
        case RQ_CLI_K_JSON: json = 1; break;
        case K_ALLOW: req.allow_low_rate = 1; break;
        case K_IGNORE: req.ignore_time = 1; break;
        case K_FS:
            fs_text = v;
            if (rq_cli_parse_double(v, &req.fs_hz) || !(req.fs_hz > 0))
                return rq_cli_usage_error(u, "--fs needs a positive number, got '%s'", v);
            break;
        case K_TIME: req.time_column = v; break;
        case K_AXIS: {
            const char *eq = strchr(v, '=');
            char ax[8];
            rq_axis axis;
            if (!eq || eq == v || (size_t)(eq - v) >= sizeof ax || eq[1] == '\0')
                return rq_cli_usage_error(u, "--axis needs AXIS=COLUMN (x, y, z, rx, ry, rz), got '%s'", v);
            memcpy(ax, v, (size_t)(eq - v));
            ax[eq - v] = '\0';
            if (rq_iso_axis_parse(ax, &axis)) return rq_cli_bad_value(&p, "unknown axis", ax, axes, N_(axes));
            if (req.axis_column[axis]) return rq_cli_usage_error(u, "axis %s is given twice", ax);
            req.axis_column[axis] = eq + 1;
            break;
        }
        case K_W: {
            const char *eq = strchr(v, '=');
            if (!eq || eq == v || eq[1] == '\0')
                return rq_cli_usage_error(u, "--weighting needs COLUMN=W, got '%s'", v);
            if (req.noverrides >= RQ_ISO_MAX_CHANNELS)
                return rq_cli_usage_error(u, "at most %d --weighting options", RQ_ISO_MAX_CHANNELS);
            rq_weighting w;
            if (rq_iso_weighting_parse(eq + 1, &w))
                return rq_cli_bad_value(&p, "unknown weighting", eq + 1, weightings, N_(weightings));
            static char cols[RQ_ISO_MAX_CHANNELS][RQ_ISO_NAME_MAX];
            size_t len = (size_t)(eq - v);
            if (len >= RQ_ISO_NAME_MAX) return rq_cli_usage_error(u, "column name too long in '%s'", v);
            memcpy(cols[req.noverrides], v, len);
            cols[req.noverrides][len] = '\0';
            req.override_column[req.noverrides] = cols[req.noverrides];
            req.override_weighting[req.noverrides++] = w;
            break;
        }
        case K_POSTURE:
            if (rq_iso_posture_parse(v, &req.posture))
                return rq_cli_bad_value(&p, "unknown posture", v, postures, N_(postures));
            break;
        case K_LOCATION:
            if (rq_iso_location_parse(v, &req.location))
                return rq_cli_bad_value(&p, "unknown location", v, locations, N_(locations));
            break;
        case K_PURPOSE:
            if (rq_iso_purpose_parse(v, &req.purpose))
                return rq_cli_bad_value(&p, "unknown purpose", v, purposes, N_(purposes));
            break;
        case K_EXPOSURE:
            if (parse_duration(v, &req.exposure_s))
                return rq_cli_usage_error(u, "--exposure needs a positive duration such as 7200, 120min or 2h, got '%s'", v);
            break;
        case K_TAU:
            if (rq_cli_parse_double(v, &req.rater.tau_s) || !(req.rater.tau_s > 0) || req.rater.tau_s > 3600)
                return rq_cli_usage_error(u, "--tau needs a positive number of seconds (at most 3600), got '%s'", v);
            break;
        case K_SETTLE:
            if (rq_cli_parse_double(v, &req.rater.settle_s) || req.rater.settle_s < 0)
                return rq_cli_usage_error(u, "--settle needs a number of seconds >= 0, got '%s'", v);
            break;
        case K_B1:
            if (parse_pair(v, &req.health.b1_lower, &req.health.b1_upper))
                return rq_cli_usage_error(u, "--health-b1 needs LO,HI with 0 < LO <= HI (m/s^2 at 8 h), got '%s'", v);
            break;
        case K_B2:
            if (parse_pair(v, &req.health.b2_lower, &req.health.b2_upper))
                return rq_cli_usage_error(u, "--health-b2 needs LO,HI with 0 < LO <= HI (m/s^1.75), got '%s'", v);
            break;
        default:
            if (path) return rq_cli_usage_error(u, "rate takes one FILE, got '%s' and '%s'", path, v);
            path = v;
        }
    }
    if (!path) return rq_cli_usage_error(u, "rate needs a FILE (CSV, '-' for standard input)");
    if (fs_text && req.time_column) return rq_cli_usage_error(u, "give --fs or --time, not both");
    rq_iso_report *rep = calloc(1, sizeof *rep);
    rq_session *s = rq_session_new();
    if (!rep || !s) {
        free(rep);
        rq_session_free(s);
        fprintf(stderr, "rideq: out of memory\n");
        return 1;
    }
    rq_cli_limits_apply(&lim, s);
    progress pg = {isatty(2), now_s(), 0};
    req.progress = on_progress;
    req.progress_ctx = &pg;
    rq_status st = rq_iso_rate_csv(s, path, &req, rep);
    int status;
    if (st == RQ_ERR_NOMEM) {
        rq_cli_finish(s);
        fprintf(stderr, "rideq: out of memory\n");
        status = 1;
    } else if (st == RQ_ERR_NUMERIC) {
        rq_cli_finish(s);
        status = 1;
    } else if (st != RQ_OK) {
        status = rq_cli_finish(s);
        if (status == 0) status = 2;
    } else {
        rq_cli_finish(s); /* warnings, if any */
        int nonfinite = 0;
        if (json) print_json(path, &req, rep, &nonfinite);
        else print_text(path, rep);
        status = 0;
        if (nonfinite) {
            fprintf(stderr, "rideq: a non-finite number was computed (the output holds null)\n");
            status = 1;
        }
    }
    rq_session_free(s);
    free(rep);
    return status;
}

int rq_cmd_iso(int argc, char **argv)
{
    static const char *const subs[] = {"weights", "rate"};
    if (argc < 2) return rq_cli_usage_error(usage_iso, "iso needs a subcommand: weights or rate");
    const char *sub = argv[1];
    if (!strcmp(sub, "--help") || !strcmp(sub, "-h") || (strlen(sub) > 2 && !strncmp("--help", sub, strlen(sub)))) {
        static const rq_cli_help help = {
            usage_iso,
            "ISO 2631 frequency weightings and ratings of measured acceleration.\n\n"
            "  weights  the weightings, analogue or digital ('rideq help iso weights')\n"
            "  rate     rate a measured acceleration CSV per ISO 2631-1 ('rideq help iso rate')",
            "  -h, --help   this text; 'rideq iso SUBCOMMAND --help' for each\n",
            0,
            NULL,
            "  rideq iso weights --weighting Wk --freq 1,4,8,16\n"
            "  rideq iso rate measured.csv --fs 1000 --axis z=az\n",
        };
        rq_cli_print_help(&help);
        return 0;
    }
    if (strcmp(sub, "weights") == 0) return cmd_weights(argc - 1, argv + 1);
    if (strcmp(sub, "rate") == 0) return cmd_rate(argc - 1, argv + 1);
    fprintf(stderr, "rideq iso: unknown subcommand '%s'\n", sub);
    const char *best = rq_suggest(sub, subs, 2);
    if (best) fprintf(stderr, "rideq iso: did you mean '%s'?\n", best);
    fprintf(stderr, "%s\n", usage_iso);
    return 2;
}
