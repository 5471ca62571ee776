#!/usr/bin/env python3
"""Dependency checks of the README's commands, run by scripts/test.sh.

1. Nothing in the main job's dependency tree needs libclang: `cargo tree -i
   bindgen` (and clang-sys) over the fmu and viewer packages finds nothing;
   and the viewer does not link the model crate (it is an FMI host).
2. Every command resolves the shared crates alike: the features of each
   (normal-edge) dependency are the same for `-p fmu`, `-p hydroservo` (the
   packager's cdylib build), `-p viewer` and the workspace with its
   dev-dependencies (`cargo test --workspace`). A difference would compile
   that crate, and every rerun crate above it, once per command.

Exits non-zero with the crate, the features and the commands that differ.
Standard library only; needs cargo on PATH.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FORBIDDEN = ["bindgen", "clang-sys"]
LINE = re.compile(r"^(\S+) v(\S+)(?: \([^)]*\))?(?: \(proc-macro\))? \[(.*)\]$")


def cargo_tree(*args):
    cmd = ["cargo", "tree", "--locked", "--offline", *args]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0 and "--offline" in cmd:
        # the registry index may not be cached yet: let cargo fetch it
        cmd.remove("--offline")
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    return r


def forbidden_in_main_job():
    problems = []
    # the viewer is an FMI host: it loads the FMUs' binaries, never links them
    r = cargo_tree("-e", "normal,build", "-p", "viewer", "-i", "hydroservo")
    if r.returncode == 0 and r.stdout.strip():
        problems.append(f"the viewer links the model crate:\n{r.stdout}")
    for crate in FORBIDDEN:
        r = cargo_tree("-e", "normal,build", "-p", "viewer", "-p", "fmu", "-i", crate)
        out = (r.stdout + r.stderr).strip()
        # cargo tree -i on a crate that is not in the graph prints nothing (or
        # says it matched no package); anything else is a path to it
        if r.returncode == 0 and out:
            problems.append(f"{crate} is in the main job's dependency tree:\n{out}")
        elif r.returncode != 0 and "did not match any packages" not in out:
            problems.append(f"cargo tree -i {crate} failed:\n{out}")
    return problems


def features(*args):
    """{crate version: its feature sets} of the normal dependencies of a
    resolution (a crate built for the target and for a proc-macro on the host
    may have two)."""
    r = cargo_tree(*args, "-e", "normal", "--prefix", "none", "-f", "{p} [{f}]")
    if r.returncode != 0:
        sys.exit(f"check_deps: cargo tree {' '.join(args)} failed:\n{r.stderr}")
    out = {}
    for line in r.stdout.splitlines():
        m = LINE.match(line.replace(" (*)", "").strip())
        if m and "(/" not in line:  # registry crates, not the workspace's own
            out.setdefault(f"{m.group(1)} {m.group(2)}", set()).add(m.group(3))
    return out


def feature_differences():
    commands = {
        "cargo run -p fmu": ["-p", "fmu"],
        "cargo build -p hydroservo (packager)": ["-p", "hydroservo"],
        "cargo run -p viewer": ["-p", "viewer"],
        "cargo test --workspace": ["--workspace", "-e", "dev"],
    }
    resolved = {name: features(*args) for name, args in commands.items()}
    problems = []
    crates = sorted(set().union(*resolved.values()))
    for crate in crates:
        seen = {name: frozenset(r[crate]) for name, r in resolved.items() if crate in r}
        if len(set(seen.values())) > 1:
            lines = "\n".join(
                f"    {n}: " + " and ".join(f"[{x}]" for x in sorted(f)) for n, f in seen.items()
            )
            problems.append(
                f"{crate} is built with different features by the commands:\n{lines}\n"
                "  declare the union once in the workspace Cargo.toml "
                "[workspace.dependencies] and use it from every member"
            )
    return problems, len(crates)


def main():
    problems = forbidden_in_main_job()
    diff, n = feature_differences()
    problems += diff
    if problems:
        print("check_deps: FAILED", file=sys.stderr)
        for p in problems:
            print(p, file=sys.stderr)
        return 1
    print(
        f"check_deps: no {', '.join(FORBIDDEN)} in the main job; "
        f"{n} dependencies resolved alike by every command"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
