// Test helper: the message of the exception of type E that f() throws, or "" when it throws none.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace mwf::config::testing {

template <class E = std::exception>
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace mwf::config::testing
