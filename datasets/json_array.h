// engine/json_reader.h's Child() requires an object; this reads an array member with the same
// error context ("file: path.key[i]: what").
#pragma once

#include <string>

#include "engine/json_reader.h"

namespace photomodel::internal {

inline JsonReader ArrayMember(const JsonReader& reader, const std::string& key) {
  reader.RequireObject();
  if (!reader.Has(key)) reader.Fail(key, "required array is missing");
  const Json& j = reader.json().at(key);
  if (!j.is_array()) reader.Fail(key, "expected an array");
  return JsonReader(j, reader.Where(""), key);
}

}  // namespace photomodel::internal
