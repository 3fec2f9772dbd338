/*
 * mem.c — allocation wrapper with failure injection, and a bump arena.
 * See mem.h.  Failure injection is process-global test machinery: its
 * counters are atomic so that threaded code under test stays race-free.
 */
#include "mem.h"

#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static atomic_long fail_at;    /* 0: never fail */
static atomic_long alloc_seen; /* allocations since rq_alloc_fail_at */

static int should_fail(void)
{
    long seen = atomic_fetch_add_explicit(&alloc_seen, 1, memory_order_relaxed) + 1;
    long at = atomic_load_explicit(&fail_at, memory_order_relaxed);
    return at > 0 && seen == at;
}

void rq_alloc_fail_at(long n)
{
    atomic_store(&alloc_seen, 0);
    atomic_store(&fail_at, n);
}

long rq_alloc_count(void) { return atomic_load(&alloc_seen); }

void *rq_malloc(size_t n)
{
    if (should_fail()) return NULL;
    return malloc(n ? n : 1);
}

void *rq_calloc(size_t count, size_t size)
{
    if (should_fail()) return NULL;
    return calloc(count ? count : 1, size ? size : 1);
}

void *rq_realloc(void *p, size_t n)
{
    if (should_fail()) return NULL;
    return realloc(p, n ? n : 1);
}

void rq_free(void *p) { free(p); }

void *rq_malloc_array(size_t count, size_t size)
{
    if (size && count > SIZE_MAX / size) return NULL;
    return rq_malloc(count * size);
}

char *rq_strdup(const char *s)
{
    if (!s) return NULL;
    size_t n = strlen(s) + 1;
    char *p = rq_malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

/* Arena: a chain of blocks; big requests get a block of their own. */
typedef struct block {
    struct block *next;
    size_t used, size;
    /* data follows, aligned by the union below */
} block;

struct rq_arena {
    block *head;
};

#define BLOCK_DATA(b) ((unsigned char *)(b) + ((sizeof(block) + 15u) & ~(size_t)15u))
#define BLOCK_HDR ((sizeof(block) + 15u) & ~(size_t)15u)
#define BLOCK_SIZE ((size_t)64 * 1024)

rq_arena *rq_arena_new(void)
{
    return rq_calloc(1, sizeof(rq_arena));
}

void rq_arena_free(rq_arena *a)
{
    if (!a) return;
    block *b = a->head;
    while (b) {
        block *next = b->next;
        rq_free(b);
        b = next;
    }
    rq_free(a);
}

void *rq_arena_alloc(rq_arena *a, size_t n)
{
    n = (n + 15u) & ~(size_t)15u;
    if (n == 0) n = 16;
    block *b = a->head;
    if (!b || b->size - b->used < n) {
        size_t size = n > BLOCK_SIZE / 4 ? n : BLOCK_SIZE;
        if (size > SIZE_MAX - BLOCK_HDR) return NULL;
        block *nb = rq_malloc(BLOCK_HDR + size);
        if (!nb) return NULL;
        nb->used = 0;
        nb->size = size;
        if (b && size != BLOCK_SIZE) {
            /* keep the partly used block at the head for small requests */
            nb->next = b->next;
            b->next = nb;
        } else {
            nb->next = b;
            a->head = nb;
        }
        b = nb;
    }
    void *p = BLOCK_DATA(b) + b->used;
    b->used += n;
    memset(p, 0, n);
    return p;
}
