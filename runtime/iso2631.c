/*
 * iso2631.c — frequency weightings and assessment rules of ISO 2631.
 *
 * Weightings (ISO 2631-1:1997 Annex A; ISO 2631-4:2001 Wb; ISO 2631-2:2003
 * Wm; ISO 5349-1:2001 Wh) are the cascade H(s) = Hh Hl Ht Hs with the
 * parameters of ISO 8041-1:2017 Table 3:
 *
 *   Hh = s^2 / (s^2 + w1/Q1 s + w1^2)                 high-pass band limit
 *   Hl = w2^2 / (s^2 + w2/Q2 s + w2^2)                low-pass band limit
 *   Ht = K (1 + s/w3) / (1 + s/(Q4 w4) + (s/w4)^2)    a-v transition
 *   Hs = (s^2 + w5/Q5 s + w5^2) / (s^2 + w6/Q6 s + w6^2)   upward step
 *
 * Each factor is held as a normalised stage (iso_internal.h) so that the
 * analogue value, the continuous phase and the digital filter all come from
 * one description.  The rest of the file is the assessment: multiplying
 * factors k (clauses 7-9), the comfort reactions of Annex C.2.3, the health
 * guidance caution zone of Annex B and the sickness dose of Annex D.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "iso_internal.h"

#define PI 3.14159265358979323846

/* ISO 8041-1 Table 3 (INFINITY removes a factor); Q1 = Q2 = 1/sqrt 2. */
typedef struct wdef {
    const char *name;
    double f1, f2, f3, f4, q4, f5, q5, f6, q6, k;
    double band_lo, band_hi;
} wdef;

static const wdef wdefs[RQ_W_COUNT] = {
    [RQ_W_NONE] = {"none", 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, INFINITY},
    [RQ_W_K] = {"Wk", 0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1, 0.5, 80},
    [RQ_W_D] = {"Wd", 0.4, 100, 2.0, 2.0, 0.63, INFINITY, 1, INFINITY, 1, 1, 0.5, 80},
    [RQ_W_F] = {"Wf", 0.08, 0.63, INFINITY, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1, 0.1, 0.5},
    [RQ_W_C] = {"Wc", 0.4, 100, 8.0, 8.0, 0.63, INFINITY, 1, INFINITY, 1, 1, 0.5, 80},
    [RQ_W_E] = {"We", 0.4, 100, 1.0, 1.0, 0.63, INFINITY, 1, INFINITY, 1, 1, 0.5, 80},
    [RQ_W_J] = {"Wj", 0.4, 100, INFINITY, INFINITY, 1, 3.75, 0.91, 5.32, 0.91, 1, 0.5, 80},
    [RQ_W_B] = {"Wb", 0.4, 100, 16, 16, 0.55, 2.5, 0.90, 4.0, 0.95, 1.024, 0.5, 80},
    /* Wm: f1 = 10^-0.1, f3 = f4 = 1/(0.028 * 2 pi); Wh: f1 = 10^0.8,
     * f2 = 10^3.1, f3 = f4 = 100/(2 pi) — filled in by param() */
    [RQ_W_M] = {"Wm", 0, 100, 0, 0, 0.50, INFINITY, 1, INFINITY, 1, 1, 1, 80},
    [RQ_W_H] = {"Wh", 0, 0, 0, 0, 0.64, INFINITY, 1, INFINITY, 1, 1, 8, 1000},
};

static wdef param(rq_weighting w)
{
    wdef d = wdefs[w];
    if (w == RQ_W_M) {
        d.f1 = pow(10.0, -0.1);
        d.f3 = d.f4 = 1.0 / (0.028 * 2.0 * PI);
    } else if (w == RQ_W_H) {
        d.f1 = pow(10.0, 0.8);
        d.f2 = pow(10.0, 3.1);
        d.f3 = d.f4 = 100.0 / (2.0 * PI);
    }
    return d;
}

static int valid(rq_weighting w) { return (int)w >= 0 && w < RQ_W_COUNT; }

const char *rq_iso_weighting_name(rq_weighting w) { return valid(w) ? wdefs[w].name : NULL; }

int rq_iso_weighting_parse(const char *name, rq_weighting *w)
{
    if (!name) return -1;
    for (int i = 0; i < RQ_W_COUNT; i++) {
        const char *n = wdefs[i].name;
        if (strcasecmp(name, n) == 0 || (i != RQ_W_NONE && strcasecmp(name, n + 1) == 0)) {
            *w = (rq_weighting)i;
            return 0;
        }
    }
    return -1;
}

void rq_iso_weighting_band(rq_weighting w, double *lo_hz, double *hi_hz)
{
    if (!valid(w)) w = RQ_W_NONE;
    if (lo_hz) *lo_hz = wdefs[w].band_lo;
    if (hi_hz) *hi_hz = wdefs[w].band_hi;
}

rq_status rq_iso_weighting_params(rq_weighting w, rq_iso_params *p)
{
    if (!valid(w) || w == RQ_W_NONE) return RQ_ERR_INPUT;
    wdef d = param(w);
    p->f1 = d.f1;
    p->q1 = 1.0 / sqrt(2.0);
    p->f2 = d.f2;
    p->q2 = 1.0 / sqrt(2.0);
    p->f3 = d.f3;
    p->f4 = d.f4;
    p->q4 = d.q4;
    p->f5 = d.f5;
    p->q5 = d.q5;
    p->f6 = d.f6;
    p->q6 = d.q6;
    p->k = d.k;
    return RQ_OK;
}

int rq_iso_stages(rq_weighting w, int band_limiting_only, rq_iso_stage *st)
{
    if (!valid(w) || w == RQ_W_NONE) return 0;
    wdef d = param(w);
    int n = 0;
    /* high-pass first: it removes a DC offset before the other stages */
    st[n++] = (rq_iso_stage){d.f1, 1.0 / sqrt(2.0), 1, 0, 0, d.f1};
    st[n++] = (rq_iso_stage){d.f2, 1.0 / sqrt(2.0), 0, 0, 1, d.f2};
    if (band_limiting_only) return n;
    double gain = d.k;
    if (isfinite(d.f4)) {
        /* K (1 + s/w3) / (s'^2 + s'/Q4 + 1) with s' = s/w4 */
        double n1 = isfinite(d.f3) ? gain * d.f4 / d.f3 : 0.0;
        st[n++] = (rq_iso_stage){d.f4, d.q4, 0, n1, gain, d.f4};
        gain = 1.0;
    }
    if (isfinite(d.f5) && isfinite(d.f6)) {
        /* (s'^2 + r/Q5 s' + r^2) / (s'^2 + s'/Q6 + 1), s' = s/w6, r = f5/f6;
         * pre-warped at the geometric centre of the step */
        double r = d.f5 / d.f6;
        st[n++] = (rq_iso_stage){d.f6, d.q6, gain, gain * r / d.q5, gain * r * r, sqrt(d.f5 * d.f6)};
        gain = 1.0;
    }
    if (gain != 1.0) {
        st[1].n0 *= gain; /* no stage left to hold K: fold it into Hl */
    }
    return n;
}

void rq_iso_stage_eval(const rq_iso_stage *s, double nu, double *re, double *im, double *phase)
{
    /* numerator (n0 - n2 nu^2) + j n1 nu, denominator (1 - nu^2) + j nu/Q.
     * Both imaginary parts are >= 0 for nu >= 0, so atan2 is continuous in
     * nu; a pure s'^2 numerator is -nu^2 + 0j whose phase is pi (atan2 of +0
     * and a negative or -0 real part).  Above nu = 1 both are scaled by
     * 1/nu^2 so that any finite frequency evaluates without overflow. */
    double nr, ni, dr, di;
    if (nu <= 1.0) {
        nr = s->n0 - s->n2 * nu * nu;
        ni = s->n1 * nu;
        dr = 1.0 - nu * nu;
        di = nu / s->q;
    } else { /* both divided by nu^2 > 0: no overflow, same phases */
        double r = 1.0 / nu;
        nr = s->n0 * r * r - s->n2;
        ni = s->n1 * r;
        dr = r * r - 1.0;
        di = r / s->q;
    }
    double dd = dr * dr + di * di;
    *re = (nr * dr + ni * di) / dd;
    *im = (ni * dr - nr * di) / dd;
    double pn;
    if (s->n0 == 0.0 && s->n1 == 0.0) pn = PI;
    else if (s->n0 == 0.0 && nu == 0.0) pn = PI / 2;
    else pn = atan2(ni, nr);
    *phase = pn - atan2(di, dr);
}

static rq_status weight_eval(rq_weighting w, int bl, double f_hz, double *re, double *im, double *ph)
{
    *re = *im = *ph = 0.0;
    if (!valid(w) || !isfinite(f_hz)) return RQ_ERR_INPUT;
    double sign = f_hz < 0 ? -1.0 : 1.0, f = fabs(f_hz);
    rq_iso_stage st[RQ_ISO_MAX_STAGES];
    int n = rq_iso_stages(w, bl, st);
    double hr = 1.0, hi = 0.0, phase = 0.0;
    for (int i = 0; i < n; i++) {
        double sr, si, sp;
        rq_iso_stage_eval(&st[i], f / st[i].fc, &sr, &si, &sp);
        double tr = hr * sr - hi * si;
        hi = hr * si + hi * sr;
        hr = tr;
        phase += sp;
    }
    *re = hr;
    *im = sign * hi;
    *ph = sign * phase;
    return RQ_OK;
}

rq_status rq_iso_weight(rq_weighting w, int band_limiting_only, double f_hz, double *re, double *im)
{
    double ph;
    return weight_eval(w, band_limiting_only, f_hz, re, im, &ph);
}

rq_status rq_iso_weight_polar(rq_weighting w, int band_limiting_only, double f_hz, double *factor,
                              double *phase_deg)
{
    double re, im, ph;
    rq_status st = weight_eval(w, band_limiting_only, f_hz, &re, &im, &ph);
    *factor = hypot(re, im);
    *phase_deg = ph * (180.0 / PI);
    return st;
}

/* ---- names ------------------------------------------------------------- */

const char *const rq_iso_axis_names[RQ_AXIS_COUNT] = {"x", "y", "z", "rx", "ry", "rz"};
static const char *const posture_names[] = {"seated", "standing", "recumbent"};
static const char *const location_names[] = {"seat", "backrest", "feet", "head"};
static const char *const purpose_names[] = {"comfort", "health", "perception", "sickness"};

#define NAMEOF(tab, v) ((int)(v) >= 0 && (size_t)(v) < sizeof tab / sizeof tab[0] ? tab[v] : NULL)

const char *rq_iso_posture_name(rq_posture p) { return NAMEOF(posture_names, p); }
const char *rq_iso_location_name(rq_location l) { return NAMEOF(location_names, l); }
const char *rq_iso_purpose_name(rq_purpose p) { return NAMEOF(purpose_names, p); }
const char *rq_iso_axis_name(rq_axis a) { return NAMEOF(rq_iso_axis_names, a); }

static int lookup(const char *s, const char *const *tab, int n)
{
    if (!s) return -1;
    for (int i = 0; i < n; i++)
        if (strcasecmp(s, tab[i]) == 0) return i;
    return -1;
}

int rq_iso_posture_parse(const char *s, rq_posture *p)
{
    int i = lookup(s, posture_names, 3);
    if (i < 0) return -1;
    *p = (rq_posture)i;
    return 0;
}

int rq_iso_location_parse(const char *s, rq_location *l)
{
    int i = lookup(s, location_names, 4);
    if (i < 0 && s && strcasecmp(s, "floor") == 0) i = RQ_LOC_FEET;
    if (i < 0) return -1;
    *l = (rq_location)i;
    return 0;
}

int rq_iso_purpose_parse(const char *s, rq_purpose *p)
{
    int i = lookup(s, purpose_names, 4);
    if (i < 0 && s && strcasecmp(s, "motion-sickness") == 0) i = RQ_PURPOSE_SICKNESS;
    if (i < 0) return -1;
    *p = (rq_purpose)i;
    return 0;
}

int rq_iso_axis_parse(const char *s, rq_axis *a)
{
    int i = lookup(s, rq_iso_axis_names, RQ_AXIS_COUNT);
    if (i < 0) return -1;
    *a = (rq_axis)i;
    return 0;
}

/* ---- multiplying factors ------------------------------------------------ */

static rq_status give(rq_weighting *w, double *k, const char **why, rq_weighting wv, double kv,
                      const char *note)
{
    *w = wv;
    *k = kv;
    if (why) *why = note;
    return RQ_OK;
}

static rq_status refuse(const char **why, const char *msg)
{
    if (why) *why = msg;
    return RQ_ERR_INPUT;
}

/* Comfort (clause 8.2.2): seated seat surface, backrest, feet, seat
 * rotation; standing on the floor; recumbent under the pelvis and head. */
static rq_status comfort_factor(rq_posture p, rq_location l, rq_axis a, rq_weighting *w, double *k,
                                const char **why)
{
    int rot = a >= RQ_AXIS_RX;
    if (p == RQ_POSTURE_SEATED) {
        switch (l) {
        case RQ_LOC_SEAT: {
            static const double kr[3] = {0.63, 0.4, 0.2};
            if (rot) return give(w, k, why, RQ_W_E, kr[a - RQ_AXIS_RX], NULL);
            return give(w, k, why, a == RQ_AXIS_Z ? RQ_W_K : RQ_W_D, 1.0, NULL);
        }
        case RQ_LOC_BACKREST:
            if (rot) return refuse(why, "ISO 2631-1 gives rotational factors at the seat surface only");
            if (a == RQ_AXIS_X) return give(w, k, why, RQ_W_C, 0.8, NULL);
            return give(w, k, why, RQ_W_D, a == RQ_AXIS_Y ? 0.5 : 0.4, NULL);
        case RQ_LOC_FEET:
            if (rot) return refuse(why, "ISO 2631-1 gives rotational factors at the seat surface only");
            return give(w, k, why, RQ_W_K, a == RQ_AXIS_Z ? 0.4 : 0.25, NULL);
        case RQ_LOC_HEAD:
            return refuse(why, "the head location applies to recumbent persons only");
        }
    } else if (p == RQ_POSTURE_STANDING) {
        if (l == RQ_LOC_BACKREST || l == RQ_LOC_HEAD)
            return refuse(why, "a standing person is rated at the floor (location feet or seat)");
        if (rot) return refuse(why, "ISO 2631-1 gives rotational factors for seated persons only");
        return give(w, k, why, a == RQ_AXIS_Z ? RQ_W_K : RQ_W_D, 1.0, NULL);
    } else {
        if (rot) return refuse(why, "ISO 2631-1 gives rotational factors for seated persons only");
        if (l == RQ_LOC_SEAT) return give(w, k, why, a == RQ_AXIS_Z ? RQ_W_K : RQ_W_D, 1.0, NULL);
        if (l == RQ_LOC_HEAD) {
            if (a == RQ_AXIS_Z) return give(w, k, why, RQ_W_J, 1.0, NULL);
            return refuse(why, "under the head of a recumbent person only the vertical axis (z) is rated");
        }
        return refuse(why, "a recumbent person is rated under the pelvis (seat) or the head");
    }
    return refuse(why, "invalid location");
}

rq_status rq_iso_axis_factor(rq_posture p, rq_location l, rq_purpose pu, rq_axis a, rq_weighting *w,
                             double *k, const char **why)
{
    if (why) *why = NULL;
    *w = RQ_W_NONE;
    *k = 0.0;
    if ((int)a < 0 || a >= RQ_AXIS_COUNT || (int)p < 0 || p > RQ_POSTURE_RECUMBENT || (int)l < 0 ||
        l > RQ_LOC_HEAD)
        return refuse(why, "invalid axis, posture or location");
    int rot = a >= RQ_AXIS_RX;
    switch (pu) {
    case RQ_PURPOSE_COMFORT:
        return comfort_factor(p, l, a, w, k, why);
    case RQ_PURPOSE_HEALTH:
        /* clause 7.2.3: seat surface of a seated person, kx = ky = 1.4 */
        if (p != RQ_POSTURE_SEATED || l != RQ_LOC_SEAT)
            return refuse(why, "ISO 2631-1 health guidance (clause 7, Annex B) applies to the seat "
                               "surface of seated persons only");
        if (rot) return refuse(why, "ISO 2631-1 health guidance uses translational axes only");
        return give(w, k, why, a == RQ_AXIS_Z ? RQ_W_K : RQ_W_D, a == RQ_AXIS_Z ? 1.0 : 1.4, NULL);
    case RQ_PURPOSE_PERCEPTION:
        /* clause 8.3: supporting surface, k = 1 on the translational axes */
        if (rot || l == RQ_LOC_BACKREST || l == RQ_LOC_HEAD ||
            (l == RQ_LOC_FEET && p != RQ_POSTURE_STANDING))
            return refuse(why, "ISO 2631-1 perception (clause 8.3) uses the translational axes of the "
                               "principal supporting surface only");
        return give(w, k, why, a == RQ_AXIS_Z ? RQ_W_K : RQ_W_D, 1.0, NULL);
    case RQ_PURPOSE_SICKNESS:
        /* clause 9: Wf on the vertical axis, k = 1 */
        if (l == RQ_LOC_BACKREST || l == RQ_LOC_HEAD)
            return refuse(why, "motion sickness (clause 9) is rated at the supporting surface");
        if (a == RQ_AXIS_Z) return give(w, k, why, RQ_W_F, 1.0, NULL);
        if (rot) return give(w, k, why, RQ_W_E, 0.0,
                             "motion sickness is assessed on the vertical axis only (ISO 2631-1 clause 9)");
        return give(w, k, why, RQ_W_D, 0.0,
                    "motion sickness is assessed on the vertical axis only (ISO 2631-1 clause 9)");
    }
    return refuse(why, "invalid purpose");
}

/* ---- comfort, health, sickness ------------------------------------------ */

/* The comfort reactions of Annex C.2.3, the one table rideq has (ratings,
 * reports and the figures' bands all read it); lo < 0 means "less than
 * hi", hi < 0 "greater than lo". */
static const struct {
    double lo, hi;
    const char *label;
} cls[RQ_ISO_COMFORT_MAX] = {
    {-1, 0.315, "not uncomfortable"},  {0.315, 0.63, "a little uncomfortable"},
    {0.5, 1.0, "fairly uncomfortable"}, {0.8, 1.6, "uncomfortable"},
    {1.25, 2.5, "very uncomfortable"},  {2.0, -1, "extremely uncomfortable"},
};

int rq_iso_comfort_band(int k, double *lo, double *hi, const char **label)
{
    if (k < 0 || k >= RQ_ISO_COMFORT_MAX) return 0;
    if (lo) *lo = cls[k].lo < 0 ? 0.0 : cls[k].lo;
    if (hi) *hi = cls[k].hi < 0 ? INFINITY : cls[k].hi;
    if (label) *label = cls[k].label;
    return 1;
}

int rq_iso_comfort_classes(double a_v, const char **labels)
{
    int n = 0;
    if (!(a_v >= 0) || !isfinite(a_v)) return 0;
    for (int i = 0; i < RQ_ISO_COMFORT_MAX; i++) {
        int in;
        if (cls[i].lo < 0) in = a_v < cls[i].hi;
        else if (cls[i].hi < 0) in = a_v > cls[i].lo;
        else in = a_v >= cls[i].lo && a_v <= cls[i].hi;
        if (in) labels[n++] = cls[i].label;
    }
    return n;
}

void rq_iso_health_zone_default(rq_iso_health_zone *z)
{
    z->b1_lower = 0.43;
    z->b1_upper = 0.86;
    z->b2_lower = 8.5;
    z->b2_upper = 17.0;
    z->ref_s = 8.0 * 3600.0;
}

const char *rq_iso_health_position_name(rq_health_position p)
{
    static const char *const n[] = {"below", "within", "above"};
    return NAMEOF(n, p);
}

static rq_health_position where(double v, double lo, double hi)
{
    return v < lo ? RQ_HEALTH_BELOW : v > hi ? RQ_HEALTH_ABOVE : RQ_HEALTH_WITHIN;
}

rq_status rq_iso_health_assess(const rq_iso_health_zone *z, double a_w, double vdv, double exposure_s,
                               rq_iso_health *out)
{
    memset(out, 0, sizeof *out);
    if (!(exposure_s > 0) || !isfinite(exposure_s) || !(a_w >= 0) || !isfinite(a_w) ||
        !(vdv >= 0) || !isfinite(vdv) || !(z->b1_lower > 0) || !(z->b1_upper >= z->b1_lower) ||
        !(z->b2_lower > 0) || !(z->b2_upper >= z->b2_lower) || !(z->ref_s > 0) ||
        !isfinite(z->b1_upper) || !isfinite(z->b2_upper) || !isfinite(z->ref_s))
        return RQ_ERR_INPUT;
    /* Eq. B.1: a_w1 T1^(1/2) = a_w2 T2^(1/2) */
    double scale = sqrt(z->ref_s / exposure_s);
    out->exposure_s = exposure_s;
    out->a_w = a_w;
    out->b1_lower = z->b1_lower * scale;
    out->b1_upper = z->b1_upper * scale;
    out->b1 = where(a_w, out->b1_lower, out->b1_upper);
    /* Eq. B.2: the zone in VDV (a_w T^(1/4)) is independent of T */
    out->vdv = vdv;
    out->b2 = where(vdv, z->b2_lower, z->b2_upper);
    out->outside_range = exposure_s < 600.0 || exposure_s > 24.0 * 3600.0;
    return RQ_OK;
}

double rq_iso_sickness_percent(double msdv_z) { return RQ_ISO_KM * msdv_z; }

double rq_iso_vdv_for_exposure(double vdv, double measured_s, double exposure_s)
{
    if (!(measured_s > 0) || !(exposure_s > 0)) return 0.0;
    return vdv * pow(exposure_s / measured_s, 0.25);
}
