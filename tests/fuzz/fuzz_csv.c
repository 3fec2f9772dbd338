/*
 * fuzz_csv.c — libFuzzer target for the CSV reader of `rideq iso rate`
 * (compiler/iso_csv.c) and the streaming rater behind it.
 *
 * When the first byte is a control character (< 0x20) it selects the
 * request and the rest is the CSV: bits 0-1 the sampling rate (0: from the
 * time column, 1: 100 Hz, 2: 1000 Hz, 3: 5 Hz, too low for the weightings),
 * bits 2-3 the purpose, bit 4 standing instead of seated.  Otherwise the
 * whole input is the CSV with the defaults (rate from the time column,
 * seated comfort).  Invariants: no crash, leak, hang or UB; RQ_OK means
 * every number in the report is finite; RQ_ERR_INPUT and RQ_ERR_NUMERIC
 * come with a diagnostic on the session.
 */
#include <stdint.h>
#include <stdlib.h>

#include "rideq.h"
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_report(const rq_iso_report *r)
{
    FZ_FINITE(r->fs_hz, "fs");
    FZ_FINITE(r->duration_s, "duration");
    FZ_FINITE(r->exposure_s, "exposure");
    FZ_FINITE(r->a_v, "a_v");
    for (size_t i = 0; i < r->nchannels; i++) {
        const rq_iso_channel_report *c = &r->ch[i];
        FZ_FINITE(c->k, "k");
        FZ_FINITE(c->m.a_w, "a_w");
        FZ_FINITE(c->m.vdv, "vdv");
        FZ_FINITE(c->m.msdv, "msdv");
        FZ_FINITE(c->m.peak, "peak");
        FZ_FINITE(c->m.mtvv, "mtvv");
        FZ_FINITE(c->m.crest_factor, "crest factor");
        FZ_FINITE(c->vdv_exposure, "vdv at exposure");
    }
    if (r->has_health) {
        FZ_FINITE(r->health.a_w, "health a_w");
        FZ_FINITE(r->health.vdv, "health vdv");
        FZ_FINITE(r->health.b1_lower, "health b1");
        FZ_FINITE(r->health.b1_upper, "health b1");
    }
    if (r->has_sickness) {
        FZ_FINITE(r->msdv_z, "msdv_z");
        FZ_FINITE(r->msdv_z_exposure, "msdv_z at exposure");
        FZ_FINITE(r->sickness_percent, "sickness percent");
    }
    if (r->has_perception) FZ_FINITE(r->perception_peak, "perception peak");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    unsigned opt = 0;
    if (size > 0 && data[0] < 0x20) {
        opt = data[0];
        data++;
        size--;
    }
    fz_setup(".csv");
    const char *path = fz_write(data, size);
    if (!path) return 0;
    static const double fs[] = {0.0, 100.0, 1000.0, 5.0};
    rq_iso_rate_request req;
    rq_iso_rate_request_init(&req);
    req.fs_hz = fs[opt & 3];
    req.purpose = (rq_purpose)((opt >> 2) & 3);
    if (opt & 16) req.posture = RQ_POSTURE_STANDING;
    if (req.purpose == RQ_PURPOSE_HEALTH || req.purpose == RQ_PURPOSE_SICKNESS) req.exposure_s = 7200.0;
    rq_session *s = rq_session_new();
    rq_iso_report *rep = malloc(sizeof *rep);
    if (!s || !rep) goto out;
    rq_status st = rq_iso_rate_csv(s, path, &req, rep);
    if (st == RQ_OK) check_report(rep);
    else if ((st == RQ_ERR_INPUT || st == RQ_ERR_NUMERIC) && rq_session_error_count(s) == 0) {
        fprintf(stderr, "fuzz: rq_iso_rate_csv failed (%d) without a diagnostic\n", (int)st);
        abort();
    }
    fz_render(s);
out:
    free(rep);
    rq_session_free(s);
    return 0;
}
