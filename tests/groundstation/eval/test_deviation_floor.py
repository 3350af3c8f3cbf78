#!/usr/bin/env python3
"""groundstation/eval/tools/deviation_floor.py against an analytic case: a
straight reference along y = 0 from x = 0 to 10 through a trunk of radius
0.5 at (5, 0). With margin m the UAV must keep max(0, 0.5 + m - |x - 5|)
from the reference: a triangle of height 0.5 + m, so the mean over the
uniformly sampled route is (0.5 + m)^2 / 10 and the max is 0.5 + m."""
import os
import re
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                    "groundstation", "eval", "tools", "deviation_floor.py")
SAMPLES = 10001


def write_run(folder):
    with open(os.path.join(folder, "world.yaml"), "w") as f:
        f.write("name: t\ncylinders:\n  - {x: 5.0, y: 0.0, radius: 0.5, height: 8}\n"
                "  - {x: 5.0, y: 30.0, radius: 0.8, height: 8}\n")
    with open(os.path.join(folder, "reference-1.csv"), "w") as f:
        f.write("time,uav_id,state,ref_x,ref_y,ref_z,est_x,est_y,est_z,global_valid,global_x,global_y,global_z\n")
        f.write("0.0,1,READY,0,0,0,0,0,0,0,0,0,0\n")  # before the route: not counted
        for k in range(SAMPLES):
            x = 10.0 * k / (SAMPLES - 1)
            f.write(f"{k * 0.01:.2f},1,EXECUTING,{x},0,2.5,{x},0,2.5,1,{x},0,2.5\n")


def main():
    with tempfile.TemporaryDirectory() as folder:
        write_run(folder)
        out = subprocess.run([sys.executable, TOOL, folder, "--margin", "0.4", "1.0"],
                             capture_output=True, text=True, check=True).stdout
        print(out)
        rows = re.findall(r"\| ([\d.]+) \| ([\d.]+) / ([\d.]+) \|", out)
        assert len(rows) == 2, out
        for margin, mean, peak in rows:
            need = 0.5 + float(margin)
            assert abs(float(mean) - need * need / 10.0) < 2e-3, (margin, mean)
            assert abs(float(peak) - need) < 0.01, (margin, peak)
        bad = subprocess.run([sys.executable, TOOL, os.path.join(folder, "missing")],
                             capture_output=True, text=True)
        assert bad.returncode != 0 and "does not exist" in bad.stderr, bad.stderr
    print("test_deviation_floor: ok")


if __name__ == "__main__":
    main()
