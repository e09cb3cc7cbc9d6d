#!/usr/bin/env python3
"""Tests of bench/gpu/compare_forward.py, the CPU-GPU forward comparison of issue 4 (run as a ctest)."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "bench", "gpu", "compare_forward.py")


def write_sto(path, times, columns):
    """A minimal .sto as `kneesim run` writes it: header, endheader, labels, tab-separated rows."""
    names = list(columns)
    with open(path, "w") as f:
        f.write(f"forces\nversion=1\nnRows={len(times)}\nnColumns={len(names) + 1}\ninDegrees=no\nendheader\n")
        f.write("\t".join(["time"] + names) + "\n")
        for i, t in enumerate(times):
            f.write("\t".join([repr(t)] + [repr(columns[n][i]) for n in names]) + "\n")


class CompareForwardTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.times = [0.002 * i for i in range(51)]
        self.force = [1000 * math.sin(10 * t) + 1500 for t in self.times]

    def tearDown(self):
        self.dir.cleanup()

    def sto(self, name, scale=1.0, offset=0.0, times=None, extra=None):
        path = os.path.join(self.dir.name, name)
        columns = {"tf_contact.force_y": [scale * f + offset for f in self.force],
                   "tf_contact.contact_area": [0.0] * len(self.times),  # below the floor: compared absolutely
                   "ligament.force": [1.0] * len(self.times)}  # not a contact column: ignored
        if extra:
            columns.update(extra)
        write_sto(path, times or self.times, columns)
        return path

    def compare(self, *args):
        result = subprocess.run([sys.executable, SCRIPT, *args, "--prefix", "tf_contact"], capture_output=True,
                                text=True)
        return result.returncode, result.stdout

    def test_identical_histories_pass(self):
        code, out = self.compare(self.sto("a.sto"), self.sto("b.sto"))
        self.assertEqual(code, 0, out)
        self.assertIn("ok", out.splitlines()[-1])

    def test_a_difference_above_rtol_fails_without_a_reference(self):
        # 2.5 N on a 2500 N peak: 1e-3 relative against the default rtol of 1e-6.
        code, out = self.compare(self.sto("a.sto"), self.sto("b.sto", offset=2.5))
        self.assertEqual(code, 1, out)
        self.assertIn("FAILS", out)

    def test_other_columns_are_not_compared(self):
        a = self.sto("a.sto")
        b = self.sto("b.sto", extra={"ligament.force": [2.0] * len(self.times)})
        self.assertEqual(self.compare(a, b)[0], 0)

    def test_with_a_reference_the_bound_is_twice_the_integration_error(self):
        a, b = self.sto("a.sto"), self.sto("b.sto", offset=2.5)
        # Integration error 1.3 N: 2.5 <= 2 x 1.3 passes; 1.2 N: 2.5 > 2.4 fails.
        code, out = self.compare(a, b, "--reference", self.sto("ref_ok.sto", offset=1.3))
        self.assertEqual(code, 0, out)
        code, out = self.compare(a, b, "--reference", self.sto("ref_tight.sto", offset=1.2))
        self.assertEqual(code, 1, out)
        self.assertIn("twice the CPU's integration error", out.splitlines()[-1])

    def test_different_report_times_fail(self):
        shifted = [t + 1e-4 for t in self.times]
        code, out = self.compare(self.sto("a.sto"), self.sto("b.sto", times=shifted))
        self.assertEqual(code, 1, out)
        self.assertIn("times differ", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
