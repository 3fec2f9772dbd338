/*
 * plot.c — scales, ticks, panels, lines and legends for the report's
 * figures; see plot.h.
 *
 * Tick steps follow the 1-2-5 sequence (Heckbert, "Nice numbers for graph
 * labels", Graphics Gems 1990); log axes are labelled per decade with
 * numbers in the axis unit: plain decimals from 0.001 to 99 900, powers of
 * ten ("10⁻⁵", "2×10⁶") beyond; never SI prefixes, which on an axis in
 * m/s² read as units ("10m").
 */
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define INK "#222222"
#define GRID_MAJOR "#d4d4d4"
#define GRID_MINOR "#ececec"

double rq_plot_map(const rq_plot_scale *s, double v)
{
    double t;
    if (s->log) {
        if (!(v > 0)) return s->p0 - 1e5 * (s->p1 > s->p0 ? 1 : -1);
        t = (log10(v) - log10(s->v0)) / (log10(s->v1) - log10(s->v0));
    } else {
        t = (v - s->v0) / (s->v1 - s->v0);
    }
    double p = s->p0 + t * (s->p1 - s->p0);
    /* keep coordinates of far-away points sane; the clip path hides them */
    return p > 1e5 ? 1e5 : p < -1e5 ? -1e5 : p;
}

/* The 1-2-5 step at least x (x > 0). */
static double step125(double x)
{
    double e = pow(10, floor(log10(x)));
    double m = x / e;
    return (m <= 1 + 1e-9 ? 1 : m <= 2 + 1e-9 ? 2 : m <= 5 + 1e-9 ? 5 : 10) * e;
}

void rq_plot_nice_range(double lo, double hi, int log, double *a, double *b)
{
    if (log) {
        if (!(lo > 0) || !isfinite(lo) || !isfinite(hi) || !(hi > 0)) {
            *a = 1;
            *b = 10;
            return;
        }
        if (hi < lo) {
            double t = lo;
            lo = hi;
            hi = t;
        }
        double d0 = floor(log10(lo) + 1e-9), d1 = ceil(log10(hi) - 1e-9);
        if (d1 <= d0) d1 = d0 + 1;
        *a = pow(10, d0);
        *b = pow(10, d1);
        return;
    }
    if (!isfinite(lo) || !isfinite(hi)) {
        *a = 0;
        *b = 1;
        return;
    }
    if (hi < lo) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    if (hi == lo) {
        double d = lo == 0 ? 1 : fabs(lo) / 2;
        lo -= d;
        hi += d;
    }
    double st = step125((hi - lo) / 5);
    *a = floor(lo / st + 1e-9) * st;
    *b = ceil(hi / st - 1e-9) * st;
    if (*a == 0) *a = 0; /* no -0 */
}

static void plot_number(double v, int power, char *buf, size_t n);

void rq_plot_decimal(double v, char *buf, size_t n) { plot_number(v, 0, buf, n); }

/* power != 0: always m×10^e (a log axis whose other labels need it). */
static void plot_number(double v, int power, char *buf, size_t n)
{
    static const char *const sup[10] = {"\xE2\x81\xB0", "\xC2\xB9", "\xC2\xB2", "\xC2\xB3", "\xE2\x81\xB4",
                                        "\xE2\x81\xB5", "\xE2\x81\xB6", "\xE2\x81\xB7", "\xE2\x81\xB8", "\xE2\x81\xB9"};
    if (v == 0 || !isfinite(v)) {
        snprintf(buf, n, "%s", v == 0 ? "0" : "?");
        return;
    }
    double a = fabs(v);
    int e = (int)floor(log10(a) + 1e-12);
    char t[48];
    snprintf(t, sizeof t, "%.3g", v / pow(10, e)); /* mantissa, 3 significant digits */
    if (fabs(atof(t)) >= 10 - 1e-9) { /* 9.999 rounds to 10 */
        e++;
        snprintf(t, sizeof t, "%.3g", v / pow(10, e));
    }
    if (!power && e >= -3 && e <= 4) { /* 0.001 ... 99900: a plain decimal */
        int dec = e < 2 ? 2 - e : 0;
        snprintf(t, sizeof t, "%.*f", dec, atof(t) * pow(10, e));
        char *dot = strchr(t, '.');
        if (dot) {
            char *z = t + strlen(t) - 1;
            while (z > dot && *z == '0') *z-- = '\0';
            if (z == dot) *z = '\0';
        }
        snprintf(buf, n, "%s", t);
        return;
    }
    /* m x 10^e with the exponent in superscript digits: "10⁻⁵", "2.5×10⁶" */
    char ex[40] = "";
    size_t len = 0;
    if (e < 0) len += (size_t)snprintf(ex + len, sizeof ex - len, "\xE2\x81\xBB"); /* superscript minus */
    char digits[16];
    snprintf(digits, sizeof digits, "%d", e < 0 ? -e : e);
    for (const char *d = digits; *d && len < sizeof ex; d++)
        len += (size_t)snprintf(ex + len, sizeof ex - len, "%s", sup[*d - '0']);
    if (!strcmp(t, "1") || !strcmp(t, "-1")) snprintf(buf, n, "%s10%s", t[0] == '-' ? "-" : "", ex);
    else snprintf(buf, n, "%s\xC3\x97" "10%s", t, ex); /* multiplication sign */
}

void rq_plot_num(double v, double step, char *buf, size_t n)
{
    if (fabs(v) < step * 1e-9) v = 0;
    if (!(step > 0) || fabs(v) >= 1e6 || (v != 0 && fabs(v) < 1e-4)) {
        snprintf(buf, n, "%.4g", v);
        return;
    }
    int dec = (int)-floor(log10(step) + 1e-9);
    if (dec < 0) dec = 0;
    if (dec > 6) dec = 6;
    snprintf(buf, n, "%.*f", dec, v);
}

size_t rq_plot_ticks(const rq_plot_scale *s, int target, rq_plot_tick *t, size_t max)
{
    size_t k = 0;
    if (!s->log) {
        double st = step125((s->v1 - s->v0) / (target > 0 ? target : 5));
        for (double i = ceil(s->v0 / st - 1e-9); k < max; i++) {
            double v = i * st;
            if (v > s->v1 + 1e-9 * st) break;
            t[k].v = v;
            t[k].major = 1;
            rq_plot_num(v, st, t[k].label, sizeof t[k].label);
            k++;
        }
        return k;
    }
    double d0 = floor(log10(s->v0) + 1e-9), d1 = ceil(log10(s->v1) - 1e-9);
    double ndec = d1 - d0;
    int every = ndec > 8 ? (int)ceil(ndec / 8) : 1;
    int minors = ndec <= 6;
    int twofive = log10(s->v1 / s->v0) < 1.6; /* under about 1.5 decades */
    for (double d = d0; d <= d1 && k < max; d++) {
        double base = pow(10, d);
        for (int m = 1; m <= 9 && k < max; m++) {
            if (m > 1 && !minors) break;
            double v = m * base;
            if (v < s->v0 * (1 - 1e-9) || v > s->v1 * (1 + 1e-9)) continue;
            t[k].v = v;
            t[k].major = (m == 1 && (long)(d - d0) % every == 0) || (twofive && (m == 2 || m == 5));
            t[k].label[0] = '\0';
            if (t[k].major) rq_plot_decimal(v, t[k].label, sizeof t[k].label);
            k++;
        }
    }
    /* one notation per axis: when a label needs a power of ten, all have one */
    int power = 0;
    for (size_t i = 0; i < k; i++) power |= t[i].major && (fabs(t[i].v) < 0.9995e-3 || fabs(t[i].v) >= 99950);
    for (size_t i = 0; i < k && power; i++)
        if (t[i].major) plot_number(t[i].v, 1, t[i].label, sizeof t[i].label);
    return k;
}

/* Okabe & Ito (2008): black, blue, vermillion, bluish green, reddish purple,
 * orange, sky blue, yellow (last: weak on white). */
static const char *const okabe_ito[8] = {"#000000", "#0072B2", "#D55E00", "#009E73",
                                         "#CC79A7", "#E69F00", "#56B4E9", "#F0E442"};
static const char *const dashes[8] = {"", "7 3", "2 2", "9 3 2 3", "4 2 1 2", "12 4", "1 3", "6 2 2 2 2 2"};

const char *rq_plot_color(size_t i) { return okabe_ito[i % 8]; }
const char *rq_plot_dash(size_t i) { return dashes[i % 8]; }

/* viridis sampled at t = 0, 0.1, ..., 1 (matplotlib's colormap data). */
static const unsigned char viridis[11][3] = {
    {0x44, 0x01, 0x54}, {0x48, 0x24, 0x75}, {0x41, 0x44, 0x87}, {0x35, 0x5f, 0x8d},
    {0x2a, 0x78, 0x8e}, {0x21, 0x91, 0x8c}, {0x22, 0xa8, 0x84}, {0x44, 0xbf, 0x70},
    {0x7a, 0xd1, 0x51}, {0xbd, 0xdf, 0x26}, {0xfd, 0xe7, 0x25}};

void rq_plot_viridis(double t, char out[8])
{
    if (!(t > 0)) t = 0; /* NaN too */
    if (t > 1) t = 1;
    double u = t * 10;
    int i = (int)floor(u);
    if (i >= 10) i = 9;
    double f = u - i;
    int c[3];
    for (int k = 0; k < 3; k++) c[k] = (int)lround(viridis[i][k] + f * (viridis[i + 1][k] - viridis[i][k]));
    snprintf(out, 8, "#%02x%02x%02x", (unsigned)c[0] & 0xffu, (unsigned)c[1] & 0xffu, (unsigned)c[2] & 0xffu);
}

static double lin(unsigned v)
{
    double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

const char *rq_plot_ink_on(const char *rgb)
{
    unsigned r = 0, g = 0, b = 0;
    if (!rgb || sscanf(rgb, "#%02x%02x%02x", &r, &g, &b) != 3) return "#000000";
    /* WCAG relative luminance; pick the ink with the larger contrast ratio */
    double L = 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
    return (L + 0.05) / 0.05 >= 1.05 / (L + 0.05) ? "#000000" : "#ffffff";
}

double rq_plot_text_width(const char *text, double size) { return 0.6 * size * (double)rq_svg_utf8_len(text); }

void rq_plot_svg_begin(rq_svg *w, double width, double height, const char *title, const char *desc)
{
    rq_svg_raw(w, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    rq_svg_open(w, "svg");
    rq_svg_attr(w, "xmlns", "http://www.w3.org/2000/svg");
    rq_svg_attr_num(w, "width", width);
    rq_svg_attr_num(w, "height", height);
    rq_svg_attr_fmt(w, "viewBox", "0 0 %.0f %.0f", width, height);
    rq_svg_attr(w, "font-family", RQ_PLOT_FONT);
    rq_svg_attr(w, "font-size", "12");
    rq_svg_attr(w, "role", "img");
    rq_svg_open(w, "title");
    rq_svg_text(w, title);
    rq_svg_close(w);
    if (desc) {
        rq_svg_open(w, "desc");
        rq_svg_text(w, desc);
        rq_svg_close(w);
    }
    rq_svg_rect(w, 0, 0, width, height, "#ffffff", NULL);
}

void rq_plot_panel_init(rq_plot_panel *p, double x, double y, double w, double h, double x0, double x1, int xlog,
                        double y0, double y1, int ylog)
{
    memset(p, 0, sizeof *p);
    p->x = x;
    p->y = y;
    p->w = w;
    p->h = h;
    p->sx = (rq_plot_scale){x0, x1, x, x + w, xlog};
    p->sy = (rq_plot_scale){y0, y1, y + h, y, ylog};
    p->xtarget = 8;
    p->ytarget = 5;
}

static void scale_data(rq_svg *w, const char *axis, const rq_plot_scale *s)
{
    char k[16];
    snprintf(k, sizeof k, "data-%s0", axis);
    rq_svg_attr_val(w, k, s->v0);
    snprintf(k, sizeof k, "data-%s1", axis);
    rq_svg_attr_val(w, k, s->v1);
    snprintf(k, sizeof k, "data-p%s0", axis);
    rq_svg_attr_val(w, k, s->p0);
    snprintf(k, sizeof k, "data-p%s1", axis);
    rq_svg_attr_val(w, k, s->p1);
    snprintf(k, sizeof k, "data-%slog", axis);
    rq_svg_attr(w, k, s->log ? "1" : "0");
}

void rq_plot_panel_begin(rq_svg *w, rq_plot_panel *p, const char *name, int xticks, const char *xlabel,
                         int yticks, const char *ylabel)
{
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "panel");
    if (name) rq_svg_attr(w, "data-name", name);
    scale_data(w, "x", &p->sx);
    scale_data(w, "y", &p->sy);
    rq_svg_id(w, "clip", p->clip_id, sizeof p->clip_id);
    rq_svg_open(w, "defs");
    rq_svg_open(w, "clipPath");
    rq_svg_attr(w, "id", p->clip_id);
    rq_svg_rect(w, p->x, p->y, p->w, p->h, NULL, NULL);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_svg_rect(w, p->x, p->y, p->w, p->h, "#ffffff", NULL);

    rq_plot_tick tx[RQ_PLOT_MAX_TICKS], ty[RQ_PLOT_MAX_TICKS];
    size_t nx = xticks ? rq_plot_ticks(&p->sx, p->xtarget, tx, RQ_PLOT_MAX_TICKS) : 0;
    size_t ny = yticks ? rq_plot_ticks(&p->sy, p->ytarget, ty, RQ_PLOT_MAX_TICKS) : 0;
    /* grid: minor first so that major lines sit on top */
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "grid");
    rq_svg_attr(w, "stroke-width", "1");
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < nx; i++) {
            if (tx[i].major != pass) continue;
            double px = rq_plot_map(&p->sx, tx[i].v);
            rq_svg_line(w, px, p->y, px, p->y + p->h, pass ? GRID_MAJOR : GRID_MINOR, 0, NULL);
        }
        for (size_t i = 0; i < ny; i++) {
            if (ty[i].major != pass) continue;
            double py = rq_plot_map(&p->sy, ty[i].v);
            rq_svg_line(w, p->x, py, p->x + p->w, py, pass ? GRID_MAJOR : GRID_MINOR, 0, NULL);
        }
    }
    rq_svg_close(w);

    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "axes");
    rq_svg_attr(w, "fill", INK);
    rq_svg_open(w, "rect");
    rq_svg_attr_num(w, "x", p->x);
    rq_svg_attr_num(w, "y", p->y);
    rq_svg_attr_num(w, "width", p->w);
    rq_svg_attr_num(w, "height", p->h);
    rq_svg_attr(w, "fill", "none");
    rq_svg_attr(w, "stroke", INK);
    rq_svg_close(w);
    for (size_t i = 0; i < nx; i++) {
        double px = rq_plot_map(&p->sx, tx[i].v);
        double len = tx[i].major ? 5 : 3;
        rq_svg_line(w, px, p->y + p->h, px, p->y + p->h + len, INK, 0, NULL);
        if (xticks == RQ_PLOT_LABELS && tx[i].major) rq_svg_label(w, px, p->y + p->h + 17, "middle", 11, NULL, 0, NULL, tx[i].label);
    }
    double maxw = 0;
    for (size_t i = 0; i < ny; i++) {
        double py = rq_plot_map(&p->sy, ty[i].v);
        double len = ty[i].major ? 5 : 3;
        rq_svg_line(w, p->x - len, py, p->x, py, INK, 0, NULL);
        if (yticks == RQ_PLOT_LABELS && ty[i].major) {
            rq_svg_label(w, p->x - 7, py + 4, "end", 11, NULL, 0, NULL, ty[i].label);
            double tw = rq_plot_text_width(ty[i].label, 11);
            if (tw > maxw) maxw = tw;
        }
    }
    if (xlabel) rq_svg_label(w, p->x + p->w / 2, p->y + p->h + 36, "middle", 12, NULL, 0, NULL, xlabel);
    if (ylabel) {
        double lx = p->x - maxw - 16;
        rq_svg_label(w, lx, p->y + p->h / 2, "middle", 12, NULL, -90, NULL, ylabel);
    }
    rq_svg_close(w);
}

void rq_plot_clip_begin(rq_svg *w, const rq_plot_panel *p)
{
    rq_svg_open(w, "g");
    rq_svg_attr_fmt(w, "clip-path", "url(#%s)", p->clip_id);
}

static int usable(const rq_plot_scale *s, double v) { return isfinite(v) && (!s->log || v > 0); }

void rq_plot_line(rq_svg *w, const rq_plot_panel *p, size_t n, const double *x, const double *y, const char *color,
                  const char *dash, double width, const char *series, const char *tooltip)
{
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "series");
    if (series) rq_svg_attr(w, "data-series", series);
    rq_svg_attr(w, "fill", "none");
    rq_svg_attr(w, "stroke", color);
    rq_svg_attr_num(w, "stroke-width", width);
    rq_svg_attr(w, "stroke-linejoin", "round");
    if (dash && *dash) rq_svg_attr(w, "stroke-dasharray", dash);
    if (tooltip) {
        rq_svg_open(w, "title");
        rq_svg_text(w, tooltip);
        rq_svg_close(w);
    }
    double px[256], py[256];
    size_t k = 0;
    for (size_t i = 0; i <= n; i++) {
        int ok = i < n && usable(&p->sx, x[i]) && usable(&p->sy, y[i]);
        if (ok) {
            px[k] = rq_plot_map(&p->sx, x[i]);
            py[k] = rq_plot_map(&p->sy, y[i]);
            k++;
        }
        /* flush a finished run, or a full buffer (continued from its last point) */
        if ((!ok || k == 256) && k > 0) {
            if (k > 1) {
                rq_svg_open(w, "polyline");
                rq_svg_attr_points(w, "points", k, px, py);
                rq_svg_close(w);
            }
            if (ok) {
                px[0] = px[k - 1];
                py[0] = py[k - 1];
                k = 1;
            } else {
                k = 0;
            }
        }
    }
    rq_svg_close(w);
}

void rq_plot_vmark(rq_svg *w, const rq_plot_panel *p, double x, const char *color, const char *dash,
                   const char *label)
{
    if (!usable(&p->sx, x)) return;
    double px = rq_plot_map(&p->sx, x);
    if (px < p->x - 0.5 || px > p->x + p->w + 0.5) return;
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "marker");
    rq_svg_attr_val(w, "data-x", x);
    rq_svg_line(w, px, p->y, px, p->y + p->h, color, 1.2, dash);
    if (label) {
        int right = px > p->x + p->w - 90;
        rq_svg_label(w, right ? px - 4 : px + 4, p->y + 12, right ? "end" : "start", 10, color, 0, NULL, label);
    }
    rq_svg_close(w);
}

double rq_plot_legend(rq_svg *w, double x, double y, size_t n, const rq_plot_legend_item *items, size_t per_row,
                      double col_width)
{
    if (!n) return 0;
    if (!per_row) per_row = 1;
    size_t rows = (n + per_row - 1) / per_row;
    double row_h = 18, height = 8 + row_h * (double)rows;
    size_t cols = n < per_row ? n : per_row;
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "legend");
    rq_svg_open(w, "rect");
    rq_svg_attr_num(w, "x", x);
    rq_svg_attr_num(w, "y", y);
    rq_svg_attr_num(w, "width", 12 + col_width * (double)cols);
    rq_svg_attr_num(w, "height", height);
    rq_svg_attr(w, "fill", "#ffffff");
    rq_svg_attr(w, "fill-opacity", "0.9");
    rq_svg_attr(w, "stroke", "#bbbbbb");
    rq_svg_close(w);
    for (size_t i = 0; i < n; i++) {
        const rq_plot_legend_item *it = &items[i];
        double ix = x + 8 + col_width * (double)(i % per_row), iy = y + 4 + row_h * (double)(i / per_row) + row_h / 2;
        rq_svg_open(w, "g");
        rq_svg_attr(w, "class", "legend-item");
        rq_svg_attr(w, "data-label", it->label);
        if (it->dash) {
            rq_svg_line(w, ix, iy, ix + 26, iy, it->color, 2.2, it->dash);
        } else if (!it->marker) {
            rq_svg_open(w, "rect");
            rq_svg_attr_num(w, "x", ix + 6);
            rq_svg_attr_num(w, "y", iy - 6);
            rq_svg_attr_num(w, "width", 14);
            rq_svg_attr_num(w, "height", 12);
            rq_svg_attr(w, "fill", it->color);
            rq_svg_attr(w, "stroke", INK);
            rq_svg_attr(w, "stroke-width", "0.5");
            rq_svg_close(w);
        }
        if (it->marker == 1 || it->marker == 2) {
            rq_svg_open(w, "circle");
            rq_svg_attr_num(w, "cx", ix + 13);
            rq_svg_attr_num(w, "cy", iy);
            rq_svg_attr_num(w, "r", 4);
            rq_svg_attr(w, "fill", it->marker == 1 ? it->color : "#ffffff");
            rq_svg_attr(w, "stroke", it->color);
            rq_svg_attr(w, "stroke-width", "1.5");
            rq_svg_close(w);
        } else if (it->marker == 3) {
            rq_svg_rect(w, ix + 9, iy - 4, 8, 8, it->color, NULL);
        }
        rq_svg_label(w, ix + 32, iy + 4, "start", 11, INK, 0, NULL, it->label);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    return height;
}

void rq_plot_colour_bar_begin(rq_svg *w, double lo, double hi, int logscale, double x, double y, double h)
{
    enum { N = 64 };
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "colour-bar");
    rq_svg_attr_val(w, "data-lo", lo);
    rq_svg_attr_val(w, "data-hi", hi);
    rq_svg_attr(w, "data-log", logscale ? "1" : "0");
    for (int i = 0; i < N; i++) {
        char col[8];
        rq_plot_viridis((i + 0.5) / N, col);
        rq_svg_rect(w, x, y + h - h * (i + 1) / N, 16, h / N + 0.6, col, NULL);
    }
    rq_svg_open(w, "rect");
    rq_svg_attr_num(w, "x", x);
    rq_svg_attr_num(w, "y", y);
    rq_svg_attr_num(w, "width", 16);
    rq_svg_attr_num(w, "height", h);
    rq_svg_attr(w, "fill", "none");
    rq_svg_attr(w, "stroke", INK);
    rq_svg_close(w);
}
