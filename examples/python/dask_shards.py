"""The analyses of one run split over Dask workers, merged into the tables of the whole run.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/dask_shards.py RUN OUT [--shards 4] [--workers 2]

Each task reads its shard of RUN's frames (every N-th frame from the K-th: kin.read(shard=(K, N))),
computes the nonaffine velocities and the velocity gradient, and adds them to the statistics;
the statistics go back to the client pickled as their tables and are merged there: PDFs with a
fixed range, REV curves and the correlation along y add up exactly as kin-merge adds the tables
of Slurm array tasks. The merged tables are written to OUT/{pdf,rev,corr}.tsv, and the same
statistics of the unsplit run, computed in the client, to OUT/whole_{pdf,rev,corr}.tsv.
A distributed.LocalCluster of worker processes stands in for a cluster: given a scheduler's
address (--scheduler tcp://host:8786) the same code runs on many machines.
"""
import argparse
import os
import sys

import kin


def statistics():
    # A fixed range and explicit widths and separations: the parts of a split run must agree
    # on them before they see their frames (each part's own first box would differ).
    return [("pdf", kin.Pdf("dvy,eps_s", bins=40, range=(-4, 4))),
            ("rev", kin.Rev("eps_s", widths="2:6:1", split_run=True)),
            ("corr", kin.Correlation("dvy", max=4, split_run=True))]


def analyse(path, k, n):
    """The statistics of the k-th of n shards of the run's frames (k from 1)."""
    out = statistics()
    for frame in kin.read(path, shard=(k, n)):
        kin.gradient(kin.nonaffine(frame))
        for _, s in out:
            s.add(frame)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("out")
    parser.add_argument("--shards", type=int, default=4)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--scheduler", help="a running scheduler's address (default: a LocalCluster)")
    args = parser.parse_args()
    from distributed import Client, LocalCluster

    os.makedirs(args.out, exist_ok=True)
    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        parts = client.gather([client.submit(analyse, args.run, k, args.shards, pure=False)
                               for k in range(1, args.shards + 1)])
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    merged = parts[0]
    for part in parts[1:]:
        for (_, mine), (_, theirs) in zip(merged, part):
            mine.merge(theirs)
    whole = analyse(args.run, 1, 1)
    for (name, m), (_, w) in zip(merged, whole):
        m.write(os.path.join(args.out, f"{name}.tsv"))
        w.write(os.path.join(args.out, f"whole_{name}.tsv"))
    print(f"{args.shards} shards on {args.workers} workers: tables in {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
