// The viewer's camera scripts: actions parsed, errors named by file and line.
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "view/script.h"
#include "../core/temp_dir.h"

namespace vsl {
namespace {

TEST(Script, ReadsActionsAndNamesTheLineOfAnError) {
  test::TempDir dir;
  const std::string good = dir / "good.txt";
  { std::ofstream(good) << "# a tour\norbit 10 -5\npan 0.1 0.2\nzoom 2\nfly 0 0 1  # forward\nreset\n\nresize 320 200\nrest\nprint\n"; }
  const std::vector<ScriptAction> a = read_script(good);
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(a[7].kind, ScriptAction::Kind::Print);
  EXPECT_EQ(a[0].kind, ScriptAction::Kind::Orbit);
  EXPECT_FLOAT_EQ(a[0].v[1], -5.0f);
  EXPECT_EQ(a[3].kind, ScriptAction::Kind::Fly);
  EXPECT_FLOAT_EQ(a[3].v[2], 1.0f);
  EXPECT_EQ(a[5].kind, ScriptAction::Kind::Resize);
  const std::pair<const char*, const char*> bad[] = {
      {"orbit 1\n", "bad.txt:1: 'orbit' takes 2 number(s)"},
      {"rest\nspin 3\n", "bad.txt:2: unknown action 'spin'"},
      {"zoom nan\n", "bad.txt:1: 'nan' is not a finite number"},
      {"zoom 1 2\n", "bad.txt:1: unexpected '2'"},
      {"resize 0 10\n", "bad.txt:1: resize needs sizes"},
  };
  for (const auto& [text, message] : bad) {
    const std::string path = dir / "bad.txt";
    { std::ofstream(path) << text; }
    try {
      read_script(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_script(dir / "missing.txt"), Error);
}

}  // namespace
}  // namespace vsl
