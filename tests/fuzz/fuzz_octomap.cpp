// OctoMap files for `type: octomap` obstacles, through the production loader: bytes that begin as
// a binary file are read as a .bt, the others as an .ot (the loader picks the encoding by extension).
#include "FuzzInput.hpp"

#include "crplan/scene/OctomapLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const crplan::fuzz::ScratchFile binary(".bt"), full(".ot");
    const bool isBinary = crplan::fuzz::text(data, size).rfind("# Octomap OcTree binary", 0) == 0;
    crplan::fuzz::accepts([&] { crplan::loadOctomap((isBinary ? binary : full).write(data, size)); });
    return 0;
}
