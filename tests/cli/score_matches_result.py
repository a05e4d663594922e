#!/usr/bin/env python3
"""Usage: score_matches_result.py RESULT.json ESTIMATE.json ESTIMATE_SE2.json ODOMETRY.json

Passes when every figure of a replay's result.json equals, to 1e-9, what
`whiskerbench score --json` gave for the run folder's TUM files: the estimate
without and with SE(2) alignment, and odometry as the estimate."""
import json
import sys

TOLERANCE = 1e-9
STATISTICS = ("rmse_m", "mean_m", "median_m", "std_m", "min_m", "max_m", "count")
THESIS = ("rmse_m", "centralized_rmse_m", "count")


def load(path):
    with open(path) as f:
        return json.load(f)


def main(result_path, estimate_path, estimate_se2_path, odometry_path):
    result = load(result_path)
    scores = {"estimate": load(estimate_path), "odometry": load(odometry_path)}
    se2 = load(estimate_se2_path)
    pairs = []  # (what, result's value, score's value)

    def compare(what, expected, actual, keys):
        for key in keys:
            pairs.append((f"{what}.{key}", expected[key], actual[key]))

    for path, score in scores.items():
        pairs.append((f"{path}: associated poses", result["frames"], score["poses"]["associated"]))
        loops = score["per_loop"]
        pairs.append((f"{path}: loops", len(result["per_loop"]), len(loops)))
        for replayed, scored in zip(result["per_loop"], loops):
            k = replayed["loop"]
            pairs.append((f"{path}: loop {k} end_s", replayed["end_s"], scored["end_s"]))
            compare(f"{path}: loop {k}", replayed[path], scored["up_to_loop_end"], THESIS)
            compare(f"{path}: loop {k} alone", replayed[f"{path}_loop_only"], scored["loop_only"], THESIS)
        # The last loop ends with the data: from the start to its end is the whole run.
        compare(f"{path}: whole run", result["per_loop"][-1][path], score["whole_run"], THESIS)
        compare(f"{path}: APE", result["ape"][path], score["ape"], STATISTICS)
        compare(f"{path}: RPE", result["rpe"][path], score["rpe"], STATISTICS)
    compare("estimate: APE SE(2)-aligned", result["ape"]["estimate_se2_aligned"], se2["ape"], STATISTICS)

    wrong = [(what, e, a) for what, e, a in pairs if not abs(e - a) <= TOLERANCE]
    for what, expected, actual in wrong:
        print(f"{what}: result.json {expected!r}, score {actual!r}")
    if wrong:
        print(f"{len(wrong)} of {len(pairs)} figures differ by more than {TOLERANCE}")
        return 1
    print(f"all {len(pairs)} figures of result.json reproduced by score to {TOLERANCE}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
