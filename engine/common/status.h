// Status and Result<T>: errors as values.
//
// A Status is either OK or an error with a code and a message. Result<T> holds
// either a value or a non-OK Status. Engine functions that can fail on user
// input return one of these; they never throw for bad input.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace seaprop {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,   // bad case or bad parameter (message names the field)
  kOutOfRange,        // e.g. advance ratio outside an open-water table
  kFailedPrecondition,
  kNotFound,
  kDataLoss,          // corrupt checkpoint or file
  kInternal,
  // Service-side codes (server/worker; the engine does not produce them).
  kResourceExhausted,  // a configured limit was exceeded (message names it)
  kAlreadyExists,
  kAborted,            // e.g. a lease that is no longer held
  kUnauthenticated,
  kPermissionDenied,
  kUnavailable,
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  static Status ok() { return Status(); }
  static Status invalid_argument(std::string msg) { return Status(StatusCode::kInvalidArgument, std::move(msg)); }
  static Status out_of_range(std::string msg) { return Status(StatusCode::kOutOfRange, std::move(msg)); }
  static Status failed_precondition(std::string msg) { return Status(StatusCode::kFailedPrecondition, std::move(msg)); }
  static Status not_found(std::string msg) { return Status(StatusCode::kNotFound, std::move(msg)); }
  static Status data_loss(std::string msg) { return Status(StatusCode::kDataLoss, std::move(msg)); }
  static Status internal(std::string msg) { return Status(StatusCode::kInternal, std::move(msg)); }
  static Status resource_exhausted(std::string msg) { return Status(StatusCode::kResourceExhausted, std::move(msg)); }
  static Status already_exists(std::string msg) { return Status(StatusCode::kAlreadyExists, std::move(msg)); }
  static Status aborted(std::string msg) { return Status(StatusCode::kAborted, std::move(msg)); }
  static Status unauthenticated(std::string msg) { return Status(StatusCode::kUnauthenticated, std::move(msg)); }
  static Status permission_denied(std::string msg) { return Status(StatusCode::kPermissionDenied, std::move(msg)); }
  static Status unavailable(std::string msg) { return Status(StatusCode::kUnavailable, std::move(msg)); }

  bool is_ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  Status(StatusCode code, std::string msg) : code_(code), message_(std::move(msg)) {}
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status status) : data_(std::move(status)) { assert(!std::get<Status>(data_).is_ok()); }  // NOLINT

  bool is_ok() const { return std::holds_alternative<T>(data_); }
  const Status& status() const {
    static const Status kOk;
    return is_ok() ? kOk : std::get<Status>(data_);
  }
  T& value() & { return std::get<T>(data_); }
  const T& value() const& { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> data_;
};

// The Status of a Status or of a Result (for RETURN_IF_ERROR).
inline const Status& to_status(const Status& status) { return status; }
template <typename T>
const Status& to_status(const Result<T>& result) {
  return result.status();
}

}  // namespace seaprop

// Error propagation for functions returning Status or Result<T>:
//
//   RETURN_IF_ERROR(check_range(x));             // returns the Status when not OK
//   ASSIGN_OR_RETURN(auto model, build(spec));   // model is the value of the Result
//   ASSIGN_OR_RETURN(out->rows, read(c, id));    // or assigns to an existing lvalue
//
// The expression is evaluated once. (Macros, because a function cannot
// return from its caller.) ASSIGN_OR_RETURN is several statements: brace it
// under an if.
#define SEAPROP_STATUS_CONCAT_INNER(a, b) a##b
#define SEAPROP_STATUS_CONCAT(a, b) SEAPROP_STATUS_CONCAT_INNER(a, b)

#define RETURN_IF_ERROR(expr)                                                  \
  do {                                                                         \
    ::seaprop::Status seaprop_status_ = ::seaprop::to_status(expr);            \
    if (!seaprop_status_.is_ok()) return seaprop_status_;                      \
  } while (false)

#define ASSIGN_OR_RETURN(lhs, expr) \
  SEAPROP_ASSIGN_OR_RETURN_IMPL(SEAPROP_STATUS_CONCAT(seaprop_result_, __LINE__), lhs, expr)
#define SEAPROP_ASSIGN_OR_RETURN_IMPL(result, lhs, expr) \
  auto result = (expr);                                  \
  if (!result.is_ok()) return result.status();           \
  lhs = std::move(result).value()
