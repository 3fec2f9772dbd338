"""ISO 2631 for NumPy arrays (rideq.h, "ISO 2631"; docs/iso2631.md).

Weightings of ISO 2631-1:1997 (Wk Wd Wf Wc We Wj), ISO 2631-4 (Wb), ISO
2631-2 (Wm) and ISO 5349-1 (Wh) with the parameters of ISO 8041-1 Table 3:
their exact complex response over frequency, digital filters for sampled
signals, and the metrics of clause 6 and 9 (a_w, MTVV, VDV, MSDV, crest
factor), comfort classes (Annex C.2.3), health zones (Annex B), motion
sickness (Annex D) and the rating of periodic responses.  Units are SI:
accelerations m/s^2 (rad/s^2 for rotations), time s, frequency Hz.
"""
import ctypes
from dataclasses import dataclass, fields
from typing import List, Optional, Tuple

import numpy as np

from . import _lib
from ._core import Error, Handle, OK, Session, check_status
from ._lib import lib

_dp = _lib.c_double_p
WEIGHTINGS = tuple(_lib.s(lib.rq_iso_weighting_name(w)) for w in range(10))
TOL_PLUS, TOL_MINUS = 0.12, 0.11
MTVV_RATIO_LIMIT, VDV_RATIO_LIMIT = 1.5, 1.75
KM = 1.0 / 3.0
PERCEPTION_PEAK = 0.015


def _parse(fn, what, name):
    if isinstance(name, int):
        return name
    v = ctypes.c_int()
    if fn(_lib.b(name), ctypes.byref(v)) != 0:
        raise ValueError("rideq: unknown %s '%s'" % (what, name))
    return v.value


def weighting(name):
    """The rq_weighting number of "Wk", "wk", "k" or "none"."""
    return _parse(lib.rq_iso_weighting_parse, "weighting", name)


def weighting_name(w):
    return _lib.s(lib.rq_iso_weighting_name(weighting(w)))


def _f(freq_hz):
    return np.ascontiguousarray(np.atleast_1d(np.asarray(freq_hz, dtype=float)))


def weighting_band(w):
    """The nominal frequency range (lo, hi) of w in Hz (ISO 8041-1 Table 3)."""
    lo, hi = ctypes.c_double(), ctypes.c_double()
    lib.rq_iso_weighting_band(weighting(w), ctypes.byref(lo), ctypes.byref(hi))
    return lo.value, hi.value


def weighting_params(w):
    """The parameters f1 q1 f2 q2 f3 f4 q4 f5 q5 f6 q6 k of H(s) (dict; Hz;
    inf removes a factor)."""
    p = _lib.IsoParams()
    check_status(lib.rq_iso_weighting_params(weighting(w), ctypes.byref(p)))
    return {n: getattr(p, n) for n, _ in p._fields_}


def weight(w, freq_hz, band_limiting=False):
    """The analogue weighting H(j 2 pi f) as a complex array over freq_hz
    (band_limiting: only its band-limiting part Hh Hl)."""
    f = _f(freq_hz)
    out = np.zeros(len(f), dtype=complex)
    re, im = ctypes.c_double(), ctypes.c_double()
    wi, bl = weighting(w), int(bool(band_limiting))
    for k, fk in enumerate(f):
        check_status(lib.rq_iso_weight(wi, bl, fk, ctypes.byref(re), ctypes.byref(im)))
        out[k] = complex(re.value, im.value)
    return out


def weight_polar(w, freq_hz, band_limiting=False):
    """(factor, phase_deg) arrays: the modulus of the weighting and its
    phase in degrees on the continuous branch (rideq iso weights)."""
    f = _f(freq_hz)
    fac, ph = np.zeros(len(f)), np.zeros(len(f))
    a, b = ctypes.c_double(), ctypes.c_double()
    wi, bl = weighting(w), int(bool(band_limiting))
    for k, fk in enumerate(f):
        check_status(lib.rq_iso_weight_polar(wi, bl, fk, ctypes.byref(a), ctypes.byref(b)))
        fac[k], ph[k] = a.value, b.value
    return fac, ph


@dataclass
class Accuracy:
    """A digital filter against the analogue weighting over the nominal
    band (clipped below fs/2): the largest signed deviation of the factor
    and where (Hz), the largest phase difference (deg), within the ISO
    8041-1 tolerance +12 %/-11 %."""
    band_hz: Tuple[float, float]
    band_truncated: bool
    max_deviation: float
    at_hz: float
    max_phase_deg: float
    within_tolerance: bool


def _accuracy(a):
    return Accuracy((a.band_lo_hz, a.band_hi_hz), bool(a.band_truncated), a.max_deviation, a.at_hz,
                    a.max_phase_deg, bool(a.within_tolerance))


class Filter(Handle):
    """A weighting as a digital filter for signals sampled at fs_hz
    (cascaded second-order sections, bilinear transform pre-warped per
    stage).  Keeps its state between run() calls; reset() restarts it."""
    _free = lib.rq_iso_filter_free

    def __init__(self, w, fs_hz, band_limiting=False):
        out = ctypes.c_void_p()
        st = lib.rq_iso_filter_new(weighting(w), int(bool(band_limiting)), float(fs_hz), ctypes.byref(out))
        if st != OK:
            raise Error("cannot make a digital %s filter at %r Hz (fs/2 must be above the bottom of its band)"
                        % (weighting_name(w), fs_hz), st)
        self._own(out.value)
        self.weighting = weighting_name(w)
        self.fs_hz = float(fs_hz)

    def reset(self, x0=0.0):
        """The steady state for a constant input x0 (0: at rest)."""
        lib.rq_iso_filter_reset(self.handle, float(x0))

    def run(self, x):
        """Filter the samples x (1-D), returning the weighted signal."""
        x = np.ascontiguousarray(np.asarray(x, dtype=float))
        y = np.empty_like(x)
        lib.rq_iso_filter_run(self.handle, x.ctypes.data_as(_dp), y.ctypes.data_as(_dp), x.size)
        return y

    def response(self, freq_hz):
        """Exact complex response of the digital filter (0 <= f < fs/2)."""
        f = _f(freq_hz)
        out = np.zeros(len(f), dtype=complex)
        re, im = ctypes.c_double(), ctypes.c_double()
        for k, fk in enumerate(f):
            check_status(lib.rq_iso_filter_response(self.handle, fk, ctypes.byref(re), ctypes.byref(im)))
            out[k] = complex(re.value, im.value)
        return out

    def response_polar(self, freq_hz):
        f = _f(freq_hz)
        fac, ph = np.zeros(len(f)), np.zeros(len(f))
        a, b = ctypes.c_double(), ctypes.c_double()
        for k, fk in enumerate(f):
            check_status(lib.rq_iso_filter_response_polar(self.handle, fk, ctypes.byref(a), ctypes.byref(b)))
            fac[k], ph[k] = a.value, b.value
        return fac, ph

    @property
    def sos(self):
        """Second-order sections, one row b0 b1 b2 a1 a2 (a0 = 1) per stage."""
        buf = np.zeros(20)
        n = lib.rq_iso_filter_sos(self.handle, buf.ctypes.data_as(_dp), 4)
        return buf[:5 * n].reshape(n, 5)

    def accuracy(self):
        a = _lib.IsoAccuracy()
        lib.rq_iso_filter_accuracy(self.handle, ctypes.byref(a))
        return _accuracy(a)


def filter(x, w, fs_hz, band_limiting=False, steady_start=False):
    """x weighted by w sampled at fs_hz (a filter made for the call;
    steady_start: from the steady state of the first sample)."""
    with Filter(w, fs_hz, band_limiting) as f:
        x = np.asarray(x, dtype=float)
        if steady_start and x.size:
            f.reset(float(x.flat[0]))
        return f.run(x)


@dataclass
class Metrics:
    """Metrics of one weighted signal (ISO 2631-1 clause 6, 9): a_w
    (r.m.s., Eq. 1, m/s^2), mtvv (largest linear running r.m.s. over tau,
    6.3.1) ending at mtvv_time_s, mtvv_exponential, vdv (Eq. 5, m/s^1.75),
    msdv (m/s^1.5), peak |a| at peak_time_s, crest_factor = peak/a_w, the
    ratios of 6.3.3 and whether they call for the additional methods."""
    samples: int
    duration_s: float
    a_w: float
    mtvv: float
    mtvv_exponential: float
    mtvv_time_s: float
    vdv: float
    msdv: float
    peak: float
    peak_time_s: float
    crest_factor: float
    mtvv_ratio: float
    vdv_ratio: float
    mtvv_trigger: bool
    vdv_trigger: bool


def _metrics(m):
    return Metrics(m.samples, m.duration_s, m.a_w, m.mtvv, m.mtvv_exponential, m.mtvv_time_s, m.vdv, m.msdv,
                   m.peak, m.peak_time_s, m.crest_factor, m.mtvv_ratio, m.vdv_ratio, bool(m.mtvv_trigger),
                   bool(m.vdv_trigger))


class Rater(Handle):
    """Streaming rater (rq_iso_rater): one weighting per channel, memory
    constant in the signal length; push() frames, metrics() any time."""
    _free = lib.rq_iso_rater_free

    def __init__(self, weightings, fs_hz, tau_s=1.0, settle_s=0.0, steady_start=True):
        ws = [weighting(w) for w in ([weightings] if isinstance(weightings, (str, int)) else weightings)]
        arr = (ctypes.c_int * max(len(ws), 1))(*ws)
        o = _lib.IsoRaterOpts()
        lib.rq_iso_rater_opts_default(ctypes.byref(o))
        o.tau_s, o.settle_s, o.steady_start = float(tau_s), float(settle_s), int(bool(steady_start))
        out = ctypes.c_void_p()
        st = lib.rq_iso_rater_new(len(ws), arr, float(fs_hz), ctypes.byref(o), ctypes.byref(out))
        if st != OK:
            raise Error("cannot rate %d channels at %r Hz with tau %r s and settle %r s (a weighting not "
                        "representable at that rate, or a bad time)" % (len(ws), fs_hz, tau_s, settle_s), st)
        self._own(out.value)
        self.channels = len(ws)

    def push(self, frames):
        """Feed samples: shape (n,) for one channel or (n, channels)."""
        a = np.ascontiguousarray(np.asarray(frames, dtype=float))
        if a.ndim == 1 and self.channels == 1:
            a = a.reshape(-1, 1)
        if a.ndim != 2 or a.shape[1] != self.channels:
            raise ValueError("rideq: push needs frames of shape (n, %d)" % self.channels)
        lib.rq_iso_rater_push(self.handle, a.ctypes.data_as(_dp), a.shape[0])

    def metrics(self, ch=0):
        m = _lib.IsoMetrics()
        lib.rq_iso_rater_metrics(self.handle, ch, ctypes.byref(m))
        return _metrics(m)


def rate(x, fs_hz, weighting="Wk", tau_s=1.0, settle_s=0.0, steady_start=True):
    """Metrics of the signal x (m/s^2, shape (n,) or (n, channels))
    weighted by weighting (one name, or one per channel) at fs_hz: a
    Metrics, or a list of them for 2-D x."""
    a = np.asarray(x, dtype=float)
    nch = 1 if a.ndim == 1 else a.shape[1]
    ws = [weighting] * nch if isinstance(weighting, (str, int)) else list(weighting)
    with Rater(ws, fs_hz, tau_s, settle_s, steady_start) as r:
        r.push(a if a.ndim == 2 else a.reshape(-1, 1))
        out = [r.metrics(k) for k in range(nch)]
    return out[0] if a.ndim == 1 else out


def running_rms(x, fs_hz, tau_s=1.0, exponential=False):
    """Running r.m.s. history of an already weighted signal (6.3.1)."""
    a = np.ascontiguousarray(np.asarray(x, dtype=float))
    out = np.empty_like(a)
    check_status(lib.rq_iso_running_rms(a.ctypes.data_as(_dp), a.size, float(fs_hz), float(tau_s),
                                        int(bool(exponential)), out.ctypes.data_as(_dp)))
    return out


def a_w(x, fs_hz, weighting="Wk"):
    """Weighted r.m.s. (m/s^2, ISO 2631-1 Eq. 1)."""
    return rate(x, fs_hz, weighting).a_w


def vdv(x, fs_hz, weighting="Wk"):
    """Vibration dose value (m/s^1.75, Eq. 5)."""
    return rate(x, fs_hz, weighting).vdv


def mtvv(x, fs_hz, weighting="Wk", tau_s=1.0):
    """Maximum transient vibration value (m/s^2, 6.3.1)."""
    return rate(x, fs_hz, weighting, tau_s).mtvv


def msdv(x, fs_hz, weighting="Wf"):
    """Motion sickness dose value (m/s^1.5, clause 9, Wf)."""
    return rate(x, fs_hz, weighting).msdv


def crest_factor(x, fs_hz, weighting="Wk"):
    """Peak of the weighted signal over its r.m.s. (6.2.1)."""
    return rate(x, fs_hz, weighting).crest_factor


def vdv_for_exposure(vdv_value, measured_s, exposure_s):
    """VDV for exposure_s from one measured over measured_s (6.3.2)."""
    return lib.rq_iso_vdv_for_exposure(float(vdv_value), float(measured_s), float(exposure_s))


def comfort_classes(a_v):
    """The comfort reactions of ISO 2631-1 Annex C.2.3 whose range holds
    a_v (m/s^2), in the standard's wording (the ranges overlap)."""
    labels = (ctypes.c_char_p * 6)()
    n = lib.rq_iso_comfort_classes(float(a_v), labels)
    return [_lib.s(labels[i]) for i in range(n)]


def comfort_bands():
    """[(lo, hi, label)] of Annex C.2.3 in m/s^2."""
    out = []
    lo, hi, lab = ctypes.c_double(), ctypes.c_double(), ctypes.c_char_p()
    for k in range(6):
        if lib.rq_iso_comfort_band(k, ctypes.byref(lo), ctypes.byref(hi), ctypes.byref(lab)):
            out.append((lo.value, hi.value, _lib.s(lab.value)))
    return out


def axis_factor(posture, location, purpose, axis):
    """(weighting name, k, why) for one axis (ISO 2631-1 7.2, 8.2, 8.3,
    9.2); Error when the standard gives no guidance (why says so)."""
    p = _parse(lib.rq_iso_posture_parse, "posture", posture)
    l = _parse(lib.rq_iso_location_parse, "location", location)
    u = _parse(lib.rq_iso_purpose_parse, "purpose", purpose)
    a = _parse(lib.rq_iso_axis_parse, "axis", axis)
    w, k, why = ctypes.c_int(), ctypes.c_double(), ctypes.c_char_p()
    st = lib.rq_iso_axis_factor(p, l, u, a, ctypes.byref(w), ctypes.byref(k), ctypes.byref(why))
    if st != OK:
        raise Error(_lib.s(why.value) or "no guidance", st)
    return _lib.s(lib.rq_iso_weighting_name(w.value)), k.value, _lib.s(why.value)


def sickness_percent(msdv_z):
    """Percentage of unadapted adults who may vomit, K_m MSDV_z (Annex D)."""
    return lib.rq_iso_sickness_percent(float(msdv_z))


@dataclass
class Health:
    """Health guidance caution zone (Annex B) at exposure_s: the worst
    axis's k a_w against Eq. B.1's zone (b1_lower, b1_upper), its k VDV
    against Eq. B.2; positions "below", "within", "above"."""
    exposure_s: float
    a_w: float
    b1_lower: float
    b1_upper: float
    b1: str
    vdv: float
    b2: str
    outside_range: bool


def health_assess(a_w_value, vdv_value, exposure_s, b1=(0.43, 0.86), b2=(8.5, 17.0), ref_s=8 * 3600.0):
    """Place the worst axis's k a_w (m/s^2) and k VDV (m/s^1.75) at
    exposure_s (s) in the health guidance caution zone of ISO 2631-1 Annex
    B: Eq. B.1 with b1 = (lower, upper) m/s^2 at ref_s, Eq. B.2 with b2 in
    m/s^1.75 (the defaults are the bounds commonly quoted from Fig. B.1)."""
    z = _lib.IsoHealthZone()
    lib.rq_iso_health_zone_default(ctypes.byref(z))
    z.b1_lower, z.b1_upper = b1
    z.b2_lower, z.b2_upper = b2
    z.ref_s = ref_s
    h = _lib.IsoHealth()
    check_status(lib.rq_iso_health_assess(ctypes.byref(z), float(a_w_value), float(vdv_value), float(exposure_s),
                                          ctypes.byref(h)))
    pos = lambda v: _lib.s(lib.rq_iso_health_position_name(v))
    return Health(h.exposure_s, h.a_w, h.b1_lower, h.b1_upper, pos(h.b1), h.vdv, pos(h.b2), bool(h.outside_range))


@dataclass
class HarmonicResult:
    """A steady periodic response rated (rq_iso_rate_harmonic): per axis
    a_w, vdv, peak, crest_factor, mtvv (weighted, k not applied) in `axes`;
    a_v (Eq. 10), vdv_total, vdv_vector (paper Eq. 11), peak_vector,
    crest_vector; the common period if any."""
    axes: List[dict]
    a_v: float
    vdv_total: float
    vdv_vector: float
    peak_vector: float
    crest_vector: float
    exposure_s: float
    commensurate: bool
    period_s: float


def rate_harmonic(freq_hz, axes, exposure_s, tau_s=1.0):
    """Rate peak complex amplitudes at freq_hz (Hz): axes a list of
    (weighting, k, amplitudes) with amplitudes complex, one per frequency
    (m/s^2).  VDV is for exposure_s."""
    f = _f(freq_hz)
    keep = []
    arr = (_lib.IsoHarmonicAxis * max(len(axes), 1))()
    for i, (w, k, amp) in enumerate(axes):
        a = np.asarray(amp, dtype=complex)
        if a.shape != f.shape:
            raise ValueError("rideq: axis %d needs one amplitude per frequency" % i)
        re, im = np.ascontiguousarray(a.real), np.ascontiguousarray(a.imag)
        keep += [re, im]
        arr[i].weighting, arr[i].k = weighting(w), float(k)
        arr[i].re, arr[i].im = re.ctypes.data_as(_dp), im.ctypes.data_as(_dp)
    r = _lib.IsoHarmonicResult()
    check_status(lib.rq_iso_rate_harmonic(len(axes), arr, len(f), f.ctypes.data_as(_dp), float(exposure_s),
                                          float(tau_s), ctypes.byref(r)))
    ax = [{n: getattr(r.axis[i], n) for n, _ in _lib.IsoHarmonicMetrics._fields_} for i in range(r.naxes)]
    return HarmonicResult(ax, r.a_v, r.vdv_total, r.vdv_vector, r.peak_vector, r.crest_vector, r.exposure_s,
                          bool(r.commensurate), r.period_s)


@dataclass
class Channel:
    """One channel of a rated CSV: axis, column, weighting (and whether it
    was overridden), k, metrics, VDV at the exposure, filter accuracy."""
    axis: str
    column: str
    weighting: str
    weighting_override: bool
    k: float
    metrics: Metrics
    vdv_exposure: float
    filter: Optional[Accuracy]


@dataclass
class CsvReport:
    """What `rideq iso rate FILE.csv` reports (rq_iso_report)."""
    rows: int
    fs_hz: float
    fs_from_time: bool
    duration_s: float
    exposure_s: float
    posture: str
    location: str
    purpose: str
    channels: List[Channel]
    a_v: float
    comfort: Optional[List[str]]
    triggered: bool
    health: Optional[Health]
    msdv_z: Optional[float]
    msdv_z_exposure: Optional[float]
    sickness_percent: Optional[float]
    perception_peak: Optional[float]
    perceptible: Optional[bool]
    warnings: List[str]


def rate_csv(path, fs_hz=0.0, time_column=None, axes=None, weightings=None, posture="seated", location="seat",
             purpose="comfort", exposure_s=0.0, tau_s=1.0, settle_s=0.0, allow_low_rate=False, ignore_time=False,
             limits=None):
    """Rate a CSV of accelerations (rideq iso rate): header row, one row
    per sample; axes {"x": COLUMN, ...} (default columns x, y, z, ...),
    weightings {COLUMN or axis: W} overrides.  Raises rideq.Error with
    positioned diagnostics for bad data."""
    req = _lib.IsoRateRequest()
    lib.rq_iso_rate_request_init(ctypes.byref(req))
    keep = []

    def cs(x):
        v = _lib.b(x)
        keep.append(v)
        return v

    req.fs_hz = float(fs_hz)
    req.time_column = cs(time_column)
    for ax, col in (axes or {}).items():
        req.axis_column[_parse(lib.rq_iso_axis_parse, "axis", ax)] = cs(str(col))
    for i, (col, w) in enumerate((weightings or {}).items()):
        req.override_column[i] = cs(col)
        req.override_weighting[i] = weighting(w)
    req.noverrides = len(weightings or {})
    req.posture = _parse(lib.rq_iso_posture_parse, "posture", posture)
    req.location = _parse(lib.rq_iso_location_parse, "location", location)
    req.purpose = _parse(lib.rq_iso_purpose_parse, "purpose", purpose)
    req.exposure_s = float(exposure_s)
    req.rater.tau_s, req.rater.settle_s = float(tau_s), float(settle_s)
    req.allow_low_rate, req.ignore_time = int(bool(allow_low_rate)), int(bool(ignore_time))
    rep = _lib.IsoReport()
    with Session(limits) as s:
        st = lib.rq_iso_rate_csv(s.handle, _lib.b(path), ctypes.byref(req), ctypes.byref(rep))
        if st != OK:
            raise s.error(st)
    chans = []
    for i in range(rep.nchannels):
        c = rep.ch[i]
        wname = _lib.s(lib.rq_iso_weighting_name(c.weighting))
        chans.append(Channel(_lib.s(lib.rq_iso_axis_name(c.axis)), c.column.decode(), wname,
                             bool(c.weighting_override), c.k, _metrics(c.m), c.vdv_exposure,
                             None if c.weighting == 0 else _accuracy(c.filter)))
    pos = lambda v: _lib.s(lib.rq_iso_health_position_name(v))
    h = rep.health
    return CsvReport(rep.rows, rep.fs_hz, bool(rep.fs_from_time), rep.duration_s, rep.exposure_s,
                     _lib.s(lib.rq_iso_posture_name(rep.posture)), _lib.s(lib.rq_iso_location_name(rep.location)),
                     _lib.s(lib.rq_iso_purpose_name(rep.purpose)), chans, rep.a_v,
                     [_lib.s(rep.comfort[i]) for i in range(rep.ncomfort)] if rep.ncomfort >= 0 else None,
                     bool(rep.triggered),
                     Health(h.exposure_s, h.a_w, h.b1_lower, h.b1_upper, pos(h.b1), h.vdv, pos(h.b2),
                            bool(h.outside_range)) if rep.has_health else None,
                     rep.msdv_z if rep.has_sickness else None, rep.msdv_z_exposure if rep.has_sickness else None,
                     rep.sickness_percent if rep.has_sickness else None,
                     rep.perception_peak if rep.has_perception else None,
                     bool(rep.perceptible) if rep.has_perception else None,
                     [rep.warnings[i].value.decode() for i in range(rep.nwarnings)])
