#pragma once
// How far a benchmark shard has got, from its journal (RunJournal.hpp: a header line, then one
// RunRecord line per finished run), read while the shard still writes it.
#include "crplan/cluster/SlurmJobs.hpp"

#include <string>

namespace crplan
{
    /// The complete run lines of the journal at `path` (a line still being written, without its
    /// '\n', does not count), and those whose status is OMPL's CRASH; zero when there is no journal
    /// yet. Lines that are not run records are skipped.
    ShardProgress journalProgress(const std::string &path);
} // namespace crplan
