#pragma once
// File names from Python: a str or any os.PathLike (pathlib.Path), as NumPy's file functions take
// them. The system's calls would read a name only up to a NUL and an empty one is no file, so both
// are refused where the name enters (ValueError), for every function that takes a file.
#include <pybind11/pybind11.h>

#include <string>

namespace crplan::python
{
    struct FilePath
    {
        std::string value;
    };

    /// `path` as given, checked: InputError for an empty name or one holding a NUL character.
    FilePath checkedFilePath(std::string path);
} // namespace crplan::python

namespace pybind11::detail
{
    template <>
    struct type_caster<crplan::python::FilePath>
    {
        PYBIND11_TYPE_CASTER(crplan::python::FilePath, const_name("os.PathLike"));

        /// os.fspath(src) as the file system's bytes; false (TypeError) for what is no path.
        bool load(handle src, bool)
        {
            object path = reinterpret_steal<object>(PyOS_FSPath(src.ptr()));
            if (!path)
            {
                PyErr_Clear();
                return false;
            }
            if (PyUnicode_Check(path.ptr()))
                path = reinterpret_steal<object>(PyUnicode_EncodeFSDefault(path.ptr()));
            if (!path)
                throw error_already_set();
            value = crplan::python::checkedFilePath(std::string(reinterpret_borrow<bytes>(path)));
            return true;
        }

        static handle cast(const crplan::python::FilePath &path, return_value_policy, handle)
        {
            return str(path.value).release();
        }
    };
} // namespace pybind11::detail
