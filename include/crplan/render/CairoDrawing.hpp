#pragma once
// Drawing pieces shared by the pictures (Charts, SceneRenderer): colours, text, round axis ticks,
// framed plot areas with labelled axes, legends. All sizes are in device units (pixels / points).
#include <Eigen/Core>

#include <string>
#include <vector>

typedef struct _cairo cairo_t;

namespace crplan::drawing
{
    struct Colour
    {
        double r{0}, g{0}, b{0};
    };

    inline constexpr Colour black{0.0, 0.0, 0.0};
    inline constexpr Colour white{1.0, 1.0, 1.0};

    /// The i-th of a set of distinct, saturated colours (cycles); never grey, so it stays apart
    /// from obstacles.
    Colour categoryColour(std::size_t i);

    void setColour(cairo_t *cr, const Colour &colour, double alpha = 1.0);

    enum class Align
    {
        Left,
        Centre,
        Right
    };

    /// Sans-serif text of `size` with its baseline through (x, y), aligned there per `align`,
    /// turned by `angle` rad (counter-clockwise on the picture) about that point.
    void drawText(cairo_t *cr, double x, double y, const std::string &text, double size, Align align = Align::Left,
                  double angle = 0.0);

    /// Advance width of `text` at `size` in drawText's font.
    double textWidth(cairo_t *cr, const std::string &text, double size);

    /// Round tick values (steps of 1, 2 or 5 × 10^k) inside [min, max], about `count` of them.
    std::vector<double> niceTicks(double min, double max, int count);

    /// A tick value with as many decimals as the tick step needs.
    std::string formatTick(double value, const std::vector<double> &ticks);

    struct Rect
    {
        double x{0}, y{0}, width{0}, height{0};
    };

    struct Range
    {
        double min{0}, max{1};
    };

    /// A rectangle of the picture showing the data ranges x × y (y grows upwards).
    class PlotArea
    {
    public:
        PlotArea(const Rect &pixels, const Range &x, const Range &y);

        Eigen::Vector2d toPixel(double x, double y) const;
        /// Pixels per data unit along x and along y.
        double xScale() const { return pixels_.width / (x_.max - x_.min); }
        double yScale() const { return pixels_.height / (y_.max - y_.min); }
        const Rect &pixels() const { return pixels_; }

        /// Restricts further drawing to the rectangle (undo with cairo_reset_clip).
        void clip(cairo_t *cr) const;
        /// The frame, ticks with values and the axis labels; an empty label leaves that axis
        /// without ticks (for categorical axes the caller labels itself).
        void drawAxes(cairo_t *cr, const std::string &xLabel, const std::string &yLabel, double fontSize) const;

    private:
        Rect pixels_;
        Range x_, y_;
    };

    struct LegendEntry
    {
        enum class Mark
        {
            FilledBox,
            FilledCircle,
            HollowCircle,
            DashedLine
        };
        std::string label;
        Colour colour;
        Mark mark{Mark::FilledBox};
        double alpha{1.0};
    };

    /// A framed legend with its top-left corner at (x, y); returns its height.
    double drawLegend(cairo_t *cr, double x, double y, const std::vector<LegendEntry> &entries, double fontSize);

    /// The entries side by side on one line, unframed, their text's baseline at y from x on; returns
    /// the x after the last entry.
    double drawLegendLine(cairo_t *cr, double x, double y, const std::vector<LegendEntry> &entries, double fontSize);

    /// A white page with a title centred at the top.
    void drawPage(cairo_t *cr, double width, const std::string &title, double fontSize);
} // namespace crplan::drawing
