/*
 * page.h — what the two report pages share (not installed): the list of
 * figures drawn into memory, the few HTML and SVG element helpers, and the
 * writing of DIR/plots/NAME.svg and DIR/report.html.
 *
 * Used by runtime/report.c (a study run) and batch/sweep_report.c (a
 * batch run), so a figure is named, finished, inlined and written the same
 * way in both.  Errors go to a caller's (err, errlen) buffer, as those
 * pages report them; errlen 0 means no message.
 */
#ifndef RQ_PAGE_H
#define RQ_PAGE_H

#include <stddef.h>

#include "rideq.h"
#include "svg.h"

typedef struct rq_fig {
    char file[128];       /* under plots/ */
    char title[200];
    char *caption;        /* plain text (owned) */
    char *svg;            /* the document (owned) */
    int section;          /* the page's grouping; 0 unless set */
} rq_fig;

typedef struct rq_figs {
    rq_fig *fig;
    size_t n, cap;
    char id_prefix;       /* first letter of each figure's element ids */
} rq_figs;

/* A new, zeroed figure at the end of L, named STEM.svg or STEM-PART.svg
 * (PART through rq_report_file_part, a clash numbered -2, -3, ...); NULL
 * when out of memory.  The pointer lasts until the next rq_figs_new. */
rq_fig *rq_figs_new(rq_figs *L, const char *stem, const char *part);
/* Start f's writer: its ids begin with "<id_prefix><index>-", so figures
 * inlined together in one page never share an id. */
void rq_figs_writer(const rq_figs *L, const rq_fig *f, rq_svg *w);
/* Finish w and keep the document and a copy of caption in f, which must be
 * the last figure of L; on an error the figure is dropped, w freed, and
 * the status (RQ_ERR_NOMEM, RQ_ERR_NUMERIC) and message say why. */
rq_status rq_figs_done(rq_figs *L, rq_fig *f, rq_svg *w, const char *caption, char *err, size_t errlen);
/* Free every figure and the list (the struct itself is the caller's). */
void rq_figs_free(rq_figs *L);

/* Write DIR/plots/ (created as needed) with every figure and then
 * DIR/report.html with html, each atomically.  RQ_ERR_IO or RQ_ERR_NOMEM
 * with "cannot create/write 'PATH': REASON" or "out of memory". */
rq_status rq_figs_write(const rq_figs *L, const char *dir, const char *html, char *err, size_t errlen);

/* <figure id="fig-NAME"> with the document, the caption and the file name,
 * for each figure of the given section. */
void rq_page_figures(rq_svg *w, const rq_figs *L, int section);

/* Start a page in w (initialised here, HTML serialisation): the doctype,
 * <html><head> with the charset, viewport and generator, <title>, the
 * report style sheet, then <body><main> left open; rq_page_end closes
 * the three. */
void rq_page_begin(rq_svg *w, const char *title);
void rq_page_end(rq_svg *w);

/* HTML elements: <tag class="cls"> left open (cls may be NULL), and the
 * same with text, closed. */
void rq_page_open(rq_svg *w, const char *tag, const char *cls);
void rq_page_text(rq_svg *w, const char *tag, const char *cls, const char *text);

/* SVG: an open <circle> (stroke may be NULL: none), and a <title> tooltip. */
void rq_page_circle(rq_svg *w, double cx, double cy, double r, const char *fill, const char *stroke, double sw);
void rq_page_tooltip(rq_svg *w, const char *text);

#endif
