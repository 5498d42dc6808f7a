// Helpers shared by the scene tests: a minimal valid scene and the message of a failing parse.
#pragma once

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "scene/scene_parser.hpp"

namespace blast::test {

/// The smallest valid scene: every required key, nothing else.
inline const std::string k_minimal_scene = R"([scene]
name = "minimal"

[domain]
x = [0, 1]
y = [0.0, 0.5]
cell_size = 0.1

[ambient]
density = 1.0
pressure = 1.0

[time]
end = 0.1
)";

/// The SceneError message of parsing `text` as "a.toml"; fails the test if it parses.
inline std::string error_of(const std::string& text,
                            const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "a.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  FAIL("the scene parsed without error:\n" << text);
  return {};
}

/// The 1-based number of the first line of `text` containing `fragment` (0 if none).
inline int line_of(const std::string& text, const std::string& fragment) {
  int line = 1;
  for (std::size_t start = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (text.substr(start, end - start).find(fragment) != std::string::npos) return line;
    start = end + 1;
  }
  return 0;
}

/// "a.toml:<line of fragment>: "
inline std::string at(const std::string& text, const std::string& fragment) {
  return "a.toml:" + std::to_string(line_of(text, fragment)) + ": ";
}

/// `text` with `old_text` replaced by `new_text` (which must occur).
inline std::string replaced(std::string text, const std::string& old_text,
                            const std::string& new_text) {
  auto pos = text.find(old_text);
  if (pos == std::string::npos) FAIL("'" << old_text << "' is not in the scene");
  return text.replace(pos, old_text.size(), new_text);
}

}  // namespace blast::test
