/*
 * contact.c — every contact point of a seated occupant and the seat's
 * transmissibility (issue 16; docs/iso.md).
 *
 * Contact points (the seat map's `contacts:`): the backrest and the feet
 * with the weightings and multiplying factors of ISO 2631-1 Table 1 /
 * clause 8.2.2 (comfort, seated: backrest x Wc 0.8, y Wd 0.5, z Wd 0.4;
 * feet x, y Wk 0.25, z Wk 0.4), the hands with ISO 5349-1's Wh (Annex A,
 * the same cascade as Annex A of ISO 2631-1 with f1 = 10^0.8, f2 = 10^3.1,
 * f3 = f4 = 100/(2 pi) Hz, Q4 = 0.64) and the vibration total value
 * a_hv = (a_hwx^2 + a_hwy^2 + a_hwz^2)^(1/2) (ISO 5349-1 4.2).  Each point
 * is rated from its complex peak accelerations through
 * rq_iso_rate_harmonic (a_w exact from the sum over harmonics,
 * a_w^2 = sum_h |W(f_h) a_h|^2 / 2).  The seat's overall vibration total
 * value is the root-sum-square of the point values of the seat surface,
 * backrest and feet (ISO 2631-1 8.2.3).
 *
 * SEAT (ISO 10326-1): the seat surface's weighted r.m.s. over the floor's
 * under the same weighting, per axis and for the point vibration total
 * value; the floor is the seat's floor x and y (the plant outputs the seat
 * rates) and z at its floor port.
 */
#include <math.h>
#include <string.h>

#include "contact.h"
#include "interface.h"
#include "mem.h"

const char *rq_contact_point_name(int point)
{
    static const char *const n[RQ_CP_COUNT] = {"backrest", "feet", "hands"};
    return point >= 0 && point < RQ_CP_COUNT ? n[point] : "?";
}

rq_status rq_contact_factor(const rq_rt_study *st, int point, int a, rq_weighting *w, double *k, const char **why)
{
    if (why) *why = NULL;
    if (point == RQ_CP_HANDS) { /* ISO 5349-1: Wh on every axis, no multiplying factor */
        *w = RQ_W_H;
        *k = 1.0;
        return RQ_OK;
    }
    rq_location l = point == RQ_CP_BACKREST ? RQ_LOC_BACKREST : RQ_LOC_FEET;
    rq_status rc = rq_iso_axis_factor(st->rating.posture, l, st->rating.purpose, (rq_axis)a, w, k, why);
    if (rc == RQ_OK && *k == 0 && why && !*why) *why = "the axis is not part of this assessment";
    return rc;
}

/* a_w (k applied) per rated axis and the point value of accelerations acc
 * (3 * nh). */
static rq_status rate(const rq_rt_study *st, const rq_cplx *acc, const int axis[3], const rq_weighting w[3],
                      const double k[3], double a_w[3], double *a_v)
{
    size_t nh = st->nh, nax = 0, of[3];
    double *re = rq_malloc_array(3 * nh + 1, sizeof *re), *im = rq_malloc_array(3 * nh + 1, sizeof *im);
    double *f = rq_malloc_array(nh + 1, sizeof *f);
    rq_iso_harmonic_axis ax[3];
    rq_status rc = RQ_ERR_NOMEM;
    if (!re || !im || !f) goto done;
    for (size_t h = 0; h < nh; h++) f[h] = st->h[h].f_hz;
    for (size_t a = 0; a < 3; a++) {
        a_w[a] = 0;
        if (!axis[a] || k[a] == 0) continue;
        for (size_t h = 0; h < nh; h++) {
            re[a * nh + h] = creal(acc[a + 3 * h]);
            im[a * nh + h] = cimag(acc[a + 3 * h]);
        }
        ax[nax] = (rq_iso_harmonic_axis){w[a], k[a], re + a * nh, im + a * nh};
        of[nax++] = a;
    }
    rq_iso_harmonic_result res;
    if ((rc = rq_iso_rate_harmonic(nax, ax, nh, f, st->rating.exposure_s, 1.0, &res)) != RQ_OK) goto done;
    for (size_t i = 0; i < nax; i++) a_w[of[i]] = ax[i].k * res.axis[i].a_w;
    *a_v = res.a_v;
done:
    rq_free(re);
    rq_free(im);
    rq_free(f);
    return rc;
}

/* The floor's accelerations of seat s (3 * nh) from the seat's floor x, y
 * and the floor port's z. */
static void floor_acc(const rq_results *r, size_t c, size_t s, rq_cplx *acc)
{
    const rq_rt_study *st = r->st;
    const rq_conf_result *cr = &r->conf[c];
    for (size_t h = 0; h < st->nh; h++) {
        acc[3 * h] = cr->acc[3 * (h + s * st->nh)];
        acc[1 + 3 * h] = cr->acc[1 + 3 * (h + s * st->nh)];
        acc[2 + 3 * h] = cr->floor_z[h + s * st->nh];
    }
}

static rq_status rate_contact(const rq_results *r, size_t c, size_t i, rq_cplx *buf, rq_contact_result *out)
{
    const rq_rt_study *st = r->st;
    const rq_rt_contact *ct = &st->contact[i];
    const rq_conf_result *cr = &r->conf[c];
    const rq_cplx *acc;
    if (ct->from == RQ_CP_FROM_SURFACE) {
        acc = cr->acc + 3 * st->nh * ct->seat;
    } else if (ct->from == RQ_CP_FROM_FLOOR) {
        floor_acc(r, c, ct->seat, buf);
        acc = buf;
    } else if (!ct->has_offset) {
        acc = cr->sta + 3 * st->nh * ct->sta;
    } else {
        /* rigidly offset from the node: a = a_N + alpha x r */
        const rq_cplx *aN = cr->sta + 3 * st->nh * ct->sta, *al = cr->sta + 3 * st->nh * ct->sta_rot;
        const double *o = ct->offset;
        for (size_t h = 0; h < st->nh; h++) {
            const rq_cplx *t = al + 3 * h;
            buf[3 * h] = aN[3 * h] + (t[1] * o[2] - t[2] * o[1]);
            buf[3 * h + 1] = aN[3 * h + 1] + (t[2] * o[0] - t[0] * o[2]);
            buf[3 * h + 2] = aN[3 * h + 2] + (t[0] * o[1] - t[1] * o[0]);
        }
        acc = buf;
    }
    rq_weighting w[3];
    double k[3];
    rq_cplx *keep = cr->cacc + 3 * st->nh * i;
    for (size_t j = 0; j < 3 * st->nh; j++) keep[j] = ct->axis[j % 3] ? acc[j] : 0;
    for (int a = 0; a < 3; a++)
        if (rq_contact_factor(st, ct->point, a, &w[a], &k[a], NULL) != RQ_OK) k[a] = 0;
    return rate(st, acc, ct->axis, w, k, out->a_w, &out->a_v);
}

/* SEAT of seat s: the seat surface's factors on the floor's accelerations. */
static rq_status rate_tx(const rq_results *r, size_t c, size_t s, rq_cplx *buf, rq_seat_contact *sc)
{
    const rq_rt_study *st = r->st;
    const rq_rt_seat *seat = &st->seat[s];
    const rq_seat_result *sr = &r->conf[c].seat[s];
    rq_weighting w[3];
    double k[3], a_w[3];
    int axis[3];
    sc->has_tx = seat->empty.at.nports == 1 && (!seat->has_occupant || seat->occupied.at.nports == 1);
    for (int a = 0; a < 3; a++) {
        sc->tx[a] = 0;
        axis[a] = seat->rate_axis[a] && (a == 2 || seat->floor_out[a] >= 0);
        if (rq_iso_axis_factor(st->rating.posture, st->rating.location, st->rating.purpose, (rq_axis)a, &w[a], &k[a],
                               NULL) != RQ_OK)
            k[a] = 0;
    }
    if (!sc->has_tx) return RQ_OK;
    floor_acc(r, c, s, buf);
    rq_status rc = rate(st, buf, axis, w, k, a_w, &sc->floor_a_v);
    if (rc != RQ_OK) return rc;
    for (int a = 0; a < 3; a++) sc->tx[a] = axis[a] && a_w[a] > 0 ? sr->a_w[a] / a_w[a] : 0;
    sc->tx_overall = sc->floor_a_v > 0 ? sr->a_v / sc->floor_a_v : 0;
    return RQ_OK;
}

rq_status rq_contact_rate(const rq_results *r, size_t c)
{
    const rq_rt_study *st = r->st;
    rq_conf_result *cr = &r->conf[c];
    rq_cplx *buf = rq_malloc_array(3 * st->nh + 1, sizeof *buf);
    rq_status rc = RQ_ERR_NOMEM;
    if (!buf) return rc;
    rc = RQ_OK;
    for (size_t s = 0; s < st->nseats && rc == RQ_OK; s++) {
        cr->sc[s].a_v_total = cr->seat[s].a_v * cr->seat[s].a_v;
        rc = rate_tx(r, c, s, buf, &cr->sc[s]);
    }
    for (size_t i = 0; i < st->ncontacts && rc == RQ_OK; i++) {
        rc = rate_contact(r, c, i, buf, &cr->contact[i]);
        const rq_rt_contact *ct = &st->contact[i];
        if (rc == RQ_OK && ct->point != RQ_CP_HANDS) cr->sc[ct->seat].a_v_total += cr->contact[i].a_v * cr->contact[i].a_v;
    }
    for (size_t s = 0; s < st->nseats; s++) cr->sc[s].a_v_total = sqrt(cr->sc[s].a_v_total);
    rq_free(buf);
    return rc;
}

double rq_contact_pi_value(const rq_results *r, size_t c, size_t s)
{
    const rq_rt_study *st = r->st;
    const rq_conf_result *cr = &r->conf[c];
    if (st->pi_point == RQ_PI_SEAT) return cr->seat[s].a_v;
    if (st->pi_point == RQ_PI_TOTAL) return cr->sc[s].a_v_total;
    /* one contact point: the seat's (the compiler checked every seat has one) */
    for (size_t i = 0; i < st->ncontacts; i++)
        if (st->contact[i].seat == s && st->contact[i].point == st->pi_point - RQ_PI_BACKREST) return cr->contact[i].a_v;
    return 0;
}

rq_status rq_seat_tx(const rq_rt_seatnet *sn, double f_hz, rq_cplx *T)
{
    const rq_network *net = sn->at.net;
    double omega = 2 * M_PI * f_hz;
    size_t np = sn->at.nports, ny = rq_network_output_count(net);
    rq_cplx *u = rq_malloc_array(np + 1, sizeof *u), *y = rq_malloc_array(ny + 1, sizeof *y);
    rq_status rc = RQ_ERR_NOMEM;
    if (u && y) {
        for (size_t k = 0; k < np; k++) u[k] = 1;
        rc = rq_network_response(net, 0.0, omega, (const double *)u, NULL, (double *)y);
        /* the acceleration y (j omega)^(2 - order) over the floor's (j omega)^2 */
        if (rc == RQ_OK) *T = y[sn->rate_out] / rq_jw_pow(omega, sn->rate_order);
    }
    rq_free(u);
    rq_free(y);
    return rc;
}
