"""What the view tests share: a fresh work folder with one run of the scene in it."""
import os
import shutil
import subprocess
import sys


def fresh_run(crackle, scene, work):
    """Empties `work`, runs `scene` into work/run and returns that folder."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run = os.path.join(work, "run")
    subprocess.run([crackle, "run", scene, "--out", run, "--quiet"], check=True)
    return run


class Checks:
    """Each check an 'ok' or 'FAIL' line; finish() exits 1 if any failed."""

    def __init__(self):
        self.failures = []

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failures.append(what)

    def finish(self):
        print("%d failures" % len(self.failures))
        sys.exit(1 if self.failures else 0)
