/*
 * test_couple.c — the coupled response: interface path (paper Eq. 5) against
 * the monolithic path on random plants with random devices and seats, a
 * tuned-absorber closed form on a rigid-mass plant, and a coupled system on
 * its own resonance, which every path refuses in the same words.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "enumerate.h"
#include "la.h"
#include "mem.h"
#include "net.h"
#include "plant.h"
#include "results.h"
#include "study.h"

static unsigned long long rng = 88172645463325252ULL;
static double urand(void) /* xorshift64, uniform in [0, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static char *dup(const char *s)
{
    char *p = rq_malloc(strlen(s) + 1);
    strcpy(p, s);
    return p;
}

/* A random structural plant: n DOFs, chain springs plus random coupling,
 * light proportional damping, every DOF a channel "cK". */
static rq_plant *random_mck(size_t n)
{
    rq_plant *p = rq_calloc(1, sizeof *p);
    p->name = dup("random");
    p->form = RQ_PLANT_MCK;
    p->n = n;
    p->M = rq_calloc(n * n, sizeof(double));
    p->Cv = rq_calloc(n * n, sizeof(double));
    p->K = rq_calloc(n * n, sizeof(double));
    p->V = rq_calloc(n * n, sizeof(double));
    p->m = p->p = n;
    p->in_name = rq_calloc(n, sizeof(char *));
    p->out_name = rq_calloc(n, sizeof(char *));
    p->out_order = rq_calloc(n, sizeof(int));
    for (size_t i = 0; i < n; i++) {
        p->M[i + i * n] = 50 + 100 * urand();
        p->V[i + i * n] = 1;
        char nm[16];
        snprintf(nm, sizeof nm, "c%zu", i);
        p->in_name[i] = dup(nm);
        p->out_name[i] = dup(nm);
    }
    /* springs between i and i+1 and to ground at 0: positive definite */
    for (size_t i = 0; i < n; i++) {
        double k = 1e5 * (1 + 4 * urand());
        size_t j = i + 1 < n ? i + 1 : 0;
        if (i + 1 < n) {
            p->K[i + i * n] += k;
            p->K[j + j * n] += k;
            p->K[i + j * n] -= k;
            p->K[j + i * n] -= k;
        } else {
            p->K[0] += k;
        }
    }
    for (size_t i = 0; i < n * n; i++) p->Cv[i] = 1e-3 * p->K[i] + 0.5 * p->M[i];
    return p;
}

/* The same plant as a state space through rq_plant_state_space. */
static rq_plant *as_ss(const rq_plant *q)
{
    rq_plant *p = rq_calloc(1, sizeof *p);
    size_t *all = rq_malloc(q->m * sizeof *all), nx;
    for (size_t i = 0; i < q->m; i++) all[i] = i;
    assert_int_equal(rq_plant_state_space(q, q->m, all, q->p, all, &nx, &p->A, &p->B, &p->C, &p->D), RQ_OK);
    rq_free(all);
    p->name = dup("random-ss");
    p->form = RQ_PLANT_SS;
    p->n = nx;
    p->m = q->m;
    p->p = q->p;
    p->in_name = rq_calloc(p->m, sizeof(char *));
    p->out_name = rq_calloc(p->p, sizeof(char *));
    p->out_order = rq_calloc(p->p, sizeof(int));
    for (size_t i = 0; i < p->m; i++) p->in_name[i] = dup(q->in_name[i]);
    for (size_t i = 0; i < p->p; i++) p->out_name[i] = dup(q->out_name[i]);
    return p;
}

/* A 1-D network: nports ports p0.., nint internal nodes joined in a chain
 * by Kelvin elements (random k, c), masses random; an acceleration output
 * on the last internal node. */
static rq_network *random_net(size_t nports, size_t nint, int massless_first)
{
    size_t n = nports + nint;
    double *M = rq_calloc(n * n, sizeof(double)), *C = rq_calloc(n * n, sizeof(double)),
           *K = rq_calloc(n * n, sizeof(double));
    const char **node = rq_calloc(n, sizeof(char *)), **comp = rq_calloc(n, sizeof(char *));
    unsigned char *port = rq_calloc(n, 1);
    static const char *names[] = {"p0", "p1", "p2", "a", "b", "c", "d"};
    for (size_t i = 0; i < n; i++) {
        node[i] = names[i < nports ? i : 3 + (i - nports)];
        comp[i] = "z";
        port[i] = i < nports;
        if (i >= nports && !(massless_first && i == nports)) M[i + i * n] = 5 + 20 * urand();
    }
    /* each port to the first internal node, then a chain */
    for (size_t e = 0; e < n - 1; e++) {
        size_t a = e < nports ? e : e, b = e < nports ? nports : e + 1;
        if (b >= n) break;
        double k = 2e4 * (1 + urand()), c = 100 * (1 + urand());
        K[a + a * n] += k, K[b + b * n] += k, K[a + b * n] -= k, K[b + a * n] -= k;
        C[a + a * n] += c, C[b + b * n] += c, C[a + b * n] -= c, C[b + a * n] -= c;
    }
    rq_net_outspec out = {"rate", RQ_Q_ACC, n - 1};
    rq_net_spec sp = {"random", n, M, C, K, port, node, comp, NULL, 0, 1, &out};
    rq_network *net = NULL;
    assert_int_equal(rq_net_build(&sp, &net, NULL), RQ_OK);
    rq_free(M);
    rq_free(C);
    rq_free(K);
    rq_free(node);
    rq_free(comp);
    rq_free(port);
    return net;
}

static void attach(rq_rt_attach *a, rq_network *net, const size_t *chan, const char *name)
{
    a->name = dup(name);
    a->net = net;
    a->nports = rq_network_port_count(net);
    a->chan = rq_malloc(a->nports * sizeof *a->chan);
    a->pout = rq_malloc(a->nports * sizeof *a->pout);
    for (size_t k = 0; k < a->nports; k++) a->chan[k] = a->pout[k] = chan[k];
}

/* A study on plant pl: two harmonics of loads at c0 and c1, two seats (at
 * c2, c3, rated from their networks; x, y from c4, c5), one configuration
 * with two random two-port devices and an empty baseline. */
static rq_rt_study *random_study(rq_plant *pl)
{
    rq_rt_study *st = rq_calloc(1, sizeof *st);
    st->name = dup("random");
    st->plant = pl;
    st->nh = 2;
    st->h = rq_calloc(2, sizeof *st->h);
    for (size_t h = 0; h < 2; h++) {
        st->h[h].f_hz = h ? 23.0 : 7.5;
        st->h[h].nf = 2;
        st->h[h].in = rq_malloc(2 * sizeof(size_t));
        st->h[h].amp = rq_malloc(2 * sizeof(rq_cplx));
        st->h[h].in[0] = 0;
        st->h[h].in[1] = 1;
        st->h[h].amp[0] = 1000 * (urand() + I * urand());
        st->h[h].amp[1] = 500 * (urand() - I * urand());
    }
    st->nseats = 2;
    st->seat = rq_calloc(2, sizeof *st->seat);
    for (size_t s = 0; s < 2; s++) {
        rq_rt_seat *seat = &st->seat[s];
        seat->name = dup(s ? "S2" : "S1");
        size_t ch = 2 + s;
        attach(&seat->empty.at, random_net(1, 2, 0), &ch, seat->name);
        seat->empty.rate_out = rq_network_find_output(seat->empty.at.net, "rate");
        seat->empty.rate_order = 2;
        attach(&seat->occupied.at, random_net(1, 3, 1), &ch, seat->name);
        seat->occupied.rate_out = rq_network_find_output(seat->occupied.at.net, "rate");
        seat->occupied.rate_order = 2;
        seat->has_occupant = 1;
        seat->floor_out[0] = 4;
        seat->floor_out[1] = 5;
    }
    st->nconf = 2;
    st->conf = rq_calloc(2, sizeof *st->conf);
    st->conf[0].name = dup("baseline");
    st->conf[1].name = dup("devices");
    st->conf[1].ndev = 2;
    st->conf[1].dev = rq_calloc(2, sizeof(rq_rt_attach));
    size_t ch1[2] = {1, 4}, ch2[2] = {5, 2};
    attach(&st->conf[1].dev[0], random_net(2, 1, 0), ch1, "dev1");
    attach(&st->conf[1].dev[1], random_net(2, 2, 1), ch2, "dev2");
    st->rating.posture = RQ_POSTURE_SEATED;
    st->rating.location = RQ_LOC_SEAT;
    st->rating.purpose = RQ_PURPOSE_COMFORT;
    st->rating.exposure_s = 3600;
    return st;
}

static double compare_paths(rq_rt_study *st)
{
    char err[256];
    rq_interface *ifc = NULL;
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    double worst = 0;
    size_t na = 3 * st->nh * st->nseats;
    rq_cplx *a1 = rq_calloc(na, sizeof *a1), *a2 = rq_calloc(na, sizeof *a2);
    for (size_t c = 0; c < st->nconf; c++)
        for (unsigned mask = 0; mask < 4; mask++) {
            unsigned char occ[2] = {(unsigned char)(mask & 1), (unsigned char)(mask >> 1)};
            rq_eval_out o1 = {a1, 1, 0}, o2 = {a2, 1, 0};
            assert_int_equal(rq_eval_coupled(st, ifc, c, occ, &o1, err, sizeof err), RQ_OK);
            assert_int_equal(rq_eval_monolithic(st, c, occ, &o2, err, sizeof err), RQ_OK);
            double num = 0, den = 0;
            for (size_t i = 0; i < na; i++) {
                num = fmax(num, cabs(a1[i] - a2[i]));
                den = fmax(den, cabs(a2[i]));
            }
            assert_true(den > 0);
            worst = fmax(worst, num / den);
        }
    rq_free(a1);
    rq_free(a2);
    rq_interface_free(ifc);
    return worst;
}

/* Both paths solve the same linear problem by different eliminations; with
 * well-conditioned random systems (rcond ~ 1e-6 at worst) agreement to 1e-9
 * of the largest response leaves a margin of several orders. */
static void test_coupled_vs_monolithic_mck(void **state)
{
    (void)state;
    double worst = 0;
    for (int trial = 0; trial < 20; trial++) {
        rq_rt_study *st = random_study(random_mck(6 + (size_t)trial % 4));
        double w = compare_paths(st);
        assert_true(w < 1e-9);
        worst = fmax(worst, w);
        rq_rt_study_free(st);
    }
    print_message("structural plants: largest relative difference %.3g\n", worst);
}

static void test_coupled_vs_monolithic_ss(void **state)
{
    (void)state;
    double worst = 0;
    for (int trial = 0; trial < 20; trial++) {
        rq_plant *q = random_mck(6 + (size_t)trial % 3);
        rq_rt_study *st = random_study(as_ss(q));
        rq_plant_free(q);
        double w = compare_paths(st);
        assert_true(w < 1e-9);
        worst = fmax(worst, w);
        rq_rt_study_free(st);
    }
    print_message("state-space plants: largest relative difference %.3g\n", worst);
}

/* A rigid mass m_p (free in space) under F e^{jwt}, with a tuned absorber
 * (mass m_a on k_a, c_a) as its only attachment: closed form
 *   Z_a = -w^2 m_a (k_a + j w c_a) / (k_a + j w c_a - w^2 m_a)
 *   x = F / (-w^2 m_p + Z_a),  x_a = x (k_a + j w c_a) / (k_a + j w c_a - w^2 m_a)
 * and the absorber-mass acceleration -w^2 x_a is the seat rating output. */
static void test_absorber_closed_form(void **state)
{
    (void)state;
    double mp = 1000, ma = 50, f0 = 10, ka = ma * pow(2 * M_PI * f0, 2), ca = 40;
    rq_plant *p = rq_calloc(1, sizeof *p);
    p->name = dup("mass");
    p->form = RQ_PLANT_MCK;
    p->n = 1;
    p->M = rq_malloc(sizeof(double));
    p->Cv = rq_calloc(1, sizeof(double));
    p->K = rq_calloc(1, sizeof(double));
    p->V = rq_malloc(sizeof(double));
    p->M[0] = mp;
    p->V[0] = 1;
    p->m = p->p = 1;
    p->in_name = rq_calloc(1, sizeof(char *));
    p->out_name = rq_calloc(1, sizeof(char *));
    p->out_order = rq_calloc(1, sizeof(int));
    p->in_name[0] = dup("x");
    p->out_name[0] = dup("x");
    rq_rt_study *st = rq_calloc(1, sizeof *st);
    st->name = dup("absorber");
    st->plant = p;
    double freqs[3] = {7.0, 10.0, 13.0};
    st->nh = 3;
    st->h = rq_calloc(3, sizeof *st->h);
    for (size_t h = 0; h < 3; h++) {
        st->h[h].f_hz = freqs[h];
        st->h[h].nf = 1;
        st->h[h].in = rq_calloc(1, sizeof(size_t));
        st->h[h].amp = rq_malloc(sizeof(rq_cplx));
        st->h[h].amp[0] = 1000.0;
    }
    double M[4] = {0, 0, 0, ma}, C[4] = {ca, -ca, -ca, ca}, K[4] = {ka, -ka, -ka, ka};
    const char *node[2] = {"floor", "mass"}, *comp[2] = {"z", "z"};
    unsigned char port[2] = {1, 0};
    rq_net_outspec out = {"rate", RQ_Q_ACC, 1};
    rq_net_spec sp = {"absorber", 2, M, C, K, port, node, comp, NULL, 0, 1, &out};
    rq_network *net = NULL;
    assert_int_equal(rq_net_build(&sp, &net, NULL), RQ_OK);
    st->nseats = 1;
    st->seat = rq_calloc(1, sizeof *st->seat);
    st->seat[0].name = dup("absorber");
    size_t ch = 0;
    attach(&st->seat[0].empty.at, net, &ch, "absorber");
    st->seat[0].empty.rate_out = rq_network_find_output(net, "rate");
    st->seat[0].empty.rate_order = 2;
    st->seat[0].floor_out[0] = st->seat[0].floor_out[1] = -1;
    st->nconf = 1;
    st->conf = rq_calloc(1, sizeof *st->conf);
    st->conf[0].name = dup("baseline");
    char err[256];
    rq_interface *ifc = NULL;
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    rq_cplx acc[9];
    rq_eval_out o = {acc, 1, 0};
    unsigned char occ = 0;
    assert_int_equal(rq_eval_coupled(st, ifc, 0, &occ, &o, err, sizeof err), RQ_OK);
    for (size_t h = 0; h < 3; h++) {
        double w = 2 * M_PI * freqs[h];
        rq_cplx kc = ka + I * w * ca;
        rq_cplx Za = -w * w * ma * kc / (kc - w * w * ma);
        rq_cplx x = 1000.0 / (-w * w * mp + Za), xa = x * kc / (kc - w * w * ma);
        rq_cplx expect = -w * w * xa;
        /* cancellation-free closed form vs an LU solve: 1e-12 relative */
        assert_true(cabs(acc[2 + 3 * h] - expect) <= 1e-12 * cabs(expect));
    }
    rq_interface_free(ifc);
    rq_rt_study_free(st);
}

/* A port with a mass and nothing else: Z = -w^2 m; its rating output is the
 * port's acceleration. */
static rq_network *port_mass(double m)
{
    double M[1] = {m}, C[1] = {0}, K[1] = {0};
    const char *node[1] = {"floor"}, *comp[1] = {"z"};
    unsigned char port[1] = {1};
    rq_net_outspec out = {"rate", RQ_Q_ACC, 0};
    rq_net_spec sp = {"mass", 1, M, C, K, port, node, comp, NULL, 0, 1, &out};
    rq_network *net = NULL;
    assert_int_equal(rq_net_build(&sp, &net, NULL), RQ_OK);
    return net;
}

/* Two undamped plant masses m_p on springs (K = k [2 -1; -1 2]), an empty
 * seat of mass m_s on each: the coupled system has the modes of
 * k [2 -1; -1 2] on (m_p + m_s) I, and the harmonic sits on the first,
 * w^2 = k / (m_p + m_s), away from the plant's own.  Rounding leaves I + H Z
 * (2 x 2) and the monolithic matrix nearly, not exactly, singular: only the
 * conditioning test RQ_LA_RCOND_MIN refuses them.  The interface path, the
 * monolithic check and the overall rating's fresh solve refuse it with one
 * message, naming their own system. */
static void test_resonant_refused(void **state)
{
    (void)state;
    double mp = 100, ms = 20, k = 4e5;
    rq_plant *p = rq_calloc(1, sizeof *p);
    p->name = dup("springs");
    p->form = RQ_PLANT_MCK;
    p->n = 2;
    p->M = rq_calloc(4, sizeof(double));
    p->Cv = rq_calloc(4, sizeof(double));
    p->K = rq_calloc(4, sizeof(double));
    p->V = rq_calloc(4, sizeof(double));
    p->m = p->p = 2;
    p->in_name = rq_calloc(2, sizeof(char *));
    p->out_name = rq_calloc(2, sizeof(char *));
    p->out_order = rq_calloc(2, sizeof(int));
    for (size_t i = 0; i < 2; i++) {
        p->M[i + 2 * i] = mp;
        p->K[i + 2 * i] = 2 * k;
        p->V[i + 2 * i] = 1;
        p->in_name[i] = dup(i ? "c1" : "c0");
        p->out_name[i] = dup(i ? "c1" : "c0");
    }
    p->K[1] = p->K[2] = -k;
    rq_rt_study *st = rq_calloc(1, sizeof *st);
    st->name = dup("resonant");
    st->plant = p;
    st->nh = 1;
    st->h = rq_calloc(1, sizeof *st->h);
    st->h[0].f_hz = sqrt(k / (mp + ms)) / (2 * M_PI);
    st->h[0].nf = 1;
    st->h[0].in = rq_calloc(1, sizeof(size_t));
    st->h[0].amp = rq_malloc(sizeof(rq_cplx));
    st->h[0].amp[0] = 1000.0;
    st->nseats = 2;
    st->seat = rq_calloc(2, sizeof *st->seat);
    for (size_t s = 0; s < 2; s++) {
        rq_rt_seat *seat = &st->seat[s];
        seat->name = dup(s ? "S2" : "S1");
        attach(&seat->empty.at, port_mass(ms), &s, seat->name);
        seat->empty.rate_out = rq_network_find_output(seat->empty.at.net, "rate");
        seat->empty.rate_order = 2;
        seat->floor_out[0] = seat->floor_out[1] = -1;
    }
    st->nconf = 1;
    st->conf = rq_calloc(1, sizeof *st->conf);
    st->conf[0].name = dup("baseline");
    st->rating.posture = RQ_POSTURE_SEATED;
    st->rating.location = RQ_LOC_SEAT;
    st->rating.purpose = RQ_PURPOSE_COMFORT;
    st->rating.exposure_s = 3600;

    char e1[256], e2[256], e3[256];
    rq_interface *ifc = NULL;
    assert_int_equal(rq_interface_new(st, 1, &ifc, e1, sizeof e1), RQ_OK);
    rq_cplx acc[6];
    rq_eval_out o1 = {acc, 1, 0}, o2 = {acc, 1, 0};
    unsigned char occ[2] = {0, 0};
    double pi;
    assert_int_equal(rq_eval_coupled(st, ifc, 0, occ, &o1, e1, sizeof e1), RQ_ERR_NUMERIC);
    assert_int_equal(rq_eval_monolithic(st, 0, occ, &o2, e2, sizeof e2), RQ_ERR_NUMERIC);
    assert_int_equal(rq_overall_direct(st, ifc, 0, occ, NULL, &pi, e3, sizeof e3), RQ_ERR_NUMERIC);
    print_message("interface: %s\nmonolithic: %s\noverall: %s\n", e1, e2, e3);
    /* refused by the test, not by an exact zero pivot */
    assert_true(o1.rcond_min > 0 && !(o1.rcond_min > RQ_LA_RCOND_MIN));
    assert_true(o2.rcond_min > 0 && !(o2.rcond_min > RQ_LA_RCOND_MIN));
    char same[128];
    snprintf(same, sizeof same, " of configuration 'baseline' is singular at %.6g Hz (reciprocal condition ",
             st->h[0].f_hz);
    const char *i1 = "the interface system I + H Z", *i2 = "the monolithic system";
    assert_memory_equal(e1, i1, strlen(i1));
    assert_memory_equal(e2, i2, strlen(i2));
    assert_memory_equal(e1 + strlen(i1), same, strlen(same));
    assert_memory_equal(e2 + strlen(i2), same, strlen(same));
    /* the overall rating: the interface path's message, and who is seated */
    assert_memory_equal(e3, e1, strlen(e1));
    assert_string_equal(e3 + strlen(e1), " with passengers in (none)");
    rq_interface_free(ifc);
    rq_rt_study_free(st);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_coupled_vs_monolithic_mck),
        cmocka_unit_test(test_coupled_vs_monolithic_ss),
        cmocka_unit_test(test_absorber_closed_form),
        cmocka_unit_test(test_resonant_refused),
    };
    return cmocka_run_group_tests_name("couple", tests, NULL, NULL);
}
