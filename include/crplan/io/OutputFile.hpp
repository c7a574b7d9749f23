#pragma once
// One output file written whole or not at all: the bytes go to a temporary file with a hidden,
// unique name in the target's folder, which commit() flushes, syncs and renames over the target;
// without commit() the temporary is removed. Concurrent writers of one target never mix (each
// has its own temporary; the last rename wins), and a reader never sees half a file.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

namespace crplan::io
{
    class OutputFile
    {
    public:
        /// Checks the target (checkOutputTarget) and creates the temporary; InputError naming
        /// `option` and `target` when the target cannot be written.
        explicit OutputFile(const std::filesystem::path &target, const std::string &option = "");
        ~OutputFile();
        OutputFile(const OutputFile &) = delete;
        OutputFile &operator=(const OutputFile &) = delete;

        /// The path as given (its extension picks formats).
        const std::filesystem::path &target() const;
        /// The temporary, for tools that write or read by file name.
        const std::filesystem::path &temporary() const;

        /// The temporary as a stream; a failed write shows in the stream's state and in finish().
        std::ostream &stream();
        /// Appends `bytes`; InputError naming the target and the system's reason when they cannot be written.
        void write(std::string_view bytes);
        /// Makes `written`, a complete file a tool wrote on the target's file system, the content
        /// (it is moved onto the temporary).
        void adopt(const std::filesystem::path &written);

        /// Flushes, checks and syncs the temporary and closes it (once); InputError naming the
        /// target and the system's reason (e.g. "No space left on device") if any write failed.
        void finish();
        /// finish(), then renames the temporary over the target.
        void commit();

    private:
        struct State;
        std::unique_ptr<State> state_;
    };

    /// An OutputFile with `bytes`, committed.
    void writeWholeFile(const std::filesystem::path &target, std::string_view bytes, const std::string &option = "");
} // namespace crplan::io
