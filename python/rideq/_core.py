"""Sessions, diagnostics as data, the exception, and C handle ownership.

A session (rq_session) is made for each load and freed as soon as the load
is done: what a load returns (a network, a study) does not need it, so no
session is ever shared between threads.
"""
import ctypes
import weakref
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

from . import _lib
from ._lib import lib

OK, ERR_NUMERIC, ERR_INPUT, ERR_NOMEM, ERR_IO = 0, 1, 2, 3, 4
LIMIT_COUNT = 12
LIMITS = {_lib.s(lib.rq_limit_name(k)): k for k in range(LIMIT_COUNT)}


@dataclass(frozen=True)
class Note:
    """A note on a diagnostic: its context ("while reading seat 'CBN2L'",
    with the position of what was read) or a remark ("did you mean 'k'?",
    no position: file None, line and column 0)."""
    message: str
    file: Optional[str] = None
    line: int = 0
    column: int = 0


@dataclass(frozen=True)
class Diagnostic:
    """One diagnostic (rq_diagnostic): severity "error" or "warning", the
    file (None when it has no position; a label such as "--set PATH=VALUE"
    for an override), 1-based line and column (characters; 0 when unknown)
    and the end of the range the caret shows, the stable code
    ("unknown-key"), the message (lower case, no position), the setting it
    names (a limit such as "dofs", or None), its notes, and `text`: the
    diagnostic rendered as the rideq command prints it (source line, caret,
    notes)."""
    severity: str
    file: Optional[str]
    line: int
    column: int
    end_line: int
    end_column: int
    code: str
    message: str
    setting: Optional[str]
    notes: Tuple[Note, ...] = ()
    text: str = field(default="", repr=False, compare=False)

    def __str__(self):
        return self.text


_SETTING_HINTS = {  # the keyword arguments of rideq.iso.rate_csv
    "fs_hz": "give the rate with fs_hz=FS",
    "axis_column": "choose them with axes={'x': COLUMN}",
    "override_column": "set with weightings={COLUMN: W}",
    "ignore_time": "leave out fs_hz to take the rate from the time column, or add ignore_time=True",
}


def _hint(setting):
    """How to change what a diagnostic's setting names, from Python (the
    command prints its own flags instead)."""
    if setting in LIMITS:
        return "note: raise it with limits={'%s': N}\n" % setting
    if setting in _SETTING_HINTS:
        return "note: %s\n" % _SETTING_HINTS[setting]
    return ""


class Error(Exception):
    """A rideq call failed.  status: 1 numerical (no trustworthy numbers),
    2 bad input, 3 out of memory, 4 I/O; diagnostics: every error and
    warning the call reported, as Diagnostic; message: the first error's
    message, or the call's own.  str() prints what the rideq command prints
    for the same failure on stderr (with limits={...} for --limit)."""

    def __init__(self, message, status=ERR_INPUT, diagnostics=(), dropped=0, text=None):
        self.message = message
        self.status = status
        self.diagnostics = list(diagnostics)
        self.dropped = dropped
        self._text = text
        super().__init__(message)

    @property
    def errors(self):
        return [d for d in self.diagnostics if d.severity == "error"]

    def __str__(self):
        if self._text is not None:
            return self._text
        return self.message


Error.__module__ = "rideq"


class NumericError(Error):
    """A computation could not give trustworthy numbers (status 1): a
    singular interface system, an undamped pole on a frequency asked for."""


NumericError.__module__ = "rideq"


def _diagnostic(sp, i):
    d = _lib.Diagnostic()
    if lib.rq_session_diagnostic(sp, i, ctypes.byref(d)) != 0:
        return None
    notes = []
    for k in range(d.nnotes):
        n = _lib.DiagnosticNote()
        if lib.rq_session_diagnostic_note(sp, i, k, ctypes.byref(n)) == 0:
            notes.append(Note(_lib.s(n.message), _lib.s(n.file), n.line, n.column))
    size = lib.rq_session_diagnostic_render(sp, i, None, 0, 0)
    buf = ctypes.create_string_buffer(size + 1)
    lib.rq_session_diagnostic_render(sp, i, buf, size + 1, 0)
    return Diagnostic("error" if d.severity == 0 else "warning", _lib.s(d.file), d.line, d.column, d.end_line,
                      d.end_column, _lib.s(d.code), _lib.s(d.message), _lib.s(d.setting), tuple(notes),
                      buf.value.decode("utf-8", "surrogateescape"))


class Session:
    """An rq_session for one load (not thread-safe: one per thread).  limits:
    {"dofs": 4096, ...} (names as rideq.h's rq_limit_name); max_errors:
    errors kept (20); set: parameter overrides {PATH: number or expression}
    for the documents loaded next, with `study_path` the document whose
    params an expression may name."""

    def __init__(self, limits=None, max_errors=None):
        self._p = lib.rq_session_new()
        if not self._p:
            raise MemoryError("rideq: out of memory")
        self._fin = weakref.finalize(self, lib.rq_session_free, self._p)
        for name, value in (limits or {}).items():
            if name not in LIMITS:
                raise ValueError("rideq: no limit '%s' (limits: %s)" % (name, ", ".join(LIMITS)))
            if lib.rq_session_set_limit(self._p, LIMITS[name], int(value)) != OK:
                raise ValueError("rideq: limit '%s' must be positive, got %r" % (name, value))
        if max_errors is not None:
            lib.rq_session_set_max_errors(self._p, int(max_errors))
        self.set_paths = []
        self.set_values = []

    @property
    def handle(self):
        if self._p is None:
            raise ValueError("rideq: the session is closed")
        return self._p

    def close(self):
        self._fin()
        self._p = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def set_overrides(self, study_path, overrides, study=True):
        """Apply {PATH: VALUE} as `rideq run --set PATH=VALUE` does: a
        number (written with every digit, so the same double) or an
        expression string over the params of the study at study_path.  For
        a document that is no study (study=False: a plant, a network) only
        numbers (rq_session_set_override).  Raises Error after trying every
        one."""
        bad = False
        for path, value in (overrides or {}).items():
            if isinstance(value, bool) or not isinstance(value, (str, int, float)):
                raise TypeError("rideq: override '%s' needs a number or an expression, got %r" % (path, value))
            v = ctypes.c_double()
            if not study:
                if isinstance(value, str):
                    raise TypeError("rideq: override '%s': an expression needs a study's params; give a number"
                                    % path)
                v.value = float(value)
                st = lib.rq_session_set_override(self.handle, _lib.b(path), v.value)
            else:
                text = value if isinstance(value, str) else repr(float(value))
                st = lib.rq_session_set_override_arg(self.handle, _lib.b(study_path),
                                                     _lib.b("%s=%s" % (path, text)), ctypes.byref(v))
            if st != OK:
                bad = True
            self.set_paths.append(path)
            self.set_values.append(v.value)
        if bad:
            raise self.error()

    def check_overrides(self):
        return lib.rq_session_check_overrides(self.handle)

    def diagnostics(self):
        sp = self.handle
        out = []
        for i in range(lib.rq_session_diagnostic_count(sp)):
            d = _diagnostic(sp, i)
            if d is not None:
                out.append(d)
        return out

    def warnings(self):
        return [d for d in self.diagnostics() if d.severity == "warning"]

    def files(self):
        sp = self.handle
        return [_lib.s(lib.rq_session_file(sp, i)) for i in range(lib.rq_session_file_count(sp))]

    def error(self, status=None, message=None):
        """The Error for what failed on this session: its diagnostics, and
        the text the command prints for them."""
        sp = self.handle
        diags = self.diagnostics()
        st = lib.rq_session_status(sp)
        if status is None:
            status = st if st != OK else ERR_INPUT
        dropped = lib.rq_session_diagnostics_dropped(sp)
        text = "".join(d.text + _hint(d.setting) for d in diags)
        if dropped:
            text += "rideq: note: %d more error%s not shown (raise the cap with max_errors=)\n" % (
                dropped, "" if dropped == 1 else "s")
        if st == ERR_NOMEM:
            text += "rideq: error: out of memory\n"
        if message is None:
            message = _lib.s(lib.rq_session_errmsg(sp))
        if not text:
            text = message
        cls = NumericError if status == ERR_NUMERIC else Error
        return cls(message, status, diags, dropped, text)

    def error_count(self):
        return lib.rq_session_error_count(self.handle)


class Handle:
    """A C handle owned by a Python object: freed by close(), by the end of
    a `with` block, or when the object is garbage collected (whichever
    comes first; weakref.finalize runs the free function exactly once)."""
    _free = None

    def _own(self, ptr):
        self._p = ptr
        self._fin = weakref.finalize(self, type(self)._free, ptr)

    @property
    def handle(self):
        p = getattr(self, "_p", None)
        if p is None:
            raise ValueError("rideq: %s is closed" % type(self).__name__)
        return p

    @property
    def closed(self):
        return getattr(self, "_p", None) is None

    def close(self):
        """Free the C object now (later calls raise ValueError)."""
        fin = getattr(self, "_fin", None)
        if fin is not None:
            fin()
        self._p = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def check_status(st, err=None, what="rideq"):
    """Raise for a status returned with a message in err (a buffer)."""
    if st == OK:
        return
    msg = err.value.decode("utf-8", "surrogateescape") if err is not None and err.value else \
        _lib.s(lib.rq_status_string(st))
    cls = NumericError if st == ERR_NUMERIC else Error
    raise cls(msg, st, (), 0, "%s: error: %s" % (what, msg))


def errbuf():
    return ctypes.create_string_buffer(1024)
