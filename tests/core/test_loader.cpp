// The loader: search order, and every broken-plugin failure gives its own typed error, with the details
// the user needs, and leaves the process alive.
#include <stride/core/controller.hpp>
#include <stride/core/loader.hpp>

#include "test_util.hpp"

#include <cstdlib>

using namespace stride::core;
using stride::core::test::toyHeader;
using stride::core::test::writeFile;

namespace {
const std::string kDir = STRIDE_TEST_PLUGIN_DIR;

template <class E>
E expectThrow(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    throw;
  }
  ADD_FAILURE() << "no exception";
  throw std::runtime_error("no exception");
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(Loader, LoadsTheToyLibraryAndListsItsTypes) {
  auto lib = loadLibrary("stride_toy", {kDir}, "");
  EXPECT_EQ(lib->name(), "stride_toy");
  EXPECT_TRUE(lib->registry().find("toy_target"));
  EXPECT_EQ(lib->registry().find("toy_robot")->kind, TypeKind::Component);
  EXPECT_TRUE(contains(lib->typeNames(), "toy_box (term)"));
  EXPECT_EQ(lib->abi().abi_version, static_cast<unsigned>(STRIDE_PLUGIN_ABI_VERSION));
}

TEST(Loader, LibraryNotFoundListsEveryPathTriedInOrder) {
  const auto e = expectThrow<LibraryNotFoundError>(
      [] { loadLibrary("stride_nonexistent", {"/first/dir", "/second/dir"}, "", Location{"h.xml", 3, "/stride/plugins"}); });
  ASSERT_EQ(e.tried().size(), 2u);
  EXPECT_EQ(e.tried()[0], "/first/dir/libstride_nonexistent.so");
  EXPECT_EQ(e.tried()[1], "/second/dir/libstride_nonexistent.so");
  EXPECT_TRUE(contains(e.what(), "h.xml:3"));
  EXPECT_TRUE(contains(e.what(), "STRIDE_PLUGIN_PATH"));
}

TEST(Loader, SearchOrderIsXmlThenEnvironmentThenDefault) {
  ::setenv("STRIDE_PLUGIN_PATH", "/env/a:/env/b", 1);
  const auto dirs = pluginSearchPath({"/xml/dir"});
  ::unsetenv("STRIDE_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 4u);
  EXPECT_EQ(dirs[0], "/xml/dir");
  EXPECT_EQ(dirs[1], "/env/a");
  EXPECT_EQ(dirs[2], "/env/b");
  EXPECT_EQ(dirs[3], defaultPluginDirectory());
  EXPECT_FALSE(dirs[3].empty());
}

TEST(Loader, FoundThroughStridePluginPath) {
  ::setenv("STRIDE_PLUGIN_PATH", kDir.c_str(), 1);
  EXPECT_NO_THROW(loadLibrary("stride_toy", pluginSearchPath({}), ""));
  ::unsetenv("STRIDE_PLUGIN_PATH");
}

TEST(Loader, MissingEntrySymbolIsNotAPlugin) {
  const auto e = expectThrow<NotAPluginError>([] { loadLibrary("stride_broken_no_entry", {kDir}, ""); });
  EXPECT_TRUE(contains(e.what(), "is not a Stride plugin"));
  EXPECT_TRUE(contains(e.what(), "stride_plugin_abi"));
  EXPECT_TRUE(contains(e.what(), "libstride_broken_no_entry.so"));
}

TEST(Loader, WrongAbiVersionNamesBothVersions) {
  const auto e = expectThrow<AbiMismatchError>([] { loadLibrary("stride_broken_abi", {kDir}, ""); });
  const std::string plugin_version = "abi " + std::to_string(STRIDE_PLUGIN_ABI_VERSION + 41);
  const std::string framework_version = "abi " + std::to_string(STRIDE_PLUGIN_ABI_VERSION);
  EXPECT_TRUE(contains(e.what(), "plugin [" + plugin_version)) << e.what();
  EXPECT_TRUE(contains(e.what(), "framework [" + framework_version)) << e.what();
  EXPECT_TRUE(contains(e.what(), "rebuild the plugin"));
}

// A plugin of the first API is refused with what to change and how to rebuild it.
TEST(Loader, APluginOfTheFirstApiSaysWhatToPortAndRebuild) {
  const auto e = expectThrow<AbiMismatchError>([] { loadLibrary("stride_broken_abi1", {kDir}, ""); });
  EXPECT_TRUE(contains(e.what(), "plugin [abi 1, stride 0.1.0")) << e.what();
  EXPECT_TRUE(contains(e.what(), "written for the first plugin API: declare its parameters as typed keys")) << e.what();
  EXPECT_TRUE(contains(e.what(), "-DCMAKE_PREFIX_PATH=")) << e.what();
}

TEST(Loader, UnresolvedSymbolCarriesDlerrorText) {
  const auto e = expectThrow<LibraryLoadError>([] { loadLibrary("stride_broken_unresolved", {kDir}, ""); });
  EXPECT_TRUE(contains(e.dlerrorText(), "undefined symbol")) << e.what();
  EXPECT_TRUE(contains(e.dlerrorText(), "stride_fixture_function_that_does_not_exist")) << e.what();
  EXPECT_TRUE(contains(e.what(), "unresolved symbol"));
}

TEST(Loader, ConstructorThrowsGivesItsMessageAndTheXmlLocation) {
  const std::string xml = toyHeader() +
                          "  <plugins path=\"" + kDir + "\"><library name=\"stride_broken_throws\"/></plugins>\n"  // 9
                          "  <hierarchy>\n"                                                                        // 10
                          "    <level name=\"a\">\n"                                                               // 11
                          "      <term name=\"bad\" type=\"throws_in_constructor\"/>\n"                            // 12
                          "    </level>\n  </hierarchy>\n</stride>\n";
  const std::string file = writeFile("ctor_throws.xml", xml);
  const auto e = expectThrow<ConstructionError>([&] { Controller c(file); });
  EXPECT_TRUE(contains(e.what(), "calibration table 'arm.csv' is missing")) << e.what();
  EXPECT_TRUE(contains(e.what(), file + ":12")) << e.what();
  EXPECT_TRUE(contains(e.what(), "term 'bad'"));
}

TEST(Loader, UnknownTermTypeListsTheTypesProvided) {
  const std::string xml = toyHeader() +
                          "  <hierarchy>\n"                                             // 9
                          "    <level name=\"a\">\n"                                    // 10
                          "      <term name=\"t\" type=\"toy_tagret\" variable=\"qdd\"/>\n"  // 11
                          "    </level>\n  </hierarchy>\n</stride>\n";
  const std::string file = writeFile("unknown_type.xml", xml);
  const auto e = expectThrow<UnknownTypeError>([&] { Controller c(file); });
  EXPECT_TRUE(contains(e.what(), "unknown term type 'toy_tagret'")) << e.what();
  EXPECT_TRUE(contains(e.what(), "did you mean 'toy_target'?")) << e.what();
  EXPECT_TRUE(contains(e.what(), file + ":11")) << e.what();
  bool listed = false;
  for (const auto& t : e.available()) listed = listed || t == "toy_target (stride_toy)";
  EXPECT_TRUE(listed) << e.what();
}

TEST(Loader, ComponentTypeUsedAsTermIsRefused) {
  const std::string xml = toyHeader() +
                          "  <hierarchy>\n    <level name=\"a\">\n"
                          "      <term name=\"t\" type=\"toy_blocks\"/>\n"  // 11
                          "    </level>\n  </hierarchy>\n</stride>\n";
  const std::string file = writeFile("kind.xml", xml);
  const auto e = expectThrow<UnknownTypeError>([&] { Controller c(file); });
  EXPECT_TRUE(contains(e.what(), "'toy_blocks' is a component type, but a term type is expected")) << e.what();
}

TEST(Loader, ProcessSurvivesEveryBrokenPluginAndCanStillLoadGoodOnes) {
  for (const char* name : {"stride_broken_no_entry", "stride_broken_abi", "stride_broken_unresolved", "stride_nope"})
    EXPECT_THROW(loadLibrary(name, {kDir}, ""), PluginError) << name;
  EXPECT_NO_THROW(loadLibrary("stride_toy", {kDir}, ""));
}

TEST(Loader, LibraryByFileRelativeToTheXml) {
  const std::string xml = "<stride>\n  <plugins><library file=\"" + kDir + "/libstride_toy.so\"/></plugins>\n"
                          "  <robot type=\"toy_robot\"/>\n"
                          "  <hierarchy><level name=\"a\"><term type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/>"
                          "</level></hierarchy>\n</stride>\n";
  EXPECT_NO_THROW(Controller c(writeFile("by_file.xml", xml)));
}
