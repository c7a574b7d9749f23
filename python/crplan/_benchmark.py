"""benchmark(): an OMPL benchmark file run as `crplan benchmark` runs it, its runs as rows."""
import os

from ._crplan import _benchmark
from ._status import PlannerStatus


def benchmark(config, out, shard="1/1", resume=False, progress=None):
    """Runs the benchmark file `config` (benchmarks/README.md, "OMPL benchmarks") without the GIL,
    each run in a child process, and writes out/<stem>.journal (each run as it ends), then what
    `crplan benchmark` writes: out/<stem>.log (OMPL's log format), with ompl_benchmark_statistics
    the Planner Arena database out/<stem>.db, the planner comparison chart out/<stem>.png and .pdf,
    the report page out/<stem>.html and, for a problem set, each family's chart and the families'
    tables. One writer at a time per output stem, as for the command.

    shard: "K/N" runs the K-th of N slices of the runs; resume: continue the runs recorded in the
    journal; progress: called after each run with a dict (planner, run, done, total, solved,
    killed, time, crashes, eta in s). Ctrl-C stops after the current run; the journal keeps the
    finished runs for resume=True.

    Returns a dict: name, journal and log (paths), files (every output written, in order) and runs, one dict per run with "planner", "run"
    and OMPL's properties by name without their type ("time", "solved", "status", "eta1", ...;
    REAL as float, INTEGER and ENUM as int, BOOLEAN as bool; "status" as a PlannerStatus, OMPL's
    numbers: a crashed run has PlannerStatus.CRASH, 7). ValueError on a bad config (file, key and
    value named)."""
    result = _benchmark(config, out, shard, resume, progress)
    for run in result["runs"]:
        if "status" in run:
            run["status"] = PlannerStatus(run["status"])
    log = os.path.join(os.fspath(out), result["stem"] + ".log")
    return {"name": result["name"], "journal": result["journal"], "log": log, "files": result["files"],
            "runs": result["runs"]}
