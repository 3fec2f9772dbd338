/*
 * svg.c — XML/SVG element builder into a growable buffer; see svg.h.
 *
 * Escaping follows XML 1.0 §2.4 (character data) and §3.3.3 (attribute
 * values): & < > always, " in attributes; characters outside the Char
 * production (C0 controls other than tab, newline, carriage return) and
 * malformed UTF-8 bytes become U+FFFD, so a name taken from a YAML file can
 * never make a figure unparseable.
 */
#include "svg.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "mem.h"
#include "rideq.h"

void rq_svg_init(rq_svg *w, const char *id_prefix)
{
    memset(w, 0, sizeof *w);
    if (id_prefix) snprintf(w->id_prefix, sizeof w->id_prefix, "%s", id_prefix);
}

void rq_svg_set_html(rq_svg *w, int html) { w->html = html; }

static int html_void(const char *tag)
{
    static const char *const v[] = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta",
                                    "source", "track", "wbr"};
    for (size_t i = 0; i < sizeof v / sizeof *v; i++)
        if (!strcmp(tag, v[i])) return 1;
    return 0;
}

void rq_svg_free(rq_svg *w)
{
    rq_free(w->buf);
    w->buf = NULL;
    w->len = w->cap = 0;
}

char *rq_svg_take(rq_svg *w, size_t *len)
{
    char *b = w->buf;
    if (w->err || !b) {
        rq_free(b);
        b = NULL;
    }
    if (len) *len = b ? w->len : 0;
    w->buf = NULL;
    w->len = w->cap = 0;
    return b;
}

unsigned rq_svg_error(const rq_svg *w) { return w->err; }

static int reserve(rq_svg *w, size_t extra)
{
    if (w->err & RQ_SVG_ERR_NOMEM) return -1;
    if (w->len + extra + 1 <= w->cap) return 0;
    size_t cap = w->cap ? w->cap : 4096;
    while (cap < w->len + extra + 1) cap *= 2;
    char *b = rq_realloc(w->buf, cap);
    if (!b) {
        w->err |= RQ_SVG_ERR_NOMEM;
        return -1;
    }
    w->buf = b;
    w->cap = cap;
    return 0;
}

static void put(rq_svg *w, const char *s, size_t n)
{
    if (w->err || reserve(w, n) != 0) return;
    memcpy(w->buf + w->len, s, n);
    w->len += n;
    w->buf[w->len] = '\0';
}

static void puts_(rq_svg *w, const char *s) { put(w, s, strlen(s)); }

/* Length of the valid UTF-8 sequence at s (1-4), or 0 when malformed. */
static size_t utf8_seq(const unsigned char *s)
{
    unsigned c = s[0];
    size_t n;
    unsigned min;
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) n = 2, min = 0x80;
    else if (c >= 0xE0 && c <= 0xEF) n = 3, min = 0x800;
    else if (c >= 0xF0 && c <= 0xF4) n = 4, min = 0x10000;
    else return 0;
    unsigned cp = c & (0x3Fu >> (n - 1));
    for (size_t i = 1; i < n; i++) {
        if ((s[i] & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (s[i] & 0x3Fu);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) || cp == 0xFFFE || cp == 0xFFFF) return 0;
    return n;
}

size_t rq_svg_utf8_len(const char *s)
{
    size_t n = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; n++) {
        size_t k = utf8_seq(p);
        p += k ? k : 1;
    }
    return n;
}

static void escaped(rq_svg *w, const char *s, int attr)
{
    const unsigned char *p = (const unsigned char *)s;
    while (*p && !w->err) {
        const unsigned char *run = p;
        /* copy the longest run that needs no escaping at once */
        while (*p && *p != '&' && *p != '<' && *p != '>' && !(attr && *p == '"') &&
               (*p >= 0x20 || *p == '\t' || *p == '\n' || *p == '\r') && *p < 0x80)
            p++;
        put(w, (const char *)run, (size_t)(p - run));
        if (!*p) break;
        switch (*p) {
        case '&': puts_(w, "&amp;"); p++; continue;
        case '<': puts_(w, "&lt;"); p++; continue;
        case '>': puts_(w, "&gt;"); p++; continue;
        case '"': puts_(w, "&quot;"); p++; continue;
        default: break;
        }
        if (*p < 0x80) { /* a control character XML cannot carry */
            puts_(w, "\xEF\xBF\xBD");
            p++;
            continue;
        }
        size_t k = utf8_seq(p);
        if (k) put(w, (const char *)p, k);
        else puts_(w, "\xEF\xBF\xBD");
        p += k ? k : 1;
    }
}

static void end_start_tag(rq_svg *w)
{
    if (!w->start_open) return;
    puts_(w, ">");
    w->start_open = 0;
}

void rq_svg_open(rq_svg *w, const char *tag)
{
    if (w->depth >= RQ_SVG_MAX_DEPTH) {
        w->err |= RQ_SVG_ERR_NESTING;
        return;
    }
    end_start_tag(w);
    puts_(w, "<");
    puts_(w, tag);
    w->has_text[w->depth] = 0;
    w->tag[w->depth++] = tag;
    w->start_open = 1;
}

void rq_svg_attr(rq_svg *w, const char *name, const char *value)
{
    if (!w->start_open) {
        w->err |= RQ_SVG_ERR_NESTING;
        return;
    }
    puts_(w, " ");
    puts_(w, name);
    puts_(w, "=\"");
    escaped(w, value ? value : "", 1);
    puts_(w, "\"");
}

static double finite_or_flag(rq_svg *w, double v)
{
    if (isfinite(v)) return v;
    w->err |= RQ_SVG_ERR_NONFINITE;
    return 0;
}

/* v rounded to 0.01 with trailing zeros dropped: "12", "12.5", "-0.25". */
static void fmt_coord(char *b, size_t n, double v)
{
    double r = round(v * 100) / 100;
    if (r == 0) r = 0; /* no "-0" */
    snprintf(b, n, "%.2f", r);
    char *dot = strchr(b, '.');
    if (!dot) return;
    char *e = b + strlen(b) - 1;
    while (e > dot && *e == '0') *e-- = '\0';
    if (e == dot) *e = '\0';
}

void rq_svg_attr_num(rq_svg *w, const char *name, double v)
{
    char b[48];
    fmt_coord(b, sizeof b, finite_or_flag(w, v));
    rq_svg_attr(w, name, b);
}

void rq_svg_attr_val(rq_svg *w, const char *name, double v)
{
    char b[RQ_NUM_BUFSIZE];
    v = finite_or_flag(w, v);
    rq_num_format(b, v == 0 ? 0.0 : v);
    rq_svg_attr(w, name, b);
}

void rq_svg_attr_fmt(rq_svg *w, const char *name, const char *fmt, ...)
{
    char b[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b, sizeof b, fmt, ap);
    va_end(ap);
    rq_svg_attr(w, name, b);
}

void rq_svg_attr_points(rq_svg *w, const char *name, size_t n, const double *x, const double *y)
{
    if (!w->start_open) {
        w->err |= RQ_SVG_ERR_NESTING;
        return;
    }
    puts_(w, " ");
    puts_(w, name);
    puts_(w, "=\"");
    for (size_t i = 0; i < n; i++) {
        char a[48], b[48], ab[100];
        fmt_coord(a, sizeof a, finite_or_flag(w, x[i]));
        fmt_coord(b, sizeof b, finite_or_flag(w, y[i]));
        snprintf(ab, sizeof ab, "%s%s,%s", i ? " " : "", a, b);
        puts_(w, ab);
    }
    puts_(w, "\"");
}

void rq_svg_text(rq_svg *w, const char *text)
{
    if (!w->depth) {
        w->err |= RQ_SVG_ERR_NESTING;
        return;
    }
    end_start_tag(w);
    w->has_text[w->depth - 1] = 1;
    escaped(w, text, 0);
}

void rq_svg_raw(rq_svg *w, const char *markup)
{
    end_start_tag(w);
    puts_(w, markup);
}

void rq_svg_embed(rq_svg *w, const char *doc)
{
    if (!strncmp(doc, "<?xml", 5)) {
        const char *e = strstr(doc, "?>");
        if (e) {
            doc = e + 2;
            while (*doc == '\n' || *doc == '\r') doc++;
        }
    }
    rq_svg_raw(w, doc);
}

void rq_svg_close(rq_svg *w)
{
    if (!w->depth) {
        w->err |= RQ_SVG_ERR_NESTING;
        return;
    }
    const char *tag = w->tag[--w->depth];
    if (w->start_open && !(w->html && !html_void(tag))) {
        puts_(w, "/>");
        w->start_open = 0;
    } else {
        end_start_tag(w);
        puts_(w, "</");
        puts_(w, tag);
        puts_(w, ">");
    }
    /* one element a line keeps the files diffable; not inside mixed content
     * (a <text>, a table cell with words), where the newline would show */
    if (!w->depth || !w->has_text[w->depth - 1]) puts_(w, "\n");
}

unsigned rq_svg_finish(rq_svg *w)
{
    while (w->depth) rq_svg_close(w);
    return w->err;
}

void rq_svg_id(rq_svg *w, const char *name, char *buf, size_t n)
{
    snprintf(buf, n, "%s%s-%u", w->id_prefix, name, w->next_id++);
}

void rq_svg_line(rq_svg *w, double x1, double y1, double x2, double y2, const char *stroke, double width,
                 const char *dash)
{
    rq_svg_open(w, "line");
    rq_svg_attr_num(w, "x1", x1);
    rq_svg_attr_num(w, "y1", y1);
    rq_svg_attr_num(w, "x2", x2);
    rq_svg_attr_num(w, "y2", y2);
    if (stroke) rq_svg_attr(w, "stroke", stroke);
    if (width > 0) rq_svg_attr_num(w, "stroke-width", width);
    if (dash && *dash) rq_svg_attr(w, "stroke-dasharray", dash);
    rq_svg_close(w);
}

void rq_svg_rect(rq_svg *w, double x, double y, double wd, double ht, const char *fill, const char *stroke)
{
    rq_svg_open(w, "rect");
    rq_svg_attr_num(w, "x", x);
    rq_svg_attr_num(w, "y", y);
    rq_svg_attr_num(w, "width", wd);
    rq_svg_attr_num(w, "height", ht);
    if (fill) rq_svg_attr(w, "fill", fill);
    if (stroke) rq_svg_attr(w, "stroke", stroke);
    rq_svg_close(w);
}

void rq_svg_label(rq_svg *w, double x, double y, const char *anchor, double size, const char *fill, double rotate,
                  const char *weight, const char *text)
{
    rq_svg_open(w, "text");
    rq_svg_attr_num(w, "x", x);
    rq_svg_attr_num(w, "y", y);
    if (anchor && strcmp(anchor, "start")) rq_svg_attr(w, "text-anchor", anchor);
    if (size > 0) rq_svg_attr_num(w, "font-size", size);
    if (fill) rq_svg_attr(w, "fill", fill);
    if (weight) rq_svg_attr(w, "font-weight", weight);
    if (rotate != 0) {
        char a[48], b[48], c[48];
        fmt_coord(a, sizeof a, finite_or_flag(w, rotate));
        fmt_coord(b, sizeof b, finite_or_flag(w, x));
        fmt_coord(c, sizeof c, finite_or_flag(w, y));
        rq_svg_attr_fmt(w, "transform", "rotate(%s %s %s)", a, b, c);
    }
    rq_svg_text(w, text);
    rq_svg_close(w);
}
