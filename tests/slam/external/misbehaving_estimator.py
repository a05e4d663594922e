#!/usr/bin/env python3
"""An external estimator that answers odometry, and misbehaves in one way at
frame 5 (or at the end) as its argument says: the cases the bench must turn
into clear errors (tests/slam/external/external_estimator_test.cc)."""

import json
import sys
import time

MODE = sys.argv[1]
BAD_FRAME = 5


def send(text):
    sys.stdout.write(text + "\n")
    sys.stdout.flush()


def main():
    header = json.loads(sys.stdin.readline())
    version = 2 if MODE == "bad_version" else header["version"]
    send(json.dumps({"type": "hello", "protocol": header["protocol"], "version": version, "name": "misbehaving",
                     "parameters": {"mode": MODE}}))
    poses = []
    for line in sys.stdin:
        frame = json.loads(line)
        if frame["type"] == "end":
            break
        index = frame["index"]
        pose = frame["T_odom_robot"]
        if index == BAD_FRAME:
            if MODE == "crash":
                sys.exit(3)
            if MODE == "short":
                return
            if MODE == "hang":
                time.sleep(3600)
            if MODE == "nan":
                pose = [float("nan")] + pose[1:]
            if MODE == "garbage":
                send("this is not json")
                continue
            if MODE == "wrong_index":
                index = 4
            if MODE == "not_unit":
                pose = pose[:3] + [0.0, 0.0, 0.0, 2.0]
        poses.append((frame["stamp_ns"], pose))
        send(json.dumps({"type": "pose", "index": index, "T_world_robot": pose}))
    optimised = poses[:3] if MODE == "few_optimised" else poses
    for _, pose in optimised:
        send(json.dumps({"type": "optimised_pose", "T_world_robot": pose}))
    send(json.dumps({"type": "map_point", "p_world_m": [1.0, 2.0, 0.0]}))
    send(json.dumps({"type": "loop_closure", "from_stamp_ns": poses[0][0], "to_stamp_ns": poses[-1][0],
                     "T_from_to": [0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]}))
    send(json.dumps({"type": "done", "rejected_loop_closures": 2, "statistics": {"frames": len(poses)}}))
    if MODE == "fails_after_done":
        sys.exit(2)


if __name__ == "__main__":
    main()
