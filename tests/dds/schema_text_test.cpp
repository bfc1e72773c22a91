#include <cstring>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "idl/schema_text.h"

namespace servo::idl {
namespace {

TEST(SchemaText, TheServoTypesAreAllThere) {
  for (const char* type_name :
       {"servo::RigState", "servo::DriveCommand", "servo::DisturbanceEstimate",
        "servo::ControllerOutput", "servo::Reference", "servo::SupervisorStatus",
        "servo::OperatorCommand"}) {
    EXPECT_NE(schema_text(type_name), nullptr) << type_name;
  }
}

std::string without_comments(const std::string& idl) {
  return std::regex_replace(std::regex_replace(idl, std::regex(R"(//[^\n]*)"), ""),
                            std::regex(R"(/\*[\s\S]*?\*/)"), "");
}

// The project's IDL rules, checked on every file, including ones added later.
TEST(SchemaText, EveryFileFollowsTheIdlRules) {
  const std::regex struct_keyword(R"(\bstruct\s+\w+)");
  const std::regex final_struct(R"(@final\s+struct\s+\w+)");
  const std::regex unbounded_string(R"(\b(w?string)\s*[^<\s])");
  for (const auto& entry : kSchemaTexts) {
    SCOPED_TRACE(entry.type_name);
    const std::string idl = without_comments(entry.text);
    const std::string bare_name = std::string(entry.type_name).substr(std::strlen("servo::"));
    EXPECT_EQ(std::string(entry.type_name).rfind("servo::", 0), 0u);
    EXPECT_NE(idl.find("module servo"), std::string::npos);
    EXPECT_NE(idl.find("struct " + bare_name), std::string::npos);
    EXPECT_EQ(std::string(entry.text).find('#'), std::string::npos)
        << "no preprocessor directive (self-contained)";
    const auto structs = std::distance(std::sregex_iterator(idl.begin(), idl.end(), struct_keyword),
                                       std::sregex_iterator());
    const auto final_structs = std::distance(
        std::sregex_iterator(idl.begin(), idl.end(), final_struct), std::sregex_iterator());
    EXPECT_EQ(structs, final_structs) << "every struct is @final";
    EXPECT_FALSE(std::regex_search(idl, unbounded_string)) << "every string is bounded";
  }
}

TEST(SchemaText, EnumsTravelWithTheirType) {
  EXPECT_NE(std::string(schema_text("servo::DriveCommand")).find("enum DriveMode"),
            std::string::npos);
  EXPECT_NE(std::string(schema_text("servo::SupervisorStatus")).find("SUPERVISOR_FAULT"),
            std::string::npos);
}

TEST(SchemaText, UnknownTypeHasNone) { EXPECT_EQ(schema_text("servo::Nothing"), nullptr); }

}  // namespace
}  // namespace servo::idl
