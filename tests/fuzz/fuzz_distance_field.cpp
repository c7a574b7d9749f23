// Distance-field files (the cache's entries, `crplan distance-field -o`) through the production
// reader, DistanceField::load on a scratch file, once for any source and once for the seeds' source
// key. An accepted field must hold as many values as its grid has cells and answer lookups
// anywhere, near it and far away, without a crash.
#include "FuzzInput.hpp"

#include "crplan/collision/DistanceField.hpp"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const crplan::fuzz::ScratchFile file(".field");
    const std::string &path = file.write(data, size);
    for (const std::uint64_t source : {std::uint64_t(0), std::uint64_t(0x5eed)})
    {
        crplan::DistanceField field;
        if (!crplan::fuzz::accepts([&] { field = crplan::DistanceField::load(path, source); }))
            continue;
        const Eigen::Vector3i n = field.cells();
        if (n.minCoeff() < 2 || field.cellCount() != std::size_t(n.x()) * std::size_t(n.y()) * std::size_t(n.z()))
            std::abort();
        const Eigen::AlignedBox3d box = field.bounds();
        const Eigen::Vector3d centre = box.center();
        const Eigen::Vector3d points[] = {box.min(), box.max(), centre, 3.0 * centre, {1e300, -1e300, 0.0}};
        for (const Eigen::Vector3d &p : points)
            static_cast<void>(field.distance(p));
    }
    return 0;
}
