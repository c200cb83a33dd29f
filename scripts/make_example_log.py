#!/usr/bin/env python3
"""Writes the synthetic example log of resources/measurements/ (measurements.md): LPG's own
material_handler_cycle (one cycle) with noise, a time offset, German column names, a units
row, ';' and decimal commas, the boom pressure in MPa and the hydraulic power in W — so that a
new user can try File → Compare with Measurement… and lpg-cli compare at once. It is SYNTHETIC,
made from the model, not a measurement.

Usage: scripts/make_example_log.py LPG_CLI OUT_DIR   (deterministic: the same file every time)
"""
import csv, random, subprocess, sys, tempfile, os

cli, out = sys.argv[1], sys.argv[2]
offset_s = 2.5          # the log starts 2.5 s before the plan (lag +2.5 s)
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "sim.csv")
    subprocess.run([cli, "run", "material_handler_cycle", "-q", "--csv", path],
                   check=True)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
rnd = random.Random(20261218)
dt = 0.01
columns = [("Zeit", "s"), ("Winkel Ausleger", "°"), ("Winkel Stiel", "°"),
           ("Drehwinkel Oberwagen", "°"), ("Druck Auslegerzylinder", "MPa"),
           ("Hydraulikleistung gesamt", "W")]
def fmt(x, digits):
    return f"{x:.{digits}f}".replace(".", ",")
with open(os.path.join(out, "material_handler_synthetic_log.csv"), "w", newline="",
          encoding="utf-8") as f:
    f.write("\ufeff")
    w = csv.writer(f, delimiter=";", lineterminator="\r\n")
    w.writerow([c for c, _ in columns])
    w.writerow([u for _, u in columns])
    # 2.5 s of stillness before the plan starts, at the plan's initial values.
    first = rows[0]
    lead = int(round(offset_s / dt))
    series = [first] * lead + rows
    for k, r in enumerate(series):
        t = k * dt
        gap = 12.0 <= t < 12.3          # a logger dropout of 0.3 s (interpolated)
        def noisy(key, sigma):
            return float(r[key]) + rnd.gauss(0, sigma)
        row = [fmt(t, 2),
               "" if gap else fmt(noisy("boom_angle_deg", 0.05), 3),
               "" if gap else fmt(noisy("arm_angle_deg", 0.05), 3),
               "" if gap else fmt(noisy("swing_angle_deg", 0.05), 3),
               "" if gap else fmt(noisy("boom_cyl_pressure_bar", 0.5) / 10, 4),
               "" if gap else fmt(noisy("total_demand_kW", 0.3) * 1000, 1)]
        w.writerow(row)
