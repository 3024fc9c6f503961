#!/usr/bin/python3
"""A stopped run's folder, damaged as a hostile user would, then `crackle run --restart`
(docs/geometry-and-output.md, "Checkpoint and restart"): every case is exit 2 with a message
that names the file (and the dataset) and says what is wrong, and the stopped run's folder is
left byte for byte as it was, with no --out folder made.

usage: hostile_checkpoint.py CRACKLE SCENE WORK_DIR CASE
  CASE: stopped (the run stopped after its first events, into WORK_DIR/../stopped: the ctest
  fixture every other case copies), or one of the cases below.
"""
import hashlib
import os
import shutil
import signal
import subprocess
import sys

import h5py
import numpy as np

crackle, scene, work, case = sys.argv[1:5]
BASE = [crackle, "run", scene, "--threads", "1", "--quiet"]
STOPPED = os.path.join(os.path.dirname(os.path.abspath(work)), "stopped")
# After the breakdown (the first events are near step 16000 of 19685): events.csv has rows.
STOP_STEP = 16500
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def run(out, *extra):
    return subprocess.run(BASE + ["--out", out] + list(extra), capture_output=True, text=True)


def snapshot(folder):
    """Every file of the folder with the SHA-256 of its bytes."""
    out = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                out[os.path.relpath(path, folder)] = hashlib.sha256(f.read()).hexdigest()
    return out


def data_rows(path):
    with open(path) as f:
        return sum(1 for line in f if line.strip()) - 1


def fnv1a64(data, h=14695981039346656037):
    """64-bit FNV-1a, as docs/geometry-and-output.md defines the checkpoint's checksums."""
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def value_checksum(kind, type_id, shape, raw):
    """A dataset's or attribute's checksum, by the documented recipe."""
    h = fnv1a64(kind.encode())
    h = fnv1a64(type_id.encode(), h)
    h = fnv1a64(np.int64(len(shape)).tobytes(), h)
    h = fnv1a64(np.array(shape, dtype="<u8").tobytes(), h)
    return fnv1a64(raw, h)


def contents(f):
    """The checkpoint's table of contents: {(path, attribute): checksum}."""
    table = {}
    for line in bytes(f["contents"][()]).decode().splitlines():
        h, path, attribute = line.split("\t")
        table[(path, attribute)] = int(h, 16)
    return table


if case == "stopped":
    shutil.rmtree(STOPPED, ignore_errors=True)
    os.makedirs(STOPPED)
    out = os.path.join(STOPPED, "s")
    p = run(out, "--stop-after-steps", str(STOP_STEP))
    check(p.returncode == 128 + signal.SIGTERM, f"the run stops with exit 143 (got {p.returncode}): {p.stderr[-300:]}")
    partial = out + ".partial"
    check(os.path.isfile(os.path.join(partial, "checkpoint.h5")), "the stopped run left checkpoint.h5")
    # The cases below cut events.csv to its header: it must have rows to lose.
    check(data_rows(os.path.join(partial, "events.csv")) >= 2, "events.csv has at least 2 events at the stop")
    check(data_rows(os.path.join(partial, "fluid_pressure.csv")) >= 10, "fluid_pressure.csv has rows at the stop")
    print(f"{len(failures)} failure(s)")
    sys.exit(1 if failures else 0)

if not os.path.isfile(os.path.join(STOPPED, "s.partial", "checkpoint.h5")):
    sys.exit(f"no stopped run in {STOPPED}: run the case 'stopped' first (ctest -L hostile runs it)")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, "s")
partial = out + ".partial"
shutil.copytree(os.path.join(STOPPED, "s.partial"), partial)
ckpt = os.path.join(partial, "checkpoint.h5")


def refused(words, *, elsewhere=True):
    """--restart of the damaged folder in place (and, with `elsewhere`, from it into another
    --out): exit 2, the key words in the message, the folder untouched, no --out made."""
    before = snapshot(partial)
    p = run(out, "--restart", partial)
    err = p.stderr.strip()
    check(p.returncode == 2, f"--restart in place exits 2 (got {p.returncode}): {err[-500:]}")
    for w in words:
        check(w in err, f"the message says {w!r}: {err[-500:]}")
    check("what it wrote is in" not in err, "the message does not say that the run wrote anything")
    check(snapshot(partial) == before, "the stopped run's folder is byte for byte as it was")
    check(not os.path.exists(out), "no --out folder was made")
    if elsewhere:
        other = os.path.join(work, "other")
        p = run(other, "--restart", partial)
        check(p.returncode == 2, f"--restart into another --out exits 2 (got {p.returncode})")
        check(all(w in p.stderr for w in words), f"with the same message: {p.stderr.strip()[-300:]}")
        check(not os.path.exists(other) and not os.path.exists(other + ".partial"),
              "no other folder or other.partial was made")
        check(snapshot(partial) == before, "the stopped run's folder is still as it was")


if case == "edited_displacement":
    # Half one node's displacement, as h5py writes it: a valid HDF5 file that lies.
    with h5py.File(ckpt, "r+") as f:
        ux = f["kernel/ux"]
        i = int(np.argmax(np.abs(ux[()])))
        check(ux[i] != 0.0, f"node {i} has moved ({ux[i]} m)")
        ux[i] = ux[i] / 2
    refused(["checkpoint.h5: error:", "'/kernel/ux' differs from what crackle wrote", "checksum"])
elif case == "flipped_broken_flag":
    with h5py.File(ckpt, "r+") as f:
        broken = f["kernel/broken"]
        i = int(np.argmax(broken[()] == 0))
        broken[i] = 1
    refused(["checkpoint.h5: error:", "'/kernel/broken' differs from what crackle wrote"])
elif case == "removed_dataset":
    with h5py.File(ckpt, "r+") as f:
        del f["plugins/process/1/pending"]
    refused(["checkpoint.h5: error:", "'/plugins/process/1/pending' is missing"], elsewhere=False)
elif case == "checksums_are_documented_fnv1a":
    # The table of contents holds the documented FNV-1a of each dataset and attribute.
    with h5py.File(ckpt, "r") as f:
        table = contents(f)
        for path in ["kernel/ux", "kernel/broken", "plugins/process/1/events_csv"]:
            d = f[path]
            raw = np.ascontiguousarray(d[()]).tobytes()
            got = value_checksum("dataset", d.id.get_type(), d.shape, raw)
            check(table.get(("/" + path, "")) == got, f"/{path}: {table.get(('/' + path, '')):016x} is FNV-1a {got:016x}")
        a = f["scene"].attrs.get_id("build")
        got = value_checksum("attribute", a.get_type(), (), f["scene"].attrs["build"].tobytes())
        check(table.get(("/scene", "build")) == got, "/scene's attribute 'build' has the documented checksum")
        check(len(table) > 60, f"the table lists every dataset and attribute ({len(table)})")
    # A restart of the untouched copy continues (the refusals of the other cases are theirs).
    other = os.path.join(work, "untouched")
    p = run(other, "--restart", partial)
    check(p.returncode == 0, f"the untouched copy restarts with exit 0 (got {p.returncode}): {p.stderr[-300:]}")
    # Another build, with its checksum made to match: refused as the build, not as damage.
    with h5py.File(ckpt, "r+") as f:
        f["scene"].attrs["build"] = np.bytes_("crackle 0.0 (other-1)")
        a = f["scene"].attrs.get_id("build")
        table = contents(f)
        table[("/scene", "build")] = value_checksum("attribute", a.get_type(), (), f["scene"].attrs["build"].tobytes())
        text = "".join(f"{h:016x}\t{p}\t{at}\n" for (p, at), h in sorted(table.items()))
        attrs = dict(f["contents"].attrs)
        del f["contents"]
        f["contents"] = np.frombuffer(text.encode(), dtype=np.uint8)
        for k, v in attrs.items():
            f["contents"].attrs[k] = v
    refused(["this checkpoint was written by crackle 0.0 (other-1)", "restart with that crackle"], elsewhere=False)
elif case == "events_csv_missing":
    os.remove(os.path.join(partial, "events.csv"))
    refused(["events.csv: error: is missing", "rows"])
elif case == "events_csv_cut_to_header":
    path = os.path.join(partial, "events.csv")
    with open(path) as f:
        header = f.readline()
    with open(path, "w") as f:
        f.write(header)
    refused(["events.csv: error: is cut short", "only its header", "rows"])
elif case == "events_csv_row_changed":
    path = os.path.join(partial, "events.csv")
    with open(path, "rb") as f:
        data = bytearray(f.read())
    second = data.index(b"\n") + 1
    data[second] = ord("9") if data[second] != ord("9") else ord("8")  # the first event's id
    with open(path, "wb") as f:
        f.write(data)
    refused(["events.csv: error: was changed"])
elif case == "fluid_pressure_csv_missing":
    os.remove(os.path.join(partial, "fluid_pressure.csv"))
    refused(["fluid_pressure.csv: error: is missing"])
elif case == "checkpoint_empty":
    open(ckpt, "w").close()
    refused(["checkpoint.h5: error: not a crackle checkpoint", "empty"])
elif case == "checkpoint_random":
    with open(ckpt, "wb") as f:
        f.write(np.random.default_rng(22).integers(0, 256, 100000, dtype=np.uint8).tobytes())
    refused(["checkpoint.h5: error: not a crackle checkpoint", "not an HDF5 file"])
elif case == "checkpoint_truncated":
    size = os.path.getsize(ckpt)
    with open(ckpt, "rb+") as f:
        f.truncate(size // 2)
    refused(["checkpoint.h5: error: truncated", f"holds {size // 2} bytes", f"HDF5 wrote {size}"])
elif case == "checkpoint_of_another_program":
    os.remove(ckpt)
    with h5py.File(ckpt, "w") as f:
        f["ux"] = np.zeros(10)
    refused(["checkpoint.h5: error: not a crackle checkpoint", "no 'format'"])
elif case == "checkpoint_garbled_inside":
    # HDF5's header as written, everything after the first 4 KiB random: what HDF5 itself makes of it.
    with open(ckpt, "rb") as f:
        data = bytearray(f.read())
    data[4096:] = np.random.default_rng(22).integers(0, 256, len(data) - 4096, dtype=np.uint8).tobytes()
    with open(ckpt, "wb") as f:
        f.write(data)
    # HDF5 cannot read what it finds there (or, had it read it, the checksums would differ).
    p = run(out, "--restart", partial)
    check(p.returncode == 2, f"--restart exits 2 (got {p.returncode}): {p.stderr.strip()[-300:]}")
    check("checkpoint.h5: error: not a crackle checkpoint" in p.stderr or "differs from what crackle wrote" in p.stderr,
          f"the message says it is not a crackle checkpoint, or what differs: {p.stderr.strip()[-300:]}")
    check(not os.path.exists(out), "no --out folder was made")
else:
    sys.exit(f"unknown case {case}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
