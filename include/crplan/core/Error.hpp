#pragma once
// Error types. Bad input is reported with a message naming where it came from (file, key path,
// value); callers at the CLI boundary print it and exit non-zero.
#include <stdexcept>
#include <string>

namespace crplan
{
    /// Malformed, inconsistent or impossible input (robot files, scenes, command-line values).
    class InputError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Why a closed-form inverse kinematics solve has no unique answer (docs/kinematics.md §4, Ch. 3 I.C).
    enum class IkFailure
    {
        None,
        AtOrigin,         ///< end-point at the section's base: a full circle of any radius fits
        OnNegativeAxis,   ///< end-point on the section's -z axis: physically impossible
        NonFinite         ///< an input coordinate is NaN or infinite, or the point is so far away
                          ///< (~1e154 cm) that the arc's length overflows
    };

    const char *toString(IkFailure failure);

    /// Thrown by the throwing IK entry points; the non-throwing ones return IkFailure instead.
    class IkError : public std::runtime_error
    {
    public:
        IkError(IkFailure failure, std::size_t section);
        IkFailure failure() const { return failure_; }
        std::size_t section() const { return section_; }

    private:
        IkFailure failure_;
        std::size_t section_;
    };
}  // namespace crplan
