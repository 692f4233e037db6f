#!/usr/bin/env python3
"""The Kubernetes recipe of deploy/kubernetes, checked offline.

kubectl is not in Debian 12, so the objects are checked against the JSON schemas generated
from Kubernetes' own OpenAPI definitions (the kubernetes-validate package from PyPI, which ships
them per release), strictly: an unknown field is an error, and so is a missing required one.
On top of the schema, the rules of an Indexed Job that the API server enforces but the schema
cannot express, and the wiring between the three files. Two broken copies must fail, so that
the check is known to reject something.

usage: kubernetes_manifests_test.py DEPLOY_KUBERNETES_DIR
"""
import copy
import os
import sys

import yaml

try:
    import kubernetes_validate
except ImportError:
    sys.exit("kubernetes-validate is not installed (scripts/setup installs it with pip)")

# backoffLimitPerIndex is beta from 1.29 and GA from 1.33.
KUBERNETES_VERSION = "1.33.0"


def schema_problem(obj):
    try:
        kubernetes_validate.validate(obj, KUBERNETES_VERSION, strict=True)
        return None
    except kubernetes_validate.ValidationError as e:
        return f"{e.path}: {e.message}" if hasattr(e, "path") else str(e)


def main():
    folder = sys.argv[1]
    objects = {}
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".yaml"):
            continue
        with open(os.path.join(folder, name)) as f:
            for obj in yaml.safe_load_all(f):
                problem = schema_problem(obj)
                assert problem is None, f"{name}: {problem}"
                objects[obj["metadata"]["name"]] = obj
                print(f"ok: {name}: {obj['kind']} {obj['metadata']['name']} is valid for Kubernetes {KUBERNETES_VERSION}")

    pvc, sweep, gather = objects["spectra-plan"], objects["spectra-sweep"], objects["spectra-gather"]
    assert pvc["kind"] == "PersistentVolumeClaim" and "ReadWriteMany" in pvc["spec"]["accessModes"], \
        "the plan volume must be ReadWriteMany: every task's pod writes to it"
    spec = sweep["spec"]
    assert spec["completionMode"] == "Indexed", "the sweep Job must be Indexed ($JOB_COMPLETION_INDEX)"
    assert spec["completions"] >= 1 and 1 <= spec["parallelism"] <= spec["completions"]
    assert spec["backoffLimitPerIndex"] >= 1
    # The API server refuses backoffLimitPerIndex unless the pods never restart in place.
    assert spec["template"]["spec"]["restartPolicy"] == "Never"
    for job in (sweep, gather):
        pod = job["spec"]["template"]["spec"]
        claims = {v["name"]: v["persistentVolumeClaim"]["claimName"] for v in pod["volumes"]}
        container = pod["containers"][0]
        mounts = {m["mountPath"]: claims[m["name"]] for m in container["volumeMounts"]}
        assert mounts.get("/plan") == "spectra-plan", f"{job['metadata']['name']} does not mount the plan at /plan"
        assert container["command"][:4] in (["spectra", "sweep", "run", "/plan"], ["spectra", "sweep", "gather", "/plan"])
    print("ok: Indexed Job, per-index retries with restartPolicy Never, /plan on the ReadWriteMany claim")

    # Controls: a misspelt field and a missing required one are refused.
    typo = copy.deepcopy(sweep)
    typo["spec"]["completionMod"] = typo["spec"].pop("completionMode")
    assert schema_problem(typo) is not None, "the schema check accepted a misspelt field"
    no_containers = copy.deepcopy(sweep)
    del no_containers["spec"]["template"]["spec"]["containers"]
    assert schema_problem(no_containers) is not None, "the schema check accepted a pod without containers"
    print("ok: the check refuses a misspelt field and a pod without containers")


if __name__ == "__main__":
    main()
