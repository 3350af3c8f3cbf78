#!/usr/bin/env python3
"""Measures what DDS Security costs, with Cyclone's own ddsperf (package
cyclonedds-tools), on the loopback interface (deploy/cyclonedds/local.xml):

  latency:    ping/pong round trips, 256-byte samples, as fast as they go,
              and at 100 Hz (the swarm's control rate: each ping then
              includes waking up a sleeping process, as a lockstep tick does)
  throughput: one publisher, one subscriber, 1 KiB samples, reliable,
              as fast as they go

once without security and once with the 'perf' identity of
deploy/security/make_security.sh (authentication, access control, and
encryption of data and RTPS messages, as in the swarm's governance). Prints a
table; --json writes the figures too. Both processes run on one machine, so
the figures include the CPU cost of encryption on both ends.

Usage: deploy/security/ddsperf_compare.py [--seconds S] [--json FILE]
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LOCAL_DDS = os.path.join(REPO, "deploy", "cyclonedds", "local.xml")
MAKE_SECURITY = os.path.join(REPO, "deploy", "security", "make_security.sh")
# make_security.sh grants the 'perf' identity this domain only.
PERF_DOMAIN = 229
PING_SIZE_B = 256
PUB_SIZE = "1k"
CONTROL_RATE = "100Hz"
# The partner process runs this much longer than the measuring one.
PARTNER_EXTRA_S = 3


def ddsperf(env, seconds, *mode):
    return subprocess.Popen(["ddsperf", "-i", str(PERF_DOMAIN), "-D", str(seconds), *mode], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def run_pair(env, seconds, partner_mode, measure_mode, parse_from):
    partner = ddsperf(env, seconds + PARTNER_EXTRA_S, *partner_mode)
    measure = ddsperf(env, seconds, *measure_mode)
    out_measure, _ = measure.communicate(timeout=seconds + 60)
    out_partner, _ = partner.communicate(timeout=seconds + 60)
    return out_measure if parse_from == "measure" else out_partner


def latency(env, seconds, rate=None):
    ping = ["ping"] + ([rate] if rate else []) + ["size", str(PING_SIZE_B)]
    out = run_pair(env, seconds, ["pong"], ping, "measure")
    rows = re.findall(r"size \d+ mean ([\d.]+)us min [\d.]+us 50% ([\d.]+)us 90% [\d.]+us 99% ([\d.]+)us "
                      r"max [\d.]+us cnt (\d+)", out)
    if not rows:
        raise RuntimeError("no ping results from ddsperf:\n" + out[-2000:])
    return {
        "rtt_median_us": statistics.median(float(r[1]) for r in rows),
        "rtt_p99_us": statistics.median(float(r[2]) for r in rows),
        "roundtrips_per_s": sum(int(r[3]) for r in rows) / len(rows),
    }


def throughput(env, seconds):
    out = run_pair(env, seconds, ["sub"], ["pub", "size", PUB_SIZE], "partner")
    rows = re.findall(r"rate ([\d.]+) kS/s ([\d.]+) Mb/s", out)
    # Drop the first and the last second (start-up, the publisher leaving).
    rows = [r for r in rows if float(r[0]) > 0][1:-1]
    if not rows:
        raise RuntimeError("no subscriber results from ddsperf:\n" + out[-2000:])
    return {
        "ksamples_per_s": statistics.median(float(r[0]) for r in rows),
        "mbit_per_s": statistics.median(float(r[1]) for r in rows),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=int, default=10, help="length of each measurement")
    ap.add_argument("--json", help="also write the figures here")
    args = ap.parse_args()
    results = {}
    with tempfile.TemporaryDirectory(prefix="swarm-ddsperf-") as tmp:
        subprocess.run([MAKE_SECURITY, "--agents", "1", "--out", tmp], check=True, stdout=subprocess.DEVNULL)
        uris = {
            "plain": "file://" + LOCAL_DDS,
            "secure": "file://" + LOCAL_DDS + ",file://" + os.path.join(tmp, "config", "perf.xml"),
        }
        for name, uri in uris.items():
            env = dict(os.environ, CYCLONEDDS_URI=uri)
            at_rate = latency(env, args.seconds, CONTROL_RATE)
            results[name] = {**latency(env, args.seconds), "rtt_median_100hz_us": at_rate["rtt_median_us"],
                             "rtt_p99_100hz_us": at_rate["rtt_p99_us"], **throughput(env, args.seconds)}
    print(f"{'':8} {'RTT median':>12} {'RTT p99':>10} {'round trips/s':>14} {'RTT@100Hz median':>17} "
          f"{'p99':>9} {'kS/s (1 KiB)':>13} {'Mb/s':>8}")
    for name, r in results.items():
        print(f"{name:8} {r['rtt_median_us']:10.1f}us {r['rtt_p99_us']:8.1f}us {r['roundtrips_per_s']:14.0f} "
              f"{r['rtt_median_100hz_us']:15.1f}us {r['rtt_p99_100hz_us']:7.1f}us "
              f"{r['ksamples_per_s']:13.1f} {r['mbit_per_s']:8.1f}")
    p, s = results["plain"], results["secure"]
    print(f"secure/plain: RTT median x{s['rtt_median_us'] / p['rtt_median_us']:.2f} "
          f"(at 100 Hz x{s['rtt_median_100hz_us'] / p['rtt_median_100hz_us']:.2f}), "
          f"throughput x{s['ksamples_per_s'] / p['ksamples_per_s']:.2f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
