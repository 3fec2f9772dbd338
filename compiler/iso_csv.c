/*
 * iso_csv.c — rate measured accelerations from a CSV file (`rideq iso rate`).
 *
 * The file is read once, a block at a time: a header row (after optional
 * '#' comment lines) names the columns; every following non-blank row is one
 * sample.  Only the columns in use (the axes, and the time column when the
 * sampling rate comes from it) are parsed; each must hold a finite number,
 * and anything else — an empty field, text, "nan", a short row — is an error
 * reported at its line and byte column, never a silent zero.  Samples go
 * straight into the streaming rater (iso_metrics.c), so memory does not
 * depend on the number of rows.
 *
 * With no --fs the time column gives the rate: every step of the first 1024
 * rows must be within 1 % of their median, the interval is then their mean
 * step, and every later step must stay within 1 % of that.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "front.h"
#include "iso_internal.h"
#include "matread.h"

#define READ_CHUNK (1u << 20)
#define MAX_LINE (16u << 20)
#define FRAME_BLOCK 4096
#define PREBUF_ROWS 1024
#define PROGRESS_ROWS (1ull << 16)
#define NSLOT (RQ_AXIS_COUNT + 1)

void rq_iso_rate_request_init(rq_iso_rate_request *r)
{
    memset(r, 0, sizeof *r);
    r->posture = RQ_POSTURE_SEATED;
    r->location = RQ_LOC_SEAT;
    r->purpose = RQ_PURPOSE_COMFORT;
    rq_iso_health_zone_default(&r->health);
    rq_iso_rater_opts_default(&r->rater);
}

/* ---- line reader -------------------------------------------------------- */

typedef struct reader {
    FILE *fp;
    char *buf;
    size_t cap, len, pos;
    int eof, error;
    unsigned long long bytes;
    size_t nul_col; /* 1-based column of the NUL byte (error 4) */
} reader;

/* Next line without its newline (and '\r'), NUL-terminated in the buffer;
 * NULL at the end or on error (r->error: 1 read error, 2 line too long,
 * 3 out of memory, 4 a NUL byte in the line, which no text holds: a field
 * would otherwise end at it unseen). */
static char *next_line(reader *r, size_t *n)
{
    for (;;) {
        char *start = r->buf + r->pos;
        char *nl = memchr(start, '\n', r->len - r->pos);
        if (nl || (r->eof && r->pos < r->len)) {
            size_t l = nl ? (size_t)(nl - start) : r->len - r->pos;
            const char *z = memchr(start, '\0', l);
            if (z) {
                r->error = 4;
                r->nul_col = (size_t)(z - start) + 1;
                return NULL;
            }
            start[l] = '\0'; /* the buffer keeps one spare byte */
            r->pos += nl ? l + 1 : l;
            if (l && start[l - 1] == '\r') start[--l] = '\0';
            *n = l;
            return start;
        }
        if (r->eof) return NULL;
        if (r->pos > 0) {
            memmove(r->buf, start, r->len - r->pos);
            r->len -= r->pos;
            r->pos = 0;
        }
        if (r->len + 1 >= r->cap) {
            if (r->cap >= MAX_LINE) {
                r->error = 2;
                return NULL;
            }
            char *nb = rq_realloc(r->buf, 2 * r->cap);
            if (!nb) {
                r->error = 3;
                return NULL;
            }
            r->buf = nb;
            r->cap *= 2;
        }
        size_t got = fread(r->buf + r->len, 1, r->cap - 1 - r->len, r->fp);
        r->len += got;
        r->bytes += got;
        if (got == 0) {
            if (ferror(r->fp)) {
                r->error = 1;
                return NULL;
            }
            r->eof = 1;
        }
    }
}

/* ---- fields ------------------------------------------------------------- */

typedef struct field {
    const char *p; /* trimmed text (not NUL-terminated) */
    size_t n;
    size_t col;    /* 1-based byte column of the raw field start */
} field;

static int is_blank(char c) { return c == ' ' || c == '\t'; }

static field trim(const char *p, size_t n, size_t col, char delim)
{
    size_t a = 0, b = n;
    while (a < b && is_blank(p[a]) && p[a] != delim) a++;
    while (b > a && is_blank(p[b - 1]) && p[b - 1] != delim) b--;
    if (b - a >= 2 && p[a] == '"' && p[b - 1] == '"') a++, b--;
    return (field){p + a, b - a, col};
}

/* Split line into at most max fields; returns the count (which may exceed
 * max: only the first max are stored). */
static size_t split(const char *line, size_t n, char delim, field *out, size_t max)
{
    size_t k = 0, start = 0;
    for (size_t i = 0; i <= n; i++) {
        if (i == n || line[i] == delim) {
            if (k < max) out[k] = trim(line + start, i - start, start + 1, delim);
            k++;
            start = i + 1;
        }
    }
    return k;
}

/* The field text made printable and cut to 40 bytes, for messages. */
static const char *shown(char *buf, const field *f)
{
    size_t n = f->n > 40 ? 40 : f->n, j = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)f->p[i];
        buf[j++] = c >= 0x20 && c < 0x7f && c != '"' ? (char)c : '?';
    }
    if (f->n > 40) buf[j++] = '.', buf[j++] = '.', buf[j++] = '.';
    buf[j] = '\0';
    return buf;
}

/* ---- the rating context ------------------------------------------------- */

typedef struct ctx {
    rq_session *s;
    const char *file; /* arena copy of the path, for spans */
    char delim;
    size_t ncols;
    const char **names; /* header names (arena) */
    int *slot_of;             /* column -> value slot or -1 (arena, ncols) */
    size_t nslots;
    size_t slot_col[NSLOT];   /* value slot -> column */
    int time_slot;            /* -1 when fs was given */
    size_t nch;               /* rated channels (axes, then the Wf z extra) */
    size_t ch_slot[RQ_ISO_MAX_CHANNELS + 1];
    rq_weighting ch_w[RQ_ISO_MAX_CHANNELS + 1];
    int extra_wf;             /* channel nch-1 is the sickness Wf on z */
    rq_iso_report *rep;
} ctx;

/* Rate nfr frames, through the request's filter first if it has one. */
static int push(const ctx *c, const rq_iso_rate_request *req, rq_iso_rater *r, double fs, double *frames, size_t nfr)
{
    if (req->filter) {
        rq_axis axis[RQ_ISO_MAX_CHANNELS + 1];
        for (size_t ch = 0; ch < c->nch; ch++) axis[ch] = c->rep->ch[ch].axis;
        if (req->filter(req->filter_ctx, fs, frames, nfr, c->nch, axis)) return 1;
    }
    rq_iso_rater_push(r, frames, nfr);
    return 0;
}

static rq_span at(const ctx *c, unsigned long long line, size_t col)
{
    rq_pos p = {c->file, line > (unsigned long long)2147483647 ? 2147483647 : (int)line,
                col > 2147483647u ? 2147483647 : (int)col};
    return (rq_span){p, p};
}

static void warn(rq_iso_report *rep, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void warn(rq_iso_report *rep, const char *fmt, ...)
{
    if (rep->nwarnings >= RQ_ISO_MAX_WARNINGS) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(rep->warnings[rep->nwarnings++], sizeof rep->warnings[0], fmt, ap);
    va_end(ap);
}

static int too_many(const ctx *c) { return c->s->nerrors >= c->s->max_errors || c->s->oom; }

static const char *const auto_names[RQ_AXIS_COUNT][5] = {
    {"x", "ax", "a_x", "acc_x", "accx"},      {"y", "ay", "a_y", "acc_y", "accy"},
    {"z", "az", "a_z", "acc_z", "accz"},      {"rx", "arx", "a_rx", "acc_rx", "roll"},
    {"ry", "ary", "a_ry", "acc_ry", "pitch"}, {"rz", "arz", "a_rz", "acc_rz", "yaw"},
};
static const char *const time_names[] = {"t", "time", "time_s", "time [s]", "time(s)", "seconds"};

/* Column index for a name (exact, then case-insensitive) or a 1-based
 * number; -1 when absent. */
static long find_column(const ctx *c, const char *want)
{
    for (size_t i = 0; i < c->ncols; i++)
        if (strcmp(c->names[i], want) == 0) return (long)i;
    for (size_t i = 0; i < c->ncols; i++)
        if (strcasecmp(c->names[i], want) == 0) return (long)i;
    char *end;
    errno = 0;
    long v = strtol(want, &end, 10);
    if (*want && *end == '\0' && errno == 0 && v >= 1 && (size_t)v <= c->ncols) return v - 1;
    return -1;
}

static void list_columns(const ctx *c, char *buf, size_t cap)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < c->ncols && used + 8 < cap; i++) {
        int w = snprintf(buf + used, cap - used, "%s'%s'", i ? ", " : "", c->names[i]);
        if (w < 0 || (size_t)w >= cap - used) {
            snprintf(buf + used, cap - used, ", ...");
            break;
        }
        used += (size_t)w;
    }
}

static int add_slot(ctx *c, size_t col)
{
    if (c->slot_of[col] >= 0) return c->slot_of[col];
    c->slot_col[c->nslots] = col;
    c->slot_of[col] = (int)c->nslots;
    return (int)c->nslots++;
}

/* Header: names, axis and time columns, channels.  0 on success. */
static int setup(ctx *c, const char *line, size_t n, unsigned long long lineno,
                 const rq_iso_rate_request *req)
{
    rq_iso_report *rep = c->rep;
    size_t nc = 0, ns = 0;
    for (size_t i = 0; i < n; i++) nc += line[i] == ',', ns += line[i] == ';';
    size_t nt = 0;
    for (size_t i = 0; i < n; i++) nt += line[i] == '\t';
    c->delim = nc ? ',' : ns ? ';' : nt ? '\t' : ',';
    size_t k = split(line, n, c->delim, NULL, 0); /* count only */
    long long maxcols = rq_session_limit(c->s, RQ_LIMIT_CSV_COLS);
    if ((long long)k > maxcols) {
        rq_diag *d = rq_error(c->s, at(c, lineno, 1), "csv-header",
                              "%zu columns in the header, more than the limit of %lld (the limit 'csv-cols')", k,
                              maxcols);
        rq_diag_limit(d, RQ_LIMIT_CSV_COLS);
        return -1;
    }
    field *fl = rq_malloc(k * sizeof *fl);
    if (!fl) {
        c->s->oom = 1;
        return -1;
    }
    split(line, n, c->delim, fl, k);
    c->ncols = k;
    c->names = rq_salloc(c->s, k * sizeof *c->names);
    c->slot_of = rq_salloc(c->s, k * sizeof *c->slot_of);
    if (!c->names || !c->slot_of) {
        rq_free(fl);
        return -1;
    }
    for (size_t i = 0; i < k; i++) {
        c->names[i] = rq_sstrndup(c->s, fl[i].p, fl[i].n);
        if (!c->names[i]) {
            rq_free(fl);
            return -1;
        }
        c->slot_of[i] = -1;
        if (fl[i].n == 0) {
            rq_error(c->s, at(c, lineno, fl[i].col), "csv-header", "empty column name in the header");
            rq_free(fl);
            return -1;
        }
    }
    rq_free(fl);
    char cols[600];
    list_columns(c, cols, sizeof cols);

    /* axes */
    long axcol[RQ_AXIS_COUNT];
    int any_given = 0, found = 0;
    for (int a = 0; a < RQ_AXIS_COUNT; a++) any_given |= req->axis_column[a] != NULL;
    for (int a = 0; a < RQ_AXIS_COUNT; a++) {
        axcol[a] = -1;
        if (any_given) {
            if (!req->axis_column[a]) continue;
            axcol[a] = find_column(c, req->axis_column[a]);
            if (axcol[a] < 0) {
                rq_diag *d = rq_error(c->s, at(c, lineno, 1), "csv-column", "no column '%s' in the header",
                                      req->axis_column[a]);
                rq_diag_note(c->s, d, "columns: %s", cols);
                return -1;
            }
        } else {
            for (int j = 0; j < 5 && axcol[a] < 0; j++)
                for (size_t i = 0; i < c->ncols; i++)
                    if (strcasecmp(c->names[i], auto_names[a][j]) == 0) {
                        axcol[a] = (long)i;
                        break;
                    }
        }
        if (axcol[a] >= 0) found++;
    }
    if (!found) {
        rq_diag *d = rq_error(c->s, at(c, lineno, 1), "csv-column",
                              "no acceleration columns: name them x, y, z (or ax, ay, az) or choose the "
                              "column of each axis");
        rq_diag_setting(d, "axis_column"); /* rq_iso_rate_request.axis_column */
        rq_diag_note(c->s, d, "columns: %s", cols);
        return -1;
    }
    for (int a = 0; a < RQ_AXIS_COUNT; a++)
        for (int b = a + 1; b < RQ_AXIS_COUNT; b++)
            if (axcol[a] >= 0 && axcol[a] == axcol[b]) {
                rq_session_report(c->s, "column '%s' is given for both axis %s and axis %s",
                                  c->names[axcol[a]], rq_iso_axis_names[a], rq_iso_axis_names[b]);
                return -1;
            }

    /* time: the rate's source when fs_hz is not given; checked against it
     * when it is (a --fs that contradicts the recorded time is an error,
     * not a silent choice), unless ignore_time */
    c->time_slot = -1;
    int rate_given = req->fs_hz > 0;
    if (!rate_given || !req->ignore_time) {
        long tc = -1;
        if (req->time_column) {
            tc = find_column(c, req->time_column);
            if (tc < 0) {
                rq_diag *d = rq_error(c->s, at(c, lineno, 1), "csv-column", "no time column '%s' in the header",
                                      req->time_column);
                rq_diag_note(c->s, d, "columns: %s", cols);
                return -1;
            }
        } else {
            for (size_t j = 0; j < sizeof time_names / sizeof time_names[0] && tc < 0; j++)
                for (size_t i = 0; i < c->ncols; i++)
                    if (strcasecmp(c->names[i], time_names[j]) == 0) {
                        tc = (long)i;
                        break;
                    }
        }
        if (tc < 0 && rate_given && !req->time_column) goto channels; /* no time column: the rate holds */
        if (tc < 0) {
            rq_diag *d = rq_error(c->s, at(c, lineno, 1), "csv-rate",
                                  "no sampling rate: give the rate or a time column (t, time or time_s)");
            rq_diag_setting(d, "fs_hz"); /* rq_iso_rate_request.fs_hz */
            rq_diag_note(c->s, d, "columns: %s", cols);
            return -1;
        }
        for (int a = 0; a < RQ_AXIS_COUNT; a++)
            if (axcol[a] == tc) {
                rq_session_report(c->s, "column '%s' is both the time and axis %s", c->names[tc],
                                  rq_iso_axis_names[a]);
                return -1;
            }
        c->time_slot = add_slot(c, (size_t)tc);
    }
channels:; /* the rate given, no time column */
    /* channels: axes in order, weighting and k from the standard */
    int used_override[RQ_ISO_MAX_CHANNELS] = {0};
    for (int a = 0; a < RQ_AXIS_COUNT; a++) {
        if (axcol[a] < 0) continue;
        rq_iso_channel_report *ch = &rep->ch[rep->nchannels];
        const char *why = NULL;
        rq_weighting w;
        double kf;
        if (rq_iso_axis_factor(req->posture, req->location, req->purpose, (rq_axis)a, &w, &kf, &why) !=
            RQ_OK) {
            rq_session_report(c->s, "axis %s, %s %s, purpose %s: %s", rq_iso_axis_names[a],
                              rq_iso_posture_name(req->posture), rq_iso_location_name(req->location),
                              rq_iso_purpose_name(req->purpose), why ? why : "not rated by the standard");
            return -1;
        }
        if (why) warn(rep, "axis %s: %s", rq_iso_axis_names[a], why);
        rq_weighting std = w;
        for (size_t o = 0; o < req->noverrides && o < RQ_ISO_MAX_CHANNELS; o++) {
            const char *oc = req->override_column[o];
            if (!oc) continue;
            if (strcmp(oc, rq_iso_axis_names[a]) == 0 || strcmp(oc, c->names[axcol[a]]) == 0) {
                w = req->override_weighting[o];
                used_override[o] = 1;
                ch->weighting_override = 1;
            }
        }
        if (w != std)
            warn(rep, "axis %s rated with %s instead of the standard's %s", rq_iso_axis_names[a],
                 rq_iso_weighting_name(w), rq_iso_weighting_name(std));
        ch->axis = (rq_axis)a;
        snprintf(ch->column, sizeof ch->column, "%s", c->names[axcol[a]]);
        ch->weighting = w;
        ch->k = kf;
        c->ch_slot[c->nch] = (size_t)add_slot(c, (size_t)axcol[a]);
        c->ch_w[c->nch++] = w;
        rep->nchannels++;
    }
    for (size_t o = 0; o < req->noverrides && o < RQ_ISO_MAX_CHANNELS; o++)
        if (!used_override[o]) {
            rq_diag *d = rq_error(c->s, rq_nospan, "report", "weighting override: '%s' is not a rated axis or column",
                                  req->override_column[o] ? req->override_column[o] : "");
            rq_diag_setting(d, "override_column"); /* rq_iso_rate_request.override_column */
            return -1;
        }
    /* motion sickness needs Wf on z: rate it alongside unless z already is */
    if (axcol[RQ_AXIS_Z] >= 0 && req->purpose != RQ_PURPOSE_SICKNESS) {
        c->ch_slot[c->nch] = (size_t)c->slot_of[axcol[RQ_AXIS_Z]];
        c->ch_w[c->nch++] = RQ_W_F;
        c->extra_wf = 1;
    }
    return 0;
}

static int parse_value(ctx *c, const field *f, unsigned long long lineno, size_t col_index, double *out)
{
    char tmp[128], show[48];
    const char *name = c->names[col_index];
    if (f->n == 0) {
        rq_error(c->s, at(c, lineno, f->col), "csv-missing", "missing value in column '%s'", name);
        return -1;
    }
    if (f->n < sizeof tmp) {
        memcpy(tmp, f->p, f->n);
        tmp[f->n] = '\0';
        char *end;
        errno = 0;
        double v = strtod(tmp, &end);
        if (end == tmp + f->n && end != tmp) {
            if (!isfinite(v) || errno == ERANGE) {
                if (isfinite(v) && fabs(v) < 1.0) { /* underflow to (sub)normal: a tiny value */
                    *out = v;
                    return 0;
                }
                rq_error(c->s, at(c, lineno, f->col), "csv-value", "non-finite value \"%s\" in column '%s'",
                         shown(show, f), name);
                return -1;
            }
            *out = v;
            return 0;
        }
    }
    rq_error(c->s, at(c, lineno, f->col), "csv-value", "non-numeric value \"%s\" in column '%s'",
             shown(show, f), name);
    return -1;
}

/* Parse the used columns of one data row into vals[slot]; 0 on success. */
static int parse_row(ctx *c, const char *line, size_t n, unsigned long long lineno, field *fl, double *vals,
                     size_t *time_col)
{
    size_t k = split(line, n, c->delim, fl, c->ncols);
    if (k != c->ncols) {
        rq_error(c->s, at(c, lineno, 1), "csv-row", "row has %zu field%s, the header has %zu", k,
                 k == 1 ? "" : "s", c->ncols);
        return -1;
    }
    int bad = 0;
    for (size_t j = 0; j < c->nslots; j++) {
        size_t col = c->slot_col[j];
        if (parse_value(c, &fl[col], lineno, col, &vals[j])) bad = 1;
    }
    if (c->time_slot >= 0) *time_col = fl[c->slot_col[c->time_slot]].col;
    return bad ? -1 : 0;
}

/* ---- main entry --------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int valid_request(rq_session *s, const rq_iso_rate_request *req)
{
    if (!rq_iso_posture_name(req->posture) || !rq_iso_location_name(req->location) ||
        !rq_iso_purpose_name(req->purpose)) {
        rq_session_report(s, "invalid posture, location or purpose");
        return 0;
    }
    if (!isfinite(req->fs_hz) || req->fs_hz < 0 || !isfinite(req->exposure_s) || req->exposure_s < 0) {
        rq_session_report(s, "the sampling rate and the exposure must be finite and not negative");
        return 0;
    }
    if (req->noverrides > RQ_ISO_MAX_CHANNELS) {
        rq_session_report(s, "at most %d weighting overrides", RQ_ISO_MAX_CHANNELS);
        return 0;
    }
    for (size_t o = 0; o < req->noverrides; o++)
        if (!rq_iso_weighting_name(req->override_weighting[o])) {
            rq_session_report(s, "invalid weighting override");
            return 0;
        }
    const rq_iso_health_zone *z = &req->health;
    if (req->purpose == RQ_PURPOSE_HEALTH &&
        (!(z->b1_lower > 0) || !(z->b1_upper >= z->b1_lower) || !(z->b2_lower > 0) ||
         !(z->b2_upper >= z->b2_lower) || !isfinite(z->b1_upper) || !isfinite(z->b2_upper) ||
         !(z->ref_s > 0) || !isfinite(z->ref_s))) {
        rq_session_report(s, "health zone bounds must be positive, finite and ordered lower <= upper");
        return 0;
    }
    const rq_iso_rater_opts *o = &req->rater;
    if (!isfinite(o->tau_s) || !(o->tau_s > 0) || !isfinite(o->settle_s) || o->settle_s < 0) {
        rq_session_report(s, "the running r.m.s. time constant must be positive and the settling time "
                             "not negative");
        return 0;
    }
    return 1;
}

static int finite_metrics(const rq_iso_metrics *m)
{
    return isfinite(m->a_w) && isfinite(m->vdv) && isfinite(m->msdv) && isfinite(m->peak) && isfinite(m->mtvv) &&
           isfinite(m->mtvv_exponential) && isfinite(m->crest_factor) && isfinite(m->mtvv_ratio) &&
           isfinite(m->vdv_ratio);
}

/* Metrics and assessment into the report; 0, or -1 (reported) when a
 * metric overflowed. */
static int finish(ctx *c, const rq_iso_rate_request *req, rq_iso_rater *r)
{
    rq_iso_report *rep = c->rep;
    double T = 0.0;
    for (size_t i = 0; i < rep->nchannels; i++) {
        rq_iso_channel_report *ch = &rep->ch[i];
        rq_iso_rater_metrics(r, i, &ch->m);
        T = ch->m.duration_s;
        const rq_iso_filter *f = rq_iso_rater_filter(r, i);
        if (f) rq_iso_filter_accuracy(f, &ch->filter);
    }
    rep->duration_s = T;
    rep->exposure_s = req->exposure_s > 0 ? req->exposure_s : T;
    double Te = rep->exposure_s;
    if (T <= 0) {
        warn(rep, "no samples left after the settling time");
        return 0;
    }
    for (size_t i = 0; i < c->nch; i++) {
        rq_iso_metrics m;
        rq_iso_rater_metrics(r, i, &m);
        if (!finite_metrics(&m)) {
            rq_session_report(c->s, "the values of column '%s' are too large: its metrics overflow",
                              c->names[c->slot_col[c->ch_slot[i]]]);
            return -1;
        }
    }
    if (T < req->rater.tau_s)
        warn(rep, "the signal (%.6g s) is shorter than the running r.m.s. time constant (%.6g s)", T,
             req->rater.tau_s);
    double av2 = 0.0, worst_aw = 0.0, worst_vdv = 0.0, worst_peak = 0.0;
    for (size_t i = 0; i < rep->nchannels; i++) {
        rq_iso_channel_report *ch = &rep->ch[i];
        const char *an = rq_iso_axis_names[ch->axis];
        ch->vdv_exposure = rq_iso_vdv_for_exposure(ch->m.vdv, T, Te);
        av2 += ch->k * ch->k * ch->m.a_w * ch->m.a_w;
        if (ch->k * ch->m.a_w > worst_aw) worst_aw = ch->k * ch->m.a_w;
        if (ch->k * ch->vdv_exposure > worst_vdv) worst_vdv = ch->k * ch->vdv_exposure;
        if (ch->k * ch->m.peak > worst_peak) worst_peak = ch->k * ch->m.peak;
        if (ch->weighting != RQ_W_NONE && !ch->filter.within_tolerance)
            warn(rep,
                 "axis %s: the digital %s at %.6g Hz deviates by %+.3g %% at %.4g Hz, outside the "
                 "ISO 8041-1 tolerance (+12 %%/-11 %%)%s",
                 an, rq_iso_weighting_name(ch->weighting), c->rep->fs_hz, 100 * ch->filter.max_deviation,
                 ch->filter.at_hz, ch->filter.band_truncated ? "; the nominal band reaches past fs/2" : "");
        if (ch->m.a_w == 0.0) warn(rep, "axis %s: the weighted signal is zero; ratios are not defined", an);
        if (ch->m.crest_factor > 9.0)
            warn(rep, "axis %s: crest factor %.3g exceeds 9, the r.m.s. method may underestimate (ISO 2631-1 6.2.1)",
                 an, ch->m.crest_factor);
        if (ch->m.mtvv_trigger || ch->m.vdv_trigger) rep->triggered = 1;
    }
    if (rep->triggered)
        warn(rep, "MTVV/a_w > 1.5 or VDV/(a_w T^1/4) > 1.75 on some axis: ISO 2631-1 6.3.3 asks for the "
                  "additional methods (MTVV, VDV) to be reported");
    rep->a_v = sqrt(av2);
    rep->ncomfort = -1;
    if (req->purpose == RQ_PURPOSE_COMFORT) rep->ncomfort = rq_iso_comfort_classes(rep->a_v, rep->comfort);
    if (req->purpose == RQ_PURPOSE_HEALTH) {
        rep->has_health = 1;
        rq_iso_health_assess(&req->health, worst_aw, worst_vdv, Te, &rep->health);
        if (rep->health.outside_range)
            warn(rep, "exposure %.6g s is outside the 10 min to 24 h of ISO 2631-1 Figure B.1", Te);
    }
    if (req->purpose == RQ_PURPOSE_PERCEPTION) {
        rep->has_perception = 1;
        rep->perception_peak = worst_peak;
        rep->perceptible = worst_peak >= RQ_ISO_PERCEPTION_PEAK;
    }
    /* motion sickness from Wf on z (Annex D: MSDV_z = a_w T^(1/2) for a
     * continuous exposure) */
    for (size_t i = 0; i < c->nch; i++) {
        int is_z = c->extra_wf ? i == c->nch - 1
                               : (i < rep->nchannels && rep->ch[i].axis == RQ_AXIS_Z && c->ch_w[i] == RQ_W_F);
        if (!is_z) continue;
        rq_iso_metrics m;
        rq_iso_rater_metrics(r, i, &m);
        rep->has_sickness = 1;
        rep->msdv_z = m.msdv;
        rep->msdv_z_exposure = m.a_w * sqrt(Te);
        rep->sickness_percent = rq_iso_sickness_percent(rep->msdv_z_exposure);
        if (req->purpose == RQ_PURPOSE_SICKNESS && (Te < 1200.0 || Te > 6.0 * 3600.0))
            warn(rep, "exposure %.6g s is outside the 20 min to 6 h the Annex D relation rests on", Te);
    }
    if (!isfinite(rep->a_v) || (rep->has_health && (!isfinite(rep->health.vdv) || !isfinite(rep->health.b1_upper))) ||
        !isfinite(rep->msdv_z_exposure) || !isfinite(rep->sickness_percent)) {
        rq_session_report(c->s, "the exposure or the values are so large that the assessment overflows");
        return -1;
    }
    return 0;
}

/* Highest sampling rate the digital weightings are designed for: past it
 * the bilinear transform's coefficients lose the band (Hz). */
#define FS_MAX 1e8

/* The rater's digital weightings against ISO 8041-1 at this rate: a rate at
 * which one is outside the tolerance (the band reaching past fs/2) is an
 * error unless req->allow_low_rate, when finish() has reported it as a
 * warning. */
static int check_rate(ctx *c, const rq_iso_rate_request *req, rq_iso_rater *r, double fs, int from_time)
{
    if (req->allow_low_rate) return 0;
    for (size_t i = 0; i < c->nch; i++) {
        const rq_iso_filter *f = rq_iso_rater_filter(r, i);
        if (!f) continue;
        rq_iso_accuracy acc;
        rq_iso_filter_accuracy(f, &acc);
        if (acc.within_tolerance) continue;
        rq_session_report(c->s,
                          "sampling rate %.6g Hz%s is too low for %s: the digital weighting deviates by %+.3g %% "
                          "at %.4g Hz, outside the ISO 8041-1 tolerance (+12 %%/-11 %%)%s; "
                          "--allow-low-rate rates it anyway",
                          fs, from_time ? " (from the time column)" : "", rq_iso_weighting_name(c->ch_w[i]),
                          100 * acc.max_deviation, acc.at_hz,
                          acc.band_truncated ? ", its band reaches past fs/2" : "");
        return -1;
    }
    return 0;
}

/* The message of a rate the rater refused. */
static void bad_rate(rq_session *s, double fs, int from_time)
{
    const char *src = from_time ? " (from the time column)" : "";
    if (fs > FS_MAX)
        rq_session_report(s, "sampling rate %.17g Hz%s is beyond the %.6g Hz the digital weightings are designed for",
                          fs, src, FS_MAX);
    else
        rq_session_report(s, "sampling rate %.17g Hz%s is too low for the weightings in use", fs, src);
}

rq_status rq_iso_rate_csv(rq_session *s, const char *path, const rq_iso_rate_request *req, rq_iso_report *rep)
{
    memset(rep, 0, sizeof *rep);
    rep->posture = req->posture;
    rep->location = req->location;
    rep->purpose = req->purpose;
    if (!valid_request(s, req)) return RQ_ERR_INPUT;
    int is_stdin = strcmp(path, "-") == 0;
    /* A named file must be a regular file (a FIFO would block the open, a
     * device or a directory is not data); standard input ("-") is the one
     * way to stream.  The file is read in constant memory, so its size is
     * bounded by csv-rows rather than file-bytes. */
    FILE *fp = stdin;
    if (!is_stdin) {
        char msg[200];
        rq_status ost = rq_file_open(path, 0, &fp, msg, sizeof msg, NULL);
        if (ost != RQ_OK) {
            const char *f = rq_sstrdup(s, path);
            rq_diag *d = rq_error(s, (rq_span){{f, 0, 0}, {f, 0, 0}}, ost == RQ_ERR_IO ? "io" : "not-regular", "%s", msg);
            rq_diag_suggest_file(s, d, path);
            return RQ_ERR_INPUT;
        }
    }
    double total_bytes = -1.0;
    struct stat sb;
    if (!is_stdin && fstat(fileno(fp), &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size > 0)
        total_bytes = (double)sb.st_size;

    rq_status st = RQ_ERR_INPUT;
    ctx *c = rq_calloc(1, sizeof *c);
    reader rd = {fp, rq_malloc(READ_CHUNK), READ_CHUNK, 0, 0, 0, 0, 0, 0};
    field *fl = NULL;
    double *frames = NULL, *pre = NULL;
    unsigned long long *pre_line = NULL;
    size_t *pre_tcol = NULL;
    rq_iso_rater *r = NULL;
    if (!c || !rd.buf) {
        st = RQ_ERR_NOMEM;
        goto done;
    }
    c->s = s;
    c->file = rq_sstrdup(s, is_stdin ? "<stdin>" : path);
    c->rep = rep;
    if (!c->file) {
        st = RQ_ERR_NOMEM;
        goto done;
    }

    /* header */
    unsigned long long lineno = 0;
    size_t n;
    char *line;
    for (;;) {
        line = next_line(&rd, &n);
        if (!line) break;
        lineno++;
        size_t i = 0;
        while (i < n && is_blank(line[i])) i++;
        if (i < n && line[i] != '#') break;
    }
    if (!line) {
        if (rd.error) goto read_error;
        rq_error(s, at(c, lineno ? lineno : 1, 1), "csv-header", "no header row: the file is empty");
        goto done;
    }
    unsigned long long header_line = lineno;
    if (n >= 3 && memcmp(line, "\xEF\xBB\xBF", 3) == 0) { /* a UTF-8 byte order mark */
        line += 3;
        n -= 3;
    }
    if (setup(c, line, n, lineno, req)) goto done;

    fl = rq_malloc(c->ncols * sizeof *fl);
    frames = rq_malloc(FRAME_BLOCK * (c->nch ? c->nch : 1) * sizeof *frames);
    if (!fl || !frames) {
        st = RQ_ERR_NOMEM;
        goto done;
    }
    double fs = req->fs_hz;
    double t0 = 0.0, tprev = 0.0, dt = 0.0;
    size_t npre = 0, nfr = 0;
    unsigned long long rows = 0, bad_rows = 0;
    unsigned long long maxrows = (unsigned long long)rq_session_limit(s, RQ_LIMIT_CSV_ROWS);
    if (!(fs > 0)) {
        pre = rq_malloc(PREBUF_ROWS * c->nslots * sizeof *pre);
        pre_line = rq_malloc(PREBUF_ROWS * sizeof *pre_line);
        pre_tcol = rq_malloc(PREBUF_ROWS * sizeof *pre_tcol);
        if (!pre || !pre_line || !pre_tcol) {
            st = RQ_ERR_NOMEM;
            goto done;
        }
    } else {
        rep->fs_hz = fs;
        dt = 1.0 / fs; /* what a time column must show */
        st = fs > FS_MAX ? RQ_ERR_INPUT : rq_iso_rater_new(c->nch, c->ch_w, fs, &req->rater, &r);
        if (st != RQ_OK) {
            if (st == RQ_ERR_INPUT) bad_rate(s, fs, 0);
            goto done;
        }
        st = RQ_ERR_INPUT;
    }

    for (;;) {
        int at_end = 0;
        line = next_line(&rd, &n);
        if (!line) {
            if (rd.error) goto read_error;
            at_end = 1;
        } else {
            lineno++;
            size_t i = 0;
            while (i < n && is_blank(line[i])) i++;
            if (i == n || line[i] == '#') continue;
            double vals[NSLOT];
            size_t tcol = 0;
            if (parse_row(c, line, n, lineno, fl, vals, &tcol)) {
                bad_rows++;
                if (too_many(c)) break;
                continue;
            }
            if (++rows > maxrows) {
                rq_diag *d = rq_error(s, at(c, lineno, 1), "csv-rows", "more than %lld data rows (the limit 'csv-rows')",
                                      maxrows);
                rq_diag_limit(d, RQ_LIMIT_CSV_ROWS);
                break;
            }
            if (req->progress && rows % PROGRESS_ROWS == 0)
                req->progress(req->progress_ctx, rows,
                              total_bytes > 0 ? (double)(rd.bytes - (rd.len - rd.pos)) / total_bytes : -1.0);
            if (!r) { /* sampling rate still to be found */
                memcpy(pre + npre * c->nslots, vals, c->nslots * sizeof *vals);
                pre_line[npre] = lineno;
                pre_tcol[npre] = tcol;
                npre++;
                if (npre < PREBUF_ROWS) continue;
            } else {
                if (c->time_slot >= 0 && rows == 1 && !rep->fs_from_time) {
                    tprev = vals[c->time_slot]; /* the given rate's first row */
                } else if (c->time_slot >= 0) {
                    double t = vals[c->time_slot], step = t - tprev;
                    if (!(fabs(step - dt) <= 0.01 * dt)) {
                        rq_diag *d = rq_error(s, at(c, lineno, tcol), "csv-time",
                                              "time step %.6g s differs from the sampling interval %.6g s by more than 1 %%",
                                              step, dt);
                        if (!rep->fs_from_time) { /* the given rate contradicts the data: say it once */
                            rq_diag_note(s, d, "the sampling rate was given as %.6g Hz", fs);
                            rq_diag_setting(d, "ignore_time");
                            bad_rows++;
                            break;
                        }
                        bad_rows++;
                        if (too_many(c)) break;
                        tprev = t;
                        continue;
                    }
                    tprev = t;
                }
                if (!bad_rows) {
                    for (size_t ch = 0; ch < c->nch; ch++) frames[nfr * c->nch + ch] = vals[c->ch_slot[ch]];
                    if (++nfr == FRAME_BLOCK) {
                        if (push(c, req, r, fs, frames, nfr)) goto filter_failed;
                        nfr = 0;
                    }
                }
                continue;
            }
        }
        if (!r) {
            if (at_end && npre == 0) break;
            /* the rate from the buffered rows */
            if (bad_rows) {
                if (at_end) break;
                npre = 0;
                continue;
            }
            if (npre < 2) {
                rq_error(s, at(c, header_line, 1), "csv-rate",
                         "need at least two rows to find the sampling rate from the time column");
                goto done;
            }
            size_t ts = (size_t)c->time_slot;
            t0 = pre[ts];
            /* check against the median step, so that one bad step is the
             * one reported; then the mean step is the interval */
            double steps[PREBUF_ROWS];
            for (size_t j = 1; j < npre; j++) steps[j - 1] = pre[j * c->nslots + ts] - pre[(j - 1) * c->nslots + ts];
            qsort(steps, npre - 1, sizeof *steps, cmp_double);
            dt = steps[(npre - 1) / 2];
            for (size_t j = 1; j < npre && !too_many(c); j++) {
                double step = pre[j * c->nslots + ts] - pre[(j - 1) * c->nslots + ts];
                if (!(dt > 0) || !(step > 0))
                    rq_error(s, at(c, pre_line[j], pre_tcol[j]), "csv-time", "time does not increase (%.17g s after %.17g s)",
                             pre[j * c->nslots + ts], pre[(j - 1) * c->nslots + ts]);
                else if (!(fabs(step - dt) <= 0.01 * dt))
                    rq_error(s, at(c, pre_line[j], pre_tcol[j]), "csv-time",
                             "time step %.6g s differs from the sampling interval %.6g s by more than 1 %%", step, dt);
            }
            if (s->nerrors) goto done;
            dt = (pre[(npre - 1) * c->nslots + ts] - t0) / (double)(npre - 1);
            fs = 1.0 / dt;
            rep->fs_hz = fs;
            rep->fs_from_time = 1;
            st = fs > FS_MAX ? RQ_ERR_INPUT : rq_iso_rater_new(c->nch, c->ch_w, fs, &req->rater, &r);
            if (st != RQ_OK) {
                if (st == RQ_ERR_INPUT) bad_rate(s, fs, 1);
                goto done;
            }
            st = RQ_ERR_INPUT;
            for (size_t j = 0; j < npre; j++) {
                for (size_t ch = 0; ch < c->nch; ch++)
                    frames[nfr * c->nch + ch] = pre[j * c->nslots + c->ch_slot[ch]];
                if (++nfr == FRAME_BLOCK) {
                    if (push(c, req, r, fs, frames, nfr)) goto filter_failed;
                    nfr = 0;
                }
            }
            tprev = pre[(npre - 1) * c->nslots + ts];
        }
        if (at_end) break;
    }
    if (s->nerrors || s->oom) {
        if (s->oom) st = RQ_ERR_NOMEM;
        goto done;
    }
    if (rows == 0) {
        rq_error(s, at(c, header_line, 1), "csv-rows", "no data rows after the header");
        goto done;
    }
    if (nfr && push(c, req, r, fs, frames, nfr)) goto filter_failed;
    rep->rows = rows;
    if (rep->fs_from_time && rows > 1) {
        double mean = (tprev - t0) / (double)(rows - 1);
        if (fabs(mean - dt) > 1e-3 * dt)
            warn(rep, "the mean sampling interval %.6g s differs from that of the first rows (%.6g s) by %.2g %%",
                 mean, dt, 100 * fabs(mean - dt) / dt);
    }
    if (req->progress) req->progress(req->progress_ctx, rows, 1.0);
    st = finish(c, req, r) ? RQ_ERR_NUMERIC : RQ_OK;
    /* after the data, so that an error in it or an overflow is the one
     * reported */
    if (st == RQ_OK && check_rate(c, req, r, rep->fs_hz, rep->fs_from_time)) st = RQ_ERR_INPUT;
    goto done;

filter_failed:
    /* the filter reported on the session (a seat filter that cannot run) */
    st = RQ_ERR_NUMERIC;
    goto done;

read_error:
    if (rd.error == 2)
        rq_error(s, at(c, lineno + 1, 1), "csv-line", "line longer than %u bytes", MAX_LINE);
    else if (rd.error == 3)
        st = RQ_ERR_NOMEM;
    else if (rd.error == 4)
        rq_error(s, at(c, lineno + 1, rd.nul_col), "csv-nul", "NUL byte in the line: a text file holds none");
    else
        rq_error(s, (rq_span){{c->file, 0, 0}, {c->file, 0, 0}}, "io", "cannot read file: %s", strerror(errno));
done:
    rq_iso_rater_free(r);
    rq_free(pre);
    rq_free(pre_line);
    rq_free(pre_tcol);
    rq_free(frames);
    rq_free(fl);
    rq_free(rd.buf);
    rq_free(c);
    if (!is_stdin) fclose(fp);
    if (st == RQ_ERR_NOMEM) s->oom = 1;
    return st;
}
