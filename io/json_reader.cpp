#include "io/json_reader.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "model/error.hpp"

namespace teamtask::io::detail {
namespace {

// Largest magnitude below which every integer is exactly a double.
constexpr double kExactIntegerLimit = 9007199254740992.0;  // 2^53

std::string index_path(const std::string& parent, std::size_t k) {
  return (parent.empty() ? std::string(kRootPath) : parent) + "[" + std::to_string(k) + "]";
}

std::string key_path(const std::string& parent, std::string_view key) {
  if (parent.empty() || parent == kRootPath) return std::string(key);
  return parent + "." + std::string(key);
}

// The innermost containers open while parsing, to name a duplicate key's path.
struct Frame {
  bool object = false;
  std::set<std::string> keys;  // keys seen so far (objects)
  std::string key;             // current key (objects)
  std::size_t count = 0;       // elements started so far (arrays)
};

struct DuplicateKey {
  std::string path;
};

std::string frames_path(const std::vector<Frame>& frames) {
  std::string path;
  for (const Frame& f : frames) {
    path = f.object ? key_path(path, f.key) : index_path(path, f.count - 1);
  }
  return path;
}

// "[json.exception.parse_error.101] parse error at line 1, column 8: syntax
// error ..." -> "syntax error ... (line 1, column 8)".
std::string short_reason(const std::string& what) {
  const std::string marker = "parse error at ";
  const auto at = what.find(marker);
  if (at == std::string::npos) {
    const auto bracket = what.find("] ");
    return bracket == std::string::npos ? what : what.substr(bracket + 2);
  }
  const auto colon = what.find(": ", at);
  if (colon == std::string::npos) return what.substr(at);
  const std::string where = what.substr(at + marker.size(), colon - at - marker.size());
  return what.substr(colon + 2) + " (" + where + ")";
}

std::string describe(const Json& v) {
  return v.is_number() ? "number" : std::string(v.type_name());
}

}  // namespace

Json parse_document(const std::string& text, const std::string& origin) {
  std::vector<Frame> frames;
  const Json::parser_callback_t track = [&frames](int, nlohmann::json::parse_event_t event,
                                                  Json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (!frames.empty() && !frames.back().object) ++frames.back().count;
        frames.push_back(Frame{.object = event == Event::object_start});
        break;
      case Event::value:
        if (!frames.empty() && !frames.back().object) ++frames.back().count;
        break;
      case Event::key:
        frames.back().key = parsed.get<std::string>();
        if (!frames.back().keys.insert(frames.back().key).second) {
          throw DuplicateKey{frames_path(frames)};
        }
        break;
      case Event::object_end:
      case Event::array_end:
        frames.pop_back();
        break;
    }
    return true;
  };
  try {
    return Json::parse(text, track);
  } catch (const DuplicateKey& e) {
    throw InputError(origin + ": " + e.path + ": expected each key once, got a duplicate key");
  } catch (const Json::parse_error& e) {
    throw InputError(origin + ": invalid JSON at byte " + std::to_string(e.byte) + ": " +
                     short_reason(e.what()));
  } catch (const Json::exception& e) {  // e.g. number overflow "1e400"
    throw InputError(origin + ": invalid JSON: " + short_reason(e.what()));
  }
}

Json number(double value) {
  if (std::isfinite(value) && std::trunc(value) == value && std::fabs(value) < kExactIntegerLimit &&
      !(value == 0.0 && std::signbit(value))) {
    return Json(static_cast<std::int64_t>(value));
  }
  return Json(value);
}

std::string quoted(const std::string& s) { return Json(s).dump(); }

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
