/*
 * compose.c — build a seat's network for one occupancy state.
 *
 * A seat network (examples/seats/) has its floor port, which the plant
 * drives, and may have a seat-surface port where an occupant sits.  For an
 * empty seat the surface carries nothing: its DOFs become internal (free).
 * For an occupied seat the occupant network's port DOF is merged with the
 * seat's surface DOF (same component), the occupant's other DOFs are added
 * under the prefix "occupant.", and M, C, K are summed block-wise — the
 * monolithic assembly of seat + occupant, so the result is exact (paper
 * §3.3, §4.2: the seat frame always stays, the body is added when occupied).
 * Either way an output "rating" (acceleration of the rating node in z) is
 * added, and the declared outputs of both are kept.
 */
#include <stdio.h>
#include <string.h>

#include "front.h"
#include "mem.h"
#include "net.h"
#include "studyc.h"

rq_status rq_net_seat(rq_session *s, const rq_network *seat, const char *floor_node, const rq_network *occ,
                      const char *occ_port, const char *surface_node, const char *rate_node, rq_span span,
                      rq_span rate_span, rq_network **out)
{
    *out = NULL;
    const double *Ms, *Cs, *Ks, *Mo = NULL, *Co = NULL, *Ko = NULL;
    size_t ns = rq_net_matrices(seat, &Ms, &Cs, &Ks), no = occ ? rq_net_matrices(occ, &Mo, &Co, &Ko) : 0;
    /* occupant DOF k -> combined DOF map[k] */
    size_t *map = rq_malloc_array(no + 1, sizeof *map);
    size_t n = ns, nout_max = 1 + rq_network_output_count(seat) + (occ ? rq_network_output_count(occ) : 0);
    rq_status rc = RQ_ERR_INPUT;
    double *M = NULL, *C = NULL, *K = NULL;
    const char **dnode = NULL, **dcomp = NULL;
    unsigned char *port = NULL;
    rq_net_outspec *outs = rq_malloc_array(nout_max, sizeof *outs);
    if (!map || !outs) {
        rc = RQ_ERR_NOMEM;
        goto done;
    }
    if (occ && rq_network_find_port(occ, occ_port) < 0) {
        rq_diag *d = rq_error(s, span, "occupant-port", "occupant network '%s' has no port '%s'", rq_network_name(occ),
                              occ_port);
        const char *cands[16];
        char list[400];
        size_t nc = 0, len = 0;
        list[0] = '\0';
        for (size_t q = 0; q < rq_network_port_count(occ) && nc < 16; q++) {
            cands[nc++] = rq_network_port_label(occ, q);
            if (len < sizeof list)
                len += (size_t)snprintf(list + len, sizeof list - len, "%s'%s'", nc > 1 ? ", " : "", cands[nc - 1]);
        }
        if (rq_suggest(occ_port, cands, nc)) rq_diag_suggest(s, d, occ_port, cands, nc);
        else if (nc) rq_diag_note(s, d, "its port%s: %s", nc > 1 ? "s" : "", list);
        goto done;
    }
    for (size_t k = 0; k < no; k++) {
        long p = -1;
        for (size_t q = 0; q < rq_network_port_count(occ); q++)
            if (rq_network_port_dof(occ, q) == k) p = (long)q;
        if (p >= 0) {
            if (strcmp(rq_network_port_node(occ, (size_t)p), occ_port) != 0) {
                rq_error(s, span, "occupant-port",
                         "occupant network '%s' has a second port '%s': an occupant touches the seat at its one "
                         "port ('%s')",
                         rq_network_name(occ), rq_network_port_label(occ, (size_t)p), occ_port);
                goto done;
            }
            long d = rq_network_find_dof(seat, surface_node, rq_network_dof_comp(occ, k));
            if (d < 0) {
                rq_error(s, span, "occupant-port", "seat network '%s' has no DOF %s at node '%s' for the occupant",
                         rq_network_name(seat), rq_network_dof_comp(occ, k), surface_node);
                goto done;
            }
            map[k] = (size_t)d;
        } else {
            map[k] = n++;
        }
    }
    M = rq_calloc(n * n + 1, sizeof *M);
    C = rq_calloc(n * n + 1, sizeof *C);
    K = rq_calloc(n * n + 1, sizeof *K);
    dnode = rq_calloc(n + 1, sizeof *dnode);
    dcomp = rq_calloc(n + 1, sizeof *dcomp);
    port = rq_calloc(n + 1, 1);
    if (!M || !C || !K || !dnode || !dcomp || !port) {
        rc = RQ_ERR_NOMEM;
        goto done;
    }
    for (size_t j = 0; j < ns; j++) {
        for (size_t i = 0; i < ns; i++) {
            M[i + j * n] = Ms[i + j * ns];
            C[i + j * n] = Cs[i + j * ns];
            K[i + j * n] = Ks[i + j * ns];
        }
        dnode[j] = rq_network_dof_node(seat, j);
        dcomp[j] = rq_network_dof_comp(seat, j);
    }
    for (size_t q = 0; q < rq_network_port_count(seat); q++) {
        size_t d = rq_network_port_dof(seat, q);
        if (!strcmp(rq_network_port_node(seat, q), floor_node)) port[d] = 1;
        else if (!surface_node || strcmp(rq_network_port_node(seat, q), surface_node) != 0) {
            rq_error(s, span, "seat-port", "seat network '%s' has port '%s' that is neither its floor nor its surface",
                     rq_network_name(seat), rq_network_port_label(seat, q));
            goto done;
        }
    }
    int has_floor = 0;
    for (size_t j = 0; j < n; j++) has_floor |= port[j];
    if (!has_floor) {
        rq_error(s, span, "seat-port", "seat network '%s' has no port '%s' for the floor", rq_network_name(seat), floor_node);
        goto done;
    }
    for (size_t b = 0; b < no; b++) {
        for (size_t a = 0; a < no; a++) {
            M[map[a] + map[b] * n] += Mo[a + b * no];
            C[map[a] + map[b] * n] += Co[a + b * no];
            K[map[a] + map[b] * n] += Ko[a + b * no];
        }
        if (map[b] >= ns) {
            dnode[map[b]] = rq_sprintf(s, "occupant.%s", rq_network_dof_node(occ, b));
            dcomp[map[b]] = rq_network_dof_comp(occ, b);
            if (!dnode[map[b]]) {
                rc = RQ_ERR_NOMEM;
                goto done;
            }
        }
    }
    /* outputs: rating first, then the seat's and the occupant's declared ones */
    size_t nout = 0;
    long rd = rq_network_find_dof(seat, rate_node, "z");
    if (rd < 0) {
        rq_diag *d = rq_error(s, rate_span, "rating-node", "seat network '%s' has no node '%s' moving in z to rate",
                              rq_network_name(seat), rate_node);
        const char *cands[64];
        char list[400];
        size_t nc = 0, len = 0;
        list[0] = '\0';
        for (size_t j = 0; j < ns && nc < 64; j++)
            if (!strcmp(rq_network_dof_comp(seat, j), "z")) {
                cands[nc++] = rq_network_dof_node(seat, j);
                if (len < sizeof list)
                    len += (size_t)snprintf(list + len, sizeof list - len, "%s'%s'", nc > 1 ? ", " : "", cands[nc - 1]);
            }
        if (rq_suggest(rate_node, cands, nc)) rq_diag_suggest(s, d, rate_node, cands, nc);
        else if (nc) rq_diag_note(s, d, "its nodes moving in z: %s", list);
        goto done;
    }
    outs[nout++] = (rq_net_outspec){"rating", RQ_Q_ACC, (size_t)rd};
    const rq_network *nets[2] = {seat, occ};
    for (int w = 0; w < 2; w++) {
        const rq_network *net = nets[w];
        if (!net) continue;
        for (size_t o = 0; o < rq_network_output_count(net); o++) {
            rq_net_quantity q = rq_network_output_quantity(net, o);
            if (q == RQ_NET_FORCE) continue; /* port forces are regenerated */
            size_t d = rq_network_output_dof(net, o);
            const char *nm = w == 0 ? rq_network_output_name(net, o)
                                    : rq_sprintf(s, "occupant.%s", rq_network_output_name(net, o));
            if (!nm) {
                rc = RQ_ERR_NOMEM;
                goto done;
            }
            outs[nout++] = (rq_net_outspec){nm, (rq_quantity)q, w == 0 ? d : map[d]};
        }
    }
    rq_net_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.name = occ ? rq_sprintf(s, "%s+%s", rq_network_name(seat), rq_network_name(occ)) : rq_network_name(seat);
    spec.n = n;
    spec.M = M;
    spec.C = C;
    spec.K = K;
    spec.port = port;
    spec.dof_node = dnode;
    spec.dof_comp = dcomp;
    spec.label_comp = rq_network_is_3d(seat);
    spec.nout = nout;
    spec.out = outs;
    rq_lower_fail fail;
    rc = rq_net_build(&spec, out, &fail);
    if (rc == RQ_ERR_INPUT || rc == RQ_ERR_NUMERIC) {
        rq_error(s, span, "seat-network", "the seat network '%s'%s%s cannot be compiled (%s)", rq_network_name(seat),
                 occ ? " with occupant " : "", occ ? rq_network_name(occ) : "",
                 fail.why == RQ_LOWER_UNHELD ? "a massless part is held by nothing" : "singular dynamics");
        rc = RQ_ERR_INPUT;
    }
done:
    if (rc == RQ_ERR_NOMEM) s->oom = 1; /* the callers report it from the session */
    rq_free(map);
    rq_free(outs);
    rq_free(M);
    rq_free(C);
    rq_free(K);
    rq_free(dnode);
    rq_free(dcomp);
    rq_free(port);
    return rc;
}
