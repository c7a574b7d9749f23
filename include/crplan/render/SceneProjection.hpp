#pragma once
// How a scene picture (SceneRenderer.hpp) maps world points (cm) to the picture: an orthographic
// view along a world axis (yz, xz, xy) or a fixed isometric one, fitted into a plot rectangle with
// the same scale along both picture axes.
#include "crplan/render/CairoDrawing.hpp"

#include <Eigen/Geometry>

#include <string>

namespace crplan
{
    enum class View
    {
        YZ, ///< looking along −x: y to the right, z up
        XZ, ///< looking along +y: x to the right, z up
        XY, ///< looking down −z: x to the right, y up
        Iso ///< isometric, looking along −(1, 1, 1): z up
    };

    /// "yz", "xz", "xy" or "iso"; InputError naming the value otherwise.
    View parseView(const std::string &name);
    const char *toString(View view);

    class SceneProjection
    {
    public:
        /// Fits the projection of `world` into `plot`, centred, equal scale on both axes.
        SceneProjection(View view, const Eigen::AlignedBox3d &world, const drawing::Rect &plot);

        View view() const { return view_; }
        /// World directions of the picture's right and up axes (unit vectors).
        const Eigen::Vector3d &right() const { return right_; }
        const Eigen::Vector3d &up() const { return up_; }

        /// cm along the picture's right and up axes (for yz: (y, z)).
        Eigen::Vector2d toPlane(const Eigen::Vector3d &world) const { return {right_.dot(world), up_.dot(world)}; }
        Eigen::Vector2d toPixel(const Eigen::Vector3d &world) const;
        double pixelsPerCm() const { return area_.xScale(); }
        /// The plot rectangle with the plane's coordinate ranges (cm).
        const drawing::PlotArea &area() const { return area_; }

    private:
        View view_;
        Eigen::Vector3d right_, up_;
        drawing::PlotArea area_;
    };
} // namespace crplan
