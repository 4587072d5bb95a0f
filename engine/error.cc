#include "engine/error.h"

namespace photomodel {

std::string CappedMessage(std::string text) {
  if (text.size() <= kMaxMessageLength) return text;
  const size_t left_out = text.size() - kMaxMessageLength;
  text.resize(kMaxMessageLength);
  text.append(" ... (").append(std::to_string(left_out)).append(" more characters)");
  return text;
}

}  // namespace photomodel
