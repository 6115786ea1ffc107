"""A 10^6 x 20 float64 DataFrame becomes a table without a copy of its columns, in a fraction of a second."""
import resource
import time

import numpy as np
import pandas as pd

import volumetrics as vm


def resident_mib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2**20


def peak_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def test_a_million_rows_of_twenty_columns_without_a_copy():
    rows, cols = 10**6, 20
    df = pd.DataFrame(np.random.default_rng(1).random((rows, cols)), columns=[f"c{i}" for i in range(cols)])
    frame_mib = rows * cols * 8 / 2**20  # 152.6 MiB of float64
    before, peak_before = resident_mib(), peak_mib()
    best = None
    for _ in range(5):  # the best of five: other work may share the machine
        start = time.perf_counter()
        t = vm.table(df)
        seconds = time.perf_counter() - start
        best = seconds if best is None else min(best, seconds)
    grown, peak_grown = resident_mib() - before, peak_mib() - peak_before
    print(f"table of {rows} x {cols}: {best:.3f} s; resident +{grown:.1f} MiB, peak +{peak_grown:.1f} MiB (the frame: {frame_mib:.1f} MiB)")
    assert t.rows == rows and all(t._borrowed(c) for c in t.columns)
    # the missing flags (a byte per value, 19 MiB) and no copy of the values (153 MiB)
    assert grown < frame_mib / 3 and peak_grown < frame_mib / 3
    assert best <= 0.3
