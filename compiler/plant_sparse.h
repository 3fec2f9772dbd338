/*
 * plant_sparse.h — the `sparse:` source of a `kind: plant` (not installed):
 * sparse M, C, K from Matrix Market coordinate files with a DOF map
 * (compiler/plant_sparse.c, docs/studies.md "Sparse plants").
 */
#ifndef RQ_PLANT_SPARSE_H
#define RQ_PLANT_SPARSE_H

#include "front.h"
#include "matread.h"
#include "plant.h"

/* Fill p (form RQ_PLANT_SPARSE) from the `sparse:` mapping src of doc and
 * the document's `grids:` and `channels:`; 0, or -1 after positioned
 * errors (s->oom set when memory ran out). */
int rq_plant_source_sparse(rq_session *s, const rq_doc *doc, const rq_node *src, rq_plant *p);

/* The error of a NASTRAN reader (compiler/nastran.h) at the data file's
 * line and column when it has them, with the YAML field at as context,
 * else at the field (compiler/plantc.c). */
void rq_nastran_error(rq_session *s, const char *path, const rq_node *at, const char *what, const rq_read_err *e);

#endif
