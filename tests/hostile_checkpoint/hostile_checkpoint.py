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
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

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


def header(path):
    """The checkpoint's header (the text in its HDF5 user block): {key: value}, and the
    datasets {path: (checksum, offset, bytes)}."""
    with open(path, "rb") as f:
        text = f.read(65536).split(b"\0")[0].decode()
    lines = text.splitlines()
    fields = dict(line.split(" ", 1) for line in lines[1:6])
    datasets = {}
    for line in lines[6:]:
        h, offset, size, name = line.split(" ", 3)
        datasets[name] = (int(h, 16), int(offset), int(size))
    return lines[0], fields, datasets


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
    # HDF5's structure changes (the data stay where they were): refused as such.
    with h5py.File(ckpt, "r+") as f:
        del f["plugins/process/1/pending"]
    refused(["checkpoint.h5: error: its HDF5 structure differs from what crackle wrote"], elsewhere=False)
elif case == "documented_checksums_then_other_build":
    # The header holds the documented FNV-1a of each dataset's stored bytes, where HDF5 says they lie.
    magic, fields, datasets = header(ckpt)
    # The format is the one docs/geometry-and-output.md's header shows.
    doc = (Path(__file__).resolve().parents[2] / "docs" / "geometry-and-output.md").read_text()
    documented = re.search(r"^crackle checkpoint\nformat (\d+)$", doc, re.M).group(1)
    check(magic == "crackle checkpoint" and fields["format"] == documented,
          f"the header begins {magic!r}, format {fields['format']} (documented: {documented})")
    with open(ckpt, "rb") as f:
        data = f.read()
    check(int(fields["length"]) == len(data), f"its length is the file's ({fields['length']})")
    block = int(fields["userblock"])
    with h5py.File(ckpt, "r") as f:
        check(f.userblock_size == block, f"HDF5's user block is the header's ({f.userblock_size} bytes)")
        check(len(datasets) > 50, f"the header lists every dataset ({len(datasets)})")
        for path in ["/kernel/ux", "/kernel/broken", "/scene/build", "/plugins/process/1/events_csv"]:
            h, offset, size = datasets[path]
            check(f[path].id.get_offset() == offset and f[path].id.get_storage_size() == size,
                  f"{path}: at {offset}, {size} bytes, as HDF5 says")
            check(fnv1a64(data[offset:offset + size]) == h, f"{path}: checksum {h:016x} is the FNV-1a of those bytes")
        build_offset, build_size = datasets["/scene/build"][1:]
    # The rest: every byte after the user block that is no dataset's.
    rest, at = b"", block
    for h, offset, size in sorted(datasets.values(), key=lambda d: d[1]):
        if size:
            rest += data[at:offset]
            at = offset + size
    rest += data[at:]
    check(fnv1a64(rest) == int(fields["structure"], 16), "the structure's checksum is the FNV-1a of all the other bytes")
    # A restart of the untouched copy continues (the refusals of the other cases are theirs).
    other = os.path.join(work, "untouched")
    p = run(other, "--restart", partial)
    check(p.returncode == 0, f"the untouched copy restarts with exit 0 (got {p.returncode}): {p.stderr[-300:]}")
    # Another build, its checksum in the header made to match: refused as the build, not as damage.
    build = data[build_offset:build_offset + build_size]
    other_build = ("crackle 9.9.9 (other)".ljust(build_size, " ")[:build_size]).encode()
    old_line = f"{fnv1a64(build):016x} {build_offset} {build_size} /scene/build".encode()
    new_line = f"{fnv1a64(other_build):016x} {build_offset} {build_size} /scene/build".encode()
    check(data.count(old_line) == 1, "the header has /scene/build's line once")
    data = data.replace(old_line, new_line)
    data = data[:build_offset] + other_build + data[build_offset + build_size:]
    with open(ckpt, "wb") as f:
        f.write(data)
    refused(["this checkpoint was written by crackle 9.9.9 (other)", "restart with that crackle"], elsewhere=False)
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
    refused(["checkpoint.h5: error: truncated", f"holds {size // 2} bytes, crackle wrote {size}"])
elif case == "checkpoint_of_another_program":
    os.remove(ckpt)
    with h5py.File(ckpt, "w") as f:
        f["ux"] = np.zeros(10)
    refused(["checkpoint.h5: error: not a crackle checkpoint", "an HDF5 file without the header crackle writes"])
elif case == "checkpoint_garbled_inside":
    # The header and the first bytes as written, everything after the first 100 kB random.
    with open(ckpt, "rb") as f:
        data = bytearray(f.read())
    data[100000:] = np.random.default_rng(22).integers(0, 256, len(data) - 100000, dtype=np.uint8).tobytes()
    with open(ckpt, "wb") as f:
        f.write(data)
    refused(["checkpoint.h5: error: '/", "differs from what crackle wrote"], elsewhere=False)
else:
    sys.exit(f"unknown case {case}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
