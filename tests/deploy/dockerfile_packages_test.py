#!/usr/bin/env python3
"""The Dockerfile's build stage installs every library package scripts/setup installs (the -dev
packages), less the test tools it leaves out on purpose (GoogleTest, libFuzzer): a library added
to the build but not to the image makes `docker build` fail at CMake's find step, which no other
test here runs.

    dockerfile_packages_test.py SCRIPTS_SETUP DOCKERFILE
"""
import re
import sys

TEST_TOOLS = {"libgtest-dev", "libfuzzer-15-dev"}


def setup_packages(text: str) -> set[str]:
    body = re.search(r"packages=\((.*?)\)", text, re.S).group(1)
    return set(body.split())


def build_stage_packages(text: str) -> set[str]:
    build_stage = text.split("\nFROM ", 2)[1] if text.count("\nFROM ") else text
    install = re.search(r"apt-get install -y[^\\\n]*\\\n(.*?)&& rm", build_stage, re.S).group(1)
    return set(install.replace("\\", " ").split())


def main() -> int:
    setup = setup_packages(open(sys.argv[1]).read())
    docker = build_stage_packages(open(sys.argv[2]).read())
    missing = sorted(p for p in setup if p.endswith("-dev") and p not in TEST_TOOLS and p not in docker)
    if missing:
        print(f"the Dockerfile's build stage lacks {', '.join(missing)}, which scripts/setup installs")
        return 1
    print(f"the Dockerfile's build stage has all {len([p for p in setup if p.endswith('-dev')]) - len(TEST_TOOLS)} "
          "library packages of scripts/setup")
    return 0


if __name__ == "__main__":
    sys.exit(main())
