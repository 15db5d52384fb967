// SPDX-License-Identifier: MIT
// Display lists (GL 1.5 §5.4): glGenLists, glNewList / glEndList, glCallList(s),
// glDeleteLists, glIsList, glListBase. A list is the sequence of ListCommands that
// gl/dispatch.h recorded while it was compiled; executing it runs them in order against the
// context, so matrix and state changes inside a list act exactly as if issued directly.
// Commands that GL executes immediately (queries, client state, object names) are never
// recorded (dispatch.h's immediate()).
#include <cstring>
#include <iterator>

#include "gl/context.h"

namespace sgl::gl {

namespace {
/// Most names one glGenLists call may reserve.
constexpr GLsizei MaxListRange = 1 << 20;
}  // namespace

void Context::recordCommand(ListCommand cmd) { listBeingCompiled_.push_back(std::move(cmd)); }

GLuint Context::genLists(GLsizei range) {
    if (!outside()) return 0;
    if (range < 0) {
        setError(GL_INVALID_VALUE);
        return 0;
    }
    if (range == 0) return 0;
    // Names are reserved by storing an empty list per name, so a huge range is refused as
    // GL's out-of-memory case (the returned 0 means no names were reserved).
    if (range > MaxListRange) {
        setError(GL_OUT_OF_MEMORY);
        return 0;
    }
    // The first run of `range` unused names; each name is reserved with an empty list.
    GLuint first = 1;
    for (;;) {
        if (uint64_t(first) + uint64_t(range) - 1 > 0xffffffffull) return 0;  // none left
        GLuint used = 0;
        for (GLuint k = 0; k < GLuint(range); ++k)
            if (lists_.count(first + k)) {
                used = first + k;
                break;
            }
        if (!used) break;
        first = used + 1;
    }
    auto empty = std::make_shared<const std::vector<ListCommand>>();
    for (GLuint k = 0; k < GLuint(range); ++k) lists_[first + k] = empty;
    return first;
}

void Context::newList(GLuint list, GLenum mode) {
    if (!outside()) return;
    if (list == 0) return setError(GL_INVALID_VALUE);
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return setError(GL_INVALID_ENUM);
    if (compiling_) return setError(GL_INVALID_OPERATION);
    compiling_ = list;
    compileAndExecute_ = mode == GL_COMPILE_AND_EXECUTE;
    listBeingCompiled_.clear();
}

void Context::endList() {
    if (!outside()) return;
    if (!compiling_) return setError(GL_INVALID_OPERATION);
    // The list replaces any earlier one of that name only now (§5.4).
    lists_[compiling_] =
        std::make_shared<const std::vector<ListCommand>>(std::move(listBeingCompiled_));
    listBeingCompiled_.clear();
    compiling_ = 0;
    compileAndExecute_ = false;
}

void Context::executeList(GLuint list) {
    // §5.4: calling an undefined list does nothing; nesting deeper than MAX_LIST_NESTING is
    // cut off there (no error).
    if (listDepth_ >= MaxListNesting) return;
    const auto it = lists_.find(list);
    if (it == lists_.end()) return;
    // Hold the list: a command in it may delete or redefine it while it runs.
    const std::shared_ptr<const std::vector<ListCommand>> commands = it->second;
    ++listDepth_;
    for (const ListCommand& c : *commands) c(*this);
    --listDepth_;
}

void Context::callList(GLuint list) { executeList(list); }

void Context::callLists(GLsizei n, GLenum type, const void* lists) {
    if (n < 0) return setError(GL_INVALID_VALUE);
    int bytes = 0;
    switch (type) {
        case GL_BYTE:
        case GL_UNSIGNED_BYTE:
        case GL_2_BYTES:
            bytes = type == GL_2_BYTES ? 2 : 1;
            break;
        case GL_SHORT:
        case GL_UNSIGNED_SHORT:
            bytes = 2;
            break;
        case GL_3_BYTES:
            bytes = 3;
            break;
        case GL_INT:
        case GL_UNSIGNED_INT:
        case GL_FLOAT:
        case GL_4_BYTES:
            bytes = 4;
            break;
        default:
            return setError(GL_INVALID_ENUM);
    }
    if (n == 0 || !lists) return;
    const auto* p = static_cast<const unsigned char*>(lists);
    for (GLsizei i = 0; i < n; ++i, p += bytes) {
        GLuint name = 0;
        switch (type) {
            case GL_BYTE:
                name = GLuint(GLint(*reinterpret_cast<const GLbyte*>(p)));
                break;
            case GL_UNSIGNED_BYTE:
                name = *p;
                break;
            case GL_SHORT: {
                GLshort v;
                std::memcpy(&v, p, 2);
                name = GLuint(GLint(v));
                break;
            }
            case GL_UNSIGNED_SHORT: {
                GLushort v;
                std::memcpy(&v, p, 2);
                name = v;
                break;
            }
            case GL_INT:
            case GL_UNSIGNED_INT:
                std::memcpy(&name, p, 4);
                break;
            case GL_FLOAT: {
                float v;
                std::memcpy(&v, p, 4);
                // A float with no int value (NaN, +-inf, beyond 2^31) names no list; casting
                // it would be undefined behaviour. Such an entry is skipped.
                if (!(v > -2147483648.0f && v < 2147483648.0f)) continue;
                name = GLuint(GLint(v));
                break;
            }
            // §5.4: the multi-byte types are big-endian byte sequences.
            case GL_2_BYTES:
                name = GLuint(p[0]) << 8 | p[1];
                break;
            case GL_3_BYTES:
                name = GLuint(p[0]) << 16 | GLuint(p[1]) << 8 | p[2];
                break;
            case GL_4_BYTES:
                name = GLuint(p[0]) << 24 | GLuint(p[1]) << 16 | GLuint(p[2]) << 8 | p[3];
                break;
            default:
                break;
        }
        executeList(listBase_ + name);
    }
}

void Context::deleteLists(GLuint list, GLsizei range) {
    if (!outside()) return;
    if (range < 0) return setError(GL_INVALID_VALUE);
    const uint64_t end = uint64_t(list) + uint64_t(range);  // one past the last name
    if (uint64_t(range) > lists_.size()) {
        for (auto it = lists_.begin(); it != lists_.end();)
            it = it->first >= list && it->first < end ? lists_.erase(it) : std::next(it);
    } else {
        for (uint64_t name = list; name < end && name <= 0xffffffffull; ++name)
            lists_.erase(GLuint(name));
    }
}

bool Context::isList(GLuint list) {
    if (!outside()) return false;
    return list != 0 && lists_.count(list) != 0;
}

void Context::listBase(GLuint base) {
    if (!outside()) return;
    listBase_ = base;
}

}  // namespace sgl::gl
