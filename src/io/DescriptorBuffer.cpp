#include "crplan/io/detail/DescriptorBuffer.hpp"

#include <cerrno>
#include <unistd.h>

namespace crplan::io::detail
{
    DescriptorBuffer::DescriptorBuffer(int fd) : fd_(fd), buffer_(1 << 16)
    {
        setp(buffer_.data(), buffer_.data() + buffer_.size());
    }

    bool DescriptorBuffer::drain()
    {
        const char *next = pbase();
        while (error_ == 0 && next < pptr())
        {
            const ssize_t written = ::write(fd_, next, std::size_t(pptr() - next));
            if (written >= 0)
                next += written;
            else if (errno != EINTR)
                error_ = fd_ < 0 ? EBADF : errno;
        }
        setp(buffer_.data(), buffer_.data() + buffer_.size());
        return error_ == 0;
    }

    DescriptorBuffer::int_type DescriptorBuffer::overflow(int_type c)
    {
        if (!drain())
            return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof()))
        {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }

    int DescriptorBuffer::sync() { return drain() ? 0 : -1; }
} // namespace crplan::io::detail
