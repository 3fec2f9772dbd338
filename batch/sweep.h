/*
 * sweep.h — batch evaluation of a study (not installed; docs/batch.md).
 *
 * batch/batch.c elaborates a study's `sweep:`, `population:` and
 * `optimize:` sections into an rq_batch: the parameter paths swept, the
 * points (one row of values per point), the result columns and, for an
 * optimisation, the variables, bounds and objective.  batch/point.c
 * evaluates points (each a full study evaluation in its own session with the
 * point's parameter overrides) and keeps one result file per point named by
 * its content hash (so an interrupted or sharded sweep resumes and merges);
 * batch/sweep.c runs them, batch/manifest.c assembles sweep.csv / sweep.json
 * (and population.csv / .json); batch/optimize.c drives NLopt over the same
 * point evaluator.
 */
#ifndef RQ_SWEEP_H
#define RQ_SWEEP_H

#include <stddef.h>
#include <stdint.h>

#include "rideq.h"

/* ---- metrics: what a column or an objective reads from a point ---------- */

typedef enum rq_met_kind {
    RQ_MET_PI,        /* performance index of the occupancy used (paper Eq. 16) */
    RQ_MET_RCOND,     /* reciprocal condition of the coupled system */
    RQ_MET_AV,        /* a_v, ISO 2631-1 point vibration total value */
    RQ_MET_VDV,       /* VDV of the vector magnitude (paper Eq. 11) */
    RQ_MET_VDVREL,    /* VDV / baseline VDV (Eq. 12) */
    RQ_MET_ACC,       /* unweighted r.m.s. acceleration, one axis */
    RQ_MET_DISP,      /* r.m.s. displacement, one axis: sum_h |a_h|^2 / (2 w_h^4) */
    RQ_MET_OV_MAX,    /* overall rating: largest PI over every seating distribution */
    RQ_MET_OV_MIN,    /* smallest PI over the distributions with a passenger or more */
    RQ_MET_OV_MEAN    /* mean of the per-n_p means */
} rq_met_kind;

typedef enum rq_met_agg {
    RQ_AGG_NONE,      /* not a seat metric */
    RQ_AGG_SEAT,      /* one seat */
    RQ_AGG_MAX,       /* over the occupied seats */
    RQ_AGG_MEAN,
    RQ_AGG_CREW_MEAN,
    RQ_AGG_PAX_MEAN   /* occupied passenger seats */
} rq_met_agg;

typedef struct rq_metric {
    char *name;       /* "msa:a_v.max", the column header */
    size_t conf;
    rq_met_kind kind;
    rq_met_agg agg;
    size_t seat;
    int axis;         /* RQ_MET_ACC / DISP: 0 x, 1 y, 2 z */
} rq_metric;

/* ---- one evaluated point ---------------------------------------------- */

/* Per seat, in this order: occupied, a_v, vdv, vdv_rel, a_w x y z, acc x y z,
 * disp x y z. */
#define RQ_PT_NSEAT 13
enum { RQ_PT_OCC, RQ_PT_AV, RQ_PT_VDV, RQ_PT_VDVREL, RQ_PT_AW, RQ_PT_ACC = 7, RQ_PT_DISP = 10 };

typedef struct rq_pt_conf {
    double pi, rcond;
    int has_overall;
    double ov[3];     /* max, min, mean */
    double *seat;     /* nseats * RQ_PT_NSEAT */
} rq_pt_conf;

typedef struct rq_pt_record {
    int ok;
    char *message;    /* why it failed (NULL when ok) */
    size_t nconf, nseats;
    rq_pt_conf *conf;
} rq_pt_record;

void rq_pt_record_clear(rq_pt_record *r);
/* Value of metric m for record r (NaN when r failed). */
double rq_metric_value(const rq_metric *m, const rq_pt_record *r);

/* ---- the elaborated batch spec --------------------------------------- */

typedef enum rq_batch_kind { RQ_SWEEP_GRID, RQ_SWEEP_LIST, RQ_SWEEP_LHS, RQ_SWEEP_POPULATION } rq_batch_kind;

/* A parameter path and where the study file names it (for diagnostics of
 * the point sessions). */
typedef struct rq_bparam {
    char *path;
    char *file;
    int line, col;
} rq_bparam;

typedef enum rq_dist_kind { RQ_DIST_NORMAL, RQ_DIST_LOGNORMAL, RQ_DIST_UNIFORM } rq_dist_kind;

typedef struct rq_dist {
    rq_dist_kind kind;
    double mean, cv;   /* normal / lognormal: mean and coefficient of variation */
    double lo, hi;     /* truncation bounds (uniform: the range) */
} rq_dist;

typedef enum rq_opt_method { RQ_OPT_BOBYQA, RQ_OPT_COBYLA } rq_opt_method;

struct rq_batch {
    char *study_path;
    char *study_name;
    char base_hash[65];       /* SHA-256 of the study without its batch sections, hex */
    size_t nconf, nseats;
    char **conf_name, **seat_name;
    unsigned char *crew;
    int overall;              /* evaluate.overall: every point runs the overall rating */
    /* what the session that loaded the batch was given, for every point's
     * own session: the --set overrides (in the base hash too) and the
     * input limits */
    size_t nfixed;
    char **fixed_path;
    double *fixed_value;
    long long limit[RQ_LIMIT_COUNT];
    int max_errors;

    /* sweep: or population: */
    int has_sweep;
    rq_batch_kind kind;
    size_t nparams;
    rq_bparam *param;
    size_t npoints;
    double *values;           /* npoints x nparams, point-major */
    size_t ndims;             /* grid: axes; shape[] their lengths */
    size_t shape[16];
    unsigned long long seed;
    size_t ncols;
    rq_metric *col;
    /* population: */
    size_t npct;
    double pct[16];

    /* optimize: */
    int has_optimize;
    size_t nvar;
    rq_bparam *var;
    double *lo, *hi, *x0, *step;
    rq_metric objective;
    int maximize;
    size_t nover_params, nover;   /* `over:` points the objective is aggregated over */
    rq_bparam *over_param;
    double *over_values;          /* nover x nover_params */
    int agg_mean;                 /* 0: max over `over`, 1: mean */
    rq_opt_method method;
    int max_evals;
    double xtol_rel, ftol_rel;
};

/* ---- pieces of the runtime shared with batch.c and the tests ------------ */

/* xoshiro256** (Blackman & Vigna 2018) seeded by SplitMix64 (Steele, Lea &
 * Flood 2014): the state is the first four SplitMix64 outputs from seed. */
typedef struct rq_rng {
    uint64_t s[4];
} rq_rng;
void rq_rng_seed(rq_rng *r, uint64_t seed);
uint64_t rq_rng_next(rq_rng *r);
/* Uniform in (0, 1): 53 random bits, never 0 or 1. */
double rq_rng_uniform(rq_rng *r);
/* Inverse of the standard normal CDF, Wichura 1988 (AS 241, PPND16),
 * relative accuracy about 1e-16; p in (0, 1). */
double rq_norm_ppf(double p);
/* Latin hypercube: n samples in d dimensions, u[i*d + k] in (0, 1); each
 * dimension has exactly one sample in every stratum [j/n, (j+1)/n)
 * (McKay, Beckman & Conover 1979), strata shuffled by Fisher–Yates.  -1 when
 * out of memory. */
int rq_lhs(rq_rng *r, size_t n, size_t d, double *u);
/* Percentile p (0..100) of x[n] sorted ascending, linear between order
 * statistics (Hyndman & Fan 1996 definition 7, numpy's default). */
double rq_percentile(const double *sorted, size_t n, double p);

/* SHA-256 (FIPS 180-4) of data, as 64 lower-case hex digits + NUL. */
typedef struct rq_sha256 {
    uint32_t h[8];
    uint64_t len;
    unsigned char buf[64];
    size_t nbuf;
} rq_sha256;
void rq_sha256_init(rq_sha256 *c);
void rq_sha256_update(rq_sha256 *c, const void *data, size_t n);
void rq_sha256_hex(rq_sha256 *c, char hex[65]);

/* Content hash of one point: the spec's base hash, the paths and the values
 * (%.17g); 32 hex digits + NUL (the first 128 bits of a SHA-256). */
void rq_point_hash(const rq_batch *b, size_t n, const rq_bparam *param, const double *values, char hash[33]);

/* Evaluate one point: a fresh session, the overrides param[k] = values[k],
 * rq_study_load, rq_study_run (and the overall rating when the study asks
 * for it), one thread.  rec gets the results or ok = 0 and a message. */
rq_status rq_point_eval(const rq_batch *b, size_t n, const rq_bparam *param, const double *values,
                        rq_pt_record *rec);

/* Point cache: DIR/points/HASH.json.  load: 0 and *rec filled when the
 * file exists and is readable, -1 otherwise.  save: atomic. */
int rq_point_load(const char *dir, const char *hash, const rq_batch *b, rq_pt_record *rec);
int rq_point_save(const char *dir, const char *hash, const rq_pt_record *rec);

/* Metric from its text ("msa:a_v.max"); -1 with a message in err. */
int rq_metric_parse(const rq_batch *b, const char *text, rq_metric *m, char *err, size_t errlen);

/* report.html and the figures in plots/ of a sweep or population in dir
 * (batch/sweep_report.c), drawn from the manifest's spec b and the point
 * records only (rec[i] valid where have[i]), so every run and merge that
 * assembles the same points writes the same bytes.  Files atomic;
 * RQ_ERR_IO / RQ_ERR_NOMEM with a message in err. */
rq_status rq_sweep_report_write(const rq_batch *b, const rq_pt_record *rec, const char *have, const char *dir,
                                char *err, size_t errlen);
/* The same for a tuning: the history (nhist evaluations, hx nhist x nvar,
 * hf the objective, non-finite when it failed) and the optimum. */
rq_status rq_optimize_report_write(const rq_batch *b, size_t nhist, const double *hx, const double *hf,
                                   const double *xopt, double fopt, const char *stop, int evals, const char *dir,
                                   char *err, size_t errlen);

/* Run fn(i, ctx) for i in [0, n) on nthreads threads (0: all cores), on
 * the shared pool (runtime/pool.h). */
void rq_parallel_for(size_t n, int nthreads, void (*fn)(size_t i, void *ctx), void *ctx);

/* ---- shared by the files of batch/ ------------------------------------------ */

/* "a/b", rq_malloc'ed (NULL on out-of-memory). */
char *rq_path_cat(const char *a, const char *b);
/* DIR/points/HASH.json, rq_malloc'ed. */
char *rq_point_path(const char *dir, const char *hash);
/* The number a JSON scalar node read back holds (NaN when it is not one). */
struct rq_node;
double rq_node_number(const struct rq_node *n);

/* Free what b owns and zero it (b itself is not freed: rq_batch_free does
 * both); a zeroed or partly filled b is fine. */
void rq_batch_clear(rq_batch *b);

/* What the assembly needs, read back from manifest.json (manifest.c). */
typedef struct rq_manifest {
    rq_batch b;          /* names, kind, columns, percentiles, points */
    char (*hash)[33];
} rq_manifest;
/* Write DIR/manifest.json for b and its point hashes; 0 or -1 (errno). */
int rq_manifest_write(const rq_batch *b, const char *dir, char (*hash)[33]);
/* Read it back into m (owned; rq_manifest_clear frees); 0, or -1 with a
 * message in err. */
int rq_manifest_read(const char *dir, rq_manifest *m, char *err, size_t errlen);
void rq_manifest_clear(rq_manifest *m);
/* Assemble the output files (sweep or population tables, their JSON, and
 * the report unless report == 0) into `into` from the manifest.json there
 * and the point files of dir (into is dir's staging directory,
 * rq_outset_dir, so that the set appears whole); 0, or -1 with a message
 * in err; counts in rep. */
int rq_batch_assemble(const char *dir, const char *into, int report, rq_batch_report *rep, char *err,
                      size_t errlen);

#endif
