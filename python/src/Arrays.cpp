#include "Arrays.hpp"

#include "crplan/core/Error.hpp"

#include <cmath>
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

        py::array asArray(const py::object &values, const std::string &what)
        {
            if (py::isinstance<py::array>(values))
                return py::reinterpret_borrow<py::array>(values);
            auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
            if (!converted)
                throw InputError(what + ": expected an array of numbers, got " +
                                 std::string(py::str(py::type::handle_of(values).attr("__name__"))));
            return std::move(converted);
        }
    } // namespace

    ConfigurationArray::ConfigurationArray(const py::object &values, std::size_t sections, std::string what)
      : array_(asArray(values, what))
      , what_(std::move(what))
      , sections_(sections)
    {
        if (!py::array_t<double>::check_(array_))
            throw InputError(what_ + ": expected dtype float64, got " + std::string(py::str(array_.dtype())) +
                             " (numpy.asarray(a, dtype=float) converts)");
        if (!(array_.flags() & py::array::c_style))
            throw InputError(what_ + ": the array must be C-contiguous (numpy.ascontiguousarray(a) copies it)");
        const auto ndim = array_.ndim();
        const bool rowsFit = ndim >= 2 && array_.shape(ndim - 1) == 3 &&
                             std::size_t(array_.shape(ndim - 2)) == sections;
        if ((ndim != 2 && ndim != 3) || !rowsFit)
            throw InputError(what_ + ": expected shape (N, " + std::to_string(sections) + ", 3) or (" +
                             std::to_string(sections) + ", 3), one row of 3 per section, got shape " +
                             shapeText(array_));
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
            if (r[1] < 0.0)
                throw InputError(name(index) + ", section " + std::to_string(i + 1) +
                                 ": kappa must be >= 0 (bend the other way with phi + pi)");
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
