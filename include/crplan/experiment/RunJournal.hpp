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
    class RunJournal
    {
    public:
        enum class Mode
        {
            Create, ///< a new journal (and its folder); InputError when `path` exists
            Resume  ///< continue the journal at `path`, or create it when there is none
        };

        /// Opens the journal at `path` for the benchmark `identity` (any text; a resumed journal must
        /// have been created for the same one, else InputError). A last line cut short by a kill
        /// mid-write is dropped from the file.
        RunJournal(std::string path, const std::string &identity, Mode mode);
        ~RunJournal();
        RunJournal(const RunJournal &) = delete;
        RunJournal &operator=(const RunJournal &) = delete;

        const std::string &path() const { return path_; }
        /// When the journal was created (the benchmark's start, also when resumed).
        std::chrono::system_clock::time_point started() const { return started_; }
        /// The runs recorded so far, in the order they finished.
        const std::vector<RunRecord> &records() const { return records_; }

        /// Adds `record` to the file and to records(); returns once it is on disk.
        void append(const RunRecord &record);

    private:
        std::string path_;
        int fd_{-1};
        std::chrono::system_clock::time_point started_;
        std::vector<RunRecord> records_;
    };

    /// The records and start of the journal at `path` for `identity`, read without writing (merging
    /// shards); InputError naming the path when it is missing, another benchmark's or malformed.
    struct JournalContents
    {
        std::chrono::system_clock::time_point started;
        std::vector<RunRecord> records;
    };
    JournalContents readJournal(const std::string &path, const std::string &identity);
} // namespace crplan
