/*
 * mem.h — the one allocator every rideq module goes through (not installed).
 *
 * rq_malloc/rq_calloc/rq_realloc/rq_free wrap the C library so that tests can
 * make the N-th allocation fail (rq_alloc_fail_at) and check that every path
 * unwinds cleanly.  The arena hands out memory that lives until it is freed
 * as a whole; the front end keeps syntax trees and message text in one.
 */
#ifndef RQ_MEM_H
#define RQ_MEM_H

#include <stddef.h>

void *rq_malloc(size_t n);
void *rq_calloc(size_t count, size_t size);
void *rq_realloc(void *p, size_t n);
void rq_free(void *p);
/* A rq_malloc'ed copy of a NUL-terminated string (NULL for NULL or on
 * out-of-memory). */
char *rq_strdup(const char *s);
/* rq_malloc of count * size bytes (at least 1), NULL on out-of-memory or
 * when the product does not fit in a size_t.  The one checked array
 * allocation: every module sizes its arrays through it. */
void *rq_malloc_array(size_t count, size_t size);

/* Make the n-th allocation from now fail (n >= 1); 0 disables injection.
 * rq_alloc_count() counts allocations attempted since the last call to
 * rq_alloc_fail_at.  Both counters are atomic, so allocations from worker
 * threads are counted safely (the N-th is the N-th in whatever order the
 * threads reach the allocator). */
void rq_alloc_fail_at(long n);
long rq_alloc_count(void);

typedef struct rq_arena rq_arena;
rq_arena *rq_arena_new(void);
void rq_arena_free(rq_arena *a); /* NULL is a no-op */
/* Zeroed, 16-byte aligned block; NULL on out-of-memory. */
void *rq_arena_alloc(rq_arena *a, size_t n);

#endif
