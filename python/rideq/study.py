"""Studies, plants and their results (rideq.h, "studies", "overall rating",
"report", "batch")."""
import ctypes
import json
import os
import weakref
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np

from . import _lib
from ._core import (Error, Handle, NumericError, OK, ERR_NUMERIC, Session, check_status, errbuf)
from ._lib import lib

_dp = _lib.c_double_p
AXES = ("x", "y", "z")
_METHODS = {"auto": 0, "exhaustive": 1, "search": 2}


# ---- frequency-response tables (rq_model_frf) --------------------------------

@dataclass
class FRFTable:
    """Frequency responses of a plant or a study configuration (rideq frf):
    values[i] over frequency_hz for entry i, a unit force (N) or moment at
    input drives[i] and the response outputs[i] in quantities[i] per newton
    (displacement m/N, velocity m/s/N, acceleration m/s^2/N).  A study's
    outputs are "SEAT.x" ... "SEAT.z", accelerations at the rating points."""
    frequency_hz: np.ndarray
    drives: List[str]
    outputs: List[str]
    quantities: List[str]
    values: np.ndarray

    def __getitem__(self, key):
        """table[drive, output]: the complex response over frequency."""
        drive, output = key
        for i, (d, o) in enumerate(zip(self.drives, self.outputs)):
            if d == drive and o == output:
                return self.values[i]
        raise KeyError(key)

    @property
    def channels(self):
        return list(zip(self.drives, self.outputs))


def _model_frf(path, freq_hz, drive, config, set, limits, max_errors):
    f = np.ascontiguousarray(np.atleast_1d(np.asarray(freq_hz, dtype=float)))
    drives = [drive] if isinstance(drive, str) else list(drive)
    arr = (ctypes.c_char_p * max(len(drives), 1))(*[_lib.b(d) for d in drives])
    with Session(limits, max_errors) as s:
        if set:
            k = lib.rq_document_kind(s.handle, _lib.b(path))
            s.set_overrides(path, set, study=k == b"study")
        out = ctypes.c_void_p()
        err = errbuf()
        st = lib.rq_model_frf(s.handle, _lib.b(path), _lib.b(config), len(drives), arr, len(f), f.ctypes.data_as(_dp),
                              ctypes.byref(out), err, len(err))
        if st != OK:
            if s.error_count():
                raise s.error(st)
            check_status(st, err, path)
        t = out.value
    try:
        n, m = lib.rq_frf_table_count(t), lib.rq_frf_table_points(t)
        ds, os_, qs = [], [], []
        vals = np.zeros((n, m), dtype=complex)
        d, o, q = ctypes.c_char_p(), ctypes.c_char_p(), ctypes.c_char_p()
        re, im = _dp(), _dp()
        for i in range(n):
            lib.rq_frf_table_entry(t, i, ctypes.byref(d), ctypes.byref(o), ctypes.byref(q), ctypes.byref(re),
                                   ctypes.byref(im))
            ds.append(_lib.s(d.value))
            os_.append(_lib.s(o.value))
            qs.append(_lib.s(q.value))
            if m:
                vals[i] = np.ctypeslib.as_array(re, (m,)) + 1j * np.ctypeslib.as_array(im, (m,))
        return FRFTable(f, ds, os_, qs, vals)
    finally:
        lib.rq_frf_table_free(t)


class Document:
    """A checked document of any kind (loads, seat map, occupant, ...):
    path, kind and the warnings it gave."""

    def __init__(self, path, kind, warnings=(), set=None, limits=None, max_errors=None):
        self.path = path
        self.kind = kind
        self.warnings = list(warnings)
        self._set = dict(set or {})
        self._limits = limits
        self._max_errors = max_errors

    def __repr__(self):
        return "<rideq.%s %r (kind: %s)>" % (type(self).__name__, self.path, self.kind)


class Plant(Document):
    """A plant (kind: plant), checked; its frequency responses and state
    space export are computed from the file (with the overrides it was
    loaded with) on each call."""

    def frf(self, freq_hz, drive="all"):
        """Responses to a unit force at each input in drive (a name, a list,
        or "all"), every output in its declared quantity: an FRFTable."""
        return _model_frf(self.path, freq_hz, drive, None, self._set, self._limits, self._max_errors)

    def export(self, out_path, channels=None, v73=False):
        """Write the plant as a state space, OUT.mat (A B C D; MATLAB v5,
        v7.3 when v73) or OUT.mtx, with OUT.yaml reading it back; channels:
        names (list or comma-separated) of the inputs and outputs to keep."""
        if channels is not None and not isinstance(channels, str):
            channels = ",".join(channels)
        with Session(self._limits, self._max_errors) as s:
            s.set_overrides(self.path, self._set, study=False)
            err = errbuf()
            st = lib.rq_plant_export(s.handle, _lib.b(self.path), _lib.b(out_path), _lib.b(channels), int(bool(v73)),
                                     err, len(err))
            if st != OK:
                if s.error_count():
                    raise s.error(st)
                check_status(st, err, self.path)


# ---- results -----------------------------------------------------------------

@dataclass
class SeatResult:
    """One seat of one configuration: a_w (k-weighted r.m.s. per axis x, y,
    z, m/s^2), a_v (point vibration total value, m/s^2), the ISO 2631-1
    C.2.3 comfort classes a_v falls in, vdv (m/s^1.75, for the exposure),
    vdv_rel (to the baseline), crest_factor, and acceleration: the complex
    peak acceleration (m/s^2) at the rating point, shape (harmonics, 3)."""
    name: str
    role: str
    occupied: bool
    a_w: np.ndarray
    a_v: float
    comfort: Tuple[str, ...]
    vdv: float
    vdv_rel: float
    crest_factor: float
    acceleration: np.ndarray


@dataclass
class ConfigResult:
    """One configuration: pi (performance index, paper Eq. 16, m/s^2),
    rcond_min (smallest reciprocal condition estimate of the coupled
    system over the harmonics), seats by name; failure: why it could not be
    evaluated (a partial result), else None."""
    name: str
    pi: Optional[float]
    rcond_min: Optional[float]
    seats: Dict[str, SeatResult]
    failure: Optional[str] = None


@dataclass
class OverallRow:
    """The overall rating for n_p seated passengers (paper Eq. 14-16): PI
    (m/s^2) smallest and largest over the seating distributions, with the
    passenger seats of each, mean and population std; distributions
    evaluated of total = C(N_s, n_p); exhaustive: over all of them."""
    n_p: int
    distributions: int
    total: float
    exhaustive: bool
    pi_min: float
    pi_max: float
    pi_mean: float
    pi_std: float
    seats_min: Tuple[str, ...]
    seats_max: Tuple[str, ...]


@dataclass
class Overall:
    """The overall rating (rq_overall_run): rows per configuration name, one
    per passenger count 0 ... N_s."""
    passengers: int
    crew: int
    exhaustive: bool
    interrupted: bool
    rows: Dict[str, List[OverallRow]]
    seconds: float
    distributions_evaluated: float


class Results(Handle):
    """What rq_study_run returns, copied into Python objects: harmonics_hz,
    configurations (ConfigResult by name), overall (Overall or None),
    complete (False for a partial result), overrides ([(path, value)]).
    The C results stay alive for json(), table(), write() and
    write_report() until close() (or the study is closed)."""
    _free = lib.rq_results_free

    def __init__(self, ptr, study, overall_ptr, overrides):
        self._own(ptr)
        self._study = study  # results borrow the study
        self._ov = None
        if overall_ptr:
            self._ov = overall_ptr
            self._ovfin = weakref.finalize(self, lib.rq_overall_free, overall_ptr)
            lib.rq_results_set_overall(ptr, overall_ptr)
        self.overrides = list(overrides)
        n = len(self.overrides)
        self._set_paths = (ctypes.c_char_p * max(n, 1))(*[_lib.b(p) for p, _ in self.overrides])
        self._set_values = (ctypes.c_double * max(n, 1))(*[v for _, v in self.overrides])
        lib.rq_results_set_overrides(ptr, n, self._set_paths, self._set_values)
        self.study = study.name
        self.harmonics_hz = np.array(study.harmonics_hz)
        self.baseline = study.baseline
        self.complete = bool(lib.rq_results_complete(ptr))
        self.configurations = {}
        nh = len(self.harmonics_hz)
        re, im = ctypes.c_double(), ctypes.c_double()
        sr = _lib.SeatRating()
        for c, cname in enumerate(study.configurations):
            why = lib.rq_results_failure(ptr, c)
            if why is not None:
                self.configurations[cname] = ConfigResult(cname, None, None, {}, _lib.s(why))
                continue
            seats = {}
            for k, sname in enumerate(study.seats):
                lib.rq_results_seat(ptr, c, k, ctypes.byref(sr))
                acc = np.zeros((nh, 3), dtype=complex)
                for h in range(nh):
                    for a in range(3):
                        lib.rq_results_acc(ptr, c, k, h, a, ctypes.byref(re), ctypes.byref(im))
                        acc[h, a] = complex(re.value, im.value)
                seats[sname] = SeatResult(sname, "crew" if study.crew[k] else "passenger", bool(sr.occupied),
                                          np.array(sr.a_w[:]), sr.a_v,
                                          tuple(_lib.s(sr.comfort[i]) for i in range(sr.ncomfort)), sr.vdv,
                                          sr.vdv_rel, sr.crest_factor, acc)
            self.configurations[cname] = ConfigResult(cname, lib.rq_results_pi(ptr, c), lib.rq_results_rcond(ptr, c),
                                                      seats)
        self.overall = self._overall(study) if overall_ptr else None

    def _overall(self, study):
        ov = self._ov
        rows = {}
        r = _lib.OverallRow()
        npass = lib.rq_overall_passenger_count(ov)
        crew = set(i for i, c in enumerate(study.crew) if c)
        for k in range(lib.rq_overall_config_count(ov)):
            conf = study.configurations[lib.rq_overall_config(ov, k)]
            lst = []
            for n_p in range(npass + 1):
                lib.rq_overall_get_row(ov, k, n_p, ctypes.byref(r))

                def names(mask):
                    return tuple(study.seats[i] for i in range(len(study.seats)) if i not in crew and mask[i])

                lst.append(OverallRow(r.n_p, r.distributions, r.total, bool(r.exhaustive), r.pi_min, r.pi_max,
                                      r.pi_mean, r.pi_std, names(r.seats_min), names(r.seats_max)))
            rows[conf] = lst
        st = _lib.OverallStats()
        lib.rq_overall_get_stats(ov, ctypes.byref(st))
        return Overall(npass, lib.rq_overall_crew_count(ov), bool(lib.rq_overall_exhaustive(ov)),
                       bool(lib.rq_overall_interrupted(ov)), rows, st.seconds, st.distributions)

    def close(self):
        fin = getattr(self, "_ovfin", None)
        Handle.close(self)
        if fin is not None:
            fin()

    def __getitem__(self, config):
        return self.configurations[config]

    def json_text(self):
        """results.json as `rideq run --json` prints it."""
        return _lib.capture(lib.rq_results_print_json, self.handle)

    def json(self):
        """results.json, parsed."""
        return json.loads(self.json_text())

    def table(self):
        """The per-seat table `rideq run` prints."""
        return _lib.capture(lib.rq_results_print_table, self.handle)

    def write(self, dir, report=False, frf_points=0, threads=0):
        """Write results.json and seats.csv (and overall.csv) into dir,
        each file atomically; report=True also report.html and plots/
        (docs/report.md).  A partial result writes results.partial.json."""
        os.makedirs(dir, exist_ok=True)
        p = self.handle
        if not self.complete:
            st = lib.rq_results_write_partial(p, _lib.b(dir))
        else:
            st = lib.rq_results_write(p, _lib.b(dir))
        if st != OK:
            raise Error("cannot write results to '%s': %s" % (dir, os.strerror(ctypes.get_errno()) if st == 4
                        else _lib.s(lib.rq_status_string(st))), st)
        if report and self.complete:
            self.write_report(dir, frf_points, threads)

    def write_report(self, dir, frf_points=0, threads=0, frf_from_hz=0.0, frf_to_hz=0.0):
        """report.html and its figures in dir/plots/ (rq_report_write)."""
        o = _lib.ReportOptions()
        lib.rq_report_options_init(ctypes.byref(o))
        o.frf_points, o.nthreads = frf_points, threads
        o.frf_from_hz, o.frf_to_hz = frf_from_hz, frf_to_hz
        err = errbuf()
        check_status(lib.rq_report_write(self.handle, ctypes.byref(o), _lib.b(dir), err, len(err)), err)

    def __repr__(self):
        return "<rideq.Results of %r: %s>" % (self.study, ", ".join(
            "%s pi=%.4g" % (c.name, c.pi) if c.pi is not None else "%s failed" % c.name
            for c in self.configurations.values()))


# ---- studies -------------------------------------------------------------------

class Study(Handle):
    """A loaded study (kind: study) with everything it refers to: name,
    seats (names), crew (flags per seat), configurations (names), baseline,
    harmonics_hz, wants_overall (evaluate: {overall: true}).  A loaded study
    is independent of any session; run() may be called from several threads
    at once.  run() is one evaluation: a study's sweep:, population: and
    optimize: sections run with rideq.sweep and rideq.optimize."""
    _free = lib.rq_study_free

    def __init__(self, ptr, path, overrides=(), warnings=(), set=None, limits=None, max_errors=None):
        self._own(ptr)
        self._results = weakref.WeakSet()
        self.path = path
        self.overrides = list(overrides)
        self.warnings = list(warnings)
        self._set, self._limits, self._max_errors = dict(set or {}), limits, max_errors
        p = ptr
        self.name = _lib.s(lib.rq_study_name(p))
        ns = lib.rq_study_seat_count(p)
        self.seats = [_lib.s(lib.rq_study_seat_name(p, i)) for i in range(ns)]
        self.crew = [bool(lib.rq_study_seat_is_crew(p, i)) for i in range(ns)]
        self.configurations = [_lib.s(lib.rq_study_config_name(p, i)) for i in range(lib.rq_study_config_count(p))]
        self.baseline = self.configurations[lib.rq_study_baseline(p)] if self.configurations else None
        self.harmonics_hz = [lib.rq_study_harmonic_hz(p, i) for i in range(lib.rq_study_harmonic_count(p))]
        self.wants_overall = bool(lib.rq_study_wants_overall(p))

    @classmethod
    def load(cls, path, set=None, limits=None, max_errors=None):
        """Load and elaborate a study with `set` overrides ({PATH: VALUE},
        the paths of `rideq run --set`); raises rideq.Error with every
        diagnostic."""
        with Session(limits, max_errors) as s:
            s.set_overrides(path, set)
            out = ctypes.c_void_p()
            st = lib.rq_study_load(s.handle, _lib.b(path), ctypes.byref(out))
            if st == OK and out.value and set and s.check_overrides():
                lib.rq_study_free(out.value)
                raise s.error()
            if st != OK or not out.value:
                raise s.error(st)
            return cls(out.value, path, list(zip(s.set_paths, s.set_values)), s.warnings(), set, limits, max_errors)

    def close(self):
        for r in list(self._results):
            r.close()
        Handle.close(self)

    def passengers(self):
        return [n for n, c in zip(self.seats, self.crew) if not c]

    def run(self, occupied=None, monolithic=False, threads=0, overall=None, keep_partial=False, restarts=None,
            samples=None, seed=None):
        """Evaluate every configuration (rq_study_run) and return Results.
        occupied: the passenger seats seated (names; crew always seated),
        None for the study's evaluate.occupied or every seat; threads: 0 for
        every core (results do not depend on it); overall: True, "auto",
        "exhaustive" or "search" to add the overall rating, None as the
        study says.  NumericError when an interface system is singular
        (keep_partial=True: Results with complete False instead)."""
        p = self.handle
        o = _lib.RunOptions()
        lib.rq_run_options_init(ctypes.byref(o))
        o.monolithic, o.nthreads, o.keep_partial = int(bool(monolithic)), int(threads), int(bool(keep_partial))
        occ = None
        if occupied is not None:
            occ = (ctypes.c_ubyte * (len(self.seats) + 1))()
            for name in occupied:
                k = lib.rq_study_find_seat(p, _lib.b(name))
                if k < 0:
                    raise Error("the study has no seat '%s'" % name)
                occ[k] = 1
            o.occupied = ctypes.cast(occ, _lib.c_ubyte_p)
        out = ctypes.c_void_p()
        err = errbuf()
        st = lib.rq_study_run(p, ctypes.byref(o), ctypes.byref(out), err, len(err))
        if st == ERR_NUMERIC and out.value and keep_partial:
            r = Results(out.value, self, None, self.overrides)
            self._results.add(r)
            return r
        if st != OK:
            if out.value:
                lib.rq_results_free(out.value)
            check_status(st, err, self.path)
        ovp = None
        if overall is None:
            overall = self.wants_overall
        if overall:
            try:
                ovp = self._overall(overall, threads, restarts, samples, seed)
            except BaseException:
                lib.rq_results_free(out.value)
                raise
        r = Results(out.value, self, ovp, self.overrides)
        self._results.add(r)
        return r

    def _overall(self, method, threads, restarts, samples, seed):
        o = _lib.OverallOptions()
        lib.rq_overall_options_init(ctypes.byref(o))
        if isinstance(method, str):
            if method not in _METHODS:
                raise ValueError("rideq: overall takes auto, exhaustive or search, got %r" % method)
            o.method = _METHODS[method]
        o.nthreads = int(threads)
        if restarts is not None:
            o.restarts = max(int(restarts), 1)
        if samples is not None:
            o.samples = max(int(samples), 1)
        if seed is not None:
            o.seed = int(seed)
        out = ctypes.c_void_p()
        err = errbuf()
        check_status(lib.rq_overall_run(self.handle, ctypes.byref(o), ctypes.byref(out), err, len(err)), err,
                     self.path)
        return out.value

    def frf(self, freq_hz, drive="all", config=None):
        """Accelerations at every seat's rating point ("SEAT.x" ...) per
        newton at the plant input(s) drive, with the devices of config
        (None: the baseline) and every seat occupied: an FRFTable."""
        return _model_frf(self.path, freq_hz, drive, config, self._set, self._limits, self._max_errors)

    def __repr__(self):
        return "<rideq.Study %r: %d seats, configurations %s>" % (self.name, len(self.seats),
                                                                  ", ".join(self.configurations))


# ---- batch ---------------------------------------------------------------------

@dataclass
class BatchReport:
    """What a sweep (or population) run did: points in the sweep, selected
    in this shard, computed, reused (already in the directory), failed;
    complete: every point is in the directory."""
    points: int
    selected: int
    computed: int
    reused: int
    failed: int
    complete: bool
    seconds: float


@dataclass
class OptimizeReport:
    """The optimum x (in the order of the optimize: variables), the
    objective f there, evaluations and study points used, why NLopt
    stopped."""
    x: np.ndarray
    f: float
    evaluations: int
    points: int
    stop: str
    seconds: float


def _batch(path, limits, max_errors):
    with Session(limits, max_errors) as s:
        out = ctypes.c_void_p()
        st = lib.rq_batch_load(s.handle, _lib.b(path), ctypes.byref(out))
        if st != OK or not out.value:
            raise s.error(st)
        return out.value


def _bopts(threads, shard, report):
    o = _lib.BatchOptions()
    lib.rq_batch_options_init(ctypes.byref(o))
    o.nthreads = int(threads)
    if shard is not None:
        o.shard_k, o.shard_n = shard
    o.no_report = int(not report)
    return o


def sweep(path, dir, threads=0, shard=None, report=True, limits=None, max_errors=None):
    """Evaluate a study's sweep: or population: into dir (rideq sweep):
    points/, manifest.json, sweep.csv and sweep.json (population.*), and
    report.html unless report=False; shard=(K, N) for shard K of N.
    Returns a BatchReport."""
    bp = _batch(path, limits, max_errors)
    try:
        o = _bopts(threads, shard, report)
        rep = _lib.BatchReport()
        err = errbuf()
        check_status(lib.rq_sweep_run(bp, _lib.b(dir), ctypes.byref(o), ctypes.byref(rep), err, len(err)), err, path)
        return BatchReport(rep.points, rep.selected, rep.computed, rep.reused, rep.failed, bool(rep.complete),
                           rep.seconds)
    finally:
        lib.rq_batch_free(bp)


def optimize(path, dir, threads=0, report=True, limits=None, max_errors=None):
    """Minimise a study's optimize: objective (rideq optimize) and write
    dir/optimize.json and optimize-history.csv; returns an OptimizeReport."""
    bp = _batch(path, limits, max_errors)
    try:
        o = _bopts(threads, None, report)
        rep = _lib.OptimizeReport()
        err = errbuf()
        check_status(lib.rq_optimize_run(bp, _lib.b(dir), ctypes.byref(o), ctypes.byref(rep), err, len(err)), err,
                     path)
        return OptimizeReport(np.array(rep.x[:rep.nvar]), rep.f, rep.evaluations, rep.points, _lib.s(rep.stop),
                              rep.seconds)
    finally:
        lib.rq_batch_free(bp)


def batch(paths, outdir, jobs=0):
    """Evaluate many studies (rideq batch), each into outdir/NAME; returns
    {path: None or Error} (a study that fails does not stop the others)."""
    n = len(paths)
    arr = (ctypes.c_char_p * max(n, 1))(*[_lib.b(p) for p in paths])
    status = (ctypes.c_int * max(n, 1))()
    msgs = (ctypes.c_void_p * max(n, 1))()
    lib.rq_batch_run_studies(n, arr, _lib.b(outdir), int(jobs), status, msgs)
    out = {}
    for i, p in enumerate(paths):
        text = None
        if msgs[i]:
            text = ctypes.string_at(msgs[i]).decode("utf-8", "surrogateescape")
            _lib.libc.free(msgs[i])
        out[p] = None if status[i] == OK else (NumericError if status[i] == ERR_NUMERIC else Error)(
            text or _lib.s(lib.rq_status_string(status[i])), status[i], (), 0, text)
    return out
