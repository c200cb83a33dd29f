#!/usr/bin/env python3
"""pandas.read_csv on bench_logcompare's log (measurements.md §4 speed goal: LPG reads, aligns
and compares the 1-hour 100 Hz log with 10 mapped columns faster than pandas reads it).

Usage: /usr/bin/python3 bench/pandas_read_csv.py [LOG] [REPEATS]
       (default: $TMPDIR/lpg_bench_logcompare/log_1h_100Hz.csv, written by build/ci/bench/
       bench_logcompare; 5 repeats; prints the best and the median wall and CPU time)
"""
import os, statistics, sys, tempfile, time

import pandas as pd

path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    tempfile.gettempdir(), "lpg_bench_logcompare", "log_1h_100Hz.csv")
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
times, cpu = [], []
for _ in range(repeats):
    t, c = time.perf_counter(), time.process_time()
    frame = pd.read_csv(path)
    times.append(time.perf_counter() - t)
    cpu.append(time.process_time() - c)
print(f"pandas {pd.__version__} read_csv {path}: {os.path.getsize(path) / 1e6:.1f} MB, "
      f"{len(frame)} rows x {len(frame.columns)} columns")
print(f"wall: best {min(times) * 1000:.0f} ms, median {statistics.median(times) * 1000:.0f} ms; "
      f"CPU: best {min(cpu) * 1000:.0f} ms, median {statistics.median(cpu) * 1000:.0f} ms "
      f"({repeats} runs)")
