#include "crplan/io/OutputFile.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/Interruption.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/io/detail/DescriptorBuffer.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <ostream>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace crplan::io
{
    namespace
    {
        namespace fs = std::filesystem;

        std::string reason(int error) { return std::strerror(error != 0 ? error : EIO); }

        /// A hidden name beside `destination` that keeps its extension (tools derive names from
        /// it), created exclusively with the mode a new file gets (0666 less the umask) and
        /// registered for removal on a signal.
        int createTemporary(const fs::path &destination, fs::path &temporary, const std::string &name,
                            std::unique_ptr<CleanupOnSignal> &cleanup)
        {
            static constexpr char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
            std::random_device device;
            std::uniform_int_distribution<std::size_t> pick(0, sizeof letters - 2);
            for (int attempt = 0; attempt < 100; ++attempt)
            {
                std::string unique(8, 'x');
                for (char &c : unique)
                    c = letters[pick(device)];
                temporary = destination.parent_path() /
                            ("." + destination.filename().string() + ".crplan-" + unique + destination.extension().string());
                const HeldInterruptions held;
                const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
                if (fd >= 0)
                {
                    cleanup = std::make_unique<CleanupOnSignal>(CleanupOnSignal::Kind::File, temporary);
                    return fd;
                }
                if (errno != EEXIST)
                    throw InputError(name + ": cannot create a file in " + destination.parent_path().string() + " (" +
                                     reason(errno) + ")");
            }
            throw InputError(name + ": cannot find a free temporary name in " + destination.parent_path().string());
        }

        /// The rename survives a crash only once the folder is synced; a folder that cannot be
        /// synced (some file systems) still holds a complete file.
        void syncFolder(const fs::path &folder)
        {
            const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            if (fd >= 0)
            {
                ::fsync(fd);
                ::close(fd);
            }
        }
    } // namespace

    struct OutputFile::State
    {
        fs::path target;
        std::string name;
        fs::path destination;
        fs::path temporary;
        int fd{-1};
        detail::DescriptorBuffer buffer{-1};
        std::ostream stream{&buffer};
        bool finished{false};
        bool committed{false};
        std::unique_ptr<CleanupOnSignal> cleanup; ///< the temporary's

        [[noreturn]] void fail(const std::string &what, int error) const
        {
            throw InputError(name + ": cannot " + what + " (" + reason(error) + ")");
        }

        void closeDescriptor()
        {
            if (fd >= 0)
                ::close(fd);
            fd = -1;
            buffer.setDescriptor(-1);
        }

        ~State()
        {
            closeDescriptor();
            if (!committed && !temporary.empty())
                ::unlink(temporary.c_str());
        }
    };

    OutputFile::OutputFile(const std::filesystem::path &target, const std::string &option)
        : state_(std::make_unique<State>())
    {
        State &s = *state_;
        s.target = target;
        s.name = describeOutput(target, option);
        s.destination = checkOutputTarget(target, option);
        s.fd = createTemporary(s.destination, s.temporary, s.name, s.cleanup);
        s.buffer.setDescriptor(s.fd);
        // A replaced file keeps its permissions.
        struct stat existing{};
        if (::stat(s.destination.c_str(), &existing) == 0)
            ::fchmod(s.fd, existing.st_mode & 07777);
    }

    OutputFile::~OutputFile() = default;

    const std::filesystem::path &OutputFile::target() const { return state_->target; }

    const std::filesystem::path &OutputFile::temporary() const { return state_->temporary; }

    std::ostream &OutputFile::stream() { return state_->stream; }

    void OutputFile::write(std::string_view bytes)
    {
        State &s = *state_;
        if (!s.stream.write(bytes.data(), std::streamsize(bytes.size())))
            s.fail("write", s.buffer.error());
    }

    void OutputFile::adopt(const std::filesystem::path &written)
    {
        State &s = *state_;
        s.closeDescriptor();
        if (::rename(written.c_str(), s.temporary.c_str()) != 0)
            s.fail("take " + written.string(), errno);
        // Read-only is enough for the sync in finish().
        s.fd = ::open(s.temporary.c_str(), O_RDONLY | O_CLOEXEC);
        if (s.fd < 0)
            s.fail("open " + s.temporary.string(), errno);
    }

    void OutputFile::finish()
    {
        State &s = *state_;
        if (s.finished)
            return;
        s.stream.flush();
        if (s.buffer.error() != 0 || !s.stream)
            s.fail("write", s.buffer.error());
        if (::fsync(s.fd) != 0)
            s.fail("write", errno);
        const int fd = s.fd;
        s.fd = -1;
        s.buffer.setDescriptor(-1);
        if (::close(fd) != 0)
            s.fail("write", errno);
        s.finished = true;
    }

    void OutputFile::commit()
    {
        finish();
        State &s = *state_;
        if (s.committed)
            return;
        {
            const HeldInterruptions held; // renamed and no longer a temporary in one step
            if (::rename(s.temporary.c_str(), s.destination.c_str()) != 0)
                s.fail("replace " + s.destination.string(), errno);
            s.committed = true;
            s.cleanup.reset();
        }
        syncFolder(s.destination.parent_path());
    }

    void writeWholeFile(const std::filesystem::path &target, std::string_view bytes, const std::string &option)
    {
        OutputFile file(target, option);
        file.write(bytes);
        file.commit();
    }
} // namespace crplan::io
