#include "io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "model/error.hpp"
#include "model/message_text.hpp"

namespace teamtask::io::detail {
namespace {

// Largest magnitude below which every integer is exactly a double.
constexpr double kExactIntegerLimit = 9007199254740992.0;  // 2^53

std::string index_path(const std::string& parent, std::size_t k) {
  return (parent.empty() ? std::string(kRootPath) : parent) + "[" + std::to_string(k) + "]";
}

std::string key_path(const std::string& parent, std::string_view key) {
  return member_path(parent, key);
}

std::string describe(const Json& v) {
  return v.is_number() ? "number" : std::string(v.type_name());
}

// "(line L, column C)" of the character at 1-based byte offset `byte`, as
// nlohmann counts them: a newline ends its line, columns count from 1.
std::string line_and_column(const std::string& text, std::size_t byte) {
  const std::size_t consumed = std::min(byte, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;  // byte count before the current line
  for (std::size_t k = 0; k < consumed; ++k) {
    if (text[k] == '\n') {
      ++line;
      line_start = k + 1;
    }
  }
  return "(line " + std::to_string(line) + ", column " + std::to_string(byte - line_start) + ")";
}

// "[json.exception.parse_error.101] parse error at line 1, column 8: syntax
// error ..." -> "syntax error ..."; "[json.exception.out_of_range.406] number
// overflow ..." -> "number overflow ...".
std::string short_reason(const std::string& what) {
  const std::string marker = "parse error at ";
  if (const auto at = what.find(marker); at != std::string::npos) {
    const auto colon = what.find(": ", at);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const auto bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

[[noreturn]] void fail_syntax(const std::string& origin, const std::string& text, std::size_t byte,
                              const std::string& reason) {
  throw InputError(origin + ": invalid JSON at byte " + std::to_string(byte) + ": " + reason + " " +
                   line_and_column(text, byte));
}

// Rejects documents nested deeper than kMaxJsonDepth before they are parsed,
// naming the byte of the first bracket too many. Strings are skipped, so
// brackets inside them do not count; syntax is left to the parser.
void check_depth(const std::string& text, const std::string& origin) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') {
        ++k;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        fail_syntax(origin, text, k + 1,
                    "expected at most " + std::to_string(kMaxJsonDepth) +
                        " nested arrays and objects");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

// Builds the document from nlohmann's SAX events: rejects a key given twice
// in one object (naming its path) and keeps the byte offset of a syntax or
// number-overflow error, which nlohmann's own DOM parser drops for overflows.
class DocumentBuilder final : public nlohmann::json_sax<Json> {
 public:
  struct Failure {
    std::size_t byte = 0;  ///< 0: a duplicate key (see `path`)
    std::string reason;
    std::string path;
  };

  Json& document() { return root_; }
  const std::optional<Failure>& failure() const { return failure_; }

  bool null() override { return add(Json(nullptr)); }
  bool boolean(bool v) override { return add(Json(v)); }
  bool number_integer(number_integer_t v) override { return add(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return add(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return add(Json(v)); }
  bool string(string_t& v) override { return add(Json(std::move(v))); }
  bool binary(binary_t& v) override { return add(Json::binary(std::move(v))); }

  bool start_object(std::size_t) override { return open(Json::object(), true); }
  bool start_array(std::size_t) override { return open(Json::array(), false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      f.key = k;
      failure_ = Failure{.byte = 0, .reason = {}, .path = path_of_key()};
      return false;
    }
    f.key = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    failure_ = Failure{.byte = position, .reason = short_reason(ex.what()), .path = {}};
    return false;
  }

 private:
  struct Frame {
    Json* value = nullptr;
    bool object = false;
    std::set<std::string> keys;  // keys seen so far (objects)
    std::string key;             // current key (objects)
  };

  // Stores `v` where the parser stands; returns false never (keeps parsing).
  bool add(Json v) {
    (void)place(std::move(v));
    return true;
  }

  Json* place(Json v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.object) return &((*f.value)[f.key] = std::move(v));
    f.value->push_back(std::move(v));
    return &f.value->back();
  }

  bool open(Json v, bool object) {
    Json* slot = place(std::move(v));
    frames_.push_back(Frame{.value = slot, .object = object, .keys = {}, .key = {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  // Path of the current key of the innermost object, e.g. "a[1].b".
  std::string path_of_key() const {
    std::string path;
    for (std::size_t k = 0; k < frames_.size(); ++k) {
      const Frame& f = frames_[k];
      if (f.object) {
        path = key_path(path, f.key);
      } else {
        path = index_path(path, f.value->size() - 1);
      }
    }
    return path;
  }

  Json root_;
  std::vector<Frame> frames_;
  std::optional<Failure> failure_;
};

}  // namespace

Json parse_document(const std::string& text, const std::string& origin) {
  check_depth(text, origin);
  DocumentBuilder builder;
  const bool ok = Json::sax_parse(text, &builder, Json::input_format_t::json, /*strict=*/true);
  if (const auto& f = builder.failure(); f) {
    if (f->byte == 0) {
      throw InputError(origin + ": " + f->path + ": expected each key once, got a duplicate key");
    }
    fail_syntax(origin, text, f->byte, f->reason);
  }
  if (!ok) fail_syntax(origin, text, text.size() + 1, "unexpected end of input");
  return std::move(builder.document());
}

Json number(double value) {
  if (std::isfinite(value) && std::trunc(value) == value && std::fabs(value) < kExactIntegerLimit &&
      !(value == 0.0 && std::signbit(value))) {
    return Json(static_cast<std::int64_t>(value));
  }
  return Json(value);
}

std::string quoted(const std::string& s) { return quoted_for_message(s); }

std::string Node::child_path(std::string_view key) const { return key_path(path_, key); }

Node Node::operator[](std::string_view key) const {
  expect_object();
  const auto it = value_->find(key);
  return Node(it == value_->end() ? nullptr : &*it, child_path(key), origin_);
}

Node Node::operator[](std::size_t k) const {
  return Node(&(*value_)[k], index_path(path_, k), origin_);
}

std::size_t Node::array_size(std::string_view what) const {
  if (!present() || !value_->is_array()) fail(what);
  return value_->size();
}

void Node::expect_object(std::string_view what) const {
  if (!present() || !value_->is_object()) fail(what);
}

void Node::only_keys(std::initializer_list<std::string_view> allowed, bool allow_extensions) const {
  expect_object();
  for (const auto& [key, value] : value_->items()) {
    bool known = allow_extensions && key.starts_with("x-");
    for (const std::string_view a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    Node(&value, child_path(key), origin_)
        .fail("one of the keys " + list + (allow_extensions ? " or an \"x-\" extension" : ""),
              "unknown key " + quoted(key));
  }
}

double Node::as_number() const {
  if (!present() || !value_->is_number()) fail("a number");
  return value_->get<double>();
}

long long Node::as_int64() const {
  if (!present() || !value_->is_number()) fail("an integer");
  if (value_->is_number_float()) fail("an integer", value_->dump());
  if (value_->is_number_unsigned() &&
      value_->get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) {
    fail("an integer in 64-bit range", value_->dump());
  }
  return value_->get<long long>();
}

int Node::as_int() const {
  const long long v = as_int64();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    fail("an integer between " + std::to_string(std::numeric_limits<int>::min()) + " and " +
             std::to_string(std::numeric_limits<int>::max()),
         value_->dump());
  }
  return static_cast<int>(v);
}

std::string Node::as_string() const {
  if (!present() || !value_->is_string()) fail("a string");
  return value_->get<std::string>();
}

std::optional<double> Node::as_number_or_null() const {
  if (!present() || value_->is_null()) return std::nullopt;
  if (!value_->is_number()) fail("a number or null");
  return value_->get<double>();
}

void Node::fail(std::string_view expected) const {
  if (!present()) {
    throw InputError(*origin_ + ": " + path_ + ": expected " + std::string(expected) +
                     " (field is missing)");
  }
  fail(expected, describe(*value_));
}

void Node::fail(std::string_view expected, std::string_view got) const {
  throw InputError(*origin_ + ": " + path_ + ": expected " + std::string(expected) + ", got " +
                   std::string(got));
}

}  // namespace teamtask::io::detail
