// SPDX-License-Identifier: MIT
// Invariant checks. CHECK_* always run and print both operands on failure; DCHECK_* compile
// away outside debug builds. For input errors use Result<T> (error.h), never CHECK.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace sgl::detail {

[[noreturn]] inline void checkFailed(const char* file, int line, const std::string& message) {
    std::fprintf(stderr, "%s:%d: Check failed: %s\n", file, line, message.c_str());
    std::fflush(stderr);
    std::abort();
}

template <typename A, typename B>
std::string checkOpMessage(const char* expr, const A& a, const B& b) {
    std::ostringstream s;
    s << expr << " with lhs = " << a << ", rhs = " << b;
    return s.str();
}

}  // namespace sgl::detail

#define CHECK(cond) \
    ((cond) ? (void)0 : ::sgl::detail::checkFailed(__FILE__, __LINE__, #cond))

#define SGL_CHECK_OP(a, b, op)                                                                \
    do {                                                                                      \
        const auto& sglCheckA_ = (a);                                                         \
        const auto& sglCheckB_ = (b);                                                         \
        if (!(sglCheckA_ op sglCheckB_))                                                      \
            ::sgl::detail::checkFailed(                                                       \
                __FILE__, __LINE__,                                                           \
                ::sgl::detail::checkOpMessage(#a " " #op " " #b, sglCheckA_, sglCheckB_));    \
    } while (false)

#define CHECK_EQ(a, b) SGL_CHECK_OP(a, b, ==)
#define CHECK_NE(a, b) SGL_CHECK_OP(a, b, !=)
#define CHECK_LT(a, b) SGL_CHECK_OP(a, b, <)
#define CHECK_LE(a, b) SGL_CHECK_OP(a, b, <=)
#define CHECK_GT(a, b) SGL_CHECK_OP(a, b, >)
#define CHECK_GE(a, b) SGL_CHECK_OP(a, b, >=)

#ifndef NDEBUG
#define DCHECK(cond) CHECK(cond)
#define DCHECK_EQ(a, b) CHECK_EQ(a, b)
#define DCHECK_NE(a, b) CHECK_NE(a, b)
#define DCHECK_LT(a, b) CHECK_LT(a, b)
#define DCHECK_LE(a, b) CHECK_LE(a, b)
#define DCHECK_GT(a, b) CHECK_GT(a, b)
#define DCHECK_GE(a, b) CHECK_GE(a, b)
#else
#define DCHECK(cond) ((void)0)
#define DCHECK_EQ(a, b) ((void)0)
#define DCHECK_NE(a, b) ((void)0)
#define DCHECK_LT(a, b) ((void)0)
#define DCHECK_LE(a, b) ((void)0)
#define DCHECK_GT(a, b) ((void)0)
#define DCHECK_GE(a, b) ((void)0)
#endif

/// A code path that must never run (a logic error, not an input error).
#define UNREACHABLE() ::sgl::detail::checkFailed(__FILE__, __LINE__, "unreachable code reached")
