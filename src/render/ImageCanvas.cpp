#include "crplan/render/ImageCanvas.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>

namespace crplan
{
    namespace
    {
        std::string lowerExtension(const std::string &path)
        {
            std::string ext = std::filesystem::path(path).extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            return ext;
        }

        /// cairo's stream callback: appends a chunk to the output (it must not throw through cairo).
        cairo_status_t appendChunk(void *closure, const unsigned char *data, unsigned int length)
        {
            auto &file = *static_cast<std::ostream *>(closure);
            file.write(reinterpret_cast<const char *>(data), std::streamsize(length));
            return file ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
        }
    } // namespace

    ImageFormat imageFormatOf(const std::string &path)
    {
        const std::string ext = lowerExtension(path);
        if (ext == ".png")
            return ImageFormat::Png;
        if (ext == ".svg")
            return ImageFormat::Svg;
        if (ext == ".pdf")
            return ImageFormat::Pdf;
        throw InputError(path + ": unknown picture format '" + ext + "' (expected .png, .svg or .pdf)");
    }

    namespace
    {
        void requireOk(cairo_status_t status, io::OutputFile &file)
        {
            if (status == CAIRO_STATUS_WRITE_ERROR)
                file.finish(); // throws, naming the system's reason
            if (status != CAIRO_STATUS_SUCCESS)
                throw InputError(file.target().string() + ": cannot write the picture (" +
                                 cairo_status_to_string(status) + ")");
        }
    } // namespace

    void writePng(cairo_surface_t *image, io::OutputFile &file)
    {
        requireOk(cairo_surface_write_to_png_stream(image, appendChunk, &file.stream()), file);
    }

    struct ImageCanvas::Surface
    {
        io::OutputFile &file;
        ImageFormat format;
        cairo_surface_t *surface{nullptr};
        cairo_t *context{nullptr};

        ~Surface()
        {
            if (context)
                cairo_destroy(context);
            if (surface)
                cairo_surface_destroy(surface);
        }

        void requireOk(cairo_status_t status) const { crplan::requireOk(status, file); }
    };

    ImageCanvas::ImageCanvas(io::OutputFile &file, int width, int height)
        : surface_(std::make_unique<Surface>(Surface{file, imageFormatOf(file.target().string())})), width_(width),
          height_(height)
    {
        auto &s = *surface_;
        if (width < 1 || height < 1 || width > maxSide || height > maxSide)
            throw InputError(file.target().string() + ": picture size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is outside 1x1 … " + std::to_string(maxSide) + "x" +
                             std::to_string(maxSide));
        std::ostream *stream = &file.stream();
        switch (s.format)
        {
        case ImageFormat::Png:
            s.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
            break;
        case ImageFormat::Svg:
            s.surface = cairo_svg_surface_create_for_stream(appendChunk, stream, width, height);
            break;
        case ImageFormat::Pdf:
            s.surface = cairo_pdf_surface_create_for_stream(appendChunk, stream, width, height);
            break;
        }
        s.requireOk(cairo_surface_status(s.surface));
        s.context = cairo_create(s.surface);
        s.requireOk(cairo_status(s.context));
    }

    ImageCanvas::~ImageCanvas() = default;

    cairo_t *ImageCanvas::context() const { return surface_->context; }

    void ImageCanvas::save()
    {
        auto &s = *surface_;
        s.requireOk(cairo_status(s.context));
        if (s.format == ImageFormat::Png)
            writePng(s.surface, s.file);
        cairo_surface_finish(s.surface);
        s.requireOk(cairo_surface_status(s.surface));
    }
} // namespace crplan
