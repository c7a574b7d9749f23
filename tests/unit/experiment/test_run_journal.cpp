// The benchmark's run journal (RunJournal.hpp, RunRecord.hpp): records round-trip through their JSON
// lines, a journal reopened with Resume holds what was appended, a torn last line is dropped, and a
// journal of another benchmark, an existing one without Resume, or a malformed one are refused.
#include "Files.hpp"
#include "InputErrors.hpp"

#include "crplan/experiment/RunJournal.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace crplan;
using crplan::test::TempDir;

namespace
{
    RunRecord sampleRecord(unsigned run)
    {
        RunRecord r;
        r.planner = "RRT \"star\"\nlabel"; // quotes and a line break must not break the line format
        r.run = run;
        r.wallTime = 0.125 + run;
        r.properties = {{"time REAL", "0.1"}, {"status ENUM", "6"}, {"solved BOOLEAN", "1"}};
        r.plannerParameters = {{"range", "0.5"}};
        return r;
    }

    void expectSameRecord(const RunRecord &a, const RunRecord &b)
    {
        EXPECT_EQ(a.planner, b.planner);
        EXPECT_EQ(a.run, b.run);
        EXPECT_DOUBLE_EQ(a.wallTime, b.wallTime);
        EXPECT_EQ(a.properties, b.properties);
        EXPECT_EQ(a.plannerParameters, b.plannerParameters);
    }

    /// A journal of identity "id" holding sampleRecord(0), closed; its path.
    std::string journalOfOneRun(const TempDir &dir)
    {
        const std::string path = dir.file("b.journal");
        RunJournal journal(path, "id", RunJournal::Mode::Create);
        journal.append(sampleRecord(0));
        return path;
    }
} // namespace

TEST(RunRecord, RoundTripsThroughOneLine)
{
    const RunRecord record = sampleRecord(3);
    const std::string line = toJsonLine(record);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    expectSameRecord(parseRunRecord(line, "here"), record);
    EXPECT_EQ(record.status(), ompl::base::PlannerStatus::EXACT_SOLUTION);
    test::expectInputError([] { parseRunRecord("{\"planner\": 1}", "file:7"); }, {"file:7", "not a run record"});
    test::expectInputError([] { parseRunRecord("{\"plan", "file:8"); }, {"file:8"});
}

TEST(RunJournal, ResumeReadsBackWhatWasAppended)
{
    const TempDir dir;
    const std::string path = dir.file("b.journal");
    std::chrono::system_clock::time_point started;
    {
        RunJournal journal(path, "identity-1", RunJournal::Mode::Create);
        EXPECT_TRUE(journal.records().empty());
        journal.append(sampleRecord(0));
        journal.append(sampleRecord(1));
        started = journal.started();
    }
    RunJournal resumed(path, "identity-1", RunJournal::Mode::Resume);
    ASSERT_EQ(resumed.records().size(), 2u);
    expectSameRecord(resumed.records()[1], sampleRecord(1));
    EXPECT_EQ(resumed.started(), started);
    resumed.append(sampleRecord(2));
    EXPECT_EQ(readJournal(path, "identity-1").records.size(), 3u);
}

TEST(RunJournal, ATornLastLineIsDroppedOnResume)
{
    const TempDir dir;
    const std::string path = journalOfOneRun(dir);
    const std::string whole = test::readFile(path);
    const std::string second = toJsonLine(sampleRecord(1));
    dir.write("b.journal", whole + second.substr(0, second.size() / 2)); // killed mid-write
    RunJournal resumed(path, "id", RunJournal::Mode::Resume);
    EXPECT_EQ(resumed.records().size(), 1u);
    resumed.append(sampleRecord(1));
    EXPECT_EQ(test::readFile(path), whole + second + "\n");
}

TEST(RunJournal, RefusesAnExistingOneWithoutResumeAndAnotherBenchmarksOrAMalformedOne)
{
    const TempDir dir;
    const std::string path = journalOfOneRun(dir);
    const std::string before = test::readFile(path);
    test::expectInputError([&] { RunJournal(path, "id", RunJournal::Mode::Create); }, {path, "--resume"});
    test::expectInputError([&] { RunJournal(path, "other", RunJournal::Mode::Resume); }, {path, "another benchmark"});
    test::expectInputError([&] { readJournal(path, "other"); }, {path, "another benchmark"});
    EXPECT_EQ(test::readFile(path), before); // refused journals are left as they were

    const std::string bad = dir.write("bad.journal", "not json\n");
    test::expectInputError([&] { RunJournal(bad, "id", RunJournal::Mode::Resume); }, {bad + ":1", "not a crplan run journal"});
    const std::string badRecord = dir.write("bad2.journal", before + "{\"run\": 1}\n");
    test::expectInputError([&] { readJournal(badRecord, "id"); }, {badRecord + ":3", "not a run record"});
    test::expectInputError([&] { readJournal(dir.file("none.journal"), "id"); }, {"none.journal", "no such"});
}

TEST(RunJournal, ResumeWithoutAJournalStartsOne)
{
    const TempDir dir;
    RunJournal journal(dir.file("new.journal"), "id", RunJournal::Mode::Resume);
    EXPECT_TRUE(journal.records().empty());
    EXPECT_TRUE(std::filesystem::exists(dir.file("new.journal")));
}
