#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace wb {

// A command-line argument that holds a JSON object inline (`{"a": 1}`) or names
// a file holding one. Throws std::runtime_error naming the option, the file and
// the parser's byte offset when it is neither.
nlohmann::json ReadJsonObjectArgument(const std::string& value, const std::string& option);

}  // namespace wb
