#include "stroke_texture.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <stb_image.h>

#include "embedded_files.h"
#include "inkfin/failure.h"
#include "gl_check.h"

namespace inkfin {

StrokeTexture load_stroke_texture() {
    // Test seam: INKFIN_TEST_SOLID_BRUSH=1 inks the whole brush (the same aspect), so a render
    // test can check where strokes are without the brush's dry edges and gaps in the way.
    const char* solid = std::getenv("INKFIN_TEST_SOLID_BRUSH");
    const bool solid_brush = solid && std::string(solid) == "1";
    const EmbeddedFile& png = embedded_file("ink_stroke.png");
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(png.data, int(png.size), &width, &height, &channels, 1);
    if (!pixels) throw InternalError("the embedded ink_stroke.png does not decode");

    StrokeTexture stroke;
    stroke.aspect = float(width) / float(height);
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    stroke.texture = GlTexture(name);
    const int levels = 1 + int(std::floor(std::log2(float(std::max(width, height)))));
    glTextureStorage2D(name, levels, GL_R8, width, height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (solid_brush) std::fill(pixels, pixels + size_t(width) * size_t(height), stbi_uc(255));
    glTextureSubImage2D(name, 0, 0, 0, width, height, GL_RED, GL_UNSIGNED_BYTE, pixels);
    stbi_image_free(pixels);
    glGenerateTextureMipmap(name);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    check_gl("loading the stroke texture");
    return stroke;
}

}  // namespace inkfin
