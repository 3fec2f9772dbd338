/*
 * atomic.h — all-or-nothing result files (not installed).  rq_atomic_open,
 * commit and abort are public (rideq.h, "writing outputs"); the directory
 * helper below is internal.
 */
#ifndef RQ_ATOMIC_H
#define RQ_ATOMIC_H

#include "rideq.h"

/* "<path>.tmp.<pid>", rq_malloc'ed: the name every writer of rideq writes
 * under before renaming into place (NULL with errno ENOMEM). */
char *rq_tmp_path(const char *path);

/* Create dir and its missing parents (mkdir -p); 0, or -1 with errno. */
int rq_mkdir_p(const char *dir);

#endif
