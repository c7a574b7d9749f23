#pragma once
// Files of a test: a scratch directory, removed with everything in it when the object goes away;
// reading a file back; checking that a failed output left nothing behind.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace crplan::test
{
    class TempDir
    {
    public:
        TempDir()
        {
            std::string pattern = (std::filesystem::temp_directory_path() / "crplan-test-XXXXXX").string();
            if (!::mkdtemp(pattern.data()))
                throw std::runtime_error("cannot create a temporary directory from " + pattern);
            path_ = pattern;
        }
        ~TempDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        TempDir(const TempDir &) = delete;
        TempDir &operator=(const TempDir &) = delete;

        const std::filesystem::path &path() const { return path_; }

        /// Path of `name` inside the directory (the file need not exist).
        std::string file(const std::string &name) const { return (path_ / name).string(); }

        /// Writes `content` to `name` inside the directory and returns its path.
        std::string write(const std::string &name, const std::string &content) const
        {
            const std::string target = file(name);
            std::ofstream out(target, std::ios::binary);
            out << content;
            if (!out)
                throw std::runtime_error("cannot write " + target);
            return target;
        }

    private:
        std::filesystem::path path_;
    };

    /// The names of everything in `dir`, hidden files included, sorted.
    inline std::vector<std::string> entries(const std::filesystem::path &dir)
    {
        std::vector<std::string> names;
        for (const auto &entry : std::filesystem::directory_iterator(dir))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    /// Everything under `dir` at any depth (hidden files too) as paths relative to it, sorted;
    /// empty when `dir` is missing.
    inline std::vector<std::string> allEntries(const std::filesystem::path &dir)
    {
        std::vector<std::string> names;
        if (std::filesystem::exists(dir))
            for (const auto &entry : std::filesystem::recursive_directory_iterator(dir))
                names.push_back(entry.path().lexically_relative(dir).string());
        std::sort(names.begin(), names.end());
        return names;
    }

    /// Every byte of the file at `path` (empty if it cannot be read).
    inline std::string readFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /// The temporary files and scratch folders that crplan's outputs (crplan/io/OutputFile.hpp,
    /// ScratchDirectory.hpp) make in `folder` before renaming or removing them: hidden names with
    /// ".crplan-" in them.
    inline std::vector<std::string> temporaryFilesIn(const std::filesystem::path &folder)
    {
        std::vector<std::string> found;
        for (const auto &entry : std::filesystem::directory_iterator(folder))
        {
            const std::string name = entry.path().filename().string();
            if (name.front() == '.' && name.find(".crplan-") != std::string::npos)
                found.push_back(name);
        }
        return found;
    }

    /// True when neither `path` nor a temporary file of crplan's is in its folder.
    inline bool nothingAt(const std::string &path)
    {
        const std::filesystem::path folder = std::filesystem::path(path).parent_path();
        return !std::filesystem::exists(path) &&
               (!std::filesystem::is_directory(folder) || temporaryFilesIn(folder).empty());
    }
} // namespace crplan::test
