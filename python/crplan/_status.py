"""PlannerStatus: OMPL's planner status values, as the benchmark's runs record them."""
import enum

from ._crplan import _planner_statuses

PlannerStatus = enum.IntEnum("PlannerStatus", _planner_statuses(), module=__name__)
PlannerStatus.__doc__ = """OMPL's ompl::base::PlannerStatus (the installed OMPL's values: EXACT_SOLUTION 6, CRASH 7,
...): the "status" of benchmark() runs. An int, so that it compares and sorts with OMPL's numbers."""
