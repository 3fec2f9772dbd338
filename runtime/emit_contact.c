/*
 * emit_contact.c — contact points and seat transmissibility in the outputs
 * of a run (issue 16; runtime/contact.c): a seat's "contacts",
 * "a_v_total" and "seat_value" in results.json (each point with its
 * per-harmonic levels), and contacts.csv (one row
 * per configuration, seat and point: the seat surface with its SEAT value,
 * each contact point, the overall vibration total value).
 */
#include <stdio.h>

#include "contact.h"
#include "emit_band.h"
#include "emit_contact.h"
#include "emit_harmonics.h"

static const char axis_name[3] = {'x', 'y', 'z'};

static void axes_json(rq_jsonw *w, const char *key, const double v[3], const int rated[3])
{
    rq_jsonw_key(w, key);
    rq_jsonw_obj_begin(w);
    for (int a = 0; a < 3; a++) {
        if (!rated[a]) continue;
        char k[2] = {axis_name[a], 0};
        rq_jsonw_knum(w, k, v[a]);
    }
    rq_jsonw_obj_end(w);
}

void rq_emit_seat_contact_json(rq_jsonw *w, const rq_results *r, size_t c, size_t s)
{
    const rq_rt_study *st = r->st;
    const rq_conf_result *cr = &r->conf[c];
    if (!cr->sc) return; /* random and time-history loads rate no contact points (compiler/study.c) */
    const rq_seat_contact *sc = &cr->sc[s];
    rq_jsonw_key(w, "seat_value");
    if (sc->has_tx) {
        int rated[3];
        for (int a = 0; a < 3; a++) rated[a] = st->seat[s].rate_axis[a] && (a == 2 || st->seat[s].floor_out[a] >= 0);
        rq_jsonw_obj_begin(w);
        axes_json(w, "axes", sc->tx, rated);
        rq_jsonw_knum(w, "overall", sc->tx_overall);
        rq_jsonw_knum(w, "floor_a_v", sc->floor_a_v);
        rq_jsonw_obj_end(w);
    } else {
        rq_jsonw_null(w);
    }
    int any = 0;
    for (size_t i = 0; i < st->ncontacts; i++) any |= st->contact[i].seat == s;
    if (!any) return;
    rq_jsonw_key(w, "contacts");
    rq_jsonw_obj_begin(w);
    for (size_t i = 0; i < st->ncontacts; i++) {
        const rq_rt_contact *ct = &st->contact[i];
        if (ct->seat != s) continue;
        int hands = ct->point == RQ_CP_HANDS;
        rq_jsonw_key(w, rq_contact_point_name(ct->point));
        rq_jsonw_obj_begin(w);
        rq_jsonw_kstr(w, "from", ct->from == RQ_CP_FROM_OUTPUTS ? "plant" : ct->source);
        if (ct->from == RQ_CP_FROM_OUTPUTS) {
            rq_jsonw_key(w, "channels");
            rq_jsonw_obj_begin(w);
            for (int a = 0; a < 3; a++) {
                long o = st->station[ct->sta].out[a];
                if (!ct->axis[a] || o < 0) continue;
                char k[2] = {axis_name[a], 0};
                rq_jsonw_kstr(w, k, st->plant->out_name[o]);
            }
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_key(w, "factors");
        rq_jsonw_obj_begin(w);
        for (int a = 0; a < 3; a++) {
            if (!ct->axis[a]) continue;
            rq_weighting wt;
            double k;
            char ax[2] = {axis_name[a], 0};
            rq_contact_factor(st, ct->point, a, &wt, &k, NULL);
            rq_jsonw_key(w, ax);
            rq_jsonw_obj_begin(w);
            rq_jsonw_kstr(w, "weighting", rq_iso_weighting_name(wt));
            rq_jsonw_knum(w, "k", k);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_obj_end(w);
        axes_json(w, hands ? "a_hw" : "a_w", cr->contact[i].a_w, ct->axis);
        rq_jsonw_knum(w, hands ? "a_hv" : "a_v", cr->contact[i].a_v);
        /* its per-harmonic levels (unweighted, as a seat's "levels") */
        const rq_cplx *acc = cr->cacc + 3 * st->nh * i;
        rq_emit_levels_json(w, st, acc, ct->axis);
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
    rq_jsonw_knum(w, "a_v_total", sc->a_v_total);
}

void rq_write_contacts_csv(const rq_results *r, FILE *f)
{
    const rq_rt_study *st = r->st;
    fprintf(f, "configuration,seat,role,occupied,point,from,a_w_x,a_w_y,a_w_z,value,seat_x,seat_y,seat_z,"
               "seat_overall\n");
    for (size_t c = 0; c < st->nconf; c++) {
        const rq_conf_result *cr = &r->conf[c];
        if (cr->failure) continue;
        for (size_t s = 0; s < st->nseats; s++) {
            static const rq_seat_contact none; /* no contact results (random loads): no SEAT */
            const rq_seat_contact *sc = cr->sc ? &cr->sc[s] : &none;
            const char *role = st->seat[s].crew ? "crew" : "passenger";
            int occ = cr->seat[s].occupied;
            fprintf(f, "%s,%s,%s,%d,seat,surface", st->conf[c].name, st->seat[s].name, role, occ);
            for (int a = 0; a < 3; a++) rq_emit_csv_num(f, cr->seat[s].a_w[a]);
            rq_emit_csv_num(f, cr->seat[s].a_v);
            for (int a = 0; a < 3; a++) {
                if (sc->has_tx && st->seat[s].rate_axis[a] && (a == 2 || st->seat[s].floor_out[a] >= 0))
                    rq_emit_csv_num(f, sc->tx[a]);
                else
                    fputc(',', f);
            }
            if (sc->has_tx) rq_emit_csv_num(f, sc->tx_overall);
            else fputc(',', f);
            fputc('\n', f);
            int any = 0;
            for (size_t i = 0; i < st->ncontacts; i++) {
                const rq_rt_contact *ct = &st->contact[i];
                if (ct->seat != s) continue;
                any = 1;
                fprintf(f, "%s,%s,%s,%d,%s,%s", st->conf[c].name, st->seat[s].name, role, occ,
                        rq_contact_point_name(ct->point), ct->source);
                for (int a = 0; a < 3; a++) {
                    if (ct->axis[a]) rq_emit_csv_num(f, cr->contact[i].a_w[a]);
                    else fputc(',', f);
                }
                rq_emit_csv_num(f, cr->contact[i].a_v);
                fputs(",,,,\n", f);
            }
            if (!any) continue;
            fprintf(f, "%s,%s,%s,%d,total,,,,", st->conf[c].name, st->seat[s].name, role, occ);
            rq_emit_csv_num(f, sc->a_v_total);
            fputs(",,,,\n", f);
        }
    }
}
