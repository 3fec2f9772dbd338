/*
 * report_internal.h — what the parts of the report share (not installed):
 * the report being drawn (rep), the overall rating's extreme distributions
 * (dist), the figure bookkeeping and the small formatting helpers.  The
 * files, one figure family each (docs/report.md):
 *   report.c          the entry point rq_report_write, warnings, the plant's
 *                     modes, figure bookkeeping
 *   report_frf.c      frequency responses per seat and the ISO weightings
 *                     (paper Fig. 1)
 *   report_seats.c    per-seat bars: VDV_rel and the comfort classes (Fig. 6)
 *   report_overall.c  the extreme distributions re-rated, PI against n_p
 *                     (Fig. 7)
 *   report_seatmap.c  the seat maps (Fig. 8)
 *   report_band.c     the rotor-speed band: PI and a_v against rotor speed
 *   report_harmonics.c the per-harmonic levels table
 *   report_contact.c  contact points, SEAT and the seat transmissibility
 *   report_html.c     report.html: summary, tables, the model, the figures
 * Drawing goes through runtime/plot.c, svg.c and page.c.
 */
#ifndef RQ_REPORT_INTERNAL_H
#define RQ_REPORT_INTERNAL_H

#include <stddef.h>

#include "page.h"
#include "report.h"
#include "results.h"
#include "study.h"
#include "svg.h"

#define MAX_WARN 40
#define DEFAULT_POINTS 400
/* the same for a sparse plant (runtime/sparse.h): each point a sparse LU */
#define SPARSE_POINTS 41
#define INK "#222222"
#define MUTED "#666666"
#define TITLE_LEN 160     /* a figure title is cut at TITLE_LEN - 1 bytes */

typedef rq_fig fig; /* runtime/page.h; section is one of SEC_* */

/* The report's sections, in page order (report_html.c names them). */
enum { SEC_SEATS, SEC_LEVELS, SEC_BAND, SEC_OVERALL, SEC_SEATMAP, SEC_FRF, SEC_WEIGHT, SEC_COUNT };

typedef struct dist { /* one seating distribution of the overall rating */
    unsigned char *occ;   /* per seat */
    double *a_v;          /* per seat */
    double pi;            /* recomputed here */
    double pi_row;        /* the enumeration's */
} dist;

typedef struct rep {
    const rq_results *r;
    const rq_rt_study *st;
    rq_report_options o;
    const rq_overall *ov;
    rq_figs figs;         /* ids "f<index>-" */
    char warn[MAX_WARN][256];
    size_t nwarn, nwarn_lost;
    int has_frf;
    rq_report_frf frf;
    size_t nmodes;        /* elastic plant modes (Im lambda > 0), ascending in frequency */
    double *mode_f, *mode_z;
    size_t nov, nps;      /* configurations rated overall; passenger seats */
    dist *dist;           /* [(k (nps + 1) + n_p) 2 + kind], kind 0 min, 1 max */
    char *err;
    size_t errlen;
} rep;

/* ---- report.c --------------------------------------------------------------- */

/* A warning for the page (the first MAX_WARN kept, the rest counted). */
void rq_rep_warn(rep *R, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* The report's error message (replacing what was there). */
void rq_rep_err(rep *R, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Colour and dash index of configuration c: the baseline black and solid,
 * the others in study order. */
size_t rq_rep_conf_style(const rq_rt_study *st, size_t c);
/* v with `digits` significant digits (%.*g) into b, -0 as 0. */
void rq_rep_fmt_g(char *b, size_t n, double v, int digits);
/* The comfort classes of a seat result, joined with " / ". */
void rq_rep_comfort_join(const rq_seat_result *sr, char *buf, size_t n);

/* A new figure plots/STEM[-PART].svg in section; NULL when out of memory
 * (the error set). */
fig *rq_rep_fig_new(rep *R, const char *stem, const char *part, int section);
/* Close f's drawing w with its caption (copied). */
rq_status rq_rep_fig_done(rep *R, fig *f, rq_svg *w, const char *caption);
/* Start the drawing of f in w (its own id prefix): a width x height
 * document described by desc, with f's title across the top. */
void rq_rep_fig_begin(const rep *R, const fig *f, rq_svg *w, double width, double height, const char *desc);

/* ---- the figure families ------------------------------------------------------ */

/* plots/weighting.svg (report_frf.c). */
rq_status rq_rep_fig_weighting(rep *R);
/* plots/frf-SEAT.svg of seat s; buf holds frf.nf values (report_frf.c). */
rq_status rq_rep_fig_frf(rep *R, size_t s, double *buf);
/* plots/vdv-rel.svg and plots/comfort-CONF.svg (report_seats.c). */
rq_status rq_rep_fig_vdv_rel(rep *R);
rq_status rq_rep_fig_comfort(rep *R, size_t c);

/* The extreme distributions of every configuration and n_p of the overall
 * rating, solved and rated seat by seat as rq_study_run rates, their PI
 * checked against the enumeration's (report_overall.c).  R->dist owned by
 * R: rq_rep_dists_free. */
rq_status rq_rep_dists_compute(rep *R);
void rq_rep_dists_free(rep *R);
dist *rq_rep_dist_at(const rep *R, size_t k, size_t np, int kind);
/* plots/overall.svg (report_overall.c). */
rq_status rq_rep_fig_overall(rep *R);
/* plots/seatmap-CONF.svg of every configuration rated overall
 * (report_seatmap.c). */
rq_status rq_rep_seatmaps(rep *R);

/* plots/band-pi.svg and plots/band-av-CONF.svg when the study has a
 * rotor-speed band (report_band.c). */
rq_status rq_rep_fig_band(rep *R);

/* The per-harmonic levels table (report_harmonics.c). */
void rq_rep_html_levels(rq_svg *w, const rep *R);
/* plots/levels-POINT.svg of every seat and station (report_harmonics.c). */
rq_status rq_rep_fig_levels(rep *R);
/* The criteria table, with criteria (report_harmonics.c). */
void rq_rep_html_criteria(rq_svg *w, const rep *R);

/* The contact points and SEAT table; plots/transmissibility.svg
 * (report_contact.c). */
void rq_rep_html_contacts(rq_svg *w, const rep *R);
rq_status rq_rep_fig_transmissibility(rep *R);

/* The warnings of the run itself into R (report_html.c). */
void rq_rep_gather_warnings(rep *R);
/* report.html into *out (owned by the caller) (report_html.c). */
rq_status rq_rep_build_html(rep *R, char **out);

#endif
