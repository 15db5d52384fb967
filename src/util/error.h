// SPDX-License-Identifier: MIT
// Input errors: a FileLoc (file:line:column) and a Result<T> that carries either a value or an
// Error. Parsers and the command line report through these; nothing in softgl exits or throws
// on bad input.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "util/check.h"

namespace sgl {

/// A position in an input file; line and column count from 1, 0 means "unknown".
struct FileLoc {
    std::string file;
    int line = 0;
    int column = 0;

    std::string toString() const;  ///< "file:line:col", "file:line" or "file"
};

/// An input error: a message and, when it came from a file, where.
struct Error {
    std::string message;
    std::optional<FileLoc> loc;

    Error() = default;
    explicit Error(std::string msg) : message(std::move(msg)) {}
    Error(FileLoc where, std::string msg) : message(std::move(msg)), loc(std::move(where)) {}

    /// "file:line:col: message" (or just the message without a location).
    std::string toString() const;
};

/// Either a T or an Error. Reading value() of an error is a logic error (CHECK).
template <typename T>
class [[nodiscard]] Result {
public:
    Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
    Result(Error error) : v_(std::move(error)) {}  // NOLINT

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & {
        CHECK(ok());
        return std::get<0>(v_);
    }
    const T& value() const& {
        CHECK(ok());
        return std::get<0>(v_);
    }
    T&& value() && {
        CHECK(ok());
        return std::get<0>(std::move(v_));
    }
    const Error& error() const {
        CHECK(!ok());
        return std::get<1>(v_);
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

private:
    std::variant<T, Error> v_;
};

/// Result of an operation with no value.
struct Ok {};
using Status = Result<Ok>;

}  // namespace sgl
