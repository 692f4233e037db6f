#!/usr/bin/env python3
"""`spectra sweep plan|run|status|gather` against what `spectra submit` writes, and bad input.

- plan refuses a scene that does not load, naming file:line, and a folder that holds a plan;
- a gathered sweep has submit's layout: the files named as submit names them, manifest.json
  whose SHA-256 match hashlib's, and contact_sheet.png;
- a byte changed in a result makes its point corrupt: status says so, gather exits 1 naming its
  task, and the task's next run renders it again (and only it);
- a half-written file without its record leaves its point missing, and the rerun renders it
  again to the same bytes and removes this host's leftovers of dead processes (only those);
- a changed scene file in the plan stops `run` (exit 2);
- an unknown parameter and a folder without a plan are bad input (exit 2).

usage: sweep_commands_test.py SPECTRA_BINARY SCENE.xml
"""
import hashlib
import json
import os
import socket
import subprocess
import sys
import tempfile


def spectra(*args):
    r = subprocess.run([SPECTRA, *args], capture_output=True, text=True, timeout=120)
    return r.returncode, r.stdout, r.stderr


def check(cond, what):
    if not cond:
        sys.exit("FAILED: " + what)
    print("ok:", what)


def main():
    global SPECTRA
    SPECTRA, scene = sys.argv[1:3]
    with tempfile.TemporaryDirectory(prefix="spectra_sweep_cli_") as work:
        bad = os.path.join(work, "bad.xml")
        with open(bad, "w") as f:
            f.write('<scene version="3.0.0">\n\n  <shape type="nosuch"/>\n</scene>\n')
        rc, _, err = spectra("sweep", "plan", bad, "-o", os.path.join(work, "bad_plan"))
        check(rc == 2 and "bad.xml:3" in err and "nosuch" in err, "plan of a bad scene exits 2 naming bad.xml:3")
        rc, _, err = spectra("sweep", "plan", scene, "--sweep", "temperature=3000,nan", "-o", os.path.join(work, "nan"))
        check(rc == 2 and "not a finite number" in err, "plan of a NaN value exits 2")

        plan = os.path.join(work, "plan")
        rc, out, err = spectra("sweep", "plan", scene, "--sweep", "temperature=3000:4500:500", "--spp", "2",
                               "--points-per-task", "3", "-o", plan)
        check(rc == 0 and "4 points in 2 tasks" in out, "plan: 4 points in 2 tasks")
        rc, _, err = spectra("sweep", "plan", scene, "-o", plan)
        check(rc == 2 and "already holds a plan" in err, "a second plan into the same folder exits 2")

        for task in ("0", "1"):
            rc, out, err = spectra("sweep", "run", plan, "--task", task, "-t", "2")
            check(rc == 0, f"run of task {task}")
        gathered = os.path.join(work, "out")
        rc, out, err = spectra("sweep", "gather", plan, "-o", gathered)
        check(rc == 0, "gather of the complete sweep")
        m = json.load(open(os.path.join(gathered, "manifest.json")))
        names = [p["file"] for p in m["points"]]
        check(names == ["temperature=3000.exr", "temperature=3500.exr", "temperature=4000.exr", "temperature=4500.exr"],
              "files named as spectra submit names them")
        check(m["spp"] == 2 and m["combine"] == "grid" and m["contact_sheet"] == "contact_sheet.png"
              and os.path.getsize(os.path.join(gathered, "contact_sheet.png")) > 0, "manifest header and contact sheet")
        for p in m["points"]:
            data = open(os.path.join(gathered, p["file"]), "rb").read()
            if hashlib.sha256(data).hexdigest() != p["sha256"] or len(data) != p["size"]:
                sys.exit("FAILED: " + p["file"] + " does not match the manifest")
        check(True, "every file matches its manifest SHA-256 and size")
        check(len({p["sha256"] for p in m["points"]}) == 4, "four temperatures, four different images")

        # One byte of point 2's PNG preview changed on the shared storage.
        png = os.path.join(plan, "results", "temperature=4000.png")
        data = bytearray(open(png, "rb").read())
        data[len(data) // 2] ^= 0xFF
        open(png, "wb").write(bytes(data))
        rc, out, _ = spectra("sweep", "status", plan)
        check(rc == 0 and "3 done, 0 missing, 1 corrupt" in out and "point 2 (task 0)" in out
              and "does not match its SHA-256" in out, "status: point 2 corrupt")
        rc, out, err = spectra("sweep", "gather", plan, "-o", os.path.join(work, "out2"))
        check(rc == 1 and out.strip() == "0" and not os.path.exists(os.path.join(work, "out2", "manifest.json")),
              "gather exits 1 naming task 0 and writes no manifest")
        rc, out, _ = spectra("sweep", "run", plan, "--task", "0")
        check(rc == 0 and "1 points rendered, 2 already done" in out, "task 0 renders only the corrupt point again")
        rc, out, _ = spectra("sweep", "status", plan)
        check("4 done, 0 missing, 0 corrupt" in out, "status: all done")

        # A task killed while writing point 3: its EXR half-written under the temporary name, no
        # record. The point is missing, the partial file is listed nowhere, and the rerun
        # renders the point again.
        results = os.path.join(plan, "results")
        whole = open(os.path.join(results, "temperature=4500.exr"), "rb").read()
        os.remove(os.path.join(results, "temperature=4500.json"))
        os.remove(os.path.join(results, "temperature=4500.exr"))
        open(os.path.join(results, ".partial-node7-4242-temperature=4500.exr"), "wb").write(whole[: len(whole) // 2])
        rc, out, _ = spectra("sweep", "status", plan)
        check("3 done, 1 missing, 0 corrupt" in out and "point 3 (task 1)" in out and ".partial" not in out,
              "a half-written file without a record: the point is missing")
        rc, out, _ = spectra("sweep", "gather", plan, "-o", os.path.join(work, "out3"))
        check(rc == 1 and out.strip() == "1", "gather exits 1 naming task 1")
        # This host's leftovers: one of a process that is gone, one of a process still running
        # (this script). Only the first is stale; node7's cannot be checked from here.
        gone = subprocess.Popen(["true"])
        gone.wait()
        host = socket.gethostname()
        stale = os.path.join(results, f".partial-{host}-{gone.pid}-temperature=4500.png")
        live = os.path.join(results, f".partial-{host}-{os.getpid()}-temperature=4500.png")
        for path in (stale, live):
            open(path, "wb").write(b"half")
        rc, out, _ = spectra("sweep", "run", plan, "--task", "1")
        check(rc == 0 and "1 points rendered, 0 already done" in out
              and open(os.path.join(results, "temperature=4500.exr"), "rb").read() == whole,
              "task 1 renders point 3 again, to the same bytes")
        check("removed 1 temporary files left by killed runs" in out and not os.path.exists(stale)
              and os.path.exists(live) and os.path.exists(os.path.join(results, ".partial-node7-4242-temperature=4500.exr")),
              "the rerun removes this host's leftover of a dead process, and only it")

        # The scene on the shared storage changed after planning.
        plan_scene = os.path.join(plan, "scene", os.path.basename(scene))
        with open(plan_scene, "a") as f:
            f.write("<!-- edited -->\n")
        os.remove(os.path.join(plan, "results", "temperature=3000.json"))
        rc, _, err = spectra("sweep", "run", plan, "--task", "0")
        check(rc == 2 and "changed since it was planned" in err, "a changed scene file stops run with exit 2")

        zipped = os.path.join(work, "zipped")
        rc, out, _ = spectra("sweep", "plan", scene, "--sweep", "temperature=3000,5000", "--sweep",
                             "$temperature_unused=1,2", "--zip", "-o", zipped)
        check(rc == 2, "an unknown zipped parameter exits 2")
        rc, _, err = spectra("sweep", "run", os.path.join(work, "nowhere"), "--task", "0")
        check(rc == 2 and "plan.json" in err, "run of a folder without a plan exits 2 naming plan.json")


if __name__ == "__main__":
    main()
