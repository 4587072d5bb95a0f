#include "engine/json_reader.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/error.h"

namespace photomodel {
namespace {

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// A SAX pass that stops at the first key given twice in one object and says where.
class DuplicateKeyFinder : public nlohmann::json_sax<Json> {
 public:
  std::optional<std::string> duplicate;  // "path.key"

  bool null() override { return Value(); }
  bool boolean(bool) override { return Value(); }
  bool number_integer(number_integer_t) override { return Value(); }
  bool number_unsigned(number_unsigned_t) override { return Value(); }
  bool number_float(number_float_t, const string_t&) override { return Value(); }
  bool string(string_t&) override { return Value(); }
  bool binary(binary_t&) override { return Value(); }
  bool start_object(std::size_t) override {
    stack_.push_back(Frame{true, {}, {}, 0});
    return true;
  }
  bool key(string_t& key) override {
    Frame& frame = stack_.back();
    if (!frame.keys.insert(key).second) {
      frame.key = key;
      duplicate = Path();
      return false;
    }
    frame.key = key;
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return Value();
  }
  bool start_array(std::size_t) override {
    stack_.push_back(Frame{false, {}, {}, 0});
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return Value();
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;   // the member being read (objects)
    size_t count = 0;  // elements read so far (arrays)
  };
  bool Value() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().count;
    return true;
  }
  std::string Path() const {
    std::string path;
    for (const Frame& f : stack_) {
      if (f.object) {
        if (!path.empty()) path.append(".");
        path.append(f.key);
      } else {
        path.append("[").append(std::to_string(f.count)).append("]");
      }
    }
    return path;
  }
  std::vector<Frame> stack_;
};

}  // namespace

std::string NumberText(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string JsonTypeName(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

Json ParseJsonText(const std::string& text, const std::string& source) {
  try {
    Json json = Json::parse(text);
    DuplicateKeyFinder finder;
    Json::sax_parse(text, &finder);
    if (finder.duplicate)
      throw InputError(source + ": " + *finder.duplicate,
                       "key given twice in one object (only one value can be meant)");
    return json;
  } catch (const Json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into a line number people can find.
    const size_t offset = std::min<size_t>(e.byte, text.size());
    const size_t line = 1 + std::count(text.begin(), text.begin() + offset, '\n');
    throw InputError(source + ":" + std::to_string(line),
                     std::string("malformed JSON (") + e.what() + ")");
  }  catch (const Json::exception& e) {
    // Raised while parsing, e.g. a number too large for a double (1e999).
    throw InputError(source, std::string("invalid JSON value (") + e.what() + ")");
  }
}

Json ReadJsonFile(const std::string& path, InputKind kind) {
  const std::string text = ReadInputFile(path, kind);
  if (text.empty()) throw InputError(path, "file is empty, expected JSON");
  return ParseJsonText(text, path);
}

void WriteJsonFile(const std::string& path, const Json& json) {
  // Named for this process, so that two writers of one file never share a temporary file.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(path, std::string("cannot write file (directory missing or read-only): ") +
                                 std::strerror(errno));
    out << json.dump(2) << "\n";
    out.flush();
    if (!out) {
      // Not bad input but a system failure (exit 1); the old file stays as it was.
      const std::string reason = std::strerror(errno);
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error(path + ": write failed: " + reason);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path, "cannot replace file: " + ec.message());
}

std::optional<std::string> NearestName(const std::string& word,
                                       const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  size_t best_distance = std::max<size_t>(2, word.size() / 2) + 1;
  for (const auto& c : candidates) {
    const size_t d = EditDistance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

JsonReader::JsonReader(const Json& json, std::string source, std::string path)
    : json_(&json), source_(std::move(source)), path_(std::move(path)) {}

// Built with append(): GCC 12 warns falsely (-Wrestrict, bug 105329) on chained operator+ here.
std::string JsonReader::PathOf(const std::string& key) const {
  if (key.empty()) return path_;
  if (path_.empty()) return key;
  std::string out = path_;
  if (key[0] != '[') out.append(".");
  out.append(key);
  return out;
}

std::string JsonReader::Where(const std::string& key) const {
  const std::string p = PathOf(key);
  if (p.empty()) return source_;
  std::string out = source_;
  out.append(": ").append(p);
  return out;
}

void JsonReader::Fail(const std::string& key, const std::string& what) const {
  throw InputError(Where(key), what);
}

void JsonReader::RequireObject() const {
  if (!json_->is_object()) Fail("", "expected an object, got " + JsonTypeName(*json_));
}

bool JsonReader::Has(const std::string& key) const {
  return json_->is_object() && json_->contains(key) && !(*json_)[key].is_null();
}

const Json& JsonReader::Get(const std::string& key) const {
  RequireObject();
  auto it = json_->find(key);
  if (it == json_->end()) Fail(key, "missing required field");
  return *it;
}

JsonReader JsonReader::Child(const std::string& key) const {
  const Json& j = Get(key);
  JsonReader child(j, source_, PathOf(key));
  child.RequireObject();
  return child;
}

JsonReader JsonReader::ArrayMember(const std::string& key) const {
  JsonReader member(Get(key), source_, PathOf(key));
  member.ArraySize();  // throws unless an array
  return member;
}

JsonReader JsonReader::Element(size_t index) const {
  std::string suffix = "[";
  suffix.append(std::to_string(index)).append("]");
  return JsonReader((*json_)[index], source_, PathOf(suffix));
}

size_t JsonReader::ArraySize() const {
  if (!json_->is_array()) Fail("", "expected an array, got " + JsonTypeName(*json_));
  return json_->size();
}

void JsonReader::RejectUnknownKeys(std::initializer_list<const char*> allowed) const {
  RequireObject();
  std::vector<std::string> names(allowed.begin(), allowed.end());
  std::string problems;
  for (const auto& item : json_->items()) {
    if (std::find(names.begin(), names.end(), item.key()) != names.end()) continue;
    std::string message = "unknown key \"" + item.key() + "\"";
    if (auto near = NearestName(item.key(), names)) {
      message += " (did you mean \"" + *near + "\"?)";
    } else {
      message += ", expected one of:";
      for (const auto& n : names) message += " " + n;
    }
    problems += (problems.empty() ? "" : "; ") + message;
  }
  if (!problems.empty()) Fail("", problems);
}

double JsonReader::Number(const std::string& key) const {
  const Json& j = Get(key);
  if (!j.is_number()) Fail(key, "expected a number, got " + JsonTypeName(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) Fail(key, "expected a finite number");
  return v;
}

double JsonReader::Number(const std::string& key, double fallback) const {
  return Has(key) ? Number(key) : fallback;
}

double JsonReader::NumberIn(const std::string& key, double min, double max) const {
  const double v = Number(key);
  if ((!std::isnan(min) && v < min) || (!std::isnan(max) && v > max)) {
    std::ostringstream msg;
    msg << "value " << NumberText(v) << " out of range, expected ";
    if (!std::isnan(min) && !std::isnan(max)) {
      msg << NumberText(min) << " <= value <= " << NumberText(max);
    } else if (!std::isnan(min)) {
      msg << "value >= " << NumberText(min);
    } else {
      msg << "value <= " << NumberText(max);
    }
    Fail(key, msg.str());
  }
  return v;
}

double JsonReader::NumberIn(const std::string& key, double min, double max,
                            double fallback) const {
  return Has(key) ? NumberIn(key, min, max) : fallback;
}

int JsonReader::Integer(const std::string& key) const {
  const Json& j = Get(key);
  // A count written 20.0 is refused like everywhere else (spec "trials"): integers are integers.
  if (!j.is_number_integer())
    Fail(key, "expected an integer, got " + (j.is_number() ? j.dump() : JsonTypeName(j)));
  const double v = j.get<double>();
  if (v < -2147483648.0 || v > 2147483647.0) Fail(key, "integer out of range");
  return static_cast<int>(v);
}

int JsonReader::IntegerIn(const std::string& key, int min, int max) const {
  const int v = Integer(key);
  if (v < min || v > max)
    Fail(key, "value " + std::to_string(v) + " out of range, expected " + std::to_string(min) +
                  " <= value <= " + std::to_string(max));
  return v;
}

int JsonReader::IntegerIn(const std::string& key, int min, int max, int fallback) const {
  return Has(key) ? IntegerIn(key, min, max) : fallback;
}

bool JsonReader::Bool(const std::string& key) const {
  const Json& j = Get(key);
  if (!j.is_boolean()) Fail(key, "expected true or false, got " + JsonTypeName(j));
  return j.get<bool>();
}

bool JsonReader::Bool(const std::string& key, bool fallback) const {
  return Has(key) ? Bool(key) : fallback;
}

std::string JsonReader::String(const std::string& key) const {
  const Json& j = Get(key);
  if (!j.is_string()) Fail(key, "expected a string, got " + JsonTypeName(j));
  return j.get<std::string>();
}

std::string JsonReader::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}

std::vector<double> JsonReader::NumberArray(const std::string& key, size_t expected_size) const {
  const Json& j = Get(key);
  if (!j.is_array()) Fail(key, "expected an array of numbers, got " + JsonTypeName(j));
  if (expected_size != 0 && j.size() != expected_size)
    Fail(key, "expected " + std::to_string(expected_size) + " numbers, got " +
                  std::to_string(j.size()));
  std::vector<double> values;
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number())
      Fail(key + "[" + std::to_string(i) + "]", "expected a number, got " + JsonTypeName(j[i]));
    const double v = j[i].get<double>();
    if (!std::isfinite(v)) Fail(key + "[" + std::to_string(i) + "]", "expected a finite number");
    values.push_back(v);
  }
  return values;
}

}  // namespace photomodel
