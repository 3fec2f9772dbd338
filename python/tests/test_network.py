"""Networks from Python against `rideq compile --json` and `rideq frf
--json` on the same files: the same doubles."""
import glob
import os
import unittest

import numpy as np

import rideq
from util import ROOT, cli, cli_json, cplx, path, same

NETWORKS = sorted(os.path.relpath(f, ROOT) for f in glob.glob(path("examples", "**", "*.yaml"), recursive=True)
                  if rideq.kind(f) == "network")
FREQ = [0.7, 3.3, 12.5, 24.75, 61.0]


class TestCompile(unittest.TestCase):
    def test_found_networks(self):
        self.assertGreaterEqual(len(NETWORKS), 10)

    def test_statespace_modes(self):
        for f in NETWORKS:
            with self.subTest(network=f):
                ref = cli_json("compile", f, "--json")
                with rideq.load(path(f)) as net:
                    self.assertIsInstance(net, rideq.Network)
                    ss = net.statespace()
                    self.assertEqual(net.name, ref["name"])
                    self.assertEqual(net.ports, ref["ports"])
                    self.assertEqual(len(ss.states), ref["states"])
                    r = ref["statespace"]
                    self.assertEqual(ss.inputs, r["inputs"])
                    self.assertEqual(ss.outputs, r["outputs"])
                    self.assertEqual(ss.states, r["state_names"])
                    for m in "ABCD":
                        a = getattr(ss, m)
                        if not r[m]:
                            self.assertEqual(a.size, 0)
                            continue
                        same(self, a, r[m], "%s.%s" % (f, m))
                    modes = net.modes()
                    same(self, [{"frequency_hz": m.frequency_hz, "damping_ratio": m.damping_ratio} for m in modes],
                         ref["modes"], f + ".modes")
                    for m in modes:  # the pole gives the frequency and damping it is reported with
                        self.assertAlmostEqual(abs(m.pole) / (2 * np.pi), m.frequency_hz, delta=1e-12 * m.frequency_hz)
                    same(self, net.real_poles(), ref["real_poles"], f + ".real_poles")
                    self.assertEqual(net.rigid_body_modes, ref["rigid_body_modes"])
                    self.assertEqual(net.zero_poles, ref["zero_poles"])


class TestFRF(unittest.TestCase):
    def test_every_port(self):
        for f in NETWORKS:
            with rideq.load(path(f)) as net:
                for port in net.ports:
                    with self.subTest(network=f, port=port):
                        st, out, err = cli("frf", f, "--drive", port, "--freq", ",".join(map(repr, FREQ)), "--json",
                                           check=False)
                        if st == 1:  # an undamped mode on a grid frequency: Python says so too
                            with self.assertRaises(rideq.NumericError):
                                net.frf(port, FREQ)
                            continue
                        self.assertEqual(st, 0, err)
                        import json
                        ref = json.loads(out)
                        res = net.frf(port, FREQ)
                        same(self, res.frequency_hz, ref["frequency_hz"])
                        self.assertEqual(res.outputs, [r["output"] for r in ref["responses"]])
                        self.assertEqual(res.quantities, [r["quantity"] for r in ref["responses"]])
                        for i, r in enumerate(ref["responses"]):
                            cplx(self, res.values[i], r["re"], r["im"], "%s %s->%s" % (f, port, r["output"]))

    def test_dynstiff_is_apparent_mass_times_s2(self):
        # Z_PP(s) at the drive port against the port force per unit
        # acceleration (apparent mass, kg): Z = s^2 * M_app, a second route
        for f in NETWORKS:
            with rideq.load(path(f)) as net:
                if not net.ports:
                    continue
                try:
                    z = net.dynstiff(FREQ)
                    fr = net.frf(0, FREQ)
                except rideq.NumericError:
                    continue
                s2 = (2j * np.pi * np.asarray(FREQ)) ** 2
                for j, port in enumerate(net.ports):
                    m = fr[port + ".force"]
                    np.testing.assert_allclose(z[:, j, 0], s2 * m, rtol=1e-9, atol=1e-9 * np.abs(z).max(),
                                               err_msg="%s %s" % (f, port))

    def test_response_matches_frf(self):
        # unit acceleration of port 0: displacement xp = 1/s^2
        with rideq.load(path("examples/absorbers/den-hartog-absorber.yaml")) as net:
            fr = net.frf("host", FREQ)
            for k, fk in enumerate(FREQ):
                s = 2j * np.pi * fk
                x, y = net.response(s, [1 / s ** 2])
                np.testing.assert_allclose(y, fr.values[:, k], rtol=1e-12)
                self.assertEqual(len(x), len(net.dofs))

    def test_closed_form_den_hartog(self):
        # host port force per unit acceleration of a Kelvin-mounted mass:
        # M_app = m (k + c s) / (m s^2 + c s + k), from the file's params
        net = rideq.load(path("examples/absorbers/den-hartog-absorber.yaml"))
        M, K, mu = 500.0, 2.0e6, 0.1
        f_p = np.sqrt(K / M) / (2 * np.pi)
        m = mu * M
        k = m * (2 * np.pi * f_p / (1 + mu)) ** 2
        c = 2 * np.sqrt(3 * mu / (8 * (1 + mu) ** 3)) * m * 2 * np.pi * f_p
        s = 2j * np.pi * np.asarray(FREQ)
        np.testing.assert_allclose(net.frf("host", FREQ)["host.force"], m * (k + c * s) / (m * s ** 2 + c * s + k),
                                   rtol=1e-12)
        net.close()

    def test_bad_drive(self):
        with rideq.load(path("examples/absorbers/den-hartog-absorber.yaml")) as net:
            with self.assertRaises(KeyError):
                net.frf("nosuch", FREQ)


if __name__ == "__main__":
    unittest.main()
