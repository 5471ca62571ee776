#!/usr/bin/env python3
"""The slowest build units of cargo --timings reports.

    python3 scripts/timings_top.py target/cargo-timings/cargo-timing-*.html [-n 10]

Prints, per report, the total of the unit durations and the N slowest units
(crate, version, what was built: lib, build script run, ...).
"""
import argparse
import json
import re
import sys


def units(path):
    text = open(path, encoding="utf-8").read()
    m = re.search(r"const UNIT_DATA = (\[.*?\]);\n", text, re.S)
    if not m:
        sys.exit(f"{path}: no UNIT_DATA (not a cargo --timings report?)")
    return json.loads(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("reports", nargs="+")
    ap.add_argument("-n", type=int, default=10)
    a = ap.parse_args()
    for path in a.reports:
        us = sorted(units(path), key=lambda u: -u["duration"])
        total = sum(u["duration"] for u in us)
        print(f"{path}: {len(us)} units, {total:.0f} s of compile time")
        for u in us[: a.n]:
            what = u.get("target", "").strip() or "lib"
            print(f"  {u['duration']:6.1f} s  {u['name']} {u['version']} {what}")


if __name__ == "__main__":
    main()
