// SPDX-License-Identifier: MIT
// printf-style formatting into std::string (libstdc++ 12 has no std::format).
#pragma once

#include <cstdarg>
#include <string>

namespace sgl {

[[gnu::format(printf, 1, 2)]] std::string stringPrintf(const char* fmt, ...);
std::string stringVPrintf(const char* fmt, std::va_list args);

}  // namespace sgl
