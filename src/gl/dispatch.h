// SPDX-License-Identifier: MIT
// How a C entry point reaches the current Context: every gl* function goes through one of
// the two templates below, which decide whether the call is compiled into the display list
// being built (GL 1.5 §5.4). Commands are recorded as copies of the callable, so a callable
// passed to command() must own its arguments (capture by value, pointers already read into
// values); it is then run with the executing Context, now and/or on glCallList.
#pragma once

#include <utility>

#include "gl/context.h"

namespace sgl::gl {

/// command() while a display list is compiled: recorded (and executed too in
/// GL_COMPILE_AND_EXECUTE mode). Out of line, so that the common path of a command
/// (glVertex, millions of calls a frame) has none of its register saves.
template <typename F>
[[gnu::noinline, gnu::cold]] void compileCommand(Context& c, F f) {
    if (c.executingWhileCompiling()) {
        c.recordCommand(ListCommand(f));
        f(c);
    } else {
        c.recordCommand(ListCommand(std::move(f)));
    }
}

/// A command that display lists compile: executed now outside list compilation; while
/// compiling, recorded (and executed too in GL_COMPILE_AND_EXECUTE mode). `f(Context&)`.
template <typename F>
void command(F f) {
    Context* c = currentContext();
    if (!c) return;
    if (c->compilingList()) [[unlikely]]
        return compileCommand(*c, std::move(f));
    f(*c);
}

/// A command that GL executes immediately even while a list is compiled (queries, client
/// state, object names, pixel store, buffer objects: the list of GL 1.5 §5.4). Returns
/// `f(Context&)`, or `fallback` without a current context.
template <typename F, typename R>
R immediate(F&& f, R fallback) {
    Context* c = currentContext();
    return c ? std::forward<F>(f)(*c) : fallback;
}

template <typename F>
void immediate(F&& f) {
    if (Context* c = currentContext()) std::forward<F>(f)(*c);
}

}  // namespace sgl::gl
