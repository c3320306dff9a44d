#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz harnesses (scripts/fuzz calls it).

    fuzz/seeds.py REPO OUT KASTEREN_DIR

OUT/<harness>/ gets one file per seed, named by its content's hash:
  - fuzz_problem, fuzz_home, fuzz_scenario: the shipped files of scenarios/ of that kind (problem
    files with their `include:` made relative to scenarios/vacuum/, where the harness places its
    input) and every YAML text written inline in the tests of app/ and planner/ (the bad-input
    tests among them);
  - fuzz_formula: every double-quoted formula, effect and term of scenarios/, every single-line
    string literal of the planner tests (the syntax, depth and overflow tests' inputs among them),
    and formulas on both sides of the nesting limit and a long flat chain;
  - fuzz_kasteren: the House A files whole and cut short, and the literal rows of the Kasteren
    tests under either header (first byte 0: a sensor file, 1: an activity file).
libFuzzer's -merge keeps those that add coverage.
"""
import hashlib
import os
import re
import sys

MAX_NESTING = 1000  # planner/syntax.h kMaxNesting

LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')


def cpp_strings(path):
    """The string literals of a C++ file, adjacent ones joined, escapes undone (raw ones skipped)."""
    text = open(path, encoding="utf-8").read()
    text = re.sub(r'R"\((.|\n)*?\)"', "", text)
    out = []
    pos = 0
    while True:
        m = LITERAL.search(text, pos)
        if not m:
            break
        parts = [m.group(1)]
        pos = m.end()
        while True:
            gap = re.match(r'\s*"', text[pos:])
            if not gap:
                break
            m2 = LITERAL.match(text, pos + gap.end() - 1)
            if not m2:
                break
            parts.append(m2.group(1))
            pos = m2.end()
        out.append(unescape("".join(parts)))
    return out


def unescape(s):
    table = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"', "'": "'", "0": "\0"}
    return re.sub(r"\\(.)", lambda m: table.get(m.group(1), m.group(1)), s)


def write(out, harness, data):
    if isinstance(data, str):
        data = data.encode("utf-8")
    folder = os.path.join(out, harness)
    os.makedirs(folder, exist_ok=True)
    name = hashlib.sha1(data).hexdigest()
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def files(root, suffix):
    for base, _, names in os.walk(root):
        for n in sorted(names):
            if n.endswith(suffix):
                yield os.path.join(base, n)


def main():
    repo, out, kasteren = sys.argv[1], sys.argv[2], sys.argv[3]
    scenarios = os.path.join(repo, "scenarios")
    vacuum = os.path.join(scenarios, "vacuum")

    # Shipped YAML files, sorted by kind.
    for path in files(scenarios, ".yaml"):
        text = open(path, encoding="utf-8").read()
        if re.search(r"^rooms:", text, re.M):
            write(out, "fuzz_home", text)
        elif re.search(r"^human:", text, re.M):
            write(out, "fuzz_scenario", text)
        else:
            here = os.path.dirname(path)
            def relink(m):
                target = os.path.relpath(os.path.join(here, m.group(2)), vacuum)
                return m.group(1) + target
            write(out, "fuzz_problem", re.sub(r"^(include:\s*)(\S+)", relink, text, flags=re.M))
        for q in LITERAL.findall(text):
            write(out, "fuzz_formula", unescape(q))

    # Inline texts of the tests: YAML to every loader, single lines to the formula parser.
    tests = [p for d in ("app", "planner") for p in files(os.path.join(repo, "tests", d), ".cpp")]
    tests += list(files(os.path.join(repo, "tests", "planner"), ".h"))
    for path in tests:
        for s in cpp_strings(path):
            if "\n" in s and ":" in s:
                for harness in ("fuzz_problem", "fuzz_home", "fuzz_scenario"):
                    write(out, harness, s)
            elif s and "\n" not in s and len(s) < 400:
                write(out, "fuzz_formula", s)

    # The nesting limit from both sides, and a long flat chain (the mutator makes more).
    for k in (MAX_NESTING - 2, MAX_NESTING - 1, MAX_NESTING, MAX_NESTING + 1):
        write(out, "fuzz_formula", "not " * k + "a")
        write(out, "fuzz_formula", "(" * k + "a" + ")" * k)
        write(out, "fuzz_formula", "dirt(" * k + "kitchen" + ")" * k)
    write(out, "fuzz_formula", " and ".join(["dirt(kitchen) = 0"] * 2000))
    write(out, "fuzz_formula", " + ".join(["1"] * 5000) + " > 0")

    # Kasteren: the real files, whole and cut to their first rows, and the tests' rows.
    sensor_header = "Start time\tEnd time\tID\tVal\r\n--------------------\t--------------------\t--\t---\r\n"
    activity_header = "Start time\tEnd time\tID\r\n--------------------\t--------------------\t--\r\n"
    for flag, name, header in ((b"\0", "sensorData.txt", sensor_header),
                               (b"\1", "activitiesData.txt", activity_header)):
        path = os.path.join(kasteren, name)
        if os.path.exists(path):
            data = open(path, "rb").read()
            write(out, "fuzz_kasteren", flag + data)
            lines = data.split(b"\n")
            for n in (3, 10, 40):
                head = lines[: 2 + n]
                write(out, "fuzz_kasteren", flag + b"\n".join(head) + b"\nLength: %d" % n)
        test = os.path.join(repo, "tests", "recognition", "kasteren_test.cpp")
        for s in cpp_strings(test):
            if "\t" in s or "Length" in s:
                write(out, "fuzz_kasteren", flag + (s if s.startswith("Start") else header + s).encode("utf-8"))


if __name__ == "__main__":
    main()
