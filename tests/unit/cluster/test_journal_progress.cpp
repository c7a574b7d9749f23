// A shard's progress from its journal (JournalProgress.hpp) while the shard still writes it: complete run
// lines count, crashed runs apart, a line being written not yet.
#include "Files.hpp"

#include "crplan/cluster/JournalProgress.hpp"
#include "crplan/experiment/RunRecord.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace crplan;
using crplan::test::TempDir;

TEST(JournalProgress, CountsCompleteRunLinesAndTheCrashedOnes)
{
    const TempDir dir;
    EXPECT_EQ(journalProgress(dir.file("none.journal")).done, 0u);
    std::string journal = "{\"crplan_run_journal\": 1, \"identity\": \"cheap\"}\n";
    for (const char *status : {"6", "7", "4"})
    {
        RunRecord record;
        record.planner = "RRT";
        record.properties = {{"status ENUM", status}, {"time REAL", "0.5"}, {"solved BOOLEAN", "0"}}; // as every run has
        journal += toJsonLine(record) + "\n";
    }
    journal += toJsonLine(RunRecord{}).substr(0, 20); // a line still being written
    const ShardProgress p = journalProgress(dir.write("cheap.shard1-of-2.journal", journal));
    EXPECT_EQ(p.done, 3u);
    EXPECT_EQ(p.crashes, 1u);
}
