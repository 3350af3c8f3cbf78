#!/usr/bin/env python3
"""Writes the Solomon OPTW instances listed in windows.txt as TOPTW files.

Each instance is its family's base file (c101, r101, rc101 in BASE_DIR) with
the customers' time windows replaced by the ones in windows.txt; the
50-customer instance is the first 50 customers of the 100-customer one (the
convention of the published 50-customer optima). The stored instances of
BASE_DIR (*.txt) are copied to OUT_DIR as well, so that it holds them all.
usage: make_instances.py BASE_DIR OUT_DIR
"""
import glob
import os
import shutil
import sys


def family_base(name):
    return "rc101" if name.startswith("rc") else name[0] + "101"


def main():
    base_dir, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    for path in glob.glob(os.path.join(base_dir, "*.txt")):
        if os.path.basename(path) != "windows.txt":
            shutil.copy(path, out_dir)
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "windows.txt")) as f:
        rows = [l.split() for l in f if l.strip() and not l.startswith("#")]
    for row in rows:
        name, numbers = row[0], row[1:]
        if len(numbers) != 200:
            sys.exit(f"windows.txt: {name} has {len(numbers)} numbers, expected 200")
        with open(os.path.join(base_dir, family_base(name) + ".txt")) as f:
            lines = f.read().splitlines()
        out = lines[:3]
        for i in range(1, 101):
            fields = lines[2 + i].split()
            fields[-2], fields[-1] = numbers[2 * i - 2], numbers[2 * i - 1]
            out.append(" ".join(fields))
        with open(os.path.join(out_dir, name + ".txt"), "w") as f:
            f.write("\n".join(out) + "\n")
        head = out[0].split()
        head[2] = "50"
        with open(os.path.join(out_dir, "50_" + name + ".txt"), "w") as f:
            f.write("\n".join([" ".join(head)] + out[1:53]) + "\n")


if __name__ == "__main__":
    main()
