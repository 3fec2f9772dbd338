/*
 * atomic.c — how outputs reach the disk: temp file + fsync + rename (see
 * atomic.h), and the check that an output path is somewhere a command may
 * write (not empty, not the root, not a file the run read).
 */
#include "atomic.h"
#include "mem.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

char *rq_tmp_path(const char *path)
{
    size_t n = strlen(path) + 32;
    char *tmp = rq_malloc(n);
    if (!tmp) {
        errno = ENOMEM;
        return NULL;
    }
    snprintf(tmp, n, "%s.tmp.%ld", path, (long)getpid());
    return tmp;
}

FILE *rq_atomic_open(rq_atomic *a, const char *path)
{
    memset(a, 0, sizeof *a);
    a->path = rq_strdup(path);
    a->tmp = rq_tmp_path(path);
    if (!a->path || !a->tmp) {
        rq_atomic_abort(a);
        errno = ENOMEM;
        return NULL;
    }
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

/* path made absolute without following a final component that does not
 * exist yet: realpath of the file, else of its parent + its name.  NULL
 * when the parent does not resolve either (malloc'ed). */
static char *resolve(const char *path)
{
    char *r = realpath(path, NULL);
    if (r) return r;
    size_t n = strlen(path);
    while (n > 1 && path[n - 1] == '/') n--;
    const char *slash = NULL;
    for (size_t k = n; k-- > 0;)
        if (path[k] == '/') {
            slash = path + k;
            break;
        }
    char *dir = slash ? strndup(path, slash == path ? 1 : (size_t)(slash - path)) : strdup(".");
    char *parent = dir ? realpath(dir, NULL) : NULL;
    free(dir);
    if (!parent) return NULL;
    const char *name = slash ? slash + 1 : path;
    size_t pn = strlen(parent), nn = (size_t)(path + n - name);
    char *out = malloc(pn + nn + 2);
    if (out) snprintf(out, pn + nn + 2, "%s%s%.*s", parent, pn > 1 ? "/" : "", (int)nn, name);
    free(parent);
    return out;
}

rq_status rq_output_check(const char *path, size_t ninputs, const char *const *inputs, char *err, size_t errlen)
{
    if (errlen) err[0] = '\0';
    if (!path || !path[0]) {
        snprintf(err, errlen, "the output path is empty");
        return RQ_ERR_INPUT;
    }
    char *abs = resolve(path);
    /* a parent that does not exist yet is created by the writer: nothing
     * there can be an input, and only the root needs refusing */
    if (abs && !strcmp(abs, "/")) {
        snprintf(err, errlen, "the output '%s' is the filesystem root", path);
        free(abs);
        return RQ_ERR_INPUT;
    }
    struct stat o;
    rq_status rc = RQ_OK;
    if (stat(path, &o) == 0 && !S_ISDIR(o.st_mode)) {
        for (size_t k = 0; k < ninputs && rc == RQ_OK; k++) {
            struct stat i;
            if (!inputs[k] || stat(inputs[k], &i) != 0 || i.st_dev != o.st_dev || i.st_ino != o.st_ino) continue;
            snprintf(err, errlen, "the output '%s' (%s) is the input '%s' of this run: not overwritten", path,
                     abs ? abs : path, inputs[k]);
            rc = RQ_ERR_INPUT;
        }
    }
    free(abs);
    return rc;
}

static const char *const run_names[] = {"results.json", "seats.csv", "harmonics.csv", "contacts.csv", "criteria.csv", "overall.csv",
                                        "report.html", "results.partial.json", "plots", NULL};
static const char *const sweep_names[] = {"sweep.csv", "sweep.json", "population.csv", "population.json",
                                          "manifest.json", "report.html", "points", "plots", NULL};
static const char *const optimize_names[] = {"optimize.json", "optimize-history.csv", "report.html", "plots", NULL};

const char *const *rq_output_names(const char *command)
{
    if (!command) return NULL;
    if (!strcmp(command, "run")) return run_names;
    if (!strcmp(command, "sweep")) return sweep_names;
    if (!strcmp(command, "optimize")) return optimize_names;
    return NULL;
}

rq_status rq_outdir_check(const char *dir, const char *command, size_t ninputs, const char *const *inputs,
                          char *err, size_t errlen)
{
    rq_status rc = rq_output_check(dir, ninputs, inputs, err, errlen);
    const char *const *names = rq_output_names(command);
    for (size_t k = 0; rc == RQ_OK && names && names[k]; k++) {
        size_t n = strlen(dir) + strlen(names[k]) + 2;
        char *p = malloc(n);
        if (!p) {
            snprintf(err, errlen, "out of memory");
            return RQ_ERR_NOMEM;
        }
        snprintf(p, n, "%s/%s", dir, names[k]);
        rc = rq_output_check(p, ninputs, inputs, err, errlen);
        free(p);
    }
    return rc;
}

/* ---- a result directory as one set ------------------------------------- */

#define LOCK_NAME ".rideq-lock"
#define MANIFEST_NAME ".rideq-manifest"
#define PREVIOUS_NAME ".rideq-previous" /* in a staging directory: the set it replaces */
#define STAGING_PREFIX ".rideq-staging-"
#define MANIFEST_HEAD "rideq-manifest 1\n"

struct rq_outset {
    char *dir;     /* the result directory */
    char *staging; /* dir/.rideq-staging-PID */
    char *lock;    /* dir/.rideq-lock */
    int lock_fd;
};

/* Lock dir/.rideq-lock without blocking.  The holder removes the file when
 * it is done (no lock file is left in a result directory), so a lock taken
 * on a file that was removed meanwhile is no lock: the inode locked must
 * still be the one at the path, else try again.  The fd, or -1 (errno;
 * EWOULDBLOCK when another process holds it). */
static int lock_take(const char *path)
{
    for (int tries = 0; tries < 100; tries++) {
        int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0) return -1;
        struct stat a, b;
        if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
            int e = errno;
            close(fd);
            errno = e;
            return -1;
        }
        if (fstat(fd, &a) == 0 && stat(path, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) return fd;
        close(fd);
    }
    errno = EAGAIN;
    return -1;
}

static char *join(const char *a, const char *b)
{
    size_t n = strlen(a) + strlen(b) + 2;
    char *p = rq_malloc(n);
    if (p) snprintf(p, n, "%s/%s", a, b);
    return p;
}

/* The names a manifest lists, one per line after its head ("plots/x.svg"),
 * each followed by its size; NULL-terminated, malloc'ed (none: an empty
 * list; no manifest: NULL with errno ENOENT). */
static char **manifest_read(const char *path, size_t *n)
{
    *n = 0;
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    char line[PATH_MAX + 64];
    size_t cap = 16;
    char **v = rq_malloc(cap * sizeof *v);
    if (!v || !fgets(line, sizeof line, f) || strcmp(line, MANIFEST_HEAD) != 0) {
        rq_free(v);
        fclose(f);
        errno = EINVAL;
        return NULL;
    }
    while (fgets(line, sizeof line, f)) {
        char *sp = strrchr(line, ' ');
        /* a name never starts with '/' or holds "..": the manifest only ever
         * names files below dir, whoever edited it */
        if (!sp || line[0] == '/' || strstr(line, "..")) continue;
        *sp = '\0';
        if (*n + 2 > cap) {
            char **w = rq_realloc(v, (cap *= 2) * sizeof *v);
            if (!w) break;
            v = w;
        }
        size_t k = strlen(line);
        if (!(v[*n] = rq_malloc(k + 1))) break;
        memcpy(v[(*n)++], line, k + 1);
    }
    v[*n] = NULL;
    fclose(f);
    return v;
}

static void names_free(char **v, size_t n)
{
    for (size_t k = 0; v && k < n; k++) rq_free(v[k]);
    rq_free(v);
}

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The regular files below dir, one level of subdirectories deep (plots/),
 * as relative names, sorted.  0 or -1 (errno). */
static int list_files(const char *dir, const char *sub, char ***v, size_t *n, size_t *cap)
{
    char *path = sub ? join(dir, sub) : NULL;
    DIR *d = opendir(sub ? path : dir);
    if (!d) {
        rq_free(path);
        return -1;
    }
    int rc = 0;
    for (struct dirent *e; rc == 0 && (e = readdir(d));) {
        if (e->d_name[0] == '.') continue; /* ., .., and rideq's own dot files */
        size_t k = (sub ? strlen(sub) + 1 : 0) + strlen(e->d_name) + 1;
        char *name = rq_malloc(k);
        if (!name) {
            rc = -1;
            break;
        }
        snprintf(name, k, "%s%s%s", sub ? sub : "", sub ? "/" : "", e->d_name);
        char *full = join(dir, name);
        struct stat st;
        if (!full || lstat(full, &st) != 0) rc = -1;
        rq_free(full);
        if (rc == 0 && S_ISDIR(st.st_mode) && !sub) {
            rc = list_files(dir, name, v, n, cap);
            rq_free(name);
            continue;
        }
        if (rc != 0 || !S_ISREG(st.st_mode)) {
            rq_free(name);
            continue;
        }
        if (*n + 2 > *cap) {
            char **w = rq_realloc(*v, (*cap *= 2) * sizeof **v);
            if (!w) {
                rq_free(name);
                rc = -1;
                break;
            }
            *v = w;
        }
        (*v)[(*n)++] = name;
        (*v)[*n] = NULL;
    }
    closedir(d);
    rq_free(path);
    return rc;
}

/* Publish a complete staging directory (it holds its manifest), in steps
 * that a later run can redo after a kill at any point (recover):
 *   1. the visible manifest moves into the staging directory as the record
 *      of the previous set (from here until step 4 no set is declared
 *      complete);
 *   2. each file of the new set is renamed into dir (one already moved by
 *      an interrupted publish is in place);
 *   3. the files of the previous set that the new one does not have are
 *      removed (only regular files rideq listed, never anything else);
 *   4. the new manifest is renamed into dir: the set is complete. */
static int publish(const char *dir, const char *staging)
{
    char *sman = join(staging, MANIFEST_NAME), *dman = join(dir, MANIFEST_NAME);
    char *sprev = join(staging, PREVIOUS_NAME);
    size_t nnew = 0, nold = 0;
    char **now = sman ? manifest_read(sman, &nnew) : NULL;
    int rc = now && sprev && dman ? 0 : -1;
    if (rc == 0 && rename(dman, sprev) != 0 && errno != ENOENT) rc = -1;
    char **old = rc == 0 ? manifest_read(sprev, &nold) : NULL;
    for (size_t k = 0; rc == 0 && k < nnew; k++) {
        char *from = join(staging, now[k]), *to = join(dir, now[k]);
        const char *slash = strchr(now[k], '/');
        if (from && to && slash) { /* plots/: the directory may be new */
            char *sub = join(dir, now[k]);
            if (sub) sub[strlen(dir) + 1 + (size_t)(slash - now[k])] = '\0';
            if (!sub || (mkdir(sub, 0777) != 0 && errno != EEXIST)) rc = -1;
            rq_free(sub);
        }
        if (rc == 0 && (!from || !to || (rename(from, to) != 0 && errno != ENOENT))) rc = -1;
        rq_free(from);
        rq_free(to);
    }
    for (size_t k = 0; rc == 0 && k < nold; k++) {
        int kept = 0;
        for (size_t j = 0; j < nnew && !kept; j++) kept = !strcmp(old[k], now[j]);
        char *p = kept ? NULL : join(dir, old[k]);
        struct stat st;
        if (p && lstat(p, &st) == 0 && S_ISREG(st.st_mode)) unlink(p);
        rq_free(p);
    }
    if (rc == 0 && rename(sman, dman) != 0) rc = -1;
    int e = errno;
    names_free(now, nnew);
    names_free(old, nold);
    rq_free(sman);
    rq_free(dman);
    rq_free(sprev);
    errno = e;
    return rc;
}

/* Remove a staging directory and everything in it, dot files included (a
 * run killed while writing its manifest leaves ".rideq-manifest.tmp.PID"):
 * regular files and symbolic links are unlinked, subdirectories emptied the
 * same way down to depth levels, then removed. */
static void tree_remove(const char *path, int depth)
{
    DIR *d = opendir(path);
    if (d) {
        for (struct dirent *e; (e = readdir(d));) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
            char *p = join(path, e->d_name);
            struct stat st;
            if (p && lstat(p, &st) == 0) {
                if (S_ISDIR(st.st_mode)) {
                    if (depth > 0) tree_remove(p, depth - 1);
                } else {
                    unlink(p);
                }
            }
            rq_free(p);
        }
        closedir(d);
    }
    rmdir(path);
}

static void staging_remove(const char *staging) { tree_remove(staging, 3); }

/* Under the lock no other writer is alive, so a staging directory left in
 * dir is a killed run's: finish it when it was complete (its manifest was
 * written), else drop it. */
static void recover(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return;
    for (struct dirent *e; (e = readdir(d));) {
        if (strncmp(e->d_name, STAGING_PREFIX, strlen(STAGING_PREFIX)) != 0) continue;
        char *st = join(dir, e->d_name), *m = st ? join(st, MANIFEST_NAME) : NULL;
        if (m && access(m, F_OK) == 0) publish(dir, st);
        if (st) staging_remove(st);
        rq_free(m);
        rq_free(st);
    }
    closedir(d);
}

rq_outset *rq_outset_begin(const char *dir, char *err, size_t errlen)
{
    if (errlen) err[0] = '\0';
    rq_outset *o = rq_malloc(sizeof *o);
    char *lock = NULL;
    if (!o) goto nomem;
    o->lock_fd = -1;
    o->dir = rq_malloc(strlen(dir) + 1);
    char pid[32];
    snprintf(pid, sizeof pid, STAGING_PREFIX "%ld", (long)getpid());
    if (o->dir) strcpy(o->dir, dir);
    o->staging = join(dir, pid);
    o->lock = lock = join(dir, LOCK_NAME);
    if (!o->dir || !o->staging || !lock) goto nomem;
    if (rq_mkdir_p(dir) != 0) {
        snprintf(err, errlen, "cannot create '%s': %s", dir, strerror(errno));
        goto fail;
    }
    o->lock_fd = lock_take(lock);
    if (o->lock_fd < 0) {
        int busy = errno == EWOULDBLOCK;
        snprintf(err, errlen, busy ? "another rideq is writing into '%s' (it holds '%s'): not written"
                                   : "cannot lock '%s' ('%s'): %s", dir, lock, strerror(errno));
        if (busy) errno = EBUSY;
        goto fail;
    }
    recover(dir);
    if (mkdir(o->staging, 0777) != 0) {
        snprintf(err, errlen, "cannot create '%s': %s", o->staging, strerror(errno));
        goto fail;
    }
    return o;
nomem:
    snprintf(err, errlen, "out of memory");
    errno = ENOMEM;
fail:;
    int e = errno;
    if (o) {
        if (o->lock_fd >= 0) {
            unlink(lock);
            close(o->lock_fd);
        }
        rq_free(o->dir);
        rq_free(o->staging);
        rq_free(o);
    }
    rq_free(lock);
    errno = e;
    return NULL;
}

const char *rq_outset_dir(const rq_outset *o) { return o->staging; }

/* The staging manifest: every file with its size, sorted; written (and
 * synced) last, so that its presence says the staged set is complete. */
static int manifest_write(const char *staging)
{
    size_t n = 0, cap = 16;
    char **v = rq_malloc(cap * sizeof *v);
    if (!v) return -1;
    v[0] = NULL;
    int rc = list_files(staging, NULL, &v, &n, &cap);
    if (rc == 0) qsort(v, n, sizeof *v, cmp_names);
    char *m = join(staging, MANIFEST_NAME);
    rq_atomic a;
    FILE *f = rc == 0 && m ? rq_atomic_open(&a, m) : NULL;
    if (!f) rc = -1;
    if (f) fputs(MANIFEST_HEAD, f);
    for (size_t k = 0; f && k < n; k++) {
        char *p = join(staging, v[k]);
        struct stat st;
        if (!p || stat(p, &st) != 0) rc = -1;
        else fprintf(f, "%s %lld\n", v[k], (long long)st.st_size);
        rq_free(p);
    }
    if (f && rc != 0) rq_atomic_abort(&a);
    else if (f && rq_atomic_commit(&a) != 0) rc = -1;
    int e = errno;
    rq_free(m);
    names_free(v, n);
    errno = e;
    return rc;
}

/* The staged files were each synced by rq_atomic_commit; their directory
 * entries are synced here so that the renames of publish see them. */
static void sync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        fsync(fd);
        close(fd);
    }
}

rq_status rq_outset_commit(rq_outset *o, char *err, size_t errlen)
{
    if (errlen) err[0] = '\0';
    int rc = manifest_write(o->staging);
    if (rc == 0) sync_dir(o->staging);
    if (rc == 0) rc = publish(o->dir, o->staging);
    if (rc == 0) sync_dir(o->dir);
    int e = errno;
    if (rc != 0) snprintf(err, errlen, "cannot make the results in '%s' visible: %s", o->dir, strerror(e));
    rq_outset_abort(o);
    errno = e;
    return rc == 0 ? RQ_OK : RQ_ERR_IO;
}

void rq_outset_abort(rq_outset *o)
{
    if (!o) return;
    staging_remove(o->staging);
    unlink(o->lock); /* while still held: see lock_take */
    close(o->lock_fd);
    rq_free(o->dir);
    rq_free(o->staging);
    rq_free(o->lock);
    rq_free(o);
}
