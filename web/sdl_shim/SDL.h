#pragma once
// The few SDL2 surface calls that render/ makes (canvas.cpp, scenes.cpp), for the WebAssembly
// build only. render/'s Canvas keeps its pixels in an SDL_Surface; in the browser there is no SDL
// (emscripten's SDL2 port is downloaded on first use, which the build must not need), so this
// header stands in for <SDL.h>: a surface is a malloc'd RGBA32 buffer, rows w × 4 bytes apart,
// which the page copies to its <canvas> with putImageData. Nothing else of SDL is provided; a
// render/ file that needs more fails to compile here, and web/CMakeLists.txt says which files
// are built.
#include <cstdint>
#include <cstdlib>

using Uint32 = std::uint32_t;

/// SDL's value for RGBA32 on a little-endian machine (SDL_PIXELFORMAT_ABGR8888): R, G, B, A in
/// memory order, as Canvas writes them and as ImageData reads them.
inline constexpr Uint32 SDL_PIXELFORMAT_RGBA32 = 0x16762004u;

struct SDL_PixelFormat {
    Uint32 format = SDL_PIXELFORMAT_RGBA32;
};

struct SDL_Surface {
    Uint32 flags = 0;
    SDL_PixelFormat* format = nullptr;
    int w = 0;     ///< px
    int h = 0;     ///< px
    int pitch = 0; ///< bytes per row (w × 4)
    void* pixels = nullptr;
};

/// Only depth 32 and SDL_PIXELFORMAT_RGBA32 are made; anything else gives null, as SDL does for
/// a format it cannot make.
inline SDL_Surface* SDL_CreateRGBSurfaceWithFormat(Uint32 /*flags*/, int width, int height, int depth, Uint32 format) {
    if (depth != 32 || format != SDL_PIXELFORMAT_RGBA32 || width <= 0 || height <= 0) return nullptr;
    static SDL_PixelFormat rgba32{};
    const std::size_t bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u;
    void* pixels = std::calloc(bytes, 1);
    if (!pixels) return nullptr;
    auto* s = static_cast<SDL_Surface*>(std::calloc(1, sizeof(SDL_Surface)));
    if (!s) {
        std::free(pixels);
        return nullptr;
    }
    s->format = &rgba32;
    s->w = width;
    s->h = height;
    s->pitch = width * 4;
    s->pixels = pixels;
    return s;
}

inline void SDL_FreeSurface(SDL_Surface* s) {
    if (!s) return;
    std::free(s->pixels);
    std::free(s);
}

inline const char* SDL_GetError() { return "out of memory"; }
