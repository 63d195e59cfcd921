// short_message (util/short_message.h): every message stays one short line.

#include "radiant/util/short_message.h"

#include <gtest/gtest.h>

#include <string>

#include "radiant/scene/scene_error.h"

namespace radiant {
namespace {

TEST(ShortMessage, OrdinaryMessagesAndUtf8AreKept) {
  EXPECT_EQ(short_message("scene.json: /materials/red: unknown key"), "scene.json: /materials/red: unknown key");
  EXPECT_EQ(short_message("café.obj: 3 × 4"), "café.obj: 3 × 4");
}

TEST(ShortMessage, LongWordsAreCutSayingTheirLengthAndBrokenBytesReplaced) {
  const std::string name(4000, 'a');
  const std::string m = short_message("cannot open " + name + ": no such file");
  EXPECT_EQ(m, "cannot open " + std::string(60, 'a') + "...(4001 bytes) no such file");
  EXPECT_EQ(short_message(std::string("bad \xff\xfe byte\nnewline")), "bad ?? byte?newline");
  // Every scene error goes through it, whoever builds the message.
  EXPECT_LT(std::string(SceneError(name, "", "what").what()).size(), 100u);
}

}  // namespace
}  // namespace radiant
