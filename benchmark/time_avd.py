#!/usr/bin/env python3
# Whole-process times of avd, both methods, fastest of R interleaved rounds (the machine is
# shared: compare binaries and inputs within one run).
#   benchmark/time_avd.py R SITES.txt... -- AVD_BINARY...
import subprocess, sys, time
R = int(sys.argv[1]); i = sys.argv.index("--"); files = sys.argv[2:i]; bins = sys.argv[i+1:]
best = {}
for _ in range(R):
    for f in files:
        for b in bins:
            for m in ("loose", "envelope"):
                t = time.perf_counter()
                subprocess.run([b, f, "--method", m], stdout=subprocess.DEVNULL, check=True)
                k = (f, b, m); best[k] = min(best.get(k, 1e9), time.perf_counter() - t)
for f in files:
    for b in bins:
        l, e = best[(f, b, "loose")], best[(f, b, "envelope")]
        print("%-12s %-10s loose %.4f s  envelope %.4f s  = %.2fx" % (f.split('/')[-1], b.split('/')[-1], l, e, e / l))
