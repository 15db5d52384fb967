// SPDX-License-Identifier: MIT
#include "util/string_printf.h"

#include <cstdio>

namespace sgl {

std::string stringVPrintf(const char* fmt, std::va_list args) {
    std::va_list copy;
    va_copy(copy, args);
    const int n = std::vsnprintf(nullptr, 0, fmt, copy);
    va_end(copy);
    if (n <= 0) return {};
    std::string out(static_cast<size_t>(n), '\0');
    std::vsnprintf(out.data(), out.size() + 1, fmt, args);
    return out;
}

std::string stringPrintf(const char* fmt, ...) {
    std::va_list args;
    va_start(args, fmt);
    std::string out = stringVPrintf(fmt, args);
    va_end(args);
    return out;
}

}  // namespace sgl
