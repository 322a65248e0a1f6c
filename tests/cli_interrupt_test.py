"""Ctrl-C (SIGINT) and SIGTERM on a running `vamir reconstruct`: exit 130 soon after, no output
and no temporary file left, an existing output of the same name intact.

Usage: cli_interrupt_test.py VAMIR
"""
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import cli_support

VAMIR = None
# Generous for a loaded 2-core machine (the suite runs tests side by side): an idle one stops
# within a second, the longest stage between two checks of the cancellation flag.
STOP_WITHIN_SECONDS = 10.0


class Interrupt(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.case = os.path.join(cls.tmp.name, "spheres.vti")
        subprocess.run([VAMIR, "generate", "spheres", "--res", "40", "-o", cls.case], check=True,
                       stdout=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def interrupt_after(self, seconds, signum, strategy="explicit"):
        out_dir = tempfile.mkdtemp(dir=self.tmp.name)
        mesh = os.path.join(out_dir, "out.vtp")
        with open(mesh, "w") as f:
            f.write("an earlier result\n")
        report = os.path.join(out_dir, "report.json")
        run = subprocess.Popen([VAMIR, "reconstruct", self.case, "-o", mesh, "--report", report,
                                "--strategy", strategy],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.assertTrue(cli_support.wait_until_signals_are_watched(run))
        time.sleep(seconds)
        sent = time.monotonic()
        run.send_signal(signum)
        _, err = run.communicate(timeout=60)
        took = time.monotonic() - sent
        print(f"{strategy}: signal {signum} after {seconds} s: exit {run.returncode} "
              f"{took:.2f} s later")
        self.assertEqual(run.returncode, 130, err)
        self.assertLess(took, STOP_WITHIN_SECONDS)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("interrupted", err)
        with open(mesh) as f:
            self.assertEqual(f.read(), "an earlier result\n")
        self.assertEqual(sorted(os.listdir(out_dir)), ["out.vtp"], "no report, no temporary file")

    def test_ctrl_c_in_the_first_stages(self):
        self.interrupt_after(0.5, signal.SIGINT)

    def test_ctrl_c_during_the_sweeps(self):
        self.interrupt_after(3.0, signal.SIGINT)

    def test_sigterm_during_the_sweeps(self):
        self.interrupt_after(2.0, signal.SIGTERM)

    def test_ctrl_c_while_the_level_sets_are_built(self):
        self.interrupt_after(1.5, signal.SIGINT, "levelset")

    def test_ctrl_c_during_the_level_set_steps(self):
        # The level sets of spheres 40^3 take about 3 s to build and each step about 2 s: the
        # flag is read inside the steps.
        self.interrupt_after(6.0, signal.SIGINT, "levelset")


if __name__ == "__main__":
    VAMIR = sys.argv.pop(1)
    unittest.main(verbosity=2)
