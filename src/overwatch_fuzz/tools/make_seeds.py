#!/usr/bin/env python3
"""Writes the hand-made seed inputs of the fuzz targets into <dir>/<target>/ (docs/fuzzing.md).

The committed corpora started from these (plus the shipped arenas and the MCAP seeds of
mcap_seeds), grew by fuzzing and were minimised with -merge=1; rerun this only to start a
corpus afresh. Usage: make_seeds.py DIR
"""
import math
import os
import struct
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def put(d, name, data):
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def robot_message(d):
    for i, t in enumerate(["READY 7.80", "READY", "MOVING 0", "MOVING", "WATCHING 12",
                           "DANGER 12.50", "DANGER", "STOPPED", "BEARING -45.25",
                           "BEARING 360", "MOVING 1000000", "READY 0.00"]):
        put(d, "seed%02d" % i, t)


def robot_message_format(d):
    values = [0.0, 7.8, -45.25, 360.0, 359.996, 1e6, 12.5, float("inf"), float("nan"), -0.0]
    for t in range(7):
        put(d, "type%d" % t, bytes([t]))
        for i, v in enumerate(values):
            put(d, "type%d_%d" % (t, i), bytes([t]) + struct.pack("<d", v))


def yaml_files(d, paths):
    for p in paths:
        with open(p, "rb") as f:
            put(d, os.path.basename(p), f.read())


def arena(d):
    arenas = os.path.join(ROOT, "config", "arenas")
    data = os.path.join(ROOT, "src", "overwatch_sim", "test", "data")
    yaml_files(d, [os.path.join(arenas, f) for f in sorted(os.listdir(arenas))] +
               [os.path.join(data, f) for f in sorted(os.listdir(data)) if f != "sim_options.yaml"])


def sim_options(d):
    yaml_files(d, [os.path.join(ROOT, "src", "overwatch_sim", "test", "data", "sim_options.yaml")])
    put(d, "every_section", """base: {radius_m: 0.4, width_m: 0.55, length_m: 0.8, height_m: 0.55,
  max_speed_mps: 0.5, max_yaw_rate_radps: 1.2, max_linear_accel_mps2: 1.0,
  max_angular_accel_radps2: 3.0, max_substep_s: 0.01, contact_margin_m: 0.002}
sonar: {rays_per_cone: 5, noise_sigma_m: 0.01, noise_sigma_fraction: 0.01, dropout_probability: 0.02}
camera: {width_px: 64, height_px: 48, hfov_rad: 1.0472, mount_forward_m: 0.25,
  lateral_offset_m: 0.1, mount_height_m: 0.5, pan_min_rad: -2.8, pan_max_rad: 2.8,
  pan_rate_radps: 2.0, noise_sigma: 3.0, gain_spread: 0.08, gain_drift_amplitude: 0.04,
  gain_drift_period_s: 40.0, distance_shading_per_m: 0.04, distance_shading_floor: 0.6}
compass: {noise_sigma_rad: 0.02}
odometry: {wheel_scale_sigma: 0.01, wheel_noise_sigma_mps: 0.01}
ladar: {enabled: true, beams: 181, fov_rad: 3.14159, range_max_m: 8.0, range_min_m: 0.05,
  noise_sigma_m: 0.01, mount_forward_m: 0.2}
""")
    put(d, "empty", "")


def frames(*requests):
    return b"".join(struct.pack("<H", len(r)) + r for r in requests)


def world_request(d):
    hello = b"\x01" + struct.pack("<I", 1)
    put(d, "hello_then_all", frames(hello, b"\x02" + struct.pack("<dd", 0.3, 0.1),
                                    b"\x03\x00" + struct.pack("<d", 0.5), b"\x04", b"\x05", b"\x06",
                                    b"\x07\x01", b"\x08\x00", b"\x09", b"\x0a"))
    put(d, "bad", frames(b"", b"\x00", b"\x0b", b"\x01" + struct.pack("<I", 2), b"\x07\x02",
                         b"\x02" + struct.pack("<dd", math.nan, 0.0), b"\x04\x00"))


def response(status, t, body):
    return bytes([status]) + struct.pack("<q", t) + body


def blob(b):
    return struct.pack("<I", len(b)) + b


def world_response(d):
    pose = struct.pack("<ddd", 1.0, 2.0, 0.5)
    twist = struct.pack("<dd", 0.3, -0.1)
    put(d, "hello", bytes([0]) + response(0, 5, struct.pack("<I", 1) + blob(b"r4")))
    put(d, "set_command", bytes([1]) + response(0, 5, b""))
    put(d, "sonar", bytes([3]) + response(0, 5, struct.pack("<17d", *([1.5] * 16 + [math.inf]))))
    put(d, "compass", bytes([4]) + response(0, 5, struct.pack("<d", 0.25)))
    put(d, "odometry", bytes([5]) + response(0, 5, pose + twist))
    put(d, "camera", bytes([7]) + response(0, 5, struct.pack("<qdii", 5, 0.1, 2, 3) + blob(bytes(18))))
    put(d, "ladar", bytes([8]) + response(0, 5, struct.pack("<ddd", -1.5, 0.01, 8.0) +
                                          blob(struct.pack("<3f", 1.0, 2.0, math.inf))))
    put(d, "truth", bytes([9]) + response(0, 5, pose + twist + struct.pack("<di", 3.5, 2)))
    put(d, "error", bytes([2]) + response(1, 5, blob(b"SET_PAN: camera 2 out of range [0, 1]")))


def qos_yaml(d):
    inf = "    sec: 9223372036\n    nsec: 854775807\n"
    put(d, "integers", "- history: 1\n  depth: 10\n  reliability: 1\n  durability: 2\n"
        "  deadline:\n" + inf + "  lifespan:\n" + inf + "  liveliness: 1\n"
        "  liveliness_lease_duration:\n" + inf + "  avoid_ros_namespace_conventions: false")
    put(d, "names", "- history: keep_all\n  depth: 0\n  reliability: best_effort\n"
        "  durability: transient_local\n  deadline:\n    sec: 0\n    nsec: 100000000\n"
        "  lifespan:\n    sec: 2\n    nsec: 0\n  liveliness: manual_by_topic\n"
        "  liveliness_lease_duration:\n    sec: 2147483647\n    nsec: 0\n")
    put(d, "empty", "[]")


def main():
    out = sys.argv[1]
    for name, make in [("robot_message", robot_message), ("robot_message_format", robot_message_format),
                       ("arena", arena), ("sim_options", sim_options), ("world_request", world_request),
                       ("world_response", world_response), ("qos_yaml", qos_yaml)]:
        make(os.path.join(out, name))


if __name__ == "__main__":
    main()
