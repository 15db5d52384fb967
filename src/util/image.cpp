// SPDX-License-Identifier: MIT
#include "util/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace sgl {

Status writePng(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0)
        return Error(FileLoc{path}, "cannot write an empty image");
    if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(),
                        image.width * 4))
        return Error(FileLoc{path}, "cannot write PNG file");
    return Ok{};
}

Result<Image> readPng(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) {
        const char* why = stbi_failure_reason();
        return Error(FileLoc{path}, std::string("cannot read image: ") + (why ? why : "unknown"));
    }
    Image image(w, h);
    std::copy(data, data + size_t(w) * size_t(h) * 4, image.rgba.begin());
    stbi_image_free(data);
    return image;
}

}  // namespace sgl
