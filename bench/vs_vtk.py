#!/usr/bin/env python3
"""Runs fetalprint-cli and the VTK reference pipeline alternately on one volume and prints medians.

Whole-process wall time and peak RSS come from the operating system (wait4), per-stage times from each
program's own report (fetalprint-cli's stage table, vtk_reference.py's JSON line).
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time


def run(command):
    """Runs command; returns (wall seconds, peak RSS MiB, stdout)."""
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    out = process.stdout.read()
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - start
    process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode != 0:
        sys.exit(f"vs_vtk: {command[0]} exited with {process.returncode}:\n{out}")
    return wall, usage.ru_maxrss / 1024.0, out


def fetalprint_stages(out):
    stages, in_table = {}, False
    for line in out.splitlines():
        if line.startswith("stages:"):
            in_table = True
            continue
        if in_table:
            parts = line.split()
            if len(parts) == 3 and parts[2] == "s":
                stages[parts[0]] = float(parts[1])
            else:
                in_table = False
    return stages


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", required=True)
    parser.add_argument("--input", required=True)
    parser.add_argument("--threshold", type=int, default=60)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--python", default="/usr/bin/python3")
    parser.add_argument("--cli-args", default="", help="extra fetalprint-cli convert arguments, e.g. --no-decimate")
    args = parser.parse_args()
    here = pathlib.Path(__file__).resolve().parent
    results = {"fetalprint": [], "vtk": []}
    with tempfile.TemporaryDirectory() as tmp:
        fp_out, vtk_out = os.path.join(tmp, "fp.stl"), os.path.join(tmp, "vtk.stl")
        fp_cmd = [args.cli, "convert", args.input, "-t", str(args.threshold), "-o", fp_out] + args.cli_args.split()
        vtk_cmd = [args.python, str(here / "vtk_reference.py"), args.input, vtk_out,
                   "--threshold", str(args.threshold)]
        for i in range(args.runs):
            for name, cmd in (("fetalprint", fp_cmd), ("vtk", vtk_cmd)):
                for path in (fp_out, vtk_out):
                    if os.path.exists(path):
                        os.unlink(path)
                wall, rss, out = run(cmd)
                if name == "fetalprint":
                    stages = fetalprint_stages(out)
                    triangles = next((int(l.split()[1]) for l in out.splitlines() if l.startswith("mesh: ")), 0)
                    size = os.path.getsize(fp_out)
                else:
                    report = json.loads(out.strip().splitlines()[-1])
                    stages, triangles = report["stages"], report["triangles"]
                    size = os.path.getsize(vtk_out)
                results[name].append({"wall": wall, "rss": rss, "stages": stages, "triangles": triangles,
                                      "bytes": size})
                print(f"run {i + 1} {name:10s} {wall:6.3f} s  {rss:6.0f} MiB", file=sys.stderr)

    def median(name, key):
        return statistics.median(r[key] for r in results[name])

    print(f"input: {args.input}, threshold {args.threshold}, fetalprint-cli {args.cli_args or '(defaults)'}, "
          f"{args.runs} runs alternating; "
          f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}")
    print("| | whole process (median) | peak RSS | triangles | file |")
    print("|---|---|---|---|---|")
    for name, label in (("vtk", "VTK 9.1 reference"), ("fetalprint", "fetalprint-cli convert")):
        print(f"| {label} | {median(name, 'wall'):.3f} s | {median(name, 'rss'):.0f} MiB | "
              f"{results[name][0]['triangles']} | {results[name][0]['bytes'] / 1e6:.1f} MB |")
    print(f"ratio VTK / FetalPrint (whole process): {median('vtk', 'wall') / median('fetalprint', 'wall'):.2f}x")
    for name in ("fetalprint", "vtk"):
        names = list(dict.fromkeys(k for r in results[name] for k in r["stages"]))
        cells = [f"{k} {statistics.median(r['stages'].get(k, 0.0) for r in results[name]):.3f}" for k in names]
        print(f"{name} stage medians (s): " + ", ".join(cells))


if __name__ == "__main__":
    main()
