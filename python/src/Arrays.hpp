#pragma once
// Configurations between NumPy and crplan: per section three numbers (s κ φ, or x y z), one
// configuration [n, 3] or a batch [N, n, 3]; results shaped like the input's leading dimensions.
#include "crplan/core/Kinematics.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace crplan::python
{
    namespace py = pybind11;

    /// A checked input: `count` configurations of `sections` rows of 3, as C-contiguous float64.
    class ConfigurationArray
    {
    public:
        /// Any array-like of real numbers (lists, integer or float arrays, strided or Fortran-order
        /// views), converted once (not at all when already C-contiguous float64). InputError naming
        /// `what` for anything else (ragged lists, strings, bool, complex, object) or a wrong shape.
        ConfigurationArray(const py::object &values, std::size_t sections, std::string what);

        std::size_t count() const { return count_; }
        std::size_t sections() const { return sections_; }
        bool single() const { return single_; } ///< given as [n, 3]
        const double *row(std::size_t configuration, std::size_t section) const
        {
            return data_ + 3 * (configuration * sections_ + section);
        }

        /// Configuration `index` as shapes; InputError naming it and the section for a
        /// non-finite value, s <= 0, κ < 0 or an overflowing s·κ (as path files). Call without the GIL.
        void readShape(std::size_t index, Shape &out) const;
        /// Configuration `index` as points; InputError for a non-finite coordinate.
        void readPoints(std::size_t index, Points &out) const;

        /// "what[i]" for a batch, "what" for one configuration.
        std::string name(std::size_t index) const;

        /// A new array of the input's leading shape ([N] or nothing) followed by `trailing`.
        template <class T>
        py::array_t<T> newArray(const std::vector<py::ssize_t> &trailing) const
        {
            return py::array_t<T>(shapeWith(trailing));
        }

        /// One number per configuration (from newArray<T>({})) as the result: the array for a batch,
        /// a Python scalar (bool, float) for one configuration, alike for every function.
        template <class T>
        py::object perConfiguration(const py::array_t<T> &values) const
        {
            if (single_)
                return py::cast(*values.data());
            return values;
        }

    private:
        std::vector<py::ssize_t> shapeWith(const std::vector<py::ssize_t> &trailing) const;

        py::array array_;
        std::string what_;
        const double *data_{nullptr};
        std::size_t count_{0};
        std::size_t sections_{0};
        bool single_{false};
    };

    /// Calls f(i, shape) for every configuration of `in`, in order, without the GIL.
    template <class PerConfiguration>
    void forEachShape(const ConfigurationArray &in, PerConfiguration f)
    {
        py::gil_scoped_release release;
        Shape shape;
        for (std::size_t i = 0; i < in.count(); ++i)
        {
            in.readShape(i, shape);
            f(i, shape);
        }
    }

    /// Every configuration of `in` as shapes (a path's states), read without the GIL.
    inline std::vector<Shape> shapesOf(const ConfigurationArray &in)
    {
        std::vector<Shape> shapes(in.count());
        forEachShape(in, [&](std::size_t i, const Shape &shape) { shapes[i] = shape; });
        return shapes;
    }

    /// Calls f(i, points) for every configuration of `in`, in order, without the GIL.
    template <class PerConfiguration>
    void forEachPoints(const ConfigurationArray &in, PerConfiguration f)
    {
        py::gil_scoped_release release;
        Points points;
        for (std::size_t i = 0; i < in.count(); ++i)
        {
            in.readPoints(i, points);
            f(i, points);
        }
    }

    /// Forward kinematics of `shape`, configuration `index` of `in`, into `out` (robot.size() points);
    /// InputError naming it and the section whose end-point is not finite (the coordinates overflow).
    void finiteEndpoints(const ConfigurationArray &in, std::size_t index, const Robot &robot, const Shape &shape,
                         Eigen::Vector3d *out);

    /// `configurations` as a float64 array [M, n, 3] of s κ φ rows.
    py::array_t<double> shapesArray(const std::vector<Shape> &configurations, std::size_t sections);
    /// `configurations` as a float64 array [M, n, 3] of x y z rows.
    py::array_t<double> pointsArray(const std::vector<Points> &configurations, std::size_t sections);
} // namespace crplan::python
