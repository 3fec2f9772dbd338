"""rideq.iso against `rideq iso weights --json` and `rideq iso rate --json`
on the same input (the same doubles), and against closed forms."""
import json
import os
import shutil
import tempfile
import unittest

import numpy as np

import rideq
from rideq import iso
from util import cli, cli_json, same

FREQ = [0.1, 0.5, 1.0, 4.0, 8.0, 16.0, 31.5, 80.0, 250.0]
NAMES = ["Wk", "Wd", "Wf", "Wc", "We", "Wj", "Wb", "Wm", "Wh"]


class TestWeightings(unittest.TestCase):
    def test_analogue(self):
        fl = ",".join(map(repr, FREQ))
        for w in NAMES:
            for bl in (False, True):
                with self.subTest(w=w, band_limiting=bl):
                    ref = cli_json("iso", "weights", "--weighting", w, "--freq", fl, "--json",
                                   *(["--band-limiting"] if bl else []))
                    fac, ph = iso.weight_polar(w, FREQ, band_limiting=bl)
                    same(self, fac, ref["factor"], w + ".factor")
                    same(self, ph, ref["phase_deg"], w + ".phase")
                    h = iso.weight(w, FREQ, band_limiting=bl)
                    np.testing.assert_allclose(np.abs(h), fac, rtol=1e-14)

    def test_closed_form_band_limiting(self):
        # Hh Hl of Wk: two Butterworth sections, 0.4 Hz and 100 Hz (Table 3)
        p = iso.weighting_params("Wk")
        f = np.array(FREQ)
        s = 2j * np.pi * f
        w1, w2 = 2 * np.pi * p["f1"], 2 * np.pi * p["f2"]
        hh = s ** 2 / (s ** 2 + w1 / p["q1"] * s + w1 ** 2)
        hl = w2 ** 2 / (s ** 2 + w2 / p["q2"] * s + w2 ** 2)
        np.testing.assert_allclose(iso.weight("Wk", f, band_limiting=True), hh * hl, rtol=1e-13)
        self.assertEqual(iso.weighting_band("Wk"), (0.5, 80.0))

    def test_digital(self):
        fs = 400.0
        fl = [f for f in FREQ if f < fs / 2]
        for w in ("Wk", "Wd", "Wc", "We", "Wj", "Wb", "Wm"):
            with self.subTest(w=w):
                ref = cli_json("iso", "weights", "--weighting", w, "--freq", ",".join(map(repr, fl)), "--digital",
                               "--fs", repr(fs), "--json")
                with iso.Filter(w, fs) as flt:
                    fac, ph = flt.response_polar(fl)
                    same(self, fac, ref["factor"])
                    same(self, ph, ref["phase_deg"])
                    d = ref["digital"]
                    same(self, flt.sos, d["sos"], "sos")
                    a = flt.accuracy()
                    same(self, list(a.band_hz), d["band_hz"])
                    for k in ("band_truncated", "max_deviation", "at_hz", "max_phase_deg", "within_tolerance"):
                        same(self, getattr(a, k), d[k], k)

    def test_filter_is_its_sos(self):
        # running the filter equals the direct-form cascade of its sections
        fs = 200.0
        x = np.random.default_rng(1).standard_normal(4000)
        with iso.Filter("Wk", fs) as flt:
            y = flt.run(x)
            ref = x.copy()
            for b0, b1, b2, a1, a2 in flt.sos:
                out = np.zeros_like(ref)
                x1 = x2 = y1 = y2 = 0.0
                for n, v in enumerate(ref):
                    out[n] = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2
                    x2, x1, y2, y1 = x1, v, y1, out[n]
                ref = out
        np.testing.assert_allclose(y, ref, rtol=1e-9, atol=1e-12)

    def test_bad_inputs(self):
        with self.assertRaises(ValueError):
            iso.weighting("Wz")
        with self.assertRaises(rideq.Error):
            iso.Filter("Wh", 10.0)  # fs/2 below the bottom of its band


class TestRate(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        fs = 1000.0
        t = np.arange(20000) / fs
        rng = np.random.default_rng(2631)
        cls.fs = fs
        cls.x = np.column_stack([0.3 * np.sin(2 * np.pi * 3 * t) + 0.05 * rng.standard_normal(t.size),
                                 0.2 * np.sin(2 * np.pi * 7 * t + 1),
                                 9.81 + 0.8 * np.sin(2 * np.pi * 5 * t) + 0.3 * np.sin(2 * np.pi * 1.3 * t)])
        cls.csv = os.path.join(cls.tmp, "acc.csv")
        with open(cls.csv, "w") as f:
            f.write("t,x,y,z\n")
            for i in range(t.size):  # repr: the file holds the same doubles
                f.write("%r,%r,%r,%r\n" % (t[i], *cls.x[i]))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_rate_csv_and_arrays(self):
        for purpose in ("comfort", "health", "sickness", "perception"):
            with self.subTest(purpose=purpose):
                ref = cli_json("iso", "rate", self.csv, "--fs", "1000", "--ignore-time", "--purpose", purpose,
                               "--exposure", "3600", "--json")
                rep = iso.rate_csv(self.csv, fs_hz=1000, ignore_time=True, purpose=purpose, exposure_s=3600)
                same(self, rep.a_v, ref["a_v"], "a_v")
                self.assertEqual(rep.rows, ref["rows"])
                if purpose == "comfort":
                    self.assertEqual(rep.comfort, ref["comfort"])
                    self.assertEqual(iso.comfort_classes(rep.a_v), ref["comfort"])
                for ch, rc in zip(rep.channels, ref["channels"]):
                    self.assertEqual((ch.axis, ch.column, ch.weighting), (rc["axis"], rc["column"], rc["weighting"]))
                    same(self, ch.k, rc["k"])
                    for k in ("a_w", "mtvv", "mtvv_time_s", "mtvv_exponential", "vdv", "msdv", "peak", "peak_time_s",
                              "crest_factor"):
                        same(self, getattr(ch.metrics, k), rc[k], "%s.%s" % (ch.axis, k))
                    same(self, ch.vdv_exposure, rc["vdv_exposure"])
                # the same metrics from the NumPy arrays, no file
                cols = [ch.column for ch in rep.channels]
                data = self.x[:, ["xyz".index(c) for c in cols]]
                ms = iso.rate(data, self.fs, [ch.weighting for ch in rep.channels])
                for m, ch in zip(ms, rep.channels):
                    for k in ("a_w", "mtvv", "vdv", "msdv", "peak", "crest_factor", "mtvv_exponential"):
                        same(self, getattr(m, k), getattr(ch.metrics, k), "%s.%s from arrays" % (ch.axis, k))
                if purpose == "sickness":
                    ms = ref["motion_sickness"]
                    same(self, rep.msdv_z, ms["msdv"])
                    same(self, rep.msdv_z_exposure, ms["msdv_exposure"])
                    same(self, rep.sickness_percent, ms["percent_vomiting"])
                    same(self, iso.sickness_percent(rep.msdv_z_exposure), ms["percent_vomiting"])
                if purpose == "health":
                    h, rh = rep.health, ref["health"]
                    same(self, [h.exposure_s, h.a_w, h.vdv, [h.b1_lower, h.b1_upper], h.b1, h.b2],
                         [rh["exposure_s"], rh["a_w"], rh["vdv"], rh["b1_zone"], rh["b1"], rh["b2"]], "health")
                self.assertEqual(rep.warnings, ref["warnings"])

    def test_metrics_closed_form(self):
        # a sine through no weighting: a_w = A/sqrt2, VDV^4 = 3/8 A^4 T, crest sqrt2
        fs, A, f = 2000.0, 0.7, 5.0
        t = np.arange(int(10 * fs)) / fs
        m = iso.rate(A * np.sin(2 * np.pi * f * t), fs, "none")
        self.assertAlmostEqual(m.a_w, A / np.sqrt(2), delta=1e-12)
        self.assertAlmostEqual(m.vdv, (3 / 8 * A ** 4 * 10) ** 0.25, delta=1e-9)
        self.assertAlmostEqual(m.crest_factor, np.sqrt(2), delta=1e-6)
        self.assertAlmostEqual(m.msdv, np.sqrt(A ** 2 / 2 * 10), delta=1e-9)
        self.assertAlmostEqual(iso.a_w(A * np.sin(2 * np.pi * f * t), fs, "none"), m.a_w, delta=0)
        rr = iso.running_rms(A * np.sin(2 * np.pi * f * t), fs, 1.0)
        self.assertAlmostEqual(rr[-1], A / np.sqrt(2), delta=1e-9)
        self.assertAlmostEqual(iso.vdv_for_exposure(2.0, 10.0, 160.0), 4.0, delta=1e-15)

    def test_harmonic_against_time_domain(self):
        # rate_harmonic (exact) against sampling the same periodic signal
        f = np.array([5.0, 10.0])
        amp = np.array([0.4 + 0.1j, 0.05 - 0.2j])
        r = iso.rate_harmonic(f, [("none", 1.0, amp)], exposure_s=1.0)
        fs = 4000.0
        t = np.arange(int(fs)) / fs
        a = np.real(amp[0] * np.exp(2j * np.pi * f[0] * t) + amp[1] * np.exp(2j * np.pi * f[1] * t))
        self.assertAlmostEqual(r.a_v, np.sqrt(np.mean(a ** 2)), delta=1e-12)
        self.assertAlmostEqual(r.vdv_total, np.sum(a ** 4 / fs) ** 0.25, delta=1e-9)
        self.assertTrue(r.commensurate)
        self.assertAlmostEqual(r.period_s, 0.2, delta=1e-12)

    def test_comfort_and_factors(self):
        bands = iso.comfort_bands()
        self.assertEqual(len(bands), 6)
        for lo, hi, label in bands:
            mid = (lo + min(hi, 4.0)) / 2
            self.assertIn(label, iso.comfort_classes(mid))
        self.assertEqual(iso.axis_factor("seated", "seat", "health", "x")[:2], ("Wd", 1.4))
        self.assertEqual(iso.axis_factor("seated", "seat", "comfort", "z")[:2], ("Wk", 1.0))
        h = iso.health_assess(0.6, 10.0, 8 * 3600.0)
        self.assertEqual(h.b1, "within")


if __name__ == "__main__":
    unittest.main()


class TestRateErrors(unittest.TestCase):
    """Bad data: the positioned diagnostics of the command, as data."""
    FLAGS = (("--fs FS", "fs_hz=FS"), ("--axis x=COLUMN", "axes={'x': COLUMN}"),
             ("--weighting COLUMN=W", "weightings={COLUMN: W}"), ("leave out --fs", "leave out fs_hz"),
             ("add --ignore-time", "add ignore_time=True"))

    def as_python(self, text):
        for a, b in self.FLAGS:
            text = text.replace(a, b)
        return text

    def test_bad_files(self):
        for f in ("tests/cli/data/iso_bad_value.csv", "tests/cli/data/iso_missing.csv"):
            with self.subTest(file=f):
                st, _, err = cli("iso", "rate", f, "--fs", "100", check=False)
                self.assertEqual(st, 2)
                with self.assertRaises(rideq.Error) as cm:
                    iso.rate_csv(os.path.join(ROOT_DIR, f), fs_hz=100)
                e = cm.exception
                got = str(e).replace(ROOT_DIR + "/", "")
                self.assertEqual(got, self.as_python(err))
                self.assertEqual(e.diagnostics[0].line, int(err.split(":")[1]))
                self.assertEqual(e.diagnostics[0].column, int(err.split(":")[2]))


ROOT_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
