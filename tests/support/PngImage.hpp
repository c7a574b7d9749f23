#pragma once
// Reads pictures back for tests: PNG pixels and sizes (through cairo), the bytes of SVG/PDF files.
#include "Files.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace crplan::test
{
    struct Rgb
    {
        int r{0}, g{0}, b{0};
    };

    class PngImage
    {
    public:
        explicit PngImage(const std::string &path) : surface_(cairo_image_surface_create_from_png(path.c_str()))
        {
            if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
            {
                cairo_surface_destroy(surface_);
                throw std::runtime_error("cannot read PNG " + path);
            }
            cairo_surface_flush(surface_);
        }
        ~PngImage() { cairo_surface_destroy(surface_); }
        PngImage(const PngImage &) = delete;
        PngImage &operator=(const PngImage &) = delete;

        int width() const { return cairo_image_surface_get_width(surface_); }
        int height() const { return cairo_image_surface_get_height(surface_); }

        /// Colour (0…255) of the pixel containing picture point (x, y); the pictures are opaque,
        /// so cairo's premultiplied ARGB32 equals plain RGB.
        Rgb at(double x, double y) const
        {
            const int col = int(x), row = int(y);
            if (col < 0 || row < 0 || col >= width() || row >= height())
                throw std::out_of_range("pixel outside the picture");
            const auto *data = cairo_image_surface_get_data(surface_);
            const auto stride = cairo_image_surface_get_stride(surface_);
            const auto argb = *reinterpret_cast<const std::uint32_t *>(data + row * stride + 4 * col);
            return {int((argb >> 16) & 0xff), int((argb >> 8) & 0xff), int(argb & 0xff)};
        }

    private:
        cairo_surface_t *surface_;
    };

    /// True when `pixel` is within `tolerance` (per channel, 0…255) of the colour (r, g, b) in 0…1.
    inline bool near(const Rgb &pixel, double r, double g, double b, int tolerance = 3)
    {
        const auto close = [&](int channel, double expected) {
            return std::abs(channel - int(std::lround(255.0 * expected))) <= tolerance;
        };
        return close(pixel.r, r) && close(pixel.g, g) && close(pixel.b, b);
    }

    /// The first `bytes` bytes of a file (fewer if it is shorter); every byte when bytes = npos.
    inline std::string fileStart(const std::string &path, std::size_t bytes = std::string::npos)
    {
        return readFile(path).substr(0, bytes);
    }
} // namespace crplan::test
