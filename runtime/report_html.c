/*
 * report_html.c — report.html: one self-contained page (no script, no link
 * to another file, nothing to fetch) with the summary, the per-seat and
 * overall tables, the model (plant, devices, seats and occupants with their
 * ports and modes), the warnings, and every figure inline by section.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "frf.h"
#include "mem.h"
#include "plant.h"
#include "plot.h"
#include "report_internal.h"
#include "stability.h"

/* ---- HTML ----------------------------------------------------------------------- */

static void h_fmt(rq_svg *w, const char *tag, const char *cls, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void h_fmt(rq_svg *w, const char *tag, const char *cls, const char *fmt, ...)
{
    char b[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b, sizeof b, fmt, ap);
    va_end(ap);
    rq_page_text(w, tag, cls, b);
}

static void h_num(rq_svg *w, double v, int digits)
{
    char b[40];
    rq_rep_fmt_g(b, sizeof b, v, digits);
    rq_page_text(w, "td", "n", b);
}

static const char *const sec_id[SEC_COUNT] = {"seats", "levels", "band", "overall", "seatmaps", "frf",
                                              "weighting"};
static const char *const sec_title[SEC_COUNT] = {"Per-seat comparison", "Per-harmonic levels", "Rotor-speed band",
                                                 "Overall rating", "Seat maps", "Frequency responses",
                                                 "Weighting curves"};

static const char *form_name(const rq_plant *pl)
{
    return pl->form == RQ_PLANT_SS ? "state space" : pl->form == RQ_PLANT_MCK ? "structural (M, C, K)" : pl->form == RQ_PLANT_SPARSE ? "sparse structural (M, C, K)" : "modal";
}

static void html_summary(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    rq_page_text(w, "h2", NULL, "Summary");
    rq_svg_open(w, "section");
    rq_svg_attr(w, "id", "summary");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    const char *hd[] = {"configuration", "devices", "PI (m/s\xC2\xB2)", "PI / baseline", "VDV_rel min",
                        "VDV_rel max",   "seats better / worse", "rcond_min (at Hz)"};
    for (size_t i = 0; i < sizeof hd / sizeof *hd; i++) rq_page_text(w, "th", NULL, hd[i]);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t c = 0; c < st->nconf; c++) {
        rq_page_open(w, "tr", NULL);
        rq_page_open(w, "td", NULL);
        rq_svg_open(w, "span");
        rq_svg_attr(w, "class", "sw");
        rq_svg_attr_fmt(w, "style", "background:%s", rq_plot_color(rq_rep_conf_style(st, c)));
        rq_svg_close(w);
        rq_svg_text(w, st->conf[c].name);
        if (c == st->baseline) rq_svg_text(w, " (baseline)");
        rq_svg_close(w);
        char dev[512];
        size_t off = 0;
        dev[0] = '\0';
        for (size_t d = 0; d < st->conf[c].ndev && off < sizeof dev; d++)
            off += (size_t)snprintf(dev + off, sizeof dev - off, "%s%s", d ? ", " : "", st->conf[c].dev[d].name);
        for (size_t d = 0; d < st->conf[c].nact && off < sizeof dev; d++)
            off += (size_t)snprintf(dev + off, sizeof dev - off, "%s%s", off ? ", " : "", st->conf[c].act[d].name);
        rq_page_text(w, "td", NULL, st->conf[c].ndev + st->conf[c].nact ? dev : "none");
        h_num(w, r->pi[c], 4);
        h_num(w, r->pi[st->baseline] > 0 ? r->pi[c] / r->pi[st->baseline] : 0, 4);
        double lo = INFINITY, hi = 0;
        size_t better = 0, worse = 0;
        for (size_t s = 0; s < st->nseats; s++) {
            double v = r->conf[c].seat[s].vdv_rel;
            lo = fmin(lo, v);
            hi = fmax(hi, v);
            better += v < 1 - 1e-9;
            worse += v > 1 + 1e-9;
        }
        h_num(w, st->nseats ? lo : 0, 3);
        h_num(w, hi, 3);
        h_fmt(w, "td", "n", "%zu / %zu", better, worse);
        h_fmt(w, "td", "n", "%.3g (%.4g)", r->conf[c].rcond_min, r->conf[c].rcond_f_hz);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    size_t nocc = 0;
    for (size_t s = 0; s < st->nseats; s++) nocc += r->occ[s] != 0;
    h_fmt(w, "p", "note",
          "PI (paper Eq. 16) of the occupancy of this run: %zu of %zu seats occupied. VDV_rel is the VDV over the "
          "baseline's at the same seat (Eq. 12); \"better\" is below 1.",
          nocc, st->nseats);
    double mp, ms, mo;
    rq_study_masses(st, r->occ, &mp, &ms, &mo);
    if (mp >= 0)
        h_fmt(w, "p", "note mass",
              "Mass of the model: plant %.1f kg + seats %.1f kg + occupants %.1f kg = %.1f kg%s", mp, ms, mo,
              mp + ms + mo, st->tow_kg > 0 ? "" : ".");
    else
        h_fmt(w, "p", "note mass", "Mass of the model: plant not known (state-space or modal); seats %.1f kg, "
              "occupants %.1f kg%s", ms, mo, st->tow_kg > 0 ? "" : ".");
    if (st->tow_kg > 0)
        h_fmt(w, "p", "note mass", "The loads are scaled to a take-off mass of %.1f kg%s.", st->tow_kg,
              mp >= 0 && fabs(st->tow_kg / (mp + ms + mo) - 1) > 0.05 ? ", more than 5 % from the model's" : "");
    if (st->band.n)
        h_fmt(w, "p", "note", "Rotor-speed band: %s from %.4g to %.4g %% of %.6g in %zu speeds; ratings at the %s.",
              st->band.param, st->band.percent[0], st->band.percent[st->band.n - 1], st->band.nominal, st->band.n,
              st->band.worst ? "band's worst (each seat at its worst speed, PI the largest)" : "nominal speed");
    rq_svg_close(w);
}

static void html_seat_table(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    rq_page_text(w, "h3", NULL, "Ratings per seat");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "seat");
    rq_page_text(w, "th", NULL, "role");
    for (size_t c = 0; c < st->nconf; c++) {
        rq_svg_open(w, "th");
        rq_svg_attr(w, "colspan", c == st->baseline ? "2" : "3");
        rq_svg_text(w, st->conf[c].name);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "");
    rq_page_text(w, "th", NULL, "");
    for (size_t c = 0; c < st->nconf; c++) {
        rq_page_text(w, "th", NULL, "a_v (m/s\xC2\xB2)");
        if (c != st->baseline) rq_page_text(w, "th", NULL, "VDV_rel");
        rq_page_text(w, "th", NULL, "comfort (ISO 2631-1 C.2.3)");
    }
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t s = 0; s < st->nseats; s++) {
        rq_page_open(w, "tr", NULL);
        rq_page_text(w, "td", NULL, st->seat[s].name);
        rq_page_text(w, "td", NULL,
               st->seat[s].crew ? "crew" : R->r->conf[0].seat[s].occupied ? "passenger" : "passenger (empty)");
        for (size_t c = 0; c < st->nconf; c++) {
            const rq_seat_result *sr = &R->r->conf[c].seat[s];
            h_num(w, sr->a_v, 4);
            if (c != st->baseline) {
                char b[32];
                rq_rep_fmt_g(b, sizeof b, sr->vdv_rel, 3);
                rq_page_text(w, "td", sr->vdv_rel < 1 - 1e-9 ? "n better" : sr->vdv_rel > 1 + 1e-9 ? "n worse" : "n",
                             b);
            }
            char cf[256];
            rq_rep_comfort_join(sr, cf, sizeof cf);
            rq_page_text(w, "td", NULL, cf);
        }
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
}

static void html_overall_table(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    size_t nov = rq_overall_config_count(R->ov), nps = rq_overall_passenger_count(R->ov);
    rq_page_text(w, "h3", NULL, "PI per number of passengers");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "n_p");
    rq_page_text(w, "th", NULL, "distributions");
    for (size_t k = 0; k < nov; k++) {
        rq_svg_open(w, "th");
        rq_svg_attr(w, "colspan", "2");
        rq_svg_text(w, st->conf[rq_overall_config(R->ov, k)].name);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "");
    rq_page_text(w, "th", NULL, "");
    for (size_t k = 0; k < nov; k++) {
        rq_page_text(w, "th", NULL, "PI min (m/s\xC2\xB2)");
        rq_page_text(w, "th", NULL, "PI max (m/s\xC2\xB2)");
    }
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t np = 0; np <= nps; np++) {
        rq_page_open(w, "tr", NULL);
        h_fmt(w, "td", "n", "%zu", np);
        rq_overall_row row;
        rq_overall_get_row(R->ov, 0, np, &row);
        h_fmt(w, "td", "n", "%.0f%s", row.total, row.exhaustive ? "" : " (searched)");
        for (size_t k = 0; k < nov; k++) {
            rq_overall_get_row(R->ov, k, np, &row);
            h_num(w, row.pi_min, 4);
            h_num(w, row.pi_max, 4);
        }
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
}

/* Every plant input some network or load touches, with who uses it. */
static void html_ports(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_plant *pl = st->plant;
    rq_page_text(w, "h3", NULL, "Plant channels used");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "channel");
    rq_page_text(w, "th", NULL, "used by");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    size_t nused = 0;
    for (size_t ch = 0; ch < pl->m; ch++) {
        char who[768];
        size_t off = 0;
        who[0] = '\0';
#define ADD(...)                                                                                           \
    do {                                                                                                   \
        if (off < sizeof who) off += (size_t)snprintf(who + off, sizeof who - off, __VA_ARGS__);           \
    } while (0)
        for (size_t h = 0; h < st->nh; h++)
            for (size_t i = 0; i < st->h[h].nf; i++)
                if (st->h[h].in[i] == ch) ADD("%sload %.4g Hz", off ? "; " : "", st->h[h].f_hz);
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_rt_attach *a = &st->seat[s].empty.at;
            for (size_t k = 0; k < a->nports; k++)
                if (a->chan[k] == ch) ADD("%sseat %s", off ? "; " : "", st->seat[s].name);
        }
        for (size_t c = 0; c < st->nconf; c++)
            for (size_t d = 0; d < st->conf[c].ndev; d++) {
                const rq_rt_attach *a = &st->conf[c].dev[d];
                for (size_t k = 0; k < a->nports; k++)
                    if (a->chan[k] == ch)
                        ADD("%s%s/%s port %s", off ? "; " : "", st->conf[c].name, a->name,
                            rq_network_port_label(a->net, k));
            }
#undef ADD
        if (!off) continue;
        nused++;
        rq_page_open(w, "tr", NULL);
        rq_page_open(w, "td", NULL);
        rq_page_text(w, "code", NULL, pl->in_name[ch]);
        rq_svg_close(w);
        rq_page_text(w, "td", NULL, who);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    (void)nused;
}

static void modes_text(const rq_network *net, char *buf, size_t n)
{
    const rq_net_mode *m = NULL;
    size_t nm = rq_network_modes(net, &m), off = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < nm && i < 12 && off < n; i++)
        off += (size_t)snprintf(buf + off, n - off, "%s%.4g Hz (\xCE\xB6 %.3g)", i ? ", " : "", m[i].frequency_hz,
                                m[i].damping_ratio);
    if (nm > 12 && off < n) snprintf(buf + off, n - off, ", ... (%zu modes)", nm);
    if (!nm) snprintf(buf, n, "none (ports held)");
}

/* The model's first table: plant, harmonics, seats, rating. */
static void html_model_table(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    const rq_plant *pl = st->plant;
    rq_page_text(w, "h2", NULL, "Model summary");
    rq_svg_open(w, "section");
    rq_svg_attr(w, "id", "model");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "tbody", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "plant");
    h_fmt(w, "td", NULL, "%s: %s, %zu %s, %zu inputs, %zu outputs", pl->name, form_name(pl), pl->n,
          pl->form == RQ_PLANT_SS ? "states" : pl->form == RQ_PLANT_MODAL ? "modes" : "DOFs", pl->m, pl->p);
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "harmonics");
    char hb[512];
    size_t off = 0;
    hb[0] = '\0';
    for (size_t h = 0; h < st->nh && off < sizeof hb; h++) {
        off += (size_t)snprintf(hb + off, sizeof hb - off, "%s%.6g Hz:", h ? "; " : "", st->h[h].f_hz);
        for (size_t i = 0; i < st->h[h].nf && off < sizeof hb; i++)
            off += (size_t)snprintf(hb + off, sizeof hb - off, " %s %.4g N at %.3g\xC2\xB0", pl->in_name[st->h[h].in[i]],
                                    cabs(st->h[h].amp[i]), carg(st->h[h].amp[i]) * 180 / M_PI);
    }
    rq_page_text(w, "td", NULL, hb);
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "seats");
    size_t ncrew = 0;
    for (size_t s = 0; s < st->nseats; s++) ncrew += st->seat[s].crew != 0;
    h_fmt(w, "td", NULL, "%zu (%zu crew, %zu passenger seats)", st->nseats, ncrew, st->nseats - ncrew);
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "rating");
    h_fmt(w, "td", NULL, "ISO 2631-1 %s, %s, at the %s; exposure %.6g s; %s solution", rq_iso_purpose_name(st->rating.purpose),
          rq_iso_posture_name(st->rating.posture), rq_iso_location_name(st->rating.location), st->rating.exposure_s,
          r->monolithic ? "monolithic" : "interface");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_svg_close(w);
}

/* Every device of every configuration with its ports and tuning. */
/* The harmonic optimal control's actuator forces (issue 23): what sizes an
 * actuator, per configuration, actuator and harmonic. */
static void html_hoc_forces(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    size_t any = 0;
    for (size_t c = 0; c < st->nconf; c++) any += R->r->conf[c].nhoc && R->r->conf[c].hoc_f && !R->r->conf[c].failure;
    if (!any) return;
    rq_page_text(w, "h3", NULL, "Actuator forces of harmonic optimal control (peak, N or N m, and phase)");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "configuration");
    rq_page_text(w, "th", NULL, "actuator");
    for (size_t h = 0; h < st->nh; h++) {
        char hd[64];
        snprintf(hd, sizeof hd, "%.4g Hz", st->h[h].f_hz);
        rq_page_text(w, "th", NULL, hd);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t c = 0; c < st->nconf; c++) {
        const rq_conf_result *cr = &R->r->conf[c];
        if (!cr->nhoc || !cr->hoc_f || cr->failure) continue;
        size_t k = 0;
        for (size_t d = 0; d < st->conf[c].nact; d++) {
            const rq_rt_active *a = &st->conf[c].act[d];
            if (a->kind != RQ_DEV_HOC) continue;
            for (size_t i = 0; i < a->na; i++, k++) {
                char nm[256];
                snprintf(nm, sizeof nm, "%s: %s", a->name, st->plant->in_name[a->act[i]]);
                rq_page_open(w, "tr", NULL);
                rq_page_text(w, "td", NULL, st->conf[c].name);
                rq_page_text(w, "td", NULL, nm);
                for (size_t h = 0; h < st->nh; h++) {
                    rq_cplx f = cr->hoc_f[k + cr->nhoc * h];
                    char v[64];
                    snprintf(v, sizeof v, "%.4g at %.1f\xC2\xB0", cabs(f), carg(f) * 180 / M_PI);
                    rq_page_text(w, "td", NULL, v);
                }
                rq_svg_close(w);
            }
        }
    }
    rq_svg_close(w);
    rq_svg_close(w);
}

static void html_devices(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_plant *pl = st->plant;
    size_t off;
    rq_page_text(w, "h3", NULL, "Devices and their tuning frequencies");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    const char *hd[] = {"configuration", "device", "network", "ports", "modes with the ports held (tuning)"};
    for (size_t i = 0; i < 5; i++) rq_page_text(w, "th", NULL, hd[i]);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    size_t ndev = 0;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].ndev; d++) {
            const rq_rt_attach *a = &st->conf[c].dev[d];
            char ports[512], modes[768];
            off = 0;
            ports[0] = '\0';
            for (size_t k = 0; k < a->nports && off < sizeof ports; k++)
                off += (size_t)snprintf(ports + off, sizeof ports - off, "%s%s \xE2\x86\x92 %s", k ? ", " : "",
                                        rq_network_port_label(a->net, k), pl->in_name[a->chan[k]]);
            modes_text(a->net, modes, sizeof modes);
            rq_page_open(w, "tr", NULL);
            rq_page_text(w, "td", NULL, st->conf[c].name);
            rq_page_text(w, "td", NULL, a->name);
            rq_page_text(w, "td", NULL, rq_network_name(a->net));
            rq_page_text(w, "td", NULL, ports);
            rq_page_text(w, "td", NULL, modes);
            rq_svg_close(w);
            ndev++;
        }
    /* active devices (issue 23): sensors -> actuators, the closed loop */
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].nact; d++) {
            const rq_rt_active *a = &st->conf[c].act[d];
            static const char *const qn[3] = {"d", "v", "a"};
            char ports[768], loopt[256];
            off = 0;
            ports[0] = '\0';
            for (size_t k = 0; k < a->ns && off < sizeof ports; k++)
                off += (size_t)snprintf(ports + off, sizeof ports - off, "%s%s (%s)", k ? ", " : "",
                                        pl->out_name[a->sens[k]], qn[a->sorder[k]]);
            for (size_t k = 0; k < a->na && off < sizeof ports; k++)
                off += (size_t)snprintf(ports + off, sizeof ports - off, "%s%s", k ? ", " : " \xE2\x86\x92 ",
                                        pl->in_name[a->act[k]]);
            const rq_stability *sb = R->r->conf[c].stab;
            if (sb && a->kind == RQ_DEV_SS)
                snprintf(loopt, sizeof loopt, "closed loop: %zu states, smallest damping %.3g, abscissa %.3g 1/s", sb->n,
                         sb->min_zeta, sb->abscissa);
            else
                snprintf(loopt, sizeof loopt, "%s", a->kind == RQ_DEV_HOC ? "harmonic optimal control" : "measured table");
            rq_page_open(w, "tr", NULL);
            rq_page_text(w, "td", NULL, st->conf[c].name);
            rq_page_text(w, "td", NULL, a->name);
            rq_page_text(w, "td", NULL, a->kind == RQ_DEV_SS ? "active (state space)" : a->kind == RQ_DEV_FRF ? "frf table" : "hoc");
            rq_page_text(w, "td", NULL, ports);
            rq_page_text(w, "td", NULL, loopt);
            rq_svg_close(w);
            ndev++;
        }
    if (!ndev) {
        rq_page_open(w, "tr", NULL);
        rq_svg_open(w, "td");
        rq_svg_attr(w, "colspan", "5");
        rq_svg_text(w, "no devices in any configuration");
        rq_svg_close(w);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    html_hoc_forces(w, R);
}

/* One row per distinct seat network and state, with the seats using it. */
static void html_seat_nets(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    size_t off;
    rq_page_text(w, "h3", NULL, "Seat networks");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "network");
    rq_page_text(w, "th", NULL, "state");
    rq_page_text(w, "th", NULL, "seats");
    rq_page_text(w, "th", NULL, "modes with the floor held");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t s = 0; s < st->nseats; s++)
        for (int occ = 0; occ < 2; occ++) {
            const rq_network *net = occ ? st->seat[s].occupied.at.net : st->seat[s].empty.at.net;
            if (!net) continue;
            /* one row per distinct network name and state */
            int seen = 0;
            for (size_t t = 0; t < s && !seen; t++) {
                const rq_network *o = occ ? st->seat[t].occupied.at.net : st->seat[t].empty.at.net;
                seen = o && !strcmp(rq_network_name(o), rq_network_name(net));
            }
            if (seen) continue;
            char seats[512], modes[768];
            off = 0;
            seats[0] = '\0';
            for (size_t t = s; t < st->nseats && off < sizeof seats; t++) {
                const rq_network *o = occ ? st->seat[t].occupied.at.net : st->seat[t].empty.at.net;
                if (o && !strcmp(rq_network_name(o), rq_network_name(net)))
                    off += (size_t)snprintf(seats + off, sizeof seats - off, "%s%s", off ? ", " : "", st->seat[t].name);
            }
            modes_text(net, modes, sizeof modes);
            rq_page_open(w, "tr", NULL);
            rq_page_text(w, "td", NULL, rq_network_name(net));
            rq_page_text(w, "td", NULL, occ ? "occupied" : "empty");
            rq_page_text(w, "td", NULL, seats);
            rq_page_text(w, "td", NULL, modes);
            rq_svg_close(w);
        }
    rq_svg_close(w);
    rq_svg_close(w);
}

/* The plant's modes within a factor 1.25 of a harmonic, and its pole
 * counts. */
static void html_plant_modes(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    rq_page_text(w, "h3", NULL, "Plant modes near the evaluation frequencies");
    /* every mode within a factor 1.25 of a harmonic; those within 5 % (the
     * run's pole report, results.json) are flagged */
    size_t nnear = 0;
    for (size_t k = 0; k < R->nmodes; k++) {
        size_t hn = 0;
        double dd = INFINITY;
        for (size_t h = 0; h < st->nh; h++) {
            double d = fabs(R->mode_f[k] - st->h[h].f_hz) / st->h[h].f_hz;
            if (d < dd) dd = d, hn = h;
        }
        if (!st->nh) break; /* random loads: no harmonics */
        if (!(R->mode_f[k] <= 1.25 * st->h[hn].f_hz && R->mode_f[k] >= st->h[hn].f_hz / 1.25)) continue;
        if (!nnear++) {
            rq_page_open(w, "table", NULL);
            rq_page_open(w, "thead", NULL);
            rq_page_open(w, "tr", NULL);
            const char *ph[] = {"frequency (Hz)", "damping ratio", "nearest harmonic (Hz)", "distance", "within 5 %"};
            for (size_t i = 0; i < 5; i++) rq_page_text(w, "th", NULL, ph[i]);
            rq_svg_close(w);
            rq_svg_close(w);
            rq_page_open(w, "tbody", NULL);
        }
        rq_page_open(w, "tr", NULL);
        h_num(w, R->mode_f[k], 5);
        h_num(w, R->mode_z[k], 3);
        h_num(w, st->h[hn].f_hz, 6);
        h_fmt(w, "td", "n", "%+.1f %%", 100 * (R->mode_f[k] - st->h[hn].f_hz) / st->h[hn].f_hz);
        rq_page_text(w, "td", dd <= 0.05 ? "worse" : NULL, dd <= 0.05 ? "yes" : "");
        rq_svg_close(w);
    }
    if (nnear) {
        rq_svg_close(w);
        rq_svg_close(w);
    } else {
        rq_page_text(w, "p", "note", "No mode of the plant within a factor 1.25 of a harmonic.");
    }
    size_t n5 = 0;
    for (size_t k = 0; k < r->npoles; k++) n5 += (r->poles[k].flags & RQ_POLE_NEAR) != 0;
    h_fmt(w, "p", "note",
          "%zu of the plant's %zu modes (%.4g to %.4g Hz) shown; %zu within 5 %% of a harmonic (the run's pole "
          "report, results.json).",
          nnear, R->nmodes, R->nmodes ? R->mode_f[0] : 0.0, R->nmodes ? R->mode_f[R->nmodes - 1] : 0.0, n5);
    h_fmt(w, "p", "note",
          "The plant has %zu unstable and %zu marginally stable poles (rigid-body and flight-mechanics modes are "
          "expected on a free airframe: reported, not refused).",
          r->nunstable, r->nmarginal);
}

/* The highest harmonic of the study, its rotor-speed band's included. */
static double top_harmonic_hz(const rq_rt_study *st)
{
    double fh = 0;
    for (size_t h = 0; h < st->nh; h++) fh = fmax(fh, st->h[h].f_hz);
    for (size_t h = 0; h < st->band.n * st->nh; h++) fh = fmax(fh, st->band.h[h].f_hz);
    return fh;
}

/* A modal plant's truncation check (docs/theory.md, "Residual
 * flexibility"): the highest retained mode against the highest harmonic,
 * and per channel the share of its static flexibility the retained modes
 * capture. */
static void html_plant_truncation(rq_svg *w, const rep *R)
{
    const rq_plant *p = R->st->plant;
    rq_plant_trunc t;
    rq_plant_truncation(p, top_harmonic_hz(R->st), &t);
    if (!t.modal) return;
    rq_page_text(w, "h3", NULL, "Modal truncation");
    h_fmt(w, "p", t.freq_warn ? "warn" : "note",
          "%zu retained modes up to %.6g Hz; the highest harmonic, %.6g Hz, is %.3g of the highest mode (trusted up to "
          "%g). Residual flexibility: %s.",
          p->n, t.f_top_hz, t.f_harm_hz, t.f_top_hz > 0 ? t.f_harm_hz / t.f_top_hz : 0.0, RQ_MODAL_FREQ_FRACTION,
          t.residual ? "applied" : "none");
    if (!t.has_share) {
        rq_page_text(w, "p", "note",
                     "The channels' static flexibility is not known (neither 'static:' nor 'residual:' given): the "
                     "captured shares cannot be shown.");
        return;
    }
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    const char *ph[] = {"channel", "static flexibility captured by the modes", t.residual ? "with the residual" : "below 90 %"};
    for (size_t i = 0; i < 3; i++) rq_page_text(w, "th", NULL, ph[i]);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t c = 0; c < p->m; c++) {
        double sh = rq_plant_static_share(p, c);
        int low = !t.residual && sh < RQ_MODAL_SHARE_MIN;
        rq_page_open(w, "tr", NULL);
        rq_page_text(w, "td", NULL, p->in_name[c]);
        h_fmt(w, "td", "n", "%.4g %%", 100 * sh);
        rq_page_text(w, "td", low ? "worse" : NULL, t.residual ? "100 %" : low ? "yes" : "");
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
}

static void html_warnings(rq_svg *w, const rep *R)
{
    rq_page_text(w, "h3", NULL, "Warnings");
    if (R->nwarn) {
        rq_page_open(w, "ul", "warn");
        for (size_t i = 0; i < R->nwarn; i++) rq_page_text(w, "li", NULL, R->warn[i]);
        if (R->nwarn_lost) h_fmt(w, "li", NULL, "... and %zu more", R->nwarn_lost);
        rq_svg_close(w);
    } else {
        rq_page_text(w, "p", "note", "None.");
    }
}

static void html_model(rq_svg *w, rep *R)
{
    html_model_table(w, R);
    html_ports(w, R);
    html_devices(w, R);
    html_seat_nets(w, R);
    html_plant_modes(w, R);
    html_plant_truncation(w, R);
    html_warnings(w, R);
    rq_svg_close(w);
}

void rq_rep_gather_warnings(rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    if (r->nunstable)
        rq_rep_warn(R, "the plant has %zu unstable poles: a steady harmonic response may not exist in flight", r->nunstable);
    for (size_t k = 0; k < r->npoles; k++) {
        const rq_frf_pole_note *pn = &r->poles[k];
        if (pn->flags & RQ_POLE_NEAR)
            rq_rep_warn(R, "plant mode at %.4f Hz (damping %.3g) is %.1f %% from the %.4g Hz harmonic: the ratings are "
                    "sensitive to its frequency",
                 pn->freq_hz, pn->zeta, 100 * pn->dist, st->h[pn->near].f_hz);
    }
    rq_plant_trunc t;
    rq_plant_truncation(st->plant, top_harmonic_hz(st), &t);
    if (t.freq_warn)
        rq_rep_warn(R, "the harmonics go up to %.6g Hz, %.3g of the highest retained mode (%.6g Hz), above the %g up to "
                       "which the modal plant is trusted: retain the modes up to %.6g Hz",
                    t.f_harm_hz, t.f_harm_hz / t.f_top_hz, t.f_top_hz, RQ_MODAL_FREQ_FRACTION,
                    t.f_harm_hz / RQ_MODAL_FREQ_FRACTION);
    if (t.nlow)
        rq_rep_warn(R, "the retained modes capture only %.3g %% of the static flexibility at channel %s (%zu of %zu "
                       "channels below %g %%), and no residual is applied",
                    100 * t.worst_share, st->plant->in_name[t.worst], t.nlow, st->plant->m, 100 * RQ_MODAL_SHARE_MIN);
    for (size_t c = 0; c < st->nconf; c++)
        if (r->conf[c].rcond_min < 1e-10)
            rq_rep_warn(R, "configuration %s: the coupled system is ill-conditioned at %.4g Hz (rcond_min %.2g)",
                 st->conf[c].name, r->conf[c].rcond_f_hz, r->conf[c].rcond_min);
    if (R->ov) {
        if (rq_overall_interrupted(R->ov)) rq_rep_warn(R, "the overall rating was interrupted: its figures are partial");
        if (!rq_overall_exhaustive(R->ov))
            rq_rep_warn(R, "the overall rating searched the seating distributions (too many to enumerate): PI min and max "
                    "are the best found, not proven extremes");
    }
}

rq_status rq_rep_build_html(rep *R, char **out)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    rq_svg w;
    char title[1024];
    snprintf(title, sizeof title, "rideq report: %s", st->name);
    rq_page_begin(&w, title);
    h_fmt(&w, "h1", NULL, "Ride quality: %s", st->name);
    char hz[256];
    size_t off = 0;
    hz[0] = '\0';
    for (size_t h = 0; h < st->nh && off < sizeof hz; h++)
        off += (size_t)snprintf(hz + off, sizeof hz - off, "%s%.6g", h ? ", " : "", st->h[h].f_hz);
    h_fmt(&w, "p", "meta", "plant %s \xC2\xB7 %zu seats \xC2\xB7 %zu configurations, compared with '%s' \xC2\xB7 harmonics %s Hz",
          st->plant->name, st->nseats, st->nconf, st->conf[st->baseline].name, hz);
    h_fmt(&w, "p", "meta", "ISO 2631-1 %s rating, %s at the %s, exposure %.6g s \xC2\xB7 %s solution \xC2\xB7 rideq %s",
          rq_iso_purpose_name(st->rating.purpose), rq_iso_posture_name(st->rating.posture),
          rq_iso_location_name(st->rating.location), st->rating.exposure_s, r->monolithic ? "monolithic" : "interface",
          rq_version());
    if (r->noverrides) { /* rideq run --set: the model is not the files alone */
        char ov[900];
        size_t n = 0;
        ov[0] = '\0';
        for (size_t k = 0; k < r->noverrides && n < sizeof ov; k++) {
            char num[RQ_NUM_BUFSIZE];
            rq_num_format(num, r->override_value[k]);
            n += (size_t)snprintf(ov + n, sizeof ov - n, "%s%s = %s", k ? ", " : "", r->override_path[k], num);
        }
        h_fmt(&w, "p", "meta", "parameters overridden for this run: %s", ov);
    }
    rq_svg_open(&w, "nav");
    rq_page_open(&w, "ol", NULL);
    const char *ids[] = {"summary", "seats", "levels", "band", "overall", "seatmaps", "frf", "weighting", "model"};
    const char *names[] = {"Summary", "Per-seat comparison (Fig. 6)", "Per-harmonic levels", "Rotor-speed band",
                           "Overall rating (Fig. 7)",
                           "Seat maps (Fig. 8)", "Frequency responses", "Weighting curves (Fig. 1)",
                           "Model summary and warnings"};
    for (size_t i = 0; i < sizeof ids / sizeof *ids; i++) {
        rq_page_open(&w, "li", NULL);
        rq_svg_open(&w, "a");
        rq_svg_attr_fmt(&w, "href", "#%s", ids[i]);
        rq_svg_text(&w, names[i]);
        rq_svg_close(&w);
        rq_svg_close(&w);
    }
    rq_svg_close(&w);
    rq_svg_close(&w);
    html_summary(&w, R);
    for (int sec = 0; sec < SEC_COUNT; sec++) {
        rq_page_text(&w, "h2", NULL, sec_title[sec]);
        rq_svg_open(&w, "section");
        rq_svg_attr(&w, "id", sec_id[sec]);
        rq_page_figures(&w, &R->figs, sec);
        if (sec == SEC_SEATS) {
            html_seat_table(&w, R);
            rq_rep_html_contacts(&w, R);
        }
        if (sec == SEC_LEVELS) {
            rq_rep_html_levels(&w, R);
            rq_rep_html_criteria(&w, R);
        }
        if ((sec == SEC_OVERALL || sec == SEC_SEATMAP) && !R->ov)
            rq_page_text(&w, "p", "note",
                   "The overall rating over the seating distributions (paper \xC2\xA7" "4.2) is not part of this run, "
                   "so there is no figure here.");
        if (sec == SEC_OVERALL && R->ov) html_overall_table(&w, R);
        if (sec == SEC_SEATMAP && R->ov && R->nps < 2)
            rq_page_text(&w, "p", "note",
                         "Fewer than two passenger seats: every passenger count has one distribution.");
        if (sec == SEC_BAND && !R->st->band.n)
            rq_page_text(&w, "p", "note",
                         "The loads give no rotor-speed band (rotor_speed: in the loads file), so there is no figure "
                         "here.");
        if (sec == SEC_FRF && !R->has_frf)
            rq_page_text(&w, "p", "note", "The frequency responses could not be computed; see the warnings.");
        rq_svg_close(&w);
    }
    html_model(&w, R);
    rq_page_end(&w);
    unsigned e = rq_svg_finish(&w);
    if (e) {
        rq_svg_free(&w);
        if (e & RQ_SVG_ERR_NOMEM) {
            rq_rep_err(R, "out of memory");
            return RQ_ERR_NOMEM;
        }
        rq_rep_err(R, "report.html: %s", e & RQ_SVG_ERR_NONFINITE ? "a value is not finite" : "bad nesting");
        return RQ_ERR_NUMERIC;
    }
    *out = rq_svg_take(&w, NULL);
    return *out ? RQ_OK : RQ_ERR_NOMEM;
}

