/*
 * status.c — the library's version at run time (rideq.h), so that a
 * program can compare the header it was built with (RIDEQ_VERSION_NUMBER)
 * against the librideq.so it runs with, and the names of the status codes.
 */
#include <string.h>

#include "rideq.h"

const char *rq_version(void) { return RIDEQ_VERSION; }

int rq_version_number(void) { return RIDEQ_VERSION_NUMBER; }

const char *rq_status_string(rq_status st)
{
    switch (st) {
    case RQ_OK: return "ok";
    case RQ_ERR_NUMERIC: return "numerical failure";
    case RQ_ERR_INPUT: return "bad input";
    case RQ_ERR_NOMEM: return "out of memory";
    case RQ_ERR_IO: return "input/output error";
    }
    return "unknown status";
}

/* ---- the public structs' sizes (rq_abi_sizeof) ---- */

#define RQ_ABI_ENTRY(t) {#t, sizeof(t)},
static const struct {
    const char *name;
    size_t size;
} abi_sizes[] = {
    RQ_ABI_ENTRY(rq_jsonw)
    RQ_ABI_ENTRY(rq_atomic)
    RQ_ABI_ENTRY(rq_diagnostic)
    RQ_ABI_ENTRY(rq_diagnostic_note)
    RQ_ABI_ENTRY(rq_net_mode)
    RQ_ABI_ENTRY(rq_statespace_view)
    RQ_ABI_ENTRY(rq_iso_params)
    RQ_ABI_ENTRY(rq_iso_accuracy)
    RQ_ABI_ENTRY(rq_iso_metrics)
    RQ_ABI_ENTRY(rq_iso_rater_opts)
    RQ_ABI_ENTRY(rq_iso_health_zone)
    RQ_ABI_ENTRY(rq_iso_health)
    RQ_ABI_ENTRY(rq_iso_harmonic_axis)
    RQ_ABI_ENTRY(rq_iso_harmonic_metrics)
    RQ_ABI_ENTRY(rq_iso_harmonic_result)
    RQ_ABI_ENTRY(rq_iso_rate_request)
    RQ_ABI_ENTRY(rq_iso_channel_report)
    RQ_ABI_ENTRY(rq_iso_report)
    RQ_ABI_ENTRY(rq_run_options)
    RQ_ABI_ENTRY(rq_seat_rating)
    RQ_ABI_ENTRY(rq_batch_options)
    RQ_ABI_ENTRY(rq_batch_report)
    RQ_ABI_ENTRY(rq_optimize_report)
    RQ_ABI_ENTRY(rq_overall_progress)
    RQ_ABI_ENTRY(rq_overall_estimate)
    RQ_ABI_ENTRY(rq_overall_options)
    RQ_ABI_ENTRY(rq_overall_row)
    RQ_ABI_ENTRY(rq_overall_stats)
    RQ_ABI_ENTRY(rq_report_options)
};

size_t rq_abi_sizeof(const char *type)
{
    for (size_t i = 0; type && i < sizeof abi_sizes / sizeof abi_sizes[0]; i++)
        if (!strcmp(abi_sizes[i].name, type)) return abi_sizes[i].size;
    return 0;
}
