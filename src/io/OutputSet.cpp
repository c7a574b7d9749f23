#include "crplan/io/OutputSet.hpp"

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

    void OutputSet::commit()
    {
        for (OutputFile &file : files_)
            file.finish();
        for (OutputFile &file : files_)
            file.commit();
    }
} // namespace crplan::io
