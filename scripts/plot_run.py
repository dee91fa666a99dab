#!/usr/bin/env python3
"""Plots runs' log.csv: forward velocity (0.5 s moving mean) against the command, position error,
m_hat and F_b. usage: plot_run.py --out PNG label=DIR [label=DIR ...]"""
import argparse
import csv
import os

import matplotlib
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(os.path.join(path, "log.csv")) as f:
        rows = list(csv.DictReader(f))
    cols = {k: [] for k in rows[0].keys()}
    for r in rows:
        for k, v in r.items():
            try:
                cols[k].append(float(v))
            except ValueError:
                cols[k].append(v)
    return cols


def regressor_gain():
    """Y_f of config/controller.yaml: theta_hat times it is the learnt force in N."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "controller.yaml")
    with open(path) as f:
        return float(yaml.safe_load(f)["adaptive"]["Y_f"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+", help="label=DIR")
    args = ap.parse_args()
    runs = [(r.split("=", 1)[0], load(r.split("=", 1)[1])) for r in args.runs]
    y_f = regressor_gain()
    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    for label, c in runs:
        ax[0].plot(c["t"], c["v_fwd_mean"], label=f"{label}: v (0.5 s mean)")
        ax[1].plot(c["t"], [x - xd for x, xd in zip(c["x"], c["des_x"])], label=label)
        ax[2].plot(c["t"], c["m_hat"], label=f"{label}: m_hat")
        ax[3].plot(c["t"], c["F_b_x"], label=f"{label}: F_b,x")
        ax[3].plot(c["t"], [y_f * th for th in c["theta_x"]], "--", label=f"{label}: Y_f theta_hat,x (N)")
    t0 = runs[0][1]
    ax[0].plot(t0["t"], t0["cmd_vx"], "k--", label="commanded vx")
    ax[0].set_ylabel("forward velocity [m/s]")
    ax[1].set_ylabel("x - x_des [m]")
    ax[2].set_ylabel("m_hat [kg]")
    ax[3].set_ylabel("force [N]")
    ax[3].set_xlabel("time [s]")
    for a in ax:
        a.grid(True)
        a.legend(loc="best", fontsize=8)
    fig.suptitle("push_5kg: hierarchical adaptive controller vs conventional MPC")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=90)


if __name__ == "__main__":
    main()
