#include "apps/json_argument.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wb {

nlohmann::json ReadJsonObjectArgument(const std::string& value, const std::string& option) {
  const bool inline_json = value.find_first_not_of(" \t\n") != std::string::npos &&
                           value[value.find_first_not_of(" \t\n")] == '{';
  std::string text = value;
  std::string where = option + " (inline)";
  if (!inline_json) {
    std::ifstream in(value, std::ios::binary);
    if (!in) throw std::runtime_error(option + ": cannot open '" + value + "' (expected a JSON object or a file)");
    std::ostringstream content;
    content << in.rdbuf();
    text = content.str();
    where = option + " file '" + value + "'";
  }
  nlohmann::json parsed;
  try {
    parsed = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(where + ": not valid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  }
  if (!parsed.is_object()) {
    throw std::runtime_error(where + ": expected a JSON object, got " + std::string(parsed.type_name()));
  }
  return parsed;
}

}  // namespace wb
