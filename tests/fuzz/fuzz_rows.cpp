// The rows of --skp and --xyz ("a b c; a b c; ..."), as fk, ik and check parse them.
#include "FuzzInput.hpp"

#include "CliSupport.hpp"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    crplan::fuzz::accepts(
        [&]
        {
            for (const Eigen::Vector3d &row : crplan::cli::parseRows(crplan::fuzz::text(data, size), "--skp"))
                if (!row.allFinite())
                    std::abort(); // parseRows promises finite numbers only
        });
    return 0;
}
