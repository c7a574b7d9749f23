#pragma once
// A cairo drawing surface that becomes a PNG, SVG or PDF file (picked by the output's extension),
// drawn into an io::OutputFile: the picture appears whole when the file is committed, or not at all.
#include <memory>
#include <string>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace crplan::io
{
    class OutputFile;
}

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

    /// Writes the image surface `image` as PNG into `file` (not committed); InputError naming
    /// the file and the reason if that fails.
    void writePng(cairo_surface_t *image, io::OutputFile &file);

    class ImageCanvas
    {
    public:
        /// Largest accepted width or height (pixels for PNG, points for SVG/PDF).
        static constexpr int maxSide = 8192;

        /// Draws into `file` (its target's extension picks the format); InputError on an unknown
        /// extension or a size outside 1…maxSide.
        ImageCanvas(io::OutputFile &file, int width, int height);
        ~ImageCanvas();
        ImageCanvas(const ImageCanvas &) = delete;
        ImageCanvas &operator=(const ImageCanvas &) = delete;

        cairo_t *context() const;
        int width() const { return width_; }
        int height() const { return height_; }

        /// Finishes the picture into the file, which the caller then commits; InputError if
        /// drawing or writing failed.
        void save();

    private:
        struct Surface;
        std::unique_ptr<Surface> surface_;
        int width_;
        int height_;
    };
} // namespace crplan
