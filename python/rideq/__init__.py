"""rideq: helicopter ride quality per ISO 2631-1, from Python.

A ctypes binding of librideq.so (rideq.h); NumPy is its only dependency.

    import rideq
    st = rideq.load("examples/helicopter/study.yaml", set={"study.m_msa": 20})
    with st.run() as res:
        print(res["msa"].pi, res["msa"].seats["CBN1R"].a_v)

rideq.load reads any rideq document: a network gives a Network (state
space, modes, dynamic stiffness, FRF), a study a Study (run, FRF), a plant
a Plant (FRF, export), anything else a checked Document.  Bad input raises
rideq.Error, whose .diagnostics hold every diagnostic (file, line, column,
code, message, notes) and whose str() is what the rideq command prints.
rideq.iso has the ISO 2631 weightings, filters and metrics for NumPy arrays.

Units are SI throughout (m/s^2, s, Hz, N, kg).  Every object holding a C
handle frees it on close(), at the end of a `with` block or when garbage
collected.  Calls release the GIL: threads run studies in parallel (each
load makes its own session; sessions are never shared).

At import the BLAS is set to one thread (rq_blas_set_threads(1)), as the
rideq command does, so that results are the same doubles as the command's
on every machine; blas_set_threads(n) changes it.
"""
from . import _lib
from ._core import Diagnostic, Error, Note, NumericError, LIMITS
from ._lib import lib
from .network import Mode, Network, NetworkFRF, StateSpace
from .study import (BatchReport, ConfigResult, Document, FRFTable, OptimizeReport, Overall, OverallRow, Plant,
                    Results, SeatResult, Study, batch, optimize, sweep)
from . import iso
from ._core import Session as _Session
import ctypes as _ctypes

__all__ = ["version", "version_number", "load", "check", "kind", "Error", "NumericError", "Diagnostic", "Note",
           "Network", "StateSpace", "Mode", "NetworkFRF", "Study", "Results", "ConfigResult", "SeatResult",
           "Overall", "OverallRow", "Plant", "Document", "FRFTable", "sweep", "optimize", "batch", "BatchReport",
           "OptimizeReport", "iso", "blas_set_threads", "library_path"]

library_path = _lib.path
__version__ = _lib.s(lib.rq_version())


def version():
    """The library's version string (rq_version), e.g. "0.1.0"."""
    return _lib.s(lib.rq_version())


def version_number():
    """major * 10000 + minor * 100 + patch (rq_version_number)."""
    return lib.rq_version_number()


def blas_set_threads(n):
    """Threads the BLAS (OpenBLAS) uses, process-wide; returns the previous
    count (0 when unknown).  rideq's own loops run on threads of their own:
    1 keeps results the same bytes on every machine."""
    return lib.rq_blas_set_threads(int(n))


blas_set_threads(1)


def kind(path, limits=None):
    """The `kind:` of a document ("network", "study", "plant", ...)."""
    with _Session(limits) as s:
        k = lib.rq_document_kind(s.handle, _lib.b(path))
        if k is None:
            raise s.error()
        return _lib.s(k)


def check(path, set=None, limits=None, max_errors=None):
    """Validate a document as `rideq check` does (a study with sweep:,
    population: or optimize: also elaborates them); returns its warnings,
    raises rideq.Error with every diagnostic."""
    with _Session(limits, max_errors) as s:
        if set:
            k = lib.rq_document_kind(s.handle, _lib.b(path))
            if k is None:
                raise s.error()
            s.set_overrides(path, set, study=k == b"study")
        st = lib.rq_check_file(s.handle, _lib.b(path))
        if st != 0 or s.error_count():
            raise s.error(st if st else None)
        if set and s.check_overrides():
            raise s.error()
        warnings = s.warnings()
        k = lib.rq_document_kind(s.handle, _lib.b(path))
        if k == b"study" and any(lib.rq_document_has_key(s.handle, _lib.b(path), key)
                                 for key in (b"sweep", b"population", b"optimize")):
            with _Session(limits, max_errors) as bs:
                out = _ctypes.c_void_p()
                if lib.rq_batch_load(bs.handle, _lib.b(path), _ctypes.byref(out)) != 0:
                    raise bs.error()
                lib.rq_batch_free(out.value)
        return warnings


def load(path, set=None, limits=None, max_errors=None):
    """Load and check any rideq document: a Network (kind: network,
    compiled), a Study (kind: study, elaborated), a Plant (kind: plant) or a
    Document.  set: parameter overrides {PATH: number or expression} with
    the paths of `rideq run --set` (study.P, loads.P, device.NAME.P, ...),
    which name documents by their role in a study: the library refuses them
    for a plant or network loaded alone ("needs a study");
    limits: {"dofs": N, ...}; max_errors: errors kept (20).  Raises
    rideq.Error carrying every diagnostic."""
    k = kind(path, limits)
    if k == "network":
        return Network.load(path, set, limits, max_errors)
    if k == "study":
        return Study.load(path, set, limits, max_errors)
    warnings = check(path, set, limits, max_errors)
    cls = Plant if k == "plant" else Document
    return cls(path, k, warnings, set, limits, max_errors)
