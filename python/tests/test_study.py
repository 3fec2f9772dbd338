"""Studies and plants from Python against `rideq run --json`, `rideq frf
--json` and the files `rideq run -o DIR` writes, on the same input."""
import filecmp
import json
import os
import shutil
import tempfile
import unittest

import numpy as np

import rideq
from util import ROOT, cli, cli_json, cplx, path, same

STUDY = "examples/helicopter/study.yaml"


# read from res.json() only: the rotor-speed band's worst case, the
# per-harmonic levels and criteria verdicts (the polar form of
# "acceleration" and its ratios to limits; tests/cli/harmonic_levels.sh,
# criteria.sh), the SEAT value and the contact points (tests/cli/contacts.sh)
JSON_ONLY = {"band_worst", "levels", "criteria", "seat_value", "contacts", "a_v_total"}


def seat_json(s):
    """A SeatResult as results.json writes a seat."""
    return {"occupied": s.occupied, "role": s.role, "a_w": dict(zip("xyz", s.a_w.tolist())), "a_v": s.a_v,
            "comfort": list(s.comfort), "vdv": s.vdv, "vdv_rel": s.vdv_rel, "crest_factor": s.crest_factor,
            "acceleration": {ax: {"re": s.acceleration[:, i].real.tolist(), "im": s.acceleration[:, i].imag.tolist()}
                             for i, ax in enumerate("xyz")}}


class TestRun(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def compare(self, res, ref):
        self.assertEqual(res.study, ref["study"])
        same(self, res.harmonics_hz, ref["harmonics_hz"], "harmonics")
        self.assertEqual(list(res.configurations), list(ref["configurations"]))
        for name, c in res.configurations.items():
            rc = ref["configurations"][name]
            same(self, c.pi, rc["pi"], name + ".pi")
            same(self, c.rcond_min, rc["rcond_min"], name + ".rcond_min")
            self.assertEqual(list(c.seats), list(rc["seats"]))
            for sname, s in c.seats.items():
                mine = seat_json(s)
                theirs = rc["seats"][sname]
                self.assertLessEqual(set(theirs) - set(mine), JSON_ONLY, "%s.%s keys" % (name, sname))
                same(self, mine, {k: v for k, v in theirs.items() if k not in JSON_ONLY}, "%s.%s" % (name, sname))
        # the whole document, as the library prints it for Python
        same(self, res.json(), ref, "results.json")

    def test_run_default(self):
        ref = cli_json("run", STUDY, "--json", "--no-report", "-o", self.tmp)
        with rideq.load(path(STUDY)) as st:
            self.assertIsInstance(st, rideq.Study)
            self.assertEqual(st.seats, [s["name"] for s in ref["seats"]])
            self.assertEqual(st.crew, [s["role"] == "crew" for s in ref["seats"]])
            self.assertEqual(st.baseline, ref["baseline"])
            with st.run() as res:
                self.compare(res, ref)
                self.assertTrue(res.complete)
                self.assertIsNone(res.overall)

    def test_overrides_occupancy_threads(self):
        args = ["--set", "study.m_msa=21.5", "--set", "loads.rpm=300", "--occupied", "CBN1R,CBN3L,CBN4R"]
        ref = cli_json("run", STUDY, "--json", "--no-report", "-o", self.tmp, *args)
        st = rideq.load(path(STUDY), set={"study.m_msa": 21.5, "loads.rpm": 300})
        for threads in (1, 2):
            res = st.run(occupied=["CBN1R", "CBN3L", "CBN4R"], threads=threads)
            self.compare(res, ref)
            self.assertEqual(res.overrides, [("study.m_msa", 21.5), ("loads.rpm", 300.0)])
            self.assertFalse(res["baseline"].seats["CBN1L"].occupied)
        st.close()

    def test_expression_override(self):
        ref = cli_json("run", STUDY, "--json", "--no-report", "-o", self.tmp, "--set", "study.m_msa=m_mva*0.5+1")
        with rideq.load(path(STUDY), set={"study.m_msa": "m_mva*0.5+1"}) as st, st.run() as res:
            self.compare(res, ref)

    def test_monolithic(self):
        ref = cli_json("run", STUDY, "--json", "--no-report", "-o", self.tmp, "--monolithic")
        with rideq.load(path(STUDY)) as st, st.run(monolithic=True) as res:
            self.compare(res, ref)

    def test_overall(self):
        ref = cli_json("run", STUDY, "--json", "--no-report", "-o", self.tmp, "--overall")
        with rideq.load(path(STUDY)) as st, st.run(overall=True) as res:
            self.compare(res, ref)
            ov = res.overall
            self.assertEqual(list(ov.rows), list(ref["overall"]))
            for conf, rows in ov.rows.items():
                for row, rr in zip(rows, ref["overall"][conf]):
                    for k in ("n_p", "distributions", "pi_min", "pi_max", "pi_mean", "pi_std", "exhaustive"):
                        same(self, getattr(row, k), rr[k], "%s.%d.%s" % (conf, row.n_p, k))
                    self.assertEqual(list(row.seats_min), rr["seats_min"])
                    self.assertEqual(list(row.seats_max), rr["seats_max"])
            self.assertEqual(ov.passengers, sum(1 for c in st.crew if not c))
            self.assertEqual(ov.crew, sum(st.crew))
            self.assertEqual([r.n_p for r in ov.rows["msa"]], list(range(ov.passengers + 1)))

    def test_write_files_and_report(self):
        cdir, pdir = os.path.join(self.tmp, "cli"), os.path.join(self.tmp, "py")
        cli("run", STUDY, "-o", cdir, "--set", "study.m_mva=30")
        with rideq.load(path(STUDY), set={"study.m_mva": 30}) as st, st.run() as res:
            res.write(pdir, report=True)
            self.assertIn("CBN1R", res.table())
        for f in ("results.json", "seats.csv", "report.html"):
            self.assertTrue(filecmp.cmp(os.path.join(cdir, f), os.path.join(pdir, f), shallow=False), f)
        self.assertEqual(sorted(os.listdir(os.path.join(cdir, "plots"))),
                         sorted(os.listdir(os.path.join(pdir, "plots"))))

    def test_results_outlive_nothing_after_close(self):
        st = rideq.load(path(STUDY))
        res = st.run()
        pi = res["msa"].pi
        st.close()  # frees the results first: they borrow the study
        self.assertTrue(res.closed)
        self.assertEqual(res["msa"].pi, pi)  # the copied numbers stay
        with self.assertRaises(ValueError):
            res.json()
        with self.assertRaises(ValueError):
            st.run()

    def test_unknown_seat(self):
        with rideq.load(path(STUDY)) as st:
            with self.assertRaises(rideq.Error):
                st.run(occupied=["NOPE"])


class TestFRF(unittest.TestCase):
    FREQ = [5.0, 24.75, 49.5]

    def check(self, table, ref):
        same(self, table.frequency_hz, ref["frequency_hz"])
        self.assertEqual(table.drives, [r["drive"] for r in ref["responses"]])
        self.assertEqual(table.outputs, [r["output"] for r in ref["responses"]])
        self.assertEqual(table.quantities, [r["quantity"] for r in ref["responses"]])
        for i, r in enumerate(ref["responses"]):
            cplx(self, table.values[i], r["re"], r["im"], r["drive"] + "->" + r["output"])

    def test_plant(self):
        f = "examples/helicopter/plant.yaml"
        ref = cli_json("frf", f, "--drive", "all", "--freq", "5,24.75,49.5", "--json")
        p = rideq.load(path(f))
        self.assertIsInstance(p, rideq.Plant)
        t = p.frf(self.FREQ)
        self.check(t, ref)
        self.assertEqual(t[ref["responses"][0]["drive"], ref["responses"][0]["output"]].shape, (3,))

    def test_study_config(self):
        ref = cli_json("frf", STUDY, "--drive", "hub.z", "--freq", "5,24.75,49.5", "--json", "--config", "msa")
        with rideq.load(path(STUDY)) as s:
            self.check(s.frf(self.FREQ, "hub.z", config="msa"), ref)

    def test_plant_export(self):
        tmp = tempfile.mkdtemp()
        try:
            cli("export", "examples/helicopter/plant.yaml", "-o", os.path.join(tmp, "cli.mtx"))
            rideq.load(path("examples/helicopter/plant.yaml")).export(os.path.join(tmp, "py.mtx"))
            for m in "ABCD":
                self.assertTrue(filecmp.cmp(os.path.join(tmp, "cli_%s.mtx" % m), os.path.join(tmp, "py_%s.mtx" % m),
                                            shallow=False), m)
        finally:
            shutil.rmtree(tmp)


class TestLoad(unittest.TestCase):
    def test_kinds(self):
        self.assertEqual(rideq.load(path("examples/helicopter/loads.yaml")).kind, "loads")
        self.assertEqual(rideq.load(path("examples/helicopter/seats.yaml")).kind, "seatmap")

    def test_version(self):
        out = cli("--version")[1]
        self.assertIn(rideq.version(), out)
        major, minor, patch = map(int, rideq.version().split("."))
        self.assertEqual(rideq.version_number(), major * 10000 + minor * 100 + patch)


if __name__ == "__main__":
    unittest.main()


class TestNumericFailure(unittest.TestCase):
    D = "tests/cli/data/numeric"

    def test_harmonic_on_a_pole(self):
        tmp = tempfile.mkdtemp()
        try:
            st, _, err = cli("run", self.D + "/study.yaml", "-o", tmp, "--no-report", check=False)
            self.assertEqual(st, 1)
            with rideq.load(path(self.D, "study.yaml")) as s:
                with self.assertRaises(rideq.NumericError) as cm:
                    s.run()
                self.assertEqual(cm.exception.status, 1)
                # the command words it per configuration; the reason is the same
                self.assertIn(cm.exception.message, err)
                self.assertIn("singular at 5 Hz", cm.exception.message)
        finally:
            shutil.rmtree(tmp)

    def test_partial(self):
        tmp = tempfile.mkdtemp()
        try:
            st, _, err = cli("run", self.D + "/partial.yaml", "-o", tmp + "/cli", "--no-report", check=False)
            self.assertEqual(st, 1)
            with rideq.load(path(self.D, "partial.yaml")) as s, s.run(keep_partial=True) as res:
                self.assertFalse(res.complete)
                failed = {n: c.failure for n, c in res.configurations.items() if c.failure}
                self.assertEqual(list(failed), ["undamped-absorber"])
                self.assertIn("error: configuration 'undamped-absorber': %s\n" % failed["undamped-absorber"], err)
                res.write(tmp + "/py")
            with open(tmp + "/cli/results.partial.json") as a, open(tmp + "/py/results.partial.json") as b:
                same(self, json.load(b), json.load(a), "results.partial.json")
        finally:
            shutil.rmtree(tmp)
