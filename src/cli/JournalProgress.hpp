#pragma once
// How far a benchmark shard has got, from its journal (DIR/<stem>.journal: JSON Lines, a header
// line, then one line per finished run with OMPL's run properties), while the shard still writes it.
#include "SlurmJobs.hpp"

#include <string>

namespace crplan::cli
{
    /// The complete run lines of the journal at `path` (a line still being written, without its
    /// '\n', does not count), and those whose "status ENUM" is OMPL's CRASH; zero when there is no
    /// journal yet. Lines that are not JSON objects with "properties" are skipped.
    ShardProgress journalProgress(const std::string &path);
} // namespace crplan::cli
