#pragma once
// How the weight octant picture (Charts.hpp, drawWeightOctant) is laid out: where a weight vector
// (α, β, λ) lands — the first octant of the unit sphere in an isometric projection, α to the lower
// left, β to the lower right, λ up, fitted into the picture — and the marker colours.
#include "crplan/render/CairoDrawing.hpp"

#include <Eigen/Core>

namespace crplan::detail
{
    inline constexpr drawing::Colour validWeightColour{0.10, 0.55, 0.15};   ///< filled markers
    inline constexpr drawing::Colour invalidWeightColour{0.80, 0.10, 0.10}; ///< hollow markers

    class OctantProjection
    {
    public:
        OctantProjection(double width, double height);

        /// Picture position of a point given in (α, β, λ) coordinates (not normalised here).
        Eigen::Vector2d toPixel(const Eigen::Vector3d &point) const;

    private:
        Eigen::Vector2d origin_;
        double scale_;
    };
} // namespace crplan::detail
