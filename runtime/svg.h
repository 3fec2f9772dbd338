/*
 * svg.h — a small XML/SVG writer into a growable buffer (not installed).
 *
 * The report (runtime/report.c) draws every figure through this writer and
 * the chart helpers of runtime/plot.h, and writes its HTML page with it too.
 * It is an element builder: rq_svg_open starts "<tag", rq_svg_attr* add
 * attributes (values escaped), the first child or text closes the start tag,
 * rq_svg_close writes "/>" or "</tag>".  So the output is well-formed by
 * construction: every element is closed in order, attribute values and text
 * are escaped, characters XML 1.0 forbids are replaced, and a non-finite
 * number is never written (it becomes 0 and sets RQ_SVG_ERR_NONFINITE, so
 * the caller fails loudly instead of drawing nonsense).
 *
 * Errors are sticky flags (SQLite style): after an out-of-memory or a misuse
 * the writer keeps accepting calls, writes nothing more, and rq_svg_error
 * says what went wrong first.  Memory comes from runtime/mem.h.
 */
#ifndef RQ_SVG_H
#define RQ_SVG_H

#include <stddef.h>

#define RQ_SVG_MAX_DEPTH 32

enum {
    RQ_SVG_ERR_NOMEM = 1u << 0,     /* the buffer could not grow */
    RQ_SVG_ERR_NONFINITE = 1u << 1, /* a NaN or infinity was given as a number */
    RQ_SVG_ERR_NESTING = 1u << 2    /* too deep, close without open, attribute after content */
};

typedef struct rq_svg {
    char *buf;        /* NUL-terminated output (owned) */
    size_t len, cap;
    unsigned err;     /* RQ_SVG_ERR_* */
    size_t depth;
    const char *tag[RQ_SVG_MAX_DEPTH]; /* open elements (static or caller-kept names) */
    unsigned char has_text[RQ_SVG_MAX_DEPTH]; /* the element holds character data */
    int start_open;   /* "<tag ..." written, '>' not yet */
    unsigned next_id; /* rq_svg_id counter */
    int html;         /* HTML serialisation: empty non-void elements get an end tag */
    char id_prefix[24];
} rq_svg;

/* Start an empty document; id_prefix (may be NULL) begins every id made by
 * rq_svg_id, so several SVGs inlined in one HTML page never share an id. */
void rq_svg_init(rq_svg *w, const char *id_prefix);
/* Write HTML rather than XML from now on: an empty element other than
 * HTML's void elements (meta, br, hr, img, ...) is written "<td></td>",
 * never "<td/>", which an HTML parser would take as an open tag.  The output
 * stays well-formed XML too. */
void rq_svg_set_html(rq_svg *w, int html);
/* Free the buffer; the writer may be initialised again. */
void rq_svg_free(rq_svg *w);
/* Take the output (NUL-terminated, free with rq_free) and reset the writer;
 * NULL after an error (the buffer is freed then). */
char *rq_svg_take(rq_svg *w, size_t *len);

/* "<tag"; tag must stay valid until its rq_svg_close (string literals). */
void rq_svg_open(rq_svg *w, const char *tag);
/* An attribute of the element just opened; value escaped. */
void rq_svg_attr(rq_svg *w, const char *name, const char *value);
/* A coordinate or length: rounded to 0.01, trailing zeros dropped. */
void rq_svg_attr_num(rq_svg *w, const char *name, double v);
/* A data value written to round-trip (rq_num_format), for tests and tooltips. */
void rq_svg_attr_val(rq_svg *w, const char *name, double v);
/* printf-style attribute value (escaped after formatting). */
void rq_svg_attr_fmt(rq_svg *w, const char *name, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* points="x0,y0 x1,y1 ..." of n points (coordinates as rq_svg_attr_num). */
void rq_svg_attr_points(rq_svg *w, const char *name, size_t n, const double *x, const double *y);
/* Escaped character data inside the current element. */
void rq_svg_text(rq_svg *w, const char *text);
/* Trusted markup written as is (a doctype, a constant style sheet). */
void rq_svg_raw(rq_svg *w, const char *markup);
/* An already well-formed document (a figure) inlined as a child of the
 * current element, without its leading XML declaration "<?xml ...?>". */
void rq_svg_embed(rq_svg *w, const char *doc);
/* Close the innermost open element. */
void rq_svg_close(rq_svg *w);
/* Close every open element; returns the error flags (0: complete). */
unsigned rq_svg_finish(rq_svg *w);
unsigned rq_svg_error(const rq_svg *w);

/* A new document-unique id "PREFIXname-N" into buf (for clip paths). */
void rq_svg_id(rq_svg *w, const char *name, char *buf, size_t n);

/* Shorthands: an empty element with the usual attributes.  stroke/fill NULL
 * leave the attribute out (SVG defaults: no stroke, black fill). */
void rq_svg_line(rq_svg *w, double x1, double y1, double x2, double y2, const char *stroke, double width,
                 const char *dash);
void rq_svg_rect(rq_svg *w, double x, double y, double wd, double ht, const char *fill, const char *stroke);
/* A <text> element: anchor "start", "middle" or "end"; size in px;
 * rotate (degrees, about x, y); weight NULL or "bold". */
void rq_svg_label(rq_svg *w, double x, double y, const char *anchor, double size, const char *fill, double rotate,
                  const char *weight, const char *text);

/* Number of code points of a UTF-8 string (for estimating text widths). */
size_t rq_svg_utf8_len(const char *s);

#endif
