// The benchmark's run journal (RunJournal.hpp, RunRecord.hpp): records round-trip through their JSON
// lines, a journal reopened with Resume holds what was appended, a torn last line is dropped, and a
// journal of another benchmark, an existing one without Resume, or a malformed one are refused.
#include "Files.hpp"
#include "InputErrors.hpp"

#include "crplan/experiment/RunJournal.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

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

    /// The journal of benchmark `identity`: runs 0 … 9 of the sample's planner.
    JournalPlan plan(const std::string &identity) { return {identity, {sampleRecord(0).planner}, 0, 10}; }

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
        RunJournal journal(path, plan("id"), RunJournal::Mode::Create);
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
        RunJournal journal(path, plan("identity-1"), RunJournal::Mode::Create);
        EXPECT_TRUE(journal.records().empty());
        journal.append(sampleRecord(0));
        journal.append(sampleRecord(1));
        started = journal.started();
    }
    RunJournal resumed(path, plan("identity-1"), RunJournal::Mode::Resume);
    ASSERT_EQ(resumed.records().size(), 2u);
    expectSameRecord(resumed.records()[1], sampleRecord(1));
    EXPECT_EQ(resumed.started(), started);
    resumed.append(sampleRecord(2));
    EXPECT_EQ(readJournal(path, plan("identity-1")).records.size(), 3u);
}

TEST(RunJournal, ATornLastLineIsDroppedOnResume)
{
    const TempDir dir;
    const std::string path = journalOfOneRun(dir);
    const std::string whole = test::readFile(path);
    const std::string second = toJsonLine(sampleRecord(1));
    dir.write("b.journal", whole + second.substr(0, second.size() / 2)); // killed mid-write
    RunJournal resumed(path, plan("id"), RunJournal::Mode::Resume);
    EXPECT_EQ(resumed.records().size(), 1u);
    resumed.append(sampleRecord(1));
    EXPECT_EQ(test::readFile(path), whole + second + "\n");
}

TEST(RunJournal, RefusesAnExistingOneWithoutResumeAndAnotherBenchmarksOrAMalformedOne)
{
    const TempDir dir;
    const std::string path = journalOfOneRun(dir);
    const std::string before = test::readFile(path);
    test::expectInputError([&] { RunJournal(path, plan("id"), RunJournal::Mode::Create); }, {path, "--resume"});
    test::expectInputError([&] { RunJournal(path, plan("other"), RunJournal::Mode::Resume); }, {path, "another benchmark"});
    test::expectInputError([&] { readJournal(path, plan("other")); }, {path, "another benchmark"});
    EXPECT_EQ(test::readFile(path), before); // refused journals are left as they were

    const std::string bad = dir.write("bad.journal", "not json\n");
    test::expectInputError([&] { RunJournal(bad, plan("id"), RunJournal::Mode::Resume); }, {bad + ":1", "not a crplan run journal"});
    const std::string badRecord = dir.write("bad2.journal", before + "{\"run\": 1}\n");
    test::expectInputError([&] { readJournal(badRecord, plan("id")); }, {badRecord + ":3", "not a run record"});
    test::expectInputError([&] { readJournal(dir.file("none.journal"), plan("id")); }, {"none.journal", "no such"});
}

TEST(RunJournal, ResumeWithoutAJournalStartsOne)
{
    const TempDir dir;
    RunJournal journal(dir.file("new.journal"), plan("id"), RunJournal::Mode::Resume);
    EXPECT_TRUE(journal.records().empty());
    EXPECT_TRUE(std::filesystem::exists(dir.file("new.journal")));
}

// Every line read back is checked against the header before it counts (issue #26, rows 12 and 14):
// a record repeated or outside the benchmark's runs, a field of the wrong type or one that would
// break OMPL's log, and a header with a malformed field are refused naming the line and the field;
// a FIFO is refused instead of blocking the read.
TEST(RunJournal, EveryLineIsCheckedAgainstTheHeader)
{
    const TempDir dir;
    const std::string whole = test::readFile(journalOfOneRun(dir));
    const std::string header = whole.substr(0, whole.find('\n') + 1);
    const std::string first = toJsonLine(sampleRecord(0)) + "\n";
    const auto journalWith = [&](const std::string &name, const std::string &lines)
    { return dir.write(name, header + lines); };
    // A record line of sampleRecord(run) with `field` (a JSON key) set to `json`.
    const auto recordWith = [](unsigned run, const std::string &field, const nlohmann::json &json)
    {
        nlohmann::json line = nlohmann::json::parse(toJsonLine(sampleRecord(run)));
        line[field] = json;
        return line.dump() + "\n";
    };
    const auto propertiesWith = [](unsigned run, const std::string &key, const std::string &value)
    {
        RunRecord r = sampleRecord(run);
        if (value.empty())
            r.properties.erase(key);
        else
            r.properties[key] = value;
        return toJsonLine(r) + "\n";
    };

    const struct
    {
        std::string name, lines;
        std::vector<std::string> message;
    } bad[] = {
        {"twice", first + toJsonLine(sampleRecord(1)) + "\n" + first, {":4", "run 0", "again (first on line 2)"}},
        {"beyond", first + toJsonLine(sampleRecord(10)) + "\n", {":3", "run 10", "runs 0 … 9"}},
        {"negative", recordWith(0, "run", -1), {":2", "run -1", "not a run index"}},
        {"huge", recordWith(0, "run", std::uint64_t(1) << 40), {":2", "1099511627776", "not a run index"}},
        {"fraction", recordWith(0, "run", 1.5), {":2", "run 1.5"}},
        {"planner", recordWith(0, "planner", "PRM"), {":2", "planner \"PRM\" is not one of"}},
        {"wall", recordWith(0, "wall_time", -2.0), {":2", "wall_time"}},
        {"no time", propertiesWith(0, "time REAL", ""), {":2", "time REAL", "missing"}},
        {"time", propertiesWith(0, "time REAL", "soon"), {":2", "time REAL", "soon"}},
        {"semicolon", propertiesWith(0, "memory REAL", "1; 2"), {":2", "memory REAL", "';'"}},
        {"newline", propertiesWith(0, "memory REAL", "1\n2"), {":2", "memory REAL", "line break"}},
        {"integer", propertiesWith(0, "graph states INTEGER", "12.5"), {":2", "graph states INTEGER", "integer"}},
        {"boolean", propertiesWith(0, "solved BOOLEAN", "yes"), {":2", "solved BOOLEAN", "0 or 1"}},
        {"status", propertiesWith(0, "status ENUM", "99"), {":2", "status ENUM", "planner statuses"}},
        {"type", propertiesWith(0, "memory BLOB", "1"), {":2", "memory BLOB", "TYPE one of"}},
        {"column", propertiesWith(0, "a); DROP TABLE runs; -- REAL", "1"), {":2", "DROP TABLE"}},
    };
    for (const auto &c : bad)
    {
        SCOPED_TRACE(c.name);
        const std::string path = journalWith(c.name + ".journal", c.lines);
        std::vector<std::string> parts = c.message;
        const auto expect = [&](const std::function<void()> &read)
        {
            try
            {
                read();
                ADD_FAILURE() << "accepted";
            }
            catch (const InputError &e)
            {
                for (const std::string &part : parts)
                    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            }
        };
        expect([&] { readJournal(path, plan("id")); });
        expect([&] { RunJournal(path, plan("id"), RunJournal::Mode::Resume); });
    }

    // The header's own fields.
    nlohmann::json h = nlohmann::json::parse(header);
    h["started_us"] = "yesterday";
    const std::string yesterday = dir.write("yesterday.journal", h.dump() + "\n" + first);
    test::expectInputError([&] { readJournal(yesterday, plan("id")); }, {yesterday + ":1", "started_us \"yesterday\""});
    // Past what the clock's 64-bit nanoseconds hold (signed overflow, found by fuzz_run_journal).
    h = nlohmann::json::parse(header);
    h["started_us"] = std::uint64_t(176653534400000000);
    const std::string far = dir.write("far.journal", h.dump() + "\n" + first);
    test::expectInputError([&] { readJournal(far, plan("id")); }, {far + ":1", "started_us 176653534400000000"});
    h = nlohmann::json::parse(header);
    h["crplan_run_journal"] = 2;
    const std::string later = dir.write("later.journal", h.dump() + "\n");
    test::expectInputError([&] { readJournal(later, plan("id")); }, {later + ":1", "crplan_run_journal 2"});

    // A FIFO would block the read (nobody writes it).
    const std::string fifo = dir.file("fifo.journal");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    test::expectInputError([&] { readJournal(fifo, plan("id")); }, {fifo, "not a regular file"});
    test::expectInputError([&] { RunJournal(fifo, plan("id"), RunJournal::Mode::Resume); }, {fifo, "not a regular file"});

    // What was refused is left as it was, and a journal of valid records still reads back.
    EXPECT_EQ(test::readFile(dir.file("twice.journal")), header + first + toJsonLine(sampleRecord(1)) + "\n" + first);
    EXPECT_EQ(readJournal(journalWith("good.journal", first + toJsonLine(sampleRecord(9)) + "\n"), plan("id")).records.size(), 2u);
}
