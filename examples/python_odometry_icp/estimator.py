#!/usr/bin/env python3
"""Odometry plus point-to-point ICP loop closures, over whiskerbench's
external-estimator protocol, version 1 (docs/external_estimators.md).

The estimate is the odometry corrected by one planar transform (x, y, yaw):
T_world_robot = C * T_odom_robot. Contacts are gathered into submaps of
`submap_length_m` of travel, placed with the corrected poses. When a submap
is complete, the earlier submap nearest to it (at least
`min_loop_travel_m` of travel before, its centre within
`search_radius_m`) is matched to it by point-to-point ICP in the plane;
an alignment that converges with most points close is a loop closure, and
the correction C takes it up from then on. Loop 1 is odometry; every later
pass is pulled back onto the map of the passes before it.

Only the Python standard library and numpy (Debian: python3-numpy).
"""

import json
import math
import sys

import numpy as np

PROTOCOL = "whiskerbench-estimator"
VERSION = 1

# Defaults, each overridable by the bench's --slam-params. Chosen on the
# development seeds (1-3) only.
DEFAULTS = {
    "submap_length_m": 1.0,      # travel per submap: long enough for a few contacts of two boxes
    "min_loop_travel_m": 6.0,    # a loop closure needs this much travel between the two submaps
    "search_radius_m": 0.75,     # odometry drift after a loop stays below this on the thesis tracks
    "voxel_m": 0.02,             # ICP point spacing: about the inverse model's tip error at rest
    "min_points": 20,            # a submap with fewer contacts is not matched
    "inlier_distance_m": 0.03,   # a point this close to its neighbour after alignment is an inlier
    "min_inlier_fraction": 0.6,
    "max_correction_m": 0.4,     # an alignment that moves the submap further is refused
    "max_correction_deg": 8.0,
    "iterations": 30,
}


def pose_to_planar(p):
    """[x, y, z, qx, qy, qz, qw] -> (x, y, yaw)."""
    x, y, _, qx, qy, qz, qw = p
    yaw = math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
    return x, y, yaw


def compose(a, b):
    """Planar a * b."""
    ax, ay, at = a
    bx, by, bt = b
    c, s = math.cos(at), math.sin(at)
    return ax + c * bx - s * by, ay + s * bx + c * by, at + bt


def inverse(a):
    ax, ay, at = a
    c, s = math.cos(at), math.sin(at)
    return -(c * ax + s * ay), -(-s * ax + c * ay), -at


def apply_correction(correction, pose):
    """C * T_odom_robot for a 3D pose: rotate about z, keep height, roll and pitch."""
    x, y, z, qx, qy, qz, qw = pose
    cx, cy, ct = correction
    c, s = math.cos(ct), math.sin(ct)
    half = 0.5 * ct
    rw, rz = math.cos(half), math.sin(half)  # rotation about z, composed on the left
    nw = rw * qw - rz * qz
    nx = rw * qx - rz * qy
    ny = rw * qy + rz * qx
    nz = rw * qz + rz * qw
    norm = math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz)
    return [cx + c * x - s * y, cy + s * x + c * y, z, nx / norm, ny / norm, nz / norm, nw / norm]


def to_world(pose, tips):
    """Tips in the robot frame, (n, 3), placed in the plane with a 3D pose."""
    x, y, z, qx, qy, qz, qw = pose
    r = np.array([
        [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
        [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
    ])
    return tips @ r.T + np.array([x, y])


def voxel_filter(points, voxel_m):
    if len(points) == 0:
        return points
    keys = np.floor(points / voxel_m).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return points[np.sort(first)]


def icp(source, target, params):
    """Planar (x, y, yaw) moving `source` onto `target`, and its inlier fraction."""
    transform = (0.0, 0.0, 0.0)
    moved = source
    for iteration in range(params["iterations"]):
        d = ((moved[:, None, :] - target[None, :, :]) ** 2).sum(axis=2)
        nearest = d.argmin(axis=1)
        distance = np.sqrt(d[np.arange(len(moved)), nearest])
        # Wide pairing first (the drift of a loop), then only pairs near the inlier distance.
        gate_m = params["search_radius_m"] if iteration == 0 else 3.0 * params["inlier_distance_m"]
        keep = distance < gate_m
        if keep.sum() < 3:
            return None, 0.0
        a, b = moved[keep], target[nearest[keep]]
        ca, cb = a.mean(axis=0), b.mean(axis=0)
        h = (a - ca).T @ (b - cb)
        theta = math.atan2(h[0, 1] - h[1, 0], h[0, 0] + h[1, 1])
        c, s = math.cos(theta), math.sin(theta)
        step = (cb[0] - (c * ca[0] - s * ca[1]), cb[1] - (s * ca[0] + c * ca[1]), theta)
        transform = compose(step, transform)
        rot = np.array([[c, -s], [s, c]])
        moved = moved @ rot.T + np.array(step[:2])
        if abs(step[0]) + abs(step[1]) < 1e-5 and abs(theta) < 1e-6:
            break
    d = ((moved[:, None, :] - target[None, :, :]) ** 2).sum(axis=2)
    inliers = np.sqrt(d.min(axis=1)) < params["inlier_distance_m"]
    return transform, float(inliers.mean())


class Estimator:
    def __init__(self, params):
        self.params = params
        self.correction = (0.0, 0.0, 0.0)
        self.submaps = []  # dicts: points (n, 2), centre (x, y), travel_m, stamp_ns, pose (corrected, 3D)
        self.points = []
        self.travel_m = 0.0
        self.submap_start_m = 0.0
        self.last_odom = None
        self.middle = None  # (stamp_ns, corrected pose) of the current submap's middle frame
        self.closures = []
        self.rejected = 0

    def process(self, frame):
        odom = frame["T_odom_robot"]
        if self.last_odom is not None:
            self.travel_m += math.hypot(odom[0] - self.last_odom[0], odom[1] - self.last_odom[1])
        self.last_odom = odom
        pose = apply_correction(self.correction, odom)
        if frame["contacts"]:
            tips = np.array([c[1:] for c in frame["contacts"]], dtype=float)
            self.points.append(to_world(pose, tips))
        if self.middle is None and self.travel_m - self.submap_start_m >= 0.5 * self.params["submap_length_m"]:
            self.middle = (frame["stamp_ns"], pose)
        if self.travel_m - self.submap_start_m >= self.params["submap_length_m"]:
            self.close_submap()
            pose = apply_correction(self.correction, odom)
        return pose

    def close_submap(self):
        points = np.concatenate(self.points) if self.points else np.zeros((0, 2))
        points = voxel_filter(points, self.params["voxel_m"])
        submap = {"points": points, "travel_m": self.travel_m, "stamp_ns": self.middle[0], "pose": self.middle[1]}
        submap["centre"] = points.mean(axis=0) if len(points) else np.array(self.middle[1][:2])
        self.try_loop_closure(submap)
        self.submaps.append(submap)
        self.points = []
        self.submap_start_m = self.travel_m
        self.middle = None

    def try_loop_closure(self, submap):
        p = self.params
        if len(submap["points"]) < p["min_points"]:
            return
        candidates = [s for s in self.submaps
                      if submap["travel_m"] - s["travel_m"] >= p["min_loop_travel_m"]
                      and len(s["points"]) >= p["min_points"]
                      and np.linalg.norm(s["centre"] - submap["centre"]) < p["search_radius_m"]]
        if not candidates:
            return
        target = min(candidates, key=lambda s: np.linalg.norm(s["centre"] - submap["centre"]))
        delta, inliers = icp(submap["points"], target["points"], p)
        if (delta is None or inliers < p["min_inlier_fraction"] or math.hypot(delta[0], delta[1]) > p["max_correction_m"]
                or abs(math.degrees(delta[2])) > p["max_correction_deg"]):
            self.rejected += 1
            return
        self.correction = compose(delta, self.correction)
        corrected = apply_correction(delta, submap["pose"])
        submap["pose"] = corrected
        submap["points"] = to_world_planar(delta, submap["points"])
        submap["centre"] = submap["points"].mean(axis=0)
        self.closures.append((target["stamp_ns"], target["pose"], submap["stamp_ns"], corrected))


def to_world_planar(transform, points):
    c, s = math.cos(transform[2]), math.sin(transform[2])
    return points @ np.array([[c, -s], [s, c]]).T + np.array(transform[:2])


def relative(a, b):
    """a^-1 * b for two 3D poses that differ in the plane (height, roll and pitch from b)."""
    pa, pb = pose_to_planar(a), pose_to_planar(b)
    x, y, t = compose(inverse(pa), pb)
    return [x, y, b[2] - a[2], 0.0, 0.0, math.sin(0.5 * t), math.cos(0.5 * t)]


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


def main():
    header = json.loads(sys.stdin.readline())
    if header.get("protocol") != PROTOCOL or header.get("version") != VERSION:
        sys.exit("estimator.py: the bench speaks %s version %s; expected %s version %d"
                 % (header.get("protocol"), header.get("version"), PROTOCOL, VERSION))
    params = dict(DEFAULTS)
    for key, value in header.get("parameters", {}).items():
        if key not in DEFAULTS:
            sys.exit("estimator.py: unknown parameter '%s'; expected one of %s" % (key, ", ".join(DEFAULTS)))
        params[key] = value
    send({"type": "hello", "protocol": PROTOCOL, "version": VERSION, "name": "python_odometry_icp", "parameters": params})
    estimator = Estimator(params)
    for line in sys.stdin:
        message = json.loads(line)
        if message["type"] == "end":
            break
        pose = estimator.process(message)
        send({"type": "pose", "index": message["index"], "T_world_robot": pose})
    for from_ns, from_pose, to_ns, to_pose in estimator.closures:
        send({"type": "loop_closure", "from_stamp_ns": from_ns, "to_stamp_ns": to_ns,
              "T_from_to": relative(from_pose, to_pose)})
    send({"type": "done", "rejected_loop_closures": estimator.rejected,
          "statistics": {"submaps": len(estimator.submaps), "accepted_loop_closures": len(estimator.closures)}})


if __name__ == "__main__":
    main()
