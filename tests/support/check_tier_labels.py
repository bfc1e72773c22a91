"""Fails naming every ctest test that does not carry exactly one tier label,
unit, process or system (tests/CMakeLists.txt and the README's table of tiers say
what each means), and says where the test is defined and how to label it.

    python3 check_tier_labels.py CTEST BUILD_DIR

It reads the tests as ctest itself lists them (ctest -N --show-only=json-v1),
so the discovered gtests count too."""
import json
import os
import subprocess
import sys

TIERS = ("unit", "process", "system")


def labels_of(test):
    for prop in test.get("properties", []):
        if prop["name"] == "LABELS":
            return prop["value"]
    return []


def how_to_label(test, graph):
    """Where the test comes from, and the line that labels it."""
    if "backtrace" in test:
        node = graph["nodes"][test["backtrace"]]
        where = f'{graph["files"][node["file"]]}:{node.get("line", "?")}'
        return (f"  defined at {where}\n"
                f'  to label it: add the tier to its LABELS there, e.g. LABELS "AREA;process" '
                f"in its set_tests_properties or in the add_AREA_test function that makes it")
    # Discovered by gtest_discover_tests: ctest knows no place, only the binary.
    binary = os.path.basename((test.get("command") or ["?"])[0])
    return (f"  a gtest of {binary}, found by gtest_discover_tests({binary} ...)\n"
            f"  to label it: in the CMakeLists.txt of {binary}, after that call, add\n"
            f"  servo_gtest_labels({binary} unit AREA...) (or process, or PROCESS REGEX for "
            f"those of its tests that start processes; see tests/CMakeLists.txt)")


def main():
    ctest, build = sys.argv[1:3]
    listing = subprocess.run([ctest, "-N", "--show-only=json-v1"], cwd=build,
                             capture_output=True, text=True, check=True)
    data = json.loads(listing.stdout)
    counts = dict.fromkeys(TIERS, 0)
    problems = []
    for test in data["tests"]:
        labels = labels_of(test)
        tiers = [label for label in labels if label in TIERS]
        if len(tiers) == 1:
            counts[tiers[0]] += 1
            continue
        have = ", ".join(labels) if labels else "none"
        problems.append(f"{test['name']}: labels {have}; it needs exactly one of "
                        f"unit, process, system.\n{how_to_label(test, data['backtraceGraph'])}")
    for problem in problems:
        print("FAIL " + problem)
    total = len(data["tests"])
    print(f"{total} tests: " + ", ".join(f"{counts[t]} {t}" for t in TIERS) +
          f", {len(problems)} without exactly one tier")
    if total == 0:
        print("FAIL ctest listed no tests")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
