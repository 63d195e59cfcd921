// JsonNode's leaf readers (json_node.h): messages about numbers name the number read.

#include "radiant/import/json/json_node.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "radiant/scene/scene_error.h"

using namespace radiant;

// A number that is not finite as a double (one the loader built, not read: JSON has no such
// numbers) is named as it is, not as JSON prints it ("null").
TEST(JsonNode, ANonFiniteNumberIsNamedAsItIs) {
  const std::string file = "n.json";
  ImportReport report;
  for (const double v : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 1e300}) {
    const nlohmann::json value = v;
    try {
      JsonNode(value, "/x", file, report).number();
      FAIL() << v << " read";
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("n.json: /x: number "), std::string::npos) << what;
      EXPECT_NE(what.find("is not finite in single precision"), std::string::npos) << what;
      EXPECT_EQ(what.find("null"), std::string::npos) << what;
    }
  }
}
