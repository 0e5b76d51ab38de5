#pragma once
// Shared by the fuzz targets: the properties every refusal must have.

#include <cstdlib>
#include <string>

#include "model/error.hpp"

// A refusal is one line of bounded length (docs/formats.md, "Errors").
inline void check_message(const teamtask::InputError& e) {
  const std::string message = e.what();
  if (message.find('\n') != std::string::npos || message.size() > 8192) std::abort();
}
