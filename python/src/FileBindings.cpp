// Files the package writes from Python (a viewer page, a benchmark log), through the library's
// output layer (crplan/io/OutputFile.hpp), so that they are written whole or not at all as the
// CLI's are.
#include "Bindings.hpp"
#include "FilePath.hpp"

#include "crplan/io/OutputFile.hpp"

#include <string>

namespace crplan::python
{
    void bindFiles(py::module_ &m)
    {
        m.def(
            "_write_file",
            [](const FilePath &path, const std::string &text)
            {
                py::gil_scoped_release release;
                io::writeWholeFile(path.value, text);
            },
            py::arg("path"), py::arg("text"),
            "Writes `text` to `path` whole or not at all; ValueError naming the path when it cannot be "
            "written (a folder, a device, a full disk).");
    }
} // namespace crplan::python
