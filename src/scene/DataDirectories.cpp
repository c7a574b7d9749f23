#include "crplan/scene/DataDirectories.hpp"

#include <cstdlib>
#include <filesystem>

namespace crplan
{
    std::string environmentsDir()
    {
        if (const char *env = std::getenv("CRPLAN_ENVIRONMENTS"); env && *env)
            return env;
        const std::filesystem::path source = CRPLAN_SOURCE_ENVIRONMENTS;
        if (std::filesystem::is_directory(source))
            return source.string();
        return CRPLAN_INSTALLED_ENVIRONMENTS;
    }

    std::string bundledFile(const std::string &relative)
    {
        return (std::filesystem::path(environmentsDir()) / relative).string();
    }
}  // namespace crplan
