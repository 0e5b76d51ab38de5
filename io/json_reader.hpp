#pragma once
// Internal to io/: strict JSON parsing and a path-tracking view of a JSON
// value, so every read error is one InputError of the form
//   "<origin>: <path>: expected <what>[, got <what>]".
// Not installed, not included outside io/.

#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace teamtask::io::detail {

using Json = nlohmann::ordered_json;

/// Path of the document root in messages.
inline constexpr std::string_view kRootPath = "$";

/// Deepest nesting of arrays and objects a document may have (instances need
/// 5, solutions 4); deeper documents are refused before they are parsed, so
/// no recursion over the value can exhaust the stack (docs/formats.md).
inline constexpr std::size_t kMaxJsonDepth = 64;

/// Parses `text` as one JSON document. Duplicate keys in an object are
/// rejected (naming the key's path), as are trailing characters, numbers
/// that overflow a double and nesting deeper than kMaxJsonDepth. Throws
/// InputError "<origin>: invalid JSON at byte N: <reason> (line L, column C)".
Json parse_document(const std::string& text, const std::string& origin);

/// `value` as a JSON number: integral doubles within +-2^53 are written as
/// integers (so files read like the examples of docs/spec.md), the rest as shortest
/// round-trip doubles. Parsing the output gives back exactly `value`.
Json number(double value);

/// A possibly missing JSON value together with its path. Accessors check the
/// type and throw InputError naming the path; a missing value reports
/// "(field is missing)". Holds pointers: the document must outlive the node.
class Node {
 public:
  /// The root of `doc`; `origin` names the source in messages.
  Node(const Json& doc, const std::string& origin)
      : value_(&doc), path_(kRootPath), origin_(&origin) {}

  bool present() const { return value_ != nullptr; }
  bool is_null() const { return value_ != nullptr && value_->is_null(); }
  const Json& json() const { return *value_; }  ///< requires present()
  const std::string& path() const { return path_; }

  /// Member `key` of this object (missing if absent). Checks this is an object.
  Node operator[](std::string_view key) const;
  /// Element k of this array; requires k < size().
  Node operator[](std::size_t k) const;
  /// Number of elements; checks this is an array (`what` describes the elements).
  std::size_t array_size(std::string_view what = "an array") const;

  /// Checks this is an object (`what` describes it in the message).
  void expect_object(std::string_view what = "an object") const;
  /// Checks every member key is in `allowed` (or starts with "x-" when
  /// `allow_extensions`); an unknown key is reported at its own path.
  void only_keys(std::initializer_list<std::string_view> allowed,
                 bool allow_extensions = false) const;

  double as_number() const;                         ///< any JSON number
  int as_int() const;                               ///< a JSON integer in int range
  long long as_int64() const;                       ///< a JSON integer in long long range
  std::string as_string() const;                    ///< a JSON string
  std::optional<double> as_number_or_null() const;  ///< missing or null -> nullopt

  /// Throws "<origin>: <path>: expected <expected>, got <description of the value>"
  /// (or "(field is missing)" when absent).
  [[noreturn]] void fail(std::string_view expected) const;
  /// Throws "<origin>: <path>: expected <expected>, got <got>".
  [[noreturn]] void fail(std::string_view expected, std::string_view got) const;

 private:
  Node(const Json* value, std::string path, const std::string* origin)
      : value_(value), path_(std::move(path)), origin_(origin) {}
  std::string child_path(std::string_view key) const;

  const Json* value_;          ///< nullptr when the member is absent
  std::string path_;           ///< JSON path, e.g. "tasks[2].end"; "$" for the root
  const std::string* origin_;  ///< file name (or other source name) for messages
};

/// A string as a quoted JSON literal, for messages ("\"diesel\"").
std::string quoted(const std::string& s);

}  // namespace teamtask::io::detail
