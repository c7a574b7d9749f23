#pragma once
// Where the bundled environments (robots, scenes, maps) live.
#include <string>

namespace crplan
{
    /// The bundled `environments/` directory: $CRPLAN_ENVIRONMENTS if set, else the source tree's
    /// copy when it exists, else the installed copy under <prefix>/share/crplan/environments.
    std::string environmentsDir();

    /// `environmentsDir() + "/" + relative`.
    std::string bundledFile(const std::string &relative);
}  // namespace crplan
