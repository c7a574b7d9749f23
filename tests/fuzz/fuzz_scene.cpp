// Scene files (environments/README.md) as parseScene reads them; robots, meshes and maps named
// relative to the bundled environments/ (robot: robots/octarm6.yaml, file: maps/octarm6_pipe.bt).
#include "FuzzInput.hpp"

#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string environments = crplan::environmentsDir();
    crplan::fuzz::accepts([&] { crplan::parseScene(crplan::fuzz::text(data, size), "fuzz_scene.yaml", environments); });
    return 0;
}
