#!/usr/bin/env python3
"""Delays every packet of one NFQUEUE by a random time: a user-space stand-in
for `tc qdisc ... netem delay D J`, for kernels built without sch_netem (this
machine's: CONFIG_NET_SCH_NETEM is not set).

Run it inside a network namespace whose nftables rules send inbound packets
to the queue (tests/net/netns_swarm.sh does). Each packet is held for a time
drawn uniformly from [delay - jitter, delay + jitter] (netem's default jitter
distribution) and then accepted; like netem with jitter, this reorders
packets. Only packet ids are copied to user space (NFQNL_COPY_META), never
payloads.

Talks the nfnetlink queue protocol directly over an AF_NETLINK socket, so it
needs nothing beyond Python's standard library. It stops on SIGTERM/SIGINT,
when --max-runtime-s has passed, or when the parent process is gone.
"""
import argparse
import heapq
import os
import random
import select
import signal
import socket
import struct
import sys
import time

NETLINK_NETFILTER = 12
NFNL_SUBSYS_QUEUE = 3
NFQNL_MSG_PACKET = 0
NFQNL_MSG_VERDICT = 1
NFQNL_MSG_CONFIG = 2
NFQA_CFG_CMD = 1
NFQA_CFG_PARAMS = 2
NFQA_CFG_QUEUE_MAXLEN = 3
NFQNL_CFG_CMD_BIND = 1
NFQNL_COPY_META = 1
NFQA_PACKET_HDR = 1
NFQA_VERDICT_HDR = 2
NF_ACCEPT = 1
NLM_F_REQUEST = 1
NLM_F_ACK = 4
NLMSG_ERROR = 2
AF_INET = 2
NFNETLINK_V0 = 0
# Packets the kernel may hold for this queue: 50 ms of a busy swarm is a few
# hundred; beyond this the kernel drops (like netem's own `limit`).
QUEUE_MAXLEN = 20000
SOCKET_BUFFER_BYTES = 8 * 1024 * 1024
# Longest sleep of the event loop when nothing is due (s): bounds how late a
# shutdown request or the parent's death is noticed.
IDLE_POLL_S = 0.5


def align4(n):
    return (n + 3) & ~3


def attr(kind, payload):
    header = struct.pack("=HH", 4 + len(payload), kind)
    return header + payload + b"\0" * (align4(len(payload)) - len(payload))


def message(msg_type, queue, attrs, seq, flags=NLM_F_REQUEST):
    body = struct.pack("=BBH", AF_INET, NFNETLINK_V0, socket.htons(queue)) + b"".join(attrs)
    return struct.pack("=IHHII", 16 + len(body), (NFNL_SUBSYS_QUEUE << 8) | msg_type, flags, seq, 0) + body


def check_acks(sock, expected):
    """Reads the kernel's answers to `expected` acknowledged requests."""
    got = 0
    while got < expected:
        data = sock.recv(65536)
        offset = 0
        while offset + 16 <= len(data):
            length, kind, _, _, _ = struct.unpack_from("=IHHII", data, offset)
            if kind == NLMSG_ERROR:
                (error,) = struct.unpack_from("=i", data, offset + 16)
                if error != 0:
                    raise OSError(-error, f"nfqueue configuration refused: {os.strerror(-error)}")
                got += 1
            offset += align4(length)


def packet_ids(data):
    """Yields the packet id of every queued-packet message in one datagram."""
    offset = 0
    while offset + 16 <= len(data):
        length, kind, _, _, _ = struct.unpack_from("=IHHII", data, offset)
        if length < 16:
            return
        if kind == (NFNL_SUBSYS_QUEUE << 8) | NFQNL_MSG_PACKET:
            a = offset + 16 + 4  # after nlmsghdr and nfgenmsg
            end = offset + length
            while a + 4 <= end:
                alen, akind = struct.unpack_from("=HH", data, a)
                if alen < 4:
                    break
                if (akind & 0x7FFF) == NFQA_PACKET_HDR:
                    (packet_id,) = struct.unpack_from("!I", data, a + 4)
                    yield packet_id
                    break
                a += align4(alen)
        offset += align4(length)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--queue", type=int, default=0, help="NFQUEUE number")
    ap.add_argument("--delay-ms", type=float, required=True, help="mean delay (ms)")
    ap.add_argument("--jitter-ms", type=float, default=0.0, help="half-width of the uniform jitter (ms)")
    ap.add_argument("--seed", type=int, required=True, help="seed of the delay draws")
    ap.add_argument("--max-runtime-s", type=float, default=3600.0, help="stop after this long (s)")
    ap.add_argument("--ready-file", help="created once the queue is bound")
    args = ap.parse_args()
    if args.delay_ms < 0 or args.jitter_ms < 0 or args.jitter_ms > args.delay_ms:
        ap.error("need 0 <= jitter <= delay")

    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    rng = random.Random(args.seed)
    parent = os.getppid()

    sock = socket.socket(socket.AF_NETLINK, socket.SOCK_RAW, NETLINK_NETFILTER)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, SOCKET_BUFFER_BYTES)
    sock.bind((0, 0))
    seq = 1
    bind_cmd = attr(NFQA_CFG_CMD, struct.pack("!BBH", NFQNL_CFG_CMD_BIND, 0, AF_INET))
    params = attr(NFQA_CFG_PARAMS, struct.pack("!IB", 0, NFQNL_COPY_META))
    maxlen = attr(NFQA_CFG_QUEUE_MAXLEN, struct.pack("!I", QUEUE_MAXLEN))
    for attrs in ([bind_cmd], [params], [maxlen]):
        sock.send(message(NFQNL_MSG_CONFIG, args.queue, attrs, seq, NLM_F_REQUEST | NLM_F_ACK))
        seq += 1
    check_acks(sock, 3)
    if args.ready_file:
        with open(args.ready_file, "w") as f:
            f.write("bound\n")

    pending = []  # heap of (release time, packet id)
    held = 0
    deadline = time.monotonic() + args.max_runtime_s
    sock.setblocking(False)
    while not stop:
        now = time.monotonic()
        if now >= deadline or os.getppid() != parent:
            break
        while pending and pending[0][0] <= now:
            _, packet_id = heapq.heappop(pending)
            verdict = attr(NFQA_VERDICT_HDR, struct.pack("!II", NF_ACCEPT, packet_id))
            sock.send(message(NFQNL_MSG_VERDICT, args.queue, [verdict], seq))
            seq += 1
        wait_s = min(IDLE_POLL_S, max(0.0, pending[0][0] - now)) if pending else IDLE_POLL_S
        try:
            readable, _, _ = select.select([sock], [], [], wait_s)
        except InterruptedError:
            continue
        if not readable:
            continue
        try:
            data = sock.recv(65536)
        except BlockingIOError:
            continue
        except OSError as e:  # ENOBUFS: the kernel dropped messages for us
            print(f"delay_queue: recv: {e}", file=sys.stderr)
            continue
        arrival = time.monotonic()
        for packet_id in packet_ids(data):
            delay_s = (args.delay_ms + rng.uniform(-args.jitter_ms, args.jitter_ms)) / 1000.0
            heapq.heappush(pending, (arrival + delay_s, packet_id))
            held += 1
    print(f"delay_queue: queue {args.queue}: delayed {held} packets, {len(pending)} still held at exit")
    return 0


if __name__ == "__main__":
    sys.exit(main())
