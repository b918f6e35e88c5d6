#include "picture.h"

#include <stb_image.h>

namespace inkfin_test {

Picture read_png(const std::string& path) {
    Picture picture;
    int channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &picture.width, &picture.height, &channels, 4);
    if (!pixels) {
        picture.width = picture.height = 0;
        return picture;
    }
    picture.rgba.assign(pixels, pixels + size_t(picture.width) * picture.height * 4);
    stbi_image_free(pixels);
    return picture;
}

}  // namespace inkfin_test
