#pragma once
// The append-only file in which a benchmark keeps its finished runs (benchmarks/README.md, "Crashes,
// hangs and resuming"): a header line naming the benchmark, then one RunRecord per line. Each line
// is on disk (written in one call and fsync'd) before append() returns, so whatever stops the
// benchmark — Ctrl-C, SIGKILL, a node that dies — the runs it reported are kept.
#include "crplan/experiment/RunRecord.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace crplan
{
    /// What a journal is for: the benchmark's identity (any text, kept in the header) and the runs
    /// its records may be, runs [firstRun, firstRun + runCount) of each planner label, each once.
    struct JournalPlan
    {
        std::string identity;
        std::vector<std::string> planners;
        unsigned firstRun{0}, runCount{0};
    };

    class RunJournal
    {
    public:
        enum class Mode
        {
            Create, ///< a new journal (and its folder); InputError when `path` exists
            Resume  ///< continue the journal at `path`, or create it when there is none
        };

        /// Opens the journal at `path` for `plan` (a resumed journal must have been created for the
        /// same identity, else InputError). Every line read back is checked: the header's fields,
        /// each record's (RunRecord.hpp) and that it is one of the plan's runs, not seen before;
        /// InputError naming the line otherwise. A FIFO, device or folder is refused. A last line
        /// cut short by a kill mid-write is dropped from the file. A new journal that cannot be
        /// written whole (a full disk) is removed again.
        RunJournal(std::string path, JournalPlan plan, Mode mode);
        ~RunJournal();
        RunJournal(const RunJournal &) = delete;
        RunJournal &operator=(const RunJournal &) = delete;

        const std::string &path() const { return path_; }
        /// When the journal was created (the benchmark's start, also when resumed).
        std::chrono::system_clock::time_point started() const { return started_; }
        /// The runs recorded so far, in the order they finished.
        const std::vector<RunRecord> &records() const { return records_; }

        /// Adds `record` to the file and to records(); returns once it is on disk. InputError naming
        /// the file and the system's reason when it cannot be written.
        void append(const RunRecord &record);

    private:
        std::string path_;
        JournalPlan plan_;
        int fd_{-1};
        std::chrono::system_clock::time_point started_;
        std::vector<RunRecord> records_;
    };

    /// The records and start of the journal at `path` for `plan`, read without writing (merging
    /// shards) and checked as RunJournal does; InputError naming the path (and line) when it is
    /// missing, another benchmark's or malformed.
    struct JournalContents
    {
        std::chrono::system_clock::time_point started;
        std::vector<RunRecord> records;
    };
    JournalContents readJournal(const std::string &path, const JournalPlan &plan);
} // namespace crplan
