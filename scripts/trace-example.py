#!/usr/bin/env python3
"""Writes the example measured traces examples/trace-1500rpm-omega.csv and
examples/trace-1500rpm-angle.csv (README, "Harmonics from a measured trace").

A four-cylinder four-stroke engine at 1500 rpm: mean input-shaft speed 1500 * 2pi / 60 rad/s, and
over one engine cycle (T = 120 / 1500 = 80 ms) the fluctuation
    Omega(t) = sum_k H_k sin(2 pi k t / T + phi_k)
of the harmonics below (k = 4 is the firing order, engine order 2), plus seeded Gaussian noise of
0.05 rad/s RMS on the speed (none on the angle, which is the exact integral of the noiseless
speed). Sampled by a 5 kHz logger with a jittered clock (each sample displaced by up to +-30 % of
its spacing) for 0.3 s, 3.75 cycles; a `torque_nm` channel the analysis ignores rides along.
Deterministic: run it again and the files are the same (Python's Mersenne Twister, seed 14).
"""
import math
import os
import random

RPM = 1500.0
T = 120.0 / RPM
MEAN = RPM * 2.0 * math.pi / 60.0
HARMONICS = [(2, 0.8, 0.5), (4, 6.0, -1.2), (8, 2.0, 2.0), (12, 0.5, 0.3)]  # (k, H rad/s, phi rad)
RATE = 5000.0
DURATION = 0.3


def omega(t):
    return MEAN + sum(h * math.sin(2 * math.pi * k * t / T + p) for k, h, p in HARMONICS)


def angle(t):
    return MEAN * t - sum(h / (2 * math.pi * k / T) * (math.cos(2 * math.pi * k * t / T + p) - math.cos(p))
                          for k, h, p in HARMONICS)


def main():
    rng = random.Random(14)
    n = int(DURATION * RATE)
    times = [(i + 0.6 * (rng.random() - 0.5)) / RATE + 0.3 / RATE for i in range(n)]
    torque = [round(40.0 + 5.0 * math.sin(2 * math.pi * 4 * t / T), 3) for t in times]
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples")
    with open(os.path.join(here, "trace-1500rpm-omega.csv"), "w") as f:
        f.write("# scripts/trace-example.py: 4-cylinder 4-stroke engine at 1500 rpm, 5 kHz jittered logger\n")
        f.write("t_s,omega_rad_per_s,torque_nm\n")
        for t, q in zip(times, torque):
            f.write(f"{t!r},{omega(t) + rng.gauss(0.0, 0.05)!r},{q!r}\n")
    with open(os.path.join(here, "trace-1500rpm-angle.csv"), "w") as f:
        f.write("# scripts/trace-example.py: the same engine's input-shaft angle, exact\n")
        f.write("t_s,angle_rad\n")
        for t in times:
            f.write(f"{t!r},{angle(t)!r}\n")


if __name__ == "__main__":
    main()
