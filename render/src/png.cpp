#include "umirope_render/png.hpp"

#include <SDL.h>
#include <stb_image_write.h> // implementation linked from Debian's libstb

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace umirope::render {

Status writePng(const SDL_Surface* surface, const std::string& path) {
    if (!surface) return Error{"cannot write PNG '" + path + "': no surface to write"};
    if (path.empty()) return Error{"cannot write PNG: the path is empty"};
    // Open once ourselves so that the error names the reason (stb only says it failed).
    errno = 0;
    std::FILE* probe = std::fopen(path.c_str(), "wb");
    if (!probe) {
        const int err = errno;
        return Error{"cannot write PNG '" + path + "': " + (err ? std::strerror(err) : "cannot open the file")};
    }
    std::fclose(probe);

    SDL_Surface* rgba = nullptr;
    const SDL_Surface* src = surface;
    if (surface->format->format != SDL_PIXELFORMAT_RGBA32) {
        rgba = SDL_ConvertSurfaceFormat(const_cast<SDL_Surface*>(surface), SDL_PIXELFORMAT_RGBA32, 0);
        if (!rgba) return Error{"cannot write PNG '" + path + "': " + SDL_GetError()};
        src = rgba;
    }
    const bool mustLock = SDL_MUSTLOCK(src);
    if (mustLock) SDL_LockSurface(const_cast<SDL_Surface*>(src));
    const int ok = stbi_write_png(path.c_str(), src->w, src->h, 4, src->pixels, src->pitch);
    if (mustLock) SDL_UnlockSurface(const_cast<SDL_Surface*>(src));
    if (rgba) SDL_FreeSurface(rgba);
    if (!ok) {
        std::remove(path.c_str());
        return Error{"cannot write PNG '" + path + "': the encoder failed (disk full?)"};
    }
    return {};
}

} // namespace umirope::render
