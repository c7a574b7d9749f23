#include "crplan/io/OutputSet.hpp"

#include "crplan/io/Interruption.hpp"
#include "crplan/io/StandardOutput.hpp"

namespace crplan::io
{
    OutputFile &OutputSet::add(const std::filesystem::path &target, const std::string &option)
    {
        return files_.emplace_back(target, option);
    }

    void OutputSet::addBytes(const std::filesystem::path &target, std::string_view bytes, const std::string &option)
    {
        add(target, option).write(bytes);
    }

    void OutputSet::commit(std::string_view report)
    {
        for (OutputFile &file : files_)
            file.finish();
        writeStandardOutput(report);
        const UninterruptedStep whole; // a signal now waits until every file is renamed
        for (OutputFile &file : files_)
            file.commit();
    }
} // namespace crplan::io
