/*
 * jsonw.c — streaming JSON writer; see jsonw.h.
 */
#include "jsonw.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* p significant digits into b (in the locale's own notation, which strtod
 * reads back in the same thread); 1 when it reads back as the same bits. */
static int try_digits(char *b, size_t n, int p, double v)
{
    snprintf(b, n, "%.*g", p, v);
    double r = strtod(b, NULL);
    return memcmp(&r, &v, sizeof v) == 0;
}

/*
 * Shortest round-trip form.  The rounding interval of a double (the reals
 * that read back as it) is symmetric about it except when its significand
 * is exactly a power of two (below it the spacing halves).  With a
 * symmetric interval "p digits read back" implies "p + 1 digits read back"
 * (the correctly rounded (p+1)-digit decimal is no farther from v than the
 * p-digit one, and on either side the same distance is enough), so the
 * fewest digits are found by bisection over 1..17, starting at 15 (most
 * computed numbers need 16 or 17); at a power of two every p is tried in
 * turn.  17 digits always read back (IEEE 754, 5.12.2).
 * Written as "%.*g" with those p digits (exponent form below 1e-4),
 * except that up to 1e21 an integer part is written out with its zeros
 * ("100", not "1e+02").
 *
 * The locale: snprintf and strtod are both run in the calling thread's
 * locale, so the round trip is exact there, and the decimal point the
 * locale wrote (the bytes of a %g result that are not digits, sign or
 * exponent) becomes '.'.  Nothing is read from or set on the locale.
 */
int rq_num_format(char buf[RQ_NUM_BUFSIZE], double v)
{
    char b[64], g[64]; /* a trial, and the shortest "%.*g" that read back */
    if (!isfinite(v)) {
        const char *t = isnan(v) ? "nan" : v < 0 ? "-inf" : "inf";
        strcpy(buf, t);
        return (int)strlen(t);
    }
    int e;
    int pow2 = v == 0 || fabs(frexp(v, &e)) == 0.5;
    if (pow2) {
        int p = 1;
        while (p < 17 && !try_digits(g, sizeof g, p, v)) p++;
        if (p == 17) snprintf(g, sizeof g, "%.17g", v);
    } else {
        /* most computed numbers need 16 or 17 digits: 15 first */
        int lo = 1, hi = 17; /* hi reads back; every p < lo does not */
        if (try_digits(b, sizeof b, 15, v)) {
            hi = 15;
            memcpy(g, b, sizeof b);
        } else {
            lo = 16;
        }
        while (lo < hi) {
            int mid = (lo + hi) / 2;
            if (try_digits(b, sizeof b, mid, v)) {
                hi = mid;
                memcpy(g, b, sizeof b);
            } else {
                lo = mid + 1;
            }
        }
        if (hi == 17) snprintf(g, sizeof g, "%.17g", v);
    }
    /* "%.1g" writes 100 as "1e+02": below 1e21 the digits are written out
     * with their zeros, as ECMAScript's Number::toString does (the same
     * decimal, so it reads back the same). */
    const char *ex = strchr(g, 'e');
    int x = ex ? atoi(ex + 1) : 0, n = 0;
    if (ex && x >= 0 && x < 21) {
        int nd = 0;
        for (const char *c = g; c < ex; c++)
            if (*c == '-' || (*c >= '0' && *c <= '9')) {
                buf[n++] = *c;
                nd += *c != '-';
            }
        for (int z = nd; z <= x; z++) buf[n++] = '0';
        buf[n] = '\0';
        return n;
    }
    int dot = 0;
    for (const char *c = g; *c && n < RQ_NUM_BUFSIZE - 1; c++) {
        if ((*c >= '0' && *c <= '9') || *c == '-' || *c == '+' || *c == 'e') {
            buf[n++] = *c;
            dot = 0;
        } else if (!dot) {
            buf[n++] = '.';
            dot = 1;
        }
    }
    buf[n] = '\0';
    return n;
}

void rq_jsonw_init(rq_jsonw *w, FILE *out)
{
    memset(w, 0, sizeof *w);
    w->out = out;
}

static void indent(rq_jsonw *w)
{
    fputc('\n', w->out);
    for (int i = 0; i < w->depth; i++) fputs("  ", w->out);
}

/* Separator and indentation before a value or key at the current level. */
static void before_item(rq_jsonw *w)
{
    if (w->pending_key) {
        w->pending_key = 0;
        return;
    }
    if (w->depth == 0) return;
    int d = w->depth - 1 < RQ_JSONW_MAX_DEPTH ? w->depth - 1 : RQ_JSONW_MAX_DEPTH - 1;
    if (w->count[d]++ > 0) fputc(',', w->out);
    if (w->inline_[d]) {
        if (w->count[d] > 1) fputc(' ', w->out);
    } else {
        indent(w);
    }
}

static void open(rq_jsonw *w, char c, int inl)
{
    before_item(w);
    fputc(c, w->out);
    if (w->depth < RQ_JSONW_MAX_DEPTH) {
        w->count[w->depth] = 0;
        /* an array inside an inline array stays inline */
        w->inline_[w->depth] = inl || (w->depth > 0 && w->inline_[w->depth - 1]);
    }
    w->depth++;
}

static void close(rq_jsonw *w, char c)
{
    w->depth--;
    int d = w->depth < RQ_JSONW_MAX_DEPTH ? w->depth : RQ_JSONW_MAX_DEPTH - 1;
    if (w->count[d] > 0 && !w->inline_[d]) indent(w);
    fputc(c, w->out);
}

void rq_jsonw_obj_begin(rq_jsonw *w) { open(w, '{', 0); }
void rq_jsonw_obj_end(rq_jsonw *w) { close(w, '}'); }
void rq_jsonw_arr_begin(rq_jsonw *w, int inl) { open(w, '[', inl); }
void rq_jsonw_arr_end(rq_jsonw *w) { close(w, ']'); }

static void write_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        switch (*p) {
        case '"': fputs("\\\"", out); break;
        case '\\': fputs("\\\\", out); break;
        case '\n': fputs("\\n", out); break;
        case '\r': fputs("\\r", out); break;
        case '\t': fputs("\\t", out); break;
        default:
            if (*p < 0x20) fprintf(out, "\\u%04x", *p);
            else fputc(*p, out);
        }
    }
    fputc('"', out);
}

void rq_jsonw_key(rq_jsonw *w, const char *key)
{
    before_item(w);
    write_string(w->out, key);
    fputs(": ", w->out);
    w->pending_key = 1;
}

void rq_jsonw_str(rq_jsonw *w, const char *s)
{
    before_item(w);
    if (s) write_string(w->out, s);
    else fputs("null", w->out);
}

void rq_jsonw_num(rq_jsonw *w, double v)
{
    before_item(w);
    if (!isfinite(v)) {
        w->nonfinite = 1;
        fputs("null", w->out);
        return;
    }
    if (v == 0) v = 0; /* no "-0" */
    char b[RQ_NUM_BUFSIZE];
    rq_num_format(b, v);
    fputs(b, w->out);
}

void rq_jsonw_int(rq_jsonw *w, long long v)
{
    before_item(w);
    fprintf(w->out, "%lld", v);
}

void rq_jsonw_bool(rq_jsonw *w, int v)
{
    before_item(w);
    fputs(v ? "true" : "false", w->out);
}

void rq_jsonw_null(rq_jsonw *w)
{
    before_item(w);
    fputs("null", w->out);
}

void rq_jsonw_kstr(rq_jsonw *w, const char *k, const char *s) { rq_jsonw_key(w, k); rq_jsonw_str(w, s); }
void rq_jsonw_knum(rq_jsonw *w, const char *k, double v) { rq_jsonw_key(w, k); rq_jsonw_num(w, v); }
void rq_jsonw_kint(rq_jsonw *w, const char *k, long long v) { rq_jsonw_key(w, k); rq_jsonw_int(w, v); }
void rq_jsonw_kbool(rq_jsonw *w, const char *k, int v) { rq_jsonw_key(w, k); rq_jsonw_bool(w, v); }

void rq_jsonw_numarr(rq_jsonw *w, const double *v, size_t n, size_t inc)
{
    rq_jsonw_arr_begin(w, 1);
    for (size_t i = 0; i < n; i++) rq_jsonw_num(w, v[i * inc]);
    rq_jsonw_arr_end(w);
}

void rq_jsonw_end(rq_jsonw *w)
{
    fputc('\n', w->out);
    fflush(w->out);
}
