#include "crplan/experiment/RunJournal.hpp"

#include "crplan/core/Error.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace crplan
{
    namespace
    {
        using Json = nlohmann::ordered_json;
        using Clock = std::chrono::system_clock;

        constexpr const char *formatKey = "crplan_run_journal";

        std::string headerLine(const std::string &identity, Clock::time_point started)
        {
            const auto micros = std::chrono::duration_cast<std::chrono::microseconds>(started.time_since_epoch());
            return Json{{formatKey, 1}, {"identity", identity}, {"started_us", micros.count()}}.dump() + "\n";
        }

        std::string systemError(const std::string &path, const std::string &what)
        {
            return path + ": cannot " + what + " (" + std::strerror(errno) + ")";
        }

        /// Writes all of `text` at the end of the file and waits until it is on disk.
        void writeDurably(int fd, const std::string &text, const std::string &path)
        {
            std::size_t written = 0;
            while (written < text.size())
            {
                const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n < 0)
                    throw std::runtime_error(systemError(path, "write"));
                written += std::size_t(n);
            }
            if (::fsync(fd) != 0)
                throw std::runtime_error(systemError(path, "fsync"));
        }

        /// Makes the new file's name itself durable: fsync of the directory that holds it.
        void syncDirectoryOf(const std::string &path)
        {
            const std::string dir = std::filesystem::absolute(path).parent_path().string();
            const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
            if (fd < 0)
                return;
            ::fsync(fd);
            ::close(fd);
        }

        struct ParsedJournal
        {
            JournalContents contents;
            std::size_t completeBytes{0}; ///< the length of the file's complete lines
        };

        ParsedJournal parseJournal(const std::string &text, const std::string &path, const std::string &identity)
        {
            ParsedJournal parsed;
            std::size_t begin = 0, lineNumber = 0;
            for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1)
            {
                const std::string line = text.substr(begin, end - begin);
                const std::string where = path + ":" + std::to_string(++lineNumber);
                if (lineNumber > 1)
                    parsed.contents.records.push_back(parseRunRecord(line, where));
                else
                {
                    const Json header = Json::parse(line, nullptr, false);
                    if (!header.is_object() || !header.contains(formatKey))
                        throw InputError(where + ": not a crplan run journal");
                    if (header.value("identity", std::string()) != identity)
                        throw InputError(path + ": the runs of another benchmark (its file, shard or settings "
                                                "differ); remove it or choose another --out");
                    parsed.contents.started = Clock::time_point(
                        std::chrono::microseconds(header.value("started_us", std::int64_t(0))));
                }
                parsed.completeBytes = end + 1;
            }
            if (lineNumber == 0)
                throw InputError(path + ": empty, not a crplan run journal");
            return parsed;
        }

        std::string readWhole(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw InputError(path + ": cannot read the run journal");
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }
    } // namespace

    RunJournal::RunJournal(std::string path, const std::string &identity, Mode mode)
        : path_(std::move(path))
    {
        const bool exists = std::filesystem::exists(path_);
        if (exists && mode == Mode::Create)
            throw InputError(path_ + ": the runs of an earlier benchmark into this directory; pass --resume to "
                                     "continue it, or remove the file (or choose another --out) to start anew");
        if (exists)
        {
            ParsedJournal parsed = parseJournal(readWhole(path_), path_, identity);
            started_ = parsed.contents.started;
            records_ = std::move(parsed.contents.records);
            // Cut a torn last line before the first append; done by name so no descriptor leaks.
            if (::truncate(path_.c_str(), off_t(parsed.completeBytes)) != 0 ||
                (fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC)) < 0)
                throw InputError(systemError(path_, "open the run journal for appending"));
            return;
        }
        // The folder is made only now, once the caller has checked everything else.
        std::error_code error;
        const std::filesystem::path dir = std::filesystem::absolute(path_).parent_path();
        std::filesystem::create_directories(dir, error);
        if (error)
            throw InputError(dir.string() + ": cannot create the directory (" + error.message() + ")");
        fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd_ < 0)
            throw InputError(systemError(path_, "create the run journal"));
        started_ = std::chrono::time_point_cast<std::chrono::microseconds>(Clock::now()); // as the header keeps it
        writeDurably(fd_, headerLine(identity, started_), path_);
        syncDirectoryOf(path_);
    }

    RunJournal::~RunJournal()
    {
        if (fd_ >= 0)
            ::close(fd_);
    }

    void RunJournal::append(const RunRecord &record)
    {
        writeDurably(fd_, toJsonLine(record) + "\n", path_);
        records_.push_back(record);
    }

    JournalContents readJournal(const std::string &path, const std::string &identity)
    {
        if (!std::filesystem::exists(path))
            throw InputError(path + ": no such run journal");
        return parseJournal(readWhole(path), path, identity).contents;
    }
} // namespace crplan
