#include "view/script.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace vsl {

std::vector<ScriptAction> read_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, ": cannot open the camera path");
  std::vector<ScriptAction> out;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::string word;
    if (!(ss >> word)) continue;
    ScriptAction a;
    int want = 0;
    using K = ScriptAction::Kind;
    if (word == "orbit") a.kind = K::Orbit, want = 2;
    else if (word == "pan") a.kind = K::Pan, want = 2;
    else if (word == "zoom") a.kind = K::Zoom, want = 1;
    else if (word == "fly") a.kind = K::Fly, want = 3;
    else if (word == "reset") a.kind = K::Reset;
    else if (word == "resize") a.kind = K::Resize, want = 2;
    else if (word == "rest") a.kind = K::Rest;
    else if (word == "print") a.kind = K::Print;
    else fail(path, ":", no, ": unknown action '", word, "' (orbit, pan, zoom, fly, reset, resize, rest, print)");
    for (int i = 0; i < want; ++i) {
      std::string tok;
      if (!(ss >> tok)) fail(path, ":", no, ": '", word, "' takes ", want, " number(s)");
      char* end = nullptr;
      const float x = std::strtof(tok.c_str(), &end);
      if (*end != '\0' || !std::isfinite(x)) fail(path, ":", no, ": '", tok, "' is not a finite number");
      a.v[i] = x;
    }
    std::string extra;
    if (ss >> extra) fail(path, ":", no, ": unexpected '", extra, "' after '", word, "'");
    if (a.kind == K::Resize && (a.v[0] < 1 || a.v[1] < 1 || a.v[0] > 16384 || a.v[1] > 16384))
      fail(path, ":", no, ": resize needs sizes in [1, 16384]");
    out.push_back(a);
  }
  return out;
}

}  // namespace vsl
