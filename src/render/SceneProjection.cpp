#include "crplan/render/SceneProjection.hpp"

#include "crplan/core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    namespace
    {
        /// Right and up directions of each view's picture plane.
        std::pair<Eigen::Vector3d, Eigen::Vector3d> viewAxes(View view)
        {
            switch (view)
            {
            case View::YZ:
                return {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
            case View::XZ:
                return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
            case View::XY:
                return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
            case View::Iso:
                break;
            }
            // Viewer at +(1, 1, 1): right ⟂ the view direction in the horizontal plane, up completes it.
            const Eigen::Vector3d right = Eigen::Vector3d(-1, 1, 0).normalized();
            const Eigen::Vector3d up = Eigen::Vector3d(-1, -1, 2).normalized();
            return {right, up};
        }

        /// Plane ranges covering the projected box, widened along one axis to the plot's aspect.
        drawing::PlotArea fittedArea(const Eigen::Vector3d &right, const Eigen::Vector3d &up,
                                     const Eigen::AlignedBox3d &world, const drawing::Rect &plot)
        {
            drawing::Range u{INFINITY, -INFINITY}, v{INFINITY, -INFINITY};
            for (int i = 0; i < 8; ++i)
            {
                const Eigen::Vector3d corner = world.corner(Eigen::AlignedBox3d::CornerType(i));
                u = {std::min(u.min, right.dot(corner)), std::max(u.max, right.dot(corner))};
                v = {std::min(v.min, up.dot(corner)), std::max(v.max, up.dot(corner))};
            }
            const double scale = std::min(plot.width / std::max(u.max - u.min, 1e-9),
                                          plot.height / std::max(v.max - v.min, 1e-9));
            const double uMid = 0.5 * (u.min + u.max), vMid = 0.5 * (v.min + v.max);
            const double uHalf = 0.5 * plot.width / scale, vHalf = 0.5 * plot.height / scale;
            return drawing::PlotArea(plot, {uMid - uHalf, uMid + uHalf}, {vMid - vHalf, vMid + vHalf});
        }
    } // namespace

    View parseView(const std::string &name)
    {
        for (View v : {View::YZ, View::XZ, View::XY, View::Iso})
            if (name == toString(v))
                return v;
        throw InputError("view '" + name + "': expected yz, xz, xy or iso");
    }

    const char *toString(View view)
    {
        switch (view)
        {
        case View::YZ:
            return "yz";
        case View::XZ:
            return "xz";
        case View::XY:
            return "xy";
        case View::Iso:
            return "iso";
        }
        return "unknown";
    }

    SceneProjection::SceneProjection(View view, const Eigen::AlignedBox3d &world, const drawing::Rect &plot)
        : view_(view), right_(viewAxes(view).first), up_(viewAxes(view).second),
          area_(fittedArea(right_, up_, world, plot))
    {
        if (world.isEmpty() || !world.min().allFinite() || !world.max().allFinite())
            throw InputError("scene picture: the region to show is empty or unbounded");
    }

    Eigen::Vector2d SceneProjection::toPixel(const Eigen::Vector3d &world) const
    {
        const Eigen::Vector2d q = toPlane(world);
        return area_.toPixel(q.x(), q.y());
    }
} // namespace crplan
