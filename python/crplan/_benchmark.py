"""benchmark(): an OMPL benchmark file run as `crplan benchmark` runs it, its runs as rows."""
import os

from ._crplan import _benchmark, _write_file
from ._status import PlannerStatus


def benchmark(config, out, shard="1/1", resume=False, progress=None):
    """Runs the benchmark file `config` (benchmarks/README.md, "OMPL benchmarks") without the GIL,
    each run in a child process, and writes out/<stem>.journal (each run as it ends) and
    out/<stem>.log (OMPL's log format, for ompl_benchmark_statistics and Planner Arena).

    shard: "K/N" runs the K-th of N slices of the runs; resume: continue the runs recorded in the
    journal; progress: called after each run with a dict (planner, run, done, total, solved,
    killed, time, crashes, eta in s). Ctrl-C stops after the current run; the journal keeps the
    finished runs for resume=True.

    Returns a dict: name, journal and log (paths) and runs, one dict per run with "planner", "run"
    and OMPL's properties by name without their type ("time", "solved", "status", "eta1", ...;
    REAL as float, INTEGER and ENUM as int, BOOLEAN as bool; "status" as a PlannerStatus, OMPL's
    numbers: a crashed run has PlannerStatus.CRASH, 7). ValueError on a bad config (file, key and
    value named)."""
    result = _benchmark(config, out, shard, resume, progress)
    for run in result["runs"]:
        if "status" in run:
            run["status"] = PlannerStatus(run["status"])
    log = os.path.join(os.fspath(out), result["stem"] + ".log")
    _write_file(log, result["log_text"])
    return {"name": result["name"], "journal": result["journal"], "log": log, "runs": result["runs"]}
