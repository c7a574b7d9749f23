#include "TeleopWindow.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/render/ImageCanvas.hpp"
#include "crplan/render/SceneRenderer.hpp"

#include <SDL.h>
#include <cairo.h>

#include <memory>
#include <sstream>
#include <vector>

namespace crplan::cli
{
    namespace
    {
        constexpr View views[2] = {View::YZ, View::XZ};

        RenderOptions viewOptions(View view, int width, int height)
        {
            RenderOptions options;
            options.view = view;
            options.width = width;
            options.height = height;
            options.frames = 1;
            options.title = view == View::YZ ? "yz view" : "xz view";
            return options;
        }

        void drawOverlay(cairo_t *cr, int width, const std::string &overlay, bool warning)
        {
            std::istringstream lines(overlay);
            std::string line;
            // Below the yz view's legend, clear of both plots.
            const double x = 0.37 * width;
            double y = 185.0;
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
            cairo_set_font_size(cr, 12.0);
            for (bool first = true; std::getline(lines, line); first = false, y += 18.0)
            {
                if (first && warning)
                    cairo_set_source_rgb(cr, 0.8, 0.0, 0.0);
                else
                    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
                cairo_move_to(cr, x, y);
                cairo_show_text(cr, line.c_str());
            }
        }
    } // namespace

    struct TeleopWindow::Impl
    {
        const Scene &scene;
        int width, height;
        std::vector<SceneProjection> projections;
        SDL_Window *window{nullptr};
        SDL_Renderer *renderer{nullptr};
        SDL_Texture *texture{nullptr};
        cairo_surface_t *surface{nullptr};

        Impl(const Scene &s, int w, int h)
            : scene(s)
            , width(w)
            , height(h)
        {
            // Each view keeps the projection fitted to the scene and the arm's reach, so the
            // picture does not jump as the arm moves.
            for (const View view : views)
                projections.push_back(sceneProjection(scene, {}, viewOptions(view, width / 2, height)));
        }

        ~Impl()
        {
            if (surface)
                cairo_surface_destroy(surface);
            if (texture)
                SDL_DestroyTexture(texture);
            if (renderer)
                SDL_DestroyRenderer(renderer);
            if (window)
                SDL_DestroyWindow(window);
        }
    };

    TeleopWindow::TeleopWindow(const Scene &scene, int width, int height)
    {
        if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
            throw InputError(std::string("teleop window: SDL cannot start its video subsystem (") + SDL_GetError() +
                             "); run with --headless");
        auto impl = std::make_unique<Impl>(scene, width, height);
        impl->window =
            SDL_CreateWindow("crplan teleop", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width, height, 0);
        if (impl->window)
            impl->renderer = SDL_CreateRenderer(impl->window, -1, SDL_RENDERER_SOFTWARE);
        if (impl->renderer)
            impl->texture =
                SDL_CreateTexture(impl->renderer, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING, width, height);
        if (!impl->texture)
        {
            const std::string error = SDL_GetError();
            impl.reset();
            SDL_QuitSubSystem(SDL_INIT_VIDEO);
            throw InputError("teleop window: cannot open it (" + error + "); run with --headless");
        }
        impl->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
        impl_ = std::move(impl);
    }

    TeleopWindow::~TeleopWindow()
    {
        impl_.reset();
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
    }

    void TeleopWindow::show(const Shape &shape, const std::string &overlay, bool warning)
    {
        Impl &w = *impl_;
        cairo_t *cr = cairo_create(w.surface);
        for (std::size_t v = 0; v < 2; ++v)
        {
            cairo_save(cr);
            cairo_translate(cr, double(v) * (w.width / 2), 0.0);
            // The page's background is a paint, which fills whatever the clip allows.
            cairo_rectangle(cr, 0.0, 0.0, w.width / 2, w.height);
            cairo_clip(cr);
            drawScene(cr, w.scene, {shape}, viewOptions(views[v], w.width / 2, w.height), w.projections[v]);
            cairo_restore(cr);
        }
        drawOverlay(cr, w.width, overlay, warning);
        cairo_destroy(cr);
        cairo_surface_flush(w.surface);
        // cairo's ARGB32 is SDL's ARGB8888: both native-endian 32-bit words.
        SDL_UpdateTexture(w.texture, nullptr, cairo_image_surface_get_data(w.surface),
                          cairo_image_surface_get_stride(w.surface));
        SDL_RenderClear(w.renderer);
        SDL_RenderCopy(w.renderer, w.texture, nullptr, nullptr);
        SDL_RenderPresent(w.renderer);
    }

    void TeleopWindow::saveScreenshot(const std::string &path) const
    {
        const Impl &w = *impl_;
        SDL_RenderClear(w.renderer);
        SDL_RenderCopy(w.renderer, w.texture, nullptr, nullptr);
        cairo_surface_t *shot = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w.width, w.height);
        cairo_surface_flush(shot);
        const int read = SDL_RenderReadPixels(w.renderer, nullptr, SDL_PIXELFORMAT_ARGB8888,
                                              cairo_image_surface_get_data(shot), cairo_image_surface_get_stride(shot));
        cairo_surface_mark_dirty(shot);
        const std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t *)> owned(shot, cairo_surface_destroy);
        if (read != 0)
            throw InputError("--screenshot " + path + ": cannot read the window (" + SDL_GetError() + ")");
        io::OutputFile file(path, "--screenshot");
        writePng(shot, file);
        file.commit();
    }

    bool TeleopWindow::closeRequested()
    {
        SDL_PumpEvents();
        return SDL_HasEvent(SDL_QUIT) == SDL_TRUE;
    }
} // namespace crplan::cli
