"""Transactional outputs of the command line: every output of a run or none. A signal at any
moment of a run, a late failure, a planted symlink, colliding names or a name near the length
limit never leave a partial result, a temporary file or a changed earlier file.

Usage: cli_outputs_test.py VAMIR
"""
import hashlib
import json
import os
import shutil
import signal
import subprocess
import time
import unittest

import cli_support
from cli_support import TempDirTest, run

# A run whose writing takes a large share of its time: spheres 28^3 with no sweeps gives a mesh of
# about 570 000 faces and six region surfaces (about 40% of a 5-10 s run is writing).
CASE_ARGS = ["spheres", "--res", "28"]
RUN_ARGS = ["--max-sweeps", "0"]
SIGNALS = [signal.SIGINT, signal.SIGTERM, signal.SIGHUP]


def snapshot(directory):
    """Every file and directory under `directory`: relative path -> digest, "dir" or "link"."""
    found = {}
    for root, dirs, files in os.walk(directory):
        for name in dirs + files:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, directory)
            if os.path.islink(path):
                found[rel] = "link -> " + os.readlink(path)
            elif os.path.isdir(path):
                found[rel] = "dir"
            else:
                with open(path, "rb") as f:
                    found[rel] = hashlib.sha256(f.read()).hexdigest()
    return found


def temporaries(directory):
    """The temporary names under `directory`, by name only: a running command may rename or
    remove them while they are listed."""
    found = []
    for root, dirs, files in os.walk(directory):
        for name in dirs + files:
            rel = os.path.relpath(os.path.join(root, name), directory)
            if ".vamir-" in rel or ".tmp" in rel:
                found.append(rel)
    return found


def set_immutable(path, on):
    """chattr +i (or -i): as root the one way to make a file or directory refuse changes."""
    return subprocess.run(["chattr", "+i" if on else "-i", path],
                          capture_output=True).returncode == 0


class Outputs(TempDirTest):
    @classmethod
    def setUpClass(cls):
        cls.case_dir = os.path.join(os.environ.get("TMPDIR", "/tmp"),
                                    f"vamir_cli_outputs_{os.getpid()}")
        os.makedirs(cls.case_dir, exist_ok=True)
        cls.case = os.path.join(cls.case_dir, "spheres.vti")
        subprocess.run([cli_support.executable, "generate", *CASE_ARGS, "-o", cls.case],
                       check=True, stdout=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.case_dir)

    def setUp(self):
        super().setUp()
        self.immutable = []

    def tearDown(self):
        for path in self.immutable:
            set_immutable(path, False)
        super().tearDown()

    def make_immutable(self, path):
        if not set_immutable(path, True):
            self.skipTest("the filesystem has no immutable attribute (chattr +i)")
        self.immutable.append(path)

    def reconstruct_args(self, out_dir):
        return ["reconstruct", self.case, *RUN_ARGS, "-o", os.path.join(out_dir, "out.vtp"),
                "--report", os.path.join(out_dir, "report.json"),
                "--trace", os.path.join(out_dir, "trace.csv"),
                "--split-regions", os.path.join(out_dir, "regions")]

    def with_earlier_results(self, name):
        out_dir = self.path(name)
        os.makedirs(out_dir)
        with open(os.path.join(out_dir, "out.vtp"), "w") as f:
            f.write("an earlier result\n")
        with open(os.path.join(out_dir, "trace.csv"), "w") as f:
            f.write("an earlier trace\n")
        return out_dir

    def expect_one_line_error(self, r, code, named):
        self.assertEqual(r.returncode, code, r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(named, lines[0])
        self.assertNotIn("filesystem error", lines[0])
        return lines[0]

    # --- signals -------------------------------------------------------------------------------

    def test_a_signal_at_twenty_moments_leaves_all_outputs_or_none(self):
        reference_dir = self.path("reference")
        os.makedirs(reference_dir)
        proc = subprocess.Popen([cli_support.executable, *self.reconstruct_args(reference_dir)],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # Moments count from the start of main, as in the runs below.
        self.assertTrue(cli_support.wait_until_signals_are_watched(proc))
        started = time.monotonic()
        _, err = proc.communicate(timeout=120)
        whole = time.monotonic() - started
        self.assertEqual(proc.returncode, 0, err)
        reference = snapshot(reference_dir)
        deterministic = {k: v for k, v in reference.items() if k != "report.json"}
        with open(os.path.join(reference_dir, "report.json")) as f:
            writing = json.load(f)["seconds"]["write"]
        # Ten moments across the run, ten inside the writing at its end (the mesh, the regions,
        # the trace, the report and the commit).
        moments = [whole * (i + 0.5) / 10 for i in range(10)]
        moments += [whole - writing * 1.2 + writing * 1.3 * (i + 0.5) / 10 for i in range(10)]
        outcomes = []
        for i, at in enumerate(moments):
            out_dir = self.with_earlier_results(f"run{i}")
            before = snapshot(out_dir)
            signum = SIGNALS[i % len(SIGNALS)]
            proc = subprocess.Popen([cli_support.executable, *self.reconstruct_args(out_dir)],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            self.assertTrue(cli_support.wait_until_signals_are_watched(proc))
            time.sleep(at)
            writing_now = bool(temporaries(out_dir))
            proc.send_signal(signum)
            # A second signal: the watcher removes the temporaries at once (not near the
            # commit, where it would wait for the renames and end the run with them made).
            if i in (3, 7, 12, 16):
                time.sleep(0.05)
                proc.send_signal(signum)
            _, err = proc.communicate(timeout=120)
            after = snapshot(out_dir)
            outcomes.append((proc.returncode, writing_now))
            print(f"signal {signum} at {at:.2f} of {whole:.2f} s"
                  f"{' (temporaries on disk)' if writing_now else ''}: exit {proc.returncode}")
            self.assertEqual(temporaries(out_dir), [], f"moment {i}: {err}")
            if proc.returncode == 130:
                self.assertIn("interrupted", err)
                self.assertEqual(len(err.strip().splitlines()), 1, err)
                self.assertEqual(after, before, f"moment {i}: an output changed")
            else:
                # The signal came after the commit: every output complete.
                self.assertEqual(proc.returncode, 0, f"moment {i}: {err}")
                self.assertEqual({k: v for k, v in after.items() if k != "report.json"},
                                 deterministic, f"moment {i}")
                self.assertIn("report.json", after)
            shutil.rmtree(out_dir)
        self.assertGreaterEqual([code for code, _ in outcomes].count(130), 12, outcomes)
        # Some signals came while outputs were being written and were undone.
        self.assertGreaterEqual(outcomes.count((130, True)), 3, outcomes)

    def test_a_signal_to_a_command_that_never_checks_ends_it_with_nothing_written(self):
        out = self.path("big.vti")
        proc = subprocess.Popen([cli_support.executable, "generate", "spheres", "--res", "96",
                                 "-o", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True)
        self.assertTrue(cli_support.wait_until_signals_are_watched(proc))
        time.sleep(0.5)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
        if proc.returncode == 0:
            self.skipTest("generate finished before the signal")
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("interrupted", err)
        self.assertEqual(os.listdir(self.dir), [])

    # --- symlinks ------------------------------------------------------------------------------

    def test_planted_symlinks_are_never_followed(self):
        out_dir = self.path("out")
        os.makedirs(out_dir)
        precious = self.path("precious")
        with open(precious, "w") as f:
            f.write("keep me\n")
        # The output itself a symlink: replaced by a regular file, its target untouched.
        mesh = os.path.join(out_dir, "out.vtp")
        os.symlink(precious, mesh)
        proc = subprocess.Popen([cli_support.executable, "reconstruct", self.case, *RUN_ARGS,
                                 "-o", mesh, "--report", os.path.join(out_dir, "report.json")],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # The names the earlier scheme wrote to (<out>.tmp<pid>), planted before any write.
        for name in ["out.vtp", "report.json"]:
            os.symlink(precious, os.path.join(out_dir, f"{name}.tmp{proc.pid}"))
        _, err = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 0, err)
        with open(precious) as f:
            self.assertEqual(f.read(), "keep me\n")
        self.assertFalse(os.path.islink(mesh))
        with open(mesh, "rb") as f:
            self.assertTrue(f.read(64).startswith(b"<?xml"))
        for name in ["out.vtp", "report.json"]:
            self.assertTrue(os.path.islink(os.path.join(out_dir, f"{name}.tmp{proc.pid}")))
        self.assertEqual(sorted(temporaries(out_dir)),
                         [f"out.vtp.tmp{proc.pid}", f"report.json.tmp{proc.pid}"])

    # --- late failures -------------------------------------------------------------------------

    def test_a_report_that_cannot_be_written_leaves_no_mesh_and_the_earlier_one_intact(self):
        out_dir = self.with_earlier_results("out")
        locked = os.path.join(out_dir, "locked")
        os.makedirs(locked)
        self.make_immutable(locked)
        before = snapshot(out_dir)
        r = run("reconstruct", self.case, *RUN_ARGS, "-o", os.path.join(out_dir, "out.vtp"),
                "--trace", os.path.join(out_dir, "trace.csv"),
                "--split-regions", os.path.join(out_dir, "regions"),
                "--report", os.path.join(locked, "report.json"))
        self.expect_one_line_error(r, 1, "report.json")
        self.assertEqual(snapshot(out_dir), before, "no mesh, no regions, no trace changed")

    def test_saved_level_sets_are_part_of_the_transaction(self):
        case = self.path("in.vtk")
        self.assertEqual(run("generate", "letter-a", "-o", case).returncode, 0)
        locked = self.path("locked")
        os.makedirs(locked)
        self.make_immutable(locked)
        args = ["reconstruct", case, "--strategy", "levelset", "--max-sweeps", "2",
                "-o", self.path("out.vtp"), "--save-levelsets", self.path("levels.vdb")]
        r = run(*args, "--report", os.path.join(locked, "report.json"))
        self.expect_one_line_error(r, 1, "report.json")
        self.assertEqual(sorted(os.listdir(self.dir)), ["in.vtk", "locked"])
        r = run(*args)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(self.dir)), ["in.vtk", "levels.vdb", "locked", "out.vtp"])
        self.assertGreater(os.path.getsize(self.path("levels.vdb")), 0)

    def test_a_series_step_that_fails_leaves_no_output_of_it_and_the_collection_before_it(self):
        first, second = self.path("a.vtk"), self.path("b.vtk")
        self.assertEqual(run("generate", "letter-a", "-o", first).returncode, 0)
        self.assertEqual(run("generate", "junction", "-o", second).returncode, 0)
        # The second step's report cannot replace an immutable file: its commit fails.
        with open(self.path("r_1.json"), "w") as f:
            f.write("fixed\n")
        self.make_immutable(self.path("r_1.json"))
        r = run("reconstruct", first, second, "--strategy", "plic",
                "-o", self.path("out_{time}.vtp"), "--report", self.path("r_{time}.json"))
        self.expect_one_line_error(r, 1, "r_1.json")
        self.assertEqual(sorted(os.listdir(self.dir)),
                         ["a.vtk", "b.vtk", "out.pvd", "out_0.vtp", "r_0.json", "r_1.json"])
        with open(self.path("out.pvd")) as f:
            collection = f.read()
        self.assertIn('file="out_0.vtp"', collection)
        self.assertNotIn("out_1.vtp", collection)

    def test_a_rename_onto_an_immutable_file_undoes_the_others(self):
        out_dir = self.with_earlier_results("out")
        report = os.path.join(out_dir, "report.json")
        with open(report, "w") as f:
            f.write("an earlier report\n")
        self.make_immutable(report)
        before = snapshot(out_dir)
        r = run(*self.reconstruct_args(out_dir))
        line = self.expect_one_line_error(r, 1, "report.json")
        self.assertIn("Operation not permitted", line)
        self.assertEqual(snapshot(out_dir), before, "the mesh, trace and regions were put back")

    def test_split_regions_that_cannot_be_made_leave_no_directory(self):
        out_dir = self.with_earlier_results("out")
        self.make_immutable(out_dir)
        r = run("reconstruct", self.case, *RUN_ARGS, "-o", self.path("mesh.vtp"),
                "--split-regions", os.path.join(out_dir, "regions"))
        self.expect_one_line_error(r, 1, "regions")
        set_immutable(out_dir, False)
        self.assertEqual(sorted(os.listdir(out_dir)), ["out.vtp", "trace.csv"])
        self.assertEqual(sorted(os.listdir(self.dir)), ["out"], "no mesh either")

    # --- colliding names -----------------------------------------------------------------------

    def test_an_output_that_is_the_input_or_another_output_is_refused(self):
        case = self.path("in.vtk")
        self.assertEqual(run("generate", "letter-a", "-o", case).returncode, 0)
        os.link(case, self.path("hard.vtk"))
        os.symlink(case, self.path("soft.vtk"))
        with open(case, "rb") as f:
            original = f.read()
        collisions = [
            (["-o", case], ["-o", "the input"]),
            (["-o", self.path("x.vtp"), "--report", case], ["--report", "the input"]),
            (["-o", self.path("hard.vtk")], ["-o", "the input"]),
            (["-o", self.path("soft.vtk")], ["-o", "the input"]),
            (["-o", self.path("same.vtp"), "--report", self.path("same.vtp")],
             ["--report", "-o"]),
            (["-o", self.path("a.vtp"), "--trace", self.path("./a.vtp")], ["--trace", "-o"]),
        ]
        for options, named in collisions:
            r = run("reconstruct", case, "--strategy", "plic", *options)
            line = self.expect_one_line_error(r, 2, named[0])
            self.assertIn(named[1], line)
            with open(case, "rb") as f:
                self.assertEqual(f.read(), original)
        self.assertEqual(sorted(os.listdir(self.dir)), ["hard.vtk", "in.vtk", "soft.vtk"])

    def test_every_command_refuses_to_write_over_its_input(self):
        case = self.path("in.vtk")
        self.assertEqual(run("generate", "letter-a", "-o", case).returncode, 0)
        trace = self.path("trace.png")  # plot reads a trace by its content, whatever its name
        self.assertEqual(run("reconstruct", case, "--strategy", "plic", "-o",
                             self.path("mesh.vtp"), "--trace", trace).returncode, 0)
        os.symlink(case, self.path("link.vtk"))
        before = snapshot(self.dir)
        for args in [["convert", case, "-o", case],
                     ["convert", case, "-o", self.path("link.vtk")],
                     ["seed", case, "-o", case],
                     ["plot", trace, "-o", trace]]:
            r = run(*args)
            line = self.expect_one_line_error(r, 2, "is the same file as")
            self.assertIn(args[1], line)
        self.assertEqual(snapshot(self.dir), before)

    # --- names and messages --------------------------------------------------------------------

    def test_a_name_near_the_length_limit_works(self):
        case = self.path("in.vtk")
        self.assertEqual(run("generate", "letter-a", "-o", case).returncode, 0)
        name = "m" * 246 + ".vtp"  # 250 bytes: legal, and no room for a long temporary suffix
        report = "r" * 245 + ".json"
        r = run("reconstruct", case, "--strategy", "plic", "-o", self.path(name),
                "--report", self.path(report))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(self.dir)), sorted(["in.vtk", name, report]))
        r = run("generate", "letter-a", "-o", self.path("g" * 246 + ".vti"))
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_filesystem_failures_are_one_clear_line(self):
        case = self.path("in.vtk")
        self.assertEqual(run("generate", "letter-a", "-o", case).returncode, 0)
        long_name = self.path("n" * 300 + ".vtp")
        r = run("reconstruct", case, "--strategy", "plic", "-o", long_name)
        self.expect_one_line_error(r, 2, "longer than 255")
        r = run("generate", "letter-a", "-o", self.path("n" * 300 + ".vti"))
        self.expect_one_line_error(r, 2, "longer than 255")
        a_file = self.path("a_file")
        with open(a_file, "w") as f:
            f.write("not a directory\n")
        r = run("compare", case, "--strategies", "plic", "--render", a_file)
        self.expect_one_line_error(r, 2, "a_file")
        r = run("reconstruct", case, "--strategy", "plic", "-o", self.path("no/such/dir/m.vtp"))
        self.expect_one_line_error(r, 2, "does not exist")
        immutable = self.path("immutable.vtp")
        with open(immutable, "w") as f:
            f.write("fixed\n")
        self.make_immutable(immutable)
        r = run("reconstruct", case, "--strategy", "plic", "-o", immutable)
        self.expect_one_line_error(r, 1, "immutable.vtp")
        self.assertEqual(temporaries(self.dir), [])

    def test_compare_renders_appear_together(self):
        case = self.path("in.vtk")
        self.assertEqual(run("generate", "letter-a", "-o", case).returncode, 0)
        renders = self.path("renders")
        r = run("compare", case, "--strategies", "plic,isosurface", "--render", renders,
                "--plot", self.path("chart.png"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(renders)),
                         ["compare.png", "isosurface.png", "plic.png"])
        self.assertEqual(temporaries(self.dir), [])


if __name__ == "__main__":
    cli_support.main(verbosity=2)
