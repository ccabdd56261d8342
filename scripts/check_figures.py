#!/usr/bin/env python3
"""Checks the benchmark figures and the data behind them (standard library only; run by .ci/run).

    python3 scripts/check_figures.py DIR [--main-only] [--min-error-points N] [--self-test]

DIR is what scripts/figures.sh wrote. Each figure must be a PNG (signature, IHDR chunk, width
and height within bounds, more than a few kB); each JSON must hold every series its figure
draws: attitude_loop.json every method with its error series (at least N points, default 1000)
and drift theory, the paced run's histogram summing to its updates and one per-period entry for
each update with the miss causes matching the counts; so3_sampling.json the random,
super-Fibonacci and Hopf-grid rows and the volume-bound curve; attitude_batch.json float and
double with every N = 1, 2, 4, ..., 65536. --main-only checks the main job's three figures only
(bash scripts/bench.sh --plot). --self-test also breaks the data in each of those ways, in
memory, and fails unless every break is caught.
"""

import argparse
import copy
import json
import math
import os
import struct
import sys

MAIN_FIGURES = ["attitude_error.png", "compute_time.png", "paced_run.png"]
EXTRA_FIGURES = ["covering_radius.png", "batch_vs_scalar.png"]
METHODS = ["eigen", "first_order", "exponential", "increments", "coning_one_plus_previous", "coning_two_sample",
           "coning_three_sample"]
BATCH_N = [2 ** k for k in range(17)]  # 1 … 65536
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 8000
MAX_PNG_BYTES = 400000
MIN_SIDE, MAX_SIDE = 400, 2000  # pixels


class Failure(Exception):
    pass


def require(condition, message):
    if not condition:
        raise Failure(message)


def check_png(path):
    """Returns (width, height, bytes) of a valid PNG at path, raises Failure otherwise."""
    require(os.path.isfile(path), f"{path}: missing")
    size = os.path.getsize(path)
    with open(path, "rb") as f:
        head = f.read(33)
    require(head[:8] == PNG_SIGNATURE, f"{path}: not a PNG (bad signature)")
    require(len(head) == 33, f"{path}: truncated")
    length, kind = struct.unpack(">I4s", head[8:16])
    require(kind == b"IHDR" and length == 13, f"{path}: the first chunk is not IHDR")
    width, height = struct.unpack(">II", head[16:24])
    require(MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE,
            f"{path}: {width}x{height} pixels, expected {MIN_SIDE} to {MAX_SIDE} a side")
    require(MIN_PNG_BYTES <= size <= MAX_PNG_BYTES, f"{path}: {size} bytes, expected {MIN_PNG_BYTES} to {MAX_PNG_BYTES}")
    return width, height, size


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def check_machine(data, name):
    m = data.get("machine") or {}
    for key in ("cpu", "compiler", "build_type", "date_utc"):
        require(isinstance(m.get(key), str) and m[key], f"{name}: machine.{key} missing (the caption needs it)")


def check_loop(d, min_points):
    """attitude_loop.json: returns a one-line summary."""
    check_machine(d, "attitude_loop.json")
    methods = {m.get("name"): m for m in d.get("methods") or []}
    missing = [m for m in METHODS if m not in methods]
    require(not missing, f"attitude_loop.json: methods missing: {missing}")
    points = []
    for name in METHODS:
        m = methods[name]
        s = m.get("error_series") or {}
        t, e = s.get("t_s") or [], s.get("error_rad") or []
        require(len(t) == len(e), f"attitude_loop.json: {name}: {len(t)} times, {len(e)} errors")
        require(len(t) >= min_points, f"attitude_loop.json: {name}: {len(t)} error points, expected >= {min_points}")
        require(all(finite(x) and x >= 0 for x in e), f"attitude_loop.json: {name}: an error is not a number >= 0")
        require(all(b > a for a, b in zip(t, t[1:])), f"attitude_loop.json: {name}: times not increasing")
        require(finite(m.get("drift_theory_deg_per_h")), f"attitude_loop.json: {name}: no theoretical drift")
        points.append(len(t))
    p = d.get("paced")
    require(isinstance(p, dict), "attitude_loop.json: no paced run (--paced 0?)")
    n = p.get("updates")
    require(isinstance(n, int) and n > 0, "attitude_loop.json: paced.updates missing")
    h = p.get("compute_histogram_ns") or {}
    counts, edges = h.get("counts") or [], h.get("edges") or []
    require(counts and len(edges) == len(counts) + 1, "attitude_loop.json: histogram edges/counts mismatch")
    require(all(b > a for a, b in zip(edges, edges[1:])), "attitude_loop.json: histogram edges not increasing")
    total = sum(counts) + h.get("below", 0) + h.get("above", 0)
    require(total == n, f"attitude_loop.json: histogram counts sum to {total}, the run had {n} updates")
    require(finite(p.get("compute_ns", {}).get("p999")), "attitude_loop.json: no compute p99.9")
    require(finite(p.get("period_ns")), "attitude_loop.json: no period_ns")
    per = p.get("per_period") or {}
    for key in ("late_ns", "compute_ns", "miss"):
        got = len(per.get(key) or [])
        require(got == n, f"attitude_loop.json: per_period.{key} has {got} entries, the run had {n} periods")
    miss = per["miss"]
    require(all(x in (0, 1, 2) for x in miss), "attitude_loop.json: a miss code is not 0, 1 or 2")
    for code, key in ((1, "missed_woke_late"), (2, "missed_over_budget")):
        got = sum(1 for x in miss if x == code)
        require(got == p.get(key), f"attitude_loop.json: {got} periods marked {key}, the run counted {p.get(key)}")
    return (f"{len(METHODS)} methods, {min(points)}-{max(points)} error points each; paced: {n} periods, "
            f"histogram sum {total}, {p['deadline_misses']} misses ({p['missed_woke_late']} woke late, "
            f"{p['missed_over_budget']} over budget)")


def check_sampling(d):
    check_machine(d, "so3_sampling.json")
    rows = d.get("rows") or []
    counts = {}
    for family in ("random", "super_fibonacci", "hopf_grid"):
        fam = [r for r in rows if r.get("family") == family]
        require(len(fam) >= 3, f"so3_sampling.json: {len(fam)} {family} rows, expected >= 3")
        require(all(finite(r.get("covering_radius_estimate")) and r["covering_radius_estimate"] > 0 and r.get("n", 0) > 0
                    for r in fam), f"so3_sampling.json: a {family} row lacks N or its covering radius")
        counts[family] = len(fam)
    curve = d.get("volume_bound_curve") or []
    require(len(curve) >= 5, f"so3_sampling.json: volume_bound_curve has {len(curve)} points, expected >= 5")
    require(all(finite(c.get("volume_bound")) and c["volume_bound"] > 0 for c in curve),
            "so3_sampling.json: a volume-bound point is not positive")
    counts["volume_bound"] = len(curve)
    return "series: " + ", ".join(f"{k} {v}" for k, v in counts.items())


def check_batch(d):
    check_machine(d, "attitude_batch.json")
    types = {t.get("scalar"): t for t in d.get("types") or []}
    for scalar in ("float", "double"):
        require(scalar in types, f"attitude_batch.json: no {scalar} results")
        rows = {r.get("n"): r for r in types[scalar].get("rows") or []}
        missing = [n for n in BATCH_N if n not in rows]
        require(not missing, f"attitude_batch.json: {scalar}: N missing: {missing}")
        for n in BATCH_N:
            r = rows[n]
            require(finite(r.get("batch_ns")) and r["batch_ns"] > 0 and finite(r.get("scalar_ns")) and r["scalar_ns"] > 0,
                    f"attitude_batch.json: {scalar} N = {n}: batch_ns or scalar_ns missing")
        require(finite(types[scalar].get("arithmetic_bound_ns")), f"attitude_batch.json: {scalar}: no bound")
    return f"float and double, N = 1 to 65536 ({len(BATCH_N)} sizes each), batch and scalar"


def load(path):
    require(os.path.isfile(path), f"{path}: missing")
    with open(path, encoding="utf-8") as f:
        try:
            return json.load(f)
        except ValueError as e:
            raise Failure(f"{path}: not JSON: {e}")


def expect_rejected(label, check, data):
    try:
        check(data)
    except Failure:
        return 1
    raise Failure(f"self-test: the data with {label} passed the check")


def self_test(loop, sampling, batch, min_points):
    """Breaks the data in each way the check must catch; returns how many breaks were caught."""
    def method(d, name):
        return next(m for m in d["methods"] if m["name"] == name)

    def drop_method(d):
        d["methods"].pop()

    def cut_series(d):
        method(d, "coning_two_sample")["error_series"].update(t_s=[1.0], error_rad=[1e-9])

    def drop_theory(d):
        method(d, "eigen").pop("drift_theory_deg_per_h")

    def lose_count(d):
        counts = d["paced"]["compute_histogram_ns"]["counts"]
        counts[0] += 1

    def drop_period(d):
        d["paced"]["per_period"]["late_ns"].pop()

    def change_cause(d):
        miss = d["paced"]["per_period"]["miss"]
        miss[0] = 1 if miss[0] == 2 else 2

    def drop_paced(d):
        d["paced"] = None

    def drop_date(d):
        d["machine"].pop("date_utc")

    caught = 0
    for breaker in (drop_method, cut_series, drop_theory, lose_count, drop_period, change_cause, drop_paced, drop_date):
        d = copy.deepcopy(loop)
        breaker(d)
        caught += expect_rejected(f"attitude_loop.json: {breaker.__name__}", lambda x: check_loop(x, min_points), d)
    if sampling is not None:
        for family in ("random", "super_fibonacci", "hopf_grid"):
            d = copy.deepcopy(sampling)
            d["rows"] = [r for r in d["rows"] if r.get("family") != family]
            caught += expect_rejected(f"so3_sampling.json without {family}", check_sampling, d)
        d = copy.deepcopy(sampling)
        d.pop("volume_bound_curve")
        caught += expect_rejected("so3_sampling.json without the volume bound", check_sampling, d)
    if batch is not None:
        for scalar, n in (("float", 65536), ("double", 1)):
            d = copy.deepcopy(batch)
            t = next(t for t in d["types"] if t["scalar"] == scalar)
            t["rows"] = [r for r in t["rows"] if r["n"] != n]
            caught += expect_rejected(f"attitude_batch.json without {scalar} N = {n}", check_batch, d)
        d = copy.deepcopy(batch)
        d["types"] = [t for t in d["types"] if t["scalar"] != "double"]
        caught += expect_rejected("attitude_batch.json without double", check_batch, d)
    return caught


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("dir")
    p.add_argument("--main-only", action="store_true")
    p.add_argument("--min-error-points", type=int, default=1000)
    p.add_argument("--self-test", action="store_true")
    a = p.parse_args()
    figures = MAIN_FIGURES + ([] if a.main_only else EXTRA_FIGURES)
    try:
        for name in figures:
            w, h, size = check_png(os.path.join(a.dir, name))
            print(f"check_figures: ok {name}: {w}x{h} px, {size // 1024} kB")
        loop = load(os.path.join(a.dir, "attitude_loop.json"))
        print(f"check_figures: ok attitude_loop.json: {check_loop(loop, a.min_error_points)}")
        sampling = batch = None
        if not a.main_only:
            sampling = load(os.path.join(a.dir, "so3_sampling.json"))
            print(f"check_figures: ok so3_sampling.json: {check_sampling(sampling)}")
            batch = load(os.path.join(a.dir, "attitude_batch.json"))
            print(f"check_figures: ok attitude_batch.json: {check_batch(batch)}")
        if a.self_test:
            print(f"check_figures: ok self-test: {self_test(loop, sampling, batch, a.min_error_points)} broken data sets "
                  "all rejected")
    except Failure as e:
        print(f"check_figures: FAILED: {e}", file=sys.stderr)
        return 1
    print(f"check_figures: {len(figures)} figures and their data ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
