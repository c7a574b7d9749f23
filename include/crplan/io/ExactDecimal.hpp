#pragma once
// How crplan writes a double that a later command, or a user's script, reads back as a value (a
// configuration, a time, a measure): as the shortest decimal text that reads back as exactly the
// same double (docs/architecture.md "Outputs"), so a file says what was checked, to the last bit.
#include <string>

namespace crplan::io
{
    /// The shortest decimal text that strtod, std::from_chars or Python's float() read back as
    /// exactly `value` (sign of zero, subnormals and all): "0.1", "-0", "5e-324", "1.7976931348623157e+308";
    /// "inf", "-inf" and "nan" for the non-finite values. The same value always gives the same
    /// text, whatever the locale.
    std::string exactDecimal(double value);

    /// Appends exactDecimal(value) to `out`: the writers' form of it, for rows built cell by cell.
    void appendExactDecimal(std::string &out, double value);
} // namespace crplan::io
