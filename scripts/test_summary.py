#!/usr/bin/env python3
"""Summarise catkin's gtest/rostest JUnit XML results; the last line is `N passed, N failed, N skipped`."""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def expected_tests(source_dir):
    """Every test the package defines: a gtest per test/<area>/test_*.cpp, a rostest per test/rostest/*.test."""
    names = []
    for path in glob.glob(os.path.join(source_dir, "test", "*", "test_*.cpp")):
        names.append(os.path.splitext(os.path.basename(path))[0])
    for path in glob.glob(os.path.join(source_dir, "test", "rostest", "*.test")):
        names.append(os.path.splitext(os.path.basename(path))[0])
    return sorted(names)


def main():
    results_dir = sys.argv[1]
    log = sys.argv[2] if len(sys.argv) > 2 else None
    source_dir = sys.argv[3] if len(sys.argv) > 3 else None
    passed = failed = skipped = 0
    failures = []
    files = sorted(glob.glob(os.path.join(results_dir, "**", "*.xml"), recursive=True))
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            failed += 1
            failures.append(f"{os.path.basename(path)}: unreadable result file")
            continue
        cases = list(root.iter("testcase"))
        if not cases:
            # A binary that crashed or a rostest that never started leaves a suite with no cases.
            n_fail = int(root.attrib.get("failures", 0)) + int(root.attrib.get("errors", 0))
            if n_fail or root.find(".//failure") is not None or root.find(".//error") is not None:
                failed += 1
                failures.append(f"{os.path.basename(path)}: no test cases ran")
            continue
        for case in cases:
            name = f"{case.attrib.get('classname', '')}.{case.attrib.get('name', '')}"
            if case.find("skipped") is not None or case.attrib.get("status") == "notrun":
                skipped += 1
            elif case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                node = case.find("failure")
                if node is None:
                    node = case.find("error")
                msg = (node.attrib.get("message") or node.text or "").strip().splitlines()
                failures.append(f"{name}: {msg[0] if msg else 'failed'}")
            else:
                passed += 1
    if source_dir:
        # A test that crashed, hung or was never run leaves no result file: that is a failure too.
        stems = [os.path.splitext(os.path.basename(f))[0] for f in files]
        for name in expected_tests(source_dir):
            if not any(stem == f"gtest-{name}" or stem.endswith(name) for stem in stems):
                failed += 1
                failures.append(f"{name}: no result (did not run, crashed or was killed; see {log})")
    if not files:
        failed += 1
        failures.append(f"no test results under {results_dir}" + (f" (see {log})" if log else ""))
    for f in failures:
        print("FAILED", f)
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
