#!/usr/bin/env python3
"""The containers' command lines of deploy/kubernetes, run outside a container.

The Indexed Job's pod runs its container's command with $JOB_COMPLETION_INDEX set by
Kubernetes; here the same command and arguments, read from sweep-job.yaml, run with the plan
folder in place of the /plan mount and the built binary in place of the image's `spectra`.
Index 1 renders task 1's points and nothing else; the gather Job's command then exits 1 naming
task 0; after index 0 it writes the manifest of every point. An index outside the plan and a
missing index are bad input (exit 2).

usage: kubernetes_index_test.py SPECTRA_BINARY DEPLOY_KUBERNETES_DIR SCENE.xml
"""
import json
import os
import subprocess
import sys
import tempfile

import yaml


def container_command(path, plan_dir, spectra):
    with open(path) as f:
        job = yaml.safe_load(f)
    c = job["spec"]["template"]["spec"]["containers"][0]
    argv = c["command"] + c.get("args", [])
    assert argv[0] == "spectra", argv
    return [spectra] + [plan_dir + a[len("/plan"):] if a.startswith("/plan") else a for a in argv[1:]]


def run(argv, index=None):
    env = {k: v for k, v in os.environ.items() if k not in ("SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX")}
    if index is not None:
        env["JOB_COMPLETION_INDEX"] = str(index)
    return subprocess.run(argv, env=env, capture_output=True, text=True, timeout=120)


def main():
    spectra, folder, scene = sys.argv[1:4]
    with tempfile.TemporaryDirectory(prefix="spectra_k8s_index_") as work:
        plan = os.path.join(work, "plan")
        r = subprocess.run([spectra, "sweep", "plan", scene, "--sweep", "temperature=3000,4000,5000,6000",
                            "--spp", "4", "--points-per-task", "2", "-o", plan], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        sweep = container_command(os.path.join(folder, "sweep-job.yaml"), plan, spectra)
        gather = container_command(os.path.join(folder, "gather-job.yaml"), plan, spectra)
        files = [p["file"][:-4] for p in json.load(open(os.path.join(plan, "plan.json")))["points"]]
        recorded = lambda: [os.path.exists(os.path.join(plan, "results", f + ".json")) for f in files]

        r = run(sweep, index=1)
        assert r.returncode == 0, r.stdout + r.stderr
        assert recorded() == [False, False, True, True], f"index 1 recorded {recorded()}"
        print("ok: JOB_COMPLETION_INDEX=1 rendered points 2 and 3 only:", " ".join(sweep[1:]))

        r = run(gather)
        assert r.returncode == 1 and r.stdout.strip() == "0", (r.returncode, r.stdout, r.stderr)
        print("ok: the gather command exits 1 naming task 0")

        r = run(sweep, index=0)
        assert r.returncode == 0, r.stdout + r.stderr
        r = run(gather)
        assert r.returncode == 0, r.stdout + r.stderr
        manifest = json.load(open(os.path.join(plan, "out", "manifest.json")))
        assert [p["index"] for p in manifest["points"]] == [0, 1, 2, 3]
        print("ok: after index 0 the gather command writes all 4 points to /plan/out")

        r = run(sweep, index=2)
        assert r.returncode == 2 and "task 2 is not in the plan" in r.stderr, (r.returncode, r.stderr)
        r = run(sweep)
        assert r.returncode == 2 and "JOB_COMPLETION_INDEX" in r.stderr, (r.returncode, r.stderr)
        print("ok: an index outside the plan, and none, exit 2 naming the problem")


if __name__ == "__main__":
    main()
