// Mesh files for `type: mesh` obstacles (STL, ASCII or binary), through the production loader and
// Assimp's file reader.
#include "FuzzInput.hpp"

#include "crplan/scene/detail/MeshLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const crplan::fuzz::ScratchFile file(".stl");
    crplan::fuzz::accepts([&] { crplan::detail::loadMesh(file.write(data, size)); });
    return 0;
}
