/*
 * test_atomic.c — runtime/atomic.c: a committed file replaces the old one
 * in full, an aborted or failed one leaves the old one and no temporary,
 * and an allocation failure inside rq_atomic_open creates and removes
 * nothing; rq_output_check refuses the empty path, the root and an input
 * (by inode: through a symbolic or hard link too); a result set
 * (rq_outset_*) replaces the previous one whole, removes only the files the
 * previous manifest listed, leaves it as it was on abort, and rolls a killed
 * writer's complete staging forward.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"
#include "mem.h"

static char dir[64];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/rq-atomic-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    DIR *d = opendir(dir);
    struct dirent *e;
    char p[sizeof dir + 260];
    while (d && (e = readdir(d)))
        if (e->d_name[0] != '.') {
            snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
            remove(p);
        }
    if (d) closedir(d);
    return rmdir(dir);
}

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static int has(const char *path, const char *text)
{
    char buf[256] = "";
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strcmp(buf, text) == 0;
}

static size_t entries(void)
{
    size_t n = 0;
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (e->d_name[0] != '.') n++;
    if (d) closedir(d);
    return n;
}

static void test_commit_and_abort(void **state)
{
    (void)state;
    char path[128];
    snprintf(path, sizeof path, "%s/results.json", dir);
    put(path, "old");
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    assert_non_null(f);
    fputs("half", f);
    assert_true(has(path, "old")); /* nothing visible before the commit */
    rq_atomic_abort(&a);
    assert_true(has(path, "old"));
    assert_int_equal(entries(), 1);
    f = rq_atomic_open(&a, path);
    assert_non_null(f);
    fputs("new", f);
    assert_int_equal(rq_atomic_commit(&a), 0);
    assert_true(has(path, "new"));
    assert_int_equal(entries(), 1);
}

static void test_open_fails_cleanly(void **state)
{
    (void)state;
    char path[128];
    snprintf(path, sizeof path, "%s/no-such-dir/results.json", dir);
    rq_atomic a;
    errno = 0;
    assert_null(rq_atomic_open(&a, path));
    assert_int_equal(errno, ENOENT);
    assert_null(a.tmp);
    assert_null(a.path);
}

/* Either allocation of rq_atomic_open failing: NULL with ENOMEM, nothing
 * created, the existing file untouched, and the handle left empty so that a
 * second abort is harmless.  (The temporary name's block is not written
 * before that failure: abort must then remove nothing.  glibc overwrites the
 * start of a freed block with its own pointers, so a stale path cannot be
 * planted from here; valgrind's leakcheck run reports such a read.) */
static void test_alloc_failures(void **state)
{
    (void)state;
    char path[128];
    snprintf(path, sizeof path, "%s/results.json", dir);
    put(path, "good");
    for (long k = 1; k <= 2; k++) {
        rq_atomic a;
        errno = 0;
        rq_alloc_fail_at(k);
        FILE *f = rq_atomic_open(&a, path);
        rq_alloc_fail_at(0);
        assert_null(f);
        assert_int_equal(errno, ENOMEM);
        assert_null(a.tmp);
        assert_null(a.path);
        assert_null(a.f);
        rq_atomic_abort(&a);
        assert_true(has(path, "good"));
        assert_int_equal(entries(), 1);
    }
}

static void test_output_check(void **state)
{
    (void)state;
    char in[128], sym[128], hard[128], fresh[128], err[512];
    snprintf(in, sizeof in, "%s/plant.yaml", dir);
    snprintf(sym, sizeof sym, "%s/sym.yaml", dir);
    snprintf(hard, sizeof hard, "%s/hard.yaml", dir);
    snprintf(fresh, sizeof fresh, "%s/out.mat", dir);
    put(in, "kind: plant");
    assert_int_equal(symlink(in, sym), 0);
    assert_int_equal(link(in, hard), 0);
    const char *inputs[] = {in};
    assert_int_equal(rq_output_check("", 1, inputs, err, sizeof err), RQ_ERR_INPUT);
    assert_string_equal(err, "the output path is empty");
    assert_int_equal(rq_output_check("/", 1, inputs, err, sizeof err), RQ_ERR_INPUT);
    assert_int_equal(rq_output_check("//.", 1, inputs, err, sizeof err), RQ_ERR_INPUT);
    assert_non_null(strstr(err, "filesystem root"));
    assert_int_equal(rq_output_check(in, 1, inputs, err, sizeof err), RQ_ERR_INPUT);
    assert_int_equal(rq_output_check(sym, 1, inputs, err, sizeof err), RQ_ERR_INPUT);
    assert_int_equal(rq_output_check(hard, 1, inputs, err, sizeof err), RQ_ERR_INPUT);
    assert_non_null(strstr(err, "is the input"));
    assert_int_equal(rq_output_check(fresh, 1, inputs, err, sizeof err), RQ_OK);
    assert_int_equal(rq_output_check(dir, 1, inputs, err, sizeof err), RQ_OK);
    assert_int_equal(rq_output_check("no/such/dir/x", 1, inputs, err, sizeof err), RQ_OK);
    remove(sym);
    remove(hard);
    remove(in);
}

/* One staged set: the files named, each holding its name. */
static void stage(rq_outset *o, const char *const *names)
{
    char p[256];
    snprintf(p, sizeof p, "%s/plots", rq_outset_dir(o));
    mkdir(p, 0777);
    for (size_t k = 0; names[k]; k++) {
        snprintf(p, sizeof p, "%s/%s", rq_outset_dir(o), names[k]);
        put(p, names[k]);
    }
}

static int in_set(const char *sub, const char *name)
{
    char p[256];
    snprintf(p, sizeof p, "%s/%s/%s", dir, sub, name);
    return has(p, name);
}

static void test_outset(void **state)
{
    (void)state;
    char d[128], err[512], p[256];
    snprintf(d, sizeof d, "%s/set", dir);
    const char *first[] = {"results.json", "overall.csv", "plots/a.svg", "plots/b.svg", NULL};
    const char *second[] = {"results.json", "plots/a.svg", NULL};
    rq_outset *o = rq_outset_begin(d, err, sizeof err);
    assert_non_null(o);
    /* a second writer is refused while the first holds the lock */
    errno = 0;
    assert_null(rq_outset_begin(d, err, sizeof err));
    assert_int_equal(errno, EBUSY);
    assert_non_null(strstr(err, "another rideq is writing into"));
    stage(o, first);
    assert_int_equal(rq_outset_commit(o, err, sizeof err), RQ_OK);
    for (size_t k = 0; first[k]; k++) assert_true(in_set("set", first[k]));
    snprintf(p, sizeof p, "%s/mine.txt", d);
    put(p, "mine.txt");
    /* an aborted set changes nothing */
    o = rq_outset_begin(d, err, sizeof err);
    assert_non_null(o);
    stage(o, second);
    rq_outset_abort(o);
    for (size_t k = 0; first[k]; k++) assert_true(in_set("set", first[k]));
    /* the next set removes what the first listed and it has not, only that */
    o = rq_outset_begin(d, err, sizeof err);
    assert_non_null(o);
    stage(o, second);
    assert_int_equal(rq_outset_commit(o, err, sizeof err), RQ_OK);
    assert_true(in_set("set", "results.json") && in_set("set", "plots/a.svg") && in_set("set", "mine.txt"));
    snprintf(p, sizeof p, "%s/overall.csv", d);
    assert_int_equal(access(p, F_OK), -1);
    snprintf(p, sizeof p, "%s/plots/b.svg", d);
    assert_int_equal(access(p, F_OK), -1);
    /* a killed writer's complete staging (manifest written, one file moved
     * already) is finished by the next writer; an incomplete one dropped */
    snprintf(p, sizeof p, "%s/.rideq-staging-999999", d);
    assert_int_equal(mkdir(p, 0777), 0);
    snprintf(p, sizeof p, "%s/.rideq-staging-999999/.rideq-manifest", d);
    put(p, "rideq-manifest 1\nresults.json 12\nseats.csv 9\n");
    snprintf(p, sizeof p, "%s/.rideq-staging-999999/seats.csv", d);
    put(p, "seats.csv");
    snprintf(p, sizeof p, "%s/.rideq-staging-999998", d);
    assert_int_equal(mkdir(p, 0777), 0);
    snprintf(p, sizeof p, "%s/.rideq-staging-999998/results.json", d);
    put(p, "half");
    o = rq_outset_begin(d, err, sizeof err);
    assert_non_null(o);
    assert_true(in_set("set", "seats.csv") && in_set("set", "results.json"));
    snprintf(p, sizeof p, "%s/plots/a.svg", d);
    assert_int_equal(access(p, F_OK), -1); /* not in the finished set */
    snprintf(p, sizeof p, "%s/.rideq-staging-999998", d);
    assert_int_equal(access(p, F_OK), -1);
    snprintf(p, sizeof p, "%s/.rideq-staging-999999", d);
    assert_int_equal(access(p, F_OK), -1);
    rq_outset_abort(o);
    /* allocation failures: NULL, ENOMEM, the set as it was */
    for (long k = 1; k <= 5; k++) {
        rq_alloc_fail_at(k);
        o = rq_outset_begin(d, err, sizeof err);
        rq_alloc_fail_at(0);
        if (o) {
            rq_outset_abort(o);
            continue;
        }
        assert_int_equal(errno, ENOMEM);
        assert_true(in_set("set", "seats.csv") && in_set("set", "results.json"));
    }
    snprintf(p, sizeof p, "rm -rf '%s'", d);
    assert_int_equal(system(p), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_commit_and_abort),
        cmocka_unit_test(test_open_fails_cleanly),
        cmocka_unit_test(test_alloc_failures),
        cmocka_unit_test(test_output_check),
        cmocka_unit_test(test_outset),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
