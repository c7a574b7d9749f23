#pragma once
// The output files of one command, committed together at its end: every file is finished (written
// and synced) and the command's report is on standard output before the first is renamed, so a
// failure in any of them, or of standard output, leaves none of them new.
#include "crplan/io/OutputFile.hpp"

#include <deque>

namespace crplan::io
{
    class OutputSet
    {
    public:
        /// A new member (see OutputFile); it stays valid as long as the set.
        OutputFile &add(const std::filesystem::path &target, const std::string &option = "");
        /// Adds a member with `bytes`.
        void addBytes(const std::filesystem::path &target, std::string_view bytes, const std::string &option = "");
        /// Finishes every member, writes `report` to standard output (writeStandardOutput, which also
        /// fails when earlier output to it was lost), then renames every member over its target.
        void commit(std::string_view report = {});

    private:
        std::deque<OutputFile> files_;
    };
} // namespace crplan::io
