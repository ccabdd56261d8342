#!/usr/bin/python3
"""The benchmark figures, drawn from the benchmark programs' JSON files with matplotlib.

    /usr/bin/python3 scripts/plot_runner.py OUT_DIR [--loop attitude_loop.json]
        [--sampling so3_sampling.json] [--batch attitude_batch.json] [--dpi 100]

--loop (benchmarks/attitude_loop --json) gives attitude_error.png, compute_time.png and
paced_run.png; --sampling (so3_sampling --json) covering_radius.png; --batch
(bench_attitude_batch --sweep --json) batch_vs_scalar.png. Each figure's last line says what
was run: the machine, the compiler, the build type and the date, read from the JSON.
Runs with Debian's python3-matplotlib (`bash scripts/install-deps.sh --plot`); scripts/bench.sh
--plot calls it through scripts/figures.sh.
"""

import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator, ScalarFormatter  # noqa: E402

DEG_PER_H_TO_RAD_PER_S = math.pi / 180.0 / 3600.0

# attitude_loop's methods in its table's order, with a colour and a line each; eigen and
# exponential take the same exact step, so their curves coincide (eigen is drawn wider, beneath).
METHOD_STYLE = {
    "eigen": ("tab:gray", 3.0),
    "first_order": ("tab:orange", 1.2),
    "exponential": ("tab:blue", 1.2),
    "increments": ("tab:red", 1.2),
    "coning_one_plus_previous": ("tab:purple", 1.2),
    "coning_two_sample": ("tab:green", 1.2),
    "coning_three_sample": ("tab:brown", 1.2),
}


def fail(message):
    print(f"plot_runner: {message}", file=sys.stderr)
    sys.exit(1)


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read {path}: {e}")


def caption(fig, machine, what):
    """The figure's last line: what was run, where, with which compiler and build, when."""
    line = (f"{what} | {machine.get('cpu', '?')}, {machine.get('cpus', '?')} CPUs, {machine.get('kernel', '?')} | "
            f"{machine.get('compiler', '?')}, {machine.get('build_type', '?')} ({machine.get('build', '?')}) | "
            f"{machine.get('date_utc', '?')}")
    fig.text(0.01, 0.01, line, fontsize=7, color="0.3", ha="left", va="bottom")


def save(fig, out_dir, name, dpi):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def plain_log_ticks(axis, values):
    """Labels a log axis at `values`, written as plain numbers (0.2, 1, 5), not powers of ten."""
    axis.set_major_locator(FixedLocator(values))
    axis.set_major_formatter(ScalarFormatter())
    axis.set_minor_formatter(NullFormatter())


def loop_command(loop):
    paced = loop.get("paced")
    cmd = f"attitude_loop --duration {loop['duration_s']:g}"
    cmd += f" --paced {paced['seconds']:g} --spin-us {paced['spin_us']:g}" if paced else " --paced 0"
    if loop.get("scalar") == "float":
        cmd += " --float"
    return cmd


def plot_attitude_error(loop, out_dir, dpi):
    fig, ax = plt.subplots(figsize=(9.5, 5.6))
    scen = loop["scenario"]
    for m in loop["methods"]:
        name = m["name"]
        series = m.get("error_series") or {}
        t, err = series.get("t_s") or [], series.get("error_rad") or []
        points = [(x, y) for x, y in zip(t, err) if y is not None and y > 0]
        if not points:
            fail(f"method {name} has no error points")
        colour, width = METHOD_STYLE.get(name, ("black", 1.2))
        xs, ys = zip(*points)
        ax.plot(xs, ys, color=colour, lw=width, label=name)
        drift = m.get("drift_theory_deg_per_h")
        if drift is not None and drift > 0:
            rate = drift * DEG_PER_H_TO_RAD_PER_S
            ax.plot([xs[0], xs[-1]], [rate * xs[0], rate * xs[-1]], color=colour, lw=1.0, ls=(0, (4, 3)), alpha=0.9)
    ax.plot([], [], color="black", lw=1.0, ls=(0, (4, 3)), label="theory: exact drift × t")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time since start (s)")
    ax.set_ylabel("attitude error angle |log(q ⊗ q_true*)| (rad)")
    ax.set_title(f"Attitude error against the analytic coning attitude "
                 f"(β = {math.degrees(scen['half_angle_rad']):.0f}°, cone {scen['cone_hz']:g} Hz, "
                 f"{loop['rate_hz'] / 1000:g} kHz gyro, {loop['scalar']})", fontsize=10)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False,
              title="method (eigen = exponential's step)", title_fontsize=8)
    fig.subplots_adjust(left=0.09, right=0.72, top=0.93, bottom=0.14)
    caption(fig, loop["machine"], loop_command(loop))
    return save(fig, out_dir, "attitude_error.png", dpi)


def plot_compute_time(loop, out_dir, dpi):
    paced = loop["paced"]
    hist = paced["compute_histogram_ns"]
    edges, counts = hist["edges"], hist["counts"]
    total = sum(counts) + hist["below"] + hist["above"]
    period = paced["period_ns"]
    p999 = paced["compute_ns"]["p999"]
    p50 = paced["compute_ns"]["p50"]
    fig, (ax_h, ax_c) = plt.subplots(1, 2, figsize=(10, 4.8))
    ax_h.stairs(counts, edges, fill=True, color="tab:blue", alpha=0.8, label=f"updates ({total} in all)")
    ax_h.set_yscale("log")
    ax_h.set_ylabel(f"updates per bin ({hist['bins_per_decade']} bins a decade)")
    # Complementary CDF, P(compute > x), from the same bins (upper edges), down to 1/total.
    above = total
    xs, ys = [], []
    for k, c in enumerate(counts):
        above -= c
        if k == 0:
            above -= hist["below"]
        xs.append(edges[k + 1])
        ys.append(above / total)
    nonzero = [(x, y) for x, y in zip(xs, ys) if y > 0]
    if nonzero:
        last = len(nonzero)
        xs, ys = zip(*nonzero)
        xs, ys = list(xs), list(ys)
        if last < len(counts):  # the step down to 0 after the last occupied bin
            xs.append(xs[-1])
            ys.append(0.5 / total)
    ax_c.step(xs, ys, where="post", color="tab:blue", label="P(compute > x)")
    ax_c.set_yscale("log")
    ax_c.set_ylim(0.5 / total, 1.5)
    ax_c.set_ylabel("fraction of updates slower than x")
    top = max(counts) if counts else 1
    for ax in (ax_h, ax_c):
        ax.set_xscale("log")
        ax.set_xlim(edges[0], max(2 * period, edges[-1] if hist["above"] else 2 * period))
        ax.axvline(period, color="tab:red", lw=1.5, label=f"period {period / 1000:g} µs")
        ax.axvline(p999, color="black", lw=1.2, ls="--", label=f"p99.9 {p999:g} ns")
        ax.axvline(p50, color="0.5", lw=1.0, ls=":", label=f"p50 {p50:g} ns")
        ax.set_xlabel("compute time per update (ns)")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    ax_h.set_ylim(0.5, top * 3)
    fig.suptitle(f"Paced exponential loop at 10 kHz: compute time of each of its {total} updates "
                 f"({paced['seconds']:g} s), wake-up to done, one clock read ({paced['clock_overhead_ns']:g} ns) "
                 "included", fontsize=10)
    fig.subplots_adjust(left=0.07, right=0.98, top=0.9, bottom=0.17, wspace=0.25)
    caption(fig, loop["machine"], loop_command(loop))
    return save(fig, out_dir, "compute_time.png", dpi)


def plot_paced_run(loop, out_dir, dpi):
    paced = loop["paced"]
    per = paced["per_period"]
    period_s = paced["period_ns"] * 1e-9
    late, compute, miss = per["late_ns"], per["compute_ns"], per["miss"]
    n = len(miss)
    t = [i * period_s for i in range(n)]
    floor_us = 0.01  # lateness below 10 ns (the clock's reading cost) is drawn at 10 ns
    late_us = [max(x * 1e-3, floor_us) for x in late]
    compute_us = [max(x * 1e-3, floor_us) for x in compute]
    fig, (ax_l, ax_c) = plt.subplots(2, 1, figsize=(10, 6.4), sharex=True)
    ax_l.plot(t, late_us, color="tab:blue", lw=0.5, label="wake-up lateness past the deadline")
    ax_c.plot(t, compute_us, color="tab:green", lw=0.5, label="compute (wake-up to done)")
    causes = [(1, "miss: woke late (the platform)", "tab:red", "x"),
              (2, "miss: compute over budget", "black", "^")]
    for code, label, colour, marker in causes:
        idx = [i for i, m in enumerate(miss) if m == code]
        for ax, values in ((ax_l, late_us), (ax_c, compute_us)):
            ax.scatter([t[i] for i in idx], [values[i] for i in idx], s=22, marker=marker, color=colour, zorder=3,
                       label=f"{label}: {len(idx)}")
    for ax in (ax_l, ax_c):
        ax.set_yscale("log")
        ax.axhline(paced["period_ns"] * 1e-3, color="tab:red", lw=1.0, ls="--", label="one period, 100 µs")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=8, loc="upper right", ncol=2)
    ax_l.set_ylabel("lateness (µs; < 10 ns drawn at 10 ns)")
    ax_c.set_ylabel("compute (µs)")
    ax_c.set_xlabel("time since the paced run started (s)")
    ax_l.set_ylim(floor_us * 0.7, max(max(late_us) * 30, 1000))
    ax_c.set_ylim(floor_us * 0.7, max(max(compute_us) * 30, 1000))
    sched = f"SCHED_FIFO {paced['priority']}" if paced["sched_fifo"] else "SCHED_OTHER"
    pinned = f"pinned to CPU {paced['pinned_cpu']}" if paced["pinned_cpu"] >= 0 else "not pinned"
    fig.suptitle(f"Paced run, each of its {n} periods: sleep to {paced['spin_us']:g} µs before each deadline, then spin; "
                 f"{sched}, {pinned}; {paced['deadline_misses']} misses", fontsize=10)
    fig.subplots_adjust(left=0.08, right=0.98, top=0.93, bottom=0.12, hspace=0.08)
    caption(fig, loop["machine"], loop_command(loop))
    return save(fig, out_dir, "paced_run.png", dpi)


def plot_covering_radius(sampling, out_dir, dpi):
    rows = sampling["rows"]
    fig, ax = plt.subplots(figsize=(8.5, 5.6))
    series = [("random", "random (Haar, Shoemake)", "tab:red", "o"),
              ("super_fibonacci", "super-Fibonacci (Alexa 2022)", "tab:blue", "s"),
              ("hopf_grid", "Hopf grid, levels 0, 1, … (Yershova 2010)", "tab:green", "^")]
    for family, label, colour, marker in series:
        pts = sorted((r["n"], r["covering_radius_estimate"]) for r in rows if r.get("family") == family)
        if not pts:
            fail(f"the sampling JSON has no {family} rows")
        ax.plot(*zip(*pts), color=colour, marker=marker, ms=5, lw=1.2, label=label)
    groups = [r for r in rows if r.get("family") == "group"]
    if groups:
        ax.plot([r["n"] for r in groups], [r["covering_radius_exact"] for r in groups], ls="none", marker="D", ms=5,
                mfc="none", color="0.3", label="tetrahedral, octahedral, icosahedral groups (exact)")
    curve = sampling.get("volume_bound_curve") or []
    if not curve:
        fail("the sampling JSON has no volume_bound_curve")
    ax.plot([c["n"] for c in curve], [c["volume_bound"] for c in curve], color="black", lw=1.2, ls="--",
            label="volume bound: N(ρ − sin ρ) = π (no set covers better)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("N (rotations in the set)")
    ax.set_ylabel("covering radius (rad)")
    plain_log_ticks(ax.yaxis, [0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1, 2])
    ax.set_title(f"Covering radius of SO(3) against N (largest gap, estimated over {sampling['probes']} "
                 "Haar probes: a lower bound)", fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="lower left")
    fig.subplots_adjust(left=0.1, right=0.97, top=0.93, bottom=0.15)
    caption(fig, sampling["machine"], "so3_sampling" + (" --quick" if sampling.get("quick") else "") + " --json")
    return save(fig, out_dir, "covering_radius.png", dpi)


def plot_batch(batch, out_dir, dpi):
    fig, ax = plt.subplots(figsize=(9, 5.6))
    colours = {"float": "tab:blue", "double": "tab:red"}
    all_n = set()
    for ty in batch["types"]:
        scalar = ty["scalar"]
        rows = sorted(ty["rows"], key=lambda r: r["n"])
        if not rows:
            fail(f"the batch JSON has no {scalar} rows")
        n = [r["n"] for r in rows]
        all_n.update(n)
        colour = colours.get(scalar, "black")
        ax.plot(n, [r["batch_ns"] for r in rows], color=colour, marker="o", ms=4, lw=1.5,
                label=f"AttitudeBatch<{scalar}> ({ty['lanes']} lanes)")
        ax.plot(n, [r["scalar_ns"] for r in rows], color=colour, marker="s", ms=4, lw=1.2, ls="--", mfc="none",
                label=f"N × AttitudeLoop<{scalar}>::update_rate")
        ax.axhline(ty["arithmetic_bound_ns"], color=colour, lw=0.8, ls=":",
                   label=f"{scalar} arithmetic bound, {ty['arithmetic_bound_ns']:.2f} ns")
    ax.set_xscale("log", base=2)
    ticks = sorted(all_n)[::2]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xticklabels([str(x) for x in ticks])
    ax.set_ylim(0, None)
    ax.set_xlabel("N (attitudes updated per call)")
    ax.set_ylabel("time per attitude update (ns, thread CPU time)")
    ax.set_title("Batch vs scalar: one gyro sample for each of N attitudes", fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="upper right", ncol=2)
    ax.set_ylim(0, ax.get_ylim()[1] * 1.3)  # room for the legend above the curves
    fig.subplots_adjust(left=0.09, right=0.97, top=0.93, bottom=0.15)
    caption(fig, batch["machine"], "bench_attitude_batch --sweep" + (" --quick" if batch.get("quick") else "") + " --json")
    return save(fig, out_dir, "batch_vs_scalar.png", dpi)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out_dir")
    p.add_argument("--loop", help="attitude_loop --json output")
    p.add_argument("--sampling", help="so3_sampling --json output")
    p.add_argument("--batch", help="bench_attitude_batch --sweep --json output")
    p.add_argument("--dpi", type=int, default=100)
    a = p.parse_args()
    if not (a.loop or a.sampling or a.batch):
        fail("nothing to plot: give --loop, --sampling or --batch")
    os.makedirs(a.out_dir, exist_ok=True)
    plt.rcParams.update({"font.size": 9, "axes.titlesize": 10})
    written = []
    if a.loop:
        loop = load(a.loop)
        written.append(plot_attitude_error(loop, a.out_dir, a.dpi))
        if not loop.get("paced"):
            fail(f"{a.loop} has no paced run (--paced 0): no compute-time or paced figure")
        written.append(plot_compute_time(loop, a.out_dir, a.dpi))
        written.append(plot_paced_run(loop, a.out_dir, a.dpi))
    if a.sampling:
        written.append(plot_covering_radius(load(a.sampling), a.out_dir, a.dpi))
    if a.batch:
        written.append(plot_batch(load(a.batch), a.out_dir, a.dpi))
    for path in written:
        print(f"plot_runner: wrote {path}")


if __name__ == "__main__":
    main()
