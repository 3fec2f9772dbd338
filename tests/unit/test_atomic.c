/*
 * test_atomic.c — runtime/atomic.c: a committed file replaces the old one
 * in full, an aborted or failed one leaves the old one and no temporary,
 * and an allocation failure inside rq_atomic_open creates and removes
 * nothing.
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_commit_and_abort),
        cmocka_unit_test(test_open_fails_cleanly),
        cmocka_unit_test(test_alloc_failures),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
