"""The Python module's benchmarks (bench/python.sh runs them; timings, not tests).

    python_bench.py pipeline DUMP RATE         kin.read + kin.gradient + kin.Pdf("eps_s"), the table made
    python_bench.py read DUMP hold|drop        read every frame, holding them all or one at a time
    python_bench.py import                     import kin and numpy only (the RSS floor)
    python_bench.py threads DUMP RATE T        T Python threads, each the gradients of every frame
"""
import sys
import threading
import time

import kin


def pipeline(path, rate):
    pdf = kin.Pdf("eps_s")
    for frame in kin.read(path):
        pdf.add(kin.gradient(frame, rate))
    return pdf.table_text()


def read(path, how):
    held = []
    for frame in kin.read(path):
        if how == "hold":
            held.append(frame)
    return len(held)


def threads(path, rate, count):
    frames = list(kin.read(path))
    work = [[f.copy() for f in frames] for _ in range(count)]
    start = time.perf_counter()
    ts = [threading.Thread(target=lambda fs=fs: [kin.gradient(f, rate) for f in fs]) for fs in work]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    print(f"{time.perf_counter() - start:.4f}")


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "pipeline":
        pipeline(sys.argv[2], float(sys.argv[3]))
    elif what == "read":
        read(sys.argv[2], sys.argv[3])
    elif what == "threads":
        threads(sys.argv[2], float(sys.argv[3]), int(sys.argv[4]))
