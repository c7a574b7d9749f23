#include "crplan/render/ImageCanvas.hpp"

#include "crplan/core/Error.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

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

        /// cairo's stream callback: appends a chunk to the temporary file.
        cairo_status_t appendChunk(void *closure, const unsigned char *data, unsigned int length)
        {
            auto &file = *static_cast<std::ofstream *>(closure);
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

    struct ImageCanvas::Surface
    {
        std::string outPath;
        std::string temporaryPath;
        ImageFormat format;
        std::ofstream file;
        cairo_surface_t *surface{nullptr};
        cairo_t *context{nullptr};
        bool saved{false};

        ~Surface()
        {
            if (context)
                cairo_destroy(context);
            if (surface)
                cairo_surface_destroy(surface);
            if (!saved)
            {
                file.close();
                std::error_code ignored;
                std::filesystem::remove(temporaryPath, ignored);
            }
        }

        void fail(const std::string &why) const { throw InputError(outPath + ": cannot write the picture (" + why + ")"); }

        void requireOk(cairo_status_t status) const
        {
            if (status != CAIRO_STATUS_SUCCESS)
                fail(cairo_status_to_string(status));
        }
    };

    ImageCanvas::ImageCanvas(const std::string &outPath, int width, int height)
        : surface_(std::make_unique<Surface>()), width_(width), height_(height)
    {
        auto &s = *surface_;
        s.outPath = outPath;
        s.format = imageFormatOf(outPath);
        if (width < 1 || height < 1 || width > maxSide || height > maxSide)
            throw InputError(outPath + ": picture size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1x1 … " + std::to_string(maxSide) + "x" + std::to_string(maxSide));
        s.temporaryPath = outPath + ".partial";
        s.file.open(s.temporaryPath, std::ios::binary | std::ios::trunc);
        if (!s.file)
            s.fail("cannot create " + s.temporaryPath);
        switch (s.format)
        {
        case ImageFormat::Png:
            s.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
            break;
        case ImageFormat::Svg:
            s.surface = cairo_svg_surface_create_for_stream(appendChunk, &s.file, width, height);
            break;
        case ImageFormat::Pdf:
            s.surface = cairo_pdf_surface_create_for_stream(appendChunk, &s.file, width, height);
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
            s.requireOk(cairo_surface_write_to_png_stream(s.surface, appendChunk, &s.file));
        cairo_surface_finish(s.surface);
        s.requireOk(cairo_surface_status(s.surface));
        s.file.close();
        if (!s.file)
            s.fail("closing " + s.temporaryPath);
        std::error_code error;
        std::filesystem::rename(s.temporaryPath, s.outPath, error);
        if (error)
            s.fail(error.message());
        s.saved = true;
    }
} // namespace crplan
