"""What the view tests share: a fresh work folder with one run of the scene in it."""
import os
import shutil
import subprocess


def fresh_run(crackle, scene, work):
    """Empties `work`, runs `scene` into work/run and returns that folder."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run = os.path.join(work, "run")
    subprocess.run([crackle, "run", scene, "--out", run, "--quiet"], check=True)
    return run
