#include "edit_script.h"

#include <functional>
#include <map>
#include <sstream>

namespace seamster::app {

namespace {

struct Verb {
  int arguments;
  std::function<Edit(const std::vector<double>&)> make;
};

int index(double v) { return static_cast<int>(v); }

const std::map<std::string, Verb>& verbs() {
  static const std::map<std::string, Verb> table = {
      {"move-panel", {3, [](const auto& a) -> Edit { return MovePanel{index(a[0]), Vec2(a[1], a[2])}; }}},
      {"rotate-panel", {4, [](const auto& a) -> Edit { return RotatePanel{index(a[0]), Vec2(a[1], a[2]), a[3]}; }}},
      {"mirror-panel",
       {5, [](const auto& a) -> Edit { return MirrorPanel{index(a[0]), Vec2(a[1], a[2]), Vec2(a[3], a[4])}; }}},
      {"move-point",
       {5, [](const auto& a) -> Edit { return MoveControlPoint{index(a[0]), index(a[1]), index(a[2]), Vec2(a[3], a[4])}; }}},
      {"insert-point", {3, [](const auto& a) -> Edit { return InsertPoint{index(a[0]), index(a[1]), a[2]}; }}},
      {"delete-point", {2, [](const auto& a) -> Edit { return DeletePoint{index(a[0]), index(a[1])}; }}},
      {"set-degree", {3, [](const auto& a) -> Edit { return SetSegmentDegree{index(a[0]), index(a[1]), index(a[2])}; }}},
      {"add-dart", {5, [](const auto& a) -> Edit { return AddDart{index(a[0]), index(a[1]), a[2], a[3], a[4]}; }}},
      {"remove-panel", {1, [](const auto& a) -> Edit { return RemovePanel{index(a[0])}; }}},
      {"flip-seam", {1, [](const auto& a) -> Edit { return FlipSeam{index(a[0])}; }}},
      {"remove-seam", {1, [](const auto& a) -> Edit { return RemoveSeam{index(a[0])}; }}},
  };
  return table;
}

}  // namespace

EditScript parseEditScript(const std::string& text) {
  EditScript script;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string verb;
    if (!(words >> verb)) continue;
    const auto found = verbs().find(verb);
    const std::string at = "line " + std::to_string(number) + ": ";
    if (found == verbs().end()) return {{}, at + "unknown edit '" + verb + "'"};
    std::vector<double> args;
    for (double v; words >> v;) args.push_back(v);
    if (!words.eof()) return {{}, at + "'" + verb + "' takes numbers only"};
    if (static_cast<int>(args.size()) != found->second.arguments)
      return {{}, at + "'" + verb + "' takes " + std::to_string(found->second.arguments) + " numbers, not " +
                      std::to_string(args.size())};
    script.edits.push_back(found->second.make(args));
  }
  return script;
}

}  // namespace seamster::app
