#!/usr/bin/python3
# (Debian's interpreter: python3-distributed, which install-deps.sh
# installs, is there.)
"""A `wallslam batch` run on a Dask cluster, one task per run.

    scripts/dask_batch.py [--scheduler tcp://HOST:PORT] [--workers N] -- BATCH_ARGS...

BATCH_ARGS are those of `wallslam batch` (pipeline, inputs, --seeds, --set,
--var, -o OUT, ...). The batch is planned once (`--dry-run`), each of its R
runs is submitted as `wallslam batch BATCH_ARGS --shard k/R -o OUT/slices/k`
(a slice of one run), and when all are done `wallslam batch merge` writes
OUT/summary.csv from the slices: the same summary as the batch run plainly,
timing columns aside. Without --scheduler a LocalCluster of --workers
processes (default 2) runs the tasks on this machine. Every worker must see
the same files (the pipeline, the inputs, OUT) and the same `wallslam`.
Exit code: 0 when every run succeeded, 1 when one failed, 2 on bad usage.
"""

import argparse
import os
import subprocess
import sys


def output_dir(batch_args):
    """The -o/--out value among the batch arguments."""
    for i, a in enumerate(batch_args):
        if a in ("-o", "--out") and i + 1 < len(batch_args):
            return batch_args[i + 1], i
        if a.startswith("--out="):
            return a.split("=", 1)[1], i
    return None, -1


def with_output(batch_args, index, out):
    """The batch arguments with their output folder replaced."""
    args = list(batch_args)
    if args[index].startswith("--out="):
        args[index] = "--out=" + out
    else:
        args[index + 1] = out
    return args


def planned_runs(cli, batch_args):
    """How many runs the batch has (its --dry-run lines)."""
    r = subprocess.run([cli, "batch", *batch_args, "--dry-run"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        sys.exit(r.returncode)
    return len([line for line in r.stdout.splitlines() if line.strip()])


def run_slice(cli, args):
    """One task: a slice of one run. Returns its exit code and stderr's tail."""
    r = subprocess.run([cli, "batch", *args, "-q"], capture_output=True, text=True)
    return r.returncode, r.stderr[-2000:]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    p.add_argument("--cli", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bin",
                                                  "wallslam"),
                   help="the wallslam executable (default: this tree's build)")
    p.add_argument("batch_args", nargs=argparse.REMAINDER, help="-- then the arguments of `wallslam batch`")
    a = p.parse_args()
    batch_args = a.batch_args[1:] if a.batch_args[:1] == ["--"] else a.batch_args
    out, out_index = output_dir(batch_args)
    if not batch_args or out is None:
        p.error("give the batch's arguments after --, including -o OUT")
    if a.workers < 1:
        p.error("--workers must be at least 1")
    cli = os.path.abspath(a.cli)
    if not os.access(cli, os.X_OK):
        p.error(f"no wallslam executable at {cli} (build first, or give --cli)")

    runs = planned_runs(cli, batch_args)
    slices = [os.path.join(out, "slices", str(k)) for k in range(1, runs + 1)]
    tasks = [with_output(batch_args, out_index, d) + ["--shard", f"{k}/{runs}"] for k, d in enumerate(slices, 1)]

    from dask.distributed import Client, LocalCluster  # imported late: --help works without Dask

    if a.scheduler:
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    with client:
        futures = [client.submit(run_slice, cli, t, pure=False, key=f"wallslam-run-{k}") for k, t in enumerate(tasks, 1)]
        results = client.gather(futures)
    failed = 0
    for (code, err), t in zip(results, tasks):
        if code != 0:
            failed += 1
            last = err.strip().splitlines()[-1] if err.strip() else ""
            sys.stderr.write(f"dask_batch: slice {t[-1]} exited {code}: {last}\n")
    merge = subprocess.run([cli, "batch", "merge", *slices, "-o", out], capture_output=True, text=True)
    sys.stderr.write(merge.stderr)
    if merge.returncode != 0:
        return merge.returncode
    sys.stderr.write(f"dask_batch: {runs - failed} of {runs} runs ok\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
