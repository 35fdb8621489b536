// Parsing a JSON input (a skeleton file, poses JSON) with nlohmann-json, its
// syntax errors located by line and column. For the readers of this stage.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dyncomic {

// Throws InputError (file:line:col) at the first syntax error.
nlohmann::json parse_json(std::string_view text, const std::string& file);

}  // namespace dyncomic
