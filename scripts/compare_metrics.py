#!/usr/bin/env python3
"""Prints two or more metrics.json files side by side."""
import json
import sys

KEYS = ["scenario", "controller", "completed", "fell", "vx_des", "vx_mean", "vx_rmse", "pos_err_rmse",
        "est_vx_rmse", "object_displacement_m", "mass_hat_final", "theta_hat_final", "mpc_solves",
        "mpc_solve_ms_p50", "mpc_solve_ms_p99", "mpc_failures", "realtime_factor"]


def fmt(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, list):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    return str(v)


def main():
    runs = [json.load(open(p)) for p in sys.argv[1:]]
    width = max(len(k) for k in KEYS)
    for k in KEYS:
        print(f"{k:<{width}}  " + "  ".join(f"{fmt(r.get(k, '-')):>14}" for r in runs))


if __name__ == "__main__":
    main()
