#include "crplan/io/OutputDirectory.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputTarget.hpp"

#include <algorithm>

namespace crplan::io
{
    namespace fs = std::filesystem;

    OutputDirectory::OutputDirectory(std::filesystem::path dir, std::string option)
        : dir_(std::move(dir)), option_(std::move(option))
    {
        const std::string name = describeOutput(dir_, option_);
        if (dir_.empty())
            throw InputError(name + ": expected a folder name");
        checkOutputFolder(dir_, name, true);
    }

    OutputDirectory::~OutputDirectory()
    {
        // Innermost first; a folder that is not empty (the user's files, or a journal kept for
        // --resume) stays, and so do the ones around it.
        for (auto folder = made_.rbegin(); folder != made_.rend(); ++folder)
        {
            std::error_code error;
            if (!fs::remove(*folder, error))
                return;
        }
    }

    void OutputDirectory::keep()
    {
        made_.clear();
        cleanup_.clear();
    }

    void OutputDirectory::create()
    {
        std::vector<fs::path> missing;
        for (fs::path at = fs::absolute(dir_).lexically_normal(); !fs::exists(at); at = at.parent_path())
        {
            missing.push_back(at);
            if (at == at.parent_path())
                break;
        }
        std::reverse(missing.begin(), missing.end());
        for (const fs::path &folder : missing)
        {
            std::error_code error;
            const HeldInterruptions held;
            if (fs::create_directory(folder, error))
            {
                made_.push_back(folder);
                cleanup_.push_back(std::make_unique<CleanupOnSignal>(CleanupOnSignal::Kind::EmptyFolder, folder));
            }
            else if (!fs::is_directory(folder)) // made meanwhile by someone else is fine
                throw InputError(describeOutput(dir_, option_) + ": cannot create the folder " + folder.string() +
                                 " (" + error.message() + ")");
        }
    }

    void makeOutputDirectory(const std::filesystem::path &dir, const std::string &option)
    {
        OutputDirectory out(dir, option);
        out.create();
        out.keep();
    }
} // namespace crplan::io
