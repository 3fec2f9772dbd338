/*
 * status.c — the library's version at run time (rideq.h), so that a
 * program can compare the header it was built with (RIDEQ_VERSION_NUMBER)
 * against the librideq.so it runs with, and the names of the status codes.
 */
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
