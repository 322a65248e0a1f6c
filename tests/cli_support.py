"""What the command-line tests share: the vamir executable under test, running it, a temporary
directory per test, the one-line input-error check and PNG sizes. A test script ends with
main(), which takes the executable from its first argument and runs the script's tests."""
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

executable = None

# The peak memory a refusal may take: the must-show figure, 200 MB (the README measures it with
# /usr/bin/time -v). Under cmake/sanitize.sh (VAMIR_SANITIZED=1) AddressSanitizer's shadow memory
# and quarantine add 5-140 MB to such a run (measured 206-344 MB), hence three times as much.
REFUSAL_MAX_RSS_KB = 200 * 1024 * (3 if os.environ.get("VAMIR_SANITIZED") == "1" else 1)


def run(*args, cwd=None):
    return subprocess.run([executable, *map(str, args)], capture_output=True, text=True, cwd=cwd)


def wait_until_signals_are_watched(proc, timeout=60):
    """Returns once `proc` (a vamir command) blocks SIGINT and SIGTERM, which it does at the start
    of main when its signal watcher starts (cli/interrupt.cpp); a signal sent earlier, while a
    loaded machine is still loading the program's libraries, ends it by the signal's default
    action, before it has done anything. The mask is read only once the process runs the
    program (its name is the program's): between fork and exec Python's child can block every
    signal, which would read as watched and let a signal reach the program before its main (the
    likely cause of one exit -2 under the sanitizers). False if it ended or the timeout passed
    first."""
    wanted = (1 << (signal.SIGINT - 1)) | (1 << (signal.SIGTERM - 1))
    program = os.path.basename(proc.args[0])[:15]  # the kernel keeps 15 characters of a name
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        try:
            with open(f"/proc/{proc.pid}/status") as f:
                fields = dict(line.split(":", 1) for line in f if ":" in line)
            name, blocked = fields["Name"].strip(), int(fields["SigBlk"].split()[0], 16)
        except (OSError, KeyError, ValueError):
            return False
        if name == program and blocked & wanted == wanted:
            return True
        time.sleep(0.01)
    return False


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", head[16:24])


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def expect_input_error(self, r, named):
        """Bad input: exit 1, nothing on stdout, one line on stderr naming `named`."""
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(r.stdout, "")
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(named, lines[0])
        return lines[0]


def main(verbosity=1):
    global executable
    executable = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=verbosity)
