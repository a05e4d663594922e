#!/usr/bin/env python3
"""Independent check of replay/metrics.cc.

Usage: metrics_crosscheck.py gt.tum est.tum expected.json

Reads the two TUM files written by tests/replay/write_metrics_fixture, recomputes
every metric in expected.json with numpy from the definitions (not from the C++
code) and exits 1 if any value disagrees by more than REL_TOL relative:
  - association: evo sync.associate_trajectories (nearest stamp, from the
    shorter trajectory, max. difference, not one-to-one);
  - thesis eq. 1 planar RMSE and centralized RMSE (thesis section 3.3), in total
    and per loop (up to each loop end, and each loop alone);
  - APE translation part without alignment, with SE(3), Sim(3) and SE(2)
    Umeyama alignment (own implementation of S. Umeyama, "Least-squares
    estimation of transformation parameters between two point patterns",
    IEEE TPAMI 13(4), 1991, eqs. 34-43), and projected to xy;
  - RPE translation part, delta in frames (evo filter_pairs_by_index);
  - statistics as evo's PE.get_statistic (numpy mean/median/std, ddof 0).
"""

import json
import math
import sys

import numpy as np

REL_TOL = 1e-9
# Values this close to zero are compared absolutely (exact answers such as a
# minimum error of 0 would otherwise need bit equality).
ABS_FLOOR = 1e-15


def read_tum(path):
    """Returns (stamps [n], positions [n, 3], quaternions xyzw [n, 4])."""
    rows = []
    with open(path, encoding="ascii") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if line.startswith("#"):
                continue
            fields = line.split(" ")
            if len(fields) != 8:
                sys.exit(f"{path}:{number}: {len(fields)} fields, expected 8")
            rows.append([float(x) for x in fields])
    data = np.array(rows, dtype=np.float64)
    return data[:, 0], data[:, 1:4], data[:, 4:8]


def rotation_matrix(q_xyzw):
    """Rotation matrix of a (normalised) scalar-last quaternion."""
    x, y, z, w = q_xyzw / np.linalg.norm(q_xyzw)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def poses(positions, quaternions):
    """4x4 homogeneous poses T_world_robot."""
    result = np.zeros((len(positions), 4, 4))
    for i, (p, q) in enumerate(zip(positions, quaternions)):
        result[i, :3, :3] = rotation_matrix(q)
        result[i, :3, 3] = p
        result[i, 3, 3] = 1.0
    return result


def associate(stamps_ref, stamps_est, max_diff, offset_est):
    """evo sync.associate_trajectories: index arrays (ref, est) of the pairs."""
    est_longer = len(stamps_est) > len(stamps_ref)
    short, long_ = (stamps_ref, stamps_est) if est_longer else (stamps_est, stamps_ref)
    long_shifted = long_ + (offset_est if est_longer else -offset_est)
    short_ids, long_ids = [], []
    for i, stamp in enumerate(short):
        diffs = np.abs(long_shifted - stamp)
        j = int(np.argmin(diffs))
        if diffs[j] <= max_diff:
            short_ids.append(i)
            long_ids.append(j)
    if est_longer:
        return np.array(short_ids), np.array(long_ids)
    return np.array(long_ids), np.array(short_ids)


def statistics(errors):
    errors = np.asarray(errors, dtype=np.float64)
    return {
        "rmse": math.sqrt(np.mean(errors ** 2)),
        "mean": float(np.mean(errors)),
        "median": float(np.median(errors)),
        "std": float(np.std(errors)),
        "min": float(np.min(errors)),
        "max": float(np.max(errors)),
        "sse": float(np.sum(errors ** 2)),
        "count": len(errors),
    }


def thesis_errors(p_ref, p_est):
    """Thesis eq. 1 on x, y and the same after centring each path on its centroid."""
    d = p_ref[:, :2] - p_est[:, :2]
    ref_xy, est_xy = p_ref[:, :2], p_est[:, :2]
    centred = (ref_xy - ref_xy.mean(axis=0)) - (est_xy - est_xy.mean(axis=0))
    n = len(d)
    return {
        "rmse": math.sqrt(np.sum(d[:, 0] ** 2 + d[:, 1] ** 2) / n),
        "centralized_rmse": math.sqrt(np.sum(centred[:, 0] ** 2 + centred[:, 1] ** 2) / n),
        "count": n,
    }


def umeyama(x, y, with_scale):
    """Umeyama 1991: c, R, t minimising mean ||y_i - (c R x_i + t)||^2; x, y are m x n."""
    m, n = x.shape
    mean_x = x.mean(axis=1)                                    # eq. 34
    mean_y = y.mean(axis=1)                                    # eq. 35
    sigma_x2 = np.sum((x - mean_x[:, None]) ** 2) / n          # eq. 36
    cov = (y - mean_y[:, None]) @ (x - mean_x[:, None]).T / n  # eq. 38
    u, d, vt = np.linalg.svd(cov)
    s = np.eye(m)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:               # eq. 43
        s[m - 1, m - 1] = -1
    r = u @ s @ vt                                             # eq. 40
    c = np.trace(np.diag(d) @ s) / sigma_x2 if with_scale else 1.0  # eq. 42
    t = mean_y - c * r @ mean_x                                # eq. 41
    return c, r, t


def ape(p_ref, p_est, alignment, with_scale=False, project_xy=False):
    aligned = p_est.copy()
    scale = 1.0
    if alignment == "se3":
        scale, r, t = umeyama(p_est.T, p_ref.T, with_scale)
        aligned = (scale * r @ p_est.T).T + t
    elif alignment == "se2":
        scale, r, t = umeyama(p_est[:, :2].T, p_ref[:, :2].T, with_scale)
        aligned[:, :2] = (scale * r @ p_est[:, :2].T).T + t
    diff = aligned - p_ref
    if project_xy:
        diff[:, 2] = 0.0
    result = statistics(np.linalg.norm(diff, axis=1))
    result["scale"] = scale
    return result


def rpe(t_ref, t_est, delta, all_pairs):
    """evo RPE translation part with filter_pairs_by_index(delta, all_pairs)."""
    n = len(t_ref)
    if all_pairs:
        pairs = [(i, i + delta) for i in range(n) if i + delta < n]
    else:
        ids = np.arange(0, n, delta)
        pairs = list(zip(ids, ids[1:]))
    errors = []
    for i, j in pairs:
        q_rel = np.linalg.inv(t_ref[i]) @ t_ref[j]
        p_rel = np.linalg.inv(t_est[i]) @ t_est[j]
        errors.append(np.linalg.norm((np.linalg.inv(q_rel) @ p_rel)[:3, 3]))
    return statistics(errors)


def compare(name, expected, actual, failures):
    """Compares every number in 'expected' with 'actual'; returns how many."""
    if isinstance(expected, dict):
        checked = 0
        for key in sorted(expected):
            if key not in actual:
                failures.append(f"{name}.{key}: not recomputed")
                continue
            checked += compare(f"{name}.{key}", expected[key], actual[key], failures)
        return checked
    if isinstance(expected, list):
        if len(expected) != len(actual):
            failures.append(f"{name}: {len(expected)} entries, recomputed {len(actual)}")
            return 0
        return sum(compare(f"{name}[{k}]", e, a, failures)
                   for k, (e, a) in enumerate(zip(expected, actual)))
    difference = abs(expected - actual)
    if difference > max(REL_TOL * max(abs(expected), abs(actual)), ABS_FLOOR):
        failures.append(f"{name}: C++ {expected!r}, numpy {actual!r}, |diff| {difference:.3e}")
    return 1


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: metrics_crosscheck.py gt.tum est.tum expected.json")
    gt_path, est_path, expected_path = sys.argv[1:]
    with open(expected_path, encoding="utf-8") as f:
        expected = json.load(f)

    stamps_ref, p_ref_all, q_ref_all = read_tum(gt_path)
    stamps_est, p_est_all, q_est_all = read_tum(est_path)
    association = expected["association"]
    ref_ids, est_ids = associate(stamps_ref, stamps_est, association["max_time_difference_s"],
                                 association["estimate_time_offset_s"])
    stamps = stamps_ref[ref_ids]
    p_ref, p_est = p_ref_all[ref_ids], p_est_all[est_ids]
    t_ref = poses(p_ref, q_ref_all[ref_ids])
    t_est = poses(p_est, q_est_all[est_ids])

    loops = []
    begin = 0
    for end_stamp in expected["loop_end_stamps_s"]:
        end = int(np.searchsorted(stamps, end_stamp, side="right"))
        loops.append({
            "end_stamp_s": end_stamp,
            "up_to_loop_end": thesis_errors(p_ref[:end], p_est[:end]),
            "loop_only": thesis_errors(p_ref[begin:end], p_est[begin:end]),
        })
        begin = end

    actual = {
        "association": dict(association, pairs=len(ref_ids)),
        "thesis": thesis_errors(p_ref, p_est),
        "loop_end_stamps_s": expected["loop_end_stamps_s"],
        "loops": loops,
        "ape": {
            "none": ape(p_ref, p_est, "none"),
            "none_xy": ape(p_ref, p_est, "none", project_xy=True),
            "se3": ape(p_ref, p_est, "se3"),
            "sim3": ape(p_ref, p_est, "se3", with_scale=True),
            "se2": ape(p_ref, p_est, "se2"),
        },
        "rpe": {
            "delta_1": rpe(t_ref, t_est, 1, False),
            "delta_10_all_pairs": rpe(t_ref, t_est, 10, True),
        },
    }

    failures = []
    checked = compare("expected", expected, actual, failures)
    if failures:
        print(f"metrics cross-check FAILED ({len(failures)} disagreements, "
              f"tolerance {REL_TOL} relative):")
        for failure in failures:
            print("  " + failure)
        return 1
    print(f"metrics cross-check passed: {len(ref_ids)} pairs, {checked} values within "
          f"{REL_TOL} relative ({actual['ape']['se3']['rmse']:.6f} m APE SE(3) RMSE, "
          f"{actual['thesis']['rmse']:.6f} m thesis RMSE)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
