#include "Arrays.hpp"

#include "crplan/core/Error.hpp"

#include <cmath>
#include <new>
#include <sstream>

namespace crplan::python
{
    namespace
    {
        std::string shapeText(const py::array &array)
        {
            std::ostringstream out;
            out << "(";
            for (py::ssize_t i = 0; i < array.ndim(); ++i)
                out << (i ? ", " : "") << array.shape(i);
            out << (array.ndim() == 1 ? ",)" : ")");
            return out.str();
        }

        std::string typeName(const py::handle &value)
        {
            return py::str(py::type::handle_of(value).attr("__name__"));
        }

        /// `values` as an array of real numbers, as numpy.asarray reads it; InputError for what is
        /// not one (ragged lists, strings, objects, complex numbers: no silent loss of a part).
        py::array realArray(const py::object &values, const std::string &what)
        {
            py::array array;
            if (py::isinstance<py::array>(values))
                array = py::reinterpret_borrow<py::array>(values);
            else
            {
                try
                {
                    array = py::module_::import("numpy").attr("asarray")(values);
                }
                catch (const py::error_already_set &)
                {
                    throw InputError(what + ": expected an array of numbers, got " + typeName(values));
                }
                if (array.dtype().kind() == 'U' || array.dtype().kind() == 'S')
                    throw InputError(what + ": expected an array of numbers, got " + typeName(values));
            }
            const char kind = array.dtype().kind();
            if (kind != 'f' && kind != 'i' && kind != 'u')
                throw InputError(what + ": expected an array of real numbers, got dtype " +
                                 std::string(py::str(array.dtype())));
            return array;
        }

        /// One conversion to C-contiguous float64, none for an array that already is one.
        py::array asFloat64(const py::array &array)
        {
            auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
            if (!converted) // NumPy could not allocate the copy
                throw std::bad_alloc();
            return std::move(converted);
        }
    } // namespace

    ConfigurationArray::ConfigurationArray(const py::object &values, std::size_t sections, std::string what)
      : what_(std::move(what))
      , sections_(sections)
    {
        // The shape is checked before the conversion, so that a wrong one costs no copy.
        const py::array given = realArray(values, what_);
        const auto ndim = given.ndim();
        const bool rowsFit = ndim >= 2 && given.shape(ndim - 1) == 3 &&
                             std::size_t(given.shape(ndim - 2)) == sections;
        if ((ndim != 2 && ndim != 3) || !rowsFit)
            throw InputError(what_ + ": expected shape (N, " + std::to_string(sections) + ", 3) or (" +
                             std::to_string(sections) + ", 3), one row of 3 per section, got shape " +
                             shapeText(given));
        array_ = asFloat64(given);
        single_ = ndim == 2;
        count_ = single_ ? 1 : std::size_t(array_.shape(0));
        data_ = static_cast<const double *>(array_.data());
    }

    std::string ConfigurationArray::name(std::size_t index) const
    {
        return single_ ? what_ : what_ + "[" + std::to_string(index) + "]";
    }

    void ConfigurationArray::readShape(std::size_t index, Shape &out) const
    {
        out.resize(sections_);
        for (std::size_t i = 0; i < sections_; ++i)
        {
            const double *r = row(index, i);
            if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || !std::isfinite(r[2]))
                throw InputError(name(index) + ", section " + std::to_string(i + 1) +
                                 ": s, kappa and phi must be finite numbers");
            if (!(r[0] > 0.0))
                throw InputError(name(index) + ", section " + std::to_string(i + 1) + ": s must be > 0");
            if (r[1] < 0.0)
                throw InputError(name(index) + ", section " + std::to_string(i + 1) +
                                 ": kappa must be >= 0 (bend the other way with phi + pi)");
            // Finite s and kappa can still bend by an overflowing angle s·kappa (1e308 each).
            if (!std::isfinite(r[0] * r[1]))
                throw InputError(name(index) + ", section " + std::to_string(i + 1) +
                                 ": s times kappa overflows (the bending angle is not finite)");
            out[i] = {r[0], r[1], r[2]};
        }
    }

    void ConfigurationArray::readPoints(std::size_t index, Points &out) const
    {
        out.resize(sections_);
        for (std::size_t i = 0; i < sections_; ++i)
        {
            const double *r = row(index, i);
            if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || !std::isfinite(r[2]))
                throw InputError(name(index) + ", section " + std::to_string(i + 1) +
                                 ": x, y and z must be finite numbers");
            out[i] = {r[0], r[1], r[2]};
        }
    }

    std::vector<py::ssize_t> ConfigurationArray::shapeWith(const std::vector<py::ssize_t> &trailing) const
    {
        std::vector<py::ssize_t> shape;
        if (!single_)
            shape.push_back(py::ssize_t(count_));
        shape.insert(shape.end(), trailing.begin(), trailing.end());
        return shape;
    }

    void finiteEndpoints(const ConfigurationArray &in, std::size_t index, const Robot &robot, const Shape &shape,
                         Eigen::Vector3d *out)
    {
        forwardKinematics(robot, shape.data(), out);
        for (std::size_t k = 0; k < robot.size(); ++k)
            if (!out[k].allFinite())
                throw InputError(in.name(index) + ", section " + std::to_string(k + 1) +
                                 ": the section's end-point is not finite (the coordinates overflow)");
    }

    py::array_t<double> shapesArray(const std::vector<Shape> &configurations, std::size_t sections)
    {
        py::array_t<double> out({py::ssize_t(configurations.size()), py::ssize_t(sections), py::ssize_t(3)});
        double *p = out.mutable_data();
        for (const Shape &shape : configurations)
            for (const SectionShape &s : shape)
            {
                *p++ = s.s;
                *p++ = s.kappa;
                *p++ = s.phi;
            }
        return out;
    }

    py::array_t<double> pointsArray(const std::vector<Points> &configurations, std::size_t sections)
    {
        py::array_t<double> out({py::ssize_t(configurations.size()), py::ssize_t(sections), py::ssize_t(3)});
        double *p = out.mutable_data();
        for (const Points &points : configurations)
            for (const Eigen::Vector3d &x : points)
            {
                *p++ = x.x();
                *p++ = x.y();
                *p++ = x.z();
            }
        return out;
    }
} // namespace crplan::python
