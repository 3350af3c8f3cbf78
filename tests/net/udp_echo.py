#!/usr/bin/env python3
"""Measures what the emulated links of tests/net/netns_swarm.sh really do:
a UDP echo between two of its namespaces. The client sends --count
datagrams at --rate-hz; the server sends each back. A round trip passes two
inbound filters (one per host), so with loss p per link the round-trip loss
is 1 - (1 - p)^2, and with delay D +- J per link the round-trip time is the
sum of two uniform draws in [D - J, D + J].

  server: udp_echo.py server --port P --duration-s S
  client: udp_echo.py client --host H --port P --count N --rate-hz R
          --expect-loss-pct L --expect-delay-ms D --expect-jitter-ms J
The client prints the measured loss and round-trip times and exits 1 if they
disagree with the expectation beyond the statistical tolerance."""
import argparse
import math
import select
import socket
import statistics
import struct
import sys
import time

PACKET = struct.Struct("!Id")  # sequence number, send time (s, monotonic)
# Binomial tolerance of the measured loss rate, in standard deviations: wide
# enough that a correct emulator fails about once in 10^6 runs.
LOSS_SIGMAS = 5.0
# Slack of the median round trip beyond the emulated delay, ms: processing in
# the two delay queues and the kernel, and scheduling of the Python processes
# on a loaded machine. The tail (p99, max) is printed but not checked: on a
# busy 2-core machine it is dominated by scheduling (tens of ms were seen
# without any emulated delay), not by the emulator.
RTT_OVERHEAD_MS = 10.0
# Time to wait for the last echoes after sending, s.
DRAIN_S = 1.0


def server(port, duration_s):
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("0.0.0.0", port))
    end = time.monotonic() + duration_s
    while time.monotonic() < end:
        if select.select([sock], [], [], 0.2)[0]:
            data, peer = sock.recvfrom(2048)
            sock.sendto(data, peer)
    return 0


def client(a):
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.setblocking(False)
    rtts = {}
    period = 1.0 / a.rate_hz
    next_send = time.monotonic()
    sent = 0
    end = None
    while True:
        now = time.monotonic()
        if sent < a.count and now >= next_send:
            sock.sendto(PACKET.pack(sent, now), (a.host, a.port))
            sent += 1
            next_send += period
            if sent == a.count:
                end = now + DRAIN_S + 2 * (a.expect_delay_ms + a.expect_jitter_ms) / 1000.0
        if end is not None and now >= end:
            break
        wait = max(0.0, min(next_send - now, 0.05)) if sent < a.count else 0.05
        if select.select([sock], [], [], wait)[0]:
            data = sock.recv(2048)
            seq, t_sent = PACKET.unpack(data[:PACKET.size])
            rtts[seq] = (time.monotonic() - t_sent) * 1000.0
    received = len(rtts)
    loss = 1.0 - received / a.count
    p = a.expect_loss_pct / 100.0
    expected_loss = 1.0 - (1.0 - p) ** 2
    sigma = math.sqrt(max(expected_loss * (1 - expected_loss), 1e-4) / a.count)
    problems = []
    if abs(loss - expected_loss) > LOSS_SIGMAS * sigma:
        problems.append(f"round-trip loss {loss:.3f}, expected {expected_loss:.3f} +- {LOSS_SIGMAS * sigma:.3f}")
    if received < 2:
        problems.append("fewer than 2 echoes")
        print("udp_echo: FAIL: " + "; ".join(problems))
        return 1
    values = sorted(rtts.values())
    median = statistics.median(values)
    lo = 2 * (a.expect_delay_ms - a.expect_jitter_ms)
    if values[0] < lo - 1.0:  # 1 ms: timer granularity
        problems.append(f"fastest round trip {values[0]:.1f} ms < {lo} ms")
    p99 = values[min(len(values) - 1, int(0.99 * len(values)))]
    if abs(median - 2 * a.expect_delay_ms) > a.expect_jitter_ms + RTT_OVERHEAD_MS / 2:
        problems.append(f"median round trip {median:.1f} ms, expected {2 * a.expect_delay_ms} ms")
    print(f"udp_echo: sent {a.count}, received {received}, round-trip loss {loss:.3f} (expected "
          f"{expected_loss:.3f}), RTT min {values[0]:.2f} median {median:.2f} p99 {p99:.2f} max {values[-1]:.2f} ms")
    if problems:
        print("udp_echo: FAIL: " + "; ".join(problems))
        return 1
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="mode", required=True)
    s = sub.add_parser("server")
    s.add_argument("--port", type=int, required=True)
    s.add_argument("--duration-s", type=float, required=True)
    c = sub.add_parser("client")
    c.add_argument("--host", required=True)
    c.add_argument("--port", type=int, required=True)
    c.add_argument("--count", type=int, default=1000)
    c.add_argument("--rate-hz", type=float, default=200.0)
    c.add_argument("--expect-loss-pct", type=float, default=0.0)
    c.add_argument("--expect-delay-ms", type=float, default=0.0)
    c.add_argument("--expect-jitter-ms", type=float, default=0.0)
    a = ap.parse_args()
    return server(a.port, a.duration_s) if a.mode == "server" else client(a)


if __name__ == "__main__":
    sys.exit(main())
