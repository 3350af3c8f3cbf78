#!/usr/bin/env python3
"""Writes the seed inputs of the DDS fuzz targets (corpus/dds_validate,
corpus/dds_convert): one plausible sample of each topic type in the byte
layout of dds_samples.hpp, so the fuzzer starts from inputs that pass
validation and mutates them field by field. Run from anywhere; the output
is deterministic."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def num(v):
    """ByteReader::number: a small multiple of 0.5 in one byte, else raw."""
    k = v * 2 + 70
    if float(k).is_integer() and 12 <= k < 128:
        return bytes([int(k)])
    return bytes([200]) + struct.pack("<d", v)


def u8(v): return struct.pack("<B", v)
def u16(v): return struct.pack("<H", v)
def u32(v): return struct.pack("<I", v)
def u64(v): return struct.pack("<Q", v)
def vec(x, y, z): return num(x) + num(y) + num(z)
def quat(w, x, y, z): return num(w) + num(x) + num(y) + num(z)
def count(n): return u32(n)  # up_to(bound): n % (bound + 1)


def odometry():
    return u16(2) + num(1.0) + vec(1, 2, 3) + vec(0.5, 0, 0) + quat(1, 0, 0, 0) + vec(0, 0, 0)


def trajectory():
    pts = [vec(i * 0.5, 0, 2) for i in range(6)]
    return u16(2) + u32(7) + num(1.0) + num(0.5) + u8(3) + count(len(pts)) + b"".join(pts)


def heartbeat():
    return (u16(2) + u32(3) + num(1.0) + u8(4) + u8(1) + u32(1) + num(100.0) + u64(10) +
            num(1.0) + u32(1))


def mission():
    wps = [u32(i) + vec(i * 5, 0, 2) + num(i * 10) + num(0) + num(50) + num(1) for i in range(1, 4)]
    slots = [u16(1) + vec(0, 0, 0), u16(2) + vec(2, 2, 0), u16(3) + vec(-2, 2, 0),
             u16(4) + vec(-2, -2, 0), u16(5) + vec(2, -2, 0)]
    return (u32(1) + num(0.0) + count(len(wps)) + b"".join(wps) + u8(0) + num(4.0) +
            count(len(slots)) + b"".join(slots) + u16(1) + num(1.5) + num(300) + num(5) + num(2))


def command():
    return u32(1) + u8(0) + num(1.0) + num(2.0) + u32(1)


def clock():
    live = [u16(i) + u32(i) for i in range(1, 6)]
    return u64(5) + num(0.5) + num(0.5) + u8(1) + count(len(live)) + b"".join(live)


def sim_state():
    return (u16(3) + u64(5) + num(0.5) + vec(1, 1, 2) + vec(0, 0, 0) + quat(1, 0, 0, 0) +
            vec(0, 0, 0) + vec(0, 0, 9.5) + u8(0) + u32(1))


def depth_image():
    w, h = 4, 3
    return (u16(1) + u32(1) + num(0.5) + u16(w) + u16(h) + num(20) + num(20) + num(2) + num(1.5) +
            vec(0, 0, 2) + quat(1, 0, 0, 0) + count(w * h) + b"".join(u16(1000) for _ in range(w * h)))


def actuators():
    return u16(1) + u64(5) + u32(1) + count(4) + b"".join(num(20) for _ in range(4))


def sim_event():
    detail = b"impact 1.2 m/s"
    return u64(5) + num(0.5) + u8(1) + u16(1) + u16(2) + u32(0) + vec(1, 1, 0) + count(len(detail)) + detail


VALIDATE = [odometry, trajectory, heartbeat, mission, command, clock, sim_state, depth_image,
            actuators, sim_event]


def write(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


for i, make in enumerate(VALIDATE):
    write("dds_validate", f"{make.__name__}.bin", u8(i) + u8(4) + make())
write("dds_convert", "trajectory.bin", u8(0) + u8(4) + trajectory())
write("dds_convert", "mission.bin", u8(1) + u8(4) + mission())
