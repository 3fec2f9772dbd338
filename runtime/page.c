/*
 * page.c — the figure list, element helpers and file writing shared by the
 * report pages of a study run (runtime/report.c) and of a batch run
 * (batch/sweep_report.c); contracts in page.h.
 */
#include "page.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "atomic.h"
#include "mem.h"
#include "report.h"

static void set_err(char *err, size_t errlen, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    if (!errlen) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

rq_fig *rq_figs_new(rq_figs *L, const char *stem, const char *part)
{
    if (L->n == L->cap) {
        size_t cap = L->cap ? 2 * L->cap : 16;
        rq_fig *f = rq_realloc(L->fig, cap * sizeof *f);
        if (!f) return NULL;
        L->fig = f;
        L->cap = cap;
    }
    rq_fig *f = &L->fig[L->n];
    memset(f, 0, sizeof *f);
    char p[96];
    rq_report_file_part(part ? part : "", p, sizeof p);
    snprintf(f->file, sizeof f->file, "%s%s%s.svg", stem, part ? "-" : "", part ? p : "");
    /* two names may sanitise alike ("a b", "a_b"): number the later one */
    for (unsigned n = 2; n < 1000; n++) {
        int clash = 0;
        for (size_t i = 0; i < L->n; i++) clash |= !strcmp(L->fig[i].file, f->file);
        if (!clash) break;
        snprintf(f->file, sizeof f->file, "%s%s%s-%u.svg", stem, part ? "-" : "", part ? p : "", n);
    }
    L->n++;
    return f;
}

void rq_figs_writer(const rq_figs *L, const rq_fig *f, rq_svg *w)
{
    char prefix[24];
    snprintf(prefix, sizeof prefix, "%c%zu-", L->id_prefix, (size_t)(f - L->fig));
    rq_svg_init(w, prefix);
}

rq_status rq_figs_done(rq_figs *L, rq_fig *f, rq_svg *w, const char *caption, char *err, size_t errlen)
{
    unsigned e = rq_svg_finish(w);
    if (!e) {
        f->svg = rq_svg_take(w, NULL);
        f->caption = rq_strdup(caption);
        if (f->svg && f->caption) return RQ_OK;
        e = RQ_SVG_ERR_NOMEM;
    }
    rq_svg_free(w);
    rq_free(f->svg);
    rq_free(f->caption);
    L->n--;
    if (e & RQ_SVG_ERR_NOMEM) {
        set_err(err, errlen, "out of memory");
        return RQ_ERR_NOMEM;
    }
    set_err(err, errlen, "figure %s: %s", f->file,
            e & RQ_SVG_ERR_NONFINITE ? "a value to draw is not finite" : "the drawing code nested elements wrongly");
    return RQ_ERR_NUMERIC;
}

void rq_figs_free(rq_figs *L)
{
    for (size_t i = 0; i < L->n; i++) {
        rq_free(L->fig[i].svg);
        rq_free(L->fig[i].caption);
    }
    rq_free(L->fig);
    L->fig = NULL;
    L->n = L->cap = 0;
}

static rq_status write_file(const char *dir, const char *sub, const char *name, const char *text, char *err,
                            size_t errlen)
{
    size_t n = strlen(dir) + strlen(sub) + strlen(name) + 4;
    char *path = rq_malloc(n);
    if (!path) {
        set_err(err, errlen, "out of memory");
        return RQ_ERR_NOMEM;
    }
    snprintf(path, n, "%s/%s%s%s", dir, sub, *sub ? "/" : "", name);
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    int ok = f != NULL;
    if (ok) {
        size_t len = strlen(text);
        ok = fwrite(text, 1, len, f) == len;
        if (!ok) rq_atomic_abort(&a);
        else ok = rq_atomic_commit(&a) == 0;
    }
    if (!ok) {
        int e = errno;
        set_err(err, errlen, "cannot write '%s': %s", path, strerror(e));
        rq_free(path);
        errno = e;
        return e == ENOMEM ? RQ_ERR_NOMEM : RQ_ERR_IO;
    }
    rq_free(path);
    return RQ_OK;
}

rq_status rq_figs_write(const rq_figs *L, const char *dir, const char *html, char *err, size_t errlen)
{
    size_t n = strlen(dir) + 8;
    char *plots = rq_malloc(n);
    if (!plots) {
        set_err(err, errlen, "out of memory");
        return RQ_ERR_NOMEM;
    }
    snprintf(plots, n, "%s/plots", dir);
    if (rq_mkdir_p(plots) != 0) {
        int e = errno;
        set_err(err, errlen, "cannot create '%s': %s", plots, strerror(e));
        rq_free(plots);
        errno = e;
        return e == ENOMEM ? RQ_ERR_NOMEM : RQ_ERR_IO;
    }
    rq_free(plots);
    rq_status rc = RQ_OK;
    for (size_t i = 0; i < L->n && rc == RQ_OK; i++)
        rc = write_file(dir, "plots", L->fig[i].file, L->fig[i].svg, err, errlen);
    if (rc == RQ_OK) rc = write_file(dir, "", "report.html", html, err, errlen);
    return rc;
}

void rq_page_figures(rq_svg *w, const rq_figs *L, int section)
{
    for (size_t i = 0; i < L->n; i++) {
        const rq_fig *f = &L->fig[i];
        if (f->section != section) continue;
        rq_svg_open(w, "figure");
        char id[160];
        snprintf(id, sizeof id, "fig-%s", f->file);
        id[strlen(id) - 4] = '\0'; /* ".svg" */
        rq_svg_attr(w, "id", id);
        rq_svg_embed(w, f->svg);
        rq_page_open(w, "figcaption", NULL);
        rq_svg_text(w, f->caption);
        rq_svg_text(w, " File: ");
        rq_page_open(w, "code", NULL);
        rq_svg_text(w, "plots/");
        rq_svg_text(w, f->file);
        rq_svg_close(w);
        rq_svg_close(w);
        rq_svg_close(w);
    }
}

static const char css[] =
    "body{font-family:DejaVu Sans,Liberation Sans,Arial,Helvetica,sans-serif;margin:0;background:#f3f3f3;"
    "color:#1b1b1b;line-height:1.4}"
    "main{max-width:1040px;margin:0 auto;padding:20px 36px 40px;background:#ffffff}"
    "h1{font-size:24px;margin:6px 0 2px}h2{font-size:19px;margin:34px 0 10px;padding-bottom:4px;"
    "border-bottom:2px solid #0072B2}h3{font-size:15px;margin:20px 0 6px}"
    "p.meta{color:#4a4a4a;font-size:13px;margin:2px 0}"
    "table{border-collapse:collapse;font-size:12.5px;margin:8px 0 14px}"
    "th,td{border:1px solid #d2d2d2;padding:3px 8px;text-align:left;vertical-align:top}"
    "th{background:#eaf1f7}tbody tr:nth-child(even) td{background:#f8f8f8}"
    "td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}"
    "td.better{color:#006b4e}td.worse{color:#a63a00;font-weight:bold}"
    "figure{margin:14px 0 26px}figure svg{width:100%;max-width:900px;height:auto;border:1px solid #e4e4e4}"
    "figcaption{font-size:12.5px;color:#333333;margin-top:4px;max-width:760px}"
    "figcaption code,td code{font-size:11.5px}"
    "ul.warn li{color:#7a4100}nav ol{font-size:13px;columns:2;margin:6px 0}"
    "span.sw{display:inline-block;width:10px;height:10px;border:1px solid #555555;margin-right:5px}"
    "p.note{font-size:13px;color:#4a4a4a}"
    "@media print{body{background:#ffffff}main{padding:0}figure{break-inside:avoid}}";

void rq_page_begin(rq_svg *w, const char *title)
{
    rq_svg_init(w, NULL);
    rq_svg_set_html(w, 1);
    rq_svg_raw(w, "<!DOCTYPE html>\n");
    rq_svg_open(w, "html");
    rq_svg_attr(w, "xmlns", "http://www.w3.org/1999/xhtml");
    rq_svg_attr(w, "lang", "en");
    rq_svg_open(w, "head");
    rq_svg_open(w, "meta");
    rq_svg_attr(w, "charset", "utf-8");
    rq_svg_close(w);
    rq_svg_open(w, "meta");
    rq_svg_attr(w, "name", "viewport");
    rq_svg_attr(w, "content", "width=device-width, initial-scale=1");
    rq_svg_close(w);
    rq_svg_open(w, "meta");
    rq_svg_attr(w, "name", "generator");
    rq_svg_attr_fmt(w, "content", "rideq %s", rq_version());
    rq_svg_close(w);
    rq_page_text(w, "title", NULL, title);
    rq_page_open(w, "style", NULL);
    rq_svg_raw(w, css);
    rq_svg_close(w);
    rq_svg_close(w); /* head */
    rq_svg_open(w, "body");
    rq_svg_open(w, "main");
}

void rq_page_end(rq_svg *w)
{
    rq_svg_close(w); /* main */
    rq_svg_close(w); /* body */
    rq_svg_close(w); /* html */
}

void rq_page_open(rq_svg *w, const char *tag, const char *cls)
{
    rq_svg_open(w, tag);
    if (cls) rq_svg_attr(w, "class", cls);
}

void rq_page_text(rq_svg *w, const char *tag, const char *cls, const char *text)
{
    rq_page_open(w, tag, cls);
    rq_svg_text(w, text);
    rq_svg_close(w);
}

void rq_page_circle(rq_svg *w, double cx, double cy, double r, const char *fill, const char *stroke, double sw)
{
    rq_svg_open(w, "circle");
    rq_svg_attr_num(w, "cx", cx);
    rq_svg_attr_num(w, "cy", cy);
    rq_svg_attr_num(w, "r", r);
    rq_svg_attr(w, "fill", fill);
    if (stroke) {
        rq_svg_attr(w, "stroke", stroke);
        rq_svg_attr_num(w, "stroke-width", sw);
    }
}

void rq_page_tooltip(rq_svg *w, const char *text)
{
    rq_svg_open(w, "title");
    rq_svg_text(w, text);
    rq_svg_close(w);
}
