#pragma once
// A stream buffer over a file descriptor that keeps the system's reason for the first failed
// write (std::filebuf forgets it), so that "No space left on device" reaches the message.
#include <streambuf>
#include <vector>

namespace crplan::io::detail
{
    class DescriptorBuffer : public std::streambuf
    {
    public:
        explicit DescriptorBuffer(int fd);
        /// Writes go to `fd` from now on (-1: every write fails).
        void setDescriptor(int fd) { fd_ = fd; }
        /// errno of the first failed write; 0 while none failed.
        int error() const { return error_; }

    protected:
        int_type overflow(int_type c) override;
        int sync() override;

    private:
        /// Writes what is buffered; false (and error_ set) if the system refuses.
        bool drain();

        int fd_;
        int error_{0};
        std::vector<char> buffer_;
    };
} // namespace crplan::io::detail
