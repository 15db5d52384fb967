// SPDX-License-Identifier: MIT
#include "util/error.h"

namespace sgl {

std::string FileLoc::toString() const {
    std::string s = file;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (column > 0) s += ":" + std::to_string(column);
    }
    return s;
}

std::string Error::toString() const {
    if (!loc) return message;
    return loc->toString() + ": " + message;
}

}  // namespace sgl
