#include "crplan/experiment/RunJournal.hpp"

#include "crplan/core/Error.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <limits>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>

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

        std::string systemError(const std::string &path, const std::string &what, int error = errno)
        {
            return path + ": cannot " + what + " (" + std::strerror(error != 0 ? error : EIO) + ")";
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
                    throw InputError(systemError(path, "write the run journal"));
                written += std::size_t(n);
            }
            if (::fsync(fd) != 0)
                throw InputError(systemError(path, "write the run journal"));
        }

        /// Makes the new file's name itself durable: fsync of the directory that holds it.
        void syncDirectoryOf(const std::string &path)
        {
            const std::string dir = std::filesystem::absolute(path).parent_path().string();
            const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            if (fd < 0)
                return;
            ::fsync(fd);
            ::close(fd);
        }

        /// Opens an existing journal; InputError unless it is a regular file (a FIFO would hang
        /// the read, a device never end it).
        int openExisting(const std::string &path, int flags)
        {
            const int fd = ::open(path.c_str(), flags | O_NONBLOCK | O_CLOEXEC);
            if (fd < 0)
                throw InputError(systemError(path, "open the run journal"));
            struct stat status{};
            if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode))
            {
                ::close(fd);
                throw InputError(path + ": not a regular file (a run journal is one)");
            }
            return fd;
        }

        std::string readAll(int fd, const std::string &path)
        {
            std::string text;
            char buffer[65536];
            for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) != 0;)
            {
                if (n < 0 && errno == EINTR)
                    continue;
                if (n < 0)
                    throw InputError(systemError(path, "read the run journal"));
                text.append(buffer, std::size_t(n));
            }
            return text;
        }

        struct ParsedJournal
        {
            JournalContents contents;
            std::size_t completeBytes{0}; ///< the length of the file's complete lines
        };

        /// The header's start time; InputError naming the line's field when the header is not
        /// one this version wrote for `identity`.
        Clock::time_point checkHeader(const std::string &line, const std::string &where, const std::string &path,
                                      const std::string &identity)
        {
            const Json header = Json::parse(line, nullptr, false);
            if (!header.is_object() || !header.contains(formatKey))
                throw InputError(where + ": not a crplan run journal");
            if (header[formatKey] != 1)
                throw InputError(where + ": " + formatKey + " " + header[formatKey].dump() +
                                 " is not a journal version this crplan reads (1)");
            if (!header.contains("identity") || !header["identity"].is_string() ||
                header["identity"].get<std::string>() != identity)
                throw InputError(path + ": the runs of another benchmark (its file, shard or settings "
                                        "differ); remove it or choose another --out");
            const Json started = header.value("started_us", Json());
            // At most what Clock's time_point (64-bit nanoseconds) holds; a value past INT64_MAX
            // parses as unsigned.
            constexpr std::uint64_t latest = std::uint64_t(std::numeric_limits<std::int64_t>::max() / 1000);
            const bool isTime = started.is_number_unsigned()  ? started.get<std::uint64_t>() <= latest
                                : started.is_number_integer() ? started.get<std::int64_t>() >= 0 &&
                                                                    std::uint64_t(started.get<std::int64_t>()) <= latest
                                                              : false;
            if (!isTime)
                throw InputError(where + ": started_us " + started.dump() +
                                 " is not a time (microseconds since 1970, an integer)");
            return Clock::time_point(std::chrono::microseconds(started.get<std::int64_t>()));
        }

        /// Why `record` cannot be one of `plan`'s runs, or empty.
        std::string planProblem(const RunRecord &record, const JournalPlan &plan)
        {
            if (std::find(plan.planners.begin(), plan.planners.end(), record.planner) == plan.planners.end())
                return "planner " + Json(record.planner).dump() + " is not one of this benchmark's";
            if (record.run < plan.firstRun || record.run - plan.firstRun >= plan.runCount)
                return "run " + std::to_string(record.run) + " is not one of this benchmark's runs " +
                       std::to_string(plan.firstRun) + " … " + std::to_string(plan.firstRun + plan.runCount - 1);
            return {};
        }

        ParsedJournal parseJournal(const std::string &text, const std::string &path, const JournalPlan &plan)
        {
            ParsedJournal parsed;
            std::map<std::pair<std::string, unsigned>, std::size_t> lineOf; // (planner, run) → its line
            std::size_t begin = 0, lineNumber = 0;
            for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1)
            {
                const std::string line = text.substr(begin, end - begin);
                const std::string where = path + ":" + std::to_string(++lineNumber);
                if (lineNumber == 1)
                    parsed.contents.started = checkHeader(line, where, path, plan.identity);
                else
                {
                    RunRecord record = parseRunRecord(line, where);
                    if (const std::string problem = planProblem(record, plan); !problem.empty())
                        throw InputError(where + ": " + problem);
                    const auto [first, fresh] = lineOf.emplace(std::make_pair(record.planner, record.run), lineNumber);
                    if (!fresh)
                        throw InputError(where + ": run " + std::to_string(record.run) + " of " +
                                         Json(record.planner).dump() + " again (first on line " +
                                         std::to_string(first->second) + ")");
                    parsed.contents.records.push_back(std::move(record));
                }
                parsed.completeBytes = end + 1;
            }
            if (lineNumber == 0)
                throw InputError(path + ": empty, not a crplan run journal");
            return parsed;
        }
    } // namespace

    RunJournal::RunJournal(std::string path, JournalPlan plan, Mode mode)
        : path_(std::move(path))
        , plan_(std::move(plan))
    {
        std::error_code unknown; // an unreadable name is found missing here and refused by open()
        const bool exists =
            std::filesystem::symlink_status(path_, unknown).type() != std::filesystem::file_type::not_found;
        if (exists && mode == Mode::Create)
            throw InputError(path_ + ": the runs of an earlier benchmark into this directory; pass --resume to "
                                     "continue it, or remove the file (or choose another --out) to start anew");
        if (exists)
        {
            fd_ = openExisting(path_, O_RDWR | O_APPEND);
            try
            {
                ParsedJournal parsed = parseJournal(readAll(fd_, path_), path_, plan_);
                started_ = parsed.contents.started;
                records_ = std::move(parsed.contents.records);
                // Cut a torn last line before the first append.
                if (::ftruncate(fd_, off_t(parsed.completeBytes)) != 0)
                    throw InputError(systemError(path_, "cut the torn last line of the run journal"));
            }
            catch (...)
            {
                ::close(fd_);
                throw;
            }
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
        try
        {
            writeDurably(fd_, headerLine(plan_.identity, started_), path_);
        }
        catch (const InputError &)
        {
            // A journal without its header is no journal: --resume would refuse it.
            ::close(fd_);
            ::unlink(path_.c_str());
            throw;
        }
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

    JournalContents readJournal(const std::string &path, const JournalPlan &plan)
    {
        std::error_code unknown;
        if (std::filesystem::symlink_status(path, unknown).type() == std::filesystem::file_type::not_found)
            throw InputError(path + ": no such run journal");
        const int fd = openExisting(path, O_RDONLY);
        try
        {
            JournalContents contents = parseJournal(readAll(fd, path), path, plan).contents;
            ::close(fd);
            return contents;
        }
        catch (...)
        {
            ::close(fd);
            throw;
        }
    }
} // namespace crplan
