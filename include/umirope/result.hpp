#pragma once
/// @file result.hpp
/// Failures a caller must handle come back as values: an Error that says what was wrong and,
/// where it helps, what to change. Result<V> holds a value or an Error; Status holds nothing or
/// an Error. Both test true on success (ok(), operator bool), both are [[nodiscard]], and reading
/// the missing half throws BadResultAccess, whose what() is the error's own message.

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace umirope {

/// What went wrong, in one line fit for a user ("map.txt:3: expected '#' or '.', got 'x'").
struct Error {
    std::string message;
};

/// Thrown by Result::value() on an error (what() is the error's message) and by error() on a
/// success. Reading the wrong half is a programming error: check ok() first.
class BadResultAccess : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Either a value or an Error. Check with ok() (or operator bool) before value().
template <class V>
class [[nodiscard]] Result {
public:
    Result(V value) : data_(std::move(value)) {}
    Result(Error error) : data_(std::move(error)) {}

    [[nodiscard]] bool ok() const { return std::holds_alternative<V>(data_); }
    explicit operator bool() const { return ok(); }
    /// The value; on an error throws BadResultAccess carrying the error's message.
    [[nodiscard]] V& value() & {
        check();
        return std::get<V>(data_);
    }
    [[nodiscard]] const V& value() const& {
        check();
        return std::get<V>(data_);
    }
    [[nodiscard]] V&& value() && {
        check();
        return std::get<V>(std::move(data_));
    }
    /// The error; on a success throws BadResultAccess.
    [[nodiscard]] const Error& error() const {
        if (ok()) throw BadResultAccess("Result::error() called on a success");
        return std::get<Error>(data_);
    }

private:
    void check() const {
        if (!ok()) throw BadResultAccess(std::get<Error>(data_).message);
    }
    std::variant<V, Error> data_;
};

/// The result of an operation with no value: success (the default) or an Error. Tests true on
/// success, as Result does. A success holds only a null pointer: calls made every frame for
/// every box (World::moveBox) pay nothing to build and drop it.
class [[nodiscard]] Status {
public:
    /// Success.
    Status() = default;
    /// Failure with this error.
    Status(Error error) : error_(std::make_unique<Error>(std::move(error))) {}
    Status(const Status& other) : error_(other.error_ ? std::make_unique<Error>(*other.error_) : nullptr) {}
    Status(Status&&) noexcept = default;
    Status& operator=(const Status& other) {
        if (this != &other) error_ = other.error_ ? std::make_unique<Error>(*other.error_) : nullptr;
        return *this;
    }
    Status& operator=(Status&&) noexcept = default;
    ~Status() = default;

    [[nodiscard]] bool ok() const { return !error_; }
    explicit operator bool() const { return ok(); }
    /// The error; on a success throws BadResultAccess.
    [[nodiscard]] const Error& error() const {
        if (!error_) throw BadResultAccess("Status::error() called on a success");
        return *error_;
    }

private:
    std::unique_ptr<Error> error_{};
};

} // namespace umirope
