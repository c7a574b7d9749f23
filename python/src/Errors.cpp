// crplan's exceptions as Python ones: bad input (InputError, IkError) is the caller's ValueError
// with crplan's message (file, key, value); any other failure a RuntimeError.
#include "Bindings.hpp"

#include "crplan/core/Error.hpp"

#include <exception>
#include <new>

namespace crplan::python
{
    void bindErrors(py::module_ &)
    {
        py::register_exception_translator(
            [](std::exception_ptr error)
            {
                try
                {
                    if (error)
                        std::rethrow_exception(error);
                }
                catch (const InputError &e)
                {
                    PyErr_SetString(PyExc_ValueError, e.what());
                }
                catch (const IkError &e)
                {
                    PyErr_SetString(PyExc_ValueError, e.what());
                }
                // pybind11's own exceptions and bad_alloc keep their Python types (next translator).
                catch (const py::builtin_exception &)
                {
                    throw;
                }
                catch (const py::error_already_set &)
                {
                    throw;
                }
                catch (const std::bad_alloc &)
                {
                    throw;
                }
                catch (const std::exception &e)
                {
                    PyErr_SetString(PyExc_RuntimeError, e.what());
                }
            });
    }
} // namespace crplan::python
