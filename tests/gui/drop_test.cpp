// The parsing of what a drag and drop hands the modeler (gui/drop.h).
#include "gui/drop.h"

#include <gtest/gtest.h>

namespace topmod {
namespace {

using Paths = std::vector<std::string>;

TEST(DropParsing, FileUriWithEmptyHost) {
  EXPECT_EQ(parse_dropped_paths("file:///home/a/cube.obj"), Paths{"/home/a/cube.obj"});
}

TEST(DropParsing, LocalhostAndNoAuthorityFormsGiveThePath) {
  EXPECT_EQ(parse_dropped_paths("file://localhost/tmp/x.off"), Paths{"/tmp/x.off"});
  EXPECT_EQ(parse_dropped_paths("file:/tmp/x.off"), Paths{"/tmp/x.off"});
  EXPECT_EQ(parse_dropped_paths("FILE:///tmp/x.off"), Paths{"/tmp/x.off"});
}

TEST(DropParsing, PercentEscapesAreDecodedInUris) {
  // %20 a space, %25 a percent sign, %C3%A9 the UTF-8 bytes of e-acute.
  EXPECT_EQ(parse_dropped_paths("file:///tmp/my%20meshes/a%25b%20c.dlfl"), Paths{"/tmp/my meshes/a%b c.dlfl"});
  EXPECT_EQ(parse_dropped_paths("file:///tmp/caf%C3%A9.obj"), Paths{"/tmp/caf\xC3\xA9.obj"});
  EXPECT_EQ(parse_dropped_paths("file:///tmp/%41%62"), Paths{"/tmp/Ab"});  // either case of hex digit
  EXPECT_EQ(parse_dropped_paths("file:///tmp/%4a%4A"), Paths{"/tmp/JJ"});
}

TEST(DropParsing, MalformedEscapesStayAsWritten) {
  EXPECT_EQ(parse_dropped_paths("file:///tmp/a%zz%4"), Paths{"/tmp/a%zz%4"});
  EXPECT_EQ(percent_decode("100%"), "100%");
  EXPECT_EQ(percent_decode("%2"), "%2");
  EXPECT_EQ(percent_decode("%20%2"), " %2");
}

TEST(DropParsing, SeveralLinesInOrderWithCrLfAndNewlines) {
  const std::string text = "file:///tmp/one.obj\r\nfile:///tmp/two%20words.off\r\n/tmp/three.dlfl\n";
  EXPECT_EQ(parse_dropped_paths(text), (Paths{"/tmp/one.obj", "/tmp/two words.off", "/tmp/three.dlfl"}));
}

TEST(DropParsing, PlainPathsAreTakenLiterally) {
  // A plain path is not a URI: spaces and percent signs are part of the name.
  EXPECT_EQ(parse_dropped_paths("/tmp/with space/x%20y.obj"), Paths{"/tmp/with space/x%20y.obj"});
  EXPECT_EQ(parse_dropped_paths("relative/cube.obj"), Paths{"relative/cube.obj"});
  // A drive letter is no scheme.
  EXPECT_EQ(parse_dropped_paths("C:/meshes/cube.obj"), Paths{"C:/meshes/cube.obj"});
}

TEST(DropParsing, CommentsEmptyLinesAndOtherSchemesAreSkipped) {
  const std::string text = "# a comment\n\nhttp://example.org/cube.obj\r\n\r\nfile:///tmp/kept.obj\n#x\n";
  EXPECT_EQ(parse_dropped_paths(text), Paths{"/tmp/kept.obj"});
}

TEST(DropParsing, NothingUsable) {
  EXPECT_TRUE(parse_dropped_paths("").empty());
  EXPECT_TRUE(parse_dropped_paths("\r\n\n").empty());
  EXPECT_TRUE(parse_dropped_paths("file://hostonly").empty());
  EXPECT_TRUE(parse_dropped_paths("https://a/b").empty());
}

TEST(DropParsing, TrailingNulFromSomeSourcesIsDropped) {
  EXPECT_EQ(parse_dropped_paths(std::string("file:///tmp/a.obj\0", 18)), Paths{"/tmp/a.obj"});
}

}  // namespace
}  // namespace topmod
