/*
 * atomic.c — temp file + fsync + rename; see atomic.h.
 */
#include "atomic.h"
#include "mem.h"

#include <errno.h>
#include <sys/stat.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

FILE *rq_atomic_open(rq_atomic *a, const char *path)
{
    memset(a, 0, sizeof *a);
    size_t n = strlen(path);
    a->path = rq_malloc(n + 1);
    a->tmp = rq_malloc(n + 32);
    /* until the name is written, abort must not remove whatever the fresh
     * block happens to spell (a previous path, say) */
    if (a->tmp) a->tmp[0] = '\0';
    if (!a->path || !a->tmp) {
        rq_atomic_abort(a);
        errno = ENOMEM;
        return NULL;
    }
    memcpy(a->path, path, n + 1);
    snprintf(a->tmp, n + 32, "%s.tmp.%ld", path, (long)getpid());
    a->f = fopen(a->tmp, "w");
    if (!a->f) {
        int e = errno;
        rq_atomic_abort(a);
        errno = e;
        return NULL;
    }
    return a->f;
}

int rq_atomic_commit(rq_atomic *a)
{
    int ok = a->f != NULL;
    if (ok && fflush(a->f) != 0) ok = 0;
    if (ok && ferror(a->f)) ok = 0;
    if (ok && fsync(fileno(a->f)) != 0) ok = 0;
    if (a->f && fclose(a->f) != 0) ok = 0;
    a->f = NULL;
    if (ok && rename(a->tmp, a->path) != 0) ok = 0;
    if (!ok) {
        int e = errno;
        rq_atomic_abort(a);
        errno = e;
        return -1;
    }
    rq_free(a->tmp);
    rq_free(a->path);
    a->tmp = a->path = NULL;
    return 0;
}

void rq_atomic_abort(rq_atomic *a)
{
    if (a->f) fclose(a->f);
    if (a->tmp && a->tmp[0]) remove(a->tmp);
    rq_free(a->tmp);
    rq_free(a->path);
    memset(a, 0, sizeof *a);
}

int rq_mkdir_p(const char *dir)
{
    size_t n = strlen(dir);
    char *buf = rq_malloc(n + 1);
    if (!buf) {
        errno = ENOMEM;
        return -1;
    }
    memcpy(buf, dir, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] != '/' && buf[i] != '\0') continue;
        char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
            rq_free(buf);
            return -1;
        }
        buf[i] = c;
    }
    rq_free(buf);
    return 0;
}
