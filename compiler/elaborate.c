/*
 * elaborate.c — a `kind: network` document -> DOF graph -> assembled M, C, K
 * (docs/networks.md).
 *
 * Phases, each run only when the previous ones reported no error:
 *   nodes and ports   declarations, positions, masses, port DOFs
 *   elements          node references, values (positive, finite), DOF
 *                     selection (1-D axis, DOF lists, axial, beam, rotating
 *                     frame), the rotating-frame isotropy check
 *   structure         floating parts (before assembly, which is dense)
 *   assembly          DOF numbering (ports first, then nodes in declaration
 *                     order, then hidden element nodes), stamping
 *   outputs           DOFs no element acts on, outputs
 *   lowering          lower.c; a singular internal system is reported at the
 *                     nodes it involves
 * Everything temporary lives in the session arena.  The rotating-frame
 * mapping: in a frame rotating at Omega about e3 (in-plane axes p, q) an
 * isotropic spring k is the fixed-frame spring k I; a rotating damper c
 * seen from the fixed frame gives the damping c I and the circulatory
 * stiffness c Omega [[0, 1], [-1, 0]] (derivation in docs/networks.md).
 * Anisotropic stiffness or damping would make the fixed-frame model
 * time-periodic and is rejected.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "front.h"
#include "net.h"

#define GROUND (-1)

typedef enum { E_SPRING, E_DAMPER, E_INERTER, E_KELVIN, E_MAXWELL, E_AXIAL, E_BEAM, E_NTYPES } etype;
static const char *const etype_names[E_NTYPES] = {"spring", "damper", "inerter", "kelvin",
                                                   "maxwell", "axial", "beam"};

typedef struct nnode {
    const char *name;
    rq_span span;          /* declaration: key under nodes:, or the port item */
    int declared;
    int is_port;
    unsigned port_mask;    /* explicit port DOFs (bit per component), 0: implicit */
    const rq_node *port_dofs;
    int fixed;
    int has_at;
    double at[3];
    double mass, inertia[3];
    int used;              /* an element refers to it */
    long dof[RQ_DOF_NCOMP];
    size_t uf;
} nnode;

typedef struct nelem {
    etype type;
    const rq_node *map;
    const char *label;     /* name: or "spring element 3" */
    int a, b;              /* node indices or GROUND */
    double k, c, bb;
    int has_k, has_c, has_b;
    unsigned mask;         /* DOFs of 1-DOF kinds (bit per component) */
    int axial;
    int rotating, about;
    double omega;
    rq_beam_props bp;
    int has_orient;
    double orient[3];
    long hidden0;          /* first hidden DOF (Maxwell), -1 none */
} nelem;

typedef struct elab {
    rq_session *s;
    const rq_doc *doc;
    rq_scope *sc;
    int is3d;
    int axis; /* component index of the network axis; -1 in 3-D without one */
    nnode *nodes;
    size_t nn;
    const char **node_name; /* nodes[i].name, for the name table */
    size_t *node_slot;      /* name table of the nodes (see name_slot) */
    size_t node_mask;
    size_t *ports; /* node indices in `ports:` order */
    size_t np;
    nelem *el;
    size_t ne;
    int anchored;  /* some element reaches ground or a fixed node */
    /* assembly over n DOFs */
    size_t n;
    double *M, *C, *K;
    unsigned char *touched, *port, *hidden;
    const char **dof_node, **dof_comp;
    rq_span *dof_span;
} elab;

static int nerr(const elab *e) { return rq_session_error_count(e->s) || e->s->oom; }

/* ---- values ---------------------------------------------------------------- */

/* Evaluate v and require a finite value > 0 (errors at v). */
static int positive(elab *e, const rq_node *v, const char *what, double *out)
{
    double x;
    if (rq_eval(e->s, e->sc, v, &x) != 0) return -1;
    if (!(x > 0.0)) {
        rq_diag *d = rq_error(e->s, v->span, "not-positive", "%s must be positive, got %g", what, x);
        if (x == 0.0 && v->type == RQ_STR) rq_diag_note(e->s, d, "'%s' evaluates to 0", v->text);
        if (x == 0.0 && (!strcmp(what, "mass") || !strcmp(what, "inertia")))
            rq_diag_note(e->s, d, "leave '%s' out for a massless node", what);
        else if (x == 0.0)
            rq_diag_note(e->s, d, "to leave an element out, delete it");
        return -1;
    }
    *out = x;
    return 0;
}

static int finite_val(elab *e, const rq_node *v, double *out) { return rq_eval(e->s, e->sc, v, out); }

static int vec3(elab *e, const rq_node *v, double out[3])
{
    int bad = 0;
    for (size_t i = 0; i < 3 && i < v->n; i++) bad |= finite_val(e, v->items[i], &out[i]) != 0;
    return bad ? -1 : 0;
}

/* ---- nodes and ports --------------------------------------------------------- */

/* FNV-1a; node and element names are looked up by hash so that a network
 * of many nodes and elements elaborates in linear time. */
static size_t name_hash(const char *t)
{
    uint64_t h = 14695981039346656037u;
    for (; *t; t++) h = (h ^ (unsigned char)*t) * 1099511628211u;
    return (size_t)h;
}

/* Open addressing over a table of mask + 1 slots holding indices + 1 into
 * names (0: empty): the slot of name, or the empty slot where it belongs. */
static size_t name_slot(const size_t *slot, size_t mask, const char *const *names, const char *name)
{
    size_t h = name_hash(name) & mask;
    while (slot[h] && strcmp(names[slot[h] - 1], name) != 0) h = (h + 1) & mask;
    return h;
}

static long find_node(const elab *e, const char *name)
{
    if (!e->node_slot) return -1;
    size_t h = name_slot(e->node_slot, e->node_mask, e->node_name, name);
    return e->node_slot[h] ? (long)(e->node_slot[h] - 1) : -1;
}

/* Append a node of a new name; returns its index. */
static size_t add_node(elab *e, const char *name, rq_span span)
{
    nnode *nd = &e->nodes[e->nn];
    nd->name = name;
    nd->span = span;
    e->node_name[e->nn] = name;
    e->node_slot[name_slot(e->node_slot, e->node_mask, e->node_name, name)] = e->nn + 1;
    return e->nn++;
}

static unsigned dof_mask_of(const rq_node *list)
{
    unsigned m = 0;
    for (size_t i = 0; list && i < list->n; i++) {
        int c = rq_dof_comp_index(list->items[i]->text);
        if (c >= 0) m |= 1u << c;
    }
    return m;
}

static int is_rotation(int comp) { return comp >= RQ_DOF_RX; }

static void read_node(elab *e, nnode *nd, const rq_node *props)
{
    if (!props || props->type != RQ_MAP) return;
    const rq_node *v;
    if ((v = rq_map_get(props, "mass"))) {
        if (!e->is3d && is_rotation(e->axis)) {
            rq_diag *d = rq_error(e->s, v->span, "mass-on-rotation",
                                  "the network axis '%s' is a rotation: give this node an 'inertia', not a 'mass'",
                                  rq_dof_comp_names[e->axis]);
            (void)d;
        } else {
            positive(e, v, "mass", &nd->mass);
        }
    }
    if ((v = rq_map_get(props, "inertia"))) {
        if (!e->is3d && !is_rotation(e->axis)) {
            rq_diag *d = rq_error(e->s, v->span, "inertia-1d",
                                  "a node's 'inertia' needs 'space: 3d' or a rotational network axis");
            rq_diag_note(e->s, d, "this network's DOF is the translation '%s'", rq_dof_comp_names[e->axis]);
        } else if (v->type == RQ_SEQ) {
            if (!e->is3d) {
                rq_error(e->s, v->span, "inertia-1d", "a 1-D network's node has one inertia, not three");
            } else {
                for (size_t i = 0; i < 3 && i < v->n; i++)
                    positive(e, v->items[i], "inertia", &nd->inertia[i]);
            }
        } else {
            double J;
            if (positive(e, v, "inertia", &J) == 0) nd->inertia[0] = nd->inertia[1] = nd->inertia[2] = J;
        }
    }
    if ((v = rq_map_get(props, "at")) && v->type == RQ_SEQ && vec3(e, v, nd->at) == 0) nd->has_at = 1;
    if ((v = rq_map_get(props, "fixed")) && v->type == RQ_BOOL) nd->fixed = v->boolean;
    if (nd->fixed && (nd->mass > 0 || nd->inertia[0] > 0 || nd->inertia[1] > 0 || nd->inertia[2] > 0))
        rq_warning(e->s, nd->span, "fixed-mass", "node '%s' is fixed: its mass has no effect", nd->name);
}

static void read_nodes_ports(elab *e)
{
    const rq_node *root = e->doc->root;
    const rq_node *nodes = rq_map_get(root, "nodes"), *ports = rq_map_get(root, "ports");
    size_t cap = (nodes && nodes->type == RQ_MAP ? nodes->n : 0) +
                 (ports && ports->type == RQ_SEQ ? ports->n : 0) + 1;
    e->nodes = rq_salloc(e->s, cap * sizeof *e->nodes);
    e->ports = rq_salloc(e->s, cap * sizeof *e->ports);
    size_t tab = 16;
    while (tab < 2 * cap) tab *= 2;
    e->node_name = rq_salloc(e->s, cap * sizeof *e->node_name);
    e->node_slot = rq_salloc(e->s, tab * sizeof *e->node_slot);
    e->node_mask = tab - 1;
    if (!e->nodes || !e->ports || !e->node_name || !e->node_slot) return;
    if (nodes && nodes->type == RQ_MAP) {
        for (size_t i = 0; i < nodes->n; i++) {
            const rq_pair *p = &nodes->pairs[i];
            if (strcmp(p->key->text, "ground") == 0) {
                rq_diag *d = rq_error(e->s, p->key->span, "ground-declared",
                                      "'ground' is the fixed frame and cannot be declared");
                rq_diag_note(e->s, d, "for another fixed point give a node 'at:' and 'fixed: true'");
                continue;
            }
            nnode *nd = &e->nodes[add_node(e, p->key->text, p->key->span)];
            nd->declared = 1;
            read_node(e, nd, p->val);
        }
    }
    if (ports && ports->type == RQ_SEQ) {
        for (size_t i = 0; i < ports->n; i++) {
            const rq_node *it = ports->items[i];
            const rq_node *nm = it->type == RQ_MAP ? rq_map_get(it, "node") : it;
            if (!nm || nm->type != RQ_STR) continue;
            if (strcmp(nm->text, "ground") == 0) {
                rq_error(e->s, nm->span, "ground-port", "'ground' cannot be a port: it does not move");
                continue;
            }
            long k = find_node(e, nm->text);
            if (k < 0) k = (long)add_node(e, nm->text, nm->span);
            nnode *nd = &e->nodes[k];
            if (nd->is_port) {
                rq_diag *d = rq_error(e->s, nm->span, "duplicate-port", "port '%s' is listed twice", nd->name);
                for (size_t j = 0; d && j < i; j++) {
                    const rq_node *o = ports->items[j];
                    const rq_node *on = o->type == RQ_MAP ? rq_map_get(o, "node") : o;
                    if (on && on->type == RQ_STR && strcmp(on->text, nd->name) == 0) {
                        rq_diag_context(e->s, d, on->span, "first listed here");
                        break;
                    }
                }
                continue;
            }
            if (nd->fixed) {
                rq_error(e->s, nm->span, "fixed-port",
                         "port '%s' is declared 'fixed': a port's motion is prescribed by the host", nd->name);
                continue;
            }
            nd->is_port = 1;
            e->ports[e->np++] = (size_t)k;
            const rq_node *dofs = it->type == RQ_MAP ? rq_map_get(it, "dofs") : NULL;
            if (dofs) {
                nd->port_dofs = dofs;
                nd->port_mask = dof_mask_of(dofs);
                if (!e->is3d && nd->port_mask != 1u << e->axis) {
                    rq_diag *d = rq_error(e->s, dofs->span, "port-dofs-1d",
                                          "a port of a 1-D network has the one DOF '%s'",
                                          rq_dof_comp_names[e->axis]);
                    rq_diag_note(e->s, d, "remove 'dofs', or use 'space: 3d'");
                }
            }
        }
    }
}

/* ---- elements -------------------------------------------------------------------- */

static int resolve_end(elab *e, const rq_node *n, int *out)
{
    if (strcmp(n->text, "ground") == 0) {
        *out = GROUND;
        return 0;
    }
    long k = find_node(e, n->text);
    if (k >= 0) {
        *out = (int)k;
        return 0;
    }
    rq_diag *d = rq_error(e->s, n->span, "undeclared-node", "node '%s' is not declared", n->text);
    if (!d) return -1; /* past the error cap: no suggestions to compute */
    const char **cands = rq_salloc(e->s, (e->nn + 1) * sizeof *cands);
    if (cands) {
        for (size_t i = 0; i < e->nn; i++) cands[i] = e->nodes[i].name;
        cands[e->nn] = "ground";
        const char *best = rq_suggest(n->text, cands, e->nn + 1);
        if (best) rq_diag_note(e->s, d, "did you mean '%s'?", best);
        else rq_diag_note(e->s, d, "declare it under 'nodes:', list it in 'ports:', or use 'ground'");
    }
    return -1;
}

static int end_is_fixed(const elab *e, int a) { return a == GROUND || e->nodes[a].fixed; }

/* Position of an element end; -1 (error reported) when it has none. */
static int end_position(elab *e, const nelem *el, int a, const rq_node *name, double out[3])
{
    if (a == GROUND) {
        rq_diag *d = rq_error(e->s, name->span, "ground-position",
                              "'ground' has no position, which %s %s element needs",
                              el->type == E_AXIAL || el->axial ? "an" : "a",
                              el->type == E_BEAM ? "beam" : "axial");
        rq_diag_note(e->s, d, "declare a node with 'at: [x, y, z]' and 'fixed: true' instead");
        return -1;
    }
    const nnode *nd = &e->nodes[a];
    if (!nd->has_at) {
        rq_diag *d = rq_error(e->s, name->span, "no-position",
                              "node '%s' has no position ('at:'), which %s %s element needs", nd->name,
                              el->type == E_BEAM ? "a" : "an", el->type == E_BEAM ? "beam" : "axial");
        rq_diag_context(e->s, d, nd->span, "node '%s' declared here", nd->name);
        return -1;
    }
    memcpy(out, nd->at, sizeof nd->at);
    return 0;
}

/* k or c: a value, or [x, y] values (rotating frame only; must be equal). */
static int value_or_pair(elab *e, nelem *el, const rq_node *v, const char *key, const char *what,
                         double *out)
{
    if (v->type != RQ_SEQ) return positive(e, v, what, out);
    if (v->n != 2) return -1;
    double x, y;
    if (positive(e, v->items[0], what, &x) || positive(e, v->items[1], what, &y)) return -1;
    if (!el->rotating) {
        rq_diag *d = rq_error(e->s, v->span, "pair-not-rotating",
                              "two values of '%s' are only meaningful in a rotating frame", key);
        rq_diag_note(e->s, d, "for one value per DOF use separate elements, each with its 'axis:'");
        return -1;
    }
    if (fabs(x - y) > 1e-12 * fmax(fabs(x), fabs(y))) {
        rq_diag *d = rq_error(e->s, v->span, "anisotropic-rotating",
                              "anisotropic %s in a rotating frame (%s_x = %g, %s_y = %g) makes the fixed-frame "
                              "model time-periodic",
                              what, key, x, key, y);
        rq_diag_note(e->s, d, "rideq compiles time-invariant models: give equal values, or model the element "
                              "in the fixed frame");
        return -1;
    }
    *out = x;
    return 0;
}

static void read_element(elab *e, nelem *el, const rq_node *m, size_t index)
{
    el->map = m;
    el->hidden0 = -1;
    el->type = E_NTYPES;
    for (int t = 0; t < E_NTYPES; t++)
        if (rq_map_get(m, etype_names[t])) {
            el->type = (etype)t;
            break;
        }
    if (el->type == E_NTYPES) return; /* the schema reported it */
    const rq_node *nm = rq_map_get(m, "name");
    el->label = nm ? rq_sprintf(e->s, "element '%s'", nm->text)
                   : rq_sprintf(e->s, "%s element %zu", etype_names[el->type], index + 1);
    const rq_node *ends = rq_map_get(m, etype_names[el->type]);
    if (!ends || ends->type != RQ_SEQ || ends->n != 2) return;
    int bad = resolve_end(e, ends->items[0], &el->a);
    bad |= resolve_end(e, ends->items[1], &el->b);
    if (bad) return;
    if (el->a == el->b && el->a != GROUND) {
        rq_error(e->s, ends->span, "self-element", "element connects node '%s' to itself",
                 e->nodes[el->a].name);
        return;
    }
    if (end_is_fixed(e, el->a) && end_is_fixed(e, el->b)) {
        rq_error(e->s, ends->span, "fixed-element", "both ends of this element are fixed: it does nothing");
        return;
    }
    if (el->a != GROUND) e->nodes[el->a].used = 1;
    if (el->b != GROUND) e->nodes[el->b].used = 1;
    if (end_is_fixed(e, el->a) || end_is_fixed(e, el->b)) e->anchored = 1;

    /* frame first: it decides what a pair of values means */
    const rq_node *frame = rq_map_get(m, "frame"), *axis = rq_map_get(m, "axis"), *v;
    if (frame) {
        if (!e->is3d) {
            rq_diag *d = rq_error(e->s, frame->span, "frame-1d", "a rotating frame needs 'space: 3d'");
            rq_diag_note(e->s, d, "the element acts in the plane normal to the rotation axis");
            return;
        }
        if (axis) {
            rq_error(e->s, axis->span, "frame-axis",
                     "a rotating-frame element acts in the plane normal to 'about'; remove 'axis'");
            return;
        }
        const rq_node *about = rq_map_get(frame, "about");
        el->about = about ? rq_dof_comp_index(about->text) : RQ_DOF_Z;
        el->rotating = 1;
        if (finite_val(e, rq_map_get(frame, "rotating"), &el->omega) != 0) return;
        el->mask = 0x7u & ~(1u << el->about);
    }
    switch (el->type) {
    case E_SPRING:
        el->has_k = value_or_pair(e, el, rq_map_get(m, "k"), "k", "stiffness", &el->k) == 0;
        break;
    case E_DAMPER:
        el->has_c = value_or_pair(e, el, rq_map_get(m, "c"), "c", "damping", &el->c) == 0;
        break;
    case E_INERTER: el->has_b = positive(e, rq_map_get(m, "b"), "inertance", &el->bb) == 0; break;
    case E_KELVIN:
        el->has_k = value_or_pair(e, el, rq_map_get(m, "k"), "k", "stiffness", &el->k) == 0;
        el->has_c = value_or_pair(e, el, rq_map_get(m, "c"), "c", "damping", &el->c) == 0;
        break;
    case E_MAXWELL:
        el->has_k = positive(e, rq_map_get(m, "k"), "stiffness", &el->k) == 0;
        el->has_c = positive(e, rq_map_get(m, "c"), "damping", &el->c) == 0;
        break;
    case E_AXIAL:
        if ((v = rq_map_get(m, "k"))) el->has_k = positive(e, v, "stiffness", &el->k) == 0;
        if ((v = rq_map_get(m, "c"))) el->has_c = positive(e, v, "damping", &el->c) == 0;
        if ((v = rq_map_get(m, "b"))) el->has_b = positive(e, v, "inertance", &el->bb) == 0;
        break;
    case E_BEAM:
        positive(e, rq_map_get(m, "EA"), "EA", &el->bp.EA);
        positive(e, rq_map_get(m, "EIy"), "EIy", &el->bp.EIy);
        positive(e, rq_map_get(m, "EIz"), "EIz", &el->bp.EIz);
        positive(e, rq_map_get(m, "GJ"), "GJ", &el->bp.GJ);
        if ((v = rq_map_get(m, "mass_per_length")))
            positive(e, v, "mass per length", &el->bp.mass_per_length);
        if ((v = rq_map_get(m, "polar_inertia"))) positive(e, v, "polar inertia", &el->bp.polar_inertia);
        if ((v = rq_map_get(m, "orient")) && v->type == RQ_SEQ && vec3(e, v, el->orient) == 0)
            el->has_orient = 1;
        break;
    case E_NTYPES: break;
    }
    if (frame && el->type != E_SPRING && el->type != E_DAMPER && el->type != E_KELVIN) {
        rq_diag *d = rq_error(e->s, frame->span, "frame-kind",
                              "a rotating frame is supported for spring, damper and kelvin elements, not %s",
                              etype_names[el->type]);
        rq_diag_note(e->s, d, "an inerter or Maxwell element in a rotating frame adds gyroscopic terms rideq does "
                              "not model");
        return;
    }
    if (el->type == E_BEAM || el->type == E_AXIAL) el->axial = el->type == E_AXIAL;
    if (!e->is3d) {
        if (el->type == E_BEAM || el->type == E_AXIAL) {
            rq_diag *d = rq_error(e->s, ends->span, "needs-3d", "%s elements need 'space: 3d'",
                                  etype_names[el->type]);
            rq_diag_note(e->s, d, "a 1-D network has one DOF per node, along its 'axis'");
            return;
        }
        if (axis) {
            int c = axis->type == RQ_STR ? rq_dof_comp_index(axis->text) : -1;
            if (axis->type == RQ_STR && strcmp(axis->text, "axial") == 0) {
                rq_error(e->s, axis->span, "needs-3d", "'axis: axial' needs 'space: 3d'");
                return;
            }
            if (c != e->axis || axis->type != RQ_STR) {
                rq_error(e->s, axis->span, "axis-1d",
                         "in a 1-D network every element acts along the network axis '%s'",
                         rq_dof_comp_names[e->axis]);
                return;
            }
        }
        el->mask = 1u << e->axis;
    } else if (!el->rotating && el->type != E_BEAM && el->type != E_AXIAL) {
        if (axis && axis->type == RQ_STR && strcmp(axis->text, "axial") == 0) el->axial = 1;
        else if (axis && axis->type == RQ_STR) el->mask = 1u << rq_dof_comp_index(axis->text);
        else if (axis && axis->type == RQ_SEQ) el->mask = dof_mask_of(axis);
        else if (e->axis >= 0) el->mask = 1u << e->axis;
        else {
            rq_diag *d = rq_error(e->s, ends->span, "no-axis",
                                  "which DOFs does this element act on? give it 'axis:'");
            rq_diag_note(e->s, d, "a DOF (x, y, z, rx, ry, rz), a list of DOFs, 'axial' (along the line "
                                  "between its nodes), or a network-wide 'axis:'");
            return;
        }
    }
    if (el->axial || el->type == E_BEAM) {
        double xa[3], xb[3];
        if (end_position(e, el, el->a, ends->items[0], xa) || end_position(e, el, el->b, ends->items[1], xb))
            return;
        double d2 = 0, sc = 0;
        for (int i = 0; i < 3; i++) {
            d2 += (xb[i] - xa[i]) * (xb[i] - xa[i]);
            sc += fabs(xa[i]) + fabs(xb[i]);
        }
        if (!(sqrt(d2) > 1e-12 * sc) || d2 == 0.0) {
            rq_error(e->s, ends->span, "zero-length", "the two ends of this %s element are at the same position",
                     el->type == E_BEAM ? "beam" : "axial");
            return;
        }
    }
}

static void read_elements(elab *e)
{
    const rq_node *els = rq_map_get(e->doc->root, "elements");
    if (!els || els->type != RQ_SEQ) return;
    long long maxel = rq_session_limit(e->s, RQ_LIMIT_ELEMENTS);
    if ((long long)els->n > maxel) {
        rq_diag *d = rq_error(e->s, els->items[maxel]->span, "too-many-elements",
                              "more than %lld elements in one network (the limit 'elements')", maxel);
        rq_diag_limit(d, RQ_LIMIT_ELEMENTS);
        rq_diag_note(e->s, d, "the network has %zu elements", els->n);
        return;
    }
    e->el = rq_salloc(e->s, (els->n + 1) * sizeof *e->el);
    size_t tab = 16;
    while (tab < 2 * els->n) tab *= 2;
    const rq_node **named = rq_salloc(e->s, (els->n + 1) * sizeof *named); /* name: nodes */
    const char **names = rq_salloc(e->s, (els->n + 1) * sizeof *names);
    size_t *slot = rq_salloc(e->s, tab * sizeof *slot), nnamed = 0;
    if (!e->el || !named || !names || !slot) return;
    for (size_t i = 0; i < els->n; i++) {
        if (els->items[i]->type != RQ_MAP) continue;
        nelem *el = &e->el[e->ne++];
        read_element(e, el, els->items[i], i);
        /* duplicate element names */
        const rq_node *nm = rq_map_get(els->items[i], "name");
        if (!nm || !nm->text) continue;
        size_t h = name_slot(slot, tab - 1, names, nm->text);
        if (slot[h]) {
            rq_diag *d = rq_error(e->s, nm->span, "duplicate-name", "duplicate element name '%s'", nm->text);
            rq_diag_context(e->s, d, named[slot[h] - 1]->span, "first used here");
        } else {
            named[nnamed] = nm;
            names[nnamed] = nm->text;
            slot[h] = ++nnamed;
        }
    }
}

/* ---- assembly ----------------------------------------------------------------------- */

static void add_dof(elab *e, size_t j, const char *node, const char *comp, int port, rq_span span)
{
    e->dof_node[j] = node;
    e->dof_comp[j] = comp;
    e->port[j] = (unsigned char)port;
    e->dof_span[j] = span;
}

/* One 1-D element part between generalized coordinates: w = [g_a, -g_b]. */
typedef struct side {
    long idx[3];
    double g[3];
    int n;
} side;

static void stamp(elab *e, double *X, const side *a, const side *b, double v)
{
    long idx[6] = {-1, -1, -1, -1, -1, -1};
    double w[6] = {0};
    size_t n = 0;
    for (int i = 0; i < a->n; i++) idx[n] = a->idx[i], w[n++] = a->g[i];
    for (int i = 0; i < b->n; i++) idx[n] = b->idx[i], w[n++] = -b->g[i];
    rq_stamp_rank1(X, e->n, idx, w, n, v);
    for (size_t i = 0; i < n; i++)
        if (idx[i] >= 0 && w[i] != 0.0) e->touched[idx[i]] = 1;
}

/* The side of end a for DOF component comp (or along unit vector u when axial). */
static side end_side(const elab *e, int a, int comp, const double *u)
{
    side s = {{-1, -1, -1}, {0, 0, 0}, 0};
    if (a == GROUND || e->nodes[a].fixed) return s;
    if (u) {
        for (int i = 0; i < 3; i++) {
            s.idx[i] = e->nodes[a].dof[i];
            s.g[i] = u[i];
        }
        s.n = 3;
    } else {
        s.idx[0] = e->nodes[a].dof[comp];
        s.g[0] = 1.0;
        s.n = 1;
    }
    return s;
}

static void stamp_element(elab *e, nelem *el)
{
    if (el->type == E_BEAM) {
        double K[144], M[144];
        rq_beam_err be = rq_beam_matrices(e->nodes[el->a].at, e->nodes[el->b].at,
                                          el->has_orient ? el->orient : NULL, &el->bp, K, M);
        if (be != RQ_BEAM_OK) {
            const rq_node *o = rq_map_get(el->map, "orient");
            rq_error(e->s, o ? o->span : el->map->span, "beam-orient",
                     "the orientation vector of this beam is parallel to the beam");
            return;
        }
        long idx[12];
        for (int c = 0; c < 6; c++) {
            idx[c] = e->nodes[el->a].fixed ? -1 : e->nodes[el->a].dof[c];
            idx[6 + c] = e->nodes[el->b].fixed ? -1 : e->nodes[el->b].dof[c];
        }
        rq_stamp_block(e->K, e->n, idx, 12, K);
        rq_stamp_block(e->M, e->n, idx, 12, M);
        for (int i = 0; i < 12; i++)
            if (idx[i] >= 0) e->touched[idx[i]] = 1;
        return;
    }
    if (el->rotating) {
        int p = (el->about + 1) % 3, q = (el->about + 2) % 3;
        long ia[2] = {-1, -1}, ib[2] = {-1, -1};
        if (!end_is_fixed(e, el->a)) ia[0] = e->nodes[el->a].dof[p], ia[1] = e->nodes[el->a].dof[q];
        if (!end_is_fixed(e, el->b)) ib[0] = e->nodes[el->b].dof[p], ib[1] = e->nodes[el->b].dof[q];
        if (el->has_k) {
            double E[4] = {el->k, 0, 0, el->k};
            rq_stamp_pair2(e->K, e->n, ia, ib, E);
        }
        if (el->has_c) {
            double E[4] = {el->c, 0, 0, el->c};
            double W[4] = {0, -el->c * el->omega, el->c * el->omega, 0}; /* c W [[0, 1], [-1, 0]] */
            rq_stamp_pair2(e->C, e->n, ia, ib, E);
            rq_stamp_pair2(e->K, e->n, ia, ib, W);
        }
        for (int i = 0; i < 2; i++) {
            if (ia[i] >= 0) e->touched[ia[i]] = 1;
            if (ib[i] >= 0) e->touched[ib[i]] = 1;
        }
        return;
    }
    double u[3] = {0, 0, 0};
    if (el->axial) {
        double L = 0;
        for (int i = 0; i < 3; i++) {
            u[i] = e->nodes[el->b].at[i] - e->nodes[el->a].at[i];
            L += u[i] * u[i];
        }
        L = sqrt(L);
        for (int i = 0; i < 3; i++) u[i] /= L;
    }
    long h = el->hidden0;
    for (int comp = 0; comp < RQ_DOF_NCOMP; comp++) {
        if (!el->axial && !(el->mask & (1u << comp))) continue;
        side sa = end_side(e, el->a, comp, el->axial ? u : NULL);
        side sb = end_side(e, el->b, comp, el->axial ? u : NULL);
        switch (el->type) {
        case E_SPRING: stamp(e, e->K, &sa, &sb, el->k); break;
        case E_DAMPER: stamp(e, e->C, &sa, &sb, el->c); break;
        case E_INERTER: stamp(e, e->M, &sa, &sb, el->bb); break;
        case E_KELVIN:
        case E_AXIAL:
            if (el->has_k) stamp(e, e->K, &sa, &sb, el->k);
            if (el->has_c) stamp(e, e->C, &sa, &sb, el->c);
            if (el->has_b) stamp(e, e->M, &sa, &sb, el->bb);
            break;
        case E_MAXWELL: { /* a -k- h -c- b */
            side sh = {{h, -1, -1}, {1.0, 0, 0}, 1};
            stamp(e, e->K, &sa, &sh, el->k);
            stamp(e, e->C, &sh, &sb, el->c);
            h++;
            break;
        }
        default: break;
        }
        if (el->axial) break;
    }
}

static int popcount(unsigned m)
{
    int c = 0;
    for (; m; m &= m - 1) c++;
    return c;
}

static void assemble(elab *e)
{
    int ncomp = e->is3d ? RQ_DOF_NCOMP : 1;
    size_t n = 0;
    for (size_t i = 0; i < e->nn; i++)
        if (!e->nodes[i].fixed) n += (size_t)ncomp;
    for (size_t k = 0; k < e->ne; k++)
        if (e->el[k].type == E_MAXWELL) n += e->el[k].axial ? 1 : (size_t)popcount(e->el[k].mask);
    long long maxdof = rq_session_limit(e->s, RQ_LIMIT_DOFS);
    if ((long long)n > maxdof) {
        const rq_pair *nodes = rq_map_pair(e->doc->root, "nodes");
        rq_diag *d = rq_error(e->s, nodes ? nodes->key->span : e->doc->root->span, "too-many-dofs",
                              "the network has %zu degrees of freedom, more than the limit of %lld "
                              "(the limit 'dofs')",
                              n, maxdof);
        rq_diag_limit(d, RQ_LIMIT_DOFS);
        rq_diag_note(e->s, d, "its mass, damping and stiffness matrices are dense: %.3g MB each",
                     (double)n * (double)n * 8e-6);
        return;
    }
    e->n = n;
    size_t nn = n ? n * n : 1;
    e->M = rq_salloc(e->s, nn * sizeof(double));
    e->C = rq_salloc(e->s, nn * sizeof(double));
    e->K = rq_salloc(e->s, nn * sizeof(double));
    e->touched = rq_salloc(e->s, n + 1);
    e->port = rq_salloc(e->s, n + 1);
    e->hidden = rq_salloc(e->s, n + 1);
    e->dof_node = rq_salloc(e->s, (n + 1) * sizeof *e->dof_node);
    e->dof_comp = rq_salloc(e->s, (n + 1) * sizeof *e->dof_comp);
    e->dof_span = rq_salloc(e->s, (n + 1) * sizeof *e->dof_span);
    if (e->s->oom || !e->M || !e->C || !e->K || !e->touched || !e->port || !e->hidden ||
        !e->dof_node || !e->dof_comp || !e->dof_span)
        return;
    /* numbering: ports (in `ports:` order), other nodes, hidden element DOFs */
    size_t j = 0;
    for (size_t i = 0; i < e->nn; i++)
        for (int c = 0; c < RQ_DOF_NCOMP; c++) e->nodes[i].dof[c] = -1;
    for (int pass = 0; pass < 2; pass++)
        for (size_t t = 0; t < (pass ? e->nn : e->np); t++) {
            size_t i = pass ? t : e->ports[t];
            nnode *nd = &e->nodes[i];
            if (nd->fixed || (pass == 1 && nd->is_port)) continue;
            for (int c = 0; c < RQ_DOF_NCOMP; c++) {
                int comp = e->is3d ? c : e->axis;
                if (!e->is3d && c > 0) break;
                nd->dof[comp] = (long)j;
                add_dof(e, j++, nd->name, rq_dof_comp_names[comp], nd->is_port, nd->span);
            }
        }
    for (size_t k = 0; k < e->ne; k++) {
        nelem *el = &e->el[k];
        if (el->type != E_MAXWELL) continue;
        el->hidden0 = (long)j;
        const rq_node *nm = rq_map_get(el->map, "name");
        const char *base = nm ? rq_sprintf(e->s, "%s.mid", nm->text)
                              : rq_sprintf(e->s, "maxwell-%zu.mid", k + 1);
        for (int c = 0; c < RQ_DOF_NCOMP; c++) {
            if (el->axial ? c > 0 : !(el->mask & (1u << c))) continue;
            add_dof(e, j, base, el->axial ? "axial" : rq_dof_comp_names[c], 0, el->map->span);
            e->hidden[j++] = 1;
        }
    }
    /* node masses */
    for (size_t i = 0; i < e->nn; i++) {
        nnode *nd = &e->nodes[i];
        if (nd->fixed) continue;
        for (int c = 0; c < RQ_DOF_NCOMP; c++) {
            long d = nd->dof[c];
            if (d < 0) continue;
            double m = is_rotation(c) ? nd->inertia[c - RQ_DOF_RX] : nd->mass;
            if (!e->is3d) m = is_rotation(c) ? nd->inertia[0] : nd->mass;
            RQ_IJ(e->M, e->n, d, d) += m;
        }
    }
    for (size_t k = 0; k < e->ne; k++) stamp_element(e, &e->el[k]);
}

/* ---- structure ------------------------------------------------------------------------ */

static size_t uf_find(nnode *nodes, size_t ground, size_t *gparent, size_t i)
{
    for (;;) {
        size_t p = i == ground ? *gparent : nodes[i].uf;
        if (p == i) return i;
        size_t pp = p == ground ? *gparent : nodes[p].uf;
        if (i == ground) *gparent = pp;
        else nodes[i].uf = pp;
        i = p;
    }
}

static void uf_union(nnode *nodes, size_t ground, size_t *gparent, size_t a, size_t b)
{
    a = uf_find(nodes, ground, gparent, a);
    b = uf_find(nodes, ground, gparent, b);
    if (a == b) return;
    size_t lo = a < b ? a : b, hi = a < b ? b : a;
    if (hi == ground) *gparent = lo;
    else nodes[hi].uf = lo;
}

static void check_floating(elab *e)
{
    size_t G = e->nn, gp = G;
    for (size_t i = 0; i < e->nn; i++) e->nodes[i].uf = i;
    for (size_t i = 0; i < e->nn; i++)
        if (e->nodes[i].fixed) uf_union(e->nodes, G, &gp, i, G);
    for (size_t k = 0; k < e->ne; k++) {
        size_t a = e->el[k].a == GROUND ? G : (size_t)e->el[k].a;
        size_t b = e->el[k].b == GROUND ? G : (size_t)e->el[k].b;
        uf_union(e->nodes, G, &gp, a, b);
    }
    int anchored = e->anchored || e->np > 0;
    unsigned char *anch = rq_salloc(e->s, e->nn + 1), *reported = rq_salloc(e->s, e->nn + 1);
    if (!anch || !reported) return;
    for (size_t i = 0; i < e->nn; i++)
        if (e->nodes[i].is_port || e->nodes[i].fixed) anch[uf_find(e->nodes, G, &gp, i)] = 1;
    size_t groot = uf_find(e->nodes, G, &gp, G);
    if (groot < e->nn) anch[groot] = 1;
    size_t first_root = (size_t)-1;
    for (size_t i = 0; i < e->nn; i++) {
        nnode *nd = &e->nodes[i];
        if (nd->fixed) continue;
        if (!nd->used && !nd->is_port) {
            rq_error(e->s, nd->span, "unconnected-node", "node '%s' is not connected to any element", nd->name);
            continue;
        }
        if (!nd->used) {
            if (!(nd->mass > 0))
                rq_warning(e->s, nd->span, "unconnected-port", "port '%s' is not connected to any element",
                           nd->name);
            continue;
        }
        size_t r = uf_find(e->nodes, G, &gp, i);
        if (r == G || r == groot) continue;
        if (anchored) {
            if (anch[r] || reported[r]) continue;
            reported[r] = 1;
            rq_diag *d = rq_error(e->s, nd->span, "floating",
                                  "node '%s' is not connected to a port or to ground", nd->name);
            if (!d) continue; /* past the error cap: skip the O(nodes) note */
            char buf[256];
            size_t off = 0, count = 0;
            for (size_t j = 0; j < e->nn; j++)
                if (j != i && uf_find(e->nodes, G, &gp, j) == r && off < sizeof buf - 40) {
                    off += (size_t)snprintf(buf + off, sizeof buf - off, "%s'%s'", count ? ", " : "",
                                            e->nodes[j].name);
                    count++;
                }
            if (count) rq_diag_note(e->s, d, "it floats together with %s", buf);
            rq_diag_note(e->s, d, "connect the part to a port or to 'ground' (a network without ports or "
                                  "ground is free-free and allowed)");
        } else {
            if (first_root == (size_t)-1) first_root = r;
            if (r == first_root || reported[r]) continue;
            reported[r] = 1;
            rq_diag *d = rq_error(e->s, nd->span, "disconnected",
                                  "node '%s' is not connected to the rest of this free-free network", nd->name);
            rq_diag_note(e->s, d, "a network without ports or ground must be one connected part");
        }
    }
}

/* ---- outputs ------------------------------------------------------------------------------ */

typedef struct kept {
    size_t n;
    long *map; /* assembled DOF -> kept index or -1 */
} kept;

static void read_outputs(elab *e, const kept *kp, rq_net_outspec **out, size_t *nout)
{
    const rq_node *outs = rq_map_get(e->doc->root, "outputs");
    *nout = 0;
    if (!outs || outs->type != RQ_MAP) return;
    *out = rq_salloc(e->s, (outs->n + 1) * sizeof **out);
    if (!*out) return;
    for (size_t i = 0; i < outs->n; i++) {
        const rq_pair *p = &outs->pairs[i];
        const rq_node *nm = rq_map_get(p->val, "node"), *q = rq_map_get(p->val, "quantity"),
                      *dofn = rq_map_get(p->val, "dof");
        if (!nm || !q) continue;
        if (strcmp(nm->text, "ground") == 0) {
            rq_error(e->s, nm->span, "ground-output", "'ground' does not move: an output there is always zero");
            continue;
        }
        long k = find_node(e, nm->text);
        if (k < 0) {
            resolve_end(e, nm, &(int){0});
            continue;
        }
        nnode *nd = &e->nodes[k];
        if (nd->fixed) {
            rq_error(e->s, nm->span, "fixed-output", "node '%s' is fixed: an output there is always zero",
                     nd->name);
            continue;
        }
        rq_quantity quantity = RQ_Q_ACC;
        for (int j = 0; j < 4; j++)
            if (strcmp(q->text, rq_quantity_names[j]) == 0) quantity = (rq_quantity)j;
        if (quantity == RQ_Q_FORCE && !nd->is_port) {
            rq_diag *d = rq_error(e->s, q->span, "force-output", "a force output must be at a port; '%s' is not one",
                                  nd->name);
            rq_diag_note(e->s, d, "every port's force is an output already, named 'PORT.force'");
            continue;
        }
        int comp = e->axis;
        if (dofn) {
            comp = rq_dof_comp_index(dofn->text);
            if (!e->is3d && comp != e->axis) {
                rq_error(e->s, dofn->span, "output-dof-1d", "a 1-D network's nodes have the one DOF '%s'",
                         rq_dof_comp_names[e->axis]);
                continue;
            }
        } else if (comp < 0) {
            rq_error(e->s, p->key->span, "output-dof", "output '%s' needs 'dof:' in a 3-D network without 'axis:'",
                     p->key->text);
            continue;
        }
        long d = nd->dof[comp];
        long kd = d >= 0 ? kp->map[d] : -1;
        if (kd < 0) {
            rq_diag *dg = rq_error(e->s, dofn ? dofn->span : nm->span, "output-untouched",
                                   "no element acts on DOF '%s' of node '%s'", rq_dof_comp_names[comp], nd->name);
            rq_diag_note(e->s, dg, "such a DOF is not part of the compiled network");
            continue;
        }
        rq_net_outspec *o = &(*out)[(*nout)++];
        o->name = p->key->text;
        o->quantity = quantity;
        o->dof = (size_t)kd;
    }
}

/* ---- lowering and its failures -------------------------------------------------------------- */

static void report_lower(elab *e, const rq_lower_fail *f, const size_t *orig)
{
    const rq_node *root = e->doc->root;
    rq_span top = root->span;
    switch (f->why) {
    case RQ_LOWER_UNHELD: {
        if (f->ndofs == 0) {
            rq_error(e->s, top, "singular", "the internal stiffness of the network's massless part is singular");
            return;
        }
        size_t d0 = orig[f->dofs[0]];
        char buf[320];
        size_t off = 0;
        for (size_t i = 0; i < f->ndofs && off < sizeof buf - 48; i++) {
            size_t d = orig[f->dofs[i]];
            off += (size_t)snprintf(buf + off, sizeof buf - off, "%s'%s%s%s'", i ? ", " : "", e->dof_node[d],
                                    e->is3d ? "." : "", e->is3d ? e->dof_comp[d] : "");
        }
        rq_diag *d;
        if (e->hidden[d0])
            d = rq_error(e->s, e->dof_span[d0], "not-held",
                         "the internal node of this Maxwell element is not held (singular internal stiffness)");
        else
            d = rq_error(e->s, e->dof_span[d0], "not-held",
                         "massless node '%s' is not held: its stiffness to the rest of the network is singular",
                         e->dof_node[d0]);
        rq_diag_note(e->s, d, "DOFs involved: %s", buf);
        rq_diag_note(e->s, d, "give it a mass, or hold it by springs or dampers in every direction its elements "
                              "act in");
        return;
    }
    case RQ_LOWER_MASS:
        rq_error(e->s, top, "mass-not-psd", "the mass matrix is not positive semidefinite");
        return;
    case RQ_LOWER_DAMPING:
        rq_error(e->s, top, "damping-not-psd", "the damping matrix of the massless DOFs is singular or indefinite");
        return;
    case RQ_LOWER_NUMERIC:
        rq_error(e->s, top, "numeric", "linear algebra failed while lowering the network: %s",
                 rq_la_strerror(f->la));
        return;
    case RQ_LOWER_NOMEM: e->s->oom = 1; return;
    case RQ_LOWER_OK: return;
    }
}

/* ---- scales that surprise (warnings) ------------------------------------------ */

/*
 * Masses and stiffnesses whose size, relative to the rest of the network,
 * loses them in floating point (issue 19: once silent).
 *
 *  - A node mass at most RQ_NET_MASS_REL of the largest entry of M is
 *    treated as massless by lowering (lower.c, split_psd): it is dropped and
 *    the network has fewer states.  Above that but below RQ_NET_MASS_WARN it
 *    is kept, with a mode far above every other.
 *  - A stiffness k is rounded to about DBL_EPSILON k when assembled, and at
 *    frequency f the port forces are differences of terms of size k whose
 *    result is the inertia force (2 pi f)^2 m: fewer than the digits
 *    RQ_NETWORK_FRF_REL_MAX asks for remain below
 *        f_lo = sqrt(DBL_EPSILON k / (RQ_NETWORK_FRF_REL_MAX m)) / (2 pi)
 *    (m the largest node mass).  When f_lo is above RQ_NET_STIFF_WARN_HZ
 *    the element is named; `rideq frf` measures the loss per frequency
 *    (rq_network_frf_cond) and refuses the frequencies it concerns.
 */
#define RQ_NET_MASS_WARN 1e-9
#define RQ_NET_STIFF_WARN_HZ 0.1

static void check_scales(elab *e)
{
    const size_t n = e->n;
    double mmax = 0, node_mmax = 0;
    const char *heavy = NULL;
    for (size_t j = 0; j < n * n; j++)
        if (fabs(e->M[j]) > mmax) mmax = fabs(e->M[j]);
    for (size_t i = 0; i < e->nn; i++)
        if (!e->nodes[i].fixed && e->nodes[i].mass > node_mmax) {
            node_mmax = e->nodes[i].mass;
            heavy = e->nodes[i].name;
        }
    for (size_t i = 0; i < e->nn && mmax > 0; i++) {
        const nnode *nd = &e->nodes[i];
        if (nd->fixed || nd->is_port || !(nd->mass > 0)) continue;
        for (int c = 0; c < RQ_DOF_NCOMP; c++) {
            long d = nd->dof[c];
            if (d < 0 || is_rotation(c)) continue;
            double mj = RQ_IJ(e->M, n, d, d);
            if (!(mj <= RQ_NET_MASS_WARN * mmax)) continue;
            int coupled = 0; /* an inerter or a beam joins it to other DOFs */
            for (size_t k = 0; k < n; k++) coupled |= k != (size_t)d && RQ_IJ(e->M, n, d, k) != 0;
            rq_diag *w;
            if (mj <= RQ_NET_MASS_REL * mmax && !coupled)
                w = rq_warning(e->s, nd->span, "mass-dropped",
                               "node '%s': its mass %g kg is %.2g of the largest mass (%g kg%s%s%s), below the %g "
                               "that the mass matrix resolves: it is treated as massless",
                               nd->name, mj, mj / mmax, mmax, heavy ? " at '" : "", heavy ? heavy : "",
                               heavy ? "'" : "", RQ_NET_MASS_REL);
            else
                w = rq_warning(e->s, nd->span, "mass-scale",
                               "node '%s': its mass %g kg is %.2g of the largest mass (%g kg%s%s%s): its mode is far "
                               "above the others and the state space is ill-conditioned",
                               nd->name, mj, mj / mmax, mmax, heavy ? " at '" : "", heavy ? heavy : "",
                               heavy ? "'" : "");
            rq_diag_note(e->s, w, "leave 'mass' out for a massless node, or give it a mass on the scale of the others");
            break;
        }
    }
    if (!(node_mmax > 0)) return;
    for (size_t k = 0; k < e->ne; k++) {
        const nelem *el = &e->el[k];
        if (!el->has_k || el->type == E_BEAM) continue;
        double flo = sqrt(DBL_EPSILON * el->k / (RQ_NETWORK_FRF_REL_MAX * node_mmax)) / (2 * 3.14159265358979323846);
        if (!(flo > RQ_NET_STIFF_WARN_HZ)) continue;
        rq_diag *w = rq_warning(e->s, el->map->span, "stiffness-scale",
                                "%s: k = %g N/m is so stiff for masses of %g kg (node '%s') that the port forces "
                                "keep fewer than %.0f digits below about %.2g Hz",
                                el->label, el->k, node_mmax, heavy, -log10(RQ_NETWORK_FRF_REL_MAX), flo);
        rq_diag_note(e->s, w,
                     "the rounding of k (%.2g N/m) outweighs the inertia forces there; join the two ends as one "
                     "node if the element is meant to be rigid, or give a k on the scale of the others",
                     DBL_EPSILON * el->k);
    }
}

/* Massless nodes that only inerters join to the rest: nothing holds them
 * statically, so with the ports fixed they drift (the rigid-body modes). */
static void check_inerter_only(elab *e, const rq_network *net)
{
    size_t nrigid = rq_network_rigid_body_modes(net);
    if (!nrigid) return;
    char list[400];
    size_t len = 0, count = 0;
    const nnode *first = NULL;
    list[0] = '\0';
    for (size_t i = 0; i < e->nn; i++) {
        const nnode *nd = &e->nodes[i];
        if (nd->fixed || nd->is_port || nd->mass > 0 || nd->inertia[0] > 0 || nd->inertia[1] > 0 ||
            nd->inertia[2] > 0 || !nd->used)
            continue;
        int inerters = 0, other = 0;
        for (size_t k = 0; k < e->ne; k++) {
            const nelem *el = &e->el[k];
            if (el->a != (int)i && el->b != (int)i) continue;
            if (el->type == E_INERTER) inerters++;
            else other++;
        }
        if (!inerters || other) continue;
        if (!first) first = nd;
        count++;
        if (len < sizeof list)
            len += (size_t)snprintf(list + len, sizeof list - len, "%s'%s'", count > 1 ? ", " : "", nd->name);
    }
    if (!first) return;
    rq_diag *w = rq_warning(e->s, first->span, "inerter-only",
                            "massless node%s %s %s joined to the rest only by inerters: nothing holds %s statically, "
                            "so with the ports fixed the network has %zu rigid-body mode%s",
                            count > 1 ? "s" : "", list, count > 1 ? "are" : "is", count > 1 ? "them" : "it", nrigid,
                            nrigid == 1 ? "" : "s");
    rq_diag_note(e->s, w, "add a spring or damper that holds %s, or give %s a mass", count > 1 ? "them" : "it",
                 count > 1 ? "them" : "it");
}

rq_network *rq_net_compile_doc(rq_session *s, const rq_doc *doc)
{
    elab E = {0}, *e = &E;
    e->s = s;
    e->doc = doc;
    e->sc = doc->scope;
    const rq_node *root = doc->root;
    const rq_node *space = rq_map_get(root, "space"), *axis = rq_map_get(root, "axis");
    e->is3d = space && space->type == RQ_STR && strcmp(space->text, "3d") == 0;
    e->axis = axis && axis->type == RQ_STR ? rq_dof_comp_index(axis->text) : e->is3d ? -1 : RQ_DOF_Z;
    read_nodes_ports(e);
    if (nerr(e)) return NULL;
    read_elements(e);
    if (nerr(e)) return NULL;
    /* connectivity before assembly: the dense M, C, K of a network full of
     * unconnected nodes are never allocated */
    check_floating(e);
    if (nerr(e)) return NULL;
    assemble(e);
    if (nerr(e)) return NULL;
    check_scales(e);

    /* keep the DOFs elements act on, and explicit port DOFs */
    kept kp = {0, rq_salloc(s, (e->n + 1) * sizeof(long))};
    size_t *orig = rq_salloc(s, (e->n + 1) * sizeof *orig);
    if (!kp.map || !orig) return NULL;
    for (size_t j = 0; j < e->n; j++) {
        int keep = e->touched[j];
        if (!keep && e->port[j]) {
            /* a 1-D port always has its DOF; a 3-D one keeps its listed DOFs */
            long ni = find_node(e, e->dof_node[j]);
            const nnode *nd = &e->nodes[ni];
            int c = rq_dof_comp_index(e->dof_comp[j]);
            keep = !e->is3d || (nd->port_mask & (1u << c));
        }
        kp.map[j] = keep ? (long)kp.n : -1;
        if (keep) orig[kp.n++] = j;
    }
    for (size_t t = 0; t < e->np; t++) {
        const nnode *nd = &e->nodes[e->ports[t]];
        int any = 0;
        for (int c = 0; c < RQ_DOF_NCOMP; c++)
            if (nd->dof[c] >= 0 && kp.map[nd->dof[c]] >= 0) any = 1;
        if (!any && nd->used)
            rq_warning(s, nd->span, "port-no-dof", "port '%s' has no DOF that an element acts on", nd->name);
    }
    rq_net_outspec *outs = NULL;
    size_t nout = 0;
    read_outputs(e, &kp, &outs, &nout);
    if (nerr(e)) return NULL;

    size_t n = kp.n;
    /* every DOF kept (the usual case): the assembled matrices are the spec's,
     * without a second dense copy of each */
    int all = n == e->n;
    double *M = all ? e->M : rq_salloc(s, (n * n + 1) * sizeof *M);
    double *C = all ? e->C : rq_salloc(s, (n * n + 1) * sizeof *C);
    double *K = all ? e->K : rq_salloc(s, (n * n + 1) * sizeof *K);
    unsigned char *port = rq_salloc(s, n + 1), *hidden = rq_salloc(s, n + 1);
    const char **dn = rq_salloc(s, (n + 1) * sizeof *dn), **dc = rq_salloc(s, (n + 1) * sizeof *dc);
    if (!M || !C || !K || !port || !hidden || !dn || !dc) return NULL;
    for (size_t b = 0; b < n; b++) {
        for (size_t a = 0; a < n && !all; a++) {
            RQ_IJ(M, n, a, b) = RQ_IJ(e->M, e->n, orig[a], orig[b]);
            RQ_IJ(C, n, a, b) = RQ_IJ(e->C, e->n, orig[a], orig[b]);
            RQ_IJ(K, n, a, b) = RQ_IJ(e->K, e->n, orig[a], orig[b]);
        }
        port[b] = e->port[orig[b]];
        hidden[b] = e->hidden[orig[b]];
        dn[b] = e->dof_node[orig[b]];
        dc[b] = e->dof_comp[orig[b]];
    }
    rq_net_spec sp = {doc->name, n, M, C, K, port, dn, dc, hidden, e->is3d, nout, outs};
    rq_network *net = NULL;
    rq_lower_fail fail;
    rq_status st = rq_net_build(&sp, &net, &fail);
    if (st == RQ_ERR_NOMEM) s->oom = 1;
    else if (st != RQ_OK) report_lower(e, &fail, orig);
    else check_inerter_only(e, net);
    return net;
}

int rq_kind_check_network(rq_session *s, const rq_doc *doc)
{
    int before = rq_session_error_count(s);
    rq_network *net = rq_net_compile_doc(s, doc);
    rq_network_free(net);
    return rq_session_error_count(s) - before;
}

rq_status rq_network_compile_file(rq_session *s, const char *path, rq_network **out)
{
    *out = NULL;
    rq_doc *doc = rq_doc_load(s, path, "network", NULL, NULL, rq_nospan);
    if (doc && rq_session_error_count(s) == 0) rq_scope_eval_all(s, doc->scope);
    rq_network *net = NULL;
    if (doc && rq_session_error_count(s) == 0) net = rq_net_compile_doc(s, doc);
    if (net && rq_session_error_count(s) == 0) rq_scope_warn_unused(s, doc->scope);
    if (s->oom) {
        rq_network_free(net);
        return RQ_ERR_NOMEM;
    }
    if (!net || rq_session_error_count(s)) {
        rq_network_free(net);
        return RQ_ERR_INPUT;
    }
    *out = net;
    return RQ_OK;
}
