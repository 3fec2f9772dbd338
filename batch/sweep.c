/*
 * sweep.c — evaluate the points of a batch, keep them by content hash, and
 * write sweep.csv / sweep.json / population.csv / population.json
 * (docs/batch.md, docs/cluster.md).
 *
 * A point is one full study evaluation: a fresh session holding the point's
 * parameter overrides, rq_study_load, rq_study_run (and rq_overall_run when
 * the study asks for the overall rating), on one thread; points run in
 * parallel, one session each.  Every finished point is written at once to
 * DIR/points/HASH.json (atomically), HASH being the SHA-256 of the study's
 * content (every file it reads, its batch sections left out), the paths and
 * the values; a run that finds the file does not compute the point again.
 * That is what makes an interrupted sweep resume, and what lets shards of a
 * sweep (--shard K/N: the points i with i mod N = K - 1) run anywhere and be
 * merged: the output files are always assembled from DIR/manifest.json and
 * the point files, by the same code, so a merged directory holds the same
 * bytes as a single run.
 *
 * This is the batch driver: it runs the front end, so it includes the
 * front end's internal header for the positioned overrides.
 */
#include <errno.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "atomic.h"
#include "enumerate.h"
#include "front.h"
#include "jsonw.h"
#include "mem.h"
#include "pool.h"
#include "la_hess.h"
#include "sweep.h"

/* Points run in parallel, one per thread; a multi-threaded BLAS inside each
 * would oversubscribe the cores and, worse, change the last digits of the
 * results with the machine's core count (reductions split differently), so
 * shards computed on different machines would not merge into the bytes of
 * one run.  OpenBLAS is the BLAS rideq links (Makefile PKGS); this is its
 * one thread-count entry point, declared here rather than including its
 * headers outside the linear-algebra wrapper. */
void rq_batch_single_thread_blas(void)
{
    rq_hess_blas_threads(1);
#ifdef M_TRIM_THRESHOLD
    /* Each point builds and frees a session arena; with glibc's default
     * trim threshold (128 KiB) every free hands the heap top back to the
     * kernel and the next point faults it in again: half of a small
     * point's time went to brk and page faults. */
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

/* ---- random numbers ------------------------------------------------------- */

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

void rq_rng_seed(rq_rng *r, uint64_t seed)
{
    uint64_t x = seed;
    for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&x);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t rq_rng_next(rq_rng *r)
{
    uint64_t *s = r->s;
    uint64_t result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double rq_rng_uniform(rq_rng *r)
{
    return ((double)(rq_rng_next(r) >> 11) + 0.5) * 0x1.0p-53;
}

/* Wichura, "Algorithm AS 241: The percentage points of the normal
 * distribution", Applied Statistics 37 (1988) 477-484 (PPND16). */
double rq_norm_ppf(double p)
{
    double q = p - 0.5, r, v;
    if (fabs(q) <= 0.425) {
        r = 0.180625 - q * q;
        return q * (((((((2509.0809287301226727 * r + 33430.575583588128105) * r + 67265.770927008700853) * r +
                         45921.953931549871457) * r + 13731.693765509461125) * r + 1971.5909503065514427) * r +
                      133.14166789178437745) * r + 3.387132872796366608) /
               (((((((5226.495278852545925 * r + 28729.085735721942674) * r + 39307.89580009271061) * r +
                    21213.794301586595867) * r + 5394.1960214247511077) * r + 687.1870074920579083) * r +
                 42.313330701600911252) * r + 1.0);
    }
    r = q < 0 ? p : 1 - p;
    r = sqrt(-log(r));
    if (r <= 5) {
        r -= 1.6;
        v = (((((((7.7454501427834140764e-4 * r + 0.0227238449892691845833) * r + 0.24178072517745061177) * r +
                 1.27045825245236838258) * r + 3.64784832476320460504) * r + 5.7694972214606914055) * r +
              4.6303378461565452959) * r + 1.42343711074968357734) /
            (((((((1.05075007164441684324e-9 * r + 5.475938084995344946e-4) * r + 0.0151986665636164571966) * r +
                 0.14810397642748007459) * r + 0.68976733498510000455) * r + 1.6763848301838038494) * r +
              2.05319162663775882187) * r + 1.0);
    } else {
        r -= 5;
        v = (((((((2.01033439929228813265e-7 * r + 2.71155556874348757815e-5) * r + 0.0012426609473880784386) * r +
                 0.026532189526576123093) * r + 0.29656057182850489123) * r + 1.7848265399172913358) * r +
              5.4637849111641143699) * r + 6.6579046435011037772) /
            (((((((2.04426310338993978564e-15 * r + 1.4215117583164458887e-7) * r + 1.8463183175100546818e-5) * r +
                 7.868691311456132591e-4) * r + 0.0148753612908506148525) * r + 0.13692988092273580531) * r +
              0.59983220655588793769) * r + 1.0);
    }
    return q < 0 ? -v : v;
}

int rq_lhs(rq_rng *r, size_t n, size_t d, double *u)
{
    size_t *perm = rq_malloc((n + 1) * sizeof *perm);
    if (!perm) return -1;
    for (size_t k = 0; k < d; k++) {
        for (size_t i = 0; i < n; i++) perm[i] = i;
        for (size_t i = n; i > 1; i--) { /* Fisher–Yates */
            size_t j = (size_t)(rq_rng_next(r) % i);
            size_t t = perm[i - 1];
            perm[i - 1] = perm[j];
            perm[j] = t;
        }
        for (size_t i = 0; i < n; i++) u[i * d + k] = ((double)perm[i] + rq_rng_uniform(r)) / (double)n;
    }
    rq_free(perm);
    return 0;
}

double rq_percentile(const double *x, size_t n, double p)
{
    if (n == 0) return NAN;
    double h = (double)(n - 1) * p / 100.0;
    size_t lo = (size_t)floor(h);
    if (lo >= n - 1) return x[n - 1];
    return x[lo] + (h - (double)lo) * (x[lo + 1] - x[lo]);
}

/* ---- SHA-256 (FIPS 180-4) ------------------------------------------------- */

static const uint32_t K256[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98,
    0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786,
    0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8,
    0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13,
    0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819,
    0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a,
    0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
    0xc67178f2};

static uint32_t ror(uint32_t x, int k) { return (x >> k) | (x << (32 - k)); }

static void sha_block(rq_sha256 *c, const unsigned char *p)
{
    uint32_t w[64], a[8];
    for (int i = 0; i < 16; i++)
        w[i] = (uint32_t)p[4 * i] << 24 | (uint32_t)p[4 * i + 1] << 16 | (uint32_t)p[4 * i + 2] << 8 | p[4 * i + 3];
    for (int i = 16; i < 64; i++) {
        uint32_t s0 = ror(w[i - 15], 7) ^ ror(w[i - 15], 18) ^ (w[i - 15] >> 3);
        uint32_t s1 = ror(w[i - 2], 17) ^ ror(w[i - 2], 19) ^ (w[i - 2] >> 10);
        w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    memcpy(a, c->h, sizeof a);
    for (int i = 0; i < 64; i++) {
        uint32_t S1 = ror(a[4], 6) ^ ror(a[4], 11) ^ ror(a[4], 25);
        uint32_t ch = (a[4] & a[5]) ^ (~a[4] & a[6]);
        uint32_t t1 = a[7] + S1 + ch + K256[i] + w[i];
        uint32_t S0 = ror(a[0], 2) ^ ror(a[0], 13) ^ ror(a[0], 22);
        uint32_t mj = (a[0] & a[1]) ^ (a[0] & a[2]) ^ (a[1] & a[2]);
        memmove(a + 1, a, 7 * sizeof *a);
        a[4] += t1;
        a[0] = t1 + S0 + mj;
    }
    for (int i = 0; i < 8; i++) c->h[i] += a[i];
}

void rq_sha256_init(rq_sha256 *c)
{
    static const uint32_t h0[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    memcpy(c->h, h0, sizeof h0);
    c->len = 0;
    c->nbuf = 0;
}

void rq_sha256_update(rq_sha256 *c, const void *data, size_t n)
{
    const unsigned char *p = data;
    c->len += n;
    while (n) {
        size_t k = 64 - c->nbuf < n ? 64 - c->nbuf : n;
        memcpy(c->buf + c->nbuf, p, k);
        c->nbuf += k;
        p += k;
        n -= k;
        if (c->nbuf == 64) {
            sha_block(c, c->buf);
            c->nbuf = 0;
        }
    }
}

void rq_sha256_hex(rq_sha256 *c, char hex[65])
{
    uint64_t bits = c->len * 8;
    unsigned char pad = 0x80, zero = 0, len[8];
    rq_sha256_update(c, &pad, 1);
    while (c->nbuf != 56) rq_sha256_update(c, &zero, 1);
    for (int i = 0; i < 8; i++) len[i] = (unsigned char)(bits >> (56 - 8 * i));
    rq_sha256_update(c, len, 8);
    for (int i = 0; i < 8; i++) snprintf(hex + 8 * i, 9, "%08x", (unsigned)c->h[i]);
}

void rq_point_hash(const rq_batch *b, size_t n, const rq_bparam *param, const double *values, char hash[33])
{
    rq_sha256 c;
    char hex[65], buf[64];
    rq_sha256_init(&c);
    rq_sha256_update(&c, "rideq-point-1\n", 14);
    rq_sha256_update(&c, b->base_hash, 64);
    if (b->overall) rq_sha256_update(&c, "\noverall", 8);
    for (size_t k = 0; k < n; k++) {
        rq_sha256_update(&c, "\n", 1);
        rq_sha256_update(&c, param[k].path, strlen(param[k].path));
        int len = snprintf(buf, sizeof buf, "=%.17g", values[k]);
        rq_sha256_update(&c, buf, (size_t)len);
    }
    rq_sha256_hex(&c, hex);
    memcpy(hash, hex, 32);
    hash[32] = '\0';
}

/* ---- metrics ----------------------------------------------------------------- */

static long find_name(char *const *names, size_t n, const char *t, size_t len)
{
    for (size_t i = 0; i < n; i++)
        if (strlen(names[i]) == len && !strncmp(names[i], t, len)) return (long)i;
    return -1;
}

int rq_metric_parse(const rq_batch *b, const char *text, rq_metric *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    const char *colon = strrchr(text, ':'), *body = text;
    long conf = 0;
    if (colon) {
        conf = find_name(b->conf_name, b->nconf, text, (size_t)(colon - text));
        if (conf < 0) {
            snprintf(err, errlen, "metric '%s': the study has no configuration '%.*s'", text, (int)(colon - text), text);
            return -1;
        }
        body = colon + 1;
    } else if (b->nconf != 1) {
        snprintf(err, errlen, "metric '%s': name the configuration, e.g. '%s:%s'", text, b->conf_name[0], text);
        return -1;
    }
    m->conf = (size_t)conf;
    m->agg = RQ_AGG_NONE;
    const char *dot = strchr(body, '.');
    size_t head = dot ? (size_t)(dot - body) : strlen(body);
    const char *rest = dot ? dot + 1 : "";
    static const char *const seatm[] = {"a_v", "vdv", "vdv_rel"};
    if (!strcmp(body, "pi")) m->kind = RQ_MET_PI;
    else if (!strcmp(body, "rcond")) m->kind = RQ_MET_RCOND;
    else if (!strncmp(body, "overall.", 8)) {
        if (!strcmp(rest, "pi_max")) m->kind = RQ_MET_OV_MAX;
        else if (!strcmp(rest, "pi_min")) m->kind = RQ_MET_OV_MIN;
        else if (!strcmp(rest, "pi_mean")) m->kind = RQ_MET_OV_MEAN;
        else {
            snprintf(err, errlen, "metric '%s': the overall rating gives pi_max, pi_min and pi_mean", text);
            return -1;
        }
        if (!b->overall) {
            snprintf(err, errlen, "metric '%s' needs the overall rating: add evaluate: {overall: true} to the study", text);
            return -1;
        }
    } else if ((head == 3 && !strncmp(body, "acc", 3)) || (head == 4 && !strncmp(body, "disp", 4))) {
        m->kind = head == 3 ? RQ_MET_ACC : RQ_MET_DISP;
        const char *ax = strrchr(rest, '.');
        long seat = ax ? find_name(b->seat_name, b->nseats, rest, (size_t)(ax - rest)) : -1;
        if (!ax || seat < 0 || strlen(ax + 1) != 1 || ax[1] < 'x' || ax[1] > 'z') {
            snprintf(err, errlen, "metric '%s': write %.*s.SEAT.x|y|z with a seat of the seat map", text, (int)head, body);
            return -1;
        }
        m->agg = RQ_AGG_SEAT;
        m->seat = (size_t)seat;
        m->axis = ax[1] - 'x';
    } else {
        int k = 0;
        while (k < 3 && !(strlen(seatm[k]) == head && !strncmp(seatm[k], body, head))) k++;
        if (k == 3 || !dot) {
            snprintf(err, errlen,
                     "unknown metric '%s' (pi, rcond, a_v.*, vdv.*, vdv_rel.* with max, mean, crew_mean, "
                     "passenger_mean or a seat, acc.SEAT.z, disp.SEAT.z, overall.pi_max|pi_min|pi_mean)",
                     text);
            return -1;
        }
        m->kind = k == 0 ? RQ_MET_AV : k == 1 ? RQ_MET_VDV : RQ_MET_VDVREL;
        if (!strcmp(rest, "max")) m->agg = RQ_AGG_MAX;
        else if (!strcmp(rest, "mean")) m->agg = RQ_AGG_MEAN;
        else if (!strcmp(rest, "crew_mean")) m->agg = RQ_AGG_CREW_MEAN;
        else if (!strcmp(rest, "passenger_mean")) m->agg = RQ_AGG_PAX_MEAN;
        else {
            long seat = find_name(b->seat_name, b->nseats, rest, strlen(rest));
            if (seat < 0) {
                snprintf(err, errlen, "metric '%s': no seat '%s' and not max, mean, crew_mean or passenger_mean", text,
                         rest);
                return -1;
            }
            m->agg = RQ_AGG_SEAT;
            m->seat = (size_t)seat;
        }
    }
    size_t len = strlen(b->conf_name[m->conf]) + strlen(body) + 2;
    m->name = rq_malloc(len);
    if (!m->name) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    snprintf(m->name, len, "%s:%s", b->conf_name[m->conf], body);
    return 0;
}

/* crew flags are recorded with the seat values: RQ_PT_OCC holds 1 occupied
 * passenger, 2 occupied crew, 0 empty. */
double rq_metric_value(const rq_metric *m, const rq_pt_record *r)
{
    if (!r->ok || m->conf >= r->nconf) return NAN;
    const rq_pt_conf *c = &r->conf[m->conf];
    switch (m->kind) {
    case RQ_MET_PI: return c->pi;
    case RQ_MET_RCOND: return c->rcond;
    case RQ_MET_OV_MAX: return c->has_overall ? c->ov[0] : NAN;
    case RQ_MET_OV_MIN: return c->has_overall ? c->ov[1] : NAN;
    case RQ_MET_OV_MEAN: return c->has_overall ? c->ov[2] : NAN;
    case RQ_MET_ACC: return c->seat[m->seat * RQ_PT_NSEAT + RQ_PT_ACC + (size_t)m->axis];
    case RQ_MET_DISP: return c->seat[m->seat * RQ_PT_NSEAT + RQ_PT_DISP + (size_t)m->axis];
    default: break;
    }
    size_t col = m->kind == RQ_MET_AV ? RQ_PT_AV : m->kind == RQ_MET_VDV ? RQ_PT_VDV : RQ_PT_VDVREL;
    if (m->agg == RQ_AGG_SEAT) return c->seat[m->seat * RQ_PT_NSEAT + col];
    double acc = m->agg == RQ_AGG_MAX ? -INFINITY : 0;
    size_t n = 0;
    for (size_t s = 0; s < r->nseats; s++) {
        double occ = c->seat[s * RQ_PT_NSEAT + RQ_PT_OCC], v = c->seat[s * RQ_PT_NSEAT + col];
        if (occ == 0) continue;
        if (m->agg == RQ_AGG_CREW_MEAN && occ != 2) continue;
        if (m->agg == RQ_AGG_PAX_MEAN && occ != 1) continue;
        if (m->agg == RQ_AGG_MAX) acc = v > acc ? v : acc;
        else acc += v;
        n++;
    }
    if (!n) return NAN;
    return m->agg == RQ_AGG_MAX ? acc : acc / (double)n;
}

void rq_pt_record_clear(rq_pt_record *r)
{
    for (size_t c = 0; r->conf && c < r->nconf; c++) rq_free(r->conf[c].seat);
    rq_free(r->conf);
    rq_free(r->message);
    memset(r, 0, sizeof *r);
}

static int record_alloc(rq_pt_record *r, size_t nconf, size_t nseats)
{
    r->nconf = nconf;
    r->nseats = nseats;
    r->conf = rq_calloc(nconf + 1, sizeof *r->conf);
    if (!r->conf) return -1;
    for (size_t c = 0; c < nconf; c++) {
        r->conf[c].seat = rq_calloc(nseats * RQ_PT_NSEAT + 1, sizeof *r->conf[c].seat);
        if (!r->conf[c].seat) return -1;
    }
    return 0;
}

/* ---- one point ------------------------------------------------------------------ */

static void fail_msg(rq_pt_record *rec, const char *text)
{
    rec->ok = 0;
    rq_free(rec->message);
    rec->message = rq_strdup(text && *text ? text : "the point could not be evaluated");
}

static void fail_diag(rq_pt_record *rec, rq_session *s)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (f) {
        rq_session_print_diagnostics(s, f, 0);
        fclose(f);
    }
    if (buf && len > 4000) buf[4000] = '\0';
    while (buf && len && (buf[len - 1] == '\n') && len < 4000) buf[--len] = '\0';
    fail_msg(rec, buf);
    free(buf);
}

rq_status rq_point_eval(const rq_batch *b, size_t n, const rq_bparam *param, const double *values,
                        rq_pt_record *rec)
{
    memset(rec, 0, sizeof *rec);
    char err[512] = "";
    rq_session *s = rq_session_new();
    rq_study *st = NULL;
    rq_results *res = NULL;
    rq_overall *ov = NULL;
    rq_status rc = RQ_ERR_NOMEM;
    if (!s) return RQ_ERR_NOMEM;
    for (size_t k = 0; k < n; k++) {
        rq_span sp = {{param[k].file, param[k].line, param[k].col},
                      {param[k].file, param[k].line, param[k].col + (int)strlen(param[k].path)}};
        if (rq_override_add(s, param[k].path, values[k], sp, 0) < 0) goto diag;
    }
    rc = rq_study_load(s, b->study_path, &st);
    if (rc == RQ_OK && rq_session_check_overrides(s)) rc = RQ_ERR_INPUT;
    if (rc != RQ_OK) goto diag;
    if (rq_study_config_count(st) != b->nconf || rq_study_seat_count(st) != b->nseats) {
        fail_msg(rec, "the point changed the study's configurations or seats");
        rc = RQ_ERR_INPUT;
        goto done;
    }
    rq_run_options ro;
    rq_run_options_init(&ro);
    ro.nthreads = 1;
    if ((rc = rq_study_run(st, &ro, &res, err, sizeof err)) != RQ_OK) {
        fail_msg(rec, err);
        goto done;
    }
    if (record_alloc(rec, b->nconf, b->nseats) != 0) {
        rc = RQ_ERR_NOMEM;
        fail_msg(rec, "out of memory");
        goto done;
    }
    size_t nh = rq_study_harmonic_count(st);
    for (size_t c = 0; c < b->nconf; c++) {
        rq_pt_conf *pc = &rec->conf[c];
        pc->pi = rq_results_pi(res, c);
        pc->rcond = rq_results_rcond(res, c);
        for (size_t i = 0; i < b->nseats; i++) {
            rq_seat_rating sr;
            rq_results_seat(res, c, i, &sr);
            double *v = pc->seat + i * RQ_PT_NSEAT;
            v[RQ_PT_OCC] = sr.occupied ? (rq_study_seat_is_crew(st, i) ? 2 : 1) : 0;
            v[RQ_PT_AV] = sr.a_v;
            v[RQ_PT_VDV] = sr.vdv;
            v[RQ_PT_VDVREL] = sr.vdv_rel;
            for (int a = 0; a < 3; a++) {
                v[RQ_PT_AW + a] = sr.a_w[a];
                double sa = 0, sd = 0;
                for (size_t h = 0; h < nh; h++) {
                    double re, im, w = 2 * M_PI * rq_study_harmonic_hz(st, h);
                    rq_results_acc(res, c, i, h, a, &re, &im);
                    double m2 = re * re + im * im;
                    sa += m2 / 2;
                    sd += m2 / (2 * w * w * w * w);
                }
                v[RQ_PT_ACC + a] = sqrt(sa);
                v[RQ_PT_DISP + a] = sqrt(sd);
            }
        }
    }
    if (b->overall) {
        rq_overall_options oo;
        rq_overall_options_init(&oo);
        oo.nthreads = 1;
        if ((rc = rq_overall_run(st, &oo, &ov, err, sizeof err)) != RQ_OK) {
            fail_msg(rec, err);
            goto done;
        }
        size_t np = rq_overall_passenger_count(ov);
        for (size_t k = 0; k < rq_overall_config_count(ov); k++) {
            size_t c = rq_overall_config(ov, k);
            if (c >= b->nconf) continue;
            rq_pt_conf *pc = &rec->conf[c];
            double mx = -INFINITY, mn = INFINITY, mean = 0;
            for (size_t p = 0; p <= np; p++) {
                rq_overall_row row;
                rq_overall_get_row(ov, k, p, &row);
                mx = row.pi_max > mx ? row.pi_max : mx;
                if (p > 0 || np == 0) mn = row.pi_min < mn ? row.pi_min : mn;
                mean += row.pi_mean;
            }
            pc->has_overall = 1;
            pc->ov[0] = mx;
            pc->ov[1] = mn;
            pc->ov[2] = mean / (double)(np + 1);
        }
    }
    rec->ok = 1;
    rc = RQ_OK;
    goto done;
diag:
    fail_diag(rec, s);
done:
    if (!rec->ok && !rec->message) fail_msg(rec, NULL);
    rq_overall_free(ov);
    rq_results_free(res);
    rq_study_free(st);
    rq_session_free(s);
    return rc;
}

/* ---- files ------------------------------------------------------------------------ */

static int mkdirs(const char *dir)
{
    char *p = rq_strdup(dir);
    if (!p) return -1;
    for (char *q = p + 1; *q; q++)
        if (*q == '/') {
            *q = '\0';
            if (mkdir(p, 0777) != 0 && errno != EEXIST) {
                rq_free(p);
                return -1;
            }
            *q = '/';
        }
    int rc = mkdir(p, 0777) != 0 && errno != EEXIST ? -1 : 0;
    rq_free(p);
    return rc;
}

static char *path2(const char *a, const char *b)
{
    size_t n = strlen(a) + strlen(b) + 2;
    char *p = rq_malloc(n);
    if (p) snprintf(p, n, "%s/%s", a, b);
    return p;
}

static char *point_path(const char *dir, const char *hash)
{
    size_t n = strlen(dir) + strlen(hash) + 16;
    char *p = rq_malloc(n);
    if (p) snprintf(p, n, "%s/points/%s.json", dir, hash);
    return p;
}

int rq_point_save(const char *dir, const char *hash, const rq_pt_record *rec)
{
    char *path = point_path(dir, hash);
    if (!path) return -1;
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    rq_free(path);
    if (!f) return -1;
    rq_jsonw w;
    rq_jsonw_init(&w, f);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kint(&w, "rideq_point", 1);
    rq_jsonw_kstr(&w, "hash", hash);
    rq_jsonw_kstr(&w, "status", rec->ok ? "ok" : "error");
    if (!rec->ok) {
        rq_jsonw_kstr(&w, "message", rec->message ? rec->message : "");
    } else {
        rq_jsonw_key(&w, "configurations");
        rq_jsonw_arr_begin(&w, 0);
        for (size_t c = 0; c < rec->nconf; c++) {
            const rq_pt_conf *pc = &rec->conf[c];
            rq_jsonw_obj_begin(&w);
            rq_jsonw_knum(&w, "pi", pc->pi);
            rq_jsonw_knum(&w, "rcond", pc->rcond);
            if (pc->has_overall) {
                rq_jsonw_key(&w, "overall");
                rq_jsonw_numarr(&w, pc->ov, 3, 1);
            }
            rq_jsonw_key(&w, "seats");
            rq_jsonw_arr_begin(&w, 0);
            for (size_t s = 0; s < rec->nseats; s++) rq_jsonw_numarr(&w, pc->seat + s * RQ_PT_NSEAT, RQ_PT_NSEAT, 1);
            rq_jsonw_arr_end(&w);
            rq_jsonw_obj_end(&w);
        }
        rq_jsonw_arr_end(&w);
    }
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    if (w.nonfinite) {
        rq_atomic_abort(&a);
        return -1;
    }
    return rq_atomic_commit(&a);
}

static double num_of(const rq_node *n)
{
    return n && (n->type == RQ_INT || n->type == RQ_FLOAT) ? n->num : NAN;
}

int rq_point_load(const char *dir, const char *hash, const rq_batch *b, rq_pt_record *rec)
{
    memset(rec, 0, sizeof *rec);
    char *path = point_path(dir, hash);
    if (!path) return -1;
    int rc = -1;
    rq_session *s = NULL;
    if (access(path, R_OK) != 0) goto done;
    s = rq_session_new();
    if (!s) goto done;
    const rq_node *root = rq_load_file(s, path);
    if (!root || root->type != RQ_MAP) goto done;
    const rq_node *h = rq_map_get(root, "hash"), *st = rq_map_get(root, "status");
    if (!h || h->type != RQ_STR || strcmp(h->text, hash) != 0 || !st || st->type != RQ_STR) goto done;
    if (strcmp(st->text, "ok") != 0) {
        const rq_node *m = rq_map_get(root, "message");
        fail_msg(rec, m && m->type == RQ_STR ? m->text : NULL);
        rc = 0;
        goto done;
    }
    const rq_node *confs = rq_map_get(root, "configurations");
    if (!confs || confs->type != RQ_SEQ || confs->n != b->nconf || record_alloc(rec, b->nconf, b->nseats) != 0) goto bad;
    for (size_t c = 0; c < b->nconf; c++) {
        const rq_node *cn = confs->items[c], *seats = rq_map_get(cn, "seats"), *ov = rq_map_get(cn, "overall");
        rq_pt_conf *pc = &rec->conf[c];
        pc->pi = num_of(rq_map_get(cn, "pi"));
        pc->rcond = num_of(rq_map_get(cn, "rcond"));
        if (ov && ov->type == RQ_SEQ && ov->n == 3) {
            pc->has_overall = 1;
            for (int k = 0; k < 3; k++) pc->ov[k] = num_of(ov->items[k]);
        }
        if (!seats || seats->type != RQ_SEQ || seats->n != b->nseats) goto bad;
        for (size_t i = 0; i < b->nseats; i++) {
            const rq_node *row = seats->items[i];
            if (row->type != RQ_SEQ || row->n != RQ_PT_NSEAT) goto bad;
            for (size_t k = 0; k < RQ_PT_NSEAT; k++) pc->seat[i * RQ_PT_NSEAT + k] = num_of(row->items[k]);
        }
    }
    rec->ok = 1;
    rc = 0;
    goto done;
bad:
    rq_pt_record_clear(rec);
done:
    rq_session_free(s);
    rq_free(path);
    return rc;
}

/* ---- threads ------------------------------------------------------------------------ */

typedef struct pfor {
    void (*fn)(size_t, void *);
    void *ctx;
} pfor;

static int pfor_task(size_t i, size_t worker, void *ctx)
{
    pfor *p = ctx;
    (void)worker;
    p->fn(i, p->ctx);
    return 0;
}

void rq_parallel_for(size_t n, int nthreads, void (*fn)(size_t i, void *ctx), void *ctx)
{
    pfor p = {fn, ctx};
    rq_pool_run(n, rq_pool_workers(nthreads, n), pfor_task, &p);
}

/* ---- the manifest and the assembled outputs -------------------------------------------- */

static const char *kind_name(rq_batch_kind k)
{
    return k == RQ_SWEEP_GRID ? "grid" : k == RQ_SWEEP_LIST ? "list" : k == RQ_SWEEP_LHS ? "lhs" : "population";
}

static int write_manifest(const rq_batch *b, const char *dir, char (*hash)[33])
{
    char *path = path2(dir, "manifest.json");
    if (!path) return -1;
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    rq_free(path);
    if (!f) return -1;
    rq_jsonw w;
    rq_jsonw_init(&w, f);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kint(&w, "rideq_manifest", 1);
    rq_jsonw_kstr(&w, "rideq", RIDEQ_VERSION);
    rq_jsonw_kstr(&w, "study", b->study_name);
    rq_jsonw_kstr(&w, "kind", kind_name(b->kind));
    rq_jsonw_kstr(&w, "base_hash", b->base_hash);
    rq_jsonw_kbool(&w, "overall", b->overall);
    rq_jsonw_key(&w, "shape");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t k = 0; k < b->ndims && k < 16; k++) rq_jsonw_int(&w, (long long)b->shape[k]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "configurations");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t c = 0; c < b->nconf; c++) rq_jsonw_str(&w, b->conf_name[c]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "seats");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t s = 0; s < b->nseats; s++) rq_jsonw_str(&w, b->seat_name[s]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "crew");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t s = 0; s < b->nseats; s++) rq_jsonw_int(&w, b->crew[s]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "parameters");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->nparams; k++) rq_jsonw_str(&w, b->param[k].path);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "columns");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->ncols; k++) rq_jsonw_str(&w, b->col[k].name);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "percentiles");
    rq_jsonw_numarr(&w, b->pct, b->kind == RQ_SWEEP_POPULATION ? b->npct : 0, 1);
    rq_jsonw_key(&w, "points");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t i = 0; i < b->npoints; i++) {
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kstr(&w, "hash", hash[i]);
        rq_jsonw_key(&w, "values");
        rq_jsonw_numarr(&w, b->values + i * b->nparams, b->nparams, 1);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    return rq_atomic_commit(&a);
}

/* What the assembly needs, read back from manifest.json. */
typedef struct manifest {
    rq_batch b;          /* names, kind, columns, percentiles, points */
    char (*hash)[33];
} manifest;

static void manifest_clear(manifest *m)
{
    rq_batch *b = &m->b;
    rq_free(b->study_name);
    for (size_t i = 0; i < b->nconf; i++) rq_free(b->conf_name[i]);
    for (size_t i = 0; i < b->nseats; i++) rq_free(b->seat_name[i]);
    rq_free(b->conf_name);
    rq_free(b->seat_name);
    rq_free(b->crew);
    for (size_t i = 0; i < b->nparams; i++) rq_free(b->param[i].path);
    rq_free(b->param);
    for (size_t i = 0; i < b->ncols; i++) rq_free(b->col[i].name);
    rq_free(b->col);
    rq_free(b->values);
    rq_free(m->hash);
    memset(m, 0, sizeof *m);
}

static char **str_list(const rq_node *n, size_t *count)
{
    *count = 0;
    if (!n || n->type != RQ_SEQ) return NULL;
    char **v = rq_calloc(n->n + 1, sizeof *v);
    if (!v) return NULL;
    for (size_t i = 0; i < n->n; i++) {
        if (n->items[i]->type != RQ_STR || !(v[i] = rq_strdup(n->items[i]->text))) {
            for (size_t j = 0; j < i; j++) rq_free(v[j]);
            rq_free(v);
            return NULL;
        }
    }
    *count = n->n;
    return v;
}

static int manifest_read(const char *dir, manifest *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    char *path = path2(dir, "manifest.json");
    rq_session *s = rq_session_new();
    int rc = -1;
    if (!path || !s) goto done;
    const rq_node *root = access(path, R_OK) == 0 ? rq_load_file(s, path) : NULL;
    if (!root || root->type != RQ_MAP || !rq_map_get(root, "rideq_manifest")) {
        snprintf(err, errlen, "%s: not a sweep directory (no readable manifest.json)", dir);
        goto done;
    }
    rq_batch *b = &m->b;
    const rq_node *kind = rq_map_get(root, "kind"), *study = rq_map_get(root, "study"), *bh = rq_map_get(root, "base_hash");
    const rq_node *ov = rq_map_get(root, "overall");
    b->study_name = rq_strdup(study ? study->text : "");
    b->kind = !kind                                ? RQ_SWEEP_GRID
              : !strcmp(kind->text, "list")        ? RQ_SWEEP_LIST
              : !strcmp(kind->text, "lhs")         ? RQ_SWEEP_LHS
              : !strcmp(kind->text, "population")  ? RQ_SWEEP_POPULATION
                                                   : RQ_SWEEP_GRID;
    snprintf(b->base_hash, sizeof b->base_hash, "%s", bh && bh->type == RQ_STR ? bh->text : "");
    b->overall = ov && ov->boolean;
    const rq_node *shape = rq_map_get(root, "shape");
    for (size_t k = 0; shape && shape->type == RQ_SEQ && k < shape->n && k < 16; k++)
        b->shape[b->ndims++] = (size_t)num_of(shape->items[k]);
    b->conf_name = str_list(rq_map_get(root, "configurations"), &b->nconf);
    b->seat_name = str_list(rq_map_get(root, "seats"), &b->nseats);
    const rq_node *crew = rq_map_get(root, "crew");
    b->crew = rq_calloc(b->nseats + 1, 1);
    for (size_t i = 0; b->crew && crew && crew->type == RQ_SEQ && i < crew->n && i < b->nseats; i++)
        b->crew[i] = num_of(crew->items[i]) != 0;
    size_t np = 0, nc = 0;
    char **pp = str_list(rq_map_get(root, "parameters"), &np);
    char **cc = str_list(rq_map_get(root, "columns"), &nc);
    b->param = rq_calloc(np + 1, sizeof *b->param);
    b->col = rq_calloc(nc + 1, sizeof *b->col);
    if (!b->study_name || !b->conf_name || !b->seat_name || !b->crew || !b->param || !b->col) {
        for (size_t i = 0; pp && i < np; i++) rq_free(pp[i]);
        for (size_t i = 0; cc && i < nc; i++) rq_free(cc[i]);
        rq_free(pp);
        rq_free(cc);
        snprintf(err, errlen, "%s: malformed manifest.json", dir);
        goto done;
    }
    for (size_t i = 0; i < np; i++) b->param[b->nparams++].path = pp[i];
    rq_free(pp);
    int bad = 0;
    for (size_t i = 0; i < nc; i++) {
        char e2[256];
        if (!bad && rq_metric_parse(b, cc[i], &b->col[b->ncols], e2, sizeof e2) == 0) b->ncols++;
        else bad = 1;
        rq_free(cc[i]);
    }
    rq_free(cc);
    const rq_node *pct = rq_map_get(root, "percentiles");
    for (size_t k = 0; pct && pct->type == RQ_SEQ && k < pct->n && k < 16; k++) b->pct[b->npct++] = num_of(pct->items[k]);
    const rq_node *pts = rq_map_get(root, "points");
    if (bad || !pts || pts->type != RQ_SEQ) {
        snprintf(err, errlen, "%s: malformed manifest.json", dir);
        goto done;
    }
    b->npoints = pts->n;
    b->values = rq_malloc((b->npoints * b->nparams + 1) * sizeof *b->values);
    m->hash = rq_calloc(b->npoints + 1, sizeof *m->hash);
    if (!b->values || !m->hash) goto done;
    for (size_t i = 0; i < pts->n; i++) {
        const rq_node *h = rq_map_get(pts->items[i], "hash"), *v = rq_map_get(pts->items[i], "values");
        if (!h || h->type != RQ_STR || strlen(h->text) != 32 || !v || v->type != RQ_SEQ || v->n != b->nparams) {
            snprintf(err, errlen, "%s: malformed manifest.json (point %zu)", dir, i);
            goto done;
        }
        memcpy(m->hash[i], h->text, 33);
        for (size_t k = 0; k < b->nparams; k++) b->values[i * b->nparams + k] = num_of(v->items[k]);
    }
    rc = 0;
done:
    if (rc != 0 && !err[0]) snprintf(err, errlen, "%s: cannot read manifest.json", dir);
    rq_session_free(s);
    rq_free(path);
    return rc;
}

static void csv_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, ",%.17g", v);
    else fputc(',', f);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static void pct_key(char *buf, size_t n, double p)
{
    snprintf(buf, n, "p%g", p);
}

/* population.csv and population.json: percentiles over the samples that
 * succeeded, of PI per configuration and a_v per seat (occupied seats). */
static int write_population(const manifest *m, const rq_pt_record *rec, const char *dir)
{
    const rq_batch *b = &m->b;
    size_t n = b->npoints, nok = 0;
    double *v = rq_malloc((n + 1) * sizeof *v);
    char *pcsv = path2(dir, "population.csv"), *pjson = path2(dir, "population.json");
    rq_atomic ac, aj;
    FILE *fc = NULL, *fj = NULL;
    int rc = -1;
    if (!v || !pcsv || !pjson) goto done;
    for (size_t i = 0; i < n; i++) nok += rec[i].ok ? 1u : 0u;
    fc = rq_atomic_open(&ac, pcsv);
    if (!fc) goto done;
    fj = rq_atomic_open(&aj, pjson);
    if (!fj) {
        rq_atomic_abort(&ac);
        goto done;
    }
    fprintf(fc, "configuration,seat,metric,samples,mean");
    for (size_t k = 0; k < b->npct; k++) fprintf(fc, ",p%g", b->pct[k]);
    fputc('\n', fc);
    rq_jsonw w;
    rq_jsonw_init(&w, fj);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "rideq", RIDEQ_VERSION);
    rq_jsonw_kstr(&w, "study", b->study_name);
    rq_jsonw_kint(&w, "samples", (long long)n);
    rq_jsonw_kint(&w, "ok", (long long)nok);
    rq_jsonw_key(&w, "percentiles");
    rq_jsonw_numarr(&w, b->pct, b->npct, 1);
    rq_jsonw_key(&w, "configurations");
    rq_jsonw_obj_begin(&w);
    for (size_t c = 0; c < b->nconf; c++) {
        rq_jsonw_key(&w, b->conf_name[c]);
        rq_jsonw_obj_begin(&w);
        for (long seat = -1; seat < (long)b->nseats; seat++) {
            size_t k = 0;
            for (size_t i = 0; i < n; i++) {
                if (!rec[i].ok) continue;
                const rq_pt_conf *pc = &rec[i].conf[c];
                if (seat < 0) v[k++] = pc->pi;
                else if (pc->seat[(size_t)seat * RQ_PT_NSEAT + RQ_PT_OCC] != 0)
                    v[k++] = pc->seat[(size_t)seat * RQ_PT_NSEAT + RQ_PT_AV];
            }
            if (seat == 0) {
                rq_jsonw_key(&w, "seats");
                rq_jsonw_obj_begin(&w);
            }
            qsort(v, k, sizeof *v, cmp_double);
            double mean = 0;
            for (size_t i = 0; i < k; i++) mean += v[i];
            mean = k ? mean / (double)k : NAN;
            fprintf(fc, "%s,%s,%s,%zu", b->conf_name[c], seat < 0 ? "" : b->seat_name[seat], seat < 0 ? "pi" : "a_v", k);
            csv_num(fc, mean);
            rq_jsonw_key(&w, seat < 0 ? "pi" : b->seat_name[seat]);
            rq_jsonw_obj_begin(&w);
            rq_jsonw_kint(&w, "samples", (long long)k);
            if (k) rq_jsonw_knum(&w, "mean", mean);
            for (size_t q = 0; q < b->npct; q++) {
                double x = rq_percentile(v, k, b->pct[q]);
                char key[32];
                pct_key(key, sizeof key, b->pct[q]);
                csv_num(fc, x);
                if (k) rq_jsonw_knum(&w, key, x);
            }
            rq_jsonw_obj_end(&w);
            fputc('\n', fc);
        }
        if (b->nseats) rq_jsonw_obj_end(&w);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_obj_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    rc = 0;
    if (rq_atomic_commit(&ac) != 0) rc = -1;
    if (w.nonfinite) {
        rq_atomic_abort(&aj);
        rc = -1;
    } else if (rq_atomic_commit(&aj) != 0) {
        rc = -1;
    }
done:
    rq_free(v);
    rq_free(pcsv);
    rq_free(pjson);
    return rc;
}

/* sweep.csv and sweep.json (population.*, and unless report is 0 report.html
 * and plots/) from dir's manifest and the point files there. */
static int assemble(const char *dir, int report, rq_batch_report *rep, char *err, size_t errlen)
{
    manifest m;
    if (manifest_read(dir, &m, err, errlen) != 0) {
        manifest_clear(&m);
        return -1;
    }
    const rq_batch *b = &m.b;
    rq_pt_record *rec = rq_calloc(b->npoints + 1, sizeof *rec);
    char *have = rq_calloc(b->npoints + 1, 1);
    char *pcsv = path2(dir, "sweep.csv"), *pjson = path2(dir, "sweep.json");
    int rc = -1;
    rq_atomic ac, aj;
    FILE *fc = NULL, *fj = NULL;
    if (!rec || !have || !pcsv || !pjson) goto done;
    size_t present = 0, failed = 0;
    for (size_t i = 0; i < b->npoints; i++) {
        if (rq_point_load(dir, m.hash[i], b, &rec[i]) == 0) {
            have[i] = 1;
            present++;
            failed += rec[i].ok ? 0u : 1u;
        }
    }
    if (rep) {
        rep->points = b->npoints;
        rep->complete = present == b->npoints;
        rep->failed = failed;
    }
    fc = rq_atomic_open(&ac, pcsv);
    if (!fc) goto io;
    fj = rq_atomic_open(&aj, pjson);
    if (!fj) {
        rq_atomic_abort(&ac);
        goto io;
    }
    fprintf(fc, "point");
    for (size_t k = 0; k < b->nparams; k++) fprintf(fc, ",%s", b->param[k].path);
    fprintf(fc, ",status");
    for (size_t k = 0; k < b->ncols; k++) fprintf(fc, ",%s", b->col[k].name);
    fputc('\n', fc);
    rq_jsonw w;
    rq_jsonw_init(&w, fj);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "rideq", RIDEQ_VERSION);
    rq_jsonw_kstr(&w, "study", b->study_name);
    rq_jsonw_kstr(&w, "kind", kind_name(b->kind));
    rq_jsonw_kstr(&w, "base_hash", b->base_hash);
    rq_jsonw_kint(&w, "points", (long long)b->npoints);
    rq_jsonw_kint(&w, "present", (long long)present);
    rq_jsonw_kint(&w, "failed", (long long)failed);
    rq_jsonw_kbool(&w, "complete", present == b->npoints);
    rq_jsonw_key(&w, "shape");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t k = 0; k < b->ndims; k++) rq_jsonw_int(&w, (long long)b->shape[k]);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "parameters");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->nparams; k++) rq_jsonw_str(&w, b->param[k].path);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "columns");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < b->ncols; k++) rq_jsonw_str(&w, b->col[k].name);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "rows");
    rq_jsonw_arr_begin(&w, 0);
    double *vals = rq_malloc((b->ncols + 1) * sizeof *vals);
    if (!vals) {
        rq_atomic_abort(&ac);
        rq_atomic_abort(&aj);
        goto done;
    }
    for (size_t i = 0; i < b->npoints; i++) {
        if (!have[i]) continue;
        fprintf(fc, "%zu", i);
        for (size_t k = 0; k < b->nparams; k++) csv_num(fc, b->values[i * b->nparams + k]);
        fprintf(fc, ",%s", rec[i].ok ? "ok" : "error");
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kint(&w, "point", (long long)i);
        rq_jsonw_kstr(&w, "hash", m.hash[i]);
        rq_jsonw_key(&w, "values");
        rq_jsonw_numarr(&w, b->values + i * b->nparams, b->nparams, 1);
        rq_jsonw_kstr(&w, "status", rec[i].ok ? "ok" : "error");
        if (rec[i].ok) {
            for (size_t k = 0; k < b->ncols; k++) {
                vals[k] = rq_metric_value(&b->col[k], &rec[i]);
                csv_num(fc, vals[k]);
            }
            rq_jsonw_key(&w, "results");
            rq_jsonw_arr_begin(&w, 1);
            for (size_t k = 0; k < b->ncols; k++) {
                if (isfinite(vals[k])) rq_jsonw_num(&w, vals[k]);
                else rq_jsonw_null(&w);
            }
            rq_jsonw_arr_end(&w);
        } else {
            for (size_t k = 0; k < b->ncols; k++) fputc(',', fc);
            rq_jsonw_kstr(&w, "message", rec[i].message ? rec[i].message : "");
        }
        rq_jsonw_obj_end(&w);
        fputc('\n', fc);
    }
    rq_free(vals);
    rq_jsonw_arr_end(&w);
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    if (rq_atomic_commit(&ac) != 0) {
        rq_atomic_abort(&aj);
        goto io;
    }
    if (rq_atomic_commit(&aj) != 0) goto io;
    if (b->kind == RQ_SWEEP_POPULATION && present == b->npoints && write_population(&m, rec, dir) != 0) goto io;
    if (report) {
        char rerr[512];
        if (rq_sweep_report_write(b, rec, have, dir, rerr, sizeof rerr) != RQ_OK) {
            snprintf(err, errlen, "%s: cannot write the report: %s", dir, rerr);
            goto done;
        }
    }
    rc = 0;
    goto done;
io:
    snprintf(err, errlen, "%s: cannot write the sweep files: %s", dir, strerror(errno));
done:
    for (size_t i = 0; rec && i < b->npoints; i++) rq_pt_record_clear(&rec[i]);
    rq_free(rec);
    rq_free(have);
    rq_free(pcsv);
    rq_free(pjson);
    manifest_clear(&m);
    return rc;
}

/* ---- running a sweep ----------------------------------------------------------------- */

typedef struct sweep_run {
    const rq_batch *b;
    const char *dir;
    char (*hash)[33];
    size_t *todo;
    const rq_batch_options *o;
    pthread_mutex_t lock;
    size_t done, total;
    atomic_size_t failed;
    atomic_int io_error;
} sweep_run;

static void run_point(size_t t, void *ctx)
{
    sweep_run *r = ctx;
    size_t i = r->todo[t];
    rq_pt_record rec;
    rq_point_eval(r->b, r->b->nparams, r->b->param, r->b->values + i * r->b->nparams, &rec);
    if (!rec.ok) atomic_fetch_add(&r->failed, 1);
    if (rq_point_save(r->dir, r->hash[i], &rec) != 0) atomic_store(&r->io_error, errno ? errno : EIO);
    rq_pt_record_clear(&rec);
    if (r->o->progress) {
        pthread_mutex_lock(&r->lock);
        r->done++;
        r->o->progress(r->o->ctx, r->done, r->total);
        pthread_mutex_unlock(&r->lock);
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

rq_status rq_sweep_run(const rq_batch *b, const char *dir, const rq_batch_options *o_in, rq_batch_report *rep,
                       char *err, size_t errlen)
{
    rq_batch_options dflt;
    if (!o_in) rq_batch_options_init(&dflt);
    const rq_batch_options *o = o_in ? o_in : &dflt;
    rq_batch_report dummy;
    if (!rep) rep = &dummy;
    memset(rep, 0, sizeof *rep);
    if (errlen) err[0] = '\0';
    double t0 = now_s();
    rq_batch_single_thread_blas();
    if (!b->has_sweep) {
        snprintf(err, errlen, "the study has no sweep: or population:");
        return RQ_ERR_INPUT;
    }
    if (o->shard_n && (o->shard_k < 1 || o->shard_k > o->shard_n)) {
        snprintf(err, errlen, "shard %u/%u: K must be between 1 and N", o->shard_k, o->shard_n);
        return RQ_ERR_INPUT;
    }
    char *pdir = path2(dir, "points");
    sweep_run r;
    memset(&r, 0, sizeof r);
    r.hash = rq_calloc(b->npoints + 1, sizeof *r.hash);
    r.todo = rq_calloc(b->npoints + 1, sizeof *r.todo);
    rq_status rc = RQ_ERR_NOMEM;
    if (!pdir || !r.hash || !r.todo) goto done;
    if (mkdirs(pdir) != 0) {
        snprintf(err, errlen, "%s: cannot create the directory: %s", pdir, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    for (size_t i = 0; i < b->npoints; i++) rq_point_hash(b, b->nparams, b->param, b->values + i * b->nparams, r.hash[i]);
    if (write_manifest(b, dir, r.hash) != 0) {
        snprintf(err, errlen, "%s: cannot write manifest.json: %s", dir, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    size_t ntodo = 0;
    for (size_t i = 0; i < b->npoints; i++) {
        if (o->shard_n && i % o->shard_n != o->shard_k - 1) continue;
        rep->selected++;
        char *pp = point_path(dir, r.hash[i]);
        rq_pt_record rec;
        int have = pp && rq_point_load(dir, r.hash[i], b, &rec) == 0;
        rq_free(pp);
        if (have) {
            rep->reused++;
            rq_pt_record_clear(&rec);
        } else {
            r.todo[ntodo++] = i;
        }
    }
    r.b = b;
    r.dir = dir;
    r.o = o;
    r.total = ntodo;
    atomic_init(&r.failed, 0);
    atomic_init(&r.io_error, 0);
    pthread_mutex_init(&r.lock, NULL);
    rq_parallel_for(ntodo, o->nthreads, run_point, &r);
    pthread_mutex_destroy(&r.lock);
    rep->computed = ntodo;
    if (atomic_load(&r.io_error)) {
        snprintf(err, errlen, "%s: cannot write a point file: %s", pdir, strerror(atomic_load(&r.io_error)));
        rc = RQ_ERR_IO;
        goto done;
    }
    size_t selected = rep->selected, reused = rep->reused, computed = rep->computed;
    if (assemble(dir, !o->no_report, rep, err, errlen) != 0) {
        rc = RQ_ERR_IO;
        goto done;
    }
    rep->selected = selected;
    rep->reused = reused;
    rep->computed = computed;
    rc = RQ_OK;
done:
    rep->seconds = now_s() - t0;
    rq_free(pdir);
    rq_free(r.hash);
    rq_free(r.todo);
    return rc;
}

/* ---- merging shards ------------------------------------------------------------------- */

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = rq_malloc(cap);
    while (buf) {
        size_t k = fread(buf + n, 1, cap - n, f);
        n += k;
        if (n < cap) break;
        char *nb = rq_realloc(buf, cap * 2);
        if (!nb) {
            rq_free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    if (ferror(f)) {
        rq_free(buf);
        buf = NULL;
    }
    fclose(f);
    *len = n;
    return buf;
}

static int write_bytes(const char *path, const char *data, size_t len)
{
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    if (!f) return -1;
    if (fwrite(data, 1, len, f) != len) {
        rq_atomic_abort(&a);
        return -1;
    }
    return rq_atomic_commit(&a);
}

rq_status rq_sweep_merge(size_t ndirs, const char *const *dirs, const char *out, rq_batch_report *rep, char *err,
                         size_t errlen)
{
    return rq_sweep_merge_with(ndirs, dirs, out, NULL, rep, err, errlen);
}

rq_status rq_sweep_merge_with(size_t ndirs, const char *const *dirs, const char *out, const rq_batch_options *o,
                              rq_batch_report *rep, char *err, size_t errlen)
{
    rq_batch_report dummy;
    if (!rep) rep = &dummy;
    memset(rep, 0, sizeof *rep);
    if (errlen) err[0] = '\0';
    double t0 = now_s();
    if (!ndirs) {
        snprintf(err, errlen, "no shard directories given");
        return RQ_ERR_INPUT;
    }
    size_t mlen = 0;
    char **texts = rq_calloc(ndirs + 1, sizeof *texts);
    char *opoints = path2(out, "points");
    manifest m;
    memset(&m, 0, sizeof m);
    rq_status rc = RQ_ERR_NOMEM;
    if (!texts || !opoints) goto done;
    for (size_t d = 0; d < ndirs; d++) {
        char *mp = path2(dirs[d], "manifest.json");
        size_t len = 0;
        texts[d] = mp ? slurp(mp, &len) : NULL;
        rq_free(mp);
        if (!texts[d]) {
            snprintf(err, errlen, "%s: not a sweep directory (no readable manifest.json)", dirs[d]);
            rc = RQ_ERR_INPUT;
            goto done;
        }
        if (d == 0) mlen = len;
        else if (len != mlen || memcmp(texts[d], texts[0], len) != 0) {
            snprintf(err, errlen, "%s and %s are not shards of the same sweep (their manifests differ)", dirs[0], dirs[d]);
            rc = RQ_ERR_INPUT;
            goto done;
        }
    }
    if (manifest_read(dirs[0], &m, err, errlen) != 0) {
        rc = RQ_ERR_INPUT;
        goto done;
    }
    if (mkdirs(opoints) != 0) {
        snprintf(err, errlen, "%s: cannot create the directory: %s", opoints, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    char *om = path2(out, "manifest.json");
    if (!om || write_bytes(om, texts[0], mlen) != 0) {
        rq_free(om);
        snprintf(err, errlen, "%s: cannot write manifest.json: %s", out, strerror(errno));
        rc = RQ_ERR_IO;
        goto done;
    }
    rq_free(om);
    for (size_t i = 0; i < m.b.npoints; i++) {
        char *dst = point_path(out, m.hash[i]);
        if (!dst) goto done;
        int found = 0;
        for (size_t d = 0; d < ndirs && !found; d++) {
            rq_pt_record rec;
            if (rq_point_load(dirs[d], m.hash[i], &m.b, &rec) != 0) continue;
            rq_pt_record_clear(&rec);
            found = 1;
            char *src = point_path(dirs[d], m.hash[i]);
            if (src && strcmp(src, dst) != 0) {
                struct stat a, bst;
                if (stat(src, &a) != 0 || stat(dst, &bst) != 0 || a.st_ino != bst.st_ino || a.st_dev != bst.st_dev) {
                    size_t len;
                    char *data = slurp(src, &len);
                    if (!data || write_bytes(dst, data, len) != 0) {
                        rq_free(data);
                        rq_free(src);
                        rq_free(dst);
                        snprintf(err, errlen, "%s: cannot copy a point file: %s", out, strerror(errno));
                        rc = RQ_ERR_IO;
                        goto done;
                    }
                    rq_free(data);
                }
            }
            rq_free(src);
        }
        rq_free(dst);
        rep->selected++;
        if (found) rep->reused++;
    }
    if (assemble(out, !(o && o->no_report), rep, err, errlen) != 0) {
        rc = RQ_ERR_IO;
        goto done;
    }
    rc = RQ_OK;
done:
    rep->seconds = now_s() - t0;
    for (size_t d = 0; texts && d < ndirs; d++) rq_free(texts[d]);
    rq_free(texts);
    rq_free(opoints);
    manifest_clear(&m);
    return rc;
}

/* ---- many studies ------------------------------------------------------------------------ */

typedef struct many {
    const char *const *paths;
    const char *outdir;
    rq_status *status;
    char **message;
} many;

static char *study_dir(const char *outdir, const char *path)
{
    const char *slash = strrchr(path, '/'), *base = slash ? slash + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t nb = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    size_t n = strlen(outdir) + nb + 2;
    char *p = rq_malloc(n);
    if (p) snprintf(p, n, "%s/%.*s", outdir, (int)nb, base);
    return p;
}

static char *diag_text(rq_session *s)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return NULL;
    rq_session_print_diagnostics(s, f, 0);
    fclose(f);
    return buf;
}

static void run_study(size_t i, void *ctx)
{
    many *m = ctx;
    const char *path = m->paths[i];
    char err[1024] = "";
    char *dir = study_dir(m->outdir, path);
    rq_session *s = rq_session_new();
    rq_status rc = RQ_ERR_NOMEM;
    if (!dir || !s) goto done;
    const rq_node *raw = rq_load_file(s, path);
    if (!raw) {
        rc = RQ_ERR_INPUT;
        goto done;
    }
    if (rq_map_get(raw, "sweep") || rq_map_get(raw, "population")) {
        rq_batch *b = NULL;
        if ((rc = rq_batch_load(s, path, &b)) == RQ_OK) {
            rq_batch_options o;
            rq_batch_options_init(&o);
            o.nthreads = 1;
            rq_batch_report rep;
            rc = rq_sweep_run(b, dir, &o, &rep, err, sizeof err);
            if (rc == RQ_OK && rep.failed) {
                snprintf(err, sizeof err, "%zu of %zu points failed (see %s/sweep.json)", rep.failed, rep.points, dir);
                rc = RQ_ERR_NUMERIC;
            }
        }
        rq_batch_free(b);
    } else {
        rq_study *st = NULL;
        rq_results *r = NULL;
        if ((rc = rq_study_load(s, path, &st)) == RQ_OK) {
            rq_run_options ro;
            rq_run_options_init(&ro);
            ro.nthreads = 1;
            rc = rq_study_run(st, &ro, &r, err, sizeof err);
            if (rc == RQ_OK && mkdirs(dir) != 0) rc = RQ_ERR_IO;
            if (rc == RQ_OK && (rc = rq_results_write(r, dir)) != RQ_OK)
                snprintf(err, sizeof err, "%s: cannot write the results: %s", dir, strerror(errno));
            else if (rc == RQ_ERR_IO && !err[0])
                snprintf(err, sizeof err, "%s: cannot create the directory: %s", dir, strerror(errno));
        }
        rq_results_free(r);
        rq_study_free(st);
    }
done:
    m->status[i] = rc;
    m->message[i] = NULL;
    if (rc != RQ_OK) {
        char *d = s ? diag_text(s) : NULL;
        size_t n = (d ? strlen(d) : 0) + strlen(err) + strlen(path) + 32;
        char *msg = malloc(n);
        if (msg) snprintf(msg, n, "%s%s%s%s", d ? d : "", err[0] ? path : "", err[0] ? ": " : "", err);
        free(d);
        m->message[i] = msg;
    }
    rq_session_free(s);
    rq_free(dir);
}

size_t rq_batch_run_studies(size_t n, const char *const *paths, const char *outdir, int jobs, rq_status *status,
                            char **message)
{
    rq_batch_single_thread_blas();
    many m = {paths, outdir, status, message};
    if (mkdirs(outdir) != 0) {
        for (size_t i = 0; i < n; i++) {
            status[i] = RQ_ERR_IO;
            message[i] = NULL;
        }
        return n;
    }
    rq_parallel_for(n, jobs, run_study, &m);
    size_t failed = 0;
    for (size_t i = 0; i < n; i++) failed += status[i] != RQ_OK;
    return failed;
}
