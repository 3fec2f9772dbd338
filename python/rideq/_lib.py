"""Loading librideq.so and declaring its C interface (rideq.h) for ctypes.

Every structure here mirrors one of rideq.h field for field; ctypes lays
them out as the C compiler does.  Calls go through ctypes.CDLL, which
releases the GIL for the duration of every call, so C work on several
Python threads runs in parallel.

Where the library is found, first hit wins:
  1. $RIDEQ_LIB, the path of a librideq.so;
  2. source tree: the package in python/rideq of a checkout (rideq.h one
     directory up) and the library in its build/ (build/librideq.so);
  3. installed layout: the package in PREFIX/lib/python3/dist-packages/rideq
     (or python3.X) and the library in PREFIX/lib (librideq.so.0);
  4. the system's dynamic loader (librideq.so.0, e.g. with LD_LIBRARY_PATH).
"""
import ctypes
import os
from ctypes import (CFUNCTYPE, POINTER, Structure, c_char, c_char_p, c_double, c_int, c_long, c_longlong,
                    c_size_t, c_uint, c_ubyte, c_ulong, c_ulonglong, c_void_p)

_here = os.path.dirname(os.path.abspath(__file__))


def _candidates():
    env = os.environ.get("RIDEQ_LIB")
    if env:
        return [env]
    out = []
    # CHECKOUT/python/rideq -> CHECKOUT/build/librideq.so (a source tree:
    # rideq.h beside python/)
    checkout = os.path.normpath(os.path.join(_here, "..", ".."))
    if os.path.isfile(os.path.join(checkout, "rideq.h")):
        out.append(os.path.join(checkout, "build", "librideq.so"))
    # PREFIX/lib/python3/dist-packages/rideq (or python3.X) -> PREFIX/lib
    out.append(os.path.join(os.path.normpath(os.path.join(_here, "..", "..", "..")), "librideq.so.0"))
    return out


def _load():
    tried = []
    for p in _candidates():
        if os.path.isfile(p):
            return ctypes.CDLL(p, use_errno=True), p
        tried.append(p)
    if os.environ.get("RIDEQ_LIB"):
        raise ImportError("rideq: RIDEQ_LIB names no file: %s" % os.environ["RIDEQ_LIB"])
    try:
        return ctypes.CDLL("librideq.so.0", use_errno=True), "librideq.so.0"
    except OSError as e:
        raise ImportError("rideq: cannot find librideq.so (tried %s and the dynamic loader: %s); "
                          "build it with `make` or set RIDEQ_LIB" % (", ".join(tried), e)) from None


lib, path = _load()

c_double_p = POINTER(c_double)
c_ubyte_p = POINTER(c_ubyte)

# ---- structures (rideq.h) ---------------------------------------------------


class Diagnostic(Structure):
    _fields_ = [("severity", c_int), ("file", c_char_p), ("line", c_int), ("column", c_int),
                ("end_line", c_int), ("end_column", c_int), ("code", c_char_p), ("message", c_char_p),
                ("setting", c_char_p), ("nnotes", c_size_t)]


class DiagnosticNote(Structure):
    _fields_ = [("message", c_char_p), ("file", c_char_p), ("line", c_int), ("column", c_int)]


class StatespaceView(Structure):
    _fields_ = [("nx", c_size_t), ("nu", c_size_t), ("ny", c_size_t),
                ("A", c_double_p), ("B", c_double_p), ("C", c_double_p), ("D", c_double_p),
                ("lda", c_size_t), ("ldb", c_size_t), ("ldc", c_size_t), ("ldd", c_size_t)]


class NetMode(Structure):
    _fields_ = [("frequency_hz", c_double), ("damping_ratio", c_double), ("re", c_double), ("im", c_double)]


class IsoParams(Structure):
    _fields_ = [(n, c_double) for n in ("f1", "q1", "f2", "q2", "f3", "f4", "q4", "f5", "q5", "f6", "q6", "k")]


class IsoAccuracy(Structure):
    _fields_ = [("band_lo_hz", c_double), ("band_hi_hz", c_double), ("band_truncated", c_int),
                ("max_deviation", c_double), ("at_hz", c_double), ("max_phase_deg", c_double),
                ("within_tolerance", c_int)]


class IsoMetrics(Structure):
    _fields_ = [("samples", c_ulonglong), ("duration_s", c_double), ("a_w", c_double), ("mtvv", c_double),
                ("mtvv_exponential", c_double), ("mtvv_time_s", c_double), ("vdv", c_double), ("msdv", c_double),
                ("peak", c_double), ("peak_time_s", c_double), ("crest_factor", c_double),
                ("mtvv_ratio", c_double), ("vdv_ratio", c_double), ("mtvv_trigger", c_int), ("vdv_trigger", c_int)]


class IsoRaterOpts(Structure):
    _fields_ = [("tau_s", c_double), ("settle_s", c_double), ("steady_start", c_int)]


class IsoHealthZone(Structure):
    _fields_ = [("b1_lower", c_double), ("b1_upper", c_double), ("b2_lower", c_double), ("b2_upper", c_double),
                ("ref_s", c_double)]


class IsoHealth(Structure):
    _fields_ = [("exposure_s", c_double), ("a_w", c_double), ("b1_lower", c_double), ("b1_upper", c_double),
                ("b1", c_int), ("vdv", c_double), ("b2", c_int), ("outside_range", c_int)]


class IsoHarmonicAxis(Structure):
    _fields_ = [("weighting", c_int), ("k", c_double), ("re", c_double_p), ("im", c_double_p)]


class IsoHarmonicMetrics(Structure):
    _fields_ = [(n, c_double) for n in ("a_w", "vdv", "peak", "crest_factor", "mtvv", "mtvv_exponential",
                                         "mtvv_ratio", "vdv_ratio")] + \
               [("mtvv_trigger", c_int), ("vdv_trigger", c_int)]


MAX_AXES = 6
MAX_CHANNELS = 6
COMFORT_MAX = 6
AXIS_COUNT = 6


class IsoHarmonicResult(Structure):
    _fields_ = [("naxes", c_size_t), ("axis", IsoHarmonicMetrics * MAX_AXES), ("a_v", c_double),
                ("vdv_total", c_double), ("vdv_vector", c_double), ("peak_vector", c_double),
                ("crest_vector", c_double), ("exposure_s", c_double), ("commensurate", c_int),
                ("period_s", c_double), ("harmonics", c_ulong), ("samples_per_period", c_ulong),
                ("window_s", c_double)]


PROGRESS_CSV = CFUNCTYPE(None, c_void_p, c_ulonglong, c_double)


class IsoRateRequest(Structure):
    _fields_ = [("fs_hz", c_double), ("time_column", c_char_p), ("axis_column", c_char_p * AXIS_COUNT),
                ("noverrides", c_size_t), ("override_column", c_char_p * MAX_CHANNELS),
                ("override_weighting", c_int * MAX_CHANNELS), ("posture", c_int), ("location", c_int),
                ("purpose", c_int), ("exposure_s", c_double), ("health", IsoHealthZone), ("rater", IsoRaterOpts),
                ("allow_low_rate", c_int), ("ignore_time", c_int), ("progress", c_void_p),
                ("progress_ctx", c_void_p), ("filter", c_void_p), ("filter_ctx", c_void_p)]


class IsoChannelReport(Structure):
    _fields_ = [("axis", c_int), ("column", c_char * 64), ("weighting", c_int), ("weighting_override", c_int),
                ("k", c_double), ("m", IsoMetrics), ("vdv_exposure", c_double), ("filter", IsoAccuracy)]


class IsoReport(Structure):
    _fields_ = [("rows", c_ulonglong), ("fs_hz", c_double), ("fs_from_time", c_int), ("duration_s", c_double),
                ("exposure_s", c_double), ("posture", c_int), ("location", c_int), ("purpose", c_int),
                ("nchannels", c_size_t), ("ch", IsoChannelReport * MAX_CHANNELS), ("a_v", c_double),
                ("ncomfort", c_int), ("comfort", c_char_p * COMFORT_MAX), ("triggered", c_int),
                ("has_health", c_int), ("health", IsoHealth), ("has_sickness", c_int), ("msdv_z", c_double),
                ("msdv_z_exposure", c_double), ("sickness_percent", c_double), ("has_perception", c_int),
                ("perception_peak", c_double), ("perceptible", c_int), ("nwarnings", c_int),
                ("warnings", (c_char * 160) * 16)]


class RunOptions(Structure):
    _fields_ = [("monolithic", c_int), ("nthreads", c_int), ("occupied", c_ubyte_p), ("keep_partial", c_int)]


class SeatRating(Structure):
    _fields_ = [("occupied", c_int), ("a_w", c_double * 3), ("a_v", c_double), ("ncomfort", c_int),
                ("comfort", c_char_p * 6), ("vdv", c_double), ("vdv_rel", c_double), ("crest_factor", c_double)]


class OverallOptions(Structure):
    _fields_ = [("nthreads", c_int), ("method", c_int), ("exhaustive_max", c_size_t), ("refactor_depth", c_uint),
                ("restarts", c_uint), ("samples", c_uint), ("seed", c_ulonglong), ("conf", c_long),
                ("progress", c_void_p), ("budget_s", c_double), ("chosen", c_void_p), ("stop", c_void_p),
                ("ctx", c_void_p), ("visit", c_void_p)]


class OverallRow(Structure):
    _fields_ = [("n_p", c_size_t), ("distributions", c_ulonglong), ("total", c_double), ("exhaustive", c_int),
                ("pi_min", c_double), ("pi_max", c_double), ("pi_mean", c_double), ("pi_std", c_double),
                ("seats_min", c_ubyte_p), ("seats_max", c_ubyte_p)]


class OverallStats(Structure):
    _fields_ = [("seconds", c_double), ("distributions", c_double), ("ns_per_distribution", c_double),
                ("nthreads", c_int), ("refactor_period", c_uint), ("fresh_solves", c_ulonglong),
                ("drift_checks", c_ulonglong), ("max_drift", c_double), ("setup_seconds", c_double)]


class ReportOptions(Structure):
    _fields_ = [("overall", c_void_p), ("frf_points", c_size_t), ("frf_from_hz", c_double),
                ("frf_to_hz", c_double), ("nthreads", c_int)]


class BatchOptions(Structure):
    _fields_ = [("nthreads", c_int), ("shard_k", c_uint), ("shard_n", c_uint), ("progress", c_void_p),
                ("ctx", c_void_p), ("no_report", c_int)]


class BatchReport(Structure):
    _fields_ = [("points", c_size_t), ("selected", c_size_t), ("computed", c_size_t), ("reused", c_size_t),
                ("failed", c_size_t), ("complete", c_int), ("seconds", c_double)]


OPT_MAX_VARS = 16


class OptimizeReport(Structure):
    _fields_ = [("nvar", c_size_t), ("x", c_double * OPT_MAX_VARS), ("f", c_double), ("evaluations", c_int),
                ("points", c_int), ("stop", c_char_p), ("seconds", c_double)]


# Every mirrored struct against the library's own sizeof (rq_abi_sizeof):
# a layout that drifted from rideq.h would let the library write past a
# Python-owned buffer, so refuse to load instead.
_STRUCTS = {"rq_diagnostic": Diagnostic, "rq_diagnostic_note": DiagnosticNote,
            "rq_statespace_view": StatespaceView, "rq_net_mode": NetMode, "rq_iso_params": IsoParams,
            "rq_iso_accuracy": IsoAccuracy, "rq_iso_metrics": IsoMetrics, "rq_iso_rater_opts": IsoRaterOpts,
            "rq_iso_health_zone": IsoHealthZone, "rq_iso_health": IsoHealth,
            "rq_iso_harmonic_axis": IsoHarmonicAxis, "rq_iso_harmonic_metrics": IsoHarmonicMetrics,
            "rq_iso_harmonic_result": IsoHarmonicResult, "rq_iso_rate_request": IsoRateRequest,
            "rq_iso_channel_report": IsoChannelReport, "rq_iso_report": IsoReport, "rq_run_options": RunOptions,
            "rq_seat_rating": SeatRating, "rq_overall_options": OverallOptions, "rq_overall_row": OverallRow,
            "rq_overall_stats": OverallStats, "rq_report_options": ReportOptions,
            "rq_batch_options": BatchOptions, "rq_batch_report": BatchReport, "rq_optimize_report": OptimizeReport}


def _check_abi():
    lib.rq_abi_sizeof.restype = ctypes.c_size_t
    lib.rq_abi_sizeof.argtypes = [c_char_p]
    bad = ["%s: %d bytes here, %d in the library" % (n, ctypes.sizeof(t), lib.rq_abi_sizeof(n.encode()))
           for n, t in _STRUCTS.items() if ctypes.sizeof(t) != lib.rq_abi_sizeof(n.encode())]
    if bad:
        raise ImportError("rideq: the package's structs do not match %s (%s); use the package of the same "
                          "build" % (path, "; ".join(bad)))


_check_abi()

# ---- functions --------------------------------------------------------------

H = c_void_p  # every opaque handle
P = POINTER
_sig = {
    "rq_version": (c_char_p, []),
    "rq_version_number": (c_int, []),
    "rq_status_string": (c_char_p, [c_int]),
    "rq_blas_set_threads": (c_int, [c_int]),
    "rq_limit_name": (c_char_p, [c_int]),
    # sessions and diagnostics
    "rq_session_new": (H, []),
    "rq_session_free": (None, [H]),
    "rq_session_set_limit": (c_int, [H, c_int, c_longlong]),
    "rq_session_limit": (c_longlong, [H, c_int]),
    "rq_session_set_max_errors": (None, [H, c_int]),
    "rq_session_file_count": (c_size_t, [H]),
    "rq_session_file": (c_char_p, [H, c_size_t]),
    "rq_session_error_count": (c_int, [H]),
    "rq_session_warning_count": (c_int, [H]),
    "rq_session_status": (c_int, [H]),
    "rq_session_errmsg": (c_char_p, [H]),
    "rq_session_diagnostic_count": (c_size_t, [H]),
    "rq_session_diagnostic": (c_int, [H, c_size_t, P(Diagnostic)]),
    "rq_session_diagnostic_note": (c_int, [H, c_size_t, c_size_t, P(DiagnosticNote)]),
    "rq_session_diagnostics_dropped": (c_int, [H]),
    "rq_session_diagnostic_render": (c_size_t, [H, c_size_t, c_char_p, c_size_t, c_int]),
    "rq_session_clear_diagnostics": (None, [H]),
    "rq_check_file": (c_int, [H, c_char_p]),
    "rq_document_kind": (c_char_p, [H, c_char_p]),
    "rq_document_has_key": (c_int, [H, c_char_p, c_char_p]),
    "rq_session_set_override": (c_int, [H, c_char_p, c_double]),
    "rq_session_set_override_arg": (c_int, [H, c_char_p, c_char_p, c_double_p]),
    "rq_session_check_overrides": (c_int, [H]),
    # networks
    "rq_network_compile_file": (c_int, [H, c_char_p, P(H)]),
    "rq_network_free": (None, [H]),
    "rq_network_name": (c_char_p, [H]),
    "rq_network_is_3d": (c_int, [H]),
    "rq_network_dof_count": (c_size_t, [H]),
    "rq_network_dof_node": (c_char_p, [H, c_size_t]),
    "rq_network_dof_comp": (c_char_p, [H, c_size_t]),
    "rq_network_port_count": (c_size_t, [H]),
    "rq_network_port_label": (c_char_p, [H, c_size_t]),
    "rq_network_port_dof": (c_size_t, [H, c_size_t]),
    "rq_network_find_port": (c_long, [H, c_char_p]),
    "rq_network_output_count": (c_size_t, [H]),
    "rq_network_output_name": (c_char_p, [H, c_size_t]),
    "rq_network_output_quantity": (c_int, [H, c_size_t]),
    "rq_network_find_output": (c_long, [H, c_char_p]),
    "rq_net_quantity_name": (c_char_p, [c_int]),
    "rq_network_statespace": (None, [H, P(StatespaceView)]),
    "rq_network_state_name": (c_char_p, [H, c_size_t]),
    "rq_network_input_name": (c_char_p, [H, c_size_t]),
    "rq_network_input_port": (c_size_t, [H, c_size_t]),
    "rq_network_input_order": (c_int, [H, c_size_t]),
    "rq_network_modes": (c_size_t, [H, P(P(NetMode))]),
    "rq_network_real_poles": (c_size_t, [H, P(c_double_p)]),
    "rq_network_rigid_body_modes": (c_size_t, [H]),
    "rq_network_zero_poles": (c_size_t, [H]),
    "rq_network_dynstiff": (c_int, [H, c_double, c_double, c_double_p, c_size_t, c_double_p]),
    "rq_network_response": (c_int, [H, c_double, c_double, c_double_p, c_double_p, c_double_p]),
    "rq_network_frf": (c_int, [H, c_size_t, c_size_t, c_double_p, c_double_p, c_double_p, c_size_t,
                               P(c_size_t)]),
    "rq_network_export": (c_int, [H, c_char_p]),
    # ISO 2631
    "rq_iso_weighting_name": (c_char_p, [c_int]),
    "rq_iso_weighting_parse": (c_int, [c_char_p, P(c_int)]),
    "rq_iso_weighting_band": (None, [c_int, c_double_p, c_double_p]),
    "rq_iso_weighting_params": (c_int, [c_int, P(IsoParams)]),
    "rq_iso_weight": (c_int, [c_int, c_int, c_double, c_double_p, c_double_p]),
    "rq_iso_weight_polar": (c_int, [c_int, c_int, c_double, c_double_p, c_double_p]),
    "rq_iso_filter_new": (c_int, [c_int, c_int, c_double, P(H)]),
    "rq_iso_filter_free": (None, [H]),
    "rq_iso_filter_reset": (None, [H, c_double]),
    "rq_iso_filter_run": (None, [H, c_double_p, c_double_p, c_size_t]),
    "rq_iso_filter_fs": (c_double, [H]),
    "rq_iso_filter_response": (c_int, [H, c_double, c_double_p, c_double_p]),
    "rq_iso_filter_response_polar": (c_int, [H, c_double, c_double_p, c_double_p]),
    "rq_iso_filter_sos": (c_size_t, [H, c_double_p, c_size_t]),
    "rq_iso_filter_accuracy": (None, [H, P(IsoAccuracy)]),
    "rq_iso_rater_opts_default": (None, [P(IsoRaterOpts)]),
    "rq_iso_rater_new": (c_int, [c_size_t, P(c_int), c_double, P(IsoRaterOpts), P(H)]),
    "rq_iso_rater_free": (None, [H]),
    "rq_iso_rater_push": (None, [H, c_double_p, c_size_t]),
    "rq_iso_rater_metrics": (None, [H, c_size_t, P(IsoMetrics)]),
    "rq_iso_running_rms": (c_int, [c_double_p, c_size_t, c_double, c_double, c_int, c_double_p]),
    "rq_iso_vdv_for_exposure": (c_double, [c_double, c_double, c_double]),
    "rq_iso_posture_name": (c_char_p, [c_int]),
    "rq_iso_location_name": (c_char_p, [c_int]),
    "rq_iso_purpose_name": (c_char_p, [c_int]),
    "rq_iso_axis_name": (c_char_p, [c_int]),
    "rq_iso_posture_parse": (c_int, [c_char_p, P(c_int)]),
    "rq_iso_location_parse": (c_int, [c_char_p, P(c_int)]),
    "rq_iso_purpose_parse": (c_int, [c_char_p, P(c_int)]),
    "rq_iso_axis_parse": (c_int, [c_char_p, P(c_int)]),
    "rq_iso_axis_factor": (c_int, [c_int, c_int, c_int, c_int, P(c_int), c_double_p, P(c_char_p)]),
    "rq_iso_comfort_classes": (c_int, [c_double, P(c_char_p)]),
    "rq_iso_comfort_band": (c_int, [c_int, c_double_p, c_double_p, P(c_char_p)]),
    "rq_iso_health_zone_default": (None, [P(IsoHealthZone)]),
    "rq_iso_health_position_name": (c_char_p, [c_int]),
    "rq_iso_health_assess": (c_int, [P(IsoHealthZone), c_double, c_double, c_double, P(IsoHealth)]),
    "rq_iso_sickness_percent": (c_double, [c_double]),
    "rq_iso_rate_harmonic": (c_int, [c_size_t, P(IsoHarmonicAxis), c_size_t, c_double_p, c_double, c_double,
                                     P(IsoHarmonicResult)]),
    "rq_iso_rate_request_init": (None, [P(IsoRateRequest)]),
    "rq_iso_rate_csv": (c_int, [H, c_char_p, P(IsoRateRequest), P(IsoReport)]),
    # studies
    "rq_study_load": (c_int, [H, c_char_p, P(H)]),
    "rq_study_free": (None, [H]),
    "rq_study_name": (c_char_p, [H]),
    "rq_study_seat_count": (c_size_t, [H]),
    "rq_study_seat_name": (c_char_p, [H, c_size_t]),
    "rq_study_seat_is_crew": (c_int, [H, c_size_t]),
    "rq_study_find_seat": (c_long, [H, c_char_p]),
    "rq_study_config_count": (c_size_t, [H]),
    "rq_study_config_name": (c_char_p, [H, c_size_t]),
    "rq_study_baseline": (c_size_t, [H]),
    "rq_study_harmonic_count": (c_size_t, [H]),
    "rq_study_harmonic_hz": (c_double, [H, c_size_t]),
    "rq_study_wants_overall": (c_int, [H]),
    "rq_plant_export": (c_int, [H, c_char_p, c_char_p, c_char_p, c_int, c_char_p, c_size_t]),
    "rq_model_frf": (c_int, [H, c_char_p, c_char_p, c_size_t, P(c_char_p), c_size_t, c_double_p, P(H),
                             c_char_p, c_size_t]),
    "rq_frf_table_count": (c_size_t, [H]),
    "rq_frf_table_points": (c_size_t, [H]),
    "rq_frf_table_entry": (None, [H, c_size_t, P(c_char_p), P(c_char_p), P(c_char_p), P(c_double_p),
                                  P(c_double_p)]),
    "rq_frf_table_free": (None, [H]),
    "rq_run_options_init": (None, [P(RunOptions)]),
    "rq_study_run": (c_int, [H, P(RunOptions), P(H), c_char_p, c_size_t]),
    "rq_results_free": (None, [H]),
    "rq_results_complete": (c_int, [H]),
    "rq_results_failure": (c_char_p, [H, c_size_t]),
    "rq_results_seat": (None, [H, c_size_t, c_size_t, P(SeatRating)]),
    "rq_results_acc": (None, [H, c_size_t, c_size_t, c_size_t, c_int, c_double_p, c_double_p]),
    "rq_results_pi": (c_double, [H, c_size_t]),
    "rq_results_rcond": (c_double, [H, c_size_t]),
    "rq_results_write": (c_int, [H, c_char_p]),
    "rq_results_write_partial": (c_int, [H, c_char_p]),
    "rq_results_print_json": (None, [H, c_void_p]),
    "rq_results_print_table": (None, [H, c_void_p]),
    "rq_results_set_overall": (None, [H, H]),
    "rq_results_set_overrides": (None, [H, c_size_t, P(c_char_p), c_double_p]),
    # batch
    "rq_batch_load": (c_int, [H, c_char_p, P(H)]),
    "rq_batch_free": (None, [H]),
    "rq_batch_has_sweep": (c_int, [H]),
    "rq_batch_has_optimize": (c_int, [H]),
    "rq_batch_point_count": (c_size_t, [H]),
    "rq_batch_options_init": (None, [P(BatchOptions)]),
    "rq_sweep_run": (c_int, [H, c_char_p, P(BatchOptions), P(BatchReport), c_char_p, c_size_t]),
    "rq_sweep_merge_with": (c_int, [c_size_t, P(c_char_p), c_char_p, P(BatchOptions), P(BatchReport), c_char_p,
                                    c_size_t]),
    "rq_batch_run_studies": (c_size_t, [c_size_t, P(c_char_p), c_char_p, c_int, P(c_int), P(c_void_p)]),
    "rq_optimize_run": (c_int, [H, c_char_p, P(BatchOptions), P(OptimizeReport), c_char_p, c_size_t]),
    # overall rating
    "rq_overall_options_init": (None, [P(OverallOptions)]),
    "rq_overall_run": (c_int, [H, P(OverallOptions), P(H), c_char_p, c_size_t]),
    "rq_overall_free": (None, [H]),
    "rq_overall_interrupted": (c_int, [H]),
    "rq_overall_exhaustive": (c_int, [H]),
    "rq_overall_passenger_count": (c_size_t, [H]),
    "rq_overall_crew_count": (c_size_t, [H]),
    "rq_overall_config_count": (c_size_t, [H]),
    "rq_overall_config": (c_size_t, [H, c_size_t]),
    "rq_overall_get_row": (None, [H, c_size_t, c_size_t, P(OverallRow)]),
    "rq_overall_get_stats": (None, [H, P(OverallStats)]),
    # report
    "rq_report_options_init": (None, [P(ReportOptions)]),
    "rq_report_write": (c_int, [H, P(ReportOptions), c_char_p, c_char_p, c_size_t]),
}
for _name, (_res, _args) in _sig.items():
    _f = getattr(lib, _name)
    _f.restype = _res
    _f.argtypes = _args

# The C library's stream functions, to read what rq_results_print_json writes.
libc = ctypes.CDLL(None)
libc.open_memstream.restype = c_void_p
libc.open_memstream.argtypes = [P(c_void_p), P(c_size_t)]
libc.fclose.restype = c_int
libc.fclose.argtypes = [c_void_p]
libc.free.restype = None
libc.free.argtypes = [c_void_p]


def s(b):
    """A C string (bytes or None) as str."""
    return None if b is None else b.decode("utf-8", "surrogateescape")


def b(x):
    """A str (or path-like) as a C string."""
    if x is None:
        return None
    if isinstance(x, bytes):
        return x
    return os.fsencode(x)


def capture(fn, *args):
    """The text fn(*args, FILE *) writes, through open_memstream."""
    buf = c_void_p()
    size = c_size_t()
    f = libc.open_memstream(ctypes.byref(buf), ctypes.byref(size))
    if not f:
        raise MemoryError("open_memstream failed")
    try:
        fn(*args, f)
    finally:
        libc.fclose(f)
    try:
        return ctypes.string_at(buf.value, size.value).decode("utf-8") if size.value else ""
    finally:
        libc.free(buf)
