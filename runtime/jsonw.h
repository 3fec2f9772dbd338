/*
 * jsonw.h — the streaming JSON writer (not installed).  Its interface is
 * public (rideq.h, "writing outputs"): the CLI and embedders write their
 * documents with the same number formatting as the library's results.
 */
#ifndef RQ_JSONW_H
#define RQ_JSONW_H

#include "rideq.h"

#endif
