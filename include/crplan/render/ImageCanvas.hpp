#pragma once
// A cairo drawing surface that becomes a PNG, SVG or PDF file (picked by the output's extension).
// The file is written through a temporary file and a rename, so a failure never leaves half a
// picture behind.
#include <memory>
#include <string>

typedef struct _cairo cairo_t;

namespace crplan
{
    enum class ImageFormat
    {
        Png,
        Svg,
        Pdf
    };

    /// From the extension of `path` (.png, .svg, .pdf, any case); InputError naming the path otherwise.
    ImageFormat imageFormatOf(const std::string &path);

    class ImageCanvas
    {
    public:
        /// Largest accepted width or height (pixels for PNG, points for SVG/PDF).
        static constexpr int maxSide = 8192;

        /// InputError on an unknown extension, a size outside 1…maxSide or a temporary file that
        /// cannot be created next to `outPath`.
        ImageCanvas(const std::string &outPath, int width, int height);
        ~ImageCanvas();
        ImageCanvas(const ImageCanvas &) = delete;
        ImageCanvas &operator=(const ImageCanvas &) = delete;

        cairo_t *context() const;
        int width() const { return width_; }
        int height() const { return height_; }

        /// Finishes the picture and renames it onto the output path; InputError if writing fails.
        void save();

    private:
        struct Surface;
        std::unique_ptr<Surface> surface_;
        int width_;
        int height_;
    };
} // namespace crplan
