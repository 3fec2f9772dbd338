"""Compiled networks (kind: network): state space, modes, dynamic stiffness
and frequency responses as NumPy arrays (rideq.h, "networks")."""
import ctypes
from dataclasses import dataclass
from typing import List, Tuple

import numpy as np

from . import _lib
from ._core import Handle, OK, ERR_NUMERIC, NumericError, Session, check_status
from ._lib import lib

_dp = _lib.c_double_p


def _ptr(a):
    return a.ctypes.data_as(_dp)


def _matrix(ptr, rows, cols, ld):
    """A copy of a column-major rows x cols view with leading dimension ld."""
    if rows == 0 or cols == 0 or not ptr:
        return np.zeros((rows, cols))
    flat = np.ctypeslib.as_array(ptr, shape=(cols * ld,))
    return np.array(flat.reshape(cols, ld)[:, :rows].T, order="C")


@dataclass
class StateSpace:
    """x' = A x + B u, y = C x + D u.  Inputs u: port displacements (m or
    rad), velocities, then the port accelerations some output needs; outputs
    y: the port forces (N, N m), then the declared outputs in their
    quantities; names in inputs, outputs, states."""
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    inputs: List[str]
    outputs: List[str]
    states: List[str]
    ports: List[str]


@dataclass
class Mode:
    """A mode with the ports held fixed: pole lambda (1/s, imaginary part
    > 0), frequency |lambda|/2 pi (Hz) and damping ratio -Re lambda/|lambda|."""
    frequency_hz: float
    damping_ratio: float
    pole: complex


@dataclass
class NetworkFRF:
    """Response to a unit acceleration of port `drive` (the others fixed):
    values[i, k] is output i at frequency_hz[k], per m/s^2 of drive:
    accelerations dimensionless, velocities in s, displacements in s^2, port
    forces in kg (apparent mass)."""
    drive: str
    frequency_hz: np.ndarray
    outputs: List[str]
    quantities: List[str]
    values: np.ndarray

    def __getitem__(self, output):
        return self.values[self.outputs.index(output)]


class Network(Handle):
    """A compiled network (rq_network), immutable: its methods may be called
    from several threads at once.  Load with rideq.load or Network.load."""
    _free = lib.rq_network_free

    def __init__(self, ptr, path, warnings=()):
        self._own(ptr)
        self.path = path
        self.warnings = list(warnings)
        p = ptr
        self.name = _lib.s(lib.rq_network_name(p))
        self.is_3d = bool(lib.rq_network_is_3d(p))
        self.ports = [_lib.s(lib.rq_network_port_label(p, i)) for i in range(lib.rq_network_port_count(p))]
        self.dofs = [(_lib.s(lib.rq_network_dof_node(p, i)), _lib.s(lib.rq_network_dof_comp(p, i)))
                     for i in range(lib.rq_network_dof_count(p))]
        self.outputs = [_lib.s(lib.rq_network_output_name(p, i)) for i in range(lib.rq_network_output_count(p))]
        self.output_quantities = [_lib.s(lib.rq_net_quantity_name(lib.rq_network_output_quantity(p, i)))
                                  for i in range(len(self.outputs))]

    @classmethod
    def load(cls, path, set=None, limits=None, max_errors=None):
        """Load, validate and compile a network file; raises rideq.Error with
        every diagnostic when it does not compile."""
        with Session(limits, max_errors) as s:
            s.set_overrides(path, set, study=False)
            out = ctypes.c_void_p()
            st = lib.rq_network_compile_file(s.handle, _lib.b(path), ctypes.byref(out))
            if st == OK and out.value and set and s.check_overrides():
                lib.rq_network_free(out.value)
                raise s.error()
            if st != OK or not out.value:
                raise s.error(st)
            return cls(out.value, path, s.warnings())

    def statespace(self):
        """The state space as NumPy arrays (copies) with its names."""
        p = self.handle
        v = _lib.StatespaceView()
        lib.rq_network_statespace(p, ctypes.byref(v))
        nx, nu, ny = v.nx, v.nu, v.ny
        return StateSpace(_matrix(v.A, nx, nx, v.lda), _matrix(v.B, nx, nu, v.ldb), _matrix(v.C, ny, nx, v.ldc),
                          _matrix(v.D, ny, nu, v.ldd),
                          [_lib.s(lib.rq_network_input_name(p, i)) for i in range(nu)],
                          [_lib.s(lib.rq_network_output_name(p, i)) for i in range(ny)],
                          [_lib.s(lib.rq_network_state_name(p, i)) for i in range(nx)], list(self.ports))

    @property
    def states(self):
        return self.statespace().states

    def modes(self):
        """Modes with the ports held fixed, ascending in frequency."""
        m = ctypes.POINTER(_lib.NetMode)()
        n = lib.rq_network_modes(self.handle, ctypes.byref(m))
        return [Mode(m[i].frequency_hz, m[i].damping_ratio, complex(m[i].re, m[i].im)) for i in range(n)]

    def real_poles(self):
        """Real poles (1/s), ascending in magnitude."""
        pp = _dp()
        n = lib.rq_network_real_poles(self.handle, ctypes.byref(pp))
        return np.array([pp[i] for i in range(n)], dtype=float)

    @property
    def rigid_body_modes(self):
        return lib.rq_network_rigid_body_modes(self.handle)

    @property
    def zero_poles(self):
        return lib.rq_network_zero_poles(self.handle)

    def _port(self, port):
        if isinstance(port, int):
            if not 0 <= port < len(self.ports):
                raise IndexError("rideq: network '%s' has %d ports" % (self.name, len(self.ports)))
            return port
        k = lib.rq_network_find_port(self.handle, _lib.b(port))
        if k < 0:
            raise KeyError("rideq: network '%s' has no port '%s' (ports: %s)" % (self.name, port,
                                                                                  ", ".join(self.ports)))
        return k

    def dynstiff(self, freq_hz=None, s=None):
        """Dynamic stiffness at the ports, Z_PP(s) (N/m, N m/rad), as a
        complex array (n, ports, ports) over freq_hz (s = j 2 pi f) or over
        the complex frequencies s (1/s).  NumericError when Z_ii(s) is
        singular (s is a pole with the ports fixed)."""
        if s is None:
            f = np.atleast_1d(np.asarray(freq_hz, dtype=float))
            sv = 2j * np.pi * f
        else:
            sv = np.atleast_1d(np.asarray(s, dtype=complex))
        n = len(self.ports)
        out = np.zeros((len(sv), n, n), dtype=complex)
        buf = np.zeros(2 * n * n + 2)
        p = self.handle
        for k, sk in enumerate(sv):
            st = lib.rq_network_dynstiff(p, sk.real, sk.imag, _ptr(buf), n, None)
            if st == ERR_NUMERIC:
                raise NumericError("network '%s': Z_ii is singular at s = %r (a pole with the ports fixed)"
                                   % (self.name, complex(sk)), st)
            check_status(st)
            z = buf[0:2 * n * n:2] + 1j * buf[1:2 * n * n:2]
            out[k] = z.reshape(n, n).T
        return out

    def response(self, s, xp):
        """DOF displacements and output values (complex) for complex port
        displacements xp at complex frequency s: (x, y)."""
        p = self.handle
        xp = np.asarray(xp, dtype=complex)
        if xp.shape != (len(self.ports),):
            raise ValueError("rideq: xp needs %d port displacements" % len(self.ports))
        xin = np.empty(2 * len(xp))
        xin[0::2], xin[1::2] = xp.real, xp.imag
        x = np.zeros(2 * len(self.dofs) + 2)
        y = np.zeros(2 * len(self.outputs) + 2)
        s = complex(s)
        st = lib.rq_network_response(p, s.real, s.imag, _ptr(xin), _ptr(x), _ptr(y))
        if st == ERR_NUMERIC:
            raise NumericError("network '%s': Z_ii is singular at s = %r" % (self.name, s), st)
        check_status(st)
        nd, no = len(self.dofs), len(self.outputs)
        return x[0:2 * nd:2] + 1j * x[1:2 * nd:2], y[0:2 * no:2] + 1j * y[1:2 * no:2]

    def frf(self, drive, freq_hz):
        """Frequency response to a unit acceleration of port `drive` (label
        or index) at freq_hz (Hz, > 0), every output (rideq frf)."""
        k = self._port(drive)
        f = np.ascontiguousarray(np.atleast_1d(np.asarray(freq_hz, dtype=float)))
        no = len(self.outputs)
        re = np.zeros(no * len(f))
        im = np.zeros(no * len(f))
        fail = ctypes.c_size_t()
        st = lib.rq_network_frf(self.handle, k, len(f), _ptr(f), _ptr(re), _ptr(im), max(no, 1),
                                ctypes.byref(fail))
        if st == ERR_NUMERIC:
            raise NumericError("network '%s': Z_ii is singular at %r Hz (an undamped mode with the ports fixed)"
                               % (self.name, float(f[fail.value])), st)
        check_status(st)
        vals = (re + 1j * im).reshape(len(f), no).T.copy()
        return NetworkFRF(self.ports[k], f, list(self.outputs), list(self.output_quantities), vals)

    def export(self, path):
        """Write A, B, C, D with names: OUT.mat (MATLAB v5) or OUT.mtx
        (Matrix Market OUT_A.mtx ...)."""
        st = lib.rq_network_export(self.handle, _lib.b(path))
        check_status(st, None, "rideq")

    def __repr__(self):
        return "<rideq.Network %r: %d ports, %d DOFs, %d outputs>" % (self.name, len(self.ports), len(self.dofs),
                                                                     len(self.outputs))
