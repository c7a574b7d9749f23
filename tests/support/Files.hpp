#pragma once
// A scratch directory for one test, removed with everything in it when the object goes away.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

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
} // namespace crplan::test
