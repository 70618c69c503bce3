#!/usr/bin/python3
"""Figures of an rnsplan plan, called by `rnsplan plot` (src/cli/plot.cpp).

usage: plot_plan.py DATA.json OUT_DIR

DATA.json is what `rnsplan plot` computed from the plan folder (the samples to draw, joint
limits, the base attitude error and the clearance at each of them, the task spans, the
tolerance and the joint-space baselines of report.json, the wheels' limits and the path of
wheels.csv). Writes joints, attitude, wheels and clearance as .png and .svg into OUT_DIR.
Exit 0 written; 3 matplotlib (Debian: python3-matplotlib) is missing; 1 anything else.
"""
import csv
import json
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:
    print(f"matplotlib is missing ({error}): install python3-matplotlib (scripts/setup)", file=sys.stderr)
    sys.exit(3)

# Text stays text in the SVG: searchable, and the axis names can be checked.
matplotlib.rcParams["svg.fonttype"] = "none"
matplotlib.rcParams["svg.hashsalt"] = "rnsplan"  # the same figure gives the same file
matplotlib.rcParams["figure.dpi"] = 100
FLOOR = 1e-16  # log-scale floor of the attitude error (the start sample is exactly 0)


def mark_tasks(ax, data, label_top=False):
    """Task boundaries as vertical lines, names at the top of the first axes."""
    for task in data["tasks"]:
        ax.axvline(task["start"], color="0.6", lw=0.8, ls=":")
        ax.axvline(task["end"], color="0.6", lw=0.8, ls=":")
        if label_top:
            ax.text(0.5 * (task["start"] + task["end"]), 0.98, task["name"], transform=ax.get_xaxis_transform(),
                    ha="center", va="top", fontsize=8, color="0.3")


def save(fig, out_dir, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{out_dir}/{name}.{ext}", metadata={"Date": None} if ext == "svg" else None)
    plt.close(fig)


def joints_figure(data, out_dir):
    t = data["t"]
    fig, (ax_q, ax_dq) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for k, joint in enumerate(data["joints"]):
        color = f"C{k % 10}"
        ax_q.plot(t, joint["q"], color=color, lw=1.2, label=joint["name"])
        ax_dq.plot(t, joint["dq"], color=color, lw=1.2, label=joint["name"])
        for bound in (joint["lower"], joint["upper"]):
            if bound is not None:
                ax_q.axhline(bound, color=color, lw=0.7, ls="--", alpha=0.6)
        if joint["velocity_limit"] is not None:
            for sign in (-1, 1):
                ax_dq.axhline(sign * joint["velocity_limit"], color=color, lw=0.7, ls="--", alpha=0.6)
    ax_q.set_ylabel("joint position [rad or m]")
    ax_q.set_title(f"{data['mission']}: joints (dashed: URDF limits, velocity x joint_velocity_scale)", fontsize=10)
    ax_dq.set_ylabel("joint rate [rad/s or m/s]")
    ax_dq.set_xlabel("time [s]")
    ax_q.legend(fontsize=7, ncol=4, loc="best")
    mark_tasks(ax_q, data, label_top=True)
    mark_tasks(ax_dq, data)
    save(fig, out_dir, "joints")


def attitude_figure(data, out_dir):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    error = [max(e, FLOOR) for e in data["attitude_error_rad"]]
    ax.semilogy(data["t"], error, color="C0", lw=1.4, label="base attitude error (planned RNS motion)")
    ax.axhline(data["attitude_tolerance_rad"], color="C3", ls="--", lw=1.0,
               label="reaction.attitude_tolerance_rad")
    first = True
    for task in data["tasks"]:
        if task.get("baseline_attitude_error_rad") is not None:
            ax.hlines(max(task["baseline_attitude_error_rad"], FLOOR), task["start"], task["end"], color="C1", lw=2.0,
                      label="joint-space baseline (report.json)" if first else None)
            first = False
    ax.set_xlabel("time [s]")
    ax.set_ylabel("base attitude error [rad]")
    ax.set_title(f"{data['mission']}: base attitude error from the start attitude", fontsize=10)
    ax.legend(fontsize=8, loc="center right")  # between the tolerance and the RNS error: free
    mark_tasks(ax, data, label_top=True)
    save(fig, out_dir, "attitude")


def read_wheels(path):
    columns = {}
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    for i, name in enumerate(header):
        columns[name] = [float(r[i]) for r in rows]
    return columns


def wheels_figure(data, out_dir):
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    quantities = [("speed", "wheel speed [rad/s]", "speed_limit"), ("momentum", "wheel momentum [N m s]", "momentum_limit"),
                  ("torque", "wheel torque [N m]", "torque_limit")]
    columns = read_wheels(data["wheels_csv"]) if data["wheels_csv"] else None
    for ax, (key, label, limit) in zip(axes, quantities):
        ax.set_ylabel(label)
        if not columns:
            ax.text(0.5, 0.5, "no reaction wheels in this mission", transform=ax.transAxes, ha="center", va="center")
            continue
        for k, wheel in enumerate(data["wheels"]):
            color = f"C{k % 10}"
            ax.plot(columns["t"], columns[f"{key}.{wheel['name']}"], color=color, lw=1.2, label=wheel["name"])
            if wheel[limit] is not None:
                for sign in (-1, 1):
                    ax.axhline(sign * wheel[limit], color=color, lw=0.7, ls="--", alpha=0.6)
        mark_tasks(ax, data, label_top=ax is axes[0])
    axes[0].set_title(f"{data['mission']}: reaction wheels (dashed: limits; mode {data['wheel_mode']})", fontsize=10)
    if columns:
        axes[0].legend(fontsize=8, loc="best")
    axes[-1].set_xlabel("time [s]")
    save(fig, out_dir, "wheels")


def clearance_figure(data, out_dir):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    t = [t for t, c in zip(data["t"], data["clearance_m"]) if c is not None]
    c = [c for c in data["clearance_m"] if c is not None]
    if c:
        ax.plot(t, c, color="C2", lw=1.4, label="clearance (closest checked pair)")
    else:
        ax.text(0.5, 0.5, "no collision pairs to check", transform=ax.transAxes, ha="center", va="center")
    ax.axhline(data["padding_m"], color="C3", ls="--", lw=1.0, label="robot.padding_m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("clearance [m]")
    ax.set_title(f"{data['mission']}: clearance at the samples", fontsize=10)
    ax.legend(fontsize=8, loc="best")
    mark_tasks(ax, data, label_top=True)
    save(fig, out_dir, "clearance")


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 1
    with open(sys.argv[1]) as f:
        data = json.load(f)
    out_dir = sys.argv[2]
    joints_figure(data, out_dir)
    attitude_figure(data, out_dir)
    wheels_figure(data, out_dir)
    clearance_figure(data, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
