// SceneError: what the scene parser throws when a scene file (or a --set override) is invalid.
// The message lists every problem found, one per line, each as
//   <file>:<line>: [<section>] <what is wrong>
// so that editors and terminals can jump to the offending line.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace blast {

class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<std::string> problems)
      : std::runtime_error(join(problems)), problems_(std::move(problems)) {}
  explicit SceneError(const std::string& problem) : SceneError(std::vector<std::string>{problem}) {}

  /// Every problem found, in the order they were found; what() is these joined by newlines.
  [[nodiscard]] const std::vector<std::string>& problems() const { return problems_; }

 private:
  static std::string join(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& line : lines) {
      if (!text.empty()) text += '\n';
      text += line;
    }
    return text;
  }
  std::vector<std::string> problems_;
};

}  // namespace blast
