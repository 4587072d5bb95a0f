// A thin layer over nlohmann::json for reading documented formats: every accessor knows the file
// and JSON path it reads, so errors say exactly where and what was expected, and unknown keys are
// rejected with the nearest valid name.
#pragma once

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "engine/input_file.h"

namespace photomodel {

using Json = nlohmann::json;

// Parses a JSON file (a regular file within the cap of `kind`, engine/input_file.h); throws
// InputError naming the file (and line for syntax errors, key and path for a duplicate key).
Json ReadJsonFile(const std::string& path, InputKind kind = InputKind::kJson);
// Parses JSON text; `source` names where it came from in error messages. A key given twice in one
// object is refused (nlohmann would keep the last silently).
Json ParseJsonText(const std::string& text, const std::string& source);
// Writes JSON atomically (a temporary file named for this session + rename), pretty-printed.
void WriteJsonFile(const std::string& path, const Json& json);

// The shortest text that reads back as the same double ("400.0000000001", not "400"), for
// messages.
std::string NumberText(double value);

// "a number", "an array", ...: the JSON type of a value, for messages.
std::string JsonTypeName(const Json& value);

// The closest string in `candidates` to `word` by edit distance, if any is reasonably close.
std::optional<std::string> NearestName(const std::string& word,
                                       const std::vector<std::string>& candidates);

class JsonReader {
 public:
  JsonReader(const Json& json, std::string source, std::string path = "");

  const Json& json() const { return *json_; }
  // "file: path" for messages.
  std::string Where(const std::string& key = "") const;
  std::string PathOf(const std::string& key) const;

  bool Has(const std::string& key) const;
  JsonReader Child(const std::string& key) const;           // required object member
  JsonReader ArrayMember(const std::string& key) const;     // required array member
  JsonReader Element(size_t index) const;                   // array element
  size_t ArraySize() const;                                 // requires an array
  void RequireObject() const;
  // Throws naming every key not in `allowed`, with the nearest valid name.
  void RejectUnknownKeys(std::initializer_list<const char*> allowed) const;

  double Number(const std::string& key) const;
  double Number(const std::string& key, double fallback) const;
  // Checks min <= value <= max (either bound may be omitted with NaN).
  double NumberIn(const std::string& key, double min, double max) const;
  double NumberIn(const std::string& key, double min, double max, double fallback) const;
  int Integer(const std::string& key) const;
  int IntegerIn(const std::string& key, int min, int max) const;
  int IntegerIn(const std::string& key, int min, int max, int fallback) const;
  bool Bool(const std::string& key) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::vector<double> NumberArray(const std::string& key, size_t expected_size = 0) const;

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;

 private:
  const Json& Get(const std::string& key) const;
  const Json* json_;
  std::string source_;
  std::string path_;
};

}  // namespace photomodel
