#pragma once
// Typed errors raised at the boundary between input and the model.

#include <stdexcept>
#include <string>

namespace teamtask {

/// A value of the problem breaks a rule of docs/spec.md §1. `path` is the JSON path of
/// the offending value as the user wrote it (e.g. "tasks[2].end").
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string path, const std::string& what)
      : std::runtime_error(what), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Bad input from a file or the command line: one sentence naming the file,
/// the JSON path and what was expected. The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// A method cannot handle a (valid) instance, e.g. moving targets before they
/// are supported, or a disconnected network for a decentralized method. Exit 2.
/// `path` is the JSON path of what the method refuses ("network",
/// "max_bundle", "tasks[3].score", counted in file order as in ModelError;
/// empty when no single value is to blame); the CLI prefixes it and the file
/// name: "inst.json: network: method 'cnp' needs a connected ...".
class UnsupportedError : public std::runtime_error {
 public:
  explicit UnsupportedError(const std::string& what) : std::runtime_error(what) {}
  UnsupportedError(std::string path, const std::string& what)
      : std::runtime_error(what), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A method ran but gave no usable solution: an external program that
/// crashed, exited non-zero, was killed at its time limit or wrote a missing
/// or invalid solution file (docs/external.md). The message names the
/// command and the reason. The CLI maps it to exit status 1; a campaign
/// records it as a row with status `error` and goes on.
class MethodFailed : public std::runtime_error {
 public:
  explicit MethodFailed(const std::string& what) : std::runtime_error(what) {}
};

/// A broken internal invariant that the program detected instead of hiding,
/// e.g. a proved upper bound below a verified objective. The message names
/// the numbers involved. The CLI maps it to exit status 3 ("internal error").
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& what) : std::logic_error(what) {}
};

/// A solve ended early because its caller set the stop flag
/// (methods::SolveContext::stop, e.g. Ctrl-C in Python). No result.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace teamtask
