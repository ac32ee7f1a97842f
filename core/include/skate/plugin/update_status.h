#pragma once
// The result of a real-time update: no exceptions in update, so failures come back as a value
// whose message is a string literal (no allocation).

namespace skate {

class UpdateStatus {
 public:
  static constexpr UpdateStatus Ok() { return UpdateStatus(nullptr); }
  // `reason` must outlive the status: pass a string literal.
  static constexpr UpdateStatus Fault(const char* reason) { return UpdateStatus(reason); }
  constexpr bool ok() const { return reason_ == nullptr; }
  constexpr const char* reason() const { return reason_ == nullptr ? "ok" : reason_; }

 private:
  constexpr explicit UpdateStatus(const char* reason) : reason_(reason) {}
  const char* reason_;
};

}  // namespace skate
