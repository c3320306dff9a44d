#!/usr/bin/env python3
"""Runs `cohabit test` and checks what it did: its exit code, its lines and its JUnit XML.

    check_cohabit_test.py COHABIT EXIT JUNIT [--suite PATH]... [--line REGEX]... -- PATH...

EXIT is the exit code wanted; each --suite is a scenario that must be a <testsuite> of the XML
with at least one <testcase>; each --line a regular expression some line of stdout must match.
With EXIT 0 no testcase may have a <failure>; with EXIT 5 some must, and each failure's message
must name its figure (the testcase's name says which).
"""
import re
import subprocess
import sys
import xml.etree.ElementTree as ET


def fail(why, out=""):
    print("check_cohabit_test: " + why)
    if out:
        print(out)
    sys.exit(1)


def main(argv):
    cohabit, want, junit = argv[1], int(argv[2]), argv[3]
    rest = argv[4:]
    sep = rest.index("--")
    opts, paths = rest[:sep], rest[sep + 1:]
    suites = [opts[i + 1] for i in range(len(opts)) if opts[i] == "--suite"]
    lines = [opts[i + 1] for i in range(len(opts)) if opts[i] == "--line"]

    run = subprocess.run([cohabit, "test", *paths, "--junit", junit, "--jobs", "2"],
                         capture_output=True, text=True, timeout=600)
    out = run.stdout + run.stderr
    print(out, end="")
    if run.returncode != want:
        fail(f"exit {run.returncode}, wanted {want}", "")
    for pattern in lines:
        if not any(re.search(pattern, l) for l in run.stdout.splitlines()):
            fail(f"no line of stdout matches {pattern!r}")

    root = ET.parse(junit).getroot()
    if root.tag != "testsuites":
        fail(f"the XML's root is <{root.tag}>, not <testsuites>")
    cases = root.findall("./testsuite/testcase")
    failures = [c for c in cases if c.find("failure") is not None]
    if int(root.get("tests")) != len(cases) or int(root.get("failures")) != len(failures):
        fail(f"<testsuites tests={root.get('tests')} failures={root.get('failures')}> but "
             f"{len(cases)} testcases, {len(failures)} failed")
    names = {s.get("name"): s for s in root.findall("testsuite")}
    for s in suites:
        if s not in names or not names[s].findall("testcase"):
            fail(f"no testsuite with testcases for {s} (suites: {sorted(names)})")
    fails = sum(1 for l in run.stdout.splitlines() if l.startswith("FAIL "))
    if fails != len(failures):
        fail(f"{fails} FAIL lines but {len(failures)} failures in the XML")
    if want == 0 and failures:
        fail(f"{len(failures)} testcases failed")
    if want == 5:
        if not failures:
            fail("exit 5 but no testcase failed")
        for c in failures:
            figure = c.get("name").split("] ", 1)[1].split(" ", 1)[0]
            if not c.find("failure").get("message").startswith(figure + " "):
                fail(f"the failure of {c.get('name')!r} does not name {figure}")
    print(f"check_cohabit_test: exit {run.returncode}, {len(cases)} testcases, {len(failures)} failed: as wanted")


if __name__ == "__main__":
    main(sys.argv)
